#!/usr/bin/env node
// Foxglove's own WebSocket client and omgidl decoders (npm, pinned in package.json) against this
// system's Foxglove WebSocket server, compared with what `swarm-monitor echo` printed for the same
// topics during the same run.
//
// Usage (NODE_PATH pointing at the node_modules of tests/js/setup.sh):
//   node foxglove_client_check.js --url ws://127.0.0.1:PORT/ --ready-file F
//        --echo TOPIC=FILE ... [--best-effort TOPIC,TOPIC] [--min-best-effort-match 0.5]
// It checks the handshake (both subprotocols; a client offering neither is refused), subscribes
// to every advertised channel, writes F once subscribed, and decodes every message from its
// channel's schema until SIGTERM. Then it reads the echo files and checks that every channel
// delivered messages and that each decoded message equals an echo line (messages are matched by
// content).
// A sample both readers got must be decoded alike on every topic; on reliable topics each reader
// must have every sample the other got; on best-effort ones either reader may lose samples
// under load, so there a share of at least --min-best-effort-match of them must be common.
// Prints one JSON summary line; exits 0 when every check passes, 1 otherwise.
"use strict";

const fs = require("fs");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const { normalizeMessage, echoLineToObject } = require("./omgidl_normalize");

function parseArgs(argv) {
  const args = { echo: new Map(), bestEffort: new Set(), minBestEffortMatch: 0.5 };
  for (let i = 2; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (value === undefined) throw new Error(`${flag}: missing value`);
    if (flag === "--url") args.url = value;
    else if (flag === "--ready-file") args.readyFile = value;
    else if (flag === "--echo") {
      const eq = value.indexOf("=");
      args.echo.set(value.slice(0, eq), value.slice(eq + 1));
    } else if (flag === "--best-effort") value.split(",").forEach((t) => args.bestEffort.add(t));
    else if (flag === "--min-best-effort-match") args.minBestEffortMatch = Number(value);
    else throw new Error(`unknown option ${flag}`);
  }
  if (!args.url || !args.readyFile || args.echo.size === 0) {
    throw new Error("usage: --url URL --ready-file F --echo TOPIC=FILE ...");
  }
  return args;
}

// Opens a connection offering `protocols`; resolves with the negotiated subprotocol and the first
// text message, or rejects when the server refuses the upgrade.
function probe(url, protocols) {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, protocols);
    const timer = setTimeout(() => reject(new Error("probe timed out")), 5000);
    ws.on("message", (data, isBinary) => {
      clearTimeout(timer);
      const first = isBinary ? null : JSON.parse(data.toString());
      resolve({ protocol: ws.protocol, first });
      ws.close();
    });
    ws.on("error", (e) => {
      clearTimeout(timer);
      reject(e);
    });
  });
}

async function checkHandshakes(url, failures) {
  for (const offered of ["foxglove.sdk.v1", "foxglove.websocket.v1"]) {
    const { protocol, first } = await probe(url, [offered]);
    if (protocol !== offered) failures.push(`offered ${offered}, server answered '${protocol}'`);
    if (!first || first.op !== "serverInfo") {
      failures.push(`${offered}: first message not serverInfo`);
    }
  }
  const both = await probe(url, ["foxglove.sdk.v1", "foxglove.websocket.v1"]);
  if (both.protocol !== "foxglove.sdk.v1") failures.push(`offered both, got '${both.protocol}'`);
  try {
    await probe(url, ["chat"]);
    failures.push("a client offering no Foxglove subprotocol was accepted");
  } catch (e) {
    // refused, as it must be
  }
}

// Subscribes to every channel and collects decoded messages per topic until stop() is called.
function collect(url, readyFile, failures) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const byTopic = new Map(); // topic -> { channel, definitions, decoded: [] }
  const bySubscription = new Map();
  let serverInfo = null;
  client.on("serverInfo", (info) => (serverInfo = info));
  client.on("status", (s) => failures.push(`status ${s.level}: ${s.message}`));
  client.on("error", (e) => failures.push(`client error: ${e.message}`));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      if (channel.encoding !== "cdr" || channel.schemaEncoding !== "omgidl") {
        failures.push(`${channel.topic}: encoding ${channel.encoding}/${channel.schemaEncoding}`);
        continue;
      }
      const definitions = parseIDL(channel.schema);
      const reader = new MessageReader(channel.schemaName, definitions);
      const entry = { channel, definitions, reader, decoded: [] };
      byTopic.set(channel.topic, entry);
      bySubscription.set(client.subscribe(channel.id), entry);
    }
    // Let the server take the subscriptions before the harness starts the search.
    setTimeout(() => fs.writeFileSync(readyFile, `${channels.length}\n`), 300);
  });
  client.on("message", ({ subscriptionId, data }) => {
    const entry = bySubscription.get(subscriptionId);
    if (!entry) return failures.push(`message for unknown subscription ${subscriptionId}`);
    try {
      entry.decoded.push(entry.reader.readMessage(data));
    } catch (e) {
      failures.push(`${entry.channel.topic}: cannot decode: ${e.message}`);
    }
  });
  return { byTopic, serverInfo: () => serverInfo, stop: () => client.close() };
}

// The first path at which two canonical messages differ, e.g. "plans[2].goal.x_mm: 1 vs 2".
function firstDifference(a, b, path = "") {
  if (typeof a !== "object" || a === null || typeof b !== "object" || b === null) {
    return a === b ? null : `${path}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`;
  }
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  for (const k of keys) {
    const d = firstDifference(a[k], b[k], Array.isArray(a) ? `${path}[${k}]` : `${path}.${k}`);
    if (d) return d;
  }
  return null;
}

// Which sample a message is, whatever its content: its header stamp and, where the type has them,
// its robot and its frame number (poses: on a sim clock several frames may share a stamp, when
// the clock master's ticks come slower than the poses). Two readers that both got a sample must
// have decoded it alike.
function identity(m) {
  const part = (v) => (v === undefined ? "" : v);
  return `${m.header ? m.header.stamp_ns : ""}/${part(m.robot_id)}/${part(m.frame_number)}`;
}

function echoPool(file, name, definitions) {
  const pool = new Map(); // canonical JSON -> count of echo lines not yet matched
  const byIdentity = new Map(); // identity -> a canonical echo message of that sample
  const lines = fs.readFileSync(file, "utf8").split("\n").filter((l) => l.length > 0);
  for (const line of lines) {
    const message = normalizeMessage(echoLineToObject(line), name, definitions);
    const key = JSON.stringify(message);
    pool.set(key, (pool.get(key) || 0) + 1);
    byIdentity.set(identity(message), message);
  }
  return { pool, byIdentity, lines: lines.length };
}

// Each decoded Foxglove message either equals an echo line (matched), or is a sample echo also
// printed but with other content (differing: a decoding error), or a sample echo never printed
// (missed by echo; on best-effort topics either reader may lose samples).
function compareTopic(entry, echo) {
  const counts = { foxglove: entry.decoded.length, echo: echo.lines, matched: 0, differing: 0,
    missed_by_echo: 0 };
  let firstDifferent = null;
  for (const decoded of entry.decoded) {
    const message = normalizeMessage(decoded, entry.channel.schemaName, entry.definitions);
    const key = JSON.stringify(message);
    const left = echo.pool.get(key) || 0;
    if (left > 0) {
      echo.pool.set(key, left - 1);
      ++counts.matched;
    } else if (echo.byIdentity.has(identity(message))) {
      ++counts.differing;
      const same = echo.byIdentity.get(identity(message));
      if (!firstDifferent) firstDifferent = firstDifference(message, same);
    } else {
      ++counts.missed_by_echo;
    }
  }
  return { counts, firstDifferent };
}

// A channel under Foxglove's own Grid schema is drawn by Foxglove's 3D panel as it is: every
// message must have the shape that panel reads (rows of column_count cells of cell_stride bytes,
// fields inside a cell, a frame and a positive cell size). The belief's float32 mean_dbm values
// must be signal strengths; the floor map's uint8 occupancy must be 0 (free), 50 (kept out by the
// robots' radius) or 100 (obstacle), each of them somewhere on the flat.
const UINT8 = 1; // foxglove.NumericType
const FLOAT32 = 7;
const SIZE = { [UINT8]: 1, [FLOAT32]: 4 };
function checkBelief(g, mean, view, where, failures) {
  for (let at = mean.offset; at < g.data.length; at += g.cell_stride) {
    const v = view.getFloat32(at, true);
    if (!(v > -150 && v < 20)) return failures.push(`${where}: mean_dbm ${v} at byte ${at}`);
  }
}
function checkMap(g, occupancy, view, where, failures) {
  const seen = new Set();
  for (let at = occupancy.offset; at < g.data.length; at += g.cell_stride) {
    const v = view.getUint8(at);
    if (v !== 0 && v !== 50 && v !== 100) return failures.push(`${where}: occupancy ${v} at byte ${at}`);
    seen.add(v);
  }
  if (seen.size !== 3) failures.push(`${where}: occupancy values ${[...seen]}, not 0, 50 and 100`);
}
function checkGrids(byTopic, failures) {
  for (const [topic, entry] of byTopic) {
    if (entry.channel.schemaName !== "foxglove::Grid") continue;
    entry.decoded.forEach((g, i) => {
      const where = `${topic} message ${i}`;
      const rows = g.row_stride > 0 ? g.data.length / g.row_stride : 0;
      if (!(g.column_count > 0) || g.row_stride !== g.column_count * g.cell_stride ||
          !Number.isInteger(rows) || rows < 1) {
        return failures.push(`${where}: ${g.column_count} columns, row_stride ${g.row_stride}, ` +
          `cell_stride ${g.cell_stride}, ${g.data.length} bytes do not make whole rows`);
      }
      if (!g.frame_id || !(g.cell_size.x > 0) || !(g.cell_size.y > 0)) {
        return failures.push(`${where}: frame '${g.frame_id}', cell size ${JSON.stringify(g.cell_size)}`);
      }
      if (g.fields.some((f) => !SIZE[f.type] || f.offset + SIZE[f.type] > g.cell_stride)) {
        return failures.push(`${where}: fields ${JSON.stringify(g.fields)}`);
      }
      const view = new DataView(g.data.buffer, g.data.byteOffset, g.data.byteLength);
      const mean = g.fields.find((f) => f.name === "mean_dbm" && f.type === FLOAT32);
      const occupancy = g.fields.find((f) => f.name === "occupancy" && f.type === UINT8);
      if (mean) return checkBelief(g, mean, view, where, failures);
      if (occupancy) return checkMap(g, occupancy, view, where, failures);
      failures.push(`${where}: neither a belief (mean_dbm) nor a map (occupancy): ${JSON.stringify(g.fields)}`);
    });
  }
}

function compare(args, byTopic, failures) {
  const topics = {};
  for (const [topic, file] of args.echo) {
    const entry = byTopic.get(topic);
    if (!entry) {
      failures.push(`${topic}: not advertised`);
      continue;
    }
    const echo = echoPool(file, entry.channel.schemaName, entry.definitions);
    const { counts, firstDifferent } = compareTopic(entry, echo);
    topics[topic] = counts;
    if (counts.foxglove === 0) failures.push(`${topic}: no message over Foxglove`);
    if (counts.differing > 0) {
      failures.push(`${topic}: ${counts.differing} message(s) decoded otherwise than echo ` +
        `printed them; first at ${firstDifferent}`);
    }
    if (args.bestEffort.has(topic)) {
      if (counts.foxglove > 0 && counts.matched / counts.foxglove < args.minBestEffortMatch) {
        failures.push(`${topic}: only ${counts.matched}/${counts.foxglove} also printed by echo ` +
          `(need ${args.minBestEffortMatch})`);
      }
    } else {
      // Reliable topics: both readers subscribed before the search started, so each must have
      // every sample the other has (a bounded queue that dropped behind a burst would show here).
      if (counts.missed_by_echo > 0) {
        failures.push(`${topic}: ${counts.missed_by_echo} message(s) that echo never printed on a ` +
          "reliable topic");
      }
      counts.missed_by_foxglove = counts.echo - counts.matched;
      if (counts.missed_by_foxglove > 0) {
        // The pool holds what was not matched: name the first of them.
        const missing = [...echo.pool.entries()].filter(([, n]) => n > 0).map(([k]) => k);
        failures.push(`${topic}: ${counts.missed_by_foxglove} of ${counts.echo} message(s) echo ` +
          `printed never came over Foxglove on a reliable topic; first: ${missing[0]}`);
      }
    }
  }
  return topics;
}

async function main() {
  const args = parseArgs(process.argv);
  const failures = [];
  await checkHandshakes(args.url, failures);
  const session = collect(args.url, args.readyFile, failures);
  await new Promise((resolve) => process.once("SIGTERM", resolve));
  session.stop();
  const info = session.serverInfo();
  if (!info) failures.push("no serverInfo");
  const topics = compare(args, session.byTopic, failures);
  checkGrids(session.byTopic, failures);
  const summary = { ok: failures.length === 0, server: info && info.name,
    channels: session.byTopic.size, topics, failures: failures.slice(0, 20) };
  console.log(JSON.stringify(summary));
  process.exit(summary.ok ? 0 : 1);
}

main().catch((e) => {
  console.log(JSON.stringify({ ok: false, failures: [String(e && e.stack ? e.stack : e)] }));
  process.exit(1);
});

// Reads an MCAP file with the MCAP project's own readers (@mcap/core: the streaming reader, which
// checks every CRC, and the indexed reader, which seeks through the summary and the indexes),
// decodes every message from its channel's omgidl schema with Foxglove's decoder, and compares it
// with the same run's SQLite recording, exported as JSON lines by `swarm-recorder export`.
// Usage: node mcap_check.cjs FILE.mcap EXPECTED.jsonl   (NODE_PATH = the folder of node_modules)
// Prints one JSON summary line; exits 1 on the first kind of mismatch, naming it.
"use strict";
const fs = require("fs");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

const problems = [];
function fail(what) {
  problems.push(what);
  if (problems.length > 20) finish();
}
function finish(summary) {
  if (problems.length > 0) {
    console.error(problems.join("\n"));
    process.exit(1);
  }
  console.log(JSON.stringify(summary));
  process.exit(0);
}

// JSON with every integer as a BigInt (stamps in ns exceed 2^53; JSON.parse would round them).
function parseJsonBig(text) {
  let i = 0;
  const ws = () => { while (" \t\n\r".includes(text[i])) i++; };
  function value() {
    ws();
    const c = text[i];
    if (c === "{") {
      i++; const o = {}; ws();
      if (text[i] === "}") { i++; return o; }
      for (;;) { ws(); const k = value(); ws(); i++; /* : */ o[k] = value(); ws(); if (text[i++] === "}") return o; }
    }
    if (c === "[") {
      i++; const a = []; ws();
      if (text[i] === "]") { i++; return a; }
      for (;;) { a.push(value()); ws(); if (text[i++] === "]") return a; }
    }
    if (c === '"') {
      let j = i + 1;
      while (text[j] !== '"') j += text[j] === "\\" ? 2 : 1;
      const s = JSON.parse(text.slice(i, j + 1)); i = j + 1; return s;
    }
    for (const [word, v] of [["true", true], ["false", false], ["null", null]]) {
      if (text.startsWith(word, i)) { i += word.length; return v; }
    }
    const m = /^-?\d+(\.\d+)?([eE][+-]?\d+)?/.exec(text.slice(i, i + 40));
    if (!m) throw new Error("bad JSON at " + i);
    i += m[0].length;
    return m[1] || m[2] ? Number(m[0]) : BigInt(m[0]);
  }
  return value();
}

// Compares a decoded omgidl value with the recorder's JSON of the same sample. omgidl gives enums as
// numbers and 64-bit integers as BigInt; the recorder gives enums by IDL name.
function compare(decoded, expected, typeName, defs, path) {
  const def = defs.get(typeName);
  if (!def) return fail(`${path}: no definition of ${typeName}`);
  const fields = def.definitions.filter((f) => !f.isConstant);
  const names = fields.map((f) => f.name).sort().join(",");
  if (names !== Object.keys(expected).sort().join(",")) {
    return fail(`${path}: members ${names} vs ${Object.keys(expected).sort().join(",")}`);
  }
  for (const f of fields) {
    const p = `${path}.${f.name}`;
    if (f.isArray) {
      const got = Array.from(decoded[f.name]), want = expected[f.name];
      if (got.length !== want.length) { fail(`${p}: ${got.length} elements vs ${want.length}`); continue; }
      got.forEach((g, k) => scalar(g, want[k], f, defs, `${p}[${k}]`));
    } else {
      scalar(decoded[f.name], expected[f.name], f, defs, p);
    }
  }
}

function scalar(got, want, field, defs, path) {
  if (field.isComplex) return compare(got, want, field.type, defs, path);
  if (field.enumType) {
    const literal = defs.get(field.enumType).definitions.find((d) => d.name === want);
    if (!literal || literal.value !== got) fail(`${path}: enum ${got} vs ${want}`);
    return;
  }
  let ok;
  if (typeof got === "bigint") ok = typeof want === "bigint" && got === want;
  else if (typeof got === "number") {
    const w = typeof want === "bigint" ? Number(want) : want;
    ok = field.type === "float32" ? Math.fround(w) === got : w === got || (w === null && Number.isNaN(got));
  } else ok = got === want;
  if (!ok) fail(`${path}: ${String(got)} vs ${String(want)}`);
}

function definitionsOf(schema) {
  const defs = new Map();
  for (const d of parseIDL(new TextDecoder().decode(schema.data))) defs.set(d.name, d);
  return defs;
}

// Every record through the streaming reader, CRCs checked.
function streamRead(bytes) {
  const reader = new McapStreamReader({ includeChunks: true, validateCrcs: true });
  reader.append(bytes);
  const counts = {};
  const messages = [];
  for (let r; (r = reader.nextRecord()); ) {
    counts[r.type] = (counts[r.type] || 0) + 1;
    if (r.type === "Message") messages.push(r);
  }
  if (!reader.done()) fail("stream reader: file ends early");
  for (const t of ["Header", "Schema", "Channel", "Chunk", "MessageIndex", "ChunkIndex", "Statistics",
                   "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd", "Footer"]) {
    if (!counts[t]) fail(`stream reader: no ${t} record`);
  }
  return { counts, messages };
}

async function indexedRead(bytes) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const messages = [];
  for await (const m of reader.readMessages()) messages.push(m);
  const metadata = [];
  for await (const m of reader.readMetadata({ name: "run" })) metadata.push(m);
  // Seeking: a window in the middle of the recording gives exactly its messages.
  if (messages.length > 10) {
    const start = messages[Math.floor(messages.length / 3)].logTime;
    const end = messages[Math.floor((2 * messages.length) / 3)].logTime;
    let n = 0;
    for await (const m of reader.readMessages({ startTime: start, endTime: end })) {
      if (m.logTime < start || m.logTime > end) fail("seek: message outside the window");
      n++;
    }
    const want = messages.filter((m) => m.logTime >= start && m.logTime <= end).length;
    if (n !== want) fail(`seek: ${n} messages in the window, ${want} expected`);
  }
  if (reader.statistics.messageCount !== BigInt(messages.length)) fail("statistics: message count");
  if (reader.chunkIndexes.length === 0) fail("no chunk indexes");
  return { reader, messages, metadata };
}

async function main() {
  const [file, expectedFile] = process.argv.slice(2);
  const bytes = new Uint8Array(fs.readFileSync(file));
  const stream = streamRead(bytes);
  const { reader, messages, metadata } = await indexedRead(bytes);
  if (stream.messages.length !== messages.length) fail("stream and indexed readers differ in count");

  const expected = new Map();  // topic -> rows in receive order
  for (const line of fs.readFileSync(expectedFile, "utf8").split("\n")) {
    if (!line) continue;
    const row = parseJsonBig(line);
    if (!expected.has(row.topic)) expected.set(row.topic, []);
    expected.get(row.topic).push(row);
  }
  const byTopic = new Map();
  for (const m of messages) {
    const channel = reader.channelsById.get(m.channelId);
    if (!byTopic.has(channel.topic)) byTopic.set(channel.topic, []);
    byTopic.get(channel.topic).push(m);
  }
  const perTopic = {};
  let decoded = 0;
  for (const topic of new Set([...expected.keys(), ...byTopic.keys()])) {
    const got = byTopic.get(topic) || [], want = expected.get(topic) || [];
    perTopic[topic] = got.length;
    if (got.length !== want.length) { fail(`${topic}: ${got.length} messages in MCAP, ${want.length} in SQLite`); continue; }
    if (got.length === 0) continue;
    const channel = reader.channelsById.get(got[0].channelId);
    const schema = reader.schemasById.get(channel.schemaId);
    if (channel.messageEncoding !== "cdr" || schema.encoding !== "omgidl") fail(`${topic}: encodings`);
    const defs = definitionsOf(schema);
    const decoder = new MessageReader(schema.name, [...defs.values()]);
    got.forEach((m, k) => {
      const row = want[k];
      if (m.logTime !== row.receive_stamp_ns) fail(`${topic}[${k}]: log time ${m.logTime} vs ${row.receive_stamp_ns}`);
      if (m.publishTime !== row.source_stamp_ns) fail(`${topic}[${k}]: publish time`);
      compare(decoder.readMessage(m.data), row.data, schema.name, defs, `${topic}[${k}]`);
      decoded++;
    });
  }
  if (metadata.length === 0) fail("no run metadata");
  for (const m of metadata) {
    for (const key of ["run_id", "software_version", "config_json"]) {
      if (!m.metadata.has(key)) fail(`run metadata without ${key}`);
    }
  }
  finish({ messages: messages.length, decoded, chunks: reader.chunkIndexes.length,
           records: stream.counts, topics: perTopic,
           runs: metadata.map((m) => m.metadata.get("run_id")),
           seeds: metadata.map((m) => m.metadata.get("seed")) });
}

main().catch((e) => { console.error(e.stack || String(e)); process.exit(1); });

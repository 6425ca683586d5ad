// swarm-dashboard's page: one WebSocket (/ws), the server's messages applied to `view`, and a
// render of the arena (canvas), the Gbest chart (SVG) and the tables (DOM) after each message.
// Messages: world, snapshot, frame, drops (see libs/dashboard/include/swarm/dashboard/page_protocol.hpp).
"use strict";

const STATE_COLOURS = {
  ROBOT_IDLE: "#8b949e", ROBOT_WAITING: "#d29922", ROBOT_MOVING: "#58a6ff",
  ROBOT_ARRIVED: "#3fb950", ROBOT_STOPPED: "#f0883e", ROBOT_FAULT: "#f85149",
  ROBOT_SAMPLING: "#a371f7",
};
const view = { world: null, run: {}, robots: [], trails: {}, gbest: [], swarm: null,
               targets: null, plans: null, services: [], clock: null, frames: 0, heat: null,
               belief: null, beliefHeat: null, bus: [], replay: null };
const $ = (id) => document.getElementById(id);

// Text stays text: every string from the bus, a recording or the URL reaches the page as a DOM text
// node (textContent, el(), setCell()); no string is ever parsed as HTML, and the server's
// Content-Security-Policy refuses any script or style the page did not bring itself.
function el(tag, props, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props || {})) {
    if (k === "class") e.className = v;
    else if (k === "style") Object.assign(e.style, v);  // CSSOM, not a style attribute
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : String(c));
  return e;
}
// A cell's parts: strings (text) or [tag, props, ...texts]; rebuilt only when they change.
const cellParts = new WeakMap();
function setCell(tr, i, ...parts) {
  const td = tr.cells[i], key = JSON.stringify(parts);
  if (cellParts.get(td) === key) return;
  cellParts.set(td, key);
  td.replaceChildren(...parts.map((p) => Array.isArray(p) ? el(p[0], p[1], ...p.slice(2)) : String(p)));
}
const text = (v) => (v === undefined || v === null ? "" : String(v));

function robotColour(id) { return `hsl(${(id * 137.508) % 360}, 75%, 62%)`; }
function fmt(v, digits = 1) { return v === undefined || v === null ? "–" : Number(v).toFixed(digits); }
function age(s) { return s < 0 ? "never" : s < 10 ? `${s.toFixed(1)} s` : `${Math.round(s)} s`; }

// ---- messages ------------------------------------------------------------------------------
function applySnapshot(m) {
  view.run = m.run || {};
  view.robots = m.robots || [];
  view.trails = m.trails || {};
  view.gbest = m.gbest || [];
  view.swarm = m.swarm; view.targets = m.targets; view.plans = m.plans;
  view.services = m.services || []; view.clock = m.clock;
  view.belief = m.belief || null; view.beliefHeat = null;
  view.replay = m.replay || null;
}

function applyFrame(m) {
  view.frames++;
  if (m.run_id && m.run_id !== view.run.run_id) view.run = { run_id: m.run_id };
  view.robots = m.robots; view.services = m.services; view.swarm = m.swarm; view.clock = m.clock;
  for (const [id, points] of Object.entries(m.trail_add || {})) {
    const t = view.trails[id] || (view.trails[id] = []);
    t.push(...points);
    if (t.length > 2000) t.splice(0, t.length - 2000);
  }
  if (m.gbest) view.gbest = m.gbest;
  for (const [it, dbm] of m.gbest_add || []) {
    const last = view.gbest[view.gbest.length - 1];
    if (last && last[0] === it) last[1] = dbm;
    else if (!last || it > last[0]) view.gbest.push([it, dbm]);
  }
  if ("targets" in m) view.targets = m.targets;
  if ("plans" in m) view.plans = m.plans;
  if ("belief" in m) { view.belief = m.belief; view.beliefHeat = null; }
  if (m.bus) view.bus = m.bus;
  if ("replay" in m) view.replay = m.replay;
}

function onMessage(event) {
  const m = JSON.parse(event.data);
  if (m.t === "world") { view.world = m.world; view.heat = null; view.beliefHeat = null; }
  else if (m.t === "snapshot") applySnapshot(m);
  else if (m.t === "frame") applyFrame(m);
  else if (m.t === "replay_sent" || m.t === "pong") return;
  else if (m.t === "drops") {
    const d = $("drops");
    d.hidden = false;
    d.textContent = `${m.dropped} update(s) dropped (slow connection): resynchronised`;
    d.dataset.dropped = m.dropped;
  }
  scheduleRender();
}

// The page's token (a dashboard bound beyond loopback wants it) goes on to its WebSocket and to
// the server-counters link.
const pageToken = new URLSearchParams(location.search).get("token");
const tokenQuery = pageToken ? `?token=${encodeURIComponent(pageToken)}` : "";

let socket = null;
function connect() {
  const c = $("connection");
  socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws${tokenQuery}`);
  socket.onopen = () => { c.dataset.state = "open"; c.textContent = "live"; socket.send('{"t":"hello"}'); };
  socket.onmessage = onMessage;
  socket.onclose = () => {
    c.dataset.state = "closed"; c.textContent = "disconnected: showing the last state";
    setTimeout(connect, 1000);
  };
}

// ---- rendering -----------------------------------------------------------------------------
let renderPending = false;
function scheduleRender() {
  if (renderPending) return;
  renderPending = true;
  setTimeout(() => { renderPending = false; render(); }, 0);
}

function render() {
  renderHeader(); renderReplay(); renderSearch(); renderChart(); renderRobots(); renderServices(); renderBus(); renderArena();
  $("frames").textContent = `${view.frames} updates`;
}

function renderHeader() {
  const r = view.run;
  $("run").textContent = r.run_id ? `run ${r.run_id}` + (r.seed !== undefined ? ` · seed ${r.seed}` : "") +
    (r.software_version ? ` · v${r.software_version}` : "") + (r.host ? ` · ${r.host}` : "") : "no run yet";
  const t = $("termination"), s = view.swarm;
  if (s && s.termination && s.termination !== "TERMINATION_RUNNING") {
    t.hidden = false;
    t.dataset.reason = s.termination;
    t.textContent = `${s.termination.replace("TERMINATION_", "").replace("_", " ").toLowerCase()}` +
      (s.termination_detail ? `: ${s.termination_detail}` : "");
  } else t.hidden = true;
}

function renderSearch() {
  const s = view.swarm;
  if (!s) return;
  const g = $("gbest");
  g.textContent = `${fmt(s.gbest_dbm, 2)} dBm`;
  g.dataset.dbm = s.gbest_dbm;
  $("gbest-at").textContent = `at (${s.gbest[0]}, ${s.gbest[1]}) mm`;
  $("iteration").textContent = s.iteration;
  $("stall").textContent = s.stall;
  $("variant").textContent = `${s.variant} · ${s.topology} topology`;
  $("parameters").textContent = typeof s.parameters === "string" ? s.parameters : JSON.stringify(s.parameters);
  $("strongest").textContent = s.strongest
    ? `${fmt(s.strongest.dbm, 2)} dBm by robot ${s.strongest.robot_id} at (${s.strongest.at[0]}, ${s.strongest.at[1]}) mm, iteration ${s.strongest.iteration}` : "–";
  // With simulated sensing the world's field is the truth: what it says where the search believes
  // the source is (the best reading, Gbest, is one lucky reading when readings are noisy).
  const truth = view.belief && view.belief.truth;
  $("truth").textContent = truth ? `${fmt(truth.field_dbm, 2)} dBm at (${view.belief.estimate[0]}, ` +
    `${view.belief.estimate[1]}) mm · ${truth.reachable ? "strongest reachable" : "max"} ` +
    `${fmt(truth.max_dbm, 2)} dBm, ${truth.error_mm} mm away` : "–";
  $("truth").hidden = $("truth").previousElementSibling.hidden = !truth;
  const w = view.world;
  $("field").textContent = w && w.field ? `${w.field.describe} · max ${fmt(w.field.max_dbm, 1)} dBm` : (w && w.error) || "–";
  $("clock").textContent = view.clock ? `sim ${fmt(view.clock.sim_time_s, 1)} s` +
    (view.clock.time_scale ? ` · ×${fmt(view.clock.time_scale, 1)}` : " · as fast as possible") : "";
  // The clock is read only with a Foxglove client connected (it is the busiest topic).
  $("clock").hidden = $("clock").previousElementSibling.hidden = !view.clock;
}

function svgEl(tag, attrs, content) {
  const e = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (content !== undefined) e.textContent = content;
  return e;
}

function renderChart() {
  const svg = $("gbest-chart"), pts = view.gbest.filter((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]));
  if (pts.length === 0) { svg.replaceChildren(); return; }
  const W = 400, H = 180, L = 38, B = 18, T = 8;
  const x0 = pts[0][0], x1 = Math.max(pts[pts.length - 1][0], x0 + 1);
  let y0 = Math.min(...pts.map((p) => p[1])), y1 = Math.max(...pts.map((p) => p[1]));
  if (y1 - y0 < 1) { y0 -= 0.5; y1 += 0.5; }
  const sx = (x) => L + (x - x0) / (x1 - x0) * (W - L - 6);
  const sy = (y) => T + (y1 - y) / (y1 - y0) * (H - T - B);
  let d = "";
  pts.forEach((p, i) => {  // a step line: Gbest holds until it improves
    d += i === 0 ? `M${sx(p[0])},${sy(p[1])}` : `H${sx(p[0])}V${sy(p[1])}`;
  });
  svg.replaceChildren(
    svgEl("line", { class: "axis", x1: L, y1: H - B, x2: W, y2: H - B }),
    svgEl("line", { class: "axis", x1: L, y1: T, x2: L, y2: H - B }),
    svgEl("text", { x: 2, y: T + 10 }, fmt(y1, 1)), svgEl("text", { x: 2, y: H - B }, fmt(y0, 1)),
    svgEl("text", { x: L, y: H - 3 }, String(x0)), svgEl("text", { x: W - 30, y: H - 3 }, `it ${x1}`),
    svgEl("path", { class: "line", d }));
}

// Rows keyed by id, updated in place: the DOM stays small and tests can read data-* attributes.
function rowFor(tbody, key, cells, cls) {
  let tr = tbody.querySelector(`tr[data-key="${CSS.escape(String(key))}"]`);
  if (!tr) {
    tr = document.createElement("tr");
    tr.className = cls;
    tr.dataset.key = key;
    for (const c of cells) { const td = document.createElement("td"); td.className = c; tr.appendChild(td); }
    tbody.appendChild(tr);
  }
  return tr;
}

function renderRobots() {
  const tbody = $("robots").tBodies[0];
  const seen = new Set();
  for (const r of view.robots) {
    seen.add(String(r.id));
    const tr = rowFor(tbody, r.id, ["id", "state", "backend", "age", "rssi", "dist", "lost", "detail"], "robot");
    tr.dataset.robot = r.id; tr.dataset.state = r.state; tr.dataset.stale = r.stale; tr.dataset.lost = r.lost;
    const state = text(r.state), quality = text(r.quality);
    setCell(tr, 0, ["span", { class: "swatch", style: { background: robotColour(Number(r.id)) } }], text(r.id));
    setCell(tr, 1, ["span", { class: "pill", style: { background: STATE_COLOURS[state] || "#888" } },
                    state.replace("ROBOT_", "").toLowerCase()]);
    setCell(tr, 2, text(r.backend) || "–");
    setCell(tr, 3, age(r.pose_age_s) + (quality && quality !== "POSE_OK" ? ` (${quality.replace("POSE_", "").toLowerCase()})` : ""));
    setCell(tr, 4, r.rssi_dbm !== undefined ? `${fmt(r.rssi_dbm, 2)} dBm` : "–");
    setCell(tr, 5, `${fmt(r.distance_mm / 1000, 2)} m`);
    setCell(tr, 6, r.lost ? `lost at ${r.lost_at}` : "no");
    setCell(tr, 7, text(r.detail));
  }
  for (const tr of [...tbody.rows]) if (!seen.has(tr.dataset.key)) tr.remove();
}

function renderServices() {
  const tbody = $("services").tBodies[0];
  const seen = new Set();
  for (const s of view.services) {
    seen.add(s.name);
    const tr = rowFor(tbody, s.name, ["name", "level", "msg", "in", "out", "rej", "rate", "age"], "service");
    tr.dataset.service = s.name; tr.dataset.level = s.level; tr.dataset.stale = s.stale;
    const level = /^HEALTH_[A-Z]+$/.test(text(s.level)) ? s.level : "HEALTH_UNKNOWN";
    setCell(tr, 0, text(s.name), ...(s.backend ? [" ", ["small", null, `(${text(s.backend)})`]] : []));
    setCell(tr, 1, ["span", { class: `pill l-${level}` }, level.replace("HEALTH_", "").toLowerCase()]);
    setCell(tr, 2, text(s.message));
    setCell(tr, 3, s.in); setCell(tr, 4, s.out); setCell(tr, 5, s.rejected);
    setCell(tr, 6, `${fmt(s.rate_hz, 1)} Hz`);
    setCell(tr, 7, `${age(s.age_s)} ago`);
  }
  for (const tr of [...tbody.rows]) if (!seen.has(tr.dataset.key)) tr.remove();
}

// Samples lost on the way to this dashboard (writers' sequence gaps), per topic and writer. Topics
// read "newest" are read best effort on purpose: losses there cost the page nothing.
function renderBus() {
  const tbody = $("bus").tBodies[0], seen = new Set();
  let lost = 0;
  for (const t of view.bus) {
    lost += t.lost;
    seen.add(t.topic);
    const writers = t.writers.map((w) => `${w.guid.slice(-11)}: ${w.lost}`).join(", ");
    const tr = rowFor(tbody, t.topic, ["name", "read", "received", "lost", "writers"], "bus");
    tr.dataset.lost = t.lost;
    setCell(tr, 0, t.topic); setCell(tr, 1, t.read); setCell(tr, 2, String(t.received));
    setCell(tr, 3, String(t.lost)); setCell(tr, 4, writers || "–");
  }
  for (const tr of [...tbody.rows]) if (!seen.has(tr.dataset.key)) tr.remove();
  const badge = $("lost");
  badge.hidden = lost === 0;
  badge.textContent = `${lost} sample(s) lost on the bus`;
  badge.dataset.lost = lost;
}

// A replay on the bus (swarm-recorder replay) shows its bar: where it is, and buttons that send
// it commands through the dashboard (rt/swarm/replay/command).
function renderReplay() {
  const r = view.replay, bar = $("replay");
  bar.hidden = !r;
  if (!r) return;
  const state = r.finished ? "at the end" : r.paused ? "paused" : "playing";
  const rate = r.rate === 0 ? "no waiting" : `${r.rate}×`;
  $("replay-status").textContent =
    `${state} · iteration ${r.iteration}/${r.iterations} · ${rate} · ${r.time_base} time ` +
    `${fmt(r.media_s, 1)} of ${fmt(r.length_s, 1)} s · message ${r.position}/${r.messages}`;
  bar.dataset.paused = r.paused; bar.dataset.iteration = r.iteration;
  bar.dataset.rate = r.rate; bar.dataset.timeBase = r.time_base;
  if (document.activeElement !== $("replay-rate")) $("replay-rate").value = String(r.rate);
  if (document.activeElement !== $("replay-base")) $("replay-base").value = r.time_base === "source" ? "1" : "0";
}
function sendReplay(command, value = 0) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify({ t: "replay", command, value }));
}
$("replay-toggle").addEventListener("click", () => sendReplay("toggle"));
$("replay-prev").addEventListener("click", () => sendReplay("step", -1));
$("replay-next").addEventListener("click", () => sendReplay("step", 1));
$("replay-rate").addEventListener("change", (e) => sendReplay("rate", Number(e.target.value)));
$("replay-base").addEventListener("change", (e) => sendReplay("time_base", Number(e.target.value)));
$("replay-go").addEventListener("click", () => {
  const k = Number($("replay-seek").value);
  if (Number.isInteger(k) && k >= 0) sendReplay("seek", k);
});

// ---- arena ---------------------------------------------------------------------------------
function heatColour(t) {  // dark blue -> teal -> yellow -> white-hot, for dBm low -> high
  const stops = [[13, 8, 55], [33, 86, 142], [34, 168, 132], [189, 223, 38], [253, 231, 37], [255, 250, 220]];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1), i = Math.min(Math.floor(x), stops.length - 2), f = x - i;
  return stops[i].map((c, k) => Math.round(c + (stops[i + 1][k] - c) * f));
}

// A grid of values (row 0 at the bottom, y up) as a small canvas the arena scales up; `dim`
// (optional, per cell) darkens cells, e.g. the ones the surrogate passed over.
function gridCanvas(cols, rows, values, lo, hi, dim) {
  const c = document.createElement("canvas");
  c.width = cols; c.height = rows;
  const ctx = c.getContext("2d"), img = ctx.createImageData(cols, rows);
  const span = Math.max(hi - lo, 1e-6);
  for (let r = 0; r < rows; r++) {
    for (let col = 0; col < cols; col++) {
      const i = r * cols + col, rgb = heatColour((values[i] - lo) / span);
      const o = ((rows - 1 - r) * cols + col) * 4;
      const k = dim && !dim[i] ? 0.45 : 1;
      img.data[o] = rgb[0] * k; img.data[o + 1] = rgb[1] * k; img.data[o + 2] = rgb[2] * k; img.data[o + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  return c;
}
function heatmapCanvas(field) {
  return gridCanvas(field.cols, field.rows, field.dbm, field.min_dbm, field.max_dbm, null);
}

const selectedLayer = () => (document.querySelector('input[name="layer"]:checked') || {}).value || "truth";
// The belief's mean on the truth's colour scale (so the two compare at a glance), its standard
// deviation from 0 to its largest; cells the surrogate did not weigh as candidates are darker.
function beliefCanvas(layer) {
  const g = view.belief && view.belief.grid;
  if (!g) return null;
  if (view.beliefHeat && view.beliefHeat.layer === layer) return view.beliefHeat.canvas;
  const values = layer === "sd" ? g.sd_db : g.mean_dbm;
  let lo = Infinity, hi = -Infinity;
  for (const v of values) { if (v < lo) lo = v; if (v > hi) hi = v; }
  if (layer === "sd") lo = 0;
  else if (view.world && view.world.field) { lo = view.world.field.min_dbm; hi = view.world.field.max_dbm; }
  const canvas = gridCanvas(g.cols, g.rows, values, lo, hi, layer === "mean" ? g.weighed : null);
  view.beliefHeat = { layer, canvas, lo, hi };
  return canvas;
}

function drawBackground(ctx, X, Y, scale) {
  const w = view.world, layer = selectedLayer();
  ctx.imageSmoothingEnabled = true;
  ctx.globalAlpha = 0.85;
  let note = "";
  $("arena").dataset.drawn = "";
  if (layer === "truth") {
    if (w && w.field) {
      $("arena").dataset.drawn = "truth";
      if (!view.heat) view.heat = heatmapCanvas(w.field);
      const f = w.field;
      ctx.drawImage(view.heat, X(f.min_x), Y(f.min_y + f.rows * f.step_mm), f.cols * f.step_mm * scale, f.rows * f.step_mm * scale);
      note = `field ${fmt(f.min_dbm, 0)} … ${fmt(f.max_dbm, 0)} dBm`;
    }
  } else if (beliefCanvas(layer)) {
    const g = view.belief.grid, h = view.beliefHeat;
    // Cells are centred on the model's nodes.
    const x0 = g.origin[0] - g.cell[0] / 2, y1 = g.origin[1] + (g.rows - 0.5) * g.cell[1];
    ctx.drawImage(h.canvas, X(x0), Y(y1), g.cols * g.cell[0] * scale, g.rows * g.cell[1] * scale);
    $("arena").dataset.drawn = `${layer} ${g.cols}x${g.rows}`;
    note = layer === "sd"
      ? `belief uncertainty 0 … ${fmt(h.hi, 1)} dB (sd), iteration ${view.belief.iteration}, ${view.belief.samples} readings`
      : `belief mean ${fmt(h.lo, 0)} … ${fmt(h.hi, 0)} dBm (darker: not weighed), iteration ${view.belief.iteration}`;
  } else {
    note = view.belief ? `no model to show: ${view.belief.variant} keeps pbests and Gbest only` : "no belief yet";
  }
  ctx.globalAlpha = 1;
  $("arena-note").textContent = note;
}

function extent() {
  const w = view.world;
  if (w && w.arena) return w.arena;
  const xs = view.robots.filter((r) => r.x !== undefined);
  if (xs.length === 0) return { min_x: 0, min_y: 0, max_x: 5000, max_y: 5000 };
  const e = { min_x: Math.min(...xs.map((r) => r.x)) - 500, max_x: Math.max(...xs.map((r) => r.x)) + 500,
              min_y: Math.min(...xs.map((r) => r.y)) - 500, max_y: Math.max(...xs.map((r) => r.y)) + 500 };
  return e;
}

function renderArena() {
  const canvas = $("arena"), ctx = canvas.getContext("2d");
  const size = canvas.width, pad = 16, e = extent();
  const scale = (size - 2 * pad) / Math.max(e.max_x - e.min_x, e.max_y - e.min_y);
  const X = (x) => pad + (x - e.min_x) * scale, Y = (y) => size - pad - (y - e.min_y) * scale;
  ctx.clearRect(0, 0, size, size);
  const w = view.world, radius = (w && w.robot_radius_mm) || 80;
  drawBackground(ctx, X, Y, scale);
  ctx.strokeStyle = "#3a4652"; ctx.lineWidth = 1.5;
  ctx.strokeRect(X(e.min_x), Y(e.max_y), (e.max_x - e.min_x) * scale, (e.max_y - e.min_y) * scale);
  drawObstacles(ctx, X, Y, scale, radius);
  drawTrails(ctx, X, Y);
  drawPlans(ctx, X, Y);
  drawBelief(ctx, X, Y);
  drawMarkers(ctx, X, Y);
  drawRobots(ctx, X, Y, Math.max(radius * scale, 5));
}

// Each particle's pbest (a square in its colour), the surrogate's choice per robot (a ring, dashed
// while exploring) and where the belief puts the source (a green ring with a cross).
function drawBelief(ctx, X, Y) {
  const b = view.belief;
  if (!b) return;
  ctx.lineWidth = 2;
  for (const p of b.pbests) {
    if (p.at[0] === null || p.at[1] === null) continue;
    ctx.strokeStyle = robotColour(p.id); ctx.globalAlpha = p.alive ? 0.9 : 0.4;
    ctx.strokeRect(X(p.at[0]) - 4, Y(p.at[1]) - 4, 8, 8);
  }
  for (const c of b.choices) {
    ctx.strokeStyle = robotColour(c.id); ctx.globalAlpha = 0.9;
    ctx.setLineDash(c.refining ? [] : [3, 3]);
    ctx.beginPath(); ctx.arc(X(c.goal[0]), Y(c.goal[1]), 7, 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.setLineDash([]); ctx.globalAlpha = 1;
  const x = X(b.estimate[0]), y = Y(b.estimate[1]);
  ctx.strokeStyle = "#7ee787"; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.arc(x, y, 10, 0, 2 * Math.PI); ctx.stroke();
  ctx.beginPath(); ctx.moveTo(x - 14, y); ctx.lineTo(x + 14, y); ctx.moveTo(x, y - 14); ctx.lineTo(x, y + 14); ctx.stroke();
}

function polygonPath(ctx, points, X, Y) {
  ctx.beginPath();
  points.forEach((p, i) => (i === 0 ? ctx.moveTo(X(p[0]), Y(p[1])) : ctx.lineTo(X(p[0]), Y(p[1]))));
  ctx.closePath();
}

// The expansion by R is the obstacle's outline stroked 2R wide with round joins: its outer half
// is exactly the Minkowski sum of the polygon with a disc of radius R.
// A floor map's cells (boxes in mm): where robot centres stay out, then the walls and furniture.
function drawFloor(ctx, X, Y) {
  const f = view.world && view.world.floor;
  if (!f) return;
  const fill = (boxes, style) => {
    ctx.fillStyle = style;
    // Whole pixels: fractional edges leave hairline gaps between the rows of cells.
    for (const b of boxes) {
      const x = Math.floor(X(b[0])), y = Math.floor(Y(b[3]));
      ctx.fillRect(x, y, Math.ceil(X(b[2])) - x, Math.ceil(Y(b[1])) - y);
    }
  };
  fill(f.kept_out, "rgba(240,136,62,0.28)");
  fill(f.obstacle, "#30363d");
}

function drawObstacles(ctx, X, Y, scale, radius) {
  const w = view.world;
  drawFloor(ctx, X, Y);
  if (!w || !w.obstacles) return;
  for (const o of w.obstacles) {
    polygonPath(ctx, o.points, X, Y);
    ctx.lineJoin = "round"; ctx.lineWidth = 2 * radius * scale; ctx.strokeStyle = "rgba(240,136,62,0.28)"; ctx.stroke();
    ctx.fillStyle = "#30363d"; ctx.fill();
    ctx.lineWidth = 1.5; ctx.strokeStyle = "#f0883e"; ctx.stroke();
  }
}

function drawTrails(ctx, X, Y) {
  ctx.lineWidth = 2; ctx.lineJoin = "round";
  for (const [id, t] of Object.entries(view.trails)) {
    if (t.length < 2) continue;
    ctx.strokeStyle = robotColour(Number(id)); ctx.globalAlpha = 0.7;
    ctx.beginPath();
    t.forEach((p, i) => (i === 0 ? ctx.moveTo(X(p[0]), Y(p[1])) : ctx.lineTo(X(p[0]), Y(p[1]))));
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

function drawPlans(ctx, X, Y) {
  const byId = new Map(view.robots.map((r) => [r.id, r]));
  if (view.plans) {
    ctx.setLineDash([6, 5]); ctx.lineWidth = 1.5;
    for (const p of view.plans.plans) {
      const r = byId.get(p.id);
      ctx.strokeStyle = robotColour(p.id);
      ctx.beginPath();
      if (r && r.x !== undefined) ctx.moveTo(X(r.x), Y(r.y));
      for (const q of p.path) ctx.lineTo(X(q[0]), Y(q[1]));
      ctx.lineTo(X(p.goal[0]), Y(p.goal[1]));
      ctx.stroke();
    }
    ctx.setLineDash([]);
  }
  if (view.targets) {
    for (const t of view.targets.targets) {
      ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 1.5; ctx.globalAlpha = 0.85;
      ctx.beginPath(); ctx.arc(X(t.at[0]), Y(t.at[1]), 6, 0, 2 * Math.PI); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(X(t.at[0]) - 9, Y(t.at[1])); ctx.lineTo(X(t.at[0]) + 9, Y(t.at[1]));
      ctx.moveTo(X(t.at[0]), Y(t.at[1]) - 9); ctx.lineTo(X(t.at[0]), Y(t.at[1]) + 9); ctx.stroke();
      ctx.globalAlpha = 1;
    }
  }
}

function star(ctx, x, y, r) {
  ctx.beginPath();
  for (let i = 0; i < 10; i++) {
    const a = -Math.PI / 2 + i * Math.PI / 5, rr = i % 2 ? r * 0.45 : r;
    ctx.lineTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
  }
  ctx.closePath();
}

function drawMarkers(ctx, X, Y) {
  const s = view.swarm;
  if (!s) return;
  if (s.strongest) {
    const x = X(s.strongest.at[0]), y = Y(s.strongest.at[1]);
    ctx.fillStyle = "#ffd33d"; ctx.strokeStyle = "#0b0f14"; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(x, y - 9); ctx.lineTo(x + 9, y); ctx.lineTo(x, y + 9); ctx.lineTo(x - 9, y); ctx.closePath();
    ctx.fill(); ctx.stroke();
  }
  star(ctx, X(s.gbest[0]), Y(s.gbest[1]), 13);
  ctx.fillStyle = "#ff7bf2"; ctx.strokeStyle = "#0b0f14"; ctx.lineWidth = 1.5; ctx.fill(); ctx.stroke();
}

function drawRobots(ctx, X, Y, r) {
  ctx.font = "bold 12px DejaVu Sans, sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "middle";
  for (const robot of view.robots) {
    if (robot.x === undefined) continue;
    const x = X(robot.x), y = Y(robot.y);
    ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fillStyle = robot.lost ? "#21262d" : STATE_COLOURS[robot.state] || "#888"; ctx.fill();
    ctx.lineWidth = 3; ctx.strokeStyle = robotColour(robot.id); ctx.stroke();
    if (robot.stale) { ctx.setLineDash([3, 3]); ctx.strokeStyle = "#f85149"; ctx.lineWidth = 2; ctx.stroke(); ctx.setLineDash([]); }
    ctx.beginPath(); ctx.moveTo(x, y);  // heading: screen y points down
    ctx.lineTo(x + Math.cos(robot.heading) * r * 1.6, y - Math.sin(robot.heading) * r * 1.6);
    ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 2.5; ctx.stroke();
    ctx.fillStyle = "#0b0f14"; ctx.fillText(String(robot.id), x, y + 0.5);
    if (robot.lost) { ctx.fillStyle = "#f85149"; ctx.fillText("lost", x, y + r + 10); }
  }
}

document.querySelector('footer a[href="stats"]').href = `stats${tokenQuery}`;
// ?layer=truth|mean|sd picks the background on load (a link to the belief, or a test's look).
const askedLayer = new URLSearchParams(location.search).get("layer");
for (const input of document.querySelectorAll('input[name="layer"]')) {
  if (input.value === askedLayer) input.checked = true;
  input.addEventListener("change", () => scheduleRender());
}
connect();
render();

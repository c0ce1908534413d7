// robogen rt dashboard: live plots on canvases and the run's controls over one WebSocket.
// Every control is sent as a JSON message and validated by the server; refusals come back as
// {"type": "error", "refused": true} and are shown under Messages.
"use strict";

const token = new URLSearchParams(location.search).get("token");
const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
const state = {
  config: null, rows: [], nq: 0, windowS: 5, dirty: false, draws: 0, drawMs: 0, refreshHz: 0,
  samples: 0, lastT: 0, running: false, record: false, payload: false, saturation: true, saved: null,
  arm: null, armTip: null, armDraws: 0, view: { azimuth: -0.6, elevation: 0.35 }, armReach: 0,
};
window.rtState = state; // read by the browser tests

const $ = (id) => document.getElementById(id);
let socket = null;

function send(message) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
}

function message(text, error) {
  const li = document.createElement("li");
  li.textContent = text;
  if (error) li.className = "error";
  $("messages").prepend(li);
  while ($("messages").children.length > 20) $("messages").lastChild.remove();
}

function button(label, onClick) {
  const b = document.createElement("button");
  b.textContent = label;
  b.addEventListener("click", onClick);
  return b;
}

function buildControls(config) {
  const gains = config.controls.filter((c) => c.group === "gains");
  const table = $("gains");
  table.innerHTML = "";
  for (const c of gains) {
    const row = table.insertRow();
    row.insertCell().textContent = c.name;
    const input = document.createElement("input");
    input.id = "ctl-" + c.name;
    input.size = 10;
    input.value = String(Number(c.value.toPrecision(6)));
    input.title = `${c.description} (${c.unit}), ${c.low} to ${c.high}`;
    row.insertCell().appendChild(input);
    row.insertCell().textContent = c.unit;
    const apply = button("Apply", () => send({ cmd: "set", name: c.name, value: input.value }));
    apply.id = "apply-" + c.name;
    row.insertCell().appendChild(apply);
  }
  const payload = config.controls.find((c) => c.name === "payload");
  const group = $("payload-group");
  group.innerHTML = "";
  if (payload) {
    const mass = document.createElement("input");
    mass.id = "ctl-payload";
    mass.size = 6;
    mass.value = "0.5";
    group.append("mass ", mass, " kg ");
    const set = button("Set mass", () => send({ cmd: "set", name: "payload", value: mass.value }));
    set.id = "apply-payload";
    const toggle = button("Payload on/off", () => send({ cmd: "payload", on: !state.payload }));
    toggle.id = "payload";
    group.append(set, " ", toggle);
  } else {
    group.textContent = "this robot's last link cannot take a payload";
  }
  const perturbations = $("perturbations");
  perturbations.innerHTML = "";
  for (const c of config.controls.filter((x) => x.group === "perturbations")) {
    const div = document.createElement("div");
    const input = document.createElement("input");
    input.id = "ctl-" + c.name;
    input.size = 8;
    input.value = String(c.value);
    div.append(`${c.name} (${c.description}) `, input, ` ${c.unit} `,
      button("Apply", () => send({ cmd: "set", name: c.name, value: input.value })));
    perturbations.appendChild(div);
  }
  const joints = $("pulse-joint");
  joints.innerHTML = "";
  for (let i = 1; i <= config.nq; ++i) {
    const o = document.createElement("option");
    o.value = String(i);
    o.textContent = String(i);
    joints.appendChild(o);
  }
  $("saturation").disabled = !config.saturation;
  $("saturation-note").textContent = config.saturation ? "" : "the scenario's controller has no saturation";
  ["x", "y", "z"].forEach((a, k) => { $("goal-" + a).value = String(config.goal_point[k]); });
  $("goal-duration").value = String(config.goal_duration);
  $("goal").disabled = !config.goal;
  $("trajectory-note").textContent = config.goal
    ? "a new motion from the present reference to the tool point (m), at the next sample"
    : "this trajectory takes no goal: it stays the scenario's";
}

function setState(text) {
  const el = $("state");
  el.textContent = text;
  el.className = "state " + text;
}

function onRecord(r) {
  switch (r.type) {
    case "config":
      state.config = r;
      state.nq = r.nq;
      $("title").textContent = `robogen rt: ${r.title} (${r.scenario}, ${r.robot}, ${r.controller})`;
      $("scheduler").textContent = r.scheduler;
      buildControls(r);
      setState(r.saved ? "saved" : r.running ? "running" : "ready");
      break;
    case "samples":
      for (const row of r.rows) state.rows.push(row);
      state.samples += r.rows.length;
      state.lastT = r.rows[r.rows.length - 1][0];
      if (r.arm) state.arm = r.arm;
      trim();
      state.dirty = true;
      break;
    case "ack": {
      const li = document.createElement("li");
      li.textContent = `t = ${r.t.toFixed(3)} s  ${r.name} = ${r.value}`;
      $("events").prepend(li);
      if (r.name === "start") { state.running = true; setState("running"); }
      if (r.name === "stop") { state.running = false; setState("paused"); }
      if (r.name === "record") { state.record = r.value !== 0; $("record").classList.toggle("on", state.record); }
      if (r.name === "payload_on") { state.payload = r.value !== 0; $("payload").classList.toggle("on", state.payload); }
      if (r.name === "saturation") state.saturation = r.value !== 0;
      message(`applied ${r.name} = ${r.value} at t = ${r.t.toFixed(3)} s`, false);
      break;
    }
    case "error":
      message(r.message, true);
      break;
    case "stat":
    case "stats":
      $("lat-p99").textContent = r.latency_p99_us.toFixed(1);
      $("lat-max").textContent = r.latency_max_us.toFixed(1);
      $("overruns").textContent = String(r.overruns);
      $("turn-mean").textContent = r.turnaround_mean_us.toFixed(1);
      $("turn-max").textContent = r.turnaround_max_us.toFixed(1);
      $("ctrl-mean").textContent = r.ctrl_mean_us.toFixed(1);
      break;
    case "end":
      state.running = false;
      setState("ended");
      break;
    case "saved":
      state.saved = r.out;
      setState("saved");
      message(`recorded ${r.rows} rows to ${r.out}`, false);
      break;
  }
}

function trim() {
  const keep = state.lastT - 35; // the longest window and a margin
  let k = 0;
  while (k < state.rows.length && state.rows[k][0] < keep) ++k;
  if (k > 0) state.rows.splice(0, k);
}

// one plot: series of (value of a row, colour, dashed) over [t_end - window, t_end]
function drawPlot(canvas, series) {
  const ctx = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, left = 56, bottom = 18;
  ctx.clearRect(0, 0, w, h);
  const rows = state.rows;
  const t1 = Math.max(state.lastT, state.windowS), t0 = t1 - state.windowS;
  let first = 0;
  while (first < rows.length && rows[first][0] < t0) ++first;
  let lo = Infinity, hi = -Infinity;
  for (let k = first; k < rows.length; ++k) {
    for (const s of series) {
      const v = s.value(rows[k]);
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (!isFinite(lo)) { lo = -1; hi = 1; }
  if (hi - lo < 1e-9) { hi += 1e-3; lo -= 1e-3; }
  const pad = 0.08 * (hi - lo);
  lo -= pad; hi += pad;
  const x = (t) => left + (w - left - 6) * (t - t0) / state.windowS;
  const y = (v) => (h - bottom) - (h - bottom - 6) * (v - lo) / (hi - lo);
  ctx.strokeStyle = "#ddd";
  ctx.fillStyle = "#555";
  ctx.font = "10px sans-serif";
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  for (let k = 0; k <= 4; ++k) {
    const v = lo + (hi - lo) * k / 4;
    ctx.beginPath(); ctx.moveTo(left, y(v)); ctx.lineTo(w, y(v)); ctx.stroke();
    ctx.fillText(v.toPrecision(3), 2, y(v) + 3);
  }
  for (let k = 0; k <= 5; ++k) {
    const t = t0 + state.windowS * k / 5;
    ctx.fillText(t.toFixed(2), x(t) - 10, h - 4);
  }
  for (const s of series) {
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 1; // a hairline: Skia draws it without stroking an outline (2.3x the redraws on a loaded CPU)
    ctx.setLineDash(s.dashed ? [5, 3] : []);
    ctx.beginPath();
    for (let k = first; k < rows.length; ++k) {
      const px = x(rows[k][0]), py = y(s.value(rows[k]));
      if (k === first) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    }
    ctx.stroke();
  }
  ctx.setLineDash([]);
  for (let i = 0; i < state.nq; ++i) {
    ctx.fillStyle = COLORS[i % COLORS.length];
    ctx.fillText("joint " + (i + 1), w - 60 * (state.nq - i), 12);
  }
}

// the 3-D view: the frame origins (server side, from the model's frames) projected orthographically,
// the view turned by an azimuth about the base's z axis and an elevation above its xy plane
function project(p) {
  const { azimuth: a, elevation: e } = state.view;
  const x = Math.cos(a) * p[0] - Math.sin(a) * p[1];
  const y = Math.sin(a) * p[0] + Math.cos(a) * p[1];
  return [x, Math.cos(e) * p[2] - Math.sin(e) * y]; // screen right, screen up (m)
}

function drawArm() {
  const canvas = $("arm"), arm = state.arm;
  if (!canvas || !arm) return;
  const ctx = canvas.getContext("2d"), w = canvas.width, h = canvas.height;
  ctx.clearRect(0, 0, w, h);
  for (const p of arm.points) state.armReach = Math.max(state.armReach, Math.hypot(p[0], p[1], p[2]));
  const scale = 0.5 * Math.min(w, h) / Math.max(state.armReach, 1e-6);
  const px = (p) => { const [x, y] = project(p); return [w / 2 + scale * x, 0.62 * h - scale * y]; };
  const axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], names = ["x", "y", "z"];
  ctx.lineWidth = 1;
  ctx.font = "10px sans-serif";
  const o = px([0, 0, 0]);
  axes.forEach((u, k) => {
    const e = px(u.map((c) => 0.25 * state.armReach * c));
    ctx.strokeStyle = ["#d62728", "#2ca02c", "#1f77b4"][k];
    ctx.beginPath(); ctx.moveTo(o[0], o[1]); ctx.lineTo(e[0], e[1]); ctx.stroke();
    ctx.fillStyle = ctx.strokeStyle;
    ctx.fillText(names[k], e[0] + 2, e[1] - 2);
  });
  ctx.strokeStyle = "#333";
  ctx.lineWidth = 4;
  ctx.beginPath();
  arm.points.forEach((p, k) => { const [x, y] = px(p); if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y); });
  ctx.stroke();
  ctx.fillStyle = "#1f3a5f";
  for (const p of arm.points) { const [x, y] = px(p); ctx.beginPath(); ctx.arc(x, y, 4, 0, 2 * Math.PI); ctx.fill(); }
  const tip = arm.points[arm.points.length - 1];
  ctx.fillStyle = "#555";
  ctx.fillText(`t = ${arm.t.toFixed(3)} s  tool (${tip.map((c) => c.toFixed(3)).join(", ")}) m`, 6, h - 6);
  state.armTip = tip.slice(); // the tool point just drawn, and the q it belongs to (the browser test)
  state.armQ = arm.q.slice();
  ++state.armDraws;
}

function draw() {
  drawArm();
  const n = state.nq;
  if (n === 0) return;
  const qd = (i) => (r) => r[1 + i], q = (i) => (r) => r[1 + n + i];
  const series = { q: [], e: [], u: [], i: [] };
  for (let i = 0; i < n; ++i) {
    const color = COLORS[i % COLORS.length];
    series.q.push({ value: q(i), color }, { value: qd(i), color, dashed: true });
    series.e.push({ value: (r) => r[1 + i] - r[1 + n + i], color });
    series.u.push({ value: (r) => r[1 + 2 * n + i], color });
    series.i.push({ value: (r) => r[1 + 3 * n + i], color });
  }
  drawPlot($("plot-q"), series.q);
  drawPlot($("plot-e"), series.e);
  drawPlot($("plot-u"), series.u);
  drawPlot($("plot-i"), series.i);
  $("sim-t").textContent = state.lastT.toFixed(3);
}

// redraw when new samples came (at most once a frame); the refresh rate is the redraws per second
let rateStart = performance.now(), rateDraws = 0;
function frame(now) {
  if (state.dirty) {
    state.dirty = false;
    const begin = performance.now();
    draw();
    state.drawMs += performance.now() - begin;
    ++state.draws;
    ++rateDraws;
  }
  if (now - rateStart >= 1000) {
    state.refreshHz = rateDraws * 1000 / (now - rateStart);
    if (state.running || rateDraws > 0) $("refresh").textContent = state.refreshHz.toFixed(0);
    rateStart = now;
    rateDraws = 0;
  }
  requestAnimationFrame(frame);
}

function connect() {
  const url = new URL("ws", location.href);
  url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
  if (token) url.searchParams.set("token", token);
  socket = new WebSocket(url);
  socket.onmessage = (event) => onRecord(JSON.parse(event.data));
  socket.onclose = () => { if (!state.saved) setState("disconnected"); };
}

$("start").addEventListener("click", () => send({ cmd: "start" }));
$("stop").addEventListener("click", () => send({ cmd: "stop" }));
$("finish").addEventListener("click", () => send({ cmd: "finish" }));
$("record").addEventListener("click", () => send({ cmd: "record", on: !state.record }));
$("saturation").addEventListener("click", () => send({ cmd: "saturation", on: !state.saturation }));
$("pulse").addEventListener("click", () => send({
  cmd: "pulse", joint: $("pulse-joint").value, torque: $("pulse-torque").value,
  duration: $("pulse-duration").value,
}));
$("goal").addEventListener("click", () => send({
  cmd: "goal", x: $("goal-x").value, y: $("goal-y").value, z: $("goal-z").value,
  duration: $("goal-duration").value,
}));
$("window").addEventListener("change", (e) => { state.windowS = Number(e.target.value); state.dirty = true; });
{ // drag on the 3-D view to turn it
  let from = null;
  $("arm").addEventListener("mousedown", (e) => { from = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { from = null; });
  window.addEventListener("mousemove", (e) => {
    if (!from) return;
    state.view.azimuth += 0.01 * (e.clientX - from[0]);
    state.view.elevation = Math.max(-1.5, Math.min(1.5, state.view.elevation + 0.01 * (e.clientY - from[1])));
    from = [e.clientX, e.clientY];
    drawArm();
  });
}
connect();
requestAnimationFrame(frame);

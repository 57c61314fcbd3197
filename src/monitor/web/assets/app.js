// The hoist web monitor: the run arrives as server-sent events from /events (state, sample and
// log messages, see src/monitor/web/mod.rs); the tree's picture is /tree.svg, one <g id="n<uid>">
// per node, coloured here by status.
"use strict";

const CLASSES = { 1: "s-running", 2: "s-success", 3: "s-failure", 4: "s-skipped",
                  11: "s-idle-running", 12: "s-idle-success", 13: "s-idle-failure" };
const ALL = Object.values(CLASSES);
const samples = [];
let drawPending = false;

function $(id) { return document.getElementById(id); }

function fmt(x, digits) { return x === null || x === undefined ? "–" : x.toFixed(digits); }

function applyState(s) {
  $("time").textContent = fmt(s.t, 3);
  $("running").textContent = s.running || "–";
  const badge = $("outcome");
  const outcome = s.outcome || "RUNNING";
  badge.textContent = outcome.toLowerCase();
  badge.className = "badge " + outcome;
  for (const [uid, code] of Object.entries(s.status)) {
    const g = $("n" + uid);
    if (!g) continue;
    g.classList.remove(...ALL);
    if (CLASSES[code]) g.classList.add(CLASSES[code]);
    const reason = s.reasons[uid];
    let title = g.querySelector("title");
    if (reason) {
      if (!title) { title = document.createElementNS("http://www.w3.org/2000/svg", "title"); g.prepend(title); }
      title.textContent = reason;
    } else if (title) { title.remove(); }
  }
  const fails = $("failures");
  const entries = Object.entries(s.reasons);
  fails.innerHTML = "";
  if (entries.length === 0) fails.innerHTML = '<li class="none">none yet</li>';
  for (const [uid, reason] of entries) {
    const li = document.createElement("li");
    const g = $("n" + uid);
    const name = g ? [...g.querySelectorAll("text")].map(t => t.textContent).join(" ") : "uid " + uid;
    li.textContent = name + ": " + reason;
    fails.appendChild(li);
  }
  const body = $("blackboard").tBodies[0];
  body.innerHTML = "";
  for (const [k, v] of Object.entries(s.blackboard)) {
    const tr = body.insertRow();
    tr.insertCell().textContent = k;
    tr.insertCell().textContent = JSON.stringify(v);
  }
}

function plot(canvas, series, colors) {
  const ctx = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, m = 28;
  ctx.clearRect(0, 0, w, h);
  const pts = series.flatMap(s => s.filter(p => p[1] !== null));
  if (pts.length === 0) { ctx.fillStyle = "#8a94a8"; ctx.fillText("no data", w / 2 - 20, h / 2); return; }
  let t0 = Math.min(...pts.map(p => p[0])), t1 = Math.max(...pts.map(p => p[0]));
  let y0 = Math.min(0, ...pts.map(p => p[1])), y1 = Math.max(...pts.map(p => p[1]));
  if (t1 <= t0) t1 = t0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const X = t => m + (t - t0) / (t1 - t0) * (w - m - 6), Y = y => h - 16 - (y - y0) / (y1 - y0) * (h - 24);
  ctx.strokeStyle = "#d6dae2"; ctx.fillStyle = "#56627a"; ctx.font = "10px sans-serif";
  ctx.beginPath(); ctx.moveTo(m, 4); ctx.lineTo(m, h - 16); ctx.lineTo(w - 4, h - 16); ctx.stroke();
  ctx.fillText(y1.toFixed(0), 2, 12); ctx.fillText(y0.toFixed(0), 2, h - 18);
  ctx.fillText(t0.toFixed(1) + " s", m, h - 4); ctx.fillText(t1.toFixed(1) + " s", w - 40, h - 4);
  series.forEach((s, k) => {
    ctx.strokeStyle = colors[k]; ctx.lineWidth = 1.5; ctx.beginPath();
    let started = false;
    for (const [t, y] of s) {
      if (y === null) { started = false; continue; }
      if (started) ctx.lineTo(X(t), Y(y)); else { ctx.moveTo(X(t), Y(y)); started = true; }
    }
    ctx.stroke();
  });
}

function redraw() {
  drawPending = false;
  plot($("plot-tilt"), [samples.map(s => [s.t, s.tilt_deg])], ["#1f5fbf"]);
  const names = ["left hand", "right hand", "left push", "right push"];
  const colors = ["#c23b3b", "#2f8a45", "#c9891a", "#7a3fb0"];
  const series = [0, 1].map(a => samples.map(s => [s.t, s.hand_n[a]]))
    .concat([0, 1].map(a => samples.map(s => [s.t, s.push_n[a]])));
  plot($("plot-force"), series, colors);
  $("force-legend").innerHTML = names.map((n, k) => `<span style="color:${colors[k]}">■ ${n}</span>`).join("");
}

function addSample(s) {
  samples.push(s);
  if (samples.length > 20000) samples.shift();
  $("tilt").textContent = s.tilt_deg === null ? "–" : s.tilt_deg.toFixed(1) + "°";
  if (!drawPending) { drawPending = true; requestAnimationFrame(redraw); }
}

function addLog(l) {
  const log = $("log");
  log.textContent += `${l.t.toFixed(3)} s  ${l.text}\n`;
  log.scrollTop = log.scrollHeight;
}

fetch("/tree.svg").then(r => r.text()).then(svg => {
  $("tree").innerHTML = svg;
  const events = new EventSource("/events");
  events.onmessage = e => {
    const m = JSON.parse(e.data);
    if (m.type === "state") applyState(m);
    else if (m.type === "sample") addSample(m);
    else if (m.type === "log") addLog(m);
  };
  events.onerror = () => {
    if (events.readyState === EventSource.CLOSED || $("outcome").textContent !== "running") {
      events.close();
    }
  };
});

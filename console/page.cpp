#include "console/page.hpp"

namespace aquapool::console {
namespace {

constexpr std::string_view kConsolePage = R"html(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>aquapool console</title>
<style>
  body { margin: 0; background: #15171a; color: #d8dade; font: 13px/1.35 system-ui, sans-serif; }
  header { display: flex; gap: 2em; align-items: baseline; padding: 8px 14px; background: #202328; }
  header h1 { font-size: 15px; margin: 0; }
  #steps.bad { color: #ff9a6b; }
  #link.down { color: #ff6b6b; }
  /* The whole room fits the window: rows share its height, each image keeps its aspect. */
  #room { display: grid; gap: 10px; padding: 12px; height: calc(100vh - 80px); box-sizing: border-box; }
  .display { display: flex; flex-direction: column; background: #202328; border: 2px solid #3b7d4f;
             border-radius: 4px; padding: 4px; min-width: 0; min-height: 0; }
  .display.out-of-step { border-color: #e0a030; }
  .display.stale { border-color: #c04040; }
  .display.stale img { opacity: 0.35; }
  .display img { flex: 1; min-height: 0; width: 100%; object-fit: contain; background: #000; }
  .display .name { font-weight: 600; }
  .display .badge { float: right; font-size: 11px; padding: 0 5px; border-radius: 3px; }
  .display .state { background: #3b7d4f; }
  .display.out-of-step .state { background: #e0a030; color: #000; }
  .display.stale .state { background: #c04040; }
  .display .fields { color: #a8acb3; font-variant-numeric: tabular-nums; }
  .display .problem { color: #ff9a6b; min-height: 1.35em; }
  footer { padding: 4px 14px; color: #80858d; }
</style>
</head>
<body>
<header>
  <h1>aquapool console</h1>
  <span id="link">connecting</span>
  <span id="steps">out of step: -</span>
</header>
<div id="room"></div>
<footer id="latency" data-samples="0">glass to page: -</footer>
<script>
"use strict";
const room = document.getElementById("room");
const tiles = new Map();
const latencies = [];
let socket = null, columns = 1, askedWidth = 0;

function tileWidth() {
  return Math.max(64, Math.round((window.innerWidth - 24) / columns * (window.devicePixelRatio || 1)));
}

function tileFor(d) {
  let t = tiles.get(d.name);
  if (t) return t;
  const el = document.createElement("div");
  el.className = "display stale";
  el.dataset.name = d.name;
  el.dataset.images = "0";
  el.innerHTML = '<img alt=""><div><span class="name"></span><span class="badge state"></span></div>' +
                 '<div class="fields"></div><div class="problem"></div>';
  el.querySelector(".name").textContent = d.name;
  room.appendChild(el);
  t = {el, img: el.querySelector("img"), fields: el.querySelector(".fields"),
       problem: el.querySelector(".problem"), state: el.querySelector(".state"), url: null};
  tiles.set(d.name, t);
  return t;
}

function number(v, digits) { return v === null || v === undefined ? "-" : Number(v).toFixed(digits); }

function showRoom(m) {
  columns = m.columns;
  room.style.gridTemplateColumns = "repeat(" + m.columns + ", minmax(0, 1fr))";
  room.style.gridTemplateRows = "repeat(" + m.rows + ", minmax(0, 1fr))";
  for (const d of m.displays) {
    const t = tileFor(d);
    t.el.style.gridColumn = String(d.column + 1);
    t.el.style.gridRow = String(d.row + 1);
    t.el.classList.toggle("stale", d.stale);
    t.el.classList.toggle("out-of-step", d.out_of_step && !d.stale);
    t.el.dataset.stale = String(d.stale);
    t.el.dataset.outOfStep = String(d.out_of_step);
    t.el.dataset.version = d.version === null ? "" : String(d.version);
    t.state.textContent = d.stale ? "stale" : d.out_of_step ? "out of step" : "in step";
    const sensor = !d.head_tracked ? "untracked" : (d.sensor_stale ? "STALE " : "") + number(d.sensor_age_ms, 0) + " ms";
    t.fields.textContent = d.host + " · " + number(d.fps, 1) + " fps · " + (d.sync || "sync ?") +
        " · frame " + number(d.frame, 0) + " · v" + number(d.version, 0) +
        " · state " + number(d.state_age_ms, 1) + " ms · sensor " + sensor;
    t.problem.textContent = d.problem;
  }
  const s = m.out_of_step;
  const steps = document.getElementById("steps");
  steps.textContent = "out of step: " + s.last_minute + " of " + s.checks_last_minute + " checks in the last minute";
  steps.classList.toggle("bad", s.last_minute > 0);
  const width = tileWidth();
  if (socket && Math.abs(width - askedWidth) >= 32) {
    askedWidth = width;
    socket.send(JSON.stringify({width}));
  }
}

function percentile(sorted, p) {
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

function showFrame(buffer) {
  const view = new DataView(buffer);
  const headerLength = view.getUint32(0, true);
  const h = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, headerLength)));
  // The present stamp is the console host's CLOCK_MONOTONIC; the message says what
  // that clock and the wall clock read when it was sent.
  const presentedMs = h.epoch_ms - (h.monotonic_ns - h.present_time_ns) / 1e6;
  latencies.push(performance.timeOrigin + performance.now() - presentedMs);
  if (latencies.length > 2000) latencies.shift();
  const t = tiles.get(h.display);
  if (!t) return;
  const url = URL.createObjectURL(new Blob([new Uint8Array(buffer, 4 + headerLength)], {type: "image/jpeg"}));
  t.img.onload = () => { if (t.url) URL.revokeObjectURL(t.url); t.url = url; };
  t.img.src = url;
  if (!t.el.dataset.firstFrame) t.el.dataset.firstFrame = String(h.frame);
  t.el.dataset.frame = String(h.frame);
  t.el.dataset.images = String(Number(t.el.dataset.images) + 1);
  if (latencies.length % 10 === 0) {
    const sorted = latencies.slice().sort((a, b) => a - b);
    const footer = document.getElementById("latency");
    footer.dataset.p50 = percentile(sorted, 0.5).toFixed(1);
    footer.dataset.p99 = percentile(sorted, 0.99).toFixed(1);
    footer.dataset.samples = String(sorted.length);
    footer.textContent = "glass to page: p50 " + footer.dataset.p50 + " ms, p99 " + footer.dataset.p99 +
                         " ms over the last " + sorted.length + " thumbnails";
  }
}

function connect() {
  askedWidth = tileWidth();
  const scheme = location.protocol === "https:" ? "wss://" : "ws://";
  socket = new WebSocket(scheme + location.host + "/ws?width=" + askedWidth);
  socket.binaryType = "arraybuffer";
  const link = document.getElementById("link");
  socket.onopen = () => { link.textContent = "live"; link.classList.remove("down"); };
  socket.onmessage = (e) => typeof e.data === "string" ? showRoom(JSON.parse(e.data)) : showFrame(e.data);
  socket.onclose = () => {
    link.textContent = "console unreachable, retrying";
    link.classList.add("down");
    for (const t of tiles.values()) t.el.classList.add("stale");
    setTimeout(connect, 1000);
  };
}
connect();
</script>
</body>
</html>
)html";

constexpr std::string_view kLoginPage = R"html(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>aquapool console: log in</title>
<style>
  body { margin: 3em auto; max-width: 30em; background: #15171a; color: #d8dade; font: 14px system-ui, sans-serif; }
  input, button { font: inherit; padding: 4px 8px; }
  #result { color: #ff9a6b; }
</style>
</head>
<body>
<h1>aquapool console</h1>
<p>This console shows its room to those who hold the room's token (the console's <code>--token-file</code>).</p>
<form id="login"><input id="token" type="password" autocomplete="off" placeholder="token" autofocus>
<button>log in</button></form>
<p id="result"></p>
<script>
"use strict";
// SHA-256 (FIPS 180-4) and HMAC (RFC 2104), for the handshake's proof.
const K = new Uint32Array([
  0x428a2f98,0x71374491,0xb5c0fbcf,0xe9b5dba5,0x3956c25b,0x59f111f1,0x923f82a4,0xab1c5ed5,0xd807aa98,0x12835b01,
  0x243185be,0x550c7dc3,0x72be5d74,0x80deb1fe,0x9bdc06a7,0xc19bf174,0xe49b69c1,0xefbe4786,0x0fc19dc6,0x240ca1cc,
  0x2de92c6f,0x4a7484aa,0x5cb0a9dc,0x76f988da,0x983e5152,0xa831c66d,0xb00327c8,0xbf597fc7,0xc6e00bf3,0xd5a79147,
  0x06ca6351,0x14292967,0x27b70a85,0x2e1b2138,0x4d2c6dfc,0x53380d13,0x650a7354,0x766a0abb,0x81c2c92e,0x92722c85,
  0xa2bfe8a1,0xa81a664b,0xc24b8b70,0xc76c51a3,0xd192e819,0xd6990624,0xf40e3585,0x106aa070,0x19a4c116,0x1e376c08,
  0x2748774c,0x34b0bcb5,0x391c0cb3,0x4ed8aa4a,0x5b9cca4f,0x682e6ff3,0x748f82ee,0x78a5636f,0x84c87814,0x8cc70208,
  0x90befffa,0xa4506ceb,0xbef9a3f7,0xc67178f2]);
function sha256(message) {
  const length = message.length, blocks = Math.ceil((length + 9) / 64);
  const padded = new Uint8Array(blocks * 64);
  padded.set(message);
  padded[length] = 0x80;
  new DataView(padded.buffer).setUint32(padded.length - 4, length * 8, false);
  new DataView(padded.buffer).setUint32(padded.length - 8, Math.floor(length / 0x20000000), false);
  const h = new Uint32Array([0x6a09e667,0xbb67ae85,0x3c6ef372,0xa54ff53a,0x510e527f,0x9b05688c,0x1f83d9ab,0x5be0cd19]);
  const w = new Uint32Array(64), v = new DataView(padded.buffer);
  const rotr = (x, n) => (x >>> n) | (x << (32 - n));
  for (let b = 0; b < blocks; ++b) {
    for (let i = 0; i < 16; ++i) w[i] = v.getUint32(b * 64 + i * 4, false);
    for (let i = 16; i < 64; ++i) {
      const s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >>> 3);
      const s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >>> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    let [a, bb, c, d, e, f, g, hh] = h;
    for (let i = 0; i < 64; ++i) {
      const t1 = (hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + K[i] + w[i]) >>> 0;
      const t2 = ((rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & bb) ^ (a & c) ^ (bb & c))) >>> 0;
      hh = g; g = f; f = e; e = (d + t1) >>> 0; d = c; c = bb; bb = a; a = (t1 + t2) >>> 0;
    }
    h[0] += a; h[1] += bb; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  const out = new Uint8Array(32);
  for (let i = 0; i < 8; ++i) new DataView(out.buffer).setUint32(i * 4, h[i], false);
  return out;
}
function concat(...parts) {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) { out.set(p, at); at += p.length; }
  return out;
}
function hmac(key, message) {
  if (key.length > 64) key = sha256(key);
  const block = new Uint8Array(64);
  block.set(key);
  return sha256(concat(block.map((x) => x ^ 0x5c), sha256(concat(block.map((x) => x ^ 0x36), message))));
}
const hex = (bytes) => Array.from(bytes, (x) => x.toString(16).padStart(2, "0")).join("");
const unhex = (s) => new Uint8Array(s.match(/../g).map((x) => parseInt(x, 16)));
const text = (s) => new TextEncoder().encode(s);
const withLength = (bytes) => concat(new Uint8Array([bytes.length & 255, bytes.length >> 8]), bytes);
// client proof = HMAC(token, "aquapool-client\0" | server_nonce | client_nonce | u16 len | name | u16 len | role)
function proof(token, serverNonce, clientNonce) {
  return hmac(text(token), concat(text("aquapool-client\0"), serverNonce, clientNonce,
                                  withLength(text("console")), withLength(text("viewer"))));
}
document.getElementById("login").onsubmit = async (event) => {
  event.preventDefault();
  const result = document.getElementById("result");
  const {nonce} = await (await fetch("/api/login")).json();
  const clientNonce = crypto.getRandomValues(new Uint8Array(32));
  const token = document.getElementById("token").value;
  const reply = await fetch("/api/login", {method: "POST", headers: {"Content-Type": "application/json"},
      body: JSON.stringify({nonce, client_nonce: hex(clientNonce), proof: hex(proof(token, unhex(nonce), clientNonce))})});
  if (reply.ok) location.href = "/"; else result.textContent = (await reply.json()).error;
};
</script>
</body>
</html>
)html";

}  // namespace

std::string_view console_page() { return kConsolePage; }
std::string_view login_page() { return kLoginPage; }

}  // namespace aquapool::console

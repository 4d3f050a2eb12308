// path.html: the localization animation as one self-contained page. The data
// is inline JSON and the drawing a few lines of canvas script, so the file
// opens from file:// with no network and nothing beside it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "ddsbot_figures/plot.hpp"

namespace ddsbot::plot {

namespace {

using detail::Track;

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string json_number(double value, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Every stride-th row, and always the last.
std::vector<std::size_t> decimate(std::size_t n, int max_samples) {
  const std::size_t limit = static_cast<std::size_t>(std::max(max_samples, 2));
  const std::size_t stride = (n + limit - 1) / limit;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < n; i += std::max<std::size_t>(stride, 1)) rows.push_back(i);
  if (!rows.empty() && rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

std::string json_track(const Track& track, int max_samples) {
  if (track.empty()) return "null";
  const std::vector<std::size_t> rows = decimate(track.x.size(), max_samples);
  const auto array = [&](const std::vector<double>& values, const char* format) {
    std::string out = "[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0) out += ',';
      out += json_number(values[rows[i]], format);
    }
    return out + "]";
  };
  return "{\"t\":" + array(track.t, "%.6g") + ",\n\"x\":" + array(track.x, "%.6g") +
         ",\n\"y\":" + array(track.y, "%.6g") + ",\n\"phi\":" + array(track.phi, "%.5g") + "}";
}

// The page; @TITLE@, @SUBTITLE@, @WIDTH@, @HEIGHT@ and @DATA@ are filled in.
constexpr const char* kPage = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@</title>
<style>
  body { font-family: "DejaVu Sans", sans-serif; margin: 16px; color: #222; }
  h1 { font-size: 18px; margin: 0 0 4px; }
  .sub { color: #555; margin-bottom: 8px; }
  canvas { border: 1px solid #ccc; display: block; }
  .controls { display: flex; gap: 12px; align-items: center; margin: 8px 0; max-width: @WIDTH@px; }
  .controls input[type=range] { flex: 1; }
  #time { font-family: "DejaVu Sans Mono", monospace; min-width: 9em; }
  .legend span { margin-right: 18px; white-space: nowrap; }
  .swatch { display: inline-block; width: 26px; height: 0; vertical-align: middle;
            margin-right: 6px; border-top: 4px solid; }
</style>
</head>
<body>
<h1>@TITLE@</h1>
<div class="sub">@SUBTITLE@</div>
<canvas id="plane" style="width: @WIDTH@px; height: @HEIGHT@px"></canvas>
<div class="controls">
  <button id="play">Pause</button>
  <input id="scrub" type="range" min="0" max="1000" value="0" aria-label="time">
  <span id="time"></span>
  <label>speed <select id="speed">
    <option value="0.25">0.25×</option><option value="0.5">0.5×</option>
    <option value="1" selected>1×</option><option value="2">2×</option>
    <option value="4">4×</option></select></label>
</div>
<div class="legend">
  <span><i class="swatch" style="border-color: #1f77b4"></i>odometry (trail)</span>
  <span id="truth-key"><i class="swatch" style="border-color: #c8c8c8"></i>ground truth</span>
  <span><i class="swatch" style="border-color: #ffd24d"></i>robot at the odometry's pose</span>
  <span><i class="swatch" style="border-color: #2ca02c"></i>start</span>
</div>
<script>
"use strict";
const DATA = @DATA@;

(function () {
  const odom = DATA.odometry, truth = DATA.truth, robot = DATA.robot;
  const canvas = document.getElementById("plane");
  const ctx = canvas.getContext("2d");
  const W = @WIDTH@, H = @HEIGHT@, dpr = window.devicePixelRatio || 1;
  canvas.width = W * dpr;
  canvas.height = H * dpr;
  ctx.scale(dpr, dpr);
  if (!truth) document.getElementById("truth-key").style.display = "none";

  // Equal scales: the tighter of the two directions sets metres per pixel.
  const reach = Math.hypot(Math.max(robot.length / 2, robot.wheel_radius),
                           (robot.wheel_base + robot.tyre_width) / 2);
  const xs = odom.x.concat(truth ? truth.x : []), ys = odom.y.concat(truth ? truth.y : []);
  const x0 = Math.min(...xs) - reach, x1 = Math.max(...xs) + reach;
  const y0 = Math.min(...ys) - reach, y1 = Math.max(...ys) + reach;
  const m = { left: 70, right: 16, top: 16, bottom: 46 };
  const aw = W - m.left - m.right, ah = H - m.top - m.bottom;
  const scale = Math.min(aw / (x1 - x0), ah / (y1 - y0)) * 0.96;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const px = x => m.left + aw / 2 + (x - cx) * scale;
  const py = y => m.top + ah / 2 - (y - cy) * scale;

  function niceStep(span) {
    const raw = span / 8, p = Math.pow(10, Math.floor(Math.log10(raw)));
    return [1, 2, 5, 10].map(k => k * p).find(s => s >= raw);
  }

  function grid() {
    const step = niceStep(Math.max(aw, ah) / scale);
    const digits = Math.max(0, -Math.floor(Math.log10(step)));
    ctx.font = "12px sans-serif";
    ctx.lineWidth = 1;
    const gx0 = cx - aw / 2 / scale, gx1 = cx + aw / 2 / scale;
    const gy0 = cy - ah / 2 / scale, gy1 = cy + ah / 2 / scale;
    for (let v = Math.ceil(gx0 / step) * step; v <= gx1; v += step) {
      ctx.strokeStyle = "#e4e4e4";
      ctx.beginPath(); ctx.moveTo(px(v), m.top); ctx.lineTo(px(v), H - m.bottom); ctx.stroke();
      ctx.fillStyle = "#444"; ctx.textAlign = "center";
      ctx.fillText(v.toFixed(digits), px(v), H - m.bottom + 16);
    }
    for (let v = Math.ceil(gy0 / step) * step; v <= gy1; v += step) {
      ctx.strokeStyle = "#e4e4e4";
      ctx.beginPath(); ctx.moveTo(m.left, py(v)); ctx.lineTo(W - m.right, py(v)); ctx.stroke();
      ctx.fillStyle = "#444"; ctx.textAlign = "right";
      ctx.fillText(v.toFixed(digits), m.left - 6, py(v) + 4);
    }
    ctx.strokeStyle = "#404040";
    ctx.strokeRect(m.left, m.top, aw, ah);
    ctx.textAlign = "center";
    ctx.fillText("x [m]", m.left + aw / 2, H - 8);
    ctx.save(); ctx.translate(16, m.top + ah / 2); ctx.rotate(-Math.PI / 2);
    ctx.fillText("y [m]", 0, 0); ctx.restore();
  }

  function line(track, last, colour, width) {
    ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.lineJoin = "round";
    ctx.beginPath();
    for (let i = 0; i <= last; i++) {
      if (i === 0) ctx.moveTo(px(track.x[i]), py(track.y[i]));
      else ctx.lineTo(px(track.x[i]), py(track.y[i]));
    }
    ctx.stroke();
  }

  // The course's shape: a rectangle behind the axle, a point ahead; a wheel each side.
  function shape(points, x, y, phi, fill) {
    const c = Math.cos(phi), s = Math.sin(phi);
    ctx.beginPath();
    points.forEach(([u, v], i) => {
      const X = px(x + c * u - s * v), Y = py(y + s * u + c * v);
      if (i === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
    });
    ctx.closePath();
    ctx.globalAlpha = 0.8;  // the paths show through
    ctx.fillStyle = fill; ctx.fill();
    ctx.globalAlpha = 1;
    ctx.strokeStyle = "#303030"; ctx.lineWidth = 1.5; ctx.stroke();
  }
  function drawRobot(x, y, phi) {
    const l = robot.length / 2, w = (robot.wheel_base - robot.tyre_width) / 2;
    const r = robot.wheel_radius, b = robot.wheel_base / 2, h = robot.tyre_width / 2;
    shape([[-l, -w], [0, -w], [l, 0], [0, w], [-l, w]], x, y, phi, "#ffd24d");
    shape([[-r, b - h], [r, b - h], [r, b + h], [-r, b + h]], x, y, phi, "#303030");
    shape([[-r, -b - h], [r, -b - h], [r, -b + h], [-r, -b + h]], x, y, phi, "#303030");
  }

  // The last odometry sample at or before t.
  function sampleAt(t) {
    let lo = 0, hi = odom.t.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (odom.t[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  const t0 = odom.t[0], t1 = odom.t[odom.t.length - 1];
  const button = document.getElementById("play"), scrub = document.getElementById("scrub");
  const readout = document.getElementById("time"), speed = document.getElementById("speed");
  let t = t0, playing = true, last = null;

  function draw() {
    ctx.clearRect(0, 0, W, H);
    grid();
    if (truth) line(truth, truth.x.length - 1, "#c8c8c8", 5);
    const i = sampleAt(t);
    line(odom, i, "#1f77b4", 2);
    ctx.fillStyle = "#2ca02c";
    ctx.beginPath(); ctx.arc(px(odom.x[0]), py(odom.y[0]), 6, 0, 2 * Math.PI); ctx.fill();
    drawRobot(odom.x[i], odom.y[i], odom.phi[i]);
    readout.textContent = "t = " + t.toFixed(2) + " s / " + t1.toFixed(2) + " s";
    scrub.value = String(Math.round(1000 * (t - t0) / Math.max(t1 - t0, 1e-9)));
  }

  function frame(now) {
    if (!playing) { last = null; return; }
    if (last !== null) t = Math.min(t1, t + (now - last) / 1000 * Number(speed.value));
    last = now;
    if (t >= t1) { playing = false; button.textContent = "Play"; }
    draw();
    requestAnimationFrame(frame);
  }
  function play() {
    if (t >= t1) t = t0;
    playing = true; button.textContent = "Pause";
    requestAnimationFrame(frame);
  }
  button.addEventListener("click", () => {
    if (playing) { playing = false; button.textContent = "Play"; } else play();
  });
  scrub.addEventListener("input", () => {
    playing = false; button.textContent = "Play";
    t = t0 + (t1 - t0) * Number(scrub.value) / 1000;
    draw();
  });
  draw();
  play();
})();
</script>
</body>
</html>
)html";

// The template with each @KEY@ replaced, in one pass over the template only,
// so nothing substituted is scanned again.
std::string fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  std::size_t at = 0;
  while (at < page.size()) {
    const std::size_t open = page.find('@', at);
    if (open == std::string::npos) break;
    const std::size_t close = page.find('@', open + 1);
    if (close == std::string::npos) break;
    const std::string key = page.substr(open + 1, close - open - 1);
    const auto found =
        std::find_if(values.begin(), values.end(), [&](const auto& kv) { return kv.first == key; });
    if (found == values.end()) {  // a lone '@': keep it, look on from the next
      out.append(page, at, close - at);
      at = close;
      continue;
    }
    out.append(page, at, open - at);
    out += found->second;
    at = close + 1;
  }
  out.append(page, at, std::string::npos);
  return out;
}

}  // namespace

std::string path_animation_html(const recording::Recording& recording, const std::string& dir,
                                const Options& options) {
  const Track odometry = detail::odometry_track(recording, "path.html");
  const Track truth = detail::truth_track(recording);
  const RobotOutline& r = options.robot;
  const std::string data = "{\"odometry\":" + json_track(odometry, options.html_max_samples) +
                           ",\n\"truth\":" + json_track(truth, options.html_max_samples) +
                           ",\n\"robot\":{\"wheel_base\":" + json_number(r.wheel_base_m, "%.6g") +
                           ",\"length\":" + json_number(r.length_m, "%.6g") +
                           ",\"wheel_radius\":" + json_number(r.wheel_radius_m, "%.6g") +
                           ",\"tyre_width\":" + json_number(r.tyre_width_m, "%.6g") + "}}";

  std::string subtitle = detail::final_error(recording);
  if (truth.empty()) subtitle = "no ground truth";
  if (!options.subtitle.empty()) subtitle += (subtitle.empty() ? "" : " · ") + options.subtitle;

  const std::string page =
      fill(kPage, {{"TITLE", html_escape("Localization animation: odometry" +
                                         std::string(truth.empty() ? "" : " vs ground truth"))},
                   {"SUBTITLE", html_escape(subtitle)},
                   {"WIDTH", std::to_string(std::max(options.animation_size.width, 200))},
                   {"HEIGHT", std::to_string(std::max(options.animation_size.height, 200))},
                   {"DATA", data}});

  detail::Outputs outputs(dir);
  const std::string tmp = outputs.add("path.html");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << page;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  return outputs.commit().front();
}

}  // namespace ddsbot::plot

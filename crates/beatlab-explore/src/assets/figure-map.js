// The map (#map): a quantity (T_b by default) over two parameters from
// /api/map, as a heatmap with contour lines (contours.js), the current point
// marked, and a solution curve of the design tool when it runs over the same
// two parameters. A click inside the axes moves the view to that point;
// `data-point` holds the current point "x,y" in SI.

import { Plot, el } from "./plot.js";
import { contour, levels } from "./contours.js";
import { short } from "./ticks.js";

// Viridis at 9 stops (matplotlib's, CC0): [r, g, b].
const STOPS = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
];

function interpolate(f) {
  const u = Math.min(1, Math.max(0, f)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(u));
  const w = u - i;
  return STOPS[i].map((c, k) => Math.round(c + (STOPS[i + 1][k] - c) * w));
}

// 256 colours, looked up per cell: LUT[3i..3i+3] is [r, g, b] of i / 255.
const LUT = Uint8Array.from({ length: 3 * 256 }, (_, k) => interpolate(Math.floor(k / 3) / 255)[k % 3]);

/** The LUT's index of the fraction `f` (clamped to [0, 1]; NaN → 0). */
function lutIndex(f) {
  return Math.round(Math.min(1, Math.max(0, f)) * 255) || 0;
}

function colour(f) {
  const i = 3 * lutIndex(f);
  return [LUT[i], LUT[i + 1], LUT[i + 2]];
}

function finiteRange(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (v !== null && Number.isFinite(v)) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return lo <= hi ? [lo, hi] : [0, 1];
}

/** Axis value at a fractional index (geometric between log-spaced values). */
function along(axis, f) {
  const v = axis.values;
  const i = Math.min(v.length - 2, Math.max(0, Math.floor(f)));
  const w = f - i;
  return axis.spacing === "log" ? v[i] * (v[i + 1] / v[i]) ** w : v[i] + (v[i + 1] - v[i]) * w;
}

// The heatmap image and contour segments of an answer, made once per answer
// (the marker and the design curve are redrawn alone when they move).
const layers = new WeakMap();

function layer(map) {
  const hit = layers.get(map);
  if (hit) return hit;
  const s = map.summary;
  const nx = s.x.values.length;
  const ny = s.y.values.length;
  const values = map.values;
  const [lo, hi] = finiteRange(values);
  const log = lo > 0 && hi / lo > 20;
  // The colour fraction is (v − lo) / (hi − lo), or ln(v / lo) / ln(hi / lo)
  // with `log`: one scale and one logarithm a cell, the constants hoisted
  // (10⁴–4·10⁴ cells a move).
  const logLo = log ? Math.log(lo) : 0;
  const scale = log ? 1 / Math.log(hi / lo) : 1 / (hi - lo || 1);
  const canvas = document.createElement("canvas");
  canvas.width = nx;
  canvas.height = ny;
  const ctx = canvas.getContext("2d");
  const img = ctx.createImageData(nx, ny);
  const px = img.data;
  for (let r = 0; r < ny; r += 1) {
    const row = r * nx;
    let o = (ny - 1 - r) * nx * 4;
    for (let c = 0; c < nx; c += 1, o += 4) {
      const v = values[row + c];
      // (Number.isFinite is false for null: a degenerate cell stays clear)
      if (!Number.isFinite(v)) continue;
      const i = 3 * lutIndex(log ? (Math.log(v) - logLo) * scale : (v - lo) * scale);
      px[o] = LUT[i];
      px[o + 1] = LUT[i + 1];
      px[o + 2] = LUT[i + 2];
      px[o + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  const lines = levels(lo, hi, log).map((level) => ({
    level,
    segs: contour(values, nx, ny, level).map((seg) => seg.map(([c, r]) => [along(s.x, c), along(s.y, r)])),
  }));
  const made = { href: canvas.toDataURL("image/png"), lines, lo, hi, log, nx, ny };
  layers.set(map, made);
  return made;
}

/** Draws the map; `point` [x, y] SI; `curve` [[x, y], ...] or null. */
export function drawMap(host, map, point, curve) {
  const s = map.summary;
  const { href, lines, lo, hi, log, nx, ny } = layer(map);
  const label = (a) => `${a.parameter} (${a.unit})`;
  const p = new Plot(host, {
    title: `${s.quantity} (${s.unit}) over ${s.x.parameter} and ${s.y.parameter}${log ? ", log colour" : ""}`,
    x: [s.x.values[0], s.x.values[nx - 1]], y: [s.y.values[0], s.y.values[ny - 1]],
    xScale: s.x.spacing, yScale: s.y.spacing, xLabel: label(s.x), yLabel: label(s.y), right: 70, height: 340,
  });
  p.image(href, [s.x.values[0], s.x.values[nx - 1]], [s.y.values[0], s.y.values[ny - 1]]);
  for (const { level, segs } of lines) {
    p.segments(segs, { color: "#ffffff", width: 0.8, opacity: 0.75 });
    const mid = segs[Math.floor(segs.length / 2)];
    if (mid) p.text(mid[0][0], mid[0][1], short(level), { color: "#ffffff", size: 10 });
  }
  if (curve && curve.length) {
    p.line(curve.map((q) => q[0]), curve.map((q) => q[1]), { color: p.colors.accent, width: 2.5, label: "design solutions" });
  }
  if (point) p.points([point[0]], [point[1]], { color: p.colors.accent, r: 6, label: "current", fill: "#ffffff" });
  colourbar(p, lo, hi, log);
  p.legend();
  host.closest("section").setAttribute("data-point", point ? `${point[0]},${point[1]}` : "");
  return p;
}

let barHref = null;

function colourbar(p, lo, hi, log) {
  const { x1, y0, y1 } = p.box;
  const x = x1 + 14;
  if (!barHref) barHref = barImage();
  el("image", { href: barHref, x, y: y0, width: 12, height: y1 - y0, preserveAspectRatio: "none" }, p.svg);
  const at = (f) => (log ? lo * (hi / lo) ** f : lo + (hi - lo) * f);
  for (const f of [0, 0.5, 1]) {
    el("text", { x: x + 15, y: y1 - f * (y1 - y0) + 4, fill: p.colors.fg, "font-size": 10 }, p.svg).textContent = short(at(f));
  }
}

function barImage() {
  const canvas = document.createElement("canvas");
  canvas.width = 1;
  canvas.height = 64;
  const ctx = canvas.getContext("2d");
  const img = ctx.createImageData(1, 64);
  for (let i = 0; i < 64; i += 1) {
    const [R, G, B] = colour(1 - i / 63);
    img.data.set([R, G, B, 255], i * 4);
  }
  ctx.putImageData(img, 0, 0);
  return canvas.toDataURL("image/png");
}

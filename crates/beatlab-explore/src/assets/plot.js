// A small plotting module: axes with nice ticks, lines, bands, markers,
// a heatmap image and contour paths.
//
// A figure is three layers in its host (`.plot`): an SVG with the
// background, the axes and the images (the first `svg`, whose viewBox is
// the figure's size), a <canvas> over it with the dense marks (lines and
// contour segments, decimated to the pixel: decimate.js), and a second SVG
// on top with the sparse marks (markers, vertical lines, labels, the
// cursor, the legend). Thousands of points cost one canvas stroke, not an
// SVG path the browser must lay out and paint again. The canvas follows
// the host's width (read once, then by a ResizeObserver: no layout is
// forced while drawing). An export (`toSvg`) writes the canvas's marks as
// SVG paths of every point between the two layers: the same figure, as one
// self-contained SVG.
//
// Why our own and not a vendored library: the figures need only these few
// marks; the page's CSP forbids eval and inline styles (several plotting
// libraries inject <style> or build functions from strings); and a figure
// must export as a self-contained SVG/PNG, so colours are written as
// presentation attributes (read from the CSS custom properties of the
// current light/dark theme) rather than left to the stylesheet. ~250 lines
// beat a 200 kB dependency. Drawing geometry only.

import { Scale, short } from "./ticks.js";
import { runs, trace, pathData } from "./decimate.js";
import { morph, pathTo, atPath } from "./morph.js";

const NS = "http://www.w3.org/2000/svg";

// A canvas line whose width is at most HAIRLINE_MAX_PX device pixels is
// drawn HAIRLINE_PX wide: at or under one device pixel Skia draws a stroke
// as a hairline (no stroke outline to scan-convert), which for the dense
// runs of a beat record (a zigzag over the whole height in every column)
// measured 2.5–7× cheaper than the 1.1–1.4 px strokes (history 10.6 →
// 4.3 ms, energy 23.6 → 3.2 ms a redraw, under load; bench/README.md),
// and at that width the two look alike. Wider lines (a HiDPI screen) are
// stroked at their width; an export keeps every width.
const HAIRLINE_MAX_PX = 1.5;
const HAIRLINE_PX = 0.99;
let clipSerial = 0;

let cached = null;
window.matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => {
  cached = null;
});

/** The theme's colours (CSS custom properties on :root; read once per theme). */
export function palette() {
  if (cached) return cached;
  const css = getComputedStyle(document.documentElement);
  const v = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
  cached = {
    bg: v("--bg", "#fff"),
    fg: v("--fg", "#111"),
    muted: v("--muted", "#666"),
    grid: v("--grid", "#ddd"),
    accent: v("--accent", "#c2185b"),
    series: [1, 2, 3, 4, 5, 6].map((i) => v(`--c${i}`, "#1f77b4")),
  };
  return cached;
}

export function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, val] of Object.entries(attrs)) {
    if (val !== undefined && val !== null) e.setAttribute(k, String(val));
  }
  if (parent) parent.appendChild(e);
  return e;
}

/** A dash pattern ("5 3", "none") as canvas segment lengths. */
function dashes(dash) {
  return dash && dash !== "none" ? String(dash).split(/[\s,]+/).map(Number).filter(Number.isFinite) : [];
}

// Each host's CSS width (ResizeObserver, so drawing never reads layout) and
// its current plot (redrawn on its canvas when the width changes).
const widths = new WeakMap();
const plots = new WeakMap();
const resized = typeof ResizeObserver === "function" ? new ResizeObserver((entries) => {
  for (const e of entries) {
    const w = e.contentRect.width;
    if (!(w > 0) || widths.get(e.target) === w) continue;
    widths.set(e.target, w);
    const p = plots.get(e.target);
    if (p) p.paint();
  }
}) : null;

function widthOf(host) {
  let w = widths.get(host);
  if (w === undefined) {
    w = host.clientWidth;
    widths.set(host, w);
    if (resized) resized.observe(host);
  }
  return w;
}

// The plots drawn but not yet put in the page (commit()).
const pending = new Set();

/** Puts every plot drawn so far in the page (at the end of a drawing). */
export function commitAll() {
  for (const p of [...pending]) p.commit();
}

/** The plot last drawn in `host`, or undefined. */
export function plotOf(host) {
  const p = plots.get(host);
  if (p) p.commit();
  return p;
}

/** One figure in `host` (replacing its previous one; its canvas is reused). */
export class Plot {
  constructor(host, o) {
    this.o = o;
    this.host = host;
    this.colors = palette();
    const W = o.width || 640;
    const H = o.height || 300;
    this.W = W;
    this.H = H;
    const m = { l: 62, r: o.right || 16, t: o.title ? 26 : 10, b: 44 };
    this.box = { x0: m.l, x1: W - m.r, y0: m.t, y1: H - m.b };
    const frame = {
      xmlns: NS, viewBox: `0 0 ${W} ${H}`, width: W, height: H,
      "font-family": "system-ui, sans-serif", "font-size": 12,
    };
    // The plot this one replaces (its layers are morphed to this one's,
    // its clip ids and canvas kept: commit()).
    const before = plots.get(host);
    if (before) before.commit();
    this.before = before;
    this.svg = el("svg", { ...frame, role: "img", "aria-label": o.title || "" });
    el("rect", { x: 0, y: 0, width: W, height: H, fill: this.colors.bg }, this.svg);
    this.x = new Scale(o.xScale, o.x[0], o.x[1], this.box.x0, this.box.x1);
    this.y = new Scale(o.yScale, o.y[0], o.y[1], this.box.y1, this.box.y0);
    this.clipId = before ? before.clipId : `clip${(clipSerial += 1)}`;
    this.clipRect = { x: this.box.x0, y: this.box.y0, width: this.box.x1 - this.box.x0, height: this.box.y1 - this.box.y0 };
    el("rect", this.clipRect, el("clipPath", { id: this.clipId }, el("defs", {}, this.svg)));
    this.under = el("g", { "clip-path": `url(#${this.clipId})` }, this.svg);
    this.axes();
    // The top layer: its own clip (an id of its own, so that an export can
    // hold both layers).
    this.overlay = el("svg", { ...frame, class: "overlay", "aria-hidden": "true" });
    const topClip = before ? before.topClip : `clip${(clipSerial += 1)}`;
    this.topClip = topClip;
    el("rect", this.clipRect, el("clipPath", { id: topClip }, el("defs", {}, this.overlay)));
    this.layer = el("g", { "clip-path": `url(#${topClip})` }, this.overlay);
    this.top = el("g", {}, this.overlay);
    this.marks = [];
    this.legendItems = [];
    // The previous plot's canvas is reused (a canvas kept in the document
    // keeps its backing store).
    this.canvas = before ? before.canvas : document.createElement("canvas");
    if (!before) this.canvas.setAttribute("aria-hidden", "true");
    this.paint();
    this.committed = false;
    pending.add(this);
    queueMicrotask(() => this.commit());
    plots.set(host, this);
  }

  /**
   * Puts the figure in the page (once; commitAll() or a microtask calls
   * it after the drawing): the previous plot's two SVG layers are morphed
   * to this one's (morph.js), so the axes, ticks and labels that did not
   * change are not written; a first plot is inserted.
   */
  commit() {
    if (this.committed) return;
    this.committed = true;
    pending.delete(this);
    const before = this.before;
    this.before = null;
    const host = this.host;
    if (before && before.svg.parentNode === host && before.overlay.parentNode === host && this.canvas.parentNode === host) {
      // The layers this plot's methods write to, found again in the live trees.
      const rootOf = (k) => (k === "under" ? "svg" : "overlay");
      const refs = ["under", "layer", "top", "cursorLine"].map((k) => [k, this[k] ? pathTo(this[rootOf(k)], this[k]) : null]);
      morph(before.svg, this.svg);
      morph(before.overlay, this.overlay);
      this.svg = before.svg;
      this.overlay = before.overlay;
      for (const [k, path] of refs) if (path) this[k] = atPath(this[rootOf(k)], path);
    } else {
      host.replaceChildren(this.svg, this.canvas, this.overlay);
    }
  }

  /** Sizes the canvas to the host (device pixels) and draws every mark. */
  paint() {
    const css = widthOf(this.host) || this.W;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(css * dpr));
    const h = Math.max(1, Math.round(((css * this.H) / this.W) * dpr));
    const c = this.canvas;
    if (c.width !== w || c.height !== h) {
      c.width = w;
      c.height = h;
    }
    this.perUnit = w / this.W;
    // A software canvas (willReadFrequently): a few strokes a frame are
    // cheaper drawn on the CPU than handed to an accelerated canvas.
    const ctx = c.getContext("2d", { willReadFrequently: true });
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.setTransform(this.perUnit, 0, 0, this.perUnit, 0, 0);
    this.ctx = ctx;
    for (const mark of this.marks) this.stroke(mark);
  }

  stroke(mark) {
    const ctx = this.ctx;
    const b = this.box;
    ctx.save();
    ctx.beginPath();
    ctx.rect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
    ctx.clip();
    ctx.beginPath();
    trace(ctx, mark.kind === "line" ? runs(mark.px, mark.py, this.perUnit) : mark.runs);
    ctx.strokeStyle = mark.color;
    ctx.lineWidth = mark.width * this.perUnit <= HAIRLINE_MAX_PX ? HAIRLINE_PX / this.perUnit : mark.width;
    ctx.globalAlpha = mark.opacity === undefined ? 1 : mark.opacity;
    ctx.setLineDash(dashes(mark.dash));
    ctx.lineJoin = "round";
    ctx.stroke();
    ctx.restore();
  }

  mark(m) {
    this.marks.push(m);
    this.stroke(m);
  }

  axes() {
    const { x0, x1, y0, y1 } = this.box;
    const c = this.colors;
    const g = el("g", { fill: c.fg }, this.svg);
    for (const t of this.x.ticks(this.o.xTicks || 7)) {
      const p = this.x.px(t);
      el("line", { x1: p, x2: p, y1: y0, y2: y1, stroke: c.grid }, g);
      el("text", { x: p, y: y1 + 16, "text-anchor": "middle" }, g).textContent = short(t);
    }
    for (const t of this.y.ticks(5)) {
      const p = this.y.px(t);
      el("line", { x1: x0, x2: x1, y1: p, y2: p, stroke: c.grid }, g);
      el("text", { x: x0 - 6, y: p + 4, "text-anchor": "end" }, g).textContent = short(t);
    }
    el("rect", { x: x0, y: y0, width: x1 - x0, height: y1 - y0, fill: "none", stroke: c.muted }, g);
    if (this.o.xLabel) {
      el("text", { x: (x0 + x1) / 2, y: y1 + 36, "text-anchor": "middle" }, g).textContent = this.o.xLabel;
    }
    if (this.o.yLabel) {
      const yc = (y0 + y1) / 2;
      el("text", { x: 14, y: yc, "text-anchor": "middle", transform: `rotate(-90 14 ${yc})` }, g).textContent = this.o.yLabel;
    }
    if (this.o.title) {
      el("text", { x: x0, y: 17, "font-weight": 600 }, g).textContent = this.o.title;
    }
  }

  color(i) {
    return this.colors.series[i % this.colors.series.length];
  }

  /** A polyline through (xs[i], ys[i]); non-finite values break it. */
  line(xs, ys, s = {}) {
    const n = Math.min(xs.length, ys.length);
    const px = new Float64Array(n);
    const py = new Float64Array(n);
    for (let i = 0; i < n; i += 1) {
      px[i] = xs[i] === null ? NaN : this.x.px(xs[i]);
      py[i] = ys[i] === null ? NaN : this.y.px(ys[i]);
    }
    const color = s.color || this.color(0);
    this.mark({ kind: "line", px, py, color, width: s.width || 1.5, dash: s.dash, opacity: s.opacity });
    if (s.label) this.legendItems.push({ label: s.label, color, dash: s.dash });
  }

  /** A vertical line at x (with an optional label at its top). */
  vline(x, s = {}) {
    if (!Number.isFinite(x)) return;
    const p = this.x.px(x);
    el("line", { x1: p, x2: p, y1: this.box.y0, y2: this.box.y1, stroke: s.color || this.colors.muted, "stroke-dasharray": s.dash || "4 3", "stroke-width": s.width || 1 }, this.layer);
    if (s.label) el("text", { x: p + 3, y: this.box.y0 + 12, fill: s.color || this.colors.muted, "font-size": 11 }, this.top).textContent = s.label;
  }

  /** A vertical cursor at x, moved in place on later calls (no redraw). */
  cursor(x) {
    if (!this.cursorLine) {
      this.cursorLine = el("line", { y1: this.box.y0, y2: this.box.y1, stroke: this.colors.fg, "stroke-dasharray": "2 2", opacity: 0.7 }, this.top);
    }
    const p = Number.isFinite(x) ? this.x.px(x) : -10;
    this.cursorLine.setAttribute("x1", p);
    this.cursorLine.setAttribute("x2", p);
  }

  /** A shaded band between x = a and x = b. */
  band(a, b, s = {}) {
    const p = this.x.px(Math.min(a, b));
    const q = this.x.px(Math.max(a, b));
    el("rect", { x: p, y: this.box.y0, width: Math.max(1, q - p), height: this.box.y1 - this.box.y0, fill: s.color || this.colors.accent, opacity: s.opacity || 0.15 }, this.under);
    if (s.label) el("text", { x: p + 3, y: this.box.y1 - 6, fill: this.colors.fg, "font-size": 11 }, this.top).textContent = s.label;
  }

  /** Markers at (xs[i], ys[i]): "circle" or "cross". */
  points(xs, ys, s = {}) {
    const color = s.color || this.colors.accent;
    const r = s.r || 4;
    for (let i = 0; i < xs.length; i += 1) {
      const px = this.x.px(xs[i]);
      const py = this.y.px(ys[i]);
      if (!Number.isFinite(px) || !Number.isFinite(py) || xs[i] === null || ys[i] === null) continue;
      if (s.shape === "cross") {
        el("path", { d: `M${px - r},${py - r}L${px + r},${py + r}M${px - r},${py + r}L${px + r},${py - r}`, stroke: color, "stroke-width": 2 }, this.layer);
      } else {
        el("circle", { cx: px, cy: py, r, fill: s.fill || "none", stroke: color, "stroke-width": 2 }, this.layer);
      }
      if (s.labels) el("text", { x: px + r + 2, y: py - r, fill: color, "font-size": 11 }, this.top).textContent = s.labels[i];
    }
    if (s.label) this.legendItems.push({ label: s.label, color, marker: true });
  }

  /** A canvas covering the data rectangle [x0, x1] × [y0, y1], as an image. */
  image(source, [ax, bx], [ay, by]) {
    const px = this.x.px(ax);
    const qx = this.x.px(bx);
    const py = this.y.px(by);
    const qy = this.y.px(ay);
    const href = typeof source === "string" ? source : source.toDataURL("image/png");
    el("image", { href, x: px, y: py, width: qx - px, height: qy - py, preserveAspectRatio: "none" }, this.under);
  }

  /** Paths of segments in data coordinates: [[[x, y], [x, y]], ...]. */
  segments(segs, s = {}) {
    const list = [];
    for (const [[a, b], [c, e]] of segs) {
      if (![a, b, c, e].every(Number.isFinite)) continue;
      list.push([this.x.px(a), this.y.px(b), this.x.px(c), this.y.px(e)]);
    }
    this.mark({ kind: "segments", runs: list, color: s.color || this.colors.fg, width: s.width || 1, opacity: s.opacity || 0.8 });
  }

  /**
   * The figure as one self-contained SVG element: the base layer, the
   * canvas's marks as paths (every point), then the top layer.
   */
  toSvg() {
    this.commit();
    const out = this.svg.cloneNode(true);
    const g = el("g", { "clip-path": `url(#${this.clipId})` }, out);
    for (const m of this.marks) {
      const d = pathData(m.kind === "line" ? runs(m.px, m.py, 0) : m.runs);
      el("path", {
        d, fill: "none", stroke: m.color, "stroke-width": m.width, "stroke-dasharray": m.dash,
        "stroke-linejoin": "round", opacity: m.opacity,
      }, g);
    }
    for (const child of this.overlay.childNodes) out.appendChild(child.cloneNode(true));
    return out;
  }

  text(x, y, str, s = {}) {
    el("text", { x: this.x.px(x) + (s.dx || 0), y: this.y.px(y) + (s.dy || 0), fill: s.color || this.colors.fg, "font-size": s.size || 11, "text-anchor": s.anchor }, this.top).textContent = str;
  }

  /** The legend, top right, of every labelled series. */
  legend() {
    if (!this.legendItems.length) return;
    let y = this.box.y0 + 14;
    const x = this.box.x1 - 8;
    const wide = Math.max(...this.legendItems.map((it) => it.label.length)) * 6.2 + 36;
    el("rect", { x: x - wide, y: y - 10, width: wide + 4, height: this.legendItems.length * 15 + 4, rx: 3, fill: this.colors.bg, opacity: 0.85 }, this.top);
    for (const it of this.legendItems) {
      el("text", { x: x - 26, y: y + 4, "text-anchor": "end", fill: this.colors.fg, "font-size": 11 }, this.top).textContent = it.label;
      if (it.marker) el("circle", { cx: x - 12, cy: y, r: 4, fill: "none", stroke: it.color, "stroke-width": 2 }, this.top);
      else el("line", { x1: x - 22, x2: x, y1: y, y2: y, stroke: it.color, "stroke-width": 2, "stroke-dasharray": it.dash }, this.top);
      y += 15;
    }
  }

  /** The data coordinates under a pointer event, or null outside the axes. */
  dataAt(event) {
    this.commit();
    const r = this.svg.getBoundingClientRect();
    const vb = this.svg.viewBox.baseVal;
    const px = ((event.clientX - r.left) / r.width) * vb.width;
    const py = ((event.clientY - r.top) / r.height) * vb.height;
    const b = this.box;
    if (px < b.x0 || px > b.x1 || py < b.y0 || py > b.y1) return null;
    return { x: this.x.value(px), y: this.y.value(py) };
  }
}

/** Data range [min, max] of finite values in arrays (with a margin). */
export function extent(arrays, margin = 0.05) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const a of arrays) {
    for (const v of a) {
      if (v !== null && Number.isFinite(v)) {
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
  }
  if (lo === Infinity) return [0, 1];
  const pad = (hi - lo) * margin;
  return [lo - pad, hi + pad];
}

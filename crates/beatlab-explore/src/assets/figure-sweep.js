// The sweep of one parameter (#sweep: the natural frequencies f_i over it
// from /api/sweep, its veering regions shaded and their closest approach
// marked, the current value as a line) and, for damped models, the
// frequency response |H| (#frf: /api/frf, its peaks and antiresonances).

import { Plot, extent } from "./plot.js";
import { short } from "./ticks.js";

/**
 * f_i over the sweep's values, one array per mode (Hz): the columns layout
 * has them as they are (`sweep --json --layout columns`), the points
 * layout (the sparse path's) one object per point.
 */
export function sweepFrequencies(sweep) {
  if (sweep.layout === "columns") return sweep.frequency_hz;
  const n = sweep.points.length ? sweep.points[0].modes.length : 0;
  return Array.from({ length: n }, (_, i) => sweep.points.map((pt) => (pt.modes[i] ? pt.modes[i].frequency_hz : null)));
}

/** T_b of the two lowest modes over the sweep's values (s; null: none). */
export function sweepBeatPeriods(sweep) {
  const tb = sweep.layout === "columns" ? sweep.beat_period_s : sweep.points.map((q) => q.beat_period_s);
  return tb.map((t) => (Number.isFinite(t) ? t : null));
}

export function drawSweep(host, sweep, current) {
  const xs = sweep.values;
  const all = sweepFrequencies(sweep);
  const n = all.length;
  const shown = Math.min(n, 6);
  const f = all.slice(0, shown);
  const p = new Plot(host, {
    title: `Natural frequencies over ${sweep.parameter}${n > shown ? ` (lowest ${shown} of ${n})` : ""}`,
    x: [xs[0], xs[xs.length - 1]], y: extent(f), xScale: sweep.spacing,
    xLabel: `${sweep.parameter} (${sweep.unit})`, yLabel: "f (Hz)",
  });
  for (const v of sweep.veering || []) {
    p.band(v.start_value, v.end_value, { label: `veering ${v.modes.join("–")}` });
    p.vline(v.min_gap_value, { label: `gap ${short(v.min_gap_rad_s)} rad/s`, dash: "1 3" });
  }
  for (const c of sweep.crossings || []) {
    if (Number.isFinite(c.value)) p.vline(c.value, { label: "crossing", dash: "1 3" });
  }
  f.forEach((row, i) => p.line(xs, row, { color: p.color(i), label: `f${i + 1}`, width: 2 }));
  if (Number.isFinite(current)) p.vline(current, { color: p.colors.accent, dash: "none", width: 1.5, label: "current" });
  p.legend();
  return p;
}

export function drawFrf(host, frf) {
  const fs = frf.frequencies_hz;
  const mags = frf.values.map((row) => row.map((z) => Math.hypot(z.re, z.im)));
  const [lo, hi] = extent(mags, 0);
  const s = frf.summary || {};
  const p = new Plot(host, {
    title: `${s.kind || "receptance"} |H| from ${s.input || "input"} (${s.unit || ""})`,
    x: [fs[0], fs[fs.length - 1]], y: [Math.max(lo, hi * 1e-6), hi * 2], yScale: "log",
    xLabel: "f (Hz)", yLabel: `|H| (${s.unit || ""})`,
  });
  mags.forEach((row, i) => p.line(fs, row, { color: p.color(i), label: frf.names[i], width: 1.6 }));
  const peaks = (s.peaks || []).filter((q) => Number.isFinite(q.magnitude));
  const unbounded = new Set((s.peaks || []).filter((q) => !Number.isFinite(q.magnitude)).map((q) => q.frequency_hz));
  for (const f of unbounded) p.vline(f, { label: `${short(f)} Hz: ∞`, dash: "2 3" });
  p.points(peaks.map((q) => q.frequency_hz), peaks.map((q) => q.magnitude), {
    label: "peaks", labels: peaks.map((q) => `${short(q.frequency_hz)} Hz${Number.isFinite(q.damping_ratio_estimate) ? `, ζ≈${short(q.damping_ratio_estimate)}` : ""}`),
  });
  const anti = s.antiresonances || [];
  p.points(anti.map((q) => q.frequency_hz), anti.map((q) => q.magnitude), { shape: "cross", color: p.colors.muted });
  p.legend();
  return p;
}

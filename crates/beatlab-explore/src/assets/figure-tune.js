// The design tool (#tune): a target beat period, dragged on the figure or
// typed, solved by /api/tune for the varied parameters. With one varied
// parameter the figure is T_b over it (from /api/sweep when the sweep runs
// over the same parameter) with the target line and the solutions; with two,
// the solution curve in their plane (also drawn on the map when the map has
// the same axes). "Apply" moves the view to the answer.

import { Plot, extent } from "./plot.js";
import { short } from "./ticks.js";
import { sweepBeatPeriods } from "./figure-sweep.js";

/** The answer's text. */
export function describe(tune) {
  if (!tune) return "";
  const a = tune.answer;
  if (!a) return `No solution (${tune.status}, ${tune.stop}).`;
  const ps = Object.entries(a.parameters_si).map(([k, v]) => `${k} = ${short(v)}`).join(", ");
  return `${tune.status}: ${ps} → T_b = ${short(a.beat_period_s)} s (f = ${a.frequencies_hz.map(short).join(", ")} Hz; max relative error ${short(a.max_relative_error)}; ${tune.solutions.length} solution${tune.solutions.length === 1 ? "" : "s"})`;
}

/** The curve as [[x, y], ...] over two names, or null. */
export function curvePoints(tune, xName, yName) {
  if (!tune || !tune.curve || !tune.curve.points) return null;
  const pts = tune.curve.points.map((q) => [q.parameters_si[xName], q.parameters_si[yName]]);
  return pts.every((q) => Number.isFinite(q[0]) && Number.isFinite(q[1])) ? pts : null;
}

/**
 * Draws #tune's figure. `view`: { tune, vary, sweep, target, current (SI by
 * name), scale (name → "log"|"linear") }. Returns the Plot (its y axis is T_b
 * in the one-parameter view, so that a drag can set the target).
 */
export function drawTune(host, view) {
  const { tune, vary, sweep, target, current, scale } = view;
  if (vary.length === 2) {
    const pts = curvePoints(tune, vary[0], vary[1]) || [];
    const sol = tune && tune.solutions ? tune.solutions.map((q) => [q.parameters_si[vary[0]], q.parameters_si[vary[1]]]) : [];
    const all = [...pts, ...sol, [current[vary[0]], current[vary[1]]]];
    const p = new Plot(host, {
      title: `Parameters with T_b = ${short(target)} s`, x: extent([all.map((q) => q[0])]), y: extent([all.map((q) => q[1])]),
      xScale: scale[vary[0]], yScale: scale[vary[1]], xLabel: vary[0], yLabel: vary[1],
    });
    if (pts.length) p.line(pts.map((q) => q[0]), pts.map((q) => q[1]), { color: p.colors.accent, width: 2.5, label: "solution curve" });
    p.points(sol.map((q) => q[0]), sol.map((q) => q[1]), { label: "solutions", r: 3 });
    p.points([current[vary[0]]], [current[vary[1]]], { color: p.colors.fg, r: 5, label: "current" });
    p.legend();
    return { plot: p, dragsTarget: false };
  }
  const name = vary[0];
  const own = sweep && sweep.parameter === name;
  const xs = own ? sweep.values : [];
  const tb = own ? sweepBeatPeriods(sweep) : [];
  const sols = tune && tune.solutions ? tune.solutions.map((q) => q.parameters_si[name]) : [];
  const xr = own ? [xs[0], xs[xs.length - 1]] : extent([[...sols, current[name]]]);
  // The T_b axis does not follow the target (a drag must not move it): 0 to
  // the curve's highest finite value (at most 30 s), or 2× the target alone.
  const top = tb.length ? Math.min(30, extent([tb], 0.05)[1]) : Math.max(2 * target, 1);
  const p = new Plot(host, {
    title: `T_b over ${name}: drag to set the target`, x: xr, y: [0, top],
    xScale: own ? sweep.spacing : scale[name], xLabel: name, yLabel: "T_b (s)",
  });
  if (own) p.line(xs, tb, { color: p.color(0), label: "T_b", width: 2 });
  p.line(xr, [target, target], { color: p.colors.accent, dash: "6 3", label: `target ${short(target)} s` });
  p.points(sols, sols.map(() => target), { label: "solutions", r: 5 });
  p.vline(current[name], { label: "current" });
  p.legend();
  return { plot: p, dragsTarget: true };
}

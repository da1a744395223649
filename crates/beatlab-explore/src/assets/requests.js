// What each route is asked, from the view's state, /api/model and the latest
// /api/modes answer; and which routes a change touches.
//
// Ranges come from /api/model (`min_si`, `max_si`, `scale`); a stiffness
// (log scale) is swept and mapped on log-spaced values. Run length and output
// step: the duration chosen, sampled as finely as the figures show and the
// highest mode needs (runGrid), with 20 000 numbers in all at most so that a
// large model still answers quickly.

import { Start } from "./state.js";

/** The routes, in the order they are asked. */
/** The series of /api/simulate the figures draw. */
export const SIMULATE_SERIES = ["x", "coordinate_energy_j", "envelope", "spectra"];

export const ROUTES = ["/api/modes", "/api/simulate", "/api/sweep", "/api/map", "/api/frf", "/api/tune"];

/**
 * Which routes a change of `key` needs again: a state key, or a list of the
 * parameters changed. A change of only the map's two axis parameters keeps
 * the map (its values do not depend on them: only the marker moves), and a
 * change of only the swept parameter keeps the sweep.
 */
export function routesFor(key, state) {
  if (Array.isArray(key)) {
    const names = new Set(key);
    const keepMap = [...names].every((n) => n === state.mx || n === state.my);
    const keepSweep = names.size === 1 && names.has(state.sw);
    return ROUTES.filter((r) => !(keepMap && r === "/api/map") && !(keepSweep && r === "/api/sweep"));
  }
  switch (key) {
    case "x0": case "v0": case "amp": case "phase": case "start": case "dur":
      return ["/api/simulate"];
    case "mx": case "my": case "mn": case "q":
      return ["/api/map"];
    case "sw":
      return ["/api/sweep", "/api/tune"];
    case "tb": case "tv":
      return ["/api/tune"];
    case "fin":
      return ["/api/frf"];
    case "sp":
      return [];
    default:
      return ROUTES;
  }
}

function param(model, name) {
  return model.parameters.find((p) => p.name === name);
}

function range(model, name, count) {
  const p = param(model, name);
  const tail = count ? `:${count}` : "";
  return `${name}=${p.min_si}:${p.max_si}${tail}`;
}

function isLog(model, name) {
  const p = param(model, name);
  return Boolean(p && p.scale === "log" && p.min_si > 0);
}

/** Samples a run has at least: two per device pixel column of a time-history figure. */
const SHOWN_SAMPLES = 1200;

/** Samples per period of the highest natural frequency a run has at least. */
const PER_PERIOD = 20;

/**
 * The samples of a run: [duration_s, dt_s]. As many as the figures show
 * (SHOWN_SAMPLES) and at least PER_PERIOD per period of the highest natural
 * frequency of `modes` (the latest /api/modes answer), within ~20 000
 * numbers over all coordinates (at most 2500 a coordinate).
 */
export function runGrid(state, model, modes) {
  const n = model.coordinates.length;
  const cap = Math.max(400, Math.min(2500, Math.floor(20000 / n)));
  const f = modes ? modes.modes.map((m) => m.frequency_hz).filter(Number.isFinite) : [];
  const top = f.length ? Math.max(...f) : Infinity;
  const samples = Math.min(cap, Math.max(SHOWN_SAMPLES, Math.ceil(PER_PERIOD * top * state.dur)));
  const dt = Number((state.dur / samples).toPrecision(2));
  return [state.dur, Math.max(dt, 1e-4)];
}

/** A model this large gets lighter requests (fewer points, lowest modes only). */
export const LARGE = 12;

/**
 * The map's side (cells per axis): the chosen one, within the server's
 * limit, and at most √(10⁸/n³) so that a large model's map (one n × n
 * eigenproblem per cell) stays interactive (n = 100: 10 × 10).
 */
export function mapSide(state, model) {
  const max = (model.limits && model.limits.max_map_cells) || 40000;
  const n = model.coordinates.length;
  const work = Math.floor(Math.sqrt(1e8 / n ** 3));
  return Math.max(10, Math.min(state.mn, Math.floor(Math.sqrt(max)), work));
}

/** The body of `route` for `state`. */
export function body(route, state, model, modes) {
  const set = { ...state.set };
  switch (route) {
    case "/api/modes":
      return { set };
    case "/api/simulate": {
      const [duration_s, dt_s] = runGrid(state, model, modes);
      // What the figures draw: x (history, animation), the energy at each
      // coordinate (their sum is E), the envelope and the spectra.
      const series = SIMULATE_SERIES;
      if (state.start === Start.Modal) {
        return { set, modal: { amplitudes: state.amp, phases_rad: state.phase }, duration_s, dt_s, series };
      }
      return { set, x0: state.x0, v0: state.v0, duration_s, dt_s, series };
    }
    case "/api/sweep": {
      const large = model.coordinates.length > LARGE;
      // The figure draws the frequencies, T_b and the veering: the columns
      // of the map engine's kernels (`sweep --json --layout columns`), no
      // shapes; the sparse path has the points layout only.
      const b = { set, param: range(model, state.sw, large ? 40 : 200), log: isLog(model, state.sw) };
      return large ? { ...b, sparse: true, count: 6, shapes: false } : { ...b, layout: "columns" };
    }
    case "/api/map": {
      const n = mapSide(state, model);
      const log = [["x", state.mx], ["y", state.my]].filter(([, name]) => isLog(model, name)).map(([a]) => a);
      return { set, x: range(model, state.mx, n), y: range(model, state.my, n), quantity: state.q, log };
    }
    case "/api/frf": {
      const f = modes ? modes.modes.slice(0, 6).map((m) => m.frequency_hz) : [10];
      const top = Math.max(...f.filter(Number.isFinite), 0.1) * 1.5;
      return { set, input: state.fin, outputs: model.coordinates.slice(0, 6), from_hz: Number((top / 400).toPrecision(3)), to_hz: Number(top.toPrecision(3)), points: model.coordinates.length > LARGE ? 300 : 800 };
    }
    case "/api/tune":
      return { set, vary: state.tv.map((name) => range(model, name, 0)), targets: [`beat-period=${state.tb}s`] };
    default:
      throw new Error(`unknown route ${route}`);
  }
}

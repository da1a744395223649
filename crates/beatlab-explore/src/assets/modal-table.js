// The live modal table (#modal-table) and the self-check status
// (#check-status), from the /api/modes answer (the `modes --json` object).
//
// Each number cell carries `data-field`, `data-mode` and `data-value`: the
// number's text exactly as the API sent it (rawjson.js), so that a test can
// compare f1 byte for byte with `beatlab modes --json`.

import { rawOf } from "./rawjson.js";
import { short } from "./ticks.js";
import { node } from "./controls.js";
import { morphChildren } from "./morph.js";

/** A number cell of `holder[key]`, a value within the answer `root`. */
function cell(tr, root, holder, key, mode, text) {
  const v = holder[key];
  const td = node("td", { "data-field": key, "data-mode": mode }, tr, text ?? short(v));
  const raw = rawOf(root, key, v);
  td.setAttribute("data-value", raw !== undefined ? raw : String(v));
  return td;
}

/** A vector's text: all of up to six components, else the first three and how many more. */
function vector(v) {
  const k = v.length > 6 ? 3 : v.length;
  const head = v.slice(0, k).map((x) => short(x)).join(", ");
  return v.length > k ? `(${head}, … ${v.length - k} more)` : `(${head})`;
}

/**
 * Fills the table from `modes`; returns nothing. The rows are built
 * detached and morphed into the live table: a move writes only the cells
 * whose text or value changed.
 */
export function drawModalTable(live, modes) {
  const table = document.createElement("table");
  const names = modes.coordinates.length > 8 ? `${modes.coordinates.slice(0, 3).join(", ")}, … ${modes.coordinates.length} coordinates` : modes.coordinates.join(", ");
  node("caption", {}, table, `Modes of ${modes.model} (${names})`);
  const head = node("tr", {}, node("thead", {}, table));
  const damped = modes.damped && Array.isArray(modes.damped.modes) ? modes.damped.modes : null;
  const cols = ["mode", "ω (rad/s)", "f (Hz)", "T (s)", "shape (unit)", "ratios"];
  if (damped) cols.push("ζ", "f_d (Hz)");
  for (const c of cols) node("th", { scope: "col" }, head, c);
  const body = node("tbody", {}, table);
  modes.modes.forEach((m, i) => {
    const tr = node("tr", {}, body);
    node("th", { scope: "row" }, tr, String(m.index) + (m.rigid_body ? " (rigid)" : ""));
    cell(tr, modes, m, "omega_rad_s", m.index);
    cell(tr, modes, m, "frequency_hz", m.index);
    cell(tr, modes, m, "period_s", m.index);
    node("td", { "data-field": "shape_unit", "data-mode": m.index }, tr, vector(m.shape_unit));
    node("td", { "data-field": "amplitude_ratios", "data-mode": m.index }, tr, vector(m.amplitude_ratios));
    if (damped && damped[i]) {
      cell(tr, modes, damped[i], "damping_ratio", m.index);
      cell(tr, modes, damped[i], "damped_frequency_hz", m.index);
    }
  });
  const foot = node("tfoot", {}, table);
  const tb = node("tr", {}, foot);
  node("th", { scope: "row" }, tb, "T_b");
  const td = cell(tb, modes, modes, "beat_period_s", "beat", `${short(modes.beat_period_s)} s${modes.degenerate ? " (degenerate: ω1 = ω2)" : ""}`);
  td.colSpan = cols.length - 1;
  if (Array.isArray(modes.beat_periods) && modes.beat_periods.length > 1) {
    const tr = node("tr", {}, foot);
    node("th", { scope: "row" }, tr, "pairs");
    const pairs = modes.beat_periods.slice(0, 6).map((b) => `T(${b.modes.join(",")}) = ${short(b.beat_period_s)} s`);
    if (modes.beat_periods.length > 6) pairs.push(`… ${modes.beat_periods.length - 6} more`);
    const all = pairs.join("; ");
    node("td", { colspan: cols.length - 1 }, tr, all);
  }
  morphChildren(live, table);
}

/** The checks' line: passed (with the largest residuals), or why not. */
export function drawChecks(p, modes, error) {
  if (error) {
    p.className = "status-error";
    p.textContent = `Model refused: ${error}`;
    return;
  }
  const c = modes.checks || {};
  const parts = [
    `residual ${short(c.residual_max)}`,
    `M-orthogonality ${short(c.orthogonality_max)}`,
    `symmetry ${short(c.symmetry_max)}`,
  ];
  const text = `Self-checks passed (tolerance ${short(c.tolerance)}): ${parts.join(", ")}.`;
  // (unchanged, as after most moves: not written)
  if (p.className !== "status-ok") p.className = "status-ok";
  if (p.textContent !== text) p.textContent = text;
}

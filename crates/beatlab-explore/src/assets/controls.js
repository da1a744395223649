// The inputs: a slider and a text field with its unit per parameter (#params),
// the initial conditions and the amplitude/phase of each mode (#initial).
//
// Sliders span the parameter's [min_si, max_si] of /api/model, in 1000 steps,
// logarithmically for `scale: "log"` (stiffnesses). A field accepts a bare
// number (in the unit shown) or a number with any unit the library reads
// ("25 N/cm"); its text goes to the API as typed, and the SI value the
// library answers (/api/modes `parameters`) moves the slider.

import { Start } from "./state.js";

const STEPS = 1000;

export function node(tag, attrs = {}, parent = null, text = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? "" : String(v));
  }
  if (text !== null) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

function toPos(p, v) {
  const log = p.scale === "log" && p.min_si > 0;
  const a = log ? Math.log(p.min_si) : p.min_si;
  const b = log ? Math.log(p.max_si) : p.max_si;
  const u = log ? Math.log(Math.max(v, p.min_si)) : v;
  return Math.round(Math.min(1, Math.max(0, (u - a) / (b - a))) * STEPS);
}

function fromPos(p, pos) {
  const f = pos / STEPS;
  if (p.scale === "log" && p.min_si > 0) return p.min_si * (p.max_si / p.min_si) ** f;
  return p.min_si + f * (p.max_si - p.min_si);
}

/** A value for a field: 6 significant digits, no trailing zeros. */
export function fieldText(v) {
  return Number.isFinite(v) ? String(Number(v.toPrecision(6))) : "";
}

/** The text the API gets for a field: a bare number gets the unit. */
export function withUnit(text, unit) {
  const t = text.trim();
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t) && unit ? `${t} ${unit}` : t;
}

/**
 * Builds #params. `change(name, text, phase)` is called on every slider
 * step (phase "input") and when a field or drag is committed ("commit").
 * Returns `show(parametersSi)` to move sliders and fields to the SI values.
 */
export function buildParams(host, model, change) {
  host.replaceChildren();
  node("h2", {}, host, "Parameters");
  const rows = new Map();
  for (const p of model.parameters) {
    const row = node("div", { class: "param" }, host);
    const id = `param-${p.name}`;
    node("label", { for: id }, row, p.name);
    const slider = node("input", {
      type: "range", id, min: 0, max: STEPS, step: 1, "data-param": p.name,
      "aria-label": `${p.name} (${p.scale === "log" ? "logarithmic" : "linear"} slider, ${p.unit || "no unit"})`,
      value: toPos(p, p.value_si),
    }, row);
    const field = node("input", {
      type: "text", inputmode: "decimal", "data-param-value": p.name, value: fieldText(p.value_si),
      "aria-label": `${p.name} in ${p.unit || "no unit"}`, size: 9, spellcheck: "false",
    }, row);
    node("span", { class: "unit" }, row, p.unit || "");
    slider.addEventListener("input", () => {
      const v = fromPos(p, Number(slider.value));
      field.value = fieldText(v);
      change(p.name, withUnit(fieldText(v), p.unit), "input");
    });
    slider.addEventListener("change", () => change(p.name, withUnit(field.value, p.unit), "commit"));
    field.addEventListener("change", () => change(p.name, withUnit(field.value, p.unit), "commit"));
    field.addEventListener("keydown", (e) => {
      if (e.key === "Enter") field.dispatchEvent(new Event("change"));
    });
    rows.set(p.name, { p, slider, field });
  }
  return (si) => {
    for (const [name, { p, slider, field }] of rows) {
      const v = si[name];
      if (!Number.isFinite(v)) continue;
      // (an unchanged value is not written: no style work for it)
      const pos = String(toPos(p, v));
      const text = fieldText(v);
      if (document.activeElement !== slider && slider.value !== pos) slider.value = pos;
      if (document.activeElement !== field && field.value !== text) field.value = text;
    }
  };
}

function vectorRow(host, label, values, unit, key, change, attrs = {}) {
  const row = node("div", { class: "vector" }, host);
  node("span", { class: "vector-label" }, row, label);
  values.forEach((v, i) => {
    const f = node("input", { type: "text", inputmode: "decimal", value: fieldText(v), size: 7, "data-start": key, "data-index": i, "aria-label": `${label} ${i + 1}`, ...attrs }, row);
    f.addEventListener("change", () => {
      const x = Number(f.value);
      if (Number.isFinite(x)) change(key, i, x, "commit");
    });
  });
  node("span", { class: "unit" }, row, unit);
}

/**
 * Builds #initial: the start (initial conditions, or mode amplitudes and
 * phases as PhET's Normal Modes has), the duration. `change(key, index,
 * value, phase)`; `key` one of x0, v0, amp, phase, start, dur.
 */
export function buildInitial(host, model, state, change) {
  host.replaceChildren();
  node("h2", {}, host, "Motion");
  const units = model.coordinate_units || model.coordinates.map(() => "m");
  const unit = units.every((u) => u === units[0]) ? units[0] : units.join(", ");
  const choice = node("fieldset", { class: "start" }, host);
  node("legend", {}, choice, "Start from");
  for (const [value, text] of [[Start.Initial, "initial conditions"], [Start.Modal, "mode amplitudes"]]) {
    const l = node("label", {}, choice);
    const r = node("input", { type: "radio", name: "start", value, checked: state.start === value, "data-start-kind": value }, l);
    l.append(` ${text}`);
    r.addEventListener("change", () => r.checked && change("start", 0, value, "commit"));
  }
  const ic = node("div", { class: "initial", "data-for": Start.Initial }, host);
  vectorRow(ic, "x₀", state.x0, unit, "x0", change);
  vectorRow(ic, "v₀", state.v0, `${unit}/s`, "v0", change);
  const modal = node("div", { class: "modes-control", "data-for": Start.Modal }, host);
  state.amp.forEach((a, i) => {
    const row = node("div", { class: "mode-control" }, modal);
    node("span", { class: "vector-label" }, row, `mode ${i + 1}`);
    const amp = node("input", { type: "range", min: 0, max: 0.02, step: 0.0001, value: a, "data-mode-amplitude": i + 1, "aria-label": `mode ${i + 1} amplitude (${unit})` }, row);
    const ampText = node("output", {}, row, `${fieldText(a)} ${unit}`);
    const ph = node("input", { type: "range", min: -180, max: 180, step: 1, value: (state.phase[i] * 180) / Math.PI, "data-mode-phase": i + 1, "aria-label": `mode ${i + 1} phase (degrees)` }, row);
    const phText = node("output", {}, row, `${Math.round((state.phase[i] * 180) / Math.PI)}°`);
    const send = (phase) => {
      ampText.textContent = `${fieldText(Number(amp.value))} ${unit}`;
      phText.textContent = `${ph.value}°`;
      change("amp", i, Number(amp.value), phase);
      change("phase", i, (Number(ph.value) * Math.PI) / 180, phase);
    };
    for (const s of [amp, ph]) {
      s.addEventListener("input", () => send("input"));
      s.addEventListener("change", () => send("commit"));
    }
  });
  const dur = node("label", { class: "duration" }, host, "duration ");
  const d = node("input", { type: "text", inputmode: "decimal", value: fieldText(state.dur), size: 5, id: "duration", "aria-label": "duration in s" }, dur);
  dur.append(" s");
  d.addEventListener("change", () => {
    const x = Number(d.value);
    if (x > 0 && x <= 600) change("dur", 0, x, "commit");
  });
  const showStart = (start) => {
    ic.hidden = start !== Start.Initial;
    modal.hidden = start !== Start.Modal;
  };
  showStart(state.start);
  return showStart;
}

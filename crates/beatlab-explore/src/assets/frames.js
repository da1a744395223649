// The frame of each figure section: its heading, a toolbar (choosers and the
// export buttons `button[data-export=png|svg][data-figure=<id>]`), the plot
// and a status line for the figure's own errors.

import { node } from "./controls.js";

const FIGURES = [
  ["history", "Time history"],
  ["energy", "Energy"],
  ["spectrum", "Spectrum"],
  ["map", "Beat-period map (click to move there)"],
  ["sweep", "Sweep and veering"],
  ["frf", "Frequency response"],
  ["tune", "Design: a target beat period"],
];

/** Builds every figure's frame; returns { id: plot host }. */
export function buildFigures(damped) {
  const hosts = {};
  for (const [id, title] of FIGURES) {
    const section = document.getElementById(id);
    section.replaceChildren();
    section.classList.add("figure");
    const head = node("div", { class: "figure-head" }, section);
    node("h2", {}, head, id === "frf" && !damped ? `${title} (undamped model: resonances are unbounded)` : title);
    const bar = node("div", { class: "toolbar" }, head);
    const exports = node("span", { class: "exports" }, head);
    for (const kind of ["png", "svg"]) {
      node("button", { type: "button", "data-export": kind, "data-figure": id, "aria-label": `export ${id} as ${kind.toUpperCase()}` }, exports, kind.toUpperCase());
    }
    void bar;
    hosts[id] = node("div", { class: "plot", "data-plot": id }, section);
    if (id === "tune") {
      const row = node("div", { class: "tune-answer" }, section);
      node("p", { id: "tune-answer", "aria-live": "polite" }, row);
      node("button", { type: "button", id: "tune-apply", disabled: true }, row, "Apply the answer");
    }
    node("p", { class: "figure-status", "data-status": id, role: "status" }, section);
  }
  return hosts;
}

/** A <select> in figure `id`'s toolbar bound to the state's `key`. */
export function chooser(id, label, options, key, onPick) {
  const bar = document.querySelector(`#${id} .toolbar`);
  const l = node("label", {}, bar, `${label} `);
  const sel = node("select", { "data-state-key": key, "data-chooser": `${id}-${label.split(" ")[0]}` }, l);
  for (const o of options) node("option", { value: o }, sel, o);
  sel.addEventListener("change", () => onPick(sel.value));
  return sel;
}

// Each status line's text shown, so that an unchanged one is not written again.
const shown = new Map();

/** The status line of figure `id` (empty: hidden). */
export function status(id, text) {
  if (shown.get(id) === text) return;
  const p = document.querySelector(`[data-status="${id}"]`);
  if (!p) return;
  shown.set(id, text);
  p.textContent = text;
  p.hidden = !text;
}

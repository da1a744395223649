// The explorer's page: loads /api/model, builds the controls and figures,
// and wires the state (state.js) to the update pipeline (pipeline.js).
// Every number shown comes from the API (the library); the page computes
// drawing geometry only. Plain ES modules, no build step.

import { getJson, setConcurrency } from "./api.js";
import { buildParams, buildInitial, withUnit } from "./controls.js";
import { defaults, fromHash, toHash, History } from "./state.js";
import { routesFor, ROUTES } from "./requests.js";
import { Pipeline, Scope } from "./pipeline.js";
import { drawModalTable, drawChecks } from "./modal-table.js";
import { Animation } from "./animation.js";
import { drawHistory, drawEnergy, drawSpectrum } from "./figures-time.js";
import { drawMap } from "./figure-map.js";
import { drawSweep, drawFrf } from "./figure-sweep.js";
import { drawTune, describe, curvePoints } from "./figure-tune.js";
import { exportSvg, exportPng, exportJson, exportToml } from "./export.js";
import { commitAll } from "./plot.js";
import { buildFigures, chooser, status } from "./frames.js";
import { installKeys } from "./keys.js";

const $ = (sel) => document.querySelector(sel);
const view = { model: null, base: null, state: null, answers: {}, hosts: {}, cursors: [], history: new History() };

function current() {
  return { state: view.state, model: view.model, modes: view.answers["/api/modes"] };
}

function si() {
  const m = view.answers["/api/modes"];
  return m ? m.parameters : Object.fromEntries(view.model.parameters.map((p) => [p.name, p.value_si]));
}

function scales() {
  return Object.fromEntries(view.model.parameters.map((p) => [p.name, p.scale === "log" ? "log" : "linear"]));
}

const drawers = {
  table() {
    const m = view.answers["/api/modes"];
    if (m) drawModalTable($("#modal-table"), m);
  },
  motion() {
    const sim = view.answers["/api/simulate"];
    if (sim) view.animation.setData(sim, view.model);
  },
  history() {
    const sim = view.answers["/api/simulate"];
    if (sim) view.cursors[0] = drawHistory(view.hosts.history, sim, view.model, view.animation.t);
  },
  energy() {
    const sim = view.answers["/api/simulate"];
    if (sim) view.cursors[1] = drawEnergy(view.hosts.energy, sim, view.animation.t);
  },
  spectrum() {
    const sim = view.answers["/api/simulate"];
    if (sim) drawSpectrum(view.hosts.spectrum, sim, view.answers["/api/modes"]);
  },
  map() {
    const map = view.answers["/api/map"];
    if (!map) return;
    const p = si();
    const curve = mapCurve(view.answers["/api/tune"]);
    view.mapCurve = curve;
    view.mapPlot = drawMap(view.hosts.map, map, [p[map.summary.x.parameter], p[map.summary.y.parameter]], curve);
  },
  sweep() {
    const sw = view.answers["/api/sweep"];
    if (sw) drawSweep(view.hosts.sweep, sw, si()[sw.parameter]);
  },
  frf() {
    const f = view.answers["/api/frf"];
    if (f) drawFrf(view.hosts.frf, f);
  },
  tune() {
    const tune = view.answers["/api/tune"];
    const s = view.state;
    const out = drawTune(view.hosts.tune, { tune, vary: s.tv, sweep: view.answers["/api/sweep"], target: s.tb, current: si(), scale: scales() });
    view.tunePlot = out.dragsTarget ? out.plot : null;
    $("#tune-answer").textContent = describe(tune);
    $("#tune-apply").disabled = !(tune && tune.answer);
  },
};

// The order in which a frame draws, and which drawings read which route's answer.
const ORDER = Object.keys(drawers);
const READERS = {
  "/api/modes": ["table", "spectrum", "map", "sweep", "tune"],
  "/api/simulate": ["motion", "history", "energy", "spectrum"],
  "/api/sweep": ["sweep", "tune"],
  "/api/map": ["map"],
  "/api/frf": ["frf"],
  "/api/tune": ["tune", "map"],
};
const FIGURE_OF = { "/api/simulate": ["history", "energy", "spectrum"], "/api/sweep": ["sweep"], "/api/map": ["map"], "/api/frf": ["frf"], "/api/tune": ["tune"] };

// The route whose answer a drawing is mainly of: a drawing is not redrawn
// for another route's answer while its own is on its way (it will be).
const PRIMARY = { table: "/api/modes", motion: "/api/simulate", history: "/api/simulate", energy: "/api/simulate", spectrum: "/api/simulate", map: "/api/map", sweep: "/api/sweep", frf: "/api/frf", tune: "/api/tune" };

// The drawings an accepted answer asks for: name → true when by its own route.
const dirty = new Map();

// The element of each drawing, and the drawings on screen (IntersectionObserver):
// the others are neither asked for nor drawn until they come into view. The
// modal table is always drawn (it is cheap, and its numbers are the page's).
const ELEMENT = { table: "#modal", motion: "#animation-panel", history: "#history", energy: "#energy", spectrum: "#spectrum", map: "#map", sweep: "#sweep", frf: "#frf", tune: "#tune" };
const onScreen = new Set(["table"]);

// The drawings that need each route's answer to be current (the map reads
// /api/tune too when two parameters are varied: its design curve).
const NEEDS = { "/api/simulate": ["motion", "history", "energy", "spectrum"], "/api/sweep": ["sweep", "tune"], "/api/map": ["map"], "/api/frf": ["frf"], "/api/tune": ["tune"] };

/** True when a drawing on screen reads `route` (/api/modes always: the table, the fields). */
function needed(route) {
  if (route === "/api/modes") return true;
  if (route === "/api/tune" && onScreen.has("map") && view.state.tv.length === 2) return true;
  return (NEEDS[route] || []).some((d) => onScreen.has(d));
}

// The routes that vary the model's parameters: a model without parameters
// (numbers only) has no sweep, map or design to ask; its figures say so.
const BY_PARAMETERS = ["/api/sweep", "/api/map", "/api/tune"];

/** False for a route this model cannot be asked (BY_PARAMETERS without parameters). */
function available(route) {
  return view.model.parameters.length > 0 || !BY_PARAMETERS.includes(route);
}

/** The routes whose answers drawing `d` shows (the map's design curve: /api/tune with two varied parameters). */
function routesOf(d) {
  const own = Object.keys(NEEDS).filter((r) => NEEDS[r].includes(d));
  const curve = d === "map" && view.state.tv.length === 2 ? ["/api/tune"] : [];
  return ["/api/modes", ...own, ...curve];
}

/**
 * Resolves once drawing `d` shows the current state: it counts as on screen
 * (its export button was pressed, whether or not the IntersectionObserver
 * has said so yet), its stale routes are asked and their answers drawn, and
 * whatever it still owes is drawn now. An export exports this drawing.
 */
function drawnNow(d) {
  if (!onScreen.has(d)) onScreen.add(d);
  return view.pipeline.settle(routesOf(d)).then(() => render(Scope.Screen));
}

function watchScreen() {
  const byElement = new Map();
  const seen = new IntersectionObserver((entries) => {
    let revealed = false;
    for (const e of entries) {
      const d = byElement.get(e.target);
      if (e.isIntersecting && !onScreen.has(d)) {
        onScreen.add(d);
        revealed = true;
      } else if (!e.isIntersecting && d !== "table") {
        onScreen.delete(d);
      }
    }
    if (!revealed) return;
    view.pipeline.reveal();
    requestAnimationFrame(() => render(Scope.Screen));
  }, { rootMargin: "64px" });
  for (const [d, sel] of Object.entries(ELEMENT)) {
    const el = $(sel);
    byElement.set(el, d);
    seen.observe(el);
  }
}

function accept(route, answer) {
  view.answers[route] = answer;
  for (const id of FIGURE_OF[route] || []) status(id, "");
  if (route === "/api/modes") {
    if (!view.booted) {
      view.booted = true;
      queueMicrotask(() => view.pipeline.ask(ROUTES.filter((r) => r !== "/api/modes"), view.pipeline.started, Scope.All));
    }
    view.pipeline.modelError = null;
    drawChecks($("#check-status"), answer, null);
    view.showParams(answer.parameters);
  }
  for (const d of READERS[route]) {
    // The map reads /api/tune only for a solution curve over its two axes.
    if (d === "map" && route === "/api/tune" && !mapCurve(answer) && !view.mapCurve) continue;
    dirty.set(d, dirty.get(d) || PRIMARY[d] === route);
  }
}

/** The design curve over the map's two axes in `tune`, or null. */
function mapCurve(tune) {
  const map = view.answers["/api/map"];
  return map ? curvePoints(tune, map.summary.x.parameter, map.summary.y.parameter) : null;
}

/** Draws, once each and in ORDER, the drawings on screen (all for Scope.All) the answers changed. */
function render(scope) {
  for (const d of ORDER) {
    if (!dirty.has(d) || (scope !== Scope.All && !onScreen.has(d))) continue;
    const own = dirty.get(d);
    dirty.delete(d);
    if (!own && view.pipeline.pending(PRIMARY[d])) continue;
    const t0 = performance.now();
    try {
      drawers[d]();
      // Its SVG layers into the page now, within the drawing's measure.
      commitAll();
    } catch (e) {
      for (const id of FIGURE_OF[PRIMARY[d]] || []) status(id, `drawing failed: ${e.message}`);
      console.warn(e);
    }
    performance.measure(`draw ${d}`, { start: t0, end: performance.now() });
  }
}

function fail(route, error) {
  if (route === "/api/modes") {
    view.pipeline.modelError = error.message;
    drawChecks($("#check-status"), null, error.message);
    return;
  }
  if (view.pipeline.modelError) return;
  for (const id of FIGURE_OF[route] || []) status(id, error.message);
}

// The address bar follows the state, at most once a second while a drag
// goes on (replaceState is slow and rate-limited by the browser) and at the
// end of a change: once the update is drawn and painted (after the next
// frame), so that it never delays a figure, and at most once per
// HASH_GAP_MS: a run of key presses (each a change that ends) writes the
// address every HASH_GAP_MS and at its end, not at every press (each
// replaceState is work for the browser process, on the cores the next
// move needs).
const HASH_GAP_MS = 400;
let publishTimer = null;
let publishDue = false;
let hashWritten = -Infinity;

function writeHash() {
  clearTimeout(publishTimer);
  publishTimer = null;
  hashWritten = performance.now();
  const hash = toHash(view.state, view.base);
  if (hash === window.location.hash || (hash === "" && window.location.hash === "#")) return;
  history.replaceState(null, "", `${window.location.pathname}${window.location.search}${hash}`);
}

function publishAfterPaint() {
  publishDue = false;
  requestAnimationFrame(() => {
    clearTimeout(publishTimer);
    publishTimer = setTimeout(writeHash, Math.max(0, hashWritten + HASH_GAP_MS - performance.now()));
  });
}

/** `now`: at the end of the update; else within a second. */
function publish(now = false) {
  if (now) {
    publishDue = true;
    if (!view.pipeline.busy()) publishAfterPaint();
  } else if (publishTimer === null) {
    publishTimer = setTimeout(writeHash, 1000);
  }
}

let editing = false;

/** A change of the state: `mutate(state)`; `key` says which routes; phase input|commit. */
function change(key, mutate, phase = "commit", t0 = performance.now()) {
  const before = structuredClone(view.state);
  mutate(view.state);
  if (JSON.stringify(view.state) === JSON.stringify(before)) {
    // A commit of what the last input already asked for (a slider's change
    // event after its input events, a key press on a slider fires both).
    if (phase !== "input") editing = false;
    publish(true);
    return;
  }
  if (!editing) view.history.push(before);
  editing = phase === "input";
  $("#undo").disabled = view.history.empty;
  view.pipeline.ask(routesFor(key, view.state), t0);
  publish(phase !== "input");
}

function restore(state) {
  view.state = state;
  editing = false;
  writeHash();
  rebuildInputs();
  $("#undo").disabled = view.history.empty;
  view.pipeline.ask(ROUTES);
}

function rebuildInputs() {
  const m = view.model;
  view.showParams = buildParams($("#params"), m, (name, text, phase) => change([name], (s) => { s.set[name] = text; }, phase));
  const showStart = buildInitial($("#initial"), m, view.state, (key, i, value, phase) => change(key, (s) => {
    if (key === "start") s.start = value;
    else if (key === "dur") s.dur = value;
    else s[key][i] = value;
    if (key === "start") showStart(value);
  }, phase));
  view.showParams(si());
  for (const sel of document.querySelectorAll("select[data-state-key]")) sel.value = String(view.state[sel.dataset.stateKey]);
  $("#tune-target").value = String(view.state.tb);
  for (const box of document.querySelectorAll("input[data-tune-vary]")) box.checked = view.state.tv.includes(box.dataset.tuneVary);
}

function setTarget(tb, phase) {
  if (!(tb > 0)) return;
  $("#tune-target").value = String(Number(tb.toPrecision(4)));
  change("tb", (s) => { s.tb = Number(tb.toPrecision(4)); }, phase);
}

function wireFigures() {
  const m = view.model;
  const names = m.parameters.map((p) => p.name);
  view.hosts = buildFigures(m.damped);
  chooser("map", "x", names, "mx", (v) => change("mx", (s) => { s.mx = v; }));
  chooser("map", "y", names, "my", (v) => change("my", (s) => { s.my = v; }));
  chooser("map", "cells per axis", ["50", "100", "200"], "mn", (v) => change("mn", (s) => { s.mn = Number(v); }));
  chooser("map", "quantity", ["beat-period", "frequency1", "frequency2", "beat-frequency", "separation"], "q", (v) => change("q", (s) => { s.q = v; }));
  chooser("sweep", "parameter", names, "sw", (v) => change("sw", (s) => { s.sw = v; }));
  chooser("frf", "force on", m.coordinates, "fin", (v) => change("fin", (s) => { s.fin = v; }));
  view.hosts.map.addEventListener("click", (e) => {
    const at = view.mapPlot && view.mapPlot.dataAt(e);
    const map = view.answers["/api/map"];
    if (!at || !map) return;
    const [xp, yp] = [map.summary.x, map.summary.y].map((a) => m.parameters.find((p) => p.name === a.parameter));
    change([xp.name, yp.name], (s) => {
      s.set[xp.name] = withUnit(String(Number(at.x.toPrecision(5))), xp.unit);
      s.set[yp.name] = withUnit(String(Number(at.y.toPrecision(5))), yp.unit);
    });
  });
  // The keyboard's map: arrows move the current point by one cell.
  view.hosts.map.tabIndex = 0;
  view.hosts.map.setAttribute("aria-label", "beat-period map: arrow keys move the current point by one cell");
  view.hosts.map.addEventListener("keydown", (e) => {
    const step = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowDown: [0, -1], ArrowUp: [0, 1] }[e.key];
    const map = view.answers["/api/map"];
    if (!step || !map) return;
    e.preventDefault();
    const p = si();
    const axes = [map.summary.x, map.summary.y];
    const next = axes.map((a, k) => {
      const v = a.values;
      let i = 0;
      for (let j = 1; j < v.length; j += 1) if (Math.abs(v[j] - p[a.parameter]) < Math.abs(v[i] - p[a.parameter])) i = j;
      return v[Math.min(v.length - 1, Math.max(0, i + step[k]))];
    });
    const [xp, yp] = axes.map((a) => m.parameters.find((q) => q.name === a.parameter));
    change([xp.name, yp.name], (s) => {
      s.set[xp.name] = withUnit(String(Number(next[0].toPrecision(5))), xp.unit);
      s.set[yp.name] = withUnit(String(Number(next[1].toPrecision(5))), yp.unit);
    });
  });
  const tuneBar = $("#tune .toolbar");
  const target = document.createElement("input");
  Object.assign(target, { type: "text", id: "tune-target", size: 6, inputMode: "decimal" });
  target.setAttribute("aria-label", "target beat period in s");
  const label = document.createElement("label");
  label.append("target T_b ", target, " s");
  tuneBar.prepend(label);
  target.addEventListener("change", () => setTarget(Number(target.value), "commit"));
  const vary = document.createElement("span");
  vary.className = "vary";
  vary.append("vary (1 or 2): ");
  for (const n of names) {
    const l = document.createElement("label");
    const box = document.createElement("input");
    box.type = "checkbox";
    box.dataset.tuneVary = n;
    box.addEventListener("change", () => {
      const next = [...document.querySelectorAll("input[data-tune-vary]:checked")].map((b) => b.dataset.tuneVary);
      if (next.length < 1 || next.length > 2) {
        box.checked = !box.checked;
        return;
      }
      change("tv", (s) => { s.tv = next; });
    });
    l.append(box, ` ${n} `);
    vary.append(l);
  }
  tuneBar.append(vary);
  const apply = $("#tune-apply");
  apply.addEventListener("click", () => {
    const a = view.answers["/api/tune"] && view.answers["/api/tune"].answer;
    if (!a) return;
    change(Object.keys(a.parameters_si), (s) => {
      for (const [k, v] of Object.entries(a.parameters_si)) {
        const p = m.parameters.find((q) => q.name === k);
        s.set[k] = withUnit(String(v), p ? p.unit : "");
      }
    });
  });
  let dragging = false;
  const drag = (e, phase) => {
    const at = view.tunePlot && view.tunePlot.dataAt(e);
    if (at) setTarget(at.y, phase);
  };
  view.hosts.tune.addEventListener("pointerdown", (e) => { dragging = Boolean(view.tunePlot); if (dragging) drag(e, "input"); });
  view.hosts.tune.addEventListener("pointermove", (e) => dragging && drag(e, "input"));
  window.addEventListener("pointerup", (e) => { if (dragging) { dragging = false; drag(e, "commit"); } });
  document.addEventListener("click", (e) => {
    const b = e.target.closest("button[data-export]");
    if (!b) return;
    const run = b.dataset.export === "png" ? exportPng : exportSvg;
    const id = b.dataset.figure;
    drawnNow(id).then(() => run(id)).catch((err) => status(id, `export failed: ${err.message}`));
  });
}

function wireHeader() {
  const a = view.animation;
  const play = $("#play");
  const setPlay = (on) => {
    a.play(on);
    play.textContent = on ? "Pause" : "Play";
    play.setAttribute("aria-pressed", String(on));
  };
  play.addEventListener("click", () => setPlay(!a.playing));
  $("#step").addEventListener("click", () => { setPlay(false); a.step(); });
  const speed = $("#speed");
  const speedText = $("#speed-value");
  const setSpeed = () => {
    a.speed = 10 ** (Number(speed.value) / 2);
    speedText.textContent = `${Number(a.speed.toPrecision(2))}×`;
  };
  speed.value = String(view.state.sp);
  setSpeed();
  speed.addEventListener("input", setSpeed);
  speed.addEventListener("change", () => change("sp", (s) => { s.sp = Number(speed.value); }));
  a.onTime = (t) => {
    for (const p of view.cursors || []) p.cursor(t);
  };
  $("#reset").addEventListener("click", () => { view.history.push(view.state); restore(structuredClone(view.base)); });
  $("#undo").addEventListener("click", () => { const s = view.history.pop(); if (s) restore(s); });
  $("#export-toml").addEventListener("click", () => exportToml(view.model.model.replace(/\.toml$/, ""), view.state.set).catch((e) => drawChecks($("#check-status"), null, `TOML export: ${e.message}`)));
  $("#export-json").addEventListener("click", () => view.pipeline.everything().then(() => exportJson(view.model.model.replace(/\.toml$/, ""), { model: view.model, state: view.state, ...Object.fromEntries(Object.entries(view.answers).map(([k, v]) => [k.replace("/api/", ""), v])) })));
  installKeys({ play: () => setPlay(!a.playing), step: () => $("#step").click(), undo: () => $("#undo").click() });
}

async function main() {
  try {
    view.model = await getJson("/api/model");
  } catch (e) {
    document.body.dataset.state = "error";
    $("#check-status").textContent = `Cannot load the model: ${e.message}`;
    return;
  }
  setConcurrency(view.model.limits && view.model.limits.max_analyses);
  $("#model-name").textContent = view.model.model;
  document.title = `beatlab explorer: ${view.model.model}`;
  view.base = defaults(view.model);
  view.state = fromHash(window.location.hash, view.base, view.model);
  view.animation = new Animation($("#animation"));
  view.pipeline = new Pipeline({ accept, render, fail, current, needed, available });
  view.pipeline.onReady = () => {
    if (publishDue) publishAfterPaint();
  };
  wireFigures();
  for (const route of BY_PARAMETERS.filter((r) => !available(r))) {
    for (const id of FIGURE_OF[route]) status(id, `${view.model.model} has no parameters to vary: give the model a [parameters] table to sweep, map or tune them.`);
  }
  wireHeader();
  watchScreen();
  rebuildInputs();
  $("#undo").disabled = true;
  view.pipeline.ask(["/api/modes"]);
  window.addEventListener("hashchange", () => restore(fromHash(window.location.hash, view.base, view.model)));
}

main();

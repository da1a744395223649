// The view's state: what the user chose (parameter overrides as text, the
// start of the motion, the figures' choices), its URL form and undo.
//
// The state lives in the URL's hash (`#c1=2500+N%2Fm&x0=0.01,0&mx=c1&…`), so
// a view is shared by copying the address; the query keeps `?token=`. The
// hash is rewritten with history.replaceState (no history entry per slider
// step); Undo walks back a stack of earlier states, one per committed change
// (a whole slider drag is one change).

/** How the motion starts: initial conditions, or amplitudes and phases per mode. */
export const Start = Object.freeze({ Initial: "initial", Modal: "modal" });

const KEYS = ["x0", "v0", "amp", "phase", "start", "dur", "mx", "my", "mn", "q", "sw", "fin", "tb", "tv", "sp"];

export function defaults(model) {
  const n = model.coordinates.length;
  const stiff = model.parameters.filter((p) => p.dimension === "stiffness").map((p) => p.name);
  const names = model.parameters.map((p) => p.name);
  // The map's axes: two different parameters, stiffnesses first (the paper's c1 and c3).
  const order = [...stiff, ...names.filter((x) => !stiff.includes(x))];
  const pick = (i) => order[Math.min(i, order.length - 1)];
  return {
    set: {},
    start: Start.Initial,
    x0: Array.from({ length: n }, (_, i) => (i === 0 ? 0.01 : 0)),
    v0: Array.from({ length: n }, () => 0),
    amp: Array.from({ length: n }, (_, i) => (i === 0 ? 0.01 : 0)),
    phase: Array.from({ length: n }, () => 0),
    dur: 10,
    mx: pick(0),
    my: stiff.length > 2 ? stiff[2] : pick(1),
    // (a model with one parameter has no map: the server says so in #map)
    mn: 100,
    q: "beat-period",
    sw: stiff.length > 2 ? stiff[2] : pick(0),
    fin: model.coordinates[0],
    tb: 4,
    // (none for a model without parameters: it has no design to ask)
    tv: order.length ? [stiff.length > 2 ? stiff[2] : pick(0)] : [],
    sp: 0,
  };
}

const numbers = (text, n, fallback) => {
  const a = text.split(",").map(Number);
  return a.length === n && a.every(Number.isFinite) ? a : fallback;
};

/** The state the hash describes, over `base` (unknown names ignored). */
export function fromHash(hash, base, model) {
  const s = structuredClone(base);
  const q = new URLSearchParams(hash.replace(/^#/, ""));
  const names = new Set(model.parameters.map((p) => p.name));
  const n = model.coordinates.length;
  for (const [k, v] of q) {
    if (names.has(k)) s.set[k] = v;
    else if (k === "x0" || k === "v0" || k === "amp" || k === "phase") s[k] = numbers(v, n, s[k]);
    else if (k === "start") s.start = v === Start.Modal ? Start.Modal : Start.Initial;
    else if (k === "tv") s.tv = v.split(",").filter((x) => names.has(x)).slice(0, 2);
    else if (k === "mx" || k === "my" || k === "sw") s[k] = names.has(v) ? v : s[k];
    else if (k === "fin") s.fin = v;
    else if (k === "q") s.q = v;
    else if (k === "dur" || k === "mn" || k === "tb" || k === "sp") {
      const x = Number(v);
      if (Number.isFinite(x)) s[k] = x;
    }
  }
  if (!s.tv.length) s.tv = base.tv;
  return s;
}

/** The hash of a state: only what differs from `base`. */
export function toHash(s, base) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(s.set)) q.set(k, v);
  for (const k of KEYS) {
    const a = JSON.stringify(s[k]);
    if (a !== JSON.stringify(base[k])) q.set(k, Array.isArray(s[k]) ? s[k].join(",") : String(s[k]));
  }
  const text = q.toString();
  return text ? `#${text}` : "";
}

/** Undo: earlier states, newest last (bounded). */
export class History {
  constructor(limit = 200) {
    this.stack = [];
    this.limit = limit;
  }
  push(state) {
    const text = JSON.stringify(state);
    if (this.stack[this.stack.length - 1] !== text) this.stack.push(text);
    if (this.stack.length > this.limit) this.stack.shift();
  }
  pop() {
    const text = this.stack.pop();
    return text === undefined ? null : JSON.parse(text);
  }
  get empty() {
    return this.stack.length === 0;
  }
}

// The animation (#animation): the motion x(t) of /api/simulate played back.
//
// For the paper's preset (drawing "paper") its Fig. 1: carts m1 and m2 on
// springs c1, c2 to the walls, and the rigid body m3 of radius R rolling on
// the ground on spring c3, its centre at x1 + x2/2 (the paper's kinematics,
// Eq. 1); for any other model (drawing "chain") one block per coordinate in a
// row with springs between neighbours and to the walls. Displacements are
// magnified (the largest |x| drawn as 36 px; the factor is shown). The clock
// is the page's; a sample is found by interpolating between the API's
// samples (drawing geometry only). `data-time` carries the time, s.

import { el, palette } from "./plot.js";

const W = 640;
const H = 230;

function spring(x0, x1, y, coils = 8, amp = 7) {
  const n = coils * 2;
  let d = `M${x0},${y}`;
  const lead = Math.min(8, Math.abs(x1 - x0) / 6);
  const a = x0 + Math.sign(x1 - x0) * lead;
  const b = x1 - Math.sign(x1 - x0) * lead;
  d += `L${a},${y}`;
  for (let i = 1; i < n; i += 1) d += `L${a + ((b - a) * i) / n},${y + (i % 2 ? -amp : amp)}`;
  return `${d}L${b},${y}L${x1},${y}`;
}

export class Animation {
  constructor(host) {
    this.host = host;
    this.sim = null;
    this.t = 0;
    this.playing = false;
    this.speed = 1;
    this.last = null;
    this.frame = this.frame.bind(this);
  }

  /** New data: `sim` the /api/simulate answer; `model` /api/model. */
  setData(sim, model) {
    this.sim = sim;
    this.model = model;
    const n = sim.x.length;
    let top = 0;
    for (const row of sim.x) for (const v of row) if (Math.abs(v) > top) top = Math.abs(v);
    this.gain = top > 0 ? 36 / top : 1;
    this.duration = sim.time_s[sim.time_s.length - 1] || 0;
    this.dt = sim.time_s.length > 1 ? sim.time_s[1] - sim.time_s[0] : 0.01;
    if (this.t > this.duration) this.t = 0;
    // The drawing is built once per model and theme; new data only move it.
    const c = palette();
    if (this.builtFor !== c || this.builtN !== n) {
      this.build(n);
      this.builtFor = c;
      this.builtN = n;
    }
    this.draw();
  }

  build(n) {
    const c = palette();
    this.c = c;
    const svg = el("svg", { viewBox: `0 0 ${W} ${H}`, role: "img", "aria-label": "animation of the motion", "font-family": "system-ui, sans-serif", "font-size": 12 });
    el("rect", { x: 0, y: 0, width: W, height: H, fill: c.bg }, svg);
    const hatch = (x, y0, y1) => el("path", { d: `M${x},${y0}L${x},${y1}`, stroke: c.muted, "stroke-width": 4 }, svg);
    this.ground = 200;
    el("path", { d: `M20,${this.ground}L${W - 20},${this.ground}`, stroke: c.muted, "stroke-width": 2 }, svg);
    hatch(22, 30, this.ground);
    hatch(W - 22, 30, this.ground);
    this.parts = [];
    this.paper = this.model.drawing === "paper" && n === 2;
    if (this.paper) {
      const cart = (label, color) => {
        const g = el("g", {}, svg);
        el("rect", { x: -32, y: -22, width: 64, height: 36, rx: 4, fill: color, opacity: 0.85 }, g);
        el("circle", { cx: -18, cy: 20, r: 6, fill: c.fg }, g);
        el("circle", { cx: 18, cy: 20, r: 6, fill: c.fg }, g);
        el("text", { x: 0, y: 2, "text-anchor": "middle", fill: c.bg, "font-weight": 600 }, g).textContent = label;
        return g;
      };
      el("path", { d: `M${W / 2 - 140},${96}L${W / 2 + 140},${96}`, stroke: c.muted, "stroke-width": 2 }, svg);
      this.s1 = el("path", { fill: "none", stroke: c.fg, "stroke-width": 1.5 }, svg);
      this.s2 = el("path", { fill: "none", stroke: c.fg, "stroke-width": 1.5 }, svg);
      this.s3 = el("path", { fill: "none", stroke: c.fg, "stroke-width": 1.5 }, svg);
      this.cart1 = cart("m1", c.series[0]);
      this.cart2 = cart("m2", c.series[1]);
      this.body = el("g", {}, svg);
      el("circle", { cx: 0, cy: 0, r: 34, fill: c.series[2], opacity: 0.8 }, this.body);
      this.spoke = el("path", { d: "M0,0L0,-34", stroke: c.bg, "stroke-width": 3 }, this.body);
      el("circle", { cx: 0, cy: 0, r: 4, fill: c.bg }, this.body);
      el("text", { x: 0, y: 18, "text-anchor": "middle", fill: c.bg, "font-weight": 600 }, this.body).textContent = "m3";
      for (const [x, y, t] of [[90, 62, "c1"], [W - 110, 62, "c2"], [90, 150, "c3"]]) {
        el("text", { x, y, fill: c.muted }, svg).textContent = t;
      }
    } else {
      const span = W - 44;
      this.pitch = span / (n + 1);
      this.block = Math.max(2, Math.min(60, this.pitch * 0.6));
      this.springs = Array.from({ length: n + 1 }, () => el("path", { fill: "none", stroke: c.fg, "stroke-width": n > 30 ? 0.7 : 1.5 }, svg));
      this.blocks = Array.from({ length: n }, (_, i) => {
        const g = el("g", {}, svg);
        el("rect", { x: -this.block / 2, y: -22, width: this.block, height: 44, rx: 3, fill: c.series[i % c.series.length], opacity: 0.85 }, g);
        if (n <= 12) el("text", { x: 0, y: 40, "text-anchor": "middle", fill: c.fg }, g).textContent = this.model.coordinates[i];
        return g;
      });
    }
    this.gainText = el("text", { x: 30, y: 20, fill: c.muted }, svg);
    this.clock = el("text", { x: W - 30, y: 20, fill: c.fg, "text-anchor": "end" }, svg);
    this.host.replaceChildren(svg);
  }

  /** x at the current time (linear between samples). */
  sample() {
    const { time_s: ts, x } = this.sim;
    const f = this.t / this.dt;
    const i = Math.min(ts.length - 2, Math.max(0, Math.floor(f)));
    const w = Math.min(1, Math.max(0, f - i));
    return x.map((row) => row[i] * (1 - w) + row[i + 1] * w);
  }

  draw() {
    if (!this.sim || this.sim.time_s.length < 2) return;
    const x = this.sample().map((v) => v * this.gain);
    if (this.paper) {
      const y1 = 74;
      const p1 = 200 + x[0];
      const p2 = W - 200 + x[1];
      this.cart1.setAttribute("transform", `translate(${p1},${y1})`);
      this.cart2.setAttribute("transform", `translate(${p2},${y1})`);
      this.s1.setAttribute("d", spring(24, p1 - 32, y1));
      this.s2.setAttribute("d", spring(p2 + 32, W - 24, y1));
      const r = 34;
      const pc = W / 2 + x[0] + x[1] / 2;
      const yc = this.ground - r;
      this.body.setAttribute("transform", `translate(${pc},${yc})`);
      this.spoke.setAttribute("transform", `rotate(${((x[0] + x[1] / 2) / r) * (180 / Math.PI)})`);
      this.s3.setAttribute("d", spring(24, pc, yc, 10));
    } else {
      const y = 140;
      const pos = x.map((v, i) => 22 + this.pitch * (i + 1) + v);
      const hb = this.block / 2;
      this.blocks.forEach((g, i) => g.setAttribute("transform", `translate(${pos[i]},${y})`));
      this.springs.forEach((s, i) => {
        const a = i === 0 ? 24 : pos[i - 1] + hb;
        const b = i === pos.length ? W - 24 : pos[i] - hb;
        s.setAttribute("d", spring(a, b, y, pos.length > 30 ? 2 : 6, pos.length > 30 ? 4 : 7));
      });
    }
    this.gainText.textContent = `displacements × ${Number((this.gain / 3780).toPrecision(2))} (on screen)`;
    this.clock.textContent = `t = ${this.t.toFixed(3)} s`;
    this.host.setAttribute("data-time", this.t.toFixed(4));
  }

  advance(seconds) {
    if (!(this.duration > 0)) return;
    this.t = (this.t + seconds) % this.duration;
    if (this.t < 0) this.t += this.duration;
    this.draw();
    if (this.onTime) this.onTime(this.t);
  }

  frame(now) {
    if (!this.playing) return;
    if (this.last !== null) this.advance(((now - this.last) / 1000) * this.speed);
    this.last = now;
    requestAnimationFrame(this.frame);
  }

  play(on) {
    this.playing = on;
    this.last = null;
    if (on) requestAnimationFrame(this.frame);
  }

  /** One step: 1/30 s of simulated time at the current speed (at least one sample). */
  step() {
    this.play(false);
    this.advance(Math.max(this.dt, this.speed / 30));
  }
}

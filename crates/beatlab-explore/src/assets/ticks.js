// Axis geometry: scales and "nice" ticks (1, 2, 5 × 10^k steps; decades on
// log axes), and the short number text of tick labels and readouts.
// Drawing geometry only: no quantity of the model is computed here.

/** A linear or logarithmic map from data [d0, d1] to pixels [p0, p1]. */
export class Scale {
  constructor(kind, d0, d1, p0, p1) {
    this.kind = kind === "log" && d0 > 0 && d1 > 0 ? "log" : "linear";
    if (!(d1 > d0)) {
      const pad = d0 === 0 ? 1 : Math.abs(d0) * 0.05;
      d0 -= pad;
      d1 += pad;
    }
    this.d0 = d0;
    this.d1 = d1;
    this.p0 = p0;
    this.p1 = p1;
    this.t = this.kind === "log" ? Math.log10 : (v) => v;
    this.u0 = this.t(d0);
    this.u1 = this.t(d1);
  }
  px(v) {
    return this.p0 + ((this.t(v) - this.u0) / (this.u1 - this.u0)) * (this.p1 - this.p0);
  }
  value(px) {
    const u = this.u0 + ((px - this.p0) / (this.p1 - this.p0)) * (this.u1 - this.u0);
    return this.kind === "log" ? 10 ** u : u;
  }
  ticks(count = 6) {
    return this.kind === "log" ? logTicks(this.d0, this.d1) : niceTicks(this.d0, this.d1, count);
  }
}

/** Ticks at multiples of a 1, 2 or 5 × 10^k step inside [lo, hi]. */
export function niceTicks(lo, hi, count = 6) {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return [lo];
  const raw = span / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) || 10 * mag;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
    out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  }
  return out;
}

/** Decades (and 2, 5 within when fewer than three decades) inside [lo, hi]. */
export function logTicks(lo, hi) {
  const out = [];
  const k0 = Math.floor(Math.log10(lo));
  const k1 = Math.ceil(Math.log10(hi));
  const within = k1 - k0 <= 3 ? [1, 2, 5] : [1];
  for (let k = k0; k <= k1; k += 1) {
    for (const m of within) {
      const v = m * 10 ** k;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push(v);
    }
  }
  return out.length >= 2 ? out : niceTicks(lo, hi, 4);
}

/** Short text for a tick or readout: 4 significant digits, no trailing zeros. */
export function short(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return "–";
  if (!Number.isFinite(v)) return v > 0 ? "∞" : "−∞";
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) {
    return v.toExponential(2).replace(/\.?0+e/, "e").replace("e+", "e");
  }
  return String(Number(v.toPrecision(4)));
}

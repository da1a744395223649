// Contour lines of a grid by marching squares.
//
// `values` is row-major (ny rows of nx columns, row i = y[i]); non-finite or
// null cells (a degenerate T_b = inf) leave their squares out. A square's
// corners are classified above/below the level, the crossing on each edge is
// placed by linear interpolation, and the two saddle cases are resolved by
// the mean of the four corners. Segments come back in fractional grid
// coordinates [column, row], which the caller maps onto its axes.

// Edges: 0 bottom (c00–c10), 1 right (c10–c11), 2 top (c01–c11), 3 left (c00–c01).
// For each 4-bit case (bit 0: c00, 1: c10, 2: c11, 3: c01 above) the edge pairs.
const CASES = [
  [], [[3, 0]], [[0, 1]], [[3, 1]], [[1, 2]], null, [[0, 2]], [[3, 2]],
  [[2, 3]], [[0, 2]], null, [[1, 2]], [[1, 3]], [[0, 1]], [[3, 0]], [],
];

/** The crossing of `level` on edge `e` of the square at column c, row r. */
function crossing(e, c, r, v00, v10, v01, v11, level) {
  switch (e) {
    case 0: return [c + (level - v00) / (v10 - v00), r];
    case 1: return [c + 1, r + (level - v10) / (v11 - v10)];
    case 2: return [c + (level - v01) / (v11 - v01), r + 1];
    default: return [c, r + (level - v00) / (v01 - v00)];
  }
}

// The saddles' edge pairs: centre above (the corners below cut off) or below.
const SADDLE = {
  5: [[[0, 1], [2, 3]], [[3, 0], [1, 2]]],
  10: [[[3, 0], [1, 2]], [[0, 1], [2, 3]]],
};

/** Segments [[c, r], [c, r]] of the level `level` through `values` (ny × nx). */
export function contour(values, nx, ny, level) {
  const out = [];
  for (let r = 0; r + 1 < ny; r += 1) {
    const row = r * nx;
    for (let c = 0; c + 1 < nx; c += 1) {
      const v00 = values[row + c];
      const v10 = values[row + c + 1];
      const v01 = values[row + nx + c];
      const v11 = values[row + nx + c + 1];
      // (Number.isFinite is false for null: a degenerate cell)
      if (!Number.isFinite(v00) || !Number.isFinite(v10) || !Number.isFinite(v01) || !Number.isFinite(v11)) continue;
      const k = (v00 > level ? 1 : 0) | (v10 > level ? 2 : 0) | (v11 > level ? 4 : 0) | (v01 > level ? 8 : 0);
      if (k === 0 || k === 15) continue;
      let pairs = CASES[k];
      if (pairs === null) pairs = SADDLE[k][(v00 + v10 + v01 + v11) / 4 > level ? 0 : 1];
      for (const [a, b] of pairs) out.push([crossing(a, c, r, v00, v10, v01, v11, level), crossing(b, c, r, v00, v10, v01, v11, level)]);
    }
  }
  return out;
}

/**
 * Contour levels inside (lo, hi): 1-2-5 steps of the value, or with `log`
 * the values 1, 2, 5 × 10^k (only 10^k when that gives more than `count`).
 */
export function levels(lo, hi, log, count = 8) {
  if (!(hi > lo)) return [];
  if (log) {
    const out = [];
    const all = [];
    for (let k = Math.floor(Math.log10(lo)); k <= Math.ceil(Math.log10(hi)); k += 1) {
      for (const m of [1, 2, 5]) {
        const v = m * 10 ** k;
        if (v > lo && v < hi) (m === 1 ? out : all).push(v);
      }
    }
    const both = [...out, ...all].sort((a, b) => a - b);
    return both.length <= count ? both : out;
  }
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v < hi; v += step) {
    if (v > lo) out.push(Number(v.toPrecision(12)));
  }
  return out;
}

// Polylines decimated to the pixel: of the points that fall in one device
// pixel column, only the first, the lowest, the highest and the last are
// kept, in their order along the line (the "M4" reduction). The drawn line
// then covers exactly the pixels the full line covers in every column — the
// envelope, the peaks and the column's entry and exit are exact to the
// pixel — and a line never has more than 4 points per column, whatever the
// length of the record. Non-finite values (and null) break the line.
//
// Coordinates are the figure's own units (its viewBox); `perUnit` is how
// many device pixels one unit spans. Drawing geometry only.

/**
 * The runs of a polyline through (px[i], py[i]) (already in figure units),
 * each a flat [x0, y0, x1, y1, …] array, reduced to at most 4 points per
 * device pixel column (`perUnit` device pixels per unit; 0 keeps every point).
 */
export function runs(px, py, perUnit) {
  const out = [];
  let run = null;
  // The bucket of the current column: first, min, max, last as indices.
  let col = NaN;
  let first = -1;
  let lo = -1;
  let hi = -1;
  let last = -1;
  // first ≤ lo, hi ≤ last: the four in order, each once.
  const flush = () => {
    if (first < 0) return;
    const a = lo < hi ? lo : hi;
    const b = lo < hi ? hi : lo;
    run.push(px[first], py[first]);
    if (a !== first) run.push(px[a], py[a]);
    if (b !== a && b !== first) run.push(px[b], py[b]);
    if (last !== b && last !== first) run.push(px[last], py[last]);
    first = -1;
  };
  for (let i = 0; i < px.length; i += 1) {
    const x = px[i];
    const y = py[i];
    if (!Number.isFinite(x) || !Number.isFinite(y)) {
      flush();
      if (run && run.length) out.push(run);
      run = null;
      col = NaN;
      continue;
    }
    if (!run) run = [];
    const c = perUnit > 0 ? Math.floor(x * perUnit) : i;
    if (c !== col || first < 0) {
      flush();
      col = c;
      first = i;
      lo = i;
      hi = i;
    } else {
      if (y < py[lo]) lo = i;
      if (y > py[hi]) hi = i;
    }
    last = i;
  }
  flush();
  if (run && run.length) out.push(run);
  return out;
}

/** Traces `runs` on a 2D context (moveTo/lineTo; the caller strokes). */
export function trace(ctx, list) {
  for (const r of list) {
    ctx.moveTo(r[0], r[1]);
    for (let k = 2; k < r.length; k += 2) ctx.lineTo(r[k], r[k + 1]);
  }
}

/** The SVG path data of `runs` (0.1 unit precision). */
export function pathData(list) {
  let d = "";
  for (const r of list) {
    for (let k = 0; k < r.length; k += 2) d += `${k ? "L" : "M"}${r[k].toFixed(1)},${r[k + 1].toFixed(1)}`;
  }
  return d;
}

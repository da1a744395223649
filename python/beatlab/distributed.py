"""Maps, Monte Carlo samples and multistarts spread over a Dask cluster.

Maps go in blocks of rows:

``Model.map(..., rows=(start, stop))`` computes rows ``start:stop`` of a map
exactly as the whole map computes them, so blocks computed on different
workers and stacked are bit-for-bit the single-process result.

>>> from dask.distributed import Client, LocalCluster          # doctest: +SKIP
>>> import numpy as np, beatlab
>>> from beatlab.distributed import map_blocks
>>> with LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cluster, \\
...         Client(cluster) as client:                           # doctest: +SKIP
...     m = beatlab.Model.preset("paper")
...     xs = ys = np.linspace(100.0, 2000.0, 400)
...     tb = map_blocks(client, m, "c1", xs, "c2", ys, blocks=8)
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np

from ._beatlab import Model

__all__ = ["map_blocks", "row_blocks", "tolerances", "tune"]


def row_blocks(rows: int, blocks: int) -> list[tuple[int, int]]:
    """``blocks`` contiguous (start, stop) row ranges covering ``range(rows)``,
    as equal as possible (fewer when ``rows < blocks``)."""
    if rows < 1 or blocks < 1:
        raise ValueError(f"rows = {rows}, blocks = {blocks}: both must be ≥ 1")
    edges = np.linspace(0, rows, min(blocks, rows) + 1).round().astype(int)
    return [(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:]) if b > a]


def _rows(model: Model, x: str, xs: np.ndarray, y: str, ys: np.ndarray,
          quantity: str, rows: tuple[int, int]) -> np.ndarray:
    return model.map(x, xs, y, ys, quantity=quantity, rows=rows)


def map_blocks(client: Any, model: Model, x: str, xs: Sequence[float], y: str,
               ys: Sequence[float], quantity: str = "beat-period",
               blocks: Optional[int] = None) -> np.ndarray:
    """The map of ``quantity`` over ``xs`` × ``ys`` (shape (len(ys), len(xs)))
    computed on the workers of the ``dask.distributed`` ``client`` in
    ``blocks`` row blocks (default: two per worker thread), gathered in order.

    The model travels to the workers by pickling; matrix files a model reads
    must be visible to them at the same paths.
    """
    xs = np.ascontiguousarray(xs, dtype=np.float64)
    ys = np.ascontiguousarray(ys, dtype=np.float64)
    if blocks is None:
        blocks = max(1, 2 * sum(client.nthreads().values()))
    parts = row_blocks(len(ys), blocks)
    # hash=False: fresh keys, so that a later call with the same arrays does
    # not race the release of this call's.
    mx, px, py = client.scatter([model, xs, ys], broadcast=True, hash=False)
    futures = [client.submit(_rows, mx, x, px, y, py, quantity, r, pure=False)
               for r in parts]
    return np.vstack(client.gather(futures))


def _samples(model: Model, tolerances: dict, distribution: str, seed: int,
             rows: tuple[int, int]) -> np.ndarray:
    return model.tolerance_samples(tolerances, rows[0], rows[1],
                                   distribution=distribution, seed=seed)


def tolerances(client: Any, model: Model, tolerances: dict,
               distribution: str = "normal", samples: int = 100_000, seed: int = 0,
               limits: Sequence[str] = (), blocks: Optional[int] = None) -> dict:
    """``model.tolerances(...)`` with the Monte Carlo samples computed on the
    workers of the ``dask.distributed`` ``client``, in ``blocks`` ranges of
    sample indices (default: two per worker thread).

    Sample i is a function of (seed, i) alone (a counter-based generator,
    docs/METHODS.md), so the ranges joined in order are the samples of the
    local run, and the statistics — computed once, on the client, from the
    joined table — equal ``model.tolerances(...)`` bit for bit.
    """
    if blocks is None:
        blocks = max(1, 2 * sum(client.nthreads().values()))
    parts = row_blocks(samples, blocks)
    mt = client.scatter(model, broadcast=True, hash=False)
    futures = [client.submit(_samples, mt, dict(tolerances), distribution, seed, r,
                             pure=False) for r in parts]
    table = np.vstack(client.gather(futures))
    return model.tolerances(tolerances, distribution=distribution, samples=samples,
                            seed=seed, limits=list(limits), sampled=table)


def _ends(model: Model, vary: list, targets: list, starts: int, seed: Optional[int],
          part: tuple[int, int]) -> dict:
    return model.tune_ends(vary, targets, part[0], part[1], starts=starts, seed=seed)


def tune(client: Any, model: Model, vary: Sequence[str], targets: Sequence[str],
         starts: Optional[int] = None, seed: Optional[int] = None,
         blocks: Optional[int] = None) -> dict:
    """``model.tune(vary, targets, starts, seed)`` with the multistart's
    Levenberg–Marquardt solves run on the workers of the ``dask.distributed``
    ``client``, in ``blocks`` ranges of start indices (default: two per
    worker thread; ``starts`` default 16, as ``Model.tune``).

    Each start's end is a function of (seed, start index) alone, so the
    ranges joined are the ends of the local run; the merge — the projections
    to the minimum-change point, the basins, the distinct-solution rule, the
    curve — is the library's own (``Model.tune(..., ends=...)``), run once on
    the client, and the result equals ``model.tune(...)`` bit for bit.
    """
    starts = 16 if starts is None else max(1, int(starts))
    if blocks is None:
        blocks = max(1, 2 * sum(client.nthreads().values()))
    vary, targets = list(vary), list(targets)
    parts = row_blocks(starts, blocks)
    mt = client.scatter(model, broadcast=True, hash=False)
    futures = [client.submit(_ends, mt, vary, targets, starts, seed, p, pure=False)
               for p in parts]
    joined: dict = {}
    for part in client.gather(futures):
        for key, column in part.items():
            joined.setdefault(key, []).extend(column)
    return model.tune(vary, targets, starts=starts, seed=seed, ends=joined)

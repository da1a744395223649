"""A map split into row blocks on a dask.distributed LocalCluster of worker
processes equals the single-process map, bit for bit (docs/GUIDE.md)."""

import numpy as np
import pytest

import beatlab
from beatlab.distributed import map_blocks, row_blocks

distributed = pytest.importorskip("dask.distributed", reason="needs dask[distributed]")


def test_row_blocks_cover_the_rows_once():
    for rows, blocks in ((10, 3), (7, 7), (3, 8), (1000, 16)):
        parts = row_blocks(rows, blocks)
        assert parts[0][0] == 0 and parts[-1][1] == rows
        assert all(a < b for a, b in parts)
        assert all(p[1] == q[0] for p, q in zip(parts, parts[1:]))
        assert len(parts) == min(rows, blocks)
    with pytest.raises(ValueError):
        row_blocks(0, 2)


def test_map_on_a_local_cluster_equals_the_single_process_map(models):
    xs = np.linspace(100.0, 2000.0, 120)
    ys = np.geomspace(150.0, 3000.0, 90)
    paper = beatlab.Model.preset("paper")
    three = beatlab.Model.load(models / "three-mass.toml")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        got = map_blocks(client, paper, "c1", xs, "c2", ys, blocks=7)
        got3 = map_blocks(client, three, "k1", xs, "k2", ys, quantity="separation")
        pids = client.run(lambda: __import__("os").getpid())
    assert len(set(pids.values())) == 2  # two worker processes
    np.testing.assert_array_equal(got, paper.map("c1", xs, "c2", ys))
    np.testing.assert_array_equal(got3, three.map("k1", xs, "k2", ys, quantity="separation"))


class _Synchronous:
    """The part of a dask.distributed Client that distributed.tune uses, run
    in this process."""

    def nthreads(self):
        return {"local": 2}

    def scatter(self, x, broadcast=False, hash=True):
        return x

    def submit(self, f, *args, pure=True):
        return f(*args)

    def gather(self, futures):
        return list(futures)


PAPER = dict(vary=["c1=500:8000", "c3=500:8000"], targets=["beat-period=0.4s"])


def _same(a, b):
    """Two tune dicts equal: every key, the arrays bit for bit."""
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], dict):
            _same(a[k], b[k])
        elif isinstance(a[k], np.ndarray):
            np.testing.assert_array_equal(a[k], b[k])
        elif isinstance(a[k], list) and a[k] and isinstance(a[k][0], dict):
            assert len(a[k]) == len(b[k])
            for x, y in zip(a[k], b[k]):
                _same(x, y)
        else:
            assert a[k] == b[k], k


def test_distributed_tune_equals_the_local_multistart():
    from beatlab.distributed import tune
    paper = beatlab.Model.preset("paper")
    local = paper.tune(**PAPER, starts=7, seed=5)
    assert local["status"] == "met" and local["starts"] == 7
    # Split unevenly, the blocks out of order: the merge sorts by start.
    class Reversed(_Synchronous):
        def gather(self, futures):
            return list(futures)[::-1]
    _same(tune(Reversed(), paper, **PAPER, starts=7, seed=5, blocks=3), local)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        got = tune(client, paper, **PAPER, starts=7, seed=5)
    _same(got, local)


def test_tune_merge_refuses_ends_that_are_not_every_start_once():
    paper = beatlab.Model.preset("paper")
    part = paper.tune_ends(**PAPER, start=0, stop=3, starts=4)
    assert part["start"] == [0, 1, 2] and len(part["log_parameters"][0]) == 2
    with pytest.raises(beatlab.BeatlabError, match="start 3 missing"):
        paper.tune(**PAPER, starts=4, ends=part)
    with pytest.raises(beatlab.BeatlabError, match="within 0..4"):
        paper.tune_ends(**PAPER, start=2, stop=5, starts=4)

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

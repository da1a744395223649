"""Model.sweep and Model.map against the CLI and closed forms."""

import math

import numpy as np
import pytest

import beatlab

PAPER = beatlab.Model.preset("paper")


def test_sweep_is_the_cli_sweep(cli_json):
    want = cli_json("sweep", "paper", "--param", "c3=100:20000:41", "--json")
    s = PAPER.sweep("c3", want["values"])
    got = s.to_dict()
    assert got["spacing"] == "explicit" and want["spacing"] == "linear"
    for key in ("values", "points", "veering", "crossings", "parameter", "unit", "model"):
        assert got[key] == want[key], key
    np.testing.assert_array_equal(s.values, want["values"])
    omega = np.array([[m["omega_rad_s"] for m in p["modes"]] for p in want["points"]])
    np.testing.assert_array_equal(s.omega, omega)
    np.testing.assert_allclose(s.frequency_hz, omega / (2 * np.pi), rtol=1e-15)
    tb = np.array([math.inf if p["beat_period_s"] is None else p["beat_period_s"]
                   for p in want["points"]])
    np.testing.assert_array_equal(s.beat_period, tb)
    assert s.damping_ratio is None


def test_sweep_of_a_damped_model_has_the_damping_ratios(models):
    m = beatlab.Model.load(models / "paper-damped.toml")
    s = m.sweep("c3", np.linspace(2000.0, 4000.0, 5))
    assert s.damping_ratio.shape == (5, 2)
    at = m.with_parameters(c3=2000.0).modes().damping_ratio
    np.testing.assert_allclose(s.damping_ratio[0], at, rtol=1e-12)


def test_map_is_the_cli_map(cli, tmp_path):
    cli("map", "paper", "--x", "c1=100:2000:41", "--y", "c2=100:2000:31", "--out", tmp_path,
        "--quiet")
    want = np.load(tmp_path / "map.npy")
    xs, ys = np.linspace(100, 2000, 41), np.linspace(100, 2000, 31)
    got = PAPER.map("c1", xs, "c2", ys)
    assert got.shape == (31, 41)
    np.testing.assert_array_equal(got, want)


def test_map_is_the_closed_form_of_each_cell():
    xs, ys = np.linspace(300, 3000, 7), np.geomspace(200, 5000, 5)
    tb = PAPER.map("c1", xs, "c2", ys)
    w1 = PAPER.map("c1", xs, "c2", ys, quantity="omega1")
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            d = PAPER.with_parameters(c1=x, c2=y).modes().to_dict()
            lam = np.linalg.eigvals(np.linalg.solve(np.array(d["mass_matrix"]),
                                                    np.array(d["stiffness_matrix"])))
            w = np.sqrt(np.sort(lam.real))
            assert w1[i, j] == pytest.approx(w[0], rel=1e-12)
            assert tb[i, j] == pytest.approx(2 * np.pi / (w[1] - w[0]), rel=1e-10)


def test_map_rows_are_bit_identical_to_the_whole_map():
    xs, ys = np.linspace(100, 2000, 50), np.linspace(100, 2000, 37)
    whole = PAPER.map("c1", xs, "c2", ys)
    parts = [PAPER.map("c1", xs, "c2", ys, rows=r) for r in ((0, 10), (10, 11), (11, 37))]
    np.testing.assert_array_equal(np.vstack(parts), whole)


def test_damped_map_quantities(models):
    m = beatlab.Model.load(models / "paper-damped.toml")
    xs, ys = np.linspace(1500, 2500, 3), np.linspace(3000, 5000, 2)
    z1 = m.map("c1", xs, "c2", ys, quantity="zeta1")
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            want = m.with_parameters(c1=x, c2=y).modes().damping_ratio[0]
            assert z1[i, j] == pytest.approx(want, rel=1e-12)


def test_sparse_sweep_follows_the_lowest_modes():
    n, k = 30, 1000.0
    toml = (f'coordinates = {{ count = {n} }}\n[parameters]\nkg = "1 N/m"\n'
            + "".join(f'[[spring]]\nvalue = "kg"\nstretch = {{ q{i} = 1 }}\n' for i in range(1, n + 1))
            + "".join(f'[[inertia]]\nvalue = "1"\nvelocity = {{ q{i} = 1 }}\n' for i in range(1, n + 1))
            + "".join(f'[[spring]]\nvalue = "{k}"\nstretch = {{ q{i} = 1{", q%d = -1" % (i + 1) if i < n else ""} }}\n'
                      for i in range(1, n + 1)))
    # Unit masses, springs q_i − q_{i+1}, a wall spring at q_n and a ground
    # spring kg at every mass: M = I, so kg adds kg to every eigenvalue.
    m = beatlab.Model.from_toml(toml)
    kg = np.array([0.0, 0.5, 1.0])
    s = m.sweep("kg", kg, count=3, sparse=True)
    d = m.sweep("kg", kg)
    np.testing.assert_allclose(s.omega, d.omega[:, :3], rtol=1e-12)
    assert s.to_dict()["symbolic_factorizations"] == 1
    np.testing.assert_allclose(s.omega ** 2 - s.omega[0] ** 2, kg[:, None] * np.ones((1, 3)),
                               rtol=0, atol=1e-10 * (s.omega ** 2).max())

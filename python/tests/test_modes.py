"""Model.modes against `beatlab modes --json` and closed forms."""

import math

import numpy as np
import pytest

import beatlab

EPS = np.finfo(float).eps


def chain(n, m=2.0, k=1000.0):
    K = 2 * k * np.eye(n) - k * (np.eye(n, k=1) + np.eye(n, k=-1))
    return m * np.eye(n), K


def chain_eigenvalues(n, m=2.0, k=1000.0):
    j = np.arange(1, n + 1)
    return 4 * k / m * np.sin(j * np.pi / (2 * (n + 1))) ** 2


def test_paper_to_dict_is_the_cli_json(cli_json):
    r = beatlab.Model.preset("paper").modes()
    assert r.to_dict() == cli_json("modes", "paper", "--json")


def test_paper_numbers_match_the_cli_and_the_closed_form(cli_json):
    cli = cli_json("modes", "paper", "--json")
    r = beatlab.Model.preset("paper").modes()
    want = [m["eigenvalue"] for m in cli["modes"]]
    np.testing.assert_array_equal(r.eigenvalues, want)
    # The paper's system from its parameters (m1 = 2, m2 = 3, m3 = 8 kg,
    # c1 = 2000, c2 = 4000, c3 = 3000 N/m; Eqs. 1, 3), not from the output:
    # a11 = m1 + 3/2·m3, a12 = 3/4·m3, a22 = m2 + 3/8·m3; c11 = c1 + c3,
    # c12 = c3/2, c22 = c2 + c3/4.
    m1, m2, m3, c1, c2, c3 = 2.0, 3.0, 8.0, 2000.0, 4000.0, 3000.0
    M = np.array([[m1 + 1.5 * m3, 0.75 * m3], [0.75 * m3, m2 + 0.375 * m3]])
    K = np.array([[c1 + c3, c3 / 2], [c3 / 2, c2 + c3 / 4]])
    np.testing.assert_array_equal(cli["mass_matrix"], M)
    np.testing.assert_array_equal(cli["stiffness_matrix"], K)
    # det(K − λM) = Aλ² − Bλ + C; roots without cancellation.
    A = M[0, 0] * M[1, 1] - M[0, 1] ** 2
    B = K[0, 0] * M[1, 1] + K[1, 1] * M[0, 0] - 2 * K[0, 1] * M[0, 1]
    C = K[0, 0] * K[1, 1] - K[0, 1] ** 2
    assert (A, B, C) == (48.0, 78500.0, 21500000.0)
    sd = math.sqrt(B * B - 4 * A * C)
    closed = np.array([2 * C / (B + sd), (B + sd) / (2 * A)])
    np.testing.assert_allclose(r.eigenvalues, closed, rtol=8 * EPS, atol=0)
    np.testing.assert_allclose(r.omega, np.sqrt(closed), rtol=8 * EPS, atol=0)
    np.testing.assert_allclose(r.frequency_hz, np.sqrt(closed) / (2 * np.pi),
                               rtol=8 * EPS, atol=0)
    # The paper's printed values, to their printed digits.
    assert np.all(np.abs(r.eigenvalues - [347.88895, 1287.52772]) <= 0.5e-5)
    assert np.all(np.abs(r.omega - [18.6518, 35.8821]) <= 0.5e-4)
    assert np.all(np.abs(r.frequency_hz - [2.97, 5.71]) <= 0.5e-2)
    tb = 2 * np.pi / (np.sqrt(closed[1]) - np.sqrt(closed[0]))
    assert abs(r.beat_period - tb) <= 16 * EPS * tb
    # The shapes solve (K − λM)φ = 0 and are mass-normalised.
    phi = r.shapes
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(2), rtol=0, atol=16 * EPS)
    for j in range(2):
        ratio = -(K[0, 0] - closed[j] * M[0, 0]) / (K[0, 1] - closed[j] * M[0, 1])
        assert abs(phi[1, j] / phi[0, j] - ratio) <= 1e3 * EPS * abs(ratio)
    assert r.damping_ratio is None
    assert r.path == "dense"


def test_shapes_are_mass_normalised_and_solve_the_pencil():
    M, K = chain(7)
    r = beatlab.Model.from_matrices(M, K).modes()
    phi = r.shapes
    assert phi.shape == (7, 7)
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(7), atol=64 * 7 * EPS)
    residual = K @ phi - M @ phi * r.eigenvalues
    assert np.abs(residual).max() <= 64 * 7 * EPS * np.abs(K).max()
    np.testing.assert_allclose(r.eigenvalues, chain_eigenvalues(7), rtol=1e-13)


def test_count_and_no_shapes():
    M, K = chain(9)
    m = beatlab.Model.from_matrices(M, K)
    r = m.modes(count=3, shapes=False)
    assert r.shapes is None
    np.testing.assert_allclose(r.eigenvalues, chain_eigenvalues(9)[:3], rtol=1e-13)
    assert m.modes(count=3).shapes.shape == (9, 3)


def test_sparse_path_equals_the_dense_path_and_the_closed_form():
    M, K = chain(40)
    m = beatlab.Model.from_matrices(M, K)
    s = m.modes(count=4, sparse=True)
    d = m.modes(count=4)
    assert s.path == "sparse"
    np.testing.assert_allclose(s.eigenvalues, chain_eigenvalues(40)[:4], rtol=1e-12)
    np.testing.assert_allclose(s.eigenvalues, d.eigenvalues, rtol=1e-12)
    # Same columns up to sign.
    signs = np.sign(np.sum(s.shapes * d.shapes, axis=0))
    np.testing.assert_allclose(s.shapes, d.shapes * signs, atol=1e-9)


def test_coincident_frequencies_give_an_infinite_beat_period():
    r = beatlab.Model.from_matrices(np.eye(2), 100.0 * np.eye(2)).modes()
    assert r.beat_period == math.inf
    assert r.to_dict()["degenerate"] is True


def test_damping_ratios_of_the_rayleigh_model(models, cli_json):
    path = models / "paper-damped.toml"
    r = beatlab.Model.load(path).modes()
    np.testing.assert_allclose(r.damping_ratio, [0.02, 0.02], rtol=1e-9)
    assert r.to_dict() == cli_json("modes", path, "--json")


def test_arrays_are_read_only_numpy():
    r = beatlab.Model.preset("paper").modes()
    for a in (r.eigenvalues, r.omega, r.frequency_hz, r.shapes):
        assert isinstance(a, np.ndarray) and a.dtype == np.float64
        assert not a.flags.writeable


@pytest.mark.parametrize("name", sorted(p.name for p in
                                         (__import__("pathlib").Path(__file__).parents[2] / "models").glob("*.toml")))
def test_every_shipped_model_gives_the_cli_json(name, models, cli_json):
    path = models / name
    assert beatlab.Model.load(path).modes().to_dict() == cli_json("modes", path, "--json")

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
    np.testing.assert_array_equal(r.omega, np.sqrt(r.eigenvalues))
    np.testing.assert_allclose(r.frequency_hz, r.omega / (2 * np.pi), rtol=4 * EPS)
    # 2 × 2 closed form: det(K − λM) = 0.
    M = np.array(cli["mass_matrix"])
    K = np.array(cli["stiffness_matrix"])
    a = np.linalg.det(M)
    b = -(K[0, 0] * M[1, 1] + K[1, 1] * M[0, 0] - 2 * K[0, 1] * M[0, 1])
    c = np.linalg.det(K)
    disc = math.sqrt(b * b - 4 * a * c)
    closed = np.array([(-b - disc) / (2 * a), (-b + disc) / (2 * a)])
    np.testing.assert_allclose(r.eigenvalues, closed, rtol=1e-13)
    tb = 2 * np.pi / (r.omega[1] - r.omega[0])
    assert r.beat_period == pytest.approx(tb, rel=1e-13)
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

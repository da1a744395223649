"""Model construction, parameters, pickling and repr."""

import multiprocessing
import pickle

import numpy as np
import pytest

import beatlab


def test_parameters_are_si_and_with_parameters_makes_a_new_model():
    m = beatlab.Model.preset("paper")
    assert m.parameters["c1"] == 2000.0  # 20 N/cm
    m2 = m.with_parameters(c1="25 N/cm", c3=6000)
    assert m2.parameters["c1"] == pytest.approx(2500.0, rel=1e-15)
    assert m2.parameters["c3"] == 6000.0
    assert m.parameters["c1"] == 2000.0  # unchanged
    assert m2.coordinates == ["x1", "x2"] and m2.dof == 2


def test_with_parameters_equals_the_cli_set(cli_json):
    m = beatlab.Model.preset("paper").with_parameters(c3="45 N/cm")
    assert m.modes().to_dict() == cli_json("modes", "paper", "--set", "c3=45 N/cm", "--json")


def test_load_and_from_toml_agree(models):
    path = models / "three-mass.toml"
    a = beatlab.Model.load(path)
    b = beatlab.Model.from_toml(path.read_text())
    np.testing.assert_array_equal(a.modes().eigenvalues, b.modes().eigenvalues)
    assert a.name == "three-mass"


def _eigenvalues(m):
    return m.modes().eigenvalues


@pytest.mark.parametrize("make", [
    lambda root: beatlab.Model.preset("paper").with_parameters(c1=1234.5678901234567),
    lambda root: beatlab.Model.load(root / "quarter-car.toml"),
    lambda root: beatlab.Model.from_toml((root / "three-mass.toml").read_text()).with_parameters(k2="3 kN/m"),
    lambda root: beatlab.Model.from_matrices(np.diag([1.0, 2.0, 3.0]),
                                             np.array([[5.0, -2, 0], [-2, 6, -1], [0, -1, 4]]),
                                             C=0.01 * np.eye(3), coordinates=["a", "b", "c"]),
])
def test_models_pickle_to_the_same_model(make, models):
    m = make(models)
    p = pickle.loads(pickle.dumps(m))
    assert p.parameters == m.parameters
    assert p.coordinates == m.coordinates
    assert p.modes().to_dict() == m.modes().to_dict()


def test_models_travel_to_worker_processes(models):
    ms = [beatlab.Model.preset("paper").with_parameters(c3=c) for c in (1000.0, 3000.0, 9000.0)]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        got = pool.map(_eigenvalues, ms)
    for m, g in zip(ms, got):
        np.testing.assert_array_equal(g, m.modes().eigenvalues)


def test_repr_and_html():
    m = beatlab.Model.preset("paper")
    assert repr(m).startswith('<beatlab.Model "paper": 2 coordinates (x1, x2)')
    r = m.modes()
    assert "T_b = 0.3646579" in repr(r)
    html = r._repr_html_()
    assert html.startswith("<table>") and "<th>f (Hz)</th>" in html and "2.968523" in html
    assert "<table>" in m.sweep("c3", [1e3, 2e3, 3e3])._repr_html_()
    assert "<table>" in m.simulate([0.01, 0.0], duration=0.1)._repr_html_()


def test_from_matrices_coordinates_and_names():
    m = beatlab.Model.from_matrices([[2.0]], [[8.0]], coordinates=["x"], name="sdof")
    assert m.coordinates == ["x"] and m.name == "sdof"
    assert m.modes().omega[0] == pytest.approx(2.0, rel=1e-15)


def test_from_matrices_with_C_is_damped():
    # C = αM on M = diag(2, 1) kg, K = [[3, −1], [−1, 1]]·10³ N/m: ω² = 500, 2000
    # and ζᵢ = α/(2ωᵢ). C used to be dropped (ζ = 0 with is_damped True).
    M = np.diag([2.0, 1.0])
    K = np.array([[3e3, -1e3], [-1e3, 1e3]])
    r = beatlab.Model.from_matrices(M, K, 4.0 * M).modes()
    np.testing.assert_allclose(
        r.damping_ratio, 4.0 / (2.0 * np.sqrt([500.0, 2000.0])), rtol=1e-12
    )

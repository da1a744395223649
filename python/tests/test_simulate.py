"""Model.simulate against the SDOF closed form, energy balance and the CLI."""

import json

import numpy as np
import pytest

import beatlab

SDOF = beatlab.Model.from_matrices([[2.0]], [[800.0]], coordinates=["x"])  # ω = 20 rad/s


def test_exact_sdof_is_the_closed_form():
    s = SDOF.simulate([0.01], duration=2.0, dt="1 ms", method="exact")
    w = 20.0
    assert s.t.shape == (2001,) and s.x.shape == (1, 2001)
    np.testing.assert_allclose(s.t, np.arange(2001) * 1e-3, rtol=0, atol=1e-15)
    np.testing.assert_allclose(s.x[0], 0.01 * np.cos(w * s.t), rtol=0, atol=1e-15)
    np.testing.assert_allclose(s.v[0], -0.01 * w * np.sin(w * s.t), rtol=0, atol=1e-13)
    np.testing.assert_allclose(s.a[0], -(w ** 2) * s.x[0], rtol=0, atol=1e-11)
    e0 = 0.5 * 800.0 * 0.01 ** 2
    np.testing.assert_allclose(s.E, e0, rtol=1e-13)
    np.testing.assert_allclose(s.T + s.U, s.E, rtol=1e-15)


def test_the_default_start_is_the_clis_for_any_model_size():
    # x0 = 0.01 on the first coordinate, 0 elsewhere (beatlab simulate's too).
    s = SDOF.simulate(duration=2.0)
    np.testing.assert_allclose(s.x[0], 0.01 * np.cos(20.0 * s.t), rtol=0, atol=1e-15)
    three = beatlab.Model.from_matrices(np.eye(3), np.diag([100.0, 200.0, 300.0]))
    assert three.simulate(duration=0.1).summary["x0_m"] == [0.01, 0.0, 0.0]


def test_rk45_conserves_energy_and_follows_the_exact_motion():
    m = beatlab.Model.preset("paper")
    exact = m.simulate([0.01, 0.0], duration=2.0, dt=1e-3)
    rk = m.simulate([0.01, 0.0], duration=2.0, dt=1e-3, method="rk45", rtol=1e-11, atol=1e-14)
    assert np.abs(rk.x - exact.x).max() <= 1e-8
    assert rk.summary["energy"]["max_relative_drift"] <= 1e-8
    assert exact.summary["max_error_vs_exact"] is None or exact.summary["max_error_vs_exact"] <= 1e-12


def test_pure_mode_start_stays_in_its_mode():
    m = beatlab.Model.preset("paper")
    s = m.simulate([0.01, 0.0], mode=2, duration=1.0)
    phi = m.modes().shapes[:, 1]
    ratio = phi[1] / phi[0]
    big = np.abs(s.x[0]) > 1e-4
    np.testing.assert_allclose(s.x[1][big] / s.x[0][big], ratio, rtol=1e-9)


def test_summary_is_the_cli_summary(cli, tmp_path):
    cli("simulate", "paper", "--x0", "0.01,0", "--duration", "1", "--dt", "1ms",
        "--out", tmp_path)
    want = json.loads((tmp_path / "summary.json").read_text())
    s = beatlab.Model.preset("paper").simulate([0.01, 0.0], duration=1.0, dt="1 ms")
    assert s.summary == want
    # The spectra are those of the CLI's spectrum.csv.
    spec = np.loadtxt(tmp_path / "spectrum.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(spec[:, 0], s.spectrum_hz)
    np.testing.assert_array_equal(spec[:, 1:].T, s.spectrum)
    resp = np.loadtxt(tmp_path / "response.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(resp[:, 0], s.t)
    np.testing.assert_array_equal(resp[:, 1:3].T, s.x)


def test_forced_damped_run_balances_work(models):
    m = beatlab.Model.load(models / "paper-damped.toml")
    s = m.simulate([0.0, 0.0], duration=2.0, dt=1e-3, forces=["x1=10*sin(2*pi*3*t)"])
    w = s.summary["work"]
    assert w["power_balance_relative_error"] <= 1e-6
    assert w["input_energy_j"] > 0 and w["dissipated_energy_j"] > 0


@pytest.mark.parametrize("method", ["verlet", "newmark"])
def test_fixed_step_methods_converge_to_the_closed_form(method):
    w = 20.0
    errs = []
    for dt in (1e-3, 5e-4):
        s = SDOF.simulate([0.01], duration=1.0, dt=dt, method=method)
        errs.append(np.abs(s.x[0] - 0.01 * np.cos(w * s.t)).max())
    order = np.log2(errs[0] / errs[1])
    assert 1.9 < order < 2.1, errs


def test_nonlinear_motion_is_the_cli_run_and_conserves_energy(cli, tmp_path, models):
    path = models / "double-pendulum.toml"
    cli("simulate", path, "--x0", "0.5,0.2", "--duration", "2", "--dt", "1ms", "--nonlinear",
        "--out", tmp_path)
    want = json.loads((tmp_path / "summary.json").read_text())
    s = beatlab.Model.load(path).simulate([0.5, 0.2], duration=2.0, dt="1 ms", nonlinear=True)
    assert s.summary == want
    assert s.summary["equations"] == "nonlinear"
    assert s.summary["max_deviation_from_linear"] > 1e-2  # truly nonlinear
    assert s.summary["energy"]["max_relative_drift"] <= 1e-7
    # The nonlinear energy is not a quadratic form to split per coordinate.
    assert s.coordinate_energy is None


def assert_quadratic_forms(s, M, K):
    # E_i = ½ v_i (Mv)_i + ½ x_i (Kx)_i from the run's own x and v, each
    # sample to 4nε of the magnitude of its 2n terms (both sides round once
    # a term and once a sum, in other orders), and Σ_i E_i = E (T + U, other
    # sums of the same terms) to 4nε of all of them.
    n = M.shape[0]
    want = 0.5 * s.v * (M @ s.v) + 0.5 * s.x * (K @ s.x)
    terms = 0.5 * np.abs(s.v) * (np.abs(M) @ np.abs(s.v)) + 0.5 * np.abs(s.x) * (np.abs(K) @ np.abs(s.x))
    tol = 4 * n * np.finfo(float).eps
    assert np.all(np.abs(s.coordinate_energy - want) <= tol * terms)
    assert np.all(np.abs(s.coordinate_energy.sum(axis=0) - s.E) <= tol * terms.sum(axis=0))


def test_coordinate_energies_split_the_total_by_the_quadratic_forms():
    # A 3-DOF chain with SI masses and stiffnesses, damped-free, started off
    # a mode: E_i = ½ v_i (M v)_i + ½ x_i (K x)_i from the run's own x, v,
    # and the rows sum to E (T + U) to rounding.
    M = np.diag([2.0, 1.5, 3.0])
    K = np.array([[3000.0, -1200.0, 0.0], [-1200.0, 2500.0, -1300.0], [0.0, -1300.0, 1300.0]])
    m = beatlab.Model.from_matrices(M, K)
    s = m.simulate([0.01, -0.004, 0.002], v0=[0.0, 0.3, 0.0], duration=1.0, dt="1 ms")
    assert s.coordinate_energy.shape == (3, s.t.size)
    assert_quadratic_forms(s, M, K)
    # Energy moves between the coordinates (the split is not a constant share).
    share = s.coordinate_energy[0] / s.E
    assert share.max() - share.min() > 0.1
    # Computed once, kept, read-only.
    assert s.coordinate_energy is s.coordinate_energy
    assert not s.coordinate_energy.flags.writeable
    # An uncoupled pair: each coordinate keeps its own SDOF energy ½ k x0².
    two = beatlab.Model.from_matrices(np.diag([1.0, 4.0]), np.diag([100.0, 900.0]))
    u = two.simulate([0.01, 0.02], duration=0.5, dt="1 ms", method="exact")
    np.testing.assert_allclose(u.coordinate_energy[0], 0.5 * 100.0 * 0.01 ** 2, rtol=1e-13)
    np.testing.assert_allclose(u.coordinate_energy[1], 0.5 * 900.0 * 0.02 ** 2, rtol=1e-13)


def test_coordinate_energies_of_a_dense_20_dof_pencil_are_its_quadratic_forms():
    # Dense SPD M and K in SI magnitudes (every coupling term present; the
    # rows are computed in parallel from 16 coordinates on).
    rng = np.random.default_rng(7)
    n = 20
    b = rng.standard_normal((n, n))
    M = np.eye(n) * 3.0 + 0.1 * b @ b.T / n
    a = rng.standard_normal((n, n))
    K = 1e4 * (a @ a.T / n + np.eye(n))
    m = beatlab.Model.from_matrices(M, K)
    s = m.simulate(rng.standard_normal(n) * 1e-3, duration=0.5, dt="0.5 ms")
    assert_quadratic_forms(s, M, K)


def test_the_default_duration_is_the_models_as_in_the_cli(cli, tmp_path):
    # The coupled pendulums beat with T_b = 8.77 s: four beat periods,
    # ceil(35.09) = 36 s, by the one rule the CLI uses too.
    cli("simulate", "pendulums", "--out", tmp_path)
    want = json.loads((tmp_path / "summary.json").read_text())
    s = beatlab.Model.preset("pendulums").simulate()
    assert want["duration_s"] == 36.0
    assert s.summary == want
    assert beatlab.Model.preset("paper").simulate().summary["duration_s"] == 10.0

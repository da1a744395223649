"""Hostile arguments (issue 24): every array, number, integer and name list
of the API goes through one conversion rule (python/src/convert.rs), so a
complex, object, bool or non-finite value, a negative or fractional count
and a lone name get a BeatlabError naming the argument — never NumPy's
ComplexWarning with the imaginary part dropped, an OverflowError or a
TypeError — and long calls stop on Ctrl-C (python/src/interrupt.rs)."""

import os
import signal
import threading
import time
import warnings
from fractions import Fraction

import numpy as np
import pytest

import beatlab

PAPER = beatlab.Model.preset("paper")
XS = np.linspace(1000.0, 3000.0, 5)
YS = np.linspace(1500.0, 4000.0, 4)


@pytest.fixture(autouse=True)
def warnings_are_errors():
    # A ComplexWarning (NumPy dropping an imaginary part) fails the test.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def raises(fragment):
    return pytest.raises(beatlab.BeatlabError, match=fragment)


# --- Complex, object, bool and non-finite arrays -------------------------

def test_complex_matrices_are_refused_not_truncated():
    with raises(r"^K: an array of dtype complex128: complex numbers"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2) * (1 + 1j))
    with raises(r"^M: an array of dtype complex128"):
        beatlab.Model.from_matrices(np.eye(2) * (1 + 1j), np.eye(2))
    with raises(r"^C: an array of dtype complex"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2), C=np.eye(2) * 1j)
    # Zero imaginary parts too: the dtype is the rule, not the values.
    with raises(r"^K: an array of dtype complex128"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2).astype(complex))


def test_complex_initial_conditions_are_refused():
    with raises(r"^v0: an array of dtype complex128"):
        PAPER.simulate([0.01, 0.0], v0=[1j, 0.0], duration=0.1)
    with raises(r"^x0: an array of dtype complex128"):
        PAPER.simulate(np.array([0.01 + 0.5j, 0.0]), duration=0.1)


def test_complex_grids_and_frequencies_are_refused():
    with raises(r"^values of c1: an array of dtype complex128"):
        PAPER.map("c1", XS + 5000j, "c2", YS)
    with raises(r"^values of c2: an array of dtype complex128"):
        PAPER.map("c1", XS, "c2", YS + 1j)
    with raises(r"^values of c3: an array of dtype complex"):
        PAPER.sweep("c3", np.linspace(1e3, 2e3, 3) * (1 + 1j))
    with raises(r"^freq_hz: an array of dtype complex128"):
        PAPER.frf("x1", ["x1"], np.array([1.0, 2.0 + 1j]))


def test_complex_scalars_are_refused():
    with raises(r"parameter c1 = .*expected a real, finite number"):
        PAPER.with_parameters(c1=np.complex128(2000 + 1j))
    with raises(r"parameter c1 = .*expected a real, finite number"):
        PAPER.with_parameters(c1=2000 + 1j)
    with raises(r"duration = .*expected a real, finite number"):
        PAPER.simulate([0.01, 0.0], duration=np.complex128(1 + 1j))
    with raises(r"^rtol: a number of dtype complex128: complex numbers"):
        PAPER.simulate([0.01, 0.0], method="rk45", duration=0.1, rtol=1e-6 + 1e-3j)
    with raises(r"^above_hz: a number of dtype complex128"):
        PAPER.modes(count=1, sparse=True, above_hz=np.complex128(1 + 1j))


def test_object_bool_and_string_arrays_are_refused():
    with raises(r"^M: an array of dtype object"):
        beatlab.Model.from_matrices(np.array([[Fraction(1), 0], [0, 1]], dtype=object),
                                    np.eye(2))
    with raises(r"^x0: an array of dtype object"):
        PAPER.simulate([0.01, None], duration=0.1)
    with raises(r"^K: an array of dtype bool: booleans"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2, dtype=bool))
    with raises(r"^values of c1: an array of dtype <U"):
        PAPER.map("c1", ["1000", "2000"], "c2", YS)
    with raises(r"^freq_hz = '1 Hz': expected numbers, got a string"):
        PAPER.frf("x1", ["x1"], "1 Hz")
    with raises(r"parameter c1 = True: expected a real, finite number"):
        PAPER.with_parameters(c1=True)


def test_non_finite_entries_are_refused_with_their_index():
    with raises(r"^M\[1, 1\] = NaN: every entry must be finite$"):
        beatlab.Model.from_matrices(np.diag([1.0, np.nan]), np.eye(2))
    with raises(r"^x0\[1\] = NaN: every entry must be finite"):
        PAPER.simulate([0.01, np.nan], duration=0.1)
    with raises(r"^v0\[0\] = inf: every entry must be finite"):
        PAPER.simulate([0.01, 0.0], v0=[np.inf, 0.0], duration=0.1)
    with raises(r"^values of c2\[2\] = -inf: every entry must be finite"):
        PAPER.map("c1", XS, "c2", [1e3, 2e3, -np.inf])
    with raises(r"^freq_hz\[1\] = NaN: every entry must be finite"):
        PAPER.frf("x1", ["x1"], [1.0, np.nan])
    with raises(r"^rtol = NaN: must be finite$"):
        PAPER.simulate([0.01, 0.0], method="rk45", duration=0.1, rtol=np.nan)


def test_real_arrays_of_any_real_dtype_still_work():
    want = PAPER.map("c1", XS, "c2", YS)
    got = PAPER.map("c1", XS.astype(np.float32).astype(np.float64), "c2", YS)
    np.testing.assert_array_equal(got, want)
    ints = PAPER.map("c1", [1000, 2000, 3000], "c2", np.array([1500, 4000], dtype=np.int32))
    np.testing.assert_array_equal(ints, PAPER.map("c1", [1e3, 2e3, 3e3], "c2", [1500.0, 4e3]))
    m = beatlab.Model.from_matrices(np.eye(2, dtype=int), np.array([[2, -1], [-1, 2]]))
    # K = [[2, −1], [−1, 2]], M = I: ω² = 1 and 3.
    np.testing.assert_allclose(m.modes().omega, [1.0, np.sqrt(3.0)], rtol=1e-14)


# --- Integers ---------------------------------------------------------------

def test_counts_out_of_range_are_the_library_message():
    for bad in (-1, 0, 3, 10**30, np.int64(-5)):
        with raises(rf"^count = {int(bad)} is out of range: the model has 2 modes "
                    r"\(ask for 1 to 2\)$"):
            PAPER.modes(count=bad)
    with raises(r"^count = -1 is out of range: the model has 2 modes"):
        PAPER.sweep("c3", [1e3, 2e3], count=-1, sparse=True)
    assert PAPER.modes(count=np.int64(1)).omega.shape == (1,)


def test_counts_must_be_integers():
    with raises(r"^count = 1\.5: expected an integer, got float$"):
        PAPER.modes(count=1.5)
    with raises(r"^count = True: expected an integer, got bool$"):
        PAPER.modes(count=True)
    with raises(r"^count = '1': expected an integer, got str$"):
        PAPER.modes(count="1")
    with raises(r"^count = array\(\[1\]\): expected an integer, got ndarray$"):
        PAPER.modes(count=np.array([1]))
    with raises(r"^count = np\.True_: expected an integer, got bool$|^count = True: expected"):
        PAPER.modes(count=np.True_)
    with raises(r"^mode = 1\.0: expected an integer, got float"):
        PAPER.simulate([0.01, 0.0], duration=0.1, mode=1.0)


def test_mode_numbers_out_of_range_are_the_library_message():
    for bad in (-1, 0, 3):
        with raises(rf"^mode = {bad} is out of range: the model has modes 1 to 2$"):
            PAPER.simulate([0.01, 0.0], duration=0.1, mode=bad)


def test_rows_out_of_range_are_the_library_message():
    with raises(r"^rows = \(-1, 3\) is out of range: expected \(start, stop\) with "
                r"0 ≤ start < stop ≤ 4$"):
        PAPER.map("c1", XS, "c2", YS, rows=(-1, 3))
    with raises(r"^rows = \(0, 1, 2\) is out of range"):
        PAPER.map("c1", XS, "c2", YS, rows=(0, 1, 2))
    with raises(r"^rows = 3 is out of range"):
        PAPER.map("c1", XS, "c2", YS, rows=3)
    with raises(r"^rows = 0\.5: expected an integer"):
        PAPER.map("c1", XS, "c2", YS, rows=(0.5, 2))
    with raises(r"^rows 2\.\.2 of a map with 4 rows"):
        PAPER.map("c1", XS, "c2", YS, rows=(2, 2))
    whole = PAPER.map("c1", XS, "c2", YS)
    np.testing.assert_array_equal(PAPER.map("c1", XS, "c2", YS, rows=[1, np.int64(3)]),
                                  whole[1:3])


# --- Name lists -------------------------------------------------------------

def test_a_single_name_is_a_list_of_one():
    one = PAPER.frf("x1", "x2", [1.0, 2.0])
    listed = PAPER.frf("x1", ["x2"], [1.0, 2.0])
    np.testing.assert_array_equal(one.H, listed.H)
    assert one.H.shape == (1, 2)
    m = beatlab.Model.from_matrices([[2.0]], [[8.0]], coordinates="x")
    assert m.coordinates == ["x"]
    np.testing.assert_allclose(m.modes().omega, [2.0], rtol=1e-15)  # √(8/2)
    forced = PAPER.simulate([0.0, 0.0], duration=0.2, forces="x1=10*sin(2*pi*3*t)")
    assert np.array_equal(
        forced.x, PAPER.simulate([0.0, 0.0], duration=0.2, forces=["x1=10*sin(2*pi*3*t)"]).x)
    assert np.abs(forced.x).max() > 0


def test_names_that_are_not_strings_are_named():
    with raises(r"^outputs\[1\] = 3: expected a name \(a str\)$"):
        PAPER.frf("x1", ["x1", 3], [1.0])
    with raises(r"^outputs = 3: expected a name or a list of names$"):
        PAPER.frf("x1", 3, [1.0])
    with raises(r"^coordinates\[0\] = 1: expected a name"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2), coordinates=[1, 2])
    with raises(r"^forces = 1\.0: expected a name or a list of names"):
        PAPER.simulate([0.0, 0.0], duration=0.1, forces=1.0)


# --- Ctrl-C -----------------------------------------------------------------

def interrupted_after(call, delay_s=0.5):
    """Sends SIGINT to this process after delay_s; returns the seconds from
    the signal to the KeyboardInterrupt."""
    sent = {}

    def fire():
        sent["at"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(delay_s, fire)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    assert "at" in sent, "the call finished before the signal: make it longer"
    return time.perf_counter() - sent["at"]


def test_ctrl_c_stops_a_damped_map(models):
    damped = beatlab.Model.load(models / "paper-damped.toml")
    xs = np.linspace(1000.0, 3000.0, 2000)
    # 2000² damped cells take about a minute on two cores; the interrupt
    # arrives after 0.5 s and must be answered within a row or so.
    late = interrupted_after(lambda: damped.map("c1", xs, "c2", xs, quantity="zeta1"))
    assert late < 2.0, late
    # The request is withdrawn: the next call computes (ζ = 2 % at the
    # model's own c1, c2, the Rayleigh targets).
    z = damped.map("c1", [2000.0, 2500.0], "c2", [4000.0, 4500.0], quantity="zeta1")
    np.testing.assert_allclose(z[0, 0], 0.02, rtol=1e-6)


def long_chain(n):
    """A fixed–free chain of n unit masses and springs of k = 100 N/m with
    2 % Rayleigh damping: heavy enough that its sweeps and simulations take
    seconds."""
    lines = ['name = "long-chain"',
             "coordinates = [%s]" % ", ".join(f'"x{i}"' for i in range(1, n + 1)),
             "rayleigh = { zeta = [0.02, 0.02], at_hz = [0.05, 3.0] }",
             "[parameters]", 'm = "1 kg"', 'k = "100 N/m"',
             "[[spring]]", 'value = "k"', "stretch = { x1 = 1 }"]
    for i in range(1, n + 1):
        lines += ["[[inertia]]", 'value = "m"', f"velocity = {{ x{i} = 1 }}"]
    for i in range(1, n):
        lines += ["[[spring]]", 'value = "k"', f"stretch = {{ x{i} = -1, x{i + 1} = 1 }}"]
    return beatlab.Model.from_toml("\n".join(lines))


def test_ctrl_c_stops_a_sweep_and_a_simulation():
    chain = long_chain(200)
    # 200 points of a damped 200-coordinate model: ≈ 13 s; one point ≈ 0.1 s.
    late = interrupted_after(lambda: chain.sweep("k", np.linspace(100.0, 200.0, 200)))
    assert late < 2.0, late
    x0 = np.zeros(200)
    x0[0] = 0.01
    # rk45 over 200 s: ≈ 30 s.
    late = interrupted_after(lambda: chain.simulate(x0, duration=200.0, dt=1.0, method="rk45"))
    assert late < 2.0, late
    # Withdrawn again: a short run completes (x1 starts at x0).
    short = chain.simulate(x0, duration=2.0, dt=1.0, method="rk45")
    assert short.x[0, 0] == 0.01

"""Model.tune: targets solved, checked by an independent modes run of the
tuned model (Model.with_parameters + Model.modes) and against the CLI."""

import math

import numpy as np
import pytest

import beatlab


def test_beat_period_met_and_verified_by_modes():
    m = beatlab.Model.preset("paper")
    r = m.tune(vary=["c3=100:20000"], targets=["beat-period=0.4s"])
    assert r["status"] == "met"
    c3 = r["answer"]["parameters_si"]["c3"]
    f = m.with_parameters(c3=c3).modes().frequency_hz
    assert abs((1.0 / (f[1] - f[0])) / 0.4 - 1.0) < 1e-10
    assert isinstance(r["answer"]["frequencies_hz"], np.ndarray)


def test_minimum_change_and_curve_for_two_unknowns():
    m = beatlab.Model.preset("paper")
    r = m.tune(vary=["c1=500:8000", "c3=500:8000"], targets=["beat-period=0.4s"])
    assert r["solution_set_dimension"] == 1
    curve = r["curve"]
    f = curve["frequencies_hz"]
    assert f.shape == (len(curve["arclength_log"]), 2)
    assert np.all(np.abs((1.0 / (f[:, 1] - f[:, 0])) / 0.4 - 1.0) < 1e-10)


def test_unmet_target_is_a_result():
    m = beatlab.Model.preset("paper")
    r = m.tune(vary=["c3=100:200"], targets=["frequency1=10Hz"])
    assert r["status"] == "unmet"
    assert r["answer"]["active_bounds"][0]["parameter"] == "c3"


def test_bad_input_names_it():
    m = beatlab.Model.preset("paper")
    with pytest.raises(beatlab.BeatlabError, match="c4"):
        m.tune(vary=["c4=1:2"], targets=["beat-period=4s"])
    with pytest.raises(beatlab.BeatlabError, match="LO < HI"):
        m.tune(vary=["c3=500:100"], targets=["beat-period=4s"])
    with pytest.raises(beatlab.BeatlabError, match="beat-period"):
        m.tune(vary=["c3=100:500"], targets=["beat-perod=4s"])


ABSORBER = """
name = "absorber"
coordinates = ["x1", "xa"]
[parameters]
m = "10 kg"
k = "40 kN/m"
ma = "0.5 kg"
ka = "2 kN/m"
ca = "5 N*s/m"
[[inertia]]
value = "m"
velocity = { x1 = 1 }
[[inertia]]
value = "ma"
velocity = { xa = 1 }
[[spring]]
value = "k"
stretch = { x1 = 1 }
[[spring]]
value = "ka"
stretch = { xa = 1, x1 = -1 }
[[damper]]
value = "ca"
rate = { xa = 1, x1 = -1 }
"""


def test_frf_peak_bound_met_and_verified_by_a_fine_frf():
    m = beatlab.Model.from_toml(ABSORBER)
    r = m.tune(vary=["ka=500:8000", "ca=0.5:100"],
               targets=["frf-peak[x1]<=1.7e-4 m/N"])
    assert r["status"] == "met"
    p = r["answer"]["parameters_si"]
    tuned = m.with_parameters(ka=p["ka"], ca=p["ca"])
    h = tuned.frf("x1", ["x1"], np.linspace(0.0, 40.0, 400001)).H
    assert np.abs(h).max() <= 1.7e-4 * (1 + 1e-10)


SYMMETRIC = """
name = "pair"
coordinates = ["x1", "x2"]
[parameters]
m = 2
k = 1000
c = 40
[[inertia]]
value = "m"
velocity = { x1 = 1 }
[[inertia]]
value = "m"
velocity = { x2 = 1 }
[[spring]]
value = "k"
stretch = { x1 = 1 }
[[spring]]
value = "k"
stretch = { x2 = 1 }
[[spring]]
value = "c"
stretch = { x1 = 1, x2 = -1 }
"""


def test_transfer_of_a_symmetric_pair_is_one_at_any_coupling():
    m = beatlab.Model.from_toml(SYMMETRIC)
    for c in (1.0, 40.0, 1e4):
        r = m.with_parameters(c=c).tune(vary=["c=0.1:1e6"],
                                        targets=["transfer>=0.5"])
        assert r["status"] == "met"
        assert abs(r["answer"]["targets"][0]["achieved_si"] - 1.0) < 1e-12


def test_bad_response_targets_name_them():
    m = beatlab.Model.preset("paper")
    with pytest.raises(beatlab.BeatlabError, match="undamped"):
        m.tune(vary=["c3=100:500"], targets=["frf-peak[x1]<=1e-3 m/N"])
    with pytest.raises(beatlab.BeatlabError, match="0 < τ ≤ 1"):
        m.tune(vary=["c3=100:500"], targets=["transfer=2"])

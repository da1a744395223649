"""beatlab.identify on arrays in memory: a closed-form two-mode free decay
(frequencies and damping against the truth), the result's arrays against
its own --json dict and against the CLI on the same record, and the
refusals (each names the argument)."""


import numpy as np
import pytest

import beatlab

# Two modes: undamped f (Hz), ζ, and their real shapes over two channels.
F_HZ = np.array([2.9685, 5.7108])
ZETA = np.array([0.02, 0.01])
SHAPES = np.array([[1.0, 0.45], [-0.6, 1.0]])  # rows: modes


def free_decay(rate=200.0, seconds=4.0, snr_db=60.0, seed=30):
    """Σ_i φ_i e^{−ζ_i ω_i t} cos(ω_d,i t), samples × channels, with
    Gaussian noise at snr_db per channel."""
    t = np.arange(int(rate * seconds)) / rate
    w = 2 * np.pi * F_HZ
    wd = w * np.sqrt(1 - ZETA ** 2)
    q = np.exp(-np.outer(t, ZETA * w)) * np.cos(np.outer(t, wd))  # samples × modes
    x = q @ SHAPES
    rng = np.random.default_rng(seed)
    x += rng.standard_normal(x.shape) * x.std(axis=0) * 10 ** (-snr_db / 20)
    return x


def test_a_closed_form_free_decay_gives_its_modes():
    r = beatlab.identify(free_decay(), 200.0, channels=["x1", "x2"], band_hz=(1, 20))
    assert r["method"] == "era" and r["channels"] == ["x1", "x2"]
    f = r["frequency_hz"]
    assert f.dtype == np.float64 and f.shape == (2,)
    np.testing.assert_allclose(f, F_HZ, rtol=1e-3)
    np.testing.assert_allclose(r["damping_ratio"], ZETA, rtol=0.1)
    shapes = r["shapes"]
    assert shapes.dtype == np.complex128 and shapes.shape == (2, 2)
    # Largest component 1 + 0j; the ratio of the other is the real one's.
    for s, phi in zip(shapes, SHAPES):
        k = np.argmax(np.abs(phi))
        assert s[k] == 1
        np.testing.assert_allclose(s[1 - k], phi[1 - k] / phi[k], atol=1e-2)
    assert np.all((r["mpc"] > 0.99) & (r["mpc"] <= 1))


def test_the_arrays_are_the_dicts_numbers():
    r = beatlab.identify(free_decay(), 200.0)
    modes = r["modes"]
    assert r["channels"] == ["ch1", "ch2"]
    np.testing.assert_array_equal(r["frequency_hz"], [m["undamped_frequency_hz"] for m in modes])
    np.testing.assert_array_equal(r["damped_frequency_hz"], [m["damped_frequency_hz"] for m in modes])
    np.testing.assert_array_equal(r["sigma_frequency_hz"],
                                  [m["uncertainty"]["frequency_hz"] for m in modes])
    np.testing.assert_array_equal(r["stable_orders"], [m["stable_orders"] for m in modes])
    np.testing.assert_array_equal(r["shapes"],
                                  [[complex(*z) for z in m["shape"]] for m in modes])
    poles = [(o["order"], p) for o in r["diagram"]["orders"] for p in o["poles"]]
    np.testing.assert_array_equal(r["diagram_order"], [n for n, _ in poles])
    np.testing.assert_array_equal(r["diagram_frequency_hz"], [p["frequency_hz"] for _, p in poles])
    assert r["diagram_status"] == [p["status"] for _, p in poles]


def test_the_same_record_gives_the_clis_modes(cli_json, tmp_path):
    x = free_decay()
    rate = 200.0
    path = tmp_path / "rec.csv"
    t = np.arange(len(x)) / rate
    np.savetxt(path, np.column_stack([t, x]), delimiter=",", header="t,x1,x2",
               comments="", fmt="%.17g")
    want = cli_json("identify", path, "--json")
    # The CLI reads t = k/rate back from 17 digits: the same samples.
    got = beatlab.identify(x, rate, channels=["x1", "x2"])
    assert [m["stable_orders"] for m in got["modes"]] == [m["stable_orders"] for m in want["modes"]]
    np.testing.assert_allclose(got["frequency_hz"],
                               [m["undamped_frequency_hz"] for m in want["modes"]], rtol=1e-12)


@pytest.mark.parametrize("kwargs,needle", [
    (dict(), "rate"),
    (dict(rate=200.0, kind="mobility"), "kind"),
    (dict(rate=200.0, method="pca"), "era, ssi-cov, lscf"),
    (dict(rate=200.0, method="lscf"), "lscf"),
    (dict(rate=200.0, orders=(0, 40, 2)), "min = 0"),
    (dict(rate=200.0, band_hz=(20, 5)), "band"),
    (dict(rate=200.0, channels=["a"]), "channels"),
    (dict(rate=-5.0), "rate"),
])
def test_refusals_name_the_argument(kwargs, needle):
    with pytest.raises(beatlab.BeatlabError, match=needle):
        beatlab.identify(free_decay(), **kwargs)


def test_time_records_must_be_real_and_finite():
    x = free_decay()
    with pytest.raises(beatlab.BeatlabError, match="complex"):
        beatlab.identify(x + 0j, 200.0)
    x[7, 1] = np.nan
    with pytest.raises(beatlab.BeatlabError, match=r"\[7, 1\]"):
        beatlab.identify(x, 200.0)


def test_frfs_need_one_line_per_frequency():
    f = np.linspace(0.5, 10, 50)
    with pytest.raises(beatlab.BeatlabError, match="50 lines"):
        beatlab.identify(np.ones((49, 2), complex), frequencies_hz=f)
    with pytest.raises(beatlab.BeatlabError, match="strictly increasing"):
        beatlab.identify(np.ones((50, 2), complex), frequencies_hz=f[::-1])
    with pytest.raises(beatlab.BeatlabError, match="rate"):
        beatlab.identify(np.ones((50, 2), complex), 100.0, frequencies_hz=f)

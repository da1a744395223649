"""Model.frf against the damped SDOF closed form and the CLI summary."""

import json

import numpy as np
import pytest

import beatlab

SDOF_TOML = """
name = "sdof"
coordinates = ["x"]
[parameters]
m = "2 kg"
k = "800 N/m"
c = "4 N*s/m"
[[inertia]]
value = "m"
velocity = { x = 1 }
[[spring]]
value = "k"
stretch = { x = 1 }
[[damper]]
value = "c"
rate = { x = 1 }
"""


@pytest.mark.parametrize("kind,power", [("receptance", 0), ("mobility", 1), ("accelerance", 2)])
def test_sdof_frf_is_the_closed_form(kind, power):
    m = beatlab.Model.from_toml(SDOF_TOML)
    f = np.linspace(0.0, 10.0, 201)
    h = m.frf("x", ["x"], f, kind=kind)
    w = 2 * np.pi * f
    want = (1j * w) ** power / (800.0 - 2.0 * w ** 2 + 1j * 4.0 * w)
    assert h.H.shape == (1, 201) and h.H.dtype == np.complex128
    np.testing.assert_allclose(h.H[0], want, rtol=1e-12, atol=1e-300)
    np.testing.assert_array_equal(h.freq_hz, f)


def test_frf_summary_is_the_cli_summary(cli, tmp_path, models):
    path = models / "paper-damped.toml"
    cli("frf", path, "--input", "x1", "--output", "x1", "x2", "--freq", "0:10:101",
        "--out", tmp_path)
    want = json.loads((tmp_path / "summary.json").read_text())
    table = np.loadtxt(tmp_path / "frf.csv", delimiter=",", skiprows=1)
    f = table[:, 0]  # the CLI's grid, so that both refine the same peaks
    got = beatlab.Model.load(path).frf("x1", ["x1", "x2"], f)
    summary = dict(got.summary)
    assert summary["frequencies"].pop("spacing") == "explicit"
    assert want["frequencies"].pop("spacing") == "linear"
    assert summary == want
    np.testing.assert_array_equal(got.H[0].real, table[:, 1])
    np.testing.assert_array_equal(got.H[0].imag, table[:, 2])
    np.testing.assert_array_equal(got.H[1].real, table[:, 5])
    np.testing.assert_array_equal(got.H[1].imag, table[:, 6])


def test_repr_and_html_list_the_peaks(models):
    h = beatlab.Model.load(models / "paper-damped.toml").frf("x1", ["x1", "x2"],
                                                            np.linspace(0, 10, 201))
    assert repr(h) == "<beatlab.Frf: 2 outputs × 201 frequencies>"
    html = h._repr_html_()
    assert html.startswith("<table>") and "<th>ζ (half power)</th>" in html
    assert html.count("<tr>") == 1 + len(h.summary["peaks"])

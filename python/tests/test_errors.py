"""Errors: BeatlabError (a ValueError) with the library's message."""

import numpy as np
import pytest

import beatlab


def raises(fragment):
    return pytest.raises(beatlab.BeatlabError, match=fragment)


def test_is_a_value_error():
    assert issubclass(beatlab.BeatlabError, ValueError)


def test_model_errors_name_what_is_wrong(cli, tmp_path):
    with raises("`papr` is neither a file nor a preset; did you mean `paper`"):
        beatlab.Model.preset("papr")
    with raises("unknown parameter `zz`"):
        beatlab.Model.preset("paper").with_parameters(zz=1)
    with raises("c1"):
        beatlab.Model.preset("paper").with_parameters(c1="3 kg")
    bad = tmp_path / "bad.toml"
    bad.write_text("coordinates = [\"x\"]\n[[spring]]\nvalue = \"k\"\nstretch = { x = 1 }\n")
    with raises("bad.toml"):
        beatlab.Model.load(bad)


def test_matrix_errors():
    with raises("square"):
        beatlab.Model.from_matrices(np.ones((2, 3)), np.ones((2, 3)))
    with raises("K is 3 × 3, but M is 2 × 2"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(3))
    with raises("symmetric"):
        beatlab.Model.from_matrices(np.eye(2), np.array([[2.0, 1.0], [0.0, 2.0]]))
    with raises("coordinates: 3 names for 2"):
        beatlab.Model.from_matrices(np.eye(2), np.eye(2), coordinates=["a", "b", "c"])


def test_study_errors():
    m = beatlab.Model.preset("paper")
    with raises("strictly increasing or strictly decreasing"):
        m.sweep("c3", [1.0, 3.0, 2.0])
    with raises("quantity = \"beat\""):
        m.map("c1", [1e3, 2e3], "c2", [1e3, 2e3], quantity="beat")
    with raises(r"rows 1\.\.5 of a map with 2 rows"):
        m.map("c1", [1e3, 2e3], "c2", [1e3, 2e3], rows=(1, 5))
    with raises(r"rows 0\.\.1000000000000 of a map with 2 rows"):
        m.map("c1", [1e3, 2e3], "c2", [1e3, 2e3], rows=(0, 10**12))
    with raises("not damped|damping"):
        m.map("c1", [1e3, 2e3], "c2", [1e3, 2e3], quantity="zeta1")
    with raises("count = 3 is out of range"):
        m.modes(count=3)


def test_simulation_and_frf_errors():
    m = beatlab.Model.preset("paper")
    with raises("x0 has 3 components"):
        m.simulate([0.0, 0.0, 0.0])
    with raises("method = \"euler\""):
        m.simulate([0.01, 0.0], method="euler")
    with raises("duration"):
        m.simulate([0.01, 0.0], duration="3 kg")
    with raises("unknown coordinate `x9` in the outputs"):
        m.frf("x1", ["x9"], [1.0])
    with raises(r"freq_hz\[1\] = -1"):
        m.frf("x1", ["x1"], [1.0, -1.0])

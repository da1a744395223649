"""Shared fixtures: the CLI binary (built by the README's `cargo test
--release`, or named by BEATLAB_BIN) and a runner that returns its JSON."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary() -> pathlib.Path:
    given = os.environ.get("BEATLAB_BIN")
    path = pathlib.Path(given) if given else ROOT / "target" / "release" / "beatlab"
    if not path.is_file():
        raise RuntimeError(
            f"the beatlab CLI is not at {path}: run `cargo build --release` first "
            "(or set BEATLAB_BIN); the Python tests compare against it"
        )
    return path


@pytest.fixture(scope="session")
def cli():
    exe = _binary()

    def run(*args, cwd=None):
        out = subprocess.run([str(exe), *map(str, args)], capture_output=True,
                             text=True, cwd=cwd)
        if out.returncode != 0:
            raise AssertionError(f"beatlab {' '.join(map(str, args))}: {out.stderr}")
        return out.stdout

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args, **kw: json.loads(cli(*args, **kw))


@pytest.fixture
def models():
    return ROOT / "models"

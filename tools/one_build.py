#!/usr/bin/env python3
"""The README's two commands share one build (issue 27): `cargo test --release
--workspace` compiles no unit that `cargo run --release -- paper` already built.

A unit is compiled a second time when the test command resolves it with other
features (a dev-dependency turning a feature on in a crate the binary uses:
getrandom's `std` and `sys_rng` through tempfile and rand rebuilt the explorer
and the whole CLI binary, 40 % of the test command's compile) or another
profile. This script builds what `cargo run --release` builds, then every test
target without running it, and fails if the second build compiled a
(package, target) that the first one produced. Both builds print every
artifact, fresh or not (`--message-format=json`), so the check also holds on
an already-built tree; on a clean clone it does the test command's compile,
which the test command then reuses.

Usage: python3 tools/one_build.py   (from the repository's root)
"""

import json
import subprocess
import sys


def artifacts(args):
    """(package_id, target kind, target name, fresh) of every unit cargo reports."""
    run = subprocess.run(
        ["cargo", *args, "--release", "--message-format=json-render-diagnostics"],
        stdout=subprocess.PIPE,
        check=True,
        text=True,
    )
    out = []
    for line in run.stdout.splitlines():
        if not line.startswith("{"):
            continue
        msg = json.loads(line)
        if msg.get("reason") != "compiler-artifact":
            continue
        target = msg["target"]
        key = (msg["package_id"], ",".join(target["kind"]), target["name"])
        out.append((key, msg["profile"]["test"], msg["fresh"]))
    return out


def main():
    first = {key for key, _, _ in artifacts(["build", "--bin", "beatlab"])}
    again = sorted(
        key
        for key, test, fresh in artifacts(["test", "--workspace", "--no-run"])
        if key in first and not test and not fresh
    )
    if again:
        print("one_build: the test command compiles again what the main build made:")
        for package, kind, name in again:
            print(f"  {name} ({kind}) of {package}")
        print(
            "  (a dev-dependency turns on other features of a crate the binary uses;"
            " ask for the same features in the crate's [dependencies])"
        )
        return 1
    print(f"one_build: the test command reuses all {len(first)} units of the main build")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The front ends reach the library through its facade only.

Every path `beatlab::<module>` named in the source of a front end (the CLI,
crates/beatlab-cli/src, and the Python extension, python/src) — through
`use`, a `use beatlab::{...}` group, or a path in an expression — must name
a module in ALLOWED; items of the crate root (`beatlab::Error`,
`beatlab::Result`, `beatlab::Study`) are allowed as well. Comments and doc
comments are ignored (a doc link is not a dependency). Tests under
crates/*/tests are not front ends and are not checked.

Prints the library modules each front end names, with counts, and exits
with status 1 if any is outside ALLOWED.

Usage: python3 tools/front_end_imports.py [ROOT]
"""

import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
FRONT_ENDS = {
    "cli": "crates/beatlab-cli/src",
    "explore": "crates/beatlab-explore/src",
    "python": "python/src",
}
# The facade and the error types (a front end maps errors to exit codes or
# Python exceptions by kind), and the binaries' global allocator (`alloc`:
# process plumbing that a binary installs, not an analysis).
ALLOWED = {"facade", "error", "alloc"}
ROOT_ITEMS = {"Error", "Result", "Study"}

PATH = re.compile(r"\bbeatlab::([A-Za-z_][A-Za-z0-9_]*)")
GROUP = re.compile(r"\bbeatlab::\{([^;]*?)\}", re.S)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def names(text):
    """The first path segment after every `beatlab::` in `text`."""
    found = [m.group(1) for m in PATH.finditer(text)]
    for group in GROUP.finditer(text):
        depth, item, items = 0, "", []
        for ch in group.group(1):
            if ch == "{":
                depth += 1
            elif ch == "}":
                depth -= 1
            if depth == 0 and ch == ",":
                items.append(item)
                item = ""
            else:
                item += ch
        items.append(item)
        for it in items:
            head = it.strip().split("::")[0].split(" ")[0].strip()
            if head:
                found.append(head)
    return found


def main():
    bad = 0
    for front, src in FRONT_ENDS.items():
        counts = {}
        for file in sorted((ROOT / src).rglob("*.rs")):
            for name in names(strip_comments(file.read_text())):
                counts.setdefault(name, set()).add(file.relative_to(ROOT).as_posix())
        modules = sorted(n for n in counts if n not in ROOT_ITEMS)
        print(f"{front}: {len(modules)} library module(s): {', '.join(modules) or '-'}")
        for name in modules:
            if name not in ALLOWED:
                bad += 1
                files = ", ".join(sorted(counts[name]))
                print(f"  not through the facade: beatlab::{name} in {files}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

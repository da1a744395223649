#!/usr/bin/env python3
"""Import cycles between sibling modules of every crate under crates/.

A module `a::x` depends on its sibling `a::y` when code anywhere inside
`a::x` (its file, its submodules, its tests) names `a::y` — through `use`,
or a path in an expression (`super::y::f`, `crate::a::y::T`). Comments and
doc comments are ignored (a doc link is not a dependency). For every folder
the sibling graph is reduced to its strongly connected components; any
component of two or more modules (or a module naming itself through its
parent, which cannot happen in Rust) is a cycle.

Usage: python3 tools/module_cycles.py [ROOT]   (exit status 1 if a cycle exists)
"""

import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
PATH = re.compile(r"\b(crate|super|self)((?:::[A-Za-z_][A-Za-z0-9_]*)+)")
GROUP = re.compile(r"\b(crate|super|self)((?:::[A-Za-z_][A-Za-z0-9_]*)*)::\{([^;]*?)\}", re.S)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def module_path(src, file):
    rel = file.relative_to(src).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("lib", "main", "mod"):
        parts = parts[:-1]
    return parts


def resolve(base, head, tail):
    """Absolute module path of `head::tail` written inside module `base`."""
    names = [t for t in tail.split("::") if t]
    if head == "crate":
        return names
    path = list(base)
    if head == "super":
        path = path[:-1]
        while names and names[0] == "super":
            names = names[1:]
            path = path[:-1]
    return path + names


def references(base, text):
    out = []
    for m in GROUP.finditer(text):
        prefix = resolve(base, m.group(1), m.group(2))
        for item in re.split(r"[,\s]+", m.group(3)):
            item = item.split("::")[0].strip()
            if item and item not in ("self", "*") and re.match(r"[A-Za-z_]", item):
                out.append(prefix + [item])
            elif item == "self":
                out.append(prefix)
    for m in PATH.finditer(text):
        out.append(resolve(base, m.group(1), m.group(2)))
    return out


def scc(nodes, edges):
    index, low, stack, on, comps, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            comps.append(comp)

    for v in nodes:
        if v not in index:
            visit(v)
    return comps


def check(src):
    files = sorted(src.rglob("*.rs"))
    # A crate with a library and a binary has two roots (lib.rs, main.rs):
    # every file of a module is read.
    modules = {}
    for f in files:
        modules.setdefault(tuple(module_path(src, f)), []).append(f)
    known = set(modules)
    edges = {}
    for mod, paths in modules.items():
        text = "\n".join(strip_comments(p.read_text()) for p in paths)
        for ref in references(list(mod), text):
            # The longest known module that `ref` names.
            target = None
            for k in range(len(ref), 0, -1):
                if tuple(ref[:k]) in known:
                    target = tuple(ref[:k])
                    break
            if target is None:
                continue
            # Lowest common folder: the siblings under it.
            common = 0
            while common < min(len(mod), len(target)) and mod[common] == target[common]:
                common += 1
            if common >= len(mod) or common >= len(target):
                continue  # an ancestor or a descendant, not a sibling
            a, b = mod[: common + 1], target[: common + 1]
            edges.setdefault(a, set()).add(b)
    cycles = [c for c in scc(sorted(edges), edges) if len(c) > 1]
    return cycles, edges


def main():
    crates = sorted(p for p in (ROOT / "crates").glob("*/src") if p.is_dir())
    crates += [p for p in [ROOT / "bench" / "src"] if p.is_dir()]
    found = False
    for src in crates:
        cycles, _ = check(src)
        for c in cycles:
            found = True
            names = sorted("::".join(m) or "(root)" for m in c)
            print(f"{src.parent.name}: cycle between {', '.join(names)}")
    if not found:
        print(f"no import cycle between sibling modules in {len(crates)} crates")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()

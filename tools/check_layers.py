#!/usr/bin/env python3
"""Checks that every #include of include/slidebeam points down the layer order of
docs/architecture.md (a ctest: `layers_include_graph`).

    python3 tools/check_layers.py              # exit 1 and name each upward or sideways edge
    python3 tools/check_layers.py --self-test  # the checker finds planted bad edges
    python3 tools/check_layers.py --graph      # print the folder-to-folder edges with counts

A header may include headers of its own folder and of folders on lower layers. Folders on
the same layer are siblings and must not include each other (solvers/ and elements/ know
nothing of one another). `elements/generated/` is part of `elements/` but must not include
hand-written element headers (generated code depends only on the contracts below it).
"""
from __future__ import annotations

import pathlib
import re
import sys
from collections import Counter

ROOT = pathlib.Path(__file__).resolve().parents[1]
INCLUDE = ROOT / "include"

# folder -> layer, bottom up (docs/architecture.md "Layers")
LAYERS = {
    "base": 0,
    "linalg": 1,
    "fem": 2,
    "solvers": 3,
    "elements/generated": 3,
    "elements": 3,
    "frame": 4,
    "modal": 4,
    "sliding": 5,
    "io": 6,
    "": 7,  # the umbrella header slidebeam/slidebeam.hpp
}

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*[<"](slidebeam/[^>"]+)[>"]', re.M)


def folder_of(path: str) -> str:
    """'slidebeam/elements/generated/x.hpp' -> 'elements/generated'."""
    parts = path.split("/")[1:-1]
    return "/".join(parts)


def problems(edges: list[tuple[str, str]]) -> list[str]:
    """Every edge (including header, included header) that breaks the layer order."""
    out = []
    for src, dst in edges:
        fs, fd = folder_of(src), folder_of(dst)
        if fs not in LAYERS:
            out.append("%s: folder '%s' has no layer (add it to tools/check_layers.py and docs/architecture.md)" % (src, fs))
            continue
        if fd not in LAYERS:
            out.append("%s includes %s: folder '%s' has no layer" % (src, dst, fd))
            continue
        if fs == fd:
            continue
        if fs == "elements/generated" and fd == "elements":
            out.append("%s includes %s: generated code must not depend on hand-written elements" % (src, dst))
        elif fs == "elements" and fd == "elements/generated":
            continue
        elif LAYERS[fd] > LAYERS[fs]:
            out.append("%s includes %s: %s/ (layer %d) is above %s/ (layer %d)" % (src, dst, fd, LAYERS[fd], fs, LAYERS[fs]))
        elif LAYERS[fd] == LAYERS[fs]:
            out.append("%s includes %s: %s/ and %s/ are siblings on layer %d" % (src, dst, fs, fd, LAYERS[fs]))
    return out


def include_edges() -> list[tuple[str, str]]:
    edges = []
    for h in sorted((INCLUDE / "slidebeam").rglob("*.hpp")):
        src = h.relative_to(INCLUDE).as_posix()
        for dst in INCLUDE_RE.findall(h.read_text()):
            edges.append((src, dst))
    return edges


def missing(edges: list[tuple[str, str]]) -> list[str]:
    return sorted({"%s includes %s, which does not exist" % e for e in edges if not (INCLUDE / e[1]).exists()})


def self_test() -> int:
    bad = [
        ("slidebeam/fem/element_group.hpp", "slidebeam/elements/truss2d.hpp"),  # up
        ("slidebeam/solvers/newton.hpp", "slidebeam/elements/truss2d.hpp"),  # sideways
        ("slidebeam/elements/generated/x.hpp", "slidebeam/elements/truss2d.hpp"),  # generated -> hand-written
        ("slidebeam/gadgets/x.hpp", "slidebeam/base/error.hpp"),  # unknown folder
    ]
    good = [
        ("slidebeam/io/case_file.hpp", "slidebeam/frame/model.hpp"),
        ("slidebeam/elements/truss2d.hpp", "slidebeam/elements/generated/x.hpp"),
        ("slidebeam/slidebeam.hpp", "slidebeam/io/case_file.hpp"),
        ("slidebeam/sliding/sliding_run.hpp", "slidebeam/modal/beam_modes.hpp"),
    ]
    found, clean = problems(bad), problems(good)
    ok = len(found) == len(bad) and not clean
    print("self-test: %d of %d bad edges found, %d false alarms" % (len(found), len(bad), len(clean)))
    return 0 if ok else 1


def main() -> int:
    if "--self-test" in sys.argv:
        return self_test()
    edges = include_edges()
    if "--graph" in sys.argv:
        for (a, b), k in sorted(Counter((folder_of(s) or ".", folder_of(d) or ".") for s, d in edges).items()):
            print("%-20s -> %-20s %3d" % (a, b, k))
        return 0
    errs = missing(edges) + problems(edges)
    for e in errs:
        print(e)
    print("%d includes checked in %d headers, %d problems" % (len(edges), len({s for s, _ in edges}), len(errs)))
    return 1 if errs else 0


if __name__ == "__main__":
    sys.exit(main())

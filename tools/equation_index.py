#!/usr/bin/env python3
"""The equation -> header index of docs/architecture.md, made from the equation numbers
the headers cite, e.g. "(2.1.111)" (a ctest: `architecture_equation_index`).

    python3 tools/equation_index.py          # rewrite the index section of docs/architecture.md
    python3 tools/equation_index.py --check  # exit 1 when the section is out of date

Only hand-written headers are indexed (elements/generated/ cites through its generator).
"""
from __future__ import annotations

import pathlib
import re
import sys
from collections import defaultdict

ROOT = pathlib.Path(__file__).resolve().parents[1]
INCLUDE = ROOT / "include" / "slidebeam"
DOC = ROOT / "docs" / "architecture.md"
BEGIN = "<!-- BEGIN equation index: tools/equation_index.py -->"
END = "<!-- END equation index -->"
EQUATION = re.compile(r"\(([2-6])\.([0-9])\.([0-9]+)\)")

CHAPTERS = {
    "2": "Chapter 2: fixed-length beams (statics 2.1, dynamics 2.2)",
    "3": "Chapter 3: sliding-beam equations",
    "4": "Chapter 4: the Galerkin model",
    "5": "Chapter 5: variable-domain finite elements",
    "6": "Chapter 6: motion laws, damping and studies",
}


def index() -> dict[tuple[int, int, int], list[str]]:
    where: dict[tuple[int, int, int], set[str]] = defaultdict(set)
    for h in sorted(INCLUDE.rglob("*.hpp")):
        rel = h.relative_to(INCLUDE).as_posix()
        if rel.startswith("elements/generated/"):
            continue
        for m in EQUATION.finditer(h.read_text()):
            where[tuple(int(x) for x in m.groups())].add(rel)
    return {k: sorted(v) for k, v in where.items()}


def section() -> str:
    idx = index()
    lines = [BEGIN, "", "| equations | header(s) |", "|---|---|"]
    # consecutive equations cited by the same headers share one row
    rows: list[tuple[list[tuple[int, int, int]], list[str]]] = []
    for eq in sorted(idx):
        if rows and rows[-1][1] == idx[eq] and rows[-1][0][-1][:2] == eq[:2]:
            rows[-1][0].append(eq)
        else:
            rows.append(([eq], idx[eq]))
    chapter = None
    for eqs, headers in rows:
        if str(eqs[0][0]) != chapter:
            chapter = str(eqs[0][0])
            lines.append("| **%s** | |" % CHAPTERS[chapter])
        name = lambda e: "(%d.%d.%d)" % e
        label = name(eqs[0]) if len(eqs) == 1 else ", ".join(name(e) for e in eqs)
        lines.append("| %s | %s |" % (label, ", ".join("`%s`" % h for h in headers)))
    lines += ["", END]
    return "\n".join(lines)


def main() -> int:
    text = DOC.read_text()
    i, j = text.find(BEGIN), text.find(END)
    if i < 0 or j < i:
        print("%s: the markers %r ... %r are missing" % (DOC, BEGIN, END))
        return 1
    new = text[:i] + section() + text[j + len(END):]
    if "--check" in sys.argv:
        if new != text:
            print("docs/architecture.md: the equation index is out of date: run python3 tools/equation_index.py")
            return 1
        print("docs/architecture.md: the equation index is up to date (%d equations)" % len(index()))
        return 0
    DOC.write_text(new)
    print("wrote the equation index of %s (%d equations)" % (DOC.relative_to(ROOT), len(index())))
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Run every built-in example with a slidebeam CLI and compare the CSVs byte for byte.

A refactoring that must not change results is checked by running all examples with the
binary before and after and comparing the two folders:

    python3 tools/compare_examples.py run --exe OLD/build/apps/slidebeam --out /tmp/ex-before
    python3 tools/compare_examples.py run --exe build/apps/slidebeam --out /tmp/ex-after
    python3 tools/compare_examples.py compare /tmp/ex-before /tmp/ex-after

or both in one go (`all`). `run` writes one NAME.csv and NAME.log (stdout + stderr,
exit code) per example and prints the time each took; `compare` exits 1 when any CSV
or exit code differs, naming the first differing line.
"""
from __future__ import annotations

import argparse
import pathlib
import subprocess
import sys
import time


def example_names(exe: str) -> list[str]:
    out = subprocess.run([exe, "examples"], check=True, capture_output=True, text=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def run_all(exe: str, out: pathlib.Path, only: list[str] | None, extra: list[str]) -> int:
    out.mkdir(parents=True, exist_ok=True)
    names = only or example_names(exe)
    total = time.perf_counter()
    for name in names:
        t0 = time.perf_counter()
        csv = out / (name + ".csv")
        p = subprocess.run([exe, "run", "--example", name, "--quiet", "-o", str(csv), *extra],
                           capture_output=True, text=True)
        (out / (name + ".log")).write_text("exit %d\n%s%s" % (p.returncode, p.stdout, p.stderr))
        print("%-40s exit %d  %6.1f s" % (name, p.returncode, time.perf_counter() - t0), flush=True)
    print("%d examples in %.1f s" % (len(names), time.perf_counter() - total))
    return 0


def first_difference(a: pathlib.Path, b: pathlib.Path) -> str:
    la, lb = a.read_bytes().split(b"\n"), b.read_bytes().split(b"\n")
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return "line %d:\n  %s\n  %s" % (i + 1, x.decode(errors="replace")[:200], y.decode(errors="replace")[:200])
    return "lengths differ: %d vs %d lines" % (len(la), len(lb))


def compare(before: pathlib.Path, after: pathlib.Path) -> int:
    bad = 0
    names = sorted(p.stem for p in before.glob("*.log"))
    if not names:
        print("no results in %s" % before)
        return 1
    for name in names:
        eb, ea = before / (name + ".log"), after / (name + ".log")
        if not ea.exists():
            print("%s: missing in %s" % (name, after))
            bad += 1
            continue
        code_b, code_a = eb.read_text().split("\n", 1)[0], ea.read_text().split("\n", 1)[0]
        if code_b != code_a:
            print("%s: %s before, %s after" % (name, code_b, code_a))
            bad += 1
        cb, ca = before / (name + ".csv"), after / (name + ".csv")
        if cb.exists() != ca.exists():
            print("%s: CSV written only %s" % (name, "before" if cb.exists() else "after"))
            bad += 1
        elif cb.exists() and cb.read_bytes() != ca.read_bytes():
            print("%s: CSV differs, %s" % (name, first_difference(cb, ca)))
            bad += 1
    print("%d examples compared, %d differ" % (len(names), bad))
    return 1 if bad else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run every example into a folder")
    r.add_argument("--exe", required=True)
    r.add_argument("--out", required=True, type=pathlib.Path)
    r.add_argument("--only", nargs="*", help="example names (default: all)")
    r.add_argument("--set", action="append", default=[], help="a --set override passed to every run")
    c = sub.add_parser("compare", help="compare two folders of results")
    c.add_argument("before", type=pathlib.Path)
    c.add_argument("after", type=pathlib.Path)
    a = sub.add_parser("all", help="run both binaries, then compare")
    a.add_argument("--before", required=True, help="the CLI before the change")
    a.add_argument("--after", required=True, help="the CLI after the change")
    a.add_argument("--out", required=True, type=pathlib.Path)
    args = ap.parse_args()
    if args.cmd == "run":
        extra = [x for s in args.set for x in ("--set", s)]
        return run_all(args.exe, args.out, args.only, extra)
    if args.cmd == "compare":
        return compare(args.before, args.after)
    run_all(args.before, args.out / "before", None, [])
    run_all(args.after, args.out / "after", None, [])
    return compare(args.out / "before", args.out / "after")


if __name__ == "__main__":
    sys.exit(main())

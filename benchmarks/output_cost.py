#!/usr/bin/env python3
"""Issue #22: writing the CSV costs at most 1.2x the run without it.

Runs one long case alternately
  * file:  `slidebeam run CASE -q -o DIR/out.csv` (rows buffered, flushed every 0.5 s);
  * null:  the same to `/dev/null` (every write accepted at once, nothing flushed to disk);
and, with --baseline-exe, the same pair for another executable (e.g. the CLI of 772f147,
which flushed every row). CPU is the child's user + system time (getrusage); wall time is
printed too. Prints JSON lines: one per repetition and a summary with the medians and the
ratios file / null. Checks first that the file holds the expected number of rows.

  python3 benchmarks/output_cost.py --exe build/apps/slidebeam [--rows 1000000] [--reps 3]

The default case is the Bathe pendulum (examples/bathe-pendulum.toml: one truss and a point
mass, about 4 us per step) at dt = 0.01 s, t_end = rows / 100 s: the run is mostly output.
"""
import argparse
import json
import os
import statistics
import sys
import tempfile

from python_vs_cli import run_child as run  # the child's CPU (getrusage) and wall time of one command
import machine  # benchmarks/machine.py


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/apps/slidebeam", help="the native CLI executable")
    ap.add_argument("--baseline-exe", help="another CLI executable to measure the same way")
    ap.add_argument("--rows", type=int, default=1000000, help="rows of the run (default 1e6)")
    ap.add_argument("--reps", type=int, default=3, help="repetitions of each variant (default 3)")
    a = ap.parse_args()
    print(json.dumps(machine.context("output_cost")), flush=True)
    exes = {"slidebeam": a.exe}
    if a.baseline_exe:
        exes["baseline"] = a.baseline_exe
    for name, exe in exes.items():
        if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
            ap.error(f"--exe {exe} is not an executable (build it: cmake --build build --target slidebeam_cli_exe)")
    if a.rows < 2 or a.reps < 1:
        ap.error("--rows must be >= 2 and --reps >= 1")
    t_end = (a.rows - 1) / 100.0
    times = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.csv")
        for name, exe in exes.items():
            base = [exe, "run", "--example", "bathe-pendulum", "--set", f"analysis.t_end={t_end!r}", "-q"]
            run(base + ["-o", out])
            with open(out) as f:
                rows = sum(1 for _ in f) - 1
            if rows != a.rows:
                raise SystemExit(f"{name}: {rows} rows written, expected {a.rows}")
            for rep in range(a.reps):
                for target in ("file", "null"):
                    cpu, wall = run(base + ["-o", out if target == "file" else os.devnull])
                    times.setdefault((name, target), []).append((cpu, wall))
                    print(json.dumps({"benchmark": "output_cost", "exe": name, "target": target, "rep": rep, "cpu_s": round(cpu, 4),
                                      "wall_s": round(wall, 4)}), flush=True)
    summary = {"benchmark": "output_cost_summary", "rows": a.rows, "reps": a.reps}
    for name in exes:
        f = statistics.median(c for c, _ in times[(name, "file")])
        n = statistics.median(c for c, _ in times[(name, "null")])
        summary[name] = {"file_cpu_s": round(f, 4), "null_cpu_s": round(n, 4), "file_over_null": round(f / n, 3),
                         "file_wall_s": round(statistics.median(w for _, w in times[(name, "file")]), 4)}
    print(json.dumps(summary))


if __name__ == "__main__":
    sys.exit(main())

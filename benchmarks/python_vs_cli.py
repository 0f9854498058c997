#!/usr/bin/env python3
"""Issue #8: driving the same run from Python costs at most 5 % more than the native CLI.

Runs one case (a built-in example or a TOML file) alternately
  * cli:       the native executable, `slidebeam run CASE -q -o out.csv` (a fresh process:
               CPU of the child, from getrusage(RUSAGE_CHILDREN));
  * python:    in this process, `slidebeam.run_case(CASE)` and `Table.to_csv` (the same
               rows to the same kind of file; CPU from time.process_time);
  * python-cli: a fresh interpreter, `python3 -m slidebeam run CASE -q -o out.csv` (the
               console command users get from pip: import included);
and prints JSON lines: one per repetition and a summary with medians, min and max, and the
ratios python / cli and python-cli / cli of the CPU medians. Checks first that the Python
rows equal the CLI's CSV (the same run, or the timing means nothing).

  python3 benchmarks/python_vs_cli.py --exe build/apps/slidebeam [--case reverse-spaghetti] [--reps 7]
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import machine  # benchmarks/machine.py


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_child(cmd):
    c0, w0 = child_cpu(), time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    w1, c1 = time.perf_counter(), child_cpu()
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()}")
    return c1 - c0, w1 - w0


def case_args(case):
    return [case] if case.endswith(".toml") else ["--example", case]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build/apps/slidebeam", help="the native CLI executable")
    ap.add_argument("--case", default="reverse-spaghetti", help="built-in example name or TOML path")
    ap.add_argument("--reps", type=int, default=7)
    a = ap.parse_args()
    print(json.dumps(machine.context("python_vs_cli")), flush=True)
    if a.reps < 1:
        raise SystemExit(f"--reps must be >= 1, got {a.reps}")
    if not os.access(a.exe, os.X_OK):
        raise SystemExit(f"--exe: '{a.exe}' is not an executable (build it: cmake --build build --target slidebeam_cli_exe)")
    import slidebeam as sb

    tmp = tempfile.mkdtemp(prefix="pyvcli-")
    cli_csv, py_csv, pycli_csv = (os.path.join(tmp, f) for f in ("cli.csv", "py.csv", "pycli.csv"))
    cli_cmd = [a.exe, "run"] + case_args(a.case) + ["-q", "-o", cli_csv]
    pycli_cmd = [sys.executable, "-m", "slidebeam", "run"] + case_args(a.case) + ["-q", "-o", pycli_csv]

    def python_run():
        c0, w0 = time.process_time(), time.perf_counter()
        table = sb.run_case(a.case)
        table.to_csv(py_csv)
        return time.process_time() - c0, time.perf_counter() - w0

    # The same run: the Python rows must equal the CLI's CSV.
    run_child(cli_cmd)
    python_run()
    ref = np.genfromtxt(cli_csv, delimiter=",", names=True)
    got = np.genfromtxt(py_csv, delimiter=",", names=True)
    same = ref.dtype.names == got.dtype.names and all(np.array_equal(ref[n], got[n], equal_nan=True) for n in ref.dtype.names)
    if not same:
        raise SystemExit("the Python run's rows differ from the CLI's CSV: not the same run")

    times = {"cli": [], "python": [], "python-cli": []}
    for r in range(a.reps):  # interleaved, so that drifts of a shared machine hit all three alike
        for what, fn in (("cli", lambda: run_child(cli_cmd)), ("python", python_run), ("python-cli", lambda: run_child(pycli_cmd))):
            cpu, wall = fn()
            times[what].append((cpu, wall))
            print(json.dumps({"benchmark": "python_vs_cli", "rep": r, "what": what, "case": a.case, "cpu_s": cpu, "wall_s": wall}))
    summary = {"benchmark": "python_vs_cli_summary", "case": a.case, "reps": a.reps, "rows": int(ref.shape[0]),
               "same_rows": True, "slidebeam": sb.__version__ if hasattr(sb, "__version__") else None}
    for what, v in times.items():
        cpus = [c for c, _ in v]
        summary[what] = {"cpu_s_median": statistics.median(cpus), "cpu_s_min": min(cpus), "cpu_s_max": max(cpus),
                         "wall_s_median": statistics.median(w for _, w in v)}
    base = summary["cli"]["cpu_s_median"]
    summary["ratio_python_over_cli_cpu"] = summary["python"]["cpu_s_median"] / base
    summary["ratio_python_cli_over_cli_cpu"] = summary["python-cli"]["cpu_s_median"] / base
    summary["loadavg"] = list(os.getloadavg())
    print(json.dumps(summary))


if __name__ == "__main__":
    main()

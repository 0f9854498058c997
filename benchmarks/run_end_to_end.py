#!/usr/bin/env python3
"""Runs bench_end_to_end once per n (one process each, so ru_maxrss is that case's peak
memory), collects the summary lines and fits the growth exponent of the run time in n
(least squares of log time on log n over n >= --fit-from). JSON lines on stdout.
  python3 benchmarks/run_end_to_end.py --exe build/benchmarks/bench_end_to_end \
      [--n 10,100,1000,4000,16000] [--reps 5] [--mass lumped] [--steps 1000]
"""
import argparse
import json
import math
import os
import subprocess
import sys


def fit_exponent(ns, ts):
    xs, ys = [math.log(n) for n in ns], [math.log(t) for t in ts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.environ.get("SLIDEBEAM_BENCH_EXE",
                                                    os.path.join(here, "..", "build", "benchmarks", "bench_end_to_end")))
    ap.add_argument("--n", default="10,100,1000,4000,16000")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--mass", default="lumped")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--fit-from", type=int, default=100)
    args, extra = ap.parse_known_args()
    rows = []
    for n in (int(x) for x in args.n.split(",")):
        cmd = [args.exe, "--n", str(n), "--reps", str(args.reps), "--mass", args.mass, "--steps", str(args.steps)] + extra
        r = subprocess.run(cmd, capture_output=True, text=True)
        for line in r.stdout.splitlines():
            print(line, flush=True)
            d = json.loads(line)
            if d.get("benchmark") == "end_to_end_summary":
                rows.append(d)
        if r.returncode != 0:
            print(json.dumps({"benchmark": "end_to_end_error", "n": n, "stderr": r.stderr.strip()}), flush=True)
    fit = [d for d in rows if d["n"] >= args.fit_from]
    if len(fit) >= 2:
        ns = [d["n"] for d in fit]
        print(json.dumps({
            "benchmark": "end_to_end_fit", "mass": args.mass, "n_range": [min(ns), max(ns)],
            "exponent_wall": fit_exponent(ns, [d["wall_s_median"] for d in fit]),
            "exponent_cpu": fit_exponent(ns, [d["cpu_s_median"] for d in fit]),
            "exponent_per_iteration_cpu": fit_exponent(ns, [d["cpu_s_median"] / d["iterations_per_step"] for d in fit]),
            "exponent_peak_rss": fit_exponent(ns, [d["peak_rss_mib"] for d in fit]),
        }), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

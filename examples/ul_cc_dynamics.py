#!/usr/bin/env python3
"""The four beam examples of dissertation section 2.2.2.4, co-rotational (CC, "cgsm") vs
updated Lagrangian (UL, "ul"), each at halving time steps (issue #4).

For every example and formulation the case is run at dt0, dt0/2, ..., dt0/2^K through the
`slidebeam` command line (`--set mesh.formulation=... --set analysis.dt=...`). The error of a
run is the max norm of its tip-deflection history (tip_u2; mid-span for clamped-pulse) minus
the finest run of the same formulation, on the run's own time grid (the grids are nested),
relative to the peak |tip_u2| of the finest run. "steps" is the number of steps of the
coarsest run within 1 %. The last columns compare the two finest runs (CC vs UL, same
relative max norm) and the final tip deflections.

    python examples/ul_cc_dynamics.py                 # uses build/apps/slidebeam or slidebeam on PATH
    python examples/ul_cc_dynamics.py --cli PATH --levels 6 --examples damped-cantilever

Plain Python (csv, subprocess); results: docs/examples-dynamics.md.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
# name: (coarsest dt, number of halvings, extra --set options)
EXAMPLES = {
    "clamped-pulse": (4e-4, 9, []),
    "cantilever-ramp": (1e-2, 9, []),
    "damped-cantilever-ramp-ramp": (1e-2, 8, []),
    "damped-cantilever": (2e-2, 8, []),
}
FORMULATIONS = [("CC", "cgsm"), ("UL", "ul")]


def find_cli(given):
    if given:
        return given
    local = os.path.join(HERE, "..", "build", "apps", "slidebeam")
    if os.path.exists(local):
        return os.path.abspath(local)
    path = shutil.which("slidebeam")
    if not path:
        sys.exit("slidebeam CLI not found: build it (cmake --build build --target slidebeam) or pass --cli")
    return path


def run(cli, case, sets, workdir):
    out = os.path.join(workdir, "run.csv")
    cmd = [cli, "run", case, "-o", out, "--quiet", "--set", "output.every=1"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["t"]) for r in rows]
    v = [float(r["tip_u2"]) for r in rows]
    return p.returncode == 0, t, v, (p.stderr.strip().splitlines() or [""])[-1]


def rel_error(t, v, tf, vf, peak):
    """max |v - v_fine| on the coarse grid (nested in the fine one), relative to the peak."""
    dtf = tf[1] - tf[0]
    err = 0.0
    for ti, vi in zip(t, v):
        j = int(round(ti / dtf))
        err = max(err, abs(vi - vf[j]))
    return err / peak


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cli", help="path of the slidebeam executable")
    ap.add_argument("--levels", type=int, help="dt halvings below the coarsest dt (default: per example, 8 or 9)")
    ap.add_argument("--tolerance", type=float, default=0.01, help="relative max-norm tolerance (default 0.01)")
    ap.add_argument("--examples", nargs="*", default=list(EXAMPLES), help="subset of: " + ", ".join(EXAMPLES))
    args = ap.parse_args()
    cli = find_cli(args.cli)
    table = []
    with tempfile.TemporaryDirectory() as work:
        for name in args.examples:
            dt0, levels, extra = EXAMPLES[name]
            levels = args.levels if args.levels else levels
            case = os.path.join(HERE, name + ".toml")
            finest = {}
            lines = {}
            for label, form in FORMULATIONS:
                runs = []
                for k in range(levels + 1):
                    dt = dt0 / 2**k
                    ok, t, v, msg = run(cli, case, [f"mesh.formulation={form}", f"analysis.dt={dt!r}"] + extra, work)
                    runs.append((dt, ok, t, v, msg))
                dtf, okf, tf, vf, msgf = runs[-1]
                if not okf:
                    sys.exit(f"{name} {label}: the finest run (dt = {dtf:g}) failed: {msgf}")
                peak = max(abs(x) for x in vf)
                finest[label] = (tf, vf, peak)
                errs = []
                steps = None
                for dt, ok, t, v, msg in runs[:-1]:
                    e = rel_error(t, v, tf, vf, peak) if ok else float("nan")
                    errs.append((dt, ok, e))
                    if steps is None and ok and e <= args.tolerance:
                        steps = round((tf[-1] - tf[0]) / dt)
                lines[label] = (steps, errs, vf[-1], round((tf[-1] - tf[0]) / dtf))
            (tc, vc, pc), (tu, vu, pu) = finest["CC"], finest["UL"]
            n = min(len(tc), len(tu))
            cc_ul = max(abs(a - b) for a, b in zip(vc[:n], vu[:n])) / pc
            for label, _ in FORMULATIONS:
                steps, errs, vend, nfine = lines[label]
                table.append((name, label, steps, nfine, errs, vend, cc_ul))
    print(f"relative max-norm error of tip_u2 vs the finest run of the same formulation; steps within {args.tolerance:.0%}")
    print(f"{'example':30s} {'form':4s} {'steps':>7s} {'finest':>7s} {'final tip_u2':>14s} {'CC-UL':>8s}  errors at dt0, dt0/2, ... ('fail' = stopped)")
    for name, label, steps, nfine, errs, vend, cc_ul in table:
        es = " ".join("fail" if not ok else f"{e:.1e}" for dt, ok, e in errs)
        st = str(steps) if steps is not None else f">{nfine // 2}"
        print(f"{name:30s} {label:4s} {st:>7s} {nfine:7d} {vend:14.6f} {cc_ul:8.2%}  {es}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Peer comparison with OpenSeesPy (issue #8), in one run on one machine.

The benchmark cantilever of bench_end_to_end (L = 1, EI = 1, EA = 1e4, rho A = 1, clamped,
n elements, tip load k = P L^2/EI switched on just after t = 0, Newmark average
acceleration, dt = 0.005, 1000 steps, full Newton to an absolute residual-energy tolerance)
is run in OpenSeesPy and in slidebeam (the bench_end_to_end executable). Agreement of the
tip histories is checked first (speed means nothing without it); then the time ratio per n.

Model match (docs/performance.md "Peer comparison"):
  * element: OpenSees elasticBeamColumn + Corotational transformation = slidebeam's
    co-rotational beam with the engineering strain measure (CESM): N = EA ubar/L,
    M = EI/L [4 2; 2 4] theta, exact consistent tangent, both in the same chord frame.
  * mass ("lumped", the timed comparison): slidebeam's Lumped model (rho A l/2 per element
    end on both translations, rho A l^3/78 per element end on the rotation, constant) is
    given to OpenSees as the same nodal masses (node -mass), elements without mass. The two
    programs then integrate the same discrete equations.
  * mass ("consistent", agreement only): OpenSees -cMass is the linear consistent mass in the
    INITIAL frame (constant, not frame invariant); slidebeam's nearest is Conventional
    (Q^T F2 Q in the current chord frame). The script reports how far apart they are at
    this amplitude: a model difference, not a solver error.
  * start: OpenSees' Newmark starts from a0 = 0; slidebeam's load is 0 at t = 0 and P for
    t > 0, so its consistent a0 is 0 too. Both predict du = 0 at each step.
  * convergence: OpenSees' EnergyIncr tests 0.5 |dx_k . R(x_k + dx_k)| < tol: the increment
    times the unbalance formed AFTER the update (CTestEnergyIncr reads the system's B after
    formUnbalance; OpenSeesPy 3.7.1.2 prints iteration 1 as 0.5 |dx| |R(x + dx)|), with no
    residual-norm guard. By default (--slidebeam-test same) slidebeam runs the same test:
    `--energy-residual updated --res-tol 0 --abs-energy 2 tol`; its iteration counts then equal
    OpenSees' (2.786, 2.970, 3.070 per step at n = 10, 100, 1000). --slidebeam-test default
    times slidebeam's own, stricter default test instead (|dx_k . R(x_k)| <= 2 tol and
    ||R|| <= 1e-6 x the step's force scale: about one iteration more per step).

Prints JSON lines; exit code 0 also when skipped (a line with "skipped": true says why).
  python3 benchmarks/compare_opensees.py --exe build/benchmarks/bench_end_to_end [--n 10,100,1000]
          [--reps 3] [--steps 1000] [--no-install]
"""
import argparse
import importlib
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import machine  # benchmarks/machine.py

L, EI, EA, RHOA = 1.0, 1.0, 1e4, 1.0


def emit(**kw):
    print(json.dumps(kw), flush=True)


def load_opensees(install):
    try:
        return importlib.import_module("openseespy.opensees"), None
    except Exception as e:  # noqa: BLE001 - report any import failure
        first = f"{type(e).__name__}: {e}"
    if not install:
        return None, f"openseespy not importable ({first}); --no-install given"
    try:
        r = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "openseespy"], capture_output=True, text=True,
                           timeout=600)
    except Exception as e:  # noqa: BLE001
        return None, f"pip install openseespy failed to run: {e}"
    if r.returncode != 0:
        return None, f"pip install openseespy failed: {r.stderr.strip()[-400:]}"
    try:
        importlib.invalidate_caches()
        return importlib.import_module("openseespy.opensees"), None
    except Exception as e:  # noqa: BLE001
        return None, f"openseespy installed but not importable: {type(e).__name__}: {e}"


def opensees_version():
    try:
        from importlib.metadata import version
        return version("openseespy")
    except Exception:  # noqa: BLE001
        return "unknown"


def build_opensees(ops, n, k, mass, system):
    h = L / n
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    for i in range(n + 1):
        if mass == "lumped":
            ends = 1 if i in (0, n) else 2  # element ends meeting at the node
            m, J = ends * 0.5 * RHOA * h, ends * RHOA * h ** 3 / 78.0
            ops.node(i + 1, i * h, 0.0, "-mass", m, m, J)
        else:
            ops.node(i + 1, i * h, 0.0)
    ops.fix(1, 1, 1, 1)
    ops.geomTransf("Corotational", 1)
    for e in range(n):
        if mass == "lumped":
            ops.element("elasticBeamColumn", e + 1, e + 1, e + 2, EA, 1.0, EI, 1)  # A = EA, E = 1, I = EI
        else:
            ops.element("elasticBeamColumn", e + 1, e + 1, e + 2, EA, 1.0, EI, 1, "-mass", RHOA, "-cMass")
    ops.timeSeries("Constant", 1)
    ops.pattern("Plain", 1, 1)
    ops.load(n + 1, 0.0, k * EI / L ** 2, 0.0)
    ops.constraints("Plain")
    ops.numberer("RCM")
    ops.system(*system)


def run_opensees(ops, n, k, mass, system, steps, dt, tol, record=True):
    build_opensees(ops, n, k, mass, system)
    ops.test("EnergyIncr", tol, 50)
    ops.algorithm("Newton")
    ops.integrator("Newmark", 0.5, 0.25)
    ops.analysis("Transient")
    tip = [(0.0, 0.0, 0.0, 0.0)] if record else None
    iters = 0
    w0, c0 = time.perf_counter(), time.process_time()
    for s in range(steps):
        if ops.analyze(1, dt) != 0:
            raise RuntimeError(f"OpenSees failed at step {s + 1} (n = {n}, system {system[0]})")
        iters += ops.testIter()
        if record:
            d = ops.nodeDisp(n + 1)
            tip.append(((s + 1) * dt, d[0], d[1], d[2]))
    w1, c1 = time.perf_counter(), time.process_time()
    return {"wall_s": w1 - w0, "cpu_s": c1 - c0, "iterations": iters, "tip": tip}


def slidebeam_test_flags(test):
    """bench_end_to_end flags of the convergence test (see the module docstring)."""
    return ["--energy-residual", "updated", "--res-tol", "0"] if test == "same" else []


def run_slidebeam(exe, n, k, mass, steps, dt, tol, reps, tip_file, test="same"):
    cmd = [exe, "--n", str(n), "--k", str(k), "--mass", mass, "--measure", "cesm", "--steps", str(steps), "--dt", str(dt),
           "--abs-energy", str(2 * tol), "--reps", str(reps), "--tip", tip_file] + slidebeam_test_flags(test)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {r.stderr.strip()}")
    lines = [json.loads(x) for x in r.stdout.splitlines() if x.startswith("{")]
    runs = [x for x in lines if x["benchmark"] == "end_to_end"]
    tip = []
    with open(tip_file) as f:
        next(f)
        for row in f:
            t, u1, u2, th, _ = (float(v) for v in row.split(","))
            tip.append((t, u1, u2, th))
    return runs, tip


def agreement(a, b):
    """Max deviation of the tip histories (per component, relative to the max |value|)."""
    if len(a) != len(b):
        return {"error": f"history lengths differ: {len(a)} vs {len(b)}"}
    out = {}
    for j, name in ((1, "u1"), (2, "u2"), (3, "theta")):
        scale = max(max(abs(r[j]) for r in a), 1e-300)
        out[name] = max(abs(x[j] - y[j]) for x, y in zip(a, b)) / scale
    out["max_time_offset"] = max(abs(x[0] - y[0]) for x, y in zip(a, b))
    out["peak_theta"] = max(abs(r[3]) for r in a)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    default_exe = os.environ.get("SLIDEBEAM_BENCH_EXE", os.path.join(here, "..", "build", "benchmarks", "bench_end_to_end"))
    ap.add_argument("--exe", default=default_exe, help="bench_end_to_end executable")
    ap.add_argument("--n", default="10,100,1000")
    ap.add_argument("--k", type=float, default=3.0)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--dt", type=float, default=0.005)
    ap.add_argument("--tol", type=float, default=0.5e-12, help="OpenSees EnergyIncr tolerance (slidebeam gets 2 tol)")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--agree", type=float, default=1e-6, help="max relative tip deviation for 'agree'")
    ap.add_argument("--no-install", action="store_true")
    ap.add_argument("--skip-consistent", action="store_true")
    ap.add_argument("--slidebeam-test", choices=("same", "default"), default="same",
                    help="same: slidebeam runs OpenSees' EnergyIncr test; default: slidebeam's own stricter test")
    args = ap.parse_args()
    ns = [int(x) for x in args.n.split(",")]

    if not os.path.exists(args.exe):
        emit(benchmark="compare_opensees", skipped=True, reason=f"slidebeam benchmark executable not found: {args.exe}")
        return 0
    ops, why = load_opensees(not args.no_install)
    if ops is None:
        emit(benchmark="compare_opensees", skipped=True, reason=why)
        return 0
    version = opensees_version()
    emit(benchmark="compare_opensees", context=True, cpu=machine.cpu_model(), opensees_version=version, python=sys.version.split()[0], k=args.k,
         steps=args.steps, dt=args.dt, opensees_tol=args.tol, slidebeam_abs_energy=2 * args.tol,
         slidebeam_test=args.slidebeam_test, slidebeam_test_flags=slidebeam_test_flags(args.slidebeam_test))

    # Its fastest linear system for this problem (symmetric banded tangent): time the candidates
    # on a short run at the middle size and keep the fastest that solves.
    n_probe = ns[len(ns) // 2]
    best, timings = None, {}
    for system in (("BandSPD",), ("ProfileSPD",), ("BandGeneral",), ("SparseSYM",), ("UmfPack",), ("FullGeneral",)):
        if system[0] == "FullGeneral" and n_probe > 200:
            continue
        try:
            r = run_opensees(ops, n_probe, args.k, "lumped", system, min(args.steps, 100), args.dt, args.tol, record=False)
            timings[system[0]] = r["wall_s"]
            if best is None or r["wall_s"] < timings[best[0]]:
                best = system
        except Exception as e:  # noqa: BLE001
            timings[system[0]] = f"failed: {e}"
    emit(benchmark="compare_opensees_system_probe", n=n_probe, steps=min(args.steps, 100), wall_s=timings, chosen=best[0])

    ok_all = True
    with tempfile.TemporaryDirectory() as tmp:
        for n in ns:
            tip_file = os.path.join(tmp, f"tip{n}.csv")
            os_runs = [run_opensees(ops, n, args.k, "lumped", best, args.steps, args.dt, args.tol) for _ in range(args.reps)]
            sb_runs, sb_tip = run_slidebeam(args.exe, n, args.k, "lumped", args.steps, args.dt, args.tol, args.reps, tip_file,
                                           args.slidebeam_test)
            agr = agreement(os_runs[-1]["tip"], sb_tip)
            worst = max(agr.get(c, math.inf) for c in ("u1", "u2", "theta"))
            agree = worst <= args.agree
            ok_all &= agree
            osw = statistics.median(r["wall_s"] for r in os_runs)
            osc = statistics.median(r["cpu_s"] for r in os_runs)
            sbw = statistics.median(r["wall_s"] for r in sb_runs)
            sbc = statistics.median(r["cpu_s"] for r in sb_runs)
            emit(benchmark="compare_opensees", n=n, mass="lumped", opensees_version=version, system=best[0],
                 agree=agree, tip_deviation=agr,
                 opensees_wall_s=[round(r["wall_s"], 5) for r in os_runs], opensees_cpu_s_median=osc,
                 opensees_iterations_per_step=os_runs[-1]["iterations"] / args.steps,
                 slidebeam_wall_s=[r["wall_s"] for r in sb_runs], slidebeam_cpu_s_median=sbc,
                 slidebeam_iterations_per_step=sb_runs[-1]["iterations_per_step"],
                 ratio_wall=(osw / sbw) if agree else None, ratio_cpu=(osc / sbc) if agree else None,
                 note=None if agree else "tip histories disagree: no speed ratio reported")

        if not args.skip_consistent:
            # Agreement only: OpenSees -cMass (initial frame) vs slidebeam Conventional and Lumped.
            n = min(ns[len(ns) // 2], 100)
            os_c = run_opensees(ops, n, args.k, "consistent", best if best[0] != "BandSPD" else ("BandGeneral",), args.steps,
                                args.dt, args.tol)
            out = {}
            for m in ("conventional", "corotational", "lumped"):
                _, tip = run_slidebeam(args.exe, n, args.k, m, args.steps, args.dt, args.tol, 1, os.path.join(tmp, f"c{m}.csv"))
                out[m] = agreement(os_c["tip"], tip)
            emit(benchmark="compare_opensees_consistent_mass", n=n, opensees="elasticBeamColumn -mass rhoA -cMass",
                 deviation_from_opensees=out,
                 note="model difference: -cMass is constant in the initial frame, slidebeam rotates the mass with the chord")
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())

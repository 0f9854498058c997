#!/usr/bin/env python3
"""Peer comparison for sliding beams (issue #8): the reverse spaghetti of section 6.1.1
(L0 = 0.4255 m extruding at V = 0.041 m/s, static tip deflection 0.01 m released at t = 0, no
damping, 10 s) in slidebeam (bench_sliding: the variable-domain co-rotational element, Newmark
1/4, 1/2) and in Exudyn (exudyn_spaghetti.py: ANCF Cable2D over the whole strip, a sliding clamp
at the exit, the rear node driven), accuracy against a converged reference and CPU time at equal
accuracy. JSON lines on stdout.

  python3 benchmarks/compare_exudyn.py --exe build/benchmarks/bench_sliding [--ref REF.csv]
      [--galerkin G.csv] [--sb 8:2.5e-4,...] [--exu 0.005:2.5e-4,...] [--exu-h-free 0.05]
      [--reps 3] [--target 0.01] [--t-end 10] [--save-dir DIR]
Defaults: the runs of docs/performance-sliding.md "Peer comparison: Exudyn" (about 6 CPU minutes
with --reps 3, plus the reference if --ref is not given). Results and the commands: that section.

--sb n:dt     slidebeam runs (elements, time step); --exu h:dt  Exudyn runs (element length of the
              part that passes the exit, time step; generalized-alpha rho_inf = 0.9, modified Newton,
              absolute tolerance 1e-5, EigenSparse; exudyn_spaghetti.Settings).
--ref         reference tip history (t,tip_deflection CSV). Without it the script computes one:
              bench_sliding --n 64 --dt 2.5e-5 (about 2-3 CPU minutes).
--galerkin    optional Galerkin tip history (slidebeam run of a [galerkin] case) checked against
              the reference with the same measures.
Accuracy measures (exudyn_spaghetti.errors), both relative:
  e_hist = max over 0 <= t <= t_end of |tip(t) - tip_ref(t)| / max |tip_ref|   (1 ms grid)
  e_amp  = (A - A_ref) / A_ref,  A = max |tip| over the last 2 s.
For each measure the cheapest run of each code with |e| <= target is picked and the CPU ratio
printed ("what": "ratio"). When no Exudyn run reaches the target, the ratio uses a power-law fit
of e(h) and cpu(h) over the Exudyn runs at the finest dt with |e| < 0.5, marked
"extrapolated": true.
CPU = process time of the time integration including the static preload solve (not the secant
search for the preload), median of --reps runs. Skips cleanly ({"skipped": true, "reason": ...})
when exudyn cannot be imported or the executable is missing.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exudyn_spaghetti as es  # noqa: E402
import machine  # noqa: E402

DEFAULT_SB = "2:1e-3,4:1e-3,8:1e-3,8:2.5e-4,8:2e-4,8:1.6e-4,16:1.25e-4"
DEFAULT_EXU = "0.04:1e-3,0.02:1e-3,0.02:2.5e-4,0.01:2.5e-4,0.005:2.5e-4,0.0025:2.5e-4,0.00125:2.5e-4"


def out(d):
    print(json.dumps({"benchmark": "compare_exudyn", **d}), flush=True)


def skip(reason):
    out({"skipped": True, "reason": reason})
    return 0


def pairs(s, cast):
    res = []
    for item in s.split(","):
        a, b = item.split(":")
        res.append((cast(a), float(b)))
    return res


def run_slidebeam(exe, n, dt, t_end, reps, keep_csv=None):
    with tempfile.TemporaryDirectory() as d:
        prefix = os.path.join(d, "tip")
        cmd = [exe, "--mode", "run", "--n", str(n), "--t-end", str(t_end), "--dt", str(dt), "--reps", str(reps),
               "--tip", prefix]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("bench_sliding failed: " + r.stderr.strip())
        lines = [json.loads(x) for x in r.stdout.splitlines() if x.startswith("{")]
        runs = [x for x in lines if x["benchmark"] == "sliding_run"]
        rows = es.read_tip_csv(prefix + "_%d.csv" % n)
        if keep_csv:
            os.replace(prefix + "_%d.csv" % n, keep_csv)
    return runs, rows


def run_exudyn(exu, h, dt, h_free, t_end, reps):
    st = es.Settings(t_end=t_end, dt=dt, h=h, h_free=h_free)
    m0 = es.Model(exu, st)
    f2, _ = m0.preload_for_deflection()
    st.static_tol = m0.static_tol  # the timed runs skip static tolerances that failed in the secant
    cpus, walls = [], []
    for _ in range(reps):
        m = es.Model(exu, st)  # fresh system per repetition
        rows, cpu, wall, y_static, stats = m.dynamic(f2)
        cpus.append(cpu)
        walls.append(wall)
    return st, m.ne, f2, y_static, stats, rows, cpus, walls


def fit(xs, ys):
    """Least squares of log y = a + p log x; returns (a, p)."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((x - mx) ** 2 for x in lx)
    p = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sxx
    return my - p * mx, p


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.environ.get("SLIDEBEAM_SLIDING_EXE",
                                                    os.path.join(here, "..", "build", "benchmarks", "bench_sliding")))
    ap.add_argument("--ref", default="")
    ap.add_argument("--ref-n", type=int, default=64)
    ap.add_argument("--ref-dt", type=float, default=2.5e-5)
    ap.add_argument("--galerkin", default="")
    ap.add_argument("--sb", default=DEFAULT_SB)
    ap.add_argument("--exu", default=DEFAULT_EXU)
    ap.add_argument("--exu-h-free", type=float, default=0.05)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--target", type=float, default=0.01)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--save-dir", default="", help="keep the tip histories here")
    args = ap.parse_args()
    print(json.dumps(machine.context("compare_exudyn")), flush=True)
    try:
        import exudyn as exu
    except Exception as e:  # noqa: BLE001
        return skip("exudyn not importable (pip install exudyn): %s" % e)
    if not os.path.exists(args.exe):
        return skip("slidebeam executable not found: %s (build target bench_sliding)" % args.exe)
    save = lambda name: os.path.join(args.save_dir, name) if args.save_dir else None
    load = os.getloadavg()
    if args.ref:
        ref = es.read_tip_csv(args.ref)
        out({"skipped": False, "what": "reference", "file": args.ref, "exudyn_version": exu.__version__,
             "loadavg": load})
    else:
        runs, ref = run_slidebeam(args.exe, args.ref_n, args.ref_dt, args.t_end, 1, save("ref.csv"))
        out({"skipped": False, "what": "reference", "slidebeam_n": args.ref_n, "dt": args.ref_dt,
             "cpu_s": runs[-1]["cpu_s"], "exudyn_version": exu.__version__, "loadavg": load})
    ref = [r for r in ref if r[0] <= args.t_end + 1e-9]
    if args.galerkin:
        g = es.read_tip_csv(args.galerkin)
        out({"what": "reference_check", "against": "galerkin", "file": args.galerkin, **es.errors(g, ref, args.t_end)})

    results = []
    for n, dt in pairs(args.sb, int):
        runs, rows = run_slidebeam(args.exe, n, dt, args.t_end, args.reps, save("sb_n%d_dt%g.csv" % (n, dt)))
        cpus = [r["cpu_s"] for r in runs]
        e = es.errors(rows, ref, args.t_end) or {}
        d = {"what": "run", "code": "slidebeam", "n": n, "dt": dt, "cpu_s_median": statistics.median(cpus),
             "cpu_s": cpus, "wall_s_median": statistics.median(r["wall_s"] for r in runs),
             "iterations_per_step": runs[-1]["iterations_per_step"], "preload_f2": runs[-1]["preload_f2"],
             "completed": all(r["completed"] for r in runs), **e}
        results.append(d)
        out(d)
    for h, dt in pairs(args.exu, float):
        try:
            st, ne, f2, ys, stats, rows, cpus, walls = run_exudyn(exu, h, dt, args.exu_h_free, args.t_end, args.reps)
        except Exception as ex:  # noqa: BLE001
            d = {"what": "run", "code": "exudyn", "h": h, "dt": dt, "completed": False, "error": str(ex)}
            results.append(d)
            out(d)
            continue
        if args.save_dir:
            with open(save("exu_h%g_dt%g.csv" % (h, dt)), "w") as f:
                f.write("t,tip_deflection\n")
                f.writelines("%.10g,%.17g\n" % r for r in rows)
        e = es.errors(rows, ref, args.t_end) or {}
        d = {"what": "run", "code": "exudyn", "h": h, "h_free": st.h_free, "dt": dt, "elements": ne,
             "rho_inf": st.rho_inf, "abs_tol": st.abs_tol, "cpu_s_median": statistics.median(cpus), "cpu_s": cpus,
             "wall_s_median": statistics.median(walls), "preload_f2": f2, "static_tip": ys, **stats, **e}
        results.append(d)
        out(d)

    for measure in ("e_hist", "e_amp"):
        ok = lambda d: d.get("completed", True) and measure in d and abs(d[measure]) <= args.target
        best = {}
        for code in ("slidebeam", "exudyn"):
            c = [d for d in results if d["code"] == code and ok(d)]
            best[code] = min(c, key=lambda d: d["cpu_s_median"]) if c else None
        sb, ex = best["slidebeam"], best["exudyn"]
        s = {"what": "ratio", "measure": measure, "target": args.target,
             "slidebeam": {k: sb[k] for k in ("n", "dt", "cpu_s_median", measure)} if sb else None}
        if ex:
            s.update(exudyn={k: ex[k] for k in ("h", "dt", "elements", "cpu_s_median", measure)}, extrapolated=False)
        else:
            exr = [d for d in results if d["code"] == "exudyn" and measure in d]
            if exr:  # the finest dt, and only the asymptotic range (a phase error > 0.5 rad saturates e_hist)
                dtmin = min(d["dt"] for d in exr)
                exr = [d for d in exr if d["dt"] == dtmin and abs(d[measure]) < 0.5]
            if len(exr) >= 2:
                a, p = fit([d["h"] for d in exr], [abs(d[measure]) for d in exr])
                b, q = fit([d["h"] for d in exr], [d["cpu_s_median"] for d in exr])
                h_t = math.exp((math.log(args.target) - a) / p)
                s.update(exudyn={"h_target": h_t, "dt": dtmin, "cpu_s_extrapolated": math.exp(b + q * math.log(h_t)),
                                 "error_order_in_h": p, "cpu_exponent_in_h": q,
                                 "best_measured": min((abs(d[measure]), d["h"]) for d in exr)},
                         extrapolated=True)
                ex = {"cpu_s_median": s["exudyn"]["cpu_s_extrapolated"]}
        if sb and ex:
            s["ratio_cpu"] = ex["cpu_s_median"] / sb["cpu_s_median"]
        out(s)
    out({"what": "end", "loadavg": os.getloadavg()})
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Convergence study of the Exudyn reverse-spaghetti model (exudyn_spaghetti.py) against a
reference tip history (issue #8). One JSON line per run on stdout.
  python3 benchmarks/exudyn_convergence.py --ref REF.csv --h 0.02,0.01 [--h-free H] [--dt 1e-3]
      [--rho-inf 0.9] [--newmark] [--full-newton] [--abs-tol 1e-5] [--t-end 10] [--save-prefix P]
REF.csv: columns t and tip_deflection (bench_sliding --tip or a Galerkin run's output), e.g. slidebeam n = 64, dt = 2.5e-5.
Accuracy measures: see exudyn_spaghetti.errors (e_hist: max |tip - tip_ref| over the run relative
to max |tip_ref|; e_amp: max |tip| over the last 2 s relative to the reference's).
Skips cleanly ({"skipped": true, ...}) without exudyn.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exudyn_spaghetti as es  # noqa: E402
import machine  # noqa: E402


def floats(s):
    return [float(x) for x in s.split(",")]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", required=True)
    ap.add_argument("--h", type=floats, default=[0.02])
    ap.add_argument("--h-free", type=float, default=None, help="element length of the initially free part")
    ap.add_argument("--dt", type=floats, default=[1e-3])
    ap.add_argument("--rho-inf", type=floats, default=[0.9])
    ap.add_argument("--newmark", action="store_true", help="Newmark 1/4, 1/2 instead of generalized-alpha")
    ap.add_argument("--full-newton", action="store_true")
    ap.add_argument("--no-adaptive", action="store_true")
    ap.add_argument("--abs-tol", type=float, default=1e-5)
    ap.add_argument("--rel-tol", type=float, default=1e-8)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--mesh-t-end", type=float, default=None, help="mesh of a longer run (stall tests)")
    ap.add_argument("--save-prefix", default="")
    args = ap.parse_args()
    print(json.dumps(machine.context("exudyn_convergence")), flush=True)
    try:
        import exudyn as exu
    except Exception as e:  # noqa: BLE001
        print(json.dumps({"benchmark": "exudyn_convergence", "skipped": True, "reason": "exudyn not importable: %s" % e}))
        return 0
    ref = [r for r in es.read_tip_csv(args.ref) if r[0] <= args.t_end + 1e-9]
    for h in args.h:
        for dt in args.dt:
            for rho in args.rho_inf:
                st = es.Settings(t_end=args.t_end, dt=dt, h=h, h_free=args.h_free, rho_inf=rho, newmark=args.newmark,
                                 abs_tol=args.abs_tol, rel_tol=args.rel_tol, modified_newton=not args.full_newton,
                                 adaptive_step=not args.no_adaptive, mesh_t_end=args.mesh_t_end)
                out = {"benchmark": "exudyn_convergence", "exudyn_version": exu.__version__, **st.describe()}
                try:
                    m = es.Model(exu, st)
                    f2, y0 = m.preload_for_deflection()
                    rows, cpu, wall, ys, stats = m.dynamic(f2)
                    out.update(elements=m.ne, preload_f2=f2, static_tip=ys, cpu_s=cpu, wall_s=wall, **stats)
                    err = es.errors(rows, ref, args.t_end)
                    if err:
                        out.update(err)
                    else:
                        out.update(completed=False, t_reached=rows[-1][0])
                    if args.save_prefix:
                        with open("%s_h%g_dt%g_r%g.csv" % (args.save_prefix, h, dt, rho), "w") as f:
                            f.write("t,tip_deflection\n")
                            for t, y in rows:
                                f.write("%.10g,%.17g\n" % (t, y))
                except Exception as e:  # noqa: BLE001
                    out.update(completed=False, error=str(e))
                print(json.dumps(out), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""scipy's solve_ivp against our own integrator on the same Galerkin model (issue #21).

The model is a Galerkin case (default: galerkin-tc02, test case #2 of 4.2.3.1, nonlinear,
shortened to --t-end s) with --modes modes; our run is `slidebeam.run_case` (Dormand-Prince
5(4) in C++, the case's rtol/atol), the others are scipy.integrate.solve_ivp with
slidebeam.galerkin's rhs and, for the implicit methods, its Jacobian. One JSON line per method
with the CPU time, the number of rhs / Jacobian evaluations and the largest difference of its
tip history from a reference run (DOP853 at rtol 1e-12), relative to max |tip|; a summary
line with the CPU-time ratios against our run. No timing is asserted anywhere.

    python3 benchmarks/galerkin_scipy.py [--case galerkin-tc02] [--modes 4] [--t-end 2]
        [--methods RK45,DOP853,Radau,BDF,LSODA] [--rtol 1e-8] [--atol 1e-10]
"""
import argparse
import json
import sys
import time

import numpy as np


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="galerkin-tc02")
    ap.add_argument("--modes", type=int, default=4)
    ap.add_argument("--model", default=None, choices=[None, "linear", "nonlinear"], help="default: the case's")
    ap.add_argument("--t-end", type=float, default=2.0)
    ap.add_argument("--output-dt", type=float, default=0.01)
    ap.add_argument("--methods", default="RK45,DOP853,Radau,BDF,LSODA")
    ap.add_argument("--rtol", type=float, default=1e-8)
    ap.add_argument("--atol", type=float, default=1e-10)
    a = ap.parse_args(argv)
    try:
        from scipy.integrate import solve_ivp
    except ImportError:
        print("galerkin_scipy.py needs scipy (pip install scipy)", file=sys.stderr)
        return 2
    import slidebeam as sb

    overrides = {"galerkin.modes": a.modes, "analysis.t_end": a.t_end, "analysis.output_dt": a.output_dt, "analysis.rtol": a.rtol,
                 "analysis.atol": a.atol}
    if a.model:
        overrides["galerkin.model"] = a.model
    try:
        case = sb.case_with(a.case, overrides=overrides)
        m = sb.galerkin.model(case)
    except sb.InputError as e:
        print(f"galerkin_scipy.py: {e}", file=sys.stderr)
        return 2
    t_eval = m.t_eval
    ref = solve_ivp(m.rhs, m.t_span, m.y0, method="DOP853", t_eval=t_eval, rtol=1e-12, atol=1e-14)
    tip_ref = m.tip_deflection(ref.y)
    amp = np.abs(tip_ref).max()

    def report(name, cpu, tip, nfev, njev, ok):
        diff = float(np.abs(tip - tip_ref).max() / amp) if ok else float("nan")
        row = {"benchmark": "galerkin_scipy", "method": name, "modes": m.modes, "nonlinear": m.nonlinear, "t_end": a.t_end,
               "rtol": a.rtol, "atol": a.atol, "cpu_s": cpu, "nfev": nfev, "njev": njev, "completed": bool(ok),
               "max_tip_difference_rel": diff}
        print(json.dumps(row), flush=True)
        return row

    rows = []
    c0 = time.process_time()
    ours = sb.run_case(case)
    rows.append(report("slidebeam-rk45", time.process_time() - c0, np.asarray(ours["tip_deflection"]), None, None, ours.completed))
    for method in [s for s in a.methods.split(",") if s]:
        implicit = method in ("Radau", "BDF", "LSODA")
        # atol acts on y = [q, dq/dt]; the case's atol is on [q, dq/dtau], dq/dt = c dq/dtau
        atol = np.concatenate([np.full(m.modes, a.atol), np.full(m.modes, a.atol * m.time_scale)])
        c0 = time.process_time()
        extra = {"jac": m.jacobian} if implicit else {}  # the explicit methods warn about a jac
        sol = solve_ivp(m.rhs, m.t_span, m.y0, method=method, t_eval=t_eval, rtol=a.rtol, atol=atol, **extra)
        cpu = time.process_time() - c0
        tip = m.tip_deflection(sol.y) if sol.success else None
        rows.append(report(method, cpu, tip, int(sol.nfev), int(sol.njev), sol.success and tip.shape == tip_ref.shape))
    base = rows[0]["cpu_s"]
    print(json.dumps({"benchmark": "galerkin_scipy_summary", "modes": m.modes, "reference": "DOP853 rtol 1e-12",
                      "cpu_ratio_to_slidebeam": {r["method"]: r["cpu_s"] / base for r in rows[1:]},
                      "completed": all(r["completed"] for r in rows)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())

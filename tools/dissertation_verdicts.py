#!/usr/bin/env python3
"""Regenerates every number of docs/dissertation-verdicts.md (issue #20): one verdict per
claim of chapters 2, 4 and 6 of the dissertation, each measured by runs of the CLI
(build/apps/slidebeam) and, for the instantaneous-frequency reading of (4.1.34)/(6.1.4), of
the Python module (slidebeam.SlidingBeam with a UserMotion).

    python3 tools/dissertation_verdicts.py                  # every row, prints the numbers
    python3 tools/dissertation_verdicts.py --subset ci      # the quick rows (< 60 s), compared
                                                            # with the numbers of the doc
    python3 tools/dissertation_verdicts.py --rows 6.5-damped 4.2.3-tc06 --exe build/apps/slidebeam

Each row measures a few numbers (dict name -> value). tools/dissertation_verdicts_expected.json
holds the numbers printed in docs/dissertation-verdicts.md (a full run, --write-expected); every
run (not only --subset ci) compares with them and exits with 1 when one is off by more than
its tolerance (TOL: relative, with absolute floors ABS for quantities near zero). A run that
stops early is not an error here: its stop time is one of the numbers (`*_t_last`).
The row 6.1.3-perturbed-instantaneous-cli needs a CLI with `[motion] omega = "instantaneous"`. Tolerances: the runs are deterministic (fixed-step Newmark / RK45 at
fixed tolerances), so 1e-3 relative would already be loose for the same binary; 2e-3 absorbs
changes in the last digit printed in the doc (3–4 significant digits) and compiler / BLAS
rounding; step counts and run-stop times have their own.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]

# --------------------------------------------------------------------------- running

EXE = None
WORK = None


def find_exe(explicit=None):
    """The CLI: --exe, $SLIDEBEAM_EXE, build/apps/slidebeam of this tree, of /work/main, or PATH."""
    for c in (explicit, os.environ.get("SLIDEBEAM_EXE"), str(ROOT / "build" / "apps" / "slidebeam")):
        if c and os.path.exists(c):
            return c
    return shutil.which("slidebeam")


class Run:
    """A finished CLI run: columns as numpy-free lists, completed flag and message."""

    def __init__(self, cols, rows, completed, message):
        self.cols, self.rows, self.completed, self.message = cols, rows, completed, message
        self.idx = {c: i for i, c in enumerate(cols)}

    def col(self, name):
        i = self.idx[name]
        return [r[i] for r in self.rows]

    @property
    def t_last(self):
        return self.rows[-1][0] if self.rows else float("nan")


_counter = [0]


def run(example_or_file, *sets, t_end=None):
    """`slidebeam run -q <example or file> --set k=v ... -o x.csv`; returns a Run (partial on failure)."""
    _counter[0] += 1
    out = os.path.join(WORK, "r%d.csv" % _counter[0])
    args = [EXE, "run", "-q"]
    if example_or_file.endswith(".toml"):
        args.append(example_or_file)
    else:
        args += ["-e", example_or_file]
    for s in sets:
        args += ["--set", s]
    if t_end is not None:
        args += ["--set", "analysis.t_end=%r" % t_end]
    args += ["-o", out]
    p = subprocess.run(args, capture_output=True, text=True)
    if not os.path.exists(out):
        raise RuntimeError("%s: %s" % (" ".join(args), p.stderr.strip()))
    with open(out) as f:
        rd = csv.reader(f)
        cols = next(rd)
        rows = [[float(x) for x in r] for r in rd if r]
    os.remove(out)
    return Run(cols, rows, p.returncode == 0, p.stderr.strip())


def fifths(r, column="tip_u2", parts=5, scale=100.0):
    """max |column| over each fifth of the run [cm by default] (slidebeam.sliding.window_maxima)."""
    t, y = r.col("t"), [abs(v) for v in r.col(column)]
    t0, t1 = t[0], t[-1]
    out = []
    for k in range(parts):
        a, b = t0 + (t1 - t0) * k / parts, t0 + (t1 - t0) * (k + 1) / parts
        out.append(scale * max(v for tt, v in zip(t, y) if a - 1e-12 <= tt <= b + 1e-12))
    return out


def maxabs(r, column="tip_u2", scale=100.0, t_from=-1e300, t_to=1e300):
    return scale * max(abs(v) for tt, v in zip(r.col("t"), r.col(column)) if t_from <= tt <= t_to)


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def max_history_diff(a, b, column_a="tip_u2", column_b=None):
    """max over common output times of |a - b| / max |b| (the histories on the same grid)."""
    column_b = column_b or column_a
    tb = {round(t, 9): v for t, v in zip(b.col("t"), b.col(column_b))}
    amp = max(abs(v) for v in tb.values())
    d = 0.0
    for t, v in zip(a.col("t"), a.col(column_a)):
        k = round(t, 9)
        if k in tb:
            d = max(d, abs(v - tb[k]))
    return d / amp


def up_crossings(r, column="tip_u2"):
    t, y = r.col("t"), r.col(column)
    out = []
    for i in range(1, len(t)):
        if y[i - 1] < 0.0 <= y[i]:
            out.append(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]))
    return out


def galerkin(example, *sets, modes=None, model=None, t_end=None):
    s = list(sets)
    if modes is not None:
        s.append("galerkin.modes=%d" % modes)
    if model is not None:
        s.append("galerkin.model=%s" % model)
    return run(example, *s, t_end=t_end)


# --------------------------------------------------------------------------- rows

ROWS = {}


def row(rid, ci=False):
    def deco(fn):
        ROWS[rid] = (fn, ci)
        return fn
    return deco


def fifth_keys(prefix, values):
    return {"%s_%d" % (prefix, k + 1): v for k, v in enumerate(values)}


# ---- chapter 2: statics

@row("2.1.3-tip-load", ci=True)
def r_tip_load():
    """CGSM vs CESM on coarse meshes, k = 10 tip load; error against the elastica
    (Mattiasson 1981, tests/REFERENCES.md: v/L = 0.81061, u/L = -0.55500 at k = 10)."""
    vx, ux = 0.81061, -0.55500  # REFERENCES.md, 5 digits; 64 CGSM elements agree to 5e-8
    out = {}
    for strain in ("cesm", "cgsm"):
        for n in (2, 4):
            r = run("tip-load", "mesh.formulation=%s" % strain, "mesh.elements=%d" % n)
            v, u = r.col("tip_u2")[-1] / 100.0, r.col("tip_u1")[-1] / 100.0
            out["%s_n%d_err" % (strain, n)] = math.hypot(v - vx, u - ux)
            out["%s_n%d_iter" % (strain, n)] = sum(r.col("iterations"))
    return out


@row("2.1.3-end-moment", ci=True)
def r_end_moment():
    """End moment rolling the cantilever to a full circle (a = 2 pi): total Newton
    iterations, CESM vs CGSM, 4 elements, 6 and 10 increments (the text: 14/10 iterations
    per increment CGSM, 5/4 CESM)."""
    out = {}
    for strain in ("cesm", "cgsm"):
        for inc in (6, 10):
            r = run("end-moment", "mesh.formulation=%s" % strain, "mesh.elements=4", "analysis.increments=%d" % inc)
            out["%s_inc%d_iter_per_inc" % (strain, inc)] = sum(r.col("iterations")) / inc
            out["%s_inc%d_tip_u1" % (strain, inc)] = r.col("tip_u1")[-1]
    return out


@row("2.1.3-post-buckling", ci=True)
def r_post_buckling():
    """Post-buckling, P = 2.03 P_cr with a +0.1 % transverse perturbation: the perturbed
    elastica has the tip at y/L = +0.7953. With the text's 4 increments and plain load control
    (the branch check off) the path lands on the mirrored branch; with a 0.4 % perturbation (the
    text's protocol, see below) it does not; with the branch check (the default) the jumping
    increment is cut back and the path stays on the perturbation's side."""
    out = {}
    for n in (4, 16):
        for inc in (4, 40):
            r = run("post-buckling", "mesh.elements=%d" % n, "analysis.increments=%d" % inc, "analysis.branch_check=false")
            out["n%d_inc%d_y_over_L" % (n, inc)] = r.col("tip_u2")[-1] / 100.0
            out["n%d_inc%d_iter_per_inc" % (n, inc)] = sum(r.col("iterations")) / inc
            out["n%d_inc%d_theta" % (n, inc)] = r.col("tip_theta")[-1]
        # the text applies the whole perturbation "on the first load increment": relative to the
        # axial load of increment 1 of 4 that is 4 x 0.1 %; our loads are proportional. Proxy: a
        # 0.4 % perturbation, proportional (its final tip differs from the 0.1 % one by 4e-4 L)
        r = run("post-buckling", "mesh.elements=%d" % n, "analysis.increments=4", "analysis.branch_check=false",
                "loads.0.force=[-416.66666666666667, 1.6666666666666667]")
        out["n%d_inc4_pert0.4pct_y_over_L" % n] = r.col("tip_u2")[-1] / 100.0
        r = run("post-buckling", "mesh.elements=%d" % n, "analysis.increments=4")
        out["n%d_inc4_checked_y_over_L" % n] = r.col("tip_u2")[-1] / 100.0
        out["n%d_inc4_checked_states" % n] = len(r.col("tip_u2"))
        r = run("post-buckling", "mesh.elements=%d" % n, "analysis.control=arc-length")
        out["n%d_arc_y_over_L" % n] = r.col("tip_u2")[-1] / 100.0
        out["n%d_arc_states" % n] = len(r.col("tip_u2"))
    return out


@row("2.1.1-bend45", ci=True)
def r_bend45():
    """45-degree bend (3D UL), 8 elements, 60 increments: Bathe & Bolourchi's tip
    (U, V, W) = (13.4, 23.5, 53.4) in, as the text quotes them."""
    r = run("bend45")
    return {"u1": r.col("tip_u1")[-1], "u2": r.col("tip_u2")[-1], "u3": r.col("tip_u3")[-1]}


# ---- chapter 2: dynamics (trusses)

@row("2.2.2-bathe-dt", ci=True)
def r_bathe_dt():
    """Bathe pendulum: dt = 0.01 s correct, dt = 0.05 s wrong; with the file's EA = 1e8 N and
    with the recalled EA = 1e4 N. Energy error = max |T + U - W_ext| [J]."""
    out = {}
    for ea in ("1.0e8", "1.0e4"):
        for dt in ("0.01", "0.05"):
            r = run("bathe-pendulum", "trusses.0.E=%s" % ea, "analysis.dt=%s" % dt, "analysis.balance_check=off")
            e = [k + s - w for k, s, w in zip(r.col("kinetic_energy"), r.col("strain_energy"), r.col("external_work"))]
            key = "EA%s_dt%s" % (ea.replace("1.0e", "1e"), dt)
            out[key + "_energy_err"] = max(abs(v - e[0]) for v in e)
            out[key + "_max_y"] = max(r.col("tip_u2"))
            out[key + "_completed"] = float(r.completed)
            out[key + "_t_last"] = r.t_last
    return out


@row("2.2.2-bathe-iteration", ci=True)
def r_bathe_iter():
    """No iteration (max_iterations = 1) vs full Newton, dt = 0.01 s; and the tolerance
    effect (energy_tolerance 1e-2, 1e-6 vs the file's 1e-14, alone and with the residual guard
    loosened to the same value, full and modified Newton): max energy error [J] over 10 s,
    mgL = 196.2 J; max |tip_u2 - tip_u2(full)| [m]."""
    out = {}
    cases = {"full": [], "one_iteration": ["analysis.max_iterations=1", "analysis.energy_tolerance=1",
                                           "analysis.residual_tolerance=100"],
             "etol1e-2": ["analysis.energy_tolerance=1e-2"], "etol1e-6": ["analysis.energy_tolerance=1e-6"],
             # the text's criterion is the residual energy alone (2.1.35): loosen our residual guard too
             "etol_rtol1e-2": ["analysis.energy_tolerance=1e-2", "analysis.residual_tolerance=1e-2"],
             "etol_rtol1e-1": ["analysis.energy_tolerance=1e-1", "analysis.residual_tolerance=1e-1"],
             "modified_etol_rtol1e-2": ["analysis.newton=modified", "analysis.energy_tolerance=1e-2",
                                        "analysis.residual_tolerance=1e-2"]}
    ref = None
    for name, s in cases.items():
        r = run("bathe-pendulum", *s, "analysis.balance_check=off")
        e = [k + s_ - w for k, s_, w in zip(r.col("kinetic_energy"), r.col("strain_energy"), r.col("external_work"))]
        out[name + "_energy_err"] = max(abs(v - e[0]) for v in e)
        y = r.col("tip_u2")
        if ref is None:
            ref = y
        out[name + "_max_dev_from_full"] = max(abs(a - b) for a, b in zip(y, ref))
    return out


@row("2.2.2-snap-through", ci=True)
def r_snap():
    """Snap-through (2.2.42): the orbit leaves the well of A only above the barrier,
    0.125 (K = 0) and 0.2109375 (K = 0.125, the text's 0.21); K = 0.5 never. min Y at 0.98 and
    1.02 times the barrier energy; dt = 0.01 trapezoidal Newmark, 40 s."""
    out = {}
    for K, barrier in ((0.0, 0.125), (0.125, 0.2109375), (0.5, 5.0)):
        for f in (0.98, 1.02):
            v = -math.sqrt(2.0 * barrier * f)
            r = run("snap-through", "springs.0.stiffness=%r" % K, "initial.velocity.0.u2=%r" % v)
            out["K%g_x%g_minY" % (K, f)] = min(r.col("tip_u2"))
    return out


@row("2.2.2-bifurcation", ci=True)
def r_bif():
    """One-d.o.f. bifurcation (2.2.44): critical kinetic co-energy 1.0 <-> v = 100 in/s; the
    mass passes the horizontal (tip y < 0) only above it, on the side of the velocity."""
    out = {}
    for v in (98.0, 102.0, -102.0):
        r = run("bifurcation-1dof", "initial.velocity.0.u1=%r" % v)
        y = [10.0 + u for u in r.col("tip_u2")]
        out["v%g_min_y" % v] = min(y)
        out["v%g_x_at_min_y" % v] = r.col("tip_u1")[y.index(min(y))]
    return out


@row("2.2.2-truss-2dof", ci=True)
def r_truss2():
    """Two-d.o.f. truss at 70 in/s: dt = 0.01 s bounded (the text: yes); dt = 0.1 s (the
    text: false escape) with trapezoidal Newmark and with the energy-conserving scheme, 40 s;
    and the escape velocity bracket at dt = 0.001 s (exact saddle for this geometry: 91.287)."""
    out = {}
    variants = (("0.01", "newmark", []), ("0.1", "newmark", []), ("0.1", "energy-conserving", []),
                # suspected flaws switched on: loose tolerances (energy and residual), one iteration
                ("0.1", "newmark-loose", ["analysis.energy_tolerance=1e-2", "analysis.residual_tolerance=1e-2"]),
                ("0.1", "newmark-1iter", ["analysis.max_iterations=1", "analysis.energy_tolerance=1",
                                          "analysis.residual_tolerance=100"]))
    for dt, integ, extra in variants:
        r = run("truss-2dof", "analysis.dt=%s" % dt, "analysis.integrator=%s" % integ.split("-l")[0].split("-1")[0],
                "analysis.t_end=40", "analysis.balance_check=off", *extra)
        y = [10.0 + u for u in r.col("tip_u2")]
        e = [k + s for k, s in zip(r.col("kinetic_energy"), r.col("strain_energy"))]
        key = "dt%s_%s" % (dt, integ)
        out[key + "_min_y"] = min(y)
        out[key + "_energy_err"] = max(abs(v - e[0]) for v in e)
        out[key + "_t_last"] = r.t_last
    for v in (91.0, 95.0, 100.0):
        r = run("truss-2dof", "analysis.dt=0.001", "initial.velocity.0.u1=%r" % v, "analysis.t_end=10")
        out["v%g_min_y" % v] = min(10.0 + u for u in r.col("tip_u2"))
    return out


@row("2.2.2-damped-cantilever", ci=True)
def r_damped_cantilever():
    """Damped cantilever under an infinite-duration load: CC settles on its static solution,
    UL keeps an offset that shrinks with dt (3 s, 8 elements). Static: 30.176131 in (CC)."""
    out = {}
    for f in ("cgsm", "ul"):
        for dt in ("1e-3", "2.5e-4"):
            r = run("damped-cantilever", "mesh.formulation=%s" % f, "analysis.dt=%s" % dt)
            out["%s_dt%s_tip_u2" % (f, dt)] = r.col("tip_u2")[-1]
    return out


# ---- chapter 4: Galerkin model

TC = {  # example: (claim parameter overrides of the figure with the text's unstable-linear claim)
    "galerkin-tc01": [], "galerkin-tc02": [], "galerkin-tc04": [], "galerkin-tc05": [],
    "galerkin-tc06": [], "galerkin-tc07": [], "galerkin-tc09": [], "galerkin-tc10": [], "galerkin-tc11": [],
}


def _tc(example, sets=(), modes=None):
    lin = galerkin(example, *sets, model="linear", modes=modes)
    nl = galerkin(example, *sets, model="nonlinear", modes=modes)
    return lin, nl


@row("4.2.3-test-cases", ci=True)
def r_test_cases():
    """Test cases #1-#11 (4 modes, undamped except #8, #11): max |tip| over the run [cm],
    linear and nonlinear Galerkin, and max |tip_nl - tip_lin| / max |tip_lin|."""
    out = {}
    for ex, sets in TC.items():
        lin, nl = _tc(ex, sets)
        k = ex.replace("galerkin-", "")
        out[k + "_lin_max"] = maxabs(lin, "tip_deflection")
        out[k + "_nl_max"] = maxabs(nl, "tip_deflection")
        out[k + "_diff"] = max_history_diff(nl, lin, "tip_deflection")
    return out


@row("4.2.3-tc08")
def r_tc08():
    """#8 (perturbed extrusion, omega_hat = 11 omega1(L0) fixed, Yuh & Young, 8 modes as the
    example): max |tip| [cm], linear and nonlinear, and the 6-mode run (convergence)."""
    out = {}
    for N in (6, 8):
        lin, nl = _tc("galerkin-tc08", modes=N)
        out["N%d_lin_max" % N] = maxabs(lin, "tip_deflection")
        out["N%d_nl_max" % N] = maxabs(nl, "tip_deflection")
    return out


@row("4.2.3-tc06-tc10-unstable", ci=True)
def r_tc06_tc10():
    """#6 with c0 = 1.05 m (Fig. 4.2.12) and #10 with c0 = 0.931 m (Fig. 4.2.19): the text's
    'linear unstable, nonlinear bounded'. Per fifth of the run [cm], linear and nonlinear,
    4 and 8 modes."""
    out = {}
    for ex, c0 in (("galerkin-tc06", "1.05"), ("galerkin-tc10", "0.931")):
        k = ex.replace("galerkin-", "")
        for N in (4, 8):
            lin, nl = _tc(ex, ["motion.c0=%s" % c0], modes=N)
            out.update(fifth_keys("%s_N%d_lin" % (k, N), fifths(lin, "tip_deflection")))
            out.update(fifth_keys("%s_N%d_nl" % (k, N), fifths(nl, "tip_deflection")))
    return out


FE_TC06 = ["motion.L0=1.5", "motion.c0=1.05", "motion.t0=0.875", "initial.tip_deflection=0.075",
           "damping.kind=none", "analysis.t_end=3.5", "analysis.dt=5e-4", "output.every=2"]


@row("4.2.3-tc06-fe")
def r_tc06_fe():
    """#6 with c0 = 1.05 m by the finite-element sliding beam (the second route): CC, UL and
    linear, 8 and 16 elements, per fifth [cm]. Same case as galerkin-tc06 (the FE
    repositional-extrusion example with L0, c0, t0, d of #6, undamped)."""
    out = {}
    for f in ("linear", "cc", "ul"):
        for n in (8, 16):
            if f == "ul" and n == 16:
                continue
            r = run("repositional-extrusion", *FE_TC06, *form(f), "sliding.elements=%d" % n)
            out.update(fifth_keys("%s_n%d" % (f, n), fifths(r)))
            out["%s_n%d_completed" % (f, n)] = float(r.completed)
    return out


TC10_FE = """title = "Test case #10 (c0 = 0.931 m, Fig. 4.2.19) by the finite-element sliding beam"
[beam]
E = 68.96e9
A = 4.3434e-5
I = 1.059e-11
rho = 3144.3858
[motion]
kind = "repositional"
L0 = 1.5
c0 = 0.931
t0 = 0.875
[sliding]
formulation = "cc"
elements = 8
far_end = "clamped"
[initial]
mode = 1            # clamped-clamped mode 1, mid-span deflection 0.075 m (5 % of L0)
amplitude = 0.075
[analysis]
t_end = 3.5
dt = 5e-4
[output]
every = 2
"""


@row("4.2.3-tc10-fe")
def r_tc10_fe():
    """#10 with c0 = 0.931 m (Fig. 4.2.19), both routes started in clamped-clamped mode 1 at
    0.075 m mid-span (the FE clamped-clamped case has no static-load start): FE CC / UL /
    linear (8 and 16 elements) and the Galerkin model (linear / nonlinear, 4 and 8 modes,
    initial.shape = mode1), per fifth [cm] of the mid-span deflection."""
    path = os.path.join(WORK, "tc10_fe.toml")
    with open(path, "w") as f:
        f.write(TC10_FE)
    out = {}
    # n = 16 needs dt = 2.5e-4: at 5e-4 its trapezoidal run creates energy and the balance
    # check stops it at 0.89 s
    for fm, n, dt in (("cc", 8, "5e-4"), ("cc", 8, "2.5e-4"), ("cc", 16, "2.5e-4"), ("ul", 8, "5e-4"),
                      ("linear", 8, "5e-4")):
        r = run(path, *form(fm), "sliding.elements=%d" % n, "analysis.dt=%s" % dt,
                "output.every=%d" % (2 if dt == "5e-4" else 4))
        key = "fe_%s_n%d_dt%s" % (fm, n, dt)
        out.update(fifth_keys(key, fifths(r, "tip_deflection")))
        out[key + "_completed"] = float(r.completed)
    for N in (4, 8):
        lin, nl = _tc("galerkin-tc10", ["motion.c0=0.931", "initial.shape=mode1"], modes=N)
        out.update(fifth_keys("galerkin_lin_N%d" % N, fifths(lin, "tip_deflection")))
        out.update(fifth_keys("galerkin_nl_N%d" % N, fifths(nl, "tip_deflection")))
    return out


def _gravity(modes):
    out = {}
    for ex in ("galerkin-gravity-1", "galerkin-gravity-2"):
        k = ex.replace("galerkin-", "")
        for N in modes:
            lin, nl = _tc(ex, modes=N)
            out["%s_N%d_lin_last" % (k, N)] = fifths(lin, "tip_deflection")[-1]
            out["%s_N%d_nl_last" % (k, N)] = fifths(nl, "tip_deflection")[-1]
            out["%s_N%d_diff" % (k, N)] = max_history_diff(nl, lin, "tip_deflection")
    return out


@row("4.3-gravity")
def r_gravity():
    """4.3: 'the necessity of including the nonlinear terms': galerkin-gravity-1 and -2,
    linear vs nonlinear, max over the last fifth [cm] and max |tip_nl - tip_lin| / max |tip_lin|, 4 modes."""
    return _gravity((4,))


@row("4.3-gravity-modes")
def r_gravity_modes():
    """The same with 8 modes (convergence; 60 s)."""
    return _gravity((8,))


GRAVITY_FE = ["motion.L0=1.5", "initial.tip_deflection=0.075", "damping.kind=none", "analysis.t_end=11",
              "sliding.elements=8", "analysis.dt=5e-4", "output.every=2", "sliding.gravity_channel=[9.81, 0.0]"]


@row("4.3-gravity-fe")
def r_gravity_fe():
    """4.3 by the finite-element sliding beam (second route): test case #1 (the spaghetti example
    with L0 = 1.5 m, d = 0.075 m, undamped, g = 9.81 m/s^2 along the channel axis, away from
    the channel, as galerkin-gravity-1), CC vs linear, 8 elements, dt = 5e-4 (CC with
    generalized-alpha rho_inf = 0.9: trapezoidal Newmark trips the balance check at 10.93 s,
    L = 0.25 m); and linear without gravity. Per fifth [cm]."""
    out = {}
    for name, s in (("cc", ["sliding.formulation=cc", "analysis.integrator=generalized-alpha", "analysis.rho_inf=0.9"]),
                    ("linear", form("linear")),
                    ("linear_g0", form("linear") + ["sliding.gravity_channel=[0.0, 0.0]"])):
        r = run("spaghetti", *GRAVITY_FE, *s)
        out.update(fifth_keys(name, fifths(r)))
        out[name + "_completed"] = float(r.completed)
    g = galerkin("galerkin-gravity-1", "galerkin.gravity=0", model="linear")
    out.update(fifth_keys("galerkin_linear_g0", fifths(g, "tip_deflection")))
    return out


@row("4.1.4.3-perturbed-galerkin", ci=True)
def r_perturbed_galerkin():
    """4.1.4.3: the perturbation (eps = 0.0133, omega_hat = 11 omega1(L0), fixed) 'suppresses'
    the oscillation: galerkin-perturbed (0.6 s) against the same run with eps = 0, per fifth [cm]."""
    out = {}
    for eps in ("0.0133", "0"):
        r = galerkin("galerkin-perturbed", "motion.eps=%s" % eps, modes=8)
        out.update(fifth_keys("eps%s" % eps, fifths(r, "tip_deflection")))
    return out


# ---- chapter 6: finite-element sliding beam

# The linear (inextensible) element does not foreshorten: its tip is at distance
# sqrt(L^2 + u2^2) > L from the exit, which the reach check (docs/integrators.md) reports as
# "left the physical branch" (e.g. at t = 0 with the 17.6 cm release). The check is meant
# for the nonlinear elements; linear runs go with it off (its energy check goes with it, so
# linear runs are not energy-audited here).
LINEAR_OFF = ["analysis.balance_check=off"]


def form(f):
    return ["sliding.formulation=%s" % f] + (LINEAR_OFF if f == "linear" else [])


def _formulations(example, sets=(), forms=("linear", "cc", "ul")):
    return {f: run(example, *sets, *form(f)) for f in forms}


@row("6.1-linear-vs-galerkin", ci=True)
def r_fe_vs_galerkin():
    """6.1/6.6: 'both formulations give the same results when the nonlinear part is off':
    the linear FE sliding beam against the linear Galerkin model (8 modes), reverse spaghetti,
    undamped, 1 cm, 2 s; and CC / UL against linear. Max history difference / amplitude."""
    g = galerkin("galerkin-reverse-spaghetti", "galerkin.damping=none", modes=8, t_end=2.0)
    out = {}
    for f in ("linear", "cc", "ul"):
        r = run("reverse-spaghetti", *form(f), "damping.kind=none", "analysis.t_end=2",
                "sliding.elements=8", "analysis.dt=2.5e-4", "output.every=20")
        out["%s_vs_galerkin" % f] = max_history_diff(r, g, "tip_u2", "tip_deflection")
    return out


@row("6.1.3-perturbed-fixed")
def r_perturbed_fixed():
    """6.1.3: perturbed-spaghetti and perturbed-reverse-spaghetti (fixed omega_hat = 11 omega1(L0))
    against the same run unperturbed (eps = 0), per fifth [cm]; and dt/2."""
    out = {}
    for ex in ("perturbed-spaghetti", "perturbed-reverse-spaghetti"):
        k = ex.replace("perturbed-", "")
        for eps in (None, "0"):
            s = [] if eps is None else ["motion.eps=0"]
            r = run(ex, *s)
            out.update(fifth_keys("%s_%s" % (k, "eps0" if eps else "pert"), fifths(r)))
    r = run("perturbed-reverse-spaghetti", "analysis.dt=1e-4", "output.every=20")
    out.update(fifth_keys("reverse-spaghetti_pert_dt_half", fifths(r)))
    return out


def _instantaneous_motion(L0, eps, k, V0, beam):
    """(4.1.34)/(6.1.4) with omega_hat(t) = k omega1(Lbar(t)), Lbar = L0 + V0 t the mean length:
    the phase phi = int_0^t k beta1^2 c / Lbar^2 = k beta1^2 c (1/L0 - 1/Lbar) / V0 (c = sqrt(EI/rhoA)),
    L = L0 (1 + eps sin phi) + V0 t. (V0 != 0.)"""
    from slidebeam.sliding import UserMotion
    beta1 = 1.8751040687119611
    c = math.sqrt(beam["E"] * beam["I"] / (beam["rho"] * beam["A"]))
    K = k * beta1 ** 2 * c

    def lbar(t):
        return L0 + V0 * t

    def phi(t):
        return K * (1.0 / L0 - 1.0 / lbar(t)) / V0

    def w(t):
        return K / lbar(t) ** 2

    def dw(t):
        return -2.0 * K * V0 / lbar(t) ** 3

    return UserMotion(L=lambda t: L0 * (1.0 + eps * math.sin(phi(t))) + V0 * t,
                      V=lambda t: L0 * eps * math.cos(phi(t)) * w(t) + V0,
                      dV=lambda t: L0 * eps * (dw(t) * math.cos(phi(t)) - w(t) ** 2 * math.sin(phi(t))))


BEAM = {"E": 68.96e9, "A": 4.3434e-5, "I": 1.059e-11, "rho": 3144.3858}


@row("6.1.3-perturbed-instantaneous")
def r_perturbed_inst():
    """6.1.3 with the text's reading 'omega_hat = 11 omega1, omega1 instantaneous' (phase
    integrated, closed form in _instantaneous_motion), FE sliding beam through
    slidebeam.SlidingBeam + UserMotion: per fifth [cm], CC and linear, dt = 2e-4 and 1e-4."""
    import slidebeam as sb
    out = {}
    # spaghetti to 2 s: with omega_hat = 11 omega1(L(t)) the perturbation's velocity amplitude
    # L0 eps omega_hat grows like 1/L^2 (9.5 m/s at L = 0.26 m, t = 2.36 s, where the trapezoidal
    # run trips the balance check with 1.2 kJ of drive energy in the system)
    for k, L0, V0, eps, t_end in (("spaghetti", 0.525, -0.1145, 0.0133, 2.0),
                                  ("reverse-spaghetti", 0.4255, 0.041, 0.0165, 5.0)):
        m = _instantaneous_motion(L0, eps, 11.0, V0, BEAM)
        for f, dt in (("cc", 2e-4), ("linear", 2e-4), ("cc", 1e-4)):
            beam = sb.SlidingBeam(BEAM["E"], BEAM["A"], BEAM["I"], BEAM["rho"], formulation=f, elements=8)
            try:
                t = beam.run(m, t_end=t_end, dt=dt, damping="yuh-young", initial={"tip_deflection": 0.01},
                             output_every=int(round(2e-3 / dt)))
                done = 1.0
            except sb.AnalysisError as e:
                t, done = e.partial, 0.0
            r = Run(list(t.columns), [list(x) for x in t.data], bool(done), "")
            out.update(fifth_keys("%s_%s_dt%g" % (k, f, dt), fifths(r)))
            out["%s_%s_dt%g_completed" % (k, f, dt)] = done
            out["%s_%s_dt%g_max_V" % (k, f, dt)] = max(abs(v) for v in r.col("V"))
    for ex, t_end in (("perturbed-spaghetti", 2.0), ("perturbed-reverse-spaghetti", 5.0)):  # eps = 0, same span
        r = run(ex, "motion.eps=0", "analysis.t_end=%r" % t_end)
        out.update(fifth_keys("%s_eps0" % ex.replace("perturbed-", ""), fifths(r)))
    return out


@row("6.1.4-parabolic", ci=True)
def r_parabolic():
    """6.1.4 'the beam does not oscillate' (L = alpha sqrt(t), Tabarrok et al.'s similarity
    solution): parabolic-extrusion as it is (released from the static tip-load shape, not from
    the similarity solution): per fifth [cm] and the number of up-crossings of tip_u2 in 2 s."""
    r = run("parabolic-extrusion", "analysis.balance_check=warn")
    out = fifth_keys("cc", fifths(r))
    out["cc_up_crossings"] = float(len(up_crossings(r)))
    return out


SIMILARITY_CASE = """title = "Parabolic extrusion, Galerkin model: one column of the transition matrix in s = ln L"
[beam]
E = 200.0e9
I = 20.0e-9
rho = 7000.0
A = 250.0e-6
[motion]
kind = "parabolic"
alpha = {alpha!r}
[galerkin]
modes = {N}
model = "linear"
damping = "none"
[initial]
q0 = {q0}
qdot0 = {qd0}
[analysis]
t_start = {t1!r}
t_end = {t_end!r}
rtol = 1e-12
atol = 1e-15
output_dt = {odt!r}
"""


def similarity_exponents(alpha, t1, ds, N=4):
    """Exponents lambda of the similarity solutions q = exp(lambda ln(L/L1)) v of the linear
    Galerkin model (6.1.4 beam) under L = alpha sqrt(t). The linear equation is invariant under
    (x, t) -> (c x, c^2 t), which L = alpha sqrt(t) respects, so in s = ln L the Galerkin system is
    autonomous: its transition matrix over ds (2N runs from unit states, t1 -> t1 e^(2 ds); dq/dt
    at the end by 5-point differences of a fine output) has eigenvalues exp(lambda ds). A
    non-oscillating similarity solution needs a real lambda. Returns them sorted by |Im|."""
    import numpy as np
    t2 = t1 * math.exp(2.0 * ds)
    h = 1e-4 * (t2 - t1)
    sc = 1.0 / (t2 - t1)  # scale of the unit velocity states
    phi = np.zeros((2 * N, 2 * N))
    path = os.path.join(WORK, "similarity.toml")
    for j in range(2 * N):
        q0, qd0 = [0.0] * N, [0.0] * N
        if j < N:
            q0[j] = 1.0
        else:
            qd0[j - N] = sc
        with open(path, "w") as f:
            f.write(SIMILARITY_CASE.format(alpha=alpha, N=N, q0=q0, qd0=qd0, t1=t1, t_end=t2 + 2 * h, odt=h))
        r = run(path)
        t = r.col("t")
        k = min(range(len(t)), key=lambda i: abs(t[i] - t2))
        qs = [r.col("q%d" % (i + 1)) for i in range(N)]
        q = [c[k] for c in qs]
        qd = [(c[k - 2] - 8 * c[k - 1] + 8 * c[k + 1] - c[k + 2]) / (12 * h) / sc for c in qs]
        phi[:, j] = q + qd
    lam = np.log(np.linalg.eigvals(phi).astype(complex)) / ds
    return sorted(lam, key=lambda z: abs(z.imag))


@row("6.1.4-similarity")
def r_similarity():
    """6.1.4 by the linear Galerkin model: the slowest similarity exponents (real part, |imaginary
    part|) for alpha = 0.5 m/sqrt(s) (the example's; started at t1 = 0.1 s and 0.4 s: the same
    exponents show that the system is autonomous in ln L), N = 4 and 6, and alpha = 20, 100.
    Im lambda = 0 would be a non-oscillating similarity solution. ds keeps |Im| ds < pi for the
    slowest pair with N = 4 (no aliasing); expected there: Im = 2 beta_1^2 sqrt(EI/rho A)/alpha^2
    (omega_1 in the variable ln L), Re = -1/2 (amplitude ~ L^(-1/2))."""
    out = {}
    for key, alpha, t1, ds, N in (("a0.5_t0.1_N4", 0.5, 0.1, 5e-4, 4), ("a0.5_t0.4_N4", 0.5, 0.4, 5e-4, 4),
                                  ("a0.5_t0.1_N6", 0.5, 0.1, 5e-4, 6), ("a20_N4", 20.0, 0.1, 0.01, 4),
                                  ("a100_N4", 100.0, 0.1, 0.02, 4)):
        lam = similarity_exponents(alpha, t1, ds, N)
        if N == 4:  # with 6 modes the higher pairs alias (|Im| ds > pi): only the real parts and
            # the absence of Im = 0 are meaningful there (a real exponent cannot alias)
            out[key + "_re"] = lam[0].real
            out[key + "_im"] = abs(lam[0].imag)
        out[key + "_min_abs_im"] = min(abs(z.imag) for z in lam)
        out[key + "_max_re"] = max(z.real for z in lam)
    return out


C62 = """title = "Section 6.2: cantilever-ramp (section 2.2.2.4) by the sliding-beam program with V = 0"
[beam]
E = 3.0e7
A = 25.0
I = 52.083333333333336
rho = 7.3e-4
[motion]
kind = "constant"
L0 = 100.0
[sliding]
formulation = "cc"
elements = 4
[[loads]]
f2 = 312500.0
history = "ramp-constant"
t1 = 0.03
[analysis]
t_end = 0.5
dt = 1.0e-4
"""


@row("6.2-constant-length", ci=True)
def r_constant_length():
    """6.2: the sliding-beam program with V = 0 reproduces the fixed-length program of chapter 2:
    cantilever-ramp (CC, 4 elements, dt = 1e-4) by both; max history difference / amplitude,
    and the peak tip deflection [in]."""
    path = os.path.join(WORK, "c62.toml")
    with open(path, "w") as f:
        f.write(C62)
    a = run(path)
    b = run("cantilever-ramp", "analysis.dt=1e-4")
    return {"sliding_vs_frame_diff": max_history_diff(a, b), "peak_tip_u2": maxabs(a, scale=1.0)}


@row("6.1.3-perturbed-instantaneous-cli")
def r_perturbed_inst_cli():
    """The same reading through the case files, `[motion] omega = "instantaneous"` (needs a CLI
    built from this branch): perturbed-spaghetti (2 s) and perturbed-reverse-spaghetti (5 s),
    CC, per fifth [cm], against the Python UserMotion runs of 6.1.3-perturbed-instantaneous
    (same law, an independent implementation: max history difference); and the Galerkin rows
    4.1.4.3 (galerkin-perturbed, 8 modes, 0.6 s) and #8 (galerkin-tc08, linear / nonlinear)."""
    import slidebeam as sb
    out = {}
    for ex, L0, V0, eps, t_end in (("perturbed-spaghetti", 0.525, -0.1145, 0.0133, 2.0),
                                   ("perturbed-reverse-spaghetti", 0.4255, 0.041, 0.0165, 5.0)):
        k = ex.replace("perturbed-", "")
        r = run(ex, "motion.omega=instantaneous", "analysis.t_end=%r" % t_end, "output.every=10",
                "sliding.formulation=cc", "sliding.elements=8", "analysis.dt=2e-4", "damping.kind=yuh-young")
        if not r.rows:
            raise RuntimeError("this CLI has no [motion] omega = \"instantaneous\": " + r.message)
        out.update(fifth_keys("%s_cli" % k, fifths(r)))
        m = _instantaneous_motion(L0, eps, 11.0, V0, BEAM)
        beam = sb.SlidingBeam(BEAM["E"], BEAM["A"], BEAM["I"], BEAM["rho"], formulation="cc", elements=8)
        t = beam.run(m, t_end=t_end, dt=2e-4, damping="yuh-young", initial={"tip_deflection": 0.01}, output_every=10)
        py = Run(list(t.columns), [list(x) for x in t.data], True, "")
        out["%s_cli_vs_python" % k] = max_history_diff(r, py)
    for eps in ("0.0133", "0"):
        g = galerkin("galerkin-perturbed", "motion.omega=instantaneous", "motion.eps=%s" % eps, modes=8)
        out.update(fifth_keys("galerkin-perturbed_inst_eps%s" % eps, fifths(g, "tip_deflection")))
    for model in ("linear", "nonlinear"):
        g = galerkin("galerkin-tc08", "motion.omega=instantaneous", model=model)
        out["tc08_inst_%s_max" % model] = maxabs(g, "tip_deflection")
    g = galerkin("galerkin-tc08", "motion.eps=0", model="nonlinear")
    out["tc08_eps0_nonlinear_max"] = maxabs(g, "tip_deflection")
    return out


SMALL = [("spaghetti", []), ("spaghetti-accelerated", []), ("reverse-spaghetti-accelerated", []),
         ("repositional-extrusion", []), ("repositional-retraction", []), ("repositional-extrusion-fast", [])]


@row("6.3.1-small", ci=True)
def r_small():
    """6.3.1 (1 cm release, Yuh & Young damping and undamped): max over the run of
    |tip_CC - tip_lin| / max |tip_lin| and the same for UL; the last-fifth maxima [cm]."""
    out = {}
    for ex, s in SMALL:
        for d in ("yuh-young", "none"):
            runs = _formulations(ex, list(s) + ["damping.kind=%s" % d])
            key = "%s_%s" % (ex, "yy" if d == "yuh-young" else "none")
            out[key + "_cc_vs_lin"] = max_history_diff(runs["cc"], runs["linear"])
            out[key + "_ul_vs_lin"] = max_history_diff(runs["ul"], runs["linear"])
            out[key + "_lin_last"] = fifths(runs["linear"])[-1]
            out[key + "_cc_last"] = fifths(runs["cc"])[-1]
    return out


@row("6.3.1-period")
def r_period():
    """6.3.1 'period elongation and higher amplitude in retraction': spaghetti (1 cm, yy and
    undamped): time of the 40th up-crossing and last-fifth maximum, linear / CC / UL / the
    nonlinear Galerkin model (8 modes; galerkin-spaghetti with L0 = 0.525 m, V0 = -0.1145 m/s
    is the same case); CC with 16 elements and dt/4."""
    out = {}
    for d in ("yuh-young", "none"):
        dk = "yy" if d == "yuh-young" else "none"
        for f in ("linear", "cc", "ul"):
            r = run("spaghetti", *form(f), "damping.kind=%s" % d)
            out["%s_%s_up40" % (dk, f)] = up_crossings(r)[39]
            out["%s_%s_last" % (dk, f)] = fifths(r)[-1]
        r = run("spaghetti", "sliding.formulation=cc", "damping.kind=%s" % d, "sliding.elements=16",
                "analysis.dt=2.5e-4", "output.every=4")
        out["%s_cc16_up40" % dk] = up_crossings(r)[39]
        out["%s_cc16_last" % dk] = fifths(r)[-1]
        for model in ("linear", "nonlinear"):
            g = galerkin("galerkin-spaghetti", "galerkin.damping=%s" % d, modes=8, model=model, t_end=3.0)
            out["%s_galerkin_%s_up40" % (dk, model)] = up_crossings(g, "tip_deflection")[39]
            out["%s_galerkin_%s_last" % (dk, model)] = fifths(g, "tip_deflection")[-1]
    return out


@row("6.3.1-EA", ci=True)
def r_ea():
    """6.3.1 'increasing the axial stiffness changes little': spaghetti CC yy with EA x 10 and
    x 100 (A x s, rho / s): max |tip - tip(EA)| / amplitude, last-fifth maximum [cm]."""
    base = run("spaghetti", "sliding.formulation=cc")
    out = {}
    for sc, A, rho in (("10", "4.3434e-4", "314.43858"), ("100", "4.3434e-3", "31.443858")):
        stiff = run("spaghetti", "sliding.formulation=cc", "beam.A=" + A, "beam.rho=" + rho)
        out["EAx%s_vs_EA" % sc] = max_history_diff(stiff, base)
        out["EAx%s_last" % sc] = fifths(stiff)[-1]
    out["EA_last"] = fifths(base)[-1]
    return out


@row("6.3-exudyn")
def r_exudyn():
    """Independent geometrically exact route: Exudyn's ANCF cable strip with a sliding clamp
    (benchmarks/exudyn_spaghetti.py: reverse spaghetti, L0 = 0.4255 m, V = 0.041 m/s, static
    tip-load shape released, undamped), 4 s, dt = 2.5e-4 s, element length h = 5 mm and 2.5 mm
    on the part that passes the exit; against slidebeam CC / UL / linear (8 elements, same dt),
    per fifth [cm], tip 1 cm and 11.7 cm (27.5 % of L0). Skipped without `import exudyn`."""
    try:
        import exudyn as exu
    except ImportError:
        return {}
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import exudyn_spaghetti as es
    out = {}
    T = 4.0
    for d in (0.01, 0.117):
        dk = "d%g" % d
        for h in (0.005, 0.0025):
            if d == 0.01 and h == 0.0025:
                continue
            m = es.Model(exu, es.Settings(t_end=T, dt=2.5e-4, h=h, h_free=0.05, output_dt=1e-3))
            f2, _ = m.preload_for_deflection(d)
            rows, _, _, _, stats = m.dynamic(f2)
            r = Run(["t", "tip_u2"], [list(x) for x in rows], stats["completed"], "")
            out.update(fifth_keys("%s_exudyn_h%g" % (dk, h), fifths(r)))
        for f in ("linear", "cc", "ul"):
            r = run("reverse-spaghetti", *form(f), "damping.kind=none", "initial.tip_deflection=%r" % d,
                    "analysis.t_end=%r" % T, "analysis.dt=2.5e-4", "sliding.elements=8", "output.every=4")
            out.update(fifth_keys("%s_%s" % (dk, f), fifths(r)))
    return out


LARGE = ["initial.tip_deflection=0.1759", "analysis.integrator=generalized-alpha", "analysis.rho_inf=0.9",
         "motion.L0=0.525"]
LARGE_CASES = {
    "spaghetti": ("free-vibration-large", []),
    "accelerated": ("reverse-spaghetti-accelerated", LARGE + ["sliding.elements=8", "analysis.dt=5e-4"]),
    "low-frequency": ("repositional-extrusion", LARGE),
    "high-frequency": ("repositional-extrusion-fast", LARGE + ["motion.t0=0.4", "analysis.t_end=1.2",
                                                               "sliding.elements=8"]),
}


@row("6.3.2-large")
def r_large():
    """6.3.2 (33.5 % of L0 = 0.525 m): per fifth [cm], linear / CC / UL, yy and undamped."""
    out = {}
    for k, (ex, s) in LARGE_CASES.items():
        for d in ("yuh-young", "none"):
            runs = _formulations(ex, list(s) + ["damping.kind=%s" % d])
            dk = "yy" if d == "yuh-young" else "none"
            for f, r in runs.items():
                out.update(fifth_keys("%s_%s_%s" % (k, dk, f), fifths(r)))
                out["%s_%s_%s_t_last" % (k, dk, f)] = r.t_last  # < t_end: stopped (fifths of the part run)
    return out


@row("6.3.2-large-ec")
def r_large_ec():
    """The undamped 6.3.2 extrusions with CC and the energy-conserving scheme (the generalized-
    alpha runs of 6.3.2-large give the same per-fifth maxima to 4 digits; they were stopped by
    the balance check's trapezoidal work account, accelerated at 3.9 s / 4.6 s, low-frequency at
    0.42 s / 0.49 s, until it took each step's mid-step power: docs/integrators.md). Per fifth
    [cm]; 50 s CPU."""
    out = {}
    for k in ("accelerated", "low-frequency"):
        ex, s = LARGE_CASES[k]
        s = [x for x in s if not x.startswith("analysis.integrator") and not x.startswith("analysis.rho_inf")]
        r = run(ex, *s, "damping.kind=none", "sliding.formulation=cc", "analysis.integrator=energy-conserving",
                "analysis.rho_inf=1")
        out.update(fifth_keys("%s_none_cc_ec" % k, fifths(r)))
        out["%s_none_cc_ec_t_last" % k] = r.t_last
    return out


@row("6.3.2-large-mesh")
def r_large_mesh():
    """Convergence of the 6.3.2 extrusion rows: CC with 16 elements and dt/2 (yy)."""
    out = {}
    for k in ("low-frequency", "high-frequency"):
        ex, s = LARGE_CASES[k]
        s = [x for x in s if not x.startswith("sliding.elements")]
        r = run(ex, *s, "damping.kind=yuh-young", "sliding.formulation=cc", "sliding.elements=16")
        out.update(fifth_keys("%s_cc16" % k, fifths(r)))
    return out


FORCED = ["forced-spaghetti", "forced-reverse-spaghetti-accelerated", "forced-repositional-extrusion",
          "forced-repositional-extrusion-fast"]


@row("6.4-forced", ci=True)
def r_forced():
    """6.4 (Yuh & Young damping): per fifth [cm], linear / CC / UL; and the speed-doubled 6.4.5.1."""
    out = {}
    cases = [(ex, []) for ex in FORCED] + [("forced-repositional-extrusion", ["motion.c0=1.4"])]
    for ex, s in cases:
        runs = _formulations(ex, s)
        k = ex.replace("forced-", "") + ("-c1.4" if s else "")
        for f, r in runs.items():
            out.update(fifth_keys("%s_%s" % (k, f), fifths(r)))
            out["%s_%s_t_last" % (k, f)] = r.t_last
    return out


@row("6.4-forced-mesh")
def r_forced_mesh():
    """6.4 convergence: CC with 16 elements and dt/2 on forced-spaghetti and forced-repositional-extrusion."""
    out = {}
    for ex in ("forced-spaghetti", "forced-repositional-extrusion"):
        r = run(ex, "sliding.formulation=cc", "sliding.elements=16")
        out.update(fifth_keys("%s_cc16" % ex.replace("forced-", ""), fifths(r)))
    return out


@row("6.5-undamped", ci=True)
def r_param_undamped():
    """6.5 as the examples (undamped, 1 cm, a = 0.2): per fifth [cm] and where the run stopped."""
    out = {}
    for ex, s in (("parametric-067", []), ("parametric-100", []), ("parametric-170", [])):
        runs = _formulations(ex, s)
        k = ex.replace("parametric-", "p")
        for f, r in runs.items():
            out.update(fifth_keys("%s_%s" % (k, f), fifths(r)))
            out["%s_%s_t_last" % (k, f)] = r.t_last
    for ex, t in (("parametric-100", 3.0), ("parametric-170", 1.0)):
        k = ex.replace("parametric-", "p")
        for f in ("cc", "ul"):
            r = run(ex, "sliding.formulation=%s" % f, "analysis.t_end=%r" % t)
            out["%s_%s_long_t_last" % (k, f)] = r.t_last
            out["%s_%s_long_max" % (k, f)] = maxabs(r)
    return out


@row("6.5-damped", ci=True)
def r_param_damped():
    """6.5 with Yuh & Young damping, long runs: per tenth [cm] (1.0: 3 s; 1.7: 1 s), CC / UL /
    linear, and CC with 16 elements and dt/2 (convergence)."""
    out = {}
    for ex, t in (("parametric-100", 3.0), ("parametric-170", 1.0)):
        k = ex.replace("parametric-", "p")
        for f in ("linear", "cc", "ul"):
            r = run(ex, *form(f), "damping.kind=yuh-young", "analysis.t_end=%r" % t)
            out.update(fifth_keys("%s_%s" % (k, f), fifths(r, parts=10)))
            out["%s_%s_t_last" % (k, f)] = r.t_last
        r = run(ex, "sliding.formulation=cc", "damping.kind=yuh-young", "analysis.t_end=%r" % t,
                "sliding.elements=16")
        out.update(fifth_keys("%s_cc16" % k, fifths(r, parts=10)))
        out["%s_cc16_t_last" % k] = r.t_last
    return out


@row("6.5-energy-conserving")
def r_param_ec():
    """6.5 undamped CC with the energy-conserving scheme (discrete gradients, docs/integrators.md):
    the trapezoidal / generalized-alpha runs create energy and stop; this one conserves it to
    1e-12 per step. Per tenth [cm] and where it stops (Newton). 1.0: 3 s (55 s CPU); 1.7: 1 s."""
    out = {}
    for ex, t in (("parametric-100", 3.0), ("parametric-170", 1.0)):
        k = ex.replace("parametric-", "p")
        r = run(ex, "sliding.formulation=cc", "analysis.integrator=energy-conserving", "analysis.rho_inf=1",
                "analysis.t_end=%r" % t)
        out.update(fifth_keys("%s_cc_ec" % k, fifths(r, parts=10)))
        out["%s_cc_ec_t_last" % k] = r.t_last
    return out


@row("6.5-galerkin")
def r_param_galerkin():
    """6.5 by the nonlinear Galerkin model (the third route): galerkin-parametric (d = 5 mm,
    undamped) to 3 s, max |tip| per fifth [cm], 4 and 8 modes."""
    out = {}
    for N in (4, 8):
        g = galerkin("galerkin-parametric", modes=N, t_end=3.0)
        out.update(fifth_keys("N%d" % N, fifths(g, "tip_deflection")))
    return out


# --------------------------------------------------------------------------- expected numbers

# The numbers of docs/dissertation-verdicts.md: a full run of this script (--json) on the
# code of that page, 22 Dec 2026. --write-expected replaces the file with a new run's numbers.
EXPECTED_PATH = ROOT / "tools" / "dissertation_verdicts_expected.json"


def load_expected():
    import json
    if EXPECTED_PATH.exists():
        with open(EXPECTED_PATH) as f:
            return json.load(f)
    return {}
TOL = 2e-3          # relative
ABS = {"_err": 1e-9, "_diff": 1e-6, "_vs_": 1e-6, "_iter": 0.5, "_dev": 1e-6}


def tol_for(key, value):
    floor = 1e-9
    for pat, a in ABS.items():
        if pat in key:
            floor = a
    return max(TOL * abs(value), floor)


def main(argv=None):
    global EXE, WORK
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=None, help="the slidebeam CLI (default: build/apps/slidebeam or PATH)")
    ap.add_argument("--subset", choices=("all", "ci"), default="all")
    ap.add_argument("--rows", nargs="*", default=None, help="row ids (default: every row of the subset)")
    ap.add_argument("--json", default="", help="write the measured numbers here")
    ap.add_argument("--write-expected", action="store_true", help="store the measured numbers as the expected ones")
    args = ap.parse_args(argv)
    EXE = find_exe(args.exe)
    if not EXE:
        print("no slidebeam CLI found (--exe, $SLIDEBEAM_EXE, build/apps/slidebeam, PATH)", file=sys.stderr)
        return 2
    ids = args.rows or [k for k, (_, ci) in ROWS.items() if args.subset == "all" or ci]
    bad = []
    measured = {}
    expected = load_expected()
    with tempfile.TemporaryDirectory() as WORK:
        for rid in ids:
            fn, _ = ROWS[rid]
            t0 = time.time()
            vals = fn()
            measured[rid] = vals
            print("## %s  (%.1f s)" % (rid, time.time() - t0))
            exp = expected.get(rid, {})
            for key, v in vals.items():
                e = exp.get(key)
                flag = ""
                if e is not None:
                    if (isinstance(v, float) and math.isnan(v)) or abs(v - e) > tol_for(key, e):
                        flag = "   <-- expected %.6g" % e
                        bad.append((rid, key, v, e))
                print("  %-44s %.6g%s" % (key, v, flag))
            sys.stdout.flush()
    if args.json:
        import json
        with open(args.json, "w") as f:
            json.dump(measured, f, indent=1, sort_keys=True)
    if args.write_expected:
        import json
        expected.update(measured)
        with open(EXPECTED_PATH, "w") as f:
            json.dump(expected, f, indent=1, sort_keys=True)
            f.write("\n")
        return 0
    if bad:
        print("%d numbers differ from docs/dissertation-verdicts.md" % len(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

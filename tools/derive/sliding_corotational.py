#!/usr/bin/env python3
"""Independent symbolic derivation of the co-rotational variable-domain sliding beam element
(dissertation section 5.2, (5.2.1)-(5.2.54); Appendix G (86)-(91)).  slidebeam.

Run from the repository root:

    python3 tools/derive/sliding_corotational.py            # derive, all checks, rewrite the test's
                                                            # GENERATED section
    python3 tools/derive/sliding_corotational.py --no-write # derive and check only

Notes: docs/derivations/sliding-corotational.md.  Checked code:
include/slidebeam/elements/sliding_corotational_beam2d.hpp (test:
tests/elements/sliding_corotational_beam2d.test.cpp).  This script does not read that header.

Brute force, on purpose without the shortcuts a kernel would use:
  * q_k(t) and L(t) are sympy Functions of t.  Channel frame (J1 out of the exit), element i of n,
    mesh points s_a = (i-1) L/n, s_b = i L/n, lo = L/n (5.1.4),
        r(xi, t) = x1 + xi d + lo (N3 thbar_a + N6 thbar_b) e2,   N3 = xi (1-xi)^2, N6 = -xi^2 (1-xi)
    ((5.2.12)-(5.2.15) with zeta = 2 xi - 1, rotated by T(phi) (5.2.8)-(5.2.9)).
  * Material velocity v = dr/dt|_xi + g dr/dxi, g = a + b xi = d(xi)/dt of a material point
    ((5.1.3), Appendix G (89)-(91)); sympy differentiates r in t (through q(t), L(t)) and xi.
  * T_e = 1/2 rhoA lo int_0^1 v.v dxi (5.2.46) by exact polynomial integration: v is a polynomial
    in xi whose coefficients (Taylor coefficients at xi = 0) do not depend on xi.
  * Lagrange's equations by differentiation: dT/dqdot as a symbol expression, mapped back to
    functions of t, differentiated in t, mapped back.  K, C, M by symbolic Jacobians.
  * Drive force F_e = d/dt(dLag/dV) - dLag/dL with L a coordinate and V = dL/dt its rate.
Checks (all must pass, else the script exits non-zero):
  1. sliding channel == sliding beam: T_e from the material-frame description (material coordinate X,
     time-dependent shape functions (5.2.16)) plus the frame velocity V J1 == T_e above
     (symbolically); the material-frame-inertial equations differ by the consistent load of the
     uniform inertial body force rhoA dV J1 plus node flux terms that cancel between elements.
     The literal v_i I1 of (5.2.5)/(5.2.46) (velocity relative to the moving mesh point) instead
     adds (i-1)/n of those terms, whose flux parts do not cancel between elements.
  2. Lagrange residual == d'Alembert form int rhoA J^T Dv/Dt ds + momentum-flux node terms; the
     node velocity jump of the C0-slope interpolation (circular-arc closed form).
  3. T_e homogeneous quadratic in (qdot, V); energy identity per element and for a clamped n = 2
     chain on a random polynomial trajectory (with the rigid channel part).
Outputs reference values (mpmath, 40 digits, printed with 17 significant digits) for the C++ test.
"""
import argparse
import pathlib
import random
import sys
import time

import mpmath as mp
import sympy as sp

ROOT = pathlib.Path(__file__).resolve().parents[2]
TEST = ROOT / "tests" / "elements" / "sliding_corotational_beam2d.test.cpp"
BEGIN = "// <<< BEGIN GENERATED: tools/derive/sliding_corotational.py -- do not edit by hand >>>"
END = "// <<< END GENERATED >>>"

mp.mp.dps = 40
T0 = time.time()


def log(msg):
    print("[%7.1fs] %s" % (time.time() - T0, msg), file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------------------------
# symbols
t, xi, X = sp.symbols("t xi X", real=True)
ii, nn = sp.symbols("i n", positive=True)              # element index, element count
rhoA, EA, EI, LB = sp.symbols("rhoA EA EI L_B", positive=True)
G1, G2 = sp.symbols("G1 G2", real=True)                # gravity in the channel frame
Q = sp.symbols("Q0:6", real=True)
QD = sp.symbols("QD0:6", real=True)
QDD = sp.symbols("QDD0:6", real=True)
Ls, Vs, dVs = sp.symbols("L V dV", real=True)
qf = [sp.Function("q%d" % k)(t) for k in range(6)]
Lf = sp.Function("L")(t)

TO_SYM = {}
for k in range(6):
    TO_SYM[sp.Derivative(qf[k], (t, 2))] = QDD[k]
    TO_SYM[sp.Derivative(qf[k], t)] = QD[k]
    TO_SYM[qf[k]] = Q[k]
TO_SYM[sp.Derivative(Lf, (t, 2))] = dVs
TO_SYM[sp.Derivative(Lf, t)] = Vs
TO_SYM[Lf] = Ls
TO_FUN = {Q[k]: qf[k] for k in range(6)}
TO_FUN.update({QD[k]: sp.Derivative(qf[k], t) for k in range(6)})
TO_FUN.update({Ls: Lf, Vs: sp.Derivative(Lf, t)})


def to_sym(e):
    return e.xreplace(TO_SYM)


def ddt(e):
    """Total time derivative of an expression in (Q, QD, L, V): through the functions of t."""
    return to_sym(sp.diff(e.xreplace(TO_FUN), t))


def poly_coeffs(e, var, maxdeg):
    """Taylor coefficients at var = 0 of a polynomial in var (asserts degree <= maxdeg)."""
    cs, d = [], e
    for k in range(maxdeg + 2):
        cs.append(d.subs(var, 0) / sp.factorial(k))
        d = sp.diff(d, var)
    return cs


def int01(e):
    """int_0^1 e dxi of a polynomial in xi (degree <= 5), via its Taylor coefficients."""
    cs = poly_coeffs(e, xi, 5)
    assert cs[-1] == 0
    return sum(c / (k + 1) for k, c in enumerate(cs[:-1]))


def int01_dot(cs):
    """int_0^1 |sum_k c_k xi^k|^2 dxi for 2-vectors c_k."""
    out = 0
    for k, ck in enumerate(cs):
        for l, cl in enumerate(cs):
            out += (ck[0] * cl[0] + ck[1] * cl[1]) / (k + l + 1)
    return out


# ----------------------------------------------------------------------------------------------
# kinematics (channel frame)
lo_f = Lf / nn
sa_f = (ii - 1) * Lf / nn
sb_f = ii * Lf / nn
x1 = sp.Matrix([sa_f + qf[0], qf[1]])
x2 = sp.Matrix([sb_f + qf[3], qf[4]])
dvec = x2 - x1
lc_f = sp.sqrt(dvec[0] ** 2 + dvec[1] ** 2)
phi_f = sp.atan2(dvec[1], dvec[0])
e2_f = sp.Matrix([-sp.sin(phi_f), sp.cos(phi_f)])
tha_f = qf[2] - phi_f
thb_f = qf[5] - phi_f
N3 = xi * (1 - xi) ** 2
N6 = -xi ** 2 * (1 - xi)
r_f = x1 + xi * dvec + lo_f * (N3 * tha_f + N6 * thb_f) * e2_f
Vf = sp.diff(Lf, t)
g_f = Vf * (nn - ii + 1) / Lf - Vf / Lf * xi          # d(xi)/dt of a material point


def material_velocity():
    return sp.diff(r_f, t) + g_f * sp.diff(r_f, xi)


def kinetic_energy_from_velocity(v, lo_expr):
    cs = [sp.Matrix([to_sym(c) for c in ck]) for ck in
          zip(*[poly_coeffs(v[j], xi, 4) for j in range(2)])]
    assert all(sp.simplify(c) == sp.zeros(2, 1) for c in cs[5:]), "velocity not quartic in xi"
    return sp.Rational(1, 2) * rhoA * lo_expr * int01_dot(cs[:5])


def strain_energy(measure):
    lo = Ls / nn
    dx, dy = lo + Q[3] - Q[0], Q[4] - Q[1]
    lc = sp.sqrt(dx ** 2 + dy ** 2)
    phi = sp.atan2(dy, dx)
    th1, th2 = Q[2] - phi, Q[5] - phi
    u = lc - lo
    Ub = sp.Rational(1, 2) * EI / lo * (4 * th1 ** 2 + 4 * th1 * th2 + 4 * th2 ** 2)
    if measure == "CGSM":
        eps = u / lo + (u / lo) ** 2 / 2 + (4 * th1 ** 2 - 2 * th1 * th2 + 4 * th2 ** 2) / 60
        return sp.Rational(1, 2) * EA * lo * eps ** 2 + Ub
    return sp.Rational(1, 2) * EA / lo * u ** 2 + Ub


def gravity_energy():
    rs = to_sym(r_f)
    integrand = -(G1 * rs[0] + G2 * rs[1])
    return rhoA * (Ls / nn) * int01(integrand)


def lagrange(T, P):
    R = []
    for k in range(6):
        R.append(ddt(sp.diff(T, QD[k])) - sp.diff(T, Q[k]) + sp.diff(P, Q[k]))
    return sp.Matrix(R)


def drive(T, P):
    return ddt(sp.diff(T, Vs)) - sp.diff(T, Ls) + sp.diff(P, Ls)


# ----------------------------------------------------------------------------------------------
# sliding channel formulation (5.2.1): material frame, material coordinate X
def sliding_channel_energies():
    """T_A (channel frame inertial) and T_B (material frame inertial) from the material-frame
    description: material point X is at P(X, t) = X J1 + u_hat(X, t) in the material frame; the
    channel exit sits at c(t) = L_B - L(t) ((5.2.1), (5.2.43)), the element's mesh points at
    X_k = c + k lo.  Shape functions are functions of zeta(X, t) = -1 + 2 (X - X_a(t))/lo(t) and of
    lo(t) ((5.2.14)-(5.2.16), Appendix G (87)).  Velocities are dP/dt at fixed X."""
    lo = Lf / nn
    c = LB - Lf
    Xa = c + (ii - 1) * lo
    zeta = -1 + 2 * (X - Xa) / lo
    # the element's nodal displacements relative to the mesh points, co-rotational interpolation
    # written with the (5.2.14)-(5.2.15) shape functions in the rotated frame (5.2.8):
    H1 = [(1 - zeta) / 2, (1 + zeta) / 2]
    N3z = lo / 8 * (zeta ** 3 - zeta ** 2 - zeta + 1)
    N6z = lo / 8 * (zeta ** 3 + zeta ** 2 - zeta - 1)
    # u~ in the co-rotational frame: axial lc*xi - (X - X_a) (linear, (5.2.14)), transverse N3, N6
    ut1 = (H1[1]) * (lc_f - lo)             # u_bar xi, the axial deformation (2.1.38)
    ut2 = N3z * tha_f + N6z * thb_f
    Tm = sp.Matrix([[sp.cos(phi_f), -sp.sin(phi_f)], [sp.sin(phi_f), sp.cos(phi_f)]])
    # material-frame position: node a + T (x~ + u~1, u~2), x~ = X - X_a   ((5.2.8), (2.2.8))
    P = sp.Matrix([Xa + qf[0], qf[1]]) + Tm * sp.Matrix([(X - Xa) + ut1, ut2])
    w = sp.diff(P, t)                       # velocity at fixed material point X
    # back to the element coordinate for the integration: X = X_a + lo xi
    w = w.subs(X, Xa + lo * xi)
    vA = w + sp.Matrix([Vf, 0])             # channel frame: + frame velocity V J1
    TA = kinetic_energy_from_velocity(vA, Ls / nn)
    TB = kinetic_energy_from_velocity(w, Ls / nn)
    # T_A - T_B = rhoA lo int (V w.J1 + V^2/2) dxi, built on its own (algebraically the same as
    # the difference of the two, cheaper to differentiate)
    cw = [to_sym(c) for c in poly_coeffs(w[0], xi, 4)]
    cross = rhoA * (Ls / nn) * (Vs * sum(c / (k + 1) for k, c in enumerate(cw)) + Vs ** 2 / 2)
    # the position itself, in channel coordinates, for the comparison of the kinematics
    Pc = (P - sp.Matrix([c, 0])).subs(X, Xa + lo * xi)
    return TA, TB, cross, Pc


# ----------------------------------------------------------------------------------------------
# numeric helpers
def lam(args, exprs):
    f = sp.lambdify(args, exprs, modules="mpmath", cse=True)
    return f


ARGS = list(Q) + list(QD) + list(QDD) + [Ls, Vs, dVs, ii, nn, rhoA, EA, EI, G1, G2, LB]


def state_args(s):
    return ([mp.mpf(x) for x in s["q"]] + [mp.mpf(x) for x in s["qd"]] + [mp.mpf(x) for x in s["qdd"]]
            + [mp.mpf(s["L"]), mp.mpf(s["V"]), mp.mpf(s["dV"]), mp.mpf(s["i"]), mp.mpf(s["n"]), mp.mpf(s["rhoA"]),
               mp.mpf(s["EA"]), mp.mpf(s["EI"]), mp.mpf(s["g"][0]), mp.mpf(s["g"][1]), mp.mpf(s.get("LB", 5))])


def flat(m):
    if isinstance(m, (list, tuple)):
        out = []
        for x in m:
            out += flat(x)
        return out
    try:
        return [m[i, j] for i in range(m.rows) for j in range(m.cols)]
    except AttributeError:
        return [m]


def relerr(a, b):
    a, b = flat(a), flat(b)
    sc = max(max(abs(x) for x in b), mp.mpf(1e-300))
    return max(abs(x - y) for x, y in zip(a, b)) / sc


# ----------------------------------------------------------------------------------------------
# states: i = 2 of n = 4 with the chord near 40 degrees and thbar ~ 0.1, others for coverage
SECTION = dict(rhoA="1.3", EA="50.0", EI="0.2")
STATES = [
    dict(name="i2n4_chord40", i=2, n=4, L="2.0", V="0.7", dV="-1.9", g=("0", "0"),
         q=["0.03", "0.12", "0.8", "-0.09", "0.44", "0.61"],
         qd=["0.35", "-0.8", "1.6", "-0.45", "1.1", "-2.3"],
         qdd=["1.7", "-3.2", "4.1", "-2.6", "0.9", "5.3"]),
    dict(name="i2n4_gravity", i=2, n=4, L="2.4", V="-1.3", dV="2.2", g=("-3.1", "-9.81"),
         q=["-0.02", "0.25", "0.62", "-0.17", "0.62", "0.85"],
         qd=["-0.6", "0.9", "-1.4", "0.7", "-1.5", "2.1"],
         qdd=["-2.3", "1.8", "3.7", "1.2", "-4.4", "-2.9"]),
    dict(name="i4n4_tip_120deg", i=4, n=4, L="1.6", V="0.45", dV="0.8", g=("1.5", "-2.5"),
         q=["0.11", "0.31", "2.15", "-0.74", "0.66", "1.97"],
         qd=["0.2", "-0.3", "0.9", "-1.2", "0.5", "-0.7"],
         qdd=["0.6", "2.4", "-1.9", "-0.8", "1.3", "3.1"]),
    dict(name="i1n3_exit_m35deg", i=1, n=3, L="1.5", V="1.1", dV="-0.6", g=("0.4", "0.9"),
         q=["0.0", "0.0", "-0.52", "-0.095", "-0.29", "-0.71"],
         qd=["0.0", "0.0", "0.0", "0.8", "-1.7", "2.6"],
         qdd=["0.0", "0.0", "0.0", "-3.3", "2.2", "-1.4"]),
    # V = dV = 0: must reduce to the fixed-length co-rotational element (Corotational, rhoI = 0)
    dict(name="i2n4_fixed_length", i=2, n=4, L="2.0", V="0", dV="0", g=("0", "0"),
         q=["0.03", "0.12", "0.8", "-0.09", "0.44", "0.61"],
         qd=["0.35", "-0.8", "1.6", "-0.45", "1.1", "-2.3"],
         qdd=["1.7", "-3.2", "4.1", "-2.6", "0.9", "5.3"]),
]


def cxx(x):
    s = "%.17g" % float(x)
    if all(ch not in s for ch in ".en"):
        s += ".0"
    return s


def cxx_list(xs):
    return "{" + ", ".join(cxx(x) for x in xs) + "}"


# ----------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    rng = random.Random(515)

    # --- element energies and equations ------------------------------------------------------
    v = material_velocity()
    T = kinetic_energy_from_velocity(v, Ls / nn)
    log("T_e = 1/2 rhoA lo int v.v dxi built (%d ops)" % sp.count_ops(T))
    Pi = {m: strain_energy(m) for m in ("CGSM", "CESM")}
    Vg = gravity_energy()
    R_inert = lagrange(T, 0)
    R_stat = {m: sp.Matrix([sp.diff(Pi[m] + Vg, Q[k]) for k in range(6)]) for m in Pi}
    log("Lagrange equations derived")
    F = {m: drive(T, Pi[m] + Vg) for m in Pi}
    log("drive force derived")
    M = sp.hessian(T, QD)      # R is linear in qdd with coefficient d2T/dqd2 (checked below)
    K_st = {m: R_stat[m].jacobian(Q) for m in Pi}
    log("Jacobians M = dR/dqdd, K_static derived (symbolic); K, C of the inertia part by 70-digit"
        " central differences of the symbolic R below")

    f_T, f_Vg = lam(ARGS, T), lam(ARGS, Vg)
    f_Pi = {m: lam(ARGS, Pi[m]) for m in Pi}
    f_Ri, f_M = lam(ARGS, R_inert), lam(ARGS, M)

    def jac_fd(a, offset):
        """d R_inert / d ARGS[offset + j]: central differences at 70 digits, h = 1e-25
        (truncation ~ h^2, round-off ~ 1e-70/h: both far below the 17 digits printed)."""
        with mp.workdps(70):
            h = mp.mpf("1e-25")
            out = mp.matrix(6, 6)
            for j in range(6):
                ap, am = list(a), list(a)
                ap[offset + j] += h
                am[offset + j] -= h
                col = (mp.matrix(f_Ri(*ap)) - mp.matrix(f_Ri(*am))) / (2 * h)
                for k in range(6):
                    out[k, j] = col[k]
        return out

    def f_Mfd(*a):
        return jac_fd(list(a), 12)

    def f_Ki(*a):
        return jac_fd(list(a), 0)

    def f_C(*a):
        return jac_fd(list(a), 6)
    f_Rs = {m: lam(ARGS, R_stat[m]) for m in Pi}
    f_Ks = {m: lam(ARGS, K_st[m]) for m in Pi}
    f_F = {m: lam(ARGS, F[m]) for m in Pi}
    log("lambdified")

    def ev(s, measure="CGSM"):
        a = state_args(dict(SECTION, **s))
        Ri = mp.matrix(f_Ri(*a))
        Rs = mp.matrix(f_Rs[measure](*a))
        return dict(T=f_T(*a), Pi=f_Pi[measure](*a), Vg=f_Vg(*a), R=Ri + Rs, Rs=Rs,
                    K=mp.matrix(f_Ki(*a)) + mp.matrix(f_Ks[measure](*a)), Ks=mp.matrix(f_Ks[measure](*a)),
                    C=mp.matrix(f_C(*a)), M=mp.matrix(f_M(*a)), F=f_F[measure](*a))

    # --- check 0: quadratic structure: T homogeneous of degree 2 in (qdot, V); M = d2T/dqd2 ---
    lam_v = mp.mpf("1.7")
    for s in STATES[:3]:
        a = state_args(dict(SECTION, **s))
        a2 = list(a)
        for k in range(6):
            a2[6 + k] = lam_v * a[6 + k]
        a2[ARGS.index(Vs)] = lam_v * a[ARGS.index(Vs)]
        assert abs(f_T(*a2) - lam_v ** 2 * f_T(*a)) < 1e-35 * abs(f_T(*a))
    log("check: T_e(lambda qdot, lambda V) == lambda^2 T_e  (40-digit numbers)  OK")

    for s in STATES[:2]:
        a = state_args(dict(SECTION, **s))
        assert relerr(f_Mfd(*a), mp.matrix(f_M(*a))) < 1e-35
    log("check: d2T/dqdot2 == dR/dqddot (70-digit differences)  OK")

    # --- check 1: sliding channel (material frame) == sliding beam (channel frame) -----------
    TA, TB, cross, Pc = sliding_channel_energies()
    dr = (Pc - r_f).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    assert dr == sp.zeros(2, 1), dr
    log("check: material-frame position - (L_B - L) J1 == r(xi, t)  (symbolic)  OK")
    f_TA, f_TB, f_cross = lam(ARGS, TA), lam(ARGS, TB), lam(ARGS, cross)
    worst = 0
    for s in STATES + random_states(rng, 5):
        a = state_args(dict(SECTION, **s))
        worst = max(worst, abs(f_TA(*a) - f_T(*a)) / abs(f_T(*a)),
                    abs(f_TA(*a) - f_TB(*a) - f_cross(*a)) / abs(f_T(*a)))
    assert worst < 1e-35, worst
    log("check: T_e(sliding channel, material frame + frame velocity V J1) == T_e(sliding beam)"
        "  (%d states, 40 digits, worst rel. %.1e)  OK" % (len(STATES) + 5, float(worst)))
    # Lagrange operator of T_A - T_B = consistent load of rhoA dV J1 + node flux terms
    RA_minus_RB = lagrange(cross, 0)
    log("E_q(T_A - T_B) derived")
    rs = to_sym(r_f)
    J = rs.jacobian(sp.Matrix(Q))
    body = rhoA * (Ls / nn) * sp.Matrix([int01(J[0, k] * dVs) for k in range(6)])
    wa, wb = Vs * (nn - ii + 1) / nn, Vs * (nn - ii) / nn    # flow rates through the mesh points
    flux = sp.Matrix([rhoA * Vs * wa, 0, 0, -rhoA * Vs * wb, 0, 0])
    f_chk = lam(ARGS, [RA_minus_RB, body, flux])
    worst = 0
    for s in STATES:
        a = state_args(dict(SECTION, **s))
        d_, b_, fl_ = [mp.matrix(x) for x in f_chk(*a)]
        worst = max(worst, relerr(d_, b_ + fl_) if max(abs(x) for x in flat(b_ + fl_)) > 0 else mp.norm(d_))
    assert worst < 1e-30, worst
    log("check: E_q(T_A - T_B) == rhoA dV int J^T J1 ds + rhoA V (w_a J1 @ a - w_b J1 @ b)  worst %.1e  OK"
        % float(worst))

    # the literal reading of (5.2.5)/(5.2.46), rigid term v_i I1 instead of V I1: velocity relative
    # to the mesh point s_a moving with s_a_dot = (i-1) V/n, T_lit = 1/2 rhoA int |v - s_a_dot J1|^2.
    # E_q(T_e - T_lit) = E_q(s_a_dot rhoA int J1.v ds) = rhoA s_a_ddot int J^T J1 ds
    #                    + rhoA s_a_dot (w_a J1 @ a - w_b J1 @ b)   (s_a_dot differs between elements)
    vx = to_sym(material_velocity()[0])
    sad = (ii - 1) / nn * Vs
    lit = rhoA * (Ls / nn) * sad * int01(vx)
    R_lit = lagrange(lit, 0)
    pred_lit = (ii - 1) / nn * (body + flux)
    f_lit = lam(ARGS, [R_lit, pred_lit])
    worst = 0
    for s in STATES + random_states(rng, 3):
        a = state_args(dict(SECTION, **s))
        d_, p_ = [mp.matrix(x) for x in f_lit(*a)]
        worst = max(worst, mp.norm(d_ - p_) / max(mp.norm(p_), 1))
    assert worst < 1e-30, worst
    log("check: literal v_i I1 of (5.2.46): E_q(T_e - T_lit) == (i-1)/n [body + flux]  worst %.1e  OK;"
        " assembled, interior node k gets the spurious axial force -rhoA w_k V/n even for constant V"
        % float(worst))

    # --- check 2: Lagrange residual == d'Alembert form + momentum-flux node terms -------------
    acc = sp.diff(v, t) + g_f * sp.diff(v, xi)             # D v / D t (material acceleration)
    accs = to_sym(acc)
    log("material acceleration Dv/Dt built")
    vs = to_sym(v)
    # int_0^1 J^T acc lo dxi by 8-point Gauss (integrand polynomial of degree <= 12 in xi)
    f_Jav = lam(ARGS + [xi], [J, accs, vs])

    def f_dal(*a):
        Jn, an, vn = [mp.matrix(x) for x in f_Jav(*a)]
        return [Jn.T * an, Jn.T * vn]
    nodes, weights = gauss_legendre(8)
    worst = 0
    for s in STATES:
        a = state_args(dict(SECTION, **s))
        lo_v = a[ARGS.index(Ls)] / s["n"]
        integ = mp.matrix(6, 1)
        for x_, w_ in zip(nodes, weights):
            integ += f_dal(*(a + [x_]))[0] * (w_ * lo_v)
        va = f_dal(*(a + [mp.mpf(0)]))[1]
        vb = f_dal(*(a + [mp.mpf(1)]))[1]
        Vv = a[ARGS.index(Vs)]
        wa_v, wb_v = Vv * (s["n"] - s["i"] + 1) / s["n"], Vv * (s["n"] - s["i"]) / s["n"]
        pred = rhoA_num(s) * integ + rhoA_num(s) * (wa_v * va - wb_v * vb)
        worst = max(worst, relerr(mp.matrix(f_Ri(*a)), pred))
    assert worst < 1e-28, worst
    log("check: E_q(T_e) == int rhoA J^T Dv/Dt ds + rhoA (w_a J_a^T v_a - w_b J_b^T v_b)  worst %.1e  OK"
        % float(worst))

    # node-velocity jump between neighbouring elements: the node flux terms do not telescope
    # exactly. For nodes on a circular arc (curvature kap, arc spacing lo, rotations = tangent
    # angles) the jump is (w/lo) 2 (lc sin(al) - lo al cos(al)) along the normal, al = kap lo/2,
    # lc = 2 sin(al)/kap, i.e. ~ w kap^3 lo^3 / 24: third order in the element size.
    kap, Lv, nv, Vv = mp.mpf("0.8"), mp.mpf(2), 4, mp.mpf("0.7")
    lo_v = Lv / nv

    def arc(k):
        sk = k * lo_v
        return [mp.sin(kap * sk) / kap - sk, (1 - mp.cos(kap * sk)) / kap, kap * sk]

    qdn = [mp.mpf(x) for x in ("0.3", "-0.2", "0.5", "0.1", "0.4", "-0.6", "0.2", "0.7", "0.9")]
    base = dict(SECTION, L=str(Lv), V=str(Vv), dV="0.5", n=nv, g=("0", "0"), qdd=["0"] * 6)
    sl = dict(base, i=2, q=arc(1) + arc(2), qd=qdn[0:6])
    sr = dict(base, i=3, q=arc(2) + arc(3), qd=qdn[3:9])
    vb_left = f_dal(*(state_args(sl) + [mp.mpf(1)]))[1]
    va_right = f_dal(*(state_args(sr) + [mp.mpf(0)]))[1]
    jump = mp.sqrt((vb_left[3] - va_right[0]) ** 2 + (vb_left[4] - va_right[1]) ** 2)
    al = kap * lo_v / 2
    lcv = 2 * mp.sin(al) / kap
    wk = Vv * (nv - 2) / nv
    pred = abs(wk / lo_v * 2 * (lcv * mp.sin(al) - lo_v * al * mp.cos(al)))
    assert abs(jump - pred) < 1e-35, (jump, pred)
    log("check: node velocity jump on a circular arc (kap = 0.8, lo = 0.5, w = 0.35) = %.6e == "
        "(w/lo) 2 (lc sin al - lo al cos al); |v| ~ %.3f, w kap^3 lo^3/24 = %.3e  OK"
        % (float(jump), float(mp.sqrt(vb_left[3] ** 2 + vb_left[4] ** 2)), float(wk * kap ** 3 * lo_v ** 3 / 24)))

    # --- check 3: energy identity ------------------------------------------------------------
    E_e = T + Pi["CGSM"] + Vg
    dE = ddt(E_e)
    ident = dE - sum((R_inert[k] + R_stat["CGSM"][k]) * QD[k] for k in range(6)) - F["CGSM"] * Vs
    f_id = lam(ARGS, [ident, dE])
    worst = 0
    for s in STATES:
        a = state_args(dict(SECTION, **s))
        r_, d_ = f_id(*a)
        worst = max(worst, abs(r_) / max(abs(d_), 1))
    assert worst < 1e-30, worst
    log("check: d/dt(T_e+Pi_e+Vg_e) == R_e.qdot + F_e V per element  worst %.1e  OK" % float(worst))
    chain_energy_check(T, Pi["CGSM"], Vg, R_inert, R_stat["CGSM"], F["CGSM"], rng)

    # --- reference values ----------------------------------------------------------------------
    lines = []
    lines.append("// Reference values: sympy %s + mpmath (40 digits), `python3 tools/derive/sliding_corotational.py`." % sp.__version__)
    lines.append("// Section: rhoA = %s, EA = %s, EI = %s (CGSM unless noted). Matrices row-major." %
                 (SECTION["rhoA"], SECTION["EA"], SECTION["EI"]))
    lines.append("struct SlidingReference {")
    lines.append("  const char* name; int i, n; double L, V, dV, g1, g2;")
    lines.append("  double q[6], qd[6], qdd[6];")
    lines.append("  double T, Pi, Vg, F, Pi_cesm, F_cesm;")
    lines.append("  double R[6], R_static[6], R_cesm[6];")
    lines.append("  double K[36], C[36], M[36], K_static[36];")
    lines.append("};")
    lines.append("constexpr double kRhoA = %s, kEA = %s, kEI = %s;" % (SECTION["rhoA"], SECTION["EA"], SECTION["EI"]))
    lines.append("const SlidingReference kReference[] = {")
    for s in STATES:
        e = ev(s)
        ec = ev(s, "CESM")
        lines.append("  {\"%s\", %d, %d, %s, %s, %s, %s, %s," % (s["name"], s["i"], s["n"], cxx(mp.mpf(s["L"])),
                     cxx(mp.mpf(s["V"])), cxx(mp.mpf(s["dV"])), cxx(mp.mpf(s["g"][0])), cxx(mp.mpf(s["g"][1]))))
        lines.append("   %s, %s, %s," % (cxx_list(mp.mpf(x) for x in s["q"]), cxx_list(mp.mpf(x) for x in s["qd"]),
                                          cxx_list(mp.mpf(x) for x in s["qdd"])))
        lines.append("   %s, %s, %s, %s, %s, %s," % (cxx(e["T"]), cxx(e["Pi"]), cxx(e["Vg"]), cxx(e["F"]),
                                                     cxx(ec["Pi"]), cxx(ec["F"])))
        lines.append("   %s," % cxx_list(flat(e["R"])))
        lines.append("   %s," % cxx_list(flat(e["Rs"])))
        lines.append("   %s," % cxx_list(flat(ec["R"])))
        for key in ("K", "C", "M", "Ks"):
            lines.append("   %s%s" % (cxx_list(flat(e[key])), "}," if key == "Ks" else ","))
    lines.append("};")
    code = "\n".join(lines) + "\n"
    if not args.no_write:
        text = TEST.read_text()
        i, j = text.find(BEGIN), text.find(END)
        if i < 0 or j < i:
            sys.exit("GENERATED markers not found in %s" % TEST)
        TEST.write_text(text[: i + len(BEGIN)] + "\n" + code + text[j:])
        log("wrote the reference values into %s" % TEST.relative_to(ROOT))
    else:
        print(code)
    for s in STATES:
        e = ev(s)
        log("%-20s T = %.17g  Pi = %.17g  F = %.17g" % (s["name"], float(e["T"]), float(e["Pi"]), float(e["F"])))
    log("done")


def rhoA_num(s):
    return mp.mpf(SECTION["rhoA"])


def gauss_legendre(m):
    """m-point Gauss-Legendre rule mapped to [0, 1] (exact to degree 2m - 1), 45 digits."""
    from sympy.integrals.quadrature import gauss_legendre as gl
    xs, ws = gl(m, 45)
    return [(mp.mpf(str(x)) + 1) / 2 for x in xs], [mp.mpf(str(w)) / 2 for w in ws]


def random_states(rng, count):
    out = []
    for _ in range(count):
        n = rng.randint(2, 6)
        i = rng.randint(1, n)
        L = rng.uniform(0.8, 3.0)
        lo = L / n
        ph = rng.uniform(-3.0, 3.0)
        lc = lo * rng.uniform(0.97, 1.03)
        q = [rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), ph + rng.uniform(-0.15, 0.15)]
        q += [q[0] + lc * mp.cos(ph) - lo, q[1] + lc * mp.sin(ph), ph + rng.uniform(-0.15, 0.15)]
        out.append(dict(name="random", i=i, n=n, L=repr(L), V=repr(rng.uniform(-2, 2)), dV=repr(rng.uniform(-3, 3)),
                        g=(repr(rng.uniform(-5, 5)), repr(rng.uniform(-5, 5))), q=[str(x) for x in q],
                        qd=[repr(rng.uniform(-2, 2)) for _ in range(6)], qdd=[repr(rng.uniform(-5, 5)) for _ in range(6)]))
    return out


def chain_energy_check(T, Pi, Vg, R_in, R_st, F, rng):
    """n = 2, node 0 clamped at the exit: total energy E = T_1 + T_2 + Pi_1 + Pi_2 + 1/2 rhoA
    (L_B - L) V^2 along a random polynomial trajectory; dE/dt (numerical differentiation of E(t),
    40 digits) == (F_1 + F_2 + F_rigid) V + R_assembled . qdot (R = the generalized forces the
    trajectory needs; 0 on a solution without loads)."""
    n = 2
    coef = [[rng.uniform(-0.3, 0.3) for _ in range(4)] for _ in range(6)]
    L0, V0, A0, J0 = 1.7, 0.6, -0.9, 0.5
    LBv = 4.0
    tt = sp.Symbol("tt")
    traj = [sum(sp.Rational(repr(c)) * tt ** (k + 1) for k, c in enumerate(cf)) for cf in coef]
    traj[2] += sp.Rational(3, 10)    # some rotation at node 1 and node 2
    traj[5] += sp.Rational(6, 10)
    Lt = sp.Rational(repr(L0)) + sp.Rational(repr(V0)) * tt + sp.Rational(repr(A0)) * tt ** 2 / 2 + sp.Rational(repr(J0)) * tt ** 3 / 6
    f_traj = sp.lambdify(tt, traj + [sp.diff(e, tt) for e in traj] + [sp.diff(e, tt, 2) for e in traj]
                         + [Lt, sp.diff(Lt, tt), sp.diff(Lt, tt, 2)], modules="mpmath")
    sec = {rhoA: sp.Rational(SECTION["rhoA"]), EA: sp.Rational(SECTION["EA"]), EI: sp.Rational(SECTION["EI"]),
           G1: 0, G2: 0, nn: n}
    args = list(Q) + list(QD) + list(QDD) + [Ls, Vs, dVs, ii]
    f_E = lam(args, (T + Pi + Vg).xreplace(sec))
    f_R = lam(args, (R_in + R_st).xreplace(sec))
    f_F = lam(args, F.xreplace(sec))
    rA = mp.mpf(SECTION["rhoA"])

    def elem_args(tv, i):
        y = f_traj(tv)
        qv, qdv, qddv = y[0:6], y[6:12], y[12:18]
        z = [mp.mpf(0)] * 3
        if i == 1:
            qe, qde, qdde = z + qv[:3], z + qdv[:3], z + qddv[:3]
        else:
            qe, qde, qdde = qv, qdv, qddv
        return list(qe) + list(qde) + list(qdde) + list(y[18:21]) + [mp.mpf(i)]

    def energy(tv):
        y = f_traj(tv)
        Erig = rA * (LBv - y[18]) * y[19] ** 2 / 2
        return f_E(*elem_args(tv, 1)) + f_E(*elem_args(tv, 2)) + Erig

    worst = 0
    for tv in (0.13, 0.41, 0.77):
        dE = mp.diff(energy, mp.mpf(tv))
        a1, a2 = elem_args(mp.mpf(tv), 1), elem_args(mp.mpf(tv), 2)
        R1, R2 = mp.matrix(f_R(*a1)), mp.matrix(f_R(*a2))
        qd1, qd2 = a1[6:12], a2[6:12]
        Pq = sum(R1[k] * qd1[k] for k in range(6)) + sum(R2[k] * qd2[k] for k in range(6))
        Lv, Vv, dVv = a1[18], a1[19], a1[20]
        Frig = rA * ((LBv - Lv) * dVv - Vv * Vv) + rA * Vv * Vv / 2   # d/dt(rhoA (LB-L) V) + rhoA V^2/2
        Ftot = f_F(*a1) + f_F(*a2) + Frig
        err = abs(dE - Ftot * Vv - Pq) / max(abs(dE), 1)
        worst = max(worst, err)
    assert worst < 1e-20, worst
    log("check: clamped n = 2 chain, polynomial trajectory: dE/dt == (F_1+F_2+F_rigid) V + R.qdot  worst %.1e  OK"
        % float(worst))


if __name__ == "__main__":
    main()

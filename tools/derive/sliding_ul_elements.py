#!/usr/bin/env python3
"""Displacement-form sliding-beam element kernels of section 5.1 (and the linear element of
section 6.1), derived with sympy and generated into C++.

Run:  python3 tools/derive/sliding_ul_elements.py            (derive, verify, generate)
      python3 tools/derive/sliding_ul_elements.py --no-write (derive and verify only)

Kinds (all with the 6 DOFs q = [u1_a, u2_a, th_a, u1_b, u2_b, th_b] of fem/element_contract.hpp):
  ul        variable-domain element (5.1.1); th = du2/ds (the Hermite slope of (5.1.10)).
  stretched constant-domain stretched element (5.1.2); th = du2/d(eta) = L du2/ds.
  linear    axially inextensible linear element (section 6.1); u1 are placeholders.

Kinematics (derived here from the physical kinetic energy, not copied from (5.1.5)):
  element coordinate xi = (s - s_{i-1}(t)) / lo(t) in [0, 1], s = reference arc length from
  the exit; a material point moves with ds/dt = V, so d(xi)/dt = g = a + b xi
  (a = V (n-i+1)/L, b = -V/L, see fem/element_contract.hpp).  Fields u_j(xi, t) = N_j(xi, lo) q(t)
  (N_2 depends on lo through the slope DOFs).  Position in the channel frame
  r = (s + u1, u2); its material rate
     D r/Dt = (V + Du1/Dt, Du2/Dt),   Du/Dt = N qd + (lo_dot dN/dlo + g dN/dxi) q,
  T_e = 1/2 rhoA int_0^1 |D r/Dt|^2 lo dxi,
  Pi_e = lo int_0^1 EA/2 (u1' + u2'^2/2)^2 + EI/2 (u2''^2 - 2 u2''^2 u1' - 2 u2''^2 u2'^2) dxi
         ((3.1.64) with the middle term squared, see the docs; u1'' = 0 for linear N1),
         membrane = "pointwise" (as printed, Appendix F; membrane-locks) or "averaged"
         (default of the C++ elements): EA/2 (u1' + u2'^2/2)^2 replaced by EA/2 eps_bar^2,
         eps_bar = (1/lo) int (u1' + u2'^2/2) ds, the effective strain of (2.1.110)-(2.1.111),
         and in the EI terms u1' -> eps_bar - u2'^2/2, u1'' -> -u2' u2'' (consistent membrane field):
         EI/2 u2''^2 (1 - 2 eps_bar + u2'^2),
  G_e  = -rhoA int g.r ds  (uniform gravity, channel-frame components g1, g2).
  Element residual  R = d/dt dT/dqd - dT/dq + dPi/dq + dG/dq  (Lagrange, no loads/damping),
  d/dt the total derivative through q, qd and the motion (lo, lo_dot, a, b, V).
  Drive force F_e = d/dt dL_e/dV - dL_e/dL with L_e(q, qd, L, V) = T_e - Pi_e - G_e.
"""
import argparse
import pathlib
import random
import sys
import time

import sympy as sp
from sympy.printing.c import C99CodePrinter

ROOT = pathlib.Path(__file__).resolve().parents[2]
INC = ROOT / "include" / "slidebeam" / "elements"

xi = sp.Symbol("xi")
lo, lod, lodd, a, ad, b, bd, V, dV, s0 = sp.symbols("lo lo_dot lo_ddot a a_dot b b_dot V dV s_start")
L, n, ii = sp.symbols("L n i", positive=True)
rhoA, EA, EI, g1, g2 = sp.symbols("rhoA EA EI g1 g2")
q = sp.Matrix(sp.symbols("q0:6"))
qd = sp.Matrix(sp.symbols("qd0:6"))
qdd = sp.Matrix(sp.symbols("qdd0:6"))

# motion parameters of the generic (ul / linear) kernel and their rates
RATES = {lo: lod, lod: lodd, a: ad, b: bd, V: dV}


def Dt(e):
    """Total time derivative through q, qd and the motion parameters (generic kernel)."""
    r = sum((sp.diff(e, q[k]) * qd[k] + sp.diff(e, qd[k]) * qdd[k] for k in range(6)), sp.S(0))
    return r + sum((sp.diff(e, p) * rp for p, rp in RATES.items()), sp.S(0))


def Dt_LV(e):
    """Total time derivative of a function of (q, qd, L, V): dL/dt = V, dV/dt = dV."""
    r = sum((sp.diff(e, q[k]) * qd[k] + sp.diff(e, qd[k]) * qdd[k] for k in range(6)), sp.S(0))
    return r + sp.diff(e, L) * V + sp.diff(e, V) * dV


def int01(e, var=xi, lo_=0, hi_=1):
    """Exact integral of a polynomial in var."""
    P = sp.Poly(sp.expand(e), var)
    Pi = P.integrate()
    return sp.expand(Pi.as_expr().subs(var, hi_) - Pi.as_expr().subs(var, lo_))


# Shape functions (5.1.9)-(5.1.10) written in xi = chi/lo.
H = [1 - 3 * xi**2 + 2 * xi**3, xi - 2 * xi**2 + xi**3, 3 * xi**2 - 2 * xi**3, -xi**2 + xi**3]
N1 = sp.Matrix([[1 - xi, 0, 0, xi, 0, 0]])
N2 = sp.Matrix([[0, H[0], lo * H[1], 0, H[2], lo * H[3]]])
g = a + b * xi


def motion_subs():
    """The prescribed motion of element i of n in terms of (L, V, dV) (fem/element_contract.hpp)."""
    k = n - ii + 1
    w, w_dot = V / L, dV / L - V**2 / L**2
    return {lo: L / n, lod: V / n, lodd: dV / n, a: k * w, b: -w, ad: k * w_dot, bd: -w_dot,
            s0: (ii - 1) * L / n}


# ----------------------------------------------------------------------------------------------
def ul_kinematics(N1_, N2_):
    B1 = lod * sp.diff(N1_, lo) + g * sp.diff(N1_, xi)
    B2 = lod * sp.diff(N2_, lo) + g * sp.diff(N2_, xi)
    return B1, B2


def matrices_from_kinematics(N1_, N2_, B1, B2, jac, trans, include_axial=True):
    """Inertia matrices of T = 1/2 rhoA int |w|^2 jac dxi with w = (trans + N1 qd + B1 q, N2 qd + B2 q).
    Returns m, P (= c2), Kb (= -k_m), f1, f2 (row vectors) and the constant T0."""
    parts = [(N1_, B1), (N2_, B2)] if include_axial else [(N2_, B2)]
    m = sp.zeros(6, 6)
    P = sp.zeros(6, 6)
    Kb = sp.zeros(6, 6)
    for Nj, Bj in parts:
        m += (Nj.T * Nj).applyfunc(lambda e: rhoA * int01(e * jac))
        P += (Nj.T * Bj).applyfunc(lambda e: rhoA * int01(e * jac))
        Kb += (Bj.T * Bj).applyfunc(lambda e: rhoA * int01(e * jac))
    f1 = (N1_).applyfunc(lambda e: rhoA * int01(trans * e * jac)) if include_axial else sp.zeros(1, 6)
    f2 = (B1).applyfunc(lambda e: rhoA * int01(trans * e * jac)) if include_axial else sp.zeros(1, 6)
    T0 = rhoA * int01(trans**2 * jac) / 2
    return m, P, Kb, f1, f2, T0


def lagrange_matrices(m, P, Kb, f1, f2, ddt):
    """L_T = 1/2 qd'm qd + qd'P q + 1/2 q'Kb q + f1 qd + f2 q (+ T0):
    d/dt dL/dqd - dL/dq = m qdd + (dm/dt + P - P') qd + (dP/dt - Kb) q - (f2' - df1/dt')
    i.e. (5.1.21): M = m, C = c_eq (5.1.22), Kin = k_m + dc2/dt, f_eq = f2' - df1/dt'."""
    M = m
    C = m.applyfunc(ddt) + P - P.T
    Kin = P.applyfunc(ddt) - Kb
    feq = (f2 - f1.applyfunc(ddt)).T
    return M, C, Kin, feq


def kinetic_scalar(m, P, Kb, f1, f2, T0):
    return sp.expand((qd.T * m * qd / 2 + qd.T * P * q + q.T * Kb * q / 2 + f1 * qd + f2 * q)[0] + T0)


def lagrange_residual_scalar(Tsc, ddt):
    """Lagrange's equations of a scalar kinetic energy, symbolically."""
    return sp.Matrix([ddt(sp.diff(Tsc, qd[k])) - sp.diff(Tsc, q[k]) for k in range(6)])


# ----------------------------------------------------------------------------------------------
def derive_ul():
    t0 = time.time()
    B1, B2 = ul_kinematics(N1, N2)
    m, P, Kb, f1, f2, T0 = matrices_from_kinematics(N1, N2, B1, B2, lo, V)
    M, C, Kin, feq = lagrange_matrices(m, P, Kb, f1, f2, Dt)
    Tsc = kinetic_scalar(m, P, Kb, f1, f2, T0)
    # check 1: direct T = 1/2 rhoA int |Dr/Dt|^2 equals the matrix form
    w1 = V + (N1 * qd + B1 * q)[0]
    w2 = (N2 * qd + B2 * q)[0]
    Tdirect = rhoA * int01((w1**2 + w2**2) * lo) / 2
    assert sp.expand(Tdirect - Tsc) == 0, "T matrix form"
    # check 2: Lagrange's equations of the scalar T equal the matrix form (5.1.21)
    Rsc = lagrange_residual_scalar(Tsc, Dt)
    Rm = M * qdd + C * qd + Kin * q - feq
    assert (Rsc - Rm).applyfunc(sp.expand) == sp.zeros(6, 1), "Lagrange matrix form"
    # elastic and gravity
    u1p = (N1 * q)[0].diff(xi) / lo
    u2 = (N2 * q)[0]
    u2p = u2.diff(xi) / lo
    u2pp = u2.diff(xi, 2) / lo**2
    Pi = int01(lo * (EA / 2 * (u1p + u2p**2 / 2) ** 2 + EI / 2 * (u2pp**2 - 2 * u2pp**2 * u1p - 2 * u2pp**2 * u2p**2)))
    # membrane-locking-free variant: element-averaged (effective) membrane strain, (2.1.110);
    # u1' is constant (linear N1), so eps_bar = (u1b - u1a)/lo + 1/(2 lo) int u2'^2 ds.
    # The bending terms of (3.1.64) also contain the membrane field (u1', u1''); linear u1 has
    # u1' = const and u1'' = 0, which drops -2 u2' u2'' u1'' ~ +2 u2'^2 u2''^2 and makes the
    # element SOFTEN with rotation (+38 % tip deflection at k = 1, converged; see the docs).
    # Consistent with eps_bar: u1' = eps_bar - u2'^2/2, u1'' = -u2' u2'' pointwise, so
    # u2''^2 - 2 u2''^2 u1' - 2 u2''^2 u2'^2 - 2 u2' u2'' u1'' = u2''^2 (1 - 2 eps_bar + u2'^2)
    # (for eps = 0 the 4th-order expansion of theta'^2 = u2''^2 / (1 - u2'^2)).
    eps_bar = u1p + int01(u2p**2) / 2
    u1c, u1cc = eps_bar - u2p**2 / 2, -u2p * u2pp
    bend_c = u2pp**2 - 2 * u2pp**2 * u1c - 2 * u2pp**2 * u2p**2 - 2 * u2p * u2pp * u1cc
    assert sp.expand(bend_c - u2pp**2 * (1 - 2 * eps_bar + u2p**2)) == 0
    Pi_avg = sp.expand(lo * EA / 2 * eps_bar**2 + int01(lo * EI / 2 * bend_c))
    check_cgsm_effective_strain(eps_bar)
    G = -rhoA * int01(lo * (g1 * (s0 + lo * xi + (N1 * q)[0]) + g2 * u2))
    fg = -sp.Matrix([sp.diff(G, q[k]) for k in range(6)])
    print("  ul: inertia + energies derived in %.1f s" % (time.time() - t0))
    check_appendix_F(Pi, u1p, u2p, u2pp)
    check_dissertation_form(Tsc)
    return dict(M=M, C=C, Kin=Kin, feq=feq, T=Tsc, Pi=Pi, Pi_avg=Pi_avg, G=G, fg=fg, m=m, P=P, Kb=Kb, f1=f1, f2=f2)


def check_cgsm_effective_strain(eps_bar):
    """With u2a = u2b = 0 (the co-rotational frame of 2.1.3) the bending part of eps_bar is the
    quadratic form of (2.1.111): 1/60 [th_a th_b] [[4, -1], [-1, 4]] [th_a th_b]^T."""
    quad = eps_bar.subs({q[0]: 0, q[3]: 0, q[1]: 0, q[4]: 0})
    cg = sp.Rational(1, 60) * (4 * q[2]**2 - 2 * q[2] * q[5] + 4 * q[5]**2)
    assert sp.expand(quad - cg) == 0, "eps_bar vs (2.1.111)"
    print("  averaged membrane strain: bending part == 1/60 th^T [[4,-1],[-1,4]] th of (2.1.111) exactly")


def check_appendix_F(Pi, u1p, u2p, u2pp):
    """dPi/dq against Appendix F (68)-(76), d2Pi/dq2 against (77)-(85)."""
    dN1 = N1.diff(xi) / lo
    dN2 = N2.diff(xi) / lo
    ddN2 = N2.diff(xi, 2) / lo**2
    I = lambda M_: M_.applyfunc(lambda e: int01(e * lo))
    F = (EA * I(dN1.T * u1p) + EA / 2 * I(dN1.T * u2p**2) + EA * I(dN2.T * u1p * u2p) + EA / 2 * I(dN2.T * u2p**3)
         + EI * I(ddN2.T * u2pp) - 2 * EI * I(ddN2.T * u1p * u2pp) - EI * I(dN1.T * u2pp**2)
         - 2 * EI * I(ddN2.T * u2pp * u2p**2) - 2 * EI * I(dN2.T * u2pp**2 * u2p))
    grad = sp.Matrix([sp.diff(Pi, q[k]) for k in range(6)])
    assert (grad - F).applyfunc(sp.expand) == sp.zeros(6, 1), "Appendix F f1..f9"
    hess = sp.hessian(Pi, list(q))
    K = (EA * I(dN1.T * dN1) + EA * I(dN1.T * dN2 * u2p) + EA * I(dN2.T * dN1 * u2p) + EA * I(dN2.T * dN2 * u1p)
         + sp.Rational(3, 2) * EA * I(dN2.T * dN2 * u2p**2) + EI * I(ddN2.T * ddN2)
         - 2 * EI * I(ddN2.T * dN1 * u2pp) - 2 * EI * I(ddN2.T * ddN2 * u1p) - 2 * EI * I(dN1.T * ddN2 * u2pp))
    K8a = -2 * EI * I(ddN2.T * ddN2 * u2p**2)
    K8b_printed = -2 * EI * I(ddN2.T * dN2 * u2pp * u2p)
    K9 = -4 * EI * I(dN2.T * ddN2 * u2pp * u2p) - 2 * EI * I(dN2.T * dN2 * u2pp**2)
    d_printed = (hess - (K + K8a + K8b_printed + K9)).applyfunc(sp.expand)
    d_fixed = (hess - (K + K8a + 2 * K8b_printed + K9)).applyfunc(sp.expand)
    assert d_fixed == sp.zeros(6, 6), "Appendix F K1..K9 with K8 second term -4 EI"
    print("  Appendix F: dPi/dq == f1+..+f9 exactly; d2Pi/dq2 == K1+..+K9 only with the second term of K8 "
          "doubled (-4 EI, as the symmetric partner in K9); as printed (-2 EI) it differs: %s"
          % (d_printed != sp.zeros(6, 6)))


def check_dissertation_form(Tsc):
    """(5.1.5)+(5.1.11) with chi = lo xi: dN/dt at fixed chi, v_i = a lo, b = -lo_dot/lo."""
    chi = sp.Symbol("chi")
    tt = sp.Symbol("t")
    lof = sp.Function("l")(tt)
    sub_chi = {xi: chi / lof}
    N1c = N1.subs(sub_chi)
    N2c = N2.subs(lo, lof).subs(sub_chi)
    dN1t = N1c.diff(tt).subs(sp.Derivative(lof, tt), lod).subs(lof, lo)
    dN2t = N2c.diff(tt).subs(sp.Derivative(lof, tt), lod).subs(lof, lo)
    N1c, N2c = N1c.subs(lof, lo), N2c.subs(lof, lo)
    vi = a * lo
    Ic = lambda e: sp.expand(int01(e, chi, 0, lo))
    m = (N1c.T * N1c + N2c.T * N2c).applyfunc(lambda e: rhoA * Ic(e))
    km = -(dN1t.T * dN1t + vi**2 * N1c.diff(chi).T * N1c.diff(chi) + vi * (dN1t.T * N1c.diff(chi) + N1c.diff(chi).T * dN1t)
           + dN2t.T * dN2t + vi**2 * N2c.diff(chi).T * N2c.diff(chi) + vi * (dN2t.T * N2c.diff(chi) + N2c.diff(chi).T * dN2t)
           ).applyfunc(lambda e: rhoA * Ic(e))
    c2 = (N1c.T * dN1t + vi * N1c.T * N1c.diff(chi) + N2c.T * dN2t + vi * N2c.T * N2c.diff(chi)).applyfunc(lambda e: rhoA * Ic(e))
    c1 = c2.T
    for trans, name in ((V, "V"), (vi, "v_i")):
        f1 = N1c.applyfunc(lambda e: rhoA * Ic(trans * e))
        f2 = (dN1t + vi * N1c.diff(chi)).applyfunc(lambda e: rhoA * Ic(trans * e))
        Td = (qd.T * m * qd / 2 - q.T * km * q / 2 + q.T * c1 * qd / 2 + qd.T * c2 * q / 2 + f1 * qd + f2 * q)[0] \
            + rhoA * lo * trans**2 / 2
        diff = sp.expand((Td - Tsc).subs(b, -lod / lo))
        if name == "V":
            assert sp.simplify(diff) == 0, "(5.1.12) with V in the rigid slot"
        else:
            # generalized force of the difference: d/dt d/dqd - d/dq
            Rdiff = lagrange_residual_scalar(sp.expand(diff), Dt).applyfunc(
                lambda e: sp.factor(sp.simplify(e.subs(b, -lod / lo).subs(motion_subs()))))
            print("  (5.1.12) with v_i in the rigid slot (as printed in (5.1.5)) differs from the physical T by a "
                  "term whose Lagrange force is %s" % list(Rdiff))
    print("  (5.1.12)-(5.1.18) with V in the rigid slot of (5.1.5) == physical T_e exactly (b = -lo_dot/lo)")


# ----------------------------------------------------------------------------------------------
def drive_force(Tsc, Pi, G):
    """F_e = d/dt dL/dV - dL/dL, L_e(q, qd, L, V) = T - Pi - G."""
    sub = motion_subs()
    Le = sp.expand((Tsc - Pi - G).subs(sub))
    return Dt_LV(sp.diff(Le, V)) - sp.diff(Le, L)


def energy_identity_trajectory(R, Tsc, Pi, G, F, label, qmap=None):
    """d/dt (T + Pi + G) = qd.R + F V on a random polynomial trajectory (exact, at t = 2/7)."""
    t = sp.Symbol("t")
    rnd = random.Random(7)
    Lt = sp.Rational(9, 10) + sp.Rational(1, 3) * t - sp.Rational(1, 5) * t**2 + sp.Rational(1, 7) * t**3
    qt = [sum(sp.Rational(rnd.randint(-9, 9), 97) * t**k for k in range(4)) for _ in range(6)]
    nn, iv = 3, 2
    gen = {n: nn, ii: iv, rhoA: sp.Rational(3, 2), EA: sp.Rational(50), EI: sp.Rational(2, 3),
           g1: sp.Rational(-3, 2), g2: sp.Rational(-5, 2)}
    state = {L: Lt, V: Lt.diff(t), dV: Lt.diff(t, 2)}
    for k in range(6):
        state[q[k]] = qt[k]
        state[qd[k]] = qt[k].diff(t)
        state[qdd[k]] = qt[k].diff(t, 2)

    def on_traj(e):
        if qmap is None:
            e = e.subs(motion_subs())
        return e.subs(gen).subs(state)

    E = on_traj(Tsc + Pi + G)
    lhs = sp.diff(E, t)
    tv = sp.Rational(2, 7)
    rhs = sum(on_traj(qd[k] * R[k]).subs(t, tv) for k in range(6)) + (on_traj(F) * Lt.diff(t)).subs(t, tv)
    d = sp.simplify(lhs.subs(t, tv) - rhs)
    assert d == 0, "energy identity %s: %s" % (label, d)
    print("  %s: d/dt(T+Pi+G) - (qd.R + F V) = %s on the random polynomial trajectory at t = 2/7" % (label, d))


# ----------------------------------------------------------------------------------------------
def derive_stretched():
    """(5.1.39)-(5.1.52): fixed domain, xi_s in [0, 1/n], l_i = (i-1)/n, H of (5.1.43)-(5.1.44)."""
    t0 = time.time()
    z = sp.Symbol("zeta")  # the xi of (5.1.38), in [0, 1/n]
    li = (ii - 1) / n
    Hh = [1 - 3 * n**2 * z**2 + 2 * n**3 * z**3, z - 2 * n * z**2 + n**2 * z**3,
          3 * n**2 * z**2 - 2 * n**3 * z**3, n**2 * z**3 - n * z**2]
    H1 = sp.Matrix([[1 - n * z, 0, 0, n * z, 0, 0]])
    H2 = sp.Matrix([[0, Hh[0], Hh[1], 0, Hh[2], Hh[3]]])
    rate = V / L * (1 - li - z)  # (5.1.33) at eta = l_i + zeta
    I = lambda e: sp.expand(int01(e, z, 0, 1 / n))
    # (5.1.47)-(5.1.52)
    m = (H1.T * H1 + H2.T * H2).applyfunc(lambda e: rhoA * L * I(e))
    km = -(H1.diff(z).T * H1.diff(z) + H2.diff(z).T * H2.diff(z)).applyfunc(lambda e: rhoA / L * I(V**2 * (1 - li - z) ** 2 * e))
    c2 = (H1.T * H1.diff(z) + H2.T * H2.diff(z)).applyfunc(lambda e: rhoA * I(V * (1 - li - z) * e))
    f1 = H1.applyfunc(lambda e: rhoA * L * I(V * e))
    f2 = H1.diff(z).applyfunc(lambda e: rhoA * I(V**2 * (1 - li - z) * e))
    T0 = rhoA * L * V**2 / (2 * n)
    # Lagrangian (5.1.39) directly, as a check of (5.1.46)
    w1 = V + rate * (H1 * q)[0].diff(z) + (H1 * qd)[0]
    w2 = rate * (H2 * q)[0].diff(z) + (H2 * qd)[0]
    Tdirect = rhoA * L * I(w1**2 + w2**2) / 2
    Tsc = sp.expand((qd.T * m * qd / 2 - q.T * km * q / 2 + qd.T * c2 * q + f1 * qd + f2 * q)[0] + T0)
    assert sp.expand(Tdirect - Tsc) == 0, "(5.1.46)"
    M, C, Kin, feq = lagrange_matrices(m, c2, -km, f1, f2, Dt_LV)
    Rsc = lagrange_residual_scalar(Tsc, Dt_LV)
    assert (Rsc - (M * qdd + C * qd + Kin * q - feq)).applyfunc(sp.expand) == sp.zeros(6, 1), "(5.1.53)"
    # (5.1.40), middle EI term squared; u1'' = 0 for linear H1
    u1z = (H1 * q)[0].diff(z)
    u2 = (H2 * q)[0]
    u2z, u2zz = u2.diff(z), u2.diff(z, 2)
    Pi = I(EA / (2 * L) * (u1z + u2z**2 / (2 * L)) ** 2
           + EI / (2 * L**3) * (u2zz**2 - 2 / L * u2zz**2 * u1z - 2 / L**2 * u2zz**2 * u2z**2))
    # averaged membrane strain over the element, eta-length 1/n (element length L/n)
    # bending terms with the membrane field consistent with eps_bar, as in derive_ul
    eps_bar = n * I(u1z / L + u2z**2 / (2 * L**2))
    Pi_avg = sp.expand(EA * L / (2 * n) * eps_bar**2
                       + I(EI / (2 * L**3) * u2zz**2 * (1 - 2 * eps_bar + u2z**2 / L**2)))
    G = -rhoA * L * I(g1 * (L * (li + z) + (H1 * q)[0]) + g2 * u2)
    fg = -sp.Matrix([sp.diff(G, q[k]) for k in range(6)])
    F = stretched_drive(Tsc, Pi, G)
    print("  stretched: derived in %.1f s" % (time.time() - t0))
    return dict(M=M, C=C, Kin=Kin, feq=feq, T=Tsc, Pi=Pi, Pi_avg=Pi_avg, G=G, fg=fg, F=F)


def stretched_drive(Tsc, Pi, G):
    return Dt_LV(sp.diff(sp.expand(Tsc - Pi - G), V)) - sp.diff(sp.expand(Tsc - Pi - G), L)


def averaged(d, F=None):
    """The same element with the averaged membrane strain (Pi -> Pi_avg; F recomputed)."""
    e = dict(d)
    e["Pi"] = d["Pi_avg"]
    if "F" in d:
        e["F"] = stretched_drive(d["T"], d["Pi_avg"], d["G"])
    return e


def check_stretched_equals_ul(ul, st):
    """R_ul(q) = T' R_st(Tq, d/dt(Tq), d2/dt2(Tq)), T = diag(1,1,L,1,1,L) (same nodes, same
    interpolation: Lagrange's equations are covariant under the point transformation)."""
    rnd = random.Random(3)
    vals = {s: sp.Rational(rnd.randint(-20, 20), rnd.randint(1, 9)) for s in list(q) + list(qd) + list(qdd)}
    vals.update({L: sp.Rational(7, 5), V: sp.Rational(-2, 3), dV: sp.Rational(5, 4), n: 4, ii: 3,
                 rhoA: sp.Rational(3, 2), EA: 40, EI: sp.Rational(5, 3), g1: sp.Rational(1, 2), g2: -3})
    Tm = [1, 1, L, 1, 1, L]
    Tdot = [0, 0, V, 0, 0, V]
    Tdd = [0, 0, dV, 0, 0, dV]
    hat = {}
    for k in range(6):
        hat[q[k]] = Tm[k] * q[k]
        hat[qd[k]] = Tm[k] * qd[k] + Tdot[k] * q[k]
        hat[qdd[k]] = Tm[k] * qdd[k] + 2 * Tdot[k] * qd[k] + Tdd[k] * q[k]
    Rul = (ul["M"] * qdd + ul["C"] * qd + ul["Kin"] * q - ul["feq"]
           + sp.Matrix([sp.diff(ul["Pi"] + ul["G"], q[k]) for k in range(6)])).subs(motion_subs())
    Rst = st["M"] * qdd + st["C"] * qd + st["Kin"] * q - st["feq"] + sp.Matrix([sp.diff(st["Pi"] + st["G"], q[k]) for k in range(6)])
    Rst_m = Rst.subs(hat, simultaneous=True)
    d = [sp.simplify((Rul[k] - Tm[k] * Rst_m[k]).subs(vals)) for k in range(6)]
    assert all(x == 0 for x in d), d
    dT = sp.simplify((ul["T"].subs(motion_subs()) - st["T"].subs(hat, simultaneous=True)).subs(vals))
    dP = sp.simplify((ul["Pi"].subs(motion_subs()) - st["Pi"].subs(hat, simultaneous=True)).subs(vals))
    assert dT == 0 and dP == 0
    # drive forces differ by the L-dependence of the DOF map: F_ul = F_st + (dT/dL q).R_st
    Ful = drive_force(ul["T"], ul["Pi"], ul["G"])
    dF = sp.simplify((Ful - st["F"].subs(hat, simultaneous=True) - (q[2] * Rst_m[2] + q[5] * Rst_m[5])).subs(vals))
    assert dF == 0, dF
    print("  stretched == ul after th_hat = L th (R, T, Pi exact at a random rational state); "
          "F_ul = F_st + th_a R_st,2 + th_b R_st,5")


# ----------------------------------------------------------------------------------------------
def derive_linear():
    """Section 6.1: u2 only, T = 1/2 rhoA int (V^2 + (Du2/Dt)^2) + placeholder axial mass,
    Pi = EI/2 u2''^2 + placeholder EA/2 u1'^2, G = -rhoA int (g1 s + g2 u2)."""
    t0 = time.time()
    B1, B2 = ul_kinematics(N1, N2)
    m, P, Kb, f1, f2, T0 = matrices_from_kinematics(N1, N2, B1, B2, lo, V, include_axial=False)
    m += (N1.T * N1).applyfunc(lambda e: rhoA * int01(e * lo))  # placeholder axial mass, no convection
    M, C, Kin, feq = lagrange_matrices(m, P, Kb, f1, f2, Dt)
    Tsc = sp.expand(kinetic_scalar(m, P, Kb, f1, f2, T0))
    Rsc = lagrange_residual_scalar(Tsc, Dt)
    assert (Rsc - (M * qdd + C * qd + Kin * q - feq)).applyfunc(sp.expand) == sp.zeros(6, 1)
    u1p = (N1 * q)[0].diff(xi) / lo
    u2 = (N2 * q)[0]
    u2pp = u2.diff(xi, 2) / lo**2
    Pi = int01(lo * (EA / 2 * u1p**2 + EI / 2 * u2pp**2))
    G = -rhoA * int01(lo * (g1 * (s0 + lo * xi) + g2 * u2))
    fg = -sp.Matrix([sp.diff(G, q[k]) for k in range(6)])
    # axial inertia/gravity tension of the inextensible beam, N(s) = rhoA (g1 - dV)(L - s):
    # geometric stiffness int N u2' du2' ds that turns the kinematic equation into (3.1.54)
    dN2 = N2.diff(xi) / lo
    Ntens = rhoA * (g1 - dV) * (n * lo - s0 - lo * xi)
    KG = (dN2.T * dN2).applyfunc(lambda e: int01(lo * Ntens * e))
    check_linear_weak_form(M, C, Kin, feq, Pi, B2, KG)
    print("  linear: derived in %.1f s" % (time.time() - t0))
    return dict(M=M, C=C, Kin=Kin, feq=feq, T=Tsc, Pi=Pi, G=G, fg=fg, KG=KG)


def check_linear_weak_form(M, C, Kin, feq, Pi, B2, KG):
    """Bending rows: element equation = Galerkin weak form of
    rhoA D2u/Dt2 + EI u'''' = 0, D2u/Dt2 = u_tt + 2V u_ts + V_t u_s + V^2 u_ss,
    minus the momentum flux through the moving element ends [rhoA lo g N2' Du/Dt]_0^1
    (cancels on assembly: g lo and Du/Dt are continuous at a node; g = 0 at the tip)."""
    u = (N2 * q)[0]
    Du = (N2 * qd + B2 * q)[0]
    # material acceleration along a particle: d/dt of Du/Dt with d(xi)/dt = g
    D2u = sum(sp.diff(Du, q[k]) * qd[k] + sp.diff(Du, qd[k]) * qdd[k] for k in range(6)) \
        + sum(sp.diff(Du, p) * rp for p, rp in RATES.items()) + sp.diff(Du, xi) * g
    weak = N2.T.applyfunc(lambda e: rhoA * int01(lo * e * D2u)) \
        + (N2.diff(xi, 2).T / lo**2).applyfunc(lambda e: int01(lo * EI * e * u.diff(xi, 2) / lo**2))
    flux = (N2.T * rhoA * lo * g * Du)
    flux = flux.subs(xi, 1) - flux.subs(xi, 0)
    R = M * qdd + C * qd + Kin * q - feq + sp.Matrix([sp.diff(Pi, q[k]) for k in range(6)]).subs(EA, 0)
    d = (R - (weak - flux)).applyfunc(lambda e: sp.expand(e.subs(b, -lod / lo)))
    assert all(d[k] == 0 for k in (1, 2, 4, 5)), d  # rows 0, 3: the placeholder axial DOFs
    # (3.1.54)'s extra term rhoA V_t (L-S) u_ss - rhoA V_t u_s = -(N u_s)_s with N = -rhoA V_t (L - s):
    # weak form int N u_s dN/ds ds  (+ boundary term at the ends, which cancel/vanish at the tip)
    print("  linear: element equations == Galerkin weak form of rhoA(u_tt+2Vu_ts+V_t u_s+V^2u_ss)+EI u_ssss "
          "(+ element-end momentum flux that cancels on assembly); K_G adds -(N u_s)_s -> (3.1.54)")


# ----------------------------------------------------------------------------------------------
class CxxPrinter(C99CodePrinter):
    """Integer powers -> products, every number printed as a double literal."""

    def _print_Pow(self, expr):
        b_, e = expr.base, expr.exp
        if e.is_Integer:
            k = int(e)
            bs = self.parenthesize(b_, 100)
            if k > 0:
                return "(" + "*".join([bs] * k) + ")"
            return "(1.0/(" + "*".join([bs] * (-k)) + "))"
        raise ValueError("unexpected power %s" % expr)

    def _print_Integer(self, expr):
        return "%d.0" % int(expr)

    def _print_Rational(self, expr):
        return "(%d.0/%d.0)" % (expr.p, expr.q)


def emit_function(signature, prelude, outs, init=""):
    """outs: list of (lvalue, expr). cse over all of them."""
    outs = [(nm, e) for nm, e in outs]
    nz = [(nm, e) for nm, e in outs if e != 0]
    exprs = [e for _, e in nz]
    reps, red = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations="basic")
    pr = CxxPrinter()
    lines = [signature + " {"] + ["  " + p for p in prelude]
    if init:
        lines.append("  " + init)
    for sym, e in reps:
        lines.append("  const double %s = %s;" % (sym, pr.doprint(e)))
    for (nm, _), e in zip(nz, red):
        lines.append("  %s = %s;" % (nm, pr.doprint(e)))
    lines.append("}")
    return lines, len(reps)


def simp(e):
    return sp.factor_terms(sp.expand(e))


# Pi depends on u1b - u1a and u2b - u2a only (rigid translations), so the elastic kernels are
# generated in q2, q3 := q(3) - q(0), q4 := q(4) - q(1), q5: in the absolute DOFs the expanded
# polynomials cancel terms ~ EA (u2/lo)^3 down to the force and Newton stalls at round-off
# (measured: cantilever k = 1, 32 elements, ||R|| ~ 5e-6 relative).
REL_PRELUDE = ["const double q2 = q(2), q3 = q(3) - q(0), q4 = q(4) - q(1), q5 = q(5);"]


def relative_pi(Pi):
    """Pi with q0 = q1 = 0 (q3, q4 then stand for the differences); invariance checked at a
    random rational state."""
    Pr = Pi.subs({q[0]: 0, q[1]: 0})
    rnd = random.Random(11)
    vals = {s: sp.Rational(rnd.randint(-20, 20), rnd.randint(1, 9)) for s in list(q)}
    vals.update({lo: sp.Rational(2, 7), L: sp.Rational(7, 5), n: 4, EA: 40, EI: sp.Rational(5, 3)})
    back = Pr.subs({q[3]: q[3] - q[0], q[4]: q[4] - q[1]}, simultaneous=True)
    assert sp.simplify((Pi - back).subs(vals)) == 0, "Pi not translation invariant"
    return Pr


def q_prelude(names=("q", "qd", "qdd")):
    out = []
    for nm in names:
        out += ["const double %s%d = %s(%d);" % (nm, k, nm, k) for k in range(6)]
    return out


def unused(e, names):
    fs = {str(s) for s in sp.sympify(e).free_symbols} if not isinstance(e, list) else \
        set().union(*[{str(s) for s in sp.sympify(x).free_symbols} for x in e])
    return ["(void)%s;" % nm for nm in names if nm not in fs]


GEN_MOTION = ["const double lo = m.lo, lo_dot = m.lo_dot, lo_ddot = m.lo_ddot, a = m.a, a_dot = m.a_dot;",
              "const double b = m.b, b_dot = m.b_dot, V = m.V, dV = m.dV, s_start = m.s_start;",
              "const double L = m.lo * m.count, n = m.count, i = m.index;"]
GEN_NAMES = ["lo", "lo_dot", "lo_ddot", "a", "a_dot", "b", "b_dot", "V", "dV", "s_start", "L", "n", "i"]
ST_MOTION = ["const double L = m.lo * m.count, V = m.V, dV = m.dV, n = m.count, i = m.index;"]
ST_NAMES = ["L", "V", "dV", "n", "i"]


def generate(kind, d, F, motion, mnames, elastic_only=False, relative=True):
    """All kernels of one element kind; elastic_only: only those that depend on Pi
    (elastic, tangent, strain, drive), for a second strain-energy variant; relative: the
    elastic kernels in the relative DOFs (REL_PRELUDE; off for the linear element, whose
    kernels are linear in q and keep their original form)."""
    fns = []
    nrep = 0
    pre_all = motion
    # inertia matrices
    outs = [("M(%d,%d)" % (r, c), simp(d["M"][r, c])) for r in range(6) for c in range(6)] \
        + [("C(%d,%d)" % (r, c), simp(d["C"][r, c])) for r in range(6) for c in range(6)] \
        + [("K(%d,%d)" % (r, c), simp(d["Kin"][r, c])) for r in range(6) for c in range(6)] \
        + [("f(%d)" % r, simp(d["feq"][r])) for r in range(6)]
    pre = pre_all + unused([e for _, e in outs], mnames)
    l_, k_ = ([], 0) if elastic_only else emit_function("inline void %s_inertia(const SlidingElementMotion& m, double rhoA, Mat6& M, Mat6& C, Mat6& K, Vec6& f)" % kind,
                           pre, outs, "M.setZero(); C.setZero(); K.setZero(); f.setZero();")
    fns += l_; nrep += k_
    # elastic force and tangent, in the relative DOFs (see relative_pi)
    Pr = relative_pi(d["Pi"]) if relative else d["Pi"]
    red, sg = ([3, 4, 2, 3, 4, 5], [-1, -1, 1, 1, 1, 1]) if relative else (list(range(6)), [1] * 6)
    rel_pre = REL_PRELUDE if relative else q_prelude(("q",))
    qrel = ["q%d" % k for k in (range(2, 6) if relative else range(6))]
    gr = {k: sp.diff(Pr, q[k]) for k in set(red)}
    grad = [sg[r] * gr[red[r]] for r in range(6)]
    hess = [[sg[r] * sg[c] * sp.diff(gr[red[r]], q[red[c]]) for c in range(6)] for r in range(6)]
    outs = [("f(%d)" % r, grad[r]) for r in range(6)]
    pre = pre_all + rel_pre + unused(grad, mnames + qrel)
    l_, k_ = emit_function("inline void %s_elastic(const SlidingElementMotion& m, double EA, double EI, const Vec6& q, Vec6& f)" % kind,
                           pre, outs, "f.setZero(); (void)EA; (void)EI;")
    fns += l_; nrep += k_
    outs = [("K(%d,%d)" % (r, c), hess[r][c]) for r in range(6) for c in range(6)]
    pre = pre_all + rel_pre + unused(sum(hess, []), mnames + qrel)
    l_, k_ = emit_function("inline void %s_tangent(const SlidingElementMotion& m, double EA, double EI, const Vec6& q, Mat6& K)" % kind,
                           pre, outs, "K.setZero(); (void)EA; (void)EI;")
    fns += l_; nrep += k_
    # gravity load
    outs = [("f(%d)" % r, simp(d["fg"][r])) for r in range(6)]
    pre = pre_all + unused([e for _, e in outs], mnames)
    l_, k_ = ([], 0) if elastic_only else emit_function("inline void %s_gravity_load(const SlidingElementMotion& m, double rhoA, double g1, double g2, Vec6& f)" % kind,
                           pre, outs, "f.setZero(); (void)g1; (void)g2;")
    fns += l_; nrep += k_
    # energies and drive force (scalars)
    for nm, e, args, qs in (("kinetic", d["T"], "double rhoA, const Vec6& q, const Vec6& qd", ("q", "qd")),
                            ("strain", d["Pi"], "double EA, double EI, const Vec6& q", ("q",)),
                            ("gravity_energy", d["G"], "double rhoA, double g1, double g2, const Vec6& q", ("q",)),
                            ("drive", F, "double rhoA, double EA, double EI, double g1, double g2, const Vec6& q, const Vec6& qd, const Vec6& qdd",
                             ("q", "qd", "qdd"))):
        if elastic_only and nm not in ("strain", "drive"):
            continue
        qn = ["%s%d" % (s, k) for s in qs for k in range(6)]
        allargs = [s.strip().split()[-1] for s in args.split(",") if "Vec6" not in s]
        pre = pre_all + q_prelude(qs) + unused(e, mnames + qn + allargs)
        if nm == "strain" and relative:
            e = relative_pi(e)
            pre = pre_all + REL_PRELUDE + unused(e, mnames + ["q%d" % k for k in range(2, 6)] + allargs)
        l_, k_ = emit_function("inline double %s_%s(const SlidingElementMotion& m, %s)" % (kind, nm, args),
                               pre, [("double r", e)], "")
        l_[-1:-1] = ["  return r;"]
        fns += l_; nrep += k_
    if "KG" in d and not elastic_only:
        outs = [("K(%d,%d)" % (r, c), simp(d["KG"][r, c])) for r in range(6) for c in range(6)]
        pre = pre_all + unused([e for _, e in outs], mnames)
        l_, k_ = emit_function("inline void %s_tension(const SlidingElementMotion& m, double rhoA, double g1, Mat6& K)" % kind,
                               pre, outs, "K.setZero();")
        fns += l_; nrep += k_
    return fns, nrep


def generated_path(kind):
    return INC / "generated" / ("sliding_%s_beam2d.hpp" % kind)


def generated_text(kind, fns, variants=False):
    head = ["#pragma once",
            "// GENERATED by tools/derive/sliding_ul_elements.py (sympy %s) -- do not edit." % sp.__version__,
            "// Kernels of the '%s' sliding-beam element (docs/derivations/sliding-ul.md):" % kind,
            "//   *_inertia: R_inertia = M qdd + C qd + K q - f  ((5.1.21)/(5.1.53): M = m, C = c_eq,",
            "//              K = k_m + dc2/dt, f = f2^T - df1/dt^T), all exact in the motion m;",
            "//   *_elastic / *_tangent: dPi/dq, d2Pi/dq2;  *_gravity_load: -dG/dq;",
            "//   *_kinetic, *_strain, *_gravity_energy: T_e, Pi_e, G_e;  *_drive: F_e = d/dt dL/dV - dL/dL."]
    if variants:
        head += ["//   %s_*: membrane strain pointwise, as printed in (3.1.64)/Appendix F (membrane-locks);" % kind,
                 "//   %s_avg_*: element-averaged membrane strain (effective strain (2.1.110)-(2.1.111))." % kind]
    head += ["#include <Eigen/Core>",
            "",
            "#include \"slidebeam/fem/element_contract.hpp\"",
            "",
            "namespace slidebeam {",
            "namespace sliding_gen {",
            "using Vec6 = Eigen::Matrix<double, 6, 1>;",
            "using Mat6 = Eigen::Matrix<double, 6, 6>;",
            "// clang-format off"]
    tail = ["// clang-format on", "}  // namespace sliding_gen", "}  // namespace slidebeam", ""]
    return "\n".join(head + fns + tail)


# ----------------------------------------------------------------------------------------------
def reference_values(kind, d, F, generic=True):
    """Exact values at a fixed rational state, printed for the C++ tests."""
    st = {L: sp.Rational(6, 5), V: sp.Rational(3, 10), dV: sp.Rational(-1, 4), n: 3, ii: 2,
          rhoA: sp.Rational(5, 2), EA: 120, EI: sp.Rational(7, 4), g1: sp.Rational(-1, 2), g2: sp.Rational(-9, 10)}
    qv = [sp.Rational(1, 50), sp.Rational(-3, 40), sp.Rational(1, 8), sp.Rational(-1, 60), sp.Rational(1, 20), sp.Rational(-1, 5)]
    qdv = [sp.Rational(1, 10), sp.Rational(-1, 5), sp.Rational(3, 10), sp.Rational(1, 20), sp.Rational(2, 5), sp.Rational(-1, 2)]
    qddv = [sp.Rational(-1, 2), sp.Rational(1, 3), sp.Rational(2, 1), sp.Rational(1, 4), sp.Rational(-3, 2), sp.Rational(1, 1)]
    for k in range(6):
        st[q[k]], st[qd[k]], st[qdd[k]] = qv[k], qdv[k], qddv[k]
    R = d["M"] * qdd + d["C"] * qd + d["Kin"] * q - d["feq"] + sp.Matrix([sp.diff(d["Pi"], q[k]) for k in range(6)]) - d["fg"]
    ms = motion_subs() if generic else {}
    ev = lambda e: sp.simplify(sp.sympify(e).subs(ms).subs(st))
    Rv = [ev(R[k]) for k in range(6)]
    vals = dict(R=Rv, T=ev(d["T"]), Pi=ev(d["Pi"]), G=ev(d["G"]), F=ev(F))
    print("  reference values (%s) at L=6/5, V=3/10, dV=-1/4, n=3, i=2, rhoA=5/2, EA=120, EI=7/4, g=(-1/2,-9/10):" % kind)
    for k in range(6):
        print("    R[%d] = %s = %.17g" % (k, Rv[k], float(Rv[k])))
    for nm in ("T", "Pi", "G", "F"):
        print("    %s = %s = %.17g" % (nm, vals[nm], float(vals[nm])))
    return vals


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--check", action="store_true", help="compare the regenerated headers with the committed ones (no write)")
    args = ap.parse_args()
    t_start = time.time()
    res = lambda d: d["M"] * qdd + d["C"] * qd + d["Kin"] * q - d["feq"] + sp.Matrix(
        [sp.diff(d["Pi"] + d["G"], q[k]) for k in range(6)])
    print("ul (variable-domain, 5.1.1):")
    ul = derive_ul()
    ula = averaged(ul)
    Ful = drive_force(ul["T"], ul["Pi"], ul["G"])
    Fula = drive_force(ula["T"], ula["Pi"], ula["G"])
    energy_identity_trajectory(res(ul).subs(motion_subs()), ul["T"], ul["Pi"], ul["G"], Ful, "ul")
    energy_identity_trajectory(res(ula).subs(motion_subs()), ula["T"], ula["Pi"], ula["G"], Fula, "ul averaged")
    print("stretched (constant-domain, 5.1.2):")
    st = derive_stretched()
    sta = averaged(st)
    energy_identity_trajectory(res(st), st["T"], st["Pi"], st["G"], st["F"], "stretched", qmap=True)
    energy_identity_trajectory(res(sta), sta["T"], sta["Pi"], sta["G"], sta["F"], "stretched averaged", qmap=True)
    check_stretched_equals_ul(ul, st)
    check_stretched_equals_ul(ula, sta)
    print("linear (section 6.1):")
    li = derive_linear()
    Fli = drive_force(li["T"], li["Pi"], li["G"])
    energy_identity_trajectory(res(li).subs(motion_subs()), li["T"], li["Pi"], li["G"], Fli, "linear")
    print("reference values:")
    reference_values("ul", ul, Ful)
    reference_values("ul averaged", ula, Fula)
    reference_values("stretched", st, st["F"], generic=False)
    reference_values("stretched averaged", sta, sta["F"], generic=False)
    reference_values("linear", li, Fli)
    t_derive = time.time() - t_start
    if not args.no_write:
        t0 = time.time()
        for kind, d, F, mo, mn, avg in (("ul", ul, Ful, GEN_MOTION, GEN_NAMES, (ula, Fula)),
                                        ("stretched", st, st["F"], ST_MOTION, ST_NAMES, (sta, sta["F"])),
                                        ("linear", li, Fli, GEN_MOTION, GEN_NAMES, None)):
            fns, nrep = generate(kind, d, F, mo, mn, relative=avg is not None)
            if avg is not None:
                fa, na = generate(kind + "_avg", avg[0], avg[1], mo, mn, elastic_only=True)
                fns, nrep = fns + fa, nrep + na
            p, txt = generated_path(kind), generated_text(kind, fns, variants=avg is not None)
            if args.check:
                if p.read_text() != txt:
                    sys.exit("%s differs from what this script generates: regenerate it" % p.relative_to(ROOT))
                print("  %s is up to date" % p.relative_to(ROOT))
                continue
            p.write_text(txt)
            print("  wrote %s: %d lines, %d bytes, %d cse temporaries" % (p.relative_to(ROOT), txt.count("\n"), len(txt), nrep))
        print("code generation: %.1f s" % (time.time() - t0))
    print("total script time: %.1f s" % (time.time() - t_start))


if __name__ == "__main__":
    main()

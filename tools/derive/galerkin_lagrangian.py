#!/usr/bin/env python3
"""Symbolic derivation of the Galerkin sliding-beam model from the fixed-domain
Lagrangian (4.1.16) of the dissertation (chapter 4).  Run:  python3 tools/derive/galerkin_lagrangian.py

What it does (each step prints its result; nonzero "difference" lines mean a mismatch):
 1. Nondimensionalizes (4.1.16) with (4.1.24) and expands it to 4th order in eta:
    L = int_0^1 [ l/2 (U1^2 + U2^2) - eta''^2 (1 + eta'^2/l^2) / (2 l^3) - Gr (1-S)(eta'^2/2 + eta'^4/(8 l^2)) ] dS
    U2 = eta_t + (v/l)(1-S) eta',   U1 = v (1 - eta'^2/(2 l^2)) - J,
    J(S) = int_0^S eta' (1 + eta'^2/(2 l^2)) B ds,  B = -v s eta''/l^2 + eta_t'/l - v eta'/l^2
    and prints the quadratic and quartic terms (the list the C++ model implements).
 2. Checks that the quadratic Lagrangian gives exactly l x the printed linear equation (4.1.25)
    (so (4.1.27)-(4.1.29) are Lagrange's equations divided by l) including the shortening term
    (4.1.22), which here comes out of the axial kinetic energy by itself.
 3. Derives the local cubic terms (strain energy, gravity) and compares them with (3.1.52)/(4.2.7),
    (4.2.14) and (4.3.5).
The nested (nonlocal) quartic terms are handled exactly in modal form (tensor integrals
A_kl(S) = int_0^S phi_k' phi_l', P_kl(S) = int_0^S s phi_k' phi_l''), see
docs/derivations/galerkin.md and include/slidebeam/modal/galerkin_sliding_beam.hpp.
"""
import sympy as sp

S, tau, eps = sp.symbols('S tau epsilon', real=True)
Gr = sp.Symbol('G_r')
l = sp.Function('l')(tau)
v = sp.Function('v')(tau)
eta = sp.Function('eta')(S, tau)
# symbols for the local fields (order counted by eps)
e1, e2, e3, e4, et, et1 = sp.symbols("eta1 eta2 eta3 eta4 etat etat1")  # eta', eta'', eta''', eta'''', eta_t, eta_t'
J2, J4 = sp.symbols('J2 J4')  # J = eps^2 J2 + eps^4 J4 (quadratic and quartic parts of the nested integral)
lv, vv = sp.symbols('l v', positive=True)

print("== 1. Expansion of the fixed-domain Lagrangian (4.1.16), nondimensional ==")
U2 = eps * et + (vv / lv) * (1 - S) * eps * e1
U1 = vv * (1 - eps**2 * e1**2 / (2 * lv**2)) - (eps**2 * J2 + eps**4 * J4)
dens = sp.Rational(1, 2) * lv * (U1**2 + U2**2) - eps**2 * e2**2 * (1 + eps**2 * e1**2 / lv**2) / (2 * lv**3) \
    - Gr * (1 - S) * (eps**2 * e1**2 / 2 + eps**4 * e1**4 / (8 * lv**2))
ser = sp.expand(sp.series(dens, eps, 0, 5).removeO())
L2 = sp.expand(ser.coeff(eps, 2))
L4 = sp.expand(ser.coeff(eps, 4))
print("quadratic density  :", sp.collect(L2, [J2], sp.factor))
print("quartic density    :", sp.collect(L4, [J2, J4], sp.factor))
print("   with J2(S) = int_0^S eta' B ds, J4(S) = int_0^S eta'^3 B/(2 l^2) ds")
# expected quartic list (what the C++ implements): Q1 + Q2 + Q3 + Q4 - P4 - gravity
Q_expected = vv**2 * e1**4 / (8 * lv**3) + vv / (2 * lv) * e1**2 * J2 + lv / 2 * J2**2 - lv * vv * J4 \
    - e2**2 * e1**2 / (2 * lv**5) - Gr * (1 - S) * e1**4 / (8 * lv**2)
print("difference quartic vs. implemented list:", sp.simplify(L4 - Q_expected))

print("\n== 2. Linear equation: Lagrange of the quadratic part vs. printed (4.1.25) ==")
# The nonlocal quadratic term -l v int_0^1 J2 dS = -l v int_0^1 (1-S) eta' B dS is local.
e_S = sp.diff(eta, S)
B = -v * S * sp.diff(eta, S, 2) / l**2 + sp.diff(eta, S, tau) / l - v * e_S / l**2
U2f = sp.diff(eta, tau) + v / l * (1 - S) * e_S
dens2 = l / 2 * U2f**2 + l / 2 * (-v**2 * e_S**2 / l**2) - l * v * (1 - S) * e_S * B - sp.diff(eta, S, 2)**2 / (2 * l**3)
EL = sp.euler_equations(dens2, [eta], [S, tau])[0].lhs  # dL/deta - d/dS(..) - d/dtau(..) + d2/dS2(..) ...
EL = -EL  # Lagrange form: d/dt dL/deta_t - ... = inertia + stiffness
EL = EL.subs(sp.Derivative(l, tau), v)
dv = sp.Symbol('vdot')
EL = EL.subs(sp.Derivative(v, tau), dv)
printed = (sp.diff(eta, tau, 2) + 2 * v * (1 - S) / l * sp.diff(eta, S, tau)
           + (v**2 * (1 - S)**2 / l**2 + dv * (1 - S) / l) * sp.diff(eta, S, 2)
           - (l * dv * S + (2 - 2 * S) * v**2) / l**2 * e_S + sp.diff(eta, S, 4) / l**4)
print("difference  EL/l - (4.1.25):", sp.simplify(sp.expand(EL / l - printed)))

print("\n== 3. Local cubic terms ==")
# strain energy quartic part -eta''^2 eta'^2 / (2 l^5): Euler-Lagrange (strong form), divided by l
P4 = -sp.diff(eta, S, 2)**2 * e_S**2 / (2 * l**5)
ELp = -sp.euler_equations(P4, [eta], [S, tau])[0].lhs / l
printed_elastic = (sp.diff(eta, S, 4) * e_S**2 + 4 * e_S * sp.diff(eta, S, 2) * sp.diff(eta, S, 3) + sp.diff(eta, S, 2)**3) / l**6
print("elastic: difference vs (3.1.52)/(4.2.7) [1/l^6 (eta'''' eta'^2 + 4 eta' eta'' eta''' + eta''^3)]:",
      sp.simplify(sp.expand(ELp - printed_elastic)))
printed_4214 = (3 * e_S * sp.diff(eta, S, 2) * sp.diff(eta, S, 3) + sp.diff(eta, S, 2)**3) / l**6
print("elastic: derived minus the local part printed in (4.2.14) [3 eta' eta'' eta''' + eta''^3]/l^6:",
      sp.factor(sp.simplify(sp.expand(ELp - printed_4214))),
      "  (the rest is moved into the integrals of (4.2.14)-(4.2.15) by (4.2.11))")
G4 = -Gr * (1 - S) * e_S**4 / (8 * l**2) - Gr * (1 - S) * e_S**2 / 2
ELg = -sp.euler_equations(G4, [eta], [S, tau])[0].lhs / l
printed_g = Gr / l * e_S - Gr / l * (1 - S) * sp.diff(eta, S, 2) + Gr / (2 * l**3) * e_S**3 - 3 * Gr / (2 * l**3) * (1 - S) * e_S**2 * sp.diff(eta, S, 2)
print("gravity: difference vs (4.3.4)+(4.3.5):", sp.simplify(sp.expand(ELg - printed_g)))
# local quartic kinetic terms Q1 and Q4 (Q4 = -l v int J4 = -(v/(2 l)) int (1-S) eta'^3 B)
Q14 = v**2 * e_S**4 / (8 * l**3) - v / (2 * l) * (1 - S) * e_S**3 * B
ELq = (-sp.euler_equations(Q14, [eta], [S, tau])[0].lhs / l).subs(sp.Derivative(l, tau), v).subs(sp.Derivative(v, tau), dv)
print("local kinetic cubic terms from Q1 + Q4 (the nonlocal Q2, Q3 add the integral terms):")
print("  ", sp.collect(sp.expand(ELq), [e_S**3, e_S**2 * sp.diff(eta, S, 2), e_S**2 * sp.diff(eta, S, tau)], sp.factor))

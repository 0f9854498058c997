#!/usr/bin/env python3
"""Symbolic derivation of the co-rotational beam inertia (slidebeam).

Run from the repository root:

    python tools/derive/corotational_inertia.py            # derive, self-check, regenerate header
    python tools/derive/corotational_inertia.py --check    # ... and print C++ check values
    python tools/derive/corotational_inertia.py --no-write # derive and self-check only

What it does (dissertation section 2.2.2, eqs. (2.2.8)-(2.2.41); kinematics of 2.1.2):

1. Kinematics.  Material point x~ in [0, lo], zeta = 2 x~/lo - 1, xi = (1+zeta)/2.
   R~ = [x~ + U~1, U~2], U~1 = u_bar*xi (2.1.36)-(2.1.38), U~2 = H2 . [0,0,th1,0,0,th2] (2.1.39),
   r = X1 + u1 + T(phi) R~ (2.2.8)-(2.2.9).  Because x~ + U~1 = (lo + u_bar) xi = lc xi, this is
   exactly   r = x1 + xi d + (N3 th1 + N6 th2) e2,   x1 = X1 + u1, d = lc e1,
   i.e. r = sum_k N_k(zeta) P_k(q) with constant shape functions N = [1, xi, N3, N6] and
   P = [x1, d, th1 e2, th2 e2] (checked symbolically below).
2. Kinetic co-energy (2.2.11) T* = 1/2 int rhoA r_dot.r_dot dx~ + 1/2 int rhoI psi_dot^2 dx~,
   psi = phi + dU~2/dx~ (section angle) = T*(q, q_dot) = 1/2 q_dot^T M(q) q_dot,
   evaluated with the exact Gram matrices int N_k N_l dx~.
3. Lagrange's equations: f = d/dt(dT*/dq_dot) - dT*/dq; M = df/dq_ddot, C = df/dq_dot,
   K = df/dq.  All q-derivatives use the chain rule through the primitives
   (u1, v1, d_x, d_y, lc, th1, th2) with d phi = e2.d(u21)/lc (2.1.86), d lc = e1.d(u21) (2.1.57),
   d th1 = d alpha - d phi, d th2 = d beta - d phi (2.1.53)-(2.1.72, without the 1/cos factors).
4. Frame invariance: f(rotated state) = R6 f(state) with R6 = blockdiag(T,1,T,1).  The code is
   therefore generated for the co-rotational frame (d = [lc, 0]) and rotated back in C++:
   f = R6 f_l, M = R6 M_l R6^T, C = R6 C_l R6^T, K = R6 K_l R6^T (R6 held fixed: exact).
5. Self checks: r decomposition == spec kinematics; reference mass == textbook consistent
   frame mass (+ textbook rotary inertia); Lagrange form == projection form
   f = int rhoA J^T r_ddot + rhoI grad(psi) psi_ddot (numeric, random large-rotation states);
   local (generated) == global (un-rotated) expressions for f, M, C (numeric).
6. Code generation: cse + a C++ printer with integer powers expanded into products (so the
   code runs with Eigen::AutoDiffScalar), written between the GENERATED markers of
   include/slidebeam/elements/corotational_beam2d_inertia.hpp.
"""
import argparse
import math
import pathlib
import random
import sys
import time

import sympy as sp
from sympy.printing.c import C99CodePrinter

ROOT = pathlib.Path(__file__).resolve().parents[2]
HEADER = ROOT / "include" / "slidebeam" / "elements" / "corotational_beam2d_inertia.hpp"
BEGIN = "// <<< BEGIN GENERATED: tools/derive/corotational_inertia.py -- do not edit by hand >>>"
END = "// <<< END GENERATED >>>"

# ----------------------------------------------------------------------------------------------
# symbols
lo, rhoA, rhoI, L = sp.symbols("lo rhoA rhoI L", positive=True)
iL = sp.Symbol("iL", positive=True)  # 1/lc in the generated code
U1, V1, DX, DY, TH1, TH2, z = sp.symbols("U1 V1 DX DY TH1 TH2 zeta", real=True)
qd = sp.symbols("qd0:6", real=True)
qdd = sp.symbols("qdd0:6", real=True)
qdv, qddv = sp.Matrix(qd), sp.Matrix(qdd)


def E(i):
    return sp.Matrix([1 if k == i else 0 for k in range(6)])


# q = [u1, v1, alpha, u2, v2, beta];  d = x21 + u21
dDX, dDY = E(3) - E(0), E(4) - E(1)
dL = (DX * dDX + DY * dDY) / L                 # (2.1.57): d lc = e1 . d u21
dPHI = (DX * dDY - DY * dDX) / L**2           # (2.1.86): d phi = e2 . d u21 / lc = Z^T du / lc
PRIMS = {U1: E(0), V1: E(1), DX: dDX, DY: dDY, L: dL, TH1: E(2) - dPHI, TH2: E(5) - dPHI}


def Dq(e):
    """Gradient (6x1) of an expression in the primitives w.r.t. q (qd, qdd held fixed)."""
    out = sp.zeros(6, 1)
    for p, dp in PRIMS.items():
        de = sp.diff(e, p)
        if de != 0:
            out += de * dp
    return out


def ddt(e):
    """Total time derivative of an expression in (primitives, qd)."""
    r = (Dq(e).T * qdv)[0]
    for k in range(6):
        r += sp.diff(e, qd[k]) * qdd[k]
    return r


def rate(e):
    return (Dq(e).T * qdv)[0]


# ----------------------------------------------------------------------------------------------
# kinematics (2.1.36)-(2.1.39), (2.2.8)-(2.2.9)
xi = (1 + z) / 2
N3 = lo / 8 * (z**3 - z**2 - z + 1)            # H2 entry for th1 (2.1.39)
N6 = lo / 8 * (z**3 + z**2 - z - 1)            # H2 entry for th2 (2.1.39)
dN3 = sp.expand(sp.diff(N3, z) * 2 / lo)       # d/dx~ (2.1.51)
dN6 = sp.expand(sp.diff(N6, z) * 2 / lo)
e1 = sp.Matrix([DX, DY]) / L
e2 = sp.Matrix([-DY, DX]) / L
NK = [sp.Integer(1), xi, N3, N6]
PK = [sp.Matrix([U1, V1]), sp.Matrix([DX, DY]), TH1 * e2, TH2 * e2]


def integrate_x(expr):
    return sp.integrate(sp.expand(expr * lo / 2), (z, -1, 1))  # dx~ = lo/2 dzeta


def check_decomposition():
    c, s = DX / L, DY / L
    ubar = L - lo                               # (2.1.43); (2.1.44) is the same number
    xt = lo * xi
    Rt = sp.Matrix([xt + ubar * xi, N3 * TH1 + N6 * TH2])
    T = sp.Matrix([[c, -s], [s, c]])
    r_spec = sp.Matrix([U1, V1]) + T * Rt
    r_dec = sum((NK[k] * PK[k] for k in range(4)), sp.zeros(2, 1))
    assert sp.simplify(r_spec - r_dec) == sp.zeros(2, 1), "r decomposition failed"


def derive():
    """Return (f, M, C, Kfun) for the general (un-rotated) state; K is built lazily."""
    m = [[integrate_x(NK[i] * NK[j]) for j in range(4)] for i in range(4)]
    W = [sp.Integer(1), dN3, dN6]               # psi = phi + N3' th1 + N6' th2
    n = [[integrate_x(W[i] * W[j]) for j in range(3)] for i in range(3)]
    Pd = [sp.Matrix([rate(Pk[c]) for c in range(2)]) for Pk in PK]
    Om = [rate_phi(), rate(TH1), rate(TH2)]
    T = sp.Rational(1, 2) * rhoA * sum(m[i][j] * (Pd[i].T * Pd[j])[0] for i in range(4) for j in range(4))
    T += sp.Rational(1, 2) * rhoI * sum(n[i][j] * Om[i] * Om[j] for i in range(3) for j in range(3))
    dTdqd = [sp.diff(T, qd[k]) for k in range(6)]
    dTdq = Dq(T)
    f = sp.Matrix([ddt(dTdqd[k]) - dTdq[k] for k in range(6)])   # Lagrange's equations
    M = f.jacobian(qddv)
    C = f.jacobian(qdv)
    return T, f, M, C


def rate_phi():
    return (dPHI.T * qdv)[0]


def textbook_local_mass():
    """Textbook planar frame consistent mass + consistent rotary inertia (Przemieniecki)."""
    l = lo
    Mt = rhoA * l / 420 * sp.Matrix([
        [140, 0, 0, 70, 0, 0],
        [0, 156, 22 * l, 0, 54, -13 * l],
        [0, 22 * l, 4 * l**2, 0, 13 * l, -3 * l**2],
        [70, 0, 0, 140, 0, 0],
        [0, 54, 13 * l, 0, 156, -22 * l],
        [0, -13 * l, -3 * l**2, 0, -22 * l, 4 * l**2]])
    Mr = rhoI / (30 * l) * sp.Matrix([
        [0, 0, 0, 0, 0, 0],
        [0, 36, 3 * l, 0, -36, 3 * l],
        [0, 3 * l, 4 * l**2, 0, -3 * l, -l**2],
        [0, 0, 0, 0, 0, 0],
        [0, -36, -3 * l, 0, 36, -3 * l],
        [0, 3 * l, -l**2, 0, -3 * l, 4 * l**2]])
    return Mt + Mr


LOCAL = {DY: 0, DX: L}


def to_local(e):
    e = sp.expand(e.subs(LOCAL))
    e = e.replace(lambda x: x.is_Pow and x.base == L and x.exp.is_Integer and x.exp < 0,
                  lambda x: iL ** (-x.exp))
    return e


# ----------------------------------------------------------------------------------------------
# numeric helpers (plain python floats)
def rot6(phi):
    c, s = math.cos(phi), math.sin(phi)
    R = sp.zeros(6, 6)
    R[0, 0], R[0, 1], R[1, 0], R[1, 1] = c, -s, s, c
    R[3, 3], R[3, 4], R[4, 3], R[4, 4] = c, -s, s, c
    R[2, 2] = R[5, 5] = 1
    return R


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def state_prims(x21, q):
    dx, dy = x21[0] + q[3] - q[0], x21[1] + q[4] - q[1]
    lc = math.hypot(dx, dy)
    phi = math.atan2(dy, dx)
    phio = math.atan2(x21[1], x21[0])
    th1 = wrap(q[2] + phio - phi)             # (2.1.53)-(2.1.55), branch free
    th2 = wrap(q[5] + phio - phi)
    return dx, dy, lc, phi, th1, th2


def projection_force(x21, lo_v, rA, rI, q, qdv_, qddv_):
    """Independent form f = int rhoA J^T r_ddot + rhoI grad(psi) psi_ddot, straight from the
    spec kinematics r = X1 + u1 + T(phi) R~ with atan2 angles and the (2.1.44) extension."""
    qs = sp.symbols("q0:6", real=True)
    dx = x21[0] + qs[3] - qs[0]
    dy = x21[1] + qs[4] - qs[1]
    lc = sp.sqrt(dx**2 + dy**2)
    phi = sp.atan2(dy, dx)
    phio = math.atan2(x21[1], x21[0])
    # th = atan2(e1 x a, e1 . a) equals angle + phio - phi up to a locally constant 2 pi k
    _, _, _, phi_v, th1_v, th2_v = state_prims(x21, q)
    k1 = round((q[2] + phio - phi_v - th1_v) / (2 * math.pi))
    k2 = round((q[5] + phio - phi_v - th2_v) / (2 * math.pi))
    th1 = qs[2] + phio - phi - 2 * sp.pi * k1
    th2 = qs[5] + phio - phi - 2 * sp.pi * k2
    ub = (lc**2 - lo_v**2) / (lc + lo_v)       # (2.1.44)
    n3 = N3.subs(lo, lo_v)
    n6 = N6.subs(lo, lo_v)
    xt = lo_v * xi
    Rt = sp.Matrix([xt + ub * xi, n3 * th1 + n6 * th2])
    T = sp.Matrix([[sp.cos(phi), -sp.sin(phi)], [sp.sin(phi), sp.cos(phi)]])
    r = sp.Matrix([qs[0], qs[1]]) + T * Rt
    psi = phi + sp.diff(n3 * th1 + n6 * th2, z) * 2 / lo_v
    J = r.jacobian(qs)
    gpsi = sp.Matrix([psi]).jacobian(qs)
    numq = {qs[k]: q[k] for k in range(6)}
    a = sp.Matrix(qddv_)
    v = sp.Matrix(qdv_)
    rdd = J * a + (J * v).jacobian(qs) * v
    psidd = (gpsi * a + (gpsi * v).jacobian(qs) * v)[0]
    integrand = rA * J.T * rdd + rI * gpsi.T * psidd
    integrand = integrand.subs(numq).evalf()
    # Gauss-Legendre 5 points: exact for the degree-6 (rhoA) / degree-4 (rhoI) integrands
    xg, wg = [], []
    for root, w in zip(*leggauss5()):
        xg.append(root)
        wg.append(w)
    out = sp.zeros(6, 1)
    for zg, w in zip(xg, wg):
        out += integrand.subs(z, zg) * w * lo_v / 2
    return [float(x) for x in out]


def leggauss5():
    p = sp.legendre_poly(5, sp.Symbol("t"))
    roots = sorted(float(r) for r in sp.real_roots(p))
    t = sp.Symbol("t")
    dp = sp.diff(p, t)
    ws = [2.0 / ((1 - r * r) * float(dp.subs(t, r)) ** 2) for r in roots]
    return roots, ws


def random_state(rng, x21):
    lo_v = math.hypot(*x21)
    q = [rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-10, 10), 0, 0, rng.uniform(-10, 10)]
    # put node 2 at a random rotation with a small stretch so that the state is physical
    phi = rng.uniform(-math.pi, math.pi)
    lc = lo_v * (1 + rng.uniform(-0.05, 0.05))
    q[3] = q[0] + lc * math.cos(phi) - x21[0]
    q[4] = q[1] + lc * math.sin(phi) - x21[1]
    qd_ = [rng.uniform(-2, 2) for _ in range(6)]
    qdd_ = [rng.uniform(-5, 5) for _ in range(6)]
    return q, qd_, qdd_


# ----------------------------------------------------------------------------------------------
class CxxPrinter(C99CodePrinter):
    """Integer powers -> products, every number printed as a double literal."""

    def _print_Pow(self, expr):
        b, e = expr.base, expr.exp
        if e.is_Integer:
            n = int(e)
            bs = self.parenthesize(b, 100)
            if n > 0:
                return "*".join([bs] * n)
            return "(1.0/(" + "*".join([bs] * (-n)) + "))"
        if e == sp.Rational(1, 2):
            return "sqrt(%s)" % self._print(b)
        raise ValueError("unexpected power %s" % expr)

    def _print_Integer(self, expr):
        return "%d.0" % int(expr)

    def _print_Rational(self, expr):
        return "(%d.0/%d.0)" % (expr.p, expr.q)


def generate_cpp(f_l, M_l, C_l, K_l):
    outs = ([("f(%d)" % i, f_l[i]) for i in range(6)]
            + [("M(%d,%d)" % (i, j), M_l[i, j]) for i in range(6) for j in range(6)]
            + [("C(%d,%d)" % (i, j), C_l[i, j]) for i in range(6) for j in range(6)]
            + [("K(%d,%d)" % (i, j), K_l[i, j]) for i in range(6) for j in range(6)])
    nonzero = [(n, e) for n, e in outs if e != 0]
    reps, red = sp.cse([e for _, e in nonzero], symbols=sp.numbered_symbols("t"), optimizations="basic")
    pr = CxxPrinter()
    dbl = {lo, rhoA, rhoI}
    lines = []
    lines.append("// Generated by tools/derive/corotational_inertia.py (sympy %s): exact Lagrange inertia of" % sp.__version__)
    lines.append("// the co-rotational element in its co-rotational frame (d = [lc, 0]); see the script header.")
    lines.append("// Inputs: L = lc, iL = 1/lc, th1, th2 (local nodal rotations), qd, qdd (rates in the")
    lines.append("// co-rotational frame), lo, rhoA, rhoI.  Outputs f, M = df/dqdd, C = df/dqd, K = df/dq.")
    lines.append("template <class Scalar>")
    lines.append("inline void corotational_inertia_local(const Scalar& L, const Scalar& iL, const Scalar& TH1,")
    lines.append("                                      const Scalar& TH2, const Eigen::Matrix<Scalar, 6, 1>& qd,")
    lines.append("                                      const Eigen::Matrix<Scalar, 6, 1>& qdd, const double lo,")
    lines.append("                                      const double rhoA, const double rhoI,")
    lines.append("                                      Eigen::Matrix<Scalar, 6, 1>& f, Eigen::Matrix<Scalar, 6, 6>& M,")
    lines.append("                                      Eigen::Matrix<Scalar, 6, 6>& C, Eigen::Matrix<Scalar, 6, 6>& K) {")
    for k in range(6):
        lines.append("  const Scalar& qd%d = qd(%d);" % (k, k))
        lines.append("  const Scalar& qdd%d = qdd(%d);" % (k, k))
    lines.append("  (void)L; (void)iL; (void)TH1; (void)TH2; (void)rhoI;")
    for k in range(6):
        lines.append("  (void)qd%d; (void)qdd%d;" % (k, k))
    def emit(decl, name, e):
        # Long sums are accumulated term by term: keeps AutoDiffScalar expression templates
        # shallow (compile time / memory) and changes nothing numerically that matters.
        terms = list(e.args) if e.is_Add and len(e.args) > 2 else [e]
        out = ["  %s%s = %s;" % (decl, name, pr.doprint(terms[0]))]
        for t in terms[1:]:
            if t.could_extract_minus_sign():
                out.append("  %s -= %s;" % (name, pr.doprint(-t)))
            else:
                out.append("  %s += %s;" % (name, pr.doprint(t)))
        if len(terms) > 1 and decl:
            out[0] = out[0].replace("const ", "", 1)
        return out

    nops = 0
    for sym, e in reps:
        nops += sp.count_ops(e)
        if e.free_symbols <= dbl:
            dbl.add(sym)
            lines += emit("const double ", str(sym), e)
        else:
            lines += emit("const Scalar ", str(sym), e)
    lines.append("  f.setZero(); M.setZero(); C.setZero(); K.setZero();")
    for (name, _), e in zip(nonzero, red):
        nops += sp.count_ops(e)
        lines += emit("", name, e)
    lines.append("}")
    return "\n".join(lines) + "\n", len(reps), nops


def write_header(code):
    text = HEADER.read_text()
    i, j = text.find(BEGIN), text.find(END)
    if i < 0 or j < 0 or j < i:
        sys.exit("GENERATED markers not found in %s" % HEADER)
    text = text[: i + len(BEGIN)] + "\n" + code + text[j:]
    HEADER.write_text(text)


# ----------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true", help="print C++ check values")
    ap.add_argument("--no-write", action="store_true", help="do not rewrite the header")
    args = ap.parse_args()
    t0 = time.time()
    log = lambda msg: print("[%6.1fs] %s" % (time.time() - t0, msg), file=sys.stderr)

    check_decomposition()
    log("r = X1+u1+T(phi)R~ == sum N_k P_k  (symbolic)  OK")

    T, f, M, C = derive()
    log("Lagrange equations derived")

    # reference configuration: exact mass == textbook consistent mass (+ rotary)
    Mref = sp.simplify(M.subs(LOCAL).subs({L: lo, TH1: 0, TH2: 0}))
    assert sp.simplify(Mref - textbook_local_mass()) == sp.zeros(6, 6)
    log("M(q=0) == textbook consistent frame mass + rotary inertia  (symbolic)  OK")

    # T* is quadratic in qd: T* = 1/2 qd^T M qd
    assert sp.expand(T - (qdv.T * M * qdv)[0] / 2) == 0
    log("T* == 1/2 qd^T M qd  (symbolic)  OK")

    K = sp.zeros(6, 6)
    for i in range(6):
        K[i, :] = Dq(f[i]).T
    log("K = df/dq derived")

    f_l = f.applyfunc(to_local)
    M_l = M.applyfunc(to_local)
    C_l = C.applyfunc(to_local)
    K_l = K.applyfunc(to_local)
    log("rotated to the co-rotational frame")

    # numeric checks
    args_g = [DX, DY, L, TH1, TH2, lo, rhoA, rhoI] + list(qd) + list(qdd)
    args_l = [L, iL, TH1, TH2, lo, rhoA, rhoI] + list(qd) + list(qdd)
    def lamb(a, mat):
        fn = sp.lambdify(a, list(mat), "math")
        return lambda *x: sp.Matrix(mat.rows, mat.cols, fn(*x))

    fg, Mg, Cg = lamb(args_g, f), lamb(args_g, M), lamb(args_g, C)
    fl, Ml, Cl, Kl = lamb(args_l, f_l), lamb(args_l, M_l), lamb(args_l, C_l), lamb(args_l, K_l)

    def eval_local(x21, rA, rI, q, qd_, qdd_):
        lo_v = math.hypot(*x21)
        dx, dy, lc, phi, th1, th2 = state_prims(x21, q)
        R = rot6(phi)
        qdl = list(R.T * sp.Matrix(qd_))
        qddl = list(R.T * sp.Matrix(qdd_))
        a = [lc, 1 / lc, th1, th2, lo_v, rA, rI] + [float(v) for v in qdl] + [float(v) for v in qddl]
        fo = R * sp.Matrix(fl(*a))
        Mo = R * sp.Matrix(Ml(*a)) * R.T
        Co = R * sp.Matrix(Cl(*a)) * R.T
        Ko = R * sp.Matrix(Kl(*a)) * R.T
        return fo, Mo, Co, Ko

    rng = random.Random(20240611)
    worst = 0.0
    for trial in range(3):
        x21 = [rng.uniform(-2, 2), rng.uniform(-2, 2)]
        rA, rI = rng.uniform(0.5, 2), rng.uniform(0.0, 0.2)
        q, qd_, qdd_ = random_state(rng, x21)
        lo_v = math.hypot(*x21)
        dx, dy, lc, phi, th1, th2 = state_prims(x21, q)
        a = [dx, dy, lc, th1, th2, lo_v, rA, rI] + qd_ + qdd_
        f_glob = sp.Matrix(fg(*a))
        fo, Mo, Co, Ko = eval_local(x21, rA, rI, q, qd_, qdd_)
        f_proj = sp.Matrix(projection_force(x21, lo_v, rA, rI, q, qd_, qdd_))
        scale = max(1.0, max(abs(float(v)) for v in f_glob))
        e1_ = max(abs(float(v)) for v in (f_glob - f_proj)) / scale
        e2_ = max(abs(float(v)) for v in (f_glob - fo)) / scale
        e3_ = max(abs(float(v)) for v in (sp.Matrix(Mg(*a)) - Mo)) / scale
        e4_ = max(abs(float(v)) for v in (sp.Matrix(Cg(*a)) - Co)) / scale
        worst = max(worst, e1_, e2_, e3_, e4_)
        log("state %d: |f_lagrange - f_projection| = %.2e, |global - local| f %.2e M %.2e C %.2e"
            % (trial, e1_, e2_, e3_, e4_))
    assert worst < 1e-9, worst
    log("numeric checks OK")

    if not args.no_write:
        code, nrep, nops = generate_cpp(f_l, M_l, C_l, K_l)
        write_header(code)
        log("wrote %s (%d temporaries, %d operations)" % (HEADER.relative_to(ROOT), nrep, nops))

    if args.check:
        states = [
            dict(x21=[1.3, 0.4], rA=1.7, rI=0.05,
                 q=[0.11, -0.07, 7.9, -0.21, 0.93, -9.6],
                 qd=[0.5, -1.2, 2.5, 0.8, 1.9, -3.1], qdd=[-2.0, 4.0, 1.5, 3.5, -1.0, 6.0]),
            dict(x21=[-0.8, 1.1], rA=2.3, rI=0.0,
                 q=[-0.3, 0.2, -4.4, 0.25, -0.6, 3.3],
                 qd=[-1.0, 0.3, -1.7, 0.6, -0.4, 2.2], qdd=[0.7, -0.2, -3.0, 1.1, 2.4, -0.5]),
        ]
        print("// check values printed by `python tools/derive/corotational_inertia.py --check`")
        for k, s in enumerate(states):
            fo, Mo, Co, Ko = eval_local(s["x21"], s["rA"], s["rI"], s["q"], s["qd"], s["qdd"])
            lo_v = math.hypot(*s["x21"])
            dx, dy, lc, phi, th1, th2 = state_prims(s["x21"], s["q"])
            fgl = sp.Matrix(fg(dx, dy, lc, th1, th2, lo_v, s["rA"], s["rI"], *s["qd"], *s["qdd"]))
            fmt = lambda vals: ", ".join("%.17g" % float(v) for v in vals)
            print("// state %d" % k)
            print("x21 = {%s}; rhoA = %r; rhoI = %r;" % (fmt(s["x21"]), s["rA"], s["rI"]))
            print("q = {%s};" % fmt(s["q"]))
            print("qd = {%s};" % fmt(s["qd"]))
            print("qdd = {%s};" % fmt(s["qdd"]))
            print("force = {%s};  // un-rotated sympy expression" % fmt(fgl))
            print("M = {%s};" % fmt(Mo))
            print("C = {%s};" % fmt(Co))
            print("K = {%s};" % fmt(Ko))
    log("done")


if __name__ == "__main__":
    main()

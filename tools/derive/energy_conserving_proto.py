#!/usr/bin/env python3
"""Prototype of the energy-consistent (discrete-gradient) integrator for the planar
co-rotational beam of slidebeam (docs/derivations/energy-conserving.md).  numpy only.

Element: DOFs q = [u1, v1, alpha, u2, v2, beta] (2.1.60); chord w = x21 + u21 (2.1.42);
local y = (u_bar, theta1, theta2) (2.1.44), (2.1.53); CESM energy (2.1.49), (2.1.75);
CGSM effective strain (2.1.111).  Same definitions as
include/slidebeam/elements/corotational_beam2d.hpp.

Usage:
  python3 tools/derive/energy_conserving_proto.py identity          # discrete-gradient identity on random states
  python3 tools/derive/energy_conserving_proto.py consistency       # f_bar -> f as q1 -> q0, K_bar vs finite differences
  python3 tools/derive/energy_conserving_proto.py cantilever [...]  # free large-rotation cantilever, EC vs trapezoidal
  python3 tools/derive/energy_conserving_proto.py linear            # small-amplitude period vs Euler-Bernoulli
  python3 tools/derive/energy_conserving_proto.py spectral          # linear amplification of the ED variant (rho_inf)
  python3 tools/derive/energy_conserving_proto.py cxxcheck FILE     # compare V, f, K with the C++ kernel output FILE
"""
import math
import sys

import numpy as np

TWO_PI = 2.0 * math.pi


def perp(a):
    """J a: rotation by +90 degrees."""
    return np.array([-a[1], a[0]])


def wrap(x):
    return x if abs(x) <= math.pi else math.remainder(x, TWO_PI)


def atan_ratio(c, d):
    """psi = atan2(c, d) / c and its partial derivatives (psi_c, psi_d).
    Smooth through c = 0 (d > 0): psi = A(x)/d, A(x) = atan(x)/x, x = c/d."""
    if d > 0.0 and abs(c) < 1e-2 * d:
        x = c / d
        x2 = x * x
        A = 1 + x2 * (-1 / 3 + x2 * (1 / 5 + x2 * (-1 / 7 + x2 * (1 / 9 + x2 * (-1 / 11)))))
        Ap = x * (-2 / 3 + x2 * (4 / 5 + x2 * (-6 / 7 + x2 * (8 / 9 + x2 * (-10 / 11)))))
        return A / d, Ap / (d * d), -(A + x * Ap) / (d * d)
    r2 = c * c + d * d
    psi = math.atan2(c, d) / c
    return psi, (d / r2 - psi) / c, -1.0 / r2


class CCBeam:
    """Co-rotational planar Euler-Bernoulli beam, CESM or CGSM, lumped mass."""

    H = np.array([[4.0, -1.0], [-1.0, 4.0]])

    def __init__(self, X1, X2, EA, EI, rhoA=0.0, measure="cesm"):
        self.x21 = np.asarray(X2, float) - np.asarray(X1, float)
        self.lo = float(np.linalg.norm(self.x21))
        self.phi0 = math.atan2(self.x21[1], self.x21[0])
        self.EA, self.EI, self.rhoA = EA, EI, rhoA
        self.measure = measure
        lo = self.lo
        self.Db = EI / lo * np.array([[4.0, 2.0], [2.0, 4.0]])  # (2.1.75) bending
        self.Dm = np.zeros((3, 3))  # material local stiffness (2.1.75)
        self.Dm[0, 0] = EA / lo
        self.Dm[1:, 1:] = self.Db
        m, J = 0.5 * rhoA * lo, rhoA * lo ** 3 / 78.0  # corotational_beam2d.hpp lumped masses
        self.mdiag = np.array([m, m, J, m, m, J])

    # ---- kinematics -------------------------------------------------------------------
    def chord(self, q):
        return self.x21 + q[3:5] - q[0:2]

    def local(self, q):
        u21 = q[3:5] - q[0:2]
        w = self.x21 + u21
        lc = math.hypot(w[0], w[1])
        ub = float((2 * self.x21 + u21) @ u21) / (lc + self.lo)  # (2.1.44)
        phi = math.atan2(w[1], w[0])
        th1 = wrap(q[2] + self.phi0 - phi)  # (2.1.53)-(2.1.55)
        th2 = wrap(q[5] + self.phi0 - phi)
        return np.array([ub, th1, th2]), w, lc

    def B(self, q):
        """Exact d(u_bar, th1, th2)/dq (2.1.71)."""
        _, w, lc = self.local(q)
        r = w / lc
        gp = perp(w) / lc ** 2  # d phi / d w
        B = np.zeros((3, 6))
        B[0, 0:2], B[0, 3:5] = -r, r
        for i in (1, 2):
            B[i, 0:2], B[i, 3:5] = gp, -gp
        B[1, 2] = B[2, 5] = 1.0
        return B

    # ---- local energy -----------------------------------------------------------------
    def eps_gl(self, y):
        e = y[0] / self.lo
        th = y[1:]
        return e + 0.5 * e * e + th @ self.H @ th / 60.0  # (2.1.111)

    def V_local(self, y):
        th = y[1:]
        Ub = 0.5 * th @ self.Db @ th
        if self.measure == "cesm":
            return 0.5 * self.EA * y[0] ** 2 / self.lo + Ub
        return 0.5 * self.EA * self.lo * self.eps_gl(y) ** 2 + Ub

    def g_local(self, y):
        """dV/dy and d2V/dy2."""
        th = y[1:]
        if self.measure == "cesm":
            g = np.concatenate([[self.EA * y[0] / self.lo], self.Db @ th])
            return g, self.Dm.copy()
        lo, EA = self.lo, self.EA
        e = y[0] / lo
        h = self.H @ th / 30.0
        eps = self.eps_gl(y)
        de = np.concatenate([[(1 + e) / lo], h])  # d eps / dy (2.1.112)
        g = EA * lo * eps * de
        g[1:] += self.Db @ th
        d2 = np.zeros((3, 3))
        d2[0, 0] = 1 / lo ** 2
        d2[1:, 1:] = self.H / 30.0
        D = EA * lo * (np.outer(de, de) + eps * d2)
        D[1:, 1:] += self.Db
        return g, D

    def energy(self, q):
        return self.V_local(self.local(q)[0])

    def force(self, q):
        y, _, _ = self.local(q)
        return self.B(q).T @ self.g_local(y)[0]

    def tangent(self, q):  # by central differences of force (checking only)
        K = np.zeros((6, 6))
        for j in range(6):
            dq = np.zeros(6)
            dq[j] = 1e-6
            K[:, j] = (self.force(q + dq) - self.force(q - dq)) / 2e-6
        return K

    # ---- discrete gradient (DERIVATION.md section 2) ------------------------------------
    def dstress(self, y0, y1, kappa=0.0):
        """Discrete local stress g_bar with Delta V = g_bar . (y1 - y0) exactly, plus the
        kappa D_m (y1 - y0) dissipation; and d g_bar / d y1."""
        th0, th1 = y0[1:], y1[1:]
        tb = 0.5 * (th0 + th1)
        if self.measure == "cesm":
            g = self.Dm @ (0.5 * (y0 + y1))
            Dg = 0.5 * self.Dm.copy()
        else:
            lo, EA = self.lo, self.EA
            e0, e1 = y0[0] / lo, y1[0] / lo
            eb = 0.5 * (e0 + e1)
            epsb = 0.5 * (self.eps_gl(y0) + self.eps_gl(y1))  # average of eps, not eps(average)
            hb = self.H @ tb / 30.0
            P = EA * epsb
            g = np.concatenate([[P * (1 + eb)], P * lo * hb + self.Db @ tb])
            deps1 = 0.5 * np.concatenate([[(1 + e1) / lo], self.H @ th1 / 30.0])  # d epsb/dy1
            Dg = np.zeros((3, 3))
            Dg[0] = EA * (1 + eb) * deps1
            Dg[0, 0] += P * 0.5 / lo
            Dg[1:] = EA * lo * np.outer(hb, deps1)
            Dg[1:, 1:] += (P * lo * self.H / 30.0 + self.Db) * 0.5
        if kappa:
            g = g + kappa * (self.Dm @ (y1 - y0))
            Dg = Dg + kappa * self.Dm
        return g, Dg

    def dgrad_geometry(self, q0, q1):
        """r_bar, G_phi (exact secant derivatives of lc and phi) and d/dw1 of both."""
        w0, w1 = self.chord(q0), self.chord(q1)
        wm = 0.5 * (w0 + w1)
        l0, l1 = np.linalg.norm(w0), np.linalg.norm(w1)
        lb = 0.5 * (l0 + l1)
        rb = wm / lb
        c = w0[0] * w1[1] - w0[1] * w1[0]
        d = w0 @ w1
        psi, psi_c, psi_d = atan_ratio(c, d)
        Jwm = perp(wm)
        Gp = psi * Jwm
        dr = (np.eye(2) - np.outer(wm, w1) / (lb * l1)) / (2 * lb)
        Jm = np.array([[0.0, -1.0], [1.0, 0.0]])
        dG = 0.5 * psi * Jm + np.outer(Jwm, psi_c * perp(w0) + psi_d * w0)
        return rb, Gp, dr, dG, math.atan2(c, d)

    def step_local(self, q0, q1):
        """y0 and the continuation y1 = y0 + exact increments: theta_i1 = theta_i0 +
        d(rotation_i) - d(phi), d(phi) in (-pi, pi), no 2 pi wrap between q0 and q1 (the
        wrapped local_state(q1) is the same whenever |theta| < pi; a Newton iterate that
        turns a node by 2 pi relative to its chord now costs strain energy instead of
        being an equivalent root)."""
        y0, _, _ = self.local(q0)
        y1, _, _ = self.local(q1)
        dphi = self.dgrad_geometry(q0, q1)[4]
        y1[1] = y0[1] + (q1[2] - q0[2]) - dphi
        y1[2] = y0[2] + (q1[5] - q0[5]) - dphi
        return y0, y1

    def fbar(self, q0, q1, kappa=0.0, jac=False):
        y0, y1 = self.step_local(q0, q1)
        rb, Gp, dr, dG, dphi = self.dgrad_geometry(q0, q1)
        g, Dg = self.dstress(y0, y1, kappa)
        gm = g[1] + g[2]
        F = g[0] * rb - gm * Gp  # force on node 2 translations
        f = np.array([-F[0], -F[1], g[1], F[0], F[1], g[2]])
        if not jac:
            return f
        Bb = np.zeros((3, 6))
        Bb[0, 0:2], Bb[0, 3:5] = -rb, rb
        for i in (1, 2):
            Bb[i, 0:2], Bb[i, 3:5] = Gp, -Gp
        Bb[1, 2] = Bb[2, 5] = 1.0
        K = Bb.T @ Dg @ self.B(q1)
        Kw = g[0] * dr - gm * dG
        K[3:5, 3:5] += Kw
        K[3:5, 0:2] -= Kw
        K[0:2, 3:5] -= Kw
        K[0:2, 0:2] += Kw
        return f, K

    def fbar_gonzalez(self, q0, q1):
        """Gonzalez (1996) discrete gradient of V in the reduced coordinates
        z = (w / lo, alpha, beta) (translation-invariant; for comparison only)."""
        def zof(q):
            return np.concatenate([self.chord(q) / self.lo, [q[2], q[5]]])

        def grad_z(q):
            f = self.force(q)
            return np.concatenate([f[3:5] * self.lo, [f[2], f[5]]])

        qm = 0.5 * (q0 + q1)
        z0, z1 = zof(q0), zof(q1)
        dz = z1 - z0
        gz = grad_z(qm)
        n2 = dz @ dz
        if n2 > 0:
            gz = gz + (self.energy(q1) - self.energy(q0) - gz @ dz) / n2 * dz
        F = gz[0:2] / self.lo
        return np.array([-F[0], -F[1], gz[2], F[0], F[1], gz[3]])


# ------------------------------------------------------------------------------------------
def random_state(rng, beam, rot=6.0, local=0.6, strain=0.05):
    """Random element state: rigid rotation up to +-rot, translation, local rotations up
    to +-local, axial strain up to +-strain."""
    U = lambda: rng.uniform(-1, 1)
    rigid = rot * U()
    R = np.array([[math.cos(rigid), -math.sin(rigid)], [math.sin(rigid), math.cos(rigid)]])
    t = np.array([3 * U(), 3 * U()])
    d = R @ (beam.x21 * (1 + strain * U()))
    return np.array([t[0], t[1], rigid + local * U(), t[0] + d[0] - beam.x21[0], t[1] + d[1] - beam.x21[1],
                     rigid + local * U()])


def test_identity(n=5000):
    rng = np.random.default_rng(1)
    print("# discrete-gradient identity dq.f_bar = V1 - V0 on random large-rotation state pairs")
    print("# relative error |dq.f_bar - dV| / (|dq| |f_bar| + |V0| + |V1|)")
    for measure in ("cesm", "cgsm"):
        beam = CCBeam([0.3, -0.2], [1.9, 0.7], EA=2.1e5 * 3.0, EI=2.1e5 * 0.7, measure=measure)
        for label, step in (("independent states", None), ("steps |dq| ~ 0.3", 0.3), ("steps |dq| ~ 1e-4", 1e-4)):
            worst = worst_g = 0.0
            for _ in range(n):
                q0 = random_state(rng, beam)
                if step is None:
                    q1 = random_state(rng, beam)
                    # a time step never turns a chord by ~pi (psi = dphi/sin dphi there)
                    dphi = beam.dgrad_geometry(q0, q1)[4]
                    if abs(dphi) > 2.5:
                        continue
                    # and the nodal rotations reach q1 continuously with the chord:
                    # Delta alpha - Delta phi = the (small) change of the local rotation
                    k = round((q1[2] - q0[2] - dphi) / TWO_PI)
                    q1[2] -= k * TWO_PI
                    q1[5] -= k * TWO_PI
                else:
                    q1 = q0 + step * rng.uniform(-1, 1, 6) * np.array([beam.lo, beam.lo, 1, beam.lo, beam.lo, 1])
                V0, V1 = beam.energy(q0), beam.energy(q1)
                f = beam.fbar(q0, q1)
                dq = q1 - q0
                scale = np.linalg.norm(dq) * np.linalg.norm(f) + abs(V0) + abs(V1)
                worst = max(worst, abs(dq @ f - (V1 - V0)) / scale)
                fg = beam.fbar_gonzalez(q0, q1)
                worst_g = max(worst_g, abs(dq @ fg - (V1 - V0)) / (np.linalg.norm(dq) * np.linalg.norm(fg) + abs(V0) + abs(V1)))
            print(f"{measure}  {label:22s} secant-chain DG max rel err {worst:.2e}   Gonzalez-reduced DG {worst_g:.2e}")


def test_consistency():
    rng = np.random.default_rng(2)
    print("# consistency: |f_bar(q0, q0 + s dq) - f((q0+q1)/2)| / |f| -> O(s^2); K_bar vs FD")
    for measure in ("cesm", "cgsm"):
        beam = CCBeam([0.0, 0.0], [1.0, 0.4], EA=1e4, EI=1.0, measure=measure)
        q0 = random_state(rng, beam, strain=0.01)
        d = rng.uniform(-1, 1, 6)
        for s in (1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-9, 0.0):
            q1 = q0 + s * d
            fb = beam.fbar(q0, q1)
            fm = beam.force(0.5 * (q0 + q1))
            f0 = beam.force(q0)
            print(f"{measure} s={s:7.0e}  |fbar-f(qm)|/|f| = {np.linalg.norm(fb - fm) / np.linalg.norm(f0):.3e}"
                  f"   |fbar-f(q0)|/|f| = {np.linalg.norm(fb - f0) / np.linalg.norm(f0):.3e}")
        worst = 0.0
        for _ in range(200):
            q0 = random_state(rng, beam)
            q1 = q0 + 0.3 * rng.uniform(-1, 1, 6)
            for kappa in (0.0, 0.25):
                f, K = beam.fbar(q0, q1, kappa, jac=True)
                Kfd = np.zeros((6, 6))
                for j in range(6):
                    e = np.zeros(6)
                    e[j] = 1e-6
                    Kfd[:, j] = (beam.fbar(q0, q1 + e, kappa) - beam.fbar(q0, q1 - e, kappa)) / 2e-6
                worst = max(worst, np.abs(K - Kfd).max() / np.abs(K).max())
        print(f"{measure} K_bar = d f_bar / d q1 vs central differences: max rel err {worst:.1e}")
        # linear limit: K_bar(q, q) = K(q)/2
        q0 = random_state(rng, beam)
        _, K = beam.fbar(q0, q0, jac=True)
        print(f"{measure} |K_bar(q,q) - K(q)/2| / |K| = {np.abs(K - 0.5 * beam.tangent(q0)).max() / np.abs(K).max():.1e}")


# ------------------------------------------------------------------------------------------
class Cantilever:
    """n CC elements on [0, L] along x, clamped at x = 0, lumped mass; free DOFs 3..3n+2."""

    def __init__(self, n=8, L=1.0, EA=1e4, EI=1.0, rhoA=1.0, measure="cesm", tip_spring=0.0):
        self.n, self.L = n, L
        self.els = [CCBeam([i * L / n, 0.0], [(i + 1) * L / n, 0.0], EA, EI, rhoA, measure) for i in range(n)]
        self.ndof = 3 * n  # nodes 1..n
        self.M = np.zeros(self.ndof)
        for i, e in enumerate(self.els):
            for k in range(6):
                g = 3 * i + k - 3
                if g >= 0:
                    self.M[g] += e.mdiag[k]

    def dofs(self, i):
        return [3 * i + k - 3 for k in range(6)]

    def gather(self, u, i):
        q = np.zeros(6)
        for k, g in enumerate(self.dofs(i)):
            if g >= 0:
                q[k] = u[g]
        return q

    def strain_energy(self, u):
        return sum(e.energy(self.gather(u, i)) for i, e in enumerate(self.els))

    def energy(self, u, v):
        return 0.5 * v @ (self.M * v) + self.strain_energy(u)

    def force_tangent(self, u):
        f = np.zeros(self.ndof)
        K = np.zeros((self.ndof, self.ndof))
        for i, e in enumerate(self.els):
            q = self.gather(u, i)
            fe = e.force(q)
            Ke = exact_tangent(e, q)
            self.scatter(i, fe, Ke, f, K)
        return f, K

    def dforce(self, u0, u1, kappa=0.0):
        f = np.zeros(self.ndof)
        K = np.zeros((self.ndof, self.ndof))
        diss = 0.0
        for i, e in enumerate(self.els):
            q0, q1 = self.gather(u0, i), self.gather(u1, i)
            fe, Ke = e.fbar(q0, q1, kappa, jac=True)
            self.scatter(i, fe, Ke, f, K)
            if kappa:
                y0, y1 = e.step_local(q0, q1)
                dy = y1 - y0
                diss += kappa * dy @ e.Dm @ dy
        return f, K, diss

    def scatter(self, i, fe, Ke, f, K):
        d = self.dofs(i)
        for a in range(6):
            if d[a] < 0:
                continue
            f[d[a]] += fe[a]
            for b in range(6):
                if d[b] >= 0:
                    K[d[a], d[b]] += Ke[a, b]

    def static_moment(self, theta_tip, steps=20):
        """Static equilibrium under the tip moment EI theta_tip / L (load control, full
        Newton): the FE counterpart of the arc, released at t = 0."""
        u = self.arc(theta_tip)  # very close already: Newton from the arc
        EI = self.els[0].EI
        F = np.zeros(self.ndof)
        F[-1] = EI * theta_tip / self.L
        for it in range(50):
            f, K = self.force_tangent(u)
            du = np.linalg.solve(K, F - f)
            u += du
            if np.linalg.norm(du) < 1e-14 * np.linalg.norm(u):
                break
        return u

    def arc(self, theta_tip):
        """Initial displacement: the inextensible circular arc of tip rotation theta_tip
        (the pure-moment solution of the continuum)."""
        u = np.zeros(self.ndof)
        k = theta_tip / self.L
        for i in range(1, self.n + 1):
            s = i * self.L / self.n
            x = math.sin(k * s) / k if k else s
            y = (1 - math.cos(k * s)) / k if k else 0.0
            u[3 * i - 3: 3 * i] = [x - s, y, k * s]
        return u


def exact_tangent(e, q):
    """Exact element tangent K = B^T D B + geometric terms (corotational_beam2d.hpp)."""
    y, w, lc = e.local(q)
    g, D = e.g_local(y)
    B = e.B(q)
    r = np.array([-w[0], -w[1], 0, w[0], w[1], 0]) / lc
    z = np.array([w[1], -w[0], 0, -w[1], w[0], 0]) / lc
    return B.T @ D @ B + g[0] / lc * np.outer(z, z) + (g[1] + g[2]) / lc ** 2 * (np.outer(r, z) + np.outer(z, r))


def step_ec(sys_, u0, v0, h, xi=0.0, tol=1e-12, maxit=30, jac="exact"):
    """One energy-consistent step: Du = h[(1/2 - xi) v0 + (1/2 + xi) v1],
    M (v1 - v0)/h + f_bar_kappa(u0, u1) = 0, kappa = xi.  Newton on u1."""
    a = 0.5 + xi
    M = sys_.M
    u1 = u0.copy()  # last-state predictor (fewer iterations than u0 + h v0, measured)
    f0 = None
    for it in range(1, maxit + 1):
        v1 = ((u1 - u0) / h - (0.5 - xi) * v0) / a
        f, K, diss = sys_.dforce(u0, u1, xi)
        R = M * (v1 - v0) / h + f
        if f0 is None:
            f0 = max(np.linalg.norm(R), np.linalg.norm(f), 1e-300)
        if jac == "midpoint":  # symmetric approximation: K((u0+u1)/2)/2
            K = 0.5 * sys_.force_tangent(0.5 * (u0 + u1))[1]
        J = np.diag(M / (a * h * h)) + K
        du = np.linalg.solve(J, -R)
        u1 = u1 + du
        if np.linalg.norm(du) <= tol * max(1.0, np.linalg.norm(u1)) and it > 1:
            break
    else:
        raise RuntimeError(f"EC Newton did not converge in {maxit} iterations")
    v1 = ((u1 - u0) / h - (0.5 - xi) * v0) / a
    f, K, diss = sys_.dforce(u0, u1, xi)
    R = M * (v1 - v0) / h + f
    return u1, v1, it, np.linalg.norm(R), diss + xi * (v1 - v0) @ (M * (v1 - v0))


def step_ec_cut(sys_, u0, v0, h, xi=0.0, jac="exact", cuts=6):
    """step_ec with step halving on Newton failure (the C++ integrator's max_cutbacks):
    returns the state after h, total iterations, the substep count and the dissipation."""
    try:
        u1, v1, it, res, diss = step_ec(sys_, u0, v0, h, xi=xi, jac=jac)
        return u1, v1, it, 1, diss
    except RuntimeError:
        if cuts == 0:
            raise
    ua, va, ia, na, da = step_ec_cut(sys_, u0, v0, 0.5 * h, xi, jac, cuts - 1)
    ub, vb, ib, nb, db = step_ec_cut(sys_, ua, va, 0.5 * h, xi, jac, cuts - 1)
    return ub, vb, ia + ib, na + nb, da + db


def step_trap(sys_, u0, v0, a0, h, tol=1e-12, maxit=30):
    """Newmark average acceleration (beta = 1/4, gamma = 1/2), the code's default."""
    M = sys_.M
    u1 = u0.copy()
    for it in range(1, maxit + 1):
        a1 = 4 * (u1 - u0 - h * v0) / h ** 2 - a0
        f, K = sys_.force_tangent(u1)
        R = M * a1 + f
        du = np.linalg.solve(np.diag(4 * M / h ** 2) + K, -R)
        u1 = u1 + du
        if np.linalg.norm(du) <= tol * max(1.0, np.linalg.norm(u1)) and it > 1:
            break
        if not np.all(np.isfinite(u1)):
            return None
    a1 = 4 * (u1 - u0 - h * v0) / h ** 2 - a0
    v1 = v0 + 0.5 * h * (a0 + a1)
    return u1, v1, a1, it


def run_cantilever(n=8, theta=2.0, h=0.01, T=200.0, measure="cesm", EA=1e4, xi=0.0, every=None, jac="exact",
                   init="arc", trap=1):
    cs = Cantilever(n=n, EA=EA, measure=measure)
    u = cs.arc(theta) if init == "arc" else cs.static_moment(theta)
    v = np.zeros(cs.ndof)
    E0 = cs.energy(u, v)
    steps = int(round(T / h))
    every = every or max(1, steps // 20)
    print(f"# {measure} n={n} theta_tip={theta} rad EA/EI={EA} dt={h} steps={steps} xi={xi} jac={jac}; E0={E0:.15g}")
    # energy-consistent
    worst_step = 0.0
    its = []
    Ediss = 0.0
    subs = 0
    ue, ve = u.copy(), v.copy()
    E_prev = E0
    print("# EC:   t        E/E0-1 (+diss)   max|step balance|/E0   tip rot    iters")
    for k in range(1, steps + 1):
        ue, ve, it, nsub, diss = step_ec_cut(cs, ue, ve, h, xi=xi, jac=jac)
        its.append(it)
        subs += nsub - 1
        E = cs.energy(ue, ve)
        Ediss += diss
        worst_step = max(worst_step, abs(E - E_prev + diss) / E0)
        E_prev = E
        if k % every == 0 or k == steps:
            print(f"EC {k * h:9.3f}  {(E + Ediss) / E0 - 1:+.3e}  {worst_step:.2e}  {ue[-1]:+.5f}  mean {np.mean(its):.2f} max {max(its)} extra substeps {subs}"
                  + (f"  E/E0 {E / E0:.6f}" if xi else ""))
    if xi or not trap:
        return
    # trapezoidal
    ut, vt = u.copy(), v.copy()
    f, _ = cs.force_tangent(ut)
    at = -f / cs.M
    print("# TR:   t        E/E0-1          tip rot   iters")
    for k in range(1, steps + 1):
        r = step_trap(cs, ut, vt, at, h)
        if r is None:
            print(f"TR {k * h:9.3f}  Newton failed / NaN: blow-up")
            break
        ut, vt, at, it = r
        E = cs.energy(ut, vt)
        if k % every == 0 or k == steps or abs(E / E0 - 1) > 1.0:
            print(f"TR {k * h:9.3f}  {E / E0 - 1:+.3e}  {ut[-1]:+.5f}  {it}")
        if abs(E / E0 - 1) > 1.0:
            print(f"TR energy doubled at t = {k * h:.3f}: blow-up")
            break


def run_linear(n=16, amp=1e-6, h=None, periods=20, measure="cesm"):
    """Small free vibration from the first FE mode; period from zero crossings."""
    cs = Cantilever(n=n, measure=measure)
    _, K = cs.force_tangent(np.zeros(cs.ndof))
    import scipy.linalg
    w2, X = scipy.linalg.eigh(K, np.diag(cs.M))
    w_fe = math.sqrt(w2[0])
    w_eb = 1.875104068711961 ** 2  # beta1^2 sqrt(EI/(rho A L^4)), L = EI = rhoA = 1
    Tp = 2 * math.pi / w_fe
    h = h or Tp / 40
    phi = X[:, 0] / X[-2, 0]
    u = amp * phi
    v = np.zeros(cs.ndof)
    steps = int(round(periods * Tp / h))
    ts, ys = [0.0], [u[-2]]
    for k in range(1, steps + 1):
        u, v, it, res, _ = step_ec(cs, u, v, h)
        ts.append(k * h)
        ys.append(u[-2])
    cr = [ts[i - 1] + (ts[i] - ts[i - 1]) * ys[i - 1] / (ys[i - 1] - ys[i]) for i in range(1, len(ys)) if ys[i - 1] > 0 >= ys[i]]
    Tm = (cr[-1] - cr[0]) / (len(cr) - 1)
    Om = w_fe * h
    # midpoint/trapezoidal period elongation: tan(w h / 2) = w_alg h / 2
    T_alg = 2 * math.pi / (2 / h * math.atan(Om / 2))
    print(f"n={n} h={h:.5f} FE omega1={w_fe:.9f} EB omega1={w_eb:.9f} (rel {w_fe / w_eb - 1:+.2e})")
    print(f"measured period {Tm:.9f}  midpoint-theory period {T_alg:.9f} (rel {Tm / T_alg - 1:+.2e})  FE period {Tp:.9f}")


def spectral():
    """Amplification matrix of the ED variant for u'' + w^2 u = 0 (M = 1, K = w^2)."""
    print("# spectral radius rho(Omega = w h) of the xi-scheme; rho_inf = (1 - 2 xi)/(1 + 2 xi)")
    for xi in (0.0, 1 / 18, 1 / 6, 0.5):
        row = []
        for Om in (0.01, 0.1, 1.0, 10.0, 100.0, 1e4):
            # unknowns (u1, hv1): a = 1/2 + xi
            a = 0.5 + xi
            A = np.array([[1.0, -a], [Om * Om * (0.5 + xi), 1.0]])
            Bm = np.array([[1.0, 0.5 - xi], [-Om * Om * (0.5 - xi), 1.0]])
            G = np.linalg.solve(A, Bm)
            row.append(max(abs(np.linalg.eigvals(G))))
        print(f"xi={xi:.4f} rho_inf(theory)={(1 - 2 * xi) / (1 + 2 * xi):.4f}  " + "  ".join(f"{r:.6f}" for r in row))


def cxxcheck(path):
    """Compare V, f, K of the C++ kernel (cxx_kernel_dump) with this prototype."""
    data = np.loadtxt(path)
    worst = {"cesm": [0, 0, 0], "cgsm": [0, 0, 0]}
    for row in data:
        meas = "cesm" if row[0] == 0 else "cgsm"
        beam = CCBeam([0.3, -0.2], [1.9, 0.7], EA=2.1e5 * 3.0, EI=2.1e5 * 0.7, measure=meas)
        q = row[1:7]
        V = row[7]
        f = row[8:14]
        K = row[14:50].reshape(6, 6)
        wv = abs(beam.energy(q) - V) / max(abs(V), 1e-300)
        wf = np.abs(beam.force(q) - f).max() / np.abs(f).max()
        wk = np.abs(exact_tangent(beam, q) - K).max() / np.abs(K).max()
        w = worst[meas]
        worst[meas] = [max(w[0], wv), max(w[1], wf), max(w[2], wk)]
        if len(row) > 50:  # discrete force of the C++ draft for (q, q1)
            q1 = row[50:56]
            fb = row[56:62]
            Kb = row[62:98].reshape(6, 6)
            fpb, Kpb = beam.fbar(q, q1, jac=True)
            worst[meas] += [np.abs(fpb - fb).max() / np.abs(fb).max(), np.abs(Kpb - Kb).max() / np.abs(Kb).max()]
    for m, w in worst.items():
        print(m, "max rel diff prototype vs C++: V %.1e  f %.1e  K %.1e" % tuple(w[:3]),
              ("  f_bar %.1e  K_bar %.1e" % tuple(w[3:5])) if len(w) > 3 else "")


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else "identity"
    args = sys.argv[2:]
    if cmd == "identity":
        test_identity()
    elif cmd == "consistency":
        test_consistency()
    elif cmd == "cantilever":
        kw = {}
        for a in args:
            k, v = a.split("=")
            kw[k] = v if k in ("measure", "jac", "init") else (int(v) if k in ("n", "every", "trap") else float(v))
        run_cantilever(**kw)
    elif cmd == "linear":
        run_linear()
    elif cmd == "spectral":
        spectral()
    elif cmd == "cxxcheck":
        cxxcheck(args[0])

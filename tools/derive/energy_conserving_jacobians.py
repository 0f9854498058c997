#!/usr/bin/env python3
"""Newton iterations per step of the EC step with the exact unsymmetric K_bar and two
symmetric approximations (K(u_mid)/2, sym(K_bar)), and two predictors (u0 + h v0, u0).
8 CESM elements, arc release theta_tip = 2 rad, EA = 1e4, dt = 0.02, 200 steps.
Run: python3 tools/derive/energy_conserving_jacobians.py (docs/derivations/energy-conserving.md)"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import energy_conserving_proto as proto  # noqa: E402


def run(pred, jac="exact", steps=200, h=0.02, maxit=40):
    cs = proto.Cantilever(n=8, EA=1e4)
    u = cs.arc(2.0)
    v = np.zeros(cs.ndof)
    M = cs.M
    its, asym = [], []
    for _ in range(steps):
        u1 = u + h * v if pred == "u0+h*v0" else u.copy()
        for it in range(1, maxit):
            v1 = 2 * (u1 - u) / h - v
            f, K, _ = cs.dforce(u, u1)
            asym.append(np.abs(K - K.T).max() / np.abs(K).max())
            R = M * (v1 - v) / h + f
            if jac == "K(u_mid)/2":
                K = 0.5 * cs.force_tangent(0.5 * (u + u1))[1]
            elif jac == "sym(K_bar)":
                K = 0.5 * (K + K.T)
            du = np.linalg.solve(np.diag(2 * M / h / h) + K, -R)
            u1 += du
            if np.linalg.norm(du) <= 1e-10 * max(1, np.linalg.norm(u1)):
                break
        its.append(it)
        v = 2 * (u1 - u) / h - v
        u = u1
    return np.mean(its), max(its), max(asym)


for pred in ("u0+h*v0", "u0"):
    for jac in ("exact", "K(u_mid)/2", "sym(K_bar)"):
        m, mx, a = run(pred, jac)
        print(f"predictor {pred:8s} jacobian {jac:11s}: iterations/step mean {m:5.2f} max {mx:2d} (39 = no convergence)"
              f"   max asymmetry |K-K^T|/|K| {a:.2f}")

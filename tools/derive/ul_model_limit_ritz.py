#!/usr/bin/env python3
"""Independent reference for tests/elements/sliding_ul_beam2d.test.cpp (docs/derivations/sliding-ul.md).

Run: python3 tools/derive/ul_model_limit_ritz.py   (numpy only, < 1 s)
"""
# Independent check of the converged averaged-UL limit: inextensible limit (eps_bar -> 0) of
# Pi = int EI/2 w''^2 (1 - 2 eps + w'^2) ds - P w(L), L = EI = 1, by a Ritz method with
# w = sum c_j s^(j+2) (Legendre-Gauss quadrature), Newton on the stationarity conditions.
# model=False: the exact inextensible energy int EI/2 theta'^2 = int EI/2 w''^2 / (1 - w'^2),
# which must reproduce the elastica (k = 1: v/L = 0.30172077, Mattiasson 1981) - a check of
# the method; for k = 2 the polynomial Ritz basis cannot follow it (w' -> 1) and it fails.
import numpy as np
from numpy.polynomial.legendre import leggauss
def solve(k, N=14, model=True):
    x, wq = leggauss(60); s = 0.5*(x+1); wq = 0.5*wq
    j = np.arange(N)
    P1 = (j+2)*s[:,None]**(j+1); P2 = (j+2)*(j+1)*s[:,None]**j
    c = np.zeros(N)
    for it in range(60):
        w1 = P1@c; w2 = P2@c
        if model: f, fp, fpp = 1+w1**2, 2*w1, 2.0   # factor and derivatives wrt w'
        else:
            f = 1/(1-w1**2); fp = 2*w1/(1-w1**2)**2; fpp = (2+6*w1**2)/(1-w1**2)**3
        # Pi = int 0.5 w2^2 f(w1) - k w(1)
        g = P2.T@(wq*w2*f) + P1.T@(wq*0.5*w2**2*fp) - k*np.ones(N)
        H = P2.T@((wq*f)[:,None]*P2) + P2.T@((wq*w2*fp)[:,None]*P1) + P1.T@((wq*w2*fp)[:,None]*P2) + P1.T@((wq*0.5*w2**2*fpp)[:,None]*P1)
        d = np.linalg.solve(H, -g); c += d
        if np.abs(d).max() < 1e-15: break
    return c.sum()
for k in (0.2844 * 0.4255**2 / (68.96e9 * 1.059e-11), 1.0, 2.0):
    ex = "   exact 1/(1-w'^2): v/L = %.9f" % solve(k, model=False) if k <= 1 else ""
    print("k = %.6g  model (1+w'^2): v/L = %.9f  (N=10: %.9f)%s" % (k, solve(k), solve(k, 10), ex))

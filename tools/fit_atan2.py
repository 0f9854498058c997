#!/usr/bin/env python3
"""Coefficients of include/slidebeam/base/fast_atan2.hpp.

atan(u) = u + u z g(z), z = u^2, on 0 <= u <= tan(pi/8): g is the Chebyshev
(near-minimax) fit of (atan(sqrt z) - sqrt z) / z^(3/2) on [0, tan^2(pi/8)], computed at
50 digits with mpmath.chebyfit and rounded to the nearest doubles. Prints the fit error
for 9..13 terms and the 11-term coefficients (highest degree first) the header uses.
"""
import mpmath as mp

mp.mp.dps = 50
zmax = mp.tan(mp.pi / 8) ** 2


def g(z):
    if z == 0:
        return mp.mpf(-1) / 3
    r = mp.sqrt(z)
    return (mp.atan(r) - r) / (r * z)


for terms in range(9, 14):
    _, err = mp.chebyfit(g, [0, zmax], terms, error=True)
    print(f"{terms} terms: |error of g| {mp.nstr(err, 3)}, relative error of atan(u) <= {mp.nstr(err * zmax, 3)}")
poly, _ = mp.chebyfit(g, [0, zmax], 11, error=True)
for c in poly:
    print(repr(float(c)))

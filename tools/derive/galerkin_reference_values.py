#!/usr/bin/env python3
"""Independent reference values for tests/modal/*.test.cpp, from the textbook mode formulas
(4.1.30)/(4.2.22) in mpmath at high precision.  Run: python3 tools/derive/galerkin_reference_values.py
(about one minute)."""
from mpmath import mp, mpf, cos, cosh, sin, sinh, findroot, pi, diff, quad

mp.dps = 50


def beta(sup, i):
    if sup == 'c':
        return findroot(lambda b: 1 + cos(b) * cosh(b), mpf('1.875') if i == 1 else (2 * i - 1) * pi / 2)
    return findroot(lambda b: cos(b) * cosh(b) - 1, mpf('4.73') if i == 1 else (2 * i + 1) * pi / 2)


def phi(sup, i, k, S):
    b = beta(sup, i)
    if sup == 'c':
        s = (cos(b) + cosh(b)) / (sin(b) + sinh(b))
        f = lambda x: cos(b * x) - cosh(b * x) - s * (sin(b * x) - sinh(b * x))
    else:
        s = (cos(b) - cosh(b)) / (sin(b) - sinh(b))
        f = lambda x: cosh(b * x) - cos(b * x) - s * (sinh(b * x) - sin(b * x))
    return diff(f, S, k)


print("support mode beta  [phi, phi', phi''', phi^(5)] at S = 0.7")
for sup in 'ck':
    for i in (1, 4, 10, 20):
        print(sup, i, mp.nstr(beta(sup, i), 20), [mp.nstr(phi(sup, i, k, mpf('0.7')), 20) for k in (0, 1, 3, 5)])

# nested tensor entries (cantilever, modes 1..3, 0-based indices as in the C++), 25 digits
mp.dps = 25
B = [beta('c', i) for i in (1, 2, 3)]


def d1(i, x):
    b = B[i]; s = (cos(b) + cosh(b)) / (sin(b) + sinh(b))
    return b * (-sin(b * x) - sinh(b * x) - s * (cos(b * x) - cosh(b * x)))


def d2(i, x):
    b = B[i]; s = (cos(b) + cosh(b)) / (sin(b) + sinh(b))
    return b * b * (-cos(b * x) - cosh(b * x) + s * (sin(b * x) + sinh(b * x)))


A = lambda k, l, S: quad(lambda s: d1(k, s) * d1(l, s), [0, S])
P = lambda k, l, S: quad(lambda s: s * d1(k, s) * d2(l, s), [0, S])
print("AA(0,1,2,1)", quad(lambda S: A(0, 1, S) * A(2, 1, S), [0, 0.5, 1]))
print("ppA(0,2,1,1)", quad(lambda S: d1(0, S) * d1(2, S) * A(1, 1, S), [0, 0.5, 1]))
print("PA(1,2,0,1)", quad(lambda S: P(1, 2, S) * A(0, 1, S), [0, 0.5, 1]))
print("PP(2,0,1,1)", quad(lambda S: P(2, 0, S) * P(1, 1, S), [0, 0.5, 1]))
print("wsd(0,1,2,2)", quad(lambda S: (1 - S) * S * d1(0, S) * d1(1, S) * d1(2, S) * d2(2, S), [0, 0.5, 1]))

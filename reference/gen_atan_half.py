#!/usr/bin/env python3
"""Coefficients of g(z) = atan(sqrt z)/sqrt z on [0, ZMAX] for radcol's far view-factor kernel
(src/viewfactor/lanes.rs, `half_angle_ratio`), and their check.

    pip install mpmath            # tested with mpmath 1.3.0
    python3 reference/gen_atan_half.py

The polynomial interpolates g at the DEGREE + 1 Chebyshev points of [0, ZMAX] (mp.dps = 50,
the Vandermonde system in z solved at that precision), its coefficients rounded to doubles.
The check is independent of the fit: at 20 000 doubles z in [0, ZMAX] (uniform, and z =
ZMAX·u^8 to cover small z), the Horner evaluation with every step an exactly rounded fused
multiply-add (as the kernel's lanes do) against atan(sqrt z)/sqrt z at 50 digits; the script
stops unless the worst error is below 1 ulp, and prints it (0.52 ulp for these constants).
ZMAX = 0.66^2: tan(theta/2) <= 0.66, theta <= 67 degrees.
"""
import random
import sys

import mpmath as mp

mp.mp.dps = 50
ZMAX = mp.mpf("0.4356")
DEGREE = 14


def g(z):
    if z == 0:
        return mp.mpf(1)
    s = mp.sqrt(z)
    return mp.atan(s) / s


def fit(n):
    xs = [mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
    zs = [(1 + x) / 2 * ZMAX for x in xs]
    a = mp.matrix([[z**j for j in range(n + 1)] for z in zs])
    b = mp.matrix([g(z) for z in zs])
    return [float(c) for c in mp.lu_solve(a, b)]


def fma(a, b, c):
    return float(mp.mpf(a) * mp.mpf(b) + mp.mpf(c))


def horner(c, z):
    r = c[-1]
    for cj in reversed(c[:-1]):
        r = fma(r, z, cj)
    return r


def main():
    c = fit(DEGREE)
    rng = random.Random(1)
    worst, where = 0.0, None
    for i in range(20000):
        u = rng.random()
        z = float(ZMAX) * (u if i % 2 else u**8)
        exact = g(mp.mpf(z))
        err = abs((mp.mpf(horner(c, z)) - exact) / exact) / mp.mpf(2) ** -52
        if err > worst:
            worst, where = float(err), z
    if worst >= 1.0:
        sys.exit(f"worst error {worst} ulp at z = {where!r}")
    print(f"// degree {DEGREE} on [0, {ZMAX}], worst {worst:.2f} ulp at z = {where!r}")
    print("const HALF_G: [f64; %d] = [" % (DEGREE + 1))
    for x in c:
        print(f"    {x!r},")
    print("];")


main()

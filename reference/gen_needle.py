#!/usr/bin/env python3
"""Generate reference/needle.tsv: H_{m,n,p}(x, y, z) on needle triangles (0,0), (a,0), (a,b)
with a up to 1e14 and b/a down to 1e-14, for radcol's tests, by a route independent of
radcol's (which uses edge decompositions, Lemma 4.2's recursion and Gauss rules in the
needle's frame; nothing here uses any of them):

    H_{m,n,p} = int_0^a xi^m  [ int_0^{b xi/a} eta^n / ((xi-x)^2 + (eta-y)^2 + z^2)^{p/2} deta ] dxi

The inner integral is elementary: with v = eta - y, c^2 = (xi-x)^2 + z^2,
eta^n = sum_k C(n,k) y^(n-k) v^k and the antiderivatives of v^k/(v^2+c^2)^{p/2} (k <= 4, written
out in inner() below, each checked by differentiation in the comment). The outer integral is
mpmath.quad (tanh-sinh) over breakpoints at 0, a, the foot f = clamp(x, 0, a) and f +- c0*8^k
(c0 = distance from P to the needle's axis), so that every piece is smooth on its own scale.

    pip install mpmath            # tested with mpmath 1.4.1
    python3 reference/gen_needle.py > reference/needle.tsv

Inputs are IEEE doubles (repr(), parsed back to the same double) handed to mpmath exactly:
the values are those of the exact binary inputs. Each value is computed at mp.dps = 70 and
again at mp.dps = 100 (the closed-form inner integral cancels for points far from the strip,
by up to ~20 digits at z = 1 and more at z = 1e-6: at 52 and 78 digits the two disagreed by
4e-27 there; the higher precision bounds that); the script stops unless they agree to 1e-30
relative, and the header records the worst disagreement. Values are printed
to 35 significant digits. (Several seconds per value: the family is kept small. With
arguments SHARD NSHARDS only every NSHARDS-th case from SHARD is computed, rows without the
header, for a parallel run whose shards are concatenated under the header of a full run's
format; reference/needle.tsv was made so, the header's numbers being the worst over shards.) The
inner closed form is checked at the start against mpmath.quad of the inner integrand on a few
cases (stop beyond 1e-40).

Family (the needles where radcol's closed forms cancelled): (a, b) = (1e4, 1), (1e4, 1e-4),
(1e10, 1), (1e14, 1), (1e14, 100); points by the small-angle tip (0,0), beside the needle's
middle and beyond its wide end at z = 1, one by the tip at z = 1e-6; H_{0,0,4}, H_{1,0,4}, H_{0,1,4}, H_{1,1,4},
H_{2,0,4}, H_{0,0,2}; the issue's case a = 1e12, b = 1, P = (0.5, -2, 1); and two tall
needles (a < b, the small angle at (a, b)).
"""
import sys
import mpmath
from mpmath import mp, mpf, atan, log, binomial

KERNELS = [(0, 0, 4), (1, 0, 4), (0, 1, 4), (1, 1, 4), (2, 0, 4), (0, 0, 2)]
DPS = (70, 100)


def prim(k, p, v, c):
    """Antiderivative of v^k / (v^2 + c^2)^(p/2) (c > 0)."""
    D = v * v + c * c
    c2 = c * c
    at = atan(v / c)
    if p == 4:
        # derivatives checked: each d/dv equals v^k / D^2 (D = v^2 + c^2)
        if k == 0:
            return v / (2 * c2 * D) + at / (2 * c2 * c)
        if k == 1:
            return -1 / (2 * D)
        if k == 2:
            return -v / (2 * D) + at / (2 * c)
        if k == 3:
            return c2 / (2 * D) + log(D) / 2
        if k == 4:
            return v + c2 * v / (2 * D) - 3 * c * at / 2
    if p == 2:
        if k == 0:
            return at / c
        if k == 1:
            return log(D) / 2
        if k == 2:
            return v - c * at
    raise ValueError((k, p))


def inner(n, p, xi, a, b, x, y, z):
    """int_0^{b xi/a} eta^n / ((xi-x)^2 + (eta-y)^2 + z^2)^{p/2} deta, in closed form."""
    c = mp.sqrt((xi - x) ** 2 + z * z)
    top = b * xi / a
    v1, v2 = -y, top - y
    s = mpf(0)
    for k in range(n + 1):
        s += binomial(n, k) * y ** (n - k) * (prim(k, p, v2, c) - prim(k, p, v1, c))
    return s


def breakpoints(a, b, x, y, z):
    f = min(max(x, mpf(0)), a)
    # distance from P to the needle's axis near f
    w = b * f / a
    dw = max(-y, y - w, mpf(0))
    c0 = mp.sqrt(dw * dw + z * z + (x - f) ** 2)
    if c0 == 0:
        c0 = a / 2 ** 20
    pts = {mpf(0), a, f}
    d = c0
    while d < 2 * a:
        for q in (f - d, f + d):
            if 0 < q < a:
                pts.add(q)
        d *= 8
    # where the inner range meets the peak (eta = y on the hypotenuse)
    if 0 < a * y / b < a:
        pts.add(a * y / b)
    return sorted(pts)


def h(m, n, p, a, b, x, y, z):
    a, b, x, y, z = (mpf(t) for t in (a, b, x, y, z))
    pts = breakpoints(a, b, x, y, z)
    return mpmath.quad(lambda xi: xi ** m * inner(n, p, xi, a, b, x, y, z), pts)


def check_inner():
    mp.dps = 50
    worst = 0
    for (n, p, xi, a, b, x, y, z) in [(0, 4, 3, 10, 1, 0.5, -2, 1), (3, 4, 7, 10, 2, 4, 1, 0.25),
                                      (4, 4, 2, 5, 5, 1, 0.2, 0.5), (2, 2, 3, 10, 1, 0.5, 2, 1),
                                      (1, 2, 9, 10, 3, -1, 0.5, 0.1)]:
        xi, a, b, x, y, z = (mpf(t) for t in (xi, a, b, x, y, z))
        got = inner(n, p, xi, a, b, x, y, z)
        want = mpmath.quad(lambda e: e ** n / ((xi - x) ** 2 + (e - y) ** 2 + z * z) ** (p // 2),
                           [0, min(max(y, 0), b * xi / a), b * xi / a])
        worst = max(worst, abs(got / want - 1))
    if worst > 1e-40:
        sys.exit(f"inner closed form disagrees with mpmath.quad: {worst}")
    return worst


def cases():
    out = [(1e12, 1.0, 0.5, -2.0, 1.0)]  # the factor-1e8 case
    for (a, b) in [(1e4, 1.0), (1e4, 1e-4), (1e10, 1.0), (1e14, 1.0), (1e14, 100.0)]:
        for (x, y) in [(0.5, -2.0), (4.0, 2.0), (a / 2, -1.0), (a + 1.0, b / 2), (1e-3, 1e-9)]:
            out.append((a, b, x, y, 1.0))
        out.append((a, b, 0.5, -2.0, 1e-6))
    # tall needles: the small angle at (a, b)
    for b in [1e8, 1e14]:
        out.append((1.0, b, 3.0, b - 0.5, 1.0))
    return out


def main():
    # optional sharding for a parallel run: gen_needle.py SHARD NSHARDS (rows of shard SHARD
    # only, no header); without arguments, everything with the header
    shard = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) == 3 else None
    ci = check_inner()
    rows = []
    worst = 0
    for ci_, (a, b, x, y, z) in enumerate(cases()):
        if shard and ci_ % shard[1] != shard[0]:
            continue
        for (m, n, p) in KERNELS:
            mp.dps = DPS[0]
            v1 = h(m, n, p, a, b, x, y, z)
            mp.dps = DPS[1]
            v2 = h(m, n, p, a, b, x, y, z)
            d = abs(v1 / v2 - 1)
            if d > 1e-30:
                sys.exit(f"precisions disagree at {(m, n, p, a, b, x, y, z)}: {d}")
            worst = max(worst, d)
            rows.append((m, n, p, a, b, x, y, z, mpmath.nstr(v2, 35, min_fixed=1, max_fixed=0)))
        print(f"{a} {b} {x} {y} {z}", file=sys.stderr, flush=True)
    if shard:
        print(f"# shard {shard[0]}/{shard[1]}: worst {float(worst):.1e} inner {float(ci):.1e}")
        for r in rows:
            print("\t".join([str(r[0]), str(r[1]), str(r[2])] + [repr(t) for t in r[3:8]] + [r[8]]))
        return
    print("# Reference values of H_{m,n,p}(x, y, z) on needle triangles (0,0), (a,0), (a,b).")
    print(f"# Generated by reference/gen_needle.py with mpmath {mpmath.__version__}: outer "
          "mpmath.quad (tanh-sinh, breakpoints")
    print("# graded about the foot of P) of the inner integral in closed form, on the exact "
          f"binary inputs, at mp.dps={DPS[0]} and")
    print(f"# mp.dps={DPS[1]}: worst relative disagreement {float(worst):.1e} (limit 1e-30); "
          f"inner closed form vs mpmath.quad {float(ci):.1e}.")
    print("# Printed to 35 significant digits. Columns: m n p a b x y z value")
    for r in rows:
        print("\t".join([str(r[0]), str(r[1]), str(r[2])] + [repr(t) for t in r[3:8]] + [r[8]]))


if __name__ == "__main__":
    main()

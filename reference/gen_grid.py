#!/usr/bin/env python3
"""Generate reference/grid_h.tsv and reference/grid_colloc.tsv: reference values, by mpmath
and by routes independent of radcol's, for the families that `radcol sweep` added to its grid
(radcol's own check there is its 384-bit closed form; these files check both).

    pip install mpmath            # tested with mpmath 1.4.1
    python3 reference/gen_grid.py colloc > reference/grid_colloc.tsv
    python3 reference/gen_grid.py h > reference/grid_h.tsv
    (or, in parallel: python3 reference/gen_grid.py h SHARD NSHARDS for SHARD = 0 … NSHARDS-1,
     or h-cases I,J,… for the listed case indices, each printing its rows and a '# shard' or
     '# cases' line, concatenated under the header of a full run)

H family "near outside": H_{m,n,p}(x, y, z) on (0,0), (a,0), (a,b) for a fat triangle (2, 1)
and thin ones (1, 1e-4), (1, 1e-8), with P's foot at in-plane distance d = 1e-12 … 1e-3 just
outside an edge's midpoint, outside a vertex along the outer bisector of its angle, or beyond a
vertex on an edge's extension (moved d/1000 outward off the line), at heights z = 1e-14 … 1e-4.
Route: the nested quadrature of reference/gen_needle.py (the inner integral over eta in closed
form, checked there against mpmath.quad at start; the outer one mpmath.quad, tanh-sinh, with
breakpoints graded geometrically about P's foot), which uses none of radcol's edge
decompositions, recursions, polar splits or Gauss panels. Each value at mp.dps = 50 and again
at mp.dps = 70 (where those disagree beyond 1e-30, once more at 70 and 100); the script stops
unless the last pair agrees to 1e-30 relative, and the header records the worst disagreement. Printed to 35 significant digits. (About 2-10 s per value: the family is
kept small, 20 points x 6 kernels.)

Collocation family "rotated near-plane outside": I(p, n_p, T) (eq. 84) with T the unit right
triangle turned in its plane by 0.5 rad and the thin 1e-4 triangle (0,0), (1,0), (0.5,1e-4)
turned by 2 rad (vertices rounded to doubles; the plane stays z = 0, so that n_q = e_3 is exact
and heights are exact), p's foot at in-plane distance d outside each edge's midpoint, each
vertex (bisector) and beyond each vertex on each of its edges' extensions, z = 1e-14 … 1e-4,
n_p facing (0,0,-1) or tilted (0.5,0.2,-1)/|.| (a double vector, as in radcol's grid). None of
the triangle's edges lies on an axis. Route: Lambert's point-to-polygon formula on T clipped
by p's tangent plane (reference/gen_colloc.py's `lambert`, whose sign and clipping that script
checks against mpmath's 2-D quadrature), at mp.dps = 70 and 100, agreement required to 1e-40.
Printed to 40 significant digits.

Inputs are IEEE doubles, written with repr() (they parse back to the same double) and handed
to mpmath exactly: the values are those of the exact binary inputs. The feet are computed in
Python floats by the formulas of radcol's `verify::grid::outside_feet`; the points need not
equal the sweep's bit for bit (the tests read their inputs from these files).
"""
import math
import sys

import mpmath
from mpmath import mp

import gen_colloc
import gen_needle

H_KERNELS = [(0, 0, 4), (0, 1, 4), (1, 1, 4), (2, 2, 4), (0, 0, 2), (1, 1, 2)]


def outside_feet(v):
    """(label, base, outward unit direction, sideways unit direction) for triangle v (ccw, 2-D)."""
    def u(a, b):
        dx, dy = b[0] - a[0], b[1] - a[1]
        l = math.hypot(dx, dy)
        return (dx / l, dy / l)

    def out_n(i):
        e = u(v[i], v[(i + 1) % 3])
        return (e[1], -e[0])

    feet = []
    for i in range(3):
        a, b = v[i], v[(i + 1) % 3]
        feet.append(("edge%d-mid" % i, (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])), out_n(i),
                     (0.0, 0.0)))
    for i in range(3):
        prev, nxt = (i + 2) % 3, (i + 1) % 3
        p, q = u(v[nxt], v[i]), u(v[prev], v[i])
        bx, by = p[0] + q[0], p[1] + q[1]
        l = math.hypot(bx, by)
        feet.append(("vertex%d-bisector" % i, v[i], (bx / l, by / l), (0.0, 0.0)))
        feet.append(("vertex%d-ext-of-edge%d" % (i, i), v[i], p, out_n(i)))
        feet.append(("vertex%d-ext-of-edge%d" % (i, prev), v[i], q, out_n(prev)))
    return feet


def place(foot, d):
    _, b, o, s = foot
    return (b[0] + d * o[0] + 1e-3 * d * s[0], b[1] + d * o[1] + 1e-3 * d * s[1])


def h_cases():
    out = []
    pairs = [(1e-12, 1e-14), (1e-9, 1e-8), (1e-6, 1e-12), (1e-3, 1e-4)]
    for (tname, a, b, feet_k) in [("fat", 2.0, 1.0, [0, 1, 2, 3, 9, 7]),
                                  ("thin-1e-4", 1.0, 1e-4, [3, 2, 4]),
                                  ("thin-1e-8", 1.0, 1e-8, [3])]:
        feet = outside_feet([(0.0, 0.0), (a, 0.0), (a, b)])
        for j, k in enumerate(feet_k):
            # two (d, z) pairs per foot, taken in turn from `pairs`
            for (d, z) in (pairs[(2 * j) % 4], pairs[(2 * j + 1) % 4]):
                x, y = place(feet[k], d)
                out.append(("%s:%s:d%.0e:z%.0e" % (tname, feet[k][0], d, z), a, b, x, y, z))
    return out


def colloc_cases():
    out = []
    n = [0.5, 0.2, -1.0]
    nn = math.sqrt(sum(t * t for t in n))
    normals = {"facing": [0.0, 0.0, -1.0], "tilted": [t / nn for t in n]}
    tris = [("unit-right", [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)], 0.5),
            ("thin-1e-4", [(0.0, 0.0), (1.0, 0.0), (0.5, 1e-4)], 2.0)]
    for (tname, t0, th) in tris:
        c, s = math.cos(th), math.sin(th)
        t = [(c * q[0] - s * q[1], s * q[0] + c * q[1]) for q in t0]
        tri = [[q[0], q[1], 0.0] for q in t]
        for foot in outside_feet(t):
            for d in [1e-12, 1e-9, 1e-6, 1e-3]:
                x, y = place(foot, d)
                for z in [1e-14, 1e-10, 1e-6, 1e-4]:
                    for nname, np_ in normals.items():
                        out.append(("%s-turned-%g:%s:d%.0e:z%.0e:%s" % (tname, th, foot[0], d, z,
                                                                       nname),
                                    [x, y, z], np_, tri))
    return out


def run_h(shard, only=None):
    ci = gen_needle.check_inner()
    rows, worst = [], 0.0
    for i, (cid, a, b, x, y, z) in enumerate(h_cases()):
        if shard and i % shard[1] != shard[0]:
            continue
        if only is not None and i not in only:
            continue
        for (m, n, p) in H_KERNELS:
            for (d1, d2) in ((50, 70), (70, 100)):
                mp.dps = d1
                v1 = gen_needle.h(m, n, p, a, b, x, y, z)
                mp.dps = d2
                v2 = gen_needle.h(m, n, p, a, b, x, y, z)
                e = abs(v1 / v2 - 1)
                if e <= 1e-30:
                    break
                # one retry at 70 and 100 digits (the thinnest needle's H_2_2_4 needed it)
                print("%s H_%d_%d_%d: %.1e at dps %d/%d" % (cid, m, n, p, e, d1, d2),
                      file=sys.stderr, flush=True)
            if e > 1e-30:
                sys.exit("precisions disagree at %s H_%d_%d_%d: %s" % (cid, m, n, p, e))
            worst = max(worst, float(e))
            rows.append("\t".join([cid, str(m), str(n), str(p)] + [repr(t) for t in (a, b, x, y, z)]
                                  + [mpmath.nstr(v2, 35, min_fixed=1, max_fixed=0)]))
        print(cid, file=sys.stderr, flush=True)
    if only is not None:
        print("# cases %s: worst %.1e inner %.1e" % (sorted(only), worst, float(ci)))
    elif shard:
        print("# shard %d/%d: worst %.1e inner %.1e" % (shard[0], shard[1], worst, float(ci)))
    else:
        print("# Reference values of H_{m,n,p}(x, y, z) on (0,0), (a,0), (a,b) with P's foot just "
              "outside an edge or a vertex.")
        print("# Generated by reference/gen_grid.py h with mpmath %s: nested quadrature "
              "(reference/gen_needle.py's h: inner" % mpmath.__version__)
        print("# integral in closed form, outer mpmath.quad with breakpoints graded about P's "
              "foot), on the exact binary inputs,")
        print("# at mp.dps=50 and mp.dps=70: worst relative disagreement %.1e (limit 1e-30); "
              "inner closed form vs mpmath.quad %.1e." % (worst, float(ci)))
        print("# Printed to 35 significant digits. Columns: id m n p a b x y z value")
    for r in rows:
        print(r)


def run_colloc():
    rows, worst = [], 0.0
    for cid, p, n_p, tri in colloc_cases():
        mp.dps = 70
        v = gen_colloc.lambert(p, n_p, tri)
        mp.dps = 100
        w = gen_colloc.lambert(p, n_p, tri)
        e = gen_colloc.rel(v, w)
        if e > mp.mpf(10) ** -40:
            sys.exit("mpmath disagrees with itself (%s) at %s" % (mp.nstr(e, 3), cid))
        worst = max(worst, float(e))
        rows.append("%s\t%s\t%s\t%s\t%s" % (
            cid, "[%r,%r,%r]" % tuple(p), "[%r,%r,%r]" % tuple(n_p),
            "[" + ",".join("[%r,%r,%r]" % tuple(q) for q in tri) + "]", mp.nstr(w, 40)))
    print("# Reference values of the collocation integral I(p, n_p, T) on triangles turned in "
          "their plane (no edge on an axis),")
    print("# p's foot just outside an edge or a vertex. Generated by reference/gen_grid.py colloc "
          "with mpmath %s: Lambert's" % mpmath.__version__)
    print("# point-to-polygon formula (reference/gen_colloc.py's lambert) on T clipped by p's "
          "tangent plane, on the exact binary")
    print("# inputs, at mp.dps=70 and mp.dps=100: worst relative disagreement %.1e (limit "
          "1e-40); printed to 40 digits." % worst)
    print("# n_q = (0,0,1) (T's vertex order is counter-clockwise about it). Columns: id, p, n_p "
          "(unit, as given), T's vertices, I.")
    print("id\tp\tnp\ttri\tvalue")
    for r in rows:
        print(r)


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else ""
    if what == "h":
        shard = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) == 4 else None
        run_h(shard)
    elif what == "h-cases":
        # the listed case indices only (comma-separated), rows and a '# cases' line
        run_h(None, {int(t) for t in sys.argv[2].split(",")})
    elif what == "colloc":
        run_colloc()
    else:
        sys.exit("usage: gen_grid.py h [SHARD NSHARDS] | colloc")


if __name__ == "__main__":
    main()

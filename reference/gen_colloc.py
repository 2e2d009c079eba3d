#!/usr/bin/env python3
"""Generate reference/colloc.tsv: the collocation integral

    I(p, n_p, T) = int_T <q-p, n_p> <p-q, n_q> / |p-q|^4 dS_q

from mpmath, by a route independent of radcol's: Lambert's point-to-polygon formula
(the form factor from a differential area to a polygon),

    I = -1/2 sum_i beta_i  n_p . unit(R_i x R_{i+1}),   R_i = w_i - p,
    beta_i = the angle between R_i and R_{i+1},

over the polygon w_0, w_1, ... = T clipped by p's tangent plane {q : <q-p, n_p> > 0},
counter-clockwise about n_q. radcol evaluates I from the H functions of the paper (or, near the
plane, from its own edge-tail closed form); nothing here uses either.

    pip install mpmath            # tested with mpmath 1.4.1
    python3 reference/gen_colloc.py > reference/colloc.tsv

Inputs are IEEE doubles (written with repr(), 17 significant digits, so they parse back to
the same double) and handed to mpmath exactly (mpf(float) is exact): the values are those of
the exact binary inputs. n_p is normalised in mpmath; n_q is the exact unit normal
(v1-v0)x(v2-v0)/|...| of the vertices (radcol's Triangle::from_vertices). Each value is
computed at mp.dps = 70 and again at mp.dps = 100; the script stops unless they agree to 1e-40
relative, and the header records the worst disagreement. Values are printed to 40 significant
digits. Lambert's formula loses about (d/z)^2 digits to cancellation when p's foot lies at
distance d outside T (at most 22 digits on this grid), which the two precisions bound.

The sign convention and the clipping are checked once, at the start, against mpmath's own
two-dimensional quadrature (mpmath.quad over the triangle in barycentric coordinates) on four
cases where the integrand is smooth; the script stops if they disagree beyond 1e-25.

Families (the regions where radcol's f64 routes were weak):
  near-edge:   p's foot at in-plane distance d = 1e-12 ... 1e-3 outside the midpoint of each
               edge (and outside a point at 1/10 along it), height z = 1e-14 ... 1e-4;
  near-vertex: the foot at d outside each vertex, along the outer bisector and along each
               edge's extension (offset d/1000 off the line), same heights;
  on three triangles (unit right, acute, thin 1e-4), for a facing normal (0,0,-1) and a
  tilted one (the tangent plane then clips T near the foot), plus the cases named in the
  issue that reported them.
"""
import math
import sys

import mpmath as mp

TRIANGLES = {
    "unit-right": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    "acute": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.8, 0.0]],
    "thin-1e-4": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-4, 0.0]],
}
NORMALS = {
    "facing": [0.0, 0.0, -1.0],
    "tilted": [0.5, 0.2, -1.0],
}
DISTANCES = [10.0 ** -k for k in range(3, 13)]
HEIGHTS = [10.0 ** -k for k in range(4, 15)]


def vec(a):
    return [mp.mpf(x) for x in a]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def scl(a, s):
    return [x * s for x in a]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return mp.sqrt(dot(a, a))


def unit(a):
    return scl(a, 1 / norm(a))


def clip(p, n_p, v):
    """T intersected with {<q-p, n_p> > 0}, exact up to the working precision."""
    g = [dot(sub(q, p), n_p) for q in v]
    if all(x >= 0 for x in g):
        return list(v)
    out = []
    for i in range(3):
        j = (i + 1) % 3
        if g[i] > 0:
            out.append(v[i])
        if (g[i] > 0) != (g[j] > 0):
            t = g[i] / (g[i] - g[j])
            out.append(add(v[i], scl(sub(v[j], v[i]), t)))
    return out if len(out) >= 3 else []


def lambert(p, n_p, tri):
    """I(p, n_p, T) with T's normal from its vertex order, at the current mp.dps."""
    v = [vec(q) for q in tri]
    p = vec(p)
    n_p = unit(vec(n_p))
    n_q = unit(cross(sub(v[1], v[0]), sub(v[2], v[0])))
    if dot(sub(p, v[0]), n_q) <= 0:
        return mp.mpf(0)
    poly = clip(p, n_p, v)
    if not poly:
        return mp.mpf(0)
    s = mp.mpf(0)
    for i in range(len(poly)):
        a = sub(poly[i], p)
        b = sub(poly[(i + 1) % len(poly)], p)
        c = cross(a, b)
        cn = norm(c)
        if cn == 0:
            continue
        s += mp.atan2(cn, dot(a, b)) * dot(n_p, c) / cn
    return -s / 2


def quad_check(p, n_p, tri):
    """The same integral by mpmath.quad of the integrand (smooth cases only)."""
    v = [vec(q) for q in tri]
    p = vec(p)
    n_p = unit(vec(n_p))
    e1 = sub(v[1], v[0])
    e2 = sub(v[2], v[0])
    n_q = unit(cross(e1, e2))
    area2 = norm(cross(e1, e2))

    def g(s, t):
        q = add(v[0], add(scl(e1, s), scl(e2, t)))
        d = sub(q, p)
        c1 = dot(d, n_p)
        c2 = -dot(d, n_q)
        if c1 <= 0 or c2 <= 0:
            return mp.mpf(0)
        r2 = dot(d, d)
        return c1 * c2 / r2 ** 2

    return area2 * mp.quad(lambda s: mp.quad(lambda t: g(s, t), [0, 1 - s]), [0, 1])


def cases():
    out = []
    # the cases of the issue
    out.append(("issue-edge-z1e-14", [0.5, -1e-9, 1e-14], [0.0, 0.0, -1.0],
                TRIANGLES["unit-right"]))
    out.append(("issue-edge-z1e-12", [0.5, -1e-9, 1e-12], [0.0, 0.0, -1.0],
                TRIANGLES["unit-right"]))
    t = TRIANGLES["thin-1e-4"]
    n = [0.5, 0.2, -1.0]
    nn = math.sqrt(sum(x * x for x in n))
    out.append(("issue-thin-vertex-tilted", [0.0, 0.0, 1e-14], [x / nn for x in n], t))
    for tname, tri in TRIANGLES.items():
        feet = []
        for i in range(3):
            a, b = tri[i], tri[(i + 1) % 3]
            c = tri[(i + 2) % 3]
            ex, ey = b[0] - a[0], b[1] - a[1]
            le = math.hypot(ex, ey)
            ox, oy = ey / le, -ex / le  # outward normal (counter-clockwise triangles)
            for frac, lab in ((0.5, "mid"), (0.1, "tenth")):
                bx, by = a[0] + frac * ex, a[1] + frac * ey
                feet.append(("edge%d-%s" % (i, lab), bx, by, ox, oy, 0.0, 0.0))
            # vertex a: outer bisector, and along the extensions of its two edges
            px, py = a[0] - c[0], a[1] - c[1]
            qx, qy = a[0] - b[0], a[1] - b[1]
            lp, lq = math.hypot(px, py), math.hypot(qx, qy)
            bx, by = px / lp + qx / lq, py / lp + qy / lq
            lb = math.hypot(bx, by)
            feet.append(("vertex%d-bisector" % i, a[0], a[1], bx / lb, by / lb, 0.0, 0.0))
            feet.append(("vertex%d-ext-of-edge%d" % (i, i), a[0], a[1], qx / lq, qy / lq,
                         ox, oy))
            feet.append(("vertex%d-ext-of-edge%d" % (i, (i + 2) % 3), a[0], a[1], px / lp,
                         py / lp, py / lp, -px / lp))
        for (fname, x0, y0, dx, dy, sx, sy) in feet:
            for d in DISTANCES:
                x = x0 + d * dx + 1e-3 * d * sx
                y = y0 + d * dy + 1e-3 * d * sy
                for z in HEIGHTS:
                    for nname, np_ in NORMALS.items():
                        out.append(("%s:%s:d%.0e:z%.0e:%s" % (tname, fname, d, z, nname),
                                    [x, y, z], np_, tri))
    return out


def rel(a, b):
    d = abs(a - b)
    return d / abs(b) if b != 0 else d


def main():
    mp.mp.dps = 40
    checks = [
        ([0.3, 0.2, 0.5], [0.0, 0.0, -1.0], TRIANGLES["unit-right"]),
        ([0.3, 0.2, 0.5], [0.5, 0.2, -1.0], TRIANGLES["unit-right"]),
        ([1.2, -0.4, 0.7], [-0.3, 0.4, -1.0], TRIANGLES["acute"]),
        ([-0.5, 0.5, 0.3], [1.0, 0.0, -0.2], TRIANGLES["acute"]),
    ]
    qworst = 0.0
    for p, n_p, tri in checks:
        a = lambert(p, n_p, tri)
        b = quad_check(p, n_p, tri)
        e = rel(a, b)
        if e > mp.mpf(10) ** -25:
            raise SystemExit("Lambert %s vs quadrature %s at p = %r" % (a, b, p))
        qworst = max(qworst, float(e))
    rows = []
    worst = 0.0
    for cid, p, n_p, tri in cases():
        mp.mp.dps = 70
        v = lambert(p, n_p, tri)
        mp.mp.dps = 100
        w = lambert(p, n_p, tri)
        e = rel(v, w)
        if e > mp.mpf(10) ** -40:
            raise SystemExit("mpmath disagrees with itself (%s) at %s" % (mp.nstr(e, 3), cid))
        worst = max(worst, float(e))
        mp.mp.dps = 70
        rows.append("%s\t%s\t%s\t%s\t%s" % (
            cid, "[%r,%r,%r]" % tuple(p), "[%r,%r,%r]" % tuple(n_p),
            "[" + ",".join("[%r,%r,%r]" % tuple(q) for q in tri) + "]", mp.nstr(w, 40)))
    out = sys.stdout
    out.write("# Reference values of the collocation integral I(p, n_p, T) (point p, unit normal n_p,\n")
    out.write("# triangle T with the normal of its vertex order), for radcol's tests.\n")
    out.write("# Generated by reference/gen_colloc.py with mpmath %s: Lambert's point-to-polygon\n" % mp.__version__)
    out.write("# formula on T clipped by p's tangent plane, on the exact binary inputs, at mp.dps=70 and\n")
    out.write("# mp.dps=100: worst relative disagreement %.1e (limit 1e-40); printed to 40 digits.\n" % worst)
    out.write("# Lambert's sign and clipping checked against mpmath.quad on 4 smooth cases: worst %.1e.\n" % qworst)
    out.write("# Columns: id, p, n_p (not normalised; normalise it), T's vertices, I.\n")
    out.write("id\tp\tnp\ttri\tvalue\n")
    for r in rows:
        out.write(r + "\n")


if __name__ == "__main__":
    main()

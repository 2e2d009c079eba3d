#!/usr/bin/env python3
"""Expected values of the worst-case hunter's H-kernel finds (`radcol hunt --kernel H_m_n_p`),
for tests/hunt_finds.rs, by the route of reference/gen_needle.py (independent of radcol: the
inner integral over eta in closed form, the outer over xi by mpmath.quad with breakpoints
graded about the foot of P), on the exact binary inputs, at mp.dps = 70 and 100; the script
stops unless the two agree to 1e-30 relative. Printed to 35 significant digits.

    python3 reference/gen_hunt_h.py
"""
import sys
import os

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpmath  # noqa: E402
from mpmath import mp  # noqa: E402
from gen_needle import inner, breakpoints, check_inner  # noqa: E402


def inner_safe(n, p, xi, a, b, x, y, z):
    """gen_needle.inner, with its c = 0 limit (z = 0 and a node at xi = x, foot off the
    strip) for p = 2, n = 0: int_{-y}^{top-y} dv / v^2 = 1/(-y) - 1/(top - y)."""
    if z == 0 and xi == x:
        if (n, p) != (0, 2):
            raise ValueError("c = 0 limit only for H_{0,0,2}")
        v1, v2 = -y, b * xi / a - y
        return 1 / v1 - 1 / v2
    return inner(n, p, xi, a, b, x, y, z)


def h(m, n, p, a, b, x, y, z):
    """gen_needle.h with inner_safe."""
    a, b, x, y, z = (mpmath.mpf(t) for t in (a, b, x, y, z))
    pts = breakpoints(a, b, x, y, z)
    return mpmath.quad(lambda xi: xi ** m * inner_safe(n, p, xi, a, b, x, y, z), pts)

# (name, m, n, p, a, b, x, y, z)
FINDS = [
    ("budget 3000, seed 11: needle of aspect 1e11, P over its middle", 0, 0, 2,
     227730.34897950463, 2.6088631981984694e-6, 113865.17448988016, 6.269247391724127e-8,
     9.491668500159099e-7),
    ("budget 3000, seed 11: just outside the right angle of a tall triangle", 1, 3, 4,
     20009.401157148855, 177499.96339392927, 20009.413717676503, -0.03607444694086752,
     3.575163177008469),
    ("budget 3000, seed 11 (after the first fix): 0.7 widths below a needle's middle, z = 0",
     0, 0, 2, 13.917267032808398, 2.241434424125176e-10, 6.958633516322586,
     -8.217207573066839e-11, 0.0),
    ("budget 20000, seed 202: beside the 10 degree vertex (0,0), z small", 0, 1, 4,
     23848804436.617714, 4235397537.6012244, 38.086652114627135, 86.97925859731184,
     0.000779844206915064),
    ("issue 11: b/a = 0.113 by the apex (0,0), needle route", 0, 0, 4,
     1.9066200737367451, 0.216065389768474, 4.737051794395766e-5, 2.844857957595547e-4,
     1.073665340627434e-10),
    ("issue 11: b/a = 0.121 by the apex (0,0), needle route", 0, 1, 4,
     2590.5675238314448, 314.2141220924937, 1.1384323207497168e-7, 1.4670646349337584e-7,
     8.290899299822775e-7),
    ("hostile: within 1e-160 of the vertex (0,0), outside, z = 0 (subnormal squares)", 0, 0, 2,
     1.0, 0.5, 0.0, 1e-160, 0.0),
    ("hostile: within 1e-160 of the vertex (0,0), outside, z = 0 (subnormal squares), eta", 0, 1, 2,
     1.0, 0.5, 0.0, 1e-160, 0.0),
    ("hostile: within 1e-160 of the vertex (0,0), outside, z = 0 (subnormal squares), xi", 1, 0, 2,
     1.0, 0.5, 0.0, 1e-160, 0.0),
    ("issue 11: b/a = 0.083 by the apex (0,0), z = 290, needle route", 0, 0, 4,
     120527007860.34518, 10014396181.304346, 0.24732570677990184, -0.5086271112565685,
     289.88378222942504),
    ("issue 11, seed 202: tall triangle, P just above the bottom edge's middle", 1, 3, 4,
     7901.954154190755, 70664.84108192433, 3950.977077096456, 1.4646873037614587e-10,
     1.010572716638916),
    ("issue 11: tall triangle 3.1e12 long, P just below the bottom edge's middle", 1, 3, 4,
     345920708588.5364, 3122292250747.141, 172960353571.3111, -2791.974637500508,
     161375.47192371314),
    ("issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14", 0, 0, 4,
     85854489783407.89, 493239561483154.7, 86884461754888.4, 494613477373704.0, 0.0),
    ("issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14, xi^2 eta^2", 2, 2, 4,
     85854489783407.89, 493239561483154.7, 86884461754888.4, 494613477373704.0, 0.0),
    ("issue 11, seed 5: just outside the vertex (a, b) at z = 0, scale 1e14, eta^4", 0, 4, 4,
     85854489783407.89, 493239561483154.7, 86884461754888.4, 494613477373704.0, 0.0),
]


def main():
    # with arguments, only the finds whose names start with one of them
    only = sys.argv[1:]
    ci = check_inner()
    print(f"# inner closed form vs mpmath.quad {float(ci):.1e}; mpmath {mpmath.__version__}")
    for (name, m, n, p, a, b, x, y, z) in FINDS:
        if only and not any(name.startswith(o) for o in only):
            continue
        mp.dps = 70
        v1 = h(m, n, p, a, b, x, y, z)
        mp.dps = 100
        v2 = h(m, n, p, a, b, x, y, z)
        d = abs(v1 / v2 - 1)
        if d > 1e-30:
            sys.exit(f"precisions disagree at {name}: {d}")
        print(f"{name}\tH_{m}_{n}_{p}\t{mpmath.nstr(v2, 35)}\t(dps 70 vs 100: {float(d):.1e})",
              flush=True)


if __name__ == "__main__":
    main()

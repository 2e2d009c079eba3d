"""Calibrate the Gauss order of radcol's f64 view-factor route (src/viewfactor/contour.rs)
against the exact Bernstein ellipse of an edge pair.

Along an outer edge p0p1 (length L) the integrand of the contour sum is analytic except where
|a(x) - q|^2 = 0 for q on an inner edge; that point lies on the Bernstein ellipse of
s = (|q - p0| + |q - p1|) / L, so the Gauss rule converges like rho^(-2n) with
rho = s + sqrt(s^2 - 1), s minimised over the inner edge (here exactly, by reflection: the
sum of distances to a line is least where the unrolled path is straight; clamped to the
segment, the function being convex). For random edge pairs (outer edge of length 1, inner
edges of length 0.05-5 in random position and direction), the script evaluates
(e_i . e_j) * integral of the inner closed form by the n-point rule, n = 1..24, at 40 digits
(mpmath; Legendre nodes by Newton at 40 digits), against the 96-point value (checked against
64 points to 1e-30 of the scale), and finds the least n_min from which the error stays below
2^-53 times the sum of the terms' magnitudes (the scale the f64 route reports). It prints
the failures of n = ceil(c / ln rho) + d for a few (c, d): on 3110 pairs (seeds 1-3) the
rule c = 15, d = 1 had none, c = 16, d = 0 had 39 and c = 14, d = 1 had 205.

    python3 scripts/viewfactor_gauss_order_spheroid.py [--seed 1] [--pairs 300]
"""
import argparse
import collections
import math
import random

import mpmath as mp

mp.mp.dps = 40


def gl(n):
    xs=[];ws=[]
    for k in range(1,n+1):
        x=mp.cos(mp.pi*(k-mp.mpf(1)/4)/(n+mp.mpf(1)/2))
        for _ in range(100):
            p0,p1=mp.mpf(1),x
            for m in range(2,n+1):
                p0,p1=p1,((2*m-1)*x*p1-(m-1)*p0)/m
            dp=n*(x*p1-p0)/(x*x-1)
            dx=p1/dp; x-=dx
            if abs(dx)<mp.mpf(10)**-38: break
        p0,p1=mp.mpf(1),x
        for m in range(2,n+1):
            p0,p1=p1,((2*m-1)*x*p1-(m-1)*p0)/m
        dp=n*(x*p1-p0)/(x*x-1)
        w=2/((1-x*x)*dp*dp)
        xs.append((1+x)/2); ws.append(w/2)
    return xs,ws
RULES={n:gl(n) for n in list(range(1,25))+[64,96]}
def sub(a,b): return [a[i]-b[i] for i in range(3)]
def dot(a,b): return sum(a[i]*b[i] for i in range(3))
def cross(a,b): return [a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0]]
def term(a,q0,q1):
    e=sub(q1,q0); w0=sub(a,q0); w1=sub(a,q1)
    ia=1/dot(e,e)
    l0=mp.log(dot(w0,w0)); l1=mp.log(dot(w1,w1))
    c=cross(w0,e); crn=mp.sqrt(dot(c,c))
    th=mp.atan2(crn,dot(w0,w1))
    h=-dot(w0,e)*ia
    t3=2*ia*crn*th
    v=l1+h*(l1-l0)+t3-2
    s=abs(l1)+abs(h)*(abs(l1)+abs(l0))+t3+2
    return v,s
def gauss(p0,e,q0,q1,n):
    xs,ws=RULES[n]; cj=dot(e,sub(q1,q0))
    tv=0;ts=0
    for x,w in zip(xs,ws):
        a=[p0[i]+x*e[i] for i in range(3)]
        v,s=term(a,q0,q1); tv+=w*v; ts+=w*s
    return cj*tv, abs(cj)*ts
def spheroid(p0,p1,q0,q1):
    # min over q on segment q0q1 of |q-p0|+|q-p1| (reflection, convex), in f64
    p0=[float(x) for x in p0];p1=[float(x) for x in p1];q0=[float(x) for x in q0];q1=[float(x) for x in q1]
    u=sub(q1,q0); lu=math.sqrt(dot(u,u)); u=[x/lu for x in u]
    def ax(p):
        d=sub(p,q0); s=dot(d,u); r=math.sqrt(max(dot(d,d)-s*s,0)); return s,r
    s0,r0=ax(p0); s1,r1=ax(p1)
    f=lambda s: math.hypot(s-s0,r0)+math.hypot(s-s1,r1)
    if r0+r1>0:
        st=s0+(s1-s0)*r0/(r0+r1)
    else: st=0.0
    st=min(max(st,0.0),lu)
    return f(st)
def randdir(r):
    while True:
        v=[r.uniform(-1,1) for _ in range(3)]
        n=math.sqrt(dot(v,v))
        if 0.1<n<1: return [x/n for x in v]


def sample(r, n_pairs):
    out = []
    while len(out) < n_pairs:
        p0 = [0.0, 0.0, 0.0]
        p1 = [1.0, 0.0, 0.0]
        c = [r.uniform(-1.5, 2.5), r.uniform(-2, 2), r.uniform(-2, 2)]
        if r.random() < 0.5:
            c = [r.uniform(-0.5, 1.5), r.uniform(-1, 1) * r.choice([0.1, 0.3, 1]),
                 r.uniform(-1, 1) * r.choice([0.1, 0.3, 1])]
        d = randdir(r)
        lq = r.choice([0.1, 0.5, 1, 2, 5]) * r.uniform(0.5, 1)
        q0 = [c[i] - 0.5 * lq * d[i] for i in range(3)]
        q1 = [c[i] + 0.5 * lq * d[i] for i in range(3)]
        a = spheroid(p0, p1, q0, q1)
        if a < 1.02:
            continue
        rho = a + math.sqrt(a * a - 1)
        if 16 / math.log(rho) > 30:
            continue
        P0 = [mp.mpf(x) for x in p0]
        E = [mp.mpf(1), 0, 0]
        Q0 = [mp.mpf(x) for x in q0]
        Q1 = [mp.mpf(x) for x in q1]
        ex, sc = gauss(P0, E, Q0, Q1, 96)
        ex2, _ = gauss(P0, E, Q0, Q1, 64)
        if abs(ex - ex2) > mp.mpf(10) ** -30 * sc:
            continue
        errs = {n: float(abs(gauss(P0, E, Q0, Q1, n)[0] - ex) / sc) for n in range(1, 25)}
        nmin = 1
        for n in range(24, 0, -1):
            if errs[n] > 2.0 ** -53:
                nmin = n + 1
                break
        if nmin <= 24:
            out.append((rho, nmin))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--pairs", type=int, default=300)
    args = ap.parse_args()
    res = sample(random.Random(args.seed), args.pairs)
    print(f"{len(res)} edge pairs with n_min <= 24")
    for c, d in [(13, 1), (14, 1), (15, 1), (16, 0), (17, 0)]:
        bad = [(rho, n) for rho, n in res if math.ceil(c / math.log(rho)) + d < n]
        print(f"n = ceil({c}/ln rho) + {d}: {len(bad)} failures")
    worst = collections.defaultdict(float)
    for rho, n in res:
        k = round(math.log(rho) * 2) / 2
        worst[k] = max(worst[k], (n - 1) * math.log(rho))
    print("largest (n_min - 1) ln rho by ln rho:", {k: round(v, 2) for k, v in sorted(worst.items())})


if __name__ == "__main__":
    main()

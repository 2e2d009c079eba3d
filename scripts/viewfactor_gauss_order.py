"""Calibrate the Gauss order of radcol's f64 view-factor route (src/viewfactor/contour.rs).

For random triangle/quadrilateral pairs (A in z = 0, B rotated, scaled 0.2-5 and moved off,
each wholly in front of the other), and for each edge of A: h = 2 delta / L (delta the distance
from the edge to B's edges, L its length), and the smallest Gauss order n whose sum over B's
edges of (e_i . e_j) * integral of ln r^2 is within 2^-53 times the sum of the terms' magnitudes
of the order-80 value. Prints K = n_min ln(rho), rho = h + sqrt(1 + h^2), per band of h: the
order rule n = ceil(15 / ln rho) + 1 is chosen above the largest K seen (numpy only; seed 1).

    python3 scripts/viewfactor_gauss_order.py
"""
import numpy as np
from numpy.polynomial.legendre import leggauss
rng = np.random.default_rng(1)
RULES = {n: (0.5*(leggauss(n)[0]+1), 0.5*leggauss(n)[1]) for n in list(range(2,41))+[80]}
def segdist(p0,p1,q0,q1):
    # brute-force-ish: minimize over fine grid then refine (accuracy not critical)
    best = np.inf
    d1=p1-p0; d2=q1-q0; r=p0-q0
    a=d1@d1; e=d2@d2; f=d2@r; c=d1@r; b=d1@d2
    den=a*e-b*b
    cands=[]
    for s in [0,1]:
        t=np.clip((b*s+f)/e,0,1); cands.append((s,t))
    for t in [0,1]:
        s=np.clip((b*t-c)/a,0,1); cands.append((s,t))
    if den>1e-14*a*e:
        s=(b*f-c*e)/den; t=(a*f-b*c)/den
        if 0<=s<=1 and 0<=t<=1: cands.append((s,t))
    return min(np.linalg.norm(r+s*d1-t*d2) for s,t in cands)
def edge_sum(p0,e,Q,n):
    x,w=RULES[n]
    m=len(Q); E=[Q[(j+1)%m]-Q[j] for j in range(m)]
    tot=0; sc=0
    for xk,wk in zip(x,w):
        a=p0+xk*e
        W=[a-q for q in Q]; L=[np.log(v@v) for v in W]
        acc=0; s=0
        for j in range(m):
            w0=W[j]; w1=W[(j+1)%m]; ej=E[j]; ia=1/(ej@ej)
            crn=np.linalg.norm(np.cross(w0,ej)); th=np.arctan2(crn,w0@w1)
            h=-(w0@ej)*ia; t3=2*ia*crn*th
            l0=L[j]; l1=L[(j+1)%m]
            v=l1+h*(l1-l0)+t3-2
            c=e@ej
            acc+=c*v; s+=abs(c)*(abs(l1)+abs(h)*(abs(l1)+abs(l0))+t3+2)
        tot+=wk*acc; sc+=wk*s
    return tot,sc
def rpoly(k):
    if k==3:
        v=rng.normal(size=(3,2))
    else:
        ang=np.sort(rng.uniform(0,2*np.pi,4)); rad=rng.uniform(0.5,1.5,4)
        v=np.c_[rad*np.cos(ang),rad*np.sin(ang)]
    # ccw
    a=sum(v[i,0]*v[(i+1)%k,1]-v[(i+1)%k,0]*v[i,1] for i in range(k))
    if a<0: v=v[::-1]
    return np.c_[v,np.zeros(k)]
def rot():
    q,_=np.linalg.qr(rng.normal(size=(3,3)))
    if np.linalg.det(q)<0: q[:,0]*=-1
    return q
out=[]
for trial in range(400):
    A=rpoly(rng.choice([3,4])); B=rpoly(rng.choice([3,4]))
    scale=np.exp(rng.uniform(np.log(0.2),np.log(5)))
    B=B*scale
    R=rot(); off=rng.normal(size=3)*rng.uniform(0.3,3)
    B=B@R.T+off
    # B must face A: flip B orientation if needed so normals face; require all in front
    nA=np.array([0,0,1.0]); nB=np.cross(B[1]-B[0],B[2]-B[0]); nB/=np.linalg.norm(nB)
    if (B[:,2]>1e-3).all():
        pass
    else: continue
    if ((A-B[0])@nB<1e-3).all(): pass
    elif ((A-B[0])@nB>1e-3).all(): B=B[::-1]; nB=-nB
    else: continue
    for i in range(len(A)):
        p0=A[i]; e=A[(i+1)%len(A)]-p0; Lh=np.linalg.norm(e)
        d=min(segdist(p0,p0+e,B[j],B[(j+1)%len(B)]) for j in range(len(B)))
        h=2*d/Lh
        ref,sc=edge_sum(p0,e,B,80)
        nmin=None
        for n in range(2,41):
            v,_=edge_sum(p0,e,B,n)
            if abs(v-ref)<=2**-53*sc:
                nmin=n;break
        out.append((h,nmin))
out.sort()
for h,n in out[::max(1,len(out)//60)]:
    rho=h+np.sqrt(1+h*h)
    print(f"h={h:.3f} rho={rho:.3f} nmin={n} K={(n or 99)*np.log(rho):.2f}")
Ks=[(n or 99)*np.log(h+np.sqrt(1+h*h)) for h,n in out if h>0.3]
print("max K (h>0.3):", max(Ks), "count", len(out))
for lo,hi in [(0.3,0.6),(0.6,1),(1,2),(2,4),(4,10),(10,100)]:
    ks=[(n or 99)*np.log(h+np.sqrt(1+h*h)) for h,n in out if lo<=h<hi]
    if ks: print(lo,hi,"max K",max(ks),"n",len(ks))

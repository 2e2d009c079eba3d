//! The edge-pair integral of the contour form of the view factor, in closed form.
//!
//! By Stokes' theorem applied twice (Sparrow 1963), the exchange factor of two planar
//! polygons A and B that see each other wholly is
//!
//! ```text
//! A_A F_AB = (1/π) ∫_A ∫_B cos θ_a cos θ_b / r² dA dB = (1/4π) Σ_{edges i of A, j of B} I_ij,
//! I_ij = ∫_{e_i} ∫_{e_j} ln r² (da · db),
//! ```
//!
//! with both contours counter-clockwise about their own normals (which face each other). [`edge_pair`] evaluates
//! I_ij exactly (Narayanaswamy 2015, eqs. 22–23; Schröder & Hanrahan 1993):
//!
//! - **skew edges** (directions ŝ, l̂ with cos α = ŝ·l̂, sin α = |ŝ×l̂| > 0): with s, l measured
//!   from the closest points of the two lines and d their distance,
//!   r² = s² + l² − 2 s l cos α + d², and I = cos α · Σ_corners ±G(s, l) with
//!
//!   ```text
//!   G = −(½cos α (s²+l²) − s l) ln r² − s k_s atan2(k_s, l − s cos α) − l k_l atan2(k_l, s − l cos α)
//!       − 3 s l − (d²/sin α) [B(u − v, α) − B(−(u + v), π − α)],
//!   k_s = (s² sin²α + d²)^{1/2},  u = asinh(s sin α/d),  v = asinh(l sin α/d),
//!   B(x, θ) = Im Li₂(e^{x+iθ}) − ½Cl₂(2θ)
//!           = x ω + ½[Cl₂(2ω) − Cl₂(2ω + 2θ)],  ω = atan2(e^x sin θ, 1 − e^x cos θ)   (x ≤ 0),
//!   B(x, θ) = B(−x, θ) + x (π − θ)   (x > 0, the inversion Li₂(z) + Li₂(1/z) = −π²/6 − ½ln²(−z)),
//!   ```
//!
//!   ∂²G/∂s∂l = ln r² (checked against a Gauss product rule in `tests/viewfactor.rs`). The
//!   pair of dilogarithms of Narayanaswamy's eq. (22b) with arguments w/p and p/w is one
//!   dilogarithm here by the inversion formula (the ln(w/p) it leaves is a function of s plus
//!   one of l, which the corner sum cancels), and ½Cl₂(2α) is dropped for the same reason.
//!   With d = 0 (intersecting lines: coplanar edges, a shared vertex) the dilogarithm term
//!   vanishes and is skipped; 0·ln 0 = 0 at a shared vertex.
//! - **parallel edges** (sin α = 0): both parametrised along ŝ, t on the second edge, x = s − t,
//!   I = ŝ·l̂ Σ_corners ±(−Φ(s − t)) with Φ(x) = ½(x² − d²) ln(x² + d²) − (3/2) x² + 2 d x atan(x/d)
//!   (Φ'' = ln(x² + d²); d = 0: collinear edges, a shared edge).
//!
//! Every term is also added up in absolute value, with the conditioning of the dilogarithm
//! near its branch point, into an error scale ([`EdgePair::scale`]), which is what the
//! driver uses to decide whether f64 is enough (nearly parallel skew edges make d²/sin α
//! large; far-apart polygons make the terms much larger than their sum). For skew edges the
//! sum of the terms' magnitudes is not enough: the closest points s*, l* of the two lines are
//! computed with an absolute error of about ε|w₀|/sin²α, and the corner sum is sensitive to
//! them, so the f64 error grows as fast as 1/sin²α beyond ε·Σ|term|; and the factor cos α
//! carries an error of 3ε. The scale is therefore (2 + 4/sin²α)·|cos α|·Σ|term| + 3|Σ ± G|,
//! and infinite when the value is not finite (f64 overflows in the dilogarithm terms of
//! edges within about 1e-7 rad of parallel). The factors are measured, not derived: on two
//! sets of 60 000 random edge pairs (half of them within 1e-8–1 rad of parallel, 1e-3–5
//! apart) the f64 error against 300 bits reached 0.50 and 0.16 of ε·scale (and 3·10⁵ times
//! ε·Σ|term| without the factors);
//! `tests/viewfactor_routes.rs` repeats the check on 6 000.

use crate::geometry::{V3, cross, dot, norm, sub};
use crate::precision::Real;
use crate::special::cl2;
use std::any::Any;

/// Cl₂ at the precision of R: the flat f64 series ([`super::clausen`]) for f64.
#[inline]
fn clausen<R: Real>(x: &R) -> R {
    if let Some(v) = (x as &dyn Any).downcast_ref::<f64>() {
        let r = super::clausen::cl2(*v);
        return (&r as &dyn Any)
            .downcast_ref::<R>()
            .expect("R is f64")
            .clone();
    }
    cl2(x)
}

/// One edge-pair integral I_ij and the scale of its terms (Σ |term|, f64).
#[derive(Clone, Debug)]
pub struct EdgePair<R> {
    pub value: R,
    pub scale: f64,
}

/// 0·ln 0 = 0: `coef · ln(x)` that is 0 when the coefficient is.
fn xlogy<R: Real>(coef: &R, y: &R) -> R {
    if coef.is_zero() {
        R::zero()
    } else {
        coef.clone() * y.ln()
    }
}

/// asinh(y), accurate for small |y| and without overflow for huge |y|.
fn asinh<R: Real>(y: &R) -> R {
    let a = y.abs();
    let r = if a.to_f64() > 1e150 {
        (a.clone() + &a).ln()
    } else {
        let a2 = a.sqr();
        (a.clone() + a2.clone() / ((R::one() + &a2).sqrt() + R::one())).ln_1p()
    };
    if *y < R::zero() { -r } else { r }
}

/// B(x, θ) = Im Li₂(e^{x+iθ}) − ½Cl₂(2θ) for 0 < θ < π (sin θ, cos θ given), and its error
/// scale.
fn b_fn<R: Real>(x: &R, theta: &R, sin_t: &R, cos_t: &R, pi: &R) -> (R, f64) {
    if *x > R::zero() {
        let (b, e) = b_fn(&-x.clone(), theta, sin_t, cos_t, pi);
        let extra = x.clone() * (pi.clone() - theta);
        let es = e + extra.abs().to_f64();
        return (b + extra, es);
    }
    let r = x.exp();
    if r.is_zero() {
        return (R::zero(), 1.0);
    }
    let y = r.clone() * sin_t;
    let xx = R::one() - r * cos_t;
    let omega = y.atan2(&xx);
    let two_omega = omega.clone() + &omega;
    let t1 = x.clone() * &omega;
    let c1 = clausen(&two_omega);
    let c2 = clausen(&(two_omega + theta + theta));
    let v = t1.clone() + (c1 - c2).ldexp(-1);
    // |1 − z| small: ω and the Clausen values are ill-conditioned there (Li₂'s log singularity)
    let dist = y.hypot(&xx).to_f64();
    let cond = 1.0 + 1.0 / dist.max(1e-300);
    let es = (t1.abs().to_f64() + 2.0 + x.abs().to_f64()) * cond;
    (v, es)
}

/// I = ∫_{a0→a1} ∫_{b0→b1} ln r² (da·db), exactly (see the module docs).
pub fn edge_pair<R: Real>(a0: &V3<R>, a1: &V3<R>, b0: &V3<R>, b1: &V3<R>) -> EdgePair<R> {
    let ea = sub(a1, a0);
    let eb = sub(b1, b0);
    let la = norm(&ea);
    let lb = norm(&eb);
    if la.is_zero() || lb.is_zero() {
        return EdgePair {
            value: R::zero(),
            scale: 0.0,
        };
    }
    let u = [
        ea[0].clone() / &la,
        ea[1].clone() / &la,
        ea[2].clone() / &la,
    ];
    let v = [
        eb[0].clone() / &lb,
        eb[1].clone() / &lb,
        eb[2].clone() / &lb,
    ];
    let c = dot(&u, &v);
    let n = cross(&u, &v);
    let sin2 = dot(&n, &n);
    let sg = sin2.sqrt();
    let w0 = sub(a0, b0);
    if sg <= R::epsilon() {
        return parallel(&u, &la, a0, b0, b1);
    }
    // closest points of the two lines: a0 + s* u and b0 + l* v
    let du = dot(&u, &w0);
    let dv = dot(&v, &w0);
    let s_star = (c.clone() * &dv - &du) / &sin2;
    let l_star = (dv - c.clone() * &du) / &sin2;
    let d = (dot(&w0, &n) / &sg).abs();
    let s = [-s_star.clone(), la - &s_star];
    let l = [-l_star.clone(), lb - &l_star];
    let pi = R::pi();
    let alpha = sg.atan2(&c);
    let beta = pi.clone() - &alpha;
    let d2 = d.sqr();
    let with_dilog = !d.is_zero();
    let (us, vs) = if with_dilog {
        let k = sg.clone() / &d;
        (
            [asinh(&(s[0].clone() * &k)), asinh(&(s[1].clone() * &k))],
            [asinh(&(l[0].clone() * &k)), asinh(&(l[1].clone() * &k))],
        )
    } else {
        ([R::zero(), R::zero()], [R::zero(), R::zero()])
    };
    let dcoef = d2.clone() / &sg;
    let ks: Vec<R> = s.iter().map(|x| (x.sqr() * &sin2 + &d2).sqrt()).collect();
    let kl: Vec<R> = l.iter().map(|x| (x.sqr() * &sin2 + &d2).sqrt()).collect();
    let mut total = R::zero();
    let mut scale = 0.0f64;
    for (i, si) in s.iter().enumerate() {
        for (j, lj) in l.iter().enumerate() {
            let sl = si.clone() * lj;
            let r2 = si.sqr() + lj.sqr() - (sl.clone() + &sl) * &c + &d2;
            let coef = (si.sqr() + lj.sqr()) * &c * R::from_f64(0.5) - &sl;
            let t_log = -xlogy(&coef, &r2);
            let t_s = -(si.clone() * &ks[i]) * ks[i].atan2(&(lj.clone() - si.clone() * &c));
            let t_l = -(lj.clone() * &kl[j]) * kl[j].atan2(&(si.clone() - lj.clone() * &c));
            let t_sl = -(sl.clone() * R::from_f64(3.0));
            let mut g = t_log.clone() + &t_s + &t_l + &t_sl;
            scale += t_log.abs().to_f64()
                + t_s.abs().to_f64()
                + t_l.abs().to_f64()
                + t_sl.abs().to_f64();
            if with_dilog {
                let (b1v, e1) = b_fn(&(us[i].clone() - &vs[j]), &alpha, &sg, &c, &pi);
                let (b2v, e2) = b_fn(&-(us[i].clone() + &vs[j]), &beta, &sg, &-c.clone(), &pi);
                let t_d = dcoef.clone() * (b1v - b2v);
                g -= &t_d;
                scale += dcoef.to_f64() * (e1 + e2) + t_d.abs().to_f64();
            }
            if (i + j) % 2 == 0 {
                total += g;
            } else {
                total -= g;
            }
        }
    }
    // the terms' magnitudes times the sensitivity to the rounding of the closest points
    // (which grows as 1/sin²α: module docs), and the rounding of cos α itself
    let sg = sg.to_f64();
    let scale = scale * c.abs().to_f64() * (2.0 + 4.0 / (sg * sg)) + 3.0 * total.abs().to_f64();
    let value = total * &c;
    let scale = if value.is_finite() {
        scale
    } else {
        f64::INFINITY
    };
    EdgePair { value, scale }
}

/// Parallel (or antiparallel) edges: both along u, the second from t0 to t1.
fn parallel<R: Real>(u: &V3<R>, la: &R, a0: &V3<R>, b0: &V3<R>, b1: &V3<R>) -> EdgePair<R> {
    let t0 = dot(&sub(b0, a0), u);
    let t1 = dot(&sub(b1, a0), u);
    // distance of the second line from the first: the mean over both ends (equal in exact
    // arithmetic for exactly parallel lines)
    let dist = |p: &V3<R>, t: &R| -> R {
        let w = sub(p, a0);
        let q = [
            w[0].clone() - u[0].clone() * t,
            w[1].clone() - u[1].clone() * t,
            w[2].clone() - u[2].clone() * t,
        ];
        norm(&q)
    };
    let d = (dist(b0, &t0) + dist(b1, &t1)).ldexp(-1);
    let d2 = d.sqr();
    let phi = |x: R| -> (R, f64) {
        let x2 = x.sqr();
        let r2 = x2.clone() + &d2;
        let t1 = xlogy(&((x2.clone() - &d2).ldexp(-1)), &r2);
        let t2 = -(x2 * R::from_f64(1.5));
        let t3 = if d.is_zero() {
            R::zero()
        } else {
            (d.clone() * &x).ldexp(1) * (x / &d).atan()
        };
        let sc = t1.abs().to_f64() + t2.abs().to_f64() + t3.abs().to_f64();
        (t1 + t2 + t3, sc)
    };
    let s = [R::zero(), la.clone()];
    let t = [t0, t1];
    let mut total = R::zero();
    let mut scale = 0.0;
    for (i, si) in s.iter().enumerate() {
        for (j, tj) in t.iter().enumerate() {
            let (p, sc) = phi(si.clone() - tj);
            scale += sc;
            // corner sign (+ − − +) of the primitive −Φ(s − t)
            if (i + j) % 2 == 0 {
                total -= p;
            } else {
                total += p;
            }
        }
    }
    // db = u dt along the parametrisation t0 → t1, so da·db = ds dt (no factor ŝ·l̂)
    EdgePair {
        value: total,
        scale,
    }
}

//! The three edges of the standard triangle (0,0) → (a,0) → (a,b) → (0,0) seen from the
//! projected point P = (x, y): for each edge its outward normal ν, direction τ, signed distance
//! h = ν·(Q − P) (> 0 when P is on the triangle's side of the edge line), and the coordinates
//! t₁ < t₂ of its end points along τ, measured from the foot of the perpendicular from P.
//!
//! On an edge, D = (ξ−x)² + (η−y)² + z² = s² + t² with s² = h² + z²; every closed form in
//! [`super::stable`] and [`super::paper`] is a sum over these edges (divergence theorem applied
//! to eq. 49). The quantities are formed directly from x, y, a, b (no subtraction of
//! transformed vertex coordinates), so h is exact on the axis-parallel edges.

use super::query::Query;
use crate::precision::Real;

#[derive(Clone, Debug)]
pub struct Edge<R> {
    pub nu_u: R,
    pub nu_v: R,
    pub tau_u: R,
    pub tau_v: R,
    /// Signed distance from P to the edge line (> 0 inside).
    pub h: R,
    /// Start and end coordinates along τ, from the foot of the perpendicular.
    pub t1: R,
    pub t2: R,
    /// Edge length t₂ − t₁ (known exactly: a, b or √(a²+b²)).
    pub len: R,
}

#[derive(Clone, Debug)]
pub struct Edges<R> {
    pub edges: [Edge<R>; 3],
}

impl<R: Real> Edges<R> {
    pub fn new(q: &Query<R>) -> Self {
        let (a, b, x, y) = (&q.a, &q.b, &q.x, &q.y);
        let l = a.hypot(b);
        // 1/ℓ as a double-double in f64: the hypotenuse's ν, τ, h and t are each rounded
        // once from it (with 1/ℓ rounded first they carried up to 2 ulps, and a degree-3
        // coefficient τ_η³ of the recursion's boundary integrals 6: beside the right angle of
        // a tall triangle, where the hypotenuse's ∮ η³ν_ξ/D cancels the vertical edge's by
        // 36, H_{1,3,4} was off by 1.5e-14; see [`Query::hyp_h`])
        let il = R::recip_hypot(a, b);
        let m = |v: R| R::mul_hi_lo(&v, &il);
        let bottom = Edge {
            nu_u: R::zero(),
            nu_v: -R::one(),
            tau_u: R::one(),
            tau_v: R::zero(),
            h: y.clone(),
            t1: -x.clone(),
            t2: a.clone() - x,
            len: a.clone(),
        };
        let vertical = Edge {
            nu_u: R::one(),
            nu_v: R::zero(),
            tau_u: R::zero(),
            tau_v: R::one(),
            h: a.clone() - x,
            t1: -y.clone(),
            t2: b.clone() - y,
            len: b.clone(),
        };
        let hyp = Edge {
            nu_u: -m(b.clone()),
            nu_v: m(a.clone()),
            tau_u: -m(a.clone()),
            tau_v: -m(b.clone()),
            h: q.hyp_h_with(&il),
            t1: -m(a.clone() * (a.clone() - x) + b.clone() * (b.clone() - y)),
            t2: m(a.clone() * x + b.clone() * y),
            len: l,
        };
        Edges {
            edges: [bottom, vertical, hyp],
        }
    }

    /// The angle Ω subtended at P by the triangle, exactly: 2π inside, π on an edge, the
    /// interior angle at a vertex, 0 outside. Decided from the signs of the edges' h, the same
    /// numbers the edge sums use, so that the two are consistent.
    pub fn subtended_angle(&self, q: &Query<R>) -> R {
        let [e0, e1, e2] = &self.edges;
        let zero = R::zero();
        if e0.h < zero || e1.h < zero || e2.h < zero {
            return zero;
        }
        let on = [e0.h.is_zero(), e1.h.is_zero(), e2.h.is_zero()];
        match on {
            [false, false, false] => R::pi().ldexp(1),
            [true, false, false] | [false, true, false] | [false, false, true] => R::pi(),
            [true, false, true] => q.b.atan2(&q.a), // vertex (0, 0)
            [true, true, false] => R::pi().ldexp(-1), // vertex (a, 0)
            [false, true, true] => q.a.atan2(&q.b), // vertex (a, b)
            [true, true, true] => zero,             // impossible for a > 0, b > 0
        }
    }
}

/// atan(w)/w without 0/0: atan is accurate to a few ulps *relative* for every w, so the
/// quotient is too; only where w² is below the unit roundoff is the series 1 − w²/3 used
/// (its next term, w⁴/5, is then below eps²).
pub fn atanc<R: Real>(w: &R) -> R {
    let w2 = w.sqr();
    if w2 < R::epsilon() {
        R::one() - w2 / R::from_f64(3.0)
    } else {
        w.atan() / w
    }
}

/// atan2(y, x) for y ≥ 0, through one division and atan (glibc's atan2 costs about three
/// atans, and the edge sums call it on every edge).
pub fn upper_angle<R: Real>(y: &R, x: &R) -> R {
    if *x > R::zero() {
        (y.clone() / x).atan()
    } else if *x < R::zero() {
        R::pi() - (y.clone() / (-x.clone())).atan()
    } else {
        R::pi().ldexp(-1)
    }
}

/// ∫_{t₁}^{t₂} dt / (s² + t²) for an edge, without subtracting two arctangents:
/// (1/s)·atan2(s·len, s² + t₁t₂); finite (len/(t₁t₂)) when s = 0 and P's foot is off the edge.
/// With w = s·len/c ≥ 1 it is atan(w)/s: len/c alone overflows where c = s² + t₁t₂ is
/// subnormal (P within ~1e-154 of an edge's end at z = 0: len/c·atanc(w) was ∞·0, and
/// H_{1,0,2} NaN, beside the vertex (0, 0) of a unit triangle, tests/hostile.rs).
pub fn line_a<R: Real>(s: &R, e: &Edge<R>) -> R {
    let c = s.sqr() + e.t1.clone() * &e.t2;
    if c > R::zero() {
        let w = s.clone() * &e.len / &c;
        if w >= R::one() {
            return w.atan() / s;
        }
        e.len.clone() / c * atanc(&w)
    } else {
        // the foot of the perpendicular lies on the edge: s > 0 here (validated input)
        let ang = upper_angle(&(s.clone() * &e.len), &c);
        ang / s
    }
}

/// ln((s² + t₂²)/(s² + t₁²)) = ∫ 2t dt/(s² + t²), as ln1p of a quotient with t₂² − t₁² = len·(t₁+t₂).
pub fn line_b<R: Real>(s2: &R, e: &Edge<R>) -> R {
    let d1 = s2.clone() + e.t1.sqr();
    let d2 = s2.clone() + e.t2.sqr();
    let diff = e.len.clone() * (e.t1.clone() + &e.t2); // d2 − d1, without cancellation
    // ln1p of a non-negative argument only, so that no digits are lost near −1
    if d2 >= d1 {
        (diff / d1).ln_1p()
    } else {
        -((-diff) / d2).ln_1p()
    }
}

/// Σ_{k≥1} (−1)^{k+1} c_k x^{2k+1}, for the odd series below (|x| ≤ 1), with
/// `ratio(k)` = c_{k+1}/c_k; the first coefficient is c₁.
fn odd_series<R: Real>(x: &R, c1: R, ratio: impl Fn(i64) -> R) -> R {
    let x2 = x.sqr();
    let eps = R::epsilon();
    let mut term = c1 * x * &x2;
    let mut sum = R::zero();
    for k in 1..10_000i64 {
        sum += &term;
        if term.abs() <= eps.clone() * sum.abs() * R::from_f64(0.25) {
            break;
        }
        term = -(term * &x2 * ratio(k));
    }
    sum
}

/// β − sin β, without cancellation for small β (β³/6 − β⁵/120 + …).
pub(crate) fn x_minus_sin<R: Real>(x: &R) -> R {
    if x.abs() > R::one() {
        return x.clone() - x.sin();
    }
    // c_k = 1/(2k+1)!
    odd_series(x, R::one() / R::from_i64(6), |k| {
        R::one() / R::from_i64((2 * k + 2) * (2 * k + 3))
    })
}

/// sin β − β cos β, without cancellation for small β (β³/3 − β⁵/30 + …).
fn sin_minus_x_cos<R: Real>(x: &R) -> R {
    if x.abs() > R::one() {
        return x.sin() - x.clone() * x.cos();
    }
    // c_k = 2k/(2k+1)!
    odd_series(x, R::one() / R::from_i64(3), |k| {
        R::from_i64(k + 1) / (R::from_i64(k) * R::from_i64((2 * k + 2) * (2 * k + 3)))
    })
}

/// 1 − sin(x)/x, without cancellation for small x.
fn one_minus_sinc<R: Real>(x: &R) -> R {
    if x.is_zero() {
        R::zero()
    } else {
        x_minus_sin(x) / x
    }
}

/// atanc(q₀) − atanc(q₂) for 0 ≤ q₀, q₂ ≤ ¾, given dq = q₀ − q₂ formed without cancellation:
/// atanc(√u) = Σ (−u)^k/(2k+1), whose divided difference in u is the series
/// Σ_{k≥1} (−1)^k h_{k−1}(u₀, u₂)/(2k+1) (h the complete homogeneous polynomials), times
/// u₀ − u₂ = dq·(q₀ + q₂). The terms fall at least as fast as k·(9/16)^k.
fn atanc_difference<R: Real>(q0: &R, q2: &R, dq: &R) -> R {
    let (u0, u2) = (q0.sqr(), q2.sqr());
    let eps = R::epsilon();
    let mut h = R::one(); // h_{k−1}
    let mut u2k = R::one(); // u₂^{k−1}
    let mut sum = R::zero();
    for k in 1..10_000i64 {
        let term = h.clone() / R::from_i64(2 * k + 1);
        if k % 2 == 1 {
            sum -= &term;
        } else {
            sum += &term;
        }
        if term.abs() <= eps.clone() * sum.abs() * R::from_f64(0.25) {
            break;
        }
        u2k *= &u2;
        h = h * &u0 + &u2k;
    }
    dq.clone() * (q0.clone() + q2) * sum
}

/// ∫_ℓ^∞ dr/((r − c)² + s²) = atan2(s, e)/s with e = ℓ − c (1/e when s = 0, e > 0).
fn tail<R: Real>(s: &R, e: &R) -> R {
    if s.is_zero() {
        R::one() / e
    } else {
        s.atan2(e) / s
    }
}

/// Two edges of the triangle leaving one vertex V at a small angle: a short edge p (length ℓ)
/// and the hypotenuse h (length L = ℓ + `l_extra`), seen from P (z above the plane).
///
/// For P near V their line integrals A = ∫ dl/D are nearly equal (the moment J along the
/// direction that separates the two edges takes their difference, which can be smaller by the
/// square of the wedge angle). [`WedgePair::difference`] forms A_p − A_h without subtracting
/// the two. Along an edge from V, D = r² − 2rc + ρ² with c = (P − V)·τ and ρ² = |P−V|² + z²
/// shared by both edges; s² = ρ² − c². The fields are that c, s for each edge, ρ², the
/// difference δ = c_p − c_h (formed from the geometry, not by subtracting), ℓ and L − ℓ.
#[derive(Clone, Debug)]
pub struct WedgePair<R> {
    pub cp: R,
    pub ch: R,
    pub sp: R,
    pub sh: R,
    pub rho2: R,
    pub delta: R,
    pub l: R,
    pub l_extra: R,
}

impl<R: Real> WedgePair<R> {
    /// Where [`Self::difference`] is valid: P's foot on each edge's line not beyond the edge's
    /// far end (so that a whole ray's V is finite), and P (lifted by z) within 2ℓ of V.
    pub fn applies(&self) -> bool {
        self.cp <= self.l
            && self.ch <= self.l.clone() + &self.l_extra
            && self.rho2 <= self.l.sqr().ldexp(2)
    }

    /// A_p − A_h, with A_e = ∫_e dl/D, as sums of differences each formed analytically.
    ///
    /// With the two edges cut to the common length ℓ, A_e = V_e − T_e, V_e = ∫_0^∞ dr/D the
    /// integral along the whole ray and T_e = ∫_ℓ^∞ dr/D its tail; what is left of the
    /// hypotenuse, S = ∫_ℓ^L dr/D_h, is small and positive. So A_p − A_h = (V_p − V_h) −
    /// (T_p − T_h) − S, where:
    ///
    /// - V = β/s = k(β)/ρ, β = atan2(s, −c) the angle of the lifted point (−c, s) on the circle
    ///   of radius ρ and k(β) = β/sin β. The two points' angle difference Δ = β_h − β_p comes
    ///   from their cross and dot products, −δ(2ρ² − g)/(s_p + s_h) and ρ² − g with
    ///   g = ½|(c_p,s_p) − (c_h,s_h)|² = ½(δ² + σ²), σ = s_p − s_h = −δ(c_p+c_h)/(s_p+s_h); and
    ///   k(β_p) − k(β_h) = N/(sin β_p sin β_h) with N = β_p sin β_h − β_h sin β_p =
    ///   −2β_p sin β_p sin²(Δ/2) − Δ·[m(β_p) + β_p cos β_p (1 − sinc Δ)], m(β) = sin β − β cos β
    ///   (each piece by its series where small).
    /// - T = γ/s with γ = atan2(s, e) the angle at the far end, e = ℓ − c, and
    ///   s_p e_h − s_h e_p = δ(2ρ² − g − ℓ(c_p + c_h))/(s_p + s_h). Both far ends at a small
    ///   angle (q = s/e ≤ ¾): T = atanc(q)/e, 1/e_p − 1/e_h = δ/(e_p e_h) and
    ///   q_p − q_h = (s_p e_h − s_h e_p)/(e_p e_h) into `atanc_difference`. Both at a wide
    ///   angle (q ≥ ½): γ_p − γ_h = atan2(s_p e_h − s_h e_p, e_p e_h + s_p s_h) and
    ///   T_p − T_h = [(γ_p − γ_h)·s_h − γ_h·σ]/(s_p s_h). One of each: the plain difference,
    ///   which then does not cancel.
    /// - S like [`line_a`].
    ///
    /// Valid where [`Self::applies`], for input that passed validation (not both s are 0).
    pub fn difference(&self) -> R {
        let (cp, ch, sp, sh) = (&self.cp, &self.ch, &self.sp, &self.sh);
        let (rho2, delta, l) = (&self.rho2, &self.delta, &self.l);
        let rho = rho2.sqrt();
        let ssum = sp.clone() + sh;
        let csum = cp.clone() + ch;
        let sigma = -(delta.clone() * &csum) / &ssum;
        let g = (delta.sqr() + sigma.sqr()).ldexp(-1);
        let two_rho2_g = rho2.ldexp(1) - &g;
        // whole rays: V_p − V_h
        let bp = sp.atan2(&(-cp.clone()));
        let dv = if sp.is_zero() || sh.is_zero() {
            // a lifted point on its ray's backward extension (z = 0): k(β) = 1, V = 1/ρ there
            let bh = sh.atan2(&(-ch.clone()));
            let vm1 = |b: &R, s: &R| {
                if s.is_zero() {
                    R::zero()
                } else {
                    x_minus_sin(b) / s
                }
            };
            vm1(&bp, sp) - vm1(&bh, sh)
        } else {
            let cross = -(delta.clone() * &two_rho2_g) / &ssum;
            let dot = rho2.clone() - &g;
            let d = cross.atan2(&dot); // β_h − β_p
            // N is antisymmetric in (p, h): expand about the smaller angle, so that Δ ≥ 0
            // and the terms of N share their sign
            let (n, flip) = if d >= R::zero() {
                (wedge_n(&bp, sp, cp, &rho, &d), false)
            } else {
                let bh = sh.atan2(&(-ch.clone()));
                (wedge_n(&bh, sh, ch, &rho, &(-d)), true)
            };
            let n = if flip { -n } else { n };
            n * rho / (sp.clone() * sh)
        };
        // tails beyond ℓ: T_p − T_h, T = γ/s with γ = atan2(s, e), e = ℓ − c
        let (ep, eh) = (l.clone() - cp, l.clone() - ch);
        // s_p e_h − s_h e_p, the cross product that γ_p − γ_h and q_p − q_h share
        let cross_t = delta.clone() * (two_rho2_g - l.clone() * &csum) / &ssum;
        let (half, three_quarters) = (R::from_f64(0.5), R::from_f64(0.75));
        let dt = if *sp <= three_quarters.clone() * &ep && *sh <= three_quarters * &eh {
            // both far ends seen at a small angle: T = atanc(q)/e, q = s/e ≤ ¾
            let epeh = ep.clone() * &eh;
            let (qp, qh) = (sp.clone() / &ep, sh.clone() / &eh);
            let dq = cross_t / &epeh;
            delta.clone() * atanc(&qp) / &epeh + atanc_difference(&qp, &qh, &dq) / &eh
        } else if *sp >= half.clone() * &ep && *sh >= half * &eh {
            // both at a wide angle (s ≥ e/2, so s > 0): (γ_p − γ_h)/s_p + γ_h·(1/s_p − 1/s_h),
            // γ_p − γ_h = atan2(s_p e_h − s_h e_p, e_p e_h + s_p s_h)
            let dg = cross_t.atan2(&(ep.clone() * &eh + sp.clone() * sh));
            let gh = sh.atan2(&eh);
            (dg * sh - gh * &sigma) / (sp.clone() * sh)
        } else {
            // one q below ½ and the other above ¾: the two T differ by at least a fifteenth
            tail(sp, &ep) - tail(sh, &eh)
        };
        // the rest of the hypotenuse, ℓ ≤ r ≤ L, as in [`line_a`] (t₁ = −e_h, t₂ = L − c_h)
        let c = sh.sqr() + eh.clone() * (eh + &self.l_extra);
        let rest = if c > R::zero() {
            self.l_extra.clone() / &c * atanc(&(sh.clone() * &self.l_extra / &c))
        } else {
            // P's foot on this last piece: s_h > 0 (validated input)
            (R::pi() - (sh.clone() * &self.l_extra).atan2(&(-c))) / sh
        };
        dv - dt - rest
    }
}

/// N = β sin(β + Δ) − (β + Δ) sin β for the lifted point at angle β (s = ρ sin β,
/// c = −ρ cos β) and Δ ≥ 0, as −2β sin β sin²(Δ/2) − Δ·[m(β) + β cos β (1 − sinc Δ)]:
/// for β ≤ π/2 every term is ≤ 0, and beyond it the one positive term is at most a third of
/// the others (Δ ≤ π − β), so the sum does not cancel.
fn wedge_n<R: Real>(beta: &R, s: &R, c: &R, rho: &R, d: &R) -> R {
    let (sinb, cosb) = (s.clone() / rho, -(c.clone() / rho));
    let sh2 = d.ldexp(-1).sin().sqr();
    -(beta.clone() * &sinb * sh2).ldexp(1)
        - d.clone() * (sin_minus_x_cos(beta) + beta.clone() * cosb * one_minus_sinc(d))
}

impl<R: Real> Edges<R> {
    /// The bottom edge and the hypotenuse, leaving V0 = (0, 0) at the angle atan(b/a).
    pub fn pair_at_v0(&self, q: &Query<R>) -> WedgePair<R> {
        let [bottom, _, hyp] = &self.edges;
        let (a, b, x, y, z) = (&q.a, &q.b, &q.x, &q.y, &q.z);
        let l = &hyp.len;
        let lpa = l.clone() + a;
        let z2 = z.sqr();
        WedgePair {
            cp: x.clone(),
            ch: hyp.t2.clone(),
            sp: bottom.h.hypot(z),
            sh: hyp.h.hypot(z),
            rho2: x.sqr() + y.sqr() + z2,
            // x − (ax + by)/L = b·(x·b/(L + a) − y)/L
            delta: b.clone() * (x.clone() * b / &lpa - y) / l,
            l: a.clone(),
            l_extra: b.sqr() / lpa,
        }
    }

    /// The vertical edge and the hypotenuse, leaving V2 = (a, b) at the angle atan(a/b).
    pub fn pair_at_v2(&self, q: &Query<R>) -> WedgePair<R> {
        let [_, vertical, hyp] = &self.edges;
        let (a, b, z) = (&q.a, &q.b, &q.z);
        let l = &hyp.len;
        let lpb = l.clone() + b;
        let z2 = z.sqr();
        // P − V2 = (x − a, y − b); the vertical edge runs along −η from V2, the hypotenuse
        // along −(a, b)/L
        let (dx, dy) = (vertical.h.clone(), vertical.t2.clone()); // a − x, b − y
        WedgePair {
            cp: dy.clone(),
            ch: -hyp.t1.clone(),
            sp: dx.hypot(z),
            sh: hyp.h.hypot(z),
            rho2: dx.sqr() + dy.sqr() + z2,
            // (b − y) − (a(a − x) + b(b − y))/L = a·((b − y)·a/(L + b) − (a − x))/L
            delta: a.clone() * (dy * a / &lpb - dx) / l,
            l: b.clone(),
            l_extra: a.sqr() / lpb,
        }
    }
}

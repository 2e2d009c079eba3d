//! Stable closed forms of H_{0,0}, H_{1,0}, H_{0,1}, H_{1,1} (p = 4), the default.
//!
//! With (u, v) = (ξ − x, η − y) and D = u² + v² + z², the divergence theorem turns eq. (49)
//! into sums over the edges of [`super::edges`]:
//!
//! - H_{0,0}: div((u,v)/D) = 2z²/D², so H_{0,0} = Σ_e h_e/(2z²) ∫_e dt/(s²+t²). Written this
//!   way (the paper's route) every edge term is O(1/z²) and they cancel for points off the
//!   triangle. Here each term is split exactly as
//!   `h/(z²s)·atan(t/s) = [1/z² − 1/(s(s+h))]·atan(t/h) − (h/s)·w·atanc(z²w)`,
//!   `w = t/((s+h)(hs+t²))`, so that the only 1/z² term is Ω/(2z²) with Ω the subtended angle,
//!   taken exactly (2π, π, a vertex angle, or 0) rather than as a sum of arctangents.
//! - J_{1,0} = ∫∫ u/D² = −½ ∮ ν_u/D dl and J_{0,1} = −½ ∮ ν_v/D dl (no 1/z² at all);
//!   J_{1,1} = ∫∫ uv/D² = −½ ∮ v ν_u/D dl. Where two edges meet at a small angle the terms of
//!   the two long edges nearly cancel; [`moments_about_p`] combines them analytically there.
//! - H_{1,0} = x H_{0,0} + J_{1,0}, H_{0,1} = y H_{0,0} + J_{0,1} (eq. 55 read the other way),
//!   H_{1,1} = xy H_{0,0} + x J_{0,1} + y J_{1,0} + J_{1,1} (eqs. 61–62).
//!
//! Line integrals along an edge use `atan2` of the whole difference and ln1p (see
//! [`super::edges::line_a`], [`super::edges::line_b`]), never a difference of two arctangents.

use super::edges::{Edge, Edges, WedgePair, line_a, line_b, upper_angle};
use super::query::{Moments, Query};
use crate::precision::Real;

/// H_{0,0,4} by the stable edge decomposition (input already validated).
///
/// P in the closed triangle: every edge term h_e·A_e/(2z²) is ≥ 0, so their sum (the
/// paper's own form) cannot cancel and is used as it is. P outside: Ω = 0 and
/// H_{0,0} = −½ Σ_e sgn(h_e)·E_e with E_e = |h| ∫_e dt / ((h²+t²)(s²+t²)) ≥ 0 (see [`edge_e`]).
pub fn h00<R: Real>(edges: &Edges<R>, q: &Query<R>) -> R {
    h00_and_magnitude(edges, q).0
}

/// [`h00`] and the sum of the magnitudes of its edge terms: their ratio is the condition
/// number of the edge sum (1 inside; beside a small-angle vertex, outside, 10–30).
pub fn h00_and_magnitude<R: Real>(edges: &Edges<R>, q: &Query<R>) -> (R, R) {
    h00_and_magnitude_with(edges, q, None)
}

/// [`h00_and_magnitude`] given each edge's [`line_a`] at s = √(h² + z²), where the caller
/// has them (the recursion's L₀): the same value, three arctangents fewer inside Δ.
pub fn h00_and_magnitude_with<R: Real>(
    edges: &Edges<R>,
    q: &Query<R>,
    l0: Option<&[R; 3]>,
) -> (R, R) {
    let z2 = q.z.sqr();
    let inside = edges.edges.iter().all(|e| e.h >= R::zero());
    let mut sum = R::zero();
    if inside {
        for (i, e) in edges.edges.iter().enumerate() {
            if !e.h.is_zero() {
                let a = match l0 {
                    Some(l) => l[i].clone(),
                    None => line_a(&e.h.hypot(&q.z), e),
                };
                sum += e.h.clone() * a;
            }
        }
        let v = sum / z2.ldexp(1);
        return (v.clone(), v);
    }
    let mut mag = R::zero();
    for e in &edges.edges {
        if e.h.is_zero() {
            continue; // P on this edge's line: the sub-triangle (P, edge) is degenerate
        }
        let term = edge_e(e, &q.z, &z2);
        mag += &term;
        if e.h > R::zero() {
            sum -= term;
        } else {
            sum += term;
        }
    }
    (sum.ldexp(-1), mag.ldexp(-1))
}

/// E = |h| ∫_{t₁}^{t₂} dt / ((h²+t²)(s²+t²)), the part of an edge's sub-triangle integral left
/// after its subtended angle's Δφ/(2z²) is taken out, by whichever of three forms does not
/// cancel:
/// - the foot of the perpendicular off the edge and s ≤ min|t|/2: the series
///   Σ_n (−1)^n e_n ∫ t^{−4−2n}, e_n = Σ_j h^{2j} s^{2(n−j)} (terms falling by ≥ 4 from
///   n ≈ 2: about 27 terms at the threshold in f64). Below it the third form would lose
///   ~1.5·(t/s)² to the cancellation of θ_s/(s(s+|h|)) against \[W\] (24 at t/s = 4, where
///   the threshold used to be: 68 ulps measured beside V0 on the hypotenuse's extension);
///   at t/s < 2 that factor is below 6;
/// - z ≥ |h|: (Δφ − |h| A_s)/z², with A_s = ∫ dt/(s²+t²);
/// - z < |h|: A_s·s/(s(s+|h|))… written as θ_s/(s(s+|h|)) + [W(t)], where θ_s = s·A_s,
///   W(t) = w·atanc(z²w), w = t/((s+|h|)(|h|s+t²)) (the exact split
///   atan(t/|h|) − atan(t/s) = atan(z²w)).
pub fn edge_e<R: Real>(e: &Edge<R>, z: &R, z2: &R) -> R {
    let ha = e.h.abs();
    let s2 = ha.sqr() + z2;
    let s = s2.sqrt();
    let tmin = e.t1.abs().min(e.t2.abs());
    let foot_off = e.t1.clone() * &e.t2 > R::zero();
    if foot_off && s.ldexp(1) <= tmin {
        let eps = R::epsilon();
        let h2 = ha.sqr();
        // e_n t^{−2n} for each end, by E_n = E_{n−1}·s²/t² + (h²/t²)^n: every factor ≤ ¼, so
        // nothing overflows however small t is (t^{−3−2n} itself would by n ≈ 25 at t ~ 1e-6)
        let (i1, i2) = (R::one() / &e.t1, R::one() / &e.t2);
        let (i1s, i2s) = (i1.sqr(), i2.sqr());
        let (c1, c2) = (i1 * &i1s, i2 * &i2s); // t^{−3}
        let (r1, r2) = (s2.clone() * &i1s, s2.clone() * &i2s); // s²/t²
        let (g1, g2) = (h2.clone() * i1s, h2 * i2s); // h²/t²
        let (mut e1, mut e2) = (R::one(), R::one());
        let (mut g1n, mut g2n) = (R::one(), R::one());
        let mut sum = R::zero();
        for n in 0..4000i64 {
            let term = (e1.clone() * &c1 - e2.clone() * &c2) / R::from_i64(3 + 2 * n);
            if n % 2 == 0 {
                sum += &term
            } else {
                sum -= &term
            }
            if term.abs() <= eps.clone() * sum.abs() {
                break;
            }
            g1n *= &g1;
            g2n *= &g2;
            e1 = e1 * &r1 + &g1n;
            e2 = e2 * &r2 + &g2n;
        }
        return ha * sum;
    }
    // (at min|t| < s/2 the third form's [W] is small against θ_s/(s(s+|h|)), and kept: the
    // series measured up to 6 ulps there, beside the vertex of an edge's extension)
    // and only where the series is short (r ≤ POISSON_MAX_R: at most 6 terms, one at
    // z = 0): each term costs three sines, and at r up to 0.172 the ~20 terms made the
    // degree-0 assembly at n = 4096 cost 91 ns per pair instead of 53 (`radcol report --page
    // performance`, same machine, quiet)
    if R::FIXED
        && foot_off
        && *z < ha
        && s <= tmin.ldexp(1)
        && ha.clone() * &s < e.t1.clone() * &e.t2
        && z2.clone() <= (s.clone() + &ha).sqr() * R::from_f64(POISSON_MAX_R)
    {
        return edge_e_poisson(&ha, &s, z2, e);
    }
    let theta_s = upper_angle(&(s.clone() * &e.len), &(s2.clone() + e.t1.clone() * &e.t2));
    if *z >= ha {
        let dphi = upper_angle(&(ha.clone() * &e.len), &(ha.sqr() + e.t1.clone() * &e.t2));
        return (dphi - ha * theta_s / &s) / z2;
    }
    let sph = s.clone() + &ha;
    let hs = ha * &s;
    // [W] = (atan(z²w₂) − atan(z²w₁))/z² as one arctangent: with |z²w| < 0.3 here (z < |h|),
    // atan A − atan B = atan((A − B)/(1 + AB)), and w₂ − w₁ =
    // len·(hs − t₁t₂)/((s+h)(hs+t₁²)(hs+t₂²)) is formed without subtracting the two.
    // one division for w₁, w₂ and w₂ − w₁, one for 1/(1 + z⁴w₁w₂)
    let (q1, q2) = (hs.clone() + e.t1.sqr(), hs.clone() + e.t2.sqr());
    let inv = R::one() / (sph.clone() * &q1 * &q2);
    let w1 = e.t1.clone() * &q2 * &inv;
    let w2 = e.t2.clone() * q1 * &inv;
    let dw = e.len.clone() * (hs - e.t1.clone() * &e.t2) * inv;
    let r = R::one() / (R::one() + z2.sqr() * w1 * w2);
    let d = z2.clone() * &dw * &r;
    // (w₂ − w₁)/(1 + z⁴w₁w₂)·atanc(d) = atan(d)/z², by its series where d is tiny
    let w_part = if d.sqr() < R::epsilon() {
        dw * r * (R::one() - d.sqr() / R::from_f64(3.0))
    } else {
        d.atan() / z2
    };
    theta_s / (s * sph) + w_part
}

/// Largest r = z²/(s+|h|)² at which [`edge_e`] takes [`edge_e_poisson`] (its terms fall by
/// r each: ≤ 6 terms to ε).
const POISSON_MAX_R: f64 = 1e-3;

/// [`edge_e`] for the foot of the perpendicular off the edge, z < |h| and t₁t₂ > |h|s, where
/// the third form's θ_s/(s(s+|h|)) and \[W\] (< 0 there) cancel: by up to 14× at
/// min|t| = 2s (z = 0, the series' threshold), 26 ulps measured on the hypotenuse beside the
/// vertex (a, b) at z = 0 (the hunts' H_{2,2,4} find, seed 5), 54 in a scan at z ≈ |h|.
///
/// With t = |h|·cot ψ, E = ∫ sin²ψ dψ/(h² + z² sin²ψ) over [ψ₂, ψ₁], ψᵢ = atan(|h|/|tᵢ|);
/// in x = 2ψ the denominator is ½(s+|h|)²(1 − 2r cos x + r²), r = (s−|h|)/(s+|h|) =
/// z²/(s+|h|)² ≤ 0.172, and the Poisson kernel's series gives
/// E = |h|/(s(s+|h|)²)·Σ_{m≥1} r^{m−1} B_m, B_m = ∫(1 − cos mx) dx ≥ 0: every term
/// non-negative. Each B_m = 2(mθ − sin mθ)/m + (4/m)·sin mθ·sin² mσ, θ = ψ₁ − ψ₂ (one
/// arctangent of the cross ratio), σ = (ψ₁ + ψ₂)/2; its second part is negative only where
/// mθ > π, and then smaller than the first. At z = 0 (r = 0) one term:
/// E = (θ − sin θ + 2 sin θ sin² σ)/(2h²).
fn edge_e_poisson<R: Real>(ha: &R, s: &R, z2: &R, e: &Edge<R>) -> R {
    let (ta, tb) = {
        let (a1, a2) = (e.t1.abs(), e.t2.abs());
        if a1 <= a2 { (a1, a2) } else { (a2, a1) }
    };
    let theta = (ha.clone() * &e.len / (ha.sqr() + e.t1.clone() * &e.t2)).atan();
    let sigma = ((ha.clone() / &ta).atan() + (ha.clone() / &tb).atan()).ldexp(-1);
    let sph = s.clone() + ha;
    let r = z2.clone() / sph.sqr();
    let eps = R::epsilon();
    let bound = theta.ldexp(2); // B_m ≤ 2·Δx = 4θ
    let mut sum = R::zero();
    let mut rm = R::one(); // r^{m−1}
    for m in 1..200i64 {
        let fm = R::from_i64(m);
        let mt = fm.clone() * &theta;
        let ms = (fm.clone() * &sigma).sin();
        let bm = (super::edges::x_minus_sin(&mt).ldexp(1) + (mt.sin() * ms.sqr()).ldexp(2)) / &fm;
        sum += rm.clone() * bm;
        rm *= &r;
        if rm.clone() * &bound <= eps.clone() * &sum * R::from_f64(0.25) {
            break;
        }
    }
    ha.clone() / (s.clone() * sph.sqr()) * sum
}

/// J_{1,0}, J_{0,1}, J_{1,1}: the moments about P, as line integrals (see the module comment).
///
/// J_{0,1} = ½(A_bottom − (a/L)·A_hyp) and J_{1,0} = −½(A_vertical − (b/L)·A_hyp), A_e the
/// edge integrals of [`line_a`]. Seen from near the vertex where the two edges meet at a small
/// angle θ (V0 of a flat triangle, V2 of a tall one) the two A are nearly equal and their
/// difference is smaller by up to ~θ². Wherever that difference loses more than two bits and
/// the pair's regrouping applies ([`WedgePair::applies`]), it is formed instead as
/// (A_p − A_hyp) + (1 − cos θ)·A_hyp, with A_p − A_hyp from [`WedgePair::difference`] and
/// 1 − a/L = b²/(L(L+a)), 1 − b/L = a²/(L(L+b)).
///
/// J_{1,1} = −¼(B_vertical + (b/L)²·B_hyp) + (ab/(2L²))·h_hyp·A_hyp, B_e = [`line_b`] the
/// logarithms ln(D(end)/D(start)). Since they sum to 0 around the triangle, the B part is also
/// ¼(B_bottom + (a/L)²·B_hyp); of the two, the one with the smaller terms is taken (near V2 of
/// a tall triangle the first cancels in ln D(V2), near V0 of a flat one the second in ln D(V0)).
pub fn moments_about_p<R: Real>(edges: &Edges<R>, q: &Query<R>) -> (R, R, R) {
    let z2 = q.z.sqr();
    let [bottom, vertical, hyp] = &edges.edges;
    let a_of = |e: &Edge<R>| line_a(&e.h.hypot(&q.z), e);
    let b_of = |e: &Edge<R>| line_b(&(e.h.sqr() + &z2), e);
    let (a_bot, a_vert, a_hyp) = (a_of(bottom), a_of(vertical), a_of(hyp));
    let l = &hyp.len;

    // A_p − cos θ·A_hyp, regrouped where the plain difference loses more than two bits
    let pair_sum = |a_p: &R, cos: &R, one_minus_cos: R, pair: &dyn Fn() -> WedgePair<R>| {
        let plain = a_p.clone() - cos.clone() * &a_hyp;
        if plain.abs().ldexp(2) < a_p.abs() {
            let pair = pair();
            if pair.applies() {
                return pair.difference() + one_minus_cos * &a_hyp;
            }
        }
        plain
    };
    let j01 = pair_sum(
        &a_bot,
        &hyp.nu_v, // a/L
        q.b.sqr() / (l.clone() * (l.clone() + &q.a)),
        &|| edges.pair_at_v0(q),
    );
    let j10 = -pair_sum(
        &a_vert,
        &(-hyp.nu_u.clone()), // b/L
        q.a.sqr() / (l.clone() * (l.clone() + &q.b)),
        &|| edges.pair_at_v2(q),
    );

    let (b_bot, b_vert, b_hyp) = (b_of(bottom), b_of(vertical), b_of(hyp));
    let l2 = l.sqr();
    let (a2, b2) = (q.a.sqr() / &l2, q.b.sqr() / &l2);
    let via_vertical = b_vert.abs() + b2.clone() * b_hyp.abs();
    let via_bottom = b_bot.abs() + a2.clone() * b_hyp.abs();
    let b_part = if via_bottom < via_vertical {
        b_bot + a2 * &b_hyp
    } else {
        -(b_vert + b2 * &b_hyp)
    };
    let j11 = b_part.ldexp(-2) + q.a.clone() * &q.b / &l2 * &hyp.h * &a_hyp.ldexp(-1);
    (j10.ldexp(-1), j01.ldexp(-1), j11)
}

/// All four moments by the stable closed form (input already validated).
pub fn moments<R: Real>(q: &Query<R>) -> Moments<R> {
    moments_and_about_p(q).0
}

/// The four H moments and the four moments about P (J00 = H00, J10, J01, J11), sharing the
/// edge geometry.
pub fn moments_and_about_p<R: Real>(q: &Query<R>) -> (Moments<R>, Moments<R>) {
    let (h, j, _) = moments_about_p_and_magnitude(q);
    (h, j)
}

/// [`moments_and_about_p`] and the magnitude of H_{0,0}'s edge terms
/// ([`h00_and_magnitude`]).
pub fn moments_about_p_and_magnitude<R: Real>(q: &Query<R>) -> (Moments<R>, Moments<R>, R) {
    let edges = Edges::new(q);
    let (h00, mag) = h00_and_magnitude(&edges, q);
    let (j10, j01, j11) = moments_about_p(&edges, q);
    let h10 = q.x.clone() * &h00 + &j10;
    let h01 = q.y.clone() * &h00 + &j01;
    let h11 = q.x.clone() * &q.y * &h00 + q.x.clone() * &j01 + q.y.clone() * &j10 + &j11;
    let j = Moments {
        h00: h00.clone(),
        h10: j10,
        h01: j01,
        h11: j11,
    };
    (Moments { h00, h10, h01, h11 }, j, mag)
}

//! H_{m,n,2} (m + n ≤ 2): the p = 2 integrals ∫∫_Δ ξ^m η^n / D, D = (x−ξ)² + (y−η)² + z², in
//! closed form, generic over [`Real`], and the Gauss route that f64 takes far from Δ.
//!
//! # H_{0,0,2}
//!
//! Split Δ into the signed triangles (P, edge) of [`super::edges`] and use polar coordinates
//! about P: on an edge at signed distance h, φ measured from the perpendicular, the radius runs
//! to |h|/cos φ and ∫ r dr/(r² + z²) = ½ ln(1 + h²/(z² cos²φ)). With
//! s = √(h² + z²) and q = z²/(s + |h|)² = (s − |h|)/(s + |h|) ∈ [0, 1),
//!
//! ```text
//! ln(1 + h²/(z² cos²φ)) = −ln q + 2 Re ln(1 + q e^{2iφ}) − 2 Re ln(1 + e^{2iφ})
//! ```
//!
//! (factor z² cos²φ + h² = ((s+|h|)/2)² |1 + q e^{2iφ}|² and cos²φ = ¼|1 + e^{2iφ}|²), and
//! ∫ Re ln(1 + q e^{iθ}) dθ = −Im Li₂(−q e^{iθ}). With ψ = 2φ + π = 2 atan2(|h|, −t) this gives,
//! per edge (h ≠ 0; an edge with h = 0 is a degenerate sub-triangle and contributes 0),
//!
//! ```text
//! T_e = sgn(h) · ½ [ 2 ln((s+|h|)/ℓ) Δφ + F(ψ₂) − F(ψ₁) ],   F(ψ) = Cl₂(ψ) − Im Li₂(q e^{iψ})
//! H_{0,0,2} = −Ω ln(z/ℓ) + Σ_e T_e
//! ```
//!
//! where Δφ = atan2(|h|·len, h² + t₁t₂) is the edge's angle seen from the foot of P, Ω the
//! subtended angle taken exactly ([`Edges::subtended_angle`]: 2π inside, π on an edge, the
//! vertex angle, 0 outside) and ℓ = √(a²+b²) any length (Σ sgn(h)Δφ = Ω, so ℓ cancels; it keeps
//! the logarithms O(1) near Δ). The Li₂ argument q e^{iψ} has modulus q < 1 and is formed
//! without trigonometry: cos ψ = (t² − h²)/(h²+t²), sin ψ = −2|h|t/(h²+t²).
//!
//! With P's foot in the closed triangle (Ω ≠ 0, every h ≥ 0) and z > 0, f64 and multiple
//! precision alike take ℓ = z in the edge terms instead (Σ Δφ = Ω takes −Ω ln(z/ℓ) into them):
//!
//! ```text
//! H_{0,0,2} = Σ_e ½ [ 2 ln((s+h)/z) Δφ + F(ψ₂) − F(ψ₁) ]   (foot in Δ, z > 0)
//! ```
//!
//! every logarithm ≥ 0 (taken as ln1p((s + h − z)/z), s − z = h²/(s + z)); with the foot
//! outside (Ω = 0, Σ sgn(h)Δφ = 0) ℓ is the s + |h| of the edge of largest Δφ, so that the
//! logarithms are of ratios of the edges' own s + |h| (beside a needle of b/a = 1.6e-11, the
//! foot 0.7 local widths below its middle at z = 0, the bottom edge's and the hypotenuse's
//! ln((s+|h|)/ℓ)Δφ were each ~π ln(ℓ/h) ≈ 80 against a value of 2.7: f64 off by 1.6e-14,
//! now 5e-17). With ℓ the
//! triangle's size, −Ω ln(z/ℓ) and the edges' ln((s+h)/ℓ)Δφ are each ~2π ln(ℓ/z) and cancel
//! wherever every h is small against ℓ too: over a needle, within its local width, at a
//! height of the order of that width (the hunter's find H_{0,0,2} on a needle of aspect
//! 10¹¹, P over its middle 0.05 widths above the bottom edge at z = 0.7 widths: terms of 164
//! for a value of 3.6, f64 off by 2.3e-14; now 3.5e-17).
//!
//! Stability: the only singular term as z → 0 is ln((s+h)/z) ~ −ln z, multiplied by Δφ ≥ 0 (their sum is
//! Ω); outside (Ω = 0) there is no ln z at all and z = 0 gives the finite value (q = 0,
//! F = Cl₂). Every other term is bounded by O(1)·Δφ, so near Δ there is no cancellation
//! beyond O(1). Far from Δ
//! (distance δ ≥ diam) the signed edge terms cancel like δ/diam: f64 then takes the Gauss
//! route (the same geometric test [`farfield::geometric_route`] as p = 4), multiple precision
//! adds guard bits ([`farfield::cancellation_bits`]).
//!
//! # H_{1,0,2}, H_{0,1,2}, H_{2,0,2}, H_{1,1,2}, H_{0,2,2}
//!
//! Moments about P, J_{i,j} = ∫∫ u^i v^j / D with (u, v) = (ξ−x, η−y), by the divergence
//! theorem with ∂_u ln D = 2u/D (λ = ln(D/ℓ²); ∮ ν dl = 0 lets ℓ in):
//!
//! ```text
//! J₁₀ = ½ ∮ ν_u λ,  J₀₁ = ½ ∮ ν_v λ,  J₁₁ = ½ ∮ u ν_v λ,
//! J₂₀ − J₀₂ = ½ ∮ (u ν_u − v ν_v) λ,   J₂₀ + J₀₂ = |Δ| − z² H_{0,0,2}
//! ```
//!
//! with the elementary ∫ λ dt = \[tλ\] − 2 len + 2s² ∫dt/(s²+t²), ∫ tλ dt = ½[Dλ − D], and then
//! H_{1,0,2} = xH + J₁₀, H_{2,0,2} = x²H + 2xJ₁₀ + J₂₀, H_{1,1,2} = xyH + xJ₀₁ + yJ₁₀ + J₁₁, etc.
//! That assembly cancels when |x| (or |y|) is large against where the weight sits; in f64 a
//! running error estimate ([`super::recursion::f64_error_estimates`]) sends such points to
//! the polar split of [`super::polar`] (where it does not apply, foot in Δ at z = 0, to the
//! Gauss panels of [`super::panels`], or to MPFR at the precision it asks for), and at
//! multiple precision it sets the guard bits.
//!
//! Verified: against [`crate::verify::hquad`] at 256 bits (tests/h2.rs: ≤ 1e-50 relative
//! on inside, edge, vertex, outside and z = 0 points); f64 against 256 bits over 1e5 random
//! points: worst 3.5e-15 relative (23 ulps).

use super::edges::{Edge, Edges, line_a};
use super::farfield;
use super::panels::{self, Weights};
use super::query::Query;
use super::table::table_len;
use crate::precision::{Complex, Real};
use crate::special::li2::small;
use crate::special::{cl2, li2};

/// F(ψ; q) = Cl₂(ψ) − Im Li₂(q e^{iψ}) at ψ = 2 atan2(|h|, −t) (taken in (−π, π]).
fn f_edge<R: Real>(t: &R, ha: &R, q: &R) -> R {
    let psi = if *t <= R::zero() {
        ha.atan2(&(-t.clone())).ldexp(1)
    } else {
        -ha.atan2(t).ldexp(1)
    };
    let mut f = cl2(&psi);
    if !q.is_zero() {
        let r2 = ha.sqr() + t.sqr();
        let c = (t.sqr() - ha.sqr()) / &r2;
        let s = -(ha.clone() * t).ldexp(1) / &r2;
        let (wr, wi) = (q.clone() * c, q.clone() * s);
        // in f64 small q (z ≪ |h|) by the power series: no ln1p, atan2 or region dispatch
        f -= if R::FIXED && q.to_f64() <= small::SMALL_MAX {
            small::im_small(&wr, &wi)
        } else {
            li2(&Complex::new(wr, wi)).im
        };
    }
    f
}

/// H_{0,0,2} by the edge formula of the module comment (input validated; no far-field switch).
pub fn h002_closed<R: Real>(e: &Edges<R>, q: &Query<R>) -> R {
    h002_closed_mag(e, q).0
}

/// ln((s + h)/z) for h ≥ 0, z > 0, s = √(h² + z²), as ln1p of (s + h − z)/z with
/// s − z = h²/(s + z) (no cancellation as h/z → 0); where that quotient overflows (z at the
/// bottom of f64's range), ln(s + h) − ln z, whose terms then differ by hundreds.
fn ln_sp_over_z<R: Real>(ha: &R, s: &R, z: &R) -> R {
    let sz = s.clone() + z;
    let w = (ha.clone() / z) * ((sz.clone() + ha) / &sz);
    if w.is_finite() {
        w.ln_1p()
    } else {
        (s.clone() + ha).ln() - z.ln()
    }
}

/// ln(u/v) for u, v > 0: of the quotient where it is a normal f64-range number, else
/// ln u − ln v.
fn ln_ratio<R: Real>(u: &R, v: &R) -> R {
    let r = u.clone() / v;
    if r.is_finite() && r > R::from_f64(1e-300) {
        r.ln()
    } else {
        u.ln() - v.ln()
    }
}

/// [`h002_closed`] and the sum of the magnitudes of its terms (for error estimates).
pub fn h002_closed_mag<R: Real>(e: &Edges<R>, q: &Query<R>) -> (R, R) {
    let ell = q.a.hypot(&q.b);
    let omega = e.subtended_angle(q);
    let mut sum = R::zero();
    let mut mag = R::zero();
    // foot in the closed triangle (Ω ≠ 0, every h ≥ 0) and z > 0: −Ω ln(z/ℓ) is folded into
    // the edges' logarithms (Σ Δφ = Ω), ln((s+h)/ℓ) − ln(z/ℓ) = ln((s+h)/z) ≥ 0, so that
    // every edge's term is a sum of positive logarithms and the ln z singularity is in them
    let by_z = !omega.is_zero() && !q.z.is_zero();
    if !omega.is_zero() && !by_z {
        sum -= omega.clone() * (q.z.clone() / &ell).ln();
        mag = sum.abs();
    }
    // per edge with h ≠ 0: |h|, s, s + |h|, Δφ
    let parts: [Option<(R, R, R, R)>; 3] = std::array::from_fn(|i| {
        let ed = &e.edges[i];
        if ed.h.is_zero() {
            return None;
        }
        let ha = ed.h.abs();
        let s = ha.hypot(&q.z);
        let sp = s.clone() + &ha;
        let dphi = (ha.clone() * &ed.len).atan2(&(ha.sqr() + ed.t1.clone() * &ed.t2));
        Some((ha, s, sp, dphi))
    });
    // foot outside (Ω = 0, Σ sgn(h) Δφ = 0): the logarithms' length is the s + |h| of the edge
    // of largest Δφ rather than ℓ, so that two edges the foot is close to against ℓ (beside a
    // needle, or by a vertex) do not each carry ln((s+|h|)/ℓ)Δφ ~ π ln(ℓ/h) to cancel
    let lref = if omega.is_zero() {
        parts
            .iter()
            .flatten()
            .fold(None::<(&R, &R)>, |best, (_, _, sp, dphi)| match best {
                Some((_, d)) if *d >= *dphi => best,
                _ => Some((sp, dphi)),
            })
            .map(|(sp, _)| sp.clone())
    } else {
        None
    };
    for (ed, part) in e.edges.iter().zip(&parts) {
        let Some((ha, s, sp, dphi)) = part else {
            continue;
        };
        let lnr = if by_z {
            ln_sp_over_z(ha, s, &q.z)
        } else if let Some(r) = &lref {
            ln_ratio(sp, r)
        } else {
            (sp.clone() / &ell).ln()
        };
        let qq = (q.z.clone() / sp).sqr();
        let (lg, f2, f1) = (
            lnr.ldexp(1) * dphi,
            f_edge(&ed.t2, ha, &qq),
            f_edge(&ed.t1, ha, &qq),
        );
        mag += (lg.abs() + f2.abs() + f1.abs()).ldexp(-1);
        let term = lg + f2 - f1;
        if ed.h > R::zero() {
            sum += term.ldexp(-1);
        } else {
            sum -= term.ldexp(-1);
        }
    }
    (sum, mag)
}

/// ∫_{t₁}^{t₂} λ dt and ∫ t λ dt on an edge, λ = ln((s² + t²)/ℓ²), given the edge's
/// [`line_a`] `l0` at s; and the two λ (0 where D = 0).
fn log_moments<R: Real>(e: &Edge<R>, s: &R, ell2: &R, l0: &R) -> (R, R, [R; 2]) {
    let s2 = s.sqr();
    let d1 = s2.clone() + e.t1.sqr();
    let d2 = s2.clone() + e.t2.sqr();
    let lam = |d: &R| {
        if d.is_zero() {
            R::zero()
        } else {
            (d.clone() / ell2).ln()
        }
    };
    let (l1, l2) = (lam(&d1), lam(&d2));
    let m0 = e.t2.clone() * &l2 - e.t1.clone() * &l1 - e.len.ldexp(1) + (s2 * l0).ldexp(1);
    let m1 =
        (d2.clone() * &l2 - d1.clone() * &l1 - e.len.clone() * (e.t1.clone() + &e.t2)).ldexp(-1);
    (m0, m1, [l1, l2])
}

/// [H_{0,0,2}, H_{1,0,2}, H_{0,1,2}, H_{2,0,2}, H_{1,1,2}, H_{0,2,2}] (order of [`super::table::idx`]) by the
/// closed forms (input validated; no far-field switch, no guard bits).
pub fn moments2_closed<R: Real>(q: &Query<R>) -> Vec<R> {
    moments2_closed_mag(&Edges::new(q), q).0
}

/// [`moments2_closed`] from the edge geometry at hand, with the magnitude of H_{0,0,2}'s terms
/// ([`h002_closed_mag`], for the error estimates).
pub fn moments2_closed_mag<R: Real>(e: &Edges<R>, q: &Query<R>) -> (Vec<R>, R) {
    let l0: [R; 3] = std::array::from_fn(|i| {
        let ed = &e.edges[i];
        line_a(&ed.h.hypot(&q.z), ed)
    });
    let (v, mag, _) = moments2_closed_parts(e, q, &l0);
    (v.into(), mag)
}

/// Each edge's λ(t₁), λ(t₂) of `log_moments` (λ = ln(D/ℓ²), ℓ² = a² + b²; 0 where D = 0).
pub type EdgeLogs<R> = [[R; 2]; 3];

/// [`moments2_closed_mag`] given each edge's [`line_a`] at s = √(h² + z²) (the recursion's
/// L₀, [`super::recursion::EdgeMoments`]), and returning the edges' logarithms too (which
/// the error estimate reuses). An array, not a vector: the per-value entry points allocate
/// nothing.
pub fn moments2_closed_parts<R: Real>(
    e: &Edges<R>,
    q: &Query<R>,
    l0: &[R; 3],
) -> ([R; 6], R, EdgeLogs<R>) {
    let (h, mag0) = h002_closed_mag(e, q);
    let z2 = q.z.sqr();
    let ell2 = q.a.sqr() + q.b.sqr();
    let (mut j10, mut j01, mut j11, mut k) = (R::zero(), R::zero(), R::zero(), R::zero());
    let mut logs: EdgeLogs<R> = std::array::from_fn(|_| [R::zero(), R::zero()]);
    for ((ed, l0), lg) in e.edges.iter().zip(l0).zip(&mut logs) {
        let s = ed.h.hypot(&q.z);
        let (m0, m1, l) = log_moments(ed, &s, &ell2, l0);
        *lg = l;
        let iu = ed.h.clone() * &ed.nu_u * &m0 + ed.tau_u.clone() * &m1;
        let iv = ed.h.clone() * &ed.nu_v * &m0 + ed.tau_v.clone() * &m1;
        j10 += ed.nu_u.clone() * &m0;
        j01 += ed.nu_v.clone() * &m0;
        j11 += ed.nu_v.clone() * &iu;
        k += ed.nu_u.clone() * iu - ed.nu_v.clone() * iv;
    }
    let (j10, j01, j11, k) = (j10.ldexp(-1), j01.ldexp(-1), j11.ldexp(-1), k.ldexp(-1));
    let area = (q.a.clone() * &q.b).ldexp(-1);
    let ssum = area - z2 * &h;
    let j20 = (ssum.clone() + &k).ldexp(-1);
    let j02 = (ssum - k).ldexp(-1);
    let (x, y) = (&q.x, &q.y);
    let v = [
        h.clone(),
        x.clone() * &h + &j10,
        y.clone() * &h + &j01,
        x.sqr() * &h + (x.clone() * &j10).ldexp(1) + j20,
        x.clone() * y * &h + x.clone() * &j01 + y.clone() * &j10 + j11,
        y.sqr() * &h + (y.clone() * &j01).ldexp(1) + j02,
    ];
    (v, mag0, logs)
}

/// ∫∫_Δ ξ^m η^n / D^{p/2} for every m + n ≤ deg (order of [`super::table::idx`]) by the Gauss panels of
/// [`super::panels`]: one panel when P is far by the bounding-box test, else panels at
/// [`panels::PIECE_RATIO`]. Meant for points the geometric test sends there (or, with
/// [`gauss_moments_near`], points off Δ); `None` when the panel budget is exceeded.
pub fn gauss_moments<R: Real>(q: &Query<R>, p: u32, deg: u32) -> Vec<R> {
    let mut acc = vec![R::zero(); table_len(deg)];
    if let Some(ratio) = farfield::far_ratio(q) {
        panels::integrate_far(q, p, Weights::Table(deg), ratio, &mut acc);
        return acc;
    }
    let ok = panels::integrate(
        q,
        p,
        Weights::Table(deg),
        panels::PIECE_RATIO,
        usize::MAX,
        &mut acc,
    );
    debug_assert!(ok, "panel route failed at a far point");
    acc
}

/// One entry ξ^m η^n of [`gauss_moments`]`(q, p, m + n)` (for p = 2, of the degree-2
/// table, whose nodes are the same), bit for bit, without the table's other weights.
pub fn gauss_one<R: Real>(q: &Query<R>, p: u32, m: u32, n: u32) -> R {
    let mut acc = [R::zero()];
    let w = Weights::Monomial(m, n);
    if let Some(ratio) = farfield::far_ratio(q) {
        panels::integrate_far(q, p, w, ratio, &mut acc);
    } else {
        let ok = panels::integrate(q, p, w, panels::PIECE_RATIO, usize::MAX, &mut acc);
        debug_assert!(ok, "panel route failed at a far point");
    }
    let [v] = acc;
    v
}

/// The panel route for a point off Δ that is not far, within `budget` panels.
pub fn gauss_moments_near<R: Real>(
    q: &Query<R>,
    p: u32,
    deg: u32,
    budget: usize,
) -> Option<Vec<R>> {
    // count first: a point beyond the budget then costs the subdivision only
    if !panels::fits(q, panels::PIECE_RATIO, budget) {
        return None;
    }
    let mut acc = vec![R::zero(); table_len(deg)];
    let ok = panels::integrate(
        q,
        p,
        Weights::Table(deg),
        panels::PIECE_RATIO,
        usize::MAX,
        &mut acc,
    );
    debug_assert!(ok, "panel route failed after fitting the budget");
    Some(acc)
}

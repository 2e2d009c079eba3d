//! The collocation integral near Δ's plane by edge tails (f64): the route for p close to the
//! plane whose foot P* lies outside the visible polygon, on its boundary, or inside it near
//! an edge, where the kernel-based star of [`super::star`] cancels.
//!
//! Write the integrand of (84) about P* in Δ's plane: q − p = w − z n_q, w ∈ plane, so
//! `G dS = z (w·m − zγ) / (|w|² + z²)² dw` with m the in-plane part of n_p and γ = n_q·n_p.
//! In polar coordinates about P*, the polygon is the signed sum of the wedges (P*, edge)
//! cut at ρ(θ), the edge line. Split each radial integral as ∫₀^ρ(θ) = ∫₀^∞ − ∫_ρ(θ)^∞:
//!
//! ```text
//! I = W − Σ_edges sgn(a_e) T_e,    W = Σ sgn ∫dθ ∫₀^∞ = −πγ (P* inside), 0 (outside),
//! ```
//!
//! because ∫₀^∞ ρ G dρ = (π/4) û·m − γ/2 integrates over a closed loop of directions to
//! −πγ × the winding number (∮ û dθ = 0). The tail T_e is the integral over the region beyond
//! edge e inside its wedge, where |w| ≥ |a_e| (a_e P*'s distance to the edge line): it is
//! O(z/|a_e|) and taken exactly, so the cancellation of the wedges (which are O(1) each and
//! sum to 0 when P* is outside, the (d/z)² loss of the star) never happens. With the radial
//! parts in closed form, ∫_ρ₀^∞ ρ G dρ = ½ (û·m)(atan(z/ρ₀) + zρ₀/(ρ₀² + z²)) − (γ/2) z²/(ρ₀² + z²),
//! and the edge at distance l = |a| parametrised by t (from the foot F of P*, ρ₀² = l² + t²,
//! dθ = l dt/ρ₀², û·m = (α l + β t)/ρ₀ with α = e₁·n_p towards F, β = τ·n_p), the tail of
//! the right triangle (P*, F, F + uτ) is, with ρ = √(l² + u²), h = √(l² + z²):
//!
//! ```text
//! 2T(u) = α [ (u/ρ) atan(z/ρ) + (z/h) atan(u/h) ]
//!       + β [ u²/(ρ(ρ+l)) atan(z/l) + (l/ρ) atan(z u² / ((ρ+l)(lρ + z²))) ]
//!       − γ [ atan(u z² / ((h+l)(hl + u²))) + z²/(h(h+l)) atan(u/h) ]
//! ```
//!
//! (the α part by parts, ∫cosθ atan(k cosθ) = sinθ atan(k cosθ) + k∫sin²θ/(1 + k²cos²θ); the β
//! part from ∫ (atan x + x/(1+x²)) dx = x atan x; the γ part from ∫dθ/(1 + k²cos²θ) =
//! atan(tanθ/q)/q, q² = 1 + k²): every term a product of positive factors, no difference of
//! nearly equal numbers. An edge whose interval [t₁, t₂] contains the foot is two such
//! triangles; an edge seen from beyond one of its ends (t₁ t₂ > 0) is a difference of two,
//! which cancels when the near end is far from the foot; there the tail is integrated along
//! the edge by Gauss–Legendre in s = ln|t| (the density's singularities, at t = ±i l and
//! t = ±i h, lie at Im s = ±π/2 whatever l, z: panels of length 3/2 with 14 nodes converge to
//! 2⁻⁵⁶), panels added until the remaining density, which decays like e^{−2s}, is negligible.
//!
//! In that Gauss rule the density's factor ⟨w, n_p⟩ = α l + β u (w = q − P* on the edge) is
//! taken from the nearer end of the edge, ⟨w, n_p⟩(end) + β (u − u_end), with the end's value
//! from its own g (g + zγ, g in double-double from the input coordinates; zγ at a clip point,
//! where g = 0) or as α l + β u_end, whichever sums smaller terms: seen from far along an
//! edge whose ends lie near the clip line, α l and β u are ~|n_p∥| |w| each and ⟨w, n_p⟩ ~ g,
//! far smaller (a corner cut off a fat triangle 0.5 from P*: terms 0.025, value 1e-5). On the
//! clip edge β = ⟨τ, n_p⟩ = 0 exactly and is taken so.
//!
//! P* on the boundary (some a = 0, the others > 0): W is the sum of the wedges themselves,
//! each by the stable differences of its closed form (π/4)(α sinθ + β(1 − cosθ)) − (γ/2)θ.
//!
//! The route is taken when it is accurate, which the caller measures: [`integral`] returns
//! the value with the ratio (|W| + Σ|T_e|)/|I|, the cancellation factor of the sum; the
//! caller accepts it up to [`MAX_CANCELLATION`] (z ≳ the distances makes the tails O(1) and
//! the kernel-based routes are then the accurate ones). It returns too the condition, the
//! rounding error's bound over ε|I|, in two parts. The terms: each closed form above is
//! α·ta + β·tb − γ·tg with ta, tb, tg sums of positive factors, each to a few ε, an edge
//! straddling its foot is two of them, and the Gauss density is ⟨w, n_p⟩'s part minus γ's;
//! the magnitudes |α| ta + |β| tb + |γ| tg (and the density's |parts|) are summed, not the
//! |T_e| of the cancellation factor, which hides what cancels inside an edge. The tails are
//! integrals of G, signed beyond the clip line, over unbounded regions, and where that line
//! passes at the scale of the distances from P* their terms cancel though the edges' tails do
//! not: P* 4.2e-5 beside the long edge of a sliver 1.3e-6 high, z = 6.5e-13, n_p within
//! 1.2e-8 of −n_q clipping it 3.5e-5 along (issue 11's hunt at 10⁶, seed 41): the tails
//! cancelled by 1.5, each long edge's halves (~8e-17, of opposite signs) and their α, β, γ
//! parts (~2e-16) by 374, and 8.7e-14 was lost. And the edges' ends: each edge bounds its
//! wedge by the ray through its ends, computed in its own frame as t with an error ε|t|, so
//! adjacent edges disagree on that ray by ~ε l|t|/ρ², and the sum moves by the tail's
//! density there times ε|t| (Σ over the ends of |density · t|, added to the terms). Where P*
//! sees a sliver nearly along the clip line the density at the sliver's far vertex is far
//! larger than I: the tails cancelled only by 4 but lost 2.5e-12 that way (the condition
//! 3400). Beside a polygon where the graded cells apply, the tails come first only when this
//! condition is small too ([`MAX_CONDITION_FIRST`]): the graded cells, a sum of positive terms
//! over the visible polygon only, took the sliver's find to 1.2e-16.

use super::star::Seg;
use crate::geometry::{V3, dot};
use crate::quadrature::gauss::gauss_legendre;
use std::f64::consts::FRAC_PI_4;

/// The largest cancellation factor (|W| + Σ|T|)/|I| at which the route is used: beyond it
/// (P* high above Δ relative to its distance, where the tails are O(1) and the wedges cancel)
/// the kernel-based star and the altitude split are the better routes. On the near-plane grid
/// of reference/colloc.tsv the factor reaches ~100 where P* is some widths beside a needle
/// (the tails of its two long edges nearly cancel) and the route is still the more accurate.
pub(super) const MAX_CANCELLATION: f64 = 128.0;

/// Beside a thin triangle, the cancellation factor up to which the route is taken before the
/// graded cells of `super::graded` are tried: its rounding error is then a few ε.
pub(super) const MAX_CANCELLATION_FIRST: f64 = 4.0;

/// Beside a polygon where the graded cells apply, the largest condition of the terms and the
/// edges' ends ([`Tails::cond`]) at which the route is still taken before them (with a
/// cancellation of at most [`MAX_CANCELLATION_FIRST`]): ε times it bounds the error, ~10⁻¹⁴
/// here. The cells are not better everywhere: beside a fat corner 4e-7 from P* (z = 1.7e-8,
/// the clip line 3e-7 from P*) they lost 5e-10 where the tails, at a condition of 4.2 (the
/// ends' share with |T_e| per edge, before the terms were counted), lost 3e-15.
pub(super) const MAX_CONDITION_FIRST: f64 = 32.0;

/// The same bound where p is not low over Δ (z > diam/16 and z > d/8): there the
/// kernel-based routes lose little, and the route is taken only when it cancels by at most 8.
pub(super) const MAX_CANCELLATION_HIGH: f64 = 8.0;

/// 2 × the tail of the right triangle (P*, F, F + uτ) at distance l, u ≥ 0 (module docs),
/// with the magnitude of its terms, |α| ta + |β| tb + |γ| tg (ta, tb, tg ≥ 0 are sums of
/// positive terms, each to a few ε): ε times it bounds the value's rounding error.
fn tail2(l: f64, u: f64, z: f64, al: f64, be: f64, ga: f64) -> (f64, f64) {
    if u == 0.0 {
        return (0.0, 0.0);
    }
    let rho = l.hypot(u);
    let h = l.hypot(z);
    let ta = (u / rho) * (z / rho).atan() + (z / h) * (u / h).atan();
    let tb = u * u / (rho * (rho + l)) * z.atan2(l)
        + (l / rho) * (z * u * u / ((rho + l) * (l * rho + z * z))).atan();
    let tg =
        (u * z * z / ((h + l) * (h * l + u * u))).atan() + z * z / (h * (h + l)) * (u / h).atan();
    (
        al * ta + be * tb - ga * tg,
        al.abs() * ta + be.abs() * tb + ga.abs() * tg,
    )
}

/// The tail density along the edge at u ≥ 0 (the integrand of [`tail2`]'s u-integral, ×2),
/// with `wm` = ⟨w, n_p⟩ = α l + β u at the point, and the magnitude of its two terms.
fn density2(l: f64, u: f64, z: f64, wm: f64, ga: f64) -> (f64, f64) {
    let r2 = l * l + u * u;
    let rho = r2.sqrt();
    let q = r2 + z * z;
    let (m, g) = (wm / rho * ((z / rho).atan() + z * rho / q), ga * z * z / q);
    (l / r2 * (m - g), l / r2 * (m.abs() + g.abs()))
}

/// 2 × the tail over u ∈ [u1, u2], 0 < u1 < u2: a difference of [`tail2`] when the near end
/// is close to the foot (cancellation ≤ 2), else Gauss in s = ln u (module docs), with
/// ⟨w, n_p⟩ taken from the nearer end (`wm` its values at u1, u2; see the module docs); with
/// the magnitude of its terms (as [`tail2`]).
#[allow(clippy::too_many_arguments)]
fn tail2_between(
    l: f64,
    u1: f64,
    u2: f64,
    z: f64,
    al: f64,
    be: f64,
    ga: f64,
    wm: [f64; 2],
) -> (f64, f64) {
    if u1 <= 0.5 * u2.min(l) {
        let ((v2, m2), (v1, m1)) = (tail2(l, u2, z, al, be, ga), tail2(l, u1, z, al, be, ga));
        return (v2 - v1, m2 + m1);
    }
    let du = u2 - u1;
    const PANEL: f64 = 1.5;
    let rule = gauss_legendre::<f64>(14);
    // s = ln(u/u₁) ∈ [0, ln(u₂/u₁)], u = u₁ + u₁ expm1(s): exact ends however narrow the
    // interval (ln u itself would shift them by |ln u|·ε, a large part of a narrow interval)
    let (s1, s2) = (0.0, ((u2 - u1) / u1).ln_1p());
    let scale = l.max(z);
    // mass: Σ|density| (the stopping rule's scale); terms: the magnitude of its terms
    let (mut sum, mut mass, mut terms) = (0.0, 0.0, 0.0);
    let mut lo = s1;
    while lo < s2 {
        let hi = (lo + PANEL).min(s2);
        let (c, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        let mut part = 0.0;
        let mut part_abs = 0.0;
        let mut part_terms = 0.0;
        for (x, w) in rule {
            let off = u1 * (c + r * x).exp_m1();
            let u = u1 + off;
            let wm = if off <= 0.5 * du {
                wm[0] + be * off
            } else {
                wm[1] - be * (du - off)
            };
            let (g, g_abs) = density2(l, u, z, wm, ga);
            let g = g * u;
            part += w * g;
            part_abs += w * g.abs();
            part_terms += w * g_abs * u;
        }
        sum += part * r;
        mass += part_abs * r;
        terms += part_terms * r;
        // beyond the scale the density decays like e^{−2s}: the rest is below 2⁻⁶⁰ of it
        if u1 * lo.exp() > 4.0 * scale && part_abs * r < mass * 1e-18 {
            break;
        }
        lo = hi;
    }
    (sum, terms)
}

/// 2 × the wedge (P*, F, F + uτ) integrated to infinity, u ≥ 0, with the magnitude of its
/// terms (as [`tail2`]).
fn wedge2(l: f64, u: f64, al: f64, be: f64, ga: f64) -> (f64, f64) {
    let rho = l.hypot(u);
    let th = u.atan2(l);
    (
        2.0 * FRAC_PI_4 * (al * u / rho + be * u * u / (rho * (rho + l))) - ga * th,
        2.0 * FRAC_PI_4 * (al.abs() * u / rho + be.abs() * u * u / (rho * (rho + l)))
            + ga.abs() * th,
    )
}

/// 2 × the wedge over u ∈ [u1, u2], 0 ≤ u1 < u2, by stable differences of sinθ, 1 − cosθ, θ,
/// with the magnitude of its terms.
fn wedge2_between(l: f64, u1: f64, u2: f64, al: f64, be: f64, ga: f64) -> (f64, f64) {
    let (r1, r2) = (l.hypot(u1), l.hypot(u2));
    let du = u2 - u1;
    let dsin = l * l * du * (u2 + u1) / ((u2 * r1 + u1 * r2) * r1 * r2);
    let dcos = l * (du * (u2 + u1) / (r1 + r2)) / (r1 * r2);
    let dth = (l * du).atan2(l * l + u1 * u2);
    (
        2.0 * FRAC_PI_4 * (al * dsin + be * dcos) - ga * dth,
        2.0 * FRAC_PI_4 * (al.abs() * dsin + be.abs() * dcos) + ga.abs() * dth,
    )
}

/// What [`integral`] found.
pub(super) struct Tails {
    pub(super) value: f64,
    /// (|W| + Σ|T_e|)/|I|: the cancellation of the sum.
    pub(super) cancel: f64,
    /// (|W| + Σ the magnitudes of every closed form's and Gauss sum's terms + Σ over the
    /// edges' ends of |density × t|)/|I|: ε times it bounds the rounding error of the terms and
    /// of the wedges' rays, which adjacent edges compute each in their own frame (see the
    /// module docs). At least `cancel`.
    pub(super) cond: f64,
}

/// The integral from the edges of [`super::star::edges`] (relative to P*, n_p unit, n_q the
/// triangle's normal, z > 0), or None when no edge is usable.
pub(super) fn integral(
    segs: &[Seg<f64>],
    inside: bool,
    np: &V3<f64>,
    nq: &V3<f64>,
    z: f64,
) -> Option<Tails> {
    let ga = dot(nq, np);
    let strict = inside && segs.iter().all(|s| s.a > 0.0);
    let boundary = inside && !strict;
    let mut w2 = if strict {
        -2.0 * std::f64::consts::PI * ga
    } else {
        0.0
    };
    let (mut t2sum, mut mag) = (0.0, w2.abs());
    // mag: |W| + Σ|T_e| (the cancellation of the sum); terms: |W| + the magnitudes of the
    // terms of every closed form and Gauss sum (the halves of an edge about its foot, the
    // α, β and γ parts of each), which round each to a few ε
    let mut terms = mag;
    let mut ends = 0.0;
    for s in segs {
        if s.a == 0.0 {
            continue;
        }
        let l = s.a.abs();
        let sign = s.a.signum();
        // e₁ from P* towards the foot F = P* − a n
        let al = -sign * dot(&s.n, np);
        let bt = if s.clip { 0.0 } else { dot(&s.tau, np) };
        let (t1, t2) = (s.t1, s.t2);
        let add = |a: (f64, f64), b: (f64, f64)| (a.0 + b.0, a.1 + b.1);
        let ((tail, tail_terms), wedge) = if t1 >= 0.0 {
            (
                tail2_between_or_foot(l, t1, t2, z, al, bt, ga, s.wm),
                boundary.then(|| wedge2_between(l, t1, t2, al, bt, ga)),
            )
        } else if t2 <= 0.0 {
            (
                tail2_between_or_foot(l, -t2, -t1, z, al, -bt, ga, [s.wm[1], s.wm[0]]),
                boundary.then(|| wedge2_between(l, -t2, -t1, al, -bt, ga)),
            )
        } else {
            (
                add(tail2(l, t2, z, al, bt, ga), tail2(l, -t1, z, al, -bt, ga)),
                boundary.then(|| add(wedge2(l, t2, al, bt, ga), wedge2(l, -t1, al, -bt, ga))),
            )
        };
        t2sum += sign * tail;
        mag += tail.abs();
        terms += tail_terms;
        // the ends' share of the condition: each end's t carries ε|t|, which moves the ray
        // bounding this edge's wedge against the neighbour's by ~ε l|t|/ρ² and the sum by
        // the density there times ε|t|
        for (t, wm) in [(t1, s.wm[0]), (t2, s.wm[1])] {
            if t != 0.0 {
                ends += (density2(l, t.abs(), z, wm, ga).0 * t).abs();
            }
        }
        if let Some((wv, wv_terms)) = wedge {
            w2 += sign * wv;
            mag += wv.abs();
            terms += wv_terms;
        }
    }
    let v2 = w2 - t2sum;
    let value = 0.5 * v2;
    if !value.is_finite() {
        return None;
    }
    let (cancel, cond) = if v2 == 0.0 {
        (f64::INFINITY, f64::INFINITY)
    } else {
        (mag / v2.abs(), (terms + ends) / v2.abs())
    };
    Some(Tails {
        value,
        cancel,
        cond,
    })
}

#[allow(clippy::too_many_arguments)]
fn tail2_between_or_foot(
    l: f64,
    u1: f64,
    u2: f64,
    z: f64,
    al: f64,
    be: f64,
    ga: f64,
    wm: [f64; 2],
) -> (f64, f64) {
    if u1 == 0.0 {
        tail2(l, u2, z, al, be, ga)
    } else {
        tail2_between(l, u1, u2, z, al, be, ga, wm)
    }
}

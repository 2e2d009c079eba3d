//! Moments about P of degree ≤ 2 on one standard piece (docs/conventions.md §3, the paper's (49) with the
//! weights shifted to P): J_{i,j} = ∫∫_Δ u^i v^j / D², (u, v) = (ξ − x, η − y),
//! D = u² + v² + z², for i + j ≤ 2. The linear-weighted collocation integral needs them.
//!
//! - J₀₀, J₁₀, J₀₁, J₁₁: [`crate::kernels::stable`] (edge line integrals, wedge regrouping).
//! - J₂₀ + J₀₂ = ∫∫ (D − z²)/D² = H_{0,0,2} − z² J₀₀ (H_{0,0,2} by Li₂/Clausen,
//!   [`crate::kernels::h2`]); both moments are ≥ 0, so this sum is their common scale.
//! - J₂₀ − J₀₂ = −½ ∮ (u ν_u − v ν_v)/D dl (from ∂_u(1/D) = −2u/D² and the divergence theorem,
//!   as the J₁₁ = −½ ∮ v ν_u/D of `stable`); on an edge (u, v) = hν + tτ, so each edge gives
//!   h(ν_u² − ν_v²)·A_e + (τ_uν_u − τ_vν_v)·½B_e with A_e = ∫dt/D ([`line_a`]) and
//!   B_e = ∫2t dt/D ([`line_b`]).
//!
//! Routes: multiple precision takes the closed form with the kernels' guard bits
//! ([`farfield::cancellation_bits`]); f64 takes it near the piece, a collapsed Gauss product
//! rule in coordinates relative to P where the piece is far (the kernels' geometric test), the
//! needle route of [`crate::kernels::needle`] where the piece is thin and P farther from it
//! than its local width, and MPFR (counted by [`crate::kernels::mpfr_fallbacks`]) where
//! neither applies and the piece is thin and far, or where a running error estimate of the J₂
//! sum says the closed form lost more than 2⁻⁴⁰.

use crate::kernels::edges::{Edges, line_a, line_b};
use crate::kernels::farfield::{self, Route};
use crate::kernels::recursion::via_mp;
use crate::kernels::scale::{self, Out};
use crate::kernels::{HError, Query, h2, needle, stable};
use crate::precision::{Real, with_guard_bits};
use crate::quadrature::gauss::gauss_legendre;

/// The six moments about P of degree ≤ 2.
#[derive(Clone, Debug, PartialEq)]
pub struct J2<R> {
    pub j00: R,
    pub j10: R,
    pub j01: R,
    pub j20: R,
    pub j11: R,
    pub j02: R,
}

impl<R: Real> J2<R> {
    fn to_vec(&self) -> Vec<R> {
        vec![
            self.j00.clone(),
            self.j10.clone(),
            self.j01.clone(),
            self.j20.clone(),
            self.j11.clone(),
            self.j02.clone(),
        ]
    }
    fn from_slice<S: Real>(v: &[S], conv: impl Fn(&S) -> R) -> Self {
        J2 {
            j00: conv(&v[0]),
            j10: conv(&v[1]),
            j01: conv(&v[2]),
            j20: conv(&v[3]),
            j11: conv(&v[4]),
            j02: conv(&v[5]),
        }
    }
}

/// Closed form (input validated) and the sum of the magnitudes that J₂₀ + J₀₂ and J₂₀ − J₀₂
/// are formed from (for the f64 error estimate).
fn closed<R: Real>(q: &Query<R>) -> (J2<R>, R) {
    let e = Edges::new(q);
    let j00 = stable::h00(&e, q);
    let (j10, j01, j11) = stable::moments_about_p(&e, q);
    let h002 = h2::h002_closed(&e, q);
    let z2 = q.z.sqr();
    let mut dk = R::zero();
    let mut mag = R::zero();
    for ed in &e.edges {
        let s2 = ed.h.sqr() + &z2;
        let s = s2.sqrt();
        let mut term = R::zero();
        if !ed.h.is_zero() {
            let c = ed.nu_u.sqr() - ed.nu_v.sqr();
            if !c.is_zero() {
                term += ed.h.clone() * c * line_a(&s, ed);
            }
        }
        let d = ed.tau_u.clone() * &ed.nu_u - ed.tau_v.clone() * &ed.nu_v;
        if !d.is_zero() {
            term += d * line_b(&s2, ed).ldexp(-1);
        }
        mag += term.abs();
        dk -= term;
    }
    let dk = dk.ldexp(-1);
    let zj = z2 * &j00;
    let mag = mag.ldexp(-1) + h002.abs() + zj.abs();
    let ssum = h002 - zj;
    let j20 = (ssum.clone() + &dk).ldexp(-1);
    let j02 = (ssum - dk).ldexp(-1);
    (
        J2 {
            j00,
            j10,
            j01,
            j20,
            j11,
            j02,
        },
        mag,
    )
}

/// The closed form at multiple precision with `extra` guard bits (rounded back).
fn closed_guarded<R: Real>(q: &Query<R>, extra: u32) -> J2<R> {
    let v = with_guard_bits::<R, _, _>(extra + 16, q, |q| closed(q).0.to_vec());
    J2::from_slice(&v, |x: &R| x.clone())
}

/// The f64 closed form recomputed in MPFR at `bits`.
fn closed_mp<R: Real>(q: &Query<R>, bits: u32) -> J2<R> {
    let v = via_mp(q, bits, |qf| closed(qf).0.to_vec());
    J2::from_slice(&v, |x: &R| x.clone())
}

/// J_{i,j}, i + j ≤ 2, about P on the standard triangle of `q` (see the module docs).
///
/// f64 runs at scale ~1 ([`crate::kernels::scale`]: exact power-of-two normalisation, J_{i,j}
/// of degree i + j − 2); J₀₀ (or J₂₀, J₀₂) beyond f64's range is `HError::OutOfRange`.
pub fn about_p2<R: Real>(q: &Query<R>) -> Result<J2<R>, HError> {
    q.validate()?;
    let outs = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)].map(|(i, j)| Out::j(i, j, 4));
    let v = scale::run(q, &outs, |q| about_p2_at(q).map(|j| j.to_vec()))?;
    Ok(J2::from_slice(&v, |x: &R| x.clone()))
}

/// [`about_p2`] at the caller's scale (input validated).
fn about_p2_at<R: Real>(q: &Query<R>) -> Result<J2<R>, HError> {
    if !R::FIXED {
        return Ok(closed_guarded(q, farfield::cancellation_bits(q) + 16));
    }
    let route = farfield::geometric_route(q);
    if route != Route::Far {
        let qf = q.to_f64();
        if let Some(v) = needle::integrate_kind(&qf, 4, needle::Kind::AboutP2) {
            return Ok(J2::from_slice(&v, |x: &f64| R::from_f64(*x)));
        }
    }
    match route {
        Route::Far => Ok(gauss(q)),
        Route::ThinFar => Ok(closed_mp(q, 64 + farfield::cancellation_bits(q) + 24)),
        Route::ClosedForm => {
            let (j, mag) = closed(q);
            let scale = j.j20.clone() + &j.j02; // both ≥ 0
            let lost = mag.to_f64() / scale.to_f64().abs();
            // NaN (scale 0) also falls back
            if lost.is_finite() && lost <= MAX_LOSS {
                Ok(j)
            } else {
                let bits = (lost.max(1.0).log2().ceil().min(4000.0) as u32) + 96;
                Ok(closed_mp(q, bits))
            }
        }
    }
}

/// Largest accepted ratio Σ|terms| / (J₂₀ + J₀₂) in f64 (2¹², i.e. at most ~12 bits lost).
const MAX_LOSS: f64 = 4096.0;

/// Gauss order for bounding-box distance ratio r: the Bernstein-ellipse bound of
/// `kernels::farfield` (ρ^(−2n) ≤ 2⁻⁵⁶), two more nodes for the weights of degree 2.
fn order_for_ratio(r: f64) -> usize {
    (crate::quadrature::gauss::order_for_ratio(r) + 3).clamp(7, 24)
}

/// The collapsed Gauss product rule on the standard triangle, nodes relative to P:
/// (u, v) = (s·a − x, s·t·b − y), dS = s·a·b ds dt. Meant for points at least one diameter
/// from the piece's bounding box (the f64 `Far` route).
fn gauss<R: Real>(q: &Query<R>) -> J2<R> {
    let Query { a, b, x, y, z } = q.to_f64();
    let diam2 = a * a + b * b;
    let dx = (-x).max(x - a).max(0.0);
    let dy = (-y).max(y - b).max(0.0);
    let ratio = ((dx * dx + dy * dy + z * z) / diam2).sqrt();
    let rule = gauss_legendre::<R>(order_for_ratio(ratio));
    let z2 = q.z.sqr();
    let (mx, my) = (-q.x.clone(), -q.y.clone());
    let jac = (q.a.clone() * &q.b).ldexp(-2);
    let mut acc = [
        R::zero(),
        R::zero(),
        R::zero(),
        R::zero(),
        R::zero(),
        R::zero(),
    ];
    for (xs, ws) in rule {
        let s = (R::one() + xs).ldexp(-1);
        let u = R::mul_add(&s, &q.a, &mx);
        let sb = s.clone() * &q.b;
        let u2 = u.sqr();
        let ws = ws.clone() * &s * &jac;
        for (xt, wt) in rule {
            let t = (R::one() + xt).ldexp(-1);
            let v = R::mul_add(&t, &sb, &my);
            let d = u2.clone() + v.sqr() + &z2;
            let k = ws.clone() * wt / d.sqr();
            let ku = k.clone() * &u;
            let kv = k.clone() * &v;
            acc[3] += ku.clone() * &u;
            acc[4] += ku.clone() * &v;
            acc[5] += kv.clone() * &v;
            acc[1] += ku;
            acc[2] += kv;
            acc[0] += k;
        }
    }
    J2::from_slice(&acc, |x: &R| x.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn check(a: &J2<f64>, b: &J2<f64>, tol: f64) {
        for (x, y) in a.to_vec().iter().zip(b.to_vec()) {
            assert!(rel(*x, y) < tol, "{x} vs {y}");
        }
    }

    #[test]
    fn gauss_route_matches_the_closed_form_at_256_bits() {
        // two independent routes: the Gauss rule (f64, far points) and the closed form (MPFR)
        for (x, y, z) in [(3.0, 0.5, 0.2), (-1.5, -1.0, 0.7), (0.5, 0.2, 2.5)] {
            let q = Query::new(1.0, 0.6, x, y, z);
            assert_eq!(farfield::geometric_route(&q), Route::Far);
            let g = about_p2(&q).unwrap();
            check(&g, &closed_mp(&q, 256), 1e-14);
        }
    }

    #[test]
    fn mpfr_fallback_rounds_the_closed_form() {
        // near the piece the f64 closed form and its 256-bit recomputation agree to rounding
        let q = Query::new(1.0, 0.6, 0.4, 0.1, 0.05);
        check(&closed(&q).0, &closed_mp(&q, 256), 1e-14);
        let _g = crate::precision::Precision::set(256);
        let c = |v: f64| Float::with_val(256, v);
        let qh = Query::new(c(1.0), c(0.6), c(0.4), c(0.1), c(0.05));
        let h = about_p2(&qh).unwrap();
        check(
            &closed_mp(&q, 256),
            &J2::from_slice(&h.to_vec(), |v| v.to_f64()),
            1e-15,
        );
    }
}

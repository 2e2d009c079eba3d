//! The paper's route (§4.1), kept as the "paper" form for comparison with [`super::stable`].
//!
//! - H_{0,0} = Σ_e h_e/(2z² s_e)·[atan(t₂/s_e) − atan(t₁/s_e)]: the closed form of (51)–(54)
//!   as a sum of arctangents with 1/z² factors (for P outside the triangle the terms are
//!   O(1/z²) and cancel to an O(1) value).
//! - H_{1,0} = x·H_{0,0} − (56), with (56) = ∫∫ (x−ξ)/D² = ½ Σ_e ν_ξ [atan(t/s)]/s (eqs. 57–60).
//! - H_{0,1}: the printed formula after eq. (60),
//!   `y·H_{0,0} − a/(2√(α+a²z²))·[atan((ax+by)/√·) − atan((ax+by−a²−b²)/√·)] +
//!   1/(2√(y²+z²))·[atan(x/√(y²+z²)) − atan((x−a)/√(y²+z²))]`,
//!   read with α = (bx − ay)² + b²z², so that √(α + a²z²) = √((bx−ay)² + (a²+b²)z²), the
//!   distance form that quadrature confirms; with α = (bx − ay)² the printed formula is wrong.
//! - H_{1,1} from (61)–(62): H_{1,1} = (61) − xy H_{0,0} + x H_{0,1} + y H_{1,0}.

use super::edges::Edges;
use super::query::{Moments, Query};
use crate::precision::Real;

/// [atan(t₂/s) − atan(t₁/s)]/s, as two arctangents (the textbook way).
fn atan_diff_over_s<R: Real>(s: &R, t1: &R, t2: &R) -> R {
    ((t2.clone() / s).atan() - (t1.clone() / s).atan()) / s
}

/// H_{0,0,4} by the paper's sum of arctangents (z > 0).
pub fn h00<R: Real>(edges: &Edges<R>, q: &Query<R>) -> R {
    let z2 = q.z.sqr();
    let mut sum = R::zero();
    for e in &edges.edges {
        let s = (e.h.sqr() + &z2).sqrt();
        sum += e.h.clone() * atan_diff_over_s(&s, &e.t1, &e.t2);
    }
    sum / (z2 * R::from_f64(2.0))
}

/// The four moments by the paper's route (z > 0).
pub fn moments<R: Real>(q: &Query<R>) -> Moments<R> {
    let edges = Edges::new(q);
    let h00 = h00(&edges, q);
    let (a, b, x, y, z) = (&q.a, &q.b, &q.x, &q.y, &q.z);
    let z2 = z.sqr();
    let half = R::from_f64(0.5);

    // (56) = ∫∫ (x−ξ)/D² = ½ ∮ ν_ξ / D dl
    let mut i56 = R::zero();
    // (61) = ∫∫ (x−ξ)(y−η)/D² = ½ ∮ (y−η) ν_ξ / D dl
    let mut i61 = R::zero();
    for e in &edges.edges {
        let s2 = e.h.sqr() + &z2;
        let s = s2.sqrt();
        let ad = atan_diff_over_s(&s, &e.t1, &e.t2);
        i56 += e.nu_u.clone() * &ad;
        if !e.nu_u.is_zero() {
            let logs = (s2.clone() + e.t2.sqr()).ln() - (s2 + e.t1.sqr()).ln();
            let v_int = e.h.clone() * &e.nu_v * &ad + e.tau_v.clone() * logs * &half;
            i61 -= e.nu_u.clone() * v_int;
        }
    }
    let i56 = i56 * &half;
    let i61 = i61 * &half;
    let h10 = x.clone() * &h00 - i56;

    // the printed H_{0,1}
    let r = ((b.clone() * x - a.clone() * y).sqr() + (a.sqr() + b.sqr()) * &z2).sqrt();
    let sy = (y.sqr() + &z2).sqrt();
    let axby = a.clone() * x + b.clone() * y;
    let h01 = y.clone() * &h00
        - a.clone() / (r.clone() * R::from_f64(2.0)) * (axby.clone() / &r).atan()
        + a.clone() / (r.clone() * R::from_f64(2.0)) * ((axby - a.sqr() - b.sqr()) / &r).atan()
        + (x.clone() / &sy).atan() / (sy.clone() * R::from_f64(2.0))
        - ((x.clone() - a) / &sy).atan() / (sy * R::from_f64(2.0));

    let h11 = i61 - x.clone() * y * &h00 + x.clone() * &h01 + y.clone() * &h10;
    Moments { h00, h10, h01, h11 }
}

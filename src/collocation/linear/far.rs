//! f64 far field of the linear-weighted collocation integrals: when p is at least one
//! diameter from Δ and Δ is wholly in front of p, one collapsed Gauss product rule over the
//! whole triangle gives ∫G and ∫G·λ_k together (the same rule and order policy as the far
//! field of [`super::super::integral`], one node more for the linear weight). In the collapsed
//! coordinates q = v₀ + s(v₁ − v₀) + st(v₂ − v₁) the barycentric weights are exactly
//! λ₀ = 1 − s, λ₁ = s(1 − t), λ₂ = st.

use crate::geometry::{dot, norm, sub};
use crate::quadrature::gauss::gauss_legendre;

/// Gauss order for distance ratio r: `collocation::far`'s, one node more for the linear weight.
fn order(r: f64) -> usize {
    crate::collocation::far::order_with(r, 1)
}

/// [∫G, ∫Gλ₀, ∫Gλ₁, ∫Gλ₂] if p is far enough (else None). `z` is p's height above Δ
/// (double-double accurate, from `collocation::height`); Δ must be wholly in front of p.
pub fn moments(
    p: &[f64; 3],
    np: &[f64; 3],
    v: &[[f64; 3]; 3],
    nq: &[f64; 3],
    z: f64,
) -> Option<[f64; 4]> {
    let ratio = crate::collocation::far::ratio_if_far(p, v, nq)?;
    let d0 = sub(&v[0], p);
    let e1 = sub(&v[1], &v[0]);
    let e2 = sub(&v[2], &v[1]);
    let area2 = norm(&crate::collocation::area_vector_stable(v));
    let (g0, g1, g2) = (dot(&d0, np), dot(&e1, np), dot(&e2, np));
    let e22 = dot(&e2, &e2);
    let rule = gauss_legendre::<f64>(order(ratio));
    // Σ s·f, Σ s(1−s)·f, Σ s²(1−t)·f, Σ s²t·f, each formed from non-negative terms
    // (f ≥ 0 when Δ is wholly in front of p), so no weight is a difference of two sums
    let mut acc = [0.0f64; 4];
    for (xs, ws) in rule {
        let s = 0.5 * (1.0 + xs);
        let s1m = 0.5 * (1.0 - xs);
        let b = [d0[0] + s * e1[0], d0[1] + s * e1[1], d0[2] + s * e1[2]];
        let ca = dot(&b, &b);
        let cb = 2.0 * s * dot(&b, &e2);
        let cc = s * s * e22;
        let (na, nb) = (g0 + s * g1, s * g2);
        let (mut i1m, mut it) = (0.0, 0.0);
        for (xt, wt) in rule {
            let t = 0.5 * (1.0 + xt);
            let t1m = 0.5 * (1.0 - xt);
            let r2 = ca + t * (cb + t * cc);
            let f = wt * (na + t * nb) / (r2 * r2);
            i1m += t1m * f;
            it += t * f;
        }
        let w = ws * s;
        acc[0] += w * (i1m + it);
        acc[1] += w * s1m * (i1m + it);
        acc[2] += w * s * i1m;
        acc[3] += w * s * it;
    }
    let k = z * area2 * 0.25;
    Some([k * acc[0], k * acc[1], k * acc[2], k * acc[3]])
}

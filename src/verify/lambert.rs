//! Lambert's point-to-polygon formula at the working precision, the independent check of the
//! collocation integral used by the worst-case hunter and the fast-route tests:
//!
//! ```text
//! ∫_Δ G(p,q) dS_q = −½ Σ_i β_i ⟨n_p, (R_i × R_{i+1}) / |R_i × R_{i+1}|⟩,   R_i = v_i − p,
//! ```
//!
//! β_i the angle between R_i and R_{i+1}, over Δ clipped by p's tangent plane
//! ([`crate::collocation::clip_front`]), vertices in the order of Δ's normal. It is exact; in
//! f64 its edge terms cancel far from Δ and near its plane, at 256 bits and more that costs
//! nothing that shows. It shares no code with the analytic routes but the clip.

use crate::geometry::{V3, cross, dot, norm, sub, unit};
use crate::precision::Real;

/// ∫_Δ G(p,q) dS_q by Lambert's formula: p with normal `np` (normalised here, at the working
/// precision), Δ with vertices `v` and unit normal `nq` (0 when p is not in front of Δ, or
/// `np` is zero).
pub fn lambert<R: Real>(p: &V3<R>, np: &V3<R>, nq: &V3<R>, v: &[V3<R>; 3]) -> R {
    let Some(np) = unit(np) else {
        return R::zero();
    };
    let np = &np;
    if dot(&sub(p, &v[0]), nq) <= R::zero() {
        return R::zero();
    }
    let mut poly = crate::collocation::clip_front(p, np, v);
    if poly.len() < 3 {
        return R::zero();
    }
    if dot(
        &cross(&sub(&poly[1], &poly[0]), &sub(&poly[2], &poly[0])),
        nq,
    ) < R::zero()
    {
        poly.reverse();
    }
    let mut s = R::zero();
    for i in 0..poly.len() {
        let a = sub(&poly[i], p);
        let b = sub(&poly[(i + 1) % poly.len()], p);
        let c = cross(&a, &b);
        let cn = norm(&c);
        if cn.is_zero() {
            continue;
        }
        s += cn.atan2(&dot(&a, &b)) * dot(np, &c) / cn;
    }
    -s.ldexp(-1)
}

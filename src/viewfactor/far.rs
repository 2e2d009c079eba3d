//! A_A F_AB for polygons far apart relative to their size, where the contour sum cancels
//! (it adds terms of size L² ln r to get L⁴/r²): the emitter integral of the point-to-polygon
//! view factor in closed form (Lambert's formula, the paper's collocation integral divided
//! by π for a polygon wholly in front),
//!
//! ```text
//! A_A F_AB = ∫_A F_{dA(p)→B} dA_p,   F_{dA→B} = −(1/2π) Σ_edges θ_k ⟨n_p, (R_k × R_{k+1})/|R_k × R_{k+1}|⟩,
//! ```
//!
//! R_k = v_k − p, θ_k the angle between R_k and R_{k+1}, the contour of B counter-clockwise
//! about its normal (which faces A). The outer integral is a collapsed Gauss product rule on
//! the fan of A; F_{dA→B} is analytic in p with its nearest singularity at B, so the rule
//! converges geometrically with the ratio distance/size and its order follows that ratio
//! (as in [`super::contour`]). Only for clipped polygons (each wholly in front of the other).

use crate::geometry::{V3, cross, dot, norm, sub};
use crate::quadrature::gauss::gauss_legendre;
use std::f64::consts::PI;

/// Largest order per direction of the emitter rule.
pub const MAX_ORDER: usize = 24;

/// Point-to-polygon view factor (Lambert), p with unit normal np, B wholly in front.
pub fn point_to_polygon(p: &V3<f64>, np: &V3<f64>, b: &[V3<f64>]) -> f64 {
    let mut s = 0.0;
    for k in 0..b.len() {
        let r0 = sub(&b[k], p);
        let r1 = sub(&b[(k + 1) % b.len()], p);
        let c = cross(&r0, &r1);
        let cn = norm(&c);
        if cn == 0.0 {
            continue;
        }
        let theta = cn.atan2(dot(&r0, &r1));
        s += theta * dot(np, &c) / cn;
    }
    -s / (2.0 * PI)
}

/// Centroid of the vertices and the largest distance from it.
fn ball(v: &[V3<f64>]) -> (V3<f64>, f64) {
    let k = v.len() as f64;
    let c: V3<f64> = std::array::from_fn(|i| v.iter().map(|p| p[i]).sum::<f64>() / k);
    let r = v.iter().map(|p| norm(&sub(p, &c))).fold(0.0, f64::max);
    (c, r)
}

/// Gauss order for the emitter rule, None when the polygons are too close for ≤ MAX_ORDER.
pub fn order(a: &[V3<f64>], b: &[V3<f64>]) -> Option<usize> {
    let (ca, ra) = ball(a);
    let (cb, rb) = ball(b);
    let delta = norm(&sub(&ca, &cb)) - ra - rb;
    if delta.is_nan() || delta <= 0.0 {
        return None;
    }
    let h = delta / ra;
    let rho = h + (1.0 + h * h).sqrt();
    let n = (62.0 * std::f64::consts::LN_2 / (2.0 * rho.ln())).ceil();
    if n.is_finite() && n <= MAX_ORDER as f64 {
        Some((n as usize).max(3))
    } else {
        None
    }
}

/// ∫_A F_{dA→B} dA by the order-n collapsed product rule on the fan of A.
pub fn exchange(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], n: usize) -> f64 {
    let rule = gauss_legendre::<f64>(n);
    let mut sum = 0.0;
    for k in 1..a.len() - 1 {
        let (v0, v1, v2) = (&a[0], &a[k], &a[k + 1]);
        let e1 = sub(v1, v0);
        let e2 = sub(v2, v1);
        let jac = norm(&cross(&e1, &e2)) * 0.25;
        for (xs, ws) in rule {
            let s = 0.5 * (1.0 + xs);
            for (xt, wt) in rule {
                let t = 0.5 * (1.0 + xt);
                let p: V3<f64> = std::array::from_fn(|i| v0[i] + s * e1[i] + s * t * e2[i]);
                sum += ws * wt * s * jac * point_to_polygon(&p, na, b);
            }
        }
    }
    sum
}

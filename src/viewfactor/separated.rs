//! The edge-pair integral I = ∫_{a0→a1} ∫_{b0→b1} ln r² (da·db) for edges well apart, by
//! Gauss–Legendre over the shorter edge of the inner integral in closed form:
//!
//! ```text
//! ∫₀¹ ln(A y² + B y + C) dy = [(y + B/2A) ln P(y) − 2y]₀¹ + (√Δ/A)(atan((2A+B)/√Δ) − atan(B/√Δ)),
//! Δ = 4AC − B² > 0,
//! ```
//!
//! (the same inner integral pyviewfactor's SA-30 rule uses). Why: the closed form of
//! [`super::edges`] measures s, l from the closest points of the two lines, which for edges
//! far from parallel-but-not-quite lie far outside the edges, and its terms (O(s*²), O(d²/sin α))
//! then cancel by two or three digits in f64; the integrand here is analytic in the outer
//! variable with its nearest singularity at the other edge, so the Gauss rule converges
//! geometrically with the ratio distance/length. The order is chosen from that ratio
//! (Bernstein ellipse through a singularity at distance δ beside the edge: ρ = h + (1 + h²)^{1/2},
//! h = 2δ/L, error ≲ 64 ρ^{−2n} ≤ 2^{−56}); [`order`] returns None when it would exceed
//! [`MAX_ORDER`], and the caller uses the closed form instead.

use crate::geometry::{V3, dot, sub};
use crate::quadrature::gauss::gauss_legendre;

/// Largest Gauss order this route uses (beyond it the closed form is cheaper and as good).
pub const MAX_ORDER: usize = 24;

/// Distance between the segments p0p1 and q0q1 (clamped closest points).
pub fn segment_distance(p0: &V3<f64>, p1: &V3<f64>, q0: &V3<f64>, q1: &V3<f64>) -> f64 {
    let d1 = sub(p1, p0);
    let d2 = sub(q1, q0);
    let r = sub(p0, q0);
    let a = dot(&d1, &d1);
    let e = dot(&d2, &d2);
    let f = dot(&d2, &r);
    let c = dot(&d1, &r);
    let b = dot(&d1, &d2);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-14 * a * e {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    let w: V3<f64> = std::array::from_fn(|k| r[k] + s * d1[k] - t * d2[k]);
    dot(&w, &w).sqrt()
}

/// Gauss order for distance δ between edges and outer length l (None: too close).
pub fn order(delta: f64, l: f64) -> Option<usize> {
    let h = 2.0 * delta / l;
    let rho = h + (1.0 + h * h).sqrt();
    // 64 ρ^{−2n} ≤ 2^{−56}: n ≥ 62 ln 2 / (2 ln ρ)
    let n = (62.0 * std::f64::consts::LN_2 / (2.0 * rho.ln())).ceil();
    if n.is_finite() && n <= MAX_ORDER as f64 {
        Some((n as usize).max(4))
    } else {
        None
    }
}

/// I by the Gauss rule of order n over a0a1 (the caller passes the shorter edge as a).
pub fn edge_pair(a0: &V3<f64>, a1: &V3<f64>, b0: &V3<f64>, b1: &V3<f64>, n: usize) -> (f64, f64) {
    let ea = sub(a1, a0);
    let eb = sub(b1, b0);
    let aa = dot(&eb, &eb);
    let w0 = sub(a0, b0);
    let (p, q) = (dot(&w0, &eb), dot(&ea, &eb));
    let (c0, c1, c2) = (dot(&w0, &w0), dot(&w0, &ea), dot(&ea, &ea));
    let mut sum = 0.0;
    let mut scale = 0.0;
    for (x, w) in gauss_legendre::<f64>(n) {
        let x = 0.5 * (x + 1.0);
        let w = 0.5 * w;
        // P(y) = A y² + B y + C with w(x) = a(x) − b0
        let b = -2.0 * (p + x * q);
        let c = c0 + x * (2.0 * c1 + x * c2);
        let disc = (4.0 * aa * c - b * b).max(0.0);
        let sq = disc.sqrt();
        let p1 = aa + b + c;
        let h = b / (2.0 * aa);
        let t1 = (1.0 + h) * p1.ln();
        let t0 = h * c.ln();
        // atan((2A+B)/√Δ) − atan(B/√Δ) as one angle: atan2(2A√Δ, Δ + B(2A+B))
        let ang = (2.0 * aa * sq).atan2(disc + b * (2.0 * aa + b));
        let t2 = sq / aa * ang;
        let v = t1 - t0 - 2.0 + t2;
        sum += w * v;
        scale += w * (t1.abs() + t0.abs() + 2.0 + t2.abs());
    }
    (sum * q, scale * q.abs())
}

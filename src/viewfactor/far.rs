//! A_A F_AB for clipped polygons apart from each other, where the contour sum cancels (it adds
//! terms of size L² ln r to get L⁴/r², and more when one is seen nearly edge-on): the integral
//! over one polygon (the emitter side E, either A or B: A_A F_AB = A_B F_BA) of the
//! point-to-polygon view factor of the other (the receiver R) in closed form (Lambert's
//! formula, the paper's collocation integral divided by π for a polygon wholly in front),
//!
//! ```text
//! A_E F_ER = ∫_E F_{dE(p)→R} dE_p,   F_{dE→R} = −(1/2π) Σ_k θ_k ⟨n_E, c_k⟩/|c_k|,
//! c_k = R_k × E_k,  R_k = v_k − p,  E_k = v_{k+1} − v_k,  θ_k = ∠(R_k, R_{k+1}),
//! ```
//!
//! the contour of R counter-clockwise about its normal (which faces E). c_k is written with the
//! edge vector E_k (it equals R_k × R_{k+1}): R_k and R_{k+1} are nearly parallel when R is far,
//! and their cross product would lose the digits that R_k × E_k keeps.
//!
//! - **The rule.** A collapsed Gauss product rule of order n per direction on each triangle
//!   (v₀, v_k, v_{k+1}) of E's fan, p = v₀ + s(v_k − v₀) + st(v_{k+1} − v_k), weight ∝ s; the
//!   points go through the kernel eight at a time ([`super::lanes`], two AVX2 registers).
//! - **The order, from the true distance δ between E and R.** F_{dE→R} is analytic in p except
//!   at R's boundary (c_k = 0 with θ_k = π, or |R_k|² = 0, continued to complex p; the terms
//!   θ_k c_k/|c_k| are analytic through c_k = 0 where θ_k = 0). The product rule's error is
//!   at most the sum of the errors of the 1-D rules along the segments of the rule's lines
//!   in E (the s-lines from v₀, the t-lines across), each of length ≤ D, E's diameter; along
//!   a segment at distance ≥ δ from every singular point the 1-D Gauss rule converges at the
//!   Bernstein-ellipse rate ρ = h + (1 + h²)^{1/2}, h = 2δ/D (the spheroid argument of
//!   [`super::contour`]: a point q at distance δ from a segment of length L has
//!   |q − p₀| + |q − p₁| ≥ (L² + 4δ²)^{1/2}). The order is n = ⌈[`ORDER_K`]/ln ρ⌉ + 1
//!   (ρ^{−2(n−1)} ≤ e^{−2·ORDER_K}); the side with fewer points is taken. δ is the distance of
//!   the two convex polygons: the least of the edge-to-edge distances and the distances of
//!   each one's vertices to the other where they project inside it.
//! - **The error estimate.** Every term t = θ_k⟨n, c_k⟩/|c_k| is computed from R_k (relative
//!   error ε per component, with p's own rounding), E_k (exact up to ε) and θ_k (atan2 of
//!   |c_k| and R_k·R_{k+1}, a few ε relative): the rounding of ⟨n, c_k⟩ is at most about
//!   3ε|R_k||E_k| (a component error of 2ε|R_k||E_k| and the perturbation of R_k), the rest
//!   relative. So the estimate is ε Σ w (4|t| + 3θ_k|R_k||E_k|/|c_k|)/(2π), which also covers
//!   the cancellation of Σ_k when R is seen nearly edge-on or nearly in E's plane. The driver
//!   ([`super::view_factors`]) takes the result only when the estimate is below
//!   [`super::F64_TOLERANCE`] of it. `tests/viewfactor_routes.rs` checks the route and its
//!   estimate against 300-bit values on random pairs.

use super::lanes::{Lanes, S1, atan2_pos};
use crate::geometry::{V3, cross, dot, norm, sub};
use crate::quadrature::gauss::gauss_legendre;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Largest order per direction of the emitter rule.
pub const MAX_ORDER: usize = 40;

/// The order's constant: n = ⌈ORDER_K / ln ρ⌉ + 1.
pub const ORDER_K: f64 = 19.0;

/// The collapsed rule on the unit triangle: (s, s·t, weight) for p = v₀ + s e₁ + st e₂,
/// weights summing to ½ (the triangle's area in (s, t·s)), padded with zero-weight points at
/// the centroid to a multiple of 8.
struct Rule {
    s: Vec<f64>,
    u: Vec<f64>,
    w: Vec<f64>,
}

fn rules() -> &'static [Rule] {
    static RULES: OnceLock<Vec<Rule>> = OnceLock::new();
    RULES.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|n| {
                let (mut s, mut u, mut w) = (Vec::new(), Vec::new(), Vec::new());
                if n > 0 {
                    let g = gauss_legendre::<f64>(n);
                    for (xs, ws) in g {
                        let ss = 0.5 * (1.0 + xs);
                        for (xt, wt) in g {
                            let t = 0.5 * (1.0 + xt);
                            s.push(ss);
                            u.push(ss * t);
                            w.push(0.25 * ws * wt * ss);
                        }
                    }
                }
                while s.len() % 8 != 0 || s.is_empty() {
                    s.push(2.0 / 3.0);
                    u.push(1.0 / 3.0);
                    w.push(0.0);
                }
                Rule { s, u, w }
            })
            .collect()
    })
}

/// Distance from point p to the convex planar polygon poly (unit normal n) when p projects
/// inside it, else None.
fn point_face_distance(p: &V3<f64>, poly: &[V3<f64>], n: &V3<f64>) -> Option<f64> {
    let k = poly.len();
    for i in 0..k {
        let e = sub(&poly[(i + 1) % k], &poly[i]);
        let w = sub(p, &poly[i]);
        if dot(&cross(&e, &w), n) < 0.0 {
            return None;
        }
    }
    Some(dot(&sub(p, &poly[0]), n).abs())
}

/// The distance between two convex planar polygons that do not cross (each wholly in front
/// of the other): the least edge-to-edge distance and vertex-to-face distance.
pub fn distance(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> f64 {
    let mut d = f64::INFINITY;
    for i in 0..a.len() {
        let (a0, a1) = (&a[i], &a[(i + 1) % a.len()]);
        for j in 0..b.len() {
            let (b0, b1) = (&b[j], &b[(j + 1) % b.len()]);
            d = d.min(super::contour::segment_distance(a0, a1, b0, b1));
        }
    }
    for p in a {
        if let Some(x) = point_face_distance(p, b, nb) {
            d = d.min(x);
        }
    }
    for q in b {
        if let Some(x) = point_face_distance(q, a, na) {
            d = d.min(x);
        }
    }
    d
}

fn diameter(v: &[V3<f64>]) -> f64 {
    let mut d2: f64 = 0.0;
    for (i, p) in v.iter().enumerate() {
        for q in &v[i + 1..] {
            let d = sub(p, q);
            d2 = d2.max(dot(&d, &d));
        }
    }
    d2.sqrt()
}

/// Order of the emitter rule for an emitter of diameter `diam` at distance `delta` from the
/// receiver (module docs), None beyond [`MAX_ORDER`].
pub fn order(delta: f64, diam: f64) -> Option<usize> {
    let h = 2.0 * delta / diam;
    if !(h > 0.0 && h.is_finite()) {
        return None;
    }
    let rho = h + (1.0 + h * h).sqrt();
    let n = (ORDER_K / rho.ln()).ceil() + 1.0;
    if n <= MAX_ORDER as f64 {
        Some((n as usize).max(3))
    } else {
        None
    }
}

/// Which side to integrate over, and at which order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// integrate over A (else over B)
    pub over_a: bool,
    pub n: usize,
}

/// The cheaper of the two sides for clipped polygons a, b, or None when they are too close.
pub fn plan(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> Option<Plan> {
    let delta = distance(a, na, b, nb);
    let cost = |v: &[V3<f64>]| order(delta, diameter(v)).map(|n| (n, (v.len() - 2) * n * n));
    match (cost(a), cost(b)) {
        (Some((n, ca)), Some((_, cb))) if ca <= cb => Some(Plan { over_a: true, n }),
        (_, Some((n, _))) => Some(Plan { over_a: false, n }),
        (Some((n, _)), None) => Some(Plan { over_a: true, n }),
        (None, None) => None,
    }
}

/// Point-to-polygon view factor (Lambert), p with unit normal np, B wholly in front (one
/// point at a time; the kernel below is the same formula on lanes).
pub fn point_to_polygon(p: &V3<f64>, np: &V3<f64>, b: &[V3<f64>]) -> f64 {
    let mut s = 0.0;
    for k in 0..b.len() {
        let r0 = sub(&b[k], p);
        let r1 = sub(&b[(k + 1) % b.len()], p);
        let c = cross(&r0, &sub(&r1, &r0));
        let cn = norm(&c);
        if cn == 0.0 {
            continue;
        }
        let theta = cn.atan2(dot(&r0, &r1));
        s += theta * dot(np, &c) / cn;
    }
    -s / (2.0 * PI)
}

/// Σ over one lane group of points of Σ_k θ_k⟨n, c_k⟩/|c_k| and of its error terms.
#[inline(always)]
fn group<L: Lanes>(p: &[L; 3], n: &V3<f64>, r: &[V3<f64>], e: &[(V3<f64>, f64)]) -> (L, L) {
    let m = r.len();
    let rel = |q: &V3<f64>| {
        [
            L::splat(q[0]).sub(p[0]),
            L::splat(q[1]).sub(p[1]),
            L::splat(q[2]).sub(p[2]),
        ]
    };
    let zero = L::splat(0.0);
    let (nx, ny, nz) = (L::splat(n[0]), L::splat(n[1]), L::splat(n[2]));
    let first = rel(&r[0]);
    let mut r0 = first;
    let (mut v, mut s) = (zero, zero);
    for k in 0..m {
        let r1 = if k + 1 < m { rel(&r[k + 1]) } else { first };
        let (ek, elen) = &e[k];
        let (ex, ey, ez) = (L::splat(ek[0]), L::splat(ek[1]), L::splat(ek[2]));
        let cx = r0[1].mul(ez).sub(r0[2].mul(ey));
        let cy = r0[2].mul(ex).sub(r0[0].mul(ez));
        let cz = r0[0].mul(ey).sub(r0[1].mul(ex));
        let cn = cx.fma(cx, cy.fma(cy, cz.mul(cz))).sqrt();
        let d = r0[0].fma(r1[0], r0[1].fma(r1[1], r0[2].mul(r1[2])));
        let th = atan2_pos(cn, d);
        let nc = cx.fma(nx, cy.fma(ny, cz.mul(nz)));
        // θ/|c| (0 where c = 0: p on the line of the edge, outside it, θ = 0)
        let q = cn.gt_select(zero, th.div(cn), zero);
        let r0n = r0[0].fma(r0[0], r0[1].fma(r0[1], r0[2].mul(r0[2]))).sqrt();
        v = q.fma(nc, v);
        s = q.fma(
            L::splat(4.0)
                .mul(nc.abs())
                .add(L::splat(3.0 * elen).mul(r0n)),
            s,
        );
        r0 = r1;
    }
    (v, s)
}

/// ∫_E Σ_k θ_k⟨n, c_k⟩/|c_k| dE by the order-n rule, and the same of the error terms.
#[inline(always)]
fn integrate<L: Lanes>(em: &[V3<f64>], n: &V3<f64>, r: &[V3<f64>], order: usize) -> (f64, f64) {
    let rule = &rules()[order];
    let m = r.len();
    let mut ebuf = [([0.0; 3], 0.0); 16];
    let mut eheap = Vec::new();
    let e: &mut [(V3<f64>, f64)] = if m <= 16 {
        &mut ebuf[..m]
    } else {
        eheap.resize(m, ([0.0; 3], 0.0));
        &mut eheap
    };
    for k in 0..m {
        let ek = sub(&r[(k + 1) % m], &r[k]);
        e[k] = (ek, norm(&ek));
    }
    let (mut tot, mut sct) = (0.0, 0.0);
    for k in 1..em.len() - 1 {
        let v0 = &em[0];
        let e1 = sub(&em[k], v0);
        let e2 = sub(&em[k + 1], &em[k]);
        let jac = norm(&cross(&e1, &e2));
        let (mut acc, mut sc) = (L::splat(0.0), L::splat(0.0));
        let mut i = 0;
        while i < rule.s.len() {
            let s = L::load(&rule.s[i..]);
            let u = L::load(&rule.u[i..]);
            let w = L::load(&rule.w[i..]);
            let p: [L; 3] = std::array::from_fn(|c| {
                s.fma(L::splat(e1[c]), u.fma(L::splat(e2[c]), L::splat(v0[c])))
            });
            let (v, sv) = group(&p, n, r, e);
            acc = w.fma(v, acc);
            sc = w.fma(sv, sc);
            i += L::N;
        }
        tot += jac * acc.sum();
        sct += jac * sc.sum();
    }
    (tot, sct)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn integrate_avx2(em: &[V3<f64>], n: &V3<f64>, r: &[V3<f64>], order: usize) -> (f64, f64) {
    use super::lanes::{S4, Two};
    integrate::<Two<S4>>(em, n, r, order)
}

/// A_A F_AB for clipped polygons a, b (unit normals facing each other) by the plan's side
/// and order, and its error estimate (module docs).
pub fn exchange(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>, p: Plan) -> (f64, f64) {
    let (em, n, r) = if p.over_a { (a, na, b) } else { (b, nb, a) };
    let (v, s) = {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: the CPU has AVX2 and FMA (checked just above)
                unsafe { integrate_avx2(em, n, r, p.n) }
            } else {
                integrate::<S1>(em, n, r, p.n)
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        integrate::<S1>(em, n, r, p.n)
    };
    (-v / (2.0 * PI), f64::EPSILON * s / (2.0 * PI))
}

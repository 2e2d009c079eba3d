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
//!   (ρ^{−2(n−1)} ≤ e^{−2·ORDER_K}); the side with fewer points is tried first, the other
//!   when the first one's estimate is too large. δ is the distance of
//!   the two convex polygons: the least of the edge-to-edge distances and the distances of
//!   each one's vertices to the other where they project inside it.
//! - **The cosine factor in double-double.** ⟨n, c_k⟩ is what cancels where R is seen nearly
//!   edge-on from E (or lies near E's plane): it is the triple product det(n, R_k, E_k), and
//!   rounding R_k, E_k or n to f64 changes it by about ε|R_k||E_k|, far more than its value.
//!   Over one fan triangle it is affine in the rule's (s, u): α_k − sβ_k − uγ_k, with α_k,
//!   β_k, γ_k triple products of E's area vector N (divided by |N|) and exact vertex
//!   differences, computed once per triangle and edge in double-double ([`super::dd`]), and
//!   evaluated at each point with the products' and sums' rounding errors added back. Every
//!   other factor of a term (θ_k from |c_k| and R_k·R_{k+1}, |c_k|) is then computed with a
//!   relative error of a few ε.
//! - **The error estimate.** With every term t = θ_k⟨n, c_k⟩/|c_k| accurate to a few ε
//!   relative, the rounding error of the sum is bounded by about ε Σ w|t| (the sum's own
//!   cancellation, which is large where R nearly touches E's plane), and the estimate is
//!   [`ERROR_FACTOR`]·ε·Σ w|t|/(2π). The factor is measured, not derived: on 400 random pairs
//!   (`tests/viewfactor_routes.rs`, checked there on every run against 300-bit values) the
//!   error reached 0.42 of the estimate. The driver ([`super::view_factors`]) takes the result
//!   only when the estimate is below [`super::F64_TOLERANCE`] of it. The estimate does not
//!   include the rule's truncation (the order's target e^{−2·ORDER_K} ≈ 3e-17 relative to the
//!   integrand's size on the Bernstein ellipse); the 300-bit comparisons measure both: with
//!   ORDER_K = 15.5 the 400-pair test fails (truncation shows above the estimate), with 17 it
//!   passes; 19 leaves a margin of e⁻⁴ on the truncation.

use super::dd::{self, Dd};
use super::lanes::{Lanes, S1, atan2_pos};
use crate::geometry::{V3, cross, dot, norm, sub};
use crate::quadrature::gauss::gauss_legendre;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Largest order per direction of the emitter rule.
pub const MAX_ORDER: usize = 64;

/// The estimate's factor: ERROR_FACTOR · ε · Σ w|t| (module docs).
pub const ERROR_FACTOR: f64 = 4.0;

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

/// The two sides for clipped polygons a, b, the cheaper first; None for a side too close
/// for [`MAX_ORDER`].
pub fn plans(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> [Option<Plan>; 2] {
    let delta = distance(a, na, b, nb);
    let side = |v: &[V3<f64>], over_a: bool| {
        order(delta, diameter(v)).map(|n| ((v.len() - 2) * n * n, Plan { over_a, n }))
    };
    match (side(a, true), side(b, false)) {
        (Some((ca, pa)), Some((cb, pb))) if cb < ca => [Some(pb), Some(pa)],
        (pa, pb) => {
            let (pa, pb) = (pa.map(|p| p.1), pb.map(|p| p.1));
            if pa.is_some() { [pa, pb] } else { [pb, pa] }
        }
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

/// ⟨n, c_k⟩ = α − sβ − uγ for one receiver edge k over one fan triangle of the emitter, the
/// coefficients as double-doubles (hi, lo), β and γ negated.
#[derive(Clone, Copy, Default)]
struct Coef {
    a: (f64, f64),
    nb: (f64, f64),
    ng: (f64, f64),
}

/// α + s·β' + u·γ' (β' = −β, γ' = −γ) with the products' and sums' rounding errors added
/// back (FMA products, TwoSum): relative error about ε plus 2⁻¹⁰⁴ of the terms.
#[inline(always)]
fn affine_dd<L: Lanes>(c: &Coef, s: L, u: L) -> L {
    let zero = L::splat(0.0);
    let (bh, gh) = (L::splat(c.nb.0), L::splat(c.ng.0));
    let p1 = s.mul(bh);
    let e1 = s.fma(bh, zero.sub(p1));
    let p2 = u.mul(gh);
    let e2 = u.fma(gh, zero.sub(p2));
    let ah = L::splat(c.a.0);
    let t1 = ah.add(p1);
    let bb = t1.sub(ah);
    let f1 = ah.sub(t1.sub(bb)).add(p1.sub(bb));
    let t2 = t1.add(p2);
    let bb = t2.sub(t1);
    let f2 = t1.sub(t2.sub(bb)).add(p2.sub(bb));
    let lo = s.fma(L::splat(c.nb.1), u.fma(L::splat(c.ng.1), L::splat(c.a.1)));
    t2.add(lo.add(f1.add(f2).add(e1.add(e2))))
}

/// Σ over one lane group of points (p = v₀ + s e₁ + u e₂) of Σ_k θ_k⟨n, c_k⟩/|c_k| and of
/// its error terms |θ_k⟨n, c_k⟩/|c_k||.
#[inline(always)]
fn group<L: Lanes>(p: &[L; 3], s: L, u: L, r: &[V3<f64>], e: &[V3<f64>], co: &[Coef]) -> (L, L) {
    let m = r.len();
    let rel = |q: &V3<f64>| {
        [
            L::splat(q[0]).sub(p[0]),
            L::splat(q[1]).sub(p[1]),
            L::splat(q[2]).sub(p[2]),
        ]
    };
    let zero = L::splat(0.0);
    let first = rel(&r[0]);
    let mut r0 = first;
    let (mut v, mut sc) = (zero, zero);
    for k in 0..m {
        let r1 = if k + 1 < m { rel(&r[k + 1]) } else { first };
        let ek = &e[k];
        let (ex, ey, ez) = (L::splat(ek[0]), L::splat(ek[1]), L::splat(ek[2]));
        let cx = r0[1].mul(ez).sub(r0[2].mul(ey));
        let cy = r0[2].mul(ex).sub(r0[0].mul(ez));
        let cz = r0[0].mul(ey).sub(r0[1].mul(ex));
        let cn = cx.fma(cx, cy.fma(cy, cz.mul(cz))).sqrt();
        let d = r0[0].fma(r1[0], r0[1].fma(r1[1], r0[2].mul(r1[2])));
        let th = atan2_pos(cn, d);
        let nc = affine_dd(&co[k], s, u);
        // θ/|c| (0 where c = 0: p on the line of the edge, outside it, θ = 0)
        let q = cn.gt_select(zero, th.div(cn), zero);
        let t = q.mul(nc);
        v = v.add(t);
        sc = sc.add(t.abs());
        r0 = r1;
    }
    (v, sc)
}

/// ∫_E Σ_k θ_k⟨n, c_k⟩/|c_k| dE by the order-n rule, and the same of the terms' magnitudes.
#[inline(always)]
fn integrate<L: Lanes>(em: &[V3<f64>], r: &[V3<f64>], order: usize) -> (f64, f64) {
    let rule = &rules()[order];
    let m = r.len();
    let mut ebuf = [[0.0; 3]; 16];
    let mut cbuf = [Coef::default(); 16];
    let mut heap = (Vec::new(), Vec::new());
    let (e, co): (&mut [V3<f64>], &mut [Coef]) = if m <= 16 {
        (&mut ebuf[..m], &mut cbuf[..m])
    } else {
        heap.0.resize(m, [0.0; 3]);
        heap.1.resize(m, Coef::default());
        (&mut heap.0, &mut heap.1)
    };
    for k in 0..m {
        e[k] = sub(&r[(k + 1) % m], &r[k]);
    }
    // the emitter's area vector N from the exact vertex differences, and 1/|N|
    let v0 = &em[0];
    let mut area = [Dd::default(); 3];
    for k in 1..em.len() - 1 {
        let c = dd::cross(&dd::vdiff(&em[k], v0), &dd::vdiff(&em[k + 1], v0));
        area = std::array::from_fn(|i| area[i] + c[i]);
    }
    let inv_n = 1.0 / norm(&area.map(|x| x.hi));
    let (mut tot, mut sct) = (0.0, 0.0);
    for k in 1..em.len() - 1 {
        let e1 = sub(&em[k], v0);
        let e2 = sub(&em[k + 1], &em[k]);
        let (e1d, e2d) = (dd::vdiff(&em[k], v0), dd::vdiff(&em[k + 1], &em[k]));
        for j in 0..m {
            let ej = dd::vdiff(&r[(j + 1) % m], &r[j]);
            let tp = |x: &dd::V3dd| {
                let t = dd::dot(&area, &dd::cross(x, &ej)).scale(inv_n);
                (t.hi, t.lo)
            };
            let nb = tp(&e1d);
            let ng = tp(&e2d);
            co[j] = Coef {
                a: tp(&dd::vdiff(&r[j], v0)),
                nb: (-nb.0, -nb.1),
                ng: (-ng.0, -ng.1),
            };
        }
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
            let (v, sv) = group(&p, s, u, r, e, co);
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
fn integrate_avx2(em: &[V3<f64>], r: &[V3<f64>], order: usize) -> (f64, f64) {
    use super::lanes::{S4, Two};
    integrate::<Two<S4>>(em, r, order)
}

/// A_A F_AB for clipped polygons a, b (normals facing each other) by the plan's side and
/// order, and its error estimate (module docs; the emitter's normal is its vertices' own).
pub fn exchange(a: &[V3<f64>], b: &[V3<f64>], p: Plan) -> (f64, f64) {
    let (em, r) = if p.over_a { (a, b) } else { (b, a) };
    let (v, s) = {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: the CPU has AVX2 and FMA (checked just above)
                unsafe { integrate_avx2(em, r, p.n) }
            } else {
                integrate::<S1>(em, r, p.n)
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        integrate::<S1>(em, r, p.n)
    };
    (
        -v / (2.0 * PI),
        ERROR_FACTOR * f64::EPSILON * s / (2.0 * PI),
    )
}

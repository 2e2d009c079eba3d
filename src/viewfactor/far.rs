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
//! - **The rule.** A collapsed Gauss rule on each triangle of E's rule (a triangle of E's fan
//!   (v₀, v_k, v_{k+1}), or a piece of one, see below) from its apex P₀, the vertex facing its
//!   shortest edge: p = P₀ + σ(P₁ − P₀) + στ(P₂ − P₁), weight ∝ σ, order n along σ (the lines
//!   from the apex) and at each node σ_i its own order n_i ≤ n along τ (the segment across,
//!   of length σ_i ℓ, ℓ = |P₂ − P₁|); the points go through the kernel eight at a time
//!   ([`super::lanes`], two AVX2 registers).
//! - **The order, from the true distance δ between E and R.** F_{dE→R} is analytic in p except
//!   at R's boundary (c_k = 0 with θ_k = π, or |R_k|² = 0, continued to complex p; the terms
//!   θ_k c_k/|c_k| are analytic through c_k = 0 where θ_k = 0). The product rule's error is
//!   at most the sum of the errors of the 1-D rules along the segments of the rule's lines
//!   in E (the σ-lines from the apex, each of length ≤ D, the triangle's diameter, and the
//!   τ-segment at each node σ_i, of length σ_i ℓ); along a segment of length L at distance
//!   ≥ δ from every singular point the 1-D Gauss rule converges at the Bernstein-ellipse rate
//!   ρ = h + (1 + h²)^{1/2}, h = 2δ/L (the spheroid argument of [`super::contour`]: a point q
//!   at distance δ from a segment of length L has |q − p₀| + |q − p₁| ≥ (L² + 4δ²)^{1/2}).
//!   The order is n = ⌈[`ORDER_K`]/ln ρ⌉ + 1 (ρ^{−2(n−1)} ≤ e^{−2·ORDER_K}), with L = D along
//!   σ and L = σ_i ℓ across. The order across used to be the one along (one product rule of
//!   n² points); following the segment's length, with the apex facing the shortest edge, the
//!   bench's 52 far pairs take 101 points on average instead of 252 (the sum over the nodes
//!   of the orders across, padded to lane groups), at the same bound on every segment. The
//!   side with fewer points is tried first, the other
//!   when the first one's estimate is too large. δ is the distance of
//!   the two convex polygons: the least of the edge-to-edge distances and the distances of
//!   each one's vertices to the other where they project inside it (an edge pair is measured
//!   only where |m_i − m_j| − h_i − h_j, m the edges' midpoints and h their half-lengths, is
//!   below the distance found so far).
//! - **Pieces** ([`plans`]). Where R is close to E (δ below a quarter of a fan triangle's
//!   diameter D), the order n ~ ORDER_K·D/(2δ) is needed only near the closest point: the
//!   triangle is split into four at its edges' midpoints (exact in the fan triangle's (s, u),
//!   which the rule's points are mapped back to, so the double-double coefficients stay one
//!   set per fan triangle) when the four, each at the order from its own distance to R, have
//!   fewer points, recursively to [`MAX_DEPTH`] levels; a piece's truncation is bounded by
//!   the same argument on the piece. This also integrates pairs too close for one rule of
//!   order ≤ [`MAX_ORDER`]: in `tests/viewfactor_routes.rs`'s 400 random pairs, 2 that took
//!   MPFR now stay in f64. Measured: splitting below half the diameter cut the closest bench
//!   pairs' points by 30–45 % (1528 → 1096, 2032 → 1208), but the four distances of every
//!   split looked at (about 0.4 µs each) cost as much as that saved, hence the quarter (these
//!   counts are of the product rule of n² points, before the orders across; with them, one
//!   of the bench's 52 far pairs is split on the side tried first). A piece's cost in the
//!   comparison is its rule's points with the orders across.
//! - **The cosine factor in double-double.** ⟨n, c_k⟩ is what cancels where R is seen nearly
//!   edge-on from E (or lies near E's plane): it is the triple product det(n, R_k, E_k), and
//!   rounding R_k, E_k or n to f64 changes it by about ε|R_k||E_k|, far more than its value.
//!   Over one fan triangle it is affine in the rule's (s, u): α_k − sβ_k − uγ_k, with α_k,
//!   β_k, γ_k triple products of E's area vector N (divided by |N|) and exact vertex
//!   differences, computed once per triangle and edge in double-double ([`super::dd`]), and
//!   evaluated at each point with the products' and sums' rounding errors added back. Every
//!   other factor of a term (θ_k from |c_k| and R_k·R_{k+1}, |c_k|) is then computed with a
//!   relative error of a few ε.
//! - **The f64 cosine factor** ([`exchange_fast`], the first kernel [`route`] tries). The
//!   double-double evaluation of ⟨n, c_k⟩ costs about a quarter of a point's operations and
//!   matters only where the factor cancels. The first kernel takes α_k + sβ'_k + uγ'_k from
//!   the coefficients' high parts (two FMAs), whose error is at most about
//!   1.5ε(|α_k| + s|β'_k| + u|γ'_k|) (the dropped low parts, ε/2 of each, and two roundings),
//!   and adds θ_k/|c_k| (|α_k| + s|β'_k| + u|γ'_k|) to each point's magnitudes, so its
//!   estimate is [`ERROR_FACTOR`]·ε·Σ w (|t| + θ_k/|c_k| Σ|coefficient terms|)/(2π). Where
//!   only that added part fails the gate (the factor cancels), the double-double kernel
//!   ([`exchange`]) runs on the same side; measured on `tests/viewfactor_routes.rs`'s 400
//!   pairs: the same 330 pairs stay on the far route, error ≤ 0.15 of the estimate.
//! - **θ_k/|c_k| from the half angle** ([`super::lanes::half_angle_ratio`]): with
//!   S = |R_k||R_{k+1}| + R_k·R_{k+1}, tan(θ_k/2) = |c_k|/S and θ_k/|c_k| = 2g(z)/S,
//!   z = |c_k|²/S², g(z) = atan(√z)/√z a polynomial of degree 14 (0.52 ulp,
//!   `reference/gen_atan_half.py`): one division, no atan2 and no square root of |c_k|²
//!   (|R_k| is one per vertex), where every lane's edge subtends at most 67°. Measured by
//!   callgrind on a product rule of 64 and 256 points: 174 → 140 instructions per point. On
//!   the bench's 52 far pairs 15 % of the (lane group, edge) pairs are beyond 67° and take
//!   [`super::lanes::atan2_ratio`]: atan2 (two divisions, [`super::lanes::atan2_pos`]) and
//!   the quotient (a third) as one quotient of homogeneous polynomials, where every lane is
//!   in its range (else the two steps).
//! - **The rule's points** come from iterators over the rules (no index checks), and the
//!   orders across from one search that goes on where the last node's stopped (the nodes
//!   ascend, so the orders only grow): with the half angle, 140 → 110 instructions per point,
//!   and the plans' share of a far pair 9.2k → 6.2k instructions.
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
//! - **The edge-on kernel** ([`exchange_edge_on`], tried by [`route`] when the plain kernels'
//!   estimates fail on both sides). Where p lies near R's plane (relative to its distance
//!   from R), or R near E's plane, every unit normal c_k/|c_k| is nearly ±n_R and the terms
//!   are ±θ_k of size 1 adding up to almost 0 (the planar angles of R's projection seen from
//!   p's foot add up to 0 outside it); f64 θ_k then costs ε·Σθ_k. The edge-on kernel splits
//!   each term along R's normal: with h = ⟨n_R, p − r₀⟩ and 2a_k = ⟨n_R, c_k⟩ (both affine in
//!   (s, u), in double-double as above), c_k = 2a_k n_R − h n_R × E_k, so
//!   Σ θ_k⟨n_E, c_k⟩/|c_k| = ⟨n_E, n_R⟩ G − h Σ θ_k m_k/|c_k|, m_k = ⟨n_E, n_R × E_k⟩, with
//!   |c_k| = (4a_k² + h²|E_k|²)^½ and G = Σ θ_k 2a_k/|c_k| (2π times the view factor of an
//!   element parallel to R). G is taken either so (the direct form) or, with the planar
//!   angle Δψ_k of edge k seen from p's foot, d = 2|a_k|/|E_k|, σ = |c_k|/|E_k| and t₁, t₂
//!   the edge's ends along it from the foot, as G = W − Σ sgn(a_k) ΔR_k (the winding form:
//!   W = 2π inside R's projection, else 0, exactly), where ΔR_k = Δψ_k − θ_k d/σ =
//!   X_k + θ_k h²/(σ(σ + d)) and X_k = Δψ_k − θ_k =
//!   atan2(|E_k| h²(dσ − t₁t₂)/(σ + d), (d² + t₁t₂)(σ² + t₁t₂) + dσ|E_k|²), every piece of
//!   the size of its value; each lane takes the form whose terms are smaller. The estimate is
//!   the same [`ERROR_FACTOR`]·ε·Σ|term|/(2π) with the winding terms' magnitudes including
//!   what the rounding of X_k's arguments moves it by (|∂X/∂y| ≤ 1/ρ, |∂X/∂x| = |y|/ρ²,
//!   ρ² = x² + y²). Measured: `tests/viewfactor_routes.rs` checks it on both sides of 240
//!   pairs seen nearly edge-on against 300 bits (error ≤ 0.64 of the estimate, the largest
//!   ratios only where the estimate is a few ulps); on 400 random pairs it was ≤ 0.27. It
//!   does not help where R is far and small (the sum over R's edges then cancels to first
//!   order in |R|/distance in either form): such pairs still go to MPFR.

use super::dd::{self, Dd};
use super::lanes::{Lanes, S1, atan2_pos, atan2_ratio, atan2_ratio_in_range, half_angle_try};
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

/// The Gauss–Legendre rules on [0, 1] of orders 0..=[`MAX_ORDER`] (nodes ascending, weights
/// summing to 1).
fn rules01() -> &'static [Vec<(f64, f64)>] {
    static RULES: OnceLock<Vec<Vec<(f64, f64)>>> = OnceLock::new();
    RULES.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|n| {
                if n == 0 {
                    return Vec::new();
                }
                let mut r: Vec<(f64, f64)> = gauss_legendre::<f64>(n)
                    .iter()
                    .map(|(x, w)| (0.5 * (1.0 + x), 0.5 * w))
                    .collect();
                r.sort_by(|a, b| a.0.total_cmp(&b.0));
                r
            })
            .collect()
    })
}

/// sinh(ORDER_K/(n − 1)) for n = 0..=[`MAX_ORDER`] (infinite below 2): the order n suffices
/// for h = 2δ/L where h ≥ the n-th threshold (ln ρ = asinh h ≥ ORDER_K/(n − 1)).
fn thresholds() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|n| {
                if n < 2 {
                    f64::INFINITY
                } else {
                    (ORDER_K / (n - 1) as f64).sinh()
                }
            })
            .collect()
    })
}

/// The least order ≥ 3 whose threshold h reaches (the order of a segment of length L at
/// distance δ from the receiver, h = 2δ/L), None beyond [`MAX_ORDER`].
#[inline]
fn order_h(h: f64) -> Option<usize> {
    // NaN fails too
    if h.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let t = thresholds();
    (3..=MAX_ORDER).find(|&n| h >= t[n])
}

/// Distance from point p to the convex planar polygon poly (unit normal n) when p projects
/// inside it, else None.
fn point_face_distance(p: &V3<f64>, poly: &[V3<f64>], n: &V3<f64>) -> Option<f64> {
    let k = poly.len();
    for i in 0..k {
        let e = sub(&poly[(i + 1) % k], &poly[i]);
        let w = sub(p, &poly[i]);
        // ⟨e × w, n⟩ in plain products: a wrong sign near the boundary only swaps this
        // distance for the edges' (equal there to rounding), and the fused cross product
        // costs a call per FMA outside the AVX2 kernels
        let c = [
            e[1] * w[2] - e[2] * w[1],
            e[2] * w[0] - e[0] * w[2],
            e[0] * w[1] - e[1] * w[0],
        ];
        if dot(&c, n) < 0.0 {
            return None;
        }
    }
    Some(dot(&sub(p, &poly[0]), n).abs())
}

/// The distance between two convex planar polygons that do not cross (each wholly in front
/// of the other): the least edge-to-edge distance and vertex-to-face distance. An edge pair
/// whose midpoints are farther apart than the distance found so far plus their half-lengths
/// cannot be closer (nor a vertex farther from the other's plane), so it is skipped; the edge
/// pair with the closest such bound is measured first.
pub fn distance(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> f64 {
    const K: usize = 8;
    if a.len() > K || b.len() > K {
        return distance_all(a, na, b, nb);
    }
    let mid = |p: &[V3<f64>]| -> [(V3<f64>, f64); K] {
        std::array::from_fn(|i| {
            if i >= p.len() {
                return ([0.0; 3], 0.0);
            }
            let (p0, p1) = (&p[i], &p[(i + 1) % p.len()]);
            let m = std::array::from_fn(|c| 0.5 * (p0[c] + p1[c]));
            (m, 0.5 * norm(&sub(p1, p0)))
        })
    };
    let (ma, mb) = (mid(a), mid(b));
    // |m_i − m_j| − h_i − h_j ≤ the edges' distance
    let bound = |i: usize, j: usize| norm(&sub(&ma[i].0, &mb[j].0)) - ma[i].1 - mb[j].1;
    let edge_pair = |i: usize, j: usize| {
        let (a0, a1) = (&a[i], &a[(i + 1) % a.len()]);
        let (b0, b1) = (&b[j], &b[(j + 1) % b.len()]);
        super::contour::segment_distance(a0, a1, b0, b1)
    };
    let mut first = (0, 0, f64::INFINITY);
    for i in 0..a.len() {
        for j in 0..b.len() {
            let lb = bound(i, j);
            if lb < first.2 {
                first = (i, j, lb);
            }
        }
    }
    let mut d = edge_pair(first.0, first.1);
    for i in 0..a.len() {
        for j in 0..b.len() {
            if (i, j) != (first.0, first.1) && bound(i, j) < d {
                d = d.min(edge_pair(i, j));
            }
        }
    }
    for p in a {
        if dot(&sub(p, &b[0]), nb).abs() < d
            && let Some(x) = point_face_distance(p, b, nb)
        {
            d = d.min(x);
        }
    }
    for q in b {
        if dot(&sub(q, &a[0]), na).abs() < d
            && let Some(x) = point_face_distance(q, a, na)
        {
            d = d.min(x);
        }
    }
    d
}

/// [`distance`] measuring every edge pair and vertex.
fn distance_all(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> f64 {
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
    if !h.is_finite() {
        return None;
    }
    order_h(h)
}

/// Deepest split of an emitter triangle into four ([`plans`]).
pub const MAX_DEPTH: u32 = 6;

/// One triangle of the emitter's rule: a triangle in the (s, u) coordinates of the emitter's
/// fan triangle `root` (p = v₀ + s e₁ + u e₂, the fan triangle being (0, 0), (1, 0), (1, 1)),
/// its vertex 0 the apex of its collapsed rule (the vertex opposite its shortest edge), `n`
/// the order along the lines from the apex, `ht` = 2δ/ℓ (ℓ the shortest edge's length, δ the
/// piece's distance from the receiver; the order across, at the line σ from the apex, is that
/// of h = ht/σ) and `points` its rule's points. The vertices are dyadic (midpoints of
/// midpoints), exact in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    pub root: usize,
    pub s: [f64; 3],
    pub u: [f64; 3],
    pub n: usize,
    pub ht: f64,
    pub points: usize,
}

/// Which side to integrate over, and the pieces of its rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// integrate over A (else over B)
    pub over_a: bool,
    /// ordered by `root`
    pub pieces: Vec<Piece>,
}

impl Plan {
    /// The rule's points (padded to lane groups).
    pub fn points(&self) -> usize {
        self.pieces.iter().map(|p| p.points).sum()
    }
}

/// The order across at the next node σ of a collapsed rule of order `n` along, h = ht/σ
/// (module docs, "the rule"): the least m ≥ 3 whose threshold h reaches, at most n (ht/σ ≥
/// ht ≥ 2δ/diam: never above the order along), as `order_h` but from the order `m` of the
/// node before. The nodes ascend, so h descends and the order only grows: each node's search
/// starts where the last one stopped.
#[inline(always)]
fn next_order_across(m: &mut usize, n: usize, h: f64) -> usize {
    let t = thresholds();
    // NaN (incomparable) runs to n, as in order_h
    while *m < n && h.partial_cmp(&t[*m]).is_none_or(|o| o.is_lt()) {
        *m += 1;
    }
    *m
}

/// The orders across of the collapsed rule of order `n` along with `ht` = 2δ/ℓ, one per
/// node σ_i from the apex: the order of h = ht/σ_i ([`next_order_across`]).
#[inline]
fn orders_across(n: usize, ht: f64) -> impl Iterator<Item = (f64, f64, usize)> {
    let mut m = 3;
    rules01()[n].iter().map(move |&(x, w)| {
        let nt = next_order_across(&mut m, n, ht / x);
        (x, w, nt)
    })
}

/// A piece for the triangle (s, u) (3-D vertices v) at distance `delta` from the receiver:
/// turned so that vertex 0 faces the shortest edge, None when too close for [`MAX_ORDER`].
fn leaf(root: usize, s: [f64; 3], u: [f64; 3], v: &[V3<f64>; 3], delta: f64) -> Option<Piece> {
    let len = |a: usize, b: usize| norm(&sub(&v[a], &v[b]));
    // the edge opposite vertex k
    let opp = [len(1, 2), len(2, 0), len(0, 1)];
    let k = (0..3)
        .min_by(|&i, &j| opp[i].total_cmp(&opp[j]))
        .unwrap_or(0);
    let diam = opp.iter().fold(0.0f64, |m, &x| m.max(x));
    let n = order(delta, diam)?;
    let ht = 2.0 * delta / opp[k];
    let rot = |x: [f64; 3]| [x[k], x[(k + 1) % 3], x[(k + 2) % 3]];
    let pts: usize = orders_across(n, ht).map(|(_, _, nt)| nt).sum();
    Some(Piece {
        root,
        s: rot(s),
        u: rot(u),
        n,
        ht,
        points: pts.div_ceil(8).max(1) * 8,
    })
}

/// The pieces of fan triangle `root` (v₀, e₁, e₂) of an emitter (unit normal ne) against the
/// receiver r (unit normal nr), for the triangle (s, u) at distance `delta` from r: the
/// triangle at its order, or its four halves when their points together are fewer (or it is
/// too close for [`MAX_ORDER`]), recursively to [`MAX_DEPTH`]; false when a piece stays too
/// close. Halves are looked at only when the triangle is closer than a quarter of its
/// diameter (their distances cost about as much as the points they save further off) and
/// even halves δ + D away would save points.
#[allow(clippy::too_many_arguments)]
fn refine(
    tri: (&V3<f64>, &V3<f64>, &V3<f64>),
    root: usize,
    (s, u): ([f64; 3], [f64; 3]),
    delta: f64,
    r: &[V3<f64>],
    (ne, nr): (&V3<f64>, &V3<f64>),
    depth: u32,
    out: &mut Vec<Piece>,
) -> bool {
    let at = |s: f64, u: f64| -> V3<f64> {
        std::array::from_fn(|c| tri.0[c] + s * tri.1[c] + u * tri.2[c])
    };
    let v = [at(s[0], u[0]), at(s[1], u[1]), at(s[2], u[2])];
    let diam = diameter(&v);
    let p0 = leaf(root, s, u, &v, delta);
    let cost0 = p0.map(|p| p.points);
    // the halves are similar to the triangle at half its size: at most δ + D away
    let lower = || {
        let half = v.map(|x| x.map(|c| 0.5 * c));
        leaf(root, s, u, &half, delta + diam).map_or(usize::MAX, |p| 4 * p.points)
    };
    if depth < MAX_DEPTH && 4.0 * delta < diam && cost0.is_none_or(|c| lower() < c) {
        let mid = |a: usize, b: usize| (0.5 * (s[a] + s[b]), 0.5 * (u[a] + u[b]));
        let (m01, m12, m20) = (mid(0, 1), mid(1, 2), mid(2, 0));
        let kids = [
            [(s[0], u[0]), m01, m20],
            [m01, (s[1], u[1]), m12],
            [m20, m12, (s[2], u[2])],
            [m01, m12, m20],
        ];
        let kd = kids.map(|k| {
            let kv = k.map(|(s, u)| at(s, u));
            let d = distance(&kv, ne, r, nr);
            let st = (k.map(|x| x.0), k.map(|x| x.1));
            (d, leaf(root, st.0, st.1, &kv, d).map(|p| p.points))
        });
        let kid_cost: Option<usize> = kd.iter().map(|k| k.1).sum();
        if cost0.is_none() || kid_cost.is_none_or(|c| c < cost0.unwrap_or(0)) {
            let start = out.len();
            for (k, (d, _)) in kids.iter().zip(kd) {
                let st = (k.map(|x| x.0), k.map(|x| x.1));
                if !refine(tri, root, st, d, r, (ne, nr), depth + 1, out) {
                    out.truncate(start);
                    return p0.is_some_and(|p| {
                        out.push(p);
                        true
                    });
                }
            }
            return true;
        }
    }
    p0.is_some_and(|p| {
        out.push(p);
        true
    })
}

/// The two sides for clipped polygons a, b, the one with fewer points first; None for a side
/// that some piece leaves too close for [`MAX_ORDER`]. Each fan triangle of the side is one
/// piece at the order from its distance to the other polygon, or split into four while that
/// saves points (module docs).
pub fn plans(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> [Option<Plan>; 2] {
    let delta = distance(a, na, b, nb);
    let side = |em: &[V3<f64>], r: &[V3<f64>], over_a: bool| {
        let normals = if over_a { (na, nb) } else { (nb, na) };
        let mut pieces = Vec::new();
        for k in 1..em.len() - 1 {
            let e1 = sub(&em[k], &em[0]);
            let e2 = sub(&em[k + 1], &em[k]);
            // a triangle is its own fan: its distance is the polygons'
            let d = if em.len() == 3 {
                delta
            } else {
                distance(&[em[0], em[k], em[k + 1]], normals.0, r, normals.1)
            };
            let st = ([0.0, 1.0, 1.0], [0.0, 0.0, 1.0]);
            if !refine((&em[0], &e1, &e2), k, st, d, r, normals, 0, &mut pieces) {
                return None;
            }
        }
        Some(Plan { over_a, pieces })
    };
    match (side(a, b, true), side(b, a, false)) {
        (Some(pa), Some(pb)) if pb.points() < pa.points() => [Some(pb), Some(pa)],
        (pa, pb) => {
            if pa.is_some() {
                [pa, pb]
            } else {
                [pb, pa]
            }
        }
    }
}

/// A kernel over one lane group of a piece's points (s, u): the value and its terms'
/// magnitudes. A trait with an always-inlined method, not only a closure: a closure the
/// compiler does not inline is compiled on its own, outside the AVX2 caller's
/// `target_feature` context, and every lane operation in it becomes a call (the edge-on
/// kernel, whose closure was too large to inline, ran about 55× slower per point that way).
trait PointKernel<L> {
    fn at(&mut self, s: L, u: L) -> (L, L, L);
}

/// The plain kernels' points ([`group`]): p = v₀ + s e₁ + u e₂ on one fan triangle of the
/// emitter.
struct PlainPoints<'a, const FAST: bool> {
    e1: V3<f64>,
    e2: V3<f64>,
    v0: &'a V3<f64>,
    r: &'a [V3<f64>],
    e: &'a [V3<f64>],
    co: &'a [Coef],
}

impl<L: Lanes, const FAST: bool> PointKernel<L> for PlainPoints<'_, FAST> {
    #[inline(always)]
    fn at(&mut self, s: L, u: L) -> (L, L, L) {
        let p: [L; 3] = std::array::from_fn(|c| {
            s.fma(
                L::splat(self.e1[c]),
                u.fma(L::splat(self.e2[c]), L::splat(self.v0[c])),
            )
        });
        group::<L, FAST>(&p, s, u, self.r, self.e, self.co)
    }
}

/// The edge-on kernel's points: p = v₀ + s e₁ + u e₂ on one fan triangle of the emitter.
struct EdgeOnPoints<'a> {
    e1: V3<f64>,
    e2: V3<f64>,
    v0: &'a V3<f64>,
    r: &'a [V3<f64>],
    e: &'a [V3<f64>],
    co: &'a [EdgeOn],
    hco: &'a Coef,
    ne_nr: f64,
}

impl<L: Lanes> PointKernel<L> for EdgeOnPoints<'_> {
    #[inline(always)]
    fn at(&mut self, s: L, u: L) -> (L, L, L) {
        let p: [L; 3] = std::array::from_fn(|c| {
            s.fma(
                L::splat(self.e1[c]),
                u.fma(L::splat(self.e2[c]), L::splat(self.v0[c])),
            )
        });
        let (v, sv) = group_edge_on(&p, (s, u), self.r, self.e, self.co, self.hco, self.ne_nr);
        (v, sv, L::splat(0.0))
    }
}

/// The points of a piece's collapsed rule in its own (σ, σ·τ) coordinates, σ from the apex
/// (vertex 0): the order-n rule in σ and at each σ_i the rule of [`orders_across`] in τ,
/// weight w_i σ_i w_j (the weights sum to ½, the unit triangle's area), a lane group at
/// a time, the last one padded with zero-weight points at the centroid.
struct PiecePoints {
    along: std::slice::Iter<'static, (f64, f64)>,
    ht: f64,
    n: usize,
    m: usize,
    // the node σ_i along and its weight, and the rule across at it
    x: f64,
    wx: f64,
    across: std::slice::Iter<'static, (f64, f64)>,
}

impl PiecePoints {
    fn new(pc: &Piece) -> Self {
        PiecePoints {
            along: rules01()[pc.n].iter(),
            ht: pc.ht,
            n: pc.n,
            m: 3,
            x: 0.0,
            wx: 0.0,
            across: [].iter(),
        }
    }

    /// The next `k` (≤ 8) points into (s, u, w); false when none was left.
    #[inline(always)]
    fn fill(&mut self, k: usize, s: &mut [f64; 8], u: &mut [f64; 8], w: &mut [f64; 8]) -> bool {
        let mut l = 0;
        while l < k {
            if let Some(&(t, wt)) = self.across.next() {
                s[l] = self.x;
                u[l] = self.x * t;
                w[l] = self.wx * wt * self.x;
                l += 1;
            } else if let Some(&(x, wx)) = self.along.next() {
                let nt = next_order_across(&mut self.m, self.n, self.ht / x);
                (self.x, self.wx) = (x, wx);
                self.across = rules01()[nt].iter();
            } else {
                break;
            }
        }
        if l == 0 {
            return false;
        }
        for m in l..k {
            s[m] = 2.0 / 3.0;
            u[m] = 1.0 / 3.0;
            w[m] = 0.0;
        }
        true
    }
}

/// Σ over a piece's rule of w·f(s, u), w·g(s, u) and w·h(s, u), (f, g, h) = `kernel` at the
/// root coordinates, times the piece's Jacobian in them.
#[inline(always)]
fn piece_sum<L: Lanes>(pc: &Piece, mut kernel: impl PointKernel<L>) -> (f64, f64, f64) {
    let (ds1, ds2) = (L::splat(pc.s[1] - pc.s[0]), L::splat(pc.s[2] - pc.s[1]));
    let (du1, du2) = (L::splat(pc.u[1] - pc.u[0]), L::splat(pc.u[2] - pc.u[1]));
    let det = ((pc.s[1] - pc.s[0]) * (pc.u[2] - pc.u[1])
        - (pc.s[2] - pc.s[1]) * (pc.u[1] - pc.u[0]))
        .abs();
    let (s0, u0) = (L::splat(pc.s[0]), L::splat(pc.u[0]));
    let (mut acc, mut sc, mut sa) = (L::splat(0.0), L::splat(0.0), L::splat(0.0));
    let mut pts = PiecePoints::new(pc);
    let (mut bs, mut bu, mut bw) = ([0.0; 8], [0.0; 8], [0.0; 8]);
    while pts.fill(L::N, &mut bs, &mut bu, &mut bw) {
        let s = L::load(&bs);
        let u = L::load(&bu);
        let w = L::load(&bw);
        let sr = s.fma(ds1, u.fma(ds2, s0));
        let ur = s.fma(du1, u.fma(du2, u0));
        let (v, sv, av) = kernel.at(sr, ur);
        acc = w.fma(v, acc);
        sc = w.fma(sv, sc);
        sa = w.fma(av, sa);
    }
    (det * acc.sum(), det * sc.sum(), det * sa.sum())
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

/// Σ over one lane group of points (p = v₀ + s e₁ + u e₂) of Σ_k θ_k⟨n, c_k⟩/|c_k|, of
/// its error terms |θ_k⟨n, c_k⟩/|c_k||, and (FAST: ⟨n, c_k⟩ from the f64 coefficients, module
/// docs) of θ_k/|c_k| (|α_k| + s|β_k| + u|γ_k|), else 0.
#[inline(always)]
fn group<L: Lanes, const FAST: bool>(
    p: &[L; 3],
    s: L,
    u: L,
    r: &[V3<f64>],
    e: &[V3<f64>],
    co: &[Coef],
) -> (L, L, L) {
    let m = r.len();
    let zero = L::splat(0.0);
    let norm = |r: &[L; 3]| r[0].fma(r[0], r[1].fma(r[1], r[2].mul(r[2]))).sqrt();
    let first = rel_lanes(&r[0], p);
    let first_n = norm(&first);
    let (mut r0, mut n0) = (first, first_n);
    let (mut v, mut sc, mut sa) = (zero, zero, zero);
    for k in 0..m {
        let (r1, n1) = if k + 1 < m {
            let r1 = rel_lanes(&r[k + 1], p);
            (r1, norm(&r1))
        } else {
            (first, first_n)
        };
        let ek = &e[k];
        let (ex, ey, ez) = (L::splat(ek[0]), L::splat(ek[1]), L::splat(ek[2]));
        let cx = r0[1].mul(ez).sub(r0[2].mul(ey));
        let cy = r0[2].mul(ex).sub(r0[0].mul(ez));
        let cz = r0[0].mul(ey).sub(r0[1].mul(ex));
        let c2 = cx.fma(cx, cy.fma(cy, cz.mul(cz)));
        let d = r0[0].fma(r1[0], r0[1].fma(r1[1], r0[2].mul(r1[2])));
        // θ/|c|: from the half angle where every lane's edge subtends at most 67°
        // (no atan2, no square root of |c|²); else with one division where every lane is
        // in atan2_ratio's range, else atan2 and the quotient (0 where c = 0: p on the line
        // of the edge, outside it, θ = 0)
        let q = if let Some(q) = half_angle_try(c2, n0, n1, d) {
            q
        } else {
            let cn = c2.sqrt();
            if atan2_ratio_in_range(cn, d) {
                atan2_ratio(cn, d)
            } else {
                let th = atan2_pos(cn, d);
                cn.gt_select(zero, th.div(cn), zero)
            }
        };
        let c = &co[k];
        let nc = if FAST {
            s.fma(L::splat(c.nb.0), u.fma(L::splat(c.ng.0), L::splat(c.a.0)))
        } else {
            affine_dd(c, s, u)
        };
        let t = q.mul(nc);
        v = v.add(t);
        sc = sc.add(t.abs());
        if FAST {
            let mag = s.fma(
                L::splat(c.nb.0.abs()),
                u.fma(L::splat(c.ng.0.abs()), L::splat(c.a.0.abs())),
            );
            sa = q.fma(mag, sa);
        }
        (r0, n0) = (r1, n1);
    }
    (v, sc, sa)
}

/// ∫_E Σ_k θ_k⟨n, c_k⟩/|c_k| dE by the pieces' rules, the same of the terms' magnitudes, and
/// (FAST) of the cosine factors' rounding bounds ([`group`]).
#[inline(always)]
fn integrate<L: Lanes, const FAST: bool>(
    em: &[V3<f64>],
    r: &[V3<f64>],
    pieces: &[Piece],
) -> (f64, f64, f64) {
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
    let (mut tot, mut sct, mut sat) = (0.0, 0.0, 0.0);
    for k in 1..em.len() - 1 {
        let mine = pieces.iter().filter(|p| p.root == k);
        if mine.clone().next().is_none() {
            continue;
        }
        let e1 = sub(&em[k], v0);
        let e2 = sub(&em[k + 1], &em[k]);
        let (e1d, e2d) = (dd::vdiff(&em[k], v0), dd::vdiff(&em[k + 1], &em[k]));
        let (ne1, ne2) = (dd::cross(&area, &e1d), dd::cross(&area, &e2d));
        for j in 0..m {
            let ej = dd::vdiff(&r[(j + 1) % m], &r[j]);
            let tp = |x: &dd::V3dd| {
                let t = dd::dot(&area, &dd::cross(x, &ej)).scale(inv_n);
                (t.hi, t.lo)
            };
            // ⟨N, e × E_j⟩ = ⟨E_j, N × e⟩: N × e₁, N × e₂ once per fan triangle
            let nb = dd::dot(&ej, &ne1).scale(inv_n);
            let ng = dd::dot(&ej, &ne2).scale(inv_n);
            let (nb, ng) = ((nb.hi, nb.lo), (ng.hi, ng.lo));
            co[j] = Coef {
                a: tp(&dd::vdiff(&r[j], v0)),
                nb: (-nb.0, -nb.1),
                ng: (-ng.0, -ng.1),
            };
        }
        let jac = norm(&cross(&e1, &e2));
        for pc in mine {
            let kernel = PlainPoints::<FAST> {
                e1,
                e2,
                v0,
                r,
                e,
                co,
            };
            let (v, sv, av) = piece_sum::<L>(pc, kernel);
            tot += jac * v;
            sct += jac * sv;
            sat += jac * av;
        }
    }
    (tot, sct, sat)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn integrate_avx2(em: &[V3<f64>], r: &[V3<f64>], pieces: &[Piece]) -> (f64, f64, f64) {
    use super::lanes::{S4, Two};
    integrate::<Two<S4>, false>(em, r, pieces)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn integrate_fast_avx2(em: &[V3<f64>], r: &[V3<f64>], pieces: &[Piece]) -> (f64, f64, f64) {
    use super::lanes::{S4, Two};
    integrate::<Two<S4>, true>(em, r, pieces)
}

/// A_A F_AB for clipped polygons a, b (normals facing each other) by the plan's side and
/// order, and its error estimate (module docs; the emitter's normal is its vertices' own).
pub fn exchange(a: &[V3<f64>], b: &[V3<f64>], p: &Plan) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    let avx2: Option<Avx2Integrator> = Some(integrate_avx2);
    #[cfg(not(target_arch = "x86_64"))]
    let avx2: Option<Avx2Integrator> = None;
    let (x, e, _) = run_plan(a, b, p, integrate::<S1, false>, avx2);
    (x, e)
}

/// [`exchange`] with the cosine factor ⟨n, c_k⟩ from the f64 coefficients (module docs, "the
/// f64 cosine factor"): A_A F_AB, its error estimate, and the part of that estimate that
/// [`exchange`] would have too (the rounding of the sum, without the cosine factors').
pub fn exchange_fast(a: &[V3<f64>], b: &[V3<f64>], p: &Plan) -> (f64, f64, f64) {
    #[cfg(target_arch = "x86_64")]
    let avx2: Option<Avx2Integrator> = Some(integrate_fast_avx2);
    #[cfg(not(target_arch = "x86_64"))]
    let avx2: Option<Avx2Integrator> = None;
    run_plan(a, b, p, integrate::<S1, true>, avx2)
}

/// An integrator over a plan's pieces (emitter, receiver, pieces) → (value, magnitudes,
/// cosine factors' rounding bounds).
type Integrator = fn(&[V3<f64>], &[V3<f64>], &[Piece]) -> (f64, f64, f64);
/// The same, compiled for AVX2 and FMA (callable only where the CPU has them).
type Avx2Integrator = unsafe fn(&[V3<f64>], &[V3<f64>], &[Piece]) -> (f64, f64, f64);

/// A_A F_AB and its error estimate by one kernel on the plan's side: the AVX2 build where
/// the CPU has AVX2 and FMA, else the one-lane build.
fn run_plan(
    a: &[V3<f64>],
    b: &[V3<f64>],
    p: &Plan,
    portable: Integrator,
    avx2: Option<Avx2Integrator>,
) -> (f64, f64, f64) {
    let (em, r) = if p.over_a { (a, b) } else { (b, a) };
    let fast = avx2.filter(|_| {
        #[cfg(target_arch = "x86_64")]
        {
            std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            false
        }
    });
    let (v, s, sa) = match fast {
        // SAFETY: the CPU has AVX2 and FMA (checked just above)
        Some(f) => unsafe { f(em, r, &p.pieces) },
        None => portable(em, r, &p.pieces),
    };
    let k = ERROR_FACTOR * f64::EPSILON / (2.0 * PI);
    (-v / (2.0 * PI), k * (s + sa), k * s)
}

/// Per receiver edge k over one fan triangle, for the edge-on kernel: 2a_k = ⟨n_R, c_k⟩
/// (affine in the rule's (s, u), as [`Coef`]), |E_k|, 1/|E_k| and m_k = ⟨n_E, n_R × E_k⟩.
#[derive(Clone, Copy, Default)]
struct EdgeOn {
    a2: Coef,
    len: f64,
    inv_len: f64,
    m: f64,
}

/// q − p on lanes.
#[inline(always)]
fn rel_lanes<L: Lanes>(q: &V3<f64>, p: &[L; 3]) -> [L; 3] {
    [
        L::splat(q[0]).sub(p[0]),
        L::splat(q[1]).sub(p[1]),
        L::splat(q[2]).sub(p[2]),
    ]
}

/// The edge-on form of Σ_k θ_k⟨n_E, c_k⟩/|c_k| over one lane group (module docs, "edge-on
/// kernel"): the value and the sum of its terms' magnitudes.
#[inline(always)]
fn group_edge_on<L: Lanes>(
    p: &[L; 3],
    (s, u): (L, L),
    r: &[V3<f64>],
    e: &[V3<f64>],
    ed: &[EdgeOn],
    hco: &Coef,
    ne_nr: f64,
) -> (L, L) {
    let m = r.len();
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    // h: the height of p over R's plane (≥ 0 for p in front of R), h² and 2π
    let h = affine_dd(hco, s, u);
    let h2 = h.mul(h);
    // a function, not a closure: a closure that is not inlined is compiled outside the
    // caller's AVX2 context, and the lane operations in it stay calls
    let first = rel_lanes(&r[0], p);
    let mut r0 = first;
    // G by the direct form, by the winding form (W − Σ sgn ΔR, W added below), their terms'
    // magnitudes, the least 2a_k (≥ 0: p projects inside R), the in-plane part and its
    // magnitudes
    let (mut gd, mut gw, mut sd, mut sw) = (zero, zero, zero, zero);
    let mut amin = L::splat(f64::INFINITY);
    let (mut pp, mut sp) = (zero, zero);
    for k in 0..m {
        let r1 = if k + 1 < m {
            rel_lanes(&r[k + 1], p)
        } else {
            first
        };
        let c = &ed[k];
        let (len, inv_len) = (L::splat(c.len), L::splat(c.inv_len));
        let a2 = affine_dd(&c.a2, s, u);
        let hl = h.mul(len);
        // |c_k| = (4a_k² + h²|E_k|²)^½, σ = |c_k|/|E_k| (distance of p from the edge's
        // line), d = 2|a_k|/|E_k| (that of p's foot on R's plane)
        let cn = a2.fma(a2, hl.mul(hl)).sqrt();
        let sig = cn.mul(inv_len);
        let d = a2.abs().mul(inv_len);
        let ek = &e[k];
        let dot_e = r0[0].fma(
            L::splat(ek[0]),
            r0[1].fma(L::splat(ek[1]), r0[2].mul(L::splat(ek[2]))),
        );
        let t1 = dot_e.mul(inv_len);
        let t2 = t1.add(len);
        let pt = t1.mul(t2);
        let dd = r0[0].fma(r1[0], r0[1].fma(r1[1], r0[2].mul(r1[2])));
        let th = atan2_pos(cn, dd);
        let inv_sd = one.div(sig.add(d));
        // X = Δψ − θ = atan2(|E| h²(dσ − t₁t₂)/(σ + d), (d² + t₁t₂)(σ² + t₁t₂) + dσ|E|²)
        let y = len.mul(h2).mul(d.fma(sig, zero.sub(pt))).mul(inv_sd);
        let x = d
            .fma(d, pt)
            .mul(sig.fma(sig, pt))
            .add(d.mul(sig).mul(len.mul(len)));
        let ax = atan2_pos(y.abs(), x);
        let xk = y.gt_select(zero, ax, zero.sub(ax));
        // ΔR = X + θ h²/(σ(σ + d)); θ/|c_k| (0 where c_k = 0)
        let q = cn.gt_select(zero, th.div(cn), zero);
        let second = th
            .mul(h2)
            .mul(inv_sd)
            .mul(cn.gt_select(zero, len.div(cn), zero));
        let dr = xk.add(second);
        let sg = a2.gt_select(zero, one, zero.gt_select(a2, L::splat(-1.0), zero));
        let direct = q.mul(a2);
        let wind = zero.sub(sg.mul(dr));
        // the winding term's magnitude: |X|, |θ h²/(σ(σ + d))|, and what the rounding of
        // X's arguments moves X by (dσ − t₁t₂ and d² + t₁t₂ may cancel): with
        // ρ = (x² + y²)^½, |∂X/∂y| ≤ 1/ρ and |∂X/∂x| = |y|/ρ²
        let rho2 = x.fma(x, y.mul(y));
        let ys = len.mul(h2).mul(d.fma(sig, pt.abs())).mul(inv_sd);
        let xs = d
            .fma(d, pt.abs())
            .mul(sig.fma(sig, pt.abs()))
            .add(d.mul(sig).mul(len.mul(len)));
        let ex = rho2.gt_select(
            zero,
            ys.div(rho2.sqrt()).add(xs.mul(y.abs()).div(rho2)),
            zero,
        );
        let wind_mag = sg.abs().mul(ax.add(ex).add(second));
        gd = gd.add(direct);
        sd = sd.add(direct.abs());
        gw = gw.add(wind);
        sw = sw.add(wind_mag);
        amin = amin.min(a2);
        let perp = zero.sub(h.mul(q).mul(L::splat(c.m)));
        pp = pp.add(perp);
        sp = sp.add(perp.abs());
        r0 = r1;
    }
    // W = 2π where p's foot lies inside R (every 2a_k ≥ 0), else 0
    let w = zero.gt_select(amin, zero, L::splat(2.0 * PI));
    let gw = gw.add(w);
    let sw = sw.add(w);
    // the form whose terms are smaller
    let g = sd.gt_select(sw, gw, gd);
    let sg = sd.gt_select(sw, sw, sd);
    let ne = L::splat(ne_nr);
    (ne.mul(g).add(pp), ne.abs().mul(sg).add(sp))
}

/// The edge-on kernel's ∫_E Σ_k θ_k⟨n_E, c_k⟩/|c_k| dE by the pieces' rules, and the same of
/// its terms' magnitudes.
#[inline(always)]
fn integrate_edge_on<L: Lanes>(em: &[V3<f64>], r: &[V3<f64>], pieces: &[Piece]) -> (f64, f64, f64) {
    let m = r.len();
    let mut ebuf = [[0.0; 3]; 16];
    let mut cbuf = [EdgeOn::default(); 16];
    let mut heap = (Vec::new(), Vec::new());
    let (e, co): (&mut [V3<f64>], &mut [EdgeOn]) = if m <= 16 {
        (&mut ebuf[..m], &mut cbuf[..m])
    } else {
        heap.0.resize(m, [0.0; 3]);
        heap.1.resize(m, EdgeOn::default());
        (&mut heap.0, &mut heap.1)
    };
    for k in 0..m {
        e[k] = sub(&r[(k + 1) % m], &r[k]);
    }
    let area_dd = |v: &[V3<f64>]| {
        let mut area = [Dd::default(); 3];
        for k in 1..v.len() - 1 {
            let c = dd::cross(&dd::vdiff(&v[k], &v[0]), &dd::vdiff(&v[k + 1], &v[0]));
            area = std::array::from_fn(|i| area[i] + c[i]);
        }
        area
    };
    // both unit normals: n_E for ⟨n_E, n_R⟩ and m_k, n_R (from R's exact vertex
    // differences, in double-double) for 2a_k and h
    let area_e = area_dd(em);
    let inv_e = 1.0 / norm(&area_e.map(|x| x.hi));
    let n_e = area_e.map(|x| x.hi * inv_e);
    let area_r = area_dd(r);
    let inv_r = 1.0 / norm(&area_r.map(|x| x.hi));
    let n_r = area_r.map(|x| x.hi * inv_r);
    let ne_nr = dot(&n_e, &n_r);
    let v0 = &em[0];
    let tp = |x: &dd::V3dd, y: &dd::V3dd| {
        let t = dd::dot(&area_r, &dd::cross(x, y)).scale(inv_r);
        (t.hi, t.lo)
    };
    let along = |x: &dd::V3dd| {
        let t = dd::dot(&area_r, x).scale(inv_r);
        (t.hi, t.lo)
    };
    let (mut tot, mut sct) = (0.0, 0.0);
    for k in 1..em.len() - 1 {
        let mine = pieces.iter().filter(|p| p.root == k);
        if mine.clone().next().is_none() {
            continue;
        }
        let e1 = sub(&em[k], v0);
        let e2 = sub(&em[k + 1], &em[k]);
        let (e1d, e2d) = (dd::vdiff(&em[k], v0), dd::vdiff(&em[k + 1], &em[k]));
        // h = ⟨n_R, p − r₀⟩ = ⟨n_R, v₀ − r₀⟩ + s⟨n_R, e₁⟩ + u⟨n_R, e₂⟩
        let hco = Coef {
            a: along(&dd::vdiff(v0, &r[0])),
            nb: along(&e1d),
            ng: along(&e2d),
        };
        let (re1, re2) = (dd::cross(&area_r, &e1d), dd::cross(&area_r, &e2d));
        for j in 0..m {
            let ej = dd::vdiff(&r[(j + 1) % m], &r[j]);
            let nb = dd::dot(&ej, &re1).scale(inv_r);
            let ng = dd::dot(&ej, &re2).scale(inv_r);
            let (nb, ng) = ((nb.hi, nb.lo), (ng.hi, ng.lo));
            let len = norm(&e[j]);
            co[j] = EdgeOn {
                a2: Coef {
                    a: tp(&dd::vdiff(&r[j], v0), &ej),
                    nb: (-nb.0, -nb.1),
                    ng: (-ng.0, -ng.1),
                },
                len,
                inv_len: 1.0 / len,
                m: dot(&n_e, &cross(&n_r, &e[j])),
            };
        }
        let jac = norm(&cross(&e1, &e2));
        for pc in mine {
            let kernel = EdgeOnPoints {
                e1,
                e2,
                v0,
                r,
                e,
                co,
                hco: &hco,
                ne_nr,
            };
            let (v, sv, _) = piece_sum::<L>(pc, kernel);
            tot += jac * v;
            sct += jac * sv;
        }
    }
    (tot, sct, 0.0)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn integrate_edge_on_avx2(em: &[V3<f64>], r: &[V3<f64>], pieces: &[Piece]) -> (f64, f64, f64) {
    use super::lanes::{S4, Two};
    integrate_edge_on::<Two<S4>>(em, r, pieces)
}

/// [`exchange`] by the edge-on kernel (module docs): A_A F_AB and its error estimate.
pub fn exchange_edge_on(a: &[V3<f64>], b: &[V3<f64>], p: &Plan) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    let avx2: Option<Avx2Integrator> = Some(integrate_edge_on_avx2);
    #[cfg(not(target_arch = "x86_64"))]
    let avx2: Option<Avx2Integrator> = None;
    let (x, e, _) = run_plan(a, b, p, integrate_edge_on::<S1>, avx2);
    (x, e)
}

/// The far route of [`super::view_factors`] for clipped polygons a, b (normals na, nb facing
/// each other): A_A F_AB and its error estimate from the first attempt whose estimate is at
/// most [`super::F64_TOLERANCE`] of its value, None when none is. The attempts, in order:
/// on each side of [`plans`] (the cheaper first) the kernel with the f64 cosine factor
/// ([`exchange_fast`]), and where only its cosine factors' bound fails the gate the
/// double-double one ([`exchange`]); then the edge-on kernel ([`exchange_edge_on`]) on each
/// side.
pub fn route(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> Option<(f64, f64)> {
    let plans = plans(a, na, b, nb);
    let pass = |x: f64, e: f64| e <= super::F64_TOLERANCE * x.abs();
    let ok = |(x, e): (f64, f64)| pass(x, e).then_some((x, e));
    let sides = || plans.iter().flatten();
    sides()
        .find_map(|p| {
            let (x, e, e_sum) = exchange_fast(a, b, p);
            if pass(x, e) {
                Some((x, e))
            } else if pass(x, e_sum) {
                // the cosine factors' rounding failed the gate: their double-double form
                ok(exchange(a, b, p))
            } else {
                None
            }
        })
        .or_else(|| sides().find_map(|p| ok(exchange_edge_on(a, b, p))))
}

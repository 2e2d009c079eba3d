//! The f64 contour sum 4π A_A F_AB = Σ_{edges i of A, j of B} ∫_{e_i} ∫_{e_j} ln r² (da·db)
//! for two clipped polygons (each wholly in front of the other), by Gauss–Legendre along the
//! edges of one polygon (the outer) with the inner edge integral in closed form:
//!
//! ```text
//! ∫₀¹ ln|w − y e|² dy = ln P₁ + h (ln P₁ − ln P₀) − 2 + (2|w × e|/|e|²) θ,
//! P₀ = |w|², P₁ = |w − e|², h = −(w·e)/|e|², θ = ∠(w, w − e) ∈ [0, π],
//! ```
//!
//! w = a(x) − q_j, e = q_{j+1} − q_j (the formula of pyviewfactor's SA-30 rule, with
//! atan((2A+B)/√Δ) − atan(B/√Δ) written as the angle θ the edge subtends at a(x)). Per Gauss
//! node the logarithm ln P of each inner vertex is computed once and shared by the two inner
//! edges that meet there, and one angle per inner edge. Where an outer edge takes every inner
//! edge by Gauss, the −2 is left out: its coefficients add up to w e·Σ_j e_j = 0 over the
//! closed inner contour; for the same reason a constant added to every ln P drops out
//! (its coefficient in edge j's term is (1 + h) − h = 1), so the logarithms are taken of
//! P/P_ref, P_ref the squared distance between the centroids, which keeps the terms (and
//! the error scale) of the size of the variation of ln P rather than of ln P. The nodes of
//! all such outer edges are packed one after another, eight at a time (two AVX2 registers of
//! four, [`super::lanes`], so that the two dependency chains of ln and atan2 overlap), so
//! only the last group of a pair has idle lanes.
//!
//! **Which edge pairs, which order.** Along an outer edge p₀p₁ of length L the integrand is
//! analytic in x except where |a(x) − q|² = 0 for a point q of the inner contour, i.e. at
//! x₀ ± i d/L (x₀ the foot of q on the edge's line, d its distance from it). In the plane of
//! z = 2x − 1 that point lies on the ellipse with foci ±1 whose sum of distances to the foci
//! is 2(|q − p₀| + |q − p₁|)/L, so the Gauss rule converges at the rate of the Bernstein
//! ellipse ρ = s + (s² − 1)^{1/2}, s = min_q (|q − p₀| + |q − p₁|)/L (the smallest spheroid
//! with foci p₀, p₁ that touches the inner contour). The order is n = ⌈15/ln ρ⌉ + 1
//! ([`order_sq`]): with ρ from the exact minimum this kept the rule's error below 2⁻⁵³ times
//! the sum of the terms' magnitudes on 3110 random edge pairs (`scripts/viewfactor_gauss_order_spheroid.py`,
//! 40-digit arithmetic), so the error scale the driver checks covers truncation too; a
//! lower bound on s gives a smaller ρ and so a larger n. Writing s² = 1 + 4X/L² (X = δ² for a
//! point at distance δ over the edge's midpoint), two lower bounds cost nothing: X = H², H
//! the inner polygon's least height over the outer plane, and X = h₀h₁, h₀ and h₁ the heights
//! of the edge's ends over the inner plane (the reflection of p₁ in that plane:
//! min (|q − p₀| + |q − p₁|)² = L² + 4h₀h₁ over the plane). Where both are too small for
//! order ≤ [`MAX_ORDER`], per inner edge X = δ² with δ the segment distance, and inner edges
//! closer than that (touching, sharing a vertex or an edge, nearly so) take the exact closed
//! form of [`super::edges`] with its own limits.
//!
//! The outer polygon is the one with the shorter longest edge (larger h). The sum is
//! symmetric in A and B, so the choice changes only the rounding.
//!
//! **Where the sum fails its gate, and why** (measured against the closed form at 300 bits,
//! `examples/viewfactor_contour_error.rs`). On the bench's 64 random triangle pairs
//! (`benches/viewfactor.rs`) the estimate ε·scale exceeds 1e-13 of the value on 51, while the
//! actual error exceeds it on only 8 (on 4000 pairs of that distribution: 25% pass the gate,
//! 83% have an error ≤ 1e-13). Two things, both measured:
//!
//! - *The loss is a cancellation of the contour form itself, not of the logarithms.* Per
//!   Gauss node the inner sum Σ_j (e·e_j) ∫ ln r² adds terms 2–4000 times its value (a thin
//!   inner polygon, or e nearly orthogonal to ∮ ln r² db), and the sum over the nodes adds
//!   node values 1–6000 times the result (a thin outer polygon, one seen nearly edge-on);
//!   each inner edge's value carries only 1.0–1.7 times its size in terms (the P_ref shift
//!   already keeps the logarithms at the size of their variation; distance over size is only
//!   0.25–2.4 on this set, so the (r/L)² loss of far pairs that ln(r/r₀) would address is not
//!   what fails). Taking the other polygon as the outer one would lower the estimate by at most
//!   1.5× on this set (and raise it up to 14× elsewhere), passing no more pairs.
//!   Every rounding step contributes about equally: with the kernel at 200 bits and only one
//!   step rounded to f64 (node positions, |w|², ln, the angle terms, h, the combination, the
//!   coefficients, or the accumulation), the error is of the same size as with all of them
//!   rounded; the Gauss rule's truncation (order + 8 changes the value by under 6e-15
//!   relative) and the f64 nodes and weights do not matter. So no one compensated step helps;
//!   an error ≤ 1e-13 on such pairs needs the whole kernel more accurate: with every term
//!   4, 8 or 12 bits more accurate (the same scale at ε·2⁻ᵏ) the gate would pass 76%, 95%
//!   and 99% of those 4000 pairs instead of 25%. A double-double kernel would, at roughly
//!   4–5× the operations; not built.
//! - *The estimate sums magnitudes, the errors add like a random walk.* The error is 0.03 of
//!   ε·scale at the median, 0.15 at the 99th percentile and up to 0.32 (4000 pairs; 0.29 on
//!   3000 of `tests/viewfactor_routes.rs`'s distribution); the largest ratio grows with the
//!   sample, so no factor below 1 is safe; a root-sum-square estimate ε·(Σ s_k²)^½ (s_k the
//!   terms' magnitudes, [`ContourSum::sum_sq`]) spreads as much (median 0.22 of it, up to 1.8).
//!   The estimate stays ε·scale.
//!
//! **The prediction** ([`predicted_estimate`]). Since the loss follows the geometry, the
//! estimate can be foretold from it: ε·[`PREDICT_K`]·Σ_ij |e_i·e_j| / (4π x₀), x₀ the
//! one-point value A_A A_B cos θ_a cos θ_b/(π d²) at the centroids. On 3000 random pairs of
//! the bench's distribution the ratio of the estimate to ε·Σ|e_i·e_j|/(4π x₀) had median
//! 10^0.70 (so K = 5), 1st percentile 10^0.49, 90th 10^0.85, least 10^0.19 (the largest,
//! 10^4.6, are pairs predicted to pass that fail: they cost what they cost before). The
//! driver ([`super::view_factors`]) skips the contour sum where the prediction is at least
//! [`SKIP_FACTOR`] times the gate and tries the far route first (back to the contour sum if
//! that fails): of those 3000 pairs it skipped 1941 of the 2232 the gate fails and 3 of the
//! 768 it passes (of 3000 of the routes test's pairs: 2213 skipped, 6 of them passing). A
//! wrong prediction costs time, never accuracy.

use super::edges;
use super::lanes::{Lanes, S1, atan2_pos, ln};
use crate::geometry::{V3, dot, sub};
use crate::quadrature::gauss::gauss_legendre;
use std::sync::OnceLock;

/// Highest Gauss order along an edge (beyond it the pair takes the closed form).
pub const MAX_ORDER: usize = 24;

/// Polygons with more vertices than this use heap buffers (fewer: the stack).
const STACK: usize = 16;

/// h² thresholds of the order: n = ⌈15/ln ρ⌉ + 1 is the least n with ln ρ ≥ 15/(n − 1), and
/// ρ = h + (1 + h²)^{1/2} = e^{asinh h}, so the least n with h² ≥ sinh²(15/(n − 1)).
fn thresholds() -> &'static [f64; MAX_ORDER + 1] {
    static T: OnceLock<[f64; MAX_ORDER + 1]> = OnceLock::new();
    T.get_or_init(|| {
        std::array::from_fn(|n| {
            if n < 2 {
                f64::INFINITY
            } else {
                (15.0 / (n - 1) as f64).sinh().powi(2)
            }
        })
    })
}

/// Gauss order for an outer edge with |e|² = `l2` whose ends' sum of distances to any point
/// of the inner contour is at least (l2 + 4x)^{1/2} (x = δ² for an edge at distance δ; module
/// docs), or None when it would exceed [`MAX_ORDER`].
pub fn order_sq(x: f64, l2: f64) -> Option<usize> {
    let h2 = 4.0 * x / l2;
    if !(h2 > 0.0 && h2.is_finite()) {
        return None;
    }
    let t = thresholds();
    (4..=MAX_ORDER).find(|&n| h2 >= t[n])
}

/// The order-n rule on [0, 1] padded with zero-weight nodes at ½ to a multiple of 4.
struct Rule {
    x: Vec<f64>,
    w: Vec<f64>,
}

fn rules() -> &'static [Rule] {
    static RULES: OnceLock<Vec<Rule>> = OnceLock::new();
    RULES.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|n| {
                let padded = n.div_ceil(4) * 4;
                let mut x = vec![0.5; padded];
                let mut w = vec![0.0; padded];
                if n > 0 {
                    for (k, (xk, wk)) in gauss_legendre::<f64>(n).iter().enumerate() {
                        x[k] = 0.5 * (1.0 + xk);
                        w[k] = 0.5 * wk;
                    }
                }
                Rule { x, w }
            })
            .collect()
    })
}

/// The inner polygon as the kernel reads it.
struct Inner<'a> {
    v: &'a [V3<f64>],
    e: &'a [V3<f64>],
    /// 2/|e_j|²
    two_inv_a: &'a [f64],
    /// 1/P_ref: the packed kernel's logarithms are of P/P_ref (module docs)
    inv_pref: f64,
}

/// Which inner edges one outer edge integrates by Gauss (bit j), and at which order.
#[derive(Clone, Copy)]
struct Plan {
    mask: u64,
    n: usize,
    /// all inner edges: the edge's nodes go to the packed kernel
    packed: bool,
}

/// The outer polygon as the kernel reads it.
struct Outer<'a> {
    v: &'a [V3<f64>],
    e: &'a [V3<f64>],
    plans: &'a [Plan],
}

/// One inner vertex seen from a lane group of nodes: w = a − q, l = ln(c |w|²) (c = 1/P_ref
/// in the packed kernel, module docs; 1 elsewhere), and |l| + 1 (the rounding of the argument
/// is an absolute error of a few ε in the logarithm).
#[derive(Clone, Copy)]
struct Vtx<L> {
    w: [L; 3],
    l: L,
    al: L,
}

#[inline(always)]
fn vertex<L: Lanes>(a: &[L; 3], q: &V3<f64>, c: L) -> Vtx<L> {
    let w = [
        a[0].sub(L::splat(q[0])),
        a[1].sub(L::splat(q[1])),
        a[2].sub(L::splat(q[2])),
    ];
    let p = w[0].fma(w[0], w[1].fma(w[1], w[2].mul(w[2])));
    let l = ln(p.mul(c));
    Vtx {
        w,
        l,
        al: l.abs().add(L::splat(1.0)),
    }
}

/// One inner edge q0q1 (e = q1 − q0, `two_ia` = 2/|e|²) at a lane group of nodes:
/// ∫₀¹ ln|w0 − y e|² dy + 2 (the −2 is left to the caller), and the magnitude of its terms
/// without the 2.
#[inline(always)]
fn edge_term<L: Lanes>(v0: &Vtx<L>, v1: &Vtx<L>, ej: &V3<f64>, two_ia: f64) -> (L, L) {
    let (w0, w1) = (&v0.w, &v1.w);
    let (ex, ey, ez) = (L::splat(ej[0]), L::splat(ej[1]), L::splat(ej[2]));
    let cx = w0[1].mul(ez).sub(w0[2].mul(ey));
    let cy = w0[2].mul(ex).sub(w0[0].mul(ez));
    let cz = w0[0].mul(ey).sub(w0[1].mul(ex));
    let crn = cx.fma(cx, cy.fma(cy, cz.mul(cz))).sqrt();
    let dt = w0[0].fma(w1[0], w0[1].fma(w1[1], w0[2].mul(w1[2])));
    let th = atan2_pos(crn, dt);
    let tia = L::splat(two_ia);
    // h = −(w0·e)/|e|²
    let h = w0[0]
        .fma(ex, w0[1].fma(ey, w0[2].mul(ez)))
        .mul(L::splat(-0.5 * two_ia));
    let t3 = tia.mul(crn).mul(th);
    let v = h.fma(v1.l.sub(v0.l), v1.l.add(t3));
    let s = h.abs().fma(v1.al.add(v0.al), v1.al.add(t3));
    (v, s)
}

/// Σ over the packed nodes (every outer edge whose plan takes all inner edges, its nodes
/// one after another, P::N at a time) of Σ_j (w e·e_j) ∫₀¹ ln|a − q_j − y e_j|² dy, and
/// the sum of the terms' magnitudes. The −2 of each inner integral is left out and the
/// logarithms are of P/P_ref (module docs): the coefficients of a constant add up to
/// w e·Σ_j e_j = 0 over the closed inner contour.
#[inline(always)]
fn packed_sum<P: Lanes>(outer: &Outer, inner: &Inner) -> (f64, f64, f64) {
    const MAXN: usize = 8;
    assert!(P::N <= MAXN);
    let m = inner.v.len();
    let zero = P::splat(0.0);
    let c = P::splat(inner.inv_pref);
    let rules = rules();
    let (mut acc, mut sc, mut sq) = (zero, zero, zero);
    // the next node: outer edge i, node k of its rule
    let (mut i, mut k) = (0, 0);
    let next_packed = |mut i: usize| {
        while i < outer.plans.len() && !outer.plans[i].packed {
            i += 1;
        }
        i
    };
    i = next_packed(i);
    let mut pad: Option<V3<f64>> = None;
    while i < outer.plans.len() {
        let mut buf = [[0.0; MAXN]; 6];
        // lane l of the group is column l of buf (a and w·e, component by component)
        #[allow(clippy::needless_range_loop)]
        for l in 0..P::N {
            if i < outer.plans.len() {
                let p = &outer.plans[i];
                let r = &rules[p.n];
                let (x, w) = (r.x[k], r.w[k]);
                let (p0, e) = (&outer.v[i], &outer.e[i]);
                for c in 0..3 {
                    buf[c][l] = x * e[c] + p0[c];
                    buf[3 + c][l] = w * e[c];
                }
                pad.get_or_insert([buf[0][l], buf[1][l], buf[2][l]]);
                k += 1;
                if k == p.n {
                    k = 0;
                    i = next_packed(i + 1);
                }
            } else {
                // zero weight at a node already taken (finite terms)
                let q = pad.expect("a node was taken");
                for c in 0..3 {
                    buf[c][l] = q[c];
                    buf[3 + c][l] = 0.0;
                }
            }
        }
        let a = [P::load(&buf[0]), P::load(&buf[1]), P::load(&buf[2])];
        let we = [P::load(&buf[3]), P::load(&buf[4]), P::load(&buf[5])];
        let first = vertex(&a, &inner.v[0], c);
        let mut v0 = first;
        for j in 0..m {
            let v1 = if j + 1 < m {
                vertex(&a, &inner.v[j + 1], c)
            } else {
                first
            };
            let ej = &inner.e[j];
            let (v, s) = edge_term(&v0, &v1, ej, inner.two_inv_a[j]);
            let cj = we[0].fma(
                P::splat(ej[0]),
                we[1].fma(P::splat(ej[1]), we[2].mul(P::splat(ej[2]))),
            );
            acc = cj.fma(v, acc);
            let t = cj.abs().mul(s);
            sc = sc.add(t);
            sq = t.fma(t, sq);
            v0 = v1;
        }
    }
    (acc.sum(), sc.sum(), sq.sum())
}

/// Σ_{j ∈ mask} (e·e_j) ∫₀¹∫₀¹ ln|p0 + x e − q_j − y e_j|² dy dx with the rule's first
/// `len` nodes (a multiple of L::N), and the sum of the terms' magnitudes.
#[inline(always)]
fn edge_sum<L: Lanes>(
    p0: &V3<f64>,
    e: &V3<f64>,
    inner: &Inner,
    mask: u64,
    r: &Rule,
    len: usize,
) -> (f64, f64, f64) {
    let m = inner.v.len();
    let two = L::splat(2.0);
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    let (mut tot, mut sct, mut sqt) = (zero, zero, zero);
    let mut k = 0;
    while k < len {
        let x = L::load(&r.x[k..]);
        let w = L::load(&r.w[k..]);
        let a = [
            x.fma(L::splat(e[0]), L::splat(p0[0])),
            x.fma(L::splat(e[1]), L::splat(p0[1])),
            x.fma(L::splat(e[2]), L::splat(p0[2])),
        ];
        let first = vertex(&a, &inner.v[0], one);
        let mut v0 = first;
        let (mut acc, mut sc, mut sq) = (zero, zero, zero);
        for j in 0..m {
            let v1 = if j + 1 < m {
                vertex(&a, &inner.v[j + 1], one)
            } else {
                first
            };
            if (mask >> j) & 1 == 1 {
                let ej = &inner.e[j];
                let (v, s) = edge_term(&v0, &v1, ej, inner.two_inv_a[j]);
                let cj = L::splat(dot(e, ej));
                acc = cj.fma(v.sub(two), acc);
                let t = cj.abs().mul(s.add(two));
                sc = sc.add(t);
                sq = t.fma(t, sq);
            }
            v0 = v1;
        }
        tot = w.fma(acc, tot);
        sct = w.fma(sc, sct);
        sqt = w.mul(w).fma(sq, sqt);
        k += L::N;
    }
    (tot.sum(), sct.sum(), sqt.sum())
}

/// The Gauss part of the sum: the packed nodes (lanes P), then the outer edges whose plan
/// leaves out some inner edges (lanes L).
#[inline(always)]
fn gauss_all<L: Lanes, P: Lanes>(outer: &Outer, inner: &Inner) -> (f64, f64, f64) {
    let (mut v, mut s, mut q) = packed_sum::<P>(outer, inner);
    let rules = rules();
    for (i, p) in outer.plans.iter().enumerate() {
        if p.mask == 0 || p.packed {
            continue;
        }
        let r = &rules[p.n];
        let len = if L::N == 1 { p.n } else { r.x.len() };
        let (vi, si, qi) = edge_sum::<L>(&outer.v[i], &outer.e[i], inner, p.mask, r, len);
        v += vi;
        s += si;
        q += qi;
    }
    (v, s, q)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn gauss_avx2(outer: &Outer, inner: &Inner) -> (f64, f64, f64) {
    use super::lanes::{S4, Two};
    gauss_all::<S4, Two<S4>>(outer, inner)
}

fn gauss(outer: &Outer, inner: &Inner, simd: bool) -> (f64, f64, f64) {
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is true only when the CPU has AVX2 and FMA (see `simd()`)
        return unsafe { gauss_avx2(outer, inner) };
    }
    let _ = simd;
    gauss_all::<S1, S1>(outer, inner)
}

/// Whether the four-lane kernel can run here.
fn simd() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
}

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

/// The driver skips the contour sum where [`predicted_estimate`] is at least this many times
/// the gate (module docs: on 3000 random pairs, 0.4% of the pairs it skipped would have passed).
pub const SKIP_FACTOR: f64 = 1.5;

/// The median of the contour estimate over [`predicted_estimate`]'s formula (module docs).
pub const PREDICT_K: f64 = 5.0;

/// A prediction of the contour sum's relative error estimate ε·scale/|x| from the geometry
/// alone, at a few dozen operations (module docs): ε·[`PREDICT_K`]·Σ_ij |e_i·e_j| / (4π x₀),
/// x₀ = A_a A_b cos θ_a cos θ_b/(π d²) the one-point value at the vertex centroids (d apart).
/// Infinite where x₀ is not positive. The driver uses it only to skip the contour sum on
/// pairs it would fail (a wrong prediction costs time, never accuracy).
pub fn predicted_estimate(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> f64 {
    let centroid = |p: &[V3<f64>]| -> V3<f64> {
        let k = p.len() as f64;
        std::array::from_fn(|c| p.iter().map(|q| q[c]).sum::<f64>() / k)
    };
    // twice the area: the area vector along the unit normal
    let twice_area = |p: &[V3<f64>], n: &V3<f64>| -> f64 {
        let mut t = 0.0;
        for k in 1..p.len().saturating_sub(1) {
            t += dot(
                &crate::geometry::cross(&sub(&p[k], &p[0]), &sub(&p[k + 1], &p[0])),
                n,
            );
        }
        t
    };
    let d = sub(&centroid(b), &centroid(a));
    let d2 = dot(&d, &d);
    let (ca, cb) = (dot(na, &d), -dot(nb, &d));
    let x0 =
        0.25 * twice_area(a, na) * twice_area(b, nb) * ca * cb / (std::f64::consts::PI * d2 * d2);
    let mut s = 0.0;
    for i in 0..a.len() {
        let ei = sub(&a[(i + 1) % a.len()], &a[i]);
        for j in 0..b.len() {
            s += dot(&ei, &sub(&b[(j + 1) % b.len()], &b[j])).abs();
        }
    }
    let p = f64::EPSILON * PREDICT_K * s / (4.0 * std::f64::consts::PI * x0);
    if x0 > 0.0 && p.is_finite() {
        p
    } else {
        f64::INFINITY
    }
}

/// Edge vectors of a polygon into `out`, and the largest |e|².
fn edge_vectors(p: &[V3<f64>], out: &mut [V3<f64>]) -> f64 {
    let k = p.len();
    let mut longest: f64 = 0.0;
    for i in 0..k {
        out[i] = sub(&p[(i + 1) % k], &p[i]);
        longest = longest.max(dot(&out[i], &out[i]));
    }
    longest
}

/// The contour sum 4π A_A F_AB and the magnitudes of its terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContourSum {
    /// 4π A_A F_AB.
    pub value: f64,
    /// Σ_k s_k, s_k the magnitude of term k's parts (the rounding scale).
    pub scale: f64,
    /// Σ_k s_k².
    pub sum_sq: f64,
}

/// 4π A_A F_AB for clipped polygons a, b (unit normals na, nb facing each other), and the
/// sum of the magnitudes of its terms (the rounding scale: ε · scale bounds the error).
pub fn exchange4pi(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> (f64, f64) {
    let c = contour_sum(a, na, b, nb);
    (c.value, c.scale)
}

/// [`exchange4pi`] with the sum of the squared term magnitudes too.
pub fn contour_sum(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> ContourSum {
    let (ka, kb) = (a.len(), b.len());
    if ka.max(kb) > 64 {
        // the edge mask is one u64: such polygons take the closed form throughout
        return closed_only(a, b);
    }
    let mut buf = [[0.0; 3]; 2 * STACK];
    let mut bufd = [0.0; STACK];
    let no_plan = Plan {
        mask: 0,
        n: 0,
        packed: false,
    };
    let mut plans_buf = [no_plan; STACK];
    let mut heap: (Vec<V3<f64>>, Vec<f64>, Vec<Plan>);
    let (edges_all, two_inv_a, plans_all): (&mut [V3<f64>], &mut [f64], &mut [Plan]) =
        if ka <= STACK && kb <= STACK {
            (&mut buf[..ka + kb], &mut bufd[..], &mut plans_buf[..])
        } else {
            heap = (
                vec![[0.0; 3]; ka + kb],
                vec![0.0; ka.max(kb)],
                vec![no_plan; ka.max(kb)],
            );
            (&mut heap.0[..], &mut heap.1[..], &mut heap.2[..])
        };
    let (ea, eb) = edges_all.split_at_mut(ka);
    let la = edge_vectors(a, ea);
    let lb = edge_vectors(b, eb);
    // the outer polygon: the shorter longest edge (larger h)
    let (outer, oe, no, inner_v, ie, ni) = if la <= lb {
        (a, &*ea, na, b, &*eb, nb)
    } else {
        (b, &*eb, nb, a, &*ea, na)
    };
    let (ko, m) = (outer.len(), inner_v.len());
    let two_inv_a = &mut two_inv_a[..m];
    for j in 0..m {
        two_inv_a[j] = 2.0 / dot(&ie[j], &ie[j]);
    }
    // every point of the inner polygon is at least this high over the outer plane
    let inner_off = inner_v
        .iter()
        .map(|q| dot(&sub(q, &outer[0]), no))
        .fold(f64::INFINITY, f64::min)
        .max(0.0);
    // P_ref: the squared distance between the vertex centroids (1 if they coincide)
    let centroid = |p: &[V3<f64>]| -> V3<f64> {
        let k = p.len() as f64;
        std::array::from_fn(|c| p.iter().map(|q| q[c]).sum::<f64>() / k)
    };
    let dc = sub(&centroid(outer), &centroid(inner_v));
    let pref = dot(&dc, &dc);
    let inv_pref = if pref > 0.0 && (1.0 / pref).is_finite() {
        1.0 / pref
    } else {
        1.0
    };
    let simd = simd();
    let plans = &mut plans_all[..ko];
    let (mut sum, mut scale, mut sum_sq) = (0.0, 0.0, 0.0);
    for i in 0..ko {
        let (p0, p1) = (&outer[i], &outer[(i + 1) % ko]);
        let l2 = dot(&oe[i], &oe[i]);
        // heights of the edge's ends over the inner plane
        let h0 = dot(&sub(p0, &inner_v[0]), ni).max(0.0);
        let h1 = dot(&sub(p1, &inner_v[0]), ni).max(0.0);
        plans[i] = if let Some(n) = order_sq((inner_off * inner_off).max(h0 * h1), l2) {
            Plan {
                mask: u64::MAX >> (64 - m),
                n,
                packed: true,
            }
        } else {
            let mut p = no_plan;
            for j in 0..m {
                let (q0, q1) = (&inner_v[j], &inner_v[(j + 1) % m]);
                let d = segment_distance(p0, p1, q0, q1);
                match order_sq(d * d, l2) {
                    Some(n) => {
                        p.mask |= 1 << j;
                        p.n = p.n.max(n);
                    }
                    None => {
                        let c = edges::edge_pair(p0, p1, q0, q1);
                        sum += c.value;
                        scale += c.scale;
                        sum_sq += c.scale * c.scale;
                    }
                }
            }
            p
        };
    }
    let (g, gs, gq) = gauss(
        &Outer {
            v: outer,
            e: oe,
            plans,
        },
        &Inner {
            v: inner_v,
            e: ie,
            two_inv_a,
            inv_pref,
        },
        simd,
    );
    ContourSum {
        value: sum + g,
        scale: scale + gs,
        sum_sq: sum_sq + gq,
    }
}

/// Every edge pair by the closed form.
fn closed_only(a: &[V3<f64>], b: &[V3<f64>]) -> ContourSum {
    let (mut s, mut sc, mut sq) = (0.0, 0.0, 0.0);
    for i in 0..a.len() {
        for j in 0..b.len() {
            let c = edges::edge_pair(&a[i], &a[(i + 1) % a.len()], &b[j], &b[(j + 1) % b.len()]);
            s += c.value;
            sc += c.scale;
            sq += c.scale * c.scale;
        }
    }
    ContourSum {
        value: s,
        scale: sc,
        sum_sq: sq,
    }
}

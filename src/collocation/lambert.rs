//! Degree-0 collocation integrals I(p, n_p, Δ) = ∫_Δ G(p,q) dS_q (the paper's (84)) at the
//! cost of Lambert's formula, for matrix assembly.
//!
//! Two routes live here:
//! - [`lambert`]: Lambert's point-to-polygon formula as textbooks write it, in plain f64,
//!   I = −½ Σ_i γ_i ⟨n_p, ĉ_i⟩, R_i = v_i − p (counter-clockwise about n_q),
//!   c_i = R_i × R_{i+1}, γ_i = atan2(|c_i|, R_i·R_{i+1}) (the angle the edge subtends at p),
//!   on Δ clipped by p's tangent plane. A cost baseline (`radcol assemble --method lambert`),
//!   not an accurate route: the terms cancel far from Δ (relative loss ~ ε·d·perimeter/area),
//!   near Δ's plane (~ ε·d/z) and for grazing n_p.
//! - [`integral_fast`]: the default degree-0 route of the assemblers. Per element
//!   ([`Prepared`], once): vertices, edge vectors, unit normal, centroid and bounding radius,
//!   diameter, the Gram entries of the collapsed map. Per pair: p's height z and the offset
//!   ⟨v₀ − p, n_p⟩ by a compensated dot product (error-free differences and products, so a
//!   grazing or near-plane pair keeps its digits), then a classification from numbers already
//!   at hand:
//!   * far (the distance lower bound |p − c| − r_c at least [`FAR_RATIO`] diameters, Δ wholly
//!     in front of p): the collapsed Gauss product rule of G over Δ, its order from the
//!     Bernstein-ellipse estimate of the distance ratio, raised for grazing n_p (the relative
//!     error of a linear factor ⟨q − p, n_p⟩ that is small at the centroid grows like
//!     κ = 1 + r_c/⟨c − p, n_p⟩); every term positive, no cancellation. Lambert's formula is
//!     not tried first there: its a-posteriori bound declines almost every such pair (about
//!     95 % between two and four diameters on model 1, n = 1024), and its three atan2 cost
//!     more than the Gauss rule's nodes;
//!   * near, unclipped: Lambert's formula in the stable arrangement c_i = R × e_i (e_i the
//!     element's own edge vector, so a small triangle's c_i keeps its relative accuracy, and R
//!     the shorter of the edge's two offsets R_i, R_{i+1}, so p beside a vertex does too), with
//!     an a-posteriori bound of its cancellation, 8ε Σ γ_i against |I|; accepted when that bound
//!     is at most [`LAMBERT_TOL`]·|I| and p is not close to Δ's plane (z ≥ [`Z_MIN`]·|R|min);
//!   * declined by Lambert but at least [`NEAR_FAR_RATIO`] diameters away: the Gauss rule
//!     (more nodes);
//!   * otherwise (clipped by the tangent plane, near the plane, on an edge line, bound not
//!     met, huge or tiny coordinates): the stable closed forms of
//!     [`super::integral_prepared`] (star or altitude split, H functions of (49)).
//!
//! No allocation, dynamic dispatch or multiple precision on the first two branches.
//!
//! **The far-field order.** Along every segment the collapsed map integrates over (the rays
//! from v₀ and the segments parallel to e₁, all at most one diameter long), the
//! singularities of ⟨q − p, n_p⟩/|q − p|⁴ (the complex zeros of |q − p|²) lie outside the
//! Bernstein ellipse of parameter ρ = 2r + √(4r² − 1), r = (|p − c| − r_c)/diam, and the
//! m-point Gauss–Legendre error decays like ρ^(−2m). `far_order` takes the least m with
//! ρ^(2m) ≥ 10¹⁶κ, plus one. That is an estimate with a measured constant, not a proven
//! bound: on the far pairs of models 1–3 (every pair at n ≤ 256, one in 7 at n = 1024, one in
//! 97 at n = 4096; 256-bit Lambert as the reference; `tests/fast_route.rs`, its ignored
//! survey for the larger meshes), the error at the orders m′ one and two below the one taken
//! stayed below C·κ·ρ^(−2(m′−1)) + 10⁻¹⁵ (the rounding floor) with C at most 1.52, so the
//! order taken truncates at about 1.5·κ·ρ^(−2m_b) ≤ 1.5·10⁻¹⁶ (m_b the estimate's order; the
//! test asks C ≤ 10). The bare estimate (one order less) gave errors up to 2.6e-13 there. A
//! rigorous bound (the integrand's maximum on a smaller Bernstein ellipse) is not derived
//! here.
//!
//! The far-field sum is the per-node cost floor of this route: per node five fused
//! multiply-adds for |q − p|², two for the numerator, a product and a division, four nodes per
//! AVX2 register (measured alternatives, lanes over the outer Gauss nodes with the inner
//! ones broadcast, one division per two nodes, a single-precision reciprocal with Newton
//! steps, were not faster on this machine type in microbenchmarks at orders 5–12).

use super::{CollocationError, Triangle};
use crate::geometry::{Piece, V3, cross, dot, norm, sub, unit};
use crate::precision::eft::two_sum;
use std::sync::OnceLock;

/// Distance lower bound / diameter from which the far-field rule is used.
pub const FAR_RATIO: f64 = 2.0;
/// Distance lower bound / diameter from which the far-field rule takes pairs that the
/// Lambert branch declines.
pub const NEAR_FAR_RATIO: f64 = 1.0;
/// Relative accuracy asked of the Lambert branch (a-posteriori bound).
pub const LAMBERT_TOL: f64 = 1e-14;
/// Constant of the a-posteriori bound C·ε·Σγ_i of the Lambert branch's rounding error.
pub const LAMBERT_C: f64 = 1.0;
/// The Lambert branch needs z ≥ Z_MIN · min_i |v_i − p|.
pub const Z_MIN: f64 = 0.05;
/// Largest Gauss order of the far-field tables.
const MAX_ORDER: usize = 20;

/// Lambert's formula, plain f64 (see the module docs): the baseline.
pub fn lambert(p: &V3<f64>, np: &V3<f64>, tri: &Triangle<f64>) -> f64 {
    match Node::new(p, np) {
        Ok(node) => lambert_node(&node, tri),
        Err(_) => f64::NAN,
    }
}

/// [`lambert`] for a node whose normal is already unit (what an assembly row has).
pub fn lambert_node(node: &Node, tri: &Triangle<f64>) -> f64 {
    let (p, np) = (&node.p, &node.np);
    let z = dot(&sub(p, &tri.v[0]), &tri.n);
    if z <= 0.0 {
        return 0.0;
    }
    let mut v = tri.v;
    if dot(&crate::geometry::area_vector(&v), &tri.n) < 0.0 {
        v.swap(1, 2);
    }
    if v.iter().all(|q| dot(&sub(q, p), np) >= 0.0) {
        return lambert_polygon(p, np, &v);
    }
    let poly = super::clip_front(p, np, &v);
    if poly.len() < 3 {
        return 0.0;
    }
    lambert_polygon(p, np, &poly)
}

/// An element as the Lambert baseline needs it: its vertices counter-clockwise about its
/// unit normal (oriented once, not per pair), 96 bytes.
#[derive(Clone, Copy, Debug)]
pub struct Plain {
    v: [V3<f64>; 3],
    n: V3<f64>,
}

impl Plain {
    pub fn new(tri: &Triangle<f64>) -> Plain {
        let mut v = tri.v;
        if dot(&crate::geometry::area_vector(&v), &tri.n) < 0.0 {
            v.swap(1, 2);
        }
        Plain { v, n: tri.n }
    }
}

/// [`lambert_node`] on a [`Plain`] element: the baseline of the assemblers, as cheap as
/// the textbook formula gets (one height test, one tangent-plane test, three edge terms, each
/// one plain cross product, one square root and one atan2; clipping only when a vertex lies
/// behind the node's tangent plane).
#[inline]
pub fn lambert_plain(node: &Node, el: &Plain) -> f64 {
    let (p, np) = (&node.p, &node.np);
    let r = [sub(&el.v[0], p), sub(&el.v[1], p), sub(&el.v[2], p)];
    if dot(&r[0], &el.n) >= 0.0 {
        return 0.0;
    }
    if r.iter().any(|q| dot(q, np) < 0.0) {
        let poly = super::clip_front(p, np, &el.v);
        if poly.len() < 3 {
            return 0.0;
        }
        return lambert_polygon(p, np, &poly);
    }
    let mut s = 0.0;
    for i in 0..3 {
        let (a, b) = (&r[i], &r[(i + 1) % 3]);
        // the textbook cross product (geometry::cross is compensated, through fused
        // multiply-adds: a library call per product on targets without FMA)
        let c = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        let cn = dot(&c, &c).sqrt();
        if cn > 0.0 {
            s += cn.atan2(dot(a, b)) * dot(np, &c) / cn;
        }
    }
    -0.5 * s
}

fn lambert_polygon(p: &V3<f64>, np: &V3<f64>, poly: &[V3<f64>]) -> f64 {
    let mut s = 0.0;
    for i in 0..poly.len() {
        let a = sub(&poly[i], p);
        let b = sub(&poly[(i + 1) % poly.len()], p);
        let c = cross(&a, &b);
        let cn = norm(&c);
        if cn > 0.0 {
            s += cn.atan2(dot(&a, &b)) * dot(np, &c) / cn;
        }
    }
    -0.5 * s
}

/// What [`integral_fast`] needs of an element, computed once.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The triangle as given (for the fallback).
    pub tri: Triangle<f64>,
    /// Vertices, counter-clockwise about n.
    v: [V3<f64>; 3],
    /// e_i = v_{i+1} − v_i.
    e: [V3<f64>; 3],
    n: V3<f64>,
    centroid: V3<f64>,
    /// max_i |v_i − centroid|.
    radius: f64,
    diam: f64,
    /// 1 / diam.
    inv_diam: f64,
    /// |e₀ × e₁| = 2·area.
    area2: f64,
    /// Gram entries of the collapsed map q = v₀ + s e₀ + s t e₁: |e₀|², e₀·e₁, |e₁|².
    g00: f64,
    g01: f64,
    g11: f64,
    /// Coordinates within [2⁻¹⁰⁰, 2¹⁰⁰] (else the fallback rescales).
    in_range: bool,
}

fn in_range(x: &[f64]) -> bool {
    let m = x.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    m == 0.0 || (2f64.powi(-100)..=2f64.powi(100)).contains(&m)
}

impl Prepared {
    pub fn new(tri: &Triangle<f64>) -> Prepared {
        let mut v = tri.v;
        if dot(&crate::geometry::area_vector(&v), &tri.n) < 0.0 {
            v.swap(1, 2);
        }
        let e = [sub(&v[1], &v[0]), sub(&v[2], &v[1]), sub(&v[0], &v[2])];
        let centroid = tri.centroid();
        let radius = v
            .iter()
            .map(|q| norm(&sub(q, &centroid)))
            .fold(0.0, f64::max);
        let diam = e.iter().map(norm).fold(0.0, f64::max);
        let area2 = norm(&super::area_vector_stable(&v));
        let flat: Vec<f64> = v.iter().flatten().copied().collect();
        Prepared {
            tri: tri.clone(),
            v,
            e,
            n: tri.n,
            centroid,
            radius,
            diam,
            inv_diam: 1.0 / diam,
            area2,
            g00: dot(&e[0], &e[0]),
            g01: dot(&e[0], &e[1]),
            g11: dot(&e[1], &e[1]),
            in_range: in_range(&flat),
        }
    }
}

/// A collocation node: its point and unit normal, checked once per row.
#[derive(Clone, Copy, Debug)]
pub struct Node {
    pub p: V3<f64>,
    pub np: V3<f64>,
    in_range: bool,
}

impl Node {
    pub fn new(p: &V3<f64>, np: &V3<f64>) -> Result<Node, CollocationError> {
        if p.iter().chain(np.iter()).any(|c| !c.is_finite()) {
            return Err(CollocationError::NonFinite);
        }
        let np = unit(np).ok_or(CollocationError::BadNormal)?;
        Ok(Node {
            p: *p,
            np,
            in_range: in_range(p),
        })
    }
}

/// ⟨a − p, n⟩ with the differences and products error-free and the sum compensated: the
/// error is a few ulps of the result, however much the three terms cancel.
#[inline(always)]
fn diff_dot(a: &V3<f64>, p: &V3<f64>, n: &V3<f64>) -> f64 {
    let mut s = 0.0;
    let mut err = 0.0;
    for i in 0..3 {
        let (h, l) = two_sum(a[i], -p[i]);
        let ph = h * n[i];
        let pl = h.mul_add(n[i], -ph);
        let (s2, e2) = two_sum(s, ph);
        s = s2;
        err += e2 + pl + l * n[i];
    }
    s + err
}

/// The collapsed product rule of order m, flattened: (s, s·t, weight·s/4) per node, padded
/// with zero weights to a multiple of 4 nodes.
struct Rule {
    u: Vec<f64>,
    w: Vec<f64>,
    wt: Vec<f64>,
}

fn rules() -> &'static [Rule] {
    static R: OnceLock<Vec<Rule>> = OnceLock::new();
    R.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|m| {
                let mut r = Rule {
                    u: Vec::new(),
                    w: Vec::new(),
                    wt: Vec::new(),
                };
                if m > 0 {
                    let g = crate::quadrature::gauss::gauss_legendre::<f64>(m);
                    for (xs, ws) in g {
                        let s = 0.5 * (1.0 + xs);
                        for (xt, wt) in g {
                            let t = 0.5 * (1.0 + xt);
                            r.u.push(s);
                            r.w.push(s * t);
                            r.wt.push(ws * wt * s * 0.25);
                        }
                    }
                    while !r.u.len().is_multiple_of(4) {
                        r.u.push(0.0);
                        r.w.push(0.0);
                        r.wt.push(0.0);
                    }
                }
                r
            })
            .collect()
    })
}

/// Far-field Gauss order for distance ratio `r` (≥ [`NEAR_FAR_RATIO`]) and grazing
/// amplification κ = 1 + r_c/g_c (g_c = ⟨c − p, n_p⟩ > 0, r_c the bounding radius): the
/// least m with ρ^(2m) ≥ 10¹⁶·κ, ρ = 2r + √(4r² − 1) the Bernstein-ellipse parameter of the
/// distance ratio, plus one (module docs: the measured constant of the estimate). The test
/// is written ρ^(2m)·g_c ≥ 10¹⁶(g_c + r_c): no division on the way to the order.
#[inline(always)]
fn far_order(r: f64, gc: f64, rc: f64) -> usize {
    let rho = 2.0 * r + (4.0 * r * r - 1.0).sqrt();
    let rho2 = rho * rho;
    let target = 1e16 * (gc + rc);
    let mut m = 1;
    let mut pw = rho2 * gc;
    while pw < target && m < MAX_ORDER {
        pw *= rho2;
        m += 1;
    }
    (m + 1).clamp(3, MAX_ORDER)
}

/// ∫_Δ ⟨q − p, n_p⟩/|q − p|⁴ dS by the collapsed rule of order m (times z outside), four
/// running sums (one per lane); [`far_sum_avx2`] is the same sum in AVX2 registers, with
/// fused multiply-adds.
#[inline(always)]
fn far_sum(e: &Prepared, d0: &V3<f64>, n0: f64, g1: f64, g2: f64, m: usize) -> f64 {
    let r = &rules()[m];
    let (a, b2, c2) = far_coeffs(e, d0);
    let (d, e2, f) = (e.g00, 2.0 * e.g01, e.g11);
    let mut acc = [0.0f64; 4];
    for ((u, w), wt) in
        r.u.chunks_exact(4)
            .zip(r.w.chunks_exact(4))
            .zip(r.wt.chunks_exact(4))
    {
        for k in 0..4 {
            let (uk, wk) = (u[k], w[k]);
            let r2 = a + uk * (b2 + uk * d + wk * e2) + wk * (c2 + wk * f);
            let num = n0 + uk * g1 + wk * g2;
            acc[k] += wt[k] * num / (r2 * r2);
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

#[inline(always)]
fn far_coeffs(e: &Prepared, d0: &V3<f64>) -> (f64, f64, f64) {
    (dot(d0, d0), 2.0 * dot(d0, &e.e[0]), 2.0 * dot(d0, &e.e[1]))
}

/// [`far_sum`] with explicit 256-bit vectors and fused multiply-adds (the same sums; the
/// two paths agree to rounding, not bit for bit): per node five fused multiply-adds for
/// |q − p|², two for ⟨q − p, n_p⟩, one product, one division and one accumulation.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
fn far_sum_avx2(e: &Prepared, d0: &V3<f64>, n0: f64, g1: f64, g2: f64, m: usize) -> f64 {
    use std::arch::x86_64::*;
    let r = &rules()[m];
    let (a, b2, c2) = far_coeffs(e, d0);
    let (d, e2, f) = (e.g00, 2.0 * e.g01, e.g11);
    let (va, vb2, vc2) = (_mm256_set1_pd(a), _mm256_set1_pd(b2), _mm256_set1_pd(c2));
    let (vd, ve2, vf) = (_mm256_set1_pd(d), _mm256_set1_pd(e2), _mm256_set1_pd(f));
    let (vn0, vg1, vg2) = (_mm256_set1_pd(n0), _mm256_set1_pd(g1), _mm256_set1_pd(g2));
    let mut acc = _mm256_setzero_pd();
    let n = r.u.len();
    let mut k = 0;
    while k < n {
        // SAFETY: k + 4 ≤ n (the tables are padded to a multiple of 4)
        let (uk, wk, wt) = unsafe {
            (
                _mm256_loadu_pd(r.u.as_ptr().add(k)),
                _mm256_loadu_pd(r.w.as_ptr().add(k)),
                _mm256_loadu_pd(r.wt.as_ptr().add(k)),
            )
        };
        // r2 = a + u (b2 + u d + w e2) + w (c2 + w f)
        let inner1 = _mm256_fmadd_pd(uk, vd, _mm256_fmadd_pd(wk, ve2, vb2));
        let inner2 = _mm256_fmadd_pd(wk, vf, vc2);
        let r2 = _mm256_fmadd_pd(uk, inner1, _mm256_fmadd_pd(wk, inner2, va));
        let num = _mm256_fmadd_pd(uk, vg1, _mm256_fmadd_pd(wk, vg2, vn0));
        let t = _mm256_div_pd(_mm256_mul_pd(wt, num), _mm256_mul_pd(r2, r2));
        acc = _mm256_add_pd(acc, t);
        k += 4;
    }
    let mut out = [0.0f64; 4];
    // SAFETY: out has four lanes
    unsafe { _mm256_storeu_pd(out.as_mut_ptr(), acc) };
    (out[0] + out[1]) + (out[2] + out[3])
}

#[inline(always)]
fn far_dispatch<const SIMD: bool>(
    e: &Prepared,
    d0: &V3<f64>,
    n0: f64,
    g1: f64,
    g2: f64,
    m: usize,
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if SIMD {
        // SAFETY: SIMD is true only inside route_avx2, reached after the feature check
        return unsafe { far_sum_avx2(e, d0, n0, g1, g2, m) };
    }
    far_sum(e, d0, n0, g1, g2, m)
}

/// Whether a pair is far enough for the far-field rule without trying Lambert first
/// (the distance lower bound |p − c| − r_c at least [`FAR_RATIO`] diameters): what a plan
/// counts as far-field pairs.
pub fn far_applies(p: &V3<f64>, el: &Prepared) -> bool {
    norm(&sub(&el.centroid, p)) - el.radius >= FAR_RATIO * el.diam
}

/// Which branch [`integral_fast`] takes for a pair (for plans and reports).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    /// Behind Δ or Δ behind p: 0.
    Zero,
    Far,
    Lambert,
    /// The stable closed forms.
    Closed,
}

/// I(p, n_p, Δ) by the cheapest route that keeps f64 accuracy (module docs); `pieces` are
/// the element's standard pieces for the closed-form fallback.
pub fn integral_fast(
    node: &Node,
    el: &Prepared,
    pieces: &[Piece<f64>],
) -> Result<f64, CollocationError> {
    integral_route(node, el, pieces).map(|(v, _)| v)
}

/// [`integral_fast`] and the route it took.
pub fn integral_route(
    node: &Node,
    el: &Prepared,
    pieces: &[Piece<f64>],
) -> Result<(f64, Route), CollocationError> {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has AVX2 and FMA (checked just above)
            return unsafe { route_avx2(node, el, pieces) };
        }
    }
    route_impl::<false>(node, el, pieces)
}

/// [`route_impl`] compiled with AVX2 and FMA: `mul_add` is one instruction and the far-field
/// sum four lanes wide with fused multiply-adds (results agree with the portable path to
/// rounding).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn route_avx2(
    node: &Node,
    el: &Prepared,
    pieces: &[Piece<f64>],
) -> Result<(f64, Route), CollocationError> {
    route_impl::<true>(node, el, pieces)
}

/// The classification and the branches; `SIMD` = called from [`route_avx2`] (AVX2 present).
#[inline(always)]
fn route_impl<const SIMD: bool>(
    node: &Node,
    el: &Prepared,
    pieces: &[Piece<f64>],
) -> Result<(f64, Route), CollocationError> {
    let closed =
        || super::integral_prepared(&node.p, &node.np, &el.tri, pieces).map(|v| (v, Route::Closed));
    if !(node.in_range && el.in_range) {
        return closed();
    }
    let p = &node.p;
    let np = &node.np;
    let z = diff_dot(p, &el.v[0], &el.n);
    if z < 0.0 {
        return Ok((0.0, Route::Zero));
    }
    if z == 0.0 {
        return closed();
    }
    // ⟨v_k − p, n_p⟩ at the vertices: v₀ compensated, the others through the edges
    let n0 = diff_dot(&el.v[0], p, np);
    let g1 = dot(&el.e[0], np);
    let g2 = dot(&el.e[1], np);
    let gv = [n0, n0 + g1, n0 + g1 + g2];
    // a vertex within rounding of the tangent plane (|g| ≤ gscale) counts as on it: it clips
    // nothing; one clearly behind it (g < −gscale) means clipping: the stable route
    let gscale = el.diam * f64::EPSILON * 4.0;
    if gv.iter().all(|g| *g <= gscale) {
        if gv.iter().all(|g| *g <= -gscale) {
            return Ok((0.0, Route::Zero));
        }
        return closed();
    }
    if gv.iter().any(|g| *g < -gscale) {
        return closed();
    }
    let lower = norm(&sub(&el.centroid, p)) - el.radius;
    if lower >= FAR_RATIO * el.diam {
        let v = far_value::<SIMD>(el, p, z, n0, g1, g2, lower * el.inv_diam);
        return Ok((v, Route::Far));
    }
    if let Some(v) = lambert_checked(p, np, el, z) {
        return Ok((v, Route::Lambert));
    }
    // the Gauss rule still converges from one diameter (more nodes): cheaper than the
    // closed forms
    if lower >= NEAR_FAR_RATIO * el.diam {
        let v = far_value::<SIMD>(el, p, z, n0, g1, g2, lower * el.inv_diam);
        return Ok((v, Route::Far));
    }
    closed()
}

/// The far-field branch: the collapsed Gauss rule at the order of [`far_order`] for distance
/// ratio `ratio` and the grazing factor κ = 1 + r_c/⟨c − p, n_p⟩ (⟨c − p, n_p⟩ is the mean of
/// the vertex values n0, n0 + g1, n0 + g1 + g2, a linear function's value at the centroid).
#[inline(always)]
fn far_value<const SIMD: bool>(
    el: &Prepared,
    p: &V3<f64>,
    z: f64,
    n0: f64,
    g1: f64,
    g2: f64,
    ratio: f64,
) -> f64 {
    let numc = n0 + (g1 * 2.0 + g2) * (1.0 / 3.0);
    let m = far_order(ratio, numc, el.radius);
    let d0 = sub(&el.v[0], p);
    far_dispatch::<SIMD>(el, &d0, n0, g1, g2, m) * z * el.area2
}

/// The Lambert branch: the stable sum, when p is not close to Δ's plane
/// (z ≥ [`Z_MIN`]·min|R_i|) and its a-posteriori cancellation bound C·ε·Σγ_i ≤
/// [`LAMBERT_TOL`]·|I| holds; None otherwise.
#[inline(always)]
fn lambert_checked(p: &V3<f64>, np: &V3<f64>, el: &Prepared, z: f64) -> Option<f64> {
    let r = [sub(&el.v[0], p), sub(&el.v[1], p), sub(&el.v[2], p)];
    let rmin = r.iter().map(|x| dot(x, x)).fold(f64::INFINITY, f64::min);
    if z * z >= Z_MIN * Z_MIN * rmin
        && let Some((v, gsum)) = lambert_terms(&r, &el.e, np)
        && LAMBERT_C * f64::EPSILON * gsum <= LAMBERT_TOL * v.abs()
    {
        return Some(v);
    }
    None
}

/// Lambert's sum in the stable arrangement (c_i = R × e_i with R the shorter of R_i, R_{i+1}:
/// both give R_i × R_{i+1} exactly, and the shorter one keeps c_i's relative accuracy when p is
/// close to a vertex: with the far end's R, c_i is the cross product of two nearly antiparallel
/// unit-size vectors, off by ε·|e_i|²/|c_i|, 8e-7 relative beside a vertex at 1e-12 of a
/// triangle in a tilted plane) and Σ γ_i, the scale of its rounding error; None when p is on
/// an edge's line.
#[inline(always)]
fn lambert_terms(r: &[V3<f64>; 3], e: &[V3<f64>; 3], np: &V3<f64>) -> Option<(f64, f64)> {
    let mut sum = 0.0;
    let mut gsum = 0.0;
    let len2 = [dot(&r[0], &r[0]), dot(&r[1], &r[1]), dot(&r[2], &r[2])];
    for i in 0..3 {
        let j = (i + 1) % 3;
        let near = if len2[j] < len2[i] { &r[j] } else { &r[i] };
        let c = cross(near, &e[i]);
        let cn = norm(&c);
        if cn == 0.0 {
            return None;
        }
        let gamma = cn.atan2(dot(&r[i], &r[(i + 1) % 3]));
        gsum += gamma;
        sum += gamma * dot(np, &c) / cn;
    }
    Some((-0.5 * sum, gsum))
}

/// The stable Lambert sum of a pair and its conditioning Σγ_i/|I| (for surveys: which pairs
/// the a-posteriori test admits); None when Δ needs clipping or p is on an edge's line.
pub fn lambert_stable(node: &Node, el: &Prepared) -> Option<(f64, f64)> {
    let p = &node.p;
    let r = [sub(&el.v[0], p), sub(&el.v[1], p), sub(&el.v[2], p)];
    if r.iter().any(|x| dot(x, &node.np) < 0.0) || diff_dot(p, &el.v[0], &el.n) <= 0.0 {
        return None;
    }
    let (v, g) = lambert_terms(&r, &el.e, &node.np)?;
    Some((v, g / v.abs()))
}

#[doc(hidden)]
/// Debug helper: the far sum at order m (no classification).
pub fn far_at_order(node: &Node, el: &Prepared, m: usize) -> f64 {
    let p = &node.p;
    let z = diff_dot(p, &el.v[0], &el.n);
    let n0 = diff_dot(&el.v[0], p, &node.np);
    let g1 = dot(&el.e[0], &node.np);
    let g2 = dot(&el.e[1], &node.np);
    let d0 = sub(&el.v[0], p);
    far_sum(el, &d0, n0, g1, g2, m) * z * el.area2
}

#[doc(hidden)]
/// Calibration helper: (distance ratio, grazing factor κ, chosen order) of a far pair.
pub fn far_params(node: &Node, el: &Prepared) -> (f64, f64, usize) {
    let p = &node.p;
    let n0 = diff_dot(&el.v[0], p, &node.np);
    let g1 = dot(&el.e[0], &node.np);
    let g2 = dot(&el.e[1], &node.np);
    let lower = norm(&sub(&el.centroid, p)) - el.radius;
    let numc = n0 + (g1 * 2.0 + g2) * (1.0 / 3.0);
    let kappa = 1.0 + el.radius / numc;
    let r = lower * el.inv_diam;
    (r, kappa, far_order(r.max(0.6), numc, el.radius))
}

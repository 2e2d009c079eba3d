//! The collocation integral (docs/conventions.md §1–3, the paper's (84)):
//!
//! ```text
//! I(p, n_p, Δ) = ∫_Δ G(p,q) dS_q,   G = ⟨q−p, n_p⟩ ⟨p−q, n_q⟩ / |p−q|⁴
//! ```
//!
//! Evaluation ([`integral`]): with z = ⟨p − v, n_q⟩ the height of p above Δ's plane,
//! - z < 0 (p behind Δ) → 0; z = 0 (p in Δ's plane) → 0, unless p lies in the closed Δ, where
//!   the integral is singular → [`CollocationError::Singular`];
//! - the part of Δ behind p's tangent plane (⟨q−p, n_p⟩ ≤ 0) is clipped away: Δ becomes a
//!   polygon (≤ 4 vertices), fanned into triangles;
//! - each triangle is split into standard right triangles ([`crate::geometry::split_right`]);
//!   on a piece with legs e₁, e₂ (unit, in Δ's plane) and p at local (x, y, z),
//!   q − p = (ξ−x) e₁ + (η−y) e₂ − z n_q, so
//!   `I_piece = z (α J₁₀ + β J₀₁ − z γ J₀₀)`, α = e₁·n_p, β = e₂·n_p, γ = n_q·n_p,
//!   with J the moments about P of [`crate::kernels::about_p`]. Projecting n_p on the piece's
//!   own legs is the rotation back of (J₁₀, J₀₁) by the piece's rigid motion.
//! - far field (f64 only): when p is at least one diameter from Δ and Δ is wholly in front of
//!   p, one collapsed Gauss product rule of G over the whole triangle (order from the distance
//!   ratio, Bernstein-ellipse bound 2⁻⁵⁶) replaces the two per-piece kernel calls; it is as
//!   accurate (checked against Lambert's formula at 256 bits) and is what makes the analytic
//!   assembly 3× faster than the 7-point rule with μ = 3.
//!
//! - near the plane (f64): p's foot within a quarter diameter of the visible polygon, the
//!   edge-tail form of `tail` (Lambert's decomposition about the foot with the wedges summed
//!   exactly, each edge's tail beyond it in closed form or by Gauss in ln t), when its measured
//!   cancellation is small; where it is not and P* is outside the visible polygon (or p is
//!   high over a thin Δ), the graded Gauss cells of `graded` (a sum of positive terms); else
//!   the star of `star` or the altitude split. Over a thin Δ (least altitude below diam/16)
//!   the graded cells are preferred to the tails unless these do not cancel, and take P*
//!   outside at any distance short of the far field: the star's signed parts are needles
//!   there, and the worst-case hunter found it off by up to 10⁻³ (tests/hunt_finds.rs).
//!   P* outside at a quarter diameter or more with p low (z ≤ d/8) goes to the graded cells
//!   too, whatever Δ's shape (a tilted n_p can clip Δ to a corner far smaller than d, where
//!   the altitude split lost ε|Δ|/d and more).
//!   The tails come first beside a polygon where the graded cells apply only when their
//!   condition, of every term and of the edges' ends, is small too (`tail`: each edge bounds
//!   its wedge by rays it computes in its own frame, and beside a sliver seen nearly along the
//!   clip line that lost 2.5e-12 at a cancellation of 4; an edge's halves about its foot and
//!   the α, β, γ parts of each can cancel where the edges' tails do not: beside a sliver
//!   1.3e-6 high that a nearly normal n_p clips at the scale of P*'s distance, 4.2e-5, they
//!   cancelled by 374 against 1.5 between the edges, and lost 8.7e-14; the cells 1.2e-16).
//!   The star measures its own condition (its parts'
//!   magnitudes over their sum); above `STAR_MAX_COND` (16) the graded cells are taken when
//!   within their budget: P* inside a sliver far narrower than z around it (2.5e-9 wide,
//!   z = 3.2e-6: 2.4e6, and 1.4e-9 lost), where no global shape measure of Δ fires. P* outside
//!   with the tails rejected tries the graded cells before the star too (beside a 3.9°
//!   vertex with z ≈ d the star lost 1.7e-14 in its kernels at a condition of 6.6 only).
//!   [`integral_route`] says which route a value took.
//!
//! Everything is generic over [`Real`], so the f64 path can be rerun at 256 bits.
//!
//! Weighted integrals ∫_Δ G φ dS ([`weighted`]) for φ linear (3 vertex values) or quadratic
//! (3 vertex values, then the midpoints of edges v₀v₁, v₁v₂, v₂v₀): the constant part φ(p*)
//! (p* the foot of p on Δ's plane) is taken analytically; the rest, ∫ G (φ − φ(p*)), is
//! integrated by **adaptive Gauss quadrature** (collapsed Gauss rules of orders 8 and 12
//! compared on quartered triangles, the worst cell first, to 1e-13 of |∫ G| · max|f|, on a
//! budget of [`MAX_ADAPTIVE_CELLS`] cells: when it runs out, the value is given if the estimate
//! is within 1e-10 of |∫ G| · max|f|, else [`CollocationError::Budget`]), as the output
//! contract of `radcol collocate` states. For linear φ the same integral is also
//! available in closed form ([`linear::lambda_moments`]: ∫ G λ_k, which the degree-1 assembly
//! uses); a quadratic φ would need the moments about P of degree 3, which the kernels do not
//! provide.

mod graded;
pub mod lambert;
pub mod linear;
mod star;
mod tail;

use crate::geometry::{self, Piece, V3, add, cross, dot, lift, scale, split_right, sub, unit};
use crate::kernels::{self, HError, Query};
use crate::precision::Real;
use std::fmt;

/// Why a collocation integral has no value.
#[derive(Clone, Debug, PartialEq)]
pub enum CollocationError {
    /// An input coordinate was NaN or infinite.
    NonFinite,
    /// n_p is the zero vector.
    BadNormal,
    /// The triangle has zero area (no normal).
    DegenerateTriangle,
    /// p lies in the closed triangle (z = 0): G is not integrable there.
    Singular,
    /// φ needs 1, 3 or 6 values.
    BadWeights { len: usize },
    /// The adaptive quadrature of a weighted integral did not reach its tolerance within
    /// [`MAX_ADAPTIVE_CELLS`] cells or [`MAX_ADAPTIVE_DEPTH`] levels.
    Budget { cells: usize, error: f64, tol: f64 },
    /// A kernel refused its input (should not happen for validated input).
    Kernel(HError),
}

impl fmt::Display for CollocationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CollocationError::NonFinite => write!(f, "an input is not a finite number"),
            CollocationError::BadNormal => write!(f, "the normal n_p is the zero vector"),
            CollocationError::DegenerateTriangle => {
                write!(f, "the triangle has zero area (collinear vertices)")
            }
            CollocationError::Singular => write!(
                f,
                "the integral diverges: p lies in the closed triangle (in its plane)"
            ),
            CollocationError::BadWeights { len } => write!(
                f,
                "f needs 3 (linear: vertices) or 6 (quadratic: vertices, then midpoints of edges 01, 12, 20) values, got {len}"
            ),
            CollocationError::Budget { cells, error, tol } => write!(
                f,
                "the adaptive quadrature of the weight did not converge within {cells} cells (error estimate {error:.1e} > tolerance {tol:.1e}): the triangle is too thin or p too close to it for the weighted integral (limits: {MAX_ADAPTIVE_CELLS} cells, depth {MAX_ADAPTIVE_DEPTH})"
            ),
            CollocationError::Kernel(e) => write!(f, "kernel: {e}"),
        }
    }
}

impl std::error::Error for CollocationError {}

impl From<HError> for CollocationError {
    fn from(e: HError) -> Self {
        CollocationError::Kernel(e)
    }
}

/// A planar triangle with its unit normal (the side that sees the scene).
#[derive(Clone, Debug)]
pub struct Triangle<R> {
    pub v: [V3<R>; 3],
    pub n: V3<R>,
}

/// In f64, the power of two 2^k that brings the largest coordinate of `pts` into [1, 2)
/// when it lies outside [2⁻¹⁰⁰, 2¹⁰⁰] (0 otherwise, and always 0 in multiple precision, whose
/// exponent range needs no help). I(p, n_p, Δ) is invariant under scaling of all positions,
/// and the scaling is exact: this keeps squares of lengths (areas, r⁴) inside f64's range.
fn rescale_exponent<'a, R: Real + 'a>(pts: impl Iterator<Item = &'a V3<R>>) -> i32 {
    if !R::FIXED {
        return 0;
    }
    let m = pts.flatten().map(|c| c.to_f64().abs()).fold(0.0, f64::max);
    if m == 0.0 || !m.is_finite() || (2f64.powi(-100)..=2f64.powi(100)).contains(&m) {
        return 0;
    }
    -crate::kernels::scale::ilogb(m)
}

fn ldexp_v<R: Real>(v: &V3<R>, k: i32) -> V3<R> {
    [v[0].ldexp(k), v[1].ldexp(k), v[2].ldexp(k)]
}

/// Twice the area vector of a triangle, (v₁−v₀)×(v₂−v₀) in exact arithmetic, computed as the
/// cross product of the two edges at the vertex opposite the longest edge: its rounding
/// error is ε times the product of those edges' lengths, the least of the three choices. At
/// v₀ of a needle whose short edge is v₁v₂, the two long edges are nearly parallel and their
/// cross product loses ε·|Δ|/width relative (the hunter found the far-field rule off by 3e-9
/// that way).
pub(crate) fn area_vector_stable<R: Real>(v: &[V3<R>; 3]) -> V3<R> {
    let l2 = |i: usize, j: usize| {
        let e = sub(&v[j], &v[i]);
        dot(&e, &e)
    };
    // k: the apex, opposite the edge (k+1, k+2)
    let opp = [l2(1, 2), l2(2, 0), l2(0, 1)];
    let mut k = 0;
    for i in 1..3 {
        if opp[i] > opp[k] {
            k = i;
        }
    }
    let (a, b, c) = (&v[k], &v[(k + 1) % 3], &v[(k + 2) % 3]);
    cross(&sub(b, a), &sub(c, a))
}

/// The unit normal of a triangle (right-hand rule), computed at scale ~1.
///
/// In f64 the area vector is taken in double-double ([`dd::area_vector`]) and rounded once,
/// so the normal is right to a few ε whatever the triangle's shape: the cross product of a
/// needle's edges in f64 loses ε·(product of the edges)/(twice the area), 2.4·10⁻¹³ on a
/// needle 3·10⁻² long and 3·10⁻⁶ wide, and the graded cells, which take P*, its height and
/// the in-plane frame from this normal, then mixed two planes: beside such a needle's vertex,
/// 6·10⁻¹¹ from p, the value of ⟨q − p, n_p⟩ on a visible sliver 2·10⁻¹⁷ wide was off by
/// 2.4·10⁻²⁴ (3.5·10⁻⁹ of it) and the integral by 1.04·10⁻⁸ (the hunter's find,
/// tests/hunt_finds.rs).
fn unit_normal<R: Real>(v: &[V3<R>; 3]) -> Option<V3<R>> {
    let k = rescale_exponent(v.iter());
    let scaled;
    let v = if k == 0 {
        v
    } else {
        scaled = [ldexp_v(&v[0], k), ldexp_v(&v[1], k), ldexp_v(&v[2], k)];
        &scaled
    };
    if R::FIXED {
        let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
        let c = dd::area_vector(&f(&v[0]), &f(&v[1]), &f(&v[2]));
        return unit(&lift(&c));
    }
    unit(&area_vector_stable(v))
}

impl<R: Real> Triangle<R> {
    /// Normal from the vertex order (right-hand rule: (v₁−v₀)×(v₂−v₀)).
    pub fn from_vertices(v: [V3<R>; 3]) -> Result<Self, CollocationError> {
        if v.iter().flatten().any(|c| !c.is_finite()) {
            return Err(CollocationError::NonFinite);
        }
        let n = unit_normal(&v).ok_or(CollocationError::DegenerateTriangle)?;
        Ok(Triangle { v, n })
    }
    /// With an explicit normal (normalised here; assumed perpendicular to the triangle).
    pub fn with_normal(v: [V3<R>; 3], n: &V3<R>) -> Result<Self, CollocationError> {
        if v.iter().flatten().chain(n.iter()).any(|c| !c.is_finite()) {
            return Err(CollocationError::NonFinite);
        }
        if unit_normal(&v).is_none() {
            return Err(CollocationError::DegenerateTriangle);
        }
        let n = unit(n).ok_or(CollocationError::BadNormal)?;
        Ok(Triangle { v, n })
    }
    pub fn centroid(&self) -> V3<R> {
        let s = add(&add(&self.v[0], &self.v[1]), &self.v[2]);
        scale(&s, &(R::one() / R::from_f64(3.0)))
    }
    pub fn area(&self) -> R {
        geometry::norm(&geometry::area_vector(&self.v)).ldexp(-1)
    }
    pub fn from_f64(t: &Triangle<f64>) -> Self {
        Triangle {
            v: [lift(&t.v[0]), lift(&t.v[1]), lift(&t.v[2])],
            n: lift(&t.n),
        }
    }
}

/// Height of p above the triangle's plane, measured from the vertex nearest p.
///
/// In f64 the triple product (p−v)·((v₁−v)×(v₂−v)) is taken in double-double arithmetic
/// (error-free differences and products): the integral is proportional to z, and a plain
/// f64 triple product carries an absolute error ~ε|p−v|, i.e. a relative error ε|p−v|/z in I
/// when p is nearly in Δ's plane far from it.
fn height<R: Real>(p: &V3<R>, tri: &Triangle<R>) -> R {
    let mut best: Option<(R, usize)> = None;
    for (k, v) in tri.v.iter().enumerate() {
        let d = sub(p, v);
        let d2 = dot(&d, &d);
        if best.as_ref().is_none_or(|(b, _)| d2 < *b) {
            best = Some((d2, k));
        }
    }
    let k = best.expect("three vertices").1;
    if R::FIXED {
        let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
        let v = [f(&tri.v[k]), f(&tri.v[(k + 1) % 3]), f(&tri.v[(k + 2) % 3])];
        let z = dd::height(&f(p), &v, &f(&tri.n));
        return R::from_f64(z);
    }
    dot(&sub(p, &tri.v[k]), &tri.n)
}

/// Far field of the collocation integral in f64: when p is at least [`far::RATIO`] diameters
/// from Δ (and Δ is wholly in front of p), G is analytic on a neighbourhood of Δ of that size
/// and one collapsed Gauss product rule over the whole triangle converges geometrically. This
/// replaces the two per-piece far-field evaluations of the kernels (four moments each) by one
/// sum of G itself, which is what makes the analytic assembly cheaper than the 7-point rule.
mod far {
    use crate::geometry::{add, dot, norm, scale, sub};
    use crate::quadrature::gauss::gauss_legendre;

    /// Distance / diameter ratio from which the Gauss rule is used (as `kernels::farfield`).
    pub const RATIO: f64 = 1.0;

    /// Distance from p to the closed triangle v (unit normal nq).
    pub fn distance(p: &[f64; 3], v: &[[f64; 3]; 3], nq: &[f64; 3]) -> f64 {
        let z = dot(&sub(p, &v[0]), nq);
        let foot = sub(p, &scale(nq, &z));
        let mut inside = true;
        let mut best = f64::INFINITY;
        for i in 0..3 {
            let a = &v[i];
            let e = sub(&v[(i + 1) % 3], a);
            let w = sub(&foot, a);
            if dot(&crate::geometry::cross(&e, &w), nq) < 0.0 {
                inside = false;
            }
            let t = (dot(&w, &e) / dot(&e, &e)).clamp(0.0, 1.0);
            best = best.min(norm(&sub(&w, &scale(&e, &t))));
        }
        if inside { z.abs() } else { z.hypot(best) }
    }

    /// Gauss order for distance ratio r: the Bernstein-ellipse bound ρ^(−2n) ≤ 2^(−56) with
    /// ρ = 2r + √(4r² − 1) (as in `kernels::farfield`), one more node for the linear factor
    /// ⟨q − p, n_p⟩, and `extra` more for weights (the linear-weighted integrals: 1).
    pub fn order_with(r: f64, extra: usize) -> usize {
        (crate::quadrature::gauss::order_for_ratio(r) + 3 + extra).clamp(5 + extra, 24 + extra)
    }

    fn order(r: f64) -> usize {
        order_with(r, 0)
    }

    /// distance(p, Δ)/diam(Δ) when it is at least [`RATIO`] (the far-field rules apply), else
    /// None: a quick reject by the circumscribing ball first, then the exact distance.
    pub fn ratio_if_far(p: &[f64; 3], v: &[[f64; 3]; 3], nq: &[f64; 3]) -> Option<f64> {
        let l = |i: usize, j: usize| norm(&sub(&v[j], &v[i]));
        let diam = l(0, 1).max(l(1, 2)).max(l(2, 0));
        let c = scale(&add(&add(&v[0], &v[1]), &v[2]), &(1.0 / 3.0));
        let rmax = v.iter().map(|q| norm(&sub(q, &c))).fold(0.0, f64::max);
        if norm(&sub(p, &c)) < (RATIO + 1.0) * diam - rmax {
            return None;
        }
        let ratio = distance(p, v, nq) / diam;
        (ratio >= RATIO).then_some(ratio)
    }

    /// `z` is p's height above Δ (from [`super::height`], double-double accurate).
    pub fn integral(
        p: &[f64; 3],
        np: &[f64; 3],
        v: &[[f64; 3]; 3],
        nq: &[f64; 3],
        z: f64,
    ) -> Option<f64> {
        let ratio = ratio_if_far(p, v, nq)?;
        // nodes relative to p: q − p = d(s, t) = (v₀ − p) + s e₁ + s t e₂; on Δ's plane
        // ⟨p − q, n_q⟩ = z for every node, ⟨q − p, n_p⟩ and |q − p|² are a line and a
        // parabola in t at fixed s (no cancellation: |q − p| ≥ RATIO·diam everywhere).
        let d0 = sub(&v[0], p);
        let e1 = sub(&v[1], &v[0]);
        let e2 = sub(&v[2], &v[1]);
        let area2 = norm(&super::area_vector_stable(v));
        let (g0, g1, g2) = (dot(&d0, np), dot(&e1, np), dot(&e2, np));
        let e22 = dot(&e2, &e2);
        let rule = gauss_legendre::<f64>(order(ratio));
        let mut sum = 0.0;
        for (xs, ws) in rule {
            let s = 0.5 * (1.0 + xs);
            let b = [d0[0] + s * e1[0], d0[1] + s * e1[1], d0[2] + s * e1[2]];
            let ca = dot(&b, &b);
            let cb = 2.0 * s * dot(&b, &e2);
            let cc = s * s * e22;
            let (na, nb) = (g0 + s * g1, s * g2);
            let mut inner = 0.0;
            for (xt, wt) in rule {
                let t = 0.5 * (1.0 + xt);
                let r2 = ca + t * (cb + t * cc);
                inner += wt * (na + t * nb) / (r2 * r2);
            }
            sum += ws * s * inner;
        }
        let sum = sum * z;
        Some(sum * area2 * 0.25)
    }
}

/// Double-double helpers for [`height`].
mod dd {
    #[derive(Clone, Copy)]
    struct D(f64, f64);
    fn two_sum(a: f64, b: f64) -> D {
        let (s, e) = crate::precision::eft::two_sum(a, b);
        D(s, e)
    }
    fn add(a: D, b: D) -> D {
        let s = two_sum(a.0, b.0);
        let e = s.1 + a.1 + b.1;
        let h = s.0 + e;
        D(h, e - (h - s.0))
    }
    fn mul(a: D, b: D) -> D {
        let p = a.0 * b.0;
        let e = a.0.mul_add(b.0, -p) + (a.0 * b.1 + a.1 * b.0);
        let h = p + e;
        D(h, e - (h - p))
    }
    fn neg(a: D) -> D {
        D(-a.0, -a.1)
    }
    fn diff(a: &[f64; 3], b: &[f64; 3]) -> [D; 3] {
        [0, 1, 2].map(|i| two_sum(a[i], -b[i]))
    }
    /// det(v_i − p, v_j − p, n) (n given in f64), in double-double from the input
    /// coordinates: twice the signed area of (p*, v_i, v_j) when n is Δ's unit normal.
    pub fn det_relative(p: &[f64; 3], vi: &[f64; 3], vj: &[f64; 3], n: &[f64; 3]) -> f64 {
        let a = diff(vi, p);
        let b = diff(vj, p);
        let c = [
            add(mul(a[1], b[2]), neg(mul(a[2], b[1]))),
            add(mul(a[2], b[0]), neg(mul(a[0], b[2]))),
            add(mul(a[0], b[1]), neg(mul(a[1], b[0]))),
        ];
        let m = |x: D, y: f64| mul(x, D(y, 0.0));
        add(add(m(c[0], n[0]), m(c[1], n[1])), m(c[2], n[2])).0
    }
    /// ⟨q − p, n⟩ (n given in f64) in double-double from the input coordinates, rounded once:
    /// within a few ε of its own value however far q and p are from the origin or from each
    /// other (a plain f64 dot product, or one of rounded differences from a local origin,
    /// carries ε|q − p||n|).
    pub fn dot_relative(q: &[f64; 3], p: &[f64; 3], n: &[f64; 3]) -> f64 {
        let d = diff(q, p);
        let m = |x: D, y: f64| mul(x, D(y, 0.0));
        add(add(m(d[0], n[0]), m(d[1], n[1])), m(d[2], n[2])).0
    }
    /// (v₁ − v₀) × (v₂ − v₀) in double-double from the input coordinates, rounded once to
    /// f64 (each component to within a few ε of its exact value).
    pub fn area_vector(v0: &[f64; 3], v1: &[f64; 3], v2: &[f64; 3]) -> [f64; 3] {
        let a = diff(v1, v0);
        let b = diff(v2, v0);
        [
            add(mul(a[1], b[2]), neg(mul(a[2], b[1]))).0,
            add(mul(a[2], b[0]), neg(mul(a[0], b[2]))).0,
            add(mul(a[0], b[1]), neg(mul(a[1], b[0]))).0,
        ]
    }
    /// ⟨p − v₀, n̂⟩ with n̂ the unit normal of (v₀, v₁, v₂) oriented like `n`.
    pub fn height(p: &[f64; 3], v: &[[f64; 3]; 3], n: &[f64; 3]) -> f64 {
        let d = diff(p, &v[0]);
        let a = diff(&v[1], &v[0]);
        let b = diff(&v[2], &v[0]);
        let c = [
            add(mul(a[1], b[2]), neg(mul(a[2], b[1]))),
            add(mul(a[2], b[0]), neg(mul(a[0], b[2]))),
            add(mul(a[0], b[1]), neg(mul(a[1], b[0]))),
        ];
        let det = add(add(mul(d[0], c[0]), mul(d[1], c[1])), mul(d[2], c[2]));
        let cn = (c[0].0 * c[0].0 + c[1].0 * c[1].0 + c[2].0 * c[2].0).sqrt();
        let orient = c[0].0 * n[0] + c[1].0 * n[1] + c[2].0 * n[2];
        let z = det.0 / cn;
        if orient < 0.0 { -z } else { z }
    }
}

/// p (in Δ's plane) in the closed triangle.
fn in_closed<R: Real>(p: &V3<R>, tri: &Triangle<R>) -> bool {
    (0..3).all(|i| {
        let a = &tri.v[i];
        let b = &tri.v[(i + 1) % 3];
        dot(&cross(&sub(b, a), &sub(p, a)), &tri.n) >= R::zero()
    })
}

/// Δ ∩ {q : ⟨q−p, n_p⟩ > 0} as a convex polygon (empty, the triangle, or ≤ 4 vertices).
pub fn clip_front<R: Real>(p: &V3<R>, np: &V3<R>, v: &[V3<R>; 3]) -> Vec<V3<R>> {
    let g: Vec<R> = v.iter().map(|q| dot(&sub(q, p), np)).collect();
    if g.iter().all(|gi| *gi >= R::zero()) {
        return v.to_vec(); // vertices on the tangent plane bound a null set
    }
    geometry::polygon::split(v, &g, &R::zero()).1
}

/// The paper's (84) on one standard piece, before its outer factor z: with (u, v) the piece's
/// coordinates about P, α = ⟨e₁, n_p⟩, β = ⟨e₂, n_p⟩ and zγ = z⟨n_q, n_p⟩, the numerator of G
/// is z(αu + βv − zγ), so ∫ w G = z (α J_u + β J_v − zγ J_1) for the moments about P of any
/// weight w: J_1 = ∫ w/D², J_u = ∫ w u/D², J_v = ∫ w v/D² (w = 1 for the plain integral; w = u
/// or v for the linear-weighted ones). The one place this combination is written.
pub fn piece_kernel<R: Real>(alpha: &R, beta: &R, zgamma: &R, j_u: &R, j_v: &R, j_1: &R) -> R {
    alpha.clone() * j_u + beta.clone() * j_v - zgamma.clone() * j_1
}

/// The moments about P of one standard piece, or `None` when J₀₀ lies below the smallest
/// normal f64: the piece is then a sliver (legs ~2⁻¹⁰²² of the distance, e.g. an altitude foot
/// within rounding of a vertex) and its share of the integral,
/// |z (α J₁₀ + β J₀₁ − z γ J₀₀)| ≤ 3 D_max² J₀₀, lies below f64's normal range: it is
/// dropped, as gradual underflow would.
pub(crate) fn about_p_unless_negligible<R: Real>(
    q: &Query<R>,
) -> Result<Option<kernels::Moments<R>>, CollocationError> {
    match kernels::about_p(q) {
        Ok(j) => Ok(Some(j)),
        Err(HError::OutOfRange { log2 }) if log2 < 0.0 => Ok(None),
        Err(e) => Err(e.into()),
    }
}

/// Integral over the standard pieces of one front-side triangle in Δ's plane, p at height z > 0.
fn over_pieces<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    nq: &V3<R>,
    z: &R,
    pieces: &[Piece<R>],
) -> Result<R, CollocationError> {
    let gamma = dot(nq, np);
    let mut sum = R::zero();
    for piece in pieces {
        let (x, y) = piece.local_xy(p);
        let Some(j) = about_p_unless_negligible(&Query::new(
            piece.a.clone(),
            piece.b.clone(),
            x,
            y,
            z.clone(),
        ))?
        else {
            continue;
        };
        let alpha = dot(&piece.e1, np);
        let beta = dot(&piece.e2, np);
        sum += piece_kernel(&alpha, &beta, &(gamma.clone() * z), &j.h10, &j.h01, &j.h00);
    }
    Ok(sum * z)
}

/// I(p, n_p, Δ) = ∫_Δ G(p,q) dS_q with clipping (see the module docs).
pub fn integral<R: Real>(p: &V3<R>, np: &V3<R>, tri: &Triangle<R>) -> Result<R, CollocationError> {
    integral_impl(p, np, tri, None).map(|(v, _)| v)
}

/// Which route [`integral`] took (what the worst-case hunter reports per find).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Route {
    /// p behind Δ, in Δ's plane outside it, or nothing of Δ in front of p: the value 0.
    Zero,
    /// The far-field Gauss product rule (f64).
    Far,
    /// The edge tails of `tail` (f64).
    Tail,
    /// The graded cells of `graded` (f64).
    Graded,
    /// The kernel-based star about P*.
    Star,
    /// The altitude split into standard right triangles.
    Split,
}

impl Route {
    pub fn name(self) -> &'static str {
        match self {
            Route::Zero => "zero",
            Route::Far => "far",
            Route::Tail => "tail",
            Route::Graded => "graded",
            Route::Star => "star",
            Route::Split => "split",
        }
    }
}

/// [`integral`] and the route it took.
pub fn integral_route<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
) -> Result<(R, Route), CollocationError> {
    integral_impl(p, np, tri, None)
}

/// [`integral`] with Δ's standard pieces ([`split_right`] of `tri.v`) computed once by the
/// caller (matrix assembly): they are used whenever no clipping is needed.
pub fn integral_prepared<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
    pieces: &[Piece<R>],
) -> Result<R, CollocationError> {
    integral_impl(p, np, tri, Some(pieces)).map(|(v, _)| v)
}

fn integral_impl<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
    pieces: Option<&[Piece<R>]>,
) -> Result<(R, Route), CollocationError> {
    if p.iter().chain(np.iter()).any(|c| !c.is_finite()) {
        return Err(CollocationError::NonFinite);
    }
    let k = rescale_exponent(tri.v.iter().chain(std::iter::once(p)));
    if k != 0 {
        // huge or tiny scenes: the same integral at scale ~1 (exact power-of-two scaling)
        let t = Triangle {
            v: [
                ldexp_v(&tri.v[0], k),
                ldexp_v(&tri.v[1], k),
                ldexp_v(&tri.v[2], k),
            ],
            n: tri.n.clone(),
        };
        return integral_impl(&ldexp_v(p, k), np, &t, None);
    }
    let np = unit(np).ok_or(CollocationError::BadNormal)?;
    let z = height(p, tri);
    if z < R::zero() {
        return Ok((R::zero(), Route::Zero));
    }
    if z.is_zero() {
        return if in_closed(p, tri) {
            Err(CollocationError::Singular)
        } else {
            Ok((R::zero(), Route::Zero))
        };
    }
    let unclipped = tri.v.iter().all(|q| dot(&sub(q, p), &np) >= R::zero());
    if unclipped && R::FIXED {
        let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
        let t = [f(&tri.v[0]), f(&tri.v[1]), f(&tri.v[2])];
        if let Some(v) = far::integral(&f(p), &f(&np), &t, &f(&tri.n), z.to_f64()) {
            return Ok((R::from_f64(v), Route::Far));
        }
    }
    if R::FIXED
        && let Some((v, route)) = near_plane(p, &np, tri, &z)
    {
        return Ok((R::from_f64(v), route));
    }
    match star::plan(p, &np, tri, &z) {
        star::Plan::Empty => return Ok((R::zero(), Route::Zero)),
        star::Plan::Star(segs, off, _) => {
            let (v, cond) = star::integral(&segs, &off, &np, &tri.n, &z)?;
            // in f64, a star whose parts cancel (P* inside a sliver far narrower than z
            // around it: 2.4e6, and 1.4e-9 lost) gives way to the graded cells, a sum of
            // positive terms, when they are within their budget
            if R::FIXED
                && cond > STAR_MAX_COND
                && let Some(g) = graded_f64(p, &np, tri, &z)
            {
                return Ok((R::from_f64(g), Route::Graded));
            }
            return Ok((v, Route::Star));
        }
        star::Plan::Split => {}
    }
    if let Some(pieces) = pieces
        && unclipped
    {
        return over_pieces(p, &np, &tri.n, &z, pieces).map(|v| (v, Route::Split));
    }
    // the altitude split about a local origin (a vertex of Δ): the pieces' feet and P's
    // coordinates then carry rounding errors of the size of Δ, not of its distance from 0
    let o = &tri.v[0];
    let pl = sub(p, o);
    let vl = [sub(&tri.v[0], o), sub(&tri.v[1], o), sub(&tri.v[2], o)];
    let poly = clip_front(&pl, &np, &vl);
    let mut sum = R::zero();
    for t in geometry::polygon::fan(&poly) {
        sum += over_pieces(&pl, &np, &tri.n, &z, &split_right(&t))?;
    }
    Ok((sum, Route::Split))
}

/// The near-plane routes of f64, for P* within diam/4 of the visible polygon: the edge-tail
/// form of [`tail`] when its measured cancellation is at most [`tail::MAX_CANCELLATION`] (p
/// low over Δ: z ≤ diam/16, or z ≤ d/8 for P* at distance d outside the polygon, but not P*
/// outside with d < z) or [`tail::MAX_CANCELLATION_HIGH`] (elsewhere, where the kernel-based
/// routes are accurate);
/// where it cancels more and p is low beside the polygon (P* outside at distance d ≥ 8z:
/// beside a needle's tip, or a sliver left by the clip), the graded cells of [`graded`], a
/// sum of positive terms, within their budget; else None (the star or the altitude split).
fn near_plane<R: Real>(p: &V3<R>, np: &V3<R>, tri: &Triangle<R>, z: &R) -> Option<(f64, Route)> {
    let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
    let t = Triangle {
        v: [f(&tri.v[0]), f(&tri.v[1]), f(&tri.v[2])],
        n: f(&tri.n),
    };
    let (pf, npf, zf) = (f(p), f(np), z.to_f64());
    let star::Edges::Polygon {
        segs,
        inside,
        d,
        diam,
    } = star::edges(&pf, &npf, &t, &zf)
    else {
        return None;
    };
    // the graded cells where P* is outside and p is low (z ≤ d/8) or Δ is thin
    // (its least altitude below diam/16): the kernel-based star then sums signed parts that
    // are needles themselves (legs |a| ≪ |t|), and lost up to 10⁻⁶ beside needles 10⁻⁸ wide
    // with p at any height and P* at any distance short of the far field; over fat triangles
    // with p high above, the star is accurate and cheaper
    let thin = 16.0 * area2(&t.v) < diam * diam;
    if 4.0 * d >= diam {
        if thin && !inside {
            return graded::integral(&pf, &npf, &t.v, &t.n, zf).map(|v| (v, Route::Graded));
        }
        // P* beside a fat Δ at a quarter diameter or more, p low (z ≤ d/8): the graded cells
        // too (a Gauss rule on the visible polygon, which a tilted n_p may clip to a sliver far
        // smaller than d); the altitude split there lost ε|Δ|/d and more (1.06e-14 at d = 0.25,
        // z = 1.4e-8, the visible part 0.015 across), the tails cancelled by 400
        return if !inside && 8.0 * zf <= d {
            graded::integral(&pf, &npf, &t.v, &t.n, zf).map(|v| (v, Route::Graded))
        } else {
            None
        };
    }
    // P* inside a thin Δ with p above it by an eighth of its least altitude or more: the star's
    // parts are needles there too, and the cells, graded along Δ down to ~z at P*, stay few
    let thin_high = inside && thin && 8.0 * zf * diam >= area2(&t.v);
    let use_graded = (!inside && (8.0 * zf <= d || thin)) || thin_high;
    let graded = || {
        if use_graded {
            graded::integral(&pf, &npf, &t.v, &t.n, zf).map(|v| (v, Route::Graded))
        } else {
            None
        }
    };
    let Some(tail::Tails {
        value: v,
        cancel,
        cond,
    }) = tail::integral(&segs, inside, &npf, &t.n, zf)
    else {
        return graded();
    };
    // G ≥ 0 on the visible polygon, so a negative sum is a cancellation the measure missed
    if v < 0.0 {
        return graded();
    }
    // P* outside with p above it by more than its distance (d < z): at the scale of z, P* sits
    // on the polygon's boundary, the tails of the edges it is next to are O(1) each and
    // cancel, while the star loses only (d/z)² < 1 there. The tails then only where they do
    // not cancel: beside a 5.7° vertex at d = 3.6e-10, z = 7.8e-5, they cancelled by 88 and
    // lost 2.2e-14 (the hunter's seed 402 at budget 5000), the star 3.7e-16
    let limit = if !inside && d < zf {
        tail::MAX_CANCELLATION_HIGH
    } else if 8.0 * zf <= d || 16.0 * zf <= diam {
        tail::MAX_CANCELLATION
    } else {
        tail::MAX_CANCELLATION_HIGH
    };
    // beside a thin Δ (or over it, p high), and beside any Δ with p low (P* outside, z ≤ d/8),
    // the graded cells come first unless the tails do not cancel (by at most 4): beside a
    // needle the tails of its two long edges cancel by ~100 and lost up to 1.6e-13, and beside
    // a corner that the tangent plane left of a fat Δ they lost 4.5e-12 (the hunter's seed 204
    // at budget 5000). The cells' cross-sections are distances from the axis edge's line in
    // double-double, so a rotated edge costs them no ε|Δ|/d
    let first = if use_graded && (thin || !inside) {
        tail::MAX_CANCELLATION_FIRST
    } else {
        limit
    };
    // P* outside within 8z of the polygon (the graded cells' threshold), the tails' ends
    // carrying their rounding into a density far above I (their condition with the ends
    // above MAX_CONDITION_FIRST): the graded cells, a sum of positive terms, and the star
    // behind them (which loses only (d/z)² here, and has its own condition test). The hunt
    // page's seed 1 at budget 10⁵: P* 5.5e-4 from the visible part of a fat triangle at
    // z = 5.5e-4, n_p tilted 23°: the tails cancelled by 48, their condition 171 (with the
    // ends, before the terms were counted), and they lost 2.6e-13
    if !inside && d < 8.0 * zf && cond > tail::MAX_CONDITION_FIRST {
        return graded::integral(&pf, &npf, &t.v, &t.n, zf).map(|v| (v, Route::Graded));
    }
    // beside a thin Δ or with p low, the tails' condition counts every term, not |T_e| per
    // edge: issue 11's seed 41 at 10⁶, P* 4.2e-5 beside the long edge of a sliver 1.3e-6 high
    // at z = 6.5e-13, n_p within 1.2e-8 of −n_q clipping it 3.5e-5 along: the edges' tails
    // cancelled by 1.5, their halves and α, β, γ parts by 374 (the condition), 8.7e-14 lost;
    // the cells 1.2e-16
    if cancel <= first && (first == limit || cond <= tail::MAX_CONDITION_FIRST) {
        return Some((v, Route::Tail));
    }
    if let Some(g) = graded() {
        return Some(g);
    }
    if cancel <= limit {
        return Some((v, Route::Tail));
    }
    // P* outside with the tails cancelling: the graded cells before the star (P* 1e-8 outside
    // a 3.9° vertex with p 1.2e-8 above: the tails cancelled by 27, the star, whose parts
    // cancel by 6.6 only, lost 1.7e-14 in its kernels, the cells 8e-16)
    if !inside && !use_graded {
        return graded::integral(&pf, &npf, &t.v, &t.n, zf).map(|v| (v, Route::Graded));
    }
    None
}

/// The largest condition of the f64 star ([`star::integral`]: its parts' magnitudes
/// over their sum) at which it is taken without trying the graded cells: the kernels give
/// each moment to a few ε, so the star then loses at most ~10⁻¹⁴.
const STAR_MAX_COND: f64 = 16.0;

/// The graded cells of [`graded`] on the f64 values of a generic input.
fn graded_f64<R: Real>(p: &V3<R>, np: &V3<R>, tri: &Triangle<R>, z: &R) -> Option<f64> {
    let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
    let v = [f(&tri.v[0]), f(&tri.v[1]), f(&tri.v[2])];
    graded::integral(&f(p), &f(np), &v, &f(&tri.n), z.to_f64())
}

/// Twice the area of a triangle (f64).
fn area2(v: &[V3<f64>; 3]) -> f64 {
    geometry::norm(&area_vector_stable(v))
}

/// Whether the f64 [`integral`] of an unclipped triangle takes the far-field Gauss rule
/// (p at least one diameter from Δ) instead of the closed-form kernels: what a scene plan
/// reports as pairs that need no H function.
pub fn far_field_applies(p: &V3<f64>, tri: &Triangle<f64>) -> bool {
    far::ratio_if_far(p, &tri.v, &tri.n).is_some()
}

/// The integrand G(p, q) (0 where q is behind p or p behind q).
pub fn kernel_g<R: Real>(p: &V3<R>, np: &V3<R>, q: &V3<R>, nq: &V3<R>) -> R {
    let d = sub(q, p);
    let c1 = dot(&d, np);
    let c2 = -dot(&d, nq);
    if !geometry::positive(&c1) || !geometry::positive(&c2) {
        return R::zero();
    }
    let r2 = dot(&d, &d);
    c1 * c2 / (r2.clone() * r2)
}

/// A weight φ on a triangle.
#[derive(Clone, Debug)]
pub enum Phi {
    One,
    /// Values at v₀, v₁, v₂.
    Linear([f64; 3]),
    /// Values at v₀, v₁, v₂, then at the midpoints of v₀v₁, v₁v₂, v₂v₀.
    Quadratic([f64; 6]),
}

impl Phi {
    pub fn from_values(f: &[f64]) -> Result<Phi, CollocationError> {
        match f.len() {
            1 if f[0] == 1.0 => Ok(Phi::One),
            3 => Ok(Phi::Linear([f[0], f[1], f[2]])),
            6 => Ok(Phi::Quadratic([f[0], f[1], f[2], f[3], f[4], f[5]])),
            len => Err(CollocationError::BadWeights { len }),
        }
    }
    /// φ at barycentric coordinates (λ₀, λ₁, λ₂).
    pub fn at(&self, l: [f64; 3]) -> f64 {
        match self {
            Phi::One => 1.0,
            Phi::Linear(f) => f[0] * l[0] + f[1] * l[1] + f[2] * l[2],
            Phi::Quadratic(f) => {
                let mut s = 0.0;
                for k in 0..3 {
                    s += f[k] * l[k] * (2.0 * l[k] - 1.0);
                }
                s + 4.0 * (f[3] * l[0] * l[1] + f[4] * l[1] * l[2] + f[5] * l[2] * l[0])
            }
        }
    }
}

/// Barycentric coordinates of q (projected on the plane) in the triangle.
pub fn barycentric(tri: &Triangle<f64>, q: &V3<f64>) -> [f64; 3] {
    let area2 = dot(&geometry::area_vector(&tri.v), &tri.n);
    let sub_area = |i: usize| {
        let a = &tri.v[(i + 1) % 3];
        let b = &tri.v[(i + 2) % 3];
        dot(&cross(&sub(a, q), &sub(b, q)), &tri.n) / area2
    };
    [sub_area(0), sub_area(1), sub_area(2)]
}

/// Most triangles the adaptive quadrature of [`weighted`] may split Δ into (the work budget of
/// one weighted integral: about 0.9 million evaluations of G).
pub const MAX_ADAPTIVE_CELLS: usize = 4096;
/// When the budget runs out, the value is still returned if the error estimate is within this
/// factor of the tolerance (1e-10 of |∫ G| · max|f|).
pub const BUDGET_SLACK: f64 = 1e3;
/// Deepest subdivision level of that quadrature (a cell of 4⁻²⁰ of the area).
pub const MAX_ADAPTIVE_DEPTH: u32 = 20;

/// ∫_Δ G φ dS in f64: the constant part analytically, the rest by adaptive Gauss (see the
/// module docs), to 1e-13 of |∫ G| · max|f| on a budget of [`MAX_ADAPTIVE_CELLS`] cells and
/// [`MAX_ADAPTIVE_DEPTH`] levels ([`CollocationError::Budget`] when it runs out).
pub fn weighted(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    phi: &Phi,
) -> Result<f64, CollocationError> {
    let base = integral(p, np, tri)?;
    let z = height(p, tri);
    if matches!(phi, Phi::One) || z <= 0.0 {
        return Ok(base);
    }
    let fmax = match phi {
        Phi::One => 1.0,
        Phi::Linear(f) => f.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        Phi::Quadratic(f) => f.iter().fold(0.0f64, |m, v| m.max(v.abs())),
    };
    if fmax == 0.0 {
        return Ok(0.0);
    }
    let npu = unit(np).ok_or(CollocationError::BadNormal)?;
    let foot = sub(p, &scale(&tri.n, &z));
    let phi0 = phi.at(barycentric(tri, &foot));
    let poly = clip_front(p, &npu, &tri.v);
    let f = |q: &V3<f64>| (phi.at(barycentric(tri, q)) - phi0) * kernel_g(p, &npu, q, &tri.n);
    let tol = 1e-13 * (base.abs() * fmax).max(1e-300);
    let rest = adaptive_cells(&f, geometry::polygon::fan(&poly).collect(), tol)?;
    Ok(phi0 * base + rest)
}

/// One cell of [`adaptive_cells`]: its triangle, the order-12 value and |order 12 − order 8|.
struct Cell {
    t: [V3<f64>; 3],
    value: f64,
    err: f64,
    depth: u32,
}

impl PartialEq for Cell {
    fn eq(&self, o: &Self) -> bool {
        self.err.total_cmp(&o.err).is_eq()
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.err.total_cmp(&o.err)
    }
}

/// Globally adaptive collapsed Gauss quadrature over triangles: the cell with the largest
/// |order 12 − order 8| is quartered until the sum of those differences is ≤ `tol`; the
/// budget ([`MAX_ADAPTIVE_CELLS`], [`MAX_ADAPTIVE_DEPTH`]) bounds the work.
fn adaptive_cells<F: Fn(&V3<f64>) -> f64>(
    f: &F,
    start: Vec<[V3<f64>; 3]>,
    tol: f64,
) -> Result<f64, CollocationError> {
    let cell = |t: [V3<f64>; 3], depth: u32| {
        let coarse = gauss_tri(f, &t, 8);
        let value = gauss_tri(f, &t, 12);
        let err = (value - coarse).abs();
        Cell {
            t,
            value,
            err: if err.is_nan() { f64::INFINITY } else { err },
            depth,
        }
    };
    let mut heap: std::collections::BinaryHeap<Cell> =
        start.into_iter().map(|t| cell(t, 0)).collect();
    let mut cells = heap.len();
    let exact_err = |heap: &std::collections::BinaryHeap<Cell>| heap.iter().map(|c| c.err).sum();
    let mut err: f64 = exact_err(&heap);
    loop {
        if err <= tol {
            // the running sum claims convergence: confirm it with the exact sum
            err = exact_err(&heap);
            if err <= tol {
                // a fixed order of summation (the heap's), the same on every run
                return Ok(heap.iter().map(|c| c.value).sum());
            }
        }
        let worst = heap.pop().expect("at least one cell");
        if worst.depth >= MAX_ADAPTIVE_DEPTH || cells + 3 > MAX_ADAPTIVE_CELLS {
            heap.push(worst);
            let err = exact_err(&heap);
            // out of budget: |order 12 − order 8| bounds the error of the order-8 values, far
            // above that of the order-12 sum returned; within BUDGET_SLACK of the tolerance
            // (1e-10 of |∫ G| · max|f|) the value is still given, beyond it an error
            if err <= BUDGET_SLACK * tol {
                return Ok(heap.iter().map(|c| c.value).sum());
            }
            return Err(CollocationError::Budget {
                cells,
                error: err,
                tol,
            });
        }
        let t = worst.t;
        let m01 = scale(&add(&t[0], &t[1]), &0.5);
        let m12 = scale(&add(&t[1], &t[2]), &0.5);
        let m20 = scale(&add(&t[2], &t[0]), &0.5);
        for k in [
            [t[0], m01, m20],
            [m01, t[1], m12],
            [m20, m12, t[2]],
            [m01, m12, m20],
        ] {
            let c = cell(k, worst.depth + 1);
            err += c.err;
            heap.push(c);
        }
        err -= worst.err;
        cells += 3;
    }
}

fn gauss_tri<F: Fn(&V3<f64>) -> f64>(f: &F, t: &[V3<f64>; 3], order: usize) -> f64 {
    let frame_o = &t[0];
    let e1 = sub(&t[1], frame_o);
    let e2 = sub(&t[2], frame_o);
    let loc = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)];
    let area2 = geometry::norm(&cross(&e1, &e2));
    let mut s = 0.0;
    crate::quadrature::gauss::triangle_nodes(&loc, order, |u, v, w| {
        let q = add(frame_o, &add(&scale(&e1, u), &scale(&e2, v)));
        s += w * f(&q);
    });
    s * area2
}

//! Exact view factors between two planar convex polygons.
//!
//! ```text
//! F_AB = (1/A_A) ∫_A ∫_B cos θ_a cos θ_b / (π r²) dB dA,   A_A F_AB = A_B F_BA,
//! ```
//!
//! evaluated as the contour double integral of Stokes' theorem, one closed form per edge
//! pair ([`edges`]; Narayanaswamy 2015, Schröder & Hanrahan 1993). It is the collocation
//! integral of the paper's eq. (84) integrated over the emitter: π F_AB = (1/A_A) ∫_A I(p, n_A, B) dA_p
//! (`tests/viewfactor.rs` checks exactly that, by quadrature of radcol's collocation integral).
//!
//! - **Input**: each polygon's vertices in order; its normal is the right-hand one of that
//!   order. Polygons must be planar (every vertex within 1e-9 of the diameter of the mean
//!   plane) and convex, with non-zero area ([`ViewFactorError`] otherwise).
//! - **Clipping**, as the collocation integral clips: the integrand is cos θ_a cos θ_b clipped
//!   at zero, so only the part of A in front of B's plane and the part of B in front of A's
//!   plane count, and those are the polygons the contour sum runs over (a product domain:
//!   the condition on a point of A does not depend on the point of B). Vertices on the other
//!   plane are kept; a pair with nothing in front gives 0.
//! - **Routes** (f64, [`view_factors`]): the contour sum by [`contour`]: Gauss–Legendre along
//!   the edges of one polygon with the inner edge integral in closed form, one logarithm per
//!   inner vertex and one angle per inner edge at each node, eight nodes at a time (two AVX2
//!   registers); the order follows the Bernstein ellipse of the edge's ends and the other
//!   polygon.
//!   Edge pairs too close for order ≤ [`contour::MAX_ORDER`] (touching, sharing a vertex or an
//!   edge, coplanar neighbours) take the exact closed form of [`edges`] with its own limits
//!   (parallel, collinear, shared vertex). Every term is added up in absolute value into an
//!   error scale; where ε·scale exceeds [`F64_TOLERANCE`] of the result (polygons far apart
//!   relative to their size: the contour sum adds terms of size L² ln r to get
//!   A_A F_AB ~ L⁴/r², so it loses about (r/L)² ε; or seen nearly edge-on), the pair is
//!   integrated by [`far`] (Lambert's point-to-polygon formula over a Gauss rule on one
//!   polygon, its order from the true distance between the two; [`far::route`]: the plain
//!   kernel on either side, then a kernel that splits each term along the other polygon's
//!   normal, for polygons seen nearly edge-on) when they are far enough
//!   apart for it and its own error estimate is below [`F64_TOLERANCE`], else recomputed by
//!   the closed form in MPFR at as many bits as the error scale asks for.
//!   Where [`contour::predicted_estimate`] (the contour sum's estimate foretold from the
//!   geometry) is already [`contour::SKIP_FACTOR`] times the tolerance, the far route is
//!   tried first and the contour sum only if it fails (the contour sum's cancellation follows
//!   the polygons' shape and orientation, see [`contour`]). [`ViewFactors::route`]
//!   says which route gave the value, [`ViewFactors::bits`]
//!   whether MPFR ran, [`ViewFactors::estimate`] the route's own error estimate.
//!   `tests/viewfactor.rs` and `tests/viewfactor_routes.rs` measure the result against the
//!   closed form at 300 bits on random triangles and quadrilaterals in random orientations
//!   (the latter also each f64 route's error against its estimate, and against the
//!   collocation integral over the emitter).
//! - **Precision** ([`exchange`], [`view_factors_at`]): the closed form for every edge pair at
//!   the precision of the `Real` type (MPFR at the thread's precision), no fallback.

pub mod clausen;
pub mod contour;
pub mod dd;
pub mod edges;
pub mod far;
pub mod lanes;
pub mod matrix;

use crate::geometry::polygon::split;
use crate::geometry::{V3, cross, dot, lift, norm, sub};
use crate::precision::{Precision, Real};
use std::borrow::Cow;
use std::fmt;

/// Bound on the relative error of an f64 result (ε·Σ|term| / |result|) above which the pair is
/// recomputed with MPFR. The bound is pessimistic: on 4000 random triangle pairs the measured
/// f64 error of the contour sum was 0.03 of it at the median and at most 0.32 (see
/// [`contour`]).
pub const F64_TOLERANCE: f64 = 1e-13;

/// Why a pair of polygons has no view factor.
#[derive(Clone, Debug, PartialEq)]
pub enum ViewFactorError {
    /// Fewer than three vertices.
    TooFewVertices { which: char, n: usize },
    /// A coordinate is NaN or infinite.
    NonFinite { which: char },
    /// Zero area (collinear or coincident vertices).
    Degenerate { which: char },
    /// A vertex off the polygon's plane by more than the tolerance (relative to the diameter).
    NotPlanar { which: char, off: f64 },
    /// The vertices do not turn one way (or repeat).
    NotConvex { which: char },
}

impl fmt::Display for ViewFactorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ViewFactorError::TooFewVertices { which, n } => {
                write!(
                    f,
                    "polygon {which} has {n} vertices; a polygon needs at least 3"
                )
            }
            ViewFactorError::NonFinite { which } => {
                write!(
                    f,
                    "polygon {which} has a coordinate that is not a finite number"
                )
            }
            ViewFactorError::Degenerate { which } => {
                write!(f, "polygon {which} has zero area (collinear vertices)")
            }
            ViewFactorError::NotPlanar { which, off } => write!(
                f,
                "polygon {which} is not planar: a vertex is {off:.3e} (relative to its diameter) off its plane"
            ),
            ViewFactorError::NotConvex { which } => write!(
                f,
                "polygon {which} is not convex (vertices must be in order around a convex polygon, none repeated)"
            ),
        }
    }
}

impl std::error::Error for ViewFactorError {}

/// F_AB, F_BA and how they were computed.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewFactors {
    pub f_ab: f64,
    pub f_ba: f64,
    /// A_A F_AB (= A_B F_BA).
    pub exchange: f64,
    pub area_a: f64,
    pub area_b: f64,
    /// 53 when f64 sufficed, else the MPFR precision used.
    pub bits: u32,
    /// Which route gave the value.
    pub route: Route,
    /// The route's own estimate of the relative error of `exchange` (f64 routes: the bound
    /// each route's docs derive; MPFR: the final rounding to f64, ε).
    pub estimate: f64,
}

/// The route of an f64 view factor ([`view_factors`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    /// The f64 contour sum of [`contour`] (nothing in front: 0).
    Contour,
    /// The emitter integral of Lambert's formula of [`far`].
    Far,
    /// The closed form in MPFR.
    Mpfr,
}

/// A validated polygon: vertices, unit normal, area.
#[derive(Clone, Debug)]
pub struct Polygon<R> {
    pub v: Vec<V3<R>>,
    pub n: V3<R>,
    pub area: R,
}

/// Twice the area vector Σ (vₖ − v₀) × (vₖ₊₁ − v₀).
fn area_vector<R: Real>(v: &[V3<R>]) -> V3<R> {
    let mut a = [R::zero(), R::zero(), R::zero()];
    for k in 1..v.len() - 1 {
        let c = cross(&sub(&v[k], &v[0]), &sub(&v[k + 1], &v[0]));
        for i in 0..3 {
            a[i] += &c[i];
        }
    }
    a
}

/// Check planarity and convexity in f64: the unit normal and |area vector| (twice the area).
fn check(v: &[[f64; 3]], which: char) -> Result<(V3<f64>, f64), ViewFactorError> {
    if v.len() < 3 {
        return Err(ViewFactorError::TooFewVertices { which, n: v.len() });
    }
    if v.iter().flatten().any(|x| !x.is_finite()) {
        return Err(ViewFactorError::NonFinite { which });
    }
    let av = area_vector(v);
    let an = norm(&av);
    let mut diam2: f64 = 0.0;
    for (i, a) in v.iter().enumerate() {
        for b in &v[i + 1..] {
            let d = sub(a, b);
            diam2 = diam2.max(dot(&d, &d));
        }
    }
    if !an.is_finite() || an <= 1e-14 * diam2 {
        return Err(ViewFactorError::Degenerate { which });
    }
    let diam = diam2.sqrt();
    let n = [av[0] / an, av[1] / an, av[2] / an];
    let k = v.len();
    let mut off: f64 = 0.0;
    for p in v {
        off = off.max(dot(&sub(p, &v[0]), &n).abs());
    }
    if off > 1e-9 * diam {
        return Err(ViewFactorError::NotPlanar {
            which,
            off: off / diam,
        });
    }
    // plain products: the test's tolerance 1e-12·diam² is far above their rounding
    let turn_z = |e1: &V3<f64>, e2: &V3<f64>| {
        (e1[1] * e2[2] - e1[2] * e2[1]) * n[0]
            + (e1[2] * e2[0] - e1[0] * e2[2]) * n[1]
            + (e1[0] * e2[1] - e1[1] * e2[0]) * n[2]
    };
    for i in 0..k {
        let (a, b, c) = (&v[i], &v[(i + 1) % k], &v[(i + 2) % k]);
        let (e1, e2) = (sub(b, a), sub(c, b));
        if turn_z(&e1, &e2) < -1e-12 * diam2 || dot(&e1, &e1) == 0.0 {
            return Err(ViewFactorError::NotConvex { which });
        }
    }
    // winding number 1: the turning angles add up to 2π (a star would give 4π, …); with
    // every turn in (0, π) the total is below kπ, so only k ≥ 5 can wind twice
    if k >= 5 {
        let mut turn = 0.0;
        for i in 0..k {
            let (a, b, c) = (&v[i], &v[(i + 1) % k], &v[(i + 2) % k]);
            let e1 = sub(b, a);
            let e2 = sub(c, b);
            turn += turn_z(&e1, &e2).atan2(dot(&e1, &e2));
        }
        if (turn - 2.0 * std::f64::consts::PI).abs() > 1e-6 {
            return Err(ViewFactorError::NotConvex { which });
        }
    }
    Ok((n, an))
}

/// Check planarity and convexity (f64 geometry) and build the polygon at precision R.
pub fn polygon<R: Real>(v: &[[f64; 3]], which: char) -> Result<Polygon<R>, ViewFactorError> {
    let (n, an) = check(v, which)?;
    let vr: Vec<V3<R>> = v.iter().map(lift).collect();
    if R::FIXED {
        // f64: the area vector above is already at the working precision
        return Ok(Polygon {
            v: vr,
            n: lift(&n),
            area: R::from_f64(0.5 * an),
        });
    }
    let avr = area_vector(&vr);
    let anr = norm(&avr);
    let nr = [
        avr[0].clone() / &anr,
        avr[1].clone() / &anr,
        avr[2].clone() / &anr,
    ];
    Ok(Polygon {
        v: vr,
        n: nr,
        area: anr.ldexp(-1),
    })
}

/// The part of `poly` with ⟨q − o, n⟩ ≥ 0, cut by radcol's one clipper
/// ([`crate::geometry::polygon::split`]) with a band of 64 ε times the polygon's reach from o:
/// vertices within it count as on the plane (kept), so a polygon wholly behind or in the
/// plane (two coincident polygons) has nothing in front. Borrowed when nothing is cut.
pub fn clip_front<'a, R: Real>(poly: &'a [V3<R>], o: &V3<R>, n: &V3<R>) -> Clipped<'a, R> {
    let mut g: [R; 8] = std::array::from_fn(|_| R::zero());
    let mut heap = Vec::new();
    let g: &mut [R] = if poly.len() <= 8 {
        &mut g[..poly.len()]
    } else {
        heap.resize(poly.len(), R::zero());
        &mut heap
    };
    let mut reach2 = R::zero();
    for (gi, q) in g.iter_mut().zip(poly) {
        let d = sub(q, o);
        *gi = dot(&d, n);
        reach2 = reach2.max(dot(&d, &d));
    }
    let tol = reach2.sqrt() * R::epsilon() * R::from_f64(64.0);
    let neg_tol = -tol.clone();
    if g.iter().all(|x| *x >= neg_tol) && g.iter().any(|x| *x > tol) {
        return Cow::Borrowed(poly);
    }
    Cow::Owned(split(poly, g, &tol).1)
}

/// A clipped polygon: the input itself when nothing was cut.
pub type Clipped<'a, R> = Cow<'a, [V3<R>]>;

/// The part of A in front of B's plane and the part of B in front of A's.
pub fn clipped<'a, R: Real>(
    a: &'a Polygon<R>,
    b: &'a Polygon<R>,
) -> (Clipped<'a, R>, Clipped<'a, R>) {
    (
        clip_front(&a.v, &b.v[0], &b.n),
        clip_front(&b.v, &a.v[0], &a.n),
    )
}

/// The f64 value of a vector when R is f64.
fn as_f64<R: Real>(p: &V3<R>) -> Option<&V3<f64>> {
    let any: &dyn std::any::Any = p;
    any.downcast_ref::<V3<f64>>()
}

/// The f64 polygon when R is f64.
fn as_f64_slice<R: Real>(p: &[V3<R>]) -> Option<&[V3<f64>]> {
    if std::any::TypeId::of::<R>() == std::any::TypeId::of::<f64>() {
        // SAFETY: R is f64 (same type id), so the slice's elements are [f64; 3]
        Some(unsafe { std::slice::from_raw_parts(p.as_ptr().cast::<V3<f64>>(), p.len()) })
    } else {
        None
    }
}

/// A_A F_AB at the precision of R, and the error scale (Σ |term| / 4π): in f64 by
/// [`contour`] (Gauss along edges where they are apart, the closed form where they touch),
/// at any other precision by the closed form of [`edges`] for every edge pair.
pub fn exchange<R: Real>(a: &Polygon<R>, b: &Polygon<R>) -> (R, f64) {
    let (ca, cb) = clipped(a, b);
    if ca.is_empty() || cb.is_empty() {
        return (R::zero(), 0.0);
    }
    let four_pi = R::pi().ldexp(2);
    if let (Some(fa), Some(fb), Some(na), Some(nb)) = (
        as_f64_slice(&ca),
        as_f64_slice(&cb),
        as_f64(&a.n),
        as_f64(&b.n),
    ) {
        let (v, sc) = exchange_clipped_f64(fa, na, fb, nb);
        return (R::from_f64(v), sc);
    }
    let mut sum = R::zero();
    let mut scale = 0.0;
    for i in 0..ca.len() {
        let (a0, a1) = (&ca[i], &ca[(i + 1) % ca.len()]);
        for j in 0..cb.len() {
            let (b0, b1) = (&cb[j], &cb[(j + 1) % cb.len()]);
            let e = edges::edge_pair(a0, a1, b0, b1);
            sum += e.value;
            scale += e.scale;
        }
    }
    // with the contours counter-clockwise about normals that face each other,
    // ∮∮ ln r² da·db = 4π A_A F_AB
    (sum / &four_pi, scale / (4.0 * std::f64::consts::PI))
}

/// A_A F_AB and the error scale in f64 for polygons already clipped (by [`contour`]).
fn exchange_clipped_f64(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> (f64, f64) {
    let four_pi = 4.0 * std::f64::consts::PI;
    let (v, sc) = contour::exchange4pi(a, na, b, nb);
    (v / four_pi, sc / four_pi)
}

/// F_AB and F_BA at the thread's precision of R (no fallback): (A_A F_AB, A_A, A_B).
pub fn view_factors_at<R: Real>(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
) -> Result<(R, R, R), ViewFactorError> {
    let pa = polygon::<R>(a, 'a')?;
    let pb = polygon::<R>(b, 'b')?;
    let (x, _) = exchange(&pa, &pb);
    Ok((x, pa.area, pb.area))
}

/// F_AB and F_BA in f64, recomputed with MPFR where the f64 error scale says f64 cannot
/// deliver [`F64_TOLERANCE`] (see the module docs).
pub fn view_factors(a: &[[f64; 3]], b: &[[f64; 3]]) -> Result<ViewFactors, ViewFactorError> {
    // f64 needs no polygon of its own: the input is the f64 geometry
    let (na, twice_a) = check(a, 'a')?;
    let (nb, twice_b) = check(b, 'b')?;
    let (area_a, area_b) = (0.5 * twice_a, 0.5 * twice_b);
    let ca = clip_front(a, &b[0], &nb);
    let cb = clip_front(b, &a[0], &na);
    let empty = ca.is_empty() || cb.is_empty();
    // where the contour sum would fail its gate by the geometry's prediction, the far route
    // is tried first (a wrong prediction costs time, never accuracy)
    let skip_contour = !empty
        && contour::predicted_estimate(&ca, &na, &cb, &nb) >= contour::SKIP_FACTOR * F64_TOLERANCE;
    let far_route = || {
        if empty {
            return None;
        }
        far::route(&ca, &na, &cb, &nb)
    };
    let early_far = if skip_contour { far_route() } else { None };
    let (x, scale) = if empty || early_far.is_some() {
        (0.0, 0.0)
    } else {
        exchange_clipped_f64(&ca, &na, &cb, &nb)
    };
    let est = f64::EPSILON * scale;
    let (x, bits, route, err) = if let Some((xf, ef)) = early_far {
        (xf, 53, Route::Far, ef)
    } else if est <= F64_TOLERANCE * x.abs() || (x == 0.0 && scale == 0.0) {
        (x, 53, Route::Contour, est)
    } else if let Some((xf, ef)) = (!skip_contour).then(far_route).flatten() {
        (xf, 53, Route::Far, ef)
    } else {
        // bits so that 2^(1−bits)·scale ≤ 1e-17·|x| (|x| from f64, or a tiny fraction of
        // the scale when f64 lost everything), plus a margin
        let want = 1e-17 * x.abs().max(est * 1e-30);
        let need = 1.0 + (scale / want).log2();
        // a non-finite scale (f64 overflowed): a precision far beyond any finite need
        let bits = if need.is_finite() {
            (need.ceil() + 16.0).clamp(113.0, 4096.0) as u32
        } else {
            1024
        };
        let _g = Precision::set(bits);
        let pa = polygon::<rug::Float>(a, 'a')?;
        let pb = polygon::<rug::Float>(b, 'b')?;
        let (xm, _) = exchange(&pa, &pb);
        let xm = xm.to_f64();
        (xm, bits, Route::Mpfr, f64::EPSILON * xm.abs())
    };
    let x = x.max(0.0);
    Ok(ViewFactors {
        f_ab: x / area_a,
        f_ba: x / area_b,
        exchange: x,
        area_a,
        area_b,
        bits,
        route,
        estimate: if x > 0.0 { err / x } else { 0.0 },
    })
}

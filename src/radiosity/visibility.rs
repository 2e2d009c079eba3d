//! Exact visibility V(p, q) of eq. (1) for planar convex occluders, and the collocation
//! integral (84) over the visible part of a triangle.
//!
//! For a node p and a triangle Δ, the part of Δ seen from p is Δ minus the shadows of the
//! occluders: each occluder is clipped to the open slab between p and Δ's plane and its cone
//! from p is cut out of the current convex pieces ([`shadow`]). The visible pieces are
//! convex polygons in Δ's plane; ∫_{Δ} V G dS is the sum of the analytic
//! [`collocation::integral`] over their fans, so visibility adds no quadrature error.
//!
//! Cheap rejects come first (`reject`): bounding boxes, the occluder's plane separating
//! p from Δ, Δ's side planes through p, and the slab test, so that a scene with no possible
//! occluder costs a few dot products per occluder on top of the plain integral. All decisions
//! use a relative tolerance ([`shadow::REL_TOL`] = 1e-12): pieces of relative area ≤ 1e-12
//! (round-off slivers) are dropped, vertices within it of a cut line lie on the line (an
//! occluder sharing an edge with Δ casts a shadow that starts exactly at that edge), and
//! occluders whose plane contains p or coincides with Δ's cast no shadow.

pub mod occluder;
pub use crate::geometry::polygon;
pub mod shadow;

pub use occluder::{Occluder, OccluderError};
pub use polygon::Poly;

use crate::collocation::{self, CollocationError, Triangle};
use crate::geometry::{V3, cross, dot, sub, unit};
use shadow::{REL_TOL, Target};

/// What p sees of a triangle.
#[derive(Clone, Debug, PartialEq)]
pub enum Visibility {
    /// Nothing blocks any point of the triangle (up to a null set).
    Full,
    /// Every point is blocked.
    Hidden,
    /// The visible convex pieces, in the triangle's plane.
    Partial(Vec<Poly>),
}

/// The class of a [`Visibility`] without its pieces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VisClass {
    Full,
    Hidden,
    Partial,
}

impl Visibility {
    pub fn class(&self) -> VisClass {
        match self {
            Visibility::Full => VisClass::Full,
            Visibility::Hidden => VisClass::Hidden,
            Visibility::Partial(_) => VisClass::Partial,
        }
    }
}

/// A polygon in Δ's plane cut into what p sees and what the occluders hide (disjoint convex
/// pieces; their union is the polygon up to dropped slivers).
#[derive(Clone, Debug, Default)]
pub struct Split {
    pub visible: Vec<Poly>,
    pub hidden: Vec<Poly>,
}

impl Split {
    fn classify(self) -> Visibility {
        if self.hidden.is_empty() {
            Visibility::Full
        } else if self.visible.is_empty() {
            Visibility::Hidden
        } else {
            Visibility::Partial(self.visible)
        }
    }
}

/// The visible part of Δ from p (no tangent-plane clipping: all of Δ). p behind or in Δ's
/// plane sees nothing through the empty slab: [`Visibility::Full`].
pub fn visible_part(p: &V3<f64>, tri: &Triangle<f64>, occluders: &[Occluder]) -> Visibility {
    split_polygon(p, tri, tri.v.to_vec(), occluders).classify()
}

/// [`visible_part`] restricted to the part of Δ in front of p's tangent plane, the only part
/// the integral sees; the classification is of that part (empty → Full).
pub fn visible_front(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    occluders: &[Occluder],
) -> Visibility {
    split_front(p, np, tri, occluders).classify()
}

/// The front part of Δ (see [`visible_front`]) split into visible and hidden pieces.
pub fn split_front(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    occluders: &[Occluder],
) -> Split {
    let Some(npu) = unit(np) else {
        return Split::default();
    };
    let front = collocation::clip_front(p, &npu, &tri.v);
    if front.is_empty() {
        return Split::default();
    }
    split_polygon(p, tri, front, occluders)
}

/// Split a convex polygon `base` of Δ's plane by the shadows of the occluders from p.
pub fn split_polygon(
    p: &V3<f64>,
    tri: &Triangle<f64>,
    base: Poly,
    occluders: &[Occluder],
) -> Split {
    let hp = dot(&sub(p, &tri.v[0]), &tri.n);
    let mut split = Split {
        visible: vec![base],
        hidden: Vec::new(),
    };
    if hp.is_nan() || hp <= 0.0 || p.iter().any(|c| !c.is_finite()) {
        return split; // the slab is empty
    }
    let t = Target {
        p: *p,
        origin: tri.v[0],
        n: tri.n,
        hp,
    };
    let min_area = REL_TOL * tri.area();
    let mut bbox = (*p, *p);
    for v in &split.visible[0] {
        for (k, c) in v.iter().enumerate() {
            bbox.0[k] = bbox.0[k].min(*c);
            bbox.1[k] = bbox.1[k].max(*c);
        }
    }
    for occ in occluders {
        if split.visible.is_empty() {
            break;
        }
        if reject(&t, &bbox, &split.visible, occ) {
            continue;
        }
        if let Some(sh) = shadow::cast(&t, occ) {
            let pieces = std::mem::take(&mut split.visible);
            split.visible = shadow::subtract(pieces, p, &sh, min_area, &mut split.hidden);
        }
    }
    split
}

/// Conservative: true only when `occ` certainly casts no shadow on the pieces from p (box
/// test, occluder outside the slab, occluder plane separating p from the pieces, a side plane of the pyramid from p over
/// the pieces' hull separating it from the occluder).
fn reject(t: &Target, bbox: &(V3<f64>, V3<f64>), pieces: &[Poly], occ: &Occluder) -> bool {
    let pts = || pieces.iter().flatten().chain(std::iter::once(&t.p));
    // bounding boxes (the box of p and the base polygon stays valid as pieces shrink)
    if (0..3).any(|k| occ.hi[k] < bbox.0[k] || occ.lo[k] > bbox.1[k]) {
        return true;
    }
    // the slab 0 < h < h(p)
    if !shadow::meets_slab(t, occ) {
        return true;
    }
    // the occluder's plane: p and all pieces on one closed side
    let tol = REL_TOL * occ.diam;
    let (mut below, mut above) = (false, false);
    for v in pts() {
        let d = occ.height(v);
        below |= d < -tol;
        above |= d > tol;
    }
    if !(below && above) {
        return true;
    }
    // side planes through p and each edge of a single piece (the common case: one piece)
    if let [poly] = pieces {
        let n = poly.len();
        let c = crate::geometry::scale(
            &poly
                .iter()
                .fold([0.0; 3], |s, v| crate::geometry::add(&s, v)),
            &(1.0 / n as f64),
        );
        let inner = sub(&c, &t.p);
        for i in 0..n {
            let a = sub(&poly[i], &t.p);
            let e = sub(&poly[(i + 1) % n], &poly[i]);
            let mut m = cross(&a, &e);
            if dot(&m, &inner) < 0.0 {
                m = [-m[0], -m[1], -m[2]];
            }
            let (s, sc) = polygon::affine_values(&occ.vertices, &m, &t.p);
            if s.iter().all(|&x| x < -REL_TOL * sc) {
                return true;
            }
        }
    }
    false
}

/// Σ over the fans of the pieces of the analytic collocation integral (pieces in Δ's plane).
pub fn pieces_integral(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    pieces: &[Poly],
) -> Result<f64, CollocationError> {
    let mut sum = 0.0;
    for poly in pieces {
        for v in polygon::fan(poly) {
            match Triangle::with_normal(v, &tri.n) {
                Ok(sub_tri) => sum += collocation::integral(p, np, &sub_tri)?,
                Err(CollocationError::DegenerateTriangle) => {} // a null set
                Err(e) => return Err(e),
            }
        }
    }
    Ok(sum)
}

/// ∫_Δ V(p,q) G(p,q) dS_q and what p sees of (the front part of) Δ. Full → exactly
/// [`collocation::integral`]; Hidden → 0; Partial → the sum over the visible pieces.
pub fn visible_integral(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    occluders: &[Occluder],
) -> Result<(f64, VisClass), CollocationError> {
    if p.iter().chain(np.iter()).any(|c| !c.is_finite()) {
        return Err(CollocationError::NonFinite);
    }
    if unit(np).is_none() {
        return Err(CollocationError::BadNormal);
    }
    match visible_front(p, np, tri, occluders) {
        Visibility::Full => Ok((collocation::integral(p, np, tri)?, VisClass::Full)),
        Visibility::Hidden => Ok((0.0, VisClass::Hidden)),
        Visibility::Partial(pieces) => {
            Ok((pieces_integral(p, np, tri, &pieces)?, VisClass::Partial))
        }
    }
}

/// V(p, q) by a ray test: false when the open segment pq crosses the closed polygon of an
/// occluder (an occluder containing p or q in its plane does not block: endpoints and grazing
/// segments are a null set).
pub fn segment_visible(p: &V3<f64>, q: &V3<f64>, occluders: &[Occluder]) -> bool {
    'occ: for occ in occluders {
        for k in 0..3 {
            if occ.hi[k] < p[k].min(q[k]) || occ.lo[k] > p[k].max(q[k]) {
                continue 'occ;
            }
        }
        let dp = occ.height(p);
        let dq = occ.height(q);
        if !((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0)) {
            continue;
        }
        let t = dp / (dp - dq);
        let d = sub(q, p);
        let x = [p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]];
        if occ.contains(&x) {
            return false;
        }
    }
    true
}

/// Conservative test for a scene plan: false only when `occ` cannot block any segment from a
/// point of the convex region `a` (a single node, or a source element; normal `na`) to a
/// point of the convex region `b` (normal `nb`) that carries G > 0. It rejects by bounding
/// boxes, by the occluder lying on or behind the plane of `a` or of `b` (segments with G > 0
/// run in front of both), and by the occluder's plane having all of a ∪ b on one closed side.
pub fn may_occlude(
    a: &[V3<f64>],
    na: &V3<f64>,
    b: &[V3<f64>],
    nb: &V3<f64>,
    occ: &Occluder,
) -> bool {
    let pts = || a.iter().chain(b.iter());
    for k in 0..3 {
        let (lo, hi) = pts().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v[k]), h.max(v[k]))
        });
        if occ.hi[k] < lo || occ.lo[k] > hi {
            return false;
        }
    }
    let behind = |region: &[V3<f64>], n: &V3<f64>| {
        let Some(n) = unit(n) else { return false };
        let Some(o) = region.first() else {
            return false;
        };
        // the plane of the region: occluder wholly at height ≤ 0 (relative tolerance)
        let tol = REL_TOL * occ.diam;
        occ.vertices.iter().all(|v| dot(&sub(v, o), &n) <= tol)
    };
    if behind(a, na) || behind(b, nb) {
        return false;
    }
    let tol = REL_TOL * occ.diam;
    let (mut below, mut above) = (false, false);
    for v in pts() {
        let d = occ.height(v);
        below |= d < -tol;
        above |= d > tol;
    }
    below && above
}

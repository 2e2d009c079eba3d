//! Occluders: the convex planar polygons of a scene (its surfaces or mesh elements) that can
//! block a segment pq and so make V(p, q) = 0 in eq. (1) of the paper. Built only through
//! [`Occluder::new`] (and helpers), which validates the polygon and caches its bounding box.

use super::polygon::{self, Poly};
use crate::collocation::Triangle;
use crate::geometry::{V3, add, cross, dot, norm, scale, sub, unit};
use crate::radiosity::Rect;
use std::fmt;

/// Relative tolerance of the planarity / normal / convexity checks (relative to the diameter).
const SHAPE_TOL: f64 = 1e-9;

/// Why a polygon is not a valid occluder.
#[derive(Clone, Debug, PartialEq)]
pub enum OccluderError {
    /// Fewer than 3 vertices.
    TooFewVertices { n: usize },
    /// A coordinate of a vertex or of the normal is NaN or infinite.
    NonFinite,
    /// The vertices are collinear or coincident (zero area).
    Degenerate,
    /// A vertex lies off the polygon's plane by `deviation` (× diameter).
    NonPlanar { deviation: f64 },
    /// The vertices (in the given order) do not bound a convex polygon.
    NotConvex,
    /// The normal is zero or not perpendicular to the polygon (|cos| to the plane's normal).
    BadNormal { cos: f64 },
}

impl fmt::Display for OccluderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OccluderError::TooFewVertices { n } => {
                write!(f, "an occluder needs at least 3 vertices, got {n}")
            }
            OccluderError::NonFinite => write!(f, "an occluder coordinate is not a finite number"),
            OccluderError::Degenerate => {
                write!(
                    f,
                    "the occluder has zero area (collinear or repeated vertices)"
                )
            }
            OccluderError::NonPlanar { deviation } => write!(
                f,
                "the occluder is not planar: a vertex is {deviation:e} diameters off its plane"
            ),
            OccluderError::NotConvex => {
                write!(
                    f,
                    "the occluder's vertices do not bound a convex polygon in order"
                )
            }
            OccluderError::BadNormal { cos } => write!(
                f,
                "the occluder's normal is zero or not perpendicular to it (|cos| to the plane normal = {cos})"
            ),
        }
    }
}

impl std::error::Error for OccluderError {}

/// A convex planar polygon that blocks light. `vertices` are stored counter-clockwise about
/// `normal` (reversed by the constructor if given the other way); `normal` is a unit vector.
/// Which side the normal points to does not matter for blocking.
#[derive(Clone, Debug)]
pub struct Occluder {
    pub vertices: Vec<V3<f64>>,
    pub normal: V3<f64>,
    pub(super) lo: V3<f64>,
    pub(super) hi: V3<f64>,
    pub(super) diam: f64,
    pub(super) area: f64,
}

impl Occluder {
    /// Validate a convex planar polygon (finite, ≥ 3 vertices, non-zero area, planar, convex,
    /// `normal` perpendicular to it, all to a relative tolerance of 1e-9).
    pub fn new(vertices: Vec<V3<f64>>, normal: V3<f64>) -> Result<Self, OccluderError> {
        let n = vertices.len();
        if n < 3 {
            return Err(OccluderError::TooFewVertices { n });
        }
        if vertices
            .iter()
            .flatten()
            .chain(normal.iter())
            .any(|c| !c.is_finite())
        {
            return Err(OccluderError::NonFinite);
        }
        let diam = polygon::diameter(&vertices);
        let av = polygon::area_vector(&vertices);
        let avn = norm(&av);
        if diam.is_nan() || diam <= 0.0 || avn.is_nan() || avn <= 1e-12 * diam * diam {
            return Err(OccluderError::Degenerate);
        }
        let plane_n = scale(&av, &(1.0 / avn));
        let c = scale(
            &vertices.iter().fold([0.0; 3], |s, v| add(&s, v)),
            &(1.0 / n as f64),
        );
        let deviation = vertices
            .iter()
            .map(|v| dot(&sub(v, &c), &plane_n).abs() / diam)
            .fold(0.0, f64::max);
        if deviation > SHAPE_TOL {
            return Err(OccluderError::NonPlanar { deviation });
        }
        // convex: every turn has the orientation of the area vector (straight turns allowed)
        for i in 0..n {
            let a = &vertices[i];
            let b = &vertices[(i + 1) % n];
            let d = &vertices[(i + 2) % n];
            let turn = dot(&cross(&sub(b, a), &sub(d, b)), &plane_n);
            if turn < -SHAPE_TOL * diam * diam {
                return Err(OccluderError::NotConvex);
            }
        }
        // a convex polygon's edges wind once: the turning angles sum to 2π
        let mut total = 0.0;
        for i in 0..n {
            let a = &vertices[i];
            let b = &vertices[(i + 1) % n];
            let d = &vertices[(i + 2) % n];
            let (e, g) = (sub(b, a), sub(d, b));
            let s = dot(&cross(&e, &g), &plane_n);
            total += s.atan2(dot(&e, &g));
        }
        if (total - 2.0 * std::f64::consts::PI).abs() > 1e-6 {
            return Err(OccluderError::NotConvex);
        }
        let un = unit(&normal).ok_or(OccluderError::BadNormal { cos: 0.0 })?;
        let cos = dot(&un, &plane_n);
        if cos.abs() < 1.0 - SHAPE_TOL {
            return Err(OccluderError::BadNormal { cos: cos.abs() });
        }
        let mut vertices = vertices;
        if cos < 0.0 {
            vertices.reverse();
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        Ok(Occluder {
            vertices,
            normal: un,
            lo,
            hi,
            diam,
            area: 0.5 * avn,
        })
    }

    /// Normal from the vertex order (right-hand rule).
    pub fn from_vertices(vertices: Vec<V3<f64>>) -> Result<Self, OccluderError> {
        let n = polygon::area_vector(&vertices);
        Self::new(vertices, n)
    }

    /// A mesh triangle as an occluder.
    pub fn from_triangle(t: &Triangle<f64>) -> Result<Self, OccluderError> {
        Self::new(t.v.to_vec(), t.n)
    }

    /// A scene rectangle as an occluder.
    pub fn from_rect(r: &Rect) -> Result<Self, OccluderError> {
        let c = r.corner;
        let poly: Poly = vec![
            c,
            add(&c, &r.eu),
            add(&add(&c, &r.eu), &r.ev),
            add(&c, &r.ev),
        ];
        Self::new(poly, r.normal)
    }

    /// Signed distance of x from the occluder's plane.
    pub(super) fn height(&self, x: &V3<f64>) -> f64 {
        dot(&sub(x, &self.vertices[0]), &self.normal)
    }

    /// x (on the plane) in the closed polygon.
    pub(super) fn contains(&self, x: &V3<f64>) -> bool {
        let n = self.vertices.len();
        (0..n).all(|i| {
            let a = &self.vertices[i];
            let b = &self.vertices[(i + 1) % n];
            dot(&cross(&sub(b, a), &sub(x, a)), &self.normal) >= 0.0
        })
    }
}

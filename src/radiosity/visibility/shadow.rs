//! The shadow that one occluder casts from a point p onto a triangle's plane, as the
//! intersection of half-planes: the occluder is clipped to the open slab between p and the
//! plane (0 < h < h(p), h the height above the plane), and the cone from p over the clipped
//! convex polygon O is ∩ᵢ {x : ⟨mᵢ, x − p⟩ ≥ 0}, mᵢ the normal of the plane through p and
//! the edge oᵢoᵢ₊₁ (oriented towards O). Its trace on the plane is the central projection of O
//! from p, but no vertex is ever projected, so occluder points at heights near h(p) (whose
//! images go to infinity) cost nothing in accuracy. This realises V(p, q) of eq. (1) for
//! planar occluders; no other equation of the paper is involved.

use super::occluder::Occluder;
use super::polygon::{self, Poly};
use crate::geometry::{V3, cross, dot, scale, sub};

/// Relative tolerance of all visibility decisions.
pub const REL_TOL: f64 = 1e-12;

/// The target plane seen from p: a point on it, its unit normal and p's height above it.
pub struct Target {
    pub p: V3<f64>,
    pub origin: V3<f64>,
    pub n: V3<f64>,
    pub hp: f64,
}

impl Target {
    pub fn height(&self, x: &V3<f64>) -> f64 {
        dot(&sub(x, &self.origin), &self.n)
    }
}

/// The shadow cone: x is shadowed when ⟨m, x − p⟩ ≥ 0 for every m.
pub struct Shadow {
    pub planes: Vec<V3<f64>>,
}

/// False when the occluder lies wholly on or behind the target plane, or wholly at or above
/// p's height (relative tolerance): then it casts no shadow.
pub fn meets_slab(t: &Target, occ: &Occluder) -> bool {
    let tol_h = REL_TOL * (t.hp + occ.diam);
    let (mut above_plane, mut below_p) = (false, false);
    for v in &occ.vertices {
        let h = t.height(v);
        above_plane |= h > tol_h;
        below_p |= h < t.hp - tol_h;
    }
    above_plane && below_p
}

/// The shadow of `occ` from `t.p` on the plane of `t`, or None when it has no area there:
/// the occluder lies outside the open slab, contains p in its plane, or is cut to nothing.
pub fn cast(t: &Target, occ: &Occluder) -> Option<Shadow> {
    if !meets_slab(t, occ) {
        return None;
    }
    let h: Vec<f64> = occ.vertices.iter().map(|v| t.height(v)).collect();
    let dp = occ.height(&t.p);
    if dp.abs() <= REL_TOL * (polygon::diameter(&[t.p, occ.vertices[0]]) + occ.diam) {
        return None; // p in the occluder's plane: the shadow is a null set
    }
    // clip to 0 ≤ h ≤ h(p): keep h ≥ 0 (the s ≥ 0 part of s = h) ...
    let mut poly: Poly = occ.vertices.clone();
    if h.iter().any(|&x| x < 0.0) {
        poly = polygon::split(&poly, &h, &0.0).1;
    }
    // ... and h ≤ h(p) (the s ≤ 0 part of s = h − h(p))
    let s: Vec<f64> = poly.iter().map(|v| t.height(v) - t.hp).collect();
    if s.iter().any(|&x| x > 0.0) {
        poly = polygon::split(&poly, &s, &0.0).0;
    }
    let poly = polygon::dedup(poly, REL_TOL * occ.diam);
    if poly.is_empty() || polygon::area(&poly) <= REL_TOL * occ.area {
        return None;
    }
    // orientation: the polygon's centroid c must be inside every half-space. With A the area
    // vector, det(oᵢ−p, oᵢ₊₁−p, c−p) = −⟨Aᵢ, p − c⟩ and every Aᵢ points like A.
    let n = poly.len();
    let c = scale(
        &poly
            .iter()
            .fold([0.0; 3], |a, v| crate::geometry::add(&a, v)),
        &(1.0 / n as f64),
    );
    let sigma = if dot(&polygon::area_vector(&poly), &sub(&t.p, &c)) > 0.0 {
        -1.0
    } else {
        1.0
    };
    let planes = (0..n)
        .map(|i| {
            let a = sub(&poly[i], &t.p);
            let e = sub(&poly[(i + 1) % n], &poly[i]);
            scale(&cross(&a, &e), &sigma)
        })
        .collect();
    Some(Shadow { planes })
}

/// Subtract a shadow from convex pieces: the visible remainder is returned, the shadowed
/// parts are appended to `hidden`. A piece minus the cone is cut into ≤ k convex parts by
/// taking, edge plane by edge plane, the part outside it and keeping the part inside; what is
/// left after all planes is piece ∩ shadow. Parts of area ≤ `min_area` are dropped.
pub fn subtract(
    pieces: Vec<Poly>,
    p: &V3<f64>,
    sh: &Shadow,
    min_area: f64,
    hidden: &mut Vec<Poly>,
) -> Vec<Poly> {
    let mut out = Vec::with_capacity(pieces.len() + sh.planes.len());
    for piece in pieces {
        let mut rest = piece;
        for m in &sh.planes {
            let (s, scale) = polygon::affine_values(&rest, m, p);
            let (outside, inside) = polygon::split(&rest, &s, &(REL_TOL * scale));
            if !outside.is_empty() && polygon::area(&outside) > min_area {
                out.push(outside);
            }
            rest = inside;
            if rest.is_empty() || polygon::area(&rest) <= min_area {
                rest.clear();
                break;
            }
        }
        if !rest.is_empty() {
            hidden.push(rest);
        }
    }
    out
}

//! Model 3 of the paper (docs/conventions.md §4; Tables 5–6): a room corner with a thin wall.
//!
//! ```text
//! S1 = {(x,240,z): 0≤x≤120, 0≤z≤280}   n = (0,−1,0)
//! S2 = {(x,120,z): 0≤x≤120, 0≤z≤280}   n = (0, 1,0)   (wall, face towards S1)
//! S3 = same rectangle as S2             n = (0,−1,0)   (wall, face towards S4)
//! S4 = {(x,0,z): 120≤x≤400, 0≤z≤280}   n = (0, 1,0)
//! ```
//!
//! The wall occludes: the segment from p = (x₁, 240, z₁) ∈ S1 to q = (x₄, 0, z₄) ∈ S4 crosses
//! the plane y = 120 at its midpoint, x = (x₁ + x₄)/2, z = (z₁ + z₄)/2 ∈ [0, 280]; it meets the
//! wall iff (x₁ + x₄)/2 ≤ 120, i.e. S4's part x₄ < 240 − x₁ is hidden from p ([`shadow_edge`]).
//! From S1's edge x₁ = 0 the shadow line is x = [`D`] = 240: the discontinuity line, and S4's
//! part x > 240 is seen from every point of S1. S2 and S4 are behind each other; S1 and S3
//! likewise.
//!
//! Uniform meshing: every rectangle a k×k grid (n = 8k²). Discontinuity meshing: S4 first cut
//! at x = 240 into two rectangles, each a k×k grid (n = 10k²). S2/S3 and the halves of S4 share
//! a plane group ([`crate::radiosity::Element::surface`]), so their pairs are 0 as they must be (coplanar).
//!
//! [`crate::radiosity::assemble`] knows no visibility: the S1–S4 entries need an occlusion override
//! ([`crate::radiosity::assemble_with`]) before model 3's system means anything.

use crate::geometry::{V3, add, dot, scale, sub};
use crate::radiosity::{Diagonals, Element, Rect, mesh_grouped};

/// The discontinuity line x = d on S4.
pub const D: f64 = 240.0;

/// The first x on S4 seen from a point of S1 with abscissa x₁ (S4's part x < 240 − x₁ is behind
/// the wall).
pub fn shadow_edge(x1: f64) -> f64 {
    2.0 * 120.0 - x1
}

fn rect(corner: V3<f64>, eu: V3<f64>, ev: V3<f64>, normal: V3<f64>) -> Rect {
    Rect {
        corner,
        eu,
        ev,
        normal,
    }
}

/// Model 3's rectangles [S1, S2, S3, S4] (or [S1, S2, S3, S4 x≤240, S4 x≥240] with
/// `discontinuity`) and their plane groups (for [`mesh_grouped`]).
pub fn model3(discontinuity: bool) -> (Vec<Rect>, Vec<usize>) {
    let up = [0.0, 0.0, 280.0];
    let mut rects = vec![
        rect([0.0, 240.0, 0.0], [120.0, 0.0, 0.0], up, [0.0, -1.0, 0.0]),
        rect([0.0, 120.0, 0.0], [120.0, 0.0, 0.0], up, [0.0, 1.0, 0.0]),
        rect([0.0, 120.0, 0.0], [120.0, 0.0, 0.0], up, [0.0, -1.0, 0.0]),
    ];
    let mut groups = vec![0, 1, 1];
    if discontinuity {
        rects.push(rect(
            [120.0, 0.0, 0.0],
            [D - 120.0, 0.0, 0.0],
            up,
            [0.0, 1.0, 0.0],
        ));
        rects.push(rect(
            [D, 0.0, 0.0],
            [400.0 - D, 0.0, 0.0],
            up,
            [0.0, 1.0, 0.0],
        ));
        groups.extend([2, 2]);
    } else {
        rects.push(rect(
            [120.0, 0.0, 0.0],
            [280.0, 0.0, 0.0],
            up,
            [0.0, 1.0, 0.0],
        ));
        groups.push(2);
    }
    (rects, groups)
}

/// Model 3 meshed with k×k cells per rectangle, every cell cut by `diag`.
pub fn mesh3(k: usize, discontinuity: bool, diag: Diagonals) -> Vec<Element> {
    let (rects, groups) = model3(discontinuity);
    let diags = vec![diag; rects.len()];
    mesh_grouped(&rects, &groups, k, &diags)
}

/// Does the open segment p→q meet the closed rectangle r (a plane crossing strictly between
/// the endpoints)? The brute-force visibility test used to check [`shadow_edge`].
pub fn segment_hits_rect(p: &V3<f64>, q: &V3<f64>, r: &Rect) -> bool {
    let hp = dot(&sub(p, &r.corner), &r.normal);
    let hq = dot(&sub(q, &r.corner), &r.normal);
    if hp * hq >= 0.0 {
        return false; // both on one side, or an endpoint in the plane
    }
    let t = hp / (hp - hq);
    let x = add(p, &scale(&sub(q, p), &t));
    let d = sub(&x, &r.corner);
    let u = dot(&d, &r.eu) / dot(&r.eu, &r.eu);
    let v = dot(&d, &r.ev) / dot(&r.ev, &r.ev);
    (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)
}

//! Convex polygons in R³ as ordered vertex lists: their area vector, and the one clipping
//! operation radcol has — cutting a convex polygon by an affine function (Sutherland–Hodgman
//! with a tolerance band, so that vertices on the cut line go to both sides and no sliver
//! vertex is invented). Every clip in radcol is this one: the part of a triangle in front of
//! p's tangent plane (the clipping of eq. (1)'s kernel, `collocation::clip_front`), the
//! shadows cut out by exact visibility (`radiosity::visibility`), and the discontinuity cuts
//! of a scene (`radiosity::scene::split_polygon`).

use super::{V3, add, cross, dot, norm, scale, sub};
use crate::precision::Real;

/// A convex polygon (vertices in order, ≥ 3 when non-empty).
pub type Poly = Vec<V3<f64>>;

/// Twice the area vector Σ (vᵢ − v₀) × (vᵢ₊₁ − v₀) of a planar polygon (for a triangle,
/// (v₁ − v₀) × (v₂ − v₀)); relative to v₀, so polygons far from the origin lose nothing.
pub fn area_vector<R: Real>(poly: &[V3<R>]) -> V3<R> {
    let mut a = [R::zero(), R::zero(), R::zero()];
    for k in 1..poly.len().saturating_sub(1) {
        a = add(
            &a,
            &cross(&sub(&poly[k], &poly[0]), &sub(&poly[k + 1], &poly[0])),
        );
    }
    a
}

/// Area of a planar polygon.
pub fn area(poly: &[V3<f64>]) -> f64 {
    0.5 * norm(&area_vector(poly))
}

/// Largest distance between two vertices.
pub fn diameter(poly: &[V3<f64>]) -> f64 {
    let mut d: f64 = 0.0;
    for (i, a) in poly.iter().enumerate() {
        for b in &poly[i + 1..] {
            d = d.max(norm(&sub(a, b)));
        }
    }
    d
}

/// Drop vertices within `tol` of their predecessor (and the last if within `tol` of the
/// first); fewer than 3 left → empty.
pub fn dedup(poly: Poly, tol: f64) -> Poly {
    let mut out: Poly = Vec::with_capacity(poly.len());
    for v in poly {
        if out.last().is_none_or(|l| norm(&sub(&v, l)) > tol) {
            out.push(v);
        }
    }
    while out.len() > 1 && norm(&sub(&out[0], out.last().expect("non-empty"))) <= tol {
        out.pop();
    }
    if out.len() < 3 { Vec::new() } else { out }
}

/// Cut `poly` by the affine function whose vertex values are `s`: returns the parts where
/// s ≤ 0 and s ≥ 0. Values with |s| ≤ `eps` count as 0 (the vertex lies on the cut and goes to
/// both parts); new vertices are made only on edges whose ends are strictly on opposite sides.
/// If every vertex is on the cut (a polygon of no width across it) all of it goes to the
/// s ≤ 0 part, so that nothing is counted twice.
pub fn split<R: Real>(poly: &[V3<R>], s: &[R], eps: &R) -> (Vec<V3<R>>, Vec<V3<R>>) {
    let class: Vec<i8> = s
        .iter()
        .map(|v| {
            if v > eps {
                1
            } else if *v < -eps.clone() {
                -1
            } else {
                0
            }
        })
        .collect();
    if class.iter().all(|&c| c <= 0) {
        return (poly.to_vec(), Vec::new());
    }
    if class.iter().all(|&c| c >= 0) {
        return (Vec::new(), poly.to_vec());
    }
    let (mut neg, mut pos) = (Vec::new(), Vec::new());
    let n = poly.len();
    for i in 0..n {
        let j = (i + 1) % n;
        if class[i] <= 0 {
            neg.push(poly[i].clone());
        }
        if class[i] >= 0 {
            pos.push(poly[i].clone());
        }
        if class[i] * class[j] < 0 {
            // interpolate from the end with the smaller |s| for accuracy
            let (a, b, sa, sb) = if s[i].abs() <= s[j].abs() {
                (&poly[i], &poly[j], &s[i], &s[j])
            } else {
                (&poly[j], &poly[i], &s[j], &s[i])
            };
            let t = sa.clone() / (sa.clone() - sb);
            let x = add(a, &scale(&sub(b, a), &t));
            neg.push(x.clone());
            pos.push(x);
        }
    }
    let tidy = |p: Vec<V3<R>>| if p.len() < 3 { Vec::new() } else { p };
    (tidy(neg), tidy(pos))
}

/// Fan a convex polygon into triangles (v₀, vₖ, vₖ₊₁).
pub fn fan<R: Real>(poly: &[V3<R>]) -> impl Iterator<Item = [V3<R>; 3]> + '_ {
    (1..poly.len().saturating_sub(1))
        .map(move |k| [poly[0].clone(), poly[k].clone(), poly[k + 1].clone()])
}

/// Values of q ↦ ⟨m, q − o⟩ at the vertices, with the scale |m| · max|q − o| that a relative
/// tolerance refers to.
pub fn affine_values(poly: &[V3<f64>], m: &V3<f64>, o: &V3<f64>) -> (Vec<f64>, f64) {
    let mut reach: f64 = 0.0;
    let s = poly
        .iter()
        .map(|q| {
            let d = sub(q, o);
            reach = reach.max(norm(&d));
            dot(m, &d)
        })
        .collect();
    (s, norm(m) * reach)
}

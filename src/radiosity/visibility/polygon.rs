//! Convex polygons in R³ as ordered vertex lists, and the one operation exact visibility needs
//! on them: cutting a convex polygon by an affine function (Sutherland–Hodgman with a
//! tolerance band, so that vertices on the cut line go to both sides and no sliver vertex is
//! invented). No paper equation: this is the polygon clipping behind V(p, q) of eq. (1).

use crate::geometry::{V3, add, cross, dot, norm, scale, sub};

/// A convex polygon (vertices in order, ≥ 3 when non-empty).
pub type Poly = Vec<V3<f64>>;

/// Twice the area vector Σ (vᵢ − v₀) × (vᵢ₊₁ − v₀).
pub fn area_vector(poly: &[V3<f64>]) -> V3<f64> {
    let mut a = [0.0; 3];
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
pub fn split(poly: &[V3<f64>], s: &[f64], eps: f64) -> (Poly, Poly) {
    let class: Vec<i8> = s
        .iter()
        .map(|&v| {
            if v > eps {
                1
            } else if v < -eps {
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
            neg.push(poly[i]);
        }
        if class[i] >= 0 {
            pos.push(poly[i]);
        }
        if class[i] * class[j] < 0 {
            // interpolate from the end with the smaller |s| for accuracy
            let (a, b, sa, sb) = if s[i].abs() <= s[j].abs() {
                (&poly[i], &poly[j], s[i], s[j])
            } else {
                (&poly[j], &poly[i], s[j], s[i])
            };
            let t = sa / (sa - sb);
            let x = add(a, &scale(&sub(b, a), &t));
            neg.push(x);
            pos.push(x);
        }
    }
    let tidy = |p: Poly| if p.len() < 3 { Vec::new() } else { p };
    (tidy(neg), tidy(pos))
}

/// Fan a convex polygon into triangles (v₀, vₖ, vₖ₊₁).
pub fn fan(poly: &[V3<f64>]) -> impl Iterator<Item = [V3<f64>; 3]> + '_ {
    (1..poly.len().saturating_sub(1)).map(move |k| [poly[0], poly[k], poly[k + 1]])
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

//! Geometry of the collocation integral (paper §3): vectors in R³, convex polygons
//! ([`polygon`]: area vectors, cuts by a plane or an affine function), and the split of any
//! triangle into standard integral domains (right triangles (0,0), (a,0), (a,b), "type D").
//!
//! **The split radcol uses** ([`split_right`]) is simpler than the paper's type-by-type
//! algorithm but equivalent: drop the altitude from the vertex C opposite the longest edge AB.
//! Both angles at A and B are acute, so the foot F lies on AB, and the two pieces (A, F, C) and
//! (B, F, C) are right triangles with the right angle at F. Each is sent onto the standard
//! triangle by the rigid motion A ↦ (0,0), F ↦ (a,0), C ↦ (a,b) (a reflection when the piece
//! is clockwise, which the integrals do not see). There is no type boundary (x₂ ≈ 0, x₂ ≈ x₁)
//! to be robust at, no signed (negative) pieces, and all arithmetic is done relative to the
//! foot F, so vertices far from the origin lose nothing. The paper's frame A_S, B_S
//! (eqs. (31)–(32)), rotation R_S (Def. 3.2), maps M_{i,T} (Def. 3.3) and types A–D are
//! therefore not needed: each piece carries its own orthonormal frame ([`Piece`]).

pub mod polygon;

pub use polygon::area_vector;

use crate::precision::Real;

/// A point or vector in R³.
pub type V3<R> = [R; 3];

pub fn sub<R: Real>(a: &V3<R>, b: &V3<R>) -> V3<R> {
    [
        a[0].clone() - &b[0],
        a[1].clone() - &b[1],
        a[2].clone() - &b[2],
    ]
}
pub fn add<R: Real>(a: &V3<R>, b: &V3<R>) -> V3<R> {
    [
        a[0].clone() + &b[0],
        a[1].clone() + &b[1],
        a[2].clone() + &b[2],
    ]
}
pub fn scale<R: Real>(a: &V3<R>, s: &R) -> V3<R> {
    [a[0].clone() * s, a[1].clone() * s, a[2].clone() * s]
}
pub fn dot<R: Real>(a: &V3<R>, b: &V3<R>) -> R {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}
pub fn cross<R: Real>(a: &V3<R>, b: &V3<R>) -> V3<R> {
    [
        R::mul_sub(&a[1], &b[2], &a[2], &b[1]),
        R::mul_sub(&a[2], &b[0], &a[0], &b[2]),
        R::mul_sub(&a[0], &b[1], &a[1], &b[0]),
    ]
}
pub fn norm<R: Real>(a: &V3<R>) -> R {
    dot(a, a).sqrt()
}
/// x > 0 (false for NaN).
pub fn positive<R: Real>(x: &R) -> bool {
    *x > R::zero()
}

/// a/|a|, or None for the zero (or non-finite) vector.
pub fn unit<R: Real>(a: &V3<R>) -> Option<V3<R>> {
    let n = norm(a);
    if !positive(&n) || !n.is_finite() {
        return None;
    }
    let inv = R::one() / n;
    Some(scale(a, &inv))
}
/// Convert an f64 vector to any [`Real`] (at the current precision).
pub fn lift<R: Real>(a: &[f64; 3]) -> V3<R> {
    [R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2])]
}

/// One standard piece of a triangle in R³: the right triangle (0,0), (a,0), (a,b) placed by the
/// rigid motion q = f + (ξ − a) e₁ + η e₂ (f the foot of the altitude, the right-angle vertex).
#[derive(Clone, Debug)]
pub struct Piece<R> {
    pub a: R,
    pub b: R,
    /// Right-angle vertex (image of (a, 0)).
    pub f: V3<R>,
    /// Unit vector along the leg from the (0,0) vertex to f.
    pub e1: V3<R>,
    /// Unit vector along the leg from f to the (a,b) vertex.
    pub e2: V3<R>,
}

impl<R: Real> Piece<R> {
    /// Local coordinates (x, y) of p's projection on the piece's plane: ξ = (p−f)·e₁ + a,
    /// η = (p−f)·e₂ (relative to f, never to a far origin).
    pub fn local_xy(&self, p: &V3<R>) -> (R, R) {
        let d = sub(p, &self.f);
        (dot(&d, &self.e1) + &self.a, dot(&d, &self.e2))
    }
    /// The point of R³ with standard coordinates (ξ, η).
    pub fn point(&self, xi: &R, eta: &R) -> V3<R> {
        let u = xi.clone() - &self.a;
        add(&self.f, &add(&scale(&self.e1, &u), &scale(&self.e2, eta)))
    }
}

/// Split a triangle of R³ into at most two standard pieces by the altitude from the vertex
/// opposite the longest edge (see the module docs). Pieces of zero width are dropped; a
/// degenerate (zero-area) triangle gives no pieces.
pub fn split_right<R: Real>(tri: &[V3<R>; 3]) -> Vec<Piece<R>> {
    let l2 = |i: usize, j: usize| {
        let d = sub(&tri[j], &tri[i]);
        dot(&d, &d)
    };
    let lens = [l2(0, 1), l2(1, 2), l2(2, 0)];
    let mut k = 0;
    for i in 1..3 {
        if lens[i] > lens[k] {
            k = i;
        }
    }
    let (ia, ib, ic) = (k, (k + 1) % 3, (k + 2) % 3);
    let (va, vb, vc) = (&tri[ia], &tri[ib], &tri[ic]);
    let ab = sub(vb, va);
    let lab = norm(&ab);
    if !positive(&lab) {
        return Vec::new();
    }
    let eab = scale(&ab, &(R::one() / &lab));
    // foot of the altitude from C, parameter along AB from A
    let ac = sub(vc, va);
    let t = dot(&ac, &eab).max(R::zero()).min(lab.clone());
    let f = add(va, &scale(&eab, &t));
    let fc = sub(vc, &f);
    // remove the rounding component along AB so that e2 ⟂ e1
    let along = dot(&fc, &eab);
    let fc = sub(&fc, &scale(&eab, &along));
    let b = norm(&fc);
    if !positive(&b) {
        return Vec::new();
    }
    let e2 = scale(&fc, &(R::one() / &b));
    let mut out = Vec::with_capacity(2);
    let ta = t.clone();
    let tb = lab - &t;
    if ta > R::zero() {
        out.push(Piece {
            a: ta,
            b: b.clone(),
            f: f.clone(),
            e1: eab.clone(),
            e2: e2.clone(),
        });
    }
    if tb > R::zero() {
        out.push(Piece {
            a: tb,
            b,
            f,
            e1: scale(&eab, &(-R::one())),
            e2,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_gives_right_triangles_covering_the_area() {
        let tris = [
            [[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [1.0, 2.0, 0.0]],
            [
                [1e6, 1e6, 1e6],
                [1e6 + 1.0, 1e6, 1e6],
                [1e6 + 0.5, 1e6 + 1e-7, 1e6],
            ],
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [5.0, -1.0, 0.2]],
        ];
        for tri in tris {
            let pieces = split_right(&tri);
            let area: f64 = pieces.iter().map(|p| 0.5 * p.a * p.b).sum();
            let want = 0.5 * norm(&area_vector(&tri));
            assert!((area - want).abs() <= 1e-9 * want, "{area} vs {want}");
            for p in &pieces {
                assert!(dot(&p.e1, &p.e2).abs() < 1e-15);
                // the (a, b) vertex is a vertex of the triangle
                let c = p.point(&p.a, &p.b);
                let best = tri
                    .iter()
                    .map(|v| norm(&sub(v, &c)))
                    .fold(f64::INFINITY, f64::min);
                assert!(best <= 1e-9 * (1.0 + norm(&c)));
            }
        }
    }
}

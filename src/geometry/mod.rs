//! Geometry of the collocation integral (paper §3): vectors in R³, the affine maps A_S, B_S
//! of eqs. (31)–(32), the rotation R_S (Def. 3.2), the maps M_{i,T} (Def. 3.3), the
//! classification of a planar triangle into types A–D, and the split of any triangle into
//! standard integral domains (right triangles (0,0), (a,0), (a,b), "type D").
//!
//! **The split radcol uses** ([`split_right`]) is simpler than the paper's type-by-type
//! algorithm but equivalent: drop the altitude from the vertex C opposite the longest edge AB.
//! Both angles at A and B are acute, so the foot F lies on AB, and the two pieces (A, F, C) and
//! (B, F, C) are right triangles with the right angle at F. Each is sent onto the standard
//! triangle by the rigid motion A ↦ (0,0), F ↦ (a,0), C ↦ (a,b) (a reflection when the piece
//! is clockwise, which the integrals do not see). There is no type boundary (x₂ ≈ 0, x₂ ≈ x₁)
//! to be robust at, no signed (negative) pieces, and all arithmetic is done relative to the
//! foot F, so vertices far from the origin lose nothing. The paper's [`classify`], [`r_s`],
//! [`m_it`] and [`Frame`] (A_S, B_S) are provided and tested for completeness.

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

/// The paper's frame of a planar polygon (Def. 3.1): A_S q = U(q − v₀) (31),
/// B_S r = v₀ + Uᵀ r (32), with U n_S = e₃. U is built from the spherical angles of n_S,
/// (θ, φ) with n = (sin φ cos θ, sin φ sin θ, cos φ), exactly as printed.
#[derive(Clone, Debug)]
pub struct Frame<R> {
    pub v0: V3<R>,
    /// Rows of U.
    pub u: [V3<R>; 3],
}

impl<R: Real> Frame<R> {
    /// Frame with origin `v0` and unit normal `n` (normalised here).
    pub fn new(v0: V3<R>, n: &V3<R>) -> Option<Self> {
        let n = unit(n)?;
        let phi = n[2].clone().max(-R::one()).min(R::one());
        let sphi = n[0].clone().hypot(&n[1]);
        let (ct, st) = if sphi > R::zero() {
            (n[0].clone() / &sphi, n[1].clone() / &sphi)
        } else {
            (R::one(), R::zero())
        };
        let cphi = phi;
        let u = [
            [ct.clone() * &cphi, cphi.clone() * &st, -sphi.clone()],
            [-st.clone(), ct.clone(), R::zero()],
            [ct * &sphi, st * &sphi, cphi],
        ];
        Some(Frame { v0, u })
    }
    /// A_S q = U (q − v₀).
    pub fn a_s(&self, q: &V3<R>) -> V3<R> {
        let d = sub(q, &self.v0);
        [
            dot(&self.u[0], &d),
            dot(&self.u[1], &d),
            dot(&self.u[2], &d),
        ]
    }
    /// U v (a direction, no translation).
    pub fn rotate(&self, v: &V3<R>) -> V3<R> {
        [dot(&self.u[0], v), dot(&self.u[1], v), dot(&self.u[2], v)]
    }
    /// B_S r = v₀ + Uᵀ r.
    pub fn b_s(&self, r: &V3<R>) -> V3<R> {
        let mut out = self.v0.clone();
        for (k, o) in out.iter_mut().enumerate() {
            *o += self.u[0][k].clone() * &r[0]
                + self.u[1][k].clone() * &r[1]
                + self.u[2][k].clone() * &r[2];
        }
        out
    }
}

/// R_S of Def. 3.2 acting on the plane: the rotation by −ψ, ψ the angle of v₁ from the x axis,
/// so that R_S v₁ lies on the positive x axis. Returns (cos ψ, sin ψ).
pub fn r_s<R: Real>(v1: &(R, R)) -> (R, R) {
    let r = v1.0.clone().hypot(&v1.1);
    (v1.0.clone() / &r, v1.1.clone() / &r)
}

/// Apply the rotation (cos ψ, sin ψ) of [`r_s`]: (x, y) ↦ (c x + s y, −s x + c y).
pub fn apply_r<R: Real>(cs: &(R, R), p: &(R, R)) -> (R, R) {
    (
        cs.0.clone() * &p.0 + cs.1.clone() * &p.1,
        cs.0.clone() * &p.1 - cs.1.clone() * &p.0,
    )
}

/// M_{i,T}(s) = R_{T−v_i}(s − v_i) (Def. 3.3, eq. 46) for the triangle T = (v₀, v₁, v₂):
/// translate v_i to the origin and rotate the next vertex v_{i+1} onto the positive x axis.
pub fn m_it<R: Real>(t: &[(R, R); 3], i: usize, s: &(R, R)) -> (R, R) {
    let vi = &t[i];
    let vn = &t[(i + 1) % 3];
    let rot = r_s(&(vn.0.clone() - &vi.0, vn.1.clone() - &vi.1));
    apply_r(&rot, &(s.0.clone() - &vi.0, s.1.clone() - &vi.1))
}

/// The paper's triangle types (§3.2) for (0,0), (x₁,0), (x₂,y₂), x₁ > 0, y₂ > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TriType {
    /// 0 < x₂ < x₁.
    A,
    /// x₂ ≤ 0.
    B,
    /// x₂ > x₁.
    C,
    /// x₂ = x₁: a standard integral domain.
    D,
}

/// Classify R_{A_S(S)} A_S(S) by x₂ (exact comparisons, as the paper states them).
pub fn classify<R: Real>(x1: &R, x2: &R) -> TriType {
    if *x2 == *x1 {
        TriType::D
    } else if *x2 <= R::zero() {
        TriType::B
    } else if *x2 > *x1 {
        TriType::C
    } else {
        TriType::A
    }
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

/// Twice the area vector (v₁−v₀)×(v₂−v₀) of a triangle.
pub fn area_vector<R: Real>(tri: &[V3<R>; 3]) -> V3<R> {
    cross(&sub(&tri[1], &tri[0]), &sub(&tri[2], &tri[0]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_sends_normal_to_e3_and_inverts() {
        for n in [
            [0.3, -0.4, 0.866],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, -2.0],
        ] {
            let fr = Frame::<f64>::new([1.0, 2.0, 3.0], &n).unwrap();
            let nu = unit(&n).unwrap();
            let e = fr.rotate(&nu);
            assert!((e[0]).abs() < 1e-15 && (e[1]).abs() < 1e-15 && (e[2] - 1.0).abs() < 1e-15);
            let q = [4.0, -1.0, 0.5];
            let back = fr.b_s(&fr.a_s(&q));
            for k in 0..3 {
                assert!((back[k] - q[k]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn types_and_maps() {
        assert_eq!(classify(&2.0, &1.0), TriType::A);
        assert_eq!(classify(&2.0, &0.0), TriType::B);
        assert_eq!(classify(&2.0, &-1.0), TriType::B);
        assert_eq!(classify(&2.0, &3.0), TriType::C);
        assert_eq!(classify(&2.0, &2.0), TriType::D);
        // M_{2,T}: v2 to origin, v0 on the positive x axis
        let t = [(0.0, 0.0), (2.0, 0.0), (1.0, 1.0)];
        let m = m_it(&t, 2, &t[0]);
        assert!(m.0 > 0.0 && m.1.abs() < 1e-15);
        let m = m_it(&t, 2, &t[2]);
        assert!(m.0.abs() < 1e-15 && m.1.abs() < 1e-15);
    }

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

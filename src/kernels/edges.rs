//! The three edges of the standard triangle (0,0) → (a,0) → (a,b) → (0,0) seen from the
//! projected point P = (x, y): for each edge its outward normal ν, direction τ, signed distance
//! h = ν·(Q − P) (> 0 when P is on the triangle's side of the edge line), and the coordinates
//! t₁ < t₂ of its end points along τ, measured from the foot of the perpendicular from P.
//!
//! On an edge, D = (ξ−x)² + (η−y)² + z² = s² + t² with s² = h² + z²; every closed form in
//! [`super::stable`] and [`super::paper`] is a sum over these edges (divergence theorem applied
//! to eq. 49). The quantities are formed directly from x, y, a, b (no subtraction of
//! transformed vertex coordinates), so h is exact on the axis-parallel edges.

use super::Query;
use crate::precision::Real;

#[derive(Clone, Debug)]
pub struct Edge<R> {
    pub nu_u: R,
    pub nu_v: R,
    pub tau_u: R,
    pub tau_v: R,
    /// Signed distance from P to the edge line (> 0 inside).
    pub h: R,
    /// Start and end coordinates along τ, from the foot of the perpendicular.
    pub t1: R,
    pub t2: R,
    /// Edge length t₂ − t₁ (known exactly: a, b or √(a²+b²)).
    pub len: R,
}

#[derive(Clone, Debug)]
pub struct Edges<R> {
    pub edges: [Edge<R>; 3],
}

impl<R: Real> Edges<R> {
    pub fn new(q: &Query<R>) -> Self {
        let (a, b, x, y) = (&q.a, &q.b, &q.x, &q.y);
        let l = a.hypot(b);
        let il = R::one() / &l;
        let bottom = Edge {
            nu_u: R::zero(),
            nu_v: -R::one(),
            tau_u: R::one(),
            tau_v: R::zero(),
            h: y.clone(),
            t1: -x.clone(),
            t2: a.clone() - x,
            len: a.clone(),
        };
        let vertical = Edge {
            nu_u: R::one(),
            nu_v: R::zero(),
            tau_u: R::zero(),
            tau_v: R::one(),
            h: a.clone() - x,
            t1: -y.clone(),
            t2: b.clone() - y,
            len: b.clone(),
        };
        let hyp = Edge {
            nu_u: -(b.clone() * &il),
            nu_v: a.clone() * &il,
            tau_u: -(a.clone() * &il),
            tau_v: -(b.clone() * &il),
            h: R::mul_sub(b, x, a, y) * &il,
            t1: -((a.clone() * (a.clone() - x) + b.clone() * (b.clone() - y)) * &il),
            t2: (a.clone() * x + b.clone() * y) * il,
            len: l,
        };
        Edges {
            edges: [bottom, vertical, hyp],
        }
    }

    /// The angle Ω subtended at P by the triangle, exactly: 2π inside, π on an edge, the
    /// interior angle at a vertex, 0 outside. Decided from the signs of the edges' h, the same
    /// numbers the edge sums use, so that the two are consistent.
    pub fn subtended_angle(&self, q: &Query<R>) -> R {
        let [e0, e1, e2] = &self.edges;
        let zero = R::zero();
        if e0.h < zero || e1.h < zero || e2.h < zero {
            return zero;
        }
        let on = [e0.h.is_zero(), e1.h.is_zero(), e2.h.is_zero()];
        match on {
            [false, false, false] => R::pi().ldexp(1),
            [true, false, false] | [false, true, false] | [false, false, true] => R::pi(),
            [true, false, true] => q.b.atan2(&q.a), // vertex (0, 0)
            [true, true, false] => R::pi().ldexp(-1), // vertex (a, 0)
            [false, true, true] => q.a.atan2(&q.b), // vertex (a, b)
            [true, true, true] => zero,             // impossible for a > 0, b > 0
        }
    }
}

/// atan(w)/w without 0/0: atan is accurate to a few ulps *relative* for every w, so the
/// quotient is too; only where w² is below the unit roundoff is the series 1 − w²/3 used
/// (its next term, w⁴/5, is then below eps²).
pub fn atanc<R: Real>(w: &R) -> R {
    let w2 = w.sqr();
    if w2 < R::epsilon() {
        R::one() - w2 / R::from_f64(3.0)
    } else {
        w.atan() / w
    }
}

/// ∫_{t₁}^{t₂} dt / (s² + t²) for an edge, without subtracting two arctangents:
/// (1/s)·atan2(s·len, s² + t₁t₂); finite (len/(t₁t₂)) when s = 0 and P's foot is off the edge.
pub fn line_a<R: Real>(s: &R, e: &Edge<R>) -> R {
    let c = s.sqr() + e.t1.clone() * &e.t2;
    if c > R::zero() {
        let w = s.clone() * &e.len / &c;
        e.len.clone() / c * atanc(&w)
    } else {
        // the foot of the perpendicular lies on the edge: s > 0 here (validated input)
        let ang = R::pi() - (s.clone() * &e.len).atan2(&(-c));
        ang / s
    }
}

/// ln((s² + t₂²)/(s² + t₁²)) = ∫ 2t dt/(s² + t²), as ln1p of a quotient with t₂² − t₁² = len·(t₁+t₂).
pub fn line_b<R: Real>(s2: &R, e: &Edge<R>) -> R {
    let d1 = s2.clone() + e.t1.sqr();
    let d2 = s2.clone() + e.t2.sqr();
    let diff = e.len.clone() * (e.t1.clone() + &e.t2); // d2 − d1, without cancellation
    // ln1p of a non-negative argument only, so that no digits are lost near −1
    if d2 >= d1 {
        (diff / d1).ln_1p()
    } else {
        -((-diff) / d2).ln_1p()
    }
}

//! Far field: where the closed form cancels, integrate eq. (49) by a Gauss rule instead.
//!
//! For a point at distance δ from Δ (in R³), the edge terms of the closed form are each about
//! (diam/δ) times the result, and for a thin triangle the two long edges cancel to within
//! (width/δ): f64 would lose log₁₀ of those factors in digits. The integrand, on the other
//! hand, is analytic on a neighbourhood of Δ of size ~δ, so a collapsed Gauss product rule
//! converges geometrically once δ ≥ 2·diam. Thin triangles are bisected along their longest
//! edge until every piece is that far from P (a logarithmic number of pieces).
//!
//! The switch is made only at f64-like precision: at ≥ 128 bits the closed form keeps far more
//! digits than any Gauss order radcol would use, so multiple precision always takes the closed
//! form (which is what makes f64-vs-256-bit comparisons independent here).

use super::{Moments, Query};
use crate::precision::Real;
use crate::quadrature::gauss::triangle_nodes;

/// Distance ratio δ/diam at and above which a piece is integrated by the Gauss rule.
const FAR_RATIO: f64 = 1.0;
/// Distance ratio a piece of a bisected (thin) triangle must reach before its Gauss rule.
const PIECE_RATIO: f64 = 2.0;
/// A triangle counts as thin when diam/width exceeds this; it then takes the Gauss route once
/// δ ≥ THIN_RATIO·width.
const THIN_ASPECT: f64 = 4.0;
const THIN_RATIO: f64 = 4.0;

type Tri<R> = [(R, R); 3];

/// Distance from (x, y) to the closed triangle (0 inside).
fn plane_distance<R: Real>(t: &Tri<R>, x: &R, y: &R) -> R {
    let mut inside = true;
    let mut best: Option<R> = None;
    for i in 0..3 {
        let (ax, ay) = &t[i];
        let (bx, by) = &t[(i + 1) % 3];
        let (ex, ey) = (bx.clone() - ax, by.clone() - ay);
        let (px, py) = (x.clone() - ax, y.clone() - ay);
        let cross = ex.clone() * &py - ey.clone() * &px;
        if cross < R::zero() {
            inside = false;
        }
        let l2 = ex.sqr() + ey.sqr();
        let tt = ((ex.clone() * &px + ey.clone() * &py) / &l2)
            .max(R::zero())
            .min(R::one());
        let d = (px - tt.clone() * &ex).hypot(&(py - tt * &ey));
        best = Some(match best {
            Some(b) => b.min(d),
            None => d,
        });
    }
    if inside {
        R::zero()
    } else {
        best.expect("three edges")
    }
}

fn diam_width<R: Real>(t: &Tri<R>) -> (R, R) {
    let mut diam = R::zero();
    for i in 0..3 {
        let (ax, ay) = &t[i];
        let (bx, by) = &t[(i + 1) % 3];
        diam = diam.max((bx.clone() - ax).hypot(&(by.clone() - ay)));
    }
    let (x0, y0) = &t[0];
    let area2 = ((t[1].0.clone() - x0) * (t[2].1.clone() - y0)
        - (t[1].1.clone() - y0) * (t[2].0.clone() - x0))
        .abs();
    let width = area2 / &diam;
    (diam, width)
}

/// Gauss order for a piece at distance ratio r = δ/diam: the Bernstein-ellipse bound
/// ρ^(−2n) ≤ 2^(−56) with ρ = 2r + √(4r² − 1).
fn order_for_ratio(r: f64) -> usize {
    let rho = 2.0 * r + (4.0 * r * r - 1.0).max(0.0).sqrt();
    ((19.5 / rho.ln()).ceil() as usize + 1).clamp(5, 20)
}

/// Which route the stable form takes for this query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    ClosedForm,
    /// One Gauss rule on the whole triangle.
    Far,
    /// Thin triangle: bisected pieces, each integrated by a Gauss rule.
    ThinFar,
}

/// The route the stable form takes (closed form at > 64 bits).
pub fn route<R: Real>(q: &Query<R>) -> Route {
    if R::precision_bits() > 64 {
        return Route::ClosedForm;
    }
    let tri = relative(q);
    let (diam, width) = diam_width(&tri);
    let dp = plane_distance(&tri, &R::zero(), &R::zero());
    let delta = dp.hypot(&q.z);
    if delta >= diam.clone() * R::from_f64(FAR_RATIO) {
        Route::Far
    } else if diam.clone() > width.clone() * R::from_f64(THIN_ASPECT)
        && delta >= width * R::from_f64(THIN_RATIO)
    {
        Route::ThinFar
    } else {
        Route::ClosedForm
    }
}

/// The standard triangle in coordinates relative to P: (u, v) = (ξ − x, η − y). Gauss nodes
/// are placed in these coordinates so that a node near P is known to eps·|node − P| rather
/// than to eps·|x| (which matters for thin triangles seen from close by).
fn relative<R: Real>(q: &Query<R>) -> Tri<R> {
    let (ax, by) = (q.a.clone() - &q.x, q.b.clone() - &q.y);
    [
        (-q.x.clone(), -q.y.clone()),
        (ax.clone(), -q.y.clone()),
        (ax, by),
    ]
}

/// Accumulate ∫ ξ^m η^n / D² over `tri` for (m, n) = (0,0), (1,0), (0,1), (1,1) (only the
/// first when `all` is false), bisecting until every piece is far from P.
fn accumulate<R: Real>(tri: &Tri<R>, q: &Query<R>, all: bool, depth: u32, acc: &mut [R; 4]) {
    let (diam, _) = diam_width(tri);
    let delta = plane_distance(tri, &R::zero(), &R::zero()).hypot(&q.z);
    let ratio = (delta.clone() / &diam).to_f64();
    if ratio >= PIECE_RATIO || depth >= 48 {
        let z2 = q.z.sqr();
        // moments about P on this piece, then shifted: ξ = x + u, η = y + v
        let mut p = [R::zero(), R::zero(), R::zero(), R::zero()];
        triangle_nodes(tri, order_for_ratio(ratio), |u, v, w| {
            let d = u.sqr() + v.sqr() + &z2;
            let k = w.clone() / d.sqr();
            if all {
                p[1] += k.clone() * u;
                p[2] += k.clone() * v;
                p[3] += k.clone() * u * v;
            }
            p[0] += k;
        });
        if all {
            acc[3] +=
                q.x.clone() * &q.y * &p[0] + q.x.clone() * &p[2] + q.y.clone() * &p[1] + &p[3];
            acc[1] += q.x.clone() * &p[0] + &p[1];
            acc[2] += q.y.clone() * &p[0] + &p[2];
        }
        acc[0] += &p[0];
        return;
    }
    // bisect the longest edge
    let len = |i: usize| {
        let (ax, ay) = &tri[i];
        let (bx, by) = &tri[(i + 1) % 3];
        (bx.clone() - ax).hypot(&(by.clone() - ay))
    };
    let (l0, l1, l2) = (len(0), len(1), len(2));
    let i = if l0 >= l1 && l0 >= l2 {
        0
    } else if l1 >= l2 {
        1
    } else {
        2
    };
    let a = tri[i].clone();
    let b = tri[(i + 1) % 3].clone();
    let c = tri[(i + 2) % 3].clone();
    let m = (
        (a.0.clone() + &b.0).ldexp(-1),
        (a.1.clone() + &b.1).ldexp(-1),
    );
    accumulate(&[a, m.clone(), c.clone()], q, all, depth + 1, acc);
    accumulate(&[m, b, c], q, all, depth + 1, acc);
}

fn integrate<R: Real>(q: &Query<R>, all: bool) -> [R; 4] {
    let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
    accumulate(&relative(q), q, all, 0, &mut acc);
    acc
}

/// The four moments by the Gauss route, if the stable form takes it for this query.
pub fn moments_if_far<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, true);
    Some(Moments { h00, h10, h01, h11 })
}

/// H_{0,0} by the Gauss route, if the stable form takes it for this query.
pub fn h00_if_far<R: Real>(q: &Query<R>) -> Option<R> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, ..] = integrate(q, false);
    Some(h00)
}

/// The Gauss route at any precision, for the tests that check it; `None` unless the f64
/// policy would take it for this point (elsewhere the bisection would not terminate quickly).
pub fn moments_gauss<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    let qf = Query::new(
        q.a.to_f64(),
        q.b.to_f64(),
        q.x.to_f64(),
        q.y.to_f64(),
        q.z.to_f64(),
    );
    if route(&qf) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, true);
    Some(Moments { h00, h10, h01, h11 })
}

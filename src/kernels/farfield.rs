//! Far field: where the closed form cancels, integrate eq. (49) by a Gauss rule instead.
//!
//! For a point at distance δ from Δ (in R³), the edge terms of the closed form are each about
//! (diam/δ) times the result, and for a thin triangle the two long edges cancel to within
//! (width/δ): f64 would lose log₁₀ of those factors in digits. The integrand, on the other
//! hand, is analytic on a neighbourhood of Δ of size ~δ, so a collapsed Gauss product rule
//! converges geometrically once δ ≥ diam. Thin triangles are cut into needle panels until
//! every panel is twice its size from P (a logarithmic number of panels); the panel rules for
//! every weight and p are those of [`super::panels`].
//!
//! Where the closed form's shifted moments or its H_{0,0} edge sum are ill-conditioned (P by
//! Δ: beside a small-angle vertex, just outside an edge at small z), [`refine`] and
//! [`refine_h00`] recompute them, by the polar split of [`super::polar`] where its a-priori
//! cost is small (`REFINE_POLAR_COST`), else by Gauss panels halved towards P.
//!
//! The switch is made only at f64-like precision: at ≥ 128 bits the closed form keeps far more
//! digits than any Gauss order radcol would use, so multiple precision always takes the closed
//! form (which is what makes f64-vs-256-bit comparisons independent here).

use super::panels::{self, PIECE_RATIO, Weights};
use super::query::{Moments, Query};
use super::table::idx;
use crate::precision::Real;

/// Distance ratio δ/diam at and above which a piece is integrated by the Gauss rule.
const FAR_RATIO: f64 = 1.0;
/// A triangle counts as thin when diam/width exceeds this; it then takes the Gauss route once
/// δ ≥ THIN_RATIO·width.
const THIN_ASPECT: f64 = 4.0;
const THIN_RATIO: f64 = 2.0;

type Tri<R> = [(R, R); 3];

/// Distance from (x, y) to the closed triangle (0 inside).
fn plane_distance<R: Real>(t: &Tri<R>, x: &R, y: &R) -> R {
    let (mut pos, mut neg) = (false, false);
    let mut best: Option<R> = None;
    for i in 0..3 {
        let (ax, ay) = &t[i];
        let (bx, by) = &t[(i + 1) % 3];
        let (ex, ey) = (bx.clone() - ax, by.clone() - ay);
        let (px, py) = (x.clone() - ax, y.clone() - ay);
        let cross = ex.clone() * &py - ey.clone() * &px;
        if cross < R::zero() {
            neg = true;
        } else if cross > R::zero() {
            pos = true;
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
    if !(pos && neg) {
        R::zero() // inside or on the boundary, whatever the orientation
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

/// Which route the stable form takes for this query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    ClosedForm,
    /// One Gauss rule on the whole triangle.
    Far,
    /// Thin triangle: needle panels, each integrated by a Gauss rule.
    ThinFar,
}

/// The route the stable form takes (closed form at > 64 bits).
pub fn route<R: Real>(q: &Query<R>) -> Route {
    if !R::FIXED {
        return Route::ClosedForm;
    }
    geometric_route(q)
}

/// δ (distance from P to Δ in R³), diam and width (2·area/diam) of the triangle.
fn shape<R: Real>(q: &Query<R>) -> (f64, f64, f64) {
    let tri = relative(q);
    let (diam, width) = diam_width(&tri);
    let delta = plane_distance(&tri, &R::zero(), &R::zero()).hypot(&q.z);
    (delta.to_f64(), diam.to_f64(), width.to_f64())
}

/// Bits the closed form is expected to lose to cancellation at this point: far away the
/// edge terms cancel like (δ/diam)^k, k ≤ 4 (H_{1,1}), and a thin triangle's long edges to
/// within width/min(δ, diam). Multiple precision adds these as guard bits (the mpmath way:
/// recompute at higher precision rather than trust the working precision).
pub fn cancellation_bits<R: Real>(q: &Query<R>) -> u32 {
    let (delta, diam, width) = shape(q);
    let far = (delta / diam).max(1.0).log2();
    let thin = (delta.min(diam) / width).max(1.0).log2();
    (4.0 * far + 2.0 * thin).ceil().min(2048.0) as u32
}

/// δ_box/diam when the point is far by the bounding-box test, else None.
pub fn far_ratio<R: Real>(q: &Query<R>) -> Option<f64> {
    let Query { a, b, x, y, z } = q.to_f64();
    let diam2 = a * a + b * b;
    let dx = (-x).max(x - a).max(0.0);
    let dy = (-y).max(y - b).max(0.0);
    let d2 = dx * dx + dy * dy + z * z;
    (d2 >= diam2 * (FAR_RATIO * FAR_RATIO)).then(|| (d2 / diam2).sqrt())
}

/// The route by geometry alone (what f64 takes). "Far" is decided on the distance from P to
/// the triangle's bounding box \[0,a\]×\[0,b\] (within `width` of the true distance, and cheap:
/// this test runs on every evaluation); the thin-triangle test, rarer, uses the true distance.
pub fn geometric_route<R: Real>(q: &Query<R>) -> Route {
    if far_ratio(q).is_some() {
        return Route::Far;
    }
    // thin: diam/width = (a² + b²)/(ab) > THIN_ASPECT
    let (a, b) = (q.a.to_f64(), q.b.to_f64());
    if a * a + b * b > THIN_ASPECT * a * b {
        let (delta, _, width) = shape(q);
        if delta >= width * THIN_RATIO {
            return Route::ThinFar;
        }
    }
    Route::ClosedForm
}

/// The standard triangle in coordinates relative to P: (u, v) = (ξ − x, η − y).
fn relative<R: Real>(q: &Query<R>) -> Tri<R> {
    let (ax, by) = (q.a.clone() - &q.x, q.b.clone() - &q.y);
    [
        (-q.x.clone(), -q.y.clone()),
        (ax.clone(), -q.y.clone()),
        (ax, by),
    ]
}

/// Condition number above which a shifted moment (H_{1,0} = x·H_{0,0} + J_{1,0}, and the like)
/// is recomputed by Gauss.
const SHIFT_KAPPA: f64 = 2.0;
/// Panels the shifted-moment recomputation may take (≈ 0.3 µs each in f64); beyond it P is so
/// close that the closed form's moments are kept.
const SHIFT_BUDGET: usize = 64;

/// The closed form builds H_{1,0} = x·H_{0,0} + J_{1,0}, H_{0,1} = y·H_{0,0} + J_{0,1} and
/// H_{1,1} from them (eqs. 55, 61–62). Off the triangle these sums can cancel: their condition
/// number κ = (|x·H00| + |J10|)/|H10| reaches 10–100 beside small-angle vertices and half a
/// diameter or more away (and beside a thin triangle, within a width of it). In f64, where
/// κ > SHIFT_KAPPA for any of the three, the moments are recomputed by the Gauss panels of
/// [`super::panels`] with the weights ξ, η themselves (no shift), unless that would take more
/// than SHIFT_BUDGET panels (P very close to Δ); otherwise they are returned as they are.
/// `j` are the moments about P from the closed form.
pub fn refine_shifted<R: Real>(q: &Query<R>, h: Moments<R>, j: &Moments<R>) -> Moments<R> {
    refine(q, h, j, None)
}

/// Condition number of H_{0,0}'s outside edge sum (Σ|terms|/|sum|) above which f64 takes
/// H_{0,0} from the Gauss panels: beside a small-angle vertex, within a width or two of a
/// thin-ish triangle, it reaches 10–30, and an edge term's few ulps become 1e-14.
pub const EDGE_KAPPA: f64 = 8.0;

/// [`refine_shifted`], and where the closed form's H_{0,0} edge sum is ill-conditioned
/// (`h00_mag`, the magnitude of its terms, above EDGE_KAPPA·|H_{0,0}|) all four moments from
/// the panels, within SHIFT_BUDGET panels.
pub fn refine<R: Real>(
    q: &Query<R>,
    h: Moments<R>,
    j: &Moments<R>,
    h00_mag: Option<&R>,
) -> Moments<R> {
    if !R::FIXED {
        return h;
    }
    if let Some(mag) = h00_mag
        && mag.to_f64() > EDGE_KAPPA * h.h00.to_f64().abs()
    {
        if let Some(t) = polar_if_cheap(q, 2) {
            return bilinear_from(&t, None);
        }
        let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
        if panels::integrate(q, 4, Weights::Bilinear, PIECE_RATIO, SHIFT_BUDGET, &mut acc) {
            let [h00, h10, h01, h11] = acc;
            return Moments { h00, h10, h01, h11 };
        }
        if let Some(t) = polar_beyond_budget(q, 2) {
            return bilinear_from(&t, None);
        }
    }
    let f = |v: &R| v.to_f64().abs();
    let (x, y, h0) = (f(&q.x), f(&q.y), f(&h.h00));
    let k10 = (x * h0 + f(&j.h10)) / f(&h.h10);
    let k01 = (y * h0 + f(&j.h01)) / f(&h.h01);
    let k11 = (x * y * h0 + x * f(&j.h01) + y * f(&j.h10) + f(&j.h11)) / f(&h.h11);
    // NaN κ (a zero moment) does not trigger the fallback
    if !(k10 > SHIFT_KAPPA || k01 > SHIFT_KAPPA || k11 > SHIFT_KAPPA) {
        return h;
    }
    if let Some(t) = polar_if_cheap(q, 2) {
        return bilinear_from(&t, Some(h.h00));
    }
    let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
    if !panels::integrate(q, 4, Weights::Bilinear, PIECE_RATIO, SHIFT_BUDGET, &mut acc) {
        let Some(t) = polar_beyond_budget(q, 2) else {
            return h;
        };
        return bilinear_from(&t, Some(h.h00));
    }
    let [_, h10, h01, h11] = acc;
    // H_{0,0} needs no shift: the closed form's value stays
    Moments {
        h00: h.h00,
        h10,
        h01,
        h11,
    }
}

/// [`super::polar::cost`] at or below which [`refine`] and [`refine_h00`] take the polar split
/// instead of their panels: the split's cost grows about linearly with it (≈ 250 instructions
/// per unit), and at 480 it took 43 µs where the panels took 117 µs (H_{1,0,4} beside a vertex,
/// the same loaded machine); at 600 it is about the panels' 64-panel budget at its cheapest.
const REFINE_POLAR_COST: usize = 600;

/// H_{0,0}, H_{1,0}, H_{0,1}, H_{1,1} from a polar table of degree ≥ 2 (order of
/// [`idx`]), with H_{0,0} given instead where the closed form's value stays.
fn bilinear_from<R: Real>(t: &[f64], h00: Option<R>) -> Moments<R> {
    let g = |m, n| R::from_f64(t[idx(m, n)]);
    Moments {
        h00: h00.unwrap_or_else(|| g(0, 0)),
        h10: g(1, 0),
        h01: g(0, 1),
        h11: g(1, 1),
    }
}

/// The table of degree `deg` (p = 4) by the polar split of [`super::polar`], in f64, where it
/// applies and takes at most `REFINE_POLAR_COST` in its [`super::polar::cost`]: [`refine`] and
/// [`refine_h00`] try it before their panels. The points they recompute lie by Δ (beside a
/// small-angle vertex, within a width of a thin triangle, just outside an edge at small z),
/// where the panels, halved towards P, took up to `SHIFT_BUDGET` = 64 panels (~60 µs); the
/// split about P's foot (or Δ's point nearest to it) has no edge through that point and
/// short τ ranges on the others, typically one or two τ panels per edge (~3 µs).
fn polar_if_cheap<R: Real>(q: &Query<R>, deg: u32) -> Option<Vec<f64>> {
    let qf = q.to_f64();
    if super::polar::cost(&qf)? > REFINE_POLAR_COST {
        return None;
    }
    super::polar::integrate(&qf, 4, deg)
}

/// The polar split at any cost, for [`refine`] and [`refine_h00`] where it was above
/// `REFINE_POLAR_COST` and the panels would take more than `SHIFT_BUDGET`: the closed form
/// they would keep is ill-conditioned there (its κ above `SHIFT_KAPPA` or [`EDGE_KAPPA`]).
/// Beside the 10° vertex (0,0) of a triangle 1.4 across, P 5.5e-9 from it at z = 4.5e-14,
/// the hunter (H_{0,1,4}, budget 20000, seed 202) found the kept closed form off by 2.6e-14
/// (κ₀₁ = 14; the split's cost there is 791, ~1.3× `REFINE_POLAR_COST`): now 4.9e-16.
fn polar_beyond_budget(q: &Query<impl Real>, deg: u32) -> Option<Vec<f64>> {
    super::polar::integrate(&q.to_f64(), 4, deg)
}

/// The Gauss panel route on the whole triangle: one panel when P is far by the bounding-box
/// test, else (thin triangle) panels halved along the needle.
fn integrate<R: Real>(q: &Query<R>, w: Weights) -> Option<[R; 4]> {
    let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
    let slots = w.slots();
    if let Some(ratio) = far_ratio(q) {
        panels::integrate_far(q, 4, w, ratio, &mut acc[..slots]);
        return Some(acc);
    }
    panels::integrate(q, 4, w, PIECE_RATIO, usize::MAX, &mut acc[..slots]).then_some(acc)
}

/// The four moments by the Gauss route, if the stable form takes it for this query.
pub fn moments_if_far<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, Weights::Bilinear)?;
    Some(Moments { h00, h10, h01, h11 })
}

/// H_{0,0} by the Gauss route, if the stable form takes it for this query.
pub fn h00_if_far<R: Real>(q: &Query<R>) -> Option<R> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, ..] = integrate(q, Weights::H00)?;
    Some(h00)
}

/// J_{0,0}, J_{1,0}, J_{0,1}, J_{1,1} (moments of u = ξ − x, v = η − y) by the Gauss route,
/// if the stable form takes it for this query.
pub fn about_p_if_far<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, Weights::AboutP)?;
    Some(Moments { h00, h10, h01, h11 })
}

/// The Gauss route at any precision, for the tests that check it; `None` unless the f64
/// policy would take it for this point.
pub fn moments_gauss<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    let qf = q.to_f64();
    if route(&qf) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, Weights::Bilinear)?;
    Some(Moments { h00, h10, h01, h11 })
}

/// H_{0,0} in f64: the closed form's value `v`, or the panels' where its edge sum (terms of
/// magnitude `mag`) is ill-conditioned (see [`EDGE_KAPPA`]) and the budget allows.
pub fn refine_h00<R: Real>(q: &Query<R>, v: R, mag: &R) -> R {
    if !R::FIXED || mag.to_f64() <= EDGE_KAPPA * v.to_f64().abs() {
        return v;
    }
    if let Some(t) = polar_if_cheap(q, 0) {
        return R::from_f64(t[0]);
    }
    let mut acc = [R::zero()];
    if panels::integrate(q, 4, Weights::H00, PIECE_RATIO, SHIFT_BUDGET, &mut acc) {
        let [h] = acc;
        return h;
    }
    polar_beyond_budget(q, 0).map_or(v, |t| R::from_f64(t[0]))
}

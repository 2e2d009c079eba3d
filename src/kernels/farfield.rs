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
use crate::quadrature::gauss::gauss_legendre;

/// Distance ratio δ/diam at and above which a piece is integrated by the Gauss rule.
const FAR_RATIO: f64 = 1.0;
/// Distance ratio a piece of a bisected (thin) triangle must reach before its Gauss rule.
const PIECE_RATIO: f64 = 2.0;
/// A triangle counts as thin when diam/width exceeds this; it then takes the Gauss route once
/// δ ≥ THIN_RATIO·width.
const THIN_ASPECT: f64 = 4.0;
const THIN_RATIO: f64 = 2.0;

type Tri<R> = [(R, R); 3];

/// Which moments a Gauss evaluation accumulates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Weights {
    /// H_{0,0} only.
    H00,
    /// ξ, η, ξη (the H functions).
    Absolute,
    /// u = ξ − x, v = η − y, uv (moments about P, as the collocation integral needs them).
    AboutP,
}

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
fn far_ratio<R: Real>(q: &Query<R>) -> Option<f64> {
    let (a, b, x, y, z) = (
        q.a.to_f64(),
        q.b.to_f64(),
        q.x.to_f64(),
        q.y.to_f64(),
        q.z.to_f64(),
    );
    let diam2 = a * a + b * b;
    let dx = (-x).max(x - a).max(0.0);
    let dy = (-y).max(y - b).max(0.0);
    let d2 = dx * dx + dy * dy + z * z;
    (d2 >= diam2 * (FAR_RATIO * FAR_RATIO)).then(|| (d2 / diam2).sqrt())
}

/// The route by geometry alone (what f64 takes). "Far" is decided on the distance from P to
/// the triangle's bounding box [0,a]×[0,b] (within `width` of the true distance, and cheap:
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

/// A triangle in unit coordinates (α, β): the point (ξ, η) = (αa, βb). Its vertices relative
/// to P, (fma(α, a, −x), fma(β, b, −y)), are correctly rounded.
type Piece<R> = Tri<R>;

/// The piece's vertices relative to P.
fn rel_vertices<R: Real>(piece: &Piece<R>, q: &Query<R>) -> Tri<R> {
    let (mx, my) = (-q.x.clone(), -q.y.clone());
    let f = |(al, be): &(R, R)| (R::mul_add(al, &q.a, &mx), R::mul_add(be, &q.b, &my));
    [f(&piece[0]), f(&piece[1]), f(&piece[2])]
}

/// The collapsed Gauss product rule on one piece, of the order its distance ratio needs.
fn rule<R: Real>(
    piece: &Piece<R>,
    rel: &Tri<R>,
    ratio: f64,
    q: &Query<R>,
    w: Weights,
    acc: &mut [R; 4],
) {
    {
        let z2 = q.z.sqr();
        let [(u0, v0), _, _] = rel;
        // edge vectors from exact differences of dyadic unit coordinates
        let [(a0, b0), (a1, b1), (a2, b2)] = piece;
        let (au, av) = ((a1.clone() - a0) * &q.a, (b1.clone() - b0) * &q.b);
        let (bu, bv) = ((a2.clone() - a1) * &q.a, (b2.clone() - b1) * &q.b);
        let (x0, y0) = (a0.clone() * &q.a, b0.clone() * &q.b);
        let jac = R::mul_sub(&au, &bv, &av, &bu).abs().ldexp(-2);
        // the weights ξ^m η^n (degree ≤ 2) take two more nodes per direction
        let rule =
            gauss_legendre::<R>(order_for_ratio(ratio) + if w == Weights::H00 { 0 } else { 2 });
        let mut p = [R::zero(), R::zero(), R::zero(), R::zero()];
        for (xs, ws) in rule {
            let s = (R::one() + xs).ldexp(-1);
            let ws = ws.clone() * &s * &jac;
            for (xt, wt) in rule {
                let t = (R::one() + xt).ldexp(-1);
                let st = s.clone() * &t;
                let (du, dv) = (
                    s.clone() * &au + st.clone() * &bu,
                    s.clone() * &av + st.clone() * &bv,
                );
                let (u, v) = (u0.clone() + &du, v0.clone() + &dv);
                let d = u.sqr() + v.sqr() + &z2;
                let k = ws.clone() * wt / d.sqr();
                if w == Weights::AboutP {
                    p[1] += k.clone() * &u;
                    p[2] += k.clone() * &v;
                    p[3] += k.clone() * &u * &v;
                } else if w == Weights::Absolute {
                    let (xi, eta) = (x0.clone() + du, y0.clone() + dv);
                    p[1] += k.clone() * &xi;
                    p[2] += k.clone() * &eta;
                    p[3] += k.clone() * xi * eta;
                }
                p[0] += k;
            }
        }
        for (a, v) in acc.iter_mut().zip(p) {
            *a += v;
        }
    }
}

/// Thin route. The triangle is a needle from its apex A (V0 = (0,0) when b ≤ a, V2 = (a,b)
/// when a < b) over its short base B₁B₂: q = A + r·[E₁ + t·E₂], E₁ = B₁ − A, E₂ = B₂ − B₁,
/// r, t ∈ [0, 1], dS = r·|E₁ × E₂| dr dt. Panels [r₀, r₁] (dyadic, so exact) are halved until
/// each is at least PIECE_RATIO times its size away from P: about 2·log₂(diam/δ) panels.
/// Nodes are placed relative to P from the panel's start, fma(r₀, E₁, A − P), plus offsets of
/// the panel's size, so a node near P is known to eps·|node − P|.
///
/// (An earlier version bisected triangles: longest-edge bisection keeps a needle's aspect at
/// every scale, so covering the patch of size z around P took ~10⁵ pieces for b/a = 1e-6 —
/// 35 ms per call and 2e-14 of accumulated rounding.)
fn thin_integrate<R: Real>(q: &Query<R>, w: Weights) -> [R; 4] {
    let (zero, one) = (R::zero(), R::one());
    let tall = q.a < q.b;
    let (apex, e1, e2) = if tall {
        (
            (q.a.clone(), q.b.clone()),
            (-q.a.clone(), -q.b.clone()),
            (q.a.clone(), zero.clone()),
        )
    } else {
        (
            (zero.clone(), zero.clone()),
            (q.a.clone(), zero.clone()),
            (zero.clone(), q.b.clone()),
        )
    };
    let apex_rel = (apex.0.clone() - &q.x, apex.1.clone() - &q.y);
    let ctx = Needle {
        apex,
        apex_rel,
        e1,
        e2,
    };
    let mut acc = [zero.clone(), zero.clone(), zero.clone(), zero.clone()];
    panel(&ctx, q, w, &zero, &one, 0, &mut acc);
    acc
}

struct Needle<R> {
    apex: (R, R),
    apex_rel: (R, R),
    e1: (R, R),
    e2: (R, R),
}

impl<R: Real> Needle<R> {
    /// The point at (r, t) relative to P, formed as fma(r, E₁, A − P) + r·t·E₂.
    fn rel(&self, r: &R, t: &R) -> (R, R) {
        let rt = r.clone() * t;
        (
            R::mul_add(r, &self.e1.0, &self.apex_rel.0) + rt.clone() * &self.e2.0,
            R::mul_add(r, &self.e1.1, &self.apex_rel.1) + rt * &self.e2.1,
        )
    }
}

fn panel<R: Real>(
    n: &Needle<R>,
    q: &Query<R>,
    w: Weights,
    r0: &R,
    r1: &R,
    depth: u32,
    acc: &mut [R; 4],
) {
    let (zero, one) = (R::zero(), R::one());
    let c = [
        n.rel(r0, &zero),
        n.rel(r0, &one),
        n.rel(r1, &zero),
        n.rel(r1, &one),
    ];
    let t1 = [c[0].clone(), c[2].clone(), c[3].clone()];
    let t2 = [c[0].clone(), c[3].clone(), c[1].clone()];
    let dist = |t: &Tri<R>| plane_distance(t, &zero, &zero);
    let delta = dist(&t1).min(dist(&t2)).hypot(&q.z);
    // the panel's length along the needle decides; across it the panel is at most the base
    // wide, and the route was taken only where δ ≥ THIN_RATIO·width (n_t below covers that)
    let len = (r1.clone() - r0) * n.e1.0.hypot(&n.e1.1);
    let ratio = (delta.clone() / &len).to_f64();
    if ratio < PIECE_RATIO && depth < 56 {
        let mid = (r0.clone() + r1).ldexp(-1);
        panel(n, q, w, r0, &mid, depth + 1, acc);
        panel(n, q, w, &mid, r1, depth + 1, acc);
        return;
    }
    // across the needle the panel is only r₁|E₂| wide: fewer nodes suffice there
    let base = n.e2.0.hypot(&n.e2.1) * r1;
    let extra = if w == Weights::H00 { 0 } else { 2 };
    let nr = order_for_ratio(ratio) + extra;
    let nt = order_for_ratio(ratio.max((delta / base).to_f64())) + extra;
    let (rule_r, rule_t) = (gauss_legendre::<R>(nr), gauss_legendre::<R>(nt));
    let z2 = q.z.sqr();
    let dr = r1.clone() - r0;
    let cross = R::mul_sub(&n.e1.0, &n.e2.1, &n.e1.1, &n.e2.0).abs();
    let start = (
        R::mul_add(r0, &n.e1.0, &n.apex_rel.0),
        R::mul_add(r0, &n.e1.1, &n.apex_rel.1),
    );
    let mut p = [zero.clone(), zero.clone(), zero.clone(), zero];
    for (xs, ws) in rule_r {
        let sig = (R::one() + xs).ldexp(-1);
        let off = dr.clone() * &sig; // r − r₀
        let r = r0.clone() + &off;
        let wr = ws.clone() * &r * &dr * &cross;
        let base_u = start.0.clone() + off.clone() * &n.e1.0;
        let base_v = start.1.clone() + off * &n.e1.1;
        for (xt, wt) in rule_t {
            let t = (R::one() + xt).ldexp(-1);
            let rt = r.clone() * &t;
            let u = base_u.clone() + rt.clone() * &n.e2.0;
            let v = base_v.clone() + rt.clone() * &n.e2.1;
            let d = u.sqr() + v.sqr() + &z2;
            let k = (wr.clone() * wt).ldexp(-2) / d.sqr();
            match w {
                Weights::AboutP => {
                    p[1] += k.clone() * &u;
                    p[2] += k.clone() * &v;
                    p[3] += k.clone() * &u * &v;
                }
                Weights::Absolute => {
                    let xi = n.apex.0.clone() + r.clone() * &n.e1.0 + rt.clone() * &n.e2.0;
                    let eta = n.apex.1.clone() + r.clone() * &n.e1.1 + rt * &n.e2.1;
                    p[1] += k.clone() * &xi;
                    p[2] += k.clone() * &eta;
                    p[3] += k.clone() * xi * eta;
                }
                Weights::H00 => {}
            }
            p[0] += k;
        }
    }
    for (a, v) in acc.iter_mut().zip(p) {
        *a += v;
    }
}

/// Gauss by longest-edge bisection of a round triangle (aspect ≤ THIN_ASPECT) until every
/// piece is PIECE_RATIO of its size from P. Used where the closed form's moments are formed by
/// an ill-conditioned shift (see [`refine_shifted`]); P is then outside Δ, and the number of
/// pieces grows like log(diam/δ).
/// Returns false (and stops) if a piece would need more than 24 levels: P is then so close
/// that the closed form's moments are kept.
fn bisect_round<R: Real>(
    piece: &Piece<R>,
    q: &Query<R>,
    w: Weights,
    depth: u32,
    acc: &mut [R; 4],
) -> bool {
    let rel = rel_vertices(piece, q);
    let (diam, _) = diam_width(&rel);
    let delta = plane_distance(&rel, &R::zero(), &R::zero()).hypot(&q.z);
    let ratio = (delta / &diam).to_f64();
    if ratio >= PIECE_RATIO {
        rule(piece, &rel, ratio, q, w, acc);
        return true;
    }
    if depth >= 24 {
        return false;
    }
    let len = |i: usize| {
        let (ax, ay) = &rel[i];
        let (bx, by) = &rel[(i + 1) % 3];
        (bx.clone() - ax).hypot(&(by.clone() - ay))
    };
    let l = [len(0), len(1), len(2)];
    let i = if l[0] >= l[1] && l[0] >= l[2] {
        0
    } else if l[1] >= l[2] {
        1
    } else {
        2
    };
    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
    let m = (
        (piece[i].0.clone() + &piece[j].0).ldexp(-1),
        (piece[i].1.clone() + &piece[j].1).ldexp(-1),
    );
    bisect_round(
        &[piece[i].clone(), m.clone(), piece[k].clone()],
        q,
        w,
        depth + 1,
        acc,
    ) && bisect_round(
        &[m, piece[j].clone(), piece[k].clone()],
        q,
        w,
        depth + 1,
        acc,
    )
}

/// Condition number above which a shifted moment (H_{1,0} = x·H_{0,0} + J_{1,0}, and the like)
/// is recomputed by Gauss.
const SHIFT_KAPPA: f64 = 2.0;

/// The closed form builds H_{1,0} = x·H_{0,0} + J_{1,0}, H_{0,1} = y·H_{0,0} + J_{0,1} and
/// H_{1,1} from them (eqs. 55, 61–62). Off the triangle these sums can cancel: their condition
/// number κ = (|x·H00| + |J10|)/|H10| reaches 10–100 beside small-angle vertices and half a
/// diameter or more away. In f64, where κ > SHIFT_KAPPA for any of the three and the triangle
/// is round, the moments are recomputed by Gauss with the weights ξ, η themselves (no shift);
/// otherwise they are returned as they are. `j` are the moments about P from the closed form.
pub fn refine_shifted<R: Real>(q: &Query<R>, h: Moments<R>, j: &Moments<R>) -> Moments<R> {
    if R::precision_bits() > 64 {
        return h;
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
    let (a, b) = (q.a.to_f64(), q.b.to_f64());
    if a * a + b * b > THIN_ASPECT * a * b {
        return h; // thin: bisection would not terminate quickly (see thin_integrate)
    }
    let unit = [
        (R::zero(), R::zero()),
        (R::one(), R::zero()),
        (R::one(), R::one()),
    ];
    let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
    if !bisect_round(&unit, q, Weights::Absolute, 0, &mut acc) {
        return h;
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

fn integrate<R: Real>(q: &Query<R>, w: Weights) -> [R; 4] {
    let mut acc = [R::zero(), R::zero(), R::zero(), R::zero()];
    let unit = [
        (R::zero(), R::zero()),
        (R::one(), R::zero()),
        (R::one(), R::one()),
    ];
    if let Some(ratio) = far_ratio(q) {
        // one piece, no bisection: the order from the bounding-box distance (≤ the true one)
        rule(&unit, &rel_vertices(&unit, q), ratio, q, w, &mut acc);
    } else {
        return thin_integrate(q, w);
    }
    acc
}

/// The four moments by the Gauss route, if the stable form takes it for this query.
pub fn moments_if_far<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, Weights::Absolute);
    Some(Moments { h00, h10, h01, h11 })
}

/// H_{0,0} by the Gauss route, if the stable form takes it for this query.
pub fn h00_if_far<R: Real>(q: &Query<R>) -> Option<R> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, ..] = integrate(q, Weights::H00);
    Some(h00)
}

/// J_{0,0}, J_{1,0}, J_{0,1}, J_{1,1} (moments of u = ξ − x, v = η − y) by the Gauss route,
/// if the stable form takes it for this query.
pub fn about_p_if_far<R: Real>(q: &Query<R>) -> Option<Moments<R>> {
    if route(q) == Route::ClosedForm {
        return None;
    }
    let [h00, h10, h01, h11] = integrate(q, Weights::AboutP);
    Some(Moments { h00, h10, h01, h11 })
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
    let [h00, h10, h01, h11] = integrate(q, Weights::Absolute);
    Some(Moments { h00, h10, h01, h11 })
}

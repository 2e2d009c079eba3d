//! An f64 route for H_{m,n,p} (p = 4, m + n ≤ 4; p = 2, m + n ≤ 2), a sum of positive terms,
//! for the points where the closed forms of [`super::recursion`] and [`super::h2`] cancel
//! (P over a thin triangle, where the long edges' terms of J₂₀ − J₀₂ cancel; P over or by the
//! vertex (0,0) at small z, where the recursion multiplies by x against moments of size a):
//! the polar split of Δ about the foot F = (x, y) of P when F lies in the closed triangle and
//! z > 0, and about the point F' of Δ nearest to F when F lies outside ([`outside`], z ≥ 0).
//! (`polar::calls` counts the entries, for the cost bench's per-route statistics.)
//! The dispatcher tries it before the Gauss panels and MPFR wherever the closed forms' error
//! estimate exceeds 1e-14.
//!
//! # The split
//!
//! With F inside, Δ is the union of the sub-triangles (F, e) over its three edges e. In the
//! frame of [`super::edges`] (edge point Q(t) = F + hν + tτ, h ≥ 0 the distance from F to the
//! edge line, t₁ ≤ t ≤ t₂) a point of (F, e) is F + σ(Q(t) − F), σ ∈ [0, 1], with
//! dA = h σ dσ dt and |Q(t) − F|² = r² = h² + t². So
//!
//! ```text
//! H_{m,n,p} = Σ_e h ∫_{t₁}^{t₂} I_{m,n}(t) dt,
//! I_{m,n}(t) = ∫₀¹ σ ξ^m η^n / (σ² r² + z²)^{p/2} dσ,   ξ = x + σu, η = y + σv, (u, v) = Q − F,
//! ```
//!
//! every integrand non-negative: nothing cancels between edges or between nodes.
//!
//! # The radial integral
//!
//! - r ≥ 4z: ξ^m η^n expanded in σ times the moments M_k = ∫₀¹ σ^{k+1}/(σ²r² + z²)^{p/2} dσ in
//!   closed form (α = z/r ≤ ¼, λ = ln(1 + 1/α²)):
//!   p = 2: M₀ = λ/(2r²), M₁ = (1 − α atan(1/α))/r², M_k = 1/(k r²) − α² M_{k−2};
//!   p = 4: M₀ = 1/(2z²(r² + z²)), M₁ = (atan(1/α) − α/(1 + α²))/(2r³z),
//!   M_k = M^{(2)}_{k−2}/r² − α² M_{k−2}.
//!   Each subtraction takes away at most a fraction α²·O(λ) ≤ 0.1 of the first term. The σ
//!   expansion of ξ^m has mixed signs only where u < 0, and then |u| ≤ x (Q is in Δ, ξ_Q ≥ 0), so
//!   its terms are at most 2^m times the value where the weight sits (σ ≲ 1/4 for r ≥ 4z).
//! - 2z ≤ r < 4z: the same closed forms where the σ-expansion's condition number
//!   Σ|terms|/Σ terms is ≤ 2 (`COND_NEAR`; α ≤ ½, the subtractions take away at most about
//!   half of their first terms: against 40-digit quadrature within 8.6e-16 on random rays);
//!   else, and at r < 2z:
//! - Gauss–Legendre in σ with ξ = (1 − σ)x + σξ_Q formed from non-negative terms.
//!   The integrand's poles are at σ = ±iz/r, |z/r| > ¼; the order comes from the Bernstein
//!   ellipse through the pole (`pole_order`: ρ^(−2n) ≤ 1e-20, plus nodes for the
//!   polynomial weight), on [0, 1], or on [0, ¼] and [¼, 1] where one panel would need more
//!   than `SPLIT_ORDER` nodes (`sigma_panels`).
//!
//! # Along the edge
//!
//! I(t) is analytic in t except where σ²r² + z² = 0 for some σ ∈ [0, 1], i.e. on the cuts
//! t = ±i·c, c ≥ s = √(h² + z²), and the polynomial factors are entire. With t = s sinh τ the
//! cuts lie on Im τ = ±π/2 (r² + z² = s² cosh²τ), whatever h and z are; the τ range
//! [asinh(t₁/s), asinh(t₂/s)] is cut into panels of half-length ≤ 1.25 with a 20-point Gauss
//! rule each: Bernstein parameter 2.86 (ellipse through ±iπ/2), error ≲ 2.7⁻⁴⁰ ≈ 6e-18 times
//! the integrand's size on the ρ = 2.7 ellipse, where h·I·dt/dτ is at most ~9 times its
//! real-axis size (1/|cosh τ| at Im τ = 1.46). A shorter panel (an edge whose τ range is
//! short) takes fewer nodes, for the same bound on the ellipse of the same imaginary
//! semi-axis 1.46 (`tau_order`: 6–19 nodes below half-length 1.1). This is the geometric grading towards the foot of the
//! perpendicular from F that the edge terms need: the panel count grows like ln(len/s).
//!
//! # Thin triangles: the polar part and the pieces beyond
//!
//! On a thin flat triangle (b ≤ a/16) with F inside, the long edges' τ ranges are
//! ~2 ln(len/s) each, ~400 τ nodes of closed-form rays for s ~1e-5 of a length 0.1. There the
//! split covers only the part |ξ − x| ≤ W, W = 8·max(θx, z) (θx the local width): a
//! quadrilateral (or a triangle at the apex) whose edges are the long edges' stretches
//! within W and the cuts ξ = x ∓ W. The pieces beyond, where P is ≥ 8 local widths or
//! heights away, take a tensor Gauss rule (`far_piece`): η = θξ·t, t ∈ [0, 1] inside, and
//! outside u = ln(|ξ − x|/W) in panels of length ≤ 2 whose orders come from the distance of
//! the integrand's singularities (all within √((1 + 4θ²)θ²x² + z²) of x) in u, as in the
//! needle route of [`super::needle`]. Every term is positive.
//!
//! # Foot outside Δ: the radial moments
//!
//! Outside ([`outside`]) a ray from F' to Q = F' + w, r = |w|, has D(σ) = r²σ² + 2gσ + c with
//! d = F' − F, g = d·w ≥ 0 (F' is Δ's nearest point, so Q ∈ Δ lies on the far side of the
//! supporting line through F'), c = d² + z², and r²c − g² = (d × w)² + z²r² ≥ 0 (Lagrange's
//! identity, which gives it without cancellation). With s = σS, S = r/√c, γ = g/(r√c) = cos θ,
//! ω = sin θ (θ ∈ [0, π/2]) and Q(s) = s² + 2γs + 1 (roots on |s| = 1, Re s ≤ 0), the moments
//! are M_k = ∫₀¹ σ^{k+1}/D^{p/2} = c^{−p/2} S^{−(k+2)} K_{k+1}, K_j = ∫₀^S s^j/Q^{p/2} ds. For
//! S ≥ 8 (`S_CLOSED`) they are taken in closed form (`outside_moments`):
//! - p = 2: K₀ = A·atan(ωA)/(ωA), A = S/(1 + γS) (the difference of two arctangents as one,
//!   smooth as ω → 0); K₁ = ½ ln Q(S) − γK₀; K_j = S^{j−1}/(j−1) − 2γK_{j−1} − K_{j−2}.
//! - p = 4: K₁, K₂ are their values on [0, ∞), (sin θ − θ cos θ)/(2 sin³θ) and
//!   (θ − sin θ cos θ)/(2 sin³θ) (numerators as power series in θ, no cancellation as θ → 0),
//!   less the tails ∫_S^∞, which s = 1/t turns into ∫₀^{1/S} t/Q(t)² and ∫₀^{1/S} 1/Q(t)²
//!   (6-point Gauss: Bernstein parameter ≥ 33 on [0, ⅛]); then
//!   K_j = K^{(p=2)}_{j−2} − 2γK_{j−1} − K_{j−2} (from Q/Q² = 1/Q).
//!
//! Every subtraction here takes away a bounded fraction of the first term once S ≥ 8 (at
//! S = 4 the z = 0, γ = 1 rays lost 1e-14 in tests/polar.rs). The check is the values they
//! make: tests/polar.rs compares 224 outside tables with 512-bit MPFR closed forms. The expansion
//! of ξ^m η^n in σ that multiplies the moments is accepted only where its condition number
//! Σ|terms|/Σ terms is ≤ 8 (`COND_MAX`); rays below S = 8 or beyond that condition take the
//! Gauss panels of `outside_gauss`. On the sliver of the edge through F' (F' off its line
//! by rounding) g is slightly negative, −h·|d|: it is kept (clamping it to 0 cost 1e-15 near
//! the hypotenuse), and rays with 1 + γS < ¾ go to the Gauss panels.
//!
//! # Cost
//!
//! The work is per τ node: one radial integral (closed-form moments: two or three elementary
//! functions; or a Gauss rule of 20–50 σ nodes on the short rays), times the weights'
//! products. Three things keep it down:
//! - [`integrate_one`] accumulates one weight ξ^m η^n (the per-value entry points' value),
//!   not the 15 of a degree-4 table: on the radial Gauss nodes one product instead of 15, on
//!   the closed-form rays one expansion of ≤ 9 terms instead of 15 of up to 25 (2–3× on the
//!   worst tables of `benches/h_cost.rs`). The nodes are the table's, and so are the
//!   products, term for term, except that a ray outside Δ (or one at 2z ≤ r < 4z inside)
//!   takes its closed-form moments where this one output's σ-expansion is within `COND_MAX`
//!   (`COND_NEAR`) (the table asks it of all), and that the pieces beyond a thin
//!   triangle's polar part multiply ξ^m once per outer node.
//! - sinh τ and cosh τ come from one expm1(|τ|) (e^|τ| ≥ 1 keeps its digits in
//!   expm1 + 1; from expm1(τ) at τ < 0 the reciprocal lost them: 1.8e-13 in tests/polar.rs).
//! - [`cost`] estimates the work before it is done (τ nodes, with short rays weighted as
//!   [`GAUSS_RAY_COST`] closed-form ones), so that the callers that have another route take
//!   this one only where it is the cheaper: the needle route (P over a needle's apex at
//!   z = 1e-13: 14 τ panels of the needle route, ~100 µs, against one edge of one τ panel
//!   here, ~3 µs) and the shifted-moment panels of [`super::farfield`] (P just outside an
//!   edge at small z: up to 64 panels, ~60 µs, against two short edges here).
//!
//! What stays expensive: a thin triangle with F inside it near both long edges at a height
//! z comparable to the width (rays within 2z of F take σ rules of 20–40 nodes), and F
//! outside at a distance d comparable to the edges (rays shorter than 8d take σ rules).
//! The τ rule itself is at its bound (the cuts lie on Im τ = ±π/2 at every Re τ, so longer
//! panels gain ≤ 16 %). Tall thin triangles (a ≪ b) still take the split on the whole
//! triangle.

use super::edges::Edges;
use super::query::Query;
use super::table::{idx, table_len};
use crate::quadrature::gauss::gauss_legendre;

/// Gauss order per τ panel along an edge.
const N_T: usize = 20;
/// Largest half-length of a τ panel.
const TAU_HALF: f64 = 1.25;
/// Least c = d² + z² (at scale ~1) the split outside Δ takes: its σ panels grow by 4× from
/// √c, so their number grows like log₄(1/√c), and below ~1e-154 the powers of D underflow.
/// A point closer than 10⁻³⁰ diameters to Δ without being over it goes to the next route.
const MIN_OUTSIDE_C: f64 = 1e-60;
/// r/z at and above which the radial moments are taken in closed form.
const RHO_CLOSED: f64 = 4.0;

thread_local! {
    static CALLS: super::counters::RouteCounter =
        const { super::counters::RouteCounter::new() };
}

/// How many times this thread has entered the split with the foot inside Δ and outside it
/// (for per-route cost statistics, like `kernels::mpfr_fallbacks`: read before and after an
/// evaluation; one `Cell` increment per entry, on a route that costs microseconds).
pub fn calls() -> (u64, u64) {
    CALLS.with(|c| c.get())
}

fn count(i: usize) {
    CALLS.with(|c| c.bump(i));
}

/// True when the route applies: F in the closed triangle (every edge's h ≥ 0) and z > 0 finite.
pub fn applies(q: &Query<f64>, e: &Edges<f64>) -> bool {
    q.z > 0.0 && q.z.is_finite() && e.edges.iter().all(|ed| ed.h >= 0.0)
}

/// H_{m,n,p} for every m + n ≤ deg (order of [`idx`]) by the polar split, or `None` where it
/// does not apply ([`applies`]). p = 2 (deg ≤ 2) or p = 4 (deg ≤ 4); input validated and at
/// scale ~1 ([`super::scale`]).
pub fn integrate(q: &Query<f64>, p: u32, deg: u32) -> Option<Vec<f64>> {
    // every output is an H_{m,n,p} > 0: a non-finite or non-positive sum (an underflowed
    // distance, say) is no value, and the caller's next route takes the point
    integrate_split(q, p, Sel::Table(deg)).filter(|v| v.iter().all(|h| h.is_finite() && *h > 0.0))
}

/// H_{m,n,p} alone (m + n ≤ 4 for p = 4, ≤ 2 for p = 2) by the split of [`integrate`]: the
/// same nodes as the table of degree m + n, with only this weight's products (the per-value
/// entry points' route; a ray outside Δ takes its closed-form moments where this one
/// output's condition number allows, see `COND_MAX`).
pub fn integrate_one(q: &Query<f64>, p: u32, m: u32, n: u32) -> Option<f64> {
    integrate_split(q, p, Sel::One(m, n))
        .map(|v| v[0])
        .filter(|h| h.is_finite() && *h > 0.0)
}

/// An a-priori cost of [`integrate`] at `q` in closed-form rays, or `None` where the split
/// does not apply: cheap (three asinh pairs per call), for the callers that choose between
/// this route and another. It counts the τ nodes along the edges (`tau_panels`), and each
/// node whose ray is short (r < 2z with the foot inside, r < 8√c outside: the rays that take
/// Gauss panels in σ, 20–50 nodes) as [`GAUSS_RAY_COST`] closed-form rays: the share of such
/// nodes on an edge is estimated as the share of its τ range within that radius of the
/// foot of the perpendicular (the nodes are spread about evenly in τ). On a thin triangle
/// split into a polar part and pieces beyond, it counts the polar part's edges and the
/// pieces' tensor nodes at `FAR_NODE_COST` each.
pub fn cost(q: &Query<f64>) -> Option<usize> {
    let e = Edges::new(q);
    // per edge: τ nodes, and the τ range where rays are shorter than `rmax`
    let count_edges = |edges: &[super::edges::Edge<f64>], c: f64, rmax: f64| {
        let mut total = 0.0;
        for ed in edges.iter().filter(|ed| ed.h != 0.0) {
            let s = (ed.h * ed.h + c).sqrt();
            let (ta, tb) = ((ed.t1 / s).asinh(), (ed.t2 / s).asinh());
            if tb.is_nan() || ta.is_nan() || tb <= ta {
                continue;
            }
            let panels = ((tb - ta) / (2.0 * TAU_HALF)).ceil().max(1.0);
            let nodes = panels * tau_order((tb - ta) / (2.0 * panels)) as f64;
            let tmax2 = rmax * rmax - ed.h * ed.h;
            let short = if tmax2 > 0.0 {
                let tg = (tmax2.sqrt() / s).asinh();
                (tb.min(tg) - ta.max(-tg)).max(0.0) / (tb - ta)
            } else {
                0.0
            };
            total += nodes * (1.0 + short * (GAUSS_RAY_COST - 1.0));
        }
        total
    };
    if applies(q, &e) {
        let plan = inside_plan(q, &e);
        let mut total = count_edges(&plan.edges[..plan.n_edges], q.z * q.z, RHO_NEAR * q.z);
        for fp in plan.far.iter().flatten() {
            far_panels(q, fp, 4, |_, _, nr, nt| {
                total += (nr * nt) as f64 * FAR_NODE_COST;
            });
        }
        return Some(total.ceil() as usize);
    }
    let (fx, fy, _, _, c) = outside_foot(q)?;
    let ep = Edges::new(&Query::new(q.a, q.b, fx, fy, 0.0));
    Some(count_edges(&ep.edges, c, S_CLOSED * c.sqrt()).ceil() as usize)
}

/// What one node of [`far_piece`] costs in closed-form rays, for [`cost`] (a division and a
/// few products, against a closed-form ray's two or three elementary functions).
const FAR_NODE_COST: f64 = 1.0 / 16.0;

/// The split about Δ's nearest point F' = (fx, fy) to the foot F outside Δ: (fx, fy, dx, dy,
/// c) with (dx, dy) = F' − F and c = |F' − F|² + z², or `None` where [`outside`] does not
/// apply (z not finite or negative, c beyond `[MIN_OUTSIDE_C, f64::MAX]`).
fn outside_foot(q: &Query<f64>) -> Option<(f64, f64, f64, f64, f64)> {
    if !(q.z >= 0.0 && q.z.is_finite()) {
        return None;
    }
    let (fx, fy) = nearest(q);
    let (dx, dy) = (fx - q.x, fy - q.y);
    let c = dx * dx + dy * dy + q.z * q.z;
    if !(MIN_OUTSIDE_C..=f64::MAX).contains(&c) {
        return None;
    }
    Some((fx, fy, dx, dy, c))
}

/// What one ray by Gauss in σ costs in closed-form rays, for [`cost`] (measured roughly: a
/// closed-form ray evaluates two or three elementary functions, a Gauss ray 20–50 σ nodes of
/// a division and a few products each).
pub const GAUSS_RAY_COST: f64 = 8.0;

/// [`cost`] at or below which the callers that have another route (the needle route, the far
/// field's shifted-moment panels) take the split instead: four τ panels of closed-form rays,
/// or fewer with short rays, a few µs at degree 4 where the alternatives' worst took
/// 60–100 µs.
pub const CHEAP_COST: usize = 100;

/// Which outputs a split accumulates: the table ξ^m η^n of every m + n ≤ deg (order of
/// [`idx`]), or one of them (one slot).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sel {
    Table(u32),
    One(u32, u32),
}

impl Sel {
    fn len(self) -> usize {
        match self {
            Sel::Table(d) => table_len(d),
            Sel::One(..) => 1,
        }
    }
    fn degree(self) -> u32 {
        match self {
            Sel::Table(d) => d,
            Sel::One(m, n) => m + n,
        }
    }
}

/// [`integrate`] without the check of its outputs.
fn integrate_split(q: &Query<f64>, p: u32, sel: Sel) -> Option<Vec<f64>> {
    let deg = sel.degree();
    debug_assert!((p == 2 && deg <= 2) || (p == 4 && deg <= 4));
    let e = Edges::new(q);
    if !applies(q, &e) {
        return outside_sel(q, &e, p, sel);
    }
    count(0);
    let (x, y, z) = (q.x, q.y, q.z);
    let z2 = z * z;
    let len = sel.len();
    let mut acc = vec![0.0; len];
    let mut tmp = vec![0.0; len];
    // summed per τ panel, then over panels
    let mut pan = vec![0.0; len];
    let plan = inside_plan(q, &e);
    for ed in &plan.edges[..plan.n_edges] {
        let h = ed.h;
        if h == 0.0 {
            // a degenerate sub-triangle: F on this edge's line
            continue;
        }
        tau_panels(
            ed.t1,
            ed.t2,
            h.hypot(z),
            &mut acc,
            &mut pan,
            |t, dt, pan| {
                let u = h * ed.nu_u + t * ed.tau_u;
                let v = h * ed.nu_v + t * ed.tau_v;
                let r2 = h * h + t * t;
                radial(x, y, u, v, r2, z, z2, p, sel, &mut tmp);
                let f = h * dt;
                for (a, b) in pan.iter_mut().zip(&tmp) {
                    *a += f * b;
                }
            },
        );
    }
    for fp in plan.far.iter().flatten() {
        far_piece(q, p, sel, fp, &mut acc, &mut pan);
    }
    Some(acc)
}

/// Thin flat triangles (b ≤ `SPLIT_THETA`·a) with F inside: the polar split covers the part
/// |ξ − x| ≤ W only, W = `SPLIT_K`·max(θx, z) (θ = b/a, θx the width at F), and the two
/// pieces beyond ([`far_piece`]) take a tensor Gauss rule graded in ln|ξ − x|.
const SPLIT_THETA: f64 = 1.0 / 16.0;
/// The half-width of the polar part in local widths (or heights z), see [`SPLIT_THETA`].
const SPLIT_K: f64 = 8.0;
/// Largest panel length in u = ln(e/e₀) of [`far_piece`] (a factor e² in e).
const FAR_LEN: f64 = 2.0;

/// One piece of a thin triangle beyond the polar part: ξ = x + side·e, e ∈ `[e0, e1]`.
#[derive(Clone, Copy, Debug)]
struct FarPiece {
    side: f64,
    e0: f64,
    e1: f64,
}

/// The polygon about F that an inside split integrates in polar form (its edges in the frame
/// of [`Edges`]: the triangle's three, or the part |ξ − x| ≤ W of a thin one with its two
/// cuts) and the pieces beyond it.
struct InsidePlan {
    edges: [super::edges::Edge<f64>; 4],
    n_edges: usize,
    far: [Option<FarPiece>; 2],
}

/// The plan of an inside split at `q` (F in the closed triangle, `e` its edges).
fn inside_plan(q: &Query<f64>, e: &Edges<f64>) -> InsidePlan {
    let [bottom, vertical, hyp] = e.edges.clone();
    let whole = InsidePlan {
        edges: [bottom.clone(), vertical.clone(), hyp.clone(), hyp.clone()],
        n_edges: 3,
        far: [None, None],
    };
    let (a, b, x, y, z) = (q.a, q.b, q.x, q.y, q.z);
    if b.is_nan() || b > SPLIT_THETA * a {
        return whole;
    }
    let theta = b / a;
    let w = SPLIT_K * (theta * x).max(z);
    let left = x > 2.0 * w;
    let right = a - x > 2.0 * w;
    if !(left || right) || w.is_nan() || w <= 0.0 {
        return whole;
    }
    let il = 1.0 / a.hypot(b);
    // the cuts ξl = x − hl, ξr = x + hr with hl, hr formed from the rounded cut abscissae
    // (x − ξl is exact, ξl ∈ (x/2, x); ξr − x is exact or off by eps·w), so that the polar
    // part and the pieces share their boundary
    let xl = x - w;
    let hl = x - xl;
    let xr = x + w;
    let hr = xr - x;
    let top = |xi: f64| theta * xi;
    let mut edges = [bottom.clone(), vertical.clone(), hyp.clone(), hyp.clone()];
    let mut n = 0;
    let mut bot = bottom;
    if left {
        bot.t1 = -hl;
    }
    if right {
        bot.t2 = hr;
    }
    edges[n] = bot;
    n += 1;
    if right {
        edges[n] = super::edges::Edge {
            h: hr,
            t1: -y,
            t2: top(xr) - y,
            len: top(xr),
            ..vertical
        };
    } else {
        edges[n] = vertical;
    }
    n += 1;
    let mut hy = hyp;
    // t along the hypotenuse (τ = −(a, b)/l) at its point above ξ = x + d: −(a·d + b·(θξ − y))/l
    if right {
        hy.t1 = -(a * hr + b * (top(xr) - y)) * il;
    }
    if left {
        hy.t2 = (a * hl - b * (top(xl) - y)) * il;
    }
    edges[n] = hy;
    n += 1;
    if left {
        edges[n] = super::edges::Edge {
            nu_u: -1.0,
            nu_v: 0.0,
            tau_u: 0.0,
            tau_v: -1.0,
            h: hl,
            t1: y - top(xl),
            t2: y,
            len: top(xl),
        };
        n += 1;
    }
    InsidePlan {
        edges,
        n_edges: n,
        far: [
            left.then_some(FarPiece {
                side: -1.0,
                e0: hl,
                e1: x,
            }),
            right.then_some(FarPiece {
                side: 1.0,
                e0: hr,
                e1: a - x,
            }),
        ],
    }
}

/// The panels of a [`FarPiece`] of a thin flat triangle at `q`: `f(ua, len, nr, nt)` for
/// each, in u = ln(e/e₀) from 0 to ln(e₁/e₀), with its outer and inner Gauss orders.
///
/// With η = θξ·t, t ∈ [0, 1], the integrand's singularities in ξ (for t in [0, 1]) are the
/// roots ξ± of (ξ − x)² + (tθξ − y)² + z² = 0, ξ± − x = (tθy − t²θ²x ± i√((tθx − y)² +
/// z²(1 + t²θ²)))/(1 + t²θ²), all within ρ_max = √((1 + 4θ²)θ²x² + z²) of x (0 ≤ y ≤ θx);
/// in u they lie at Re u ≤ ln(ρ_max/e₀) = −c₀ < 0. A panel `[ua, ua + len]` has them at
/// r = (ua + c₀)/len lengths or more; its outer order is the needle route's for that
/// ratio (`order_for_ratio(r)`, at least 10, plus the weight's nodes) and its inner order
/// that of the box's distance from P over its width (as the needle route's).
fn far_panels(q: &Query<f64>, fp: &FarPiece, deg: u32, mut f: impl FnMut(f64, f64, usize, usize)) {
    use crate::quadrature::gauss::order_for_ratio;
    let theta = q.b / q.a;
    let (x, z2) = (q.x, q.z * q.z);
    let tx = theta * x;
    let rho_max = ((1.0 + 4.0 * theta * theta) * tx * tx + z2).sqrt();
    let c0 = (fp.e0 / rho_max).ln();
    let ut = (fp.e1 / fp.e0).ln();
    let extra = if deg == 0 {
        0
    } else {
        deg.div_ceil(2) as usize + 1
    };
    let mut ua = 0.0;
    while ua < ut {
        let len = FAR_LEN.min(ut - ua);
        let r = (ua + c0) / len;
        let nr = order_for_ratio(r).max(10) + extra;
        let ea = fp.e0 * ua.exp();
        let eb = fp.e0 * (ua + len).exp();
        let wmax = theta * if fp.side > 0.0 { x + eb } else { x - ea };
        let d = (ea * ea + z2).sqrt();
        let ratio = d / wmax;
        let nt = if ratio > 1e15 {
            1
        } else {
            (order_for_ratio(ratio) + 1).clamp(1, 20)
        } + extra;
        f(ua, len, nr, nt);
        ua += len;
    }
}

/// v^k for k ≤ 4 by products.
#[inline]
fn pow_small(v: f64, k: u32) -> f64 {
    match k {
        0 => 1.0,
        1 => v,
        2 => v * v,
        3 => v * v * v,
        _ => {
            let v2 = v * v;
            v2 * v2
        }
    }
}

/// The integral of `sel`'s weights over one [`FarPiece`] of a thin flat triangle into `acc`
/// (`pan` scratch): Gauss in u = ln(e/e₀) on the panels of [`far_panels`] (e = e₀·e^u, so that
/// the piece starts exactly at the polar part's cut), and in t for η = θξ·t. Every term is
/// positive.
fn far_piece(q: &Query<f64>, p: u32, sel: Sel, fp: &FarPiece, acc: &mut [f64], pan: &mut [f64]) {
    let theta = q.b / q.a;
    let (x, y, z2) = (q.x, q.y, q.z * q.z);
    far_panels(q, fp, sel.degree(), |ua, len, nr, nt| {
        let inner = gauss_legendre::<f64>(nt);
        pan.iter_mut().for_each(|o| *o = 0.0);
        for &(xs, ws) in gauss_legendre::<f64>(nr) {
            let e = fp.e0 * (ua + (1.0 + xs) * 0.5 * len).exp();
            let xi = x + fp.side * e;
            let wid = theta * xi;
            let jac = ws * 0.5 * len * e * wid * 0.5;
            let e2z2 = e * e + z2;
            if let Sel::One(m, n) = sel {
                // ξ^m once per outer node, η^n per inner node
                let jm = jac * pow_small(xi, m);
                let mut sum = 0.0;
                for &(xt, wt) in inner {
                    let eta = wid * (1.0 + xt) * 0.5;
                    let dw = eta - y;
                    let d = e2z2 + dw * dw;
                    sum += wt * pow_small(eta, n) / if p == 2 { d } else { d * d };
                }
                pan[0] += jm * sum;
                continue;
            }
            for &(xt, wt) in inner {
                let eta = wid * (1.0 + xt) * 0.5;
                let dw = eta - y;
                let d = e2z2 + dw * dw;
                let k = jac * wt / if p == 2 { d } else { d * d };
                add_monomials(pan, k, xi, eta, sel);
            }
        }
        for (a, b) in acc.iter_mut().zip(pan.iter()) {
            *a += b;
        }
    });
}

/// The t integral along one edge line of a polar split, from t1 to t2: t = s·sinh τ (s the
/// grading scale about the foot of the perpendicular), Gauss panels of half-length ≤
/// [`TAU_HALF`] in τ. `node(t, dt, pan)` adds one node's terms (dt its weight in t) into
/// `pan`, which is summed per panel and then added to `acc` (nested sums: the terms span many
/// orders of magnitude).
fn tau_panels(
    t1: f64,
    t2: f64,
    s: f64,
    acc: &mut [f64],
    pan: &mut [f64],
    mut node: impl FnMut(f64, f64, &mut [f64]),
) {
    let (ta, tb) = ((t1 / s).asinh(), (t2 / s).asinh());
    if tb.is_nan() || ta.is_nan() || tb <= ta {
        return;
    }
    let panels = ((tb - ta) / (2.0 * TAU_HALF)).ceil().max(1.0) as usize;
    let half = (tb - ta) / (2.0 * panels as f64);
    let rule = gauss_legendre::<f64>(tau_order(half));
    for k in 0..panels {
        let mid = ta + half * (2 * k + 1) as f64;
        pan.iter_mut().for_each(|o| *o = 0.0);
        for &(x, w) in rule {
            let tau = mid + half * x;
            // sinh and cosh from one expm1 of |τ| (e = e^|τ| ≥ 1, so that e = em + 1 keeps
            // its digits; at τ < 0 it would lose them): sinh|τ| = em(em + 2)/(2e), no
            // cancellation at small τ, cosh τ = sinh|τ| + 1/e
            let em = tau.abs().exp_m1();
            let ie = 1.0 / (em + 1.0);
            let sh = 0.5 * em * (em + 2.0) * ie;
            node(s * sh.copysign(tau), s * (sh + ie) * w * half, pan);
        }
        for (a, b) in acc.iter_mut().zip(pan.iter()) {
            *a += b;
        }
    }
}

/// Gauss order of a τ panel of half-length `half` ≤ [`TAU_HALF`]: [`N_T`] on the longest
/// panels, fewer on shorter ones (an edge whose τ range is short: a short edge, or one far
/// from P's foot compared with its length). The bound of the module comment, taken on the
/// ellipse whose imaginary semi-axis is that of the ρ = 2.7 ellipse of a full panel
/// (`TAU_IM` = 1.46, inside the cuts at ±π/2, where h·I·dt/dτ is at most ~9 times its
/// real-axis size): its parameter ρ' solves half·(ρ' − 1/ρ')/2 = `TAU_IM`, and the order
/// takes ρ'^(−2n) ≤ 2.7⁻⁴⁰/2 (the shorter panel's ellipse reaches ≤ 1.3 further beyond its
/// ends in Re τ, where the integrand, ≲ e^(−|τ|) times a polynomial, grows by ≤ e^1.3 < 4:
/// the factor 2 and the extra node cover it).
fn tau_order(half: f64) -> usize {
    let k = TAU_IM / half;
    let rho = k + (k * k + 1.0).sqrt();
    let n = (TAU_LOG_TOL / (2.0 * rho.ln())).ceil() as usize + 1;
    n.clamp(TAU_MIN_ORDER, N_T)
}

/// Imaginary semi-axis of the Bernstein ellipse of a full τ panel (half-length
/// [`TAU_HALF`], ρ = 2.7): 1.25·(2.7 − 1/2.7)/2.
const TAU_IM: f64 = 1.4561;
/// −ln(2.7⁻⁴⁰/2): the error factor a full panel's 20-point rule reaches, with the factor 2.
const TAU_LOG_TOL: f64 = 40.424;
/// Least Gauss order of a τ panel.
const TAU_MIN_ORDER: usize = 6;

/// I_{m,n} = ∫₀¹ σ ξ^m η^n / (σ²r² + z²)^{p/2} dσ for m + n ≤ deg into `out`.
#[allow(clippy::too_many_arguments)]
fn radial(
    x: f64,
    y: f64,
    u: f64,
    v: f64,
    r2: f64,
    z: f64,
    z2: f64,
    p: u32,
    sel: Sel,
    out: &mut [f64],
) {
    if r2 >= RHO_CLOSED * RHO_CLOSED * z2 {
        radial_closed(x, y, u, v, r2, z, p, sel, out);
        return;
    }
    // 2z ≤ r < 4z: the closed-form moments where the σ-expansion is well conditioned
    if r2 >= RHO_NEAR * RHO_NEAR * z2 {
        let m = closed_moments(r2, z, p, sel.degree() as usize);
        if expand(x, y, u, v, &m, sel, out) <= COND_NEAR {
            return;
        }
    }
    radial_gauss(x, y, u, v, r2, z2, p, sel, out);
}

/// r/z at and above which a ray with the foot inside takes the closed-form moments where
/// its σ-expansion's condition number is at most [`COND_NEAR`] (between `RHO_NEAR` and
/// [`RHO_CLOSED`]: α = z/r ≤ ½, where the recurrences' subtractions take away at most
/// about half of their first terms; against 40-digit quadrature the moments of 800 random
/// rays with r/z in `[2, 3]` were within 8.6e-16, at `[4, 8]` within 5.9e-16).
const RHO_NEAR: f64 = 2.0;
/// Largest condition number Σ|terms| / Σ terms of the σ-expansion ([`expand`]) that a ray
/// with 2z ≤ r < 4z accepts (beside a thin triangle's foot, |u|, |v| ≤ r ≪ x: ~1).
const COND_NEAR: f64 = 2.0;

/// [`radial`] by Gauss in σ (r < 4z: the poles ±iz/r are beyond |σ| = ¼), on the panels of
/// `sigma_panels`.
#[allow(clippy::too_many_arguments)]
fn radial_gauss(
    x: f64,
    y: f64,
    u: f64,
    v: f64,
    r2: f64,
    z2: f64,
    p: u32,
    sel: Sel,
    out: &mut [f64],
) {
    out.iter_mut().for_each(|o| *o = 0.0);
    let xq = (x + u).max(0.0);
    let yq = (y + v).max(0.0);
    let (pans, np) = sigma_panels(0.0, (z2 / r2).sqrt(), sel.degree());
    for &(lo, hi, n) in &pans[..np] {
        let (c, hl) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
        for &(node, w) in gauss_legendre::<f64>(n) {
            let sg = c + hl * node;
            let xi = (1.0 - sg) * x + sg * xq;
            let eta = (1.0 - sg) * y + sg * yq;
            let d = sg * sg * r2 + z2;
            let k = if p == 2 { sg / d } else { sg / (d * d) } * w * hl;
            add_monomials(out, k, xi, eta, sel);
        }
    }
}

/// Gauss order for [lo, hi] with the integrand's nearest pole at σ = pr + i·pi: the
/// Bernstein ellipse through the pole has ρ = a + √(a² − 1), a = (|ζ − 1| + |ζ + 1|)/2 for
/// the pole's image ζ on [−1, 1]; the order takes ρ^(−2n) ≤ e^(−46) ≈ 1e-20, plus nodes for
/// the polynomial weight of degree `deg` (as in [`super::panels`]).
fn pole_order(pr: f64, pi: f64, lo: f64, hi: f64, deg: u32) -> usize {
    let (m, h) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
    let (zr, zi) = ((pr - m) / h, pi / h);
    let a = ((zr - 1.0).hypot(zi) + (zr + 1.0).hypot(zi)) / 2.0;
    let rho = a + (a * a - 1.0).max(0.0).sqrt();
    let n = if rho > 1.0 {
        (23.0 / rho.ln()).ceil()
    } else {
        64.0
    };
    (n.min(56.0) as usize).max(4) + deg.div_ceil(2) as usize + 1
}

/// Order above which the one σ panel [0, 1] is split into [0, ¼] and [¼, 1].
const SPLIT_ORDER: usize = 28;

/// The σ panels (lo, hi, order) of a ray whose radial integrand has its nearest poles at
/// pr ± i·pi (|pr + i·pi| ≥ ⅛, pr ≤ 0 up to rounding): [0, 1] alone where its order
/// (`pole_order`) is at most `SPLIT_ORDER`, else [0, ¼] and [¼, 1] with theirs.
fn sigma_panels(pr: f64, pi: f64, deg: u32) -> ([(f64, f64, usize); 2], usize) {
    let n = pole_order(pr, pi, 0.0, 1.0, deg);
    if n <= SPLIT_ORDER {
        return ([(0.0, 1.0, n), (0.0, 0.0, 0)], 1);
    }
    (
        [
            (0.0, 0.25, pole_order(pr, pi, 0.0, 0.25, deg)),
            (0.25, 1.0, pole_order(pr, pi, 0.25, 1.0, deg)),
        ],
        2,
    )
}

/// out[idx(m, n)] += k·ξ^m·η^n for every m + n ≤ deg (≤ 4), or out[0] += k·ξ^m·η^n for
/// the one (m, n) of `Sel::One` (the same products as the table's entry).
#[inline]
fn add_monomials(out: &mut [f64], k: f64, xi: f64, eta: f64, sel: Sel) {
    let deg = match sel {
        Sel::Table(d) => d,
        Sel::One(m, n) => {
            let mut a = k;
            for _ in 0..m {
                a *= xi;
            }
            let mut b = 1.0;
            for _ in 0..n {
                b *= eta;
            }
            out[0] += a * b;
            return;
        }
    };
    let (mut pw, mut qw) = ([0.0f64; 5], [0.0f64; 5]);
    pw[0] = k;
    qw[0] = 1.0;
    for i in 1..=deg as usize {
        pw[i] = pw[i - 1] * xi;
        qw[i] = qw[i - 1] * eta;
    }
    for dd in 0..=deg {
        for n in 0..=dd {
            out[idx(dd - n, n)] += pw[(dd - n) as usize] * qw[n as usize];
        }
    }
}

/// [`radial`] by the closed-form moments M_k (r ≥ 4z).
#[allow(clippy::too_many_arguments)]
fn radial_closed(
    x: f64,
    y: f64,
    u: f64,
    v: f64,
    r2: f64,
    z: f64,
    p: u32,
    sel: Sel,
    out: &mut [f64],
) {
    let deg = sel.degree() as usize;
    let m = closed_moments(r2, z, p, deg);
    if let Sel::One(mm, n) = sel {
        out[0] = one_moment(x, u, mm, y, v, n, &m);
        return;
    }
    let deg = deg as u32;
    // coefficients of (x + σu)^i and (y + σv)^j in σ
    let px = binom_pows(x, u, deg);
    let py = binom_pows(y, v, deg);
    for dd in 0..=deg {
        for n in 0..=dd {
            let mm = dd - n;
            let (a, b) = (&px[mm as usize], &py[n as usize]);
            let mut sum = 0.0;
            for i in 0..=mm as usize {
                for j in 0..=n as usize {
                    sum += a[i] * b[j] * m[i + j];
                }
            }
            out[idx(mm, n)] = sum;
        }
    }
}

/// The radial moments M_k = ∫₀¹ σ^{k+1}/(σ²r² + z²)^{p/2} dσ, k ≤ deg, in closed form (see
/// the module comment; r ≥ 2z).
fn closed_moments(r2: f64, z: f64, p: u32, deg: usize) -> [f64; 5] {
    let r = r2.sqrt();
    let al = z / r;
    let al2 = al * al;
    let at = (1.0 / al).atan();
    let ir2 = 1.0 / r2;
    // p = 2 moments, as many as the outputs need (M^{(4)}_k takes M^{(2)}_{k−2}): at p = 4
    // and degree ≤ 1 none, and no logarithm
    let n2 = if p == 2 {
        deg + 1
    } else {
        deg.saturating_sub(1)
    };
    let mut m2 = [0.0f64; 5];
    if n2 > 0 {
        let lam = (1.0 / al2).ln_1p();
        m2[0] = lam * ir2 / 2.0;
        m2[1] = (1.0 - al * at) * ir2;
        for k in 2..n2 {
            m2[k] = ir2 / k as f64 - al2 * m2[k - 2];
        }
    }
    if p == 2 {
        m2
    } else {
        let mut m4 = [0.0f64; 5];
        m4[0] = 1.0 / (2.0 * z * z * (r2 + z * z));
        m4[1] = (at - al / (1.0 + al2)) / (2.0 * r2 * r * z);
        for k in 2..=deg {
            m4[k] = m2[k - 2] * ir2 - al2 * m4[k - 2];
        }
        m4
    }
}

/// Σ_{i ≤ m, j ≤ n} [σ^i](x + σu)^m · [σ^j](y + σv)^n · mk[i + j] (the sum of
/// `radial_closed`'s table entry (m, n), in its order), with Σ|terms| beside it.
#[inline]
fn one_moment_abs(x: f64, u: f64, m: u32, y: f64, v: f64, n: u32, mk: &[f64; 5]) -> (f64, f64) {
    let a = binom_row(x, u, m);
    let b = binom_row(y, v, n);
    let (mut sum, mut abs) = (0.0, 0.0);
    for i in 0..=m as usize {
        for j in 0..=n as usize {
            let t = a[i] * b[j] * mk[i + j];
            sum += t;
            abs += t.abs();
        }
    }
    (sum, abs)
}

/// [`one_moment_abs`]'s sum alone.
#[inline]
fn one_moment(x: f64, u: f64, m: u32, y: f64, v: f64, n: u32, mk: &[f64; 5]) -> f64 {
    let a = binom_row(x, u, m);
    let b = binom_row(y, v, n);
    let mut sum = 0.0;
    for i in 0..=m as usize {
        for j in 0..=n as usize {
            sum += a[i] * b[j] * mk[i + j];
        }
    }
    sum
}

/// Row `i` of [`binom_pows`] (coefficients of (c + dσ)^i in σ), by the same recurrence.
#[inline]
fn binom_row(c: f64, d: f64, i: u32) -> [f64; 5] {
    let mut p = [0.0f64; 5];
    p[0] = 1.0;
    for k in 1..=i as usize {
        // row k from row k − 1, top down so that p[j − 1] is still row k − 1's
        p[k] = p[k - 1] * d;
        for j in (1..k).rev() {
            p[j] = p[j] * c + p[j - 1] * d;
        }
        p[0] *= c;
    }
    p
}

/// Coefficients of (c + dσ)^i in σ for i ≤ deg ≤ 4.
fn binom_pows(c: f64, d: f64, deg: u32) -> [[f64; 5]; 5] {
    let mut p = [[0.0f64; 5]; 5];
    p[0][0] = 1.0;
    for i in 1..=deg as usize {
        for k in 0..=i {
            let from_c = if k < i { p[i - 1][k] * c } else { 0.0 };
            let from_d = if k > 0 { p[i - 1][k - 1] * d } else { 0.0 };
            p[i][k] = from_c + from_d;
        }
    }
    p
}

/// The foot F outside Δ (some h < 0): the split about the point F' of Δ nearest to F, where
/// D = |F' − F + σ(Q − F')|² + z² ≥ d² + z², d = |F − F'| > 0. The sub-triangles (F', e) are
/// signed (F' is on Δ's boundary up to rounding, so a sub-triangle of the edge through F' is
/// a sliver of either sign, integrated like the others), and along each ray the roots of
/// D(σ) lie in Re σ ≤ 0 at |σ| = √c/r, c = d² + z²: the closed-form moments of the module
/// comment where r ≥ 8√c, else Gauss panels (`outside_gauss`); in t the sinh grading of
/// [`integrate`] with s = √(h'² + c) about the foot of F' on the edge line.
pub fn outside(q: &Query<f64>, e: &Edges<f64>, p: u32, deg: u32) -> Option<Vec<f64>> {
    outside_sel(q, e, p, Sel::Table(deg))
}

/// [`outside`] for the outputs of `sel`.
fn outside_sel(q: &Query<f64>, e: &Edges<f64>, p: u32, sel: Sel) -> Option<Vec<f64>> {
    if e.edges.iter().all(|ed| ed.h >= 0.0) {
        return None;
    }
    let (fx, fy, dx, dy, c) = outside_foot(q)?;
    count(1);
    let qp = Query::new(q.a, q.b, fx, fy, 0.0);
    let ep = Edges::new(&qp);
    let deg = sel.degree();
    let len = sel.len();
    let mut acc = vec![0.0; len];
    // sums per σ panel, per ray and per τ panel, then over panels: the terms span many
    // orders of magnitude, and one running sum of ~10⁴ of them lost 1e-13
    let (mut seg, mut loc, mut pan) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    let z2 = q.z * q.z;
    for ed in &ep.edges {
        let h = ed.h;
        if h == 0.0 {
            continue;
        }
        tau_panels(
            ed.t1,
            ed.t2,
            (h * h + c).sqrt(),
            &mut acc,
            &mut pan,
            |t, dt, pan| {
                let f = h * dt;
                let u = h * ed.nu_u + t * ed.tau_u;
                let v = h * ed.nu_v + t * ed.tau_v;
                let r = (h * h + t * t).sqrt();
                let xq = (fx + u).max(0.0);
                let yq = (fy + v).max(0.0);
                let (ux, vy) = (xq - fx, yq - fy);
                // the ray's quadratic D(σ) = r²σ² + 2gσ + c: g ≥ 0 where Q is in Δ (F' is
                // Δ's nearest point), slightly negative on the sliver of the edge through F'
                // (where F' is off that edge's line by rounding); r²c − g² = (d × w)² + z²r²
                // (Lagrange's identity)
                let g = dx * u + dy * v;
                let cross = dx * v - dy * u;
                let nperp = (cross * cross + z2 * r * r).sqrt();
                let closed = r >= S_CLOSED * c.sqrt() && g >= -0.25 * c && {
                    let m = outside_moments(r, g, nperp, c, p, deg);
                    expand(fx, fy, ux, vy, &m, sel, &mut loc) <= COND_MAX
                };
                if !closed {
                    outside_gauss(
                        (fx, fy),
                        (xq, yq),
                        (dx, dy),
                        (u, v),
                        (r, g, nperp),
                        z2,
                        p,
                        sel,
                        &mut seg,
                        &mut loc,
                    );
                }
                for (o, v) in pan.iter_mut().zip(&loc) {
                    *o += f * v;
                }
            },
        );
    }
    Some(acc)
}

/// The point of the closed triangle (0,0), (a,0), (a,b) nearest to (x, y): a vertex, or the
/// foot on an edge (exact on the axis-parallel edges; on the hypotenuse off its line by
/// rounding, which the signed sliver sub-triangle of [`outside`] accounts for).
fn nearest(q: &Query<f64>) -> (f64, f64) {
    let (a, b, x, y) = (q.a, q.b, q.x, q.y);
    let cands = [(x.clamp(0.0, a), 0.0), (a, y.clamp(0.0, b)), {
        // the hypotenuse (0,0)–(a,b): parameter λ = (ax + by)/(a² + b²) in [0, 1]
        let l = ((a * x + b * y) / (a * a + b * b)).clamp(0.0, 1.0);
        (l * a, l * b)
    }];
    let mut best = 0;
    let mut bd = f64::INFINITY;
    for (i, (cx, cy)) in cands.iter().enumerate() {
        let d = (cx - x).powi(2) + (cy - y).powi(2);
        if d < bd {
            bd = d;
            best = i;
        }
    }
    cands[best]
}

/// One ray of [`outside`] by Gauss in σ, into `loc` (overwritten). The roots of D are at
/// σ = (−g ± i·√(r²c − g²))/r² (`nperp` = √(r²c − g²)), |σ| = √c/r: beyond ⅛ (rays below
/// `S_CLOSED`) the panels of `sigma_panels`; within it (a longer ray whose closed form
/// was turned down) panels [0, β], [β, 4β], … with β = √c/(2r), Bernstein parameter ≥ 3 on
/// each, of [`N_NEAR`] nodes.
#[allow(clippy::too_many_arguments)]
fn outside_gauss(
    (fx, fy): (f64, f64),
    (xq, yq): (f64, f64),
    (dx, dy): (f64, f64),
    (u, v): (f64, f64),
    (r, g, nperp): (f64, f64, f64),
    z2: f64,
    p: u32,
    sel: Sel,
    seg: &mut [f64],
    loc: &mut [f64],
) {
    let deg = sel.degree();
    loc.iter_mut().for_each(|o| *o = 0.0);
    let mut panel = |lo: f64, hi: f64, n: usize| {
        let (cm, hl) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
        seg.iter_mut().for_each(|o| *o = 0.0);
        for &(sn, sw) in gauss_legendre::<f64>(n) {
            let sg = cm + hl * sn;
            let xi = (1.0 - sg) * fx + sg * xq;
            let eta = (1.0 - sg) * fy + sg * yq;
            let (ex, ey) = (dx + sg * u, dy + sg * v);
            let d = ex * ex + ey * ey + z2;
            let kk = if p == 2 { sg / d } else { sg / (d * d) };
            add_monomials(seg, kk * sw, xi, eta, sel);
        }
        for (o, v) in loc.iter_mut().zip(seg.iter()) {
            *o += hl * v;
        }
    };
    let r2 = r * r;
    let (pr, pi) = (-g / r2, nperp / r2);
    let dist = pr.hypot(pi);
    if dist >= 0.125 {
        let (pans, np) = sigma_panels(pr, pi, deg);
        for &(lo, hi, n) in &pans[..np] {
            panel(lo, hi, n);
        }
        return;
    }
    let mut lo = 0.0;
    let mut hi = (0.5 * dist).min(1.0);
    loop {
        panel(lo, hi, N_NEAR);
        if hi >= 1.0 {
            break;
        }
        lo = hi;
        hi = (4.0 * hi).min(1.0);
    }
}

/// Gauss order per σ panel of `outside_gauss`'s geometric panels.
const N_NEAR: usize = 20;

/// Least S = r/√c at which a ray of [`outside`] takes the closed-form moments
/// (`outside_moments`); below it the roots of D are at |σ| > 1/8 and the ray takes Gauss
/// panels (`outside_gauss`, at most four).
const S_CLOSED: f64 = 8.0;
/// Largest condition number Σ|terms| / Σ terms of a ray's σ-expansion
/// ([`expand`]) that the closed-form ray accepts; beyond it the ray takes Gauss panels.
const COND_MAX: f64 = 8.0;

/// (sin θ − θ cos θ)/θ³ = Σ_{k≥1} (−1)^{k+1} 2k θ^{2k−2}/(2k+1)!, in powers of θ².
const P1: [f64; 14] = [
    0.3333333333333333,
    -0.03333333333333333,
    0.0011904761904761906,
    -2.2045855379188714e-05,
    2.505210838544172e-07,
    -1.9270852604185937e-09,
    1.0706029224547743e-11,
    -4.498331606952833e-14,
    1.4797143443923793e-16,
    -3.9145882126782523e-19,
    8.509974375387505e-22,
    -1.5472680682522736e-24,
    2.387759364586842e-27,
    -3.166789608205361e-30,
];
/// (2θ − sin 2θ)/θ³ = Σ_{k≥1} (−1)^{k+1} 2^{2k+1} θ^{2k−2}/(2k+1)!, in powers of θ².
const P0: [f64; 14] = [
    1.3333333333333333,
    -0.26666666666666666,
    0.025396825396825397,
    -0.0014109347442680777,
    5.130671797338464e-05,
    -1.3155568711124266e-06,
    2.5058226116427174e-08,
    -3.685033252415761e-10,
    4.3099804121821765e-12,
    -4.104743249697311e-14,
    3.244856323871392e-16,
    -2.163237549247595e-18,
    1.2326139881752676e-20,
    -6.071990089533338e-23,
];

fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
}

/// The radial moments M_k = ∫₀¹ σ^{k+1} / D(σ)^{p/2} dσ (k ≤ deg) of one ray of
/// [`outside`], D = r²σ² + 2gσ + c with 0 ≤ g ≤ r√c, r ≥ `S_CLOSED`·√c, and
/// `nperp` = √(r²c − g²) formed without cancellation; see the module comment.
fn outside_moments(r: f64, g: f64, nperp: f64, c: f64, p: u32, deg: u32) -> [f64; 5] {
    let sc = c.sqrt();
    let big_s = r / sc;
    let rc = r * sc;
    let gam = (g / rc).clamp(-1.0, 1.0);
    let om = (nperp / rc).min(1.0);
    let jmax = deg as usize + 1;
    // n = 1: K_j = ∫₀^S s^j / Q, Q = s² + 2γs + 1
    let a = big_s / (1.0 + gam * big_s);
    let x = om * a;
    let atc = if x > 0.0 { x.atan() / x } else { 1.0 };
    let mut k1 = [0.0f64; 6];
    k1[0] = a * atc;
    let q_s = big_s * big_s + 2.0 * gam * big_s + 1.0;
    k1[1] = 0.5 * q_s.ln() - gam * k1[0];
    let mut sp = 1.0;
    for j in 2..=jmax {
        sp *= big_s;
        k1[j] = sp / (j - 1) as f64 - 2.0 * gam * k1[j - 1] - k1[j - 2];
    }
    let (kk, cn) = if p == 2 {
        (k1, 1.0 / c)
    } else {
        // n = 2: K_1, K_2 as their values on [0, ∞) less the tails ∫_S^∞, which are
        // ∫₀^{1/S} t/Q(t)² and ∫₀^{1/S} 1/Q(t)² (s = 1/t), by 6-point Gauss
        let th = nperp.atan2(g);
        let sinc = if th > 0.0 { om / th } else { 1.0 };
        let s3 = sinc * sinc * sinc;
        let t2 = th * th;
        let f1 = horner(&P1, t2) / (2.0 * s3);
        let f0 = horner(&P0, t2) / (4.0 * s3);
        let eps = 1.0 / big_s;
        let (mut tail1, mut tail2) = (0.0, 0.0);
        for &(xn, w) in gauss_legendre::<f64>(N_TAIL) {
            let t = eps * (1.0 + xn) * 0.5;
            let qt = t * t + 2.0 * gam * t + 1.0;
            let k = w / (qt * qt);
            tail1 += k * t;
            tail2 += k;
        }
        let mut k2 = [0.0f64; 6];
        k2[1] = f1 - tail1 * eps * 0.5;
        k2[2] = f0 - tail2 * eps * 0.5;
        for j in 3..=jmax {
            k2[j] = k1[j - 2] - 2.0 * gam * k2[j - 1] - k2[j - 2];
        }
        (k2, 1.0 / (c * c))
    };
    // M_k = c^{−p/2} S^{−(k+2)} K_{k+1}
    let mut m = [0.0f64; 5];
    let is = 1.0 / big_s;
    let mut f = cn * is * is;
    for k in 0..=deg as usize {
        m[k] = f * kk[k + 1];
        f *= is;
    }
    m
}

/// Gauss order of the tails of `outside_moments` (on [0, 1/S], 1/S ≤ 1/8, with the roots
/// of Q on |t| = 1: Bernstein parameter ≥ 33).
const N_TAIL: usize = 6;

/// out[idx(m, n)] = ∫₀¹ σ (x + σu)^m (y + σv)^n / D^{p/2} dσ from the moments `mk`, for every
/// m + n ≤ deg (or the one of `Sel::One`, into out[0]); returns the largest condition number
/// Σ|terms| / |Σ terms| over the outputs.
fn expand(x: f64, y: f64, u: f64, v: f64, mk: &[f64; 5], sel: Sel, out: &mut [f64]) -> f64 {
    let deg = match sel {
        Sel::Table(d) => d,
        Sel::One(m, n) => {
            let (sum, abs) = one_moment_abs(x, u, m, y, v, n, mk);
            out[0] = sum;
            return if abs == 0.0 {
                1.0
            } else if sum > 0.0 {
                abs / sum
            } else {
                f64::INFINITY
            };
        }
    };
    let px = binom_pows(x, u, deg);
    let py = binom_pows(y, v, deg);
    let mut cond = 1.0f64;
    for dd in 0..=deg {
        for n in 0..=dd {
            let mm = dd - n;
            let (a, b) = (&px[mm as usize], &py[n as usize]);
            let (mut sum, mut abs) = (0.0, 0.0);
            for i in 0..=mm as usize {
                for j in 0..=n as usize {
                    let t = a[i] * b[j] * mk[i + j];
                    sum += t;
                    abs += t.abs();
                }
            }
            out[idx(mm, n)] = sum;
            // every term 0 (η ≡ 0 along the ray, say): the output is exactly 0
            if abs > 0.0 {
                cond = cond.max(if sum > 0.0 { abs / sum } else { f64::INFINITY });
            }
        }
    }
    cond
}

//! The f64 route for needles: H_{m,n,p} (eq. 49 and its p = 2 analogue) on a thin standard
//! triangle seen from a point that is far from it compared with its *local* width, by Gauss
//! rules in variables adapted to the needle.
//!
//! # Why the closed forms fail there
//!
//! The triangle (0,0), (a,0), (a,b) with b ≪ a is a needle whose apex V0 has the angle
//! θ = b/a; its width at a distance s from V0 is θs. Every closed form of [`super::stable`],
//! [`super::h2`] and [`super::recursion`] is a sum over the three edges (divergence theorem),
//! and the bottom edge and the hypotenuse run along nearly the same line: their terms are
//! each about 1/θ times the result and cancel to it. For P beside the apex at a distance of
//! order 1 with a = 10¹², f64 then keeps no correct digit (H_{0,1,4} came out −1.35e-17 where
//! it is +1.436e-24). Scaling does not help (the loss is the ratio θ, not a size), and the
//! panel route of [`super::panels`] (halving the Duffy square towards P) needs ~log₂(a/|P|)
//! levels, beyond its dyadic depth, and is blind to the local width: its thin test compares
//! the distance with the *global* width b.
//!
//! # The route
//!
//! In the needle's own frame — s along the long leg from the apex, w across it (flat, b ≤ a:
//! s = ξ, w = η, apex V0; tall, a < b: s = b − η, w = a − ξ, apex V2) — the triangle is
//! 0 ≤ s ≤ L, 0 ≤ w ≤ θs, and with w = θs·t
//!
//! ```text
//! H = ∫_0^L ∫_0^1 ξ^m η^n D^{−p/2} θs dt ds,   D = (s − s_P)² + (θst − w_P)² + z².
//! ```
//!
//! For fixed s the integrand is analytic in t except where D = 0, at a distance
//! ≥ dist(P, strip)/(θs) from [0, 1]: where P is farther from the needle than its local width
//! the inner rule needs a few nodes only. For fixed t the poles in s sit at s_P ± iρ,
//! ρ ≈ the distance from P to the needle's axis; the outer integral is cut at the foot
//! f = clamp(s_P, 0, L) into a plain Gauss panel of length ~|P − (f, ·)| on each side and then
//! panels in τ = ln|s − f|, in which the pole lies at least π/2 off the real axis
//! (Re(s_P − f) has the sign that puts it there), so that panel lengths grow geometrically in
//! τ (up to 2, a factor e² in s): ~log(L/ρ)/2 panels rather than log₂(L/ρ) halvings.
//! Each panel's Gauss orders come from the Bernstein-ellipse bound
//! ([`super::panels::order_for_ratio`]) for its pole distance.
//!
//! The poles are those of D on the inner nodes' rays w = θts (k = θt ∈ `[0, θ]`):
//! s = (s_P + k w_P ± i√((k s_P − w_P)² + (1 + k²)z²))/(1 + k²). Their real part is s_P
//! moved by k(w_P − k s_P)/(1 + k²), up to ~θ·ρ towards the panel on one side, which turns
//! the pole's argument in τ from π/2 by up to ~θ; the τ panels' orders take the nearer of
//! the strip estimate (at s_P, ρ from the strip's nearest w) and these poles at
//! t = 0, ¼, …, 1 (`ray_poles`), and for p = 4 (D⁻², double poles, whose Gauss error
//! carries a factor ~n over the ρ^{−2n} that the bound is set for) two nodes more. With the
//! strip estimate alone and no extra nodes, by the apex of triangles just under
//! [`NEEDLE_THETA`] the hunter found H_{0,0,4} off by 1.21e-14 (b/a = 0.113, P 2.9e-4 from
//! the apex at z = 1e-10) and H_{0,1,4} by 1.05e-14 (b/a = 0.121, P 1.9e-7 from it at
//! z = 8.3e-7): now 3.9e-16 and 1.2e-15 (tests/hunt_finds.rs, mpmath). The shift alone
//! brought the first to 2.1e-15 and left the second; the two extra nodes alone (with the
//! shift) brought the second to 1.2e-15.
//!
//! Every weight ξ^m η^n (and D^{−p/2}, θs) is ≥ 0, so the panel sums do not cancel; what is
//! left is the summation and the accuracy of the node coordinates. Each panel is summed on
//! its own and the panel totals are added with TwoSum compensation (`PanelSum`): the far τ
//! panels' terms are below half an ulp of the running total, and added to it node by node
//! they were lost, all of the same sign (H_{0,0,4} 1.2e-14 low by the apex of a needle
//! 1.2·10¹¹ long at z = 290, P 0.5 outside the bottom edge; now 5.9e-16). s − s_P and
//! w − w_P are formed from the exact split of s_P, w_P into two f64 (TwoSum of b − y, a − x
//! in the tall frame), so that a node near P is known to eps·|node − P|; ξ and η are taken
//! from whichever end of the triangle they are measured from accurately (s and w themselves
//! in the flat frame; a − w or x − (w − w_P), b − s or y − (s − s_P) in the tall one).
//!
//! The route applies (returns a value) only where every panel lies at least its own width
//! away from P; beside the needle within a local width, or over it at a height below that,
//! it returns `None` and the caller keeps the closed forms, which do not cancel there (P is
//! then not far from both long edges at once).
//!
//! Measured: against radcol's 512-bit closed forms on 14 976 needle values (a = 10⁴…10¹⁴,
//! b = 1, 100 and 10⁻⁸a, flat and tall, 13 points by the tip, along the needle and beyond its
//! wide end, z = 1 and 10⁻⁶, every H_{m,n,4} with m + n ≤ 4 and H_{0,0,2}, H_{1,1,2}) the
//! worst relative error is 6.9e-15, every value positive; tests/needle.rs checks the same
//! against mpmath (reference/needle.tsv). Cost: the τ panels number ~ln(L/ρ)/2 (≈ 14 at
//! L/ρ = 10¹²) with 10–23 nodes each, times 2–5 inner nodes: a degree-4 table there takes
//! ~1 000 integrand evaluations, 60–100 µs on a loaded machine — more than the closed
//! forms' few µs, which is why the route is tried on needles only. The per-value entry
//! points ask for one weight ([`Weights::Monomial`]): each evaluation then forms one product
//! ξ^m η^n instead of a degree-4 table's 15 (worst value over `benches/h_cost.rs`'s needles
//! 62 → 12 µs on the same loaded machine). Where the polar split of [`super::polar`] is
//! cheap by its own estimate (P's foot on or by a vertex, say over the apex at small z,
//! where this route needs a dozen τ panels from z out to the tip) the dispatcher takes that
//! instead (`needle_route` in [`super::dispatch`]), where this route would take the point
//! ([`first_panels_fit`], asked first: elsewhere the closed forms are cheaper than both).

use super::panels::{Weights, order_for_ratio};

/// What the needle route integrates: one of the panel route's weight sets, or the six
/// moments about P of degree ≤ 2 (1, u, v, u², uv, v² with u = ξ − x, v = η − y) that the
/// linear-weighted collocation integral needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Panel(Weights),
    AboutP2,
}

impl Kind {
    fn slots(self) -> usize {
        match self {
            Kind::Panel(w) => w.slots(),
            Kind::AboutP2 => 6,
        }
    }
    fn degree(self) -> u32 {
        match self {
            Kind::Panel(w) => degree(w),
            Kind::AboutP2 => 2,
        }
    }
}
use super::query::Query;
use super::table::idx;
use crate::precision::eft::two_sum;
use crate::quadrature::gauss::gauss_legendre;

/// θ = short leg / long leg at or below which a triangle counts as a needle here.
pub const NEEDLE_THETA: f64 = 0.125;
/// θ of the far field's thin test (diam/width > 4 ⇔ θ + 1/θ > 4 ⇔ θ < 2 − √3), rounded up.
const THIN_THETA: f64 = 0.268;
/// Distance from P to a panel (3D) over the panel's largest width, at least.
const WIDTH_RATIO: f64 = 1.0;
/// Largest panel length in τ = ln|s − f| (a factor e² in s).
const MAX_TAU: f64 = 2.0;

/// The needle frame of a query (see the module comment).
struct Frame {
    tall: bool,
    theta: f64,
    /// s_P and w_P as exact sums hi + lo
    ps: (f64, f64),
    pw: (f64, f64),
    z2: f64,
    a: f64,
    b: f64,
    x: f64,
    y: f64,
    p: u32,
    w: Kind,
}

impl Frame {
    /// 3D distance from P to the box [sa, sb] × [0, θ·sb] and that box's width θ·sb.
    fn box_distance(&self, sa: f64, sb: f64) -> (f64, f64) {
        let ps = self.ps.0 + self.ps.1;
        let pw = self.pw.0 + self.pw.1;
        let wmax = self.theta * sb;
        let ds = (sa - ps).max(ps - sb).max(0.0);
        let dw = (-pw).max(pw - wmax).max(0.0);
        ((ds * ds + dw * dw + self.z2).sqrt(), wmax)
    }

    /// ξ, η of the node (s, w) of the needle frame (ds = s − s_P, dw = w − w_P).
    #[inline]
    fn xi_eta(&self, s: f64, w: f64, ds: f64, dw: f64) -> (f64, f64) {
        if self.tall {
            // whichever of the two forms has the smaller rounding bound: b − s is
            // off by eps·b (s's rounding), y − (s − s_P) by eps·(|y| + |s − s_P|)
            let xi = if self.x.abs() + dw.abs() < self.a {
                self.x - dw
            } else {
                self.a - w
            };
            let eta = if self.y.abs() + ds.abs() < self.b {
                self.y - ds
            } else {
                self.b - s
            };
            (xi, eta)
        } else {
            (s, w)
        }
    }

    /// The inner order for a panel at box distance `d` of width `wmax`.
    fn inner_order(&self, d: f64, wmax: f64) -> usize {
        let r = d / wmax;
        let raw = if r > 1e15 {
            1
        } else {
            crate::quadrature::gauss::order_for_ratio(r) + 1
        };
        raw.clamp(1, 20) + extra(self.w.degree())
    }

    /// Add the integral over the outer nodes `(s, ds, jac)` (s from the apex, ds = s − s_P,
    /// jac the outer weight) to `acc`, with an inner rule of `nt` nodes.
    fn add_nodes(&self, outer: &[(f64, f64, f64)], nt: usize, acc: &mut [f64]) {
        let rule = gauss_legendre::<f64>(nt);
        let deg = self.w.degree() as usize;
        let w_kind = match self.w {
            Kind::Panel(w) => Some(w),
            Kind::AboutP2 => None,
        };
        let mut xp = [1.0f64; 5];
        let mut yp = [1.0f64; 5];
        for &(s, ds, jw) in outer {
            let wid = self.theta * s;
            let ds2z2 = ds * ds + self.z2;
            let jac = jw * wid * 0.5;
            for &(xt, wt) in rule {
                let t = (1.0 + xt) * 0.5;
                let w = wid * t;
                let dw = (w - self.pw.0) - self.pw.1;
                let d = ds2z2 + dw * dw;
                let k = jac * wt / if self.p == 2 { d } else { d * d };
                if let Some(Weights::Monomial(m, n)) = w_kind {
                    // one weight ξ^m η^n in slot 0 (the per-value entry points), with the
                    // products of the table's entry
                    let (xi, eta) = self.xi_eta(s, w, ds, dw);
                    let (mut a, mut b) = (1.0, 1.0);
                    for _ in 0..m {
                        a *= xi;
                    }
                    for _ in 0..n {
                        b *= eta;
                    }
                    acc[0] += k * a * b;
                    continue;
                }
                acc[0] += k;
                let Some(wk) = w_kind else {
                    let (u, v) = if self.tall { (-dw, -ds) } else { (ds, dw) };
                    let (ku, kv) = (k * u, k * v);
                    acc[1] += ku;
                    acc[2] += kv;
                    acc[3] += ku * u;
                    acc[4] += ku * v;
                    acc[5] += kv * v;
                    continue;
                };
                if wk == Weights::H00 {
                    continue;
                }
                if wk == Weights::AboutP {
                    let (u, v) = if self.tall { (-dw, -ds) } else { (ds, dw) };
                    acc[1] += k * u;
                    acc[2] += k * v;
                    acc[3] += k * u * v;
                    continue;
                }
                let (xi, eta) = self.xi_eta(s, w, ds, dw);
                if wk == Weights::Bilinear {
                    acc[1] += k * xi;
                    acc[2] += k * eta;
                    acc[3] += k * xi * eta;
                    continue;
                }
                for i in 1..=deg {
                    xp[i] = xp[i - 1] * xi;
                    yp[i] = yp[i - 1] * eta;
                }
                for dd in 1..=deg as u32 {
                    for n in 0..=dd {
                        let m = dd - n;
                        acc[idx(m, n)] += k * xp[m as usize] * yp[n as usize];
                    }
                }
            }
        }
    }
}

fn degree(w: Weights) -> u32 {
    match w {
        Weights::H00 => 0,
        Weights::Bilinear | Weights::AboutP => 2,
        Weights::Table(d) => d,
        Weights::Monomial(m, n) => m + n,
    }
}

fn extra(deg: u32) -> usize {
    match deg {
        0 => 0,
        d => d.div_ceil(2) as usize + 1,
    }
}

/// Pole of the outer integrand in τ = ln e for one side (e = |s − f|): the (real part,
/// |imaginary part|) of ln c, c = −σ·o + iρ, σ = +1 above f, −1 below.
fn tau_pole(o: f64, rho: f64, upper: bool) -> (f64, f64) {
    let re = if upper { -o } else { o };
    let (mag, arg) = (re.hypot(rho), rho.atan2(re));
    (mag.ln(), arg.abs())
}

/// The outer integrand's poles in τ (as [`tau_pole`]) for the inner nodes' rays w = θts, at
/// t = 0, ¼, …, 1: on the ray of slope k = θt, D = 0 at
/// s = (s_P + k w_P ± i √((k s_P − w_P)² + (1 + k²) z²)) / (1 + k²), whose real part is s_P
/// shifted by k (w_P − k s_P)/(1 + k²), towards the panel on one side. `o` = f − s_P.
fn ray_poles(fr: &Frame, o: f64, upper: bool) -> [(f64, f64); 5] {
    let ps = fr.ps.0 + fr.ps.1;
    let pw = fr.pw.0 + fr.pw.1;
    core::array::from_fn(|i| {
        let k = fr.theta * i as f64 / 4.0;
        let k2 = 1.0 + k * k;
        let shift = k * (pw - k * ps) / k2;
        let im = ((k * ps - pw).powi(2) + k2 * fr.z2).sqrt() / k2;
        tau_pole(o - shift, im, upper)
    })
}

/// Distance from the point (re, im) to the real segment [ta, tb].
fn seg_distance((re, im): (f64, f64), ta: f64, tb: f64) -> f64 {
    let dx = (ta - re).max(re - tb).max(0.0);
    dx.hypot(im)
}

thread_local! {
    static CALLS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// How many values this thread's needle route has returned (for per-route cost statistics,
/// like `kernels::mpfr_fallbacks`: read before and after an evaluation).
pub fn calls() -> u64 {
    CALLS.with(|c| c.get())
}

/// Whether the needle route applies and, if so, the integrals of `w` against D^{−p/2} over Δ
/// (slots of [`Weights::slots`]). f64 only; the caller normalises the scale.
pub fn integrate(q: &Query<f64>, p: u32, w: Weights) -> Option<Vec<f64>> {
    integrate_kind(q, p, Kind::Panel(w))
}

/// [`integrate`] for any [`Kind`].
pub fn integrate_kind(q: &Query<f64>, p: u32, w: Kind) -> Option<Vec<f64>> {
    integrate_impl(q, p, w, false)
}

/// True when the route passes its shape test and its first panel on each side of P's foot
/// (P at least a local width from the panel by it): the tests that decline most of the
/// points it declines, without integrating (the later τ panels can still decline one).
pub fn first_panels_fit(q: &Query<f64>, p: u32) -> bool {
    integrate_impl(q, p, Kind::Panel(Weights::H00), true).is_some()
}

/// [`integrate_kind`], or with `dry` only its tests up to the first panels.
fn integrate_impl(q: &Query<f64>, p: u32, w: Kind, dry: bool) -> Option<Vec<f64>> {
    let (a, b, x, y, z) = (q.a, q.b, q.x, q.y, q.z);
    let tall = a < b;
    let (l, short) = if tall { (b, a) } else { (a, b) };
    let theta = short / l;
    // beyond NEEDLE_THETA, only where the panel route of the far field would take a thin
    // triangle (P at two global widths or more): the needle route replaces it there
    let thin_far = || super::farfield::geometric_route(q) == super::farfield::Route::ThinFar;
    if theta > THIN_THETA || (theta > NEEDLE_THETA && !thin_far()) {
        return None;
    }
    let (ps, pw) = if tall {
        (two_sum(b, -y), two_sum(a, -x))
    } else {
        ((x, 0.0), (y, 0.0))
    };
    let fr = Frame {
        tall,
        theta,
        ps,
        pw,
        z2: z * z,
        a,
        b,
        x,
        y,
        p,
        w,
    };
    let f = ps.0.clamp(0.0, l);
    // s − s_P at s = f, exactly up to one rounding
    let o = (f - ps.0) - ps.1;
    let slots = w.slots();
    debug_assert!(slots <= 15);
    let mut sum = PanelSum::default();
    let mut outer: Vec<(f64, f64, f64)> = Vec::with_capacity(64);
    for upper in [true, false] {
        let extent = if upper { l - f } else { f };
        if extent <= 0.0 {
            continue;
        }
        let sgn = if upper { 1.0 } else { -1.0 };
        let s_at = |e: f64| if upper { f + e } else { f - e };
        let range = |e0: f64, e1: f64| {
            let (s0, s1) = (s_at(e0), s_at(e1));
            (s0.min(s1), s0.max(s1))
        };
        // first panel: plain Gauss in e on [0, ℓ₀], ℓ₀ ≈ the distance from P to (f, ·)
        let (d0, _) = fr.box_distance(f, f);
        if d0 == 0.0 {
            return None;
        }
        let mut l0 = d0.min(extent);
        let mut ok = false;
        for _ in 0..4 {
            let (sa, sb) = range(0.0, l0);
            let (d, wmax) = fr.box_distance(sa, sb);
            if d >= WIDTH_RATIO * wmax && d >= l0 {
                ok = true;
                break;
            }
            l0 *= 0.5;
        }
        if !ok {
            return None;
        }
        if dry {
            continue;
        }
        {
            let (sa, sb) = range(0.0, l0);
            let (d, wmax) = fr.box_distance(sa, sb);
            let nr = order_for_ratio(d / l0) + extra(w.degree());
            let nt = fr.inner_order(d, wmax);
            outer.clear();
            for &(xs, ws) in gauss_legendre::<f64>(nr) {
                let e = (1.0 + xs) * 0.5 * l0;
                outer.push((s_at(e), o + sgn * e, ws * 0.5 * l0));
            }
            sum.add_panel(&fr, &outer, nt, slots);
        }
        if l0 >= extent {
            continue;
        }
        // then panels in τ = ln e up to ln(extent)
        let pw_sum = pw.0 + pw.1;
        let (mut ta, tend) = (l0.ln(), extent.ln());
        let mut guard = 0;
        while ta < tend {
            guard += 1;
            if guard > 100 {
                return None;
            }
            let ea = ta.exp();
            let mut tlen = MAX_TAU.min(tend - ta);
            let mut placed = false;
            // a panel shorter than MAX_TAU/16 means P is within about a width of the needle
            // along the way: the closed forms serve it
            for _ in 0..4 {
                let tb = if ta + tlen >= tend { tend } else { ta + tlen };
                let eb = if tb == tend { extent } else { tb.exp() };
                let (sa, sb) = range(ea, eb);
                let (d, wmax) = fr.box_distance(sa, sb);
                if d < WIDTH_RATIO * wmax {
                    tlen *= 0.5;
                    continue;
                }
                // the pole: ρ from the strip's nearest w (conservative in ρ), and the
                // poles of the rays w = θts themselves, whose real parts lie off s_P
                // towards the panel by up to ~θ·ρ (`ray_poles`)
                let dw = (-pw_sum).max(pw_sum - wmax).max(0.0);
                let rho = (dw * dw + fr.z2).sqrt();
                let pole = tau_pole(o, rho, upper);
                let dist = ray_poles(&fr, o, upper)
                    .into_iter()
                    .map(|p| seg_distance(p, ta, tb))
                    .fold(seg_distance(pole, ta, tb), f64::min);
                let r = dist / (tb - ta);
                if r < 0.6 {
                    tlen *= 0.5;
                    continue;
                }
                // (+2 for p = 4: D⁻² has double poles, whose Gauss error carries a factor ~n
                // over the simple pole's ρ^{−2n} that `order_for_ratio` is set for)
                let nr =
                    order_for_ratio(r).max(10) + extra(w.degree()) + if p == 4 { 2 } else { 0 };
                let nt = fr.inner_order(d, wmax);
                let (lt, ht) = (ta, tb - ta);
                outer.clear();
                for &(xs, ws) in gauss_legendre::<f64>(nr) {
                    let e = (lt + (1.0 + xs) * 0.5 * ht).exp();
                    outer.push((s_at(e), o + sgn * e, ws * 0.5 * ht * e));
                }
                sum.add_panel(&fr, &outer, nt, slots);
                ta = tb;
                placed = true;
                break;
            }
            if !placed {
                return None;
            }
        }
    }
    if dry {
        return Some(Vec::new());
    }
    CALLS.with(|c| c.set(c.get() + 1));
    Some(sum.total(slots))
}

/// The route's sum over its panels: each panel summed on its own (its terms are of like
/// size, within the factor e⁴ of one τ panel and the Gauss weights), the panel totals
/// accumulated with TwoSum compensation.
///
/// Summed into one running total node by node, the far τ panels' terms fall below half an
/// ulp of the total and are lost, all with the same sign: from the apex of a needle at
/// θ = 0.083 (P at z = 290 by the apex, L = 1.2·10¹¹) the ten τ panels out to the tip add
/// over a thousand terms, and H_{0,0,4} came out 1.2e-14 low (3.75e-15 before p = 4 had two
/// nodes more per panel: smaller terms, more of them lost).
#[derive(Default)]
struct PanelSum {
    hi: [f64; 15],
    lo: [f64; 15],
    part: [f64; 15],
}

impl PanelSum {
    fn add_panel(&mut self, fr: &Frame, outer: &[(f64, f64, f64)], nt: usize, slots: usize) {
        self.part[..slots].fill(0.0);
        fr.add_nodes(outer, nt, &mut self.part[..slots]);
        for i in 0..slots {
            let (s, e) = two_sum(self.hi[i], self.part[i]);
            self.hi[i] = s;
            self.lo[i] += e;
        }
    }

    fn total(&self, slots: usize) -> Vec<f64> {
        (0..slots).map(|i| self.hi[i] + self.lo[i]).collect()
    }
}

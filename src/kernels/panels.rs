//! Gauss panel rules for the H integrals (eq. 49, and its p = 2 analogue of §4.2) where the
//! integrand is smooth on Δ: P at a distance δ > 0 (in R³) from the triangle.
//!
//! ```text
//! ∫∫_Δ w(ξ, η) / D^{p/2} dξ dη,   D = (ξ−x)² + (η−y)² + z²,   p ∈ {2, 4}
//! ```
//!
//! with the weights of [`Weights`]: 1, the bilinear set (1, ξ, η, ξη), the moments about P
//! (1, u, v, uv) or the table ξ^m η^n, m + n ≤ deg (order of [`super::table::idx`]).
//!
//! One Duffy map from the triangle's smallest-angle vertex A (V0 = (0,0) when b ≤ a, V2 =
//! (a,b) otherwise) over the opposite edge B₁B₂: q = A + r·(E₁ + t·E₂), E₁ = B₁ − A,
//! E₂ = B₂ − B₁, (r, t) ∈ \[0,1\]², dS = ab·r dr dt. The unit square is cut into dyadic panels
//! (exact corners), each halved across its longer physical side until it lies at least
//! `min_ratio` of its diameter away from P. A thin triangle far from P along its length needs
//! halving in r only (about 2·log₂(diam/δ) panels); a point within a width of it is approached
//! by panels halved in both directions (a graded mesh towards P's nearest point). Each panel
//! takes a Gauss–Legendre product rule whose order in each direction comes from the
//! Bernstein-ellipse bound for δ over the panel's extent in that direction.
//!
//! Rounding: node coordinates relative to P are formed as (panel corner − P), correctly
//! rounded from the corner's exact unit coordinates by one fma, plus an offset of the panel's
//! size, so a node near P is known to eps·|node − P|; the absolute coordinates ξ = αa, η = βb
//! that the weights need come from unit coordinates too (relative accuracy of the weights).
//! All weights except the moments about P are ≥ 0 on Δ, so the panel sums do not cancel.
//!
//! (Longest-edge bisection of the triangle, used before, keeps a needle's aspect at every
//! scale: a thin triangle seen from close by took ~10⁵ pieces and tens of milliseconds.)

use super::query::Query;
use super::table::{idx, table_len};
use crate::precision::Real;
use crate::quadrature::gauss::gauss_legendre;

/// Which weights a panel integration accumulates, and in which slots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weights {
    /// 1 only (one slot).
    H00,
    /// 1, ξ, η, ξη (four slots: the H functions of [`super::query::Moments`]).
    Bilinear,
    /// 1, u, v, uv with u = ξ − x, v = η − y (four slots: moments about P).
    AboutP,
    /// ξ^m η^n for m + n ≤ deg, in the order of [`super::table::idx`].
    Table(u32),
    /// ξ^m η^n alone (one slot), with the nodes and the products of `Table(m + n)`, so that
    /// its value is bit for bit that table's entry: the per-value entry points' weight.
    Monomial(u32, u32),
}

impl Weights {
    /// Number of accumulator slots.
    pub fn slots(self) -> usize {
        match self {
            Weights::H00 => 1,
            Weights::Bilinear | Weights::AboutP => 4,
            Weights::Table(d) => table_len(d),
            Weights::Monomial(..) => 1,
        }
    }

    /// Polynomial degree of the weights.
    fn degree(self) -> u32 {
        match self {
            Weights::H00 => 0,
            Weights::Bilinear | Weights::AboutP => 2,
            Weights::Table(d) => d,
            Weights::Monomial(m, n) => m + n,
        }
    }

    /// Gauss nodes added per direction for the polynomial weight.
    fn extra_nodes(self) -> usize {
        match self.degree() {
            0 => 0,
            d => d.div_ceil(2) as usize + 1,
        }
    }
}

/// Panels at least this many diameters from P are integrated (below it they are halved),
/// except where the caller asks for less (the whole triangle far away).
pub const PIECE_RATIO: f64 = 2.0;
/// Halvings per direction at most (dyadic corners stay exact in f64 products).
const MAX_DEPTH: u32 = 26;

/// Gauss order for a distance ratio r = δ/extent: the Bernstein-ellipse bound
/// ρ^(−2n) ≤ 2^(−56) with ρ = 2r + √(4r² − 1).
pub fn order_for_ratio(r: f64) -> usize {
    (crate::quadrature::gauss::order_for_ratio(r) + 1).clamp(5, 20)
}

/// The Duffy map of the module comment, in unit coordinates (α, β) with ξ = αa, η = βb.
struct Map<'a, R> {
    q: &'a Query<R>,
    /// apex at V2 = (1, 1) (else V0 = (0, 0))
    tall: bool,
    z2: R,
    /// E₁, E₂ in physical coordinates
    e1: (R, R),
    e2: (R, R),
    w: Weights,
    p: u32,
}

impl<R: Real> Map<'_, R> {
    /// Unit coordinates of the map's point (r, t) (exact for dyadic r, t of modest depth).
    fn unit(&self, r: &R, t: &R) -> (R, R) {
        let rt = r.clone() * t;
        if self.tall {
            // (1,1) + r(−1,−1) + rt(1,0)
            (R::one() - r + rt, R::one() - r)
        } else {
            (r.clone(), rt)
        }
    }

    /// The point (r, t) relative to P, correctly rounded from exact unit coordinates.
    fn rel(&self, r: &R, t: &R) -> (R, R) {
        let (al, be) = self.unit(r, t);
        let (mx, my) = (-self.q.x.clone(), -self.q.y.clone());
        (
            R::mul_add(&al, &self.q.a, &mx),
            R::mul_add(&be, &self.q.b, &my),
        )
    }
}

fn dist<R: Real>(a: &(R, R), b: &(R, R)) -> R {
    (b.0.clone() - &a.0).hypot(&(b.1.clone() - &a.1))
}

/// Distance from the origin (P) to the segment ab.
fn seg_dist<R: Real>(a: &(R, R), b: &(R, R)) -> R {
    let (ex, ey) = (b.0.clone() - &a.0, b.1.clone() - &a.1);
    let l2 = ex.sqr() + ey.sqr();
    if l2.is_zero() {
        return a.0.hypot(&a.1);
    }
    let t = (-(a.0.clone() * &ex + a.1.clone() * &ey) / &l2)
        .max(R::zero())
        .min(R::one());
    (a.0.clone() + t.clone() * &ex).hypot(&(a.1.clone() + t * &ey))
}

/// Distance from the origin to a convex polygon (0 inside or on it).
fn polygon_distance<R: Real>(c: &[(R, R)]) -> R {
    let (mut pos, mut neg) = (false, false);
    let mut best: Option<R> = None;
    for i in 0..c.len() {
        let (a, b) = (&c[i], &c[(i + 1) % c.len()]);
        let cross = a.0.clone() * &b.1 - a.1.clone() * &b.0;
        if cross > R::zero() {
            pos = true;
        } else if cross < R::zero() {
            neg = true;
        }
        let d = seg_dist(a, b);
        best = Some(match best {
            Some(x) => x.min(d),
            None => d,
        });
    }
    if pos && neg {
        best.expect("non-empty polygon")
    } else {
        R::zero()
    }
}

thread_local! {
    static CALLS: super::counters::RouteCounter =
        const { super::counters::RouteCounter::new() };
}

/// How many times this thread has integrated by subdivided panels ([`integrate`]) and by the
/// one far panel ([`integrate_far`]) (for per-route cost statistics, like
/// `kernels::mpfr_fallbacks`: read before and after an evaluation).
pub fn calls() -> (u64, u64) {
    CALLS.with(|c| c.get())
}

fn count(i: usize) {
    CALLS.with(|c| c.bump(i));
}

/// Integrate the weights `w` against D^{−p/2} over Δ by panels at least `min_ratio` diameters
/// from P (at most [`PIECE_RATIO`]), adding into `acc` (length `w.len()`). Returns false,
/// leaving `acc` unspecified, when more than `budget` panels (or more than `MAX_DEPTH`
/// halvings) would be needed: P is then too close for the panel route to pay.
pub fn integrate<R: Real>(
    q: &Query<R>,
    p: u32,
    w: Weights,
    min_ratio: f64,
    budget: usize,
    acc: &mut [R],
) -> bool {
    debug_assert_eq!(acc.len(), w.slots());
    count(0);
    walk(q, p, w, min_ratio, budget, Some(acc))
}

/// True when [`integrate`] at `min_ratio` would succeed within `budget` panels: the same
/// subdivision, without the Gauss rules (a fraction of their cost). Callers that may fall
/// back to another route ask this first, so that a point beyond the budget does not pay for
/// `budget` panels it then throws away (measured: ~0.46 ms of the ~0.6 ms such a point cost).
pub fn fits<R: Real>(q: &Query<R>, min_ratio: f64, budget: usize) -> bool {
    walk(q, 4, Weights::H00, min_ratio, budget, None)
}

/// The subdivision of [`integrate`], integrating into `acc` when given (else only counting).
fn walk<R: Real>(
    q: &Query<R>,
    p: u32,
    w: Weights,
    min_ratio: f64,
    budget: usize,
    acc: Option<&mut [R]>,
) -> bool {
    let tall = q.a < q.b;
    let zero = R::zero();
    let (e1, e2) = if tall {
        ((-q.a.clone(), -q.b.clone()), (q.a.clone(), zero.clone()))
    } else {
        ((q.a.clone(), zero.clone()), (zero.clone(), q.b.clone()))
    };
    let map = Map {
        q,
        tall,
        z2: q.z.sqr(),
        e1,
        e2,
        w,
        p,
    };
    let mut count = 0usize;
    let (one, ratio) = (R::one(), min_ratio.min(PIECE_RATIO));
    panel(
        &map,
        [&zero, &one, &zero, &one],
        (0, 0),
        ratio,
        budget,
        &mut count,
        acc,
    )
}

/// The whole triangle as one panel, for P at `ratio` ≥ 1 diameters from Δ's bounding box
/// (the far route's cheap test, a lower bound on the true distance ratio): no distance
/// computation, order from that ratio in both directions.
pub fn integrate_far<R: Real>(q: &Query<R>, p: u32, w: Weights, ratio: f64, acc: &mut [R]) {
    count(1);
    let tall = q.a < q.b;
    let zero = R::zero();
    let (e1, e2) = if tall {
        ((-q.a.clone(), -q.b.clone()), (q.a.clone(), zero.clone()))
    } else {
        ((q.a.clone(), zero.clone()), (zero.clone(), q.b.clone()))
    };
    let map = Map {
        q,
        tall,
        z2: q.z.sqr(),
        e1,
        e2,
        w,
        p,
    };
    let one = R::one();
    let c0 = map.rel(&zero, &zero);
    let n = order_for_ratio(ratio) + w.extra_nodes();
    rule(&map, [&zero, &one, &zero, &one], &c0, n, n, acc);
}

/// One panel [r₀, r₁] × [t₀, t₁]: halve it or integrate it.
fn panel<R: Real>(
    m: &Map<'_, R>,
    [r0, r1, t0, t1]: [&R; 4],
    (dr_depth, dt_depth): (u32, u32),
    min_ratio: f64,
    budget: usize,
    count: &mut usize,
    mut acc: Option<&mut [R]>,
) -> bool {
    let c = [m.rel(r0, t0), m.rel(r1, t0), m.rel(r1, t1), m.rel(r0, t1)];
    let delta = polygon_distance(&c).hypot(&m.q.z);
    // extents along r (the two r-sides) and along t (the two t-sides), and the diameter
    let len_r = dist(&c[0], &c[1]).max(dist(&c[3], &c[2]));
    let len_t = dist(&c[0], &c[3]).max(dist(&c[1], &c[2]));
    let diam = dist(&c[0], &c[2])
        .max(dist(&c[1], &c[3]))
        .max(len_r.clone())
        .max(len_t.clone());
    let ratio = (delta.clone() / &diam).to_f64();
    if ratio < min_ratio {
        let split_r = len_r >= len_t;
        if (split_r && dr_depth >= MAX_DEPTH) || (!split_r && dt_depth >= MAX_DEPTH) {
            return false;
        }
        if split_r {
            let mid = (r0.clone() + r1).ldexp(-1);
            let d = (dr_depth + 1, dt_depth);
            return panel(
                m,
                [r0, &mid, t0, t1],
                d,
                PIECE_RATIO,
                budget,
                count,
                acc.as_deref_mut(),
            ) && panel(m, [&mid, r1, t0, t1], d, PIECE_RATIO, budget, count, acc);
        }
        let mid = (t0.clone() + t1).ldexp(-1);
        let d = (dr_depth, dt_depth + 1);
        return panel(
            m,
            [r0, r1, t0, &mid],
            d,
            PIECE_RATIO,
            budget,
            count,
            acc.as_deref_mut(),
        ) && panel(m, [r0, r1, &mid, t1], d, PIECE_RATIO, budget, count, acc);
    }
    *count += 1;
    if *count > budget {
        return false;
    }
    let Some(acc) = acc else {
        return true; // a dry run only counts
    };
    let extra = m.w.extra_nodes();
    let nr = order_for_ratio((delta.clone() / &len_r).to_f64()) + extra;
    let nt = order_for_ratio((delta / &len_t).to_f64()) + extra;
    rule(m, [r0, r1, t0, t1], &c[0], nr, nt, acc);
    true
}

/// The Gauss product rule of orders (nr, nt) on one panel; `c0` is its corner (r₀, t₀)
/// relative to P.
fn rule<R: Real>(
    m: &Map<'_, R>,
    [r0, r1, t0, t1]: [&R; 4],
    c0: &(R, R),
    nr: usize,
    nt: usize,
    acc: &mut [R],
) {
    let q = m.q;
    let (hr, ht) = (r1.clone() - r0, t1.clone() - t0);
    let (rule_r, rule_t) = (gauss_legendre::<R>(nr), gauss_legendre::<R>(nt));
    // dS = ab·r dr dt; the rules live on [−1, 1]: a factor ¼·hr·ht
    let jac = (q.a.clone() * &q.b * &hr * &ht).ldexp(-2);
    let corner = m.unit(r0, t0);
    // unit-coordinate steps: α − α₀ = dr·e₁α + (dr·t + r₀·dt)·e₂α, likewise β
    let (e1a, e1b, e2a, e2b) = if m.tall {
        (-R::one(), -R::one(), R::one(), R::zero())
    } else {
        (R::one(), R::zero(), R::zero(), R::one())
    };
    let deg = m.w.degree() as usize;
    let mut part: [R; 15] = std::array::from_fn(|_| R::zero());
    let mut xp: [R; 5] = std::array::from_fn(|_| R::one());
    let mut yp: [R; 5] = std::array::from_fn(|_| R::one());
    for (xs, ws) in rule_r {
        let dr = (R::one() + xs).ldexp(-1) * &hr; // r − r₀
        let r = r0.clone() + &dr;
        let wr = ws.clone() * &r * &jac;
        for (xt, wt) in rule_t {
            let dt = (R::one() + xt).ldexp(-1) * &ht; // t − t₀
            let t = t0.clone() + &dt;
            let s = dr.clone() * &t + r0.clone() * &dt; // rt − r₀t₀
            let (du, dv) = (
                dr.clone() * &m.e1.0 + s.clone() * &m.e2.0,
                dr.clone() * &m.e1.1 + s.clone() * &m.e2.1,
            );
            let (u, v) = (c0.0.clone() + &du, c0.1.clone() + &dv);
            let d = u.sqr() + v.sqr() + &m.z2;
            let k = wr.clone() * wt / if m.p == 2 { d } else { d.sqr() };
            match m.w {
                Weights::H00 => {}
                Weights::AboutP => {
                    part[1] += k.clone() * &u;
                    part[2] += k.clone() * &v;
                    part[3] += k.clone() * u * v;
                }
                Weights::Monomial(mm, n) => {
                    let al = corner.0.clone() + dr.clone() * &e1a + s.clone() * &e2a;
                    let be = corner.1.clone() + dr.clone() * &e1b + s * &e2b;
                    let (xi, eta) = (al * &q.a, be * &q.b);
                    for i in 1..=mm as usize {
                        xp[i] = xp[i - 1].clone() * &xi;
                    }
                    for i in 1..=n as usize {
                        yp[i] = yp[i - 1].clone() * &eta;
                    }
                    if mm + n > 0 {
                        part[0] += k.clone() * &xp[mm as usize] * &yp[n as usize];
                    }
                }
                Weights::Bilinear | Weights::Table(_) => {
                    let al = corner.0.clone() + dr.clone() * &e1a + s.clone() * &e2a;
                    let be = corner.1.clone() + dr.clone() * &e1b + s * &e2b;
                    let (xi, eta) = (al * &q.a, be * &q.b);
                    if m.w == Weights::Bilinear {
                        part[1] += k.clone() * &xi;
                        part[2] += k.clone() * &eta;
                        part[3] += k.clone() * xi * eta;
                    } else {
                        for i in 1..=deg {
                            xp[i] = xp[i - 1].clone() * &xi;
                            yp[i] = yp[i - 1].clone() * &eta;
                        }
                        for dd in 1..=deg as u32 {
                            for n in 0..=dd {
                                let mm = dd - n;
                                part[idx(mm, n)] += k.clone() * &xp[mm as usize] * &yp[n as usize];
                            }
                        }
                    }
                }
            }
            if !matches!(m.w, Weights::Monomial(mm, n) if mm + n > 0) {
                part[0] += k;
            }
        }
    }
    for (a, v) in acc.iter_mut().zip(part) {
        *a += v;
    }
}

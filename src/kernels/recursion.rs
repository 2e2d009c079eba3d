//! H_{m,n,4} for every m + n ≤ 4 through Lemma 4.2 (docs/conventions.md §3, eqs. 63–64):
//!
//! ```text
//! L^ξ_{m−1,n} := ∮_∂Δ ξ^{m−1} η^n / D · ν_ξ dl = (m−1) H_{m−2,n,2} + 2x H_{m−1,n} − 2 H_{m,n}   (63)
//! L^η_{m,n−1} := ∮_∂Δ ξ^m η^{n−1} / D · ν_η dl = (n−1) H_{m,n−2,2} + 2y H_{m,n−1} − 2 H_{m,n}   (64)
//! ```
//!
//! solved for H_{m,n}. The base H_{0,0,4} is [`super::stable::h00`], the p = 2 terms come from
//! [`super::h2`] (m + n ≤ 2 is all the recursion needs), and the boundary integrals are in closed
//! form: on each edge (ξ, η) = foot + t τ is linear in t, so ξ^i η^j is a polynomial of degree
//! i + j ≤ 3 in t, P(t) = Σ p_k t^k, integrated against 1/(s² + t²) through
//! L₀ = [`line_a`] and L₁ = ½ [`line_b`]: P = Q·(s² + t²) + R with Q = p₃t + p₂, so that
//! ∫ P/(s²+t²) = (p₀ − s²p₂) L₀ + (p₁ − s²p₃) L₁ + ∫ Q dt. The polynomial part ∫ Q dt is
//! formed from the edge's exact vertex differences Δ = len·τ and midpoint M (Q's value at
//! the midpoint times len; see [`edge_integral`]), not as p₂ len + p₃ ½len(t₁+t₂) from the
//! rounded p_k, τ and t: on a tall triangle's two long edges, whose ∮ η³ν_ξ/D cancel by
//! ~100 when P is by the short edge's middle, the hypotenuse's part was off by 6 ulps that
//! way (τ_η³ and ½len(t₁+t₂), each a few), and H_{1,3,4} by 1.27e-14; now 1 ulp and 5e-16.
//! On the standard triangle ν_ξ is 0 (bottom), 1 (vertical), −b/ℓ (hypotenuse) and ν_η is −1,
//! 0, a/ℓ.
//!
//! Two orders are provided: [`Order::XiFirst`] climbs η with (64) at m = 0 and then ξ with (63);
//! [`Order::EtaFirst`] climbs ξ with (63) at n = 0 and then η with (64). For m, n ≥ 1 they use
//! different identities and different intermediate values, which the tests compare.
//!
//! Stability: near Δ the terms 2x H_{m−1,n} carry the same leading behaviour (x^m y^n Ω/(2z²)
//! as z → 0) as the result, so no O(1/z²) cancellation appears; far from Δ (|P| ≫ diam) each
//! step cancels like |P|/diam, so f64 takes the Gauss route there (the p = 4 geometric test)
//! and multiple precision adds guard bits per degree. Near Δ the steps still cancel when P lies
//! beside the triangle far (in ξ or η) from where the weight sits; f64 detects this with a
//! running error estimate and recomputes by the polar split of [`super::polar`] (a sum of
//! positive terms; every such point with z > 0, or with P's foot off Δ), and only where that
//! does not apply (foot in Δ at z = 0) by the Gauss panels of [`super::panels`] (weights
//! ξ^m η^n directly, no recursion; ≤ NEAR_BUDGET panels), or in MPFR where P is too close to
//! Δ for the panels. Before the polar route (measured on 2100 points of the seven sweep regions (300 each,
//! seed 0x5eed + region): 864 take the far/needle panel route, 478 need the fallback, of which
//! the panels serve 208 within 64 panels and 335 within 256 (NEAR_BUDGET is 128), MPFR the rest (P over Δ or within ~1e-4 diam of it at small z,
//! 0.2–10 ms each); worst f64 error over m + n ≤ 4 then 1.1e-14 (5e-15 for all but H_{1,3}).)
//! The panel count is checked by a dry subdivision first ([`super::panels::fits`]), so that a
//! point beyond the budget does not pay for panels it throws away. Raising the budget does not
//! pay: budget 256 serves 79 more points at ~0.8 ms each, MPFR takes ~0.2 ms for them.

use super::edges::{Edges, line_a, line_b};
use super::h2::moments2_closed;
use super::query::Query;
use super::stable;
use super::table::{idx, table_len};
use crate::precision::Real;

/// Which entries of a table a computation needs: all of them, or (under [`Order::XiFirst`])
/// the chain that one entry H_{m,n} is climbed by: H_{0,0} … H_{0,n} by (64), then
/// H_{1,n} … H_{m,n} by (63). The per-value entry point computes only that chain (its
/// values are the table's, bit for bit) and tests only its target's error estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Need {
    All,
    Chain(u32, u32),
}

impl Need {
    /// Whether entry (m, n) is computed.
    pub fn has(self, m: u32, n: u32) -> bool {
        match self {
            Need::All => true,
            Need::Chain(tm, tn) => (m == 0 && n <= tn) || (n == tn && m <= tm),
        }
    }
}

/// Which identity climbs first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    XiFirst,
    EtaFirst,
}

/// The per-edge data the boundary integrals need: foot of P (absolute coordinates), direction,
/// normal, the moments L_k = ∫ t^k/(s²+t²) dt, k ≤ 1, s² = h² + z², the edge's end-to-end
/// difference Δ = len·τ and midpoint M (both exact: ±a, ±b or 0, and halves of vertex
/// coordinates), and the coefficients of ξ^i and η^j (i, j ≤ 3) as polynomials in t along
/// the edge (`pu[i]`, `pv[j]`, from `lin_pow`).
pub struct EdgeMoments<R> {
    pub foot: (R, R),
    pub tau: (R, R),
    pub nu: (R, R),
    pub l: [R; 2],
    pub s2: R,
    pub delta: (R, R),
    pub mid: (R, R),
    pub pu: [[R; 4]; 4],
    pub pv: [[R; 4]; 4],
}

/// The three edges' data (input validated).
pub fn edge_moments<R: Real>(q: &Query<R>) -> [EdgeMoments<R>; 3] {
    edge_moments_from(&Edges::new(q), q)
}

/// [`edge_moments`] from the edge geometry already at hand.
pub fn edge_moments_from<R: Real>(e: &Edges<R>, q: &Query<R>) -> [EdgeMoments<R>; 3] {
    let z2 = q.z.sqr();
    // an array literal rather than `array::from_fn`, which moved each 42-number element
    // through four copies
    [
        edge_moment(e, q, &z2, 0),
        edge_moment(e, q, &z2, 1),
        edge_moment(e, q, &z2, 2),
    ]
}

/// Edge `i`'s [`EdgeMoments`] (z2 = z²).
#[inline(always)]
fn edge_moment<R: Real>(e: &Edges<R>, q: &Query<R>, z2: &R, i: usize) -> EdgeMoments<R> {
    {
        let ed = &e.edges[i];
        let s2 = ed.h.sqr() + z2;
        let s = s2.sqrt();
        let l0 = line_a(&s, ed);
        let l1 = line_b(&s2, ed).ldexp(-1);
        let (a2, b2) = (q.a.ldexp(-1), q.b.ldexp(-1));
        // (Δ, M): bottom (0,0) → (a,0), vertical (a,0) → (a,b), hypotenuse (a,b) → (0,0)
        let (delta, mid) = match i {
            0 => ((q.a.clone(), R::zero()), (a2, R::zero())),
            1 => ((R::zero(), q.b.clone()), (q.a.clone(), b2)),
            _ => ((-q.a.clone(), -q.b.clone()), (a2, b2)),
        };
        let foot = match i {
            0 => (q.x.clone(), R::zero()),   // bottom: η = 0
            1 => (q.a.clone(), q.y.clone()), // vertical: ξ = a
            // one rounding each (fused): the foot's η is a degree-3 coefficient's base
            _ => (
                R::mul_add(&ed.h, &ed.nu_u, &q.x),
                R::mul_add(&ed.h, &ed.nu_v, &q.y),
            ),
        };
        let pu = std::array::from_fn(|k| lin_pow(&foot.0, &ed.tau_u, k as u32));
        let pv = std::array::from_fn(|k| lin_pow(&foot.1, &ed.tau_v, k as u32));
        EdgeMoments {
            foot,
            tau: (ed.tau_u.clone(), ed.tau_v.clone()),
            nu: (ed.nu_u.clone(), ed.nu_v.clone()),
            l: [l0, l1],
            s2,
            delta,
            mid,
            pu,
            pv,
        }
    }
}

/// Coefficients of (c + d t)^i in t (i ≤ 3; the slots above i are 0).
fn lin_pow<R: Real>(c: &R, d: &R, i: u32) -> [R; 4] {
    debug_assert!(i <= 3);
    let mut p: [R; 4] = std::array::from_fn(|_| R::zero());
    p[0] = R::one();
    for k in 0..i as usize {
        // times (c + d t), from the top slot down so that each p[j] is read before it is written
        p[k + 1] = d.clone() * &p[k];
        for j in (1..=k).rev() {
            p[j] = c.clone() * &p[j] + d.clone() * &p[j - 1];
        }
        p[0] = c.clone() * &p[0];
    }
    p
}

/// ∫ ξ^i η^j / (s² + t²) dt along one edge (i + j ≤ 3): (p₀ − s²p₂) L₀ + (p₁ − s²p₃) L₁
/// plus the polynomial part ∫ Q dt = len·Q(t_M) (module docs).
///
/// With ξ^i η^j a product of linear factors f_k + g_k t (f the foot's coordinate, g τ's; the
/// first factor, which carries M, is one of ξ's where i ≥ j, else one of η's),
/// len·g_k = Δ_k and f_k + g_k t_M = M_k, so that for degree 2 len·Q = g₁Δ₂ and for degree 3
/// len·Q(t_M) = M₁g₂Δ₃ + f₂g₁Δ₃ + f₃g₁Δ₂: one rounded direction component per term, the
/// rest exact or the foot's (one rounding).
pub fn edge_integral<R: Real>(em: &EdgeMoments<R>, i: u32, j: u32) -> R {
    assert!(i + j <= 3, "edge_integral: degree {} > 3", i + j);
    let (pu, pv) = (&em.pu[i as usize], &em.pv[j as usize]);
    let d = (i + j) as usize;
    let mut p: [R; 4] = std::array::from_fn(|_| R::zero());
    for (a, ca) in pu.iter().enumerate().take(i as usize + 1) {
        if ca.is_zero() {
            continue;
        }
        for (b, cb) in pv.iter().enumerate().take(j as usize + 1) {
            p[a + b] += ca.clone() * cb;
        }
    }
    let [l0, l1] = &em.l;
    if d < 2 {
        return p[0].clone() * l0 + p[1].clone() * l1;
    }
    let s2 = &em.s2;
    let rem = (p[0].clone() - s2.clone() * &p[2]) * l0 + (p[1].clone() - s2.clone() * &p[3]) * l1;
    rem + poly_part(em, i, j)
}

/// len·Q(t_M) of [`edge_integral`] (2 ≤ i + j ≤ 3).
fn poly_part<R: Real>(em: &EdgeMoments<R>, i: u32, j: u32) -> R {
    let ((gu, gv), (fu, fv)) = (&em.tau, &em.foot);
    let ((du, dv), (mu, mv)) = (&em.delta, &em.mid);
    match (i, j) {
        (2, 0) => gu.clone() * du,
        (1, 1) => gu.clone() * dv,
        (0, 2) => gv.clone() * dv,
        // factors u u u: M_u g_u Δ_u + 2 f_u g_u Δ_u
        (3, 0) => gu.clone() * du * (mu.clone() + fu.clone().ldexp(1)),
        // u u v: M_u g_u Δ_v + f_u g_u Δ_v + f_v g_u Δ_u
        (2, 1) => gu.clone() * ((mu.clone() + fu) * dv + fv.clone() * du),
        // v v u (mirrored): M_v g_v Δ_u + f_v g_v Δ_u + f_u g_v Δ_v
        (1, 2) => gv.clone() * ((mv.clone() + fv) * du + fu.clone() * dv),
        // v v v
        (0, 3) => gv.clone() * dv * (mv.clone() + fv.clone().ldexp(1)),
        _ => unreachable!("poly_part: degree {} not 2 or 3", i + j),
    }
}

/// L^ξ_{i,j} = ∮ ξ^i η^j ν_ξ / D dl (closed form).
pub fn boundary_xi<R: Real>(em: &[EdgeMoments<R>], i: u32, j: u32) -> R {
    let mut s = R::zero();
    for e in em {
        if !e.nu.0.is_zero() {
            s += e.nu.0.clone() * edge_integral(e, i, j);
        }
    }
    s
}

/// L^η_{i,j} = ∮ ξ^i η^j ν_η / D dl (closed form).
pub fn boundary_eta<R: Real>(em: &[EdgeMoments<R>], i: u32, j: u32) -> R {
    let mut s = R::zero();
    for e in em {
        if !e.nu.1.is_zero() {
            s += e.nu.1.clone() * edge_integral(e, i, j);
        }
    }
    s
}

/// H_{m,n} from (63): ½[(m−1)H_{m−2,n,2} + 2x H_{m−1,n} − L^ξ_{m−1,n}] (m ≥ 1).
fn step63<R: Real>(m: u32, n: u32, q: &Query<R>, h4: &[R], h2: &[R], em: &[EdgeMoments<R>]) -> R {
    let mut v = (q.x.clone() * &h4[idx(m - 1, n)]).ldexp(1) - boundary_xi(em, m - 1, n);
    if m >= 2 {
        v += R::from_i64((m - 1) as i64) * &h2[idx(m - 2, n)];
    }
    v.ldexp(-1)
}

/// H_{m,n} from (64): ½[(n−1)H_{m,n−2,2} + 2y H_{m,n−1} − L^η_{m,n−1}] (n ≥ 1).
fn step64<R: Real>(m: u32, n: u32, q: &Query<R>, h4: &[R], h2: &[R], em: &[EdgeMoments<R>]) -> R {
    let mut v = (q.y.clone() * &h4[idx(m, n - 1)]).ldexp(1) - boundary_eta(em, m, n - 1);
    if n >= 2 {
        v += R::from_i64((n - 1) as i64) * &h2[idx(m, n - 2)];
    }
    v.ldexp(-1)
}

/// All H_{m,n,4}, m + n ≤ deg ≤ 4 (order of [`idx`]), by the recursion in the given order
/// (input validated; no far-field switch, no guard bits).
pub fn h4_table_closed<R: Real>(q: &Query<R>, deg: u32, order: Order) -> Vec<R> {
    let h2 = if deg >= 2 {
        moments2_closed(q)
    } else {
        Vec::new()
    };
    h4_table_closed_with(q, deg, order, &h2)
}

/// [`h4_table_closed`] with the p = 2 moments given (m + n ≤ 2, order of [`idx`]; unused and
/// may be empty when deg < 2).
pub fn h4_table_closed_with<R: Real>(q: &Query<R>, deg: u32, order: Order, h2: &[R]) -> Vec<R> {
    let edges = Edges::new(q);
    let em = edge_moments_from(&edges, q);
    let h4 = h4_table_from(q, deg, order, h2, &em, stable::h00(&edges, q), Need::All);
    h4.into_iter().take(table_len(deg)).collect()
}

/// The length of the degree-4 table, [`table_len`]`(4)`: the fixed size of the tables of
/// [`h4_table_from`] and [`f64_error_estimates_from`] (arrays, not vectors: the per-value
/// entry points then allocate nothing, where five vectors were ~1100 of a closed-form
/// value's ~11 700 instructions).
pub const TABLE4: usize = 15;

/// [`h4_table_closed_with`] from the edge data and H_{0,0,4} already at hand, in an array
/// of [`TABLE4`] slots whose first [`table_len`]`(deg)` hold the table (the rest 0).
pub fn h4_table_from<R: Real>(
    q: &Query<R>,
    deg: u32,
    order: Order,
    h2: &[R],
    em: &[EdgeMoments<R>; 3],
    h00: R,
    need: Need,
) -> [R; TABLE4] {
    assert!(deg <= 4, "h4_table: degree {deg} > 4");
    debug_assert!(need == Need::All || order == Order::XiFirst);
    let mut h4: [R; TABLE4] = std::array::from_fn(|_| R::zero());
    h4[0] = h00;
    match order {
        Order::XiFirst => {
            for n in 1..=deg {
                if need.has(0, n) {
                    h4[idx(0, n)] = step64(0, n, q, &h4, h2, em);
                }
            }
            for m in 1..=deg {
                for n in 0..=deg - m {
                    if need.has(m, n) {
                        h4[idx(m, n)] = step63(m, n, q, &h4, h2, em);
                    }
                }
            }
        }
        Order::EtaFirst => {
            for m in 1..=deg {
                h4[idx(m, 0)] = step63(m, 0, q, &h4, h2, em);
            }
            for n in 1..=deg {
                for m in 0..=deg - n {
                    h4[idx(m, n)] = step64(m, n, q, &h4, h2, em);
                }
            }
        }
    }
    h4
}

/// Bits the closed forms lose at this point by the f64 running error estimate (8 more for
/// margin; 2048 when the f64 evaluation itself is not finite).
pub fn estimated_loss_bits<R: Real>(q: &Query<R>, deg: u32) -> u32 {
    // normalised: at multiple precision q may be at any scale, the f64 estimate must not overflow
    let qf = super::scale::f64_query(q);
    let h2 = moments2_closed(&qf);
    let (e2, e4) = if deg == 0 {
        f64_error_estimates(&qf, &h2, &[0.0], 0)
    } else {
        let h4 = h4_table_closed_with(&qf, deg, Order::XiFirst, &h2);
        let (e2, e4) = f64_error_estimates(&qf, &h2, &h4, deg);
        (e2, vec![worst_relative(&h4, &e4)])
    };
    let rel = worst_relative(&h2, &e2).max(e4.iter().cloned().fold(0.0, f64::max));
    if !rel.is_finite() {
        return 2048;
    }
    ((rel / U).max(1.0).log2().ceil() as u32 + 8).min(2048)
}

// ---------------------------------------------------------------------------------------------
// f64: a running error estimate of the closed forms, and the multiple-precision fallback.
//
// The recursion and the assembly H_{m,n,2} = Σ x^i y^j J cancel when P lies far from the
// triangle's extent in ξ or η compared to where the weight sits (e.g. P beside the acute vertex
// of a thin triangle): each step multiplies the error by |x| (or |y|) over the moment ratio.
// In f64 the closed-form results are therefore accompanied by an estimate of their rounding
// error, propagated term by term from magnitudes (u·Σ|terms| at every sum, |x|·E through every
// step); where the estimate exceeds [`F64_TOL`] relative, the same closed forms are evaluated
// with MPFR at the precision the estimate asks for, and rounded to f64.

const U: f64 = f64::EPSILON / 2.0;

/// Panels the f64 route may spend where the closed forms cancel, before it falls back to MPFR.
pub const NEAR_BUDGET: usize = 128;

/// Relative error estimate above which f64 recomputes in multiple precision.
pub const F64_TOL: f64 = 1e-14;

/// Estimated absolute errors of (H_{m,n,2} for m+n ≤ 2, H_{m,n,4} for m+n ≤ deg) computed in
/// f64 by [`moments2_closed`] and [`h4_table_closed`] (XiFirst), given their values.
pub fn f64_error_estimates(
    q: &Query<f64>,
    h2: &[f64],
    h4: &[f64],
    deg: u32,
) -> (Vec<f64>, Vec<f64>) {
    let e = Edges::new(q);
    let em = edge_moments_from(&e, q);
    let mag0 = super::h2::h002_closed_mag(&e, q).1;
    let mag00 = stable::h00_and_magnitude(&e, q).1;
    let (e2, e4) = f64_error_estimates_from(q, &e, &em, mag0, mag00, h2, h4, deg, Need::All, None);
    (e2.to_vec(), e4[..table_len(deg)].to_vec())
}

/// [`f64_error_estimates`] from the edge data at hand: `mag0` the magnitude of H_{0,0,2}'s
/// terms ([`super::h2::h002_closed_mag`]), `mag00` that of H_{0,0,4}'s edge sum
/// ([`stable::h00_and_magnitude`]).
#[allow(clippy::too_many_arguments)]
pub fn f64_error_estimates_from(
    q: &Query<f64>,
    e: &Edges<f64>,
    em: &[EdgeMoments<f64>; 3],
    mag0: f64,
    mag00: f64,
    h2: &[f64],
    h4: &[f64],
    deg: u32,
    need: Need,
    logs: Option<&super::h2::EdgeLogs<f64>>,
) -> ([f64; 6], [f64; TABLE4]) {
    let est = Estimate::new(q, e, em, mag0, h2, logs);
    let e4 = est.e4(h2, h4, mag00, deg, need);
    (est.e2, e4)
}

/// What [`f64_error_estimates_from`] derives from the edges before the recursion's entries:
/// the p = 2 estimates and the magnitudes of the boundary integrals' parts, so that a second
/// pass over other entries ([`Estimate::e4`] with another [`Need`]) does not derive them
/// again.
pub struct Estimate {
    /// The estimates of H_{m,n,2}, m + n ≤ 2 (order of [`idx`]).
    pub e2: [f64; 6],
    ml: [[f64; 4]; 3],
    apu: [[[f64; 4]; 4]; 3],
    apv: [[[f64; 4]; 4]; 3],
    nu: [(f64, f64); 3],
    ax: f64,
    ay: f64,
}

impl Estimate {
    /// [`f64_error_estimates_from`]'s setup alone (its arguments but the H_{m,n,4} ones).
    pub fn new(
        q: &Query<f64>,
        e: &Edges<f64>,
        em: &[EdgeMoments<f64>; 3],
        mag0: f64,
        h2: &[f64],
        logs: Option<&super::h2::EdgeLogs<f64>>,
    ) -> Self {
        let (x, y, z) = (q.x, q.y, q.z);
        let z2 = z * z;
        let ell = q.a.hypot(q.b);
        let ell2 = ell * ell;
        let mut j10m = 0.0;
        let mut j01m = 0.0;
        let mut j11m = 0.0;
        let mut km = 0.0;
        let mut ml = [[0.0; 4]; 3];
        for (ei, (ed, emi)) in e.edges.iter().zip(em).enumerate() {
            let ha = ed.h.abs();
            let s2 = ha * ha + z2;
            let (l0, l1) = (emi.l[0].abs(), emi.l[1].abs());
            ml[ei] = [
                l0,
                l1,
                ed.len + s2 * l0,
                (ed.len * (ed.t1 + ed.t2)).abs() / 2.0 + s2 * l1,
            ];
            let d1 = s2 + ed.t1 * ed.t1;
            let d2 = s2 + ed.t2 * ed.t2;
            // |λ| + 1 at each end (the closed forms' own logarithms where the caller has them)
            let lam = |d: f64, end: usize| {
                if d == 0.0 {
                    0.0
                } else {
                    match logs {
                        Some(l) => l[ei][end].abs() + 1.0,
                        None => (d / ell2).ln().abs() + 1.0,
                    }
                }
            };
            let (lam1, lam2) = (lam(d1, 0), lam(d2, 1));
            let m0 = ed.t2.abs() * lam2 + ed.t1.abs() * lam1 + 2.0 * ed.len + 2.0 * s2 * l0;
            let m1 = (d2 * lam2 + d1 * lam1 + (ed.len * (ed.t1 + ed.t2)).abs()) / 2.0;
            let iu = ha * ed.nu_u.abs() * m0 + ed.tau_u.abs() * m1;
            let iv = ha * ed.nu_v.abs() * m0 + ed.tau_v.abs() * m1;
            j10m += ed.nu_u.abs() * m0;
            j01m += ed.nu_v.abs() * m0;
            j11m += ed.nu_v.abs() * iu;
            km += ed.nu_u.abs() * iu + ed.nu_v.abs() * iv;
        }
        let eh = 3.0 * U * mag0;
        let (ej10, ej01, ej11, ek) = (2.0 * U * j10m, 2.0 * U * j01m, 2.0 * U * j11m, 2.0 * U * km);
        let area = q.a * q.b / 2.0;
        let es = U * (area + z2 * h2[0].abs()) + z2 * eh;
        let ej20 = (es + ek) / 2.0;
        let ej02 = ej20;
        let (ax, ay) = (x.abs(), y.abs());
        let hh = h2[0].abs();
        let e2 = [
            eh,
            ax * eh + ej10 + 2.0 * U * (ax * hh + h2[1].abs()),
            ay * eh + ej01 + 2.0 * U * (ay * hh + h2[2].abs()),
            ax * ax * eh + 2.0 * ax * ej10 + ej20 + 2.0 * U * (ax * ax * hh + h2[3].abs()),
            ax * ay * eh + ax * ej01 + ay * ej10 + ej11 + 2.0 * U * (ax * ay * hh + h2[4].abs()),
            ay * ay * eh + 2.0 * ay * ej01 + ej02 + 2.0 * U * (ay * ay * hh + h2[5].abs()),
        ];
        // boundary integrals: 8u Σ |ν| Σ_k |c_k| mag(L_k)
        // |coefficients| of ξ^i, η^j along each edge: lin_pow of |foot|, |τ|
        let abs_pows = |c: f64, d: f64| -> [[f64; 4]; 4] {
            std::array::from_fn(|k| lin_pow(&c.abs(), &d.abs(), k as u32))
        };
        let apu: [[[f64; 4]; 4]; 3] = std::array::from_fn(|k| abs_pows(em[k].foot.0, em[k].tau.0));
        let apv: [[[f64; 4]; 4]; 3] = std::array::from_fn(|k| abs_pows(em[k].foot.1, em[k].tau.1));
        let nu = std::array::from_fn(|k| (em[k].nu.0.abs(), em[k].nu.1.abs()));
        Estimate {
            e2,
            ml,
            apu,
            apv,
            nu,
            ax,
            ay,
        }
    }

    /// 2u Σ_edges |ν_k| Σ |c_a c_b| mag(L_{a+b}): the magnitude bound of L^ξ_{i,j} (k = 0)
    /// or L^η_{i,j} (k = 1).
    fn bound(&self, i: u32, j: u32, k: usize) -> f64 {
        let mut sum = 0.0;
        for (ei, m) in self.ml.iter().enumerate() {
            let nu = if k == 0 { self.nu[ei].0 } else { self.nu[ei].1 };
            if nu == 0.0 {
                continue;
            }
            let (pu, pv) = (&self.apu[ei][i as usize], &self.apv[ei][j as usize]);
            let mut s = 0.0;
            for (a, ca) in pu.iter().enumerate().take(i as usize + 1) {
                for (b, cb) in pv.iter().enumerate().take(j as usize + 1) {
                    s += ca * cb * m[a + b];
                }
            }
            sum += nu * s;
        }
        2.0 * U * sum
    }

    /// The estimates of the H_{m,n,4} entries `need` asks for (m + n ≤ deg; the others 0),
    /// given the values `h2`, `h4` and H_{0,0,4}'s edge magnitude `mag00`.
    pub fn e4(&self, h2: &[f64], h4: &[f64], mag00: f64, deg: u32, need: Need) -> [f64; TABLE4] {
        let (e2, ax, ay) = (&self.e2, self.ax, self.ay);
        let mut e4 = [0.0; TABLE4];
        // H_{0,0,4}: its outside edge sum can cancel (beside a small-angle vertex)
        e4[0] = 4.0 * U * h4[0].abs().max(mag00);
        let get2 = |m: u32, n: u32| (e2[idx(m, n)], h2[idx(m, n)].abs());
        for n in 1..=deg {
            if !need.has(0, n) {
                continue;
            }
            let prev = e4[idx(0, n - 1)];
            let (ee2, v2) = if n >= 2 { get2(0, n - 2) } else { (0.0, 0.0) };
            let c = (n - 1) as f64;
            e4[idx(0, n)] = ay * prev
                + (c * ee2 + self.bound(0, n - 1, 1)) / 2.0
                + U * (ay * h4[idx(0, n - 1)].abs() + c * v2 + h4[idx(0, n)].abs());
        }
        for m in 1..=deg {
            for n in 0..=deg - m {
                if !need.has(m, n) {
                    continue;
                }
                let prev = e4[idx(m - 1, n)];
                let (ee2, v2) = if m >= 2 { get2(m - 2, n) } else { (0.0, 0.0) };
                let c = (m - 1) as f64;
                e4[idx(m, n)] = ax * prev
                    + (c * ee2 + self.bound(m - 1, n, 0)) / 2.0
                    + U * (ax * h4[idx(m - 1, n)].abs() + c * v2 + h4[idx(m, n)].abs());
            }
        }
        e4
    }
}

/// Largest relative error estimate over a table.
pub fn worst_relative(values: &[f64], errors: &[f64]) -> f64 {
    values
        .iter()
        .zip(errors)
        .map(|(v, e)| {
            if *v == 0.0 {
                f64::INFINITY
            } else {
                e / v.abs()
            }
        })
        .fold(0.0, f64::max)
}

/// The relative error estimate e/|v| of one value: infinite at a zero value, NaN where the
/// value or its estimate is not finite (the per-value entry points then take the table's
/// route).
pub fn relative_estimate(v: f64, e: f64) -> f64 {
    if v == 0.0 {
        f64::INFINITY
    } else if !v.is_finite() || !e.is_finite() {
        f64::NAN
    } else {
        e / v.abs()
    }
}

/// Bits of MPFR precision that bring a relative error estimate `rel` (at f64) below 2⁻⁶⁰.
pub fn fallback_bits(rel: f64) -> u32 {
    let lost = (rel / U).max(1.0).log2().ceil().min(4000.0) as u32;
    (64 + lost + 8).max(80)
}

thread_local! {
    static MPFR_FALLBACKS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// How many times an f64 evaluation on this thread has switched to MPFR ([`via_mp`]) so far:
/// read it before and after an evaluation to count that evaluation's fallbacks (`radcol
/// sweep --json` reports them per kernel and method as `mpfr_fallbacks`). A thread-local
/// counter: one `Cell` increment per fallback, nothing on the f64 paths.
pub fn mpfr_fallbacks() -> u64 {
    MPFR_FALLBACKS.with(|c| c.get())
}

/// Evaluate `f` on q's inputs as MPFR numbers at `bits`, rounding the results to R (f64).
/// Every call is counted ([`mpfr_fallbacks`]).
pub fn via_mp<R: Real, F: FnOnce(&Query<rug::Float>) -> Vec<rug::Float>>(
    q: &Query<R>,
    bits: u32,
    f: F,
) -> Vec<R> {
    use rug::Float;
    MPFR_FALLBACKS.with(|c| c.set(c.get() + 1));
    let _g = crate::precision::Precision::set(bits);
    let c = |v: &R| <Float as Real>::from_f64(v.to_f64());
    let qf = Query::new(c(&q.a), c(&q.b), c(&q.x), c(&q.y), c(&q.z));
    f(&qf).iter().map(|v| R::from_f64(v.to_f64())).collect()
}

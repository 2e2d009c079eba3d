//! H_{m,n,4} for every m + n ≤ 4 through Lemma 4.2 (SPEC §2, eqs. 63–64):
//!
//! ```text
//! L^ξ_{m−1,n} := ∮_∂Δ ξ^{m−1} η^n / D · ν_ξ dl = (m−1) H_{m−2,n,2} + 2x H_{m−1,n} − 2 H_{m,n}   (63)
//! L^η_{m,n−1} := ∮_∂Δ ξ^m η^{n−1} / D · ν_η dl = (n−1) H_{m,n−2,2} + 2y H_{m,n−1} − 2 H_{m,n}   (64)
//! ```
//!
//! solved for H_{m,n}. The base H_{0,0,4} is [`super::stable::h00`], the p = 2 terms come from
//! [`super::h2`] (m + n ≤ 2 is all the recursion needs), and the boundary integrals are in closed
//! form: on each edge (ξ, η) = foot + t τ is linear in t, so ξ^i η^j is a polynomial of degree
//! i + j ≤ 3 in t, integrated against 1/(s² + t²) through
//! L₀ = [`line_a`], L₁ = ½ [`line_b`], L₂ = len − s² L₀, L₃ = ½ len (t₁+t₂) − s² L₁.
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
//! and multiple precision adds guard bits per degree.

use super::edges::{Edges, line_a, line_b};
use super::h2::{gauss_moments, guard_bits, guarded, idx, moments2_closed, table_len, use_gauss};
use super::{HError, Query, stable};
use crate::precision::Real;

/// Which identity climbs first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    XiFirst,
    EtaFirst,
}

/// The per-edge data the boundary integrals need: foot of P (absolute coordinates), direction,
/// normal and the moments L_k = ∫ t^k/(s²+t²) dt, k ≤ 3.
pub struct EdgeMoments<R> {
    pub foot: (R, R),
    pub tau: (R, R),
    pub nu: (R, R),
    pub l: [R; 4],
}

/// The three edges' data (input validated).
pub fn edge_moments<R: Real>(q: &Query<R>) -> Vec<EdgeMoments<R>> {
    let e = Edges::new(q);
    let z2 = q.z.sqr();
    e.edges
        .iter()
        .enumerate()
        .map(|(i, ed)| {
            let s2 = ed.h.sqr() + &z2;
            let s = s2.sqrt();
            let l0 = line_a(&s, ed);
            let l1 = line_b(&s2, ed).ldexp(-1);
            let l2 = ed.len.clone() - s2.clone() * &l0;
            let l3 = (ed.len.clone() * (ed.t1.clone() + &ed.t2)).ldexp(-1) - s2 * &l1;
            let foot = match i {
                0 => (q.x.clone(), R::zero()),   // bottom: η = 0
                1 => (q.a.clone(), q.y.clone()), // vertical: ξ = a
                _ => (
                    q.x.clone() + ed.h.clone() * &ed.nu_u,
                    q.y.clone() + ed.h.clone() * &ed.nu_v,
                ),
            };
            EdgeMoments {
                foot,
                tau: (ed.tau_u.clone(), ed.tau_v.clone()),
                nu: (ed.nu_u.clone(), ed.nu_v.clone()),
                l: [l0, l1, l2, l3],
            }
        })
        .collect()
}

/// Coefficients of (c + d t)^i in t.
fn lin_pow<R: Real>(c: &R, d: &R, i: u32) -> Vec<R> {
    let mut p = vec![R::one()];
    for _ in 0..i {
        let mut nxt = vec![R::zero(); p.len() + 1];
        for (k, pk) in p.iter().enumerate() {
            nxt[k] += c.clone() * pk;
            nxt[k + 1] += d.clone() * pk;
        }
        p = nxt;
    }
    p
}

/// ∫ ξ^i η^j / (s² + t²) dt along one edge (i + j ≤ 3).
pub fn edge_integral<R: Real>(em: &EdgeMoments<R>, i: u32, j: u32) -> R {
    assert!(i + j <= 3, "edge_integral: degree {} > 3", i + j);
    let pu = lin_pow(&em.foot.0, &em.tau.0, i);
    let pv = lin_pow(&em.foot.1, &em.tau.1, j);
    let mut sum = R::zero();
    for (a, ca) in pu.iter().enumerate() {
        if ca.is_zero() {
            continue;
        }
        for (b, cb) in pv.iter().enumerate() {
            sum += ca.clone() * cb * &em.l[a + b];
        }
    }
    sum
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
    assert!(deg <= 4, "h4_table: degree {deg} > 4");
    let edges = Edges::new(q);
    let em = edge_moments(q);
    let h2 = if deg >= 2 {
        moments2_closed(q)
    } else {
        Vec::new()
    };
    let mut h4 = vec![R::zero(); table_len(deg)];
    h4[0] = stable::h00(&edges, q);
    match order {
        Order::XiFirst => {
            for n in 1..=deg {
                h4[idx(0, n)] = step64(0, n, q, &h4, &h2, &em);
            }
            for m in 1..=deg {
                for n in 0..=deg - m {
                    h4[idx(m, n)] = step63(m, n, q, &h4, &h2, &em);
                }
            }
        }
        Order::EtaFirst => {
            for m in 1..=deg {
                h4[idx(m, 0)] = step63(m, 0, q, &h4, &h2, &em);
            }
            for n in 1..=deg {
                for m in 0..=deg - n {
                    h4[idx(m, n)] = step64(m, n, q, &h4, &h2, &em);
                }
            }
        }
    }
    h4
}

/// All H_{m,n,4} with m + n ≤ deg ≤ 4: the recursion (with guard bits at multiple precision),
/// or the Gauss route in f64 far from Δ.
pub fn h4_table<R: Real>(q: &Query<R>, deg: u32) -> Result<Vec<R>, HError> {
    q.validate()?;
    if deg > 4 {
        return Err(HError::Unsupported { m: deg, n: 0, p: 4 });
    }
    if use_gauss(q) {
        return Ok(gauss_moments(q, 4, deg));
    }
    Ok(guarded(q, guard_bits(q, deg + 2), |q| {
        h4_table_closed(q, deg, Order::XiFirst)
    }))
}

/// H_{m,n,4} (m + n ≤ 4).
pub fn h4<R: Real>(m: u32, n: u32, q: &Query<R>) -> Result<R, HError> {
    if m + n > 4 {
        return Err(HError::Unsupported { m, n, p: 4 });
    }
    Ok(h4_table(q, m + n)?.swap_remove(idx(m, n)))
}

//! H_{m,n,2} (m + n ≤ 2): the p = 2 integrals ∫∫_Δ ξ^m η^n / D, D = (x−ξ)² + (y−η)² + z², in
//! closed form, generic over [`Real`], and the Gauss route that f64 takes far from Δ.
//!
//! # H_{0,0,2}
//!
//! Split Δ into the signed triangles (P, edge) of [`super::edges`] and use polar coordinates
//! about P: on an edge at signed distance h, φ measured from the perpendicular, the radius runs
//! to |h|/cos φ and ∫ r dr/(r² + z²) = ½ ln(1 + h²/(z² cos²φ)). With
//! s = √(h² + z²) and q = z²/(s + |h|)² = (s − |h|)/(s + |h|) ∈ [0, 1),
//!
//! ```text
//! ln(1 + h²/(z² cos²φ)) = −ln q + 2 Re ln(1 + q e^{2iφ}) − 2 Re ln(1 + e^{2iφ})
//! ```
//!
//! (factor z² cos²φ + h² = ((s+|h|)/2)² |1 + q e^{2iφ}|² and cos²φ = ¼|1 + e^{2iφ}|²), and
//! ∫ Re ln(1 + q e^{iθ}) dθ = −Im Li₂(−q e^{iθ}). With ψ = 2φ + π = 2 atan2(|h|, −t) this gives,
//! per edge (h ≠ 0; an edge with h = 0 is a degenerate sub-triangle and contributes 0),
//!
//! ```text
//! T_e = sgn(h) · ½ [ 2 ln((s+|h|)/ℓ) Δφ + F(ψ₂) − F(ψ₁) ],   F(ψ) = Cl₂(ψ) − Im Li₂(q e^{iψ})
//! H_{0,0,2} = −Ω ln(z/ℓ) + Σ_e T_e
//! ```
//!
//! where Δφ = atan2(|h|·len, h² + t₁t₂) is the edge's angle seen from the foot of P, Ω the
//! subtended angle taken exactly ([`Edges::subtended_angle`]: 2π inside, π on an edge, the
//! vertex angle, 0 outside) and ℓ = √(a²+b²) any length (Σ sgn(h)Δφ = Ω, so ℓ cancels; it keeps
//! the logarithms O(1) near Δ). The Li₂ argument q e^{iψ} has modulus q < 1 and is formed
//! without trigonometry: cos ψ = (t² − h²)/(h²+t²), sin ψ = −2|h|t/(h²+t²).
//!
//! Stability: the only singular term as z → 0 is −Ω ln z, with Ω exact; outside (Ω = 0) there is
//! no ln z at all and z = 0 gives the finite value (q = 0, F = Cl₂). Every other term is
//! bounded by O(1)·Δφ, so near Δ there is no cancellation beyond O(1). Far from Δ
//! (distance δ ≥ diam) the signed edge terms cancel like δ/diam: f64 then takes the Gauss
//! route (the same geometric test [`farfield::geometric_route`] as p = 4), multiple precision
//! adds guard bits ([`farfield::cancellation_bits`]).
//!
//! # H_{1,0,2}, H_{0,1,2}, H_{2,0,2}, H_{1,1,2}, H_{0,2,2}
//!
//! Moments about P, J_{i,j} = ∫∫ u^i v^j / D with (u, v) = (ξ−x, η−y), by the divergence
//! theorem with ∂_u ln D = 2u/D (λ = ln(D/ℓ²); ∮ ν dl = 0 lets ℓ in):
//!
//! ```text
//! J₁₀ = ½ ∮ ν_u λ,  J₀₁ = ½ ∮ ν_v λ,  J₁₁ = ½ ∮ u ν_v λ,
//! J₂₀ − J₀₂ = ½ ∮ (u ν_u − v ν_v) λ,   J₂₀ + J₀₂ = |Δ| − z² H_{0,0,2}
//! ```
//!
//! with the elementary ∫ λ dt = [tλ] − 2 len + 2s² ∫dt/(s²+t²), ∫ tλ dt = ½[Dλ − D], and then
//! H_{1,0,2} = xH + J₁₀, H_{2,0,2} = x²H + 2xJ₁₀ + J₂₀, H_{1,1,2} = xyH + xJ₀₁ + yJ₁₀ + J₁₁, etc.
//! That assembly cancels when |x| (or |y|) is large against where the weight sits; in f64 a
//! running error estimate ([`super::recursion::f64_error_estimates`]) sends such points to
//! MPFR at the precision it asks for, and at multiple precision it sets the guard bits.
//!
//! Verified: against [`crate::quadrature::check2`] at 256 bits (tests/h2.rs: ≤ 1e-50 relative
//! on inside, edge, vertex, outside and z = 0 points); f64 against 256 bits over 1e5 random
//! points: worst 3.5e-15 relative (23 ulps).

use super::edges::{Edge, Edges, line_a};
use super::farfield::{self, Route};
use super::{HError, Query};
use crate::precision::{Complex, Precision, Real};
use crate::quadrature::gauss::gauss_legendre;
use crate::special::{cl2, li2};

/// Index of (m, n), m + n ≤ deg, in the triangular tables of this module and
/// [`super::recursion`]: ordered by total degree, then by decreasing m.
pub fn idx(m: u32, n: u32) -> usize {
    let d = (m + n) as usize;
    d * (d + 1) / 2 + n as usize
}

/// The table length for degree ≤ deg.
pub fn table_len(deg: u32) -> usize {
    let d = deg as usize + 1;
    d * (d + 1) / 2
}

/// F(ψ; q) = Cl₂(ψ) − Im Li₂(q e^{iψ}) at ψ = 2 atan2(|h|, −t) (taken in (−π, π]).
fn f_edge<R: Real>(t: &R, ha: &R, q: &R) -> R {
    let psi = if *t <= R::zero() {
        ha.atan2(&(-t.clone())).ldexp(1)
    } else {
        -ha.atan2(t).ldexp(1)
    };
    let mut f = cl2(&psi);
    if !q.is_zero() {
        let r2 = ha.sqr() + t.sqr();
        let c = (t.sqr() - ha.sqr()) / &r2;
        let s = -(ha.clone() * t).ldexp(1) / &r2;
        let w = Complex::new(q.clone() * c, q.clone() * s);
        f -= li2(&w).im;
    }
    f
}

/// H_{0,0,2} by the edge formula of the module comment (input validated; no far-field switch).
pub fn h002_closed<R: Real>(e: &Edges<R>, q: &Query<R>) -> R {
    h002_closed_mag(e, q).0
}

/// [`h002_closed`] and the sum of the magnitudes of its terms (for error estimates).
pub fn h002_closed_mag<R: Real>(e: &Edges<R>, q: &Query<R>) -> (R, R) {
    let z2 = q.z.sqr();
    let ell = q.a.hypot(&q.b);
    let omega = e.subtended_angle(q);
    let mut sum = R::zero();
    let mut mag = R::zero();
    if !omega.is_zero() {
        sum -= omega * (q.z.clone() / &ell).ln();
        mag = sum.abs();
    }
    for ed in &e.edges {
        if ed.h.is_zero() {
            continue;
        }
        let ha = ed.h.abs();
        let s = (ha.sqr() + &z2).sqrt();
        let sp = s + &ha;
        let qq = (q.z.clone() / &sp).sqr();
        let dphi = (ha.clone() * &ed.len).atan2(&(ha.sqr() + ed.t1.clone() * &ed.t2));
        let (lg, f2, f1) = (
            (sp / &ell).ln().ldexp(1) * dphi,
            f_edge(&ed.t2, &ha, &qq),
            f_edge(&ed.t1, &ha, &qq),
        );
        mag += (lg.abs() + f2.abs() + f1.abs()).ldexp(-1);
        let term = lg + f2 - f1;
        if ed.h > R::zero() {
            sum += term.ldexp(-1);
        } else {
            sum -= term.ldexp(-1);
        }
    }
    (sum, mag)
}

/// ∫_{t₁}^{t₂} λ dt and ∫ t λ dt on an edge, λ = ln((s² + t²)/ℓ²).
fn log_moments<R: Real>(e: &Edge<R>, s: &R, ell2: &R) -> (R, R) {
    let s2 = s.sqr();
    let d1 = s2.clone() + e.t1.sqr();
    let d2 = s2.clone() + e.t2.sqr();
    let lam = |d: &R| {
        if d.is_zero() {
            R::zero()
        } else {
            (d.clone() / ell2).ln()
        }
    };
    let (l1, l2) = (lam(&d1), lam(&d2));
    let m0 =
        e.t2.clone() * &l2 - e.t1.clone() * &l1 - e.len.ldexp(1) + (s2 * line_a(s, e)).ldexp(1);
    let m1 =
        (d2.clone() * &l2 - d1.clone() * &l1 - e.len.clone() * (e.t1.clone() + &e.t2)).ldexp(-1);
    (m0, m1)
}

/// [H_{0,0,2}, H_{1,0,2}, H_{0,1,2}, H_{2,0,2}, H_{1,1,2}, H_{0,2,2}] (order of [`idx`]) by the
/// closed forms (input validated; no far-field switch, no guard bits).
pub fn moments2_closed<R: Real>(q: &Query<R>) -> Vec<R> {
    let e = Edges::new(q);
    let h = h002_closed(&e, q);
    let z2 = q.z.sqr();
    let ell2 = q.a.sqr() + q.b.sqr();
    let (mut j10, mut j01, mut j11, mut k) = (R::zero(), R::zero(), R::zero(), R::zero());
    for ed in &e.edges {
        let s = (ed.h.sqr() + &z2).sqrt();
        let (m0, m1) = log_moments(ed, &s, &ell2);
        let iu = ed.h.clone() * &ed.nu_u * &m0 + ed.tau_u.clone() * &m1;
        let iv = ed.h.clone() * &ed.nu_v * &m0 + ed.tau_v.clone() * &m1;
        j10 += ed.nu_u.clone() * &m0;
        j01 += ed.nu_v.clone() * &m0;
        j11 += ed.nu_v.clone() * &iu;
        k += ed.nu_u.clone() * iu - ed.nu_v.clone() * iv;
    }
    let (j10, j01, j11, k) = (j10.ldexp(-1), j01.ldexp(-1), j11.ldexp(-1), k.ldexp(-1));
    let area = (q.a.clone() * &q.b).ldexp(-1);
    let ssum = area - z2 * &h;
    let j20 = (ssum.clone() + &k).ldexp(-1);
    let j02 = (ssum - k).ldexp(-1);
    let (x, y) = (&q.x, &q.y);
    vec![
        h.clone(),
        x.clone() * &h + &j10,
        y.clone() * &h + &j01,
        x.sqr() * &h + (x.clone() * &j10).ldexp(1) + j20,
        x.clone() * y * &h + x.clone() * &j01 + y.clone() * &j10 + j11,
        y.sqr() * &h + (y.clone() * &j01).ldexp(1) + j02,
    ]
}

/// Run `f` with `extra` guard bits (multiple precision only), rounding each entry back.
pub(crate) fn guarded<R: Real, F: FnOnce(&Query<R>) -> Vec<R>>(
    q: &Query<R>,
    extra: u32,
    f: F,
) -> Vec<R> {
    if R::precision_bits() <= 64 {
        return f(q);
    }
    let wide = {
        let _g = Precision::set(R::precision_bits() + extra + 16);
        let w = |v: &R| v.to_current_precision();
        f(&Query::new(w(&q.a), w(&q.b), w(&q.x), w(&q.y), w(&q.z)))
    };
    wide.iter().map(|v| v.to_current_precision()).collect()
}

/// Guard bits for the closed forms at multiple precision: the edge cancellation of
/// [`farfield::cancellation_bits`] plus what the x, y factors of the moment assembly and the
/// recursion can lose (|P|/diam per degree).
pub(crate) fn guard_bits<R: Real>(q: &Query<R>, deg: u32) -> u32 {
    let diam = q.a.hypot(&q.b).to_f64();
    let pn = (q.x.to_f64().abs() + q.y.to_f64().abs() + q.z.to_f64()) / diam;
    let lev = pn.max(1.0).log2().ceil().min(1024.0) as u32;
    farfield::cancellation_bits(q) + deg * (lev + 2) + 8
}

/// True when f64 should take the Gauss route for this point.
pub(crate) fn use_gauss<R: Real>(q: &Query<R>) -> bool {
    R::precision_bits() <= 64 && farfield::geometric_route(q) != Route::ClosedForm
}

/// H_{m,n,2} for m + n ≤ 2, in the order of [`idx`]: closed forms (with guard bits at multiple
/// precision), or the Gauss route in f64 far from Δ.
pub fn moments2<R: Real>(q: &Query<R>) -> Result<Vec<R>, HError> {
    q.validate()?;
    if use_gauss(q) {
        return Ok(gauss_moments(q, 2, 2));
    }
    if R::precision_bits() <= 64 {
        return Ok(super::recursion::moments2_checked(q));
    }
    let extra = guard_bits(q, 2).max(super::recursion::estimated_loss_bits(q, 0));
    Ok(guarded(q, extra, moments2_closed))
}

/// H_{0,0,2} alone.
pub fn h002<R: Real>(q: &Query<R>) -> Result<R, HError> {
    q.validate()?;
    if use_gauss(q) {
        return Ok(gauss_moments(q, 2, 0).swap_remove(0));
    }
    Ok(guarded(q, guard_bits(q, 0), |q| {
        vec![h002_closed(&Edges::new(q), q)]
    })
    .swap_remove(0))
}

// ---------------------------------------------------------------------------------------------
// Gauss route (f64 far field): the collapsed product rule on the triangle, bisected along the
// longest edge until every piece is at least PIECE_RATIO diameters from P (as in
// [`farfield`], whose rule is specific to p = 4, m, n ≤ 1).

const PIECE_RATIO: f64 = 2.0;

type Tri<R> = [(R, R); 3];

fn order_for_ratio(r: f64, deg: u32) -> usize {
    let rho = 2.0 * r + (4.0 * r * r - 1.0).max(0.0).sqrt();
    ((19.5 / rho.ln()).ceil() as usize + 1).clamp(5, 20) + deg.div_ceil(2) as usize
}

fn seg_dist<R: Real>(a: &(R, R), b: &(R, R)) -> R {
    // distance from the origin (P) to the segment ab
    let (ex, ey) = (b.0.clone() - &a.0, b.1.clone() - &a.1);
    let l2 = ex.sqr() + ey.sqr();
    let t = (-(a.0.clone() * &ex + a.1.clone() * &ey) / &l2)
        .max(R::zero())
        .min(R::one());
    (a.0.clone() + t.clone() * &ex).hypot(&(a.1.clone() + t * &ey))
}

/// Distance ratio δ/diam of a piece given by its vertices relative to P.
fn piece_ratio<R: Real>(rel: &Tri<R>, z: &R) -> f64 {
    let mut diam = R::zero();
    let mut dist: Option<R> = None;
    let mut inside = true;
    let mut sign = 0i32;
    for i in 0..3 {
        let (a, b) = (&rel[i], &rel[(i + 1) % 3]);
        diam = diam.max((b.0.clone() - &a.0).hypot(&(b.1.clone() - &a.1)));
        let d = seg_dist(a, b);
        dist = Some(match dist {
            Some(x) => x.min(d),
            None => d,
        });
        // P (the origin) on the inner side of every edge?
        let cross = a.0.clone() * &b.1 - a.1.clone() * &b.0;
        let sg = if cross > R::zero() {
            1
        } else if cross < R::zero() {
            -1
        } else {
            0
        };
        if sg != 0 {
            if sign == 0 {
                sign = sg;
            } else if sg != sign {
                inside = false;
            }
        }
    }
    let plane = if inside {
        R::zero()
    } else {
        dist.expect("three edges")
    };
    (plane.hypot(z) / diam).to_f64()
}

#[allow(clippy::too_many_arguments)]
fn accumulate<R: Real>(
    piece: &Tri<R>,
    q: &Query<R>,
    p: u32,
    deg: u32,
    depth: u32,
    forced: Option<f64>,
    acc: &mut [R],
) {
    let (mx, my) = (-q.x.clone(), -q.y.clone());
    let f = |(al, be): &(R, R)| (R::mul_add(al, &q.a, &mx), R::mul_add(be, &q.b, &my));
    let rel = [f(&piece[0]), f(&piece[1]), f(&piece[2])];
    let ratio = forced.unwrap_or_else(|| piece_ratio(&rel, &q.z));
    if ratio < PIECE_RATIO && depth < 48 && forced.is_none() {
        // bisect the longest edge (in the plane)
        let len = |i: usize| {
            let (a, b) = (&rel[i], &rel[(i + 1) % 3]);
            (b.0.clone() - &a.0).hypot(&(b.1.clone() - &a.1))
        };
        let (l0, l1, l2) = (len(0), len(1), len(2));
        let i = if l0 >= l1 && l0 >= l2 {
            0
        } else if l1 >= l2 {
            1
        } else {
            2
        };
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let m = (
            (piece[i].0.clone() + &piece[j].0).ldexp(-1),
            (piece[i].1.clone() + &piece[j].1).ldexp(-1),
        );
        let left = [piece[i].clone(), m.clone(), piece[k].clone()];
        let right = [m, piece[j].clone(), piece[k].clone()];
        accumulate(&left, q, p, deg, depth + 1, None, acc);
        accumulate(&right, q, p, deg, depth + 1, None, acc);
        return;
    }
    let z2 = q.z.sqr();
    let [(u0, v0), _, _] = &rel;
    let [(a0, b0), (a1, b1), (a2, b2)] = piece;
    let (au, av) = ((a1.clone() - a0) * &q.a, (b1.clone() - b0) * &q.b);
    let (bu, bv) = ((a2.clone() - a1) * &q.a, (b2.clone() - b1) * &q.b);
    let (x0, y0) = (a0.clone() * &q.a, b0.clone() * &q.b);
    let jac = R::mul_sub(&au, &bv, &av, &bu).abs().ldexp(-2);
    let rule = gauss_legendre::<R>(order_for_ratio(ratio, deg));
    let mut part: Vec<R> = vec![R::zero(); acc.len()];
    let mut xp = vec![R::one(); deg as usize + 1];
    let mut yp = vec![R::one(); deg as usize + 1];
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
            let k = ws.clone() * wt / if p == 2 { d } else { d.sqr() };
            let (xi, eta) = (x0.clone() + du, y0.clone() + dv);
            for i in 1..=deg as usize {
                xp[i] = xp[i - 1].clone() * &xi;
                yp[i] = yp[i - 1].clone() * &eta;
            }
            for dd in 0..=deg {
                for n in 0..=dd {
                    let m = dd - n;
                    part[idx(m, n)] += k.clone() * &xp[m as usize] * &yp[n as usize];
                }
            }
        }
    }
    for (a, v) in acc.iter_mut().zip(part) {
        *a += v;
    }
}

/// ∫∫_Δ ξ^m η^n / D^{p/2} for every m + n ≤ deg (order of [`idx`]) by the Gauss route; meant
/// for points the geometric test calls far (elsewhere the bisection is deep).
pub fn gauss_moments<R: Real>(q: &Query<R>, p: u32, deg: u32) -> Vec<R> {
    let mut acc = vec![R::zero(); table_len(deg)];
    let unit = [
        (R::zero(), R::zero()),
        (R::one(), R::zero()),
        (R::one(), R::one()),
    ];
    // far by the bounding box: one piece, order from the box distance (≤ the true one)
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
    let forced = (d2 >= diam2).then(|| (d2 / diam2).sqrt());
    accumulate(&unit, q, p, deg, 0, forced, &mut acc);
    acc
}

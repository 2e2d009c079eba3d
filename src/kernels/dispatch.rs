//! The one dispatcher of the H functions: every public entry point ([`h`], [`h00`],
//! [`moments`], [`about_p`], [`moments2`], [`h002`], [`h4_table`], [`h4`]) validates its
//! query, normalises the scale ([`super::scale`]) and chooses the route — the far-field Gauss
//! rule ([`super::farfield`]), the needle route ([`super::needle`], f64, tried first on thin
//! triangles when P is not far, or there the polar split where that is cheap), the stable closed forms ([`super::stable`], [`super::h2`]), the
//! recursion of Lemma 4.2 ([`super::recursion`]), the polar split ([`super::polar`], f64,
//! where the closed forms' error estimate is above 1e-14), the Gauss panels ([`super::panels`]) or the
//! paper's textbook form ([`super::paper`]) — at the working precision, with guard bits where
//! multiple precision needs them. The route files never call back into this one.

use super::edges::{self, Edges};
use super::farfield::{self, Route};
use super::h2::{
    gauss_moments, gauss_moments_near, gauss_one, h002_closed, moments2_closed,
    moments2_closed_mag, moments2_closed_parts,
};
use super::panels::Weights;
use super::query::{Form, HError, Moments, Query};
use super::recursion::{
    Estimate, F64_TOL, NEAR_BUDGET, Need, Order, edge_moments_from, estimated_loss_bits,
    f64_error_estimates_from, fallback_bits, h4_table_closed, h4_table_from, relative_estimate,
    via_mp, worst_relative,
};
use super::table::{idx, table_len, table_outs};
use super::{needle, paper, polar, scale, stable};
use crate::precision::{Real, Rounded, with_guard_bits};

/// The needle route of [`needle`] in f64 (`None` at multiple precision, far from Δ — where
/// the one-panel Gauss rule is cheaper — or where the route does not apply).
///
/// On a needle whose polar split ([`polar`]) takes at most [`polar::CHEAP_COST`] in its [`polar::cost`] —
/// P's foot on or by a vertex, or at a distance from every edge line that is not small
/// against the edges' lengths — the split is taken instead: a few µs where the needle's
/// τ panels from P's foot out to the tip can number a dozen (P over the apex at z = 1e-13
/// took ~14 panels of ~13 × 18 nodes, 55–100 µs; the split about the apex has one edge
/// of one panel, ~3 µs). Both sum positive terms only.
fn needle_route<R: Real>(q: &Query<R>, p: u32, w: Weights) -> Option<Vec<R>> {
    if !R::FIXED || farfield::far_ratio(q).is_some() {
        return None;
    }
    let qf = q.to_f64();
    // the split only where the needle route would take the point (else the closed forms
    // serve it, cheaper than either)
    if !needle::first_panels_fit(&qf, p) {
        return None;
    }
    if let Some(v) = polar_if_cheap(&qf, p, w) {
        return Some(v.into_iter().map(R::from_f64).collect());
    }
    let v = needle::integrate(&qf, p, w)?;
    Some(v.into_iter().map(R::from_f64).collect())
}

/// [`with_guard_bits`] with the widened precision rounded up to a multiple of
/// [`crate::special::li2::coeffs::BUCKET_BITS`]: the guard bits depend on the point, and on
/// that grid the series tables of Li₂ and Cl₂ (at the widened precision plus their own 32
/// guard bits) come from the per-thread cache, where at any other precision they are rounded
/// from the next one on the grid first.
fn guarded<R: Real, I: Rounded, O: Rounded>(extra: u32, input: &I, f: impl FnOnce(&I) -> O) -> O {
    if R::FIXED || extra == 0 {
        return f(input);
    }
    let step = crate::special::li2::coeffs::BUCKET_BITS;
    let p = R::precision_bits();
    let extra = (p + extra).div_ceil(step) * step - p;
    with_guard_bits::<R, I, O>(extra, input, f)
}

/// The integrals of `w` (slots of [`Weights::slots`]) by the polar split where it applies
/// and takes at most [`polar::CHEAP_COST`] in its [`polar::cost`] (not for the moments about P).
fn polar_if_cheap(q: &Query<f64>, p: u32, w: Weights) -> Option<Vec<f64>> {
    if polar::cost(q)? > polar::CHEAP_COST {
        return None;
    }
    match w {
        Weights::H00 => polar::integrate(q, p, 0),
        Weights::Bilinear => {
            let t = polar::integrate(q, p, 2)?;
            Some(vec![t[idx(0, 0)], t[idx(1, 0)], t[idx(0, 1)], t[idx(1, 1)]])
        }
        Weights::Table(d) => polar::integrate(q, p, d),
        Weights::Monomial(m, n) => polar::integrate_one(q, p, m, n).map(|v| vec![v]),
        Weights::AboutP => None,
    }
}

/// Guard bits for a multiple-precision closed-form evaluation at `q` (0 in f64).
fn guard_bits4<R: Real>(q: &Query<R>) -> u32 {
    let c = if R::FIXED {
        0
    } else {
        farfield::cancellation_bits(q)
    };
    if c == 0 { 0 } else { c + 16 }
}

/// H_{0,0,4}, H_{1,0,4}, H_{0,1,4}, H_{1,1,4} at one point, sharing the edge geometry.
pub fn moments<R: Real>(q: &Query<R>, form: Form) -> Result<Moments<R>, HError> {
    q.validate()?;
    let outs = [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(m, n)| scale::Out::h(m, n, 4));
    let v = scale::run(q, &outs, |q| moments_at(q, form).map(|m| m.into_vec()))?;
    Ok(Moments::from_vec(v))
}

/// [`moments`] at the caller's scale (input validated).
fn moments_at<R: Real>(q: &Query<R>, form: Form) -> Result<Moments<R>, HError> {
    match form {
        Form::Stable => {
            if let Some(v) = needle_route(q, 4, Weights::Bilinear) {
                return Ok(Moments::from_vec(v));
            }
            if let Some(m) = farfield::moments_if_far(q) {
                return Ok(m);
            }
            if R::FIXED {
                let (h, j, mag) = stable::moments_about_p_and_magnitude(q);
                return Ok(farfield::refine(q, h, &j, Some(&mag)));
            }
            Ok(guarded::<R, _, _>(guard_bits4(q), q, |q| {
                stable::moments(q)
            }))
        }
        Form::Paper => {
            if q.z.is_zero() {
                return Err(HError::PaperAtZeroZ);
            }
            Ok(paper::moments(q))
        }
    }
}

/// The moments about P, J_{i,j} = ∫∫_Δ (ξ−x)^i (η−y)^j / D² (i, j ≤ 1), stored in a
/// [`Moments`] as (h00, h10, h01, h11) = (J00, J10, J01, J11). This is what the collocation
/// integral of docs/conventions.md §3 needs, and it is computed directly (edge line integrals, or the Gauss
/// rule with relative weights far away) rather than as H_{1,0} − x·H_{0,0}, which cancels
/// when P is far from Δ. Stable form only.
pub fn about_p<R: Real>(q: &Query<R>) -> Result<Moments<R>, HError> {
    q.validate()?;
    let outs = [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(i, j)| scale::Out::j(i, j, 4));
    let v = scale::run(q, &outs, |q| Ok(about_p_at(q).into_vec()))?;
    Ok(Moments::from_vec(v))
}

/// [`about_p`] at the caller's scale (input validated).
fn about_p_at<R: Real>(q: &Query<R>) -> Moments<R> {
    if let Some(v) = needle_route(q, 4, Weights::AboutP) {
        return Moments::from_vec(v);
    }
    if let Some(m) = farfield::about_p_if_far(q) {
        return m;
    }
    let extra = guard_bits4(q);
    guarded::<R, _, _>(extra, q, |q| {
        let e = edges::Edges::new(q);
        let (h00, mag) = stable::h00_and_magnitude(&e, q);
        let h00 = farfield::refine_h00(q, h00, &mag);
        let (j10, j01, j11) = stable::moments_about_p(&e, q);
        Moments {
            h00,
            h10: j10,
            h01: j01,
            h11: j11,
        }
    })
}

/// H_{0,0,4} alone (the degree-0 collocation kernel): the cheapest entry point.
pub fn h00<R: Real>(q: &Query<R>, form: Form) -> Result<R, HError> {
    q.validate()?;
    scale::run1(q, scale::Out::h(0, 0, 4), |q| h00_at(q, form))
}

/// [`h00`] at the caller's scale (input validated).
fn h00_at<R: Real>(q: &Query<R>, form: Form) -> Result<R, HError> {
    match form {
        Form::Stable => {
            if let Some(mut v) = needle_route(q, 4, Weights::H00) {
                return Ok(v.swap_remove(0));
            }
            if let Some(m) = farfield::h00_if_far(q) {
                return Ok(m);
            }
            let extra = guard_bits4(q);
            Ok(guarded::<R, _, _>(extra, q, |q| {
                let (v, mag) = stable::h00_and_magnitude(&edges::Edges::new(q), q);
                farfield::refine_h00(q, v, &mag)
            }))
        }
        Form::Paper => {
            if q.z.is_zero() {
                return Err(HError::PaperAtZeroZ);
            }
            Ok(paper::h00(&edges::Edges::new(q), q))
        }
    }
}

/// H_{m,n,p}(x, y, z) on the standard triangle with legs a, b.
///
/// - p = 4, m, n ≤ 1: [`h00`] / [`moments`] in the requested form;
/// - p = 4, m + n ≤ 4 otherwise: the recursion of Lemma 4.2 ([`super::recursion`]);
/// - p = 2, m + n ≤ 2: the closed forms of [`super::h2`].
///
/// The p = 2 and recursion paths have one (stable) form; `form` only selects for m, n ≤ 1, p = 4.
pub fn h<R: Real>(m: u32, n: u32, p: u32, q: &Query<R>, form: Form) -> Result<R, HError> {
    let supported = match p {
        // in u64: m + n of two u32 cannot wrap (m = 2³² − 1, n = 1 would pass as 0)
        2 => m as u64 + n as u64 <= 2,
        4 => m as u64 + n as u64 <= 4,
        _ => false,
    };
    if !supported {
        return Err(HError::Unsupported { m, n, p });
    }
    q.validate()?;
    // scaled here for this one value, so that another entry of the same table being beyond
    // f64's range (H_{0,0,4} ~ λ⁻² beside H_{1,1,4} ~ λ⁰) does not make this one an error
    scale::run1(q, scale::Out::h(m, n, p), |q| h_at(m, n, p, q, form))
}

/// [`h`] at the caller's scale (supported and validated).
///
/// At multiple precision this calls the routes' own `_at` functions, not their public entry
/// points: [`h`] verifies its one value at two precisions already (`scale::run1`), and an
/// entry point inside would verify again, at two precisions of its own for each of the
/// outer two — four closed-form evaluations where two do (they were half a hunt
/// reference's time).
fn h_at<R: Real>(m: u32, n: u32, p: u32, q: &Query<R>, form: Form) -> Result<R, HError> {
    match p {
        2 => {
            if (m, n) == (0, 0) {
                if R::FIXED {
                    return h002(q);
                }
                return Ok(h002_at(q).swap_remove(0));
            }
            if R::FIXED {
                return Ok(moment2_one(q, m, n));
            }
            return Ok(moments2_at(q).swap_remove(idx(m, n)));
        }
        _ if m > 1 || n > 1 => {
            if R::FIXED {
                return Ok(h4_one(q, m, n));
            }
            return Ok(h4_table_at(q, m + n).swap_remove(idx(m, n)));
        }
        _ => {}
    }
    if !R::FIXED {
        if (m, n) == (0, 0) {
            return h00_at(q, form);
        }
        let all = moments_at(q, form)?;
        return Ok(all.get(m, n).cloned().expect("m, n checked above"));
    }
    if (m, n) == (0, 0) {
        return h00(q, form);
    }
    let all = moments(q, form)?;
    Ok(all.get(m, n).cloned().expect("m, n checked above"))
}

/// One H_{m,n,2} (m + n ≤ 2, not H_{0,0,2}) in f64 at scale ~1: [`moments2_at`]'s entry,
/// with the Gauss routes integrating that one weight only.
fn moment2_one<R: Real>(q: &Query<R>, m: u32, n: u32) -> R {
    if let Some(mut v) = needle_route(q, 2, Weights::Monomial(m, n)) {
        return v.swap_remove(0);
    }
    if use_gauss(q) {
        return gauss_one(q, 2, m, n);
    }
    moment2_checked_one(q, m, n)
}

/// The per-value entry points' threshold on their one value's error estimate, half the
/// table's [`F64_TOL`]: the estimate is not a bound, and on the 5302 values of a 126 000-line
/// random batch that a per-value test would keep on the closed forms at F64_TOL (where the
/// table's test did not), it fell short of the error against 256-bit MPFR by up to 1.4×
/// (worst 1.16e-14, H_{1,3,4} at the right angle of a tall triangle); at half of it the
/// worst of those kept is 4.8e-15. A value above it still stays on the closed forms where
/// the whole table passes the table's test (as it did before the per-value test).
const ONE_TOL: f64 = F64_TOL / 2.0;

/// [`moments2_checked`] for one entry: the same closed forms and estimate, but only that
/// entry's estimate decides whether the value is recomputed (another entry's cancellation
/// does not make this one inaccurate).
fn moment2_checked_one<R: Real>(q: &Query<R>, m: u32, n: u32) -> R {
    let qf = q.to_f64();
    let e = Edges::new(&qf);
    let em = edge_moments_from(&e, &qf);
    let l0 = em.each_ref().map(|m| m.l[0]);
    let (h2, mag0, logs) = moments2_closed_parts(&e, &qf, &l0);
    let (e2, _) = f64_error_estimates_from(
        &qf,
        &e,
        &em,
        mag0,
        0.0,
        &h2,
        &[0.0],
        0,
        Need::All,
        Some(&logs),
    );
    let i = idx(m, n);
    let rel = relative_estimate(h2[i], e2[i]);
    if rel.is_nan() {
        // f64 overflowed in this entry: the table's route, which handles it
        return moments2_checked(q).swap_remove(i);
    }
    if rel > ONE_TOL && worst_relative(&h2, &e2) > F64_TOL {
        if let Some(v) = polar::integrate_one(&qf, 2, m, n) {
            return R::from_f64(v);
        }
        if let Some(mut v) = gauss_moments_near(q, 2, 2, NEAR_BUDGET) {
            return v.swap_remove(i);
        }
        return via_mp(q, fallback_bits(rel), |q| {
            guarded::<rug::Float, _, _>(guard_bits(q, 2), q, moments2_closed)
        })
        .swap_remove(i);
    }
    R::from_f64(h2[i])
}

/// One H_{m,n,4} (m + n ≤ 4, m > 1 or n > 1) in f64 at scale ~1: [`h4_table_at`]'s entry,
/// with the Gauss routes integrating that one weight only.
fn h4_one<R: Real>(q: &Query<R>, m: u32, n: u32) -> R {
    let deg = m + n;
    if let Some(mut v) = needle_route(q, 4, Weights::Monomial(m, n)) {
        return v.swap_remove(0);
    }
    if use_gauss(q) {
        return gauss_one(q, 4, m, n);
    }
    let qf = q.to_f64();
    let e = Edges::new(&qf);
    let em = edge_moments_from(&e, &qf);
    let l0 = em.each_ref().map(|m| m.l[0]);
    let (h2, mag0, logs) = moments2_closed_parts(&e, &qf, &l0);
    let (h00, mag00) = stable::h00_and_magnitude_with(&e, &qf, Some(&l0));
    // the edges' part of the estimate once, for the chain and (where the chain's estimate
    // is above ONE_TOL) the whole table alike
    let est = Estimate::new(&qf, &e, &em, mag0, &h2, Some(&logs));
    let estimate = |need: Need| {
        let h4 = h4_table_from(&qf, deg, Order::XiFirst, &h2, &em, h00, need);
        let e4 = est.e4(&h2, &h4, mag00, deg, need);
        (h4, e4)
    };
    let (h4, e4) = estimate(Need::Chain(m, n));
    let i = idx(m, n);
    let rel = relative_estimate(h4[i], e4[i]);
    if rel.is_nan() {
        // f64 overflowed in this entry: the table's route, which handles it
        return h4_table_at(q, deg).swap_remove(i);
    }
    let table_fails = || {
        let (h4, e4) = estimate(Need::All);
        let len = table_len(deg);
        worst_relative(&h4[..len], &e4[..len]) > F64_TOL
    };
    if rel > ONE_TOL && table_fails() {
        if let Some(v) = polar::integrate_one(&qf, 4, m, n) {
            return R::from_f64(v);
        }
        if let Some(mut v) = gauss_moments_near(q, 4, deg, NEAR_BUDGET) {
            return v.swap_remove(i);
        }
        return via_mp(q, fallback_bits(rel), |q| {
            guarded::<rug::Float, _, _>(guard_bits(q, deg + 2), q, |q| {
                h4_table_closed(q, deg, Order::XiFirst)
            })
        })
        .swap_remove(i);
    }
    R::from_f64(h4[i])
}

/// Guard bits for the closed forms at multiple precision: the edge cancellation of
/// [`farfield::cancellation_bits`] plus what the x, y factors of the moment assembly and the
/// recursion can lose per degree: |P|/diam, and |x|/a, |y|/b (each step of (63) multiplies by
/// x against moments whose ξ is ≲ a, each of (64) by y against η ≲ b: beside a needle, P at
/// 4·10⁴ widths from it lost 21 of 64 bits in H_{0,4,4} with |P|/diam alone), and |P| over
/// the short leg.
fn guard_bits<R: Real>(q: &Query<R>, deg: u32) -> u32 {
    let diam = q.a.hypot(&q.b).to_f64();
    let (x, y, z) = (q.x.to_f64().abs(), q.y.to_f64().abs(), q.z.to_f64());
    // and, beside a thin triangle, |P| over its width: each step's boundary terms scale with
    // the distance, the result with the width
    let (a, b) = (q.a.to_f64(), q.b.to_f64());
    let pn = ((x + y + z) / diam)
        .max(x / a)
        .max(y / b)
        .max((x + y + z) / a.min(b));
    let lev = pn.max(1.0).log2().ceil().min(1024.0) as u32;
    farfield::cancellation_bits(q) + deg * (lev + 2) + 8 + 16
}

/// True when f64 should take the Gauss route for this point.
pub(crate) fn use_gauss<R: Real>(q: &Query<R>) -> bool {
    R::FIXED && farfield::geometric_route(q) != Route::ClosedForm
}

/// H_{m,n,2} for m + n ≤ 2, in the order of [`idx`]: closed forms (with guard bits at multiple
/// precision), or the Gauss route in f64 far from Δ.
pub fn moments2<R: Real>(q: &Query<R>) -> Result<Vec<R>, HError> {
    q.validate()?;
    scale::run(q, &table_outs(2, 2), |q| Ok(moments2_at(q)))
}

/// [`moments2`] at the caller's scale (input validated).
fn moments2_at<R: Real>(q: &Query<R>) -> Vec<R> {
    if let Some(v) = needle_route(q, 2, Weights::Table(2)) {
        return v;
    }
    if use_gauss(q) {
        return gauss_moments(q, 2, 2);
    }
    if R::FIXED {
        return moments2_checked(q);
    }
    let extra = guard_bits(q, 2).max(estimated_loss_bits(q, 0));
    guarded::<R, _, _>(extra, q, moments2_closed)
}

/// H_{0,0,2} alone.
pub fn h002<R: Real>(q: &Query<R>) -> Result<R, HError> {
    q.validate()?;
    scale::run(q, &table_outs(2, 0), |q| Ok(h002_at(q))).map(|mut v| v.swap_remove(0))
}

/// [`h002`] at the caller's scale (input validated), as a one-entry table.
fn h002_at<R: Real>(q: &Query<R>) -> Vec<R> {
    if let Some(v) = needle_route(q, 2, Weights::Table(0)) {
        return v;
    }
    if use_gauss(q) {
        return gauss_moments(q, 2, 0);
    }
    if R::FIXED {
        return vec![h002_closed(&Edges::new(q), q)];
    }
    guarded::<R, _, _>(guard_bits(q, 0), q, |q| {
        vec![h002_closed(&Edges::new(q), q)]
    })
}

/// All H_{m,n,4} with m + n ≤ deg ≤ 4: the recursion (with guard bits at multiple precision),
/// or the Gauss route in f64 far from Δ.
pub fn h4_table<R: Real>(q: &Query<R>, deg: u32) -> Result<Vec<R>, HError> {
    q.validate()?;
    if deg > 4 {
        return Err(HError::Unsupported { m: deg, n: 0, p: 4 });
    }
    scale::run(q, &table_outs(4, deg), |q| Ok(h4_table_at(q, deg)))
}

/// [`h4_table`] at the caller's scale (input validated, deg ≤ 4).
fn h4_table_at<R: Real>(q: &Query<R>, deg: u32) -> Vec<R> {
    if let Some(v) = needle_route(q, 4, Weights::Table(deg)) {
        return v;
    }
    if use_gauss(q) {
        return gauss_moments(q, 4, deg);
    }
    let mp = |q: &Query<rug::Float>| {
        guarded::<rug::Float, _, _>(guard_bits(q, deg + 2), q, |q| {
            h4_table_closed(q, deg, Order::XiFirst)
        })
    };
    if R::FIXED {
        let qf = q.to_f64();
        // the edge geometry, its line moments and the magnitudes once, for the closed forms
        // and their error estimate alike
        let e = Edges::new(&qf);
        let em = edge_moments_from(&e, &qf);
        let (h2, mag0) = if deg >= 2 {
            moments2_closed_mag(&e, &qf)
        } else {
            (vec![0.0; 6], 0.0)
        };
        let (h00, mag00) = stable::h00_and_magnitude(&e, &qf);
        let h4 = h4_table_from(&qf, deg, Order::XiFirst, &h2, &em, h00, Need::All);
        let (_, e4) =
            f64_error_estimates_from(&qf, &e, &em, mag0, mag00, &h2, &h4, deg, Need::All, None);
        let len = table_len(deg);
        let rel = worst_relative(&h4[..len], &e4[..len]);
        if rel > F64_TOL {
            if let Some(v) = polar::integrate(&qf, 4, deg) {
                return v.into_iter().map(R::from_f64).collect();
            }
            if let Some(v) = gauss_moments_near(q, 4, deg, NEAR_BUDGET) {
                return v;
            }
            return via_mp(q, fallback_bits(rel), mp);
        }
        return h4[..len].iter().map(|&v| R::from_f64(v)).collect();
    }
    // multiple precision: the geometric guard bits, or what the f64 error estimate says the
    // closed forms lose here, whichever is more
    let extra = guard_bits(q, deg + 2).max(estimated_loss_bits(q, deg));
    guarded::<R, _, _>(extra, q, |q| h4_table_closed(q, deg, Order::XiFirst))
}

/// H_{m,n,2} for m + n ≤ 2 in f64 precision: the closed forms with the error estimate of
/// [`super::recursion::f64_error_estimates`], recomputed where it exceeds [`F64_TOL`] by
/// [`polar`], else the panels, else MPFR.
pub fn moments2_checked<R: Real>(q: &Query<R>) -> Vec<R> {
    let qf = q.to_f64();
    let e = Edges::new(&qf);
    let em = edge_moments_from(&e, &qf);
    let (h2, mag0) = moments2_closed_mag(&e, &qf);
    // (the H_{0,0,4} part of the estimate is not used here: its magnitude is left 0)
    let (e2, _) =
        f64_error_estimates_from(&qf, &e, &em, mag0, 0.0, &h2, &[0.0], 0, Need::All, None);
    let rel = worst_relative(&h2, &e2);
    if rel > F64_TOL {
        if let Some(v) = polar::integrate(&qf, 2, 2) {
            return v.into_iter().map(R::from_f64).collect();
        }
        if let Some(v) = gauss_moments_near(q, 2, 2, NEAR_BUDGET) {
            return v;
        }
        return via_mp(q, fallback_bits(rel), |q| {
            guarded::<rug::Float, _, _>(guard_bits(q, 2), q, moments2_closed)
        });
    }
    h2.into_iter().map(R::from_f64).collect()
}

/// H_{m,n,4} (m + n ≤ 4).
pub fn h4<R: Real>(m: u32, n: u32, q: &Query<R>) -> Result<R, HError> {
    if m as u64 + n as u64 > 4 {
        return Err(HError::Unsupported { m, n, p: 4 });
    }
    Ok(h4_table(q, m + n)?.swap_remove(idx(m, n)))
}

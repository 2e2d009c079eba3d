//! H_{m,n,4} and H_{m,n,2} by quadrature, independent of the closed forms of
//! [`crate::kernels`] (the edge formulas, the recursion, the dilogarithm): the reference route
//! of the verification layer.
//!
//! [`h_semi_analytic`] (p = 4) and [`h2_semi_analytic`] (p = 2) follow the paper's own first
//! step (eqs. 51–54): the inner integral in η is elementary,
//! `∫_0^{bξ/a} η^n / (w² + (η−y)²)^{p/2} dη`, w² = (x−ξ)² + z², expanded in v = η − y through
//! the antiderivatives of v^k/(w²+v²)^{p/2}, k ≤ 4 ([`inner_moment`], [`inner_moment2`]); the
//! outer integral in ξ is adaptive Gauss–Legendre ([`crate::quadrature::adaptive`]) with
//! breakpoints at ξ = x, ξ = ay/b (where the inner range meets the peak) and the foot of P on
//! the hypotenuse, at any precision. [`h_numerical_f64`] integrates (49) fully numerically in
//! f64 with the `quadrature` crate, splitting at ξ = x and η = y.

use crate::kernels::edges::atanc;
use crate::kernels::{HError, Query};
use crate::precision::Real;
use crate::quadrature::adaptive::{Estimate, integrate, order_for_precision};

/// ∫_{v₁}^{v₂} v^k / (w² + v²)² dv for k ≤ 4, w > 0, without differences of arctangents and,
/// for k = 0 with the peak outside [v₁, v₂], by a series where the closed form would cancel.
pub fn inner_moment<R: Real>(k: u32, v1: &R, v2: &R, w: &R) -> R {
    let w2 = w.sqr();
    // atan(v₂/w) − atan(v₁/w), as one atan2
    let dat = || (w.clone() * (v2.clone() - v1)).atan2(&(w2.clone() + v1.clone() * v2));
    let q = |v: &R| w2.clone() + v.sqr();
    let two = R::from_f64(2.0);
    match k {
        0 => {
            let same_side = v1.clone() * v2 > R::zero();
            let vmin = v1.abs().min(v2.abs());
            if same_side && w.clone() * R::from_f64(4.0) < vmin {
                // ∫ v⁻⁴ (1 + w²/v²)⁻² = Σ_j (−1)^j (j+1) w^{2j} ∫ v^{−4−2j}
                let eps = R::epsilon();
                let mut sum = R::zero();
                let mut wp = R::one();
                let (i1, i2) = (R::one() / v1, R::one() / v2);
                let (i1s, i2s) = (i1.sqr(), i2.sqr());
                let mut p1 = i1.clone() * &i1s; // v₁^{−3−2j}
                let mut p2 = i2.clone() * &i2s;
                for j in 0..2000 {
                    let e = R::from_i64(3 + 2 * j);
                    let c = R::from_i64(if j % 2 == 0 { j + 1 } else { -(j + 1) });
                    let term = c * &wp * (p1.clone() - &p2) / e;
                    sum += &term;
                    if term.abs() <= eps.clone() * sum.abs() {
                        break;
                    }
                    wp *= &w2;
                    p1 *= &i1s;
                    p2 *= &i2s;
                }
                sum
            } else {
                let f = |v: &R| v.clone() / (two.clone() * &w2 * q(v));
                f(v2) - f(v1) + dat() / (two.clone() * &w2 * w)
            }
        }
        1 => (R::one() / q(v1) - R::one() / q(v2)) / two,
        2 => {
            let f = |v: &R| -(v.clone() / (two.clone() * q(v)));
            f(v2) - f(v1) + dat() / (two.clone() * w)
        }
        3 => {
            let ln = (q(v2) / q(v1)).ln() / two.clone();
            ln + w2.clone() / (two.clone() * q(v2)) - w2.clone() / (two.clone() * q(v1))
        }
        4 => {
            let f = |v: &R| v.clone() + w2.clone() * v / (two.clone() * q(v));
            f(v2) - f(v1) - R::from_f64(1.5) * w * dat()
        }
        _ => panic!("inner_moment: k = {k} > 4"),
    }
}

/// ∫_{v₁}^{v₂} v^k / (w² + v²) dv for k ≤ 4, w ≥ 0 (w > 0 unless 0 ∉ [v₁, v₂]).
pub fn inner_moment2<R: Real>(k: u32, v1: &R, v2: &R, w: &R) -> R {
    let w2 = w.sqr();
    let len = v2.clone() - v1;
    let i0 = || {
        // (atan(v₂/w) − atan(v₁/w))/w without 0/0 as w → 0 off the peak
        let c = w2.clone() + v1.clone() * v2;
        if c > R::zero() {
            len.clone() / &c * atanc(&(w.clone() * &len / &c))
        } else {
            (R::pi() - (w.clone() * &len).atan2(&(-c))) / w
        }
    };
    let i1 = || {
        ((w2.clone() + v2.sqr()) / (w2.clone() + v1.sqr()))
            .ln()
            .ldexp(-1)
    };
    let pw = |j: i32| (v2.powi(j) - v1.powi(j)) / R::from_i64(j as i64);
    match k {
        0 => i0(),
        1 => i1(),
        2 => len.clone() - w2.clone() * i0(),
        3 => pw(2) - w2.clone() * i1(),
        4 => pw(3) - w2.clone() * (len.clone() - w2.clone() * i0()),
        _ => panic!("inner_moment2: k = {k} > 4"),
    }
}

fn binom(n: u32, k: u32) -> i64 {
    (0..k).fold(1i64, |acc, i| acc * (n - i) as i64 / (i + 1) as i64)
}

/// The ξ-integrand of (49) after the η integration: ξ^m ∫_0^{bξ/a} η^n / D^{p/2} dη
/// (p = 4 or 2).
pub fn outer_integrand<R: Real>(m: u32, n: u32, p: u32, q: &Query<R>, xi: &R) -> R {
    let top = q.b.clone() * xi / &q.a;
    let w = (xi.clone() - &q.x).hypot(&q.z);
    let (v1, v2) = (-q.y.clone(), top - &q.y);
    let mut sum = R::zero();
    for k in 0..=n {
        let c = R::from_i64(binom(n, k)) * q.y.powi((n - k) as i32);
        let inner = if p == 4 {
            inner_moment(k, &v1, &v2, &w)
        } else {
            inner_moment2(k, &v1, &v2, &w)
        };
        sum += c * inner;
    }
    xi.powi(m as i32) * sum
}

/// H_{m,n,p} (p = 4 or 2, m ≤ 4, n ≤ 4) by the semi-analytic route at the working precision,
/// to relative tolerance `tol`.
fn semi_analytic<R: Real>(
    m: u32,
    n: u32,
    p: u32,
    q: &Query<R>,
    tol: &R,
) -> Result<Estimate<R>, HError> {
    q.validate()?;
    if m > 4 || n > 4 {
        return Err(HError::Unsupported { m, n, p });
    }
    let clamp = |v: R| v.max(R::zero()).min(q.a.clone());
    let mut pts = vec![
        R::zero(),
        q.a.clone(),
        clamp(q.x.clone()),
        clamp(q.a.clone() * &q.y / &q.b),
    ];
    // the point where the hypotenuse is nearest P, another place the integrand turns sharply
    let l2 = q.a.sqr() + q.b.sqr();
    pts.push(clamp(
        q.a.clone() * (q.a.clone() * &q.x + q.b.clone() * &q.y) / l2,
    ));
    let order = order_for_precision::<R>();
    Ok(integrate(
        |xi: &R| outer_integrand(m, n, p, q, xi),
        &pts,
        order,
        tol,
        20_000,
    ))
}

/// H_{m,n,4} (m ≤ 4, n ≤ 4) by the semi-analytic route at the working precision, to relative
/// tolerance `tol`.
pub fn h_semi_analytic<R: Real>(
    m: u32,
    n: u32,
    q: &Query<R>,
    tol: &R,
) -> Result<Estimate<R>, HError> {
    semi_analytic(m, n, 4, q, tol)
}

/// H_{m,n,2} (m ≤ 4, n ≤ 4) by the semi-analytic route at the working precision, to relative
/// tolerance `tol`.
pub fn h2_semi_analytic<R: Real>(
    m: u32,
    n: u32,
    q: &Query<R>,
    tol: &R,
) -> Result<Estimate<R>, HError> {
    semi_analytic(m, n, 2, q, tol)
}

/// H_{m,n,4} fully numerically in f64: the `quadrature` crate's double-exponential rule in η
/// (split at η = y) inside the same rule in ξ (split at ξ = x and ξ = ay/b).
pub fn h_numerical_f64(m: u32, n: u32, q: &Query<f64>, abs_tol: f64) -> Result<f64, HError> {
    q.validate()?;
    let Query { a, b, x, y, z } = *q;
    let z2 = z * z;
    let inner = |xi: f64| {
        let top = b * xi / a;
        let f = |eta: f64| {
            let d = (xi - x).powi(2) + (eta - y).powi(2) + z2;
            xi.powi(m as i32) * eta.powi(n as i32) / (d * d)
        };
        let mut pts = vec![0.0, top];
        if y > 0.0 && y < top {
            pts.insert(1, y);
        }
        pts.windows(2)
            .map(|w| quadrature::double_exponential::integrate(f, w[0], w[1], abs_tol).integral)
            .sum::<f64>()
    };
    let mut pts = vec![0.0, a];
    for p in [x, a * y / b] {
        if p > 0.0 && p < a {
            pts.push(p);
        }
    }
    pts.sort_by(f64::total_cmp);
    pts.dedup();
    Ok(pts
        .windows(2)
        .map(|w| quadrature::double_exponential::integrate(inner, w[0], w[1], abs_tol).integral)
        .sum())
}

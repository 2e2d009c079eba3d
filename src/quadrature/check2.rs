//! H_{m,n,2} (m, n ≤ 4) by quadrature, independent of the closed forms of
//! [`crate::kernels::h2`]: the structure of [`super::check`] for p = 2. The inner integral in η
//! is elementary, `∫_0^{bξ/a} η^n / (w² + (η−y)²) dη`, w² = (x−ξ)² + z², expanded in
//! v = η − y through the antiderivatives of v^k/(w²+v²), k ≤ 4; the outer integral in ξ is
//! adaptive Gauss–Legendre with breakpoints at ξ = x, ξ = ay/b and the foot of P on the
//! hypotenuse, at any precision.

use super::adaptive::{Estimate, integrate, order_for_precision};
use crate::kernels::edges::atanc;
use crate::kernels::{HError, Query};
use crate::precision::Real;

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

/// The ξ-integrand after the η integration: ξ^m ∫_0^{bξ/a} η^n / D dη.
pub fn outer_integrand2<R: Real>(m: u32, n: u32, q: &Query<R>, xi: &R) -> R {
    let top = q.b.clone() * xi / &q.a;
    let w = (xi.clone() - &q.x).hypot(&q.z);
    let (v1, v2) = (-q.y.clone(), top - &q.y);
    let mut sum = R::zero();
    for k in 0..=n {
        let c = R::from_i64(binom(n, k)) * q.y.powi((n - k) as i32);
        sum += c * inner_moment2(k, &v1, &v2, &w);
    }
    xi.powi(m as i32) * sum
}

/// H_{m,n,2} (m, n ≤ 4) by the semi-analytic route at the working precision, to relative
/// tolerance `tol`.
pub fn h2_semi_analytic<R: Real>(
    m: u32,
    n: u32,
    q: &Query<R>,
    tol: &R,
) -> Result<Estimate<R>, HError> {
    q.validate()?;
    if m > 4 || n > 4 {
        return Err(HError::Unsupported { m, n, p: 2 });
    }
    let clamp = |v: R| v.max(R::zero()).min(q.a.clone());
    let mut pts = vec![
        R::zero(),
        q.a.clone(),
        clamp(q.x.clone()),
        clamp(q.a.clone() * &q.y / &q.b),
    ];
    let l2 = q.a.sqr() + q.b.sqr();
    pts.push(clamp(
        q.a.clone() * (q.a.clone() * &q.x + q.b.clone() * &q.y) / l2,
    ));
    let order = order_for_precision::<R>();
    Ok(integrate(
        |xi: &R| outer_integrand2(m, n, q, xi),
        &pts,
        order,
        tol,
        20_000,
    ))
}

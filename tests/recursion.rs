//! H_{m,n,4} for m + n ≤ 4 by Lemma 4.2 (eqs. 63–64): against quadrature of the area
//! integral (`verify::hquad`) at 256 bits; the two climbing orders against each other; each
//! side of (63) and (64) on its own (boundary integrals by 1-D adaptive Gauss–Legendre along the
//! edges, area terms by the closed forms); f64 against 256 bits; typed errors.

use proptest::prelude::*;
use radcol::kernels::h2::moments2_closed;
use radcol::kernels::h4_table;
use radcol::kernels::recursion::{Order, h4_table_closed};
use radcol::kernels::table::idx;
use radcol::kernels::{self, Form, HError, Query};
use radcol::precision::{Precision, Real, rel_err, ulp_err};
use radcol::quadrature::adaptive::{integrate, order_for_precision};
use radcol::verify::hquad::h_semi_analytic;
mod common;
use common::random_query;
use radcol::verify::rng::SplitMix64;
use rug::Float;

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

fn qmp(a: f64, b: f64, x: f64, y: f64, z: f64) -> Query<Float> {
    Query::new(mp(a), mp(b), mp(x), mp(y), mp(z))
}

fn all_mn(deg: u32) -> Vec<(u32, u32)> {
    (0..=deg)
        .flat_map(|d| (0..=d).map(move |n| (d - n, n)))
        .collect()
}

/// Points of every kind around three triangles (see tests/h2.rs).
fn cases() -> Vec<(f64, f64, f64, f64, f64)> {
    let mut v = Vec::new();
    for (a, b) in [(2.0, 1.0), (1.0, 3.0), (1.0, 0.1)] {
        let pts = [
            (0.6 * a, 0.3 * b),
            (0.5 * a, 0.0),
            (a, 0.5 * b),
            (0.5 * a, 0.5 * b),
            (0.0, 0.0),
            (a, b),
            (1.3 * a, 0.4 * b),
            (-0.2 * a, 0.1 * b),
            (0.3 * a, 0.8 * b),
            (-0.5 * a, 0.0),
            (3.0 * a, 2.0 * b),
        ];
        for (x, y) in pts {
            for z in [1e-7 * a, 0.05 * a, 0.7 * a] {
                v.push((a, b, x, y, z));
            }
        }
    }
    v
}

#[test]
fn recursion_matches_quadrature_at_256_bits() {
    let _g = Precision::set(256);
    let mut worst = 0.0f64;
    for (a, b, x, y, z) in cases() {
        let q = qmp(a, b, x, y, z);
        let got = h4_table(&q, 4).unwrap();
        for (m, n) in all_mn(4) {
            let want = {
                let _w = Precision::set(300);
                let e = h_semi_analytic(m, n, &qmp(a, b, x, y, z), &mp(1e-66)).unwrap();
                assert!(
                    e.converged,
                    "quadrature did not converge at {:?}",
                    (a, b, x, y, z)
                );
                e.value
            }
            .to_current_precision();
            let err = rel_err(&got[idx(m, n)], &want);
            worst = worst.max(err);
            assert!(
                err < 1e-50,
                "H_{{{m},{n},4}} at {:?}: rel err {err:e}",
                (a, b, x, y, z)
            );
        }
    }
    eprintln!("worst relative error vs quadrature: {worst:e}");
}

#[test]
fn both_climbing_orders_agree_at_256_bits() {
    // m, n ≥ 1 use (63) in one order and (64) in the other, with different intermediates
    let _g = Precision::set(256);
    for (a, b, x, y, z) in cases() {
        let q = qmp(a, b, x, y, z);
        let u = h4_table_closed(&q, 4, Order::XiFirst);
        let v = h4_table_closed(&q, 4, Order::EtaFirst);
        for (m, n) in all_mn(4) {
            let e = rel_err(&u[idx(m, n)], &v[idx(m, n)]);
            assert!(
                e < 1e-55,
                "H_{{{m},{n}}} at {:?}: orders differ by {e:e}",
                (a, b, x, y, z)
            );
        }
    }
}

#[test]
fn recursion_agrees_with_the_existing_moments_for_m_n_le_1() {
    // the recursion only reuses H_{0,0,4}; H_{1,0}, H_{0,1}, H_{1,1} come from the other path
    let _g = Precision::set(256);
    for (a, b, x, y, z) in cases() {
        let q = qmp(a, b, x, y, z);
        let t = h4_table_closed(&q, 2, Order::XiFirst);
        let mo = kernels::moments(&q, Form::Stable).unwrap();
        for (m, n) in [(1, 0), (0, 1), (1, 1)] {
            let e = rel_err(&t[idx(m, n)], mo.get(m, n).unwrap());
            assert!(e < 1e-55, "H_{{{m},{n}}} at {:?}: {e:e}", (a, b, x, y, z));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (63) and (64), each side on its own

/// ∮ ξ^i η^j ν_k / D dl by adaptive Gauss–Legendre along the three edges (k = 0: ν_ξ, 1: ν_η),
/// each edge split at the foot of the perpendicular from P.
fn boundary_by_quadrature(q: &Query<Float>, i: u32, j: u32, k: usize) -> Float {
    let (a, b, x, y, z2) = (
        q.a.clone(),
        q.b.clone(),
        q.x.clone(),
        q.y.clone(),
        q.z.clone().sqr(),
    );
    let l = Real::hypot(&a, &b);
    let order = order_for_precision::<Float>();
    let tol = mp(1e-60);
    let f = |xi: Float, eta: Float| -> Float {
        let d = (xi.clone() - &x).sqr() + (eta.clone() - &y).sqr() + &z2;
        xi.powi(i as i32) * eta.powi(j as i32) / d
    };
    // bottom (ν = (0, −1)), parameter ξ ∈ [0, a]
    // vertical (ν = (1, 0)), parameter η ∈ [0, b]
    // hypotenuse (ν = (−b, a)/ℓ), parameter λ ∈ [0, 1]: (ξ, η) = (1−λ)(a, b), dl = ℓ dλ
    let clamp = |v: Float, hi: &Float| Real::min(Real::max(v, Float::zero()), hi.clone());
    let mut sum = Float::zero();
    if k == 1 {
        let e = integrate(
            |s: &Float| f(s.clone(), Float::zero()),
            &[Float::zero(), a.clone(), clamp(x.clone(), &a)],
            order,
            &tol,
            4000,
        );
        assert!(e.converged);
        sum -= e.value;
    } else {
        let e = integrate(
            |s: &Float| f(a.clone(), s.clone()),
            &[Float::zero(), b.clone(), clamp(y.clone(), &b)],
            order,
            &tol,
            4000,
        );
        assert!(e.converged);
        sum += e.value;
    }
    let foot = {
        let lam = Float::one() - (a.clone() * &x + b.clone() * &y) / l.sqr();
        clamp(lam, &Float::one())
    };
    let e = integrate(
        |s: &Float| {
            let w = Float::one() - s;
            f(w.clone() * &a, w * &b)
        },
        &[Float::zero(), Float::one(), foot],
        order,
        &tol,
        4000,
    );
    assert!(e.converged);
    let nu = if k == 0 { -b.clone() } else { a.clone() }; // ν·ℓ, and dl = ℓ dλ
    sum + nu * e.value
}

/// A triangle and a point around it, z > 0 (down to 1e-6·a: the 1-D quadrature needs peaks it
/// can resolve).
fn config() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
    (
        0.2f64..5.0,
        0.1f64..5.0,
        -1.0f64..2.0,
        -1.0f64..2.0,
        -6.0f64..0.5,
    )
        .prop_map(|(a, r, sx, sy, lz)| {
            let b = a * r;
            (a, b, sx * a, sy * b, a * 10f64.powf(lz))
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// (63): ∮ ξ^{m−1} η^n ν_ξ/D = (m−1)H_{m−2,n,2} + 2x H_{m−1,n} − 2H_{m,n}, m ≥ 1, m+n ≤ 4.
    #[test]
    fn identity_63_each_side_on_its_own((a, b, x, y, z) in config(), mn in 0usize..10) {
        let _g = Precision::set(256);
        let pairs: Vec<(u32, u32)> = all_mn(4).into_iter().filter(|&(m, _)| m >= 1).collect();
        let (m, n) = pairs[mn % pairs.len()];
        let q = qmp(a, b, x, y, z);
        let lhs = boundary_by_quadrature(&q, m - 1, n, 0);
        let h4 = h4_table(&q, 4).unwrap();
        let h2 = moments2_closed(&q);
        let mut rhs = (q.x.clone() * &h4[idx(m - 1, n)]).ldexp(1) - h4[idx(m, n)].clone().ldexp(1);
        if m >= 2 {
            rhs += mp((m - 1) as f64) * &h2[idx(m - 2, n)];
        }
        let scale = h4[idx(m, n)].clone().abs().ldexp(1) + (q.x.clone() * &h4[idx(m - 1, n)]).abs().ldexp(1);
        let e = (lhs.clone() - &rhs).abs() / scale;
        prop_assert!(e < 1e-50, "(63) m={} n={}: {} vs {} ({:e})", m, n, lhs.to_f64(), rhs.to_f64(), e.to_f64());
    }

    /// (64): ∮ ξ^m η^{n−1} ν_η/D = (n−1)H_{m,n−2,2} + 2y H_{m,n−1} − 2H_{m,n}, n ≥ 1, m+n ≤ 4.
    #[test]
    fn identity_64_each_side_on_its_own((a, b, x, y, z) in config(), mn in 0usize..10) {
        let _g = Precision::set(256);
        let pairs: Vec<(u32, u32)> = all_mn(4).into_iter().filter(|&(_, n)| n >= 1).collect();
        let (m, n) = pairs[mn % pairs.len()];
        let q = qmp(a, b, x, y, z);
        let lhs = boundary_by_quadrature(&q, m, n - 1, 1);
        let h4 = h4_table(&q, 4).unwrap();
        let h2 = moments2_closed(&q);
        let mut rhs = (q.y.clone() * &h4[idx(m, n - 1)]).ldexp(1) - h4[idx(m, n)].clone().ldexp(1);
        if n >= 2 {
            rhs += mp((n - 1) as f64) * &h2[idx(m, n - 2)];
        }
        let scale = h4[idx(m, n)].clone().abs().ldexp(1) + (q.y.clone() * &h4[idx(m, n - 1)]).abs().ldexp(1);
        let e = (lhs.clone() - &rhs).abs() / scale;
        prop_assert!(e < 1e-50, "(64) m={} n={}: {} vs {} ({:e})", m, n, lhs.to_f64(), rhs.to_f64(), e.to_f64());
    }

    /// (63) at m = 1 with only the pre-existing p = 4 moments (no recursion output at all):
    /// ∮ η^n ν_ξ/D = 2x H_{0,n} − 2H_{1,n}, n ≤ 1.
    #[test]
    fn identity_63_at_m1_with_the_existing_moments((a, b, x, y, z) in config(), n in 0u32..2) {
        let _g = Precision::set(256);
        let q = qmp(a, b, x, y, z);
        let lhs = boundary_by_quadrature(&q, 0, n, 0);
        let mo = kernels::moments(&q, Form::Stable).unwrap();
        let rhs = (q.x.clone() * mo.get(0, n).unwrap()).ldexp(1) - mo.get(1, n).unwrap().clone().ldexp(1);
        let scale = mo.get(1, n).unwrap().clone().ldexp(1);
        let e = (lhs.clone() - &rhs).abs() / scale;
        prop_assert!(e < 1e-50, "n={}: {:e}", n, e.to_f64());
    }
}

// ---------------------------------------------------------------------------------------------
// f64 against 256 bits

/// Worst (relative error, ulps, where) over `count` random points for H_{m,n,4}, m+n ≤ 4.
fn sweep_p4(count: usize, seed: u64) -> (f64, f64, String) {
    let mut rng = SplitMix64::new(seed);
    let (mut worst, mut worst_ulp, mut at) = (0.0f64, 0.0f64, String::new());
    for _ in 0..count {
        let (a, b, x, y, z) = random_query(&mut rng);
        let got = h4_table(&Query::new(a, b, x, y, z), 4).unwrap();
        let _g = Precision::set(256);
        let want = h4_table(&qmp(a, b, x, y, z), 4).unwrap();
        for (m, n) in all_mn(4) {
            let k = idx(m, n);
            let e = rel_err(&mp(got[k]), &want[k]);
            let u = ulp_err(got[k], &want[k]);
            worst_ulp = worst_ulp.max(u);
            if e > worst {
                worst = e;
                at = format!("H_{{{m},{n},4}} at (a,b,x,y,z) = {:?}", (a, b, x, y, z));
            }
        }
    }
    (worst, worst_ulp, at)
}

#[test]
fn f64_matches_256_bits_on_random_points() {
    let (worst, ulps, at) = sweep_p4(3000, 0x5eed_0063);
    eprintln!("p = 4, m+n ≤ 4: worst rel {worst:e} ({ulps:.0} ulps max) {at}");
    assert!(worst < 1e-13, "worst rel {worst:e} {at}");
}

/// The report's sweep (≥ 1e5 points); `cargo test --release --test recursion -- --ignored`.
#[test]
#[ignore]
fn f64_sweep_report() {
    let (worst, ulps, at) = sweep_p4(100_000, 0xfeed_0064);
    eprintln!("p = 4, m+n ≤ 4, 1e5 points: worst rel {worst:e} ({ulps:.0} ulps max) {at}");
    // how often f64 takes the Gauss route or the MPFR fallback on these points
    let mut rng = SplitMix64::new(0xfeed_0064);
    let (mut gauss, mut fallback) = (0usize, 0usize);
    for _ in 0..100_000 {
        let (a, b, x, y, z) = random_query(&mut rng);
        let q = Query::new(a, b, x, y, z);
        if radcol::kernels::farfield::geometric_route(&q)
            != radcol::kernels::farfield::Route::ClosedForm
        {
            gauss += 1;
            continue;
        }
        let h2 = moments2_closed(&q);
        let h4 = radcol::kernels::recursion::h4_table_closed_with(&q, 4, Order::XiFirst, &h2);
        let (_, e4) = radcol::kernels::recursion::f64_error_estimates(&q, &h2, &h4, 4);
        if radcol::kernels::recursion::worst_relative(&h4, &e4)
            > radcol::kernels::recursion::F64_TOL
        {
            fallback += 1;
        }
    }
    eprintln!("routes: Gauss {gauss}, MPFR fallback {fallback} of 100000");
}

#[test]
fn typed_errors() {
    let q = Query::new(2.0, 1.0, 0.5, 0.2, 0.1);
    for (m, n) in [(5, 0), (0, 5), (3, 2), (2, 3)] {
        assert_eq!(
            kernels::h(m, n, 4, &q, Form::Stable).unwrap_err(),
            HError::Unsupported { m, n, p: 4 }
        );
    }
    assert!(matches!(
        kernels::h(2, 0, 4, &Query::new(2.0, 1.0, 0.5, 0.2, 0.0), Form::Stable),
        Err(HError::Singular { .. })
    ));
    assert!(matches!(
        kernels::h(0, 4, 4, &Query::new(2.0, 1.0, 0.5, 0.2, -1.0), Form::Stable),
        Err(HError::NegativeZ { .. })
    ));
    assert!(matches!(
        kernels::h(
            3,
            1,
            4,
            &Query::new(2.0, f64::NAN, 0.5, 0.2, 1.0),
            Form::Stable
        ),
        Err(HError::NonFinite { name: "b" })
    ));
    assert!(matches!(
        h4_table(&Query::new(2.0, 1.0, 0.5, 0.2, 1.0), 5),
        Err(HError::Unsupported { .. })
    ));
    // z = 0 outside is a value
    let v = kernels::h(2, 2, 4, &Query::new(2.0, 1.0, 2.5, 0.2, 0.0), Form::Stable).unwrap();
    assert!(v.is_finite() && v > 0.0);
}

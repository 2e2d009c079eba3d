//! Property tests (proptest) of the identities the H functions must satisfy. Each compares
//! values at different inputs, or by different routes, so none can pass by construction.

use proptest::prelude::*;
use radcol::kernels::{self, Form, Moments, Query};
use radcol::precision::{Precision, Real, rel_err};
use radcol::verify::hquad::{h_numerical_f64, h_semi_analytic};
use rug::Float;
use rug::ops::Pow;

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

fn qmp(a: f64, b: f64, x: f64, y: f64, z: f64) -> Query<Float> {
    Query::new(mp(a), mp(b), mp(x), mp(y), mp(z))
}

/// A triangle and a point anywhere around it, z > 0.
fn config() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
    (
        0.1f64..10.0,
        0.05f64..20.0,
        -1.5f64..2.5,
        -1.5f64..2.5,
        -9.0f64..1.0,
    )
        .prop_map(|(a, r, sx, sy, lz)| {
            let b = a * r;
            (a, b, sx * a, sy * b, a * 10f64.powf(lz))
        })
}

const KERNELS: [(u32, u32); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// H_{m,n,4}(λx, λy, λz; λa, λb) = λ^{m+n−2} H_{m,n,4}(x, y, z; a, b), at 256 bits.
    #[test]
    fn scaling_law_at_256_bits((a, b, x, y, z) in config(), lam in 0.01f64..100.0) {
        let _g = Precision::set(256);
        let h = kernels::moments(&qmp(a, b, x, y, z), Form::Stable).unwrap();
        let l = mp(lam);
        let scaled = Query::new(mp(a) * &l, mp(b) * &l, mp(x) * &l, mp(y) * &l, mp(z) * &l);
        let hs = kernels::moments(&scaled, Form::Stable).unwrap();
        for (m, n) in KERNELS {
            let want = h.get(m, n).unwrap().clone() * l.clone().pow((m + n) as i32 - 2);
            let e = rel_err(hs.get(m, n).unwrap(), &want);
            prop_assert!(e < 1e-60, "H{}{}: {:e}", m, n, e);
        }
    }

    /// The same law in f64, with the stable form (its two sides are evaluated at different
    /// points, so each carries its own rounding).
    #[test]
    fn scaling_law_in_f64((a, b, x, y, z) in config(), k in -20i32..20) {
        let lam = 1.7f64.powi(k);
        let h = kernels::moments(&Query::new(a, b, x, y, z), Form::Stable).unwrap();
        let hs = kernels::moments(&Query::new(a * lam, b * lam, x * lam, y * lam, z * lam), Form::Stable).unwrap();
        for (m, n) in KERNELS {
            let want = h.get(m, n).unwrap() * lam.powi((m + n) as i32 - 2);
            let got = *hs.get(m, n).unwrap();
            prop_assert!(((got - want) / want).abs() < 4e-14, "H{}{}: {} vs {}", m, n, got, want);
        }
    }

    /// Additivity: the rectangle [0,a]×[0,b] is the standard triangle plus its mirror across
    /// the diagonal, and also the two triangles on the other diagonal. With ξ ↦ a−ξ and
    /// η ↦ b−η these are four H evaluations at four different points and two shapes:
    /// H_{m,n}(a,b;x,y) + H_{n,m}(b,a;y,x) = Σ_i C(m,i) a^{m−i}(−1)^i H_{i,n}(a,b;a−x,y)
    ///                                     + Σ_j C(n,j) b^{n−j}(−1)^j H_{m,j}(a,b;x,b−y).
    #[test]
    fn rectangle_split_both_diagonals_at_256_bits((a, b, x, y, z) in config()) {
        let _g = Precision::set(256);
        let f = |a: f64, b: f64, x: Float, y: Float| -> Moments<Float> {
            kernels::moments(&Query::new(mp(a), mp(b), x, y, mp(z)), Form::Stable).unwrap()
        };
        let l1 = f(a, b, mp(x), mp(y));
        let u1 = f(b, a, mp(y), mp(x));
        let l2 = f(a, b, mp(a) - mp(x), mp(y));
        let u2 = f(a, b, mp(x), mp(b) - mp(y));
        let (ma, mb) = (mp(a), mp(b));
        for (m, n) in KERNELS {
            let lhs = l1.get(m, n).unwrap().clone() + u1.get(n, m).unwrap();
            let mut rhs = mp(0.0);
            for i in 0..=m {
                let c = if i == 0 { ma.clone().pow(m as i32) } else { -mp(1.0) };
                rhs += c * l2.get(i, n).unwrap();
            }
            for j in 0..=n {
                let c = if j == 0 { mb.clone().pow(n as i32) } else { -mp(1.0) };
                rhs += c * u2.get(m, j).unwrap();
            }
            let scale = lhs.clone().abs() + rhs.clone().abs();
            let e = (lhs - rhs).abs() / scale;
            prop_assert!(e.to_f64() < 1e-60, "H{}{}: {:e}", m, n, e.to_f64());
        }
    }

    /// Closed form (f64) against the fully numerical 2-D double-exponential quadrature of
    /// the `quadrature` crate, for heights where that rule converges (z ≥ 1e-2 a). Nested,
    /// that rule stops at about 1e-8 relative on most of these integrands (its finest level),
    /// but at 2.8e-7 on the case in properties.proptest-regressions (P beside a thin triangle's
    /// long edge; mpmath's nested quadrature at 30 digits agrees with the closed form there to
    /// 1e-16), so the bound is 1e-6; the strict checks are the 256-bit ones below and in
    /// tests/reference.rs.
    #[test]
    fn closed_form_matches_numerical_quadrature_f64((a, b, x, y, _z) in config(), lz in -2.0f64..1.0) {
        let z = a * 10f64.powf(lz);
        let q = Query::new(a, b, x, y, z);
        let h = kernels::moments(&q, Form::Stable).unwrap();
        for (m, n) in KERNELS {
            let c = *h.get(m, n).unwrap();
            let num = h_numerical_f64(m, n, &q, 1e-16 * c.abs()).unwrap();
            prop_assert!(((num - c) / c).abs() < 1e-6, "H{}{}: closed {} quadrature {}", m, n, c, num);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, .. ProptestConfig::default() })]

    /// Closed form against the adaptive quadrature (inner η analytic, outer ξ adaptive
    /// Gauss–Legendre), both at 256 bits, on random points including z down to 1e-9 a.
    #[test]
    fn closed_form_matches_quadrature_at_256_bits((a, b, x, y, z) in config()) {
        let _g = Precision::set(256);
        let q = qmp(a, b, x, y, z);
        let h = kernels::moments(&q, Form::Stable).unwrap();
        let tol = mp(1e-55);
        for (m, n) in KERNELS {
            let quad = h_semi_analytic(m, n, &q, &tol).unwrap();
            let e = rel_err(&quad.value, h.get(m, n).unwrap());
            prop_assert!(quad.converged && e < 1e-50, "H{}{}: {:e}", m, n, e);
        }
    }

    /// f64 stable form against the 256-bit closed form on random configurations.
    #[test]
    fn f64_matches_256_bits((a, b, x, y, z) in config()) {
        let _g = Precision::set(256);
        let want = kernels::moments(&qmp(a, b, x, y, z), Form::Stable).unwrap();
        let got = kernels::moments(&Query::new(a, b, x, y, z), Form::Stable).unwrap();
        for (m, n) in KERNELS {
            let e = rel_err(&mp(*got.get(m, n).unwrap()), want.get(m, n).unwrap());
            prop_assert!(e <= 1e-14, "H{}{}: {:e}", m, n, e);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// The moments about P (what the collocation integral uses) against the H functions at
    /// 256 bits: J10 = H10 − x H00, J01 = H01 − y H00, J11 = H11 − x H01 − y H10 + xy H00
    /// (eqs. 55, 61–62); and the f64 J's against the 256-bit ones, including far points where
    /// forming them from the f64 H's would cancel.
    #[test]
    fn moments_about_p_match_the_h_functions((a, b, x, y, z) in config(), far in 0.0f64..4.0) {
        let (x, y) = (x * 10f64.powf(far), y * 10f64.powf(far));
        let _g = Precision::set(256);
        let q = qmp(a, b, x, y, z);
        let h = kernels::moments(&q, Form::Stable).unwrap();
        let j = kernels::about_p(&q).unwrap();
        let (xm, ym) = (mp(x), mp(y));
        let want = [
            h.h00.clone(),
            h.h10.clone() - xm.clone() * &h.h00,
            h.h01.clone() - ym.clone() * &h.h00,
            h.h11.clone() - xm.clone() * &h.h01 - ym.clone() * &h.h10 + xm * ym * &h.h00,
        ];
        let got = [j.h00.clone(), j.h10.clone(), j.h01.clone(), j.h11.clone()];
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            // at 256 bits the J's formed from the H's keep ≥ 60 digits even 1e4 sizes away
            prop_assert!(rel_err(g, w) < 1e-50, "J{}: {:e}", k, rel_err(g, w));
        }
        let jf = kernels::about_p(&Query::new(a, b, x, y, z)).unwrap();
        for (k, (g, w)) in [jf.h00, jf.h10, jf.h01, jf.h11].iter().zip(&got).enumerate() {
            let e = rel_err(&mp(*g), w);
            prop_assert!(e < 1e-13, "f64 J{}: {:e}", k, e);
        }
    }
}

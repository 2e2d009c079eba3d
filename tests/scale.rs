//! Huge and tiny scales: H_{m,n,p}(λa, λb, λx, λy, λz) = λ^{m+n+2−p} H_{m,n,p}(a, b, x, y, z)
//! (eq. 49 is homogeneous) for λ = 2^j, |j| ≤ 500, for every kernel radcol has (p = 4 with
//! m + n ≤ 4, p = 2 with m + n ≤ 2, the moments about P) — and the f64 range rule of
//! `kernels::scale` (a value beyond f64's range is `HError::OutOfRange`).
//!
//! Independent routes: (1) the f64 value at scale 2^j against the f64 value at scale ~1 times
//! 2^{j·d} (the identity itself); (2) the f64 value at scale 2^j against the 256-bit closed form
//! evaluated at scale 2^j *without* any normalisation (MPFR's exponent range holds every square
//! of the raw inputs, so it computes with the raw huge or tiny numbers).

use proptest::prelude::*;
use radcol::kernels::{self, Form, HError, Query};
use radcol::precision::{Precision, Real, rel_err};
use rug::Float;

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

/// A triangle of size ~1 and a point anywhere around it (z ≥ 1e-6 a).
fn config() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
    (
        0.5f64..2.0,
        0.1f64..10.0,
        -1.5f64..2.5,
        -1.5f64..2.5,
        -6.0f64..0.5,
    )
        .prop_map(|(a, r, sx, sy, lz)| {
            let b = a * r;
            (a, b, sx * a, sy * b, a * 10f64.powf(lz))
        })
}

/// One value radcol evaluates at a point: its name, degree m + n + 2 − p, whether it is
/// positive by definition, the group of values returned by the same call (0: a call of its
/// own; a call returning several is OutOfRange when any of them is beyond range), and the result.
type Entry<R> = (String, i32, bool, u8, Result<R, HError>);

/// Every value radcol evaluates at one point: `kernels::h` for H_{m,n,4} (m+n ≤ 4) and
/// H_{m,n,2} (m+n ≤ 2), the tables of `kernels::h4_table` and `kernels::moments2`, `kernels::h002`,
/// `kernels::h00`, the moments of `kernels::moments` and those about P of `kernels::about_p`.
fn all_values<R: Real>(q: &Query<R>) -> Vec<Entry<R>> {
    let mut out = Vec::new();
    let table = |deg: u32| (0..=deg).flat_map(move |d| (0..=d).map(move |n| (d - n, n)));
    for (p, deg, group) in [(4u32, 4u32, 1u8), (2, 2, 2)] {
        let t = if p == 4 {
            kernels::h4_table(q, deg)
        } else {
            kernels::moments2(q)
        };
        for (i, (m, n)) in table(deg).enumerate() {
            let d = (m + n + 2) as i32 - p as i32;
            let single = kernels::h(m, n, p, q, Form::Stable);
            out.push((format!("h({m},{n},{p})"), d, true, 0, single));
            let v = t.clone().map(|t| t[i].clone());
            out.push((format!("table H{m}{n}{p}"), d, true, group, v));
        }
    }
    out.push(("h002".into(), 0, true, 0, kernels::h002(q)));
    out.push(("h00".into(), -2, true, 0, kernels::h00(q, Form::Stable)));
    let mo = kernels::moments(q, Form::Stable);
    let ab = kernels::about_p(q);
    for (m, n) in [(0u32, 0u32), (1, 0), (0, 1), (1, 1)] {
        let d = (m + n) as i32 - 2;
        let v = mo.clone().map(|t| t.get(m, n).unwrap().clone());
        out.push((format!("moments H{m}{n}"), d, true, 3, v));
        let v = ab.clone().map(|t| t.get(m, n).unwrap().clone());
        out.push((format!("about_p J{m}{n}"), d, (m, n) == (0, 0), 4, v));
    }
    out
}

fn ulps(a: f64, b: f64) -> f64 {
    (a - b).abs() / (f64::EPSILON * a.abs().max(b.abs()))
}

/// log₂ of the smallest normal f64 and of f64::MAX (rounded up).
const LOG2_MIN: f64 = -1022.0;
const LOG2_MAX: f64 = 1024.0;

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// f64 at scale 2^j equals f64 at scale ~1 times 2^{j·d} to a few ulps, or is OutOfRange
    /// exactly when that true value lies beyond f64's range; and it agrees with the unscaled
    /// 256-bit value at scale 2^j.
    #[test]
    fn scaling_identity_across_2_pow_500((a, b, x, y, z) in config(), j in -500i32..=500) {
        let l = 2f64.powi(j);
        // |J_{i,j}| ≤ R^{i+j} J₀₀ (R the largest distance from P to a vertex): the scale for
        // the signed moments about P, which may be ~0 by symmetry
        let r = [(0.0, 0.0), (a, 0.0), (a, b)]
            .iter()
            .map(|(u, v): &(f64, f64)| (u - x).hypot(v - y).hypot(z))
            .fold(0.0, f64::max);
        let base = all_values(&Query::new(a, b, x, y, z));
        let got = all_values(&Query::new(a * l, b * l, x * l, y * l, z * l));
        let want = {
            let _g = Precision::set(256);
            let lm = Real::ldexp(&mp(1.0), j);
            let q = Query::new(mp(a) * &lm, mp(b) * &lm, mp(x) * &lm, mp(y) * &lm, mp(z) * &lm);
            all_values(&q)
        };
        let j00 = want
            .iter()
            .find(|w| w.0 == "about_p J00")
            .and_then(|w| w.4.clone().ok())
            .expect("MPFR has J00");
        // per value: (beyond f64's range, within a factor 2 of its edge), from the scale-1 value
        let range: Vec<(bool, bool)> = base
            .iter()
            .map(|(_, d, positive, _, v1)| {
                let v1 = v1.clone().expect("scale ~1 is in range");
                let log2 = v1.abs().log2() + (j * d) as f64;
                let beyond = log2 >= LOG2_MAX || (*positive && log2 < LOG2_MIN);
                let near = (log2 - LOG2_MAX).abs() < 1.0 || (log2 - LOG2_MIN).abs() < 1.0;
                (beyond, near)
            })
            .collect();
        for (i, ((name, d, positive, group, v1), ((_, _, _, _, vj), (_, _, _, _, vm)))) in
            base.iter().zip(got.iter().zip(want.iter())).enumerate()
        {
            let v1 = v1.clone().expect("scale ~1 is in range");
            let log2 = v1.abs().log2() + (j * d) as f64;
            let members = (0..base.len()).filter(|&k| k == i || (*group != 0 && base[k].3 == *group));
            let (mut beyond, mut near_edge) = (false, false);
            for k in members {
                beyond |= range[k].0;
                near_edge |= range[k].1;
            }
            match vj {
                Ok(vj) => {
                    prop_assert!(!beyond || near_edge, "{name} at 2^{j}: {vj:e}, expected OutOfRange");
                    prop_assert!(vj.is_finite());
                    let expect = radcol::kernels::scale::ldexp(v1, j * d);
                    // gradual underflow of a signed moment: compare absolutely
                    if expect.abs() >= f64::MIN_POSITIVE {
                        prop_assert!(ulps(*vj, expect) <= 4.0, "{name} at 2^{j}: {vj:e} vs {expect:e}");
                        let vm = vm.clone().expect("MPFR has the range");
                        // the sweep's documented f64 bound for these kernels (hard regions 2e-13);
                        // signed moments relative to R^{i+j} J₀₀
                        let e = if *positive {
                            rel_err(&mp(*vj), &vm)
                        } else {
                            let sc = j00.to_f64() * (r * l).powi(d + 2);
                            (mp(*vj) - vm).abs().to_f64() / sc
                        };
                        prop_assert!(e <= 2e-13, "{name} at 2^{j}: f64 {vj:e} (error {e:e})");
                    } else {
                        prop_assert!((vj - expect).abs() <= 2.0 * f64::from_bits(1), "{name}");
                    }
                }
                Err(HError::OutOfRange { .. }) => {
                    prop_assert!(beyond || near_edge, "{name} at 2^{j}: OutOfRange but 2^{log2:.1} is in range");
                }
                Err(e) => prop_assert!(false, "{name} at 2^{j}: unexpected error {e:?}"),
            }
        }
    }
}

/// The catalogue's points (docs/conventions.md §3's standard triangle a = 2, b = 1 seen from above the
/// centroid at z = 1) at 2^±1000: H_{0,0,4} ~ λ^{−2} overflows at λ = 2^-1000 and underflows at
/// 2^1000; H_{1,1,4} (degree 0) is the same number at every scale. Reference: 256-bit closed
/// form at scale 1 (the identity carries it to any λ).
#[test]
fn beyond_range_is_a_typed_error_not_inf_or_zero() {
    let pt = |l: f64| Query::new(2.0 * l, l, 4.0 / 3.0 * l, l / 3.0, l);
    let h11_ref = {
        let _g = Precision::set(256);
        let q = Query::new(
            mp(2.0),
            mp(1.0),
            mp(4.0) / mp(3.0),
            mp(1.0) / mp(3.0),
            mp(1.0),
        );
        kernels::h(1, 1, 4, &q, Form::Stable).unwrap().to_f64()
    };
    for j in [-1000, -700, 700, 1000] {
        let l = radcol::kernels::scale::ldexp(1.0, j);
        let q = pt(l);
        match kernels::h(0, 0, 4, &q, Form::Stable) {
            Err(HError::OutOfRange { log2 }) => {
                assert!((log2 + 2.0 * j as f64).abs() < 3.0, "log2 {log2} at 2^{j}");
                let msg = HError::OutOfRange { log2 }.to_string();
                assert!(msg.contains("beyond the range of f64"), "{msg}");
            }
            other => panic!("H00 at 2^{j}: {other:?}"),
        }
        // degree 0: in range at any scale, and equal to the scale-1 value
        let v = kernels::h(1, 1, 4, &q, Form::Stable).unwrap();
        assert!(
            rel_err(&v, &h11_ref) < 1e-15,
            "H11 at 2^{j}: {v} vs {h11_ref}"
        );
        // about_p carries J00 (~λ^{-2}, positive): the whole call is OutOfRange
        assert!(matches!(
            kernels::about_p(&q),
            Err(HError::OutOfRange { .. })
        ));
        // p = 2, degree 2 (H_{2,0,2} ~ λ²): beyond range the other way
        let h202 = kernels::h(2, 0, 2, &q, Form::Stable);
        if j.abs() >= 700 {
            assert!(matches!(h202, Err(HError::OutOfRange { .. })), "{h202:?}");
        }
    }
    // MPFR at 64 bits takes the f64 routes (scaled alike) but has the range: no error, and
    // the value of the 256-bit closed form. P over an edge at z = 1e-9 of a 1e-150 triangle:
    // H00 ≈ 1.6e318
    let q = |v: f64| mp(v);
    let edge = |prec: u32| {
        let _g = Precision::set(prec);
        let qq = Query::new(q(2e-150), q(1e-150), q(1e-150), q(0.0), q(1e-159));
        kernels::h(0, 0, 4, &qq, Form::Stable).unwrap()
    };
    let (v64, v256) = (edge(64), edge(256));
    assert!(
        rel_err(&v64, &v256) < 1e-18,
        "64 bits {v64} vs 256 bits {v256}"
    );
    let e = kernels::h(
        0,
        0,
        4,
        &Query::new(2e-150, 1e-150, 1e-150, 0.0, 1e-159),
        Form::Stable,
    );
    assert!(matches!(e, Err(HError::OutOfRange { .. })), "f64: {e:?}");
    // just inside the range: H00 ~ λ^{-2}·0.68, λ = 2^-511 → 2^1022·0.68 (finite)
    let v = kernels::h(0, 0, 4, &pt(2f64.powi(-511)), Form::Stable).unwrap();
    let v1 = kernels::h(0, 0, 4, &pt(1.0), Form::Stable).unwrap();
    assert_eq!(v, v1 * 2f64.powi(1022));
    // an in-plane point beside Δ at z = 0 with a subnormal triangle (2^-1064): degree-0
    // kernels (H_{1,1,4} closed form, H_{2,0,4} recursion) are the scale-1 numbers exactly,
    // and degree −1 at 2^-1000 is 2^1000 times the scale-1 number
    let tiny = f64::from_bits(1) * 1024.0;
    let one = Query::new(2.0, 1.0, 3.0, 0.0, 0.0);
    for (m, n, l, d) in [
        (1, 1, tiny, 0),
        (2, 0, tiny, 0),
        (1, 0, 2f64.powi(-1000), -1),
    ] {
        let q = Query::new(2.0 * l, l, 3.0 * l, 0.0, 0.0);
        let v = kernels::h(m, n, 4, &q, Form::Stable).unwrap();
        let v1 = kernels::h(m, n, 4, &one, Form::Stable).unwrap();
        let e = if l == tiny { 0 } else { 1000 * -d };
        assert_eq!(v, radcol::kernels::scale::ldexp(v1, e), "H{m}{n} at {l:e}");
    }
}

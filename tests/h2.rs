//! H_{m,n,2} (m + n ≤ 2): the closed forms of `kernels::h2` against quadrature of the area
//! integral (`verify::hquad`, the inner η integral analytic, adaptive Gauss–Legendre in ξ)
//! at 256 bits; f64 against 256 bits; z → 0 behaviour; typed errors.

use radcol::kernels::h2::{gauss_moments, moments2_closed};
use radcol::kernels::table::idx;
use radcol::kernels::{self, Form, HError, Query};
use radcol::kernels::{h002, moments2};
use radcol::precision::{Precision, Real, rel_err, ulp_err};
use radcol::verify::hquad::h2_semi_analytic;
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

const MN2: [(u32, u32); 6] = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];

/// Points of every kind around the triangles (a, b): inside, on edges and vertices (z > 0),
/// outside near and far, z from 0 (outside only) to large.
pub fn cases() -> Vec<(f64, f64, f64, f64, f64)> {
    let mut v = Vec::new();
    for (a, b) in [(2.0, 1.0), (1.0, 3.0), (1.0, 0.1)] {
        let pts = [
            (0.6 * a, 0.3 * b), // inside
            (0.5 * a, 0.0),     // bottom edge
            (a, 0.5 * b),       // vertical edge
            (0.5 * a, 0.5 * b), // hypotenuse
            (0.0, 0.0),         // vertices
            (a, 0.0),
            (a, b),
            (1.3 * a, 0.4 * b),  // outside, beside the vertical edge
            (-0.2 * a, 0.1 * b), // outside, near (0,0)
            (0.3 * a, 0.8 * b),  // outside, above the hypotenuse
            (0.5 * a, -0.3 * b), // below
            (-0.5 * a, 0.0),     // on the bottom edge's line, outside
            (3.0 * a, 2.0 * b),  // far-ish
        ];
        for (x, y) in pts {
            for z in [1e-9 * a, 1e-3 * a, 0.2 * a, 1.5 * a] {
                v.push((a, b, x, y, z));
            }
        }
    }
    v
}

#[test]
fn closed_form_matches_quadrature_at_256_bits() {
    let _g = Precision::set(256);
    let mut worst = 0.0f64;
    for (a, b, x, y, z) in cases() {
        let q = qmp(a, b, x, y, z);
        let got = moments2_closed(&q);
        for (m, n) in MN2 {
            let want = {
                let _w = Precision::set(300);
                let qw = qmp(a, b, x, y, z);
                let e = h2_semi_analytic(m, n, &qw, &mp(1e-66)).unwrap();
                assert!(
                    e.converged,
                    "quadrature did not converge at {:?}",
                    (a, b, x, y, z)
                );
                e.value
            };
            let want = want.to_current_precision();
            let err = rel_err(&got[idx(m, n)], &want);
            worst = worst.max(err);
            assert!(
                err < 1e-50,
                "H_{{{m},{n},2}} at {:?}: rel err {err:e} ({} vs {})",
                (a, b, x, y, z),
                got[idx(m, n)].to_decimal(),
                want.to_decimal()
            );
        }
    }
    eprintln!("worst relative error vs quadrature: {worst:e}");
}

#[test]
fn z_zero_outside_is_finite_and_matches_quadrature() {
    let _g = Precision::set(256);
    for (a, b) in [(2.0, 1.0), (1.0, 3.0)] {
        for (x, y) in [
            (1.3 * a, 0.4 * b),
            (-0.2 * a, 0.1 * b),
            (0.3 * a, 0.8 * b),
            (0.5 * a, -0.3 * b),
            (-0.5 * a, 0.0),
            (1.5 * a, 0.0),
            (a, 1.5 * b),
            (-0.5 * a, -0.5 * b),
        ] {
            let q = qmp(a, b, x, y, 0.0);
            let got = moments2_closed(&q);
            for (m, n) in MN2 {
                let want = {
                    let _w = Precision::set(300);
                    h2_semi_analytic(m, n, &qmp(a, b, x, y, 0.0), &mp(1e-66))
                        .unwrap()
                        .value
                }
                .to_current_precision();
                let err = rel_err(&got[idx(m, n)], &want);
                assert!(err < 1e-50, "H_{{{m},{n},2}} at z=0 {:?}: {err:e}", (x, y));
            }
            // continuity in z: the z = 0 value is the limit
            let near = moments2_closed(&qmp(a, b, x, y, 1e-30));
            assert!(rel_err(&near[0], &got[0]) < 1e-55);
        }
    }
}

#[test]
fn log_singularity_inside_is_minus_two_pi_ln_z() {
    // H_{0,0,2}(z) + 2π ln z (inside), + π ln z (edge), + θ ln z (vertex angle θ) stay bounded
    // and converge as z → 0: the differences between z = 1e-20 and 1e-40 are O(z²·ln z)
    let _g = Precision::set(256);
    let (a, b) = (2.0, 1.0);
    for ((x, y), omega) in [
        // Ω/π
        ((1.2, 0.3), 2.0),
        ((1.0, 0.0), 1.0),
        ((2.0, 0.0), 0.5),
    ] {
        let f = |z: &str| {
            let zz = <Float as Real>::parse_decimal(z).unwrap();
            let h = h002(&Query::new(mp(a), mp(b), mp(x), mp(y), zz.clone())).unwrap();
            h + mp(omega) * <Float as Real>::pi() * zz.ln()
        };
        let d = (f("1e-20") - f("1e-40")).abs();
        assert!(d < 1e-35, "{:?}: {}", (x, y), d.to_f64());
    }
}

fn sweep_p2(count: usize, seed: u64) -> (f64, f64, String) {
    let mut rng = SplitMix64::new(seed);
    let (mut worst, mut worst_ulp, mut at) = (0.0f64, 0.0f64, String::new());
    for _ in 0..count {
        let (a, b, x, y, z) = random_query(&mut rng);
        let q = Query::new(a, b, x, y, z);
        if q.validate().is_err() {
            continue; // z = 0 on the closed triangle (a hypotenuse point rounded inside)
        }
        let got = moments2(&q).unwrap();
        let _g = Precision::set(256);
        let want = moments2(&qmp(a, b, x, y, z)).unwrap();
        for (m, n) in MN2 {
            let k = idx(m, n);
            let e = rel_err(&mp(got[k]), &want[k]);
            worst_ulp = worst_ulp.max(ulp_err(got[k], &want[k]));
            if e > worst {
                worst = e;
                at = format!("H_{{{m},{n},2}} at (a,b,x,y,z) = {:?}", (a, b, x, y, z));
            }
        }
    }
    (worst, worst_ulp, at)
}

#[test]
fn f64_matches_256_bits_on_random_points() {
    let (worst, ulps, at) = sweep_p2(3000, 0x5eed_0002);
    eprintln!("p = 2: worst rel {worst:e} ({ulps:.0} ulps max) {at}");
    assert!(worst < 1e-13, "worst rel {worst:e} {at}");
}

/// The report's sweep (≥ 1e5 points); `cargo test --release --test h2 -- --ignored`.
#[test]
#[ignore]
fn f64_sweep_report() {
    let (worst, ulps, at) = sweep_p2(100_000, 0xfeed_0002);
    eprintln!("p = 2, 1e5 points: worst rel {worst:e} ({ulps:.0} ulps max) {at}");
}

#[test]
fn gauss_route_agrees_with_the_closed_form_far_away() {
    let _g = Precision::set(256);
    for (x, y, z) in [(10.0, 3.0, 0.5), (-4.0, -4.0, 0.0), (1.0, 0.5, 8.0)] {
        let q = qmp(2.0, 1.0, x, y, z);
        let c = moments2_closed(&q);
        let g: Vec<f64> = gauss_moments(&Query::new(2.0, 1.0, x, y, z), 2, 2);
        for k in 0..6 {
            let e = rel_err(&mp(g[k]), &c[k]);
            assert!(e < 1e-14, "{:?} k={k}: {e:e}", (x, y, z));
        }
    }
}

#[test]
fn typed_errors() {
    let h = |m, n, x: f64, y: f64, z: f64| {
        kernels::h(m, n, 2, &Query::new(2.0, 1.0, x, y, z), Form::Stable)
    };
    assert_eq!(
        h(2, 1, 0.5, 0.2, 0.1).unwrap_err(),
        HError::Unsupported { m: 2, n: 1, p: 2 }
    );
    assert_eq!(
        h(0, 3, 0.5, 0.2, 0.1).unwrap_err(),
        HError::Unsupported { m: 0, n: 3, p: 2 }
    );
    for (x, y) in [(1.0, 0.2), (1.0, 0.0), (0.0, 0.0), (2.0, 1.0), (2.0, 0.5)] {
        assert_eq!(h(0, 0, x, y, 0.0).unwrap_err(), HError::Singular { x, y });
        assert!(matches!(h(1, 1, x, y, 0.0), Err(HError::Singular { .. })));
    }
    assert!(matches!(
        h(0, 0, 0.5, 0.2, -0.1),
        Err(HError::NegativeZ { .. })
    ));
    assert!(matches!(
        h(0, 0, f64::INFINITY, 0.2, 0.1),
        Err(HError::NonFinite { name: "x" })
    ));
    assert!(matches!(
        kernels::h(0, 0, 2, &Query::new(-1.0, 1.0, 0.5, 0.2, 0.1), Form::Stable),
        Err(HError::BadTriangle { .. })
    ));
    assert!(h(0, 0, 3.0, 0.2, 0.0).unwrap().is_finite());
    assert!(h(0, 2, -1.0, -1.0, 0.0).unwrap() > 0.0);
}

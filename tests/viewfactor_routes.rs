//! The f64 routes of `radcol::viewfactor::view_factors` (the contour sum, Lambert's formula
//! over one polygon, the MPFR fallback) on many random pairs, against independent values:
//!
//! - the closed form for every edge pair at 300 bits (`view_factors_at`, MPFR). This is the
//!   contour form of the view factor, but another formula for it than the f64 contour route's
//!   (Gauss along one polygon's edges with the inner edge integral in closed form), and
//!   independent of the Lambert route, which integrates the point-to-polygon view factor over
//!   one polygon's area; each f64 route's own error estimate is checked against it too;
//! - radcol's collocation integral (the paper's eq. (84), an independent analytic route)
//!   integrated over the emitter by a Gauss product rule: π A_A F_AB = ∫_A I(p, n_A, B) dA_p.

use radcol::collocation::{self, Triangle};
use radcol::precision::{Precision, Real};
use radcol::quadrature::gauss::gauss_legendre;
use radcol::verify::rng::{SplitMix64, place_facing};
use radcol::viewfactor::{Route, edges, view_factors, view_factors_at};
use std::f64::consts::PI;

type Poly = Vec<[f64; 3]>;

/// A random pair: A (3 or 4 vertices) in z = 0 inscribed in the unit circle, B (3 or 4)
/// scaled 0.2–3, turned to a random orientation and moved off by (±1, ±1, d), d log-uniform
/// in `dist`, both wholly in front of each other.
fn random_pair(rng: &mut SplitMix64, dist: (f64, f64)) -> (Poly, Poly) {
    loop {
        let ka = 3 + rng.below(2);
        let kb = 3 + rng.below(2);
        let a: Poly = rng
            .convex_polygon(ka)
            .iter()
            .map(|p| [p[0], p[1], 0.0])
            .collect();
        let Some(frame) = rng.plane_frame() else {
            continue;
        };
        let s = rng.log_range(0.2, 3.0);
        let off = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.log_range(dist.0, dist.1),
        ];
        if let Some(b) = place_facing(&a, &rng.convex_polygon(kb), frame, s, off) {
            return (a, b);
        }
    }
}

fn at_300_bits(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let _g = Precision::set(300);
    let (x, _, _) = view_factors_at::<rug::Float>(a, b).unwrap();
    x.to_f64()
}

#[test]
fn every_route_agrees_with_300_bits_and_stays_within_its_estimate() {
    let mut rng = SplitMix64::new(0x5eed_0f0e);
    let mut count = [0usize; 3];
    let mut worst = [0.0f64; 3];
    // the largest measured error as a fraction of the route's own estimate
    let mut worst_ratio = [0.0f64; 3];
    let n = 400;
    for _ in 0..n {
        let (a, b) = random_pair(&mut rng, (0.05, 20.0));
        let f = view_factors(&a, &b).unwrap();
        let x = at_300_bits(&a, &b);
        let e = (f.exchange - x).abs() / x.abs();
        let r = match f.route {
            Route::Contour => 0,
            Route::Far => 1,
            Route::Mpfr => 2,
        };
        count[r] += 1;
        worst[r] = worst[r].max(e);
        assert!(
            e < 1e-13,
            "{a:?} {b:?}: {:e} vs {x:e} ({:?})",
            f.exchange,
            f.route
        );
        if r < 2 {
            assert!(
                e <= f.estimate,
                "{a:?} {b:?}: error {e:e} above the {:?} route's estimate {:e}",
                f.route,
                f.estimate
            );
            worst_ratio[r] = worst_ratio[r].max(e / f.estimate);
        }
    }
    eprintln!(
        "{n} random pairs: contour {} (worst {:.1e}, ≤ {:.3} of its estimate), far {} (worst {:.1e}, ≤ {:.3}), MPFR {} (worst {:.1e})",
        count[0], worst[0], worst_ratio[0], count[1], worst[1], worst_ratio[1], count[2], worst[2]
    );
    // each f64 route ran often enough for the comparison to mean something, and saw rounding
    assert!(count[0] >= 40 && count[1] >= 40, "{count:?}");
    assert!(worst[0] > 0.0 && worst[1] > 0.0, "no rounding seen");
}

/// π A_A F_AB = ∫_A I(p, n_A, B) dA_p by a collapsed Gauss product rule of order n on the
/// fan of A, B fanned into triangles (I: radcol's collocation integral).
fn by_collocation(a: &[[f64; 3]], b: &[[f64; 3]], n: usize) -> f64 {
    let tris: Vec<Triangle<f64>> = (1..b.len() - 1)
        .map(|k| Triangle::from_vertices([b[0], b[k], b[k + 1]]).unwrap())
        .collect();
    let g: Vec<(f64, f64)> = gauss_legendre::<f64>(n)
        .iter()
        .map(|(x, w)| (0.5 * (1.0 + x), 0.5 * w))
        .collect();
    let sub = |p: &[f64; 3], q: &[f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
    let cross = |u: &[f64; 3], v: &[f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let (e1, e2) = (sub(&a[1], &a[0]), sub(&a[2], &a[1]));
    let c = cross(&e1, &e2);
    let cn = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    let na = [c[0] / cn, c[1] / cn, c[2] / cn];
    let mut s = 0.0;
    for k in 1..a.len() - 1 {
        let (e1, e2) = (sub(&a[k], &a[0]), sub(&a[k + 1], &a[k]));
        let c = cross(&e1, &e2);
        let jac = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        for (u, wu) in &g {
            for (t, wt) in &g {
                let p: [f64; 3] = std::array::from_fn(|i| a[0][i] + u * e1[i] + u * t * e2[i]);
                let i: f64 = tris
                    .iter()
                    .map(|tr| collocation::integral(&p, &na, tr).unwrap())
                    .sum();
                s += wu * wt * u * jac * i;
            }
        }
    }
    s / PI
}

#[test]
fn every_route_agrees_with_the_collocation_integral_over_the_emitter() {
    let mut rng = SplitMix64::new(0xc011_0ca7);
    let mut seen = [false; 3];
    let mut worst: f64 = 0.0;
    for _ in 0..24 {
        // far enough apart that an order-40 rule over A converges (B at least ~0.7 away)
        let (a, b) = random_pair(&mut rng, (1.5, 6.0));
        let f = view_factors(&a, &b).unwrap();
        let q = by_collocation(&a, &b, 40);
        let e = (f.exchange - q).abs() / q.abs();
        worst = worst.max(e);
        seen[f.route as usize] = true;
        assert!(
            e < 1e-12,
            "{a:?} {b:?}: {:e} vs {q:e} ({:?})",
            f.exchange,
            f.route
        );
    }
    eprintln!("collocation over the emitter: worst {worst:.1e}, routes seen {seen:?}");
    assert!(seen[0] && seen[1], "{seen:?}");
}

/// The edge-pair closed form in f64 against itself at 300 bits (another precision of the same
/// formula: this checks the f64 rounding and its error scale, not the formula, which
/// `tests/viewfactor.rs` checks against a product rule): the error stays below ε·scale on
/// random edge pairs, half of them within 1e-8–1 rad of parallel, 1e-3–5 apart, and a value
/// that is not finite carries an infinite scale.
#[test]
fn edge_pair_error_stays_within_its_scale() {
    let mut rng = SplitMix64::new(0xed_9e);
    let lift = |p: &[f64; 3]| p.map(rug::Float::from_f64);
    let mut worst: f64 = 0.0;
    for k in 0..6000 {
        let a0 = rng.v3(1.0);
        let da = rng.dir();
        let la = rng.log_range(0.1, 3.0);
        let a1: [f64; 3] = std::array::from_fn(|i| a0[i] + la * da[i]);
        let mut db = rng.dir();
        if k % 2 == 0 {
            let t = rng.log_range(1e-8, 1.0);
            let q = rng.dir();
            let v: [f64; 3] = std::array::from_fn(|i| da[i] + t * q[i]);
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            db = v.map(|x| x / n);
        }
        let off = rng.dir();
        let dist = rng.log_range(1e-3, 5.0);
        let along = rng.range(-1.0, 1.0);
        let b0: [f64; 3] = std::array::from_fn(|i| a0[i] + dist * off[i] + along * da[i]);
        let lb = rng.log_range(0.1, 3.0);
        let b1: [f64; 3] = std::array::from_fn(|i| b0[i] + lb * db[i]);
        let e = edges::edge_pair(&a0, &a1, &b0, &b1);
        let _g = Precision::set(300);
        let exact = edges::edge_pair(&lift(&a0), &lift(&a1), &lift(&b0), &lift(&b1))
            .value
            .to_f64();
        if !e.value.is_finite() {
            assert_eq!(e.scale, f64::INFINITY, "{a0:?} {a1:?} {b0:?} {b1:?}");
            continue;
        }
        let r = (e.value - exact).abs() / (f64::EPSILON * e.scale);
        worst = worst.max(r);
        assert!(
            r <= 1.0,
            "{a0:?} {a1:?} {b0:?} {b1:?}: {:e} vs {exact:e}, {r} of the scale",
            e.value
        );
    }
    eprintln!("edge pairs: worst error {worst:.3} of ε·scale");
    assert!(worst > 0.0, "no rounding seen");
}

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
use radcol::verify::rng::{SplitMix64, facing_pair, facing_pair_with, place_facing};
use radcol::viewfactor::{Route, clip_front, edges, far, polygon, view_factors, view_factors_at};
use std::f64::consts::PI;

type Poly = Vec<[f64; 3]>;

/// A random pair: A (3 or 4 vertices) in z = 0 inscribed in the unit circle, B (3 or 4)
/// scaled 0.2–3, turned to a random orientation and moved off by (±1, ±1, d), d log-uniform
/// in `dist`, both wholly in front of each other.
fn random_pair(rng: &mut SplitMix64, dist: (f64, f64)) -> (Poly, Poly) {
    facing_pair_with(rng, |r| (3 + r.below(2), 3 + r.below(2)), (0.2, 3.0), dist)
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

/// The bench's distribution (`benches/viewfactor.rs`: triangles, B scaled 0.5–2, 0.5–5
/// apart), where the driver skips the contour sum on the geometry's prediction: every value
/// within 1e-13 of the closed form at 300 bits and within its route's estimate, and the
/// prediction sorts the pairs as the contour sum's own gate does (it skips most pairs the
/// gate fails and few it passes; a wrong skip costs time, not accuracy, so this checks that
/// the skip does what it is for).
#[test]
fn the_contour_skip_sorts_the_bench_pairs_and_every_route_stays_accurate() {
    use radcol::viewfactor::{F64_TOLERANCE, clip_front, contour, polygon};
    let mut rng = SplitMix64::new(0x0be4_c5e7);
    let n = 300;
    let (mut fails, mut skipped_fails, mut passes, mut skipped_passes) = (0, 0, 0, 0);
    let mut worst: f64 = 0.0;
    for _ in 0..n {
        let (a, b) = facing_pair(&mut rng, (3, 3), (0.5, 2.0), (0.5, 5.0));
        let f = view_factors(&a, &b).unwrap();
        let x = at_300_bits(&a, &b);
        let e = (f.exchange - x).abs() / x.abs();
        worst = worst.max(e);
        assert!(
            e < 1e-13,
            "{a:?} {b:?}: {:e} vs {x:e} ({:?})",
            f.exchange,
            f.route
        );
        if f.route != Route::Mpfr {
            assert!(e <= f.estimate, "{a:?} {b:?}: {e:e} above {:e}", f.estimate);
        }
        let (pa, pb) = (
            polygon::<f64>(&a, 'a').unwrap(),
            polygon::<f64>(&b, 'b').unwrap(),
        );
        let ca = clip_front(&pa.v, &pb.v[0], &pb.n);
        let cb = clip_front(&pb.v, &pa.v[0], &pa.n);
        let c = contour::contour_sum(&ca, &pa.n, &cb, &pb.n);
        let skip = contour::predicted_estimate(&ca, &pa.n, &cb, &pb.n)
            >= contour::SKIP_FACTOR * F64_TOLERANCE;
        if f64::EPSILON * c.scale <= F64_TOLERANCE * c.value.abs() {
            passes += 1;
            skipped_passes += skip as usize;
        } else {
            fails += 1;
            skipped_fails += skip as usize;
            // a pair the contour sum fails is never answered by it
            assert_ne!(f.route, Route::Contour, "{a:?} {b:?}");
        }
    }
    eprintln!(
        "{n} bench-like pairs: worst {worst:.1e}; the gate fails {fails}, the prediction skips {skipped_fails} of them and {skipped_passes} of the {passes} it passes"
    );
    assert!(passes >= 30 && fails >= 30, "{passes} {fails}");
    assert!(2 * skipped_fails >= fails, "{skipped_fails} of {fails}");
    assert!(
        20 * skipped_passes <= passes,
        "{skipped_passes} of {passes}"
    );
}

/// A pair where A (3 or 4 vertices in z = 0, unit circle) is seen from B nearly edge-on: B
/// (3 or 4, scaled 0.2–3) centred at (±1, ±1, d), d log-uniform in 1–10, its normal at
/// cos θ log-uniform in 0.02–0.5 to the direction of A's centroid, both wholly in front.
fn grazing_pair(rng: &mut SplitMix64) -> (Poly, Poly) {
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    };
    let dot = |u: &[f64; 3], v: &[f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    loop {
        let ka = 3 + rng.below(2);
        let kb = 3 + rng.below(2);
        let a: Poly = rng
            .convex_polygon(ka)
            .iter()
            .map(|p| [p[0], p[1], 0.0])
            .collect();
        let c = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.log_range(1.0, 10.0),
        ];
        let ca: [f64; 3] = std::array::from_fn(|i| a.iter().map(|p| p[i]).sum::<f64>() / ka as f64);
        let w = unit(std::array::from_fn(|i| ca[i] - c[i]));
        let q = rng.dir();
        let t = std::array::from_fn(|i| q[i] - dot(&q, &w) * w[i]);
        if dot(&t, &t) < 0.01 {
            continue;
        }
        let t = unit(t);
        let cos = rng.log_range(0.02, 0.5);
        let sin = (1.0 - cos * cos).sqrt();
        let n: [f64; 3] = std::array::from_fn(|i| cos * w[i] + sin * t[i]);
        let u = unit(std::array::from_fn(|i| w[i] - dot(&w, &n) * n[i]));
        let v = [
            n[1] * u[2] - n[2] * u[1],
            n[2] * u[0] - n[0] * u[2],
            n[0] * u[1] - n[1] * u[0],
        ];
        let s = rng.log_range(0.2, 3.0);
        if let Some(b) = place_facing(&a, &rng.convex_polygon(kb), (u, v), s, c) {
            return (a, b);
        }
    }
}

/// The far route's edge-on kernel (`far::exchange_edge_on`, the attempt after the plain
/// kernel) on pairs seen nearly edge-on, on both sides of `far::plans`, against 300 bits: its
/// error stays within its estimate wherever it is computed, and it is what keeps pairs off
/// MPFR that the plain kernel's estimate sends there.
#[test]
fn edge_on_kernel_stays_within_its_estimate() {
    let mut rng = SplitMix64::new(0x9a_21_e0);
    let (mut tried, mut rescued, mut mpfr) = (0, 0, 0);
    let mut worst_ratio: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for _ in 0..240 {
        let (a, b) = grazing_pair(&mut rng);
        let x = at_300_bits(&a, &b);
        let pa = polygon::<f64>(&a, 'a').unwrap();
        let pb = polygon::<f64>(&b, 'b').unwrap();
        let ca = clip_front(&pa.v, &pb.v[0], &pb.n);
        let cb = clip_front(&pb.v, &pa.v[0], &pa.n);
        let mut plain_ok = false;
        let mut edge_on_ok = false;
        for p in far::plans(&ca, &pa.n, &cb, &pb.n).into_iter().flatten() {
            let (xp, ep) = far::exchange(&ca, &cb, &p);
            plain_ok |= ep <= 1e-13 * xp.abs();
            // the f64 cosine factor's kernel: its estimate covers its error here too
            let (xq, eq, _) = far::exchange_fast(&ca, &cb, &p);
            assert!(
                (xq - x).abs() <= eq,
                "{a:?} {b:?} {p:?}: fast kernel error {:e} above its estimate {:e}",
                (xq - x).abs() / x.abs(),
                eq / x.abs()
            );
            let (xe, ee) = far::exchange_edge_on(&ca, &cb, &p);
            let e = (xe - x).abs();
            tried += 1;
            assert!(
                e <= ee,
                "{a:?} {b:?} {p:?}: edge-on error {:e} above its estimate {:e}",
                e / x.abs(),
                ee / x.abs()
            );
            worst_ratio = worst_ratio.max(e / ee);
            edge_on_ok |= ee <= 1e-13 * xe.abs();
        }
        rescued += usize::from(edge_on_ok && !plain_ok);
        let f = view_factors(&a, &b).unwrap();
        let e = (f.exchange - x).abs() / x.abs();
        worst = worst.max(e);
        assert!(e < 1e-13, "{a:?} {b:?}: {e:e} ({:?})", f.route);
        if f.route == Route::Mpfr {
            mpfr += 1;
        } else {
            assert!(e <= f.estimate, "{a:?} {b:?}: {e:e} above {:e}", f.estimate);
        }
    }
    eprintln!(
        "grazing pairs: {tried} edge-on evaluations, error ≤ {worst_ratio:.3} of the estimate; {rescued} pairs passed by the edge-on kernel only; {mpfr} of 240 took MPFR; worst {worst:.1e}"
    );
    assert!(
        rescued >= 5,
        "the family no longer reaches the edge-on kernel"
    );
    assert!(worst_ratio > 0.0, "no rounding seen");
}

/// The far route's rules split into pieces near the other polygon (`far::plans`: a fan
/// triangle closer than a quarter of its diameter is split into four while that saves points),
/// on close pairs (0.02–0.4 apart), both kernels, against 300 bits: the error (rounding and the
/// pieces' truncation) stays within the estimate, which counts only rounding.
#[test]
fn split_rules_stay_within_their_estimate() {
    let mut rng = SplitMix64::new(0x5b_11_7e);
    let (mut split, mut used) = (0, 0);
    let mut worst_ratio: f64 = 0.0;
    for _ in 0..120 {
        let (a, b) = random_pair(&mut rng, (0.02, 0.4));
        let pa = polygon::<f64>(&a, 'a').unwrap();
        let pb = polygon::<f64>(&b, 'b').unwrap();
        let ca = clip_front(&pa.v, &pb.v[0], &pb.n);
        let cb = clip_front(&pb.v, &pa.v[0], &pa.n);
        let plans: Vec<_> = far::plans(&ca, &pa.n, &cb, &pb.n)
            .into_iter()
            .flatten()
            .filter(|p| p.pieces.len() > (if p.over_a { ca.len() } else { cb.len() }) - 2)
            .collect();
        if plans.is_empty() {
            continue;
        }
        let x = at_300_bits(&a, &b);
        for p in &plans {
            split += 1;
            let (xq, eq, _) = far::exchange_fast(&ca, &cb, p);
            for (xf, ef) in [
                far::exchange(&ca, &cb, p),
                (xq, eq),
                far::exchange_edge_on(&ca, &cb, p),
            ] {
                let e = (xf - x).abs();
                assert!(
                    e <= ef,
                    "{a:?} {b:?} {} pieces: error {:e} above the estimate {:e}",
                    p.pieces.len(),
                    e / x.abs(),
                    ef / x.abs()
                );
                worst_ratio = worst_ratio.max(e / ef);
                used += usize::from(ef <= 1e-13 * xf.abs());
            }
        }
    }
    eprintln!(
        "split rules: {split} plans, {used} results within the gate, error ≤ {worst_ratio:.3} of the estimate"
    );
    assert!(split >= 30 && used >= 30, "{split} {used}");
    assert!(worst_ratio > 0.0, "no rounding seen");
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

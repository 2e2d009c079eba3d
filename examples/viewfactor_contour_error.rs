//! The f64 contour sum of `radcol::viewfactor::contour` against the closed form at 300 bits
//! (`view_factors_at`, MPFR): its actual error, its estimate ε·scale, and the prediction of
//! that estimate from the geometry that the driver uses to skip the contour sum.
//!
//!     cargo run --release --example viewfactor_contour_error -- table
//!     cargo run --release --example viewfactor_contour_error -- stats N KIND SEED
//!     cargo run --release --example viewfactor_contour_error -- time
//!
//! `table`: the 64 random triangle pairs of `benches/viewfactor.rs`, one line each (route,
//! distance over size, cosines at the centroids, area over diameter², value, error,
//! estimate, their ratio, the prediction). `stats`: N random pairs (KIND 0: the bench's
//! distribution; 1: that of `tests/viewfactor_routes.rs`), quantiles of error / (ε·scale),
//! how many pairs the gate passes (and would pass with terms 4–16 bits more accurate), how
//! many have an error ≤ 1e-13, and how the prediction sorts them. `time`: on the bench's pairs that stay in f64, the f64 part of the driver as
//! it was (contour sum first, then the far route) against the driver with the prediction
//! (far route first where it predicts a failure), both built here from the public pieces and
//! alternated in one process, and `view_factors` itself.

use radcol::precision::Precision;
use radcol::verify::rng::{SplitMix64, facing_pair, facing_pair_with};
use radcol::viewfactor::{
    F64_TOLERANCE, Route, clip_front, contour, far, polygon, view_factors, view_factors_at,
};
use std::hint::black_box;
use std::time::Instant;

type Poly = Vec<[f64; 3]>;

/// (error, estimate, prediction, root-sum-square estimate), all relative to the value.
type Row = (f64, f64, f64, f64);

/// One random pair: KIND 0 as the bench's set, 1 as the routes test's.
fn pair(rng: &mut SplitMix64, kind: u32) -> (Poly, Poly) {
    if kind == 0 {
        facing_pair(rng, (3, 3), (0.5, 2.0), (0.5, 5.0))
    } else {
        facing_pair_with(
            rng,
            |r| (3 + r.below(2), 3 + r.below(2)),
            (0.2, 3.0),
            (0.05, 20.0),
        )
    }
}

/// (relative error, relative estimate ε·scale/|x|, prediction, ε·(Σ s_k²)^½/|x|) of the
/// contour sum, or None when nothing is in front.
fn measure(a: &[[f64; 3]], b: &[[f64; 3]]) -> Option<Row> {
    let pa = polygon::<f64>(a, 'a').ok()?;
    let pb = polygon::<f64>(b, 'b').ok()?;
    let ca = clip_front(&pa.v, &pb.v[0], &pb.n);
    let cb = clip_front(&pb.v, &pa.v[0], &pa.n);
    if ca.is_empty() || cb.is_empty() {
        return None;
    }
    let c = contour::contour_sum(&ca, &pa.n, &cb, &pb.n);
    let exact = {
        let _g = Precision::set(300);
        view_factors_at::<rug::Float>(a, b).ok()?.0.to_f64()
    } * 4.0
        * std::f64::consts::PI;
    if exact == 0.0 {
        return None;
    }
    let pred = contour::predicted_estimate(&ca, &pa.n, &cb, &pb.n);
    Some((
        ((c.value - exact) / exact).abs(),
        f64::EPSILON * c.scale / exact.abs(),
        pred,
        f64::EPSILON * c.sum_sq.sqrt() / exact.abs(),
    ))
}

fn diam(p: &[[f64; 3]]) -> f64 {
    let mut d: f64 = 0.0;
    for a in p {
        for b in p {
            d = d.max((0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt());
        }
    }
    d
}

fn centroid(p: &[[f64; 3]]) -> [f64; 3] {
    std::array::from_fn(|c| p.iter().map(|q| q[c]).sum::<f64>() / p.len() as f64)
}

fn table() {
    let mut rng = SplitMix64::new(0x07e5_75e7);
    println!(
        "pair route D/L cosA cosB areaA/diamA² areaB/diamB² A_A·F_AB error(route) | contour: error estimate ratio predicted"
    );
    let mut worst: f64 = 0.0;
    let mut k = 0;
    while k < 64 {
        // the bench's generator: kind 0 draws the same numbers
        let (a, b) = pair(&mut rng, 0);
        let f = view_factors(&a, &b).expect("valid pair");
        let (pa, pb) = (
            polygon::<f64>(&a, 'a').unwrap(),
            polygon::<f64>(&b, 'b').unwrap(),
        );
        let (c1, c2) = (centroid(&a), centroid(&b));
        let d: [f64; 3] = std::array::from_fn(|i| c2[i] - c1[i]);
        let dn = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let cos_a = (0..3).map(|i| pa.n[i] * d[i]).sum::<f64>() / dn;
        let cos_b = -(0..3).map(|i| pb.n[i] * d[i]).sum::<f64>() / dn;
        let Some((err, est, pred, _)) = measure(&a, &b) else {
            k += 1;
            continue;
        };
        let exact = {
            let _g = Precision::set(300);
            view_factors_at::<rug::Float>(&a, &b).unwrap().0.to_f64()
        };
        let err_route = ((f.exchange - exact) / exact).abs();
        worst = worst.max(err_route);
        println!(
            "{k:2} {:7} {:.2} {cos_a:.3} {cos_b:.3} {:.1e} {:.1e} {:.3e} {err_route:.1e} | {err:.1e} {est:.1e} {:.3} {pred:.1e}",
            format!("{:?}", f.route),
            dn / diam(&a).max(diam(&b)),
            pa.area / diam(&a).powi(2),
            pb.area / diam(&b).powi(2),
            f.exchange,
            err / est,
        );
        k += 1;
    }
    println!("worst relative error of view_factors against 300 bits: {worst:.1e}");
}

/// The f64 part of the driver: the contour sum first, then the far route (`predict`: the far
/// route first where the prediction says the contour sum fails).
fn drive(a: &[[f64; 3]], b: &[[f64; 3]], predict: bool) -> f64 {
    let pa = polygon::<f64>(a, 'a').unwrap();
    let pb = polygon::<f64>(b, 'b').unwrap();
    let ca = clip_front(&pa.v, &pb.v[0], &pb.n);
    let cb = clip_front(&pb.v, &pa.v[0], &pa.n);
    let far_route = || far::route(&ca, &pa.n, &cb, &pb.n).map(|r| r.0);
    if predict
        && contour::predicted_estimate(&ca, &pa.n, &cb, &pb.n)
            >= contour::SKIP_FACTOR * F64_TOLERANCE
        && let Some(x) = far_route()
    {
        return x;
    }
    let (v, s) = contour::exchange4pi(&ca, &pa.n, &cb, &pb.n);
    if f64::EPSILON * s <= F64_TOLERANCE * v.abs() {
        return v;
    }
    far_route().unwrap_or(0.0)
}

/// Best of 7 runs of `n` calls, µs per call.
fn best_us(n: usize, mut f: impl FnMut() -> f64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let t = Instant::now();
        let mut s = 0.0;
        for _ in 0..n {
            s += f();
        }
        black_box(s);
        best = best.min(t.elapsed().as_secs_f64() / n as f64 * 1e6);
    }
    best
}

fn time() {
    let mut rng = SplitMix64::new(0x07e5_75e7);
    let set: Vec<(Poly, Poly)> = (0..64).map(|_| pair(&mut rng, 0)).collect();
    let f64_set: Vec<_> = set
        .iter()
        .filter(|(a, b)| view_factors(a, b).unwrap().route != Route::Mpfr)
        .collect();
    let k = f64_set.len() as f64;
    for _ in 0..3 {
        let run = |predict: bool| {
            best_us(100, || {
                f64_set
                    .iter()
                    .map(|(a, b)| drive(black_box(a), black_box(b), predict))
                    .sum()
            }) / k
        };
        let (old, new) = (run(false), run(true));
        let vf = best_us(100, || {
            f64_set
                .iter()
                .map(|(a, b)| view_factors(black_box(a), black_box(b)).unwrap().exchange)
                .sum()
        }) / k;
        println!(
            "{} pairs in f64: contour sum first {old:.2} µs per pair, prediction first {new:.2} µs ({:.2}×); view_factors {vf:.2} µs",
            f64_set.len(),
            old / new
        );
    }
}

fn stats(n: usize, kind: u32, seed: u64) {
    let mut rng = SplitMix64::new(seed);
    let rows: Vec<Row> = (0..n)
        .filter_map(|_| {
            let (a, b) = pair(&mut rng, kind);
            measure(&a, &b)
        })
        .collect();
    let m = rows.len();
    let quantiles = |name: &str, f: &dyn Fn(&Row) -> f64| {
        let mut v: Vec<f64> = rows.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        println!(
            "{m} pairs: {name} median {:.3} p90 {:.3} p99 {:.3} max {:.3}",
            v[m / 2],
            v[m * 9 / 10],
            v[m * 99 / 100],
            v[m - 1]
        );
    };
    quantiles("error/(ε·scale)", &|r| r.0 / r.1);
    quantiles("error/(ε·(Σs²)^½)", &|r| r.0 / r.3);
    let pass = rows.iter().filter(|r| r.1 <= F64_TOLERANCE).count();
    let good = rows.iter().filter(|r| r.0 <= F64_TOLERANCE).count();
    println!("the gate (ε·scale ≤ 1e-13·|x|) passes {pass}; the error is ≤ 1e-13 on {good}");
    // a kernel whose every term is k bits more accurate (the same scale, ε·2^-k)
    for k in [4, 8, 12, 16] {
        let p = rows
            .iter()
            .filter(|r| r.1 * 0.5f64.powi(k) <= F64_TOLERANCE)
            .count();
        println!("  with terms {k} bits more accurate the gate would pass {p}");
    }
    let skip = |r: &&Row| r.2 >= contour::SKIP_FACTOR * F64_TOLERANCE;
    let skipped = rows.iter().filter(skip).count();
    let lost = rows
        .iter()
        .filter(skip)
        .filter(|r| r.1 <= F64_TOLERANCE)
        .count();
    println!(
        "the prediction skips {skipped} (of the {} the gate fails); {lost} of them the gate would have passed",
        m - pass
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: u64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    match args.first().map(String::as_str) {
        Some("stats") => stats(num(1, 2000) as usize, num(2, 0) as u32, num(3, 1)),
        Some("time") => time(),
        _ => table(),
    }
}

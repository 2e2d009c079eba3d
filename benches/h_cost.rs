//! Cost per value of every H kernel radcol has — H_{m,n,4} for m + n ≤ 4 and H_{m,n,2} for
//! m + n ≤ 2, one `kernels::h` call each, f64 — over random queries from the sweep's regions
//! (`verify::sweep::sample`, seed 0xc057 + region) and a needle region (a = 10^4…10^14,
//! b = 1…100, P within a few units of the small-angle tip, z = 1e-6…1), the inputs where the
//! routes differ most in cost.
//!
//! Before criterion's own measurement (the mean over all queries, per kernel) each query is
//! timed alone (the fastest of 5 runs) and the median and worst per value are printed, with
//! the number of queries that took an MPFR fallback (`kernels::mpfr_fallbacks`).
//! `cargo bench --bench h_cost`; `H_COST_N` sets the queries per region (default 64).

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::kernels::{self, Form, Query};
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};
use std::hint::black_box;
use std::time::Instant;

fn kernels_list() -> Vec<(u32, u32, u32)> {
    let mut v = Vec::new();
    for d in 0..=4u32 {
        for n in 0..=d {
            v.push((d - n, n, 4));
        }
    }
    for d in 0..=2u32 {
        for n in 0..=d {
            v.push((d - n, n, 2));
        }
    }
    v
}

fn queries() -> Vec<Query<f64>> {
    let per: usize = std::env::var("H_COST_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(64);
    let mut out = Vec::new();
    for (ri, &region) in REGIONS.iter().enumerate() {
        let mut rng = SplitMix64::new(0xc057 + ri as u64);
        for _ in 0..per {
            let c = sample(region, &mut rng);
            out.push(Query::new(c.a, c.b, c.x, c.y, c.z));
        }
    }
    // needles seen from by the tip
    let mut rng = SplitMix64::new(0xc057 + 99);
    for _ in 0..per {
        let a = rng.log_range(1e4, 1e14);
        let b = rng.log_range(1.0, 100.0);
        let x = rng.range(-4.0, 4.0);
        let y = rng.range(-4.0, 4.0);
        let z = rng.log_range(1e-6, 1.0);
        out.push(Query::new(a, b, x, y, z));
    }
    out.retain(|q| q.validate().is_ok());
    out
}

fn per_value(c: &mut Criterion) {
    let qs = queries();
    let mut g = c.benchmark_group("h-cost");
    g.sample_size(10);
    eprintln!(
        "{} queries; per value: median, worst (fastest of 5 runs each), MPFR fallbacks",
        qs.len()
    );
    for (m, n, p) in kernels_list() {
        let mut times = Vec::with_capacity(qs.len());
        let mut fallbacks = 0;
        let mut worst_q = None;
        for q in &qs {
            let f0 = kernels::mpfr_fallbacks();
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let t = Instant::now();
                let _ = black_box(kernels::h(m, n, p, black_box(q), Form::Stable));
                best = best.min(t.elapsed().as_secs_f64());
            }
            if kernels::mpfr_fallbacks() > f0 {
                fallbacks += 1;
            }
            if times.iter().all(|&t| t < best) {
                worst_q = Some(q.clone());
            }
            times.push(best);
        }
        times.sort_by(f64::total_cmp);
        let med = times[times.len() / 2] * 1e6;
        let worst = times[times.len() - 1] * 1e6;
        let wq = worst_q.expect("queries");
        eprintln!(
            "H_{m}_{n}_{p}: median {med:.3} µs, worst {worst:.1} µs (a={:e} b={:e} x={:e} y={:e} z={:e}), MPFR fallbacks {fallbacks}",
            wq.a, wq.b, wq.x, wq.y, wq.z
        );
        g.bench_function(format!("H_{m}_{n}_{p}/all-queries"), |bch| {
            bch.iter(|| {
                for q in &qs {
                    let _ = black_box(kernels::h(m, n, p, black_box(q), Form::Stable));
                }
            })
        });
    }
    g.finish();
}

criterion_group!(benches, per_value);
criterion_main!(benches);

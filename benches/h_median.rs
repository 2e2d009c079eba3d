//! The median cost of one value of every H kernel (H_{m,n,4}, m + n ≤ 4; H_{m,n,2}, m + n ≤ 2)
//! through the public per-value entry point `kernels::h`, f64, over the random queries of
//! `benches/h_cost.rs` (the sweep's regions, `verify::sweep::sample` with seed 0xc057 + region,
//! and a needle region seen from by the small-angle tip).
//!
//! Each query is timed alone, the fastest of `H_MEDIAN_RUNS` runs (default 7); the median,
//! the quartiles and the share of queries under 1 µs are printed per kernel, and
//! criterion then measures the query at each kernel's median (its own estimate of that
//! query's cost, with outlier analysis). `H_COST_N` sets the queries per region (default 64).
//!
//! `H_MEDIAN_LOOP=m,n,p` instead loops over the queries of that one kernel for
//! `H_MEDIAN_SECS` seconds (default 10), over the queries that cost at most 1.5× its
//! median, and exits: a target for a sampling profiler
//! (`perf record -g target/release/deps/h_median-… --bench`).

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::kernels::{self, Form, Query};
use std::hint::black_box;
use std::time::Instant;

#[path = "common/h_queries.rs"]
mod h_queries;
use h_queries::{kernels_list, queries};

fn env<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn profile_loop(spec: &str, qs: &[Query<f64>]) {
    let k: Vec<u32> = spec.split(',').filter_map(|s| s.parse().ok()).collect();
    assert_eq!(k.len(), 3, "H_MEDIAN_LOOP=m,n,p");
    let secs: f64 = env("H_MEDIAN_SECS", 10.0);
    // only the queries that cost at most 1.5× the median: the routes the median is made of
    let mut cost: Vec<(f64, &Query<f64>)> = qs
        .iter()
        .map(|q| {
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let t = Instant::now();
                let _ = black_box(kernels::h(k[0], k[1], k[2], black_box(q), Form::Stable));
                best = best.min(t.elapsed().as_secs_f64());
            }
            (best, q)
        })
        .collect();
    cost.sort_by(|a, b| a.0.total_cmp(&b.0));
    let med = cost[cost.len() / 2].0;
    let qs: Vec<Query<f64>> = cost
        .iter()
        .filter(|c| c.0 <= 1.5 * med)
        .map(|c| c.1.clone())
        .collect();
    eprintln!("{} queries within 1.5× the median", qs.len());
    let t = Instant::now();
    let mut calls = 0u64;
    while t.elapsed().as_secs_f64() < secs {
        for q in &qs {
            let _ = black_box(kernels::h(k[0], k[1], k[2], black_box(q), Form::Stable));
        }
        calls += qs.len() as u64;
    }
    eprintln!(
        "H_{}_{}_{}: {calls} calls, mean {:.3} µs",
        k[0],
        k[1],
        k[2],
        t.elapsed().as_secs_f64() / calls as f64 * 1e6
    );
}

fn median(c: &mut Criterion) {
    let qs = queries();
    if let Ok(spec) = std::env::var("H_MEDIAN_LOOP") {
        profile_loop(&spec, &qs);
        std::process::exit(0);
    }
    let runs: usize = env("H_MEDIAN_RUNS", 7);
    eprintln!(
        "{} queries; per value (fastest of {runs} runs): median, quartiles, share ≤ 1 µs",
        qs.len()
    );
    let mut g = c.benchmark_group("h-median");
    g.sample_size(20);
    for (m, n, p) in kernels_list() {
        let mut times: Vec<(f64, usize)> = Vec::with_capacity(qs.len());
        for (i, q) in qs.iter().enumerate() {
            let mut best = f64::INFINITY;
            for _ in 0..runs {
                let t = Instant::now();
                let _ = black_box(kernels::h(m, n, p, black_box(q), Form::Stable));
                best = best.min(t.elapsed().as_secs_f64());
            }
            times.push((best, i));
        }
        times.sort_by(|a, b| a.0.total_cmp(&b.0));
        let at = |f: f64| times[((times.len() - 1) as f64 * f).round() as usize].0 * 1e6;
        let under = times.iter().filter(|t| t.0 <= 1e-6).count();
        eprintln!(
            "H_{m}_{n}_{p}: median {:.3} µs (quartiles {:.3}, {:.3}), ≤ 1 µs: {under}/{}",
            at(0.5),
            at(0.25),
            at(0.75),
            times.len()
        );
        let mq = &qs[times[times.len() / 2].1];
        g.bench_function(format!("H_{m}_{n}_{p}/median-query"), |bch| {
            bch.iter(|| black_box(kernels::h(m, n, p, black_box(mq), Form::Stable)))
        });
    }
    g.finish();
}

criterion_group!(benches, median);
criterion_main!(benches);

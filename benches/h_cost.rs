//! Cost per value of every H kernel radcol has — H_{m,n,4} for m + n ≤ 4 and H_{m,n,2} for
//! m + n ≤ 2, one `kernels::h` call each, f64 — over random queries from the sweep's regions
//! (`verify::sweep::sample`, seed 0xc057 + region) and a needle region (a = 10^4…10^14,
//! b = 1…100, P within a few units of the small-angle tip, z = 1e-6…1), the inputs where the
//! routes differ most in cost.
//!
//! Before criterion's own measurement (the mean over all queries, per kernel) each query is
//! timed alone (the fastest of 5 runs) and printed:
//! - per kernel: the median and worst time per value (with the worst query), the number of
//!   queries that took an MPFR fallback (`kernels::mpfr_fallbacks`), and the worst relative
//!   error of the f64 values against radcol's 256-bit closed forms (`kernels::h4_table` and
//!   `kernels::moments2` on MPFR numbers, a route that shares no arithmetic with the f64
//!   needle, polar and panel routes);
//! - per route, over all kernels: the count, median, p99 and worst time and the worst
//!   relative error. A value's route is read from the routes' call counters
//!   (`polar::calls`, `needle::calls`, `panels::calls`, `kernels::mpfr_fallbacks`) around its
//!   first evaluation; where one value tries several, it is filed under the last of
//!   closed, far (one panel), needle, polar-in, polar-out, panels, mpfr that it entered.
//!
//! `cargo bench --bench h_cost`; `H_COST_N` sets the queries per region (default 64),
//! `H_COST_CRITERION=0` skips criterion's measurement (the per-value tables only),
//! `H_COST_WORST=k` lists the k slowest values of each route. `H_COST_ONE="m,n,p,a,b,x,y,z"`
//! times that one value instead (a loop of ~2 s, for `perf record`) and then the polar split
//! (`polar::cost`, one value and table), the needle route and the panels alone at that query;
//! with `H_COST_ONE_CALLS=N` it makes exactly N calls and stops (for `valgrind
//! --tool=callgrind`, whose instruction counts do not depend on the machine's load).

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::kernels::table::idx;
use radcol::kernels::{self, Form, Query, needle, panels, polar};
use radcol::precision::{Precision, Real};
use rug::Float;
use std::hint::black_box;
use std::time::Instant;

#[path = "common/h_queries.rs"]
mod h_queries;
use h_queries::{kernels_list, queries};

/// The 256-bit reference of every kernel at `q`: (H_{m,n,4} for m + n ≤ 4, H_{m,n,2} for
/// m + n ≤ 2), in the order of `kernels::table::idx`.
fn reference(q: &Query<f64>) -> (Vec<f64>, Vec<f64>) {
    let _g = Precision::set(256);
    let f = |v: f64| <Float as Real>::from_f64(v);
    let qq = Query::new(f(q.a), f(q.b), f(q.x), f(q.y), f(q.z));
    let v4 = kernels::h4_table(&qq, 4).expect("a 256-bit value");
    let v2 = kernels::moments2(&qq).expect("a 256-bit value");
    let g = |v: Vec<Float>| v.iter().map(|x| x.to_f64()).collect();
    (g(v4), g(v2))
}

const ROUTES: [&str; 7] = [
    "closed",
    "far",
    "needle",
    "polar-in",
    "polar-out",
    "panels",
    "mpfr",
];

/// The route counters, in the order of [`ROUTES`] from "far" on.
fn counters() -> [u64; 6] {
    let (pin, pout) = polar::calls();
    let (pan, far) = panels::calls();
    [
        far,
        needle::calls(),
        pin,
        pout,
        pan,
        kernels::mpfr_fallbacks(),
    ]
}

fn route_of(before: [u64; 6], after: [u64; 6]) -> usize {
    (0..6)
        .rev()
        .find(|&i| after[i] > before[i])
        .map_or(0, |i| i + 1)
}

struct Sample {
    secs: f64,
    err: f64,
    route: usize,
    kernel: (u32, u32, u32),
    q: [f64; 5],
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

/// `H_COST_ONE="m,n,p,a,b,x,y,z"`: evaluate that one value in a loop for about two seconds
/// and print its mean time (for a profiler, `perf record`), instead of the tables.
fn one_value(spec: &str) {
    let v: Vec<f64> = spec
        .split(',')
        .map(|t| t.trim().parse().expect("H_COST_ONE: m,n,p,a,b,x,y,z"))
        .collect();
    assert_eq!(v.len(), 8, "H_COST_ONE: m,n,p,a,b,x,y,z");
    let (m, n, p) = (v[0] as u32, v[1] as u32, v[2] as u32);
    let q = Query::new(v[3], v[4], v[5], v[6], v[7]);
    let c0 = counters();
    let _ = kernels::h(m, n, p, &q, Form::Stable).expect("an f64 value");
    let route = ROUTES[route_of(c0, counters())];
    // `H_COST_ONE_CALLS=N`: exactly N calls (for an instruction count under callgrind)
    if let Some(k) = std::env::var("H_COST_ONE_CALLS")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
    {
        for _ in 0..k {
            let _ = black_box(kernels::h(m, n, p, black_box(&q), Form::Stable));
        }
        eprintln!("H_{m}_{n}_{p} ({route}): {k} calls");
        return;
    }
    let t = Instant::now();
    let mut calls = 0u64;
    while t.elapsed().as_secs_f64() < 2.0 {
        for _ in 0..100 {
            let _ = black_box(kernels::h(m, n, p, black_box(&q), Form::Stable));
        }
        calls += 100;
    }
    eprintln!(
        "H_{m}_{n}_{p} ({route}): {:.2} µs per value over {calls} calls",
        t.elapsed().as_secs_f64() / calls as f64 * 1e6
    );
    // the routes alone, where they apply (the query taken as it is, at its own scale)
    let time = |name: &str, f: &dyn Fn() -> Option<f64>| {
        let Some(v) = f() else {
            eprintln!("  {name}: does not apply");
            return;
        };
        let t = Instant::now();
        let mut k = 0u64;
        while t.elapsed().as_secs_f64() < 0.5 {
            black_box(f());
            k += 1;
        }
        eprintln!(
            "  {name}: {:.2} µs, value {v:e}",
            t.elapsed().as_secs_f64() / k as f64 * 1e6
        );
    };
    let deg = m + n;
    let i = idx(m, n);
    eprintln!("  polar::cost {:?}", polar::cost(&q));
    time("polar (one)", &|| {
        polar::integrate_one(black_box(&q), p, m, n)
    });
    time("polar (table)", &|| {
        polar::integrate(black_box(&q), p, deg).map(|v| v[i])
    });
    time("needle (table)", &|| {
        needle::integrate(black_box(&q), p, panels::Weights::Table(deg)).map(|v| v[i])
    });
    time("panels (monomial)", &|| {
        let mut acc = [0.0];
        panels::integrate(
            black_box(&q),
            p,
            panels::Weights::Monomial(m, n),
            panels::PIECE_RATIO,
            usize::MAX,
            &mut acc,
        )
        .then_some(acc[0])
    });
}

fn per_value(c: &mut Criterion) {
    if let Ok(spec) = std::env::var("H_COST_ONE") {
        one_value(&spec);
        return;
    }
    let qs = queries();
    let refs: Vec<_> = qs.iter().map(reference).collect();
    eprintln!(
        "{} queries; per value: median, worst (fastest of 5 runs each), MPFR fallbacks, worst relative error against 256 bits",
        qs.len()
    );
    let mut all: Vec<Sample> = Vec::new();
    for (m, n, p) in kernels_list() {
        let mut times = Vec::with_capacity(qs.len());
        let mut fallbacks = 0;
        let mut worst: Option<(f64, &Query<f64>)> = None;
        let mut worst_err = (0.0f64, None::<&Query<f64>>);
        for (q, (r4, r2)) in qs.iter().zip(&refs) {
            let c0 = counters();
            let f0 = kernels::mpfr_fallbacks();
            let v = kernels::h(m, n, p, q, Form::Stable).expect("an f64 value");
            let route = route_of(c0, counters());
            if kernels::mpfr_fallbacks() > f0 {
                fallbacks += 1;
            }
            let want = if p == 4 { r4[idx(m, n)] } else { r2[idx(m, n)] };
            let err = ((v - want) / want).abs();
            if err > worst_err.0 || err.is_nan() {
                worst_err = (err, Some(q));
            }
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let t = Instant::now();
                let _ = black_box(kernels::h(m, n, p, black_box(q), Form::Stable));
                best = best.min(t.elapsed().as_secs_f64());
            }
            if worst.is_none_or(|(w, _)| best > w) {
                worst = Some((best, q));
            }
            times.push(best);
            all.push(Sample {
                secs: best,
                err,
                route,
                kernel: (m, n, p),
                q: [q.a, q.b, q.x, q.y, q.z],
            });
        }
        times.sort_by(f64::total_cmp);
        let med = quantile(&times, 0.5) * 1e6;
        let p99 = quantile(&times, 0.99) * 1e6;
        let (w, wq) = worst.expect("queries");
        let eq = worst_err.1.expect("queries");
        eprintln!(
            "H_{m}_{n}_{p}: median {med:.3} µs, p99 {p99:.1} µs, worst {:.1} µs (a={:e} b={:e} x={:e} y={:e} z={:e}), MPFR fallbacks {fallbacks}, worst error {:.2e} (a={:e} b={:e} x={:e} y={:e} z={:e})",
            w * 1e6,
            wq.a,
            wq.b,
            wq.x,
            wq.y,
            wq.z,
            worst_err.0,
            eq.a,
            eq.b,
            eq.x,
            eq.y,
            eq.z
        );
    }
    eprintln!("per route, over all kernels: values, median, p99, worst µs, worst relative error");
    for (ri, name) in ROUTES.iter().enumerate() {
        let mut t: Vec<f64> = all
            .iter()
            .filter(|s| s.route == ri)
            .map(|s| s.secs * 1e6)
            .collect();
        if t.is_empty() {
            eprintln!("{name:>10}: 0 values");
            continue;
        }
        t.sort_by(f64::total_cmp);
        let err = all
            .iter()
            .filter(|s| s.route == ri)
            .map(|s| s.err)
            .fold(0.0, f64::max);
        let w = all
            .iter()
            .filter(|s| s.route == ri)
            .max_by(|a, b| a.secs.total_cmp(&b.secs))
            .expect("values");
        let (m, n, p) = w.kernel;
        eprintln!(
            "{name:>10}: {:5} values, median {:8.3}, p99 {:8.1}, worst {:8.1} (H_{m}_{n}_{p} at {:?}), error {err:.2e}",
            t.len(),
            quantile(&t, 0.5),
            quantile(&t, 0.99),
            t[t.len() - 1],
            w.q
        );
    }
    // `H_COST_WORST=k`: the k slowest values of each route, to see which queries they are
    let k_worst: usize = std::env::var("H_COST_WORST")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    if k_worst > 0 {
        for (ri, name) in ROUTES.iter().enumerate() {
            let mut v: Vec<&Sample> = all.iter().filter(|s| s.route == ri).collect();
            v.sort_by(|a, b| b.secs.total_cmp(&a.secs));
            for s in v.iter().take(k_worst) {
                let (m, n, p) = s.kernel;
                eprintln!(
                    "{name:>10} {:8.1} µs H_{m}_{n}_{p} a={:e} b={:e} x={:e} y={:e} z={:e}",
                    s.secs * 1e6,
                    s.q[0],
                    s.q[1],
                    s.q[2],
                    s.q[3],
                    s.q[4]
                );
            }
        }
    }
    if std::env::var("H_COST_CRITERION").is_ok_and(|v| v == "0") {
        return;
    }
    let mut g = c.benchmark_group("h-cost");
    g.sample_size(10);
    for (m, n, p) in kernels_list() {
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

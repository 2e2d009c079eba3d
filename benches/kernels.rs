//! Cost of the H functions in f64 and at 256 bits, and of the quadrature that checks them
//! at the same accuracy. Compare within one run (the machines are noisy): the ratio
//! closed form : quadrature is the number that matters.

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use radcol::verify::hquad::{h_numerical_f64, h_semi_analytic};
use rug::Float;
use std::hint::black_box;

#[path = "common/points.rs"]
mod common_points;
use common_points::points;

fn f64_kernels(c: &mut Criterion) {
    let mut g = c.benchmark_group("f64");
    for (name, q) in points() {
        g.bench_function(format!("H_0_0_4/{name}"), |b| {
            b.iter(|| kernels::h00(black_box(&q), Form::Stable).unwrap())
        });
        for (m, n) in [(1, 0), (0, 1), (1, 1)] {
            g.bench_function(format!("H_{m}_{n}_4/{name}"), |b| {
                b.iter(|| kernels::h(m, n, 4, black_box(&q), Form::Stable).unwrap())
            });
        }
        g.bench_function(format!("all-four/{name}"), |b| {
            b.iter(|| kernels::moments(black_box(&q), Form::Stable).unwrap())
        });
        g.bench_function(format!("H_0_0_4-paper/{name}"), |b| {
            b.iter(|| kernels::h00(black_box(&q), Form::Paper).unwrap())
        });
    }
    g.finish();
}

fn mp_kernels(c: &mut Criterion) {
    let _g = Precision::set(256);
    let mut g = c.benchmark_group("mp256");
    for (name, q) in points() {
        let f = |v: f64| <Float as Real>::from_f64(v);
        let qm = Query::new(f(q.a), f(q.b), f(q.x), f(q.y), f(q.z));
        g.bench_function(format!("H_0_0_4/{name}"), |b| {
            b.iter(|| {
                let _g = Precision::set(256);
                kernels::h00(black_box(&qm), Form::Stable).unwrap()
            })
        });
        g.bench_function(format!("all-four/{name}"), |b| {
            b.iter(|| {
                let _g = Precision::set(256);
                kernels::moments(black_box(&qm), Form::Stable).unwrap()
            })
        });
    }
    g.finish();
}

/// The quadrature checks for the same value: semi-analytic (inner η closed form, adaptive
/// Gauss–Legendre in ξ) to 1e-14, and the `quadrature` crate's 2-D double-exponential rule.
fn quadrature_cost(c: &mut Criterion) {
    let mut g = c.benchmark_group("quadrature");
    g.sample_size(20);
    for (name, q) in points() {
        g.bench_function(format!("semi-analytic-f64/{name}"), |b| {
            b.iter(|| h_semi_analytic(0, 0, black_box(&q), &1e-14).unwrap())
        });
        g.bench_function(format!("numerical-2d-f64/{name}"), |b| {
            b.iter(|| h_numerical_f64(0, 0, black_box(&q), 1e-16).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, f64_kernels, mp_kernels, quadrature_cost);
criterion_main!(benches);

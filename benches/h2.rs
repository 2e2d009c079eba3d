//! Cost of H_{0,0,2} (closed form with Li₂/Clausen per edge) and of H_{2,0,4} (Lemma 4.2
//! recursion on top of H_{0,0,4} and the p = 2 moments), in f64 and at 256 bits.

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use rug::Float;
use std::hint::black_box;

#[path = "common/points.rs"]
mod common_points;
use common_points::points;

fn f64_kernels(c: &mut Criterion) {
    let mut g = c.benchmark_group("h2-f64");
    for (name, q) in points() {
        g.bench_function(format!("H_0_0_2/{name}"), |b| {
            b.iter(|| kernels::h(0, 0, 2, black_box(&q), Form::Stable).unwrap())
        });
        g.bench_function(format!("H_2_0_4/{name}"), |b| {
            b.iter(|| kernels::h(2, 0, 4, black_box(&q), Form::Stable).unwrap())
        });
    }
    g.finish();
}

fn mp_kernels(c: &mut Criterion) {
    let mut g = c.benchmark_group("h2-mp256");
    g.sample_size(20);
    for (name, q) in points() {
        let _p = Precision::set(256);
        let m = |v: f64| <Float as Real>::from_f64(v);
        let qm = Query::new(m(q.a), m(q.b), m(q.x), m(q.y), m(q.z));
        g.bench_function(format!("H_0_0_2/{name}"), |b| {
            b.iter(|| kernels::h(0, 0, 2, black_box(&qm), Form::Stable).unwrap())
        });
        g.bench_function(format!("H_2_0_4/{name}"), |b| {
            b.iter(|| kernels::h(2, 0, 4, black_box(&qm), Form::Stable).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, f64_kernels, mp_kernels);
criterion_main!(benches);

//! Assembly of the collocation entries of model 1 at n = 256, single-threaded: analytic
//! against the composite 7-point rule with μ = 3 (the paper's Table 1, last row). The ratio
//! within one run is what matters.

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::paper::models::PAPER_PATTERN;
use radcol::radiosity::{self, Method};
use std::hint::black_box;

fn assembly(c: &mut Criterion) {
    let rects = radcol::paper::models::model(1).unwrap();
    let elems = radiosity::mesh(&rects, 8, &PAPER_PATTERN);
    let mut g = c.benchmark_group("model1-n256-1thread");
    g.sample_size(10);
    for (name, m) in [
        ("analytic", Method::Analytic),
        ("stroud-mu3", Method::Stroud(3)),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| radiosity::with_threads(1, || radiosity::assemble(black_box(&elems), m)))
        });
    }
    g.finish();
}

criterion_group!(benches, assembly);
criterion_main!(benches);

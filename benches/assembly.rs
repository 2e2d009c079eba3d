//! Assembly of the collocation entries of model 1, single-threaded: the default analytic
//! route, Lambert's formula in plain f64 (the cost baseline), the closed forms for every pair,
//! and the composite 7-point rule with μ = 3 (the paper's Table 1), at n = 256 and n = 1024.
//! The ratios within one run are what matter.

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::paper::models::PAPER_PATTERN;
use radcol::radiosity::{self, Method};
use std::hint::black_box;

fn assembly(c: &mut Criterion) {
    let rects = radcol::paper::models::model(1).unwrap();
    for k in [8, 16] {
        let elems = radiosity::mesh(&rects, k, &PAPER_PATTERN);
        let mut g = c.benchmark_group(format!("model1-n{}-1thread", 4 * k * k));
        g.sample_size(10);
        let mut methods = vec![
            ("analytic", Method::Analytic),
            ("lambert", Method::Lambert),
            ("closed", Method::Closed),
        ];
        if k == 8 {
            methods.push(("stroud-mu3", Method::Stroud(3)));
        }
        for (name, m) in methods {
            g.bench_function(name, |b| {
                b.iter(|| radiosity::with_threads(1, || radiosity::assemble(black_box(&elems), m)))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, assembly);
criterion_main!(benches);

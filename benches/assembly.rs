//! Assembly of the collocation entries of model 1 on one thread: the default analytic route,
//! Lambert's formula in plain f64 (the cost baseline), the closed forms for every pair, and the
//! composite 7-point rule with μ = 3 (the paper's Table 1), at n = 256, 1024 and 4096 (the
//! closed forms to n = 1024, the 7-point rule at n = 256: they are slower by one and two
//! orders of magnitude). Each iteration fills every row with [`radiosity::Assembler`] (the
//! loop the assemblers and docs/performance.md run) into one reused row, so the time is the
//! pairs' alone, not the allocation of an n×n matrix. The ratios within one run are what
//! matter: analytic / lambert is the number docs/performance.md also reports.

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::paper::models::PAPER_PATTERN;
use radcol::radiosity::{self, Assembler, Method};
use std::hint::black_box;

fn assembly(c: &mut Criterion) {
    let rects = radcol::paper::models::model(1).unwrap();
    for k in [8, 16, 32] {
        let elems = radiosity::mesh(&rects, k, &PAPER_PATTERN);
        let n = elems.len();
        let mut g = c.benchmark_group(format!("model1-n{n}-1thread"));
        g.sample_size(10);
        let mut methods = vec![("analytic", Method::Analytic), ("lambert", Method::Lambert)];
        if k <= 16 {
            methods.push(("closed", Method::Closed));
        }
        if k == 8 {
            methods.push(("stroud-mu3", Method::Stroud(3)));
        }
        for (name, m) in methods {
            let asm = Assembler::new(&elems, m);
            let mut row = vec![0.0; n];
            g.bench_function(name, |b| {
                b.iter(|| {
                    for i in 0..n {
                        asm.row(i, black_box(&mut row), None).unwrap();
                    }
                    black_box(&row);
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, assembly);
criterion_main!(benches);

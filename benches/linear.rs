//! Cost of the linear-weighted collocation integrals: `collocation::linear::lambda_moments`
//! (∫G and all three ∫Gλ_k, analytic) against `collocation::weighted` (one linear weight, the
//! rest by adaptive Gauss) and the plain `collocation::integral` (∫G only). Two sets: the
//! node–element pairs of model 1 at n = 64 (mostly far field), and points close to one
//! triangle (heights 1e-3 to 0.3 of its size, feet inside, on and beside it).

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::collocation::linear::lambda_moments;
use radcol::collocation::{Phi, Triangle, integral, weighted};
use radcol::geometry::V3;
use radcol::paper::models::PAPER_PATTERN;
use radcol::radiosity::{self, degree1};
use std::hint::black_box;

type Case = (V3<f64>, V3<f64>, Triangle<f64>);

fn model1_pairs() -> Vec<Case> {
    let elems = radiosity::mesh(&radcol::paper::models::model(1).unwrap(), 4, &PAPER_PATTERN);
    let mut out = Vec::new();
    for ei in &elems {
        for t in degree1::nodes(&ei.tri) {
            for ej in elems.iter().filter(|e| e.surface != ei.surface) {
                out.push((t, ei.tri.n, ej.tri.clone()));
            }
        }
    }
    out
}

fn near_points() -> Vec<Case> {
    let tri = Triangle::with_normal(
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.8, 0.0]],
        &[0.0, 0.0, 1.0],
    )
    .unwrap();
    let np = [0.2, -0.1, -1.0];
    let mut out = Vec::new();
    for z in [1e-3, 1e-2, 0.1, 0.3] {
        for (x, y) in [(0.4, 0.3), (0.5, 0.0), (0.5, -0.1), (1.2, 0.4), (0.3, 0.85)] {
            out.push(([x, y, z], np, tri.clone()));
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    for (name, cases) in [
        ("model1-n64-pairs", model1_pairs()),
        ("near", near_points()),
    ] {
        let mut g = c.benchmark_group(format!("linear-{name}-{}", cases.len()));
        g.sample_size(10);
        g.bench_function("integral (∫G)", |b| {
            b.iter(|| {
                cases
                    .iter()
                    .map(|(p, n, t)| integral(black_box(p), n, t).unwrap())
                    .sum::<f64>()
            })
        });
        g.bench_function("lambda_moments (∫G, 3×∫Gλ)", |b| {
            b.iter(|| {
                cases
                    .iter()
                    .map(|(p, n, t)| lambda_moments(black_box(p), n, t).unwrap().lambda[0])
                    .sum::<f64>()
            })
        });
        let phi = Phi::Linear([1.0, 0.0, 0.0]);
        g.bench_function("weighted (one ∫Gλ, adaptive)", |b| {
            b.iter(|| {
                cases
                    .iter()
                    .map(|(p, n, t)| weighted(black_box(p), n, t, &phi).unwrap())
                    .sum::<f64>()
            })
        });
        g.finish();
    }
}

/// Whole matrices, one thread: degree 0 (n×n, centroids) against degree 1 (3n×3n).
fn assembly(c: &mut Criterion) {
    let elems = radiosity::mesh(&radcol::paper::models::model(1).unwrap(), 8, &PAPER_PATTERN);
    let mut g = c.benchmark_group("assembly-model1-n256-1thread");
    g.sample_size(10);
    g.bench_function("degree 0 (n×n)", |b| {
        b.iter(|| {
            radiosity::with_threads(1, || {
                radiosity::assemble(black_box(&elems), radiosity::Method::Analytic)
            })
        })
    });
    g.bench_function("degree 1 (3n×3n)", |b| {
        b.iter(|| radiosity::with_threads(1, || degree1::assemble(black_box(&elems), None)))
    });
    g.finish();
}

criterion_group!(benches, bench, assembly);
criterion_main!(benches);

//! Cost of the visibility-aware collocation integral on model 3 (docs/conventions.md §4) from the node
//! p = (100, 240, 140) on S1, against the plain analytic integral of the same element:
//! Full (beyond the shadow line x = 140), Partial (straddling it), Hidden (behind the wall),
//! and a pair no occluder can touch (S1 → S2). Occluders are either the 4 scene rectangles
//! or all 128 elements of the k = 4 mesh (what an unplanned assembly would pass).

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::collocation::{Triangle, integral};
use radcol::radiosity::visibility::{Occluder, visible_integral};
use radcol::radiosity::{self, Diagonals, Rect};
use std::hint::black_box;

fn rects() -> Vec<Rect> {
    let r = |c: [f64; 3], eu: [f64; 3], normal: [f64; 3]| Rect {
        corner: c,
        eu,
        ev: [0.0, 0.0, 280.0],
        normal,
    };
    vec![
        r([0.0, 240.0, 0.0], [120.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        r([0.0, 120.0, 0.0], [120.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        r([0.0, 120.0, 0.0], [120.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        r([120.0, 0.0, 0.0], [280.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ]
}

fn on_y(y: f64, n: f64, v: [[f64; 2]; 3]) -> Triangle<f64> {
    let mut t = v.map(|[x, z]| [x, y, z]);
    if radcol::geometry::area_vector(&t)[1] * n < 0.0 {
        t.swap(1, 2);
    }
    Triangle::with_normal(t, &[0.0, n, 0.0]).unwrap()
}

fn bench(c: &mut Criterion) {
    let rects = rects();
    let surfaces: Vec<Occluder> = rects
        .iter()
        .map(|r| Occluder::from_rect(r).unwrap())
        .collect();
    let elems = radiosity::mesh(&rects, 4, &[Diagonals::Main; 4]);
    let elements: Vec<Occluder> = elems
        .iter()
        .map(|e| Occluder::from_triangle(&e.tri).unwrap())
        .collect();
    let p = [100.0, 240.0, 140.0];
    let np = [0.0, -1.0, 0.0];
    let cases = [
        (
            "full",
            on_y(0.0, 1.0, [[250.0, 20.0], [300.0, 20.0], [280.0, 90.0]]),
        ),
        (
            "partial",
            on_y(0.0, 1.0, [[130.0, 100.0], [150.0, 100.0], [150.0, 180.0]]),
        ),
        (
            "hidden",
            on_y(0.0, 1.0, [[121.0, 10.0], [138.0, 10.0], [130.0, 270.0]]),
        ),
        (
            "untouchable",
            on_y(120.0, 1.0, [[10.0, 10.0], [60.0, 10.0], [40.0, 90.0]]),
        ),
    ];
    let mut g = c.benchmark_group("visibility-model3");
    for (name, tri) in &cases {
        g.bench_function(format!("{name}/plain"), |b| {
            b.iter(|| integral(black_box(&p), &np, black_box(tri)).unwrap())
        });
        for (set, occ) in [("4-rects", &surfaces), ("128-elements", &elements)] {
            g.bench_function(format!("{name}/{set}"), |b| {
                b.iter(|| visible_integral(black_box(&p), &np, black_box(tri), occ).unwrap())
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! radcol's f64 Li₂ against the polylog crate's on the same inputs, in the same run
//! (target: within 2× of polylog's time), plus Cl₂ and the 256-bit Li₂ for scale.
//!
//! Inputs: 1024 points, fixed seed: log-uniform |z| ∈ [1e−3, 1e3] at uniform angles (the
//! mix of regions a random argument meets), and 1024 points in the square |x|, |y| ≤ 2 (where
//! the H-function arguments of the paper fall); each bench evaluates all of them.
//!
//!     cargo bench --bench li2

use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex as NC;
use polylog::Li2;
use radcol::precision::{Complex, Precision};
use radcol::special::{cl2, li2};
use radcol::verify::rng::SplitMix64;
use std::f64::consts::PI;
use std::hint::black_box;

fn inputs(square: bool) -> Vec<(f64, f64)> {
    let mut rng = SplitMix64::new(0x5eed);
    (0..1024)
        .map(|_| {
            if square {
                (rng.range(-2.0, 2.0), rng.range(-2.0, 2.0))
            } else {
                let r = rng.log_range(1e-3, 1e3);
                let a = rng.range(-PI, PI);
                (r * a.cos(), r * a.sin())
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for (name, square) in [("polar", false), ("square", true)] {
        let pts = inputs(square);
        let ours: Vec<Complex<f64>> = pts.iter().map(|&(x, y)| Complex::new(x, y)).collect();
        let theirs: Vec<NC<f64>> = pts.iter().map(|&(x, y)| NC::new(x, y)).collect();
        let mut g = c.benchmark_group(format!("li2_f64_{name}_x1024"));
        g.bench_function("radcol", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for z in &ours {
                    let v = li2(black_box(z));
                    s += v.re + v.im;
                }
                s
            })
        });
        g.bench_function("polylog", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for z in &theirs {
                    let v = black_box(z).li2();
                    s += v.re + v.im;
                }
                s
            })
        });
        g.finish();
    }
    let th: Vec<f64> = (0..1024).map(|i| -7.0 + 14.0 * i as f64 / 1024.0).collect();
    c.bench_function("cl2_f64_x1024", |b| {
        b.iter(|| th.iter().map(|t| cl2(black_box(t))).sum::<f64>())
    });
    let _g = Precision::set(256);
    let mp: Vec<Complex<rug::Float>> = inputs(true)
        .iter()
        .take(64)
        .map(|&(x, y)| Complex::new(rug::Float::with_val(256, x), rug::Float::with_val(256, y)))
        .collect();
    c.bench_function("li2_256bit_x64", |b| {
        b.iter(|| {
            for z in &mp {
                black_box(li2(black_box(z)));
            }
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

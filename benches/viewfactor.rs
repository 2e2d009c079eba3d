//! Exact polygon-to-polygon view factors per pair (`viewfactor::view_factors`, f64, with the
//! MPFR fallback it would take) against a baseline in the same run: the semi-analytic
//! contour rule of pyviewfactor 1.1 (30-point Gauss–Legendre over one edge, the inner edge
//! integral of ln r² in closed form; `radcol::verify::sa30`, written from its description), which is what
//! pyviewfactor's numba kernel computes. The speed target is stated against that kernel.
//!
//! Pairs: a triangle pair and a quadrilateral pair, unit size at unit distance, in general
//! position (no parallel edges), both wholly in front of each other; and a set of 64 random
//! triangle pairs (seeded): A inscribed in the unit circle in z = 0, B likewise, scaled 0.5–2,
//! turned to a random orientation and moved off by (±1, ±1, d), d log-uniform in 0.5–5, kept
//! when each is wholly in front of the other. The set's time is the mean per pair, MPFR
//! fallbacks included (the bench says how many pairs took one, and how many pairs each route
//! took at how many µs: the contour sum; Lambert's formula over one polygon (`far`: the plain
//! kernel, its edge-on kernel for pairs seen nearly edge-on, rules split near the other
//! polygon), tried first where the geometry predicts that the contour sum would fail its
//! gate; MPFR). Most of these pairs fail the contour sum's gate through the cancellation of
//! the contour form on thin polygons and polygons seen obliquely (`src/viewfactor/contour.rs`;
//! `examples/viewfactor_contour_error.rs` measures it per pair). No pair of this set takes
//! MPFR since the edge-on kernel.
//!
//! With `RADCOL_PYTHON` pointing at a Python that has pyviewfactor and numba, the bench first
//! times pyviewfactor's own kernel on the same pairs (`scripts/time_pyviewfactor.py`: the numba
//! kernel called from a numba loop, best of 7) and radcol's in the same window (best of 7 runs
//! of a plain loop), and prints the ratio per pair; criterion's groups follow.
//!
//!     RADCOL_PYTHON=python3 cargo bench --bench viewfactor

use criterion::{Criterion, criterion_group, criterion_main};
use radcol::verify::sa30;
use radcol::viewfactor::{Route, view_factors};
use std::hint::black_box;
use std::time::Instant;

/// Best of 7 runs of `n` calls, in µs per call.
fn best_us(n: usize, mut f: impl FnMut() -> f64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let t = Instant::now();
        let mut s = 0.0;
        for _ in 0..n {
            s += f();
        }
        black_box(s);
        best = best.min(t.elapsed().as_secs_f64() / n as f64 * 1e6);
    }
    best
}

type Tri = Vec<[f64; 3]>;

/// The seeded set of random triangle pairs (module docs).
fn random_triangle_pairs(n: usize) -> Vec<(Tri, Tri)> {
    use radcol::verify::rng::{SplitMix64, facing_pair};
    let mut rng = SplitMix64::new(0x07e5_75e7);
    (0..n)
        .map(|_| facing_pair(&mut rng, (3, 3), (0.5, 2.0), (0.5, 5.0)))
        .collect()
}

/// pyviewfactor's kernel per pair in µs (`scripts/time_pyviewfactor.py`), by pair name; the
/// random set (file `set`) as "random triangles".
fn pyviewfactor_us(set: &std::path::Path) -> Option<Vec<(String, f64)>> {
    let py = std::env::var("RADCOL_PYTHON").ok()?;
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/time_pyviewfactor.py");
    let out = std::process::Command::new(py)
        .arg(script)
        .arg("--set")
        .arg(set)
        .output()
        .ok()?;
    if !out.status.success() {
        eprintln!(
            "pyviewfactor timing failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    let text = String::from_utf8_lossy(&out.stdout);
    Some(
        text.lines()
            .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
            .filter_map(|v| Some((v["pair"].as_str()?.to_string(), v["us_per_pair"].as_f64()?)))
            .collect(),
    )
}

fn bench(c: &mut Criterion) {
    let nodes = sa30::nodes();
    let tri_a = vec![[0.0, 0.0, 0.0], [1.0, 0.1, 0.0], [0.2, 0.9, 0.0]];
    let tri_b = vec![[0.1, 0.2, 1.0], [0.3, 1.1, 1.2], [1.2, 0.1, 0.9]];
    // quadrilaterals: a unit square and a planar tilted one (o, o + e2, o + e1 + e2, o + e1)
    let quad_a = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.1],
        [1.1, 1.0, 0.2],
        [0.1, 1.0, 0.1],
    ];
    let quad_b = vec![
        [0.2, -0.3, 1.0],
        [0.1, 0.9, 1.6],
        [1.1, 1.0, 1.4],
        [1.2, -0.2, 0.8],
    ];
    let pairs = [("triangle", &tri_a, &tri_b), ("quad", &quad_a, &quad_b)];
    let set = random_triangle_pairs(64);
    let set_file = std::env::temp_dir().join(format!("radcol_vf_set_{}.json", std::process::id()));
    let spec = serde_json::json!({
        "name": "random triangles",
        "a": set.iter().map(|p| p.0.clone()).collect::<Vec<_>>(),
        "b": set.iter().map(|p| p.1.clone()).collect::<Vec<_>>(),
    });
    std::fs::write(&set_file, spec.to_string()).expect("temporary file");
    let py = pyviewfactor_us(&set_file);
    let _ = std::fs::remove_file(&set_file);
    if let Some(py) = py {
        let ours = best_us(300, || {
            set.iter()
                .map(|(a, b)| view_factors(black_box(a), black_box(b)).map_or(0.0, |f| f.f_ab))
                .sum()
        }) / set.len() as f64;
        // the pairs that stay in f64 (pyviewfactor's kernel costs the same on every pair)
        let f64_pairs: Vec<_> = set
            .iter()
            .filter(|(a, b)| view_factors(a, b).is_ok_and(|f| f.bits == 53))
            .collect();
        let ours_f64 = best_us(300, || {
            f64_pairs
                .iter()
                .map(|(a, b)| view_factors(black_box(a), black_box(b)).map_or(0.0, |f| f.f_ab))
                .sum()
        }) / f64_pairs.len().max(1) as f64;
        // per route: how many pairs, and µs per pair over those pairs
        let mut by_route = String::new();
        for route in [Route::Contour, Route::Far, Route::Mpfr] {
            let sub: Vec<_> = set
                .iter()
                .filter(|(a, b)| view_factors(a, b).is_ok_and(|f| f.route == route))
                .collect();
            if sub.is_empty() {
                continue;
            }
            let us = best_us(20, || {
                sub.iter()
                    .map(|(a, b)| view_factors(black_box(a), black_box(b)).map_or(0.0, |f| f.f_ab))
                    .sum()
            }) / sub.len() as f64;
            by_route += &format!(" {route:?} {} pairs at {us:.2} µs;", sub.len());
        }
        eprintln!("routes on the random set:{by_route}");
        if let Some((_, theirs)) = py.iter().find(|(n, _)| n == "random triangles") {
            eprintln!(
                "{} random triangle pairs, same window: radcol {ours:.2} µs per pair (pyviewfactor's kernel {theirs:.2} µs: {:.2}× faster); the {} that stay in f64 ({} took MPFR): {ours_f64:.2} µs per pair, {:.1}× faster",
                set.len(),
                theirs / ours,
                f64_pairs.len(),
                set.len() - f64_pairs.len(),
                theirs / ours_f64
            );
        }
        for (name, a, b) in pairs {
            let ours = best_us(20_000, || {
                view_factors(black_box(a), black_box(b)).map_or(0.0, |f| f.f_ab)
            });
            if let Some((_, theirs)) = py.iter().find(|(n, _)| n == name) {
                eprintln!(
                    "{name} pair, same window: radcol {ours:.2} µs, pyviewfactor's kernel {theirs:.2} µs: {:.1}× faster",
                    theirs / ours
                );
            }
        }
    }
    for (name, a, b) in pairs {
        let f = view_factors(a, b).expect("valid pair");
        let s = sa30::exchange(a, b, &nodes);
        eprintln!(
            "{name}: A_A F_AB = {:.16e} (bits {}), SA-30 {:.16e}, relative difference {:.1e}",
            f.exchange,
            f.bits,
            s,
            ((s - f.exchange) / f.exchange).abs()
        );
        let mut g = c.benchmark_group(format!("viewfactor_{name}_pair"));
        g.bench_function("radcol_exact", |bch| {
            bch.iter(|| view_factors(black_box(a), black_box(b)).map(|f| f.f_ab))
        });
        g.bench_function("sa30_baseline", |bch| {
            bch.iter(|| sa30::exchange(black_box(a), black_box(b), &nodes))
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! The sweep's extended grid (`radcol::verify::grid`): its families are where they say they are,
//! `radcol sweep --json` reports MPFR fallbacks per kernel, method and family, and radcol's f64
//! and 512-bit values on those families agree with reference values from an independent system
//! (reference/gen_grid.py, mpmath):
//! - reference/grid_h.tsv: H_{m,n,p} with P's foot 1e-12 … 1e-3 outside an edge or a vertex of
//!   a fat and two thin triangles, by nested quadrature (inner integral in closed form, outer
//!   mpmath.quad) at 50/70 digits;
//! - reference/grid_colloc.tsv: the collocation integral on triangles turned in their plane (no
//!   edge on an axis), p's foot outside each edge and vertex, by Lambert's point-to-polygon
//!   formula at 70/100 digits.
//!
//! Bound for f64: 1e-14 relative, or 4 × the input sensitivity (one ulp on each input) where the
//! integral is that ill-conditioned in its binary inputs; for 512 bits: 1e-30 relative (the
//! references carry 35–40 digits).

use radcol::collocation::{Triangle, integral};
use radcol::geometry::lift;
use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use radcol::verify::grid;
use radcol::verify::hunt;
use radcol::verify::methods::{Case, Kernel};
use rug::Float;

mod common;
mod sensitivity;

fn rows(file: &str) -> Vec<Vec<String>> {
    let path = format!("{}/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("reference file");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("id\t"))
        .map(|l| l.split('\t').map(str::to_string).collect())
        .collect()
}

fn big(s: &str) -> Float {
    Float::with_val(256, Float::parse(s).expect("a number"))
}

fn rel_f64(got: f64, want: &Float) -> f64 {
    let w = want.to_f64();
    if w == 0.0 {
        return got.abs();
    }
    ((Float::with_val(256, got) - want).abs() / want.clone().abs()).to_f64()
}

fn rel_mp(got: &Float, want: &Float) -> f64 {
    ((Float::with_val(600, got) - want).abs() / want.clone().abs()).to_f64()
}

#[test]
fn collocation_on_turned_triangles_against_mpmath_lambert() {
    let rows = rows("grid_colloc.tsv");
    assert_eq!(rows.len(), 768, "reference/grid_colloc.tsv rows");
    let (mut worst, mut worst_mp) = ((0.0f64, String::new()), 0.0f64);
    let mut above = Vec::new();
    let mut limited = 0;
    for r in &rows {
        let p: [f64; 3] = serde_json::from_str(&r[1]).unwrap();
        let np: [f64; 3] = serde_json::from_str(&r[2]).unwrap();
        let tri: [[f64; 3]; 3] = serde_json::from_str(&r[3]).unwrap();
        let want = big(&r[4]);
        let t = Triangle::from_vertices(tri).unwrap();
        let got = integral(&p, &np, &t).unwrap();
        let e = rel_f64(got, &want);
        if e > worst.0 {
            worst = (e, r[0].clone());
        }
        if e > 1e-14 {
            let k = sensitivity::collocation_sensitivity(p, np, tri);
            if e > 4.0 * k {
                above.push(format!("{}: {got:e} ({e:.1e}, sensitivity {k:.1e})", r[0]));
            } else {
                limited += 1;
            }
        }
        let _g = Precision::set(512);
        let tm = Triangle::<Float>::from_vertices([lift(&tri[0]), lift(&tri[1]), lift(&tri[2])])
            .unwrap();
        let gm = integral(&lift::<Float>(&p), &lift::<Float>(&np), &tm).unwrap();
        worst_mp = worst_mp.max(rel_mp(&gm, &want));
    }
    eprintln!(
        "f64 worst {:.2e} at {}; {limited} above 1e-14 within 4× sensitivity; 512 bits worst {worst_mp:.1e}",
        worst.0, worst.1
    );
    assert!(above.is_empty(), "{}", above.join("\n"));
    assert!(worst_mp < 1e-30, "512 bits off by {worst_mp:e}");
}

#[test]
fn h_near_outside_against_mpmath_nested_quadrature() {
    let rows = rows("grid_h.tsv");
    assert_eq!(
        rows.len(),
        120,
        "reference/grid_h.tsv rows (20 points × 6 kernels)"
    );
    let (mut worst, mut worst_mp) = ((0.0f64, String::new()), 0.0f64);
    let mut above = Vec::new();
    for r in &rows {
        let k: Vec<u32> = r[1..4].iter().map(|s| s.parse().unwrap()).collect();
        let v: Vec<f64> = r[4..9].iter().map(|s| s.parse().unwrap()).collect();
        let want = big(&r[9]);
        let q = Query::new(v[0], v[1], v[2], v[3], v[4]);
        let got = kernels::h(k[0], k[1], k[2], &q, Form::Stable).unwrap();
        let e = rel_f64(got, &want);
        if e > worst.0 {
            worst = (e, format!("{} H_{}_{}_{}", r[0], k[0], k[1], k[2]));
        }
        if e > 1e-14 {
            let c = Case::H(grid::HCase {
                a: v[0],
                b: v[1],
                x: v[2],
                y: v[3],
                z: v[4],
                meta: grid::Meta {
                    family: "near outside",
                    position: r[0].clone(),
                    z_over_size: 0.0,
                    aspect: 0.0,
                },
            });
            let kern = Kernel::H {
                m: k[0],
                n: k[1],
                p: k[2],
            };
            let s = hunt::sensitivity(kern, &c).unwrap_or(0.0);
            if e > 4.0 * s {
                above.push(format!(
                    "{} {:?}: {got:e} ({e:.1e}, sensitivity {s:.1e})",
                    r[0], k
                ));
            }
        }
        let _g = Precision::set(512);
        let f = |x: f64| <Float as Real>::from_f64(x);
        let qm = Query::new(f(v[0]), f(v[1]), f(v[2]), f(v[3]), f(v[4]));
        let gm = kernels::h(k[0], k[1], k[2], &qm, Form::Stable).unwrap();
        worst_mp = worst_mp.max(rel_mp(&gm, &want));
    }
    eprintln!(
        "f64 worst {:.2e} at {}; 512 bits worst {worst_mp:.1e}",
        worst.0, worst.1
    );
    assert!(above.is_empty(), "{}", above.join("\n"));
    assert!(worst_mp < 1e-30, "512 bits off by {worst_mp:e}");
}

/// Distance from (x, y) to the closed triangle v (2-D), by its three edges (0 inside).
fn distance_to_triangle(v: [[f64; 2]; 3], x: f64, y: f64) -> f64 {
    let mut inside = true;
    let mut best = f64::INFINITY;
    for i in 0..3 {
        let (a, b) = (v[i], v[(i + 1) % 3]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let (wx, wy) = (x - a[0], y - a[1]);
        if ex * wy - ey * wx < 0.0 {
            inside = false;
        }
        let t = ((wx * ex + wy * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
        best = best.min((wx - t * ex).hypot(wy - t * ey));
    }
    if inside { 0.0 } else { best }
}

#[test]
fn outside_feet_lie_outside_at_the_stated_distance() {
    for v in [
        [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]],
        [[0.0, 0.0], [1.0, 0.0], [1.0, 1e-4]],
        [[0.2, 0.1], [1.3, 0.7], [0.4, 1.1]],
    ] {
        let feet = grid::outside_feet(v);
        assert_eq!(feet.len(), 12);
        for (label, b, o, s) in &feet {
            for d in [1e-9, 1e-6, 1e-3] {
                let (x, y) = (
                    b[0] + d * o[0] + 1e-3 * d * s[0],
                    b[1] + d * o[1] + 1e-3 * d * s[1],
                );
                let dist = distance_to_triangle(v, x, y);
                // the nearest point is the base (edge midpoint or vertex): distance d, or
                // √(1 + 1e-6)·d with the sideways offset
                assert!(
                    (dist / d - 1.0).abs() < 1e-5,
                    "{label} at d = {d:e}: distance {dist:e}"
                );
            }
        }
    }
}

#[test]
fn the_new_families_are_on_the_grid() {
    for quick in [true, false] {
        let h = grid::h_cases(quick);
        let c = grid::colloc_cases(quick);
        let count_h = |f: &str| h.iter().filter(|x| x.meta.family == f).count();
        let count_c = |f: &str| c.iter().filter(|x| x.meta.family == f).count();
        for f in ["near outside", "needle"] {
            assert!(count_h(f) > 0, "{f} (quick {quick})");
        }
        for f in [
            "near-plane outside",
            "rotated near-plane outside",
            "tilted-plane outside",
        ] {
            assert!(count_c(f) > 0, "{f} (quick {quick})");
        }
        // needles reach a = 1e14 with the point by the small-angle tip
        assert!(
            h.iter()
                .any(|x| x.meta.family == "needle" && x.a == 1e14 && x.x < 10.0 && x.z == 1.0)
        );
    }
}

#[test]
fn sweep_json_reports_mpfr_fallbacks_per_method_and_family() {
    let out = common::radcol()
        .args([
            "sweep", "--quick", "--kernel", "H_0_1_4", "--family", "needle", "--json",
        ])
        .output()
        .expect("runs");
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let rs = v["results"].as_array().expect("results");
    assert!(!rs.is_empty());
    for r in rs {
        assert!(r["mpfr_fallbacks"].is_u64(), "{r}");
        for f in r["families"].as_array().expect("families") {
            assert_eq!(f["family"], "needle");
            assert!(f["mpfr_fallbacks"].is_u64(), "{f}");
        }
    }
    let s = rs
        .iter()
        .find(|r| r["method"] == "stable-f64")
        .expect("stable-f64");
    assert!(s["cases"].as_u64().unwrap() > 0);
    // the needle family: no MPFR inside the f64 route and nothing above the bound
    assert_eq!(s["mpfr_fallbacks"], 0);
    assert_eq!(s["over_bound"], 0);
    // an unknown family is a usage error, not an empty table
    let out = common::radcol()
        .args(["sweep", "--quick", "--family", "no such family"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
}

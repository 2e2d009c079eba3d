//! `radcol collocate --batch --check`: each value with the digits on which it agrees with its
//! recomputation at 53 + 64 bits. The digit counts are checked against the error measured
//! independently (Lambert's formula at 512 bits, `verify::lambert`): a value the check calls
//! good is good. With `--prec BITS` the values are BITS-bit decimal strings and the check
//! recomputes at BITS + 64; linear-weighted lines are checked too (quadratic ones refused).

use radcol::collocation::Triangle;
use radcol::geometry::{lift, unit};
use radcol::precision::Precision;
use rug::Float;
mod common;
use common::run_json_lines;

/// p, n_p, the triangle's vertices.
type Case = ([f64; 3], [f64; 3], [[f64; 3]; 3]);

fn check(lines: &str) -> Vec<serde_json::Value> {
    check_with(lines, &[])
}

fn check_with(lines: &str, extra: &[&str]) -> Vec<serde_json::Value> {
    let mut args = vec!["collocate", "--batch", "--check"];
    args.extend_from_slice(extra);
    run_json_lines(&args, lines)
}

/// Lambert's formula at 512 bits.
fn lambert_512(p: [f64; 3], np: [f64; 3], tri: [[f64; 3]; 3]) -> Float {
    let _g = Precision::set(512);
    let t =
        Triangle::<Float>::from_vertices([lift(&tri[0]), lift(&tri[1]), lift(&tri[2])]).unwrap();
    radcol::verify::lambert::lambert(&lift(&p), &unit(&lift(&np)).unwrap(), &t.n, &t.v)
}

/// −log₁₀ of the relative error of `v` against Lambert's formula at 512 bits.
fn true_digits(p: [f64; 3], np: [f64; 3], tri: [[f64; 3]; 3], v: f64) -> f64 {
    let w = lambert_512(p, np, tri);
    let _g = Precision::set(512);
    let d = ((Float::with_val(512, v) - &w).abs() / w).to_f64();
    if d == 0.0 { 17.0 } else { -d.log10() }
}

#[test]
fn check_digits_follow_the_independent_error() {
    let cases: [Case; 3] = [
        // the case beside an edge, 1e-14 above the plane
        (
            [0.5, -1e-9, 1e-14],
            [0.0, 0.0, -1.0],
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        ),
        // p above the centroid
        (
            [0.3, 0.3, 0.5],
            [0.1, 0.0, -1.0],
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        ),
        // a hunter find beside a needle's tip (tests/hunt_finds.rs: was 1.4e-9)
        (
            [-8.066259185061173e-12, 2.2354489416091075e-10, 1e-14],
            [
                1.064875900194359e-05,
                4.900854026268888e-05,
                -0.9999999987423834,
            ],
            [
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.6761460632343731, 1e-08, 0.0],
            ],
        ),
    ];
    let lines: String = cases
        .iter()
        .map(|(p, np, tri)| format!("{}\n", serde_json::json!({"p": p, "np": np, "tri": tri})))
        .collect();
    let out = check(&lines);
    assert_eq!(out.len(), cases.len());
    for ((p, np, tri), o) in cases.iter().zip(&out) {
        let v = o["value"].as_f64().expect("a value");
        let d = o["digits"].as_f64().expect("digits");
        let truth = true_digits(*p, *np, *tri, v);
        eprintln!("value {v:e}: --check {d} digits, against Lambert at 512 bits {truth:.1}");
        // the recomputation at 117 bits is far more accurate than f64, so the two agree to
        // within a digit (up to f64's 17)
        assert!((d - truth.min(17.0)).abs() <= 1.0, "{d} vs {truth}");
    }
    assert!(out[0]["digits"].as_f64().unwrap() >= 14.0);
    assert!(out[2]["digits"].as_f64().unwrap() >= 14.0);

    // --prec 200: the digits of a 200-bit value (at most 60.2) against Lambert at 512 bits
    let out = check_with(&lines, &["--prec", "200"]);
    for ((p, np, tri), o) in cases.iter().zip(&out) {
        let s = o["value"].as_str().expect("a decimal string");
        let d = o["digits"].as_f64().expect("digits");
        let w = lambert_512(*p, *np, *tri);
        let _g = Precision::set(512);
        let v = Float::with_val(512, Float::parse(s).unwrap());
        let e = ((v - &w).abs() / w).to_f64();
        let truth = if e == 0.0 {
            60.2
        } else {
            (-e.log10()).min(60.2)
        };
        eprintln!("--prec 200 value {s}: --check {d} digits, against Lambert {truth:.1}");
        assert!((d - truth).abs() <= 1.0, "{d} vs {truth}");
    }

    // a linear weight with equal vertex values c: c·I, against c × Lambert at 512 bits (the
    // f64 value takes the adaptive quadrature, the check the closed-form moments)
    let (p, np, tri) = cases[1];
    let w = check(&format!(
        "{}\n",
        serde_json::json!({"p": p, "np": np, "tri": tri, "f": [2.0, 2.0, 2.0]})
    ));
    let v = w[0]["value"].as_f64().expect("a value") / 2.0;
    let (d, truth) = (w[0]["digits"].as_f64().unwrap(), true_digits(p, np, tri, v));
    assert!((d - truth.min(17.0)).abs() <= 1.0, "{d} vs {truth}");
    // quadratic weights are refused with a message, not checked silently
    let w = check(
        "{\"p\":[0.2,0.2,1],\"np\":[0,0,-1],\"tri\":[[0,0,0],[1,0,0],[0,1,0]],\"f\":[1,2,3,4,5,6]}\n",
    );
    assert!(w[0]["error"].as_str().unwrap().contains("--check"));
}

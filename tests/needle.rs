//! H_{m,n,p} on needles (a up to 1e14, b/a down to 1e-14) against reference/needle.tsv:
//! values from mpmath (the inner integral in η in closed form, the outer one by mpmath.quad on
//! breakpoints graded about P's foot, at 70 and 100 digits on the exact binary inputs;
//! reference/gen_needle.py), independent of radcol's kernels. The table holds every case of the
//! script's family (198 rows): for (a, b) = (1e4, 1), (1e4, 1e-4), (1e10, 1), (1e14, 1),
//! (1e14, 100), points by the small-angle tip, beside the needle's middle, beyond its wide end
//! and by the tip at 1e-3, at z = 1, and by the tip at z = 1e-6; the issue's case; two tall
//! needles. Checked: f64 within 1e-14 relative and > 0 with no MPFR fallback (the needle route
//! of `kernels::needle`), and radcol's 512-bit closed form within 1e-30 of mpmath.

use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use rug::Float;

struct Case {
    m: u32,
    n: u32,
    p: u32,
    q: [f64; 5],
    value: Float,
}

fn cases() -> Vec<Case> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/reference/needle.tsv"))
            .expect("reference/needle.tsv");
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 9, "{line}");
        let num = |s: &str| s.parse::<f64>().unwrap();
        let value = Float::with_val(256, Float::parse(f[8]).expect("a number"));
        out.push(Case {
            m: f[0].parse().unwrap(),
            n: f[1].parse().unwrap(),
            p: f[2].parse().unwrap(),
            q: [num(f[3]), num(f[4]), num(f[5]), num(f[6]), num(f[7])],
            value,
        });
    }
    out
}

fn rel(got: &Float, want: &Float) -> f64 {
    (Float::with_val(256, got - want) / want).to_f64().abs()
}

#[test]
fn f64_needles_meet_1e_14_against_mpmath_without_mpfr() {
    let cases = cases();
    assert!(cases.len() >= 198, "{} reference rows", cases.len());
    let mut worst = (0.0f64, String::new());
    for c in &cases {
        let [a, b, x, y, z] = c.q;
        let q = Query::new(a, b, x, y, z);
        let before = kernels::mpfr_fallbacks();
        let got = kernels::h(c.m, c.n, c.p, &q, Form::Stable).expect("a value");
        assert_eq!(
            kernels::mpfr_fallbacks(),
            before,
            "H_{}_{}_{} at {:?} fell back to MPFR",
            c.m,
            c.n,
            c.p,
            c.q
        );
        assert!(got > 0.0, "H_{}_{}_{} at {:?} = {got}", c.m, c.n, c.p, c.q);
        let e = rel(&Float::with_val(256, got), &c.value);
        if e > worst.0 {
            worst = (e, format!("H_{}_{}_{} at {:?}", c.m, c.n, c.p, c.q));
        }
    }
    assert!(worst.0 <= 1e-14, "worst {:.2e}: {}", worst.0, worst.1);
}

#[test]
fn mp512_agrees_with_mpmath_on_needles() {
    let _g = Precision::set(512);
    for c in &cases() {
        let f = |v: f64| <Float as Real>::from_f64(v);
        let [a, b, x, y, z] = c.q;
        let q = Query::new(f(a), f(b), f(x), f(y), f(z));
        let got = kernels::h(c.m, c.n, c.p, &q, Form::Stable).expect("a value");
        let e = rel(&got, &c.value);
        assert!(
            e <= 1e-30,
            "H_{}_{}_{} at {:?}: {e:.2e}",
            c.m,
            c.n,
            c.p,
            c.q
        );
    }
}

/// The issue's cases, beside the table: the values the f64 route used to give (−1.35e-17 for
/// a true 1.436e-24, and a factor 1e8 off) are far outside any tolerance of these asserts.
#[test]
fn issue_cases_positive_and_accurate() {
    // (m, n, p, a, b, x, y, z, mpmath value from reference/gen_needle.py's h() at 60 digits)
    let known: [(u32, u32, u32, [f64; 5], f64); 2] = [
        (
            0,
            1,
            4,
            [1e14, 100.0, 4.0, 2.0, 1.0],
            1.435_850_453_257_082e-24,
        ),
        (
            0,
            1,
            4,
            [1e12, 1.0, 0.5, -2.0, 1.0],
            2.352_265_604_527_607e-25,
        ),
    ];
    for (m, n, p, [a, b, x, y, z], want) in known {
        let got = kernels::h(m, n, p, &Query::new(a, b, x, y, z), Form::Stable).unwrap();
        assert!(
            ((got - want) / want).abs() < 1e-14,
            "H_{m}_{n}_{p}: {got:e} vs {want:e}"
        );
    }
}

//! The f64 and 256-bit kernels against reference/h4.tsv, whose values come from the 512-bit
//! closed form and were confirmed, row by row, by the 512-bit quadrature of
//! src/quadrature/check.rs (the `agree_digits` column). Here the 256-bit closed form is also
//! checked against the 256-bit quadrature directly, so the table is not trusted blindly.

use radcol::kernels::{self, Form};
use radcol::precision::{Precision, Real, rel_err};
use radcol::verify::hquad::h_semi_analytic;
use radcol::verify::reference::{agree_digits, shipped};
use rayon::prelude::*;
use rug::Float;

#[test]
fn table_rows_were_confirmed_by_quadrature_when_generated() {
    let rows = shipped();
    assert_eq!(rows.len(), 4 * radcol::verify::reference::cases().len());
    for r in &rows {
        assert!(
            r.agree_digits >= 100.0,
            "{} H{}{}: only {} digits at generation",
            r.id,
            r.m,
            r.n,
            r.agree_digits
        );
        let sig = r
            .value
            .trim_start_matches('-')
            .chars()
            .filter(|c| c.is_ascii_digit())
            .count();
        assert!(sig >= 40, "{}: value has only {sig} digits", r.id);
    }
}

#[test]
fn f64_stable_form_within_1e14_on_every_reference_case() {
    let _g = Precision::set(256);
    let mut worst = (0.0, String::new());
    for r in shipped() {
        let got = kernels::h(r.m, r.n, 4, &r.query(), Form::Stable).expect("valid input");
        let e = rel_err(&<Float as Real>::from_f64(got), &r.value_mp());
        if e > worst.0 {
            worst = (e, format!("{} H{}{}", r.id, r.m, r.n));
        }
    }
    assert!(
        worst.0 <= 1e-14,
        "worst relative error {:.3e} at {}",
        worst.0,
        worst.1
    );
}

#[test]
fn mp256_closed_form_matches_the_512_bit_table() {
    let _g = Precision::set(256);
    for r in shipped() {
        let got = kernels::h(r.m, r.n, 4, &r.query_mp(), Form::Stable).expect("valid input");
        // the table prints 45 significant digits
        let d = agree_digits(&got, &r.value_mp());
        assert!(d >= 43.5, "{} H{}{}: {d} digits", r.id, r.m, r.n);
    }
}

#[test]
fn mp256_closed_form_agrees_with_mp256_quadrature_to_60_digits() {
    let rows = shipped();
    let bad: Vec<String> = rows
        .par_iter()
        .filter_map(|r| {
            let closed = {
                let _g = Precision::set(256);
                kernels::h(r.m, r.n, 4, &r.query_mp(), Form::Stable).expect("valid input")
            };
            // the quadrature runs with 64 guard bits: its inner closed form cancels for points
            // far from thin triangles, and the check must not be the weaker side
            let _g = Precision::set(320);
            let tol = <Float as Real>::from_f64(1e-64);
            let quad = h_semi_analytic(r.m, r.n, &r.query_mp(), &tol).expect("valid input");
            let d = agree_digits(&quad.value, &closed);
            (d < 60.0 || !quad.converged)
                .then(|| format!("{} H{}{}: {d:.1} digits", r.id, r.m, r.n))
        })
        .collect();
    assert!(bad.is_empty(), "{bad:?}");
}

#[test]
fn paper_form_loses_the_digits_the_stable_form_keeps() {
    // The textbook route's O(1/z²) terms cancel for points off the triangle as z → 0 and
    // for far points: on these rows it must be far off while the stable form is not.
    let _g = Precision::set(256);
    for (id, min_err) in [
        ("out-z1e-12", 1e-3),
        ("out-left-z1e-12", 1e-3),
        ("offset-1e4", 1e-3),
        ("thin-side", 1e-10),
    ] {
        for r in shipped().into_iter().filter(|r| r.id == id) {
            let want = r.value_mp();
            let p = kernels::h(r.m, r.n, 4, &r.query(), Form::Paper).expect("z > 0");
            let s = kernels::h(r.m, r.n, 4, &r.query(), Form::Stable).expect("valid");
            let (ep, es) = (
                rel_err(&<Float as Real>::from_f64(p), &want),
                rel_err(&<Float as Real>::from_f64(s), &want),
            );
            assert!(
                ep > min_err && es < 1e-14,
                "{id} H{}{}: paper {ep:.2e}, stable {es:.2e}",
                r.m,
                r.n
            );
        }
    }
}

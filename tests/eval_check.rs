//! `radcol eval --batch --check`: each answer's "digits" (agreement with the line recomputed
//! at 53 + 64 bits, or P + 64 at `--prec P`) against the error measured independently, on the
//! mpmath needle table reference/needle.tsv (outer tanh-sinh quadrature of the inner closed
//! form at 70 and 100 digits, agreeing to 9.6e-36; printed to 35 digits). The reported digits
//! may be fewer than the true ones (the recomputation itself is not exact), never more than
//! one digit above them: a digit the check reports is a correct digit.

mod common;
use common::{needle_line, needle_rows, run_json_lines};
use rug::Float;

fn run(lines: &str, extra: &[&str]) -> Vec<serde_json::Value> {
    let mut args = vec!["eval", "--batch", "--check"];
    args.extend_from_slice(extra);
    run_json_lines(&args, lines)
}

#[test]
fn check_digits_are_correct_digits_on_the_mpmath_needle_table() {
    let rows: Vec<Vec<&str>> = needle_rows().into_iter().step_by(4).take(24).collect();
    let lines: String = rows.iter().map(|r| needle_line(r)).collect();
    for (extra, max) in [(&[][..], 17.0), (&["--prec", "200"][..], 34.0)] {
        let out = run(&lines, extra);
        assert_eq!(out.len(), rows.len());
        let mut exact_enough = 0;
        for (r, o) in rows.iter().zip(&out) {
            if let Some(e) = o["error"].as_str() {
                // a value radcol declines (its work limit) is not a checked digit either
                assert!(e.contains("work limit"), "{e}");
                continue;
            }
            let want = Float::with_val(256, Float::parse(r[8]).unwrap());
            let got = match &o["value"] {
                serde_json::Value::Number(n) => Float::with_val(256, n.as_f64().unwrap()),
                serde_json::Value::String(s) => Float::with_val(256, Float::parse(s).unwrap()),
                v => panic!("no value: {v}"),
            };
            let e = ((got - &want).abs() / want).to_f64();
            let truth = if e == 0.0 { max } else { (-e.log10()).min(max) };
            let Some(d) = o["digits"].as_f64() else {
                // no digit claimed: only when the recomputation says why
                assert!(o["check_error"].is_string(), "{o}");
                continue;
            };
            eprintln!("{:?}: --check {d}, against mpmath {truth:.1}", &r[..8]);
            // the table carries 35 digits: beyond 34 it cannot tell
            assert!(
                d <= truth + 1.0 || truth >= max,
                "{d} digits claimed, {truth:.1} true"
            );
            if (d.min(max) - truth).abs() <= 1.0 {
                exact_enough += 1;
            }
        }
        // and the count is sharp on most rows (it is low where the recomputation loses digits:
        // H_0_1_4 at a = 1e14, b = 1 reports 12.3 of 15.4 true digits, the 117-bit route itself
        // being off by 5e-13 there)
        assert!(
            2 * exact_enough >= rows.len(),
            "{exact_enough} of {}",
            rows.len()
        );
    }
}

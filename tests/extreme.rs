//! The extreme-case catalogue reference/extreme.tsv, rerun in f64. Each value row's reference
//! is radcol's closed form at 384 bits, confirmed when the file was written by an independent
//! route named in its `provenance` column (256-bit semi-analytic quadrature for H, the power
//! series or 512 bits for Li₂, 448/512 bits and the 7-point rule at μ = 7 for the collocation
//! integral). Rows whose integral does not exist must give the typed error named in the file.
//! Every row must meet its bound: a catalogue regenerated with a row marked `exceeds` (f64
//! missing its documented bound) fails this test until the code is fixed or the bound is
//! documented as a known limit.

use radcol::verify::catalogue::{self, Row};

fn rows() -> Vec<Row> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/reference/extreme.tsv");
    catalogue::parse_tsv(&std::fs::read_to_string(path).expect("catalogue exists")).expect("parses")
}

fn check(r: &Row) -> Result<(), String> {
    let got = catalogue::eval_f64(&r.inputs);
    match r.expected.as_str() {
        "value" => {
            let v = got.map_err(|e| format!("{}: error {e}, expected a value", r.id))?;
            if !v.is_finite() {
                return Err(format!("{}: non-finite {v}", r.id));
            }
            let e = catalogue::f64_error(&r.inputs, &r.reference).ok_or("no score")?;
            if e <= r.f64_bound {
                Ok(())
            } else {
                Err(format!(
                    "{}: f64 error {e:.2e} > bound {:.0e}",
                    r.id, r.f64_bound
                ))
            }
        }
        "nan" => match got {
            Ok(v) if v.is_nan() => Ok(()),
            other => Err(format!("{}: expected NaN, got {other:?}", r.id)),
        },
        want => {
            let want = want.strip_prefix("error:").ok_or("bad expected")?;
            match got {
                Err(e) if e == want => Ok(()),
                other => Err(format!("{}: expected error {want}, got {other:?}", r.id)),
            }
        }
    }
}

#[test]
fn catalogue_rows_within_their_bound_or_typed_error() {
    let rows = rows();
    assert!(rows.len() >= 40, "{} rows", rows.len());
    let errs: Vec<String> = rows.iter().filter_map(|r| check(r).err()).collect();
    assert!(errs.is_empty(), "{errs:#?}");
    let marked: Vec<&str> = rows
        .iter()
        .filter(|r| r.status != "ok")
        .map(|r| r.id.as_str())
        .collect();
    assert!(marked.is_empty(), "rows marked as exceeding: {marked:?}");
}

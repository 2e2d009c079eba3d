//! `radcol viewfactor --batch`: exact view factors between pairs of planar convex polygons,
//! JSON lines in, JSON lines out, in order (see [`crate::viewfactor`] for the method).
//!
//! Input: `{"a": [[x,y,z], …], "b": [[x,y,z], …]}`, each polygon's vertices in order, its
//! normal the right-hand one of that order (the two normals facing each other).
//! Output: `{"f_ab": …, "f_ba": …, "bits": 53}` (f64; `bits` > 53 when the pair needed MPFR to
//! keep its error bound under 1e-13), `{"f_ab": "<digits>", "f_ba": "<digits>"}` with `--prec BITS`, or
//! `{"error": "<message>"}`; a bad line never stops the batch, and every line is answered
//! (a blank, non-UTF-8 or over-long one with an error: the batch driver of `validate::batch`).

use crate::precision::{Precision, Real};
use crate::viewfactor::{view_factors, view_factors_at};
use serde::Deserialize;
use serde_json::{Value, json};
use std::io::{BufRead, Write};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
}

/// One input line → one output object.
pub fn eval_line(line: &str, prec: Option<u32>) -> Value {
    let l: Line = match serde_json::from_str(line) {
        Ok(l) => l,
        Err(e) => {
            return json!({ "error": format!("bad input (want {{\"a\": [[x,y,z],…], \"b\": [[x,y,z],…]}}): {e}") });
        }
    };
    match prec {
        None => match view_factors(&l.a, &l.b) {
            Ok(f) => json!({ "f_ab": f.f_ab, "f_ba": f.f_ba, "bits": f.bits }),
            Err(e) => json!({ "error": e.to_string() }),
        },
        Some(bits) => {
            let _g = Precision::set(bits);
            match view_factors_at::<rug::Float>(&l.a, &l.b) {
                Ok((x, aa, ab)) => {
                    let x = Real::max(x, rug::Float::with_val(bits, 0));
                    json!({
                        "f_ab": (x.clone() / aa).to_decimal(),
                        "f_ba": (x / ab).to_decimal(),
                    })
                }
                Err(e) => json!({ "error": e.to_string() }),
            }
        }
    }
}

/// Answer every line of `input` on `out`, in order, through the one batch driver
/// (`validate::batch`): a blank, non-UTF-8 or over-long line gets an `{"error"}` line too.
pub fn run_batch<R: BufRead, W: Write>(
    input: R,
    out: W,
    prec: Option<u32>,
) -> std::io::Result<crate::validate::batch::Stats> {
    crate::validate::batch::run(input, out, |line| eval_line(line, prec))
}

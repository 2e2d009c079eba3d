//! `radcol collocate --batch`: JSON lines in, JSON lines out, in order.
//!
//! Input: {"p":[x,y,z],"np":[…],"tri":[[…],[…],[…]],"f":[…]} — the triangle's normal is
//! (v₁−v₀)×(v₂−v₀) normalised; `f` is optional: absent = 1 (analytic), 3 values = linear φ
//! (at v₀, v₁, v₂), 6 values = quadratic φ (v₀, v₁, v₂, then the midpoints of v₀v₁, v₁v₂,
//! v₂v₀). Linear and quadratic weights take the constant part analytically and the rest by
//! adaptive Gauss quadrature (J₂₀, J₀₂ are not available analytically yet), on a budget of
//! cells (`validate::limits`).
//! Output: {"value": <number>} or {"error": "<message>"}, one line per input line (blank and
//! non-UTF-8 lines included); a value is always finite and inside the integral's range
//! (`validate::bounds`).

use crate::validate::{self, Error, checked};
use serde::Deserialize;
use std::io::{BufRead, Write};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    p: [f64; 3],
    np: [f64; 3],
    tri: [[f64; 3]; 3],
    #[serde(default)]
    f: Option<Vec<f64>>,
}

/// Answer one line.
pub fn eval(line: &str) -> Result<f64, Error> {
    let l: Line = serde_json::from_str(line).map_err(|e| Error::Json(e.to_string()))?;
    checked::collocation(l.p, l.np, l.tri, l.f.as_deref())
}

/// Answer every line of `input` on `out` (see the module docs).
pub fn run_batch<R: BufRead, W: Write>(
    input: R,
    out: W,
) -> std::io::Result<validate::batch::Stats> {
    validate::batch::run(input, out, |line| match eval(line) {
        Ok(v) => serde_json::json!({ "value": v }),
        Err(e) => validate::batch::error_line(&e),
    })
}

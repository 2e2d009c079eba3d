//! `radcol collocate --batch`: JSON lines in, JSON lines out, in order.
//!
//! Input: {"p":\[x,y,z\],"np":[…],"tri":[[…],[…],[…]],"f":[…]} — the triangle's normal is
//! (v₁−v₀)×(v₂−v₀) normalised; `f` is optional: absent = 1 (analytic), 3 values = linear φ
//! (at v₀, v₁, v₂), 6 values = quadratic φ (v₀, v₁, v₂, then the midpoints of v₀v₁, v₁v₂,
//! v₂v₀). Linear and quadratic weights take the constant part analytically and the rest by
//! adaptive Gauss quadrature on a budget of cells (`validate::limits`; the closed-form
//! linear-weighted integrals of `collocation::linear` serve the degree-1 assembly; a quadratic
//! φ needs degree-3 moments).
//! Output: {"value": \<number>} or {"error": "\<message>"}, one line per input line (blank
//! and non-UTF-8 lines included); a value is always finite and inside the integral's range
//! (`validate::bounds`).

use crate::validate;
use std::io::{BufRead, Write};

/// Answer every line of `input` on `out` (see the module docs).
pub fn run_batch<R: BufRead, W: Write>(
    input: R,
    out: W,
) -> std::io::Result<validate::batch::Stats> {
    validate::batch::run(input, out, |line| {
        match validate::lines::collocate_line(line) {
            Ok(v) => serde_json::json!({ "value": v }),
            Err(e) => validate::batch::error_line(&e),
        }
    })
}

/// `radcol collocate --batch --prec BITS [--check]`: each value at BITS bits as a decimal
/// string with all its digits, {"value": "…"}, and with `check` its agreement with the
/// recomputation at BITS + 64 bits, {"value": "…", "digits": d}; plain and linear-weighted
/// lines (`validate::lines::collocate_prec_line`).
pub fn run_batch_prec<R: BufRead, W: Write>(
    input: R,
    out: W,
    bits: u32,
    check: bool,
) -> std::io::Result<validate::batch::Stats> {
    validate::batch::run(
        input,
        out,
        |line| match validate::lines::collocate_prec_line(line, bits, check) {
            Ok((v, Some(d))) => {
                serde_json::json!({ "value": v, "digits": (d * 10.0).round() / 10.0 })
            }
            Ok((v, None)) => serde_json::json!({ "value": v }),
            Err(e) => validate::batch::error_line(&e),
        },
    )
}

/// `radcol collocate --batch --check`: as [`run_batch`], with each value's agreement with
/// its recomputation at 53 + 64 bits: {"value": v, "digits": d} (`validate::lines`; plain
/// and linear-weighted lines).
pub fn run_batch_check<R: BufRead, W: Write>(
    input: R,
    out: W,
) -> std::io::Result<validate::batch::Stats> {
    validate::batch::run(
        input,
        out,
        |line| match validate::lines::collocate_check_line(line) {
            Ok((v, d)) => serde_json::json!({ "value": v, "digits": (d * 10.0).round() / 10.0 }),
            Err(e) => validate::batch::error_line(&e),
        },
    )
}

//! `radcol eval`: one H value from flags, or a batch of JSON lines on stdin (the lines are
//! parsed and answered by [`crate::validate::lines`]).
//!
//! Batch contract (scripts depend on it): one JSON object per input line, answered by one line
//! in order — `{"value": <number>}` in f64, `{"value": "<all digits>"}` with `--prec`, or
//! `{"error": "<message>"}`; a bad line never stops the batch.

use crate::kernels::Form;
pub use crate::validate::lines::{Num, eval_h_json, eval_li2_json, eval_line};
use std::io::{BufRead, Write};

/// Run a batch: read JSON lines from `input`, write one answer line per input line, in order
/// (blank, non-UTF-8 and over-long lines answered with an error: [`crate::validate::batch`]).
pub fn run_batch<R: BufRead, W: Write>(
    input: R,
    out: W,
    prec: Option<u32>,
    form: Form,
) -> std::io::Result<crate::validate::batch::Stats> {
    crate::validate::batch::run(input, out, |line| eval_line(line, prec, form))
}

//! `radcol eval`: one H value from flags, or a batch of JSON lines on stdin (the lines are
//! parsed and answered by [`crate::validate::lines`]).
//!
//! Batch contract (scripts depend on it): one JSON object per input line, answered by one line
//! in order — `{"value": <number>}` in f64, `{"value": "<all digits>"}` with `--prec`, or
//! `{"error": "<message>"}`; a bad line never stops the batch. With `--check`, each answer
//! also carries `"digits"`: the decimal digits on which it agrees with the same line
//! recomputed at 53 + 64 bits (f64) or P + 64 bits (`--prec P`); for Li₂ the fewer of the real
//! and imaginary parts' (relative to |Li₂|); `"digits": null` with `"check_error"` when the
//! recomputation has no value (its work limit). Decimal-string inputs are parsed again at the
//! higher precision, so the digits are those of the integral of the decimal inputs.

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

/// Bits of the recomputation behind `--check` at precision `prec` (None: f64).
pub fn check_bits(prec: Option<u32>) -> u32 {
    prec.unwrap_or(53) + 64
}

/// A JSON number or decimal string as a Float at `bits`.
fn as_float(v: &serde_json::Value, bits: u32) -> Option<rug::Float> {
    match v {
        serde_json::Value::Number(n) => n.as_f64().map(|x| rug::Float::with_val(bits, x)),
        serde_json::Value::String(s) => rug::Float::parse(s)
            .ok()
            .map(|p| rug::Float::with_val(bits, p)),
        _ => None,
    }
}

/// Digits on which `answer` agrees with `reference` (two answers of [`eval_line`]), at most
/// the digits of `bits`; None when either has no value.
fn agreeing(answer: &serde_json::Value, reference: &serde_json::Value, bits: u32) -> Option<f64> {
    let hi = bits + 64;
    let max = f64::from(bits) * std::f64::consts::LOG10_2;
    let pairs: Vec<(rug::Float, rug::Float)> = if let Some(v) = answer.get("value") {
        vec![(as_float(v, hi)?, as_float(reference.get("value")?, hi)?)]
    } else {
        ["re", "im"]
            .iter()
            .map(|k| {
                Some((
                    as_float(answer.get(*k)?, hi)?,
                    as_float(reference.get(*k)?, hi)?,
                ))
            })
            .collect::<Option<_>>()?
    };
    let mut scale = rug::Float::with_val(hi, 0);
    for (_, r) in &pairs {
        scale = scale.max(&rug::Float::with_val(hi, r.abs_ref()));
    }
    let mut err = rug::Float::with_val(hi, 0);
    for (a, r) in &pairs {
        err = err.max(&rug::Float::with_val(hi, a - r).abs());
    }
    Some(if err.is_zero() {
        max
    } else if scale.is_zero() {
        0.0
    } else {
        (-(err / scale).to_f64().log10()).clamp(0.0, max)
    })
}

/// `radcol eval --batch --check`: [`run_batch`] with each answer's "digits" (module docs).
pub fn run_batch_check<R: BufRead, W: Write>(
    input: R,
    out: W,
    prec: Option<u32>,
    form: Form,
) -> std::io::Result<crate::validate::batch::Stats> {
    let bits = prec.unwrap_or(53);
    crate::validate::batch::run(input, out, |line| {
        let mut a = eval_line(line, prec, form);
        if a.get("error").is_some() {
            return a;
        }
        let r = eval_line(line, Some(check_bits(prec)), form);
        if let Some(e) = r.get("error") {
            // the recomputation has no value (e.g. its work limit): no digit is checked
            a["digits"] = serde_json::Value::Null;
            a["check_error"] = e.clone();
            return a;
        }
        match agreeing(&a, &r, bits) {
            Some(d) => a["digits"] = ((d * 10.0).round() / 10.0).into(),
            None => {
                a["digits"] = serde_json::Value::Null;
            }
        }
        a
    })
}

//! `radcol eval`: one H value from flags, or a batch of JSON lines on stdin.
//!
//! Batch contract (scripts depend on it): one JSON object per input line, answered by one line
//! in order — `{"value": <number>}` in f64, `{"value": "<all digits>"}` with `--prec`, or
//! `{"error": "<message>"}`; a bad line never stops the batch.

use crate::kernels::{self, Form, HError, Query};
use crate::precision::{Complex, Precision, Real};
use crate::special::li2;
use rug::Float;
use serde_json::{Map, Value, json};
use std::io::{BufRead, Write};

/// Evaluate H_{m,n,p} at the given inputs, in f64 or at `prec` bits; the value as JSON.
pub fn eval_h_json(
    m: u32,
    n: u32,
    p: u32,
    inputs: [Num; 5],
    prec: Option<u32>,
    form: Form,
) -> Result<Value, String> {
    match prec {
        None => {
            let [a, b, x, y, z] = inputs.map(|v| v.as_f64());
            let v =
                kernels::h(m, n, p, &Query::new(a, b, x, y, z), form).map_err(|e| e.to_string())?;
            if !v.is_finite() {
                return Err(format!("the result overflowed f64 ({v}); use --prec"));
            }
            Ok(json!(v))
        }
        Some(bits) => {
            let _g = Precision::set(bits);
            let mut vals = Vec::with_capacity(5);
            for v in inputs {
                vals.push(
                    v.as_mp()
                        .ok_or_else(|| format!("cannot parse '{}' as a number", v.text()))?,
                );
            }
            let [a, b, x, y, z]: [Float; 5] = vals.try_into().expect("five inputs");
            let v = kernels::h(m, n, p, &Query::new(a, b, x, y, z), form)
                .map_err(|e: HError| e.to_string())?;
            Ok(json!(v.to_decimal()))
        }
    }
}

/// A numeric input as given: a JSON number, or a decimal string (exact at high precision).
#[derive(Clone, Debug)]
pub enum Num {
    F64(f64),
    Text(String),
}

impl Num {
    pub fn as_f64(&self) -> f64 {
        match self {
            Num::F64(v) => *v,
            Num::Text(s) => s.trim().parse().unwrap_or(f64::NAN),
        }
    }
    pub fn as_mp(&self) -> Option<Float> {
        match self {
            Num::F64(v) => Some(<Float as Real>::from_f64(*v)),
            Num::Text(s) => <Float as Real>::parse_decimal(s),
        }
    }
    fn text(&self) -> String {
        match self {
            Num::F64(v) => v.to_string(),
            Num::Text(s) => s.clone(),
        }
    }
}

const H_FIELDS: [&str; 8] = ["m", "n", "p", "a", "b", "x", "y", "z"];

fn field_u32(obj: &Map<String, Value>, k: &str) -> Result<u32, String> {
    let v = obj.get(k).ok_or_else(|| format!("missing field '{k}'"))?;
    v.as_u64()
        .and_then(|u| u32::try_from(u).ok())
        .ok_or_else(|| format!("field '{k}' must be a non-negative integer (got {v})"))
}

fn field_num(obj: &Map<String, Value>, k: &str) -> Result<Num, String> {
    match obj.get(k) {
        None => Err(format!("missing field '{k}'")),
        Some(Value::Number(n)) => n
            .as_f64()
            .map(Num::F64)
            .ok_or_else(|| format!("field '{k}' is not a finite number")),
        Some(Value::String(s)) => Ok(Num::Text(s.clone())),
        Some(other) => Err(format!(
            "field '{k}' must be a number or a decimal string (got {other})"
        )),
    }
}

/// Answer one batch line.
pub fn eval_line(line: &str, prec: Option<u32>, form: Form) -> Value {
    let result = (|| -> Result<Answer, String> {
        let v: Value = serde_json::from_str(line).map_err(|e| format!("not valid JSON: {e}"))?;
        let obj = v.as_object().ok_or("each line must be a JSON object")?;
        if let Some(f) = obj.get("fn") {
            if f.as_str() != Some("li2") {
                return Err(format!(
                    "unknown function {f} (expected \"li2\", or omit \"fn\" for an H function)"
                ));
            }
            if let Some(k) = obj.keys().find(|k| !LI2_FIELDS.contains(&k.as_str())) {
                return Err(format!(
                    "unknown field '{k}' (expected {})",
                    LI2_FIELDS.join(", ")
                ));
            }
            return Ok(Answer::Bare(eval_li2_json(
                &field_num(obj, "re")?,
                &field_num(obj, "im")?,
                prec,
            )?));
        }
        if let Some(k) = obj.keys().find(|k| !H_FIELDS.contains(&k.as_str())) {
            return Err(format!(
                "unknown field '{k}' (expected {})",
                H_FIELDS.join(", ")
            ));
        }
        let (m, n, p) = (
            field_u32(obj, "m")?,
            field_u32(obj, "n")?,
            field_u32(obj, "p")?,
        );
        let inputs = [
            field_num(obj, "a")?,
            field_num(obj, "b")?,
            field_num(obj, "x")?,
            field_num(obj, "y")?,
            field_num(obj, "z")?,
        ];
        eval_h_json(m, n, p, inputs, prec, form).map(Answer::Value)
    })();
    match result {
        Ok(Answer::Value(v)) => json!({ "value": v }),
        Ok(Answer::Bare(v)) => v,
        Err(e) => json!({ "error": e }),
    }
}

/// What a batch line answers: an H value (wrapped as {"value": ...}) or an object as it is.
enum Answer {
    Value(Value),
    Bare(Value),
}

const LI2_FIELDS: [&str; 3] = ["fn", "re", "im"];

/// Li₂(re + i·im) as {"re": ..., "im": ...}: numbers in f64, strings with all digits at `prec`
/// bits.
pub fn eval_li2_json(re: &Num, im: &Num, prec: Option<u32>) -> Result<Value, String> {
    let parse_err = |v: &Num| format!("cannot parse '{}' as a number", v.text());
    match prec {
        None => {
            let (r, i) = (re.as_f64(), im.as_f64());
            for (v, n) in [(r, re), (i, im)] {
                if !v.is_finite() {
                    return Err(format!("'{}' is not a finite number", n.text()));
                }
            }
            let w = li2(&Complex::new(r, i));
            if !w.is_finite() {
                return Err(format!("Li₂ has no finite value at {r} + {i}i"));
            }
            Ok(json!({ "re": w.re, "im": w.im }))
        }
        Some(bits) => {
            let _g = Precision::set(bits);
            let r = re.as_mp().ok_or_else(|| parse_err(re))?;
            let i = im.as_mp().ok_or_else(|| parse_err(im))?;
            if !(Real::is_finite(&r) && Real::is_finite(&i)) {
                return Err("the argument is not a finite number".to_string());
            }
            let w = li2(&Complex::new(r, i));
            if !w.is_finite() {
                return Err("Li₂ has no finite value at this argument".to_string());
            }
            Ok(json!({ "re": w.re.to_decimal(), "im": w.im.to_decimal() }))
        }
    }
}

/// Run a batch: read JSON lines from `input`, write one answer line per non-empty input line.
pub fn run_batch<R: BufRead, W: Write>(
    input: R,
    mut out: W,
    prec: Option<u32>,
    form: Form,
) -> std::io::Result<usize> {
    let mut count = 0;
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        writeln!(out, "{}", eval_line(&line, prec, form))?;
        count += 1;
    }
    out.flush()?;
    Ok(count)
}

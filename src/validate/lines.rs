//! The batch lines of `radcol eval --batch` and `radcol collocate --batch`, parsed and
//! answered through the checks of [`crate::validate`] (the command line only reads and writes
//! the lines, through [`crate::validate::batch`]).
//!
//! Batch contract (scripts depend on it): one JSON object per input line, answered by one line
//! in order — `{"value": <number>}` in f64, `{"value": "<all digits>"}` with `--prec`, or
//! `{"error": "<message>"}`; a bad line never stops the batch.

use crate::kernels::Form;
use crate::precision::{Complex, Precision, Real};
use crate::special::li2;
use crate::validate::{self, Error, checked};
use rug::Float;
use serde::Deserialize;
use serde_json::{Map, Value, json};

/// Evaluate H_{m,n,p} at the given inputs, in f64 or at `prec` bits, through the checks of
/// [`crate::validate`]; the value as JSON.
pub fn eval_h_json(
    m: u64,
    n: u64,
    p: u64,
    inputs: [Num; 5],
    prec: Option<u32>,
    form: Form,
) -> Result<Value, Error> {
    const NAMES: [&str; 5] = ["a", "b", "x", "y", "z"];
    match prec {
        None => {
            let mut q = [0.0; 5];
            for ((v, name), slot) in inputs.iter().zip(NAMES).zip(&mut q) {
                *slot = v.as_f64().ok_or_else(|| {
                    Error::field(name, format!("cannot parse '{}' as a number", v.text()))
                })?;
            }
            Ok(json!(checked::h(m, n, p, q, form)?))
        }
        Some(bits) => {
            let bits = validate::precision(bits as u64)?;
            let _g = Precision::set(bits);
            let mut vals = Vec::with_capacity(5);
            for (v, name) in inputs.iter().zip(NAMES) {
                vals.push(v.as_mp().ok_or_else(|| {
                    Error::field(name, format!("cannot parse '{}' as a number", v.text()))
                })?);
            }
            let q: [Float; 5] = vals.try_into().expect("five inputs");
            Ok(json!(checked::h_mp(m, n, p, q, form)?.to_decimal()))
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
    /// The value in f64 (`None` for text that is not a number).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Num::F64(v) => Some(*v),
            Num::Text(s) => s.trim().parse().ok(),
        }
    }
    pub fn as_mp(&self) -> Option<Float> {
        match self {
            Num::F64(v) => Some(<Float as Real>::from_f64(*v)),
            Num::Text(s) => <Float as Real>::parse_decimal(s),
        }
    }
    /// The input as shown in a message (at most 40 characters of a text).
    fn text(&self) -> String {
        match self {
            Num::F64(v) => v.to_string(),
            Num::Text(s) => s.chars().take(40).collect(),
        }
    }
}

const H_FIELDS: [&str; 8] = ["m", "n", "p", "a", "b", "x", "y", "z"];

fn field_index(obj: &Map<String, Value>, k: &str) -> Result<u64, Error> {
    let v = obj
        .get(k)
        .ok_or_else(|| Error::MissingField(k.to_string()))?;
    v.as_u64().ok_or_else(|| {
        let shown: String = v.to_string().chars().take(40).collect();
        Error::field(k, format!("must be a non-negative integer (got {shown})"))
    })
}

fn field_num(obj: &Map<String, Value>, k: &str) -> Result<Num, Error> {
    match obj.get(k) {
        None => Err(Error::MissingField(k.to_string())),
        Some(Value::Number(n)) => n
            .as_f64()
            .map(Num::F64)
            .ok_or_else(|| Error::field(k, "not a finite number")),
        Some(Value::String(s)) => Ok(Num::Text(s.clone())),
        Some(other) => {
            let shown: String = other.to_string().chars().take(40).collect();
            Err(Error::field(
                k,
                format!("must be a number or a decimal string (got {shown})"),
            ))
        }
    }
}

/// Answer one batch line.
pub fn eval_line(line: &str, prec: Option<u32>, form: Form) -> Value {
    let result = (|| -> Result<Answer, Error> {
        let v: Value = serde_json::from_str(line).map_err(|e| Error::Json(e.to_string()))?;
        let obj = v
            .as_object()
            .ok_or_else(|| Error::Json("each line must be a JSON object".into()))?;
        if let Some(f) = obj.get("fn") {
            if f.as_str() != Some("li2") {
                let shown: String = f.to_string().chars().take(40).collect();
                return Err(Error::field(
                    "fn",
                    format!(
                        "unknown function {shown} (expected \"li2\", or omit \"fn\" for an H function)"
                    ),
                ));
            }
            if let Some(k) = obj.keys().find(|k| !LI2_FIELDS.contains(&k.as_str())) {
                return Err(Error::UnknownField {
                    field: k.chars().take(40).collect(),
                    expected: LI2_FIELDS.join(", "),
                });
            }
            return Ok(Answer::Bare(eval_li2_json(
                &field_num(obj, "re")?,
                &field_num(obj, "im")?,
                prec,
            )?));
        }
        if let Some(k) = obj.keys().find(|k| !H_FIELDS.contains(&k.as_str())) {
            return Err(Error::UnknownField {
                field: k.chars().take(40).collect(),
                expected: H_FIELDS.join(", "),
            });
        }
        let (m, n, p) = (
            field_index(obj, "m")?,
            field_index(obj, "n")?,
            // p defaults to 4, as in `radcol eval h`
            if obj.contains_key("p") {
                field_index(obj, "p")?
            } else {
                4
            },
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
        Err(e) => validate::batch::error_line(&e),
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
pub fn eval_li2_json(re: &Num, im: &Num, prec: Option<u32>) -> Result<Value, Error> {
    let parse_err =
        |v: &Num, k: &str| Error::field(k, format!("cannot parse '{}' as a number", v.text()));
    match prec {
        None => {
            let r = re.as_f64().ok_or_else(|| parse_err(re, "re"))?;
            let i = im.as_f64().ok_or_else(|| parse_err(im, "im"))?;
            validate::f64_input("re", r)?;
            validate::f64_input("im", i)?;
            let w = li2(&Complex::new(r, i));
            if !w.is_finite() {
                return Err(Error::Impossible {
                    value: format!("{} + {}i", w.re, w.im),
                    range: "finite numbers".into(),
                    why: format!("Li₂ has no finite f64 value at {r} + {i}i"),
                });
            }
            Ok(json!({ "re": w.re, "im": w.im }))
        }
        Some(bits) => {
            let bits = validate::precision(bits as u64)?;
            let _g = Precision::set(bits);
            let r = re.as_mp().ok_or_else(|| parse_err(re, "re"))?;
            let i = im.as_mp().ok_or_else(|| parse_err(im, "im"))?;
            validate::mp_input("re", &r)?;
            validate::mp_input("im", &i)?;
            let w = li2(&Complex::new(r, i));
            if !w.is_finite() {
                return Err(Error::Impossible {
                    value: "a non-finite number".into(),
                    range: "finite numbers".into(),
                    why: "Li₂ has no finite value at this argument".into(),
                });
            }
            Ok(json!({ "re": w.re.to_decimal(), "im": w.im.to_decimal() }))
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CollocateLine {
    p: [f64; 3],
    np: [f64; 3],
    tri: [[f64; 3]; 3],
    #[serde(default)]
    f: Option<Vec<f64>>,
}

/// Answer one `radcol collocate` line: {"p":[..],"np":[..],"tri":[[..],[..],[..]],"f":[..]}.
pub fn collocate_line(line: &str) -> Result<f64, Error> {
    let l: CollocateLine = serde_json::from_str(line).map_err(|e| Error::Json(e.to_string()))?;
    checked::collocation(l.p, l.np, l.tri, l.f.as_deref())
}

/// Bits of the recomputation behind `--check` for f64 values: 53 + 64.
pub const CHECK_BITS: u32 = 117;

/// Decimal digits on which `got` and `reference` agree: −log₁₀ of their relative difference,
/// at most 17 (an f64 carries no more), and 17 when they are equal.
pub fn agreeing_digits(got: f64, reference: &Float) -> f64 {
    if reference.is_zero() {
        return if got == 0.0 { 17.0 } else { 0.0 };
    }
    let d = (Float::with_val(reference.prec(), got) - reference).abs() / reference.clone().abs();
    if d.is_zero() {
        17.0
    } else {
        (-d.to_f64().log10()).clamp(0.0, 17.0)
    }
}

/// The weight of a collocate line for the multiple-precision routes: None (φ = 1) or the
/// three vertex values of a linear φ; a quadratic φ has no multiple-precision route (its
/// closed form would need degree-3 moments) and gets an error naming the field.
fn mp_weight(f: Option<&[f64]>) -> Result<Option<[f64; 3]>, Error> {
    match f {
        None => Ok(None),
        Some([w]) if *w == 1.0 => Ok(None),
        Some([a, b, c]) => Ok(Some([*a, *b, *c])),
        Some(_) => Err(Error::field(
            "f",
            "--prec and --check recompute plain and linear-weighted integrals only (a quadratic weight has no multiple-precision route)",
        )),
    }
}

/// ∫_Δ G φ at the current MPFR precision through the kernel-based routes (plain: the star
/// or the altitude split; linear φ: the closed-form moments ∫ G λ_k of `collocation::linear`).
fn collocation_mp(l: &CollocateLine, w: Option<[f64; 3]>) -> Result<Float, Error> {
    let bits = <Float as Real>::precision_bits();
    let lift = |a: &[f64; 3]| -> [Float; 3] { a.map(|c| Float::with_val(bits, c)) };
    let t = crate::collocation::Triangle::<Float>::from_vertices([
        lift(&l.tri[0]),
        lift(&l.tri[1]),
        lift(&l.tri[2]),
    ])?;
    let (p, np) = (lift(&l.p), lift(&l.np));
    Ok(match w {
        None => crate::collocation::integral(&p, &np, &t)?,
        Some(f) => crate::collocation::linear::lambda_moments(&p, &np, &t)?.apply(&lift(&f)),
    })
}

/// `radcol collocate --batch --check` for one line: the f64 value and the digits on which it
/// agrees with the same integral recomputed at [`CHECK_BITS`] bits (multiple precision, so
/// through the kernel-based routes, none of the f64-only ones; a linear weight through the
/// closed-form moments, while the f64 value takes the adaptive quadrature). Quadratic weights
/// are not checked: an error says so.
pub fn collocate_check_line(line: &str) -> Result<(f64, f64), Error> {
    let l: CollocateLine = serde_json::from_str(line).map_err(|e| Error::Json(e.to_string()))?;
    let w = mp_weight(l.f.as_deref())?;
    let v = checked::collocation(l.p, l.np, l.tri, l.f.as_deref())?;
    let _g = Precision::set(CHECK_BITS);
    let r = collocation_mp(&l, w)?;
    Ok((v, agreeing_digits(v, &r)))
}

/// `radcol collocate --batch --prec BITS [--check]` for one line: the integral at BITS bits
/// (all its digits, as a decimal string) and, with `check`, the decimal digits on which it
/// agrees with the same integral at BITS + 64 bits (at most the digits BITS carries).
pub fn collocate_prec_line(
    line: &str,
    bits: u32,
    check: bool,
) -> Result<(String, Option<f64>), Error> {
    let l: CollocateLine = serde_json::from_str(line).map_err(|e| Error::Json(e.to_string()))?;
    let w = mp_weight(l.f.as_deref())?;
    // the f64 path validates the inputs (finite, a triangle, not singular) with its messages
    checked::collocation(l.p, l.np, l.tri, l.f.as_deref())?;
    let v = {
        let _g = Precision::set(bits);
        collocation_mp(&l, w)?
    };
    let digits = if check {
        let _g = Precision::set(bits + 64);
        let r = collocation_mp(&l, w)?;
        let max = f64::from(bits) * std::f64::consts::LOG10_2;
        let d = if r.is_zero() {
            if v.is_zero() { max } else { 0.0 }
        } else {
            let e = (Float::with_val(bits + 64, &v) - &r).abs() / r.clone().abs();
            if e.is_zero() {
                max
            } else {
                (-e.to_f64().log10()).clamp(0.0, max)
            }
        };
        Some(d)
    } else {
        None
    };
    Ok((v.to_decimal(), digits))
}

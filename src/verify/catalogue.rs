//! The catalogue of stiff and extreme cases, `reference/extreme.tsv`: for each hand-picked
//! input (H functions of eq. 49, Li₂ of eqs. 70–80, the collocation integral (84)) why it is
//! hard, what radcol must do (a value, with its 384-bit reference and an independent check, or
//! the typed error where the integral does not exist), and the documented f64 bound.
//!
//! Written by `radcol sweep --write-catalogue reference/extreme.tsv`; read back by
//! tests/extreme.rs, which reruns every row in f64.
//!
//! Independent checks recorded in `provenance`: H by the semi-analytic quadrature of
//! [`crate::verify::hquad`] at 256 bits; Li₂ by the
//! defining power series at 384 bits (|z| < 0.9), else by radcol's Li₂ at 512 bits; the
//! collocation integral by the closed form at 448 and 512 bits and the 7-point rule at μ = 7.

use super::methods::{self, Case, Kernel, Method, REF_BITS, Val};
use crate::collocation::{self, Triangle};
use crate::kernels::{self, Form, Query};
use crate::precision::{Complex, Precision, Real};
use rug::Float;
use serde_json::{Value, json};

/// f64 bounds the library documents (relative; collocation: relative to max(|I|, π/10)).
pub const BOUND_H: f64 = 1e-14;
pub const BOUND_H_HARD: f64 = 2e-13;
pub const BOUND_H_HIGHER: f64 = 5e-14;
pub const BOUND_LI2: f64 = 1e-15;
pub const BOUND_COLLOC: f64 = 1e-14;

/// One catalogue row.
#[derive(Clone, Debug)]
pub struct Row {
    pub id: String,
    pub kernel: String,
    /// JSON object: {"m","n","p","a","b","x","y","z"} | {"re","im"} | {"p","np","tri","nq"}.
    pub inputs: Value,
    pub why: String,
    /// "value", "nan" or "error:\<Variant>".
    pub expected: String,
    pub reference: String,
    pub provenance: String,
    pub f64_bound: f64,
    pub f64_measured: f64,
    /// "ok", or "exceeds" when the f64 result misses its bound today (kept, not hidden).
    pub status: String,
}

struct Spec {
    id: &'static str,
    why: &'static str,
    input: Value,
}

fn h(id: &'static str, why: &'static str, mnp: (u32, u32, u32), v: [f64; 5]) -> Spec {
    Spec {
        id,
        why,
        input: json!({"m": mnp.0, "n": mnp.1, "p": mnp.2, "a": v[0], "b": v[1], "x": v[2], "y": v[3], "z": v[4]}),
    }
}

fn specs() -> Vec<Spec> {
    let t = 1.0 / 3.0;
    let e3 = 3f64.sqrt() / 2.0;
    let tri = json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.8, 0.0]]);
    let c = |id, why, p: [f64; 3], np: [f64; 3], tri: &Value| Spec {
        id,
        why,
        input: json!({"p": p, "np": np, "tri": tri, "nq": [0.0, 0.0, 1.0]}),
    };
    let mut v = vec![
        h(
            "h00-z1e-14-centroid",
            "z → 0 inside: 1/z² terms cancel in the paper form",
            (0, 0, 4),
            [2.0, 1.0, 4.0 * t, t, 2e-14],
        ),
        h(
            "h11-z1e-14-centroid",
            "z → 0 inside, first moments",
            (1, 1, 4),
            [2.0, 1.0, 4.0 * t, t, 2e-14],
        ),
        h(
            "h00-on-edge-z1e-12",
            "P over an edge at z = 1e-12: log singularity of the edge term",
            (0, 0, 4),
            [2.0, 1.0, 1.0, 0.0, 1e-12],
        ),
        h(
            "h01-vertex-z1e-12",
            "P over the small-angle vertex",
            (0, 1, 4),
            [2.0, 1.0, 0.0, 0.0, 1e-12],
        ),
        h(
            "h10-ext-z0",
            "z = 0 on an edge's extension: the edge term is a limit",
            (1, 0, 4),
            [2.0, 1.0, 3.0, 0.0, 0.0],
        ),
        h(
            "h00-near-vertex-out",
            "1e-6 outside a vertex at z = 0",
            (0, 0, 4),
            [2.0, 1.0, -1e-6, 0.0, 0.0],
        ),
        h(
            "h00-thin-1e-8",
            "needle b/a = 1e-8 seen from above its middle",
            (0, 0, 4),
            [1.0, 1e-8, 0.5, 2.5e-9, 1e-9],
        ),
        h(
            "h11-thin-1e-8-beside",
            "needle b/a = 1e-8, P beside it in its plane",
            (1, 1, 4),
            [1.0, 1e-8, 0.5, -0.1, 0.0],
        ),
        h(
            "h01-hard-region",
            "P outside a thin-ish triangle within two widths (documented hard region)",
            (0, 1, 4),
            [
                0.5682269243822732,
                0.03711637181797272,
                0.044677429202892006,
                -0.068562174591988,
                3.102782200560553e-8,
            ],
        ),
        h(
            "h00-far-1e6",
            "P 1e6 sizes away: far field",
            (0, 0, 4),
            [2.0, 1.0, 1e6, 3e5, 1.0],
        ),
        h(
            "h11-far-1e4-z0",
            "P 1e4 sizes away in the plane: H_{1,1} − x·H_{0,1} cancels",
            (1, 1, 4),
            [2.0, 1.0, 2e4, -1e4, 0.0],
        ),
        h(
            "h00-scale-1e150",
            "every length 1e150: squares overflow unless scaled",
            (0, 0, 4),
            [2e150, 1e150, 4e150 / 3.0, 1e150 / 3.0, 1e150],
        ),
        h(
            "h10-scale-1e150",
            "every length 1e150, first moment",
            (1, 0, 4),
            [2e150, 1e150, 4e150 / 3.0, 1e150 / 3.0, 1e150],
        ),
        h(
            "h11-scale-1e-150",
            "every length 1e-150: squares underflow unless scaled",
            (1, 1, 4),
            [2e-150, 1e-150, 4e-150 / 3.0, 1e-150 / 3.0, 1e-150],
        ),
        h(
            "h22-z1e-12-inside",
            "recursion (Lemma 4.2) at z → 0 inside",
            (2, 2, 4),
            [2.0, 1.0, 4.0 * t, t, 1e-12],
        ),
        h(
            "h40-thin",
            "recursion on a needle b/a = 1e-6",
            (4, 0, 4),
            [1.0, 1e-6, 0.5, 2.5e-7, 1e-7],
        ),
        h(
            "h04-far",
            "recursion far away: cancellation of the ξ-powers",
            (0, 4, 4),
            [2.0, 1.0, 30.0, 12.0, 0.5],
        ),
        h(
            "h002-z0-outside",
            "H_{0,0,2} by Li₂ at z = 0 beside the triangle",
            (0, 0, 2),
            [2.0, 1.0, 3.0, -1.0, 0.0],
        ),
        h(
            "h002-z1e-12-centroid",
            "H_{0,0,2} with z → 0 inside (log singularity)",
            (0, 0, 2),
            [2.0, 1.0, 4.0 * t, t, 1e-12],
        ),
        h(
            "h112-thin",
            "H_{1,1,2} on a needle",
            (1, 1, 2),
            [1.0, 1e-7, 0.5, 2.5e-8, 1e-8],
        ),
        h(
            "err-singular",
            "z = 0 with P inside: the integral diverges",
            (0, 0, 4),
            [2.0, 1.0, 1.0, 0.2, 0.0],
        ),
        h(
            "err-singular-vertex",
            "z = 0 at a vertex",
            (1, 1, 4),
            [2.0, 1.0, 2.0, 1.0, 0.0],
        ),
        h(
            "err-zero-area",
            "a = 0: zero-area triangle",
            (0, 0, 4),
            [0.0, 1.0, 1.0, 1.0, 1.0],
        ),
        h(
            "err-negative-z",
            "z < 0",
            (0, 0, 4),
            [2.0, 1.0, 1.0, 1.0, -1.0],
        ),
        h(
            "err-unsupported",
            "H_{3,2,4}: m + n = 5 not implemented",
            (3, 2, 4),
            [2.0, 1.0, 1.0, 1.0, 1.0],
        ),
        Spec {
            id: "err-nan",
            why: "NaN input",
            input: json!({"m": 0, "n": 0, "p": 4, "a": 2.0, "b": 1.0, "x": "NaN", "y": 0.0, "z": 1.0}),
        },
        Spec {
            id: "li2-one",
            why: "z = 1: Li₂ = π²/6, log singularity of the derivative",
            input: json!({"re": 1.0, "im": 0.0}),
        },
        Spec {
            id: "li2-near-one",
            why: "z = 1 + 1e-12 i: next to the branch point",
            input: json!({"re": 1.0, "im": 1e-12}),
        },
        Spec {
            id: "li2-cut",
            why: "z = 1 + 1e-15 on the cut (limit from below)",
            input: json!({"re": 1.0 + 1e-15, "im": 0.0}),
        },
        Spec {
            id: "li2-e-ipi3",
            why: "z = e^{iπ/3}: where the classical regions meet",
            input: json!({"re": 0.5, "im": e3}),
        },
        Spec {
            id: "li2-074",
            why: "z ≈ 0.74: π²/6 cancels in the reflection",
            input: json!({"re": 0.74, "im": 1e-9}),
        },
        Spec {
            id: "li2-big",
            why: "|z| = 1e10 on the negative axis: inversion",
            input: json!({"re": -1e10, "im": 0.0}),
        },
        Spec {
            id: "li2-tiny",
            why: "|z| = 1e-300: Li₂ ≈ z",
            input: json!({"re": 1e-300, "im": -1e-300}),
        },
        Spec {
            id: "li2-nan",
            why: "NaN input: documented NaN result",
            input: json!({"re": "NaN", "im": 0.0}),
        },
        c(
            "col-facing-z1e-12",
            "p 1e-12 over the centroid, facing: I → π",
            [13.0 / 30.0, 0.8 / 3.0, 1e-12],
            [0.0, 0.0, -1.0],
            &tri,
        ),
        c(
            "col-grazing",
            "p beside Δ in its plane lifted 1e-9, n_p along the plane: I → 0",
            [-0.5, 0.4, 1e-9],
            [1.0, 0.0, 0.0],
            &tri,
        ),
        c(
            "col-clipped",
            "tangent plane of p cuts Δ: clipped to a quadrilateral",
            [13.0 / 30.0, 0.8 / 3.0, 0.1],
            [0.9578262852211513, 0.0, -0.28734788556634544],
            &tri,
        ),
        c(
            "col-right",
            "right triangle: foot of the altitude at an end point (type D)",
            [0.6, 0.2, 0.05],
            [0.0, 0.0, -1.0],
            &json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.6, 0.0]]),
        ),
        c(
            "col-nearly-right",
            "foot of the altitude 1e-12 from an end point",
            [0.6, 0.2, 0.05],
            [0.0, 0.0, -1.0],
            &json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.999999999999, 0.6, 0.0]]),
        ),
        c(
            "col-thin",
            "needle of width 1e-8",
            [0.5, 0.0, 1e-3],
            [0.0, 0.0, -1.0],
            &json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-8, 0.0]]),
        ),
        c(
            "col-offset-1e6",
            "Δ 1e6 sizes from the origin",
            [1e6 + 13.0 / 30.0, -7e5 + 0.8 / 3.0, 3e5 + 0.5],
            [0.0, 0.0, -1.0],
            &json!([
                [1e6, -7e5, 3e5],
                [1e6 + 1.0, -7e5, 3e5],
                [1e6 + 0.3, -7e5 + 0.8, 3e5]
            ]),
        ),
        c(
            "col-far",
            "p 100 sizes away: far-field Gauss rule",
            [60.0, 80.0, 1.0],
            [-0.6, -0.8, 0.0],
            &tri,
        ),
        c(
            "err-col-singular",
            "p in the closed triangle: diverges",
            [0.4, 0.2, 0.0],
            [0.0, 0.0, -1.0],
            &tri,
        ),
        c(
            "err-col-degenerate",
            "collinear vertices: zero area",
            [0.4, 0.2, 1.0],
            [0.0, 0.0, -1.0],
            &json!([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]),
        ),
        c(
            "err-col-normal",
            "n_p = 0",
            [0.4, 0.2, 1.0],
            [0.0, 0.0, 0.0],
            &tri,
        ),
    ];
    v.push(Spec {
        id: "err-col-nan",
        why: "NaN coordinate",
        input: json!({"p": ["NaN", 0.2, 1.0], "np": [0.0, 0.0, -1.0], "tri": tri, "nq": [0.0, 0.0, 1.0]}),
    });
    v
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) if s == "NaN" => f64::NAN,
        other => other.as_f64().expect("number"),
    }
}

fn v3(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("array of 3");
    [num(&a[0]), num(&a[1]), num(&a[2])]
}

/// The kernel a row's inputs belong to.
pub fn kernel_of(inp: &Value) -> Kernel {
    if let Some(m) = inp.get("m") {
        Kernel::H {
            m: m.as_u64().expect("m") as u32,
            n: inp["n"].as_u64().expect("n") as u32,
            p: inp["p"].as_u64().expect("p") as u32,
        }
    } else if inp.get("re").is_some() {
        Kernel::Li2
    } else {
        Kernel::Colloc
    }
}

/// Run a row's inputs in f64: Ok(value as a grid case + f64 value), or Err(variant name).
pub fn eval_f64(inp: &Value) -> Result<f64, String> {
    match kernel_of(inp) {
        Kernel::H { m, n, p } => {
            let q = Query::new(
                num(&inp["a"]),
                num(&inp["b"]),
                num(&inp["x"]),
                num(&inp["y"]),
                num(&inp["z"]),
            );
            kernels::h(m, n, p, &q, Form::Stable).map_err(variant)
        }
        Kernel::Li2 => {
            let w = crate::special::li2::li2(&Complex::new(num(&inp["re"]), num(&inp["im"])));
            Ok(w.re.hypot(w.im)
                * if w.re.is_nan() || w.im.is_nan() {
                    f64::NAN
                } else {
                    1.0
                })
        }
        Kernel::Colloc => {
            let tri = inp["tri"].as_array().expect("tri");
            let t = Triangle::with_normal([v3(&tri[0]), v3(&tri[1]), v3(&tri[2])], &v3(&inp["nq"]))
                .map_err(variant)?;
            collocation::integral(&v3(&inp["p"]), &v3(&inp["np"]), &t).map_err(variant)
        }
    }
}

fn variant<E: std::fmt::Debug>(e: E) -> String {
    let s = format!("{e:?}");
    s.split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap_or("")
        .to_string()
}

/// The error of the f64 result of `inp` against `reference` (decimal), by the sweep's measure.
pub fn f64_error(inp: &Value, reference: &str) -> Option<f64> {
    let k = kernel_of(inp);
    let case = to_case(inp)?;
    let got = methods::evaluate(k, Method::StableF64, &case)?;
    let _g = Precision::set(REF_BITS);
    let want = match k {
        Kernel::Li2 => {
            let (re, im) = reference.split_once(' ')?;
            Val::C(
                <Float as Real>::parse_decimal(re)?,
                <Float as Real>::parse_decimal(im)?,
            )
        }
        _ => Val::M(<Float as Real>::parse_decimal(reference)?),
    };
    methods::score(k, Method::StableF64, &got, &want).map(|s| s.crit)
}

fn to_case(inp: &Value) -> Option<Case> {
    use super::grid::{CollocCase, HCase, Li2Case, Meta};
    let meta = Meta {
        family: "catalogue",
        position: String::new(),
        z_over_size: 0.0,
        aspect: 1.0,
    };
    Some(match kernel_of(inp) {
        Kernel::H { .. } => Case::H(HCase {
            a: num(&inp["a"]),
            b: num(&inp["b"]),
            x: num(&inp["x"]),
            y: num(&inp["y"]),
            z: num(&inp["z"]),
            meta,
        }),
        Kernel::Li2 => Case::Li2(Li2Case {
            re: num(&inp["re"]),
            im: num(&inp["im"]),
            meta,
        }),
        Kernel::Colloc => {
            let tri = inp["tri"].as_array()?;
            Case::Colloc(CollocCase {
                p: v3(&inp["p"]),
                np: v3(&inp["np"]),
                tri: [v3(&tri[0]), v3(&tri[1]), v3(&tri[2])],
                nq: v3(&inp["nq"]),
                meta,
            })
        }
    })
}

fn digits(a: &Float, b: &Float) -> f64 {
    super::reference::agree_digits(a, b)
}

fn bound_for(k: Kernel, case: &Case) -> f64 {
    match (k, case) {
        (Kernel::H { m, n, p: 4 }, Case::H(c)) if m <= 1 && n <= 1 => {
            let sc = super::sweep::Case {
                a: c.a,
                b: c.b,
                x: c.x,
                y: c.y,
                z: c.z,
            };
            if super::sweep::in_hard_region(&sc) {
                BOUND_H_HARD
            } else {
                BOUND_H
            }
        }
        (Kernel::H { .. }, _) => BOUND_H_HIGHER,
        (Kernel::Li2, _) => BOUND_LI2,
        _ => BOUND_COLLOC,
    }
}

/// Build every row (slow: 384-bit references and 256-bit quadrature).
pub fn generate(progress: impl Fn(usize, usize) + Sync) -> Vec<Row> {
    use rayon::prelude::*;
    let sp = specs();
    let total = sp.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    sp.into_par_iter()
        .map(|s| {
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed), total);
            let k = kernel_of(&s.input);
            let base = |expected: String, reference: String, provenance: String| Row {
                id: s.id.into(),
                kernel: k.name(),
                inputs: s.input.clone(),
                why: s.why.into(),
                expected,
                reference,
                provenance,
                f64_bound: f64::NAN,
                f64_measured: f64::NAN,
                status: "ok".into(),
            };
            let f = eval_f64(&s.input);
            if k == Kernel::Li2 && f.as_ref().is_ok_and(|v| v.is_nan()) {
                return base("nan".into(), String::new(), "documented: Li₂ of a non-finite input is NaN".into());
            }
            if let Err(e) = f {
                return base(format!("error:{e}"), String::new(), "typed error (the integral has no value)".into());
            }
            let case = to_case(&s.input).expect("case");
            let Some(want) = methods::reference(k, &case) else {
                return base("error:NoReference".into(), String::new(), "reference failed".into());
            };
            let (reference, provenance) = {
                let _g = Precision::set(REF_BITS);
                match (&want, &case) {
                    (Val::M(w), Case::H(c)) => {
                        let Kernel::H { m, n, p } = k else { unreachable!() };
                        let _g = Precision::set(256);
                        let q = Query::new(
                            Float::with_val(256, c.a), Float::with_val(256, c.b), Float::with_val(256, c.x),
                            Float::with_val(256, c.y), Float::with_val(256, c.z),
                        );
                        let tol = Float::with_val(256, 1e-32);
                        let est = if p == 4 {
                            crate::verify::hquad::h_semi_analytic(m, n, &q, &tol)
                        } else {
                            crate::verify::hquad::h2_semi_analytic(m, n, &q, &tol)
                        };
                        let d = est.map(|e| digits(&e.value, &Float::with_val(256, w))).unwrap_or(0.0);
                        (w.to_decimal(), format!("closed form at {REF_BITS} bits; semi-analytic quadrature at 256 bits (tol 1e-32) agrees to {d:.0} digits"))
                    }
                    (Val::C(wr, wi), Case::Li2(l)) => {
                        let z = Complex::new(<Float as Real>::from_f64(l.re), <Float as Real>::from_f64(l.im));
                        let (route, other) = if l.re.hypot(l.im) < 0.9 {
                            ("defining power series at 384 bits", crate::special::li2::power::li2(&z))
                        } else {
                            let _g = Precision::set(512);
                            let z = Complex::new(Float::with_val(512, l.re), Float::with_val(512, l.im));
                            ("radcol's Li₂ at 512 bits", crate::special::li2::li2(&z))
                        };
                        let d = digits(&other.re, wr).min(if wi.is_zero() && other.im.is_zero() { 99.0 } else { digits(&other.im, wi) });
                        (format!("{} {}", wr.to_decimal(), wi.to_decimal()), format!("Li₂ at {REF_BITS} bits; {route} agrees to {d:.0} digits"))
                    }
                    (Val::M(w), Case::Colloc(c)) => {
                        let t = Triangle::with_normal(c.tri, &c.nq).expect("valid");
                        let np = crate::geometry::unit(&c.np).expect("valid");
                        let s7 = crate::radiosity::stroud_integral(&c.p, &np, &t, &crate::quadrature::stroud::composite(7));
                        let rel = ((Float::with_val(REF_BITS, s7) - w).abs() / w.clone().abs().max(&Float::with_val(REF_BITS, 0.1))).to_f64();
                        (w.to_decimal(), format!("closed form at {REF_BITS} bits, equal to 1e-40 at 448 and 512 bits; 7-point rule μ = 7 (f64) within {rel:.1e}"))
                    }
                    _ => (String::new(), String::new()),
                }
            };
            let mut r = base("value".into(), reference, provenance);
            r.f64_bound = bound_for(k, &case);
            r.f64_measured = f64_error(&s.input, &r.reference).unwrap_or(f64::INFINITY);
            if r.f64_measured.is_nan() || r.f64_measured > r.f64_bound {
                r.status = "exceeds".into();
            }
            r
        })
        .collect()
}

pub const HEADER: &str =
    "id\tkernel\tinputs\twhy\texpected\treference\tprovenance\tf64_bound\tf64_measured\tstatus";

pub fn to_tsv(rows: &[Row], command: &str) -> String {
    let mut s = format!(
        "# radcol extreme-case catalogue, written by `{command}`.\n\
         # reference: radcol's closed form at {REF_BITS} bits (Li₂ as \"re im\"), each row's independent check in `provenance`.\n\
         # f64_bound: documented f64 bound (relative; collocation: |err|/max(|I|, π/10)); status 'exceeds' = f64 misses it today.\n\
         {HEADER}\n"
    );
    for r in rows {
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:e}\t{:e}\t{}\n",
            r.id,
            r.kernel,
            r.inputs,
            r.why,
            r.expected,
            r.reference,
            r.provenance,
            r.f64_bound,
            r.f64_measured,
            r.status
        ));
    }
    s
}

pub fn parse_tsv(text: &str) -> Result<Vec<Row>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.starts_with("id\t") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() != 10 {
            return Err(format!("line {}: {} fields, expected 10", i + 1, f.len()));
        }
        let inputs =
            serde_json::from_str(f[2]).map_err(|e| format!("line {}: inputs: {e}", i + 1))?;
        let p = |s: &str| s.parse::<f64>().map_err(|e| format!("line {}: {e}", i + 1));
        out.push(Row {
            id: f[0].into(),
            kernel: f[1].into(),
            inputs,
            why: f[3].into(),
            expected: f[4].into(),
            reference: f[5].into(),
            provenance: f[6].into(),
            f64_bound: p(f[7])?,
            f64_measured: p(f[8])?,
            status: f[9].into(),
        });
    }
    Ok(out)
}

//! Generated hostile input for the batch parsers (`eval --batch`, `collocate --batch`) and the
//! scene parser: proptest strategies over JSON structure and numbers (a few seconds), a
//! bounded seeded run in CI, and the long run that docs/reliability.md reports:
//!
//! ```text
//! HOSTILE_LINES=1000000 HOSTILE_SCENES=10000 \
//!     cargo test --release --test hostile_fuzz -- --ignored --nocapture
//! ```
//!
//! What is counted, and what must be 0: panics (caught per line / per scene), values that are
//! not finite or lie outside the integral's range (H_{m,n,p} > 0; ∫ G ∈ [0, π]; |∫ G φ| ≤
//! Σ|f| π; a scene's radiosity finite and ≥ 0 up to rounding of its emission scale), and
//! input lines without exactly one answer line. The ranges are the elementary properties of
//! the integrals, checked here directly on the answers (not through radcol's own bounds).
//! The time of the slowest line (and scene) is reported, never asserted.

#![allow(clippy::needless_range_loop)]

use proptest::prelude::*;
use radcol::kernels::Form;
use radcol::verify::rng::SplitMix64;
use serde_json::{Value, json};
use std::time::Instant;

// ----------------------------------------------------------------------------------------
// numbers and JSON

/// A hostile number: specials, extremes, subnormals, and ordinary values of any magnitude.
fn number(r: &mut SplitMix64) -> Value {
    const SPECIAL: [f64; 16] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        5e-324,
        -5e-324,
        2.2250738585072014e-308,
        1e-310,
        1e-300,
        1.7976931348623157e308,
        1e308,
        -1e308,
        1e-16,
        0.5,
        2.0,
        1e300,
    ];
    match r.next_u64() % 12 {
        0 | 1 => json!(SPECIAL[(r.next_u64() % 16) as usize]),
        2 => {
            let s = [
                "1e300000000",
                "-1e-300000000",
                "NaN",
                "inf",
                "-inf",
                "abc",
                "",
                "0x10",
            ];
            json!(s[(r.next_u64() % s.len() as u64) as usize])
        }
        3 => {
            let s = [
                "1e400", " 2 ", "1e-400", "0.5", "-0", "1e3000", "1e-3000", "7",
            ];
            json!(s[(r.next_u64() % s.len() as u64) as usize])
        }
        4 => match r.next_u64() % 5 {
            0 => Value::Null,
            1 => json!(true),
            2 => json!([]),
            3 => json!({}),
            _ => json!(u64::MAX),
        },
        5 | 6 => {
            let sign = if r.next_u64().is_multiple_of(2) {
                1.0
            } else {
                -1.0
            };
            json!(sign * r.log_range(1e-300, 1e300))
        }
        _ => json!(r.range(-3.0, 3.0)),
    }
}

fn index(r: &mut SplitMix64) -> Value {
    match r.next_u64() % 10 {
        0 => json!(4294967295u64),
        1 => json!(u64::MAX),
        2 => json!(-1),
        3 => json!(1.5),
        4 => json!("1"),
        5 => json!(r.next_u64() % 7),
        _ => json!(r.next_u64() % 3),
    }
}

/// A positive finite number near a scale, with hostile neighbours.
fn near(r: &mut SplitMix64, v: f64) -> f64 {
    match r.next_u64() % 6 {
        0 => v,
        1 => v * (1.0 + f64::EPSILON * (r.next_u64() % 8) as f64),
        2 => {
            v + r.log_range(1e-300, 1e-8)
                * if r.next_u64().is_multiple_of(2) {
                    1.0
                } else {
                    -1.0
                }
        }
        _ => v + r.range(-0.1, 0.1),
    }
}

/// An H line: mostly well-formed with geometry that provokes the numerics (on edges and
/// vertices, z tiny, far away, thin triangles), sometimes hostile numbers and fields.
fn h_line(r: &mut SplitMix64) -> Value {
    let mut o = serde_json::Map::new();
    let (m, n, p) = match r.next_u64() % 10 {
        0 => (index(r), index(r), index(r)),
        1..=3 => (json!(r.next_u64() % 3), json!(r.next_u64() % 3), json!(2)),
        _ => (json!(r.next_u64() % 5), json!(r.next_u64() % 5), json!(4)),
    };
    o.insert("m".into(), m);
    o.insert("n".into(), n);
    o.insert("p".into(), p);
    if r.next_u64().is_multiple_of(4) {
        for k in ["a", "b", "x", "y", "z"] {
            o.insert(k.into(), number(r));
        }
    } else {
        let s = r.log_range(1e-200, 1e200);
        let a = s * r.log_range(1e-12, 1e12).sqrt();
        let b = s * r.log_range(1e-12, 1e12).sqrt();
        let (x, y) = match r.next_u64() % 6 {
            0 => (near(r, 0.0), near(r, 0.0)),
            1 => (near(r, a), near(r, 0.0)),
            2 => (near(r, a), near(r, b)),
            3 => {
                let t = r.uniform();
                (near(r, t * a), near(r, t * b))
            }
            4 => (s * r.range(-1e6, 1e6), s * r.range(-1e6, 1e6)),
            _ => (r.range(-1.0, 2.0) * a, r.range(-1.0, 2.0) * b),
        };
        let z = match r.next_u64() % 4 {
            0 => 0.0,
            1 => s * r.log_range(1e-300, 1e-6),
            _ => s * r.log_range(1e-8, 1e3),
        };
        for (k, v) in [("a", a), ("b", b), ("x", x), ("y", y), ("z", z)] {
            o.insert(k.into(), json!(v));
        }
    }
    match r.next_u64() % 40 {
        0 => {
            o.remove(["m", "n", "p", "a", "b", "x", "y", "z"][(r.next_u64() % 8) as usize]);
        }
        1 => {
            o.insert("extra".into(), json!(1));
        }
        2 => {
            return json!({"fn": "li2", "re": number(r), "im": number(r)});
        }
        3 => {
            return json!({"fn": number(r), "re": 0.5, "im": 0.5});
        }
        _ => {}
    }
    Value::Object(o)
}

fn v3(r: &mut SplitMix64, s: f64) -> [f64; 3] {
    r.v3(s)
}

/// A collocation line: random and sliver triangles, p in the plane to rounding, at vertices
/// and edges, weights of any size; sometimes hostile numbers or structure.
fn collocate_line(r: &mut SplitMix64) -> Value {
    let s = if r.next_u64().is_multiple_of(5) {
        r.log_range(1e-150, 1e150)
    } else {
        1.0
    };
    let mut t = [v3(r, s), v3(r, s), v3(r, s)];
    if r.next_u64().is_multiple_of(4) {
        // a sliver: the third vertex near the line of the first two
        let w = r.uniform();
        let eps = r.log_range(1e-16, 1e-3);
        for k in 0..3 {
            t[2][k] = t[0][k] + w * (t[1][k] - t[0][k]) + eps * s * r.range(-1.0, 1.0);
        }
    }
    let e1 = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
    let e2 = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
    let n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    let nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-300);
    let (u, v) = (r.range(-0.5, 1.5), r.range(-0.5, 1.5));
    let on = [
        t[0][0] + u * e1[0] + v * e2[0],
        t[0][1] + u * e1[1] + v * e2[1],
        t[0][2] + u * e1[2] + v * e2[2],
    ];
    let h = match r.next_u64() % 5 {
        0 => 0.0,
        1 => {
            s * r.log_range(1e-18, 1e-10)
                * if r.next_u64().is_multiple_of(2) {
                    1.0
                } else {
                    -1.0
                }
        }
        _ => s * r.range(-2.0, 2.0),
    };
    let p = match r.next_u64() % 6 {
        0 => t[(r.next_u64() % 3) as usize],
        _ => [
            on[0] + h * n[0] / nn,
            on[1] + h * n[1] / nn,
            on[2] + h * n[2] / nn,
        ],
    };
    let np = match r.next_u64() % 3 {
        0 => [-n[0] / nn, -n[1] / nn, -n[2] / nn],
        _ => r.dir(),
    };
    let mut o = json!({"p": p, "np": np, "tri": t});
    match r.next_u64() % 10 {
        0 => o["f"] = json!([r.range(-2.0, 2.0)]),
        1 => o["f"] = json!((0..3).map(|_| r.range(-2.0, 2.0)).collect::<Vec<_>>()),
        2 => o["f"] = json!((0..6).map(|_| r.range(-2.0, 2.0)).collect::<Vec<_>>()),
        3 if r.next_u64().is_multiple_of(4) => {
            o["f"] = json!(
                (0..(r.next_u64() % 8))
                    .map(|_| number(r))
                    .collect::<Vec<_>>()
            )
        }
        4 if r.next_u64().is_multiple_of(4) => {
            let k = ["p", "np", "tri"][(r.next_u64() % 3) as usize];
            o[k] = number(r);
        }
        _ => {}
    }
    o
}

/// A raw line: the JSON text, sometimes damaged (cut, a byte changed), or not JSON at all.
fn damage(r: &mut SplitMix64, text: String) -> Vec<u8> {
    let mut b = text.into_bytes();
    match r.next_u64() % 50 {
        0 if !b.is_empty() => {
            let k = (r.next_u64() as usize) % b.len();
            b.truncate(k);
        }
        1 if !b.is_empty() => {
            let k = (r.next_u64() as usize) % b.len();
            b[k] = (r.next_u64() % 256) as u8;
        }
        2 => b.clear(),
        3 => b = b"   \t ".to_vec(),
        4 => b = vec![0xff, 0xfe, b'{', b'}'],
        5 => b = b"[1,2,3]".to_vec(),
        6 => b = "{\"m\":0,\"m\":1}".into(),
        _ => {}
    }
    b.retain(|&c| c != b'\n');
    b
}

// ----------------------------------------------------------------------------------------
// the batch run

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Eval(Option<u32>),
    Collocate,
}

#[derive(Debug, Default, Clone)]
struct BatchReport {
    lines: usize,
    answered: usize,
    values: usize,
    errors: usize,
    panics: usize,
    impossible: usize,
    first_impossible: Option<String>,
    max_seconds_default: f64,
    slowest_default: String,
    max_seconds_prec: f64,
    slowest_prec: String,
    /// The slowest lines in full (seconds, mode, line), the few worst of each chunk, kept to
    /// be timed again on their own: a wall time measured among other work is an upper bound.
    slow_lines: Vec<(f64, Mode, String)>,
}

impl BatchReport {
    /// Keep the `SLOW_KEPT` slowest lines of each kind (default settings, `--prec`).
    fn keep_slow(&mut self, t: f64, mode: Mode, line: &str) {
        const SLOW_KEPT: usize = 10;
        self.slow_lines.push((t, mode, line.to_string()));
        self.slow_lines.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut kept = (0, 0);
        self.slow_lines.retain(|(_, m, _)| {
            let c = if is_default(*m) {
                &mut kept.0
            } else {
                &mut kept.1
            };
            *c += 1;
            *c <= SLOW_KEPT
        });
    }
}

fn is_default(mode: Mode) -> bool {
    matches!(mode, Mode::Eval(None) | Mode::Collocate)
}

/// The answer to one generated line in `mode` (what the batch driver calls per line).
fn answer(mode: Mode, line: &str) -> Value {
    match mode {
        Mode::Eval(prec) => radcol::validate::lines::eval_line(line, prec, Form::Stable),
        Mode::Collocate => match radcol::validate::lines::collocate_line(line) {
            Ok(v) => json!({ "value": v }),
            Err(e) => json!({ "error": e.to_string() }),
        },
    }
}

/// The least of `runs` wall times of one line answered on its own.
fn retime(mode: Mode, line: &str, runs: usize) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(answer(mode, line));
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn mp_positive_finite(s: &str) -> bool {
    match rug::Float::parse(s) {
        Ok(p) => {
            let f = rug::Float::with_val(64, p);
            f.is_finite() && f > 0
        }
        Err(_) => false,
    }
}

/// Is `answer` possible for `line` in `mode`? (None: possible, or not a value.)
fn impossible(mode: Mode, line: &str, answer: &Value) -> Option<String> {
    let v = answer.get("value")?;
    let bad = || Some(format!("{line} → {answer}"));
    match mode {
        Mode::Eval(prec) => {
            let is_li2 = line.contains("\"li2\"");
            if is_li2 {
                // Li₂ lines answer {"re", "im"}, never {"value"}
                return bad();
            }
            match (prec, v) {
                (None, Value::Number(x)) => {
                    let x = x.as_f64().unwrap_or(f64::NAN);
                    if !(x.is_finite() && x > 0.0) {
                        return bad();
                    }
                }
                (Some(_), Value::String(s)) => {
                    if !mp_positive_finite(s) {
                        return bad();
                    }
                }
                _ => return bad(),
            }
        }
        Mode::Collocate => {
            let x = v.as_f64().unwrap_or(f64::NAN);
            let parsed: Value = serde_json::from_str(line).ok()?;
            let pi = std::f64::consts::PI;
            let ok = match parsed.get("f").and_then(|f| f.as_array()) {
                None => x.is_finite() && (0.0..=pi * (1.0 + 1e-12)).contains(&x),
                Some(f) => {
                    let s: f64 = f.iter().filter_map(|w| w.as_f64()).map(f64::abs).sum();
                    x.is_finite() && x.abs() <= s * pi * (1.0 + 1e-9)
                }
            };
            if !ok {
                return bad();
            }
        }
    }
    None
}

fn li2_impossible(line: &str, answer: &Value) -> Option<String> {
    if answer.get("error").is_some() {
        return None;
    }
    let fin = |k: &str| match &answer[k] {
        Value::Number(x) => x.as_f64().is_some_and(f64::is_finite),
        Value::String(s) => rug::Float::parse(s)
            .map(|p| rug::Float::with_val(64, p).is_finite())
            .unwrap_or(false),
        _ => false,
    };
    if fin("re") && fin("im") {
        None
    } else {
        Some(format!("{line} → {answer}"))
    }
}

/// One chunk of `count` generated lines in one mode through the batch driver.
fn run_chunk(seed: u64, count: usize, mode: Mode, rep: &mut BatchReport) {
    let mut r = SplitMix64::new(seed);
    let mut input = Vec::new();
    for _ in 0..count {
        let v = match mode {
            Mode::Eval(_) => h_line(&mut r),
            Mode::Collocate => collocate_line(&mut r),
        };
        input.extend(damage(&mut r, v.to_string()));
        input.push(b'\n');
    }
    let mut out = Vec::new();
    let t0 = Instant::now();
    let mut worst: Vec<String> = Vec::new();
    let (mut tmax, mut slow) = (0.0f64, String::new());
    let mut chunk_slow: Vec<(f64, String)> = Vec::new();
    let stats = radcol::validate::batch::run(&input[..], &mut out, |line| {
        let t = Instant::now();
        let a = answer(mode, line);
        let dt = t.elapsed().as_secs_f64();
        if dt > tmax {
            tmax = dt;
            slow = line.chars().take(300).collect();
        }
        if dt > 0.05 {
            chunk_slow.push((dt, line.to_string()));
        }
        let bad = if line.contains("\"li2\"") && mode != Mode::Collocate {
            li2_impossible(line, &a)
        } else {
            impossible(mode, line, &a)
        };
        if let Some(b) = bad {
            worst.push(b);
        }
        a
    })
    .expect("writing to memory");
    let text = String::from_utf8(out).expect("answers are UTF-8");
    let answers: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("each answer is JSON"))
        .collect();
    rep.lines += count;
    // one answer line per input line, each a JSON object
    let objects = answers.iter().filter(|a| a.is_object()).count();
    rep.answered += if answers.len() == count && stats.lines == count {
        objects
    } else {
        objects
            .min(count)
            .saturating_sub(count.abs_diff(answers.len()))
    };
    rep.errors += answers.iter().filter(|a| a.get("error").is_some()).count();
    rep.values += answers.iter().filter(|a| a.get("error").is_none()).count();
    rep.panics += stats.panics;
    rep.impossible += worst.len();
    if rep.first_impossible.is_none() {
        rep.first_impossible = worst.into_iter().next();
    }
    if std::env::var_os("HOSTILE_VERBOSE").is_some() {
        eprintln!(
            "chunk {mode:?}: {count} lines in {:.2} s, slowest {tmax:.3} s: {slow}",
            t0.elapsed().as_secs_f64()
        );
    }
    for (t, line) in chunk_slow {
        rep.keep_slow(t, mode, &line);
    }
    let default = is_default(mode);
    if default && tmax > rep.max_seconds_default {
        rep.max_seconds_default = tmax;
        rep.slowest_default = slow;
    } else if !default && tmax > rep.max_seconds_prec {
        rep.max_seconds_prec = tmax;
        rep.slowest_prec = format!("{mode:?}: {slow}");
    }
}

/// `lines` generated lines: 60 % eval in f64, 15 % eval with --prec (53 to 2048 bits), 25 %
/// collocate, in chunks of 1000 through the batch driver.
fn batch_fuzz(lines: usize, seed: u64) -> BatchReport {
    let mut rep = BatchReport::default();
    let chunk = 1000;
    let mut k = 0u64;
    let mut done = 0;
    while done < lines {
        let n = chunk.min(lines - done);
        let mode = match k % 20 {
            0..=11 => Mode::Eval(None),
            12 => Mode::Eval(Some(53)),
            13 => Mode::Eval(Some(128)),
            14 => Mode::Eval(Some(256)),
            15 if k % 40 == 15 => Mode::Eval(Some(2048)),
            15 => Mode::Eval(Some(1024)),
            _ => Mode::Collocate,
        };
        run_chunk(
            seed.wrapping_add(k.wrapping_mul(0x9E37_79B9)),
            n,
            mode,
            &mut rep,
        );
        done += n;
        k += 1;
    }
    rep
}

// ----------------------------------------------------------------------------------------
// scene mutants

#[derive(Debug, Default, Clone)]
struct SceneReport {
    mutants: usize,
    refused: usize,
    solved: usize,
    large: usize,
    panics: usize,
    first_panic: Option<String>,
    non_finite: usize,
    max_seconds: f64,
}

fn base_scenes() -> Vec<Value> {
    let mut out: Vec<Value> = Vec::new();
    for (m, d) in [(1, false), (2, false), (3, false), (3, true)] {
        let s = radcol::paper::models::builtin(m, 1, d).expect("built-in model");
        out.push(serde_json::from_str(&s.to_json()).unwrap());
    }
    out.push(json!({"surfaces": [
        {"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "rho": 0.5, "emission": 1},
        {"name": "ceiling", "vertices": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "rho": 0.5},
        {"name": "tri", "vertices": [[0,0,0.5],[1,0,0.5],[0.5,1,0.5]], "normal": [0,0,-1], "rho": 0.3}
    ], "mesh": {"k": 2}}));
    out
}

/// Every number in the value tree, as mutable references.
fn numbers(v: &mut Value) -> Vec<&mut Value> {
    let mut out = Vec::new();
    let mut stack = vec![v];
    while let Some(x) = stack.pop() {
        match x {
            Value::Number(_) => out.push(x),
            Value::Array(a) => stack.extend(a.iter_mut()),
            Value::Object(o) => stack.extend(o.values_mut()),
            _ => {}
        }
    }
    out
}

fn mutate(r: &mut SplitMix64, s: &mut Value) {
    let nsurf = s["surfaces"].as_array().map_or(0, |a| a.len());
    let pick = |r: &mut SplitMix64, n: usize| (r.next_u64() as usize) % n.max(1);
    match r.next_u64() % 14 {
        0 | 1 => {
            let mut nums = numbers(s);
            if !nums.is_empty() {
                let k = pick(r, nums.len());
                *nums[k] = number(r);
            }
        }
        2 | 3 => {
            // a coordinate moved by a tiny amount (off its plane, onto a neighbour)
            let mut nums = numbers(s);
            if !nums.is_empty() {
                let k = pick(r, nums.len());
                let x = nums[k].as_f64().unwrap_or(0.0);
                let d = [1e-300, -1e-300, 1e-16, 1e-12, 1e-9, 1e-6][pick(r, 6)];
                *nums[k] = json!(x + d * x.abs().max(1.0));
            }
        }
        4 => {
            let i = pick(r, nsurf);
            if let Some(v) = s["surfaces"][i]["vertices"].as_array_mut()
                && !v.is_empty()
            {
                let k = pick(r, v.len());
                v.remove(k);
            }
        }
        5 => {
            let i = pick(r, nsurf);
            if let Some(v) = s["surfaces"][i]["vertices"].as_array_mut()
                && !v.is_empty()
            {
                let k = pick(r, v.len());
                let x = v[k].clone();
                if r.next_u64().is_multiple_of(2) {
                    v.insert(k, x);
                } else {
                    v.push(x);
                }
            }
        }
        6 => {
            let i = pick(r, nsurf);
            if let Some(v) = s["surfaces"][i]["vertices"].as_array_mut()
                && v.len() >= 2
            {
                let (a, b) = (pick(r, v.len()), pick(r, v.len()));
                v.swap(a, b);
            }
        }
        7 => {
            let i = pick(r, nsurf);
            if let Some(v) = s["surfaces"][i]["vertices"].as_array_mut()
                && v.len() >= 2
            {
                // a midpoint on an edge: a straight corner
                let k = pick(r, v.len() - 1);
                let m: Vec<f64> = (0..3)
                    .map(|c| {
                        (v[k][c].as_f64().unwrap_or(0.0) + v[k + 1][c].as_f64().unwrap_or(0.0))
                            / 2.0
                    })
                    .collect();
                v.insert(k + 1, json!(m));
            }
        }
        8 => {
            if let Some(a) = s["surfaces"].as_array_mut()
                && !a.is_empty()
            {
                let k = pick(r, a.len());
                if r.next_u64().is_multiple_of(2) {
                    a.remove(k);
                } else {
                    let x = a[k].clone();
                    a.push(x);
                }
            }
        }
        9 => {
            let k = [
                json!(0),
                json!(1),
                json!(2),
                json!(3),
                json!(257),
                json!(-1),
                json!(1.5),
                json!("2"),
            ][pick(r, 8)]
            .clone();
            s["mesh"]["k"] = k;
        }
        10 => {
            let i = pick(r, nsurf);
            let f = ["rho", "emission", "normal", "name", "vertices"][pick(r, 5)];
            match r.next_u64() % 3 {
                0 => {
                    if let Some(o) = s["surfaces"][i].as_object_mut() {
                        o.remove(f);
                    }
                }
                1 => s["surfaces"][i][f] = number(r),
                _ => s["surfaces"][i]["colour"] = json!("red"),
            }
        }
        11 => {
            let i = pick(r, nsurf);
            let n = match r.next_u64() % 3 {
                0 => vec![0.0, 0.0, 0.0],
                1 => r.dir().to_vec(),
                _ => (0..3)
                    .map(|c| -s["surfaces"][i]["normal"][c].as_f64().unwrap_or(1.0))
                    .collect(),
            };
            s["surfaces"][i]["normal"] = json!(n);
        }
        12 => {
            let i = pick(r, nsurf);
            let name = s["surfaces"][i]["name"].clone();
            s["mesh"]["cuts"] = json!([{"surface": name, "point": r.v3(300.0), "normal": r.dir()}]);
        }
        _ => {
            s["mesh"]["diagonals"] = json!(
                [
                    "anti",
                    "checker0",
                    "checker1",
                    "edge:0110",
                    "cells:MA",
                    "bogus"
                ][pick(r, 6)]
            );
        }
    }
}

/// The pipeline of `radcol solve` on one scene text; Ok(Some(max b)) when solved, Ok(None)
/// when refused, Err(large) when it has too many elements for the harness.
fn solve_text(text: &str, degree: u32) -> Result<Option<Vec<f64>>, usize> {
    use radcol::radiosity::{plan, scene::Scene, solve};
    let Ok(scene) = Scene::from_json(text) else {
        return Ok(None);
    };
    let Ok(ms) = scene.mesh() else {
        return Ok(None);
    };
    let n = ms.elements.len();
    if n > 1500 {
        return Err(n);
    }
    let c: Vec<f64> = ms.rho.iter().map(|r| r / std::f64::consts::PI).collect();
    if degree == 1 {
        let a = match radcol::radiosity::degree1::assemble(&ms.elements, None) {
            Ok(a) => a,
            Err(_) => return Ok(None),
        };
        let c3: Vec<f64> = c.iter().flat_map(|x| [*x; 3]).collect();
        let e3: Vec<f64> = ms.emission.iter().flat_map(|x| [*x; 3]).collect();
        return Ok(solve::solve_lu(&a, &c3, &e3).ok());
    }
    let p = plan::plan(&ms, true);
    let a = match plan::assemble(&ms, &p) {
        Ok(a) => a,
        Err(_) => return Ok(None),
    };
    Ok(solve::solve_lu(&a, &c, &ms.emission).ok())
}

fn scene_fuzz(count: usize, seed: u64) -> SceneReport {
    let bases = base_scenes();
    let mut r = SplitMix64::new(seed);
    let mut rep = SceneReport::default();
    for i in 0..count {
        let mut s = bases[i % bases.len()].clone();
        for _ in 0..1 + r.next_u64() % 3 {
            mutate(&mut r, &mut s);
        }
        let mut text = s.to_string();
        if r.next_u64().is_multiple_of(20) && !text.is_empty() {
            let k = (r.next_u64() as usize) % text.len();
            text = text.chars().take(k).collect();
        }
        let degree = if r.next_u64().is_multiple_of(10) {
            1
        } else {
            0
        };
        let t = Instant::now();
        let got = std::panic::catch_unwind(|| solve_text(&text, degree));
        let dt = t.elapsed().as_secs_f64();
        rep.max_seconds = rep.max_seconds.max(dt);
        if std::env::var_os("HOSTILE_VERBOSE").is_some() && dt > 0.5 {
            eprintln!(
                "scene {i}: {dt:.2} s: {}",
                text.chars().take(300).collect::<String>()
            );
        }
        rep.mutants += 1;
        match got {
            Err(_) => {
                rep.panics += 1;
                if rep.first_panic.is_none() {
                    rep.first_panic = Some(text.chars().take(2000).collect());
                }
            }
            Ok(Err(_)) => rep.large += 1,
            Ok(Ok(None)) => rep.refused += 1,
            Ok(Ok(Some(b))) => {
                if b.iter().any(|v| !v.is_finite()) {
                    rep.non_finite += 1;
                }
                rep.solved += 1;
            }
        }
    }
    rep
}

// ----------------------------------------------------------------------------------------
// tests

fn assert_clean(b: &BatchReport, s: &SceneReport) {
    assert_eq!(b.panics, 0, "{b:?}");
    assert_eq!(b.impossible, 0, "first: {:?}", b.first_impossible);
    assert_eq!(b.answered, b.lines, "every line answered: {b:?}");
    assert_eq!(s.panics, 0, "first panicking scene: {:?}", s.first_panic);
    assert_eq!(s.mutants, s.refused + s.solved + s.large);
}

#[test]
fn bounded_generated_run() {
    let b = batch_fuzz(4_000, 1);
    let s = scene_fuzz(60, 1);
    assert_clean(&b, &s);
    assert!(
        b.values > 500 && b.errors > 500,
        "both kinds exercised: {b:?}"
    );
    assert!(s.solved > 5 && s.refused > 5, "{s:?}");
}

#[test]
#[ignore = "the long run of docs/reliability.md (minutes): HOSTILE_LINES, HOSTILE_SCENES"]
fn long_generated_run() {
    let env = |k: &str, d: usize| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (nl, ns) = (
        env("HOSTILE_LINES", 1_000_000),
        env("HOSTILE_SCENES", 10_000),
    );
    let t = Instant::now();
    let b = batch_fuzz(nl, 2026);
    let tb = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let s = scene_fuzz(ns, 2026);
    let ts = t.elapsed().as_secs_f64();
    println!("batch lines: {nl} in {tb:.0} s: {b:#?}");
    println!("scene mutants: {ns} in {ts:.0} s: {s:#?}");
    // the slowest lines again, each on its own, the least of 5 runs: what the line costs
    // without the rest of the machine's load
    let mut worst = (0.0f64, 0.0f64);
    for (t, mode, line) in &b.slow_lines {
        let alone = retime(*mode, line, 5);
        let w = if is_default(*mode) {
            &mut worst.0
        } else {
            &mut worst.1
        };
        *w = w.max(alone);
        println!("slow line {mode:?}: {t:.3} s in the run, {alone:.3} s alone: {line}");
    }
    println!(
        "slowest line alone: {:.3} s at default settings, {:.3} s with --prec",
        worst.0, worst.1
    );
    assert_clean(&b, &s);
}

// proptest: JSON structure and numbers for the batch parsers and the scene parser

fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>()
            .prop_filter("JSON numbers are finite", |x| x.is_finite())
            .prop_map(|x| json!(x)),
        any::<i64>().prop_map(|x| json!(x)),
        any::<u64>().prop_map(|x| json!(x)),
        "[ -~]{0,12}".prop_map(Value::String),
    ];
    leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(
                prop_oneof![
                    Just("m".to_string()),
                    Just("n".to_string()),
                    Just("p".to_string()),
                    Just("a".to_string()),
                    Just("z".to_string()),
                    Just("tri".to_string()),
                    Just("f".to_string()),
                    Just("surfaces".to_string()),
                    Just("vertices".to_string()),
                    "[a-z]{1,6}"
                ],
                inner,
                0..6
            )
            .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        -4.0..4.0f64,
        Just(0.0),
        Just(5e-324),
        Just(f64::MAX),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn any_json_gets_one_answer(v in json_value(), prec in prop::option::of(16u32..600)) {
        let line = v.to_string();
        for mode in [Mode::Eval(prec), Mode::Eval(None), Mode::Collocate] {
            let mut out = Vec::new();
            let stats = radcol::validate::batch::run(line.as_bytes(), &mut out, |l| match mode {
                Mode::Eval(p) => radcol::validate::lines::eval_line(l, p, Form::Stable),
                Mode::Collocate => match radcol::validate::lines::collocate_line(l) {
                    Ok(x) => json!({ "value": x }),
                    Err(e) => json!({ "error": e.to_string() }),
                },
            }).unwrap();
            prop_assert_eq!(stats.panics, 0);
            let text = String::from_utf8(out).unwrap();
            prop_assert_eq!(text.lines().count(), 1);
        }
    }

    #[test]
    fn h_lines_are_values_in_range_or_errors(
        m in 0u64..6, n in 0u64..6, p in prop_oneof![Just(2u64), Just(4u64), 0u64..8],
        q in prop::array::uniform5(finite()),
    ) {
        let line = json!({"m": m, "n": n, "p": p, "a": q[0], "b": q[1], "x": q[2], "y": q[3], "z": q[4]}).to_string();
        let a = radcol::validate::lines::eval_line(&line, None, Form::Stable);
        prop_assert!(impossible(Mode::Eval(None), &line, &a).is_none(), "{} → {}", line, a);
    }

    #[test]
    fn collocation_lines_are_values_in_range_or_errors(
        p in prop::array::uniform3(finite()), np in prop::array::uniform3(-1.0..1.0f64),
        t in prop::array::uniform3(prop::array::uniform3(-2.0..2.0f64)),
        lift in prop_oneof![Just(0.0), -1e-15..1e-15f64, -1.0..1.0f64],
    ) {
        // p either anywhere, or lifted off the triangle's plane by a tiny amount
        let p = if lift != 0.0 {
            [(t[0][0] + t[1][0] + t[2][0]) / 3.0, (t[0][1] + t[1][1] + t[2][1]) / 3.0,
             (t[0][2] + t[1][2] + t[2][2]) / 3.0 + lift]
        } else { p };
        let line = json!({"p": p, "np": np, "tri": t}).to_string();
        let a = match radcol::validate::lines::collocate_line(&line) {
            Ok(x) => json!({ "value": x }),
            Err(e) => json!({ "error": e.to_string() }),
        };
        prop_assert!(impossible(Mode::Collocate, &line, &a).is_none(), "{} → {}", line, a);
    }

    #[test]
    fn any_scene_json_is_refused_or_solved_without_panic(v in json_value(), k in 0usize..4) {
        let mut s = base_scenes()[4].clone();
        // graft the generated value somewhere in a valid scene
        match k {
            0 => s = v,
            1 => s["surfaces"][0]["vertices"][1] = v,
            2 => s["mesh"] = v,
            _ => s["surfaces"][1] = v,
        }
        let text = s.to_string();
        let got = std::panic::catch_unwind(|| solve_text(&text, 0));
        prop_assert!(got.is_ok(), "panic on {}", text);
    }
}

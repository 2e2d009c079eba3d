//! Helpers shared by the command-line tests: run the built `radcol` binary.
#![allow(dead_code)] // each test file uses its own subset

use std::io::Write;
use std::process::{Command, Output, Stdio};

pub fn radcol() -> Command {
    Command::new(env!("CARGO_BIN_EXE_radcol"))
}

/// Run `radcol ARGS` with `input` on stdin, whatever its exit status. radcol may refuse its
/// flags and exit before reading: a closed pipe is not a failure here.
pub fn run_with_input(args: &[&str], input: &[u8]) -> Output {
    let mut child = radcol()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("radcol runs");
    let _ = child.stdin.take().expect("stdin").write_all(input);
    child.wait_with_output().expect("radcol finishes")
}

/// Every line of `out`'s standard output parsed as JSON.
pub fn json_lines(out: &Output) -> Vec<serde_json::Value> {
    String::from_utf8(out.stdout.clone())
        .expect("UTF-8 output")
        .lines()
        .map(|l| serde_json::from_str(l).expect("each line is JSON"))
        .collect()
}

/// Run `radcol ARGS` with `input` on stdin, asserting exit 0; every output line parsed as JSON.
pub fn run_json_lines(args: &[&str], input: &str) -> Vec<serde_json::Value> {
    let out = run_with_input(args, input.as_bytes());
    assert!(
        out.status.success(),
        "radcol {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    json_lines(&out)
}

/// The rows of reference/needle.tsv (mpmath; see its header): m n p a b x y z value.
pub fn needle_rows() -> Vec<Vec<&'static str>> {
    include_str!("../../reference/needle.tsv")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split('\t').collect())
        .collect()
}

/// A needle-table row as an `eval --batch` line (with its newline).
pub fn needle_line(r: &[&str]) -> String {
    let f = |i: usize| r[i].parse::<f64>().expect("a number");
    format!(
        "{}\n",
        serde_json::json!({"m": f(0) as u32, "n": f(1) as u32, "p": f(2) as u32,
            "a": f(3), "b": f(4), "x": f(5), "y": f(6), "z": f(7)})
    )
}

/// `radcol eval --batch ARGS` on `input`.
pub fn batch(args: &[&str], input: &str) -> Vec<serde_json::Value> {
    let mut all = vec!["eval", "--batch"];
    all.extend_from_slice(args);
    run_json_lines(&all, input)
}

/// A random query: kind 0 anywhere around, 1 on an edge, 2 at a vertex, 3 outside with z = 0
/// possible; z = a·10^U(−12, 1).
pub fn random_query(rng: &mut radcol::verify::rng::SplitMix64) -> (f64, f64, f64, f64, f64) {
    let a = rng.log_range(0.1, 10.0);
    let b = a * rng.log_range(0.05, 20.0);
    let mut z = a * 10f64.powf(rng.range(-12.0, 1.0));
    let (x, y) = match rng.below(4) {
        0 => (a * rng.range(-1.5, 2.5), b * rng.range(-1.5, 2.5)),
        1 => {
            let t = rng.uniform();
            match rng.below(3) {
                0 => (a * t, 0.0),
                1 => (a, b * t),
                _ => (a * t, b * t),
            }
        }
        2 => [(0.0, 0.0), (a, 0.0), (a, b)][rng.below(3)],
        _ => {
            // outside: beside one of the edges
            let t = rng.range(-0.5, 1.5);
            let d = rng.log_range(1e-6, 2.0);
            if rng.below(4) == 0 {
                z = 0.0;
            }
            match rng.below(3) {
                0 => (a * t, -b * d),
                1 => (a * (1.0 + d), b * t),
                _ => (a * t - b * d, b * t + a * d),
            }
        }
    };
    (a, b, x, y, z)
}

/// Run a prepared `radcol` command, asserting exit 0 (stderr in the message); its output.
pub fn run_ok(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().expect("radcol runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Every Markdown table row of `md` has as many cells as its header row.
pub fn assert_tables_not_ragged(md: &str) {
    let mut cols = None;
    for line in md.lines() {
        if line.starts_with('|') {
            let n = line.matches('|').count();
            match cols {
                None => cols = Some(n),
                Some(c) => assert_eq!(c, n, "ragged table row: {line}"),
            }
        } else {
            cols = None;
        }
    }
}

/// The hunt page's H_0_4_4 needle point [a, b, x, y, z] (a = 0.0165, b = 5.4e-12, P over its
/// middle at z = 8e-5) and its value from mpmath (reference/gen_hunt_h.py's `h`: the inner
/// η-integral in closed form, the outer by `mpmath.quad`) at 100 and 140 digits, which agree
/// to 40 digits.
pub const H044_NEEDLE: [f64; 5] = [
    0.01652208106873459,
    5.414896147048473e-12,
    0.008261040534367454,
    2.7076859418679654e-12,
    0.00007974416338767558,
];
pub const H044_NEEDLE_MPMATH: &str = "9.021019481179764795145346580386302446902e-47";

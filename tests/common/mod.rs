//! Helpers shared by the command-line tests: run the built `radcol` binary.
#![allow(dead_code)] // each test file uses its own subset

use std::io::Write;
use std::process::{Command, Stdio};

pub fn radcol() -> Command {
    Command::new(env!("CARGO_BIN_EXE_radcol"))
}

/// Run `radcol ARGS` with `input` on stdin; every output line parsed as JSON.
pub fn run_json_lines(args: &[&str], input: &str) -> Vec<serde_json::Value> {
    let mut child = radcol()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("radcol runs");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("stdin written");
    let out = child.wait_with_output().expect("radcol finishes");
    assert!(out.status.success(), "radcol {args:?} failed");
    String::from_utf8(out.stdout)
        .expect("UTF-8 output")
        .lines()
        .map(|l| serde_json::from_str(l).expect("each line is JSON"))
        .collect()
}

/// `radcol eval --batch ARGS` on `input`.
pub fn batch(args: &[&str], input: &str) -> Vec<serde_json::Value> {
    let mut all = vec!["eval", "--batch"];
    all.extend_from_slice(args);
    run_json_lines(&all, input)
}

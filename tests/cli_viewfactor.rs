//! The `radcol viewfactor --batch` contract: one answer per line, in order, errors in place.

mod common;
use common::*;

#[test]
fn batch_values_precision_and_errors_in_order() {
    let floor = "[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]";
    let top = "[[0,0,1],[0,1,1],[1,1,1],[1,0,1]]";
    let wall = "[[0,0,0],[0,1,0],[0,1,1],[0,0,1]]";
    let input = format!(
        "{{\"a\":{floor},\"b\":{top}}}\n\
         {{\"a\":{floor},\"b\":{wall}}}\n\
         {{\"a\":{floor},\"b\":[[0,0,1],[1,0,1]]}}\n\
         not json\n\
         {{\"a\":{floor},\"b\":{floor}}}\n"
    );
    let out = run_json_lines(&["viewfactor", "--batch"], &input);
    assert_eq!(out.len(), 5);
    // Howell C-11 and C-14 for unit squares (the values of tests/viewfactor.rs)
    let opp = 0.199_824_895_698_387_38;
    let adj = 0.200_043_776_075_403_16;
    assert!((out[0]["f_ab"].as_f64().unwrap() - opp).abs() < 1e-14);
    assert!((out[1]["f_ba"].as_f64().unwrap() - adj).abs() < 1e-14);
    assert!(out[2]["error"].as_str().unwrap().contains("at least 3"));
    assert!(out[3]["error"].as_str().unwrap().contains("bad input"));
    // coplanar: nothing in front
    assert_eq!(out[4]["f_ab"].as_f64().unwrap(), 0.0);
    let hp = run_json_lines(
        &["viewfactor", "--batch", "--prec", "200"],
        &format!("{{\"a\":{floor},\"b\":{top}}}\n"),
    );
    let s = hp[0]["f_ab"].as_str().unwrap();
    // C-11 for unit squares by mpmath at 50 digits: 0.19982489569838738304159925119306872811824
    assert!(s.starts_with("1.99824895698387383041599251193"), "{s}");
}

#[test]
fn blank_and_non_utf8_lines_are_answered_in_place() {
    use std::io::Write;
    use std::process::Stdio;
    let good =
        b"{\"a\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]],\"b\":[[0,0,1],[0,1,1],[1,1,1],[1,0,1]]}\n";
    let mut input = Vec::new();
    input.extend_from_slice(good);
    input.extend_from_slice(b"\n"); // blank
    input.extend_from_slice(b"{\"a\": \xff\xfe}\n"); // not UTF-8
    input.extend_from_slice(good);
    let mut child = radcol()
        .args(["viewfactor", "--batch"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("radcol runs");
    child.stdin.take().unwrap().write_all(&input).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "a bad line never stops the batch");
    let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4, "one answer per input line: {lines:?}");
    assert!(lines[1]["error"].is_string() && lines[2]["error"].is_string());
    // Howell C-11 for unit squares one apart, after the bad lines as before them
    for i in [0, 3] {
        assert!((lines[i]["f_ab"].as_f64().unwrap() - 0.199_824_895_698_387_38).abs() < 1e-14);
    }
}

//! The command-line contract: `radcol eval h` and `radcol eval --batch` (JSON lines).

mod common;
use common::*;

#[test]
fn eval_h_prints_the_value() {
    // H_{0,0,4} on the reference case "generic"; the digits are those of reference/h4.tsv
    let out = radcol()
        .args([
            "eval", "h", "--moment", "0,0", "--p", "4", "--a", "2", "--b", "1", "--x", "1.5",
            "--y", "0.3", "--z", "0.5",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: f64 = String::from_utf8(out.stdout)
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    assert!((v - 6.181326539185454).abs() < 1e-14);
}

#[test]
fn eval_h_at_high_precision_prints_all_digits() {
    let out = radcol()
        // y is the exact decimal value of the f64 nearest 0.3, which the table's row uses
        .args([
            "eval", "h", "--moment", "0,0", "--a", "2", "--b", "1", "--x", "1.5",
        ])
        .args([
            "--y",
            "0.299999999999999988897769753748434595763683319091796875",
            "--z",
            "0.5",
            "--prec",
            "256",
        ])
        .output()
        .unwrap();
    let s = String::from_utf8(out.stdout).unwrap();
    // reference/h4.tsv row "generic", H_0_0_4, 45 digits
    assert!(
        s.starts_with("6.1813265391854542923504066057419986688493810"),
        "{s}"
    );
}

#[test]
fn eval_h_rejects_bad_numbers_with_a_message() {
    let out = radcol()
        .args([
            "eval", "h", "--moment", "0,0", "--a", "two", "--b", "1", "--x", "0", "--y", "0",
            "--z", "1",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--a 'two' is not a number"));
    let out = radcol()
        .args([
            "eval", "h", "--moment", "0,0", "--a", "2", "--b", "1", "--x", "1", "--y", "0.2",
            "--z", "0",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("diverges"));
}

#[test]
fn batch_answers_every_line_in_order_and_survives_bad_ones() {
    let input = r#"{"m":0,"n":0,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}
not json
{"m":0,"n":0,"p":4,"a":2,"b":1,"x":1.0,"y":0.25,"z":0}
{"m":1,"n":1,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5,"extra":1}
{"m":1,"n":0,"p":4,"a":2,"b":1,"x":1.5,"y":0.3}
{"m":3,"n":2,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}
{"m":1,"n":1,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}
"#;
    let out = batch(&[], input);
    assert_eq!(out.len(), 7);
    assert!((out[0]["value"].as_f64().unwrap() - 6.181326539185454).abs() < 1e-14);
    assert!(out[1]["error"].as_str().unwrap().contains("not valid JSON"));
    assert!(out[2]["error"].as_str().unwrap().contains("diverges"));
    assert!(
        out[3]["error"]
            .as_str()
            .unwrap()
            .contains("unknown field 'extra'")
    );
    assert!(
        out[4]["error"]
            .as_str()
            .unwrap()
            .contains("missing field 'z'")
    );
    assert!(
        out[5]["error"]
            .as_str()
            .unwrap()
            .contains("not implemented")
    );
    // reference/h4.tsv row "generic", H_1_1_4
    assert!((out[6]["value"].as_f64().unwrap() - 3.1537702050732176).abs() < 1e-14);
}

#[test]
fn batch_with_prec_returns_decimal_strings() {
    let out = batch(
        &["--prec", "256"],
        "{\"m\":1,\"n\":0,\"p\":4,\"a\":2,\"b\":1,\"x\":\"1.5\",\"y\":0.3,\"z\":0.5}\n",
    );
    let s = out[0]["value"].as_str().expect("a string at --prec");
    // y = 0.3 here is the f64 nearest 0.3 (a JSON number), x the exact decimal 1.5
    assert!(
        s.starts_with("9.1437226240644133616308094788111059991248373"),
        "{s}"
    );
}

#[test]
fn paper_form_is_selectable() {
    let out = batch(
        &["--form", "paper"],
        "{\"m\":0,\"n\":0,\"p\":4,\"a\":2,\"b\":1,\"x\":-1,\"y\":0.3,\"z\":0}\n",
    );
    assert!(out[0]["error"].as_str().unwrap().contains("paper form"));
}

#[test]
fn help_describes_the_commands() {
    let out = radcol().arg("--help").output().unwrap();
    let s = String::from_utf8(out.stdout).unwrap();
    for cmd in ["eval", "verify", "reference"] {
        assert!(s.contains(cmd), "{s}");
    }
}

//! The command-line contract for p = 2, m + n ≤ 4 with p = 4, and Li₂: `radcol eval --batch`
//! lines and `radcol eval li2`. Expected values come from quadrature (tests/h2.rs,
//! tests/recursion.rs check the same functions against it) or from known Li₂ values.

mod common;
use common::*;

/// The value of H by quadrature in this process (library call), for the batch to match.
fn quad(m: u32, n: u32, p: u32, (a, b, x, y, z): (f64, f64, f64, f64, f64)) -> f64 {
    use radcol::kernels::Query;
    use radcol::precision::{Precision, Real};
    use rug::Float;
    let _g = Precision::set(200);
    let c = |v: f64| <Float as Real>::from_f64(v);
    let q = Query::new(c(a), c(b), c(x), c(y), c(z));
    let tol = c(1e-40);
    let e = if p == 2 {
        radcol::verify::hquad::h2_semi_analytic(m, n, &q, &tol).unwrap()
    } else {
        radcol::verify::hquad::h_semi_analytic(m, n, &q, &tol).unwrap()
    };
    e.value.to_f64()
}

#[test]
fn batch_serves_p2_and_p4_up_to_degree_4() {
    let pt = (2.0, 1.0, 1.5, 0.3, 0.5);
    let kernels: [(u32, u32, u32); 9] = [
        (0, 0, 2),
        (1, 0, 2),
        (1, 1, 2),
        (0, 2, 2),
        (2, 0, 4),
        (0, 3, 4),
        (2, 2, 4),
        (4, 0, 4),
        (1, 3, 4),
    ];
    let input: String = kernels
        .iter()
        .map(|(m, n, p)| {
            format!(
                "{{\"m\":{m},\"n\":{n},\"p\":{p},\"a\":2,\"b\":1,\"x\":1.5,\"y\":0.3,\"z\":0.5}}\n"
            )
        })
        .collect();
    let out = batch(&[], &input);
    assert_eq!(out.len(), kernels.len());
    for ((m, n, p), o) in kernels.iter().zip(&out) {
        let got = o["value"].as_f64().unwrap_or_else(|| panic!("{o}"));
        let want = quad(*m, *n, *p, pt);
        assert!(
            ((got - want) / want).abs() < 1e-13,
            "H_{{{m},{n},{p}}}: {got} vs {want}"
        );
    }
}

#[test]
fn batch_errors_for_p2_and_degree_5() {
    let input = r#"{"m":2,"n":1,"p":2,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}
{"m":3,"n":2,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}
{"m":0,"n":0,"p":2,"a":2,"b":1,"x":1.0,"y":0.25,"z":0}
{"m":0,"n":0,"p":2,"a":2,"b":1,"x":3.0,"y":0.25,"z":0}
"#;
    let out = batch(&[], input);
    assert!(
        out[0]["error"]
            .as_str()
            .unwrap()
            .contains("not implemented")
    );
    assert!(out[0]["error"].as_str().unwrap().contains("p = 2"));
    assert!(
        out[1]["error"]
            .as_str()
            .unwrap()
            .contains("not implemented")
    );
    assert!(out[2]["error"].as_str().unwrap().contains("diverges"));
    let v = out[3]["value"].as_f64().unwrap();
    let want = quad(0, 0, 2, (2.0, 1.0, 3.0, 0.25, 0.0));
    assert!(((v - want) / want).abs() < 1e-13, "{v} vs {want}");
}

#[test]
fn batch_p2_with_prec_gives_all_digits() {
    let out = batch(
        &["--prec", "256"],
        "{\"m\":0,\"n\":0,\"p\":2,\"a\":\"2\",\"b\":\"1\",\"x\":\"1.5\",\"y\":\"0.25\",\"z\":\"0.5\"}\n",
    );
    let s = out[0]["value"].as_str().expect("a string at --prec");
    let got = <rug::Float as radcol::precision::Real>::parse_decimal(s).unwrap();
    let want = {
        use radcol::precision::{Precision, Real};
        let _g = Precision::set(300);
        let c = |v: f64| <rug::Float as Real>::from_f64(v);
        let q = radcol::kernels::Query::new(c(2.0), c(1.0), c(1.5), c(0.25), c(0.5));
        radcol::verify::hquad::h2_semi_analytic(0, 0, &q, &c(1e-70))
            .unwrap()
            .value
    };
    let e = radcol::precision::rel_err(&got, &want);
    assert!(s.len() > 70 && e < 1e-70, "{s}: {e:e}");
}

#[test]
fn batch_li2_lines() {
    let input = r#"{"fn":"li2","re":1,"im":0}
{"fn":"li2","re":-1,"im":0}
{"fn":"li2","re":0.5,"im":0}
{"fn":"li2","re":0,"im":1}
{"fn":"li2","re":0.5}
{"fn":"li2","re":0.5,"im":0,"extra":1}
{"fn":"zeta","re":0.5,"im":0}
"#;
    let out = batch(&[], input);
    let pi2 = std::f64::consts::PI.powi(2);
    let close = |v: &serde_json::Value, re: f64, im: f64| {
        let (r, i) = (v["re"].as_f64().unwrap(), v["im"].as_f64().unwrap());
        assert!(
            (r - re).abs() < 1e-15 && (i - im).abs() < 1e-15,
            "{v} vs {re} {im}"
        );
    };
    close(&out[0], pi2 / 6.0, 0.0);
    close(&out[1], -pi2 / 12.0, 0.0);
    // Li₂(½) = π²/12 − ln²2/2
    close(
        &out[2],
        pi2 / 12.0 - std::f64::consts::LN_2.powi(2) / 2.0,
        0.0,
    );
    // Li₂(i) = −π²/48 + i·G (Catalan's constant)
    close(&out[3], -pi2 / 48.0, 0.915_965_594_177_219);
    assert!(
        out[4]["error"]
            .as_str()
            .unwrap()
            .contains("missing field 'im'")
    );
    assert!(
        out[5]["error"]
            .as_str()
            .unwrap()
            .contains("unknown field 'extra'")
    );
    assert!(
        out[6]["error"]
            .as_str()
            .unwrap()
            .contains("unknown function")
    );
}

#[test]
fn batch_li2_with_prec_gives_strings() {
    let out = batch(
        &["--prec", "256"],
        "{\"fn\":\"li2\",\"re\":\"1\",\"im\":\"0\"}\n",
    );
    let re = out[0]["re"].as_str().expect("a string");
    // π²/6 = 1.64493406684822643647241516664602518921894990120679843773555822937...
    assert!(
        re.starts_with("1.644934066848226436472415166646025189218949901206798437735558229"),
        "{re}"
    );
    assert!(out[0]["im"].as_str().is_some());
}

#[test]
fn eval_li2_subcommand() {
    let out = radcol()
        .args(["eval", "li2", "--re", "0", "--im", "1"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let g = 0.915_965_594_177_219_f64;
    assert!((v["im"].as_f64().unwrap() - g).abs() < 1e-15, "{v}");
    let out = radcol()
        .args([
            "eval", "li2", "--re", "-2.5", "--im", "0.25", "--prec", "128",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["re"].as_str().unwrap().len() > 30);
    let out = radcol()
        .args(["eval", "li2", "--re", "abc", "--im", "0"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("abc"));
}

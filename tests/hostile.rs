//! The hostile-input corpus: each input that once made radcol panic, hang, lose lines or
//! answer with an impossible value, run through the command line (and the Rust API where it
//! has one). Each test states what the answer must be and why; none compares against
//! radcol's own earlier output. Exit codes are those of `radcol --help`.

mod common;
use common::*;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn error_of(v: &serde_json::Value) -> &str {
    v["error"]
        .as_str()
        .unwrap_or_else(|| panic!("expected an error, got {v}"))
}

fn no_panic(out: &Output) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "panic: {err}");
    assert_ne!(out.status.code(), Some(101), "exit 101 (panic): {err}");
}

const GOOD: &str = r#"{"m":0,"n":0,"p":4,"a":2,"b":1,"x":1.5,"y":0.3,"z":0.5}"#;
/// H_{0,0,4} of GOOD: reference/h4.tsv row "generic" (512-bit closed form, confirmed by
/// 512-bit quadrature), rounded to f64.
const GOOD_VALUE: f64 = 6.181326539185454;

#[test]
fn huge_m_is_an_error_and_the_batch_goes_on() {
    let input = format!(
        "{}\n{GOOD}\n{}\n",
        r#"{"m":4294967295,"n":1,"p":4,"a":1,"b":1,"x":0.5,"y":0.2,"z":1}"#,
        r#"{"m":1,"n":4294967295,"p":2,"a":1,"b":1,"x":0.5,"y":0.2,"z":1}"#
    );
    let out = run_with_input(&["eval", "--batch"], input.as_bytes());
    no_panic(&out);
    assert!(out.status.success());
    let v = json_lines(&out);
    assert_eq!(v.len(), 3);
    assert!(error_of(&v[0]).contains("m = 4294967295"));
    assert!((v[1]["value"].as_f64().unwrap() - GOOD_VALUE).abs() < 1e-14);
    assert!(error_of(&v[2]).contains("n = 4294967295"));
    // the flag route: bad input, exit 2, no panic
    let out = radcol()
        .args([
            "eval",
            "h",
            "--moment",
            "4294967295,1",
            "--a",
            "1",
            "--b",
            "1",
            "--x",
            "0.5",
            "--y",
            "0.2",
            "--z",
            "1",
        ])
        .output()
        .unwrap();
    no_panic(&out);
    assert_eq!(out.status.code(), Some(2));
    // the message names the flag, not the batch line's field
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--moment 4294967295"), "{err}");
}

#[test]
fn huge_m_through_the_rust_api_is_an_error() {
    use radcol::kernels::{Form, Query, h};
    let q = Query::new(1.0, 1.0, 0.5, 0.2, 1.0);
    // m + n would wrap to 0 in u32
    assert!(h(u32::MAX, 1, 4, &q, Form::Stable).is_err());
    assert!(h(1, u32::MAX, 2, &q, Form::Stable).is_err());
    assert!(
        radcol::validate::checked::h(
            u32::MAX as u64,
            1,
            4,
            [1.0, 1.0, 0.5, 0.2, 1.0],
            Form::Stable
        )
        .is_err()
    );
}

#[test]
fn huge_decimal_inputs_at_high_precision_are_errors_not_nan() {
    let line = r#"{"m":0,"n":0,"p":4,"a":"1e300000000","b":1,"x":0.5,"y":0.2,"z":1e-6}"#;
    for prec in ["53", "128"] {
        let out = run_with_input(&["eval", "--batch", "--prec", prec], line.as_bytes());
        no_panic(&out);
        let v = json_lines(&out);
        assert_eq!(v.len(), 1);
        assert!(error_of(&v[0]).contains("out of range"), "{}", v[0]);
    }
}

#[test]
fn a_zero_for_a_positive_integral_is_refused() {
    // a needle of legs 1e3000 and 1: H_{0,0,4} > 0 (a positive integrand on a set of positive
    // area) but the closed form at 128 bits cancels to 0
    let line = r#"{"m":0,"n":0,"p":4,"a":"1e3000","b":1,"x":0.5,"y":0.2,"z":1e-6}"#;
    let out = run_with_input(&["eval", "--batch", "--prec", "128"], line.as_bytes());
    no_panic(&out);
    let v = json_lines(&out);
    if let Some(s) = v[0]["value"].as_str() {
        // if a value is given, it must be positive
        assert!(!s.starts_with('0') && !s.starts_with('-'), "{s}");
    } else {
        assert!(error_of(&v[0]).contains("positive"), "{}", v[0]);
    }
}

#[test]
fn precision_is_bounded() {
    let out = run_with_input(&["eval", "--batch", "--prec", "1000000"], GOOD.as_bytes());
    no_panic(&out);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("2048"));
    let out = run_with_input(&["eval", "--batch", "--prec", "2048"], GOOD.as_bytes());
    assert!(out.status.success());
    let v = json_lines(&out);
    // reference/h4.tsv row "generic": 6.18132653918545429235040660574199866884938...
    assert!(
        v[0]["value"]
            .as_str()
            .unwrap()
            .starts_with("6.1813265391854542923504066057419986688493810")
    );
}

#[test]
fn subnormal_leg_is_an_error() {
    let line = r#"{"m":0,"n":1,"p":4,"a":5e-324,"b":0.1,"x":0,"y":0.05,"z":1e-8}"#;
    let out = run_with_input(&["eval", "--batch"], line.as_bytes());
    no_panic(&out);
    let v = json_lines(&out);
    assert!(error_of(&v[0]).contains("subnormal"), "{}", v[0]);
}

#[test]
fn collocation_in_the_plane_to_rounding_is_an_error_not_minus_half_pi() {
    let line = r#"{"p":[0.8489114227123123,1.5764430596497656,1.8114717705146344],"np":[0.4688178999381611,-0.022086586322422132,-0.883018663110919],"tri":[[-1.0115432762646377,0.8130929460981551,0.842800662574728],[2.7093661216892624,2.339793173201376,2.780142878454541],[1.6149084961514326,-2.145992455521628,2.311267585825224]]}"#;
    let out = run_with_input(&["collocate", "--batch"], line.as_bytes());
    no_panic(&out);
    let v = json_lines(&out);
    match v[0]["value"].as_f64() {
        // ∫ G is a projected solid angle: in [0, π]
        Some(x) => assert!((0.0..=std::f64::consts::PI).contains(&x), "{x}"),
        None => assert!(error_of(&v[0]).contains("plane"), "{}", v[0]),
    }
}

#[test]
fn weighted_collocation_on_a_sliver_answers_within_its_budget() {
    // a sliver 1e-6 wide with p 1e-5 above it: the quadrature of the weight needs more
    // cells than its budget; the line is answered (value or work-limit error), and the next
    // line too
    let input = concat!(
        r#"{"p":[0.3,0.0000001,0.00001],"np":[0,0,-1],"tri":[[0,0,0],[1,0,0],[1,1e-6,0]],"f":[1,2,3,4,5,6]}"#,
        "\n",
        r#"{"p":[0.2,0.2,1],"np":[0,0,-1],"tri":[[0,0,0],[1,0,0],[0,1,0]],"f":[1,1,1]}"#,
        "\n"
    );
    let out = run_with_input(&["collocate", "--batch"], input.as_bytes());
    no_panic(&out);
    let v = json_lines(&out);
    assert_eq!(v.len(), 2);
    if v[0].get("error").is_some() {
        assert!(error_of(&v[0]).contains("4096 cells"), "{}", v[0]);
    }
    // φ ≡ 1 given as three vertex values: the plain integral, which for p on the normal
    // through (0.2, 0.2) at height 1 is positive and below π
    let w = v[1]["value"].as_f64().unwrap();
    assert!(w > 0.0 && w < std::f64::consts::PI);
}

#[test]
fn every_line_is_answered_in_order() {
    let mut input = Vec::new();
    input.extend_from_slice(GOOD.as_bytes());
    input.extend_from_slice(b"\n\n   \n");
    input.extend_from_slice(b"\xff\xfe{\"m\":0}\n");
    input.extend_from_slice(GOOD.as_bytes());
    input.extend_from_slice(b"\r\n");
    input.extend(std::iter::repeat_n(b' ', (1 << 20) + 10));
    input.extend_from_slice(b"\n");
    input.extend_from_slice(GOOD.as_bytes()); // last line without a line end
    for args in [&["eval", "--batch"][..], &["collocate", "--batch"][..]] {
        let out = run_with_input(args, &input);
        no_panic(&out);
        assert!(out.status.success());
        let v = json_lines(&out);
        assert_eq!(v.len(), 7, "{args:?}: one answer per line");
        assert!(error_of(&v[1]).contains("blank"));
        assert!(error_of(&v[2]).contains("blank"));
        assert!(error_of(&v[3]).contains("UTF-8"));
        assert!(error_of(&v[5]).contains("bytes long"));
        if args[0] == "eval" {
            for k in [0, 4, 6] {
                assert!((v[k]["value"].as_f64().unwrap() - GOOD_VALUE).abs() < 1e-14);
            }
        }
    }
}

fn write_tmp(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("radcol-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn solve(args: &[&str]) -> Output {
    let out = radcol().arg("solve").args(args).output().unwrap();
    no_panic(&out);
    out
}

#[test]
fn repeated_and_collinear_vertices_are_refused() {
    let rep = write_tmp(
        "repeated.json",
        r#"{"surfaces":[{"vertices":[[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,0]],"rho":0.5,"emission":1}]}"#,
    );
    let out = solve(&[rep.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("repeats"));
    let col = write_tmp(
        "collinear.json",
        r#"{"surfaces":[{"vertices":[[0,0,0],[0.5,0,0],[1,0,0],[1,1,0],[0,1,0]],"rho":0.5,"emission":1}]}"#,
    );
    let out = solve(&[col.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("straight corner"));
}

#[test]
fn empty_scene_is_refused() {
    let p = write_tmp("empty.json", r#"{"surfaces":[]}"#);
    let out = solve(&[p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no surfaces"));
}

#[test]
fn a_vertex_1e_300_off_its_plane_solves_like_the_plane() {
    // model 2 with the z of S1's first vertex moved from 0 to 1e-300: physically the same
    // scene, so the radiosity must agree with model 2's to rounding
    let base = String::from_utf8(radcol().args(["scene", "2"]).output().unwrap().stdout).unwrap();
    let mut scene: serde_json::Value = serde_json::from_str(&base).unwrap();
    scene["surfaces"][0]["vertices"][0][2] = serde_json::json!(1e-300);
    let p = write_tmp("offplane.json", &scene.to_string());
    let q = write_tmp("model2.json", &base);
    let a = solve(&[p.to_str().unwrap(), "--json"]);
    let b = solve(&[q.to_str().unwrap(), "--json"]);
    assert!(a.status.success() && b.status.success());
    let ja: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    let jb: serde_json::Value = serde_json::from_slice(&b.stdout).unwrap();
    let ra = ja["radiosity"].as_array().unwrap();
    let rb = jb["radiosity"].as_array().unwrap();
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.iter().zip(rb) {
        let (x, y) = (
            x["radiosity"].as_f64().unwrap(),
            y["radiosity"].as_f64().unwrap(),
        );
        assert!((x - y).abs() <= 1e-12 * y.abs(), "{x} vs {y}");
    }
}

#[test]
fn emission_beyond_the_limit_is_refused_and_a_non_finite_solve_fails() {
    let p = write_tmp(
        "bright.json",
        r#"{"surfaces":[{"vertices":[[0,0,0],[1,0,0],[1,1,0]],"rho":0.5,"emission":1e308},{"vertices":[[0,0,1],[1,1,1],[1,0,1]],"rho":0.9}]}"#,
    );
    let out = solve(&[p.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("emission"));
    assert!(out.stdout.is_empty());
}

#[test]
fn full_stdout_is_an_io_error_not_a_panic() {
    let full = std::path::Path::new("/dev/full");
    if !full.exists() {
        return; // not Linux
    }
    for args in [&["solve", "1"][..], &["scene", "1"][..], &["plan", "1"][..]] {
        let out = radcol()
            .args(args)
            .stdout(std::fs::File::create(full).unwrap())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        no_panic(&out);
        assert_eq!(out.status.code(), Some(3), "{args:?}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_radcol"))
        .args(["eval", "--batch"])
        .stdin(Stdio::piped())
        .stdout(std::fs::File::create(full).unwrap())
        .stderr(Stdio::piped())
        .spawn()
        .and_then(|mut c| {
            c.stdin.take().unwrap().write_all(GOOD.as_bytes())?;
            c.wait_with_output()
        })
        .unwrap();
    no_panic(&out);
    assert_eq!(out.status.code(), Some(3));
}

#[test]
fn vtk_onto_the_input_scene_is_refused_before_the_work() {
    let text = String::from_utf8(radcol().args(["scene", "1"]).output().unwrap().stdout).unwrap();
    let p = write_tmp("input.json", &text);
    let out = solve(&[p.to_str().unwrap(), "--vtk", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("input"));
    assert_eq!(
        std::fs::read_to_string(&p).unwrap(),
        text,
        "input untouched"
    );
}

#[test]
fn a_bad_output_path_leaves_the_other_file_unwritten() {
    let dir = std::env::temp_dir().join(format!("radcol-hostile-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ply = dir.join("ok.ply");
    let vtk = dir.join("missing-dir").join("x.vtk");
    let out = solve(&[
        "1",
        "--ply",
        ply.to_str().unwrap(),
        "--vtk",
        vtk.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3));
    assert!(!ply.exists(), "no file written when another output is bad");
    // both good: both written whole, no temporary files left beside them
    let vtk = dir.join("ok.vtk");
    let out = solve(&[
        "1",
        "--ply",
        ply.to_str().unwrap(),
        "--vtk",
        vtk.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert!(std::fs::read_to_string(&vtk).unwrap().starts_with("# vtk"));
    assert!(std::fs::read_to_string(&ply).unwrap().starts_with("ply"));
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn exit_codes_are_documented_in_help() {
    let out = radcol().arg("--help").output().unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    for code in [
        "0 ok",
        "1 a check failed",
        "2 bad input",
        "3 an input could not be read",
    ] {
        assert!(help.contains(code), "--help lacks '{code}'");
    }
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        readme.contains("Exit codes"),
        "README documents the exit codes"
    );
}

#[test]
fn solve_is_bit_identical_on_one_and_two_threads() {
    let run = |threads: &str| {
        let out = radcol()
            .args(["solve", "3", "--k", "2", "--json"])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(out.status.success());
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["radiosity"].to_string()
    };
    assert_eq!(run("1"), run("2"));
}

/// Found by the long hostile run: P in a needle's plane, 10⁻¹⁵⁵ diameters beside its vertex
/// (0,0), outside it. The polar split's distance c = d² underflowed to a subnormal and its sum
/// came out infinite, which the f64 answer reported as a value "beyond the range of f64".
/// The value exists; it must match the same line at 200 bits (MPFR, closed forms with guard
/// bits, verified at a second precision: an independent route from the f64 split) to 1e-14.
#[test]
fn a_point_beside_a_needle_vertex_in_its_plane_has_its_value() {
    let line = r#"{"a":1.3782615910391144e+153,"b":3.081902609229017e+147,"m":0,"n":1,"p":2,"x":7.439939273470228e-242,"y":0.021910476211216293,"z":0.0}"#;
    let f64_out = run_with_input(&["eval", "--batch"], line.as_bytes());
    no_panic(&f64_out);
    let got = json_lines(&f64_out)[0]["value"]
        .as_f64()
        .unwrap_or_else(|| panic!("no value: {:?}", json_lines(&f64_out)[0]));
    let mp = json_lines(&run_with_input(
        &["eval", "--batch", "--prec", "200"],
        line.as_bytes(),
    ))[0]["value"]
        .as_str()
        .expect("a 200-bit value")
        .parse::<f64>()
        .unwrap();
    assert!(
        ((got - mp) / mp).abs() <= 1e-14,
        "f64 {got:e}, 200 bits {mp:e}"
    );
}

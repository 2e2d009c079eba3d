//! One consistent command line, through the binary (the walk of clap's command tree — help
//! on every flag, exit codes in every `--help`, `--threads` on every parallel command — is in
//! src/cli/consistency_tests.rs, as tests may not use the CLI module): a flag means the same everywhere (`--n` an element count,
//! `--k` cells per side, `--threads` a thread count that does not change the numbers), `-`
//! reads a scene from standard input, and the exit codes are the documented ones (0 ok, 1 a
//! check failed or no result, 2 bad input or usage, 3 I/O).
//!
//! Expected values are independent of radcol's output: element counts from the meshing rule
//! (4k² per model-1 mesh, 8k² for model 3), H_{0,0,4} from reference/h4.tsv, the codes from
//! `validate::exit`.

mod common;
use common::*;
use std::process::Output;

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn subcommand_help_ends_with_its_exit_codes() {
    // the codes at the end of a subcommand's --help (every one: src/cli/consistency_tests.rs)
    let out = radcol().args(["solve", "--help"]).output().unwrap();
    let help = String::from_utf8(out.stdout).unwrap();
    for code in [
        "0 solved",
        "1 no reliable solution",
        "2 bad input",
        "3 an input",
    ] {
        assert!(help.contains(code), "solve --help lacks '{code}'");
    }
}

#[test]
fn n_is_an_element_count_and_k_cells_per_side_everywhere() {
    // model 3 (four rectangles ... eight triangles at k = 1): 8k² elements; model 1: 4k²
    for args in [
        ["solve", "3", "--n", "32", "--json"],
        ["plan", "3", "--n", "32", "--json"],
        ["solve", "3", "--k", "2", "--json"],
        ["plan", "3", "--k", "2", "--json"],
    ] {
        let v = json(&radcol().args(args).output().unwrap());
        assert_eq!(v["elements"], 32, "{args:?}");
    }
    for args in [
        ["assemble", "--model", "1", "--n", "16", "--json"],
        ["assemble", "--model", "1", "--k", "2", "--json"],
    ] {
        let v = json(&radcol().args(args).output().unwrap());
        assert_eq!(v["entries"], 256, "{args:?}");
        assert_eq!(v["n"], 16, "{args:?}");
    }
    // `radcol scene 3 --n 32` writes mesh.k = 2
    let out = radcol().args(["scene", "3", "--n", "32"]).output().unwrap();
    let v = json(&out);
    assert_eq!(v["mesh"]["k"], 2);
    // --n and --k together, and an --n no k gives: usage errors
    let out = radcol()
        .args(["solve", "3", "--n", "32", "--k", "2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = radcol().args(["solve", "3", "--n", "33"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("8·k²"), "{}", stderr(&out));
    // eval h: the exponents are --moment; --n there is refused with the advice
    let out = radcol()
        .args([
            "eval", "h", "--m", "1", "--n", "0", "--a", "2", "--b", "1", "--x", "0.5", "--y",
            "0.2", "--z", "1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--moment 1,0"), "{}", stderr(&out));
}

#[test]
fn results_are_bit_identical_on_one_and_two_threads() {
    let runs = |args: &[&str], key: &str| {
        let get = |t: &str| {
            let mut a = args.to_vec();
            a.extend(["--threads", t]);
            json(&radcol().args(&a).output().unwrap())[key].to_string()
        };
        let (one, two) = (get("1"), get("2"));
        assert!(one.len() > 2, "{args:?}: {one}");
        assert_eq!(one, two, "{args:?}");
    };
    runs(&["solve", "3", "--k", "2", "--json"], "radiosity");
    runs(
        &["solve", "3", "--k", "1", "--degree", "1", "--json"],
        "radiosity",
    );
    runs(
        &["solve", "1", "--k", "4", "--solver", "gmres", "--json"],
        "radiosity",
    );
    runs(&["assemble", "--model", "2", "--n", "64", "--json"], "sum");
    runs(&["plan", "3", "--k", "3", "--json"], "partial");
    runs(&["viewfactors", "3", "--json"], "F");
}

#[test]
fn dash_reads_the_scene_from_stdin() {
    let scene = radcol().args(["scene", "3"]).output().unwrap().stdout;
    let from_stdin = json(&run_with_input(
        &["solve", "-", "--k", "2", "--json"],
        &scene,
    ));
    let from_model = json(
        &radcol()
            .args(["solve", "3", "--k", "2", "--json"])
            .output()
            .unwrap(),
    );
    assert_eq!(from_stdin["radiosity"], from_model["radiosity"]);
    let p = json(&run_with_input(
        &["plan", "-", "--n", "32", "--json"],
        &scene,
    ));
    assert_eq!(p["elements"], 32);
    let f = json(&run_with_input(&["viewfactors", "-", "--json"], &scene));
    assert_eq!(f["F"].as_array().unwrap().len(), 4);
    // a bad scene on stdin: bad input, named as standard input
    let out = run_with_input(&["solve", "-"], b"{\"surfaces\": [");
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("standard input"), "{}", stderr(&out));
}

#[test]
fn unreadable_inputs_exit_3_and_bad_ones_2() {
    for cmd in ["plan", "solve", "viewfactors"] {
        let out = radcol()
            .args([cmd, "/no/such/scene.json"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(3), "{cmd}");
        assert!(stderr(&out).contains("cannot read"), "{cmd}");
        let out = radcol().args([cmd, "9"]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{cmd} 9");
    }
    let out = radcol()
        .args(["import", "/no/such/room.obj"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
}

#[test]
fn verify_exits_1_when_a_check_fails() {
    // the f64 stable form is about 1e-16..1e-15 off the 256-bit values: a tolerance of 1e-18
    // cannot pass, the default 1e-14 does
    let out = radcol()
        .args(["verify", "--points", "5", "--tolerance", "1e-18"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("FAILED"));
    let out = radcol()
        .args(["verify", "--points", "5", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["passed"], true);
    assert_eq!(v["failures"].as_array().unwrap().len(), 0);
    let out = radcol()
        .args(["verify", "--points", "5", "--tolerance", "1e-18", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["passed"], false);
}

#[test]
fn collocate_help_defines_its_integral() {
    let out = radcol().args(["collocate", "--help"]).output().unwrap();
    let h = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "G(p,q) = ⟨q−p, n_p⟩ ⟨p−q, n_q⟩ / |p−q|⁴",
        "π × the view factor",
        "behind p's tangent plane",
        "(v₁−v₀)×(v₂−v₀)",
    ] {
        assert!(h.contains(needle), "collocate --help lacks '{needle}'");
    }
}

#[test]
fn prec_has_one_range_everywhere() {
    // 16 to 2048 bits (validate::limits) in eval, viewfactor and reference
    for args in [
        vec!["eval", "--batch", "--prec", "4096"],
        vec!["viewfactor", "--batch", "--prec", "4096"],
        vec![
            "reference",
            "--prec",
            "4096",
            "--out",
            "/nonexistent/h4.tsv",
        ],
        vec!["eval", "--batch", "--prec", "8"],
        vec!["viewfactor", "--batch", "--prec", "8"],
    ] {
        let out = run_with_input(&args, b"");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr(&out).contains("2048"), "{args:?}: {}", stderr(&out));
    }
}

#[test]
fn eval_li2_refuses_form() {
    let out = radcol()
        .args(["eval", "li2", "--re", "0.5", "--im", "0", "--form", "paper"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("one formula"), "{}", stderr(&out));
}

#[test]
fn batch_lines_default_p_to_4_like_eval_h() {
    // reference/h4.tsv row "generic": H_0_0_4(2, 1, 1.5, 0.3, 0.5) = 6.18132653918545429…
    let v = batch(
        &[],
        "{\"m\":0,\"n\":0,\"a\":2,\"b\":1,\"x\":1.5,\"y\":0.3,\"z\":0.5}\n",
    );
    let got = v[0]["value"].as_f64().unwrap();
    assert!((got - 6.181326539185454).abs() < 1e-14, "{v:?}");
    let out = radcol()
        .args([
            "eval", "h", "--a", "2", "--b", "1", "--x", "1.5", "--y", "0.3", "--z", "0.5",
        ])
        .output()
        .unwrap();
    let flag: f64 = String::from_utf8(out.stdout)
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    assert_eq!(flag, got);
    // p = 2 still chosen explicitly
    let v = batch(
        &[],
        "{\"m\":0,\"n\":0,\"p\":2,\"a\":2,\"b\":1,\"x\":1.5,\"y\":0.3,\"z\":0.5}\n",
    );
    assert!(v[0]["value"].as_f64().unwrap() != got);
}

#[test]
fn eval_h_errors_name_the_flag() {
    let base = [
        "eval", "h", "--a", "2", "--b", "1", "--x", "0.5", "--y", "0.2",
    ];
    let case = |extra: &[&str], needle: &str, code: i32| {
        let out = radcol().args(base).args(extra).output().unwrap();
        assert_eq!(out.status.code(), Some(code), "{extra:?}");
        let e = stderr(&out);
        assert!(e.contains(needle), "{extra:?}: {e}");
        assert!(!e.contains("field '"), "{extra:?} names a JSON field: {e}");
    };
    case(&["--z", "1e400"], "--z 1e400", 2);
    case(&["--z", "-1"], "--z", 2);
    case(&["--z", "1", "--moment", "5,0"], "--moment", 2);
    case(&["--z", "1", "--p", "3"], "--p", 2);
    case(&["--z", "1", "--prec", "64", "--moment", "0,0"], "", 0);
    let out = radcol()
        .args([
            "eval", "h", "--a", "0", "--b", "1", "--x", "0.5", "--y", "0.2", "--z", "1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--a"), "{}", stderr(&out));
}

//! `radcol plan` and `radcol solve` from the shell: a closed cube whose radiosity is known in
//! closed form, the JSON contracts, the VTK/PLY files, and bad scene files.

mod common;
use common::{radcol, run_ok};

/// The unit cube with inward normals, ρ and E the same on every face.
fn cube(rho: f64, e: f64) -> String {
    let faces = [
        (
            "bottom",
            [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
            [0, 0, 1],
        ),
        (
            "top",
            [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
            [0, 0, -1],
        ),
        (
            "front",
            [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]],
            [0, 1, 0],
        ),
        (
            "back",
            [[0, 1, 0], [1, 1, 0], [1, 1, 1], [0, 1, 1]],
            [0, -1, 0],
        ),
        (
            "left",
            [[0, 0, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1]],
            [1, 0, 0],
        ),
        (
            "right",
            [[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]],
            [-1, 0, 0],
        ),
    ];
    let s: Vec<String> = faces
        .iter()
        .map(|(n, v, nn)| {
            format!(
                r#"{{"name":"{n}","vertices":{v:?},"normal":{nn:?},"rho":{rho},"emission":{e}}}"#
            )
        })
        .collect();
    format!(
        r#"{{"name":"cube","surfaces":[{}],"mesh":{{"k":3}}}}"#,
        s.join(",")
    )
}

fn write_tmp(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("radcol-cli-solve-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn closed_cube_radiosity_is_e_over_one_minus_rho() {
    // In a closed box Σ_j ∫_{Δ_j} G(t_i, q) dS = π for every node (Nusselt), so K u = ρ u for
    // constant u and the exact solution is b = E/(1 − ρ) on every element: 1/(1 − 0.6) = 2.5.
    let path = write_tmp("cube.json", &cube(0.6, 1.0));
    let vtk = path.with_extension("vtk");
    let ply = path.with_extension("ply");
    let out = run_ok(
        radcol()
            .args(["solve", path.to_str().unwrap(), "--json", "--vtk"])
            .arg(&vtk)
            .arg("--ply")
            .arg(&ply),
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let elems = v["radiosity"].as_array().unwrap();
    assert_eq!(elems.len(), 6 * 2 * 9);
    for e in elems {
        let b = e["radiosity"].as_f64().unwrap();
        assert!((b - 2.5).abs() < 1e-12, "{b}");
    }
    assert!(v["residual_inf"].as_f64().unwrap() < 1e-13);
    assert!(v["iteration_check"]["max_abs_difference"].as_f64().unwrap() < 1e-12);
    // a cube's faces cannot occlude each other
    assert_eq!(v["plan"]["needs_visibility"], 0);
    // the VTK file: 108 triangles, 324 points, one scalar per cell
    let t = std::fs::read_to_string(&vtk).unwrap();
    assert!(t.starts_with("# vtk DataFile Version 3.0"));
    // shared points within each face (fewer than 3 per triangle; at least the cube's 56
    // distinct grid vertices)
    let np: usize = t
        .lines()
        .find_map(|l| l.strip_prefix("POINTS "))
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((56..324).contains(&np), "{np} points");
    assert!(t.contains("CELLS 108 432"));
    assert!(t.contains("CELL_DATA 108\nSCALARS radiosity double 1"));
    let after = t.split("LOOKUP_TABLE default\n").nth(1).unwrap();
    assert!(after.lines().take(108).all(|l| l.parse::<f64>().is_ok()));
    // the PLY file: header counts and one face line per element with its value
    let p = std::fs::read_to_string(&ply).unwrap();
    let (head, body) = p.split_once("end_header\n").unwrap();
    assert!(head.contains(&format!("element vertex {np}")) && head.contains("element face 108"));
    let faces: Vec<&str> = body.lines().skip(np).collect();
    assert_eq!(faces.len(), 108);
    for f in faces {
        let cols: Vec<&str> = f.split_whitespace().collect();
        assert_eq!(cols[0], "3");
        assert!((cols[4].parse::<f64>().unwrap() - 2.5).abs() < 1e-12);
    }
}

#[test]
fn plan_json_has_the_documented_keys() {
    let out = radcol()
        .args(["plan", "3", "--n", "128", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "elements",
        "pairs",
        "coplanar",
        "facing_away",
        "needs_visibility",
        "fully_hidden",
        "kernels",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["elements"], 128);
    assert_eq!(v["pairs"], 128 * 127);
    // --n that no k gives is refused with the possible sizes
    let out = radcol().args(["plan", "3", "--n", "100"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("8·k²") && err.contains("32"), "{err}");
}

#[test]
fn bad_scene_files_are_refused_with_the_reason() {
    let cases = [
        (cube(1.2, 1.0), "outside [0, 1)"),
        (
            cube(0.5, 1.0).replace("\"emission\"", "\"emision\""),
            "emision",
        ),
        (
            cube(0.5, 1.0).replace("[1, 1, 1], [0, 1, 1]]", "[1, 1, 1.5], [0, 1, 1]]"),
            "not coplanar",
        ),
        (cube(0.5, 1.0).replace("0.5", "NaN"), "NaN"),
        ("{\"surfaces\": [".to_string(), "scene file"),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let path = write_tmp(&format!("bad{i}.json"), text);
        let out = radcol()
            .args(["solve", path.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "case {i}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "case {i}: {err}");
        assert!(!err.contains("panicked"), "case {i}: {err}");
    }
    let out = radcol()
        .args(["solve", "/no/such/file.json"])
        .output()
        .unwrap();
    // an input that cannot be read: exit 3 (the documented code), not 2
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
}

#[test]
fn model3_visibility_changes_the_solution() {
    let mean_s4 = |extra: &[&str]| {
        let mut args = vec!["solve", "3", "--k", "2", "--json"];
        args.extend_from_slice(extra);
        let out = radcol().args(&args).output().unwrap();
        assert!(out.status.success());
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let s4: Vec<f64> = v["radiosity"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|e| e["surface"] == "S4")
            .map(|e| e["radiosity"].as_f64().unwrap())
            .collect();
        s4.iter().sum::<f64>() / s4.len() as f64
    };
    let (with, without) = (mean_s4(&[]), mean_s4(&["--no-visibility"]));
    // S1 (the emitter) lights S4 less when the wall is opaque
    assert!(with < without * 0.99, "{with} vs {without}");
}

#[test]
fn degree1_closed_cube_and_plan() {
    // Degree 1 on the closed cube: the basis sums to 1, so the exact b = E/(1 − ρ) = 2.5 is
    // in the space and every nodal value must reproduce it (Nusselt: Σ_j ∫ G = π per node).
    let path = write_tmp("cube1.json", &cube(0.6, 1.0));
    let out = run_ok(radcol().args(["solve", path.to_str().unwrap(), "--degree", "1", "--json"]));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["degree"], 1);
    for e in v["radiosity"].as_array().unwrap() {
        for b in e["nodal"].as_array().unwrap() {
            assert!((b.as_f64().unwrap() - 2.5).abs() < 1e-12, "{b}");
        }
    }
    // the degree-1 plan counts over 3 nodes per element: model 3 at k = 2 (m = 8 elements
    // per surface) has 3·(4·m(m−1) + 2m²) coplanar node–element pairs
    let out = radcol()
        .args(["plan", "3", "--k", "2", "--degree", "1", "--json"])
        .output()
        .unwrap();
    let p: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = 8;
    assert_eq!(p["nodes"], 3 * 4 * m);
    assert_eq!(p["pairs"], 3 * 4 * m * (4 * m - 1));
    assert_eq!(p["coplanar"], 3 * (4 * m * (m - 1) + 2 * m * m));
    assert!(
        p["kernels"]
            .as_array()
            .unwrap()
            .iter()
            .any(|k| k == "H_0_0_2")
    );
    // and model 3 with degree 1 solves (coincident wall faces give zero entries, not an error)
    run_ok(radcol().args(["solve", "3", "--k", "2", "--degree", "1"]));
}

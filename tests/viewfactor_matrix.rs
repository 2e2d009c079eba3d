//! `viewfactor::matrix`: the closed unit cube (Howell C-11 / C-14 values, rows summing to 1),
//! occlusion against configurations whose answer is known without it, and the CLI.

mod common;
use common::*;
use radcol::radiosity::scene::Scene;
use radcol::viewfactor::{matrix::matrix, view_factors};

const CUBE: &str = r#"{"name": "unit cube", "surfaces": [
 {"name": "bottom", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "normal": [0,0,1]},
 {"name": "top", "vertices": [[0,0,1],[1,0,1],[1,1,1],[0,1,1]], "normal": [0,0,-1]},
 {"name": "x0", "vertices": [[0,0,0],[0,1,0],[0,1,1],[0,0,1]], "normal": [1,0,0]},
 {"name": "x1", "vertices": [[1,0,0],[1,1,0],[1,1,1],[1,0,1]], "normal": [-1,0,0]},
 {"name": "y0", "vertices": [[0,0,0],[1,0,0],[1,0,1],[0,0,1]], "normal": [0,1,0]},
 {"name": "y1", "vertices": [[0,1,0],[1,1,0],[1,1,1],[0,1,1]], "normal": [0,-1,0]}]}"#;

#[test]
fn closed_unit_cube() {
    // Howell C-11 and C-14 for unit squares, by mpmath at 50 digits:
    // 0.19982489569838738304159925119306872811824, 0.20004377607540315423960018720173281797044
    let opp = 0.199_824_895_698_387_38;
    let adj = 0.200_043_776_075_403_15;
    let polys = Scene::from_json(CUBE).unwrap().validate().unwrap();
    let m = matrix(&polys, true).unwrap();
    assert!(m.occluded.is_empty(), "a convex room has no occluded pair");
    for i in 0..6 {
        for j in 0..6 {
            let want = if i == j {
                0.0
            } else if i / 2 == j / 2 {
                opp
            } else {
                adj
            };
            assert!(
                (m.f[i][j] - want).abs() < 1e-12 * want.max(1.0),
                "F[{i}][{j}] = {:e}",
                m.f[i][j]
            );
        }
    }
    for s in m.closure() {
        assert!((s - 1.0).abs() < 1e-12, "row sum {s}");
    }
    assert!(m.reciprocity() < 1e-14);
}

fn square(z: f64, x: [f64; 2], up: bool) -> String {
    if up {
        format!(
            "[[{a},0,{z}],[{b},0,{z}],[{b},1,{z}],[{a},1,{z}]]",
            a = x[0],
            b = x[1]
        )
    } else {
        format!(
            "[[{a},0,{z}],[{a},1,{z}],[{b},1,{z}],[{b},0,{z}]]",
            a = x[0],
            b = x[1]
        )
    }
}

#[test]
fn occlusion_against_configurations_known_without_it() {
    // floor (z = 0, up) and ceiling (z = 1, down); a blocker just under the ceiling covering its
    // half x < 0.5 and reaching far out: the floor then sees (to O(1e-9)) exactly the ceiling's
    // half x > 0.5, an unoccluded pair for the closed form
    let blocker =
        "[[-50,-50,0.999999999],[0.5,-50,0.999999999],[0.5,50,0.999999999],[-50,50,0.999999999]]";
    let scene = format!(
        r#"{{"surfaces": [{{"name": "floor", "vertices": {}}}, {{"name": "ceiling", "vertices": {}}},
        {{"name": "blocker", "vertices": {blocker}}}]}}"#,
        square(0.0, [0.0, 1.0], true),
        square(1.0, [0.0, 1.0], false)
    );
    let polys = Scene::from_json(&scene).unwrap().validate().unwrap();
    let m = matrix(&polys, true).unwrap();
    let floor = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let half = vec![
        [0.5, 0.0, 1.0],
        [0.5, 1.0, 1.0],
        [1.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
    ];
    let want = view_factors(&floor, &half).unwrap().f_ab;
    assert!(m.occluded.iter().any(|o| o.0 == 0 && o.1 == 1));
    assert!(
        (m.f[0][1] - want).abs() < 1e-8,
        "{:e} vs {want:e}",
        m.f[0][1]
    );
    // a blocker between them larger than both: nothing seen
    let wall = "[[-5,-5,0.5],[5,-5,0.5],[5,5,0.5],[-5,5,0.5]]";
    let scene = format!(
        r#"{{"surfaces": [{{"vertices": {}}}, {{"vertices": {}}}, {{"vertices": {wall}}}]}}"#,
        square(0.0, [0.0, 1.0], true),
        square(1.0, [0.0, 1.0], false)
    );
    let polys = Scene::from_json(&scene).unwrap().validate().unwrap();
    let m = matrix(&polys, true).unwrap();
    assert!(m.f[0][1].abs() < 1e-12, "{:e}", m.f[0][1]);
    // without visibility, the closed form
    let m = matrix(&polys, false).unwrap();
    assert!((m.f[0][1] - 0.199_824_895_698_387_38).abs() < 1e-14);
}

#[test]
fn cli_json_csv_and_reciprocity_on_model_3() {
    let dir = std::env::temp_dir().join(format!("radcol-vf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("cube.json");
    std::fs::write(&path, CUBE).unwrap();
    let out = radcol()
        .args(["viewfactors", path.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["surfaces"][0], "bottom");
    assert_eq!(v["F"].as_array().unwrap().len(), 6);
    for s in v["closure"].as_array().unwrap() {
        assert!((s.as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
    let out = radcol()
        .args(["viewfactors", path.to_str().unwrap(), "--csv"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("from,\"bottom\",\"top\""));
    assert_eq!(text.lines().count(), 7);
    // model 3 (a room with an occluding wall): reciprocity holds to the occluded pairs'
    // quadrature tolerance
    let out = radcol()
        .args(["viewfactors", "3", "--json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        v["reciprocity"].as_f64().unwrap() < 1e-9,
        "{}",
        v["reciprocity"]
    );
    assert!(!v["occluded"].as_array().unwrap().is_empty());
    std::fs::remove_dir_all(&dir).ok();
}

/// Lambert's point-to-polygon view factor, written here (the polygon counter-clockwise seen
/// from the point's side, wholly in front): the reference of the test below.
fn lambert(p: [f64; 3], n: [f64; 3], poly: &[[f64; 3]]) -> f64 {
    let mut s = 0.0;
    for k in 0..poly.len() {
        let r0: [f64; 3] = std::array::from_fn(|i| poly[k][i] - p[i]);
        let r1: [f64; 3] = std::array::from_fn(|i| poly[(k + 1) % poly.len()][i] - p[i]);
        let c = [
            r0[1] * r1[2] - r0[2] * r1[1],
            r0[2] * r1[0] - r0[0] * r1[2],
            r0[0] * r1[1] - r0[1] * r1[0],
        ];
        let cn = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let d = r0[0] * r1[0] + r0[1] * r1[1] + r0[2] * r1[2];
        s += cn.atan2(d) * (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / cn;
    }
    (s / (2.0 * std::f64::consts::PI)).abs()
}

/// A blocker whose shadow moves across the receiver: floor and ceiling unit squares a unit
/// apart, a large blocker at z = ½ over x < ½. A floor point p sees the ceiling point q exactly
/// when p_x + q_x > 1; the reflection (p_x, q_x) → (1 − q_x, 1 − p_x) keeps the kernel and
/// swaps that set with p_x + q_x < 1, so F is exactly half the unoccluded value (Howell C-11,
/// mpmath at 50 digits: 0.0999124478491936915208). Second route: from p the ceiling is seen for X > 1 − p_x, so
/// F = ∫_floor F_{dA → [1−x, 1]×[0, 1]} dA, an integrand analytic on the floor, by a 40×40
/// Gauss–Legendre product rule of Lambert's formula without any visibility code. The matrix's
/// occluded route (exact visible pieces per point, adaptive over the emitter) is measured
/// against both (at its tolerance; it prints the error it reached).
#[test]
fn occluded_pair_with_a_moving_shadow_against_a_product_rule() {
    let blocker = "[[-50,-50,0.5],[0.5,-50,0.5],[0.5,50,0.5],[-50,50,0.5]]";
    let scene = format!(
        r#"{{"surfaces": [{{"name": "floor", "vertices": {}}}, {{"name": "ceiling", "vertices": {}}},
        {{"name": "blocker", "vertices": {blocker}, "normal": [0, 0, -1]}}]}}"#,
        square(0.0, [0.0, 1.0], true),
        square(1.0, [0.0, 1.0], false)
    );
    let polys = Scene::from_json(&scene).unwrap().validate().unwrap();
    let m = matrix(&polys, true).unwrap();
    let rule = radcol::quadrature::gauss::gauss_legendre::<f64>(40);
    let mut want = 0.0;
    for (xs, ws) in rule {
        let x = 0.5 * (1.0 + xs);
        for (ys, wy) in rule {
            let y = 0.5 * (1.0 + ys);
            let seen = [
                [1.0 - x, 0.0, 1.0],
                [1.0 - x, 1.0, 1.0],
                [1.0, 1.0, 1.0],
                [1.0, 0.0, 1.0],
            ];
            want += 0.25 * ws * wy * lambert([x, y, 0.0], [0.0, 0.0, 1.0], &seen);
        }
    }
    let half = 0.099_912_447_849_193_69;
    assert!(
        (want - half).abs() < 1e-14 * half,
        "the two references: {want:e} vs {half:e}"
    );
    let got = m.f[0][1];
    let err = (got - half).abs() / half;
    let est = m.occluded.iter().find(|o| o.0 == 0 && o.1 == 1).unwrap().2;
    eprintln!(
        "moving shadow: F = {got:.17} against {half:.17} (product rule {want:.17}): relative {err:.1e}, estimated absolute {est:.1e}"
    );
    // the adaptive rule's tolerance is 1e-10 absolute on F
    assert!(err < 1e-9, "{got:e} vs {half:e}");
}

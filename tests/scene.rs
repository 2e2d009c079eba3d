//! Scene files: the paper's models as data (docs/conventions.md §4), meshing counts and areas, and a clear
//! typed error for each kind of bad input.

use radcol::paper::models::builtin;
use radcol::radiosity::scene::{Scene, SceneError};

const GOOD: &str = r#"{"name": "two squares",
  "surfaces": [
    {"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "normal": [0,0,1], "rho": 0.5, "emission": 1},
    {"name": "ceiling", "vertices": [[0,0,1],[1,0,1],[1,1,1],[0,1,1]], "normal": [0,0,-1], "rho": 0.5}
  ],
  "mesh": {"k": 2}}"#;

fn err(text: &str) -> SceneError {
    Scene::from_json(text)
        .and_then(|s| s.mesh().map(|_| ()).map(|_| s))
        .expect_err("must be rejected")
}

/// A good file with one surface's JSON replaced.
fn with_floor(floor: &str) -> String {
    format!(
        r#"{{"surfaces": [{floor},
        {{"name": "ceiling", "vertices": [[0,0,1],[1,0,1],[1,1,1],[0,1,1]], "normal": [0,0,-1]}}]}}"#
    )
}

#[test]
fn good_file_meshes_with_the_given_orientation() {
    let m = Scene::from_json(GOOD).unwrap().mesh().unwrap();
    // Two unit squares, k = 2: 2·2·2² = 16 triangles, each of area 1/8.
    assert_eq!(m.elements.len(), 16);
    for e in &m.elements {
        assert!((e.tri.area() - 0.125).abs() < 1e-15);
    }
    // The ceiling's vertices were given counter-clockwise about +z; its normal −z wins.
    assert_eq!(m.surfaces[1].normal, [0.0, 0.0, -1.0]);
    assert!(m.elements[8..].iter().all(|e| e.tri.n == [0.0, 0.0, -1.0]));
    assert_eq!(m.emission[0], 1.0);
    assert_eq!(m.emission[8], 0.0);
}

#[test]
fn builtin_models_have_the_paper_counts_and_areas() {
    // docs/conventions.md §4: n = 4k² for models 1–2, 8k² for model 3, 10k² with discontinuity meshing;
    // areas from the printed dimensions (docs/conventions.md §4) (model 1: 200×100 + 200×√(200²+100²)).
    let area_1 = 200.0 * 100.0 + 200.0 * (200f64.powi(2) + 100f64.powi(2)).sqrt();
    let cases = [
        (1, false, 4, area_1),
        (2, false, 4, 200.0 * 100.0 + 200.0 * 200.0),
        (3, false, 8, 3.0 * 120.0 * 280.0 + 280.0 * 280.0),
        (3, true, 10, 3.0 * 120.0 * 280.0 + 280.0 * 280.0),
    ];
    for (model, dm, per_k2, area) in cases {
        for k in [1, 2, 4] {
            let m = builtin(model, k, dm).unwrap().mesh().unwrap();
            assert_eq!(
                m.elements.len(),
                per_k2 * k * k,
                "model {model} dm {dm} k {k}"
            );
            let total: f64 = m.elements.iter().map(|e| e.tri.area()).sum();
            assert!(
                (total / area - 1.0).abs() < 1e-13,
                "model {model}: area {total}"
            );
        }
    }
    // The discontinuity line x = 240 is an element edge: no S4 element straddles it.
    let m = builtin(3, 3, true).unwrap().mesh().unwrap();
    for e in m.elements.iter().filter(|e| e.surface == 3) {
        let lo = e.tri.v.iter().map(|v| v[0]).fold(f64::INFINITY, f64::min);
        let hi = e
            .tri
            .v
            .iter()
            .map(|v| v[0])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            hi <= 240.0 + 1e-9 || lo >= 240.0 - 1e-9,
            "straddles: {lo}..{hi}"
        );
    }
}

#[test]
fn shipped_scene_files_are_the_builtin_models() {
    // reference/scenes/*.json are what users copy and edit; they must stay the same scenes
    // as the built-in constructors (the printed geometry, docs/conventions.md §4).
    for (file, model, dm) in [
        ("model1.json", 1, false),
        ("model2.json", 2, false),
        ("model3.json", 3, false),
        ("model3-discontinuity.json", 3, true),
    ] {
        let path = format!("{}/reference/scenes/{file}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let s = Scene::from_json(&text).unwrap();
        let b = builtin(model, s.mesh.k, dm).unwrap();
        assert_eq!(s, b, "{file}");
    }
}

#[test]
fn unknown_field_is_named() {
    let e = err(r#"{"surfaces": [], "meshh": {"k": 2}}"#);
    assert!(
        matches!(&e, SceneError::Parse(m) if m.contains("meshh")),
        "{e}"
    );
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0]], "reflectivity": 0.3}"#,
    ));
    assert!(e.to_string().contains("reflectivity"), "{e}");
}

#[test]
fn nan_and_infinity_are_rejected() {
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,NaN],[1,0,0],[1,1,0]]}"#,
    ));
    assert!(e.to_string().contains("NaN"), "{e}");
    // 1e999 overflows to no finite f64: serde_json rejects it as out of range.
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,1e999],[1,0,0],[1,1,0]]}"#,
    ));
    assert!(matches!(e, SceneError::Parse(_)), "{e}");
}

#[test]
fn non_planar_polygon() {
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0.01],[0,1,0]]}"#,
    ));
    assert!(
        matches!(&e, SceneError::NonPlanar { surface, .. } if surface == "floor"),
        "{e}"
    );
    assert!(e.to_string().contains("not coplanar"));
}

#[test]
fn zero_area_and_too_few_vertices() {
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[2,0,0]]}"#,
    ));
    assert!(matches!(e, SceneError::ZeroArea { .. }), "{e}");
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,0,0],[0,0,0]]}"#,
    ));
    assert!(matches!(e, SceneError::ZeroArea { .. }), "{e}");
    let e = err(&with_floor(
        r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0]]}"#,
    ));
    assert!(
        matches!(e, SceneError::TooFewVertices { count: 2, .. }),
        "{e}"
    );
}

#[test]
fn rho_outside_unit_interval() {
    for rho in ["1", "1.5", "-0.1"] {
        let e = err(&with_floor(&format!(
            r#"{{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0]], "rho": {rho}}}"#
        )));
        assert!(matches!(e, SceneError::Rho { .. }), "{rho}: {e}");
        assert!(e.to_string().contains("[0, 1)"));
    }
}

#[test]
fn other_bad_inputs() {
    let bad = |floor: &str| err(&with_floor(floor));
    assert!(matches!(
        bad(r#"{"name": "floor", "vertices": [[0,0,0],[2,0,0],[1,0.2,0],[2,2,0],[0,2,0]]}"#),
        SceneError::NonConvex { .. }
    ));
    assert!(matches!(
        bad(r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0]], "normal": [1,0,0]}"#),
        SceneError::NormalNotPerpendicular { .. }
    ));
    assert!(matches!(
        bad(r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0]], "normal": [0,0,0]}"#),
        SceneError::ZeroNormal { .. }
    ));
    assert!(matches!(
        bad(r#"{"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0]], "emission": -1}"#),
        SceneError::Emission { .. }
    ));
    assert!(matches!(
        bad(r#"{"name": "ceiling", "vertices": [[0,0,0],[1,0,0],[1,1,0]]}"#),
        SceneError::DuplicateName { .. }
    ));
    assert!(matches!(err(r#"{"surfaces": []}"#), SceneError::Empty));
    let mut s = Scene::from_json(GOOD).unwrap();
    s.mesh.k = 0;
    assert!(matches!(s.mesh(), Err(SceneError::MeshK { k: 0 })));
    s.mesh.k = 1;
    s.mesh.diagonals = "zigzag".into();
    assert!(matches!(s.mesh(), Err(SceneError::Diagonals(_))));
    s.mesh.diagonals = "main".into();
    let cut = |surface: &str, x: f64| radcol::radiosity::scene::Cut {
        surface: surface.into(),
        point: [x, 0.0, 0.0],
        normal: [1.0, 0.0, 0.0],
    };
    s.mesh.cuts = vec![cut("wall", 0.5)];
    assert!(matches!(
        s.mesh(),
        Err(SceneError::UnknownCutSurface { .. })
    ));
    s.mesh.cuts = vec![cut("floor", 3.0)];
    assert!(matches!(s.mesh(), Err(SceneError::CutMisses { .. })));
    s.mesh.cuts = vec![cut("floor", 0.25)];
    // A cut at x = 1/4 gives two rectangles of k² cells each: 2·2 + 2 = 6 triangles at k = 1.
    assert_eq!(s.mesh().unwrap().elements.len(), 6);
}

#[test]
fn triangles_and_pentagons_refine_into_equal_areas() {
    // k² congruent triangles per triangle; a regular-ish pentagon is fanned (3 triangles).
    let text = r#"{"surfaces": [
        {"name": "t", "vertices": [[0,0,0],[3,0,0],[0,2,0]]},
        {"name": "p", "vertices": [[0,0,5],[2,0,5],[3,1,5],[1,3,5],[-1,1,5]], "normal": [0,0,-1]}
      ], "mesh": {"k": 3}}"#;
    let m = Scene::from_json(text).unwrap().mesh().unwrap();
    assert_eq!(m.elements.len(), 9 + 3 * 9);
    for e in m.elements.iter().filter(|e| e.surface == 0) {
        assert!((e.tri.area() - 3.0 / 9.0).abs() < 1e-14);
    }
    // Pentagon area by the shoelace formula: 7.
    let pa: f64 = m
        .elements
        .iter()
        .filter(|e| e.surface == 1)
        .map(|e| e.tri.area())
        .sum();
    assert!((pa - 7.0).abs() < 1e-13, "{pa}");
}

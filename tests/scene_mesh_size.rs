//! Per-surface mesh size in the scene format: a surface's `"k"` or target edge length `"h"`
//! overrides `mesh.k` on that surface (docs/scenes.md, "Mesh size per surface").
//!
//! Independent checks: element counts from the meshing rule by hand (2k² per parallelogram,
//! k² per triangle, k = ⌈diameter / h⌉ worked out in the comments), areas from the polygons'
//! own dimensions, and every element edge measured against h.

mod common;
use common::*;
use radcol::radiosity::scene::{Scene, SceneError};

/// The example of docs/scenes.md: a 1×1 light with k = 8, a 4×3 floor with h = 0.5, mesh.k 2.
const DOC_EXAMPLE: &str = r#"{"surfaces": [
   {"name": "light", "vertices": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "emission": 1, "k": 8},
   {"name": "floor", "vertices": [[0,0,0],[4,0,0],[4,3,0],[0,3,0]], "rho": 0.5, "h": 0.5}],
 "mesh": {"k": 2}}"#;

fn edges(t: &[[f64; 3]; 3]) -> [f64; 3] {
    let d = |a: &[f64; 3], b: &[f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    [d(&t[0], &t[1]), d(&t[1], &t[2]), d(&t[2], &t[0])]
}

#[test]
fn the_documented_example_meshes_as_documented() {
    let scene = Scene::from_json(DOC_EXAMPLE).unwrap();
    let ms = scene.mesh().unwrap();
    // light: 2·8² = 128; floor: diameter 5, k = ⌈5/0.5⌉ = 10, 2·10² = 200
    assert_eq!(ms.elements.len(), 328);
    assert_eq!(scene.element_count().unwrap(), 328);
    let on = |s: usize| ms.elements.iter().filter(move |e| e.surface == s);
    assert_eq!(on(0).count(), 128);
    assert_eq!(on(1).count(), 200);
    // areas: 1 and 12, each element 1/128 and 12/200
    let area = |s: usize| on(s).map(|e| e.tri.area()).sum::<f64>();
    assert!((area(0) - 1.0).abs() < 1e-14);
    assert!((area(1) - 12.0).abs() < 1e-13);
    for e in on(1) {
        assert!((e.tri.area() - 0.06).abs() < 1e-15);
        // cells 0.4 × 0.3 cut along a diagonal of 0.5: no edge above h
        let ed = edges(&e.tri.v);
        assert!(ed.iter().all(|&l| l <= 0.5 * (1.0 + 1e-14)), "{ed:?}");
        assert!(ed.iter().any(|&l| (l - 0.5).abs() < 1e-14), "{ed:?}");
    }
}

#[test]
fn h_on_a_triangle_and_other_polygons_bounds_every_edge() {
    // a right triangle with legs 3 and 4 (diameter 5), h = 0.7: k = ⌈5/0.7⌉ = 8, 64 triangles;
    // a regular hexagon of circumradius 1 (diameter 2), h = 0.3: k = ⌈2/0.3⌉ = 7, fanned into
    // 4 triangles of 49 each = 196; a square left to mesh.k = 3: 18
    let s = 3f64.sqrt() / 2.0;
    let hex: Vec<String> = (0..6)
        .map(|i| {
            let a = std::f64::consts::PI / 3.0 * i as f64;
            format!("[{},{},5]", 10.0 + a.cos(), a.sin())
        })
        .collect();
    let text = format!(
        r#"{{"surfaces": [
          {{"name": "tri", "vertices": [[0,0,0],[3,0,0],[0,4,0]], "h": 0.7}},
          {{"name": "hex", "vertices": [{}], "normal": [0,0,-1], "h": 0.3}},
          {{"name": "sq", "vertices": [[0,0,9],[0,1,9],[1,1,9],[1,0,9]]}}],
         "mesh": {{"k": 3}}}}"#,
        hex.join(",")
    );
    let scene = Scene::from_json(&text).unwrap();
    let ms = scene.mesh().unwrap();
    let count = |i: usize| ms.elements.iter().filter(|e| e.surface == i).count();
    assert_eq!((count(0), count(1), count(2)), (64, 196, 18));
    assert_eq!(scene.element_count().unwrap(), 64 + 196 + 18);
    let area = |i: usize| {
        ms.elements
            .iter()
            .filter(|e| e.surface == i)
            .map(|e| e.tri.area())
            .sum::<f64>()
    };
    assert!((area(0) - 6.0).abs() < 1e-13);
    assert!((area(1) - 3.0 * s).abs() < 1e-13); // 3√3/2 for circumradius 1
    assert!((area(2) - 1.0).abs() < 1e-14);
    for (i, h) in [(0, 0.7), (1, 0.3)] {
        for e in ms.elements.iter().filter(|e| e.surface == i) {
            let ed = edges(&e.tri.v);
            assert!(
                ed.iter().all(|&l| l <= h * (1.0 + 1e-12)),
                "surface {i}: {ed:?}"
            );
        }
    }
}

#[test]
fn a_surface_k_overrides_mesh_k_and_keeps_its_cuts() {
    // every surface with its own k = 2 under mesh.k = 1 meshes exactly as mesh.k = 2
    let base = radcol::paper::models::builtin(3, 2, true).unwrap();
    let mut own = base.clone();
    own.mesh.k = 1;
    for s in &mut own.surfaces {
        s.k = Some(2);
    }
    let (a, b) = (base.mesh().unwrap(), own.mesh().unwrap());
    assert_eq!(a.elements.len(), b.elements.len());
    for (x, y) in a.elements.iter().zip(&b.elements) {
        assert_eq!(x.tri.v, y.tri.v);
    }
    // written and read back with the field
    let back = Scene::from_json(&own.to_json()).unwrap();
    assert_eq!(back, own);
    assert!(own.to_json().contains("\"k\":2"));
    // and the file without per-surface sizes does not grow the fields
    assert!(!base.to_json().contains("\"h\""));
}

#[test]
fn bad_surface_sizes_are_refused_with_the_surface_named() {
    let with = |extra: &str| {
        format!(
            r#"{{"surfaces": [{{"name": "wall", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]]{extra}}}]}}"#
        )
    };
    for (extra, needle) in [
        (r#", "k": 0"#, "k = 0"),
        (r#", "k": 257"#, "k = 257"),
        (r#", "h": 0"#, "h = 0"),
        (r#", "h": -1"#, "h = -1"),
        (r#", "h": 1e-9"#, "larger h"),
        (r#", "k": 2, "h": 0.5"#, "not both"),
    ] {
        let scene = Scene::from_json(&with(extra)).unwrap();
        let e = scene.mesh().unwrap_err();
        assert!(
            matches!(e, SceneError::SurfaceMesh { ref surface, .. } if surface == "wall"),
            "{extra}: {e:?}"
        );
        assert!(e.to_string().contains(needle), "{extra}: {e}");
        assert!(scene.element_count().is_err());
    }
    // a wrong type is a parse error, not a silent default
    assert!(Scene::from_json(&with(r#", "k": "four""#)).is_err());
    assert!(Scene::from_json(&with(r#", "h": [1]"#)).is_err());
}

#[test]
fn the_cli_meshes_per_surface_sizes_and_n_counts_them() {
    let dir = std::env::temp_dir().join(format!("radcol-surface-k-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("doc.json");
    std::fs::write(&path, DOC_EXAMPLE).unwrap();
    let p = path.to_str().unwrap();
    let elements = |args: &[&str]| {
        let out = radcol().args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["elements"].as_u64().unwrap()
    };
    // --k changes no surface here: both have their own size
    assert_eq!(elements(&["plan", p, "--json"]), 328);
    assert_eq!(elements(&["plan", p, "--k", "5", "--json"]), 328);
    assert_eq!(elements(&["solve", p, "--json"]), 328);
    // drop the floor's h: the floor follows --k / --n (2k²), the light stays at 128
    let mixed = DOC_EXAMPLE.replace(r#", "h": 0.5"#, "");
    std::fs::write(&path, mixed).unwrap();
    assert_eq!(elements(&["plan", p, "--k", "3", "--json"]), 128 + 18);
    assert_eq!(elements(&["plan", p, "--n", "160", "--json"]), 160); // k = 4: 128 + 32
    let out = radcol().args(["plan", p, "--n", "150"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("130, 136, 146, 160"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

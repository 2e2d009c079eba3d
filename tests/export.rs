//! VTK (UNSTRUCTURED_GRID) and PLY output of `radcol solve`: shared points, cell data
//! radiosity, surface, ρ, emission, degree-1 point data; read back by meshio and pyvista when
//! a Python with both is available (`RADCOL_PYTHON`, default `python3`; the check is
//! scripts/check_vtk.py, which can also be run by hand).

mod common;
use common::*;

const SQUARES: &str = r#"{"name": "two squares", "surfaces": [
 {"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "rho": 0.5, "emission": 1.0},
 {"name": "ceiling", "vertices": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "rho": 0.3}],
 "mesh": {"k": 4}}"#;

fn section<'a>(text: &'a str, head: &str) -> Vec<&'a str> {
    let mut lines = text.lines().skip_while(|l| !l.starts_with(head));
    lines.next();
    lines.collect()
}

#[test]
fn vtk_and_ply_have_shared_points_and_cell_data() {
    let d = std::env::temp_dir().join(format!("radcol-export-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let scene = d.join("s.json");
    std::fs::write(&scene, SQUARES).unwrap();
    for degree in ["0", "1"] {
        let (vtk, ply) = (
            d.join(format!("s{degree}.vtk")),
            d.join(format!("s{degree}.ply")),
        );
        run_ok(
            radcol()
                .args(["solve", scene.to_str().unwrap(), "--degree", degree])
                .args([
                    "--vtk",
                    vtk.to_str().unwrap(),
                    "--ply",
                    ply.to_str().unwrap(),
                ]),
        );
        let text = std::fs::read_to_string(&vtk).unwrap();
        assert!(text.contains("DATASET UNSTRUCTURED_GRID"));
        // two 4×4 grids: 2·25 points (not 3·64), 64 triangles
        assert!(text.contains("POINTS 50 double"), "{}", &text[..200]);
        assert!(text.contains("CELLS 64 256"));
        assert_eq!(
            section(&text, "CELL_TYPES")
                .iter()
                .take(64)
                .filter(|l| **l == "5")
                .count(),
            64
        );
        for f in [
            "radiosity double",
            "surface int",
            "rho double",
            "emission double",
        ] {
            assert!(text.contains(&format!("SCALARS {f} 1")), "{f}");
        }
        let surf: Vec<&str> = section(&text, "SCALARS surface int 1")
            .into_iter()
            .skip(1)
            .take(64)
            .collect();
        assert_eq!(surf.iter().filter(|s| **s == "0").count(), 32);
        let rho: Vec<f64> = section(&text, "SCALARS rho double 1")
            .into_iter()
            .skip(1)
            .take(64)
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(rho[0], 0.5);
        assert_eq!(rho[63], 0.3);
        assert_eq!(text.contains("POINT_DATA 50"), degree == "1");
        let p = std::fs::read_to_string(&ply).unwrap();
        assert!(p.contains("element vertex 50") && p.contains("element face 64"));
        let python = std::env::var("RADCOL_PYTHON").unwrap_or_else(|_| "python3".into());
        let has = std::process::Command::new(&python)
            .args(["-c", "import meshio, pyvista"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
        if has {
            let mut args = vec![
                concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/check_vtk.py").to_string(),
                vtk.to_str().unwrap().into(),
                ply.to_str().unwrap().into(),
                "--points".into(),
                "50".into(),
                "--cells".into(),
                "64".into(),
            ];
            if degree == "1" {
                args.push("--point-data".into());
            }
            let o = std::process::Command::new(&python)
                .args(&args)
                .output()
                .unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        } else {
            eprintln!("meshio/pyvista not available to {python}: the readers' check is skipped");
        }
    }
    std::fs::remove_dir_all(&d).ok();
}

//! `radcol import` and mesh files as scenes: an OBJ room (groups, .mtl Kd → ρ, Ke → emission)
//! imported and solved, STL (ASCII and binary) and PLY read to the same surfaces, errors.

mod common;
use common::*;
use radcol::import::{Options, import_file};
use std::path::PathBuf;

const MTL: &str = "newmtl wall\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0.5 0.5 0.5\nKe 1 1 1\n";
const OBJ: &str = "# a 2 x 2 x 2 room, faces wound so that their normals point inside\n\
mtllib room.mtl\n\
v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 2\n\
usemtl wall\no floor\nf 1 2 3 4\no walls\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n\
usemtl lamp\no ceiling\nf 5/1/1 8/2/2 7/3/3 6/4/4\n";

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("radcol-import-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn obj_room_imported_and_solved() {
    let d = dir("obj");
    std::fs::write(d.join("room.mtl"), MTL).unwrap();
    let obj = d.join("room.obj");
    std::fs::write(&obj, OBJ).unwrap();
    let im = import_file(&obj, &Options::default()).unwrap();
    let s = &im.scene;
    assert_eq!(s.surfaces.len(), 6);
    assert_eq!(s.surfaces[0].name, "floor#0");
    assert_eq!(s.surfaces[4].name, "walls#3");
    assert_eq!(s.surfaces[5].name, "ceiling#0");
    assert_eq!(s.surfaces[5].emission, 1.0);
    assert!(s.surfaces.iter().all(|x| x.rho == 0.5));
    assert!(s.validate().is_ok());
    // the CLI prints the same scene, which solve then reads back
    let out = run_ok(radcol().args(["import", obj.to_str().unwrap()]));
    let scene_path = d.join("room.json");
    std::fs::write(&scene_path, &out.stdout).unwrap();
    for input in [scene_path.to_str().unwrap(), obj.to_str().unwrap()] {
        let out = run_ok(radcol().args(["solve", input, "--k", "3", "--json"]));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        // energy balance of a closed room with one ρ: Σ A_i B_i = Σ A_i E_i / (1 − ρ)
        // (reciprocity and closure of the kernel; 4·1/(1 − 0.5) = 8), up to the mesh's error
        let sab: f64 = v["radiosity"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["area"].as_f64().unwrap() * e["radiosity"].as_f64().unwrap())
            .sum();
        assert!((sab - 8.0).abs() < 8e-3, "Σ A B = {sab}");
    }
    // command-line ρ and emission win over the materials; --flip turns every face outward,
    // so nothing sees anything
    let im = import_file(
        &obj,
        &Options {
            rho: Some(0.25),
            emission: Some(2.0),
            flip: true,
        },
    )
    .unwrap();
    assert!(
        im.scene
            .surfaces
            .iter()
            .all(|x| x.rho == 0.25 && x.emission == 2.0)
    );
    let polys = im.scene.validate().unwrap();
    let m = radcol::viewfactor::matrix::matrix(&polys, true).unwrap();
    assert!(m.closure().iter().all(|s| *s == 0.0));
    std::fs::remove_dir_all(&d).ok();
}

/// A unit cube's six faces as 12 triangles, normals inward.
fn cube_triangles() -> Vec<[[f64; 3]; 3]> {
    let v = |i: usize| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
    // quads (inward): floor 0-1-3-2 seen from above is ccw
    let quads = [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ];
    let mut t = Vec::new();
    for q in quads {
        t.push([v(q[0]), v(q[1]), v(q[2])]);
        t.push([v(q[0]), v(q[2]), v(q[3])]);
    }
    t
}

#[test]
fn stl_ascii_binary_and_ply_read_the_same_cube() {
    let d = dir("stl");
    let tris = cube_triangles();
    let mut ascii = String::from("solid cube\n");
    for t in &tris {
        ascii.push_str("facet normal 0 0 0\nouter loop\n");
        for p in t {
            ascii.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        ascii.push_str("endloop\nendfacet\n");
    }
    ascii.push_str("endsolid cube\n");
    let mut bin = vec![0u8; 80];
    bin.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in &tris {
        bin.extend_from_slice(&[0u8; 12]);
        for p in t {
            for c in p {
                bin.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        bin.extend_from_slice(&[0u8; 2]);
    }
    let mut ply = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        tris.len() * 3,
        tris.len()
    );
    for t in &tris {
        for p in t {
            ply.push_str(&format!("{} {} {}\n", p[0], p[1], p[2]));
        }
    }
    for k in 0..tris.len() {
        ply.push_str(&format!("3 {} {} {}\n", 3 * k, 3 * k + 1, 3 * k + 2));
    }
    std::fs::write(d.join("a.stl"), ascii).unwrap();
    std::fs::write(d.join("b.stl"), bin).unwrap();
    std::fs::write(d.join("c.ply"), ply).unwrap();
    let mut rows = Vec::new();
    for f in ["a.stl", "b.stl", "c.ply"] {
        let im = import_file(&d.join(f), &Options::default()).unwrap();
        assert_eq!(im.scene.surfaces.len(), 12, "{f}");
        let polys = im.scene.validate().unwrap();
        let m = radcol::viewfactor::matrix::matrix(&polys, true).unwrap();
        // a closed cube of triangles: every row sums to 1
        for s in m.closure() {
            assert!((s - 1.0).abs() < 1e-12, "{f}: {s}");
        }
        rows.push(m.f[0].clone());
    }
    assert_eq!(rows[0], rows[1]);
    assert_eq!(rows[0], rows[2]);
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn bad_meshes_are_refused_with_the_line() {
    let d = dir("bad");
    let cases = [
        (
            "i.obj",
            "v 0 0 0\nv 1 0 0\nf 1 2 3\n",
            "bad.obj:3",
            "out of range",
        ),
        ("n.obj", "v 0 0 nan\n", "n.obj:1", "finite"),
        (
            "b.ply",
            "ply\nformat binary_little_endian 1.0\n",
            "b.ply:2",
            "ASCII",
        ),
        (
            "s.stl",
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
            "s.stl:4",
            "x, y and z",
        ),
        ("e.obj", "v 0 0 0\n", "e.obj", "no faces"),
    ];
    for (name, text, _, msg) in cases {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        let e = import_file(&p, &Options::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains(msg), "{name}: {e}");
        let out = radcol()
            .args(["import", p.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{name}");
    }
    std::fs::remove_dir_all(&d).ok();
}

/// `radcol import - --format F` reads the mesh from stdin: the surfaces are the ones typed
/// below (vertices in the OBJ's order, one surface per face, named by group), the same as
/// importing the file; without --format it is refused with exit 2.
#[test]
fn import_reads_a_mesh_from_stdin() {
    let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\no floor\nf 1 2 3 4\no side\nf 1 5 2\n";
    let run = |args: &[&str]| run_with_input(args, obj.as_bytes());
    let out = run(&["import", "-", "--format", "obj", "--rho", "0.5"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = v["surfaces"].as_array().unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!(s[0]["name"], "floor#0");
    assert_eq!(s[1]["name"], "side#0");
    let verts = |i: usize| -> Vec<Vec<f64>> {
        s[i]["vertices"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                p.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect()
    };
    assert_eq!(
        verts(0),
        vec![
            vec![0.0, 0.0, 0.0],
            vec![1.0, 0.0, 0.0],
            vec![1.0, 1.0, 0.0],
            vec![0.0, 1.0, 0.0]
        ]
    );
    assert_eq!(
        verts(1),
        vec![
            vec![0.0, 0.0, 0.0],
            vec![0.0, 0.0, 1.0],
            vec![1.0, 0.0, 0.0]
        ]
    );
    assert!(s.iter().all(|x| x["rho"] == 0.5));
    // the same mesh from a file: the same surfaces
    let d = dir("stdin");
    let path = d.join("two.obj");
    std::fs::write(&path, obj).unwrap();
    let from_file = run_ok(radcol().args(["import", path.to_str().unwrap(), "--rho", "0.5"]));
    let w: serde_json::Value = serde_json::from_slice(&from_file.stdout).unwrap();
    assert_eq!(w["surfaces"], v["surfaces"]);
    // no format for stdin: a usage error that says what is missing
    let out = run(&["import", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--format"));
}

//! Files other tools read, for a solved scene: legacy VTK UNSTRUCTURED_GRID (ParaView,
//! meshio, pyvista) and ASCII PLY (MeshLab), both with shared points.
//!
//! - Points: the distinct vertices of the mesh (equal coordinates, bit for bit, are one point),
//!   so that a k×k grid of a unit square writes (k+1)² points, not 6k².
//! - Cell data, per triangle: `radiosity` (the element's value for degree 0, the mean of its
//!   three nodal values for degree 1), `surface` (index of the scene surface), `rho`,
//!   `emission`.
//! - Degree 1 adds point data `radiosity`: at each point, the mean over the triangles that share
//!   it of each triangle's linear radiosity there (u_b = 2 v_b − (v₀+v₁+v₂)/3 from the nodal
//!   values v at the nodes (2/3, 1/6, 1/6), …). The collocation solution is discontinuous
//!   across triangles; the point data is its continuous average, the cell data keeps means.

use super::scene_mesh::MeshedScene;
use std::collections::HashMap;
use std::fmt::Write;

/// Shared points and per-triangle point indices.
pub fn shared_points(ms: &MeshedScene) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let mut index: HashMap<[u64; 3], usize> = HashMap::new();
    let mut points = Vec::new();
    let key = |p: &[f64; 3]| p.map(|c| (c + 0.0).to_bits()); // −0 and +0 are one point
    let cells = ms
        .elements
        .iter()
        .map(|e| {
            e.tri.v.map(|p| {
                *index.entry(key(&p)).or_insert_with(|| {
                    points.push(p);
                    points.len() - 1
                })
            })
        })
        .collect();
    (points, cells)
}

/// Vertex values of degree-1 elements, averaged at shared points.
fn point_values(n_points: usize, cells: &[[usize; 3]], nodal: &[f64]) -> Vec<f64> {
    let mut sum = vec![0.0; n_points];
    let mut count = vec![0usize; n_points];
    for (e, c) in cells.iter().enumerate() {
        let v = &nodal[3 * e..3 * e + 3];
        let mean = (v[0] + v[1] + v[2]) / 3.0;
        for b in 0..3 {
            sum[c[b]] += 2.0 * v[b] - mean;
            count[c[b]] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(s, &n)| s / n.max(1) as f64)
        .collect()
}

/// Legacy VTK (3.0, ASCII) UNSTRUCTURED_GRID of triangles (see the module docs). `nodal`:
/// the degree-1 nodal values (three per element), or None for degree 0.
pub fn vtk(ms: &MeshedScene, element_values: &[f64], nodal: Option<&[f64]>, title: &str) -> String {
    let (points, cells) = shared_points(ms);
    let n = cells.len();
    let title: String = title.chars().filter(|c| *c != '\n').take(200).collect();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# vtk DataFile Version 3.0\n{title}\nASCII\nDATASET UNSTRUCTURED_GRID"
    );
    let _ = writeln!(s, "POINTS {} double", points.len());
    for p in &points {
        let _ = writeln!(s, "{:e} {:e} {:e}", p[0], p[1], p[2]);
    }
    let _ = writeln!(s, "CELLS {n} {}", 4 * n);
    for c in &cells {
        let _ = writeln!(s, "3 {} {} {}", c[0], c[1], c[2]);
    }
    let _ = writeln!(s, "CELL_TYPES {n}");
    for _ in 0..n {
        let _ = writeln!(s, "5");
    }
    let _ = writeln!(s, "CELL_DATA {n}");
    let mut field = |name: &str, ty: &str, vals: &mut dyn Iterator<Item = String>| {
        let _ = writeln!(s, "SCALARS {name} {ty} 1\nLOOKUP_TABLE default");
        for v in vals {
            let _ = writeln!(s, "{v}");
        }
    };
    field(
        "radiosity",
        "double",
        &mut element_values.iter().map(|v| format!("{v:e}")),
    );
    field(
        "surface",
        "int",
        &mut ms.elements.iter().map(|e| e.surface.to_string()),
    );
    field(
        "rho",
        "double",
        &mut ms.rho.iter().map(|v| format!("{v:e}")),
    );
    field(
        "emission",
        "double",
        &mut ms.emission.iter().map(|v| format!("{v:e}")),
    );
    if let Some(nodal) = nodal {
        let pv = point_values(points.len(), &cells, nodal);
        let _ = writeln!(
            s,
            "POINT_DATA {}\nSCALARS radiosity double 1\nLOOKUP_TABLE default",
            points.len()
        );
        for v in pv {
            let _ = writeln!(s, "{v:e}");
        }
    }
    s
}

/// ASCII PLY with shared vertices; per face `quality` (the radiosity), a grey colour from its
/// range, `surface`, `rho`, `emission`; degree 1 adds a per-vertex `quality`.
pub fn ply(ms: &MeshedScene, element_values: &[f64], nodal: Option<&[f64]>) -> String {
    let (points, cells) = shared_points(ms);
    let n = cells.len();
    let (lo, hi) = element_values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let grey = |v: f64| {
        if hi > lo {
            (((v - lo) / (hi - lo)) * 255.0).round() as u8
        } else {
            128
        }
    };
    let pv = nodal.map(|nd| point_values(points.len(), &cells, nd));
    let mut s = String::new();
    let _ = writeln!(
        s,
        "ply\nformat ascii 1.0\ncomment radcol radiosity: face quality = element value\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z",
        points.len()
    );
    if pv.is_some() {
        let _ = writeln!(s, "property double quality");
    }
    let _ = writeln!(
        s,
        "element face {n}\nproperty list uchar int vertex_indices\nproperty double quality\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty int surface\nproperty double rho\nproperty double emission\nend_header"
    );
    for (i, p) in points.iter().enumerate() {
        match &pv {
            Some(v) => {
                let _ = writeln!(s, "{:e} {:e} {:e} {:e}", p[0], p[1], p[2], v[i]);
            }
            None => {
                let _ = writeln!(s, "{:e} {:e} {:e}", p[0], p[1], p[2]);
            }
        }
    }
    for (i, c) in cells.iter().enumerate() {
        let v = element_values[i];
        let g = grey(v);
        let _ = writeln!(
            s,
            "3 {} {} {} {v:e} {g} {g} {g} {} {:e} {:e}",
            c[0], c[1], c[2], ms.elements[i].surface, ms.rho[i], ms.emission[i]
        );
    }
    s
}

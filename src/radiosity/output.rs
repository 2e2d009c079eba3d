//! Writing a solved mesh for viewers: legacy VTK polydata (ParaView: per-cell scalar
//! `radiosity`) and ASCII PLY (MeshLab: per-face `quality` plus a grey-level colour).
//! Each triangle gets its own three vertices, so the piecewise constant values stay
//! discontinuous across edges, as the collocation solution is.

use super::Element;
use std::fmt::Write;

/// Legacy VTK (version 3.0, ASCII) with one triangle cell per element and the cell data
/// `radiosity`.
pub fn vtk(elements: &[Element], values: &[f64], title: &str) -> String {
    let n = elements.len();
    let mut s = String::new();
    let title: String = title.chars().filter(|c| *c != '\n').take(200).collect();
    let _ = writeln!(
        s,
        "# vtk DataFile Version 3.0\n{title}\nASCII\nDATASET POLYDATA"
    );
    let _ = writeln!(s, "POINTS {} double", 3 * n);
    for e in elements {
        for v in &e.tri.v {
            let _ = writeln!(s, "{:e} {:e} {:e}", v[0], v[1], v[2]);
        }
    }
    let _ = writeln!(s, "POLYGONS {n} {}", 4 * n);
    for i in 0..n {
        let _ = writeln!(s, "3 {} {} {}", 3 * i, 3 * i + 1, 3 * i + 2);
    }
    let _ = writeln!(
        s,
        "CELL_DATA {n}\nSCALARS radiosity double 1\nLOOKUP_TABLE default"
    );
    for v in values {
        let _ = writeln!(s, "{v:e}");
    }
    s
}

/// ASCII PLY with per-face `quality` (the value) and red/green/blue (grey scale from the
/// value's range).
pub fn ply(elements: &[Element], values: &[f64]) -> String {
    let n = elements.len();
    let (lo, hi) = values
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
    let mut s = String::new();
    let _ = writeln!(
        s,
        "ply\nformat ascii 1.0\ncomment radcol radiosity per face\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nelement face {n}\nproperty list uchar int vertex_indices\nproperty double quality\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header",
        3 * n
    );
    for e in elements {
        for v in &e.tri.v {
            let _ = writeln!(s, "{:e} {:e} {:e}", v[0], v[1], v[2]);
        }
    }
    for (i, v) in values.iter().enumerate() {
        let g = grey(*v);
        let _ = writeln!(
            s,
            "3 {} {} {} {v:e} {g} {g} {g}",
            3 * i,
            3 * i + 1,
            3 * i + 2
        );
    }
    s
}

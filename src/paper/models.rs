//! The paper's models 1–3 as data: the rectangles of models 1–2 (model 3's are in
//! [`super::model3`]), the diagonal pattern that reproduces Tables 1–2, the matched-column
//! count of a meshing, E_n of Tables 1–2, and the three models as scene files
//! ([`builtin`], what `radcol scene 1|2|3` prints). Geometry: docs/conventions.md §4.

use super::model3::{D, model3};
use crate::geometry::add;
use crate::radiosity::scene::{Cut, MeshRule, Scene, Surface};
use crate::radiosity::{Diagonals, Rect};

/// Models 1 and 2 of the paper: [S1, S2], both with u along x (0..200) and v away from the
/// shared edge (the x axis).
pub fn model(m: u32) -> Option<Vec<Rect>> {
    let s5 = 5f64.sqrt();
    let s1 = Rect {
        corner: [0.0, 0.0, 0.0],
        eu: [200.0, 0.0, 0.0],
        ev: [0.0, 100.0, 0.0],
        normal: [0.0, 0.0, 1.0],
    };
    let s2 = match m {
        1 => Rect {
            corner: [0.0, 0.0, 0.0],
            eu: [200.0, 0.0, 0.0],
            ev: [0.0, 200.0, 100.0],
            normal: [0.0, 1.0 / s5, -2.0 / s5],
        },
        2 => Rect {
            corner: [0.0, 0.0, 0.0],
            eu: [200.0, 0.0, 0.0],
            ev: [0.0, 0.0, 200.0],
            normal: [0.0, 1.0, 0.0],
        },
        _ => return None,
    };
    Some(vec![s1, s2])
}

/// The pattern that reproduces the paper's Tables 1–2 best (docs/conventions.md §5): S1 all one way, S2 in
/// a checkerboard.
pub const PAPER_PATTERN: [Diagonals; 2] = [Diagonals::Main, Diagonals::Checker0];

/// E_n = (1/n) Σ_ij |A_ij − B_ij|.
pub fn e_n(a: &[f64], b: &[f64], n: usize) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / n as f64
}

/// Number of columns along the shared edge whose two edge cells (j = 0 on both surfaces)
/// are cut the same way ("matched", docs/conventions.md §5).
pub fn matched_columns(k: usize, diag: &[Diagonals; 2]) -> usize {
    (0..k)
        .filter(|&i| diag[0].main_at(i, 0) == diag[1].main_at(i, 0))
        .count()
}

fn from_rect(name: &str, r: &Rect) -> Surface {
    let c = r.corner;
    Surface {
        name: name.into(),
        vertices: vec![
            c,
            add(&c, &r.eu),
            add(&add(&c, &r.eu), &r.ev),
            add(&c, &r.ev),
        ],
        normal: Some(r.normal),
        rho: 0.5,
        emission: 0.0,
        k: None,
        h: None,
    }
}

/// The paper's models 1–3 as scenes, from the same rectangles as
/// [`model`] and [`model3`], with k×k cells per rectangle and main
/// diagonals; `discontinuity` (model 3 only) cuts S4 at x = 240. ρ = 0.5 and emission 1 on
/// S1 are illustrative (the paper's Tables 3–6 use test solutions, not these values).
pub fn builtin(m: u32, k: usize, discontinuity: bool) -> Option<Scene> {
    let rects = match m {
        1 | 2 => model(m)?,
        3 => model3(false).0,
        _ => return None,
    };
    let mut surfaces: Vec<Surface> = rects
        .iter()
        .enumerate()
        .map(|(i, r)| from_rect(&format!("S{}", i + 1), r))
        .collect();
    surfaces[0].emission = 1.0;
    let cuts = if m == 3 && discontinuity {
        vec![Cut {
            surface: "S4".into(),
            point: [D, 0.0, 0.0],
            normal: [1.0, 0.0, 0.0],
        }]
    } else {
        Vec::new()
    };
    Some(Scene {
        name: format!(
            "model {m}{}",
            if cuts.is_empty() {
                ""
            } else {
                ", discontinuity meshing"
            }
        ),
        surfaces,
        mesh: MeshRule {
            k,
            diagonals: "main".into(),
            cuts,
        },
    })
}

//! Model 3's geometry (paper::model3) and the assembly's visibility hook. Independent
//! routes: the areas of the printed rectangles (docs/conventions.md §4), the element counts n = 8k² and 10k²,
//! Nusselt-type bounds (a row of A sums to at most π, the whole hemisphere) and the geometry
//! of which surfaces face each other.

use radcol::paper::model3;
use radcol::radiosity::{self, Diagonals, Method};

#[test]
fn counts_areas_and_normals() {
    for (disc, per) in [(false, 8), (true, 10)] {
        for k in [1, 2, 3] {
            let elems = model3::mesh3(k, disc, Diagonals::Checker0);
            assert_eq!(elems.len(), per * k * k);
            let area: f64 = elems.iter().map(|e| e.tri.area()).sum();
            let want = 3.0 * 120.0 * 280.0 + 280.0 * 280.0;
            assert!((area - want).abs() < 1e-9 * want);
            for e in &elems {
                // normals into the room: S1 −y, S2 +y, S3 −y, S4 +y
                let want_ny = if e.rect == 0 || e.rect == 2 {
                    -1.0
                } else {
                    1.0
                };
                assert_eq!(e.tri.n, [0.0, want_ny, 0.0]);
            }
        }
    }
    // the discontinuity line splits S4 at x = 240: no element of S4 straddles it
    for e in model3::mesh3(3, true, Diagonals::Main)
        .iter()
        .filter(|e| e.rect >= 3)
    {
        let xs = e.tri.v.map(|v| v[0]);
        assert!(xs.iter().all(|x| *x <= 240.0) || xs.iter().all(|x| *x >= 240.0));
    }
}

/// Without visibility (V = 1) the entries follow from which planes face each other: S1 sees
/// S2 and S4, S3 sees S4, S2/S3 and S4's halves are coplanar (0); every row sums to < π.
#[test]
fn assembly_pattern_and_the_visibility_hook() {
    let elems = model3::mesh3(2, true, Diagonals::Main);
    let n = elems.len();
    let a = radiosity::assemble(&elems, Method::Analytic);
    let faces = |r: usize, s: usize| {
        let (r, s) = (r.min(3), s.min(3));
        matches!((r, s), (0, 1) | (1, 0) | (0, 3) | (3, 0) | (2, 3) | (3, 2))
    };
    for i in 0..n {
        let row = &a[i * n..(i + 1) * n];
        assert!(row.iter().sum::<f64>() < std::f64::consts::PI);
        for j in 0..n {
            let (ri, rj) = (elems[i].rect, elems[j].rect);
            assert_eq!(row[j] > 0.0, faces(ri, rj), "rect {ri} → {rj}: {}", row[j]);
        }
    }
    // the hook: zero every S1–S4 entry (a crude occluder), others untouched
    let hide = |i: usize, j: usize| {
        let (ri, rj) = (elems[i].rect, elems[j].rect);
        ((ri == 0 && rj >= 3) || (ri >= 3 && rj == 0)).then_some(0.0)
    };
    let b = radiosity::assemble_with(&elems, Method::Analytic, Some(&hide));
    for i in 0..n {
        for j in 0..n {
            let want = if hide(i, j).is_some() {
                0.0
            } else {
                a[i * n + j]
            };
            assert_eq!(b[i * n + j], want);
        }
    }
}

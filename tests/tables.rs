//! Tables 1–2 of the paper: the n = 4 rows are fully determined by the geometry (one cell per
//! surface, both cut the same way) and must match the printed E_n. In Table 1 the μ = 3 column
//! comes out 10.000× the printed value in every row (every meshing), while its μ = 5 column
//! and all of Table 2 match to 4–5 digits: a probable misprint (factor 10) in Table 1's μ = 3
//! E_n column.

use radcol::radiosity::{self, Diagonals, Method};

fn e_n(model: u32, k: usize, diag: [Diagonals; 2], mu: u32) -> f64 {
    let rects = radiosity::model(model).unwrap();
    let elems = radiosity::mesh(&rects, k, &diag);
    let a = radiosity::assemble(&elems, Method::Analytic);
    let s = radiosity::assemble(&elems, Method::Stroud(mu));
    radiosity::e_n(&a, &s, elems.len())
}

#[test]
fn n4_rows_match_the_paper() {
    let d = [Diagonals::Main, Diagonals::Main];
    for (model, e3, e5) in [(1, 10.0 * 4.4138e-4, 6.8343e-8), (2, 4.9683e-6, 9.4203e-10)] {
        let g3 = e_n(model, 1, d, 3);
        let g5 = e_n(model, 1, d, 5);
        assert!(
            (g3 / e3 - 1.0).abs() < 5e-4,
            "model {model} μ=3: {g3:e} vs {e3:e}"
        );
        assert!(
            (g5 / e5 - 1.0).abs() < 5e-4,
            "model {model} μ=5: {g5:e} vs {e5:e}"
        );
    }
}

#[test]
fn mesh_counts_and_areas() {
    for model in [1, 2] {
        let rects = radiosity::model(model).unwrap();
        for k in [1, 2, 4] {
            let elems = radiosity::mesh(&rects, k, &radiosity::PAPER_PATTERN);
            assert_eq!(elems.len(), 4 * k * k);
            let area: f64 = elems.iter().map(|e| e.tri.area()).sum();
            let want = 200.0 * 100.0
                + if model == 1 {
                    200.0 * 200.0 * 1.25f64.sqrt()
                } else {
                    200.0 * 200.0
                };
            assert!((area - want).abs() < 1e-9 * want);
        }
    }
}

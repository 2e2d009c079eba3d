//! Tables 1–2 of the paper: the n = 4 rows are fully determined by the geometry (one cell per
//! surface, both cut the same way) and must match the printed E_n. In Table 1 the μ = 3 column
//! comes out 10.000× the printed value in every row (every meshing), while its μ = 5 column
//! and all of Table 2 match to 4–5 digits: a probable misprint (factor 10) in Table 1's μ = 3
//! E_n column.

use radcol::radiosity::{self, Diagonals, Method};

fn e_n(model: u32, k: usize, diag: [Diagonals; 2], mu: u32) -> f64 {
    let rects = radcol::paper::models::model(model).unwrap();
    let elems = radiosity::mesh(&rects, k, &diag);
    let a = radiosity::assemble(&elems, Method::Analytic);
    let s = radiosity::assemble(&elems, Method::Stroud(mu));
    radcol::paper::models::e_n(&a, &s, elems.len())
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
        let rects = radcol::paper::models::model(model).unwrap();
        for k in [1, 2, 4] {
            let elems = radiosity::mesh(&rects, k, &radcol::paper::models::PAPER_PATTERN);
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

/// n = 16, 64 with S1 all `main` and S2 `checker0`, and n = 256 with 5 of the 8 shared-edge
/// columns matched (`tables --fit`): every E_n entry of both tables to 4 digits (Table 1's
/// μ = 3 column ×10).
#[test]
fn larger_rows_match_the_paper_with_the_fitted_meshing() {
    use radcol::paper::printed::{FIT_256, PAPER12 as PAPER};
    for model in [1u32, 2] {
        for (k, row) in [(2usize, 1usize), (4, 2), (8, 3)] {
            let p = PAPER[model as usize - 1][row];
            let diag = if k == 8 {
                FIT_256
            } else {
                [Diagonals::Main, Diagonals::Checker0]
            };
            let f3 = if model == 1 { 10.0 } else { 1.0 };
            let g3 = e_n(model, k, diag, 3);
            let g5 = e_n(model, k, diag, 5);
            assert!(
                (g3 / (f3 * p.3) - 1.0).abs() < 1e-4 * 5.0,
                "model {model} n={}: {g3:e} vs {}",
                p.0,
                p.3
            );
            assert!(
                (g5 / p.5 - 1.0).abs() < 1e-4 * 5.0,
                "model {model} n={}: {g5:e} vs {}",
                p.0,
                p.5
            );
        }
    }
}

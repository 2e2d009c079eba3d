//! Tables 5–6 (model 3, exact visibility) against the paper's printed numbers (an
//! independent source: Seol & Atkinson's own code), and what visibility changes.

use radcol::paper::printed::{paper_corrected, paper_ratios, paper_rows};
use radcol::paper::tables56::table56_row;
use radcol::radiosity::Diagonals;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn smallest_meshes_match_the_paper() {
    // n = 8 (uniform) and n = 10 (discontinuity meshing), ρ/π = 1/2 (docs/conventions.md §4). Measured:
    // e₁ off by 0.07 % and 1.6 %, e∞ by 0.24 % and 2.3 % (the paper's visibility or emission
    // quadrature is not stated; no variant tried — centroid-ray visibility, V = 1, other
    // coefficients — comes closer).
    for (table, tol1, tolinf) in [(5, 0.002, 0.005), (6, 0.025, 0.03)] {
        let r = table56_row(1, table == 6, Diagonals::Main, 0.5, true).unwrap();
        let p = paper_rows(table)[0];
        assert_eq!(r.n, p.0);
        assert!(
            rel(r.e1, p.1) < tol1,
            "table {table}: e1 {} vs {}",
            r.e1,
            p.1
        );
        assert!(
            rel(r.einf, p.2) < tolinf,
            "table {table}: einf {} vs {}",
            r.einf,
            p.2
        );
    }
}

#[test]
fn without_visibility_the_first_row_moves_away_from_the_paper() {
    let with = table56_row(1, false, Diagonals::Main, 0.5, true).unwrap();
    let without = table56_row(1, false, Diagonals::Main, 0.5, false).unwrap();
    let p = paper_rows(5)[0];
    assert!(rel(without.e1, p.1) > 10.0 * rel(with.e1, p.1));
    assert!((without.e1 - with.e1).abs() > 1e-3);
}

#[test]
fn misprints_are_corrected_by_the_papers_own_ratios() {
    // Table 5 prints 2.9749e-3 at n = 128 with ratio 1.36131 after 0.0404968: the ratio says
    // 2.9749e-2. Values consistent with their ratio stay as printed.
    let c = paper_corrected(5);
    assert!(rel(c[2].1, 0.0404968 / 1.36131) < 1e-12);
    assert!(rel(c[2].1, 2.9749e-2) < 1e-4);
    assert_eq!(c[1].1, paper_rows(5)[1].1);
    let c6 = paper_corrected(6);
    assert_eq!(c6[2].2, 0.0132318, "Table 6's n = 160 e∞ is consistent");
    assert!(rel(c6[2].1, 4.7525e-3) < 1e-4);
}

#[test]
fn table6_sup_ratios_at_the_two_largest_n_within_ten_percent() {
    // n = 160, 640, 2560 (k = 4, 8, 16). Measured ratios 2.147 and 2.534 against the paper's
    // 2.20214 and 2.73168 (2.5 % and 7.2 %).
    let rows: Vec<_> = [4, 8, 16]
        .iter()
        .map(|&k| table56_row(k, true, Diagonals::Main, 0.5, true).unwrap())
        .collect();
    let pr = paper_ratios(6);
    for (i, want) in [(1, pr[2].1), (2, pr[3].1)] {
        let got = rows[i - 1].einf / rows[i].einf;
        assert!(rel(got, want) < 0.10, "ratio {got} vs paper {want}");
    }
}

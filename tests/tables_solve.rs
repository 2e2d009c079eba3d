//! Tables 3–4 of the paper (model 2, u = z^β on S2, ρ/π = 1/2, errors at the nodes; docs/conventions.md §4–5).
//! Independent sources: the paper's printed digits (n = 4 is fully determined by the geometry
//! when both cells are cut along parallel diagonals) and the theory (‖u − u_n‖∞ = O(h^β): the
//! ratio E_{n/4}/E_n of the ∞-norm tends to 2^β).

mod common;

use radcol::paper::printed::{PAPER, PAPER_RATIOS};
use radcol::paper::tables::{PAPER_16, table34_row};
use radcol::radiosity::Diagonals;

/// n = 4 with parallel diagonals: every printed digit (8 significant) except Table 3's
/// ‖·‖∞, printed 1.1241126 for 1.1251126 (the documented misprint, one digit). Note: the
/// printed ratio 1.0976 is the ratio of the *printed* values (1.1241126 / 1.0240879 = 1.09767),
/// so the ratio column was derived from the typo and does not decide it; with the computed
/// value it reads 1.0986.
#[test]
fn n4_matches_the_printed_digits() {
    for diag in [
        [Diagonals::Main, Diagonals::Main],
        [Diagonals::Anti, Diagonals::Anti],
    ] {
        for (t, beta) in [(0usize, 0.5), (1, 0.9)] {
            let r = table34_row(beta, 1, &diag, 0.5).unwrap();
            let (_, e1, einf) = PAPER[t][0];
            let einf = if t == 0 { 1.1251126 } else { einf };
            assert!(
                (r.e1 - e1).abs() < 5e-8,
                "table {} e1 {} vs {e1}",
                t + 3,
                r.e1
            );
            assert!(
                (r.einf - einf).abs() < 5e-8,
                "table {} einf {} vs {einf}",
                t + 3,
                r.einf
            );
            assert!(r.contraction < 1.0 && r.residual < 1e-13);
        }
    }
    // the printed ratio is printed/printed, rounded down to 4 decimals
    let (p0, p1) = (PAPER[0][0].2, PAPER[0][1].2);
    assert!((p0 / p1 - PAPER_RATIOS[0][0].1).abs() < 1e-4);
    assert!((1.1251126 / p1 - 1.0986).abs() < 1e-4);
}

/// n = 16 with the paper's meshing (paper::tables::PAPER_16, found by searching all 2⁸
/// diagonal choices against these very digits — so this pins the pattern, and checks that the
/// found pattern is the one in the library): all four printed numbers are radcol's truncated to
/// 7 decimals (0 ≤ radcol − paper < 1e-7; rounding would give 0.2097840 and 6.5596010 where the
/// paper prints 0.2097839 and 6.5596009; the n = 4 values are consistent with truncation too).
#[test]
fn n16_with_the_paper_meshing_matches_every_printed_digit() {
    for (t, beta) in [(0usize, 0.5), (1, 0.9)] {
        let r = table34_row(beta, 2, &PAPER_16, 0.5).unwrap();
        let (n, e1, einf) = PAPER[t][1];
        assert_eq!(r.n, n);
        for (got, want) in [(r.e1, e1), (r.einf, einf)] {
            let d = got - want;
            assert!((0.0..1e-7).contains(&d), "table {}: {got} vs {want}", t + 3);
        }
    }
    assert_eq!(PAPER_16[0].to_string(), "cells:MMAM");
    assert_eq!(PAPER_16[1].to_string(), "cells:MAMM");
    assert_eq!("cells:MAMM".parse::<Diagonals>().unwrap(), PAPER_16[1]);
    assert!("cells:MAM".parse::<Diagonals>().is_err());
}

/// The CLI's JSON for Table 4 (n = 4 … 1024): its shape, the ratios null in the first row, the
/// ∞-norm ratios approaching 2^β = 1.866 monotonically (1.29, 1.66, 1.84, 1.86 measured), and
/// every row within 3% of the paper (the meshing beyond n = 4 is not known, docs/conventions.md §4).
#[test]
fn cli_json_table4_shape_and_rate() {
    let out = common::radcol()
        .args(["tables", "--table", "4", "--json"])
        .output()
        .expect("radcol runs");
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["table"], 4);
    assert_eq!(v["coefficient"], 0.5);
    let rows = v["rows"].as_array().unwrap();
    let ns: Vec<u64> = rows.iter().map(|r| r["n"].as_u64().unwrap()).collect();
    assert_eq!(ns, [4, 16, 64, 256, 1024]);
    for key in ["paper", "radcol"] {
        for m in ["e1", "ratio1", "einf", "ratioinf"] {
            assert!(rows[0][key].get(m).is_some(), "{key}.{m}");
        }
        assert!(rows[0][key]["ratio1"].is_null() && rows[0][key]["ratioinf"].is_null());
        assert!(rows[1][key]["ratioinf"].is_f64());
    }
    let rate = 2f64.powf(0.9);
    let mut last_gap = f64::INFINITY;
    for (i, r) in rows.iter().enumerate() {
        let g = |k: &str, m: &str| r[k][m].as_f64().unwrap();
        assert!((g("radcol", "e1") / g("paper", "e1") - 1.0).abs() < 0.03);
        assert!((g("radcol", "einf") / g("paper", "einf") - 1.0).abs() < 0.03);
        assert_eq!(g("paper", "e1"), PAPER[1][i].1);
        if i > 0 {
            let gap = (g("radcol", "ratioinf") - rate).abs();
            assert!(gap < last_gap, "row {i}: ratio {}", g("radcol", "ratioinf"));
            last_gap = gap;
        }
    }
    assert!(last_gap < 0.02, "final ∞-norm ratio off 2^β by {last_gap}");
}

/// Table 3 up to n = 256 from the library: the ∞-norm ratios approach 2^β = 1.414 from below.
#[test]
fn table3_ratios_approach_the_rate() {
    let d = [Diagonals::Main, Diagonals::Checker0];
    let rows: Vec<_> = [1, 2, 4, 8]
        .into_iter()
        .map(|k| table34_row(0.5, k, &d, 0.5).unwrap())
        .collect();
    let ratios: Vec<f64> = rows.windows(2).map(|w| w[0].einf / w[1].einf).collect();
    let rate = 2f64.sqrt();
    for w in ratios.windows(2) {
        assert!(w[1] > w[0] && w[1] < rate + 0.01, "{ratios:?}");
    }
    assert!((ratios[2] - rate).abs() < 0.03, "{ratios:?}");
}

#[test]
fn bad_table_arguments_fail_clearly() {
    let out = common::radcol()
        .args(["tables", "--table", "7"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("1, 2, 3, 4, 5 or 6"));
    let out = common::radcol()
        .args(["tables", "--table", "3", "--rho-over-pi", "NaN"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("finite"));
}

//! The paper's printed numbers: Tables 1–2 (set-up times and E_n), Tables 3–6 (centroid
//! collocation errors and their ratios), as printed, misprints included, with the corrections
//! their own ratio columns imply ([`paper_corrected`]). The misprints and the evidence for them:
//! docs/conventions.md §6.

use crate::radiosity::Diagonals;

/// One printed row: (n, T_a, T_3, E_3, T_5, E_5).
pub type PaperRow = (usize, f64, f64, f64, f64, f64);

/// The paper's rows of Tables 1 (index 0) and 2 (index 1).
pub const PAPER12: [[PaperRow; 4]; 2] = [
    [
        (4, 0.0, 0.0, 4.4138e-4, 0.016, 6.8343e-8),
        (16, 0.031, 0.016, 1.1786e-4, 0.25, 3.5253e-8),
        (64, 0.532, 0.22, 5.8931e-5, 4.499, 1.7629e-8),
        (256, 34.73, 4.416, 3.58934e-5, 68.323, 8.74784e-9),
    ],
    [
        (4, 0.0, 0.0, 4.9683e-6, 0.016, 9.4203e-10),
        (16, 0.0, 0.016, 3.8486e-6, 0.281, 4.7163e-10),
        (64, 0.765, 0.33, 1.9255e-6, 4.155, 2.3612e-10),
        (256, 28.181, 4.526, 8.7804e-7, 69.324, 1.18182e-10),
    ],
];

/// The meshing that reproduces the paper's n = 256 rows: S2's edge row cut so that 5 of the 8
/// columns along the shared edge are matched (no structured pattern gives 5).
pub const FIT_256: [Diagonals; 2] = [
    Diagonals::Main,
    Diagonals::Edge {
        bits: 0b0001_1111,
        len: 8,
    },
];

/// The paper's rows (n, e₁, e∞) of Table 3 (index 0) and Table 4 (index 1). Table 3's n = 4
/// e∞ is printed 1.1241126; the value is 1.1251126 (docs/conventions.md §6: its ratio 1.0976 should read
/// 1.0986).
pub const PAPER: [[(usize, f64, f64); 5]; 2] = [
    [
        (4, 0.5178890, 1.1241126),
        (16, 0.2097839, 1.0240879),
        (64, 0.0845805, 0.7981865),
        (256, 0.0332735, 0.5772808),
        (1024, 0.0125731, 0.4086213),
    ],
    [
        (4, 4.1403802, 8.5621539),
        (16, 1.3010115, 6.5596009),
        (64, 0.4049425, 3.9413914),
        (256, 0.1237672, 2.1854562),
        (1024, 0.0366162, 1.1736712),
    ],
];

/// The paper's printed ratios (e₁, e∞) for the rows n = 16…1024.
pub const PAPER_RATIOS: [[(f64, f64); 4]; 2] = [
    [
        (2.4687, 1.0976),
        (2.4802, 1.2830),
        (2.5419, 1.3827),
        (2.6464, 1.4128),
    ],
    [
        (3.1824, 1.3052),
        (3.2128, 1.6642),
        (3.2718, 1.8038),
        (3.3801, 1.8621),
    ],
];

/// The paper's Tables 5 and 6 as printed: (n, e₁, e∞) and ratios (e₁, e∞) from the second row.
pub const PAPER56: [[(usize, f64, f64); 5]; 2] = [
    [
        (8, 0.0175512, 0.0733565),
        (32, 0.0404968, 0.0919982),
        (128, 2.9749e-3, 7.2977e-3),
        (512, 1.9097e-4, 5.2234e-4),
        (2048, 6.2298e-5, 1.9211e-4),
    ],
    [
        (10, 0.0024520, 0.0080658),
        (40, 0.0078304, 0.0212920),
        (160, 4.7525e-4, 0.0132318),
        (640, 1.9943e-4, 6.0086e-4),
        (2560, 7.3112e-5, 2.1996e-4),
    ],
];

/// The printed ratios of Tables 5–6.
pub const PAPER56_RATIOS: [[(f64, f64); 4]; 2] = [
    [
        (0.43340, 0.79737),
        (1.36131, 1.26064),
        (15.57758, 13.97122),
        (3.06543, 2.71896),
    ],
    [
        (0.31314, 0.37882),
        (1.64764, 1.60915),
        (2.38304, 2.20214),
        (2.72773, 2.73168),
    ],
];

/// The paper's rows (n, e₁, e∞) of a table as printed.
pub fn paper_rows(table: u32) -> [(usize, f64, f64); 5] {
    match table {
        3 | 4 => PAPER[table as usize - 3],
        _ => PAPER56[table as usize - 5],
    }
}

/// The paper's printed ratios of a table.
pub fn paper_ratios(table: u32) -> [(f64, f64); 4] {
    match table {
        3 | 4 => PAPER_RATIOS[table as usize - 3],
        _ => PAPER56_RATIOS[table as usize - 5],
    }
}

/// The paper's rows with the values its ratio column implies (each printed value that is off
/// from the previous corrected value divided by the printed ratio by more than a factor of 5
/// is replaced by that quotient: exactly the 10× exponent misprints of Tables 5–6).
pub fn paper_corrected(table: u32) -> [(usize, f64, f64); 5] {
    let mut rows = paper_rows(table);
    let ratios = paper_ratios(table);
    for i in 1..rows.len() {
        let (r1, ri) = ratios[i - 1];
        let implied = (rows[i - 1].1 / r1, rows[i - 1].2 / ri);
        if (rows[i].1 / implied.0).ln().abs() > 5f64.ln() {
            rows[i].1 = implied.0;
        }
        if (rows[i].2 / implied.1).ln().abs() > 5f64.ln() {
            rows[i].2 = implied.1;
        }
    }
    rows
}

/// β of Table 3 or 4 (0.5 for model 3's Tables 5–6).
pub fn beta(table: u32) -> f64 {
    match table {
        4 => 0.9,
        _ => 0.5,
    }
}

/// The theoretical ratio of ‖·‖∞ per row (n × 4, h / 2): 2^β on model 2, 2^1.5 on model 3
/// (the paper's O(h^1.5), its reference \[3\]).
pub fn rate(table: u32) -> f64 {
    if table >= 5 {
        2f64.powf(1.5)
    } else {
        2f64.powf(beta(table))
    }
}

/// Elements per k² of a table's meshes.
pub fn per_k2(table: u32) -> usize {
    match table {
        3 | 4 => 4,
        5 => 8,
        _ => 10,
    }
}

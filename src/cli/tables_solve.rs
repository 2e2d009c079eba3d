//! `radcol tables --table 3|4|5|6 [--json] [--rho-over-pi C] [--diag S1,S2]`: the paper's
//! Tables 3–4 (model 2, u = z^β on S2 with β = 0.5 and 0.9, centroid collocation on uniform
//! meshes, n = 4…1024) and Tables 5–6 (model 3 with exact visibility, u = e^{−γ(x−d)}(x−d)^β
//! on S4, uniform meshing n = 8…2048 and discontinuity meshing n = 10…2560) beside radcol's
//! errors, with the observed ratios E_{n/4}/E_n and the theoretical rate of ‖u − u_n‖∞
//! (2^β for model 2; 2^1.5, the paper's O(h^1.5), for model 3) (SPEC §3–4). The coefficient
//! defaults to ρ/π = 1/2, the paper's (SPEC §3: not a physical reflectivity).
//!
//! Tables 5–6 as printed have misprints that their own ratio column exposes: from n = 128
//! (Table 5) and from n = 160 (Table 6's e₁; n = 640 for e∞) every E_n is printed 10× too
//! small (e.g. Table 5, n = 128: 2.9749e-3, but 0.0404968 / 1.36131 = 2.9749e-2, and radcol
//! gets 2.966e-2). The JSON's "paper" holds the printed values; "paper_corrected" the values
//! the printed ratios imply.
//!
//! `--fit` meshes n = 16 as the paper did ([`PAPER_16`], found by exhaustive search).
//!
//! JSON: {"table":3,"beta":0.5,"rate":1.414…,"coefficient":0.5,"diagonals":["main","checker0"],
//! "seconds":…,"rows":[{"n":4,"diagonals":["main","checker0"],"paper":{"e1":…,"ratio1":null,"einf":…,"ratioinf":null},
//! "radcol":{same keys},"contraction":…,"residual":…,"seconds":{"assemble":…,"emission":…,
//! "solve":…}},…]}; ratios are null in the first row.

use crate::radiosity::Diagonals;
use crate::radiosity::tables::{Errors, PAPER_16, table34_row};
use crate::radiosity::tables56::table56_row;
use serde_json::{Value, json};
use std::io::IsTerminal;
use std::time::Instant;

/// The paper's rows (n, e₁, e∞) of Table 3 (index 0) and Table 4 (index 1). Table 3's n = 4
/// e∞ is printed 1.1241126; the value is 1.1251126 (SPEC §3: its ratio 1.0976 should read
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
/// (the paper's O(h^1.5), its reference [3]).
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

fn metrics(e1: f64, einf: f64, prev: Option<(f64, f64)>, ratios: Option<(f64, f64)>) -> Value {
    let r = ratios.or(prev.map(|(p1, pi)| (p1 / e1, pi / einf)));
    json!({
        "e1": e1,
        "ratio1": r.map(|x| x.0),
        "einf": einf,
        "ratioinf": r.map(|x| x.1),
    })
}

/// The meshing used for k: `diag`, or with `fit` at n = 16 the paper's ([`PAPER_16`]).
pub fn diag_for(k: usize, diag: &[Diagonals; 2], fit: bool) -> [Diagonals; 2] {
    if fit && k == 2 { PAPER_16 } else { *diag }
}

/// The rows of Table `table` (3 or 4) for k = 1, 2, 4, …, up to `kmax`, with a progress bar
/// on stderr when it is a terminal.
pub fn compute(
    table: u32,
    diag: &[Diagonals; 2],
    coef: f64,
    kmax: usize,
    fit: bool,
) -> Result<Vec<Errors>, String> {
    let ks: Vec<usize> = [1usize, 2, 4, 8, 16]
        .into_iter()
        .filter(|&k| k <= kmax)
        .collect();
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(ks.len() as u64);
        b.set_message(format!("Table {table}"));
        Some(b)
    } else {
        None
    };
    let mut out = Vec::new();
    for k in ks {
        if let Some(b) = &bar {
            b.set_message(format!("Table {table}: n = {}", per_k2(table) * k * k));
        }
        let d = diag_for(k, diag, fit && table <= 4);
        let row = match table {
            3 | 4 => table34_row(beta(table), k, &d, coef),
            _ => table56_row(k, table == 6, d[0], coef, true),
        };
        out.push(row.map_err(|e| e.to_string())?);
        if let Some(b) = &bar {
            b.inc(1);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(out)
}

pub fn run(table: u32, json_out: bool, diag: [Diagonals; 2], coef: f64, fit: bool) -> i32 {
    if !(3..=6).contains(&table) {
        eprintln!("radcol tables: --table must be 1, 2, 3, 4, 5 or 6");
        return 2;
    }
    if !coef.is_finite() {
        eprintln!("radcol tables: --rho-over-pi must be a finite number, got {coef}");
        return 2;
    }
    let t0 = Instant::now();
    let rows = match compute(table, &diag, coef, 16, fit) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("radcol tables: {e}");
            return 1;
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    let b = beta(table);
    let rate = rate(table);
    let paper = &paper_rows(table);
    let corrected = &paper_corrected(table);
    let pr = &paper_ratios(table);
    if json_out {
        let mut out = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let p = paper[i];
            let prev = (i > 0).then(|| (rows[i - 1].e1, rows[i - 1].einf));
            let pratio = (i > 0).then(|| pr[i - 1]);
            let c = corrected[i];
            let d = diag_for(1 << i, &diag, fit && table <= 4);
            out.push(json!({
                "n": r.n,
                "diagonals": [d[0].to_string(), d[1].to_string()],
                "paper": metrics(p.1, p.2, None, pratio),
                "paper_corrected": metrics(c.1, c.2, None, pratio),
                "radcol": metrics(r.e1, r.einf, prev, None),
                "radcol_dense": metrics(r.e1_dense, r.einf_dense,
                    (i > 0).then(|| (rows[i - 1].e1_dense, rows[i - 1].einf_dense)), None),
                "contraction": r.contraction,
                "residual": r.residual,
                "seconds": {"assemble": r.t_assemble, "emission": r.t_emission, "solve": r.t_solve},
            }));
        }
        println!(
            "{}",
            json!({
                "table": table,
                "beta": b,
                "rate": rate,
                "coefficient": coef,
                "diagonals": [diag[0].to_string(), diag[1].to_string()],
                "seconds": seconds,
                "rows": out,
            })
        );
        return 0;
    }
    let caption = match table {
        3 | 4 => format!(
            "Table {table} (model 2, u = z^{b} on S2, uniform), ρ/π = {coef}, diagonals S1={} S2={}{}",
            diag[0],
            diag[1],
            if fit {
                format!(" (n = 16: S1={} S2={})", PAPER_16[0], PAPER_16[1])
            } else {
                String::new()
            }
        ),
        5 => format!(
            "Table 5 (model 3, u = e^(-0.02(x-240))(x-240)^0.5 on S4, uniform, exact visibility), ρ/π = {coef}, diagonals {}",
            diag[0]
        ),
        _ => format!(
            "Table 6 (model 3, discontinuity meshing at x = 240, exact visibility), ρ/π = {coef}, diagonals {}",
            diag[0]
        ),
    };
    println!("{caption}");
    println!(
        "{:>5} | {:>10} {:>7} {:>10} {:>7} | {:>10} {:>7} {:>10} {:>7} | {:>9} {:>9}",
        "n", "e1", "ratio", "einf", "ratio", "e1", "ratio", "einf", "ratio", "e1 r/p", "einf r/p"
    );
    let fmt_ratio = |r: Option<f64>| r.map_or("".to_string(), |x| format!("{x:.4}"));
    // as the paper prints: 7 decimals, or 5 significant digits below 1e-3
    let fmt_e = |x: f64| {
        if x < 1e-3 {
            format!("{x:.4e}")
        } else {
            format!("{x:.7}")
        }
    };
    for (i, r) in rows.iter().enumerate() {
        let p = paper[i];
        let pratio = (i > 0).then(|| pr[i - 1]);
        let ratio = (i > 0).then(|| (rows[i - 1].e1 / r.e1, rows[i - 1].einf / r.einf));
        println!(
            "{:>5} | {:>10} {:>7} {:>10} {:>7} | {:>10} {:>7} {:>10} {:>7} | {:>9.6} {:>9.6}",
            r.n,
            fmt_e(p.1),
            fmt_ratio(pratio.map(|x| x.0)),
            fmt_e(p.2),
            fmt_ratio(pratio.map(|x| x.1)),
            fmt_e(r.e1),
            fmt_ratio(ratio.map(|x| x.0)),
            fmt_e(r.einf),
            fmt_ratio(ratio.map(|x| x.1)),
            r.e1 / corrected[i].1,
            r.einf / corrected[i].2
        );
    }
    println!(
        "(left: paper; right: radcol; theoretical rate of ‖·‖∞: {} = {rate:.4}; {seconds:.2} s)",
        if table >= 5 { "2^1.5" } else { "2^β" }
    );
    if table == 3 {
        println!("(paper's n = 4 ‖·‖∞ 1.1241126 is a misprint of 1.1251126, SPEC §3)");
    }
    if table >= 5 {
        println!(
            "(r/p against the paper's values corrected by its own ratios: printed E_n from n = {} on are 10× too small)",
            if table == 5 { 128 } else { 160 }
        );
    }
    0
}

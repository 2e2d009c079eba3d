//! `radcol tables --table 3|4 [--json] [--rho-over-pi C] [--diag S1,S2]`: the paper's Tables 3–4
//! (model 2, u = z^β on S2 with β = 0.5 and 0.9, centroid collocation on uniform meshes,
//! n = 4…1024) beside radcol's errors, with the observed ratios E_{n/4}/E_n and the
//! theoretical rate 2^β of ‖u − u_n‖∞ (SPEC §3–4). The coefficient defaults to ρ/π = 1/2,
//! the paper's (SPEC §3: not a physical reflectivity).
//!
//! `--fit` meshes n = 16 as the paper did ([`PAPER_16`], found by exhaustive search).
//!
//! JSON: {"table":3,"beta":0.5,"rate":1.414…,"coefficient":0.5,"diagonals":["main","checker0"],
//! "seconds":…,"rows":[{"n":4,"diagonals":["main","checker0"],"paper":{"e1":…,"ratio1":null,"einf":…,"ratioinf":null},
//! "radcol":{same keys},"contraction":…,"residual":…,"seconds":{"assemble":…,"emission":…,
//! "solve":…}},…]}; ratios are null in the first row.

use crate::radiosity::Diagonals;
use crate::radiosity::tables::{Errors, PAPER_16, table34_row};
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

/// β of Table 3 or 4.
pub fn beta(table: u32) -> f64 {
    if table == 3 { 0.5 } else { 0.9 }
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
            b.set_message(format!("Table {table}: n = {}", 4 * k * k));
        }
        let d = diag_for(k, diag, fit);
        out.push(table34_row(beta(table), k, &d, coef).map_err(|e| e.to_string())?);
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
    if !(3..=4).contains(&table) {
        eprintln!("radcol tables: --table must be 1, 2, 3 or 4");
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
    let rate = 2f64.powf(b);
    let paper = &PAPER[table as usize - 3];
    let pr = &PAPER_RATIOS[table as usize - 3];
    if json_out {
        let mut out = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let p = paper[i];
            let prev = (i > 0).then(|| (rows[i - 1].e1, rows[i - 1].einf));
            let pratio = (i > 0).then(|| pr[i - 1]);
            let d = diag_for(1 << i, &diag, fit);
            out.push(json!({
                "n": r.n,
                "diagonals": [d[0].to_string(), d[1].to_string()],
                "paper": metrics(p.1, p.2, None, pratio),
                "radcol": metrics(r.e1, r.einf, prev, None),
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
    println!(
        "Table {table} (model 2, u = z^{b} on S2, uniform), ρ/π = {coef}, diagonals S1={} S2={}{}",
        diag[0],
        diag[1],
        if fit {
            format!(" (n = 16: S1={} S2={})", PAPER_16[0], PAPER_16[1])
        } else {
            String::new()
        }
    );
    println!(
        "{:>5} | {:>10} {:>7} {:>10} {:>7} | {:>10} {:>7} {:>10} {:>7} | {:>9} {:>9}",
        "n", "e1", "ratio", "einf", "ratio", "e1", "ratio", "einf", "ratio", "e1 r/p", "einf r/p"
    );
    let fmt_ratio = |r: Option<f64>| r.map_or("".to_string(), |x| format!("{x:.4}"));
    for (i, r) in rows.iter().enumerate() {
        let p = paper[i];
        let pratio = (i > 0).then(|| pr[i - 1]);
        let ratio = (i > 0).then(|| (rows[i - 1].e1 / r.e1, rows[i - 1].einf / r.einf));
        println!(
            "{:>5} | {:>10.7} {:>7} {:>10.7} {:>7} | {:>10.7} {:>7} {:>10.7} {:>7} | {:>9.6} {:>9.6}",
            r.n,
            p.1,
            fmt_ratio(pratio.map(|x| x.0)),
            p.2,
            fmt_ratio(pratio.map(|x| x.1)),
            r.e1,
            fmt_ratio(ratio.map(|x| x.0)),
            r.einf,
            fmt_ratio(ratio.map(|x| x.1)),
            r.e1 / p.1,
            r.einf / p.2
        );
    }
    println!(
        "(left: paper; right: radcol; theoretical rate of ‖·‖∞: 2^β = {rate:.4}; {seconds:.2} s)"
    );
    if table == 3 {
        println!("(paper's n = 4 ‖·‖∞ 1.1241126 is a misprint of 1.1251126, SPEC §3)");
    }
    0
}

//! `radcol tables --table 3|4|5|6 --degree 1`: beyond the paper, piecewise linear
//! collocation (three nodes inside each triangle, analytic linear-weighted integrals) on the
//! test problems of Tables 3–6, beside centroid collocation on the same meshes; errors at
//! the nodes in the paper's two metrics, observed ratios E_{n/4}/E_n.
//!
//! JSON: {"table":3,"degree":1,"coefficient":0.5,"seconds":…,"rows":[{"n":4,"unknowns":12,
//! "radcol":{"e1":…,"ratio1":…,"einf":…,"ratioinf":…},"degree0":{same keys},
//! "seconds":{"assemble":…,"emission":…,"solve":…}},…]} (ratios null in the first row).

use crate::radiosity::Diagonals;
use crate::radiosity::degree1_tables::{Errors1, model2_row, model3_row};
use crate::radiosity::tables::{Errors, table34_row};
use crate::radiosity::tables56::table56_row;
use serde_json::{Value, json};
use std::io::IsTerminal;
use std::time::Instant;

/// Largest k of the degree-1 tables: model 2 up to n = 1024 (3072 unknowns), model 3 up to
/// n = 512 / 640 (k = 8; k = 16 would mean 6144–7680 unknowns and minutes of assembly).
pub fn kmax(table: u32) -> usize {
    if table <= 4 { 16 } else { 8 }
}

/// Both degrees' rows of one table, k = 1, 2, 4, … ≤ `kmax`.
pub fn compute(
    table: u32,
    diag: &[Diagonals; 2],
    coef: f64,
    kmax: usize,
) -> Result<Vec<(Errors1, Errors)>, String> {
    let ks: Vec<usize> = [1usize, 2, 4, 8, 16]
        .into_iter()
        .filter(|&k| k <= kmax)
        .collect();
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(ks.len() as u64);
        b.set_message(format!("Table {table}, degree 1"));
        b
    });
    let beta = if table == 4 { 0.9 } else { 0.5 };
    let mut out = Vec::new();
    for k in ks {
        let (d1, d0) = match table {
            3 | 4 => (
                model2_row(beta, k, diag, coef),
                table34_row(beta, k, diag, coef),
            ),
            _ => (
                model3_row(k, table == 6, diag[0], coef),
                table56_row(k, table == 6, diag[0], coef, true),
            ),
        };
        out.push((
            d1.map_err(|e| e.to_string())?,
            d0.map_err(|e| e.to_string())?,
        ));
        if let Some(b) = &bar {
            b.inc(1);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(out)
}

fn metrics(e1: f64, einf: f64, prev: Option<(f64, f64)>) -> Value {
    json!({
        "e1": e1, "ratio1": prev.map(|p| p.0 / e1),
        "einf": einf, "ratioinf": prev.map(|p| p.1 / einf),
    })
}

/// The rows as JSON values (also used by the report).
pub fn rows_json(rows: &[(Errors1, Errors)]) -> Vec<Value> {
    rows.iter()
        .enumerate()
        .map(|(i, (d1, d0))| {
            let prev = i.checked_sub(1).map(|j| &rows[j]);
            json!({
                "n": d1.n,
                "unknowns": d1.unknowns,
                "radcol": metrics(d1.e1, d1.einf, prev.map(|p| (p.0.e1, p.0.einf))),
                "degree0": metrics(d0.e1, d0.einf, prev.map(|p| (p.1.e1, p.1.einf))),
                "seconds": {"assemble": d1.t_assemble, "emission": d1.t_emission, "solve": d1.t_solve},
            })
        })
        .collect()
}

pub fn run(table: u32, json_out: bool, diag: [Diagonals; 2], coef: f64) -> i32 {
    if !(3..=6).contains(&table) {
        eprintln!("radcol tables: --degree 1 applies to Tables 3–6 (the collocation errors)");
        return 2;
    }
    let t0 = Instant::now();
    let rows = match compute(table, &diag, coef, kmax(table)) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("radcol tables: {e}");
            return 1;
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    if json_out {
        println!(
            "{}",
            json!({"table": table, "degree": 1, "coefficient": coef, "seconds": seconds,
                   "rows": rows_json(&rows)})
        );
        return 0;
    }
    println!(
        "Table {table}'s problem with piecewise linear collocation (3 nodes per triangle), ρ/π = {coef}: degree 1 | degree 0 (centroids)"
    );
    println!(
        "{:>5} {:>6} | {:>10} {:>7} {:>10} {:>7} | {:>10} {:>7} {:>10} {:>7}",
        "n", "N", "e1", "ratio", "einf", "ratio", "e1", "ratio", "einf", "ratio"
    );
    let r = |a: f64, b: Option<f64>| b.map_or(String::new(), |b| format!("{:.4}", b / a));
    for (i, (d1, d0)) in rows.iter().enumerate() {
        let p = i.checked_sub(1).map(|j| &rows[j]);
        println!(
            "{:>5} {:>6} | {:>10.4e} {:>7} {:>10.4e} {:>7} | {:>10.4e} {:>7} {:>10.4e} {:>7}",
            d1.n,
            d1.unknowns,
            d1.e1,
            r(d1.e1, p.map(|p| p.0.e1)),
            d1.einf,
            r(d1.einf, p.map(|p| p.0.einf)),
            d0.e1,
            r(d0.e1, p.map(|p| p.1.e1)),
            d0.einf,
            r(d0.einf, p.map(|p| p.1.einf)),
        );
    }
    println!("({seconds:.2} s; errors at the nodes: 3n for degree 1, n for degree 0)");
    0
}

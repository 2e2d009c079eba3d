//! `radcol tables --table 3|4|5|6 --degree 1`: beyond the paper, piecewise linear
//! collocation (three nodes inside each triangle, analytic linear-weighted integrals) on the
//! test problems of Tables 3–6, beside centroid collocation on the same meshes; errors at
//! the nodes in the paper's two metrics, observed ratios E_{n/4}/E_n.
//!
//! JSON: {"table":3,"degree":1,"coefficient":0.5,"seconds":…,"rows":[{"n":4,"unknowns":12,
//! "radcol":{"e1":…,"ratio1":…,"einf":…,"ratioinf":…},"degree0":{same keys},
//! "seconds":{"assemble":…,"emission":…,"solve":…}},…]} (ratios null in the first row).

use crate::paper::rows::{compute_degree1, kmax, rows_json};
use crate::radiosity::Diagonals;
use serde_json::json;
use std::time::Instant;

pub fn run(table: u32, json_out: bool, diag: [Diagonals; 2], coef: f64) -> i32 {
    if !(3..=6).contains(&table) {
        eprintln!("radcol tables: --degree 1 applies to Tables 3–6 (the collocation errors)");
        return 2;
    }
    let t0 = Instant::now();
    let bar = super::progress_bar(5, "Table");
    let rows = match compute_degree1(table, &diag, coef, kmax(table), &|m| {
        super::advance(&bar, m)
    }) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("radcol tables: {e}");
            return 1;
        }
    };
    bar.finish_and_clear();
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

//! `radcol tables --table 1|2 [--json]`: the paper's Tables 1–2 beside radcol's numbers.
//!
//! For n = 4, 16, 64, 256 (k = 1, 2, 4, 8): the wall-clock time of the analytic assembly and of
//! the composite 7-point assembly with μ = 3 and μ = 5, and
//! E_n = (1/n) Σ_ij |I_ij(analytic) − I_ij(7-point)|. Timings are single-threaded unless
//! `--threads` says otherwise (the paper's were serial, Pentium 4, 2004).
//!
//! JSON: {"table":1,"diagonals":["main","checker0"],"rows":[{"n":4,"matched":1,"diagonals":[…],
//! "paper":{"t_analytic":…,"t_mu3":…,"e_mu3":…,"t_mu5":…,"e_mu5":…},"radcol":{same keys}},…]}.

use crate::paper::models::matched_columns;
use crate::paper::printed::{FIT_256, PAPER12};
use crate::paper::rows::row12 as row;
use crate::radiosity::Diagonals;
use serde_json::json;

pub fn run(
    table: u32,
    json_out: bool,
    diag: [Diagonals; 2],
    threads: usize,
    scan: bool,
    fit: bool,
) -> i32 {
    if !(1..=2).contains(&table) {
        eprintln!("radcol tables: --table must be 1, 2, 3, 4, 5 or 6");
        return 2;
    }
    if scan {
        return run_scan(table);
    }
    let mut rows = Vec::new();
    if !json_out {
        println!(
            "Table {table} (model {table}), diagonals S1={} S2={}{}, threads={}",
            diag[0],
            diag[1],
            if fit {
                format!(" (n = 256: S1={} S2={})", FIT_256[0], FIT_256[1])
            } else {
                String::new()
            },
            if threads == 0 {
                "all".into()
            } else {
                threads.to_string()
            }
        );
        println!(
            "{:>4} {:>3} | {:>8} {:>8} {:>12} {:>8} {:>12} | {:>8} {:>8} {:>12} {:>8} {:>12} | {:>7} {:>7}",
            "n",
            "mat",
            "T_a",
            "T_3",
            "E_3",
            "T_5",
            "E_5",
            "T_a",
            "T_3",
            "E_3",
            "T_5",
            "E_5",
            "E3 r/p",
            "E5 r/p"
        );
    }
    for (k, p) in [1usize, 2, 4, 8]
        .into_iter()
        .zip(PAPER12[table as usize - 1])
    {
        let diag = if fit && k == 8 { FIT_256 } else { diag };
        let r = row(table, k, &diag, threads);
        let matched = matched_columns(k, &diag);
        if json_out {
            rows.push(json!({
                "n": p.0,
                "matched": matched,
                "diagonals": [diag[0].to_string(), diag[1].to_string()],
                "paper": {"t_analytic": p.1, "t_mu3": p.2, "e_mu3": p.3, "t_mu5": p.4, "e_mu5": p.5},
                "radcol": {"t_analytic": r[0], "t_mu3": r[1], "e_mu3": r[2], "t_mu5": r[3], "e_mu5": r[4]},
            }));
        } else {
            println!(
                "{:>4} {:>3} | {:>8.3} {:>8.3} {:>12.5e} {:>8.3} {:>12.5e} | {:>8.4} {:>8.4} {:>12.5e} {:>8.4} {:>12.5e} | {:>7.4} {:>7.4}",
                p.0,
                matched,
                p.1,
                p.2,
                p.3,
                p.4,
                p.5,
                r[0],
                r[1],
                r[2],
                r[3],
                r[4],
                r[2] / p.3,
                r[4] / p.5
            );
        }
    }
    if json_out {
        println!(
            "{}",
            json!({"table": table, "diagonals": [diag[0].to_string(), diag[1].to_string()], "rows": rows})
        );
    } else {
        println!("(left: paper; right: radcol; mat = matched columns along the shared edge)");
    }
    0
}

/// E_n for every pair of diagonal patterns (all threads), to find the paper's meshing.
fn run_scan(table: u32) -> i32 {
    use Diagonals::*;
    let pats = [Main, Anti, Checker0, Checker1];
    println!("Table {table}: E_n (radcol/paper) for each diagonal pattern S1/S2");
    for (k, p) in [1usize, 2, 4, 8]
        .into_iter()
        .zip(PAPER12[table as usize - 1])
    {
        for d1 in pats {
            for d2 in pats {
                let diag = [d1, d2];
                let r = row(table, k, &diag, 0);
                println!(
                    "n={:>3} S1={:<8} S2={:<8} matched={} E3={:.5e} ({:.4}) E5={:.5e} ({:.4})",
                    p.0,
                    d1.to_string(),
                    d2.to_string(),
                    matched_columns(k, &diag),
                    r[2],
                    r[2] / p.3,
                    r[4],
                    r[4] / p.5
                );
            }
        }
    }
    0
}

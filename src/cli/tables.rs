//! `radcol tables --table 1|2 [--json]`: the paper's Tables 1–2 beside radcol's numbers.
//!
//! For n = 4, 16, 64, 256 (k = 1, 2, 4, 8): the wall-clock time of the analytic assembly and of
//! the composite 7-point assembly with μ = 3 and μ = 5, and
//! E_n = (1/n) Σ_ij |I_ij(analytic) − I_ij(7-point)|. Timings are single-threaded unless
//! `--threads` says otherwise (the paper's were serial, Pentium 4, 2004).
//!
//! JSON: {"table":1,"diagonals":["main","checker0"],"rows":[{"n":4,"matched":1,"diagonals":[…],
//! "paper":{"t_analytic":…,"t_mu3":…,"e_mu3":…,"t_mu5":…,"e_mu5":…},"radcol":{same keys}},…]}.

use crate::radiosity::{self, Diagonals, Method};
use serde_json::json;
use std::time::Instant;

/// One printed row: (n, T_a, T_3, E_3, T_5, E_5).
pub type PaperRow = (usize, f64, f64, f64, f64, f64);

/// The paper's rows.
pub const PAPER: [[PaperRow; 4]; 2] = [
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

/// radcol's row for one n: (t_a, t_3, e_3, t_5, e_5).
pub fn row(model: u32, k: usize, diag: &[Diagonals; 2], threads: usize) -> [f64; 5] {
    let rects = radiosity::model(model).expect("model 1 or 2");
    let elems = radiosity::mesh(&rects, k, diag);
    let n = elems.len();
    // build the Gauss tables outside the timings
    let _ = crate::quadrature::gauss::gauss_legendre::<f64>(2);
    let timed = |m: Method| {
        radiosity::with_threads(threads, || {
            let t0 = Instant::now();
            let a = radiosity::assemble(&elems, m);
            (t0.elapsed().as_secs_f64(), a)
        })
    };
    let (ta, a) = timed(Method::Analytic);
    let (t3, s3) = timed(Method::Stroud(3));
    let (t5, s5) = timed(Method::Stroud(5));
    [
        ta,
        t3,
        radiosity::e_n(&a, &s3, n),
        t5,
        radiosity::e_n(&a, &s5, n),
    ]
}

/// The meshing that reproduces the paper's n = 256 rows: S2's edge row cut so that 5 of the 8
/// columns along the shared edge are matched (no structured pattern gives 5; SPEC §3).
pub const FIT_256: [Diagonals; 2] = [
    Diagonals::Main,
    Diagonals::Edge {
        bits: 0b0001_1111,
        len: 8,
    },
];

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
    for (k, p) in [1usize, 2, 4, 8].into_iter().zip(PAPER[table as usize - 1]) {
        let diag = if fit && k == 8 { FIT_256 } else { diag };
        let r = row(table, k, &diag, threads);
        let matched = radiosity::matched_columns(k, &diag);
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
    for (k, p) in [1usize, 2, 4, 8].into_iter().zip(PAPER[table as usize - 1]) {
        for d1 in pats {
            for d2 in pats {
                let diag = [d1, d2];
                let r = row(table, k, &diag, 0);
                println!(
                    "n={:>3} S1={:<8} S2={:<8} matched={} E3={:.5e} ({:.4}) E5={:.5e} ({:.4})",
                    p.0,
                    d1.to_string(),
                    d2.to_string(),
                    radiosity::matched_columns(k, &diag),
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

//! `radcol tables --table 3|4|5|6 [--json] [--rho-over-pi C] [--diag S1,S2]`: the paper's
//! Tables 3–4 (model 2, u = z^β on S2 with β = 0.5 and 0.9, centroid collocation on uniform
//! meshes, n = 4…1024) and Tables 5–6 (model 3 with exact visibility, u = e^{−γ(x−d)}(x−d)^β
//! on S4, uniform meshing n = 8…2048 and discontinuity meshing n = 10…2560) beside radcol's
//! errors, with the observed ratios E_{n/4}/E_n and the theoretical rate of ‖u − u_n‖∞
//! (2^β for model 2; 2^1.5, the paper's O(h^1.5), for model 3) (docs/conventions.md §4). The coefficient
//! defaults to ρ/π = 1/2, the paper's (docs/conventions.md §5: not a physical reflectivity).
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

use crate::paper::printed::{beta, paper_corrected, paper_ratios, paper_rows, rate};
use crate::paper::rows::{compute, diag_for};
use crate::paper::tables::PAPER_16;
use crate::radiosity::Diagonals;
use serde_json::{Value, json};
use std::time::Instant;

fn metrics(e1: f64, einf: f64, prev: Option<(f64, f64)>, ratios: Option<(f64, f64)>) -> Value {
    let r = ratios.or(prev.map(|(p1, pi)| (p1 / e1, pi / einf)));
    json!({
        "e1": e1,
        "ratio1": r.map(|x| x.0),
        "einf": einf,
        "ratioinf": r.map(|x| x.1),
    })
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
    let bar = super::progress_bar(5, "Table");
    let rows = match compute(table, &diag, coef, 16, fit, &|m| super::advance(&bar, m)) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("radcol tables: {e}");
            return 1;
        }
    };
    bar.finish_and_clear();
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
        println!(
            "(paper's n = 4 ‖·‖∞ 1.1241126 is a misprint of 1.1251126, docs/conventions.md §6)"
        );
    }
    if table >= 5 {
        println!(
            "(r/p against the paper's values corrected by its own ratios: printed E_n from n = {} on are 10× too small)",
            if table == 5 { 128 } else { 160 }
        );
    }
    0
}

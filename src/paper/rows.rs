//! The rows of the paper's tables as radcol computes them: Tables 1–2 (set-up time and E_n
//! of the analytic assembly against the 7-point rule, [`row12`]), Tables 3–6 (centroid
//! collocation errors, [`compute`]) and, beyond the paper, the same problems with piecewise
//! linear collocation ([`compute_degree1`]). The command line and the report format them.

use super::degree1_tables::{Errors1, model2_row, model3_row};
use super::models::{e_n, model};
use super::printed::{beta, per_k2};
use super::tables::{Errors, PAPER_16, table34_row};
use super::tables56::table56_row;
use crate::radiosity::{self, Diagonals, Method};
use serde_json::{Value, json};
use std::time::Instant;

/// radcol's row for one n: (t_a, t_3, e_3, t_5, e_5).
pub fn row12(m: u32, k: usize, diag: &[Diagonals; 2], threads: usize) -> [f64; 5] {
    let rects = model(m).expect("model 1 or 2");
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
    [ta, t3, e_n(&a, &s3, n), t5, e_n(&a, &s5, n)]
}

/// The meshing used for k: `diag`, or with `fit` at n = 16 the paper's ([`PAPER_16`]).
pub fn diag_for(k: usize, diag: &[Diagonals; 2], fit: bool) -> [Diagonals; 2] {
    if fit && k == 2 { PAPER_16 } else { *diag }
}

/// The rows of Table `table` (3 or 4) for k = 1, 2, 4, …, up to `kmax`, calling
/// `progress` before each row.
pub fn compute(
    table: u32,
    diag: &[Diagonals; 2],
    coef: f64,
    kmax: usize,
    fit: bool,
    progress: &dyn Fn(&str),
) -> Result<Vec<Errors>, String> {
    let ks: Vec<usize> = [1usize, 2, 4, 8, 16]
        .into_iter()
        .filter(|&k| k <= kmax)
        .collect();
    let mut out = Vec::new();
    for k in ks {
        progress(&format!("Table {table}: n = {}", per_k2(table) * k * k));
        let d = diag_for(k, diag, fit && table <= 4);
        let row = match table {
            3 | 4 => table34_row(beta(table), k, &d, coef),
            _ => table56_row(k, table == 6, d[0], coef, true),
        };
        out.push(row.map_err(|e| e.to_string())?);
    }
    Ok(out)
}

/// Largest k of the degree-1 tables: model 2 up to n = 1024 (3072 unknowns), model 3 up to
/// n = 512 / 640 (k = 8; k = 16 would mean 6144–7680 unknowns and minutes of assembly).
pub fn kmax(table: u32) -> usize {
    if table <= 4 { 16 } else { 8 }
}

/// Both degrees' rows of one table, k = 1, 2, 4, … ≤ `kmax`.
pub fn compute_degree1(
    table: u32,
    diag: &[Diagonals; 2],
    coef: f64,
    kmax: usize,
    progress: &dyn Fn(&str),
) -> Result<Vec<(Errors1, Errors)>, String> {
    let ks: Vec<usize> = [1usize, 2, 4, 8, 16]
        .into_iter()
        .filter(|&k| k <= kmax)
        .collect();
    let beta = if table == 4 { 0.9 } else { 0.5 };
    let mut out = Vec::new();
    for k in ks {
        progress(&format!(
            "Table {table}, degree 1: n = {}",
            per_k2(table) * k * k
        ));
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

//! `radcol verify` and `radcol reference`: the reference table and the accuracy sweep, as
//! terminal or JSON reports.

use crate::kernels::{self, Form};
use crate::precision::{Precision, Real, rel_err, ulp_err};
use crate::verify::reference::{self, RefRow};
use crate::verify::sweep::{self, REGIONS};
use indicatif::{ProgressBar, ProgressStyle};
use rug::Float;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

fn bar(len: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} ({elapsed})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

pub fn write_reference(out: &Path, prec: u32) -> i32 {
    let pb = bar(reference::cases().len() as u64, "cases");
    let t = Instant::now();
    let rows = reference::generate(prec, |i, _| pb.set_position(i as u64));
    pb.finish_and_clear();
    let worst = rows
        .iter()
        .map(|r| r.agree_digits)
        .fold(f64::INFINITY, f64::min);
    if let Err(e) = std::fs::write(out, reference::to_tsv(&rows)) {
        eprintln!("radcol: cannot write {}: {e}", out.display());
        return 1;
    }
    eprintln!(
        "wrote {} values to {} in {:.1} s; closed form and quadrature agree to ≥ {worst} digits",
        rows.len(),
        out.display(),
        t.elapsed().as_secs_f64()
    );
    0
}

/// f64 errors of one reference row.
#[derive(Serialize, Debug, Clone)]
pub struct RowCheck {
    pub id: String,
    pub kernel: String,
    pub stable_rel_err: f64,
    pub stable_ulps: f64,
    pub paper_rel_err: Option<f64>,
    /// Digits on which radcol's 256-bit closed form matches the 512-bit table value.
    pub mp256_digits: f64,
}

pub fn check_reference(rows: &[RefRow]) -> Vec<RowCheck> {
    let _g = Precision::set(256);
    rows.iter()
        .map(|r| {
            let want = r.value_mp();
            let st = kernels::h(r.m, r.n, 4, &r.query(), Form::Stable).expect("valid");
            let pp = kernels::h(r.m, r.n, 4, &r.query(), Form::Paper).ok();
            let mp = kernels::h(r.m, r.n, 4, &r.query_mp(), Form::Stable).expect("valid");
            RowCheck {
                id: r.id.clone(),
                kernel: sweep::kernel_name(r.m, r.n),
                stable_rel_err: rel_err(&<Float as Real>::from_f64(st), &want),
                stable_ulps: ulp_err(st, &want),
                paper_rel_err: pp.map(|p| rel_err(&<Float as Real>::from_f64(p), &want)),
                mp256_digits: reference::agree_digits(&mp, &want),
            }
        })
        .collect()
}

#[derive(Serialize)]
struct Summary {
    reference: Vec<RowCheck>,
    sweep: Vec<sweep::Stats>,
    sweep_points_per_region: usize,
    seconds: f64,
}

pub fn run(points: usize, json: bool) -> i32 {
    let t = Instant::now();
    let checks = check_reference(&reference::shipped());
    let pb = bar(REGIONS.len() as u64, "sweep");
    let mut stats = Vec::new();
    for (i, r) in REGIONS.iter().enumerate() {
        stats.push((*r, sweep::sweep(points, 0x5eed + i as u64, &[*r])));
        pb.set_position(i as u64 + 1);
    }
    pb.finish_and_clear();
    let all: Vec<sweep::Stats> = stats.iter().flat_map(|(_, s)| s.clone()).collect();
    if json {
        let s = Summary {
            reference: checks,
            sweep: all,
            sweep_points_per_region: points,
            seconds: t.elapsed().as_secs_f64(),
        };
        println!(
            "{}",
            serde_json::to_string_pretty(&s).expect("serializable")
        );
        return 0;
    }
    let worst = |form_paper: bool| {
        checks
            .iter()
            .filter_map(|c| {
                if form_paper {
                    c.paper_rel_err
                } else {
                    Some(c.stable_rel_err)
                }
            })
            .fold(0.0f64, f64::max)
    };
    let min_digits = checks
        .iter()
        .map(|c| c.mp256_digits)
        .fold(f64::INFINITY, f64::min);
    println!(
        "Reference table ({} values, reference/h4.tsv, 512-bit closed form confirmed by quadrature)",
        checks.len()
    );
    println!(
        "  f64 stable form: worst relative error {:.2e}",
        worst(false)
    );
    println!(
        "  f64 paper form:  worst relative error {:.2e}",
        worst(true)
    );
    println!("  256-bit closed form matches the table to ≥ {min_digits:.0} digits");
    println!();
    println!(
        "Random sweep, {points} points per region, f64 vs 256-bit closed form (worst relative error, ulps):"
    );
    println!(
        "  {:<16} {:<8} {:>22} {:>22}",
        "region", "kernel", "stable", "paper"
    );
    for (r, st) in &stats {
        for k in sweep::KERNELS {
            let name = sweep::kernel_name(k.0, k.1);
            let get = |m: &str| {
                st.iter()
                    .find(|s| s.kernel == name && s.method == m)
                    .expect("stat")
            };
            let (s, p) = (get("stable-f64"), get("paper-f64"));
            println!(
                "  {:<16} {:<8} {:>12.2e} {:>8.1}u {:>12.2e} {:>8.1e}u",
                format!("{r:?}"),
                name,
                s.worst_rel_err,
                s.worst_ulps,
                p.worst_rel_err,
                p.worst_ulps
            );
        }
    }
    println!("({:.1} s)", t.elapsed().as_secs_f64());
    0
}

pub fn write_report(out: &Path, points: usize, quick: bool) -> i32 {
    let steps = [
        "reference table",
        "random sweep",
        "higher moments",
        "error against z",
        "thin triangles",
        "cost",
        "tables 1-2",
        "sweep",
        "assembly",
        "sweep plots",
        "table 3",
        "table 4",
        "table 5",
        "table 6",
        "solution plots",
        "visibility",
        "degree 1, table 3",
        "degree 1, table 4",
        "degree 1, table 5",
        "degree 1, table 6",
    ];
    let pb = bar(steps.len() as u64, "report");
    let r = crate::verify::report::write(out, points, quick, |step| {
        pb.set_message(step.to_string());
        pb.inc(1);
    });
    pb.finish_and_clear();
    match r {
        Ok(pages) => {
            eprintln!("wrote {} in {}", pages.join(", "), out.display());
            0
        }
        Err(e) => {
            eprintln!("radcol: {e}");
            1
        }
    }
}

//! `radcol verify` and `radcol reference`: the reference table and the accuracy sweep, as
//! terminal or JSON reports.

use crate::verify::reference;
use crate::verify::sweep::{self, REGIONS};
use indicatif::{ProgressBar, ProgressStyle};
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

#[derive(Serialize)]
struct Summary {
    reference: Vec<reference::RowCheck>,
    sweep: Vec<sweep::Stats>,
    sweep_points_per_region: usize,
    seconds: f64,
}

pub fn run(points: usize, json: bool) -> i32 {
    let t = Instant::now();
    let checks = reference::check_reference(&reference::shipped());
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

/// `radcol report --page NAME`: one page alone (`performance`).
pub fn write_page(out: &Path, page: &str, quick: bool) -> i32 {
    if page != "performance" {
        eprintln!("radcol report: unknown page '{page}' (the page that runs alone: performance)");
        return 2;
    }
    if let Err(e) = std::fs::create_dir_all(out) {
        eprintln!("radcol report: cannot create {}: {e}", out.display());
        return 1;
    }
    let pb = ProgressBar::new_spinner();
    let exe = crate::verify::report::perf_page::radcol_exe();
    let r = crate::verify::report::perf_page::write_page(out, exe.as_deref(), quick, &mut |m| {
        pb.set_message(m.to_string());
        pb.tick();
    });
    pb.finish_and_clear();
    match r {
        Ok(p) => {
            eprintln!("wrote {p} in {}", out.display());
            0
        }
        Err(e) => {
            eprintln!("radcol: {e}");
            1
        }
    }
}

pub fn write_report(out: &Path, points: usize, quick: bool) -> i32 {
    let steps = crate::verify::report::STEPS;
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

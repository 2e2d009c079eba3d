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
        return crate::validate::exit::IO;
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
    passed: bool,
    tolerance: f64,
    failures: Vec<String>,
    reference: Vec<reference::RowCheck>,
    sweep: Vec<sweep::Stats>,
    sweep_points_per_region: usize,
    seconds: f64,
}

/// The fewest digits on which the 256-bit closed form must match the 512-bit reference table.
pub const MIN_MP256_DIGITS: f64 = 40.0;

/// What failed among the checks of `radcol verify` (empty: every check passed): the f64
/// stable form's relative error on the reference table and in the sweep against
/// `tolerance`, failed evaluations in the sweep, and the 256-bit closed form's agreement with
/// the table. The paper form is reported, not checked: it cancels by design.
/// `value ≤ limit`, false for NaN (a NaN error is a failure, not a pass).
fn passes(value: f64, limit: f64) -> bool {
    matches!(
        value.partial_cmp(&limit),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
    )
}

pub fn failures(
    checks: &[reference::RowCheck],
    sweep: &[sweep::Stats],
    tolerance: f64,
) -> Vec<String> {
    let mut out = Vec::new();
    for c in checks {
        if !passes(c.stable_rel_err, tolerance) {
            out.push(format!(
                "reference {} ({}): f64 stable form off by {:.2e} relative (tolerance {tolerance:.1e})",
                c.id, c.kernel, c.stable_rel_err
            ));
        }
        if !passes(-c.mp256_digits, -MIN_MP256_DIGITS) {
            out.push(format!(
                "reference {} ({}): the 256-bit closed form matches the table to {:.1} digits (< {MIN_MP256_DIGITS})",
                c.id, c.kernel, c.mp256_digits
            ));
        }
    }
    for s in sweep.iter().filter(|s| s.method == "stable-f64") {
        let region = s.worst_region.map(|r| format!("{r:?}")).unwrap_or_default();
        if !passes(s.worst_rel_err, tolerance) {
            out.push(format!(
                "sweep {} {region}: f64 stable form off by {:.2e} relative (tolerance {tolerance:.1e})",
                s.kernel, s.worst_rel_err
            ));
        }
        if s.failures > 0 {
            out.push(format!(
                "sweep {} {region}: {} evaluations failed or were not finite",
                s.kernel, s.failures
            ));
        }
    }
    out
}

pub fn run(points: usize, tolerance: f64, json: bool) -> i32 {
    use rayon::prelude::*;
    if !passes(0.0, tolerance) {
        eprintln!("radcol verify: --tolerance {tolerance}: must be a number ≥ 0");
        return crate::validate::exit::BAD_INPUT;
    }
    let t = Instant::now();
    let checks = reference::check_reference(&reference::shipped());
    let pb = bar(REGIONS.len() as u64, "sweep");
    // regions in parallel, each with its own seed: the same numbers on any number of threads
    let stats: Vec<_> = REGIONS
        .par_iter()
        .enumerate()
        .map(|(i, r)| {
            let st = sweep::sweep(points, 0x5eed + i as u64, &[*r]);
            pb.inc(1);
            (*r, st)
        })
        .collect();
    pb.finish_and_clear();
    let all: Vec<sweep::Stats> = stats.iter().flat_map(|(_, s)| s.clone()).collect();
    let failed = failures(&checks, &all, tolerance);
    let code = if failed.is_empty() {
        crate::validate::exit::OK
    } else {
        crate::validate::exit::CHECKS_FAILED
    };
    if json {
        let s = Summary {
            passed: failed.is_empty(),
            tolerance,
            failures: failed,
            reference: checks,
            sweep: all,
            sweep_points_per_region: points,
            seconds: t.elapsed().as_secs_f64(),
        };
        let text = serde_json::to_string_pretty(&s).expect("serializable");
        let printed = crate::validate::files::print_exit("verify", &format!("{text}\n"));
        return if printed == 0 { code } else { printed };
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
    if failed.is_empty() {
        println!(
            "verify: every check passed (f64 stable form within {tolerance:.1e}, 256-bit closed form ≥ {MIN_MP256_DIGITS} digits)"
        );
    } else {
        println!("verify: {} checks FAILED:", failed.len());
        for f in &failed {
            println!("  - {f}");
        }
    }
    code
}

/// `radcol report --page NAME`: one page alone (`performance`, `hunt`, `viewfactors`).
pub fn write_page(out: &Path, page: &str, quick: bool) -> i32 {
    if !["performance", "hunt", "viewfactors"].contains(&page) {
        eprintln!(
            "radcol report: unknown page '{page}' (the pages that run alone: performance, hunt, viewfactors)"
        );
        return 2;
    }
    if let Err(e) = std::fs::create_dir_all(out) {
        eprintln!("radcol report: cannot create {}: {e}", out.display());
        return 1;
    }
    let pb = ProgressBar::new_spinner();
    let mut tick = |m: &str| {
        pb.set_message(m.to_string());
        pb.tick();
    };
    let r = if page == "hunt" {
        crate::verify::report::hunt_page::write_page(out, quick, &mut tick)
    } else if page == "viewfactors" {
        crate::verify::report::vf_page::write_page(out, quick, &mut tick)
    } else {
        let exe = crate::verify::report::perf_page::radcol_exe();
        crate::verify::report::perf_page::write_page(out, exe.as_deref(), quick, &mut tick)
    };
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

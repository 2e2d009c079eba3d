//! `radcol sweep [--quick] [--json | --csv] [--kernel K] [--family F] [--write-catalogue FILE]`: every H
//! function, Li₂ and the collocation integral, every method (closed forms in f64 and MPFR,
//! the 7-point rule, adaptive quadrature) against 384-bit references on a deterministic grid,
//! with the cost of each method and of a model-1 assembly (see `radcol::verify::grid_sweep`).

use crate::verify::grid_sweep;
use crate::verify::methods;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// A progress bar on stderr, hidden when stderr is not a terminal.
pub fn bar(len: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(len);
    if !std::io::stderr().is_terminal() {
        pb.set_draw_target(ProgressDrawTarget::hidden());
    }
    pb.set_style(
        ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} ({elapsed}, eta {eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// `radcol sweep --write-catalogue FILE`.
pub fn write_catalogue(out: &std::path::Path) -> i32 {
    use crate::verify::catalogue;
    let pb = bar(1, "catalogue");
    let rows = catalogue::generate(|i, n| {
        pb.set_length(n as u64);
        pb.set_position(i as u64);
    });
    pb.finish_and_clear();
    let cmd = format!("radcol sweep --write-catalogue {}", out.display());
    if let Err(e) = std::fs::write(out, catalogue::to_tsv(&rows, &cmd)) {
        eprintln!("radcol: cannot write {}: {e}", out.display());
        return crate::validate::exit::IO;
    }
    let exceeds: Vec<_> = rows.iter().filter(|r| r.status != "ok").collect();
    eprintln!(
        "wrote {} rows to {}; {} exceed their f64 bound",
        rows.len(),
        out.display(),
        exceeds.len()
    );
    for r in exceeds {
        eprintln!(
            "  {} ({}): f64 error {:.2e} > bound {:.0e}",
            r.id, r.kernel, r.f64_measured, r.f64_bound
        );
    }
    0
}

pub fn run(
    quick: bool,
    json: bool,
    csv: bool,
    only: Option<String>,
    family: Option<String>,
) -> i32 {
    let t0 = std::time::Instant::now();
    let mut kernels = if quick {
        methods::quick_kernels()
    } else {
        methods::all_kernels()
    };
    if let Some(k) = &only {
        kernels = methods::all_kernels()
            .into_iter()
            .filter(|x| &x.name() == k)
            .collect();
        if kernels.is_empty() {
            eprintln!(
                "radcol sweep: unknown kernel '{k}' (e.g. H_0_0_4, H_1_1_2, Li2, collocation)"
            );
            return 2;
        }
    }
    let pb = bar(1, "sweep");
    let keep = |m: &crate::verify::grid::Meta| family.as_deref().is_none_or(|f| m.family == f);
    let runs = grid_sweep::run_filtered(&kernels, quick, &keep, &|d, t| {
        pb.set_length(t as u64);
        pb.set_position(d as u64);
    });
    if runs
        .iter()
        .all(|r| r.cases.is_empty() && r.no_reference == 0)
    {
        eprintln!(
            "radcol sweep: no grid point in family '{}' (families: z-scan, thin, near outside, needle, scale 1e150, height-scan, far, near-plane outside, rotated near-plane outside, offset 1e6, ray, unit circle, …)",
            family.as_deref().unwrap_or("")
        );
        return 2;
    }
    pb.finish_and_clear();
    let s = grid_sweep::summaries(&runs);
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({"results": s, "seconds": t0.elapsed().as_secs_f64()})
            )
            .expect("serializable")
        );
    } else if csv {
        print!("{}", grid_sweep::to_csv(&s));
    } else {
        print!("{}", grid_sweep::to_table(&s));
        println!("({:.1} s)", t0.elapsed().as_secs_f64());
    }
    0
}

//! `radcol hunt [--kernel K] [--budget N] [--seed S] [--bound B] [--json] [--catalogue FILE]`:
//! search each kernel's input space for the worst f64 error against a multiple-precision
//! value (128 bits, verified at a second precision: the closed form for H, Lambert's formula
//! for the collocation integral; see `radcol::verify::hunt`),
//! check the worst find's reference by an independent route, and print one line per kernel
//! (or JSON, with the hunt's wall-clock seconds and evaluations per second), and for the collocation integral the worst point of
//! each f64 route met on the way. With `--catalogue FILE`, finds above the bound are
//! appended to that catalogue (reference/extreme.tsv) with their check. Exit code 1 when a
//! find exceeds the bound: relative error above max(B, 4× its input sensitivity), B = 1e-14
//! by default (the sensitivity is measured for each point above 1e-14).

use crate::verify::hunt;
use crate::verify::methods::{self, Kernel};
use std::io::Write;

pub fn run(
    kernel: Option<String>,
    budget: usize,
    seed: u64,
    bound: f64,
    json: bool,
    catalogue: Option<std::path::PathBuf>,
) -> i32 {
    let kernels: Vec<Kernel> = match &kernel {
        Some(k) => {
            let v: Vec<Kernel> = methods::all_kernels()
                .into_iter()
                .filter(|x| &x.name() == k && *x != Kernel::Li2)
                .collect();
            if v.is_empty() {
                eprintln!("radcol hunt: unknown kernel '{k}' (e.g. H_0_0_4, H_1_1_2, collocation)");
                return 2;
            }
            v
        }
        None => methods::all_kernels()
            .into_iter()
            .filter(|x| *x != Kernel::Li2)
            .collect(),
    };
    if budget == 0 {
        eprintln!("radcol hunt: --budget must be at least 1");
        return 2;
    }
    let mut out = Vec::new();
    let mut above = 0;
    let mut rows = String::new();
    for k in kernels {
        let t0 = std::time::Instant::now();
        let h = hunt::hunt(k, budget, seed);
        let secs = t0.elapsed().as_secs_f64();
        let Some(w) = h.worst else {
            out.push(serde_json::json!({"kernel": h.kernel, "evaluations": h.evaluations, "worst": null}));
            continue;
        };
        let (how, digits) = hunt::independent_check(k, &w);
        let allowed = bound.max(4.0 * w.sensitivity);
        let exceeds = w.rel > allowed;
        if exceeds {
            above += 1;
            rows.push_str(&format!(
                "hunt-{}-{}\t{}\t{}\tfound by `radcol hunt --seed {seed}` ({} evaluations)\tvalue\t{}\t{} at 128 bits, verified at a second precision; {how} agrees to {digits:.0} digits; route {}; input sensitivity {:.1e}\t{allowed:e}\t{:e}\texceeds\n",
                h.kernel,
                seed,
                h.kernel,
                w.inputs,
                h.evaluations,
                w.reference,
                if k == Kernel::Colloc {
                    "Lambert's formula"
                } else {
                    "closed form"
                },
                if w.route.is_empty() { "-" } else { w.route },
                w.sensitivity,
                w.rel
            ));
        }
        if !json {
            let route = if w.route.is_empty() {
                String::new()
            } else {
                format!("  route {}", w.route)
            };
            println!(
                "{:<12} {:>8} evals ({:.0}/s)  worst rel {:.2e} (sensitivity {:.1e}){}{route}  at {}  (reference checked: {how}, {digits:.0} digits)",
                h.kernel,
                h.evaluations,
                h.evaluations as f64 / secs,
                w.rel,
                w.sensitivity,
                if exceeds { " > bound" } else { "" },
                w.inputs
            );
            if !h.by_route.iter().all(|f| f.route.is_empty()) {
                for f in &h.by_route {
                    println!(
                        "  route {:<7} worst rel {:.2e} (sensitivity {:.1e}, bound {:.1e})  at {}",
                        f.route,
                        f.rel,
                        f.sensitivity,
                        bound.max(4.0 * f.sensitivity),
                        f.inputs
                    );
                }
            }
        }
        let mut j = w.to_json();
        j["evaluations"] = h.evaluations.into();
        j["seconds"] = secs.into();
        j["check"] = serde_json::json!({"how": how, "digits": digits});
        j["exceeds"] = exceeds.into();
        j["routes"] = h.by_route.iter().map(hunt::Find::to_json).collect();
        out.push(j);
    }
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({"bound": bound, "results": out}))
                .expect("serializable")
        );
    }
    if let Some(path) = catalogue
        && !rows.is_empty()
    {
        let r = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .and_then(|mut f| f.write_all(rows.as_bytes()));
        if let Err(e) = r {
            eprintln!("radcol hunt: cannot append to {}: {e}", path.display());
            return 1;
        }
    }
    i32::from(above > 0)
}

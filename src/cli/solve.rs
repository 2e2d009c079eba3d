//! `radcol solve`: the radiosity of a user's scene (or a built-in model) through the library's
//! one call ([`crate::radiosity::pipeline::solve_meshed`]: plan, assemble only what the plan
//! keeps, solve M b = E by dense LU cross-checked by the contraction iteration, or by GMRES
//! above 2048 unknowns; the memory check before any work); this file
//! only formats the [`Solution`]: JSON, a table per surface, and on request VTK or PLY files
//! for ParaView/MeshLab.

use crate::radiosity::export;
use crate::radiosity::pipeline::{Options, Solution, check_memory, solve_meshed_progress};
use serde_json::json;
use std::path::PathBuf;

/// Options of `radcol solve`.
#[derive(Debug, Clone)]
pub struct SolveOpts {
    pub scene: String,
    pub k: Option<usize>,
    pub degree: u32,
    pub discontinuity: bool,
    pub no_visibility: bool,
    pub json: bool,
    pub vtk: Option<PathBuf>,
    pub ply: Option<PathBuf>,
    pub solver: crate::radiosity::memory::Solver,
}

pub fn run(o: SolveOpts) -> i32 {
    match run_inner(&o) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("radcol solve: {e}");
            2
        }
    }
}

fn run_inner(o: &SolveOpts) -> Result<(), String> {
    if o.degree > 1 {
        return Err(format!("--degree {}: radcol has degrees 0 and 1", o.degree));
    }
    let scene = super::scene::load(&o.scene, o.k, o.discontinuity)?;
    let options = Options {
        degree: o.degree,
        visibility: !o.no_visibility,
        iteration_check: o.degree == 0,
        solver: o.solver,
    };
    // before any work: refuse a system that would not fit in memory
    check_memory(&scene, &options).map_err(|e| format!("{}: {e}", o.scene))?;
    let ms = scene.mesh().map_err(|e| format!("{}: {e}", o.scene))?;
    let bar = super::progress_bar(
        if ms.elements.len() >= 500 {
            ms.elements.len() as u64
        } else {
            0
        },
        "assembling rows",
    );
    let tick = || bar.inc(1);
    let step =
        |k: usize, r: f64| bar.set_message(format!("GMRES: {k} products, residual ~{r:.1e}"));
    let sol = solve_meshed_progress(ms, &options, &tick, &step).map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let ms = &sol.meshed;
    let title = format!("radcol: {}", ms.name);
    let nodal = (sol.degree == 1).then_some(sol.values.as_slice());
    if let Some(path) = &o.vtk {
        std::fs::write(path, export::vtk(ms, &sol.element_mean, nodal, &title))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &o.ply {
        std::fs::write(path, export::ply(ms, &sol.element_mean, nodal))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if o.json {
        println!("{}", to_json(&sol));
        return Ok(());
    }
    print_table(o, &sol);
    Ok(())
}

/// The JSON document of a solution (the contract scripts rely on).
fn to_json(sol: &Solution) -> serde_json::Value {
    let ms = &sol.meshed;
    let check = sol.iteration_check.as_ref().map(|c| match c {
        Ok(it) => json!(it),
        Err(e) => json!({"error": e}),
    });
    let elems: Vec<_> = ms
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let mut v = json!({"surface": ms.surfaces[e.surface].name, "centroid": e.centroid,
                               "area": e.tri.area(), "radiosity": sol.element_mean[i]});
            if sol.degree == 1 {
                v["nodes"] = json!(crate::radiosity::degree1::nodes(&e.tri));
                v["nodal"] = json!(&sol.values[3 * i..3 * i + 3]);
            }
            v
        })
        .collect();
    let mut out = json!({
        "scene": ms.name, "elements": ms.elements.len(), "degree": sol.degree,
        "plan": sol.plan, "solver": sol.solver, "gmres": sol.gmres, "memory": sol.memory,
        "residual_inf": sol.residual_inf,
        "seconds": sol.seconds, "surfaces": sol.surfaces, "radiosity": elems,
    });
    if let Some(c) = check {
        out["iteration_check"] = c;
    }
    out
}

fn print_table(o: &SolveOpts, sol: &Solution) {
    let (ms, p) = (&sol.meshed, &sol.plan);
    println!(
        "scene: {}   elements: {}   degree {} ({} unknowns)   visibility: {}",
        ms.name,
        ms.elements.len(),
        sol.degree,
        sol.values.len(),
        if o.no_visibility {
            "off (V = 1)"
        } else {
            "exact"
        }
    );
    println!(
        "pairs evaluated: {} of {} ({} need visibility, {} hidden)",
        p.unoccluded + p.fully_visible + p.partial,
        p.pairs,
        p.needs_visibility,
        p.fully_hidden
    );
    let check = match &sol.iteration_check {
        Some(Ok(it)) => format!(
            "iteration check: {} iterations, ‖K‖∞ {:.3}, max |Δb| {:.2e}",
            it.iterations, it.norm, it.max_abs_difference
        ),
        Some(Err(e)) => format!("iteration check: {e}"),
        None => match &sol.gmres {
            Some(g) => format!(
                "{} products with A, ‖K‖∞ {:.3}, error bound {}",
                g.matvecs,
                g.norm,
                g.error_bound
                    .map_or("none (not a contraction)".into(), |b| format!("{b:.2e}"))
            ),
            None => String::new(),
        },
    };
    println!(
        "plan + assembly {:.3} s, {} {:.3} s, residual ‖M b − E‖∞ = {:.2e}; {check}",
        sol.seconds.plan_and_assemble,
        sol.solver.to_uppercase(),
        sol.seconds.solve,
        sol.residual_inf
    );
    println!(
        "{:<8} {:>14} {:>14} {:>14}",
        "surface", "area", "mean b", "max b"
    );
    for s in &sol.surfaces {
        println!(
            "{:<8} {:>14.6e} {:>14.6e} {:>14.6e}",
            s.name, s.area, s.mean, s.max
        );
    }
    for (what, path) in [("VTK", &o.vtk), ("PLY", &o.ply)] {
        if let Some(p) = path {
            println!("wrote {what}: {}", p.display());
        }
    }
}

//! `radcol solve`: the radiosity of a user's scene (or a built-in model) through the library's
//! one call ([`crate::radiosity::pipeline::solve_meshed`]: plan, assemble only what the plan
//! keeps, solve M b = E by dense LU cross-checked by the contraction iteration, or by GMRES
//! above 2048 unknowns; the memory check before any work); this file
//! only formats the [`Solution`]: JSON, a table per surface, and on request VTK or PLY files
//! for ParaView/MeshLab.

use crate::radiosity::export;
use crate::radiosity::pipeline::{Options, Solution, check_memory, solve_meshed_progress};
use crate::validate::{exit, files};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Options of `radcol solve`.
#[derive(Debug, Clone)]
pub struct SolveOpts {
    pub setup: super::flags::SceneSetup,
    pub json: bool,
    pub vtk: Option<PathBuf>,
    pub ply: Option<PathBuf>,
    pub solver: crate::radiosity::memory::Solver,
}

/// Why a solve failed: the exit code (`validate::exit`) and the message.
struct Fail(i32, String);

impl From<String> for Fail {
    fn from(m: String) -> Self {
        Fail(exit::BAD_INPUT, m)
    }
}

impl From<crate::validate::Error> for Fail {
    fn from(e: crate::validate::Error) -> Self {
        Fail(e.exit_code(), e.to_string())
    }
}

pub fn run(o: SolveOpts) -> i32 {
    match run_inner(&o) {
        Ok(text) => files::print_exit("solve", &text),
        Err(Fail(code, e)) => {
            eprintln!("radcol solve: {e}");
            code
        }
    }
}

fn run_inner(o: &SolveOpts) -> Result<String, Fail> {
    let scene = o.setup.load().map_err(|e| Fail(e.code, e.message))?;
    let options = Options {
        degree: o.setup.degree,
        visibility: !o.setup.no_visibility,
        iteration_check: o.setup.degree == 0,
        solver: o.solver,
    };
    // before any work: refuse a system that would not fit in memory
    check_memory(&scene, &options).map_err(|e| format!("{}: {e}", o.setup.scene))?;
    let ms = scene
        .mesh()
        .map_err(|e| format!("{}: {e}", o.setup.scene))?;
    // output paths checked (and their temporary files created) before the work, never the
    // scene file itself
    let outs: Vec<&Path> = [&o.vtk, &o.ply]
        .into_iter()
        .flatten()
        .map(|p| p.as_path())
        .collect();
    let input = Path::new(&o.setup.scene);
    let inputs: Vec<&Path> = if input.is_file() { vec![input] } else { vec![] };
    let prepared = files::prepare(&outs, &inputs)?;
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
    let sol = solve_meshed_progress(ms, &options, &tick, &step).map_err(pipeline_fail)?;
    bar.finish_and_clear();
    check_finite(&sol)?;
    let ms = &sol.meshed;
    let title = format!("radcol: {}", ms.name);
    let nodal = (sol.degree == 1).then_some(sol.values.as_slice());
    let mut contents: Vec<Vec<u8>> = Vec::new();
    if o.vtk.is_some() {
        contents.push(export::vtk(ms, &sol.element_mean, nodal, &title).into_bytes());
    }
    if o.ply.is_some() {
        contents.push(export::ply(ms, &sol.element_mean, nodal).into_bytes());
    }
    let refs: Vec<&[u8]> = contents.iter().map(|c| c.as_slice()).collect();
    files::commit(prepared, &refs)?;
    if o.json {
        return Ok(format!("{}\n", to_json(&sol)));
    }
    Ok(table(o, &sol))
}

/// The exit code of a failed pipeline: a system that was built but has no reliable solution
/// (singular, no convergence) is "a result could not be given" (1); everything found wrong
/// before that (the scene, the degree, intersecting surfaces, the memory check) is bad input (2).
fn pipeline_fail(e: crate::radiosity::pipeline::Error) -> Fail {
    use crate::radiosity::pipeline::Error as E;
    let code = match &e {
        E::Solve(_) => exit::CHECKS_FAILED,
        E::Scene(_) | E::Degree(_) | E::Assembly(_) | E::Memory(_) => exit::BAD_INPUT,
    };
    Fail(code, e.to_string())
}

/// A radiosity or residual that is not finite (emission or ρ beyond f64's range) is an
/// error, not an answer.
fn check_finite(sol: &Solution) -> Result<(), Fail> {
    if let Some(i) = sol.values.iter().position(|v| !v.is_finite()) {
        return Err(Fail(
            exit::CHECKS_FAILED,
            format!(
                "the radiosity of unknown {i} is {} (beyond f64's range): scale the emissions down (the solution is linear in E)",
                sol.values[i]
            ),
        ));
    }
    if !sol.residual_inf.is_finite() {
        return Err(Fail(
            exit::CHECKS_FAILED,
            format!(
                "the residual ‖M b − E‖∞ is {}: no reliable solution",
                sol.residual_inf
            ),
        ));
    }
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
        "residual_inf": sol.residual_inf, "peak_rss_bytes": crate::radiosity::memory::peak_rss(),
        "seconds": sol.seconds, "surfaces": sol.surfaces, "radiosity": elems,
    });
    if let Some(c) = check {
        out["iteration_check"] = c;
    }
    out
}

fn table(o: &SolveOpts, sol: &Solution) -> String {
    let (ms, p) = (&sol.meshed, &sol.plan);
    let mut text = String::new();
    let _ = writeln!(
        text,
        "scene: {}   elements: {}   degree {} ({} unknowns)   visibility: {}",
        ms.name,
        ms.elements.len(),
        sol.degree,
        sol.values.len(),
        if o.setup.no_visibility {
            "off (V = 1)"
        } else {
            "exact"
        }
    );
    let _ = writeln!(
        text,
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
    let _ = writeln!(
        text,
        "plan + assembly {:.3} s, {} {:.3} s, residual ‖M b − E‖∞ = {:.2e}; {check}",
        sol.seconds.plan_and_assemble,
        sol.solver.to_uppercase(),
        sol.seconds.solve,
        sol.residual_inf
    );
    let _ = writeln!(
        text,
        "{:<8} {:>14} {:>14} {:>14}",
        "surface", "area", "mean b", "max b"
    );
    for s in &sol.surfaces {
        let _ = writeln!(
            text,
            "{:<8} {:>14.6e} {:>14.6e} {:>14.6e}",
            s.name, s.area, s.mean, s.max
        );
    }
    for (what, path) in [("VTK", &o.vtk), ("PLY", &o.ply)] {
        if let Some(p) = path {
            let _ = writeln!(text, "wrote {what}: {}", p.display());
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiosity::pipeline::Error as E;
    use crate::radiosity::solve::SolveError;

    #[test]
    fn a_system_without_a_solution_exits_1_and_bad_input_2() {
        // the documented codes (validate::exit): 1 a result could not be given, 2 bad input
        let singular = E::Solve(SolveError::Singular {
            pivot: 3,
            size: 0.0,
        });
        assert_eq!(pipeline_fail(singular).0, 1);
        let stuck = E::Solve(SolveError::NoConvergence {
            iterations: 10,
            bound: 1.0,
        });
        assert_eq!(pipeline_fail(stuck).0, 1);
        assert_eq!(pipeline_fail(E::Degree(2)).0, 2);
        assert_eq!(pipeline_fail(E::Assembly("intersecting".into())).0, 2);
    }
}

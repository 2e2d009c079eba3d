//! `radcol solve`: the radiosity of a user's scene (or a built-in model) by centroid
//! collocation with exact visibility: plan, assemble only what the plan keeps, solve
//! M b = E (eq. (22)) by dense LU, cross-checked by the contraction iteration; write the
//! radiosity per element as JSON and, on request, a VTK or PLY file for ParaView/MeshLab.

use crate::radiosity::output;
use crate::radiosity::plan::{assemble_with_progress, plan};
use crate::radiosity::solve::{residual, solve_iterative, solve_lu};
use crate::validate::{exit, files};
use serde_json::json;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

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
}

/// Why a solve failed: the message and the exit code (`validate::exit`).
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

/// The output files, checked and prepared before the work (never over the scene file).
fn prepare_outputs(o: &SolveOpts) -> Result<Vec<files::Output>, Fail> {
    let outs: Vec<&std::path::Path> = [&o.vtk, &o.ply]
        .into_iter()
        .flatten()
        .map(|p| p.as_path())
        .collect();
    let input = std::path::Path::new(&o.scene);
    let inputs: Vec<&std::path::Path> = if input.exists() { vec![input] } else { vec![] };
    Ok(files::prepare(&outs, &inputs)?)
}

/// Write the VTK and PLY files (whichever were asked for) whole, or neither.
fn write_outputs(
    o: &SolveOpts,
    outs: Vec<files::Output>,
    ms: &crate::radiosity::scene_mesh::MeshedScene,
    values: &[f64],
) -> Result<(), Fail> {
    let mut contents: Vec<Vec<u8>> = Vec::new();
    if o.vtk.is_some() {
        contents.push(output::vtk(&ms.elements, values, &format!("radcol: {}", ms.name)).into_bytes());
    }
    if o.ply.is_some() {
        contents.push(output::ply(&ms.elements, values).into_bytes());
    }
    let refs: Vec<&[u8]> = contents.iter().map(|c| c.as_slice()).collect();
    Ok(files::commit(outs, &refs)?)
}

/// A radiosity that is not finite (an emission or ρ close to 1 beyond f64's range) is an
/// error, not an answer.
fn check_finite(b: &[f64], res: f64) -> Result<(), Fail> {
    if let Some(i) = b.iter().position(|v| !v.is_finite()) {
        return Err(Fail(
            exit::CHECKS_FAILED,
            format!(
                "the radiosity of element {i} is {} (beyond f64's range): scale the emissions down (the solution is linear in E)",
                b[i]
            ),
        ));
    }
    if !res.is_finite() {
        return Err(Fail(
            exit::CHECKS_FAILED,
            format!("the residual ‖M b − E‖∞ is {res}: no reliable solution"),
        ));
    }
    Ok(())
}

fn run_inner(o: &SolveOpts) -> Result<String, Fail> {
    if o.degree > 1 {
        return Err(format!("--degree {}: radcol has degrees 0 and 1", o.degree).into());
    }
    let scene = super::scene::load(&o.scene, o.k, o.discontinuity)?;
    let ms = scene.mesh().map_err(|e| format!("{}: {e}", o.scene))?;
    let outs = prepare_outputs(o)?;
    if o.degree == 1 {
        return run_degree1(o, &ms, outs);
    }
    let mut text = String::new();
    let t = Instant::now();
    let p = plan(&ms, !o.no_visibility);
    let bar = (std::io::stderr().is_terminal() && ms.elements.len() >= 500).then(|| {
        let b = indicatif::ProgressBar::new(ms.elements.len() as u64);
        b.set_message("assembling rows");
        b
    });
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    let a = assemble_with_progress(&ms, &p, Some(&tick));
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let t_assemble = t.elapsed().as_secs_f64();
    let c: Vec<f64> = ms.rho.iter().map(|r| r / std::f64::consts::PI).collect();
    let t = Instant::now();
    let b = solve_lu(&a, &c, &ms.emission).map_err(|e| e.to_string())?;
    let t_solve = t.elapsed().as_secs_f64();
    let res = residual(&a, &c, &ms.emission, &b).map_err(|e| e.to_string())?;
    // independent check: the fixed-point iteration (‖K‖∞ ≤ max ρ < 1 for a physical scene)
    let check = solve_iterative(&a, &c, &ms.emission, 1e-14, 10_000)
        .map(|it| {
            let d =
                it.b.iter()
                    .zip(&b)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
            json!({"iterations": it.iterations, "norm": it.norm, "max_abs_difference": d})
        })
        .unwrap_or_else(|e| json!({"error": e.to_string()}));
    check_finite(&b, res)?;
    write_outputs(o, outs, &ms, &b)?;
    if o.json {
        let elems: Vec<_> = ms
            .elements
            .iter()
            .zip(&b)
            .map(|(e, v)| {
                json!({"surface": ms.surfaces[e.surface].name, "centroid": e.centroid,
                       "area": e.tri.area(), "radiosity": v})
            })
            .collect();
        let out = json!({
            "scene": ms.name, "elements": ms.elements.len(), "degree": 0,
            "plan": p, "solver": "lu", "residual_inf": res, "iteration_check": check,
            "seconds": {"plan_and_assemble": t_assemble, "solve": t_solve},
            "radiosity": elems,
        });
        let _ = writeln!(text, "{out}");
        return Ok(text);
    }
    let _ = writeln!(text, 
        "scene: {}   elements: {}   degree 0   visibility: {}",
        ms.name,
        ms.elements.len(),
        if o.no_visibility {
            "off (V = 1)"
        } else {
            "exact"
        }
    );
    let _ = writeln!(text, 
        "pairs evaluated: {} of {} ({} need visibility, {} hidden)",
        p.unoccluded + p.fully_visible + p.partial,
        p.pairs,
        p.needs_visibility,
        p.fully_hidden
    );
    let _ = writeln!(text, 
        "plan + assembly {t_assemble:.3} s, LU {t_solve:.3} s, residual ‖M b − E‖∞ = {res:.2e}, iteration check {check}"
    );
    let _ = writeln!(text, 
        "{:<8} {:>14} {:>14} {:>14}",
        "surface", "area", "mean b", "max b"
    );
    for (si, s) in ms.surfaces.iter().enumerate() {
        let (mut area, mut wsum, mut mx) = (0.0, 0.0, f64::NEG_INFINITY);
        for (e, v) in ms.elements.iter().zip(&b).filter(|(e, _)| e.surface == si) {
            area += e.tri.area();
            wsum += e.tri.area() * v;
            mx = mx.max(*v);
        }
        let _ = writeln!(text, 
            "{:<8} {:>14.6e} {:>14.6e} {:>14.6e}",
            s.name,
            area,
            wsum / area,
            mx
        );
    }
    for (what, path) in [("VTK", &o.vtk), ("PLY", &o.ply)] {
        if let Some(p) = path {
            let _ = writeln!(text, "wrote {what}: {}", p.display());
        }
    }
    Ok(text)
}

/// Degree 1: three nodes per triangle, linear on each; the visibility hook of
/// [`crate::paper::degree1_tables::hook`] against the scene's surfaces. Output per
/// element: the three nodal values and their mean (the element mean of the linear function,
/// the nodes being an equal-weight Gauss rule).
fn run_degree1(
    o: &SolveOpts,
    ms: &crate::radiosity::scene_mesh::MeshedScene,
    outs: Vec<files::Output>,
) -> Result<String, Fail> {
    use crate::geometry::{V3, dot, norm, sub};
    use crate::paper::degree1_tables;
    use crate::radiosity::{degree1, plan};
    let t = Instant::now();
    let p = plan::plan_degree(ms, !o.no_visibility, 1);
    let occ = if o.no_visibility {
        Vec::new()
    } else {
        plan::occluders(ms)
    };
    let visible = degree1_tables::hook(&ms.elements, &occ);
    // a node in the plane of another surface's element (coincident faces, like model 3's
    // wall) sees nothing of it: G = 0 there (the plan's "coplanar" class)
    let hook = |t: &V3<f64>, nt: &V3<f64>, j: usize| {
        let tri = &ms.elements[j].tri;
        let d = sub(t, &tri.v[0]);
        let size = norm(&d).max(norm(&sub(&tri.v[1], &tri.v[0])));
        if dot(&d, &tri.n).abs() <= 1e-12 * size {
            return Some(degree1::PairOverride::Hidden);
        }
        if p.needs_visibility > 0 {
            visible(t, nt, j)
        } else {
            None
        }
    };
    let a = degree1::assemble(&ms.elements, Some(&hook)).map_err(|e| e.to_string())?;
    let t_assemble = t.elapsed().as_secs_f64();
    let c: Vec<f64> = ms
        .rho
        .iter()
        .flat_map(|r| [r / std::f64::consts::PI; 3])
        .collect();
    let e: Vec<f64> = ms.emission.iter().flat_map(|x| [*x; 3]).collect();
    let t = Instant::now();
    let b = solve_lu(&a, &c, &e).map_err(|e| e.to_string())?;
    let t_solve = t.elapsed().as_secs_f64();
    let res = residual(&a, &c, &e, &b).map_err(|e| e.to_string())?;
    let mean: Vec<f64> = b.chunks(3).map(|v| (v[0] + v[1] + v[2]) / 3.0).collect();
    check_finite(&b, res)?;
    write_outputs(o, outs, ms, &mean)?;
    let mut text = String::new();
    if o.json {
        let elems: Vec<_> = ms
            .elements
            .iter()
            .enumerate()
            .map(|(i, el)| {
                json!({"surface": ms.surfaces[el.surface].name, "centroid": el.centroid,
                       "area": el.tri.area(), "radiosity": mean[i],
                       "nodes": degree1::nodes(&el.tri), "nodal": &b[3 * i..3 * i + 3]})
            })
            .collect();
        let _ = writeln!(text, 
            "{}",
            json!({"scene": ms.name, "elements": ms.elements.len(), "degree": 1, "plan": p,
                   "solver": "lu", "residual_inf": res,
                   "seconds": {"plan_and_assemble": t_assemble, "solve": t_solve},
                   "radiosity": elems})
        );
        return Ok(text);
    }
    let _ = writeln!(text, 
        "scene: {}   elements: {}   degree 1 ({} unknowns)   residual ‖M b − E‖∞ = {res:.2e}   assembly {t_assemble:.3} s, LU {t_solve:.3} s",
        ms.name,
        ms.elements.len(),
        b.len()
    );
    let _ = writeln!(text, "{:<8} {:>14} {:>14}", "surface", "mean b", "max nodal b");
    for (si, s) in ms.surfaces.iter().enumerate() {
        let (mut area, mut wsum, mut mx) = (0.0, 0.0, f64::NEG_INFINITY);
        for (i, el) in ms
            .elements
            .iter()
            .enumerate()
            .filter(|(_, el)| el.surface == si)
        {
            area += el.tri.area();
            wsum += el.tri.area() * mean[i];
            mx = b[3 * i..3 * i + 3].iter().fold(mx, |m, v| m.max(*v));
        }
        let _ = writeln!(text, "{:<8} {:>14.6e} {:>14.6e}", s.name, wsum / area, mx);
    }
    Ok(text)
}

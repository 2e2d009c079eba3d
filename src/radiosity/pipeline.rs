//! The scene pipeline in one call: scene → meshed scene ([`Scene::mesh`]) → plan
//! ([`super::plan::plan_degree`]) → collocation system ([`super::plan::assemble_system`], only
//! the pairs the plan keeps) → solution of M b = E (eq. (22): dense LU, cross-checked by the
//! contraction iteration of [`super::solve`](mod@super::solve), up to [`memory::LU_MAX`]
//! unknowns; restarted GMRES on the assembled matrix in place above, with its a-posteriori
//! bound, [`super::iterative`]). Before any work the memory the system needs is compared with
//! what the machine has ([`check_memory`], [`memory::check`]): a clear refusal, not a crash.
//!
//! ```no_run
//! use radcol::radiosity::{self, Options, scene::Scene};
//! let scene = Scene::from_json(&std::fs::read_to_string("room.json").unwrap()).unwrap();
//! let sol = radiosity::solve(&scene, &Options::default()).unwrap();
//! for s in &sol.surfaces {
//!     println!("{}: mean radiosity {}", s.name, s.mean);
//! }
//! ```
//!
//! The [`Solution`] carries what a report of the solve needs: the values per unknown, per
//! element and per surface, the plan (what was computed and what was left out), the residual,
//! the iteration check and the timings. Degree 0 has one unknown per element (its centroid);
//! degree 1 three per element (the nodes of [`super::degree1::NODES`]).

use super::iterative::solve_gmres;
use super::memory::{self, MemoryError, Need, Solver};
use super::plan::{self, Plan};
use super::scene::{Scene, SceneError};
use super::scene_mesh::MeshedScene;
use super::solve::{SolveError, residual, solve_iterative, solve_lu_in_place};
use std::fmt;
use std::time::Instant;

/// How a scene is solved.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// 0: piecewise constant (centroid collocation, the paper's); 1: piecewise linear.
    pub degree: u32,
    /// Exact visibility (true) or every surface treated as transparent (V = 1).
    pub visibility: bool,
    /// Run the contraction iteration beside LU as an independent check (LU solves only).
    pub iteration_check: bool,
    /// LU, GMRES, or by size ([`Solver::Auto`]: LU up to [`memory::LU_MAX`] unknowns).
    pub solver: Solver,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            degree: 0,
            visibility: true,
            iteration_check: true,
            solver: Solver::Auto,
        }
    }
}

/// Why a scene has no solution.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The scene is not valid, or cannot be meshed.
    Scene(SceneError),
    /// radcol has degrees 0 and 1.
    Degree(u32),
    /// A node–element pair has no integral (a node in the closed triangle of another
    /// surface's element: the surfaces intersect).
    Assembly(String),
    /// The system could not be solved.
    Solve(SolveError),
    /// The system would not fit in memory (found before any work).
    Memory(MemoryError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Scene(e) => write!(f, "{e}"),
            Error::Degree(d) => write!(f, "degree {d}: radcol has degrees 0 and 1"),
            Error::Assembly(e) => write!(f, "assembly: {e}"),
            Error::Solve(e) => write!(f, "solve: {e}"),
            Error::Memory(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<SceneError> for Error {
    fn from(e: SceneError) -> Self {
        Error::Scene(e)
    }
}

impl From<SolveError> for Error {
    fn from(e: SolveError) -> Self {
        Error::Solve(e)
    }
}

/// One surface's share of a solution.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SurfaceSummary {
    pub name: String,
    pub area: f64,
    /// Area-weighted mean radiosity over the surface's elements.
    pub mean: f64,
    /// Largest value at an unknown of the surface.
    pub max: f64,
}

/// The contraction iteration run beside LU.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct IterationCheck {
    pub iterations: usize,
    /// ‖(ρ/π) K‖∞ of the assembled system.
    pub norm: f64,
    /// max |b_LU − b_iteration|.
    pub max_abs_difference: f64,
}

/// Wall-clock seconds of the stages.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Timings {
    pub plan_and_assemble: f64,
    pub solve: f64,
}

/// A solved scene.
#[derive(Clone, Debug)]
pub struct Solution {
    pub degree: u32,
    /// The meshed scene the solution lives on.
    pub meshed: MeshedScene,
    pub plan: Plan,
    /// Radiosity at each unknown: one per element (degree 0), or three per element in the
    /// order of [`super::degree1::NODES`] (degree 1).
    pub values: Vec<f64>,
    /// Mean radiosity of each element (the value itself for degree 0; the mean of the three
    /// nodal values, an equal-weight Gauss rule, for degree 1).
    pub element_mean: Vec<f64>,
    pub surfaces: Vec<SurfaceSummary>,
    /// ‖M b − E‖∞.
    pub residual_inf: f64,
    /// The independent check by the contraction iteration, or why it did not run to the end.
    pub iteration_check: Option<Result<IterationCheck, String>>,
    /// The solver used ("lu" or "gmres").
    pub solver: &'static str,
    /// GMRES: products with A, and the a-posteriori bound on ‖b* − b‖∞ (when ‖K‖∞ < 1).
    pub gmres: Option<GmresInfo>,
    /// The memory the solve was estimated to need (checked before any work).
    pub memory: Need,
    pub seconds: Timings,
}

/// What GMRES did.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct GmresInfo {
    pub matvecs: usize,
    pub restarts: usize,
    pub norm: f64,
    pub error_bound: Option<f64>,
}

/// Refuse, before any meshing, a scene whose system would not fit in memory.
pub fn check_memory(scene: &Scene, options: &Options) -> Result<Need, Error> {
    let n = scene.element_count()?;
    let per = if options.degree == 0 { 1 } else { 3 };
    memory::check(
        n.saturating_mul(per),
        n,
        options.solver,
        memory::available_bytes(),
    )
    .map_err(Error::Memory)
}

/// Mesh, plan, assemble and solve a scene.
pub fn solve(scene: &Scene, options: &Options) -> Result<Solution, Error> {
    check_memory(scene, options)?;
    let ms = scene.mesh()?;
    solve_meshed(ms, options, &|| ())
}

/// [`solve`] for a scene already meshed; `row_done` is called after each assembled row of
/// elements (for a progress bar).
pub fn solve_meshed(
    ms: MeshedScene,
    options: &Options,
    row_done: &(dyn Fn() + Sync),
) -> Result<Solution, Error> {
    solve_meshed_progress(ms, options, row_done, &|_, _| ())
}

/// [`solve_meshed`] with a second progress hook, `solver_step(products, residual estimate)`
/// after each GMRES product with A.
pub fn solve_meshed_progress(
    ms: MeshedScene,
    options: &Options,
    row_done: &(dyn Fn() + Sync),
    solver_step: &(dyn Fn(usize, f64) + Sync),
) -> Result<Solution, Error> {
    if options.degree > 1 {
        return Err(Error::Degree(options.degree));
    }
    let per = if options.degree == 0 { 1 } else { 3 };
    let dim = per * ms.elements.len();
    let need = memory::check(
        dim,
        ms.elements.len(),
        options.solver,
        memory::available_bytes(),
    )
    .map_err(Error::Memory)?;
    let solver = options.solver.resolve(dim);
    let t = Instant::now();
    let plan = plan::plan_degree(&ms, options.visibility, options.degree);
    let mut a = plan::assemble_system(&ms, &plan, Some(row_done)).map_err(Error::Assembly)?;
    let t_assemble = t.elapsed().as_secs_f64();
    let c: Vec<f64> = ms
        .rho
        .iter()
        .flat_map(|r| std::iter::repeat_n(r / std::f64::consts::PI, per))
        .collect();
    let e: Vec<f64> = ms
        .emission
        .iter()
        .flat_map(|x| std::iter::repeat_n(*x, per))
        .collect();
    let t = Instant::now();
    let (b, gmres, residual_inf, iteration_check, t_solve) = if solver == Solver::Gmres {
        let g = solve_gmres(&a, &c, &e, 1e-13, 4000, Some(solver_step))?;
        let info = GmresInfo {
            matvecs: g.matvecs,
            restarts: g.restarts,
            norm: g.norm,
            error_bound: g.error_bound,
        };
        let t_solve = t.elapsed().as_secs_f64();
        let r = residual(&a, &c, &e, &g.b)?;
        (g.b, Some(info), r, None, t_solve)
    } else {
        // the LU factors overwrite A: the iteration check reads A first, the residual
        // assembles A's rows again afterwards
        let check = options
            .iteration_check
            .then(|| solve_iterative(&a, &c, &e, 1e-14, 10_000));
        let t = Instant::now();
        let b = solve_lu_in_place(&mut a, &c, &e)?;
        let t_solve = t.elapsed().as_secs_f64();
        drop(a);
        let r = plan::residual_reassembled(&ms, &plan, &c, &e, &b).map_err(Error::Assembly)?;
        let check = check.map(|it| {
            it.map(|it| IterationCheck {
                iterations: it.iterations,
                norm: it.norm,
                max_abs_difference: it
                    .b
                    .iter()
                    .zip(&b)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max),
            })
            .map_err(|e| e.to_string())
        });
        (b, None, r, check, t_solve)
    };
    let element_mean: Vec<f64> = b
        .chunks(per)
        .map(|v| v.iter().sum::<f64>() / per as f64)
        .collect();
    let surfaces = ms
        .surfaces
        .iter()
        .enumerate()
        .map(|(si, s)| {
            let (mut area, mut wsum, mut max) = (0.0, 0.0, f64::NEG_INFINITY);
            for (i, el) in ms.elements.iter().enumerate() {
                if el.surface != si {
                    continue;
                }
                let ar = el.tri.area();
                area += ar;
                wsum += ar * element_mean[i];
                max = b[per * i..per * i + per].iter().fold(max, |m, v| m.max(*v));
            }
            SurfaceSummary {
                name: s.name.clone(),
                area,
                mean: wsum / area,
                max,
            }
        })
        .collect();
    Ok(Solution {
        degree: options.degree,
        meshed: ms,
        plan,
        values: b,
        element_mean,
        surfaces,
        residual_inf,
        iteration_check,
        solver: solver.name(),
        gmres,
        memory: need,
        seconds: Timings {
            plan_and_assemble: t_assemble,
            solve: t_solve,
        },
    })
}

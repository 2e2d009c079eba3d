//! The scene pipeline in one call: scene → meshed scene ([`Scene::mesh`]) → plan
//! ([`super::plan::plan_degree`]) → collocation system ([`super::plan::assemble_system`], only
//! the pairs the plan keeps) → solution of M b = E (eq. (22): dense LU, cross-checked by the
//! contraction iteration of [`super::solve`](mod@super::solve)).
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

use super::plan::{self, Plan};
use super::scene::{Scene, SceneError};
use super::scene_mesh::MeshedScene;
use super::solve::{SolveError, residual, solve_iterative, solve_lu};
use std::fmt;
use std::time::Instant;

/// How a scene is solved.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// 0: piecewise constant (centroid collocation, the paper's); 1: piecewise linear.
    pub degree: u32,
    /// Exact visibility (true) or every surface treated as transparent (V = 1).
    pub visibility: bool,
    /// Run the contraction iteration beside LU as an independent check.
    pub iteration_check: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            degree: 0,
            visibility: true,
            iteration_check: true,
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
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Scene(e) => write!(f, "{e}"),
            Error::Degree(d) => write!(f, "degree {d}: radcol has degrees 0 and 1"),
            Error::Assembly(e) => write!(f, "assembly: {e}"),
            Error::Solve(e) => write!(f, "solve: {e}"),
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
    pub seconds: Timings,
}

/// Mesh, plan, assemble and solve a scene.
pub fn solve(scene: &Scene, options: &Options) -> Result<Solution, Error> {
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
    if options.degree > 1 {
        return Err(Error::Degree(options.degree));
    }
    let t = Instant::now();
    let plan = plan::plan_degree(&ms, options.visibility, options.degree);
    let a = plan::assemble_system(&ms, &plan, Some(row_done)).map_err(Error::Assembly)?;
    let t_assemble = t.elapsed().as_secs_f64();
    let per = if options.degree == 0 { 1 } else { 3 };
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
    let b = solve_lu(&a, &c, &e)?;
    let t_solve = t.elapsed().as_secs_f64();
    let residual_inf = residual(&a, &c, &e, &b)?;
    let iteration_check = options.iteration_check.then(|| {
        solve_iterative(&a, &c, &e, 1e-14, 10_000)
            .map(|it| IterationCheck {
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
        seconds: Timings {
            plan_and_assemble: t_assemble,
            solve: t_solve,
        },
    })
}

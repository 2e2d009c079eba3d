//! Beyond the paper: piecewise linear collocation ([`crate::radiosity::degree1`], three nodes inside each
//! triangle) on the test problems of Tables 3–6 (model 2 with u = z^β; model 3 with exact
//! visibility), errors at the 3n nodes in the paper's two metrics,
//! (1/N) Σ |u(t) − b_t| and max |u(t) − b_t| over the N = 3n nodes.
//!
//! The emission E = u − c K u at each node comes from [`super::testsol`] (V = 1 is exact
//! for it); the matrix from the analytic linear-weighted integrals; the system is solved by
//! LU ([`crate::radiosity::solve::solve_lu`]). On model 3 the wall's shadow is cut out of each S1–S4 pair
//! exactly ([`crate::radiosity::visibility`]): hidden pairs are 0, partial ones are integrated over the
//! visible triangles with the element's own basis.

use super::model3::mesh3;
use super::tables::TableError;
use super::testsol::TestSolution;
use crate::radiosity::degree1;
use crate::radiosity::solve;
use crate::radiosity::{Diagonals, Element};
use rayon::prelude::*;
use std::time::Instant;

/// One row of a degree-1 convergence table.
#[derive(Clone, Debug)]
pub struct Errors1 {
    /// Elements.
    pub n: usize,
    /// Unknowns (3n).
    pub unknowns: usize,
    pub e1: f64,
    pub einf: f64,
    pub residual: f64,
    pub t_assemble: f64,
    pub t_emission: f64,
    pub t_solve: f64,
}

/// Degree-1 collocation errors for `sol` on `elems` (hook: visibility, as in
/// [`degree1::assemble`]).
pub fn errors1(
    sol: &TestSolution,
    elems: &[Element],
    coef: f64,
    vis: Option<degree1::Visibility>,
) -> Result<Errors1, TableError> {
    if !coef.is_finite() {
        return Err(TableError::BadCoefficient(coef));
    }
    if elems.is_empty() {
        return Err(TableError::EmptyMesh);
    }
    let t0 = Instant::now();
    let a = degree1::assemble(elems, vis).map_err(|e| {
        TableError::Solve(solve::SolveError::NonFinite {
            what: match e {
                degree1::Degree1Error::Pair { .. } => "a degree-1 matrix entry",
                _ => "the degree-1 assembly",
            },
            index: 0,
        })
    })?;
    let t_assemble = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let ue: Result<Vec<(f64, f64)>, _> = elems
        .par_iter()
        .flat_map_iter(|e| degree1::nodes(&e.tri).map(|t| (e, t)))
        .map(|(e, t)| {
            let u = sol.u(e.rect, &t);
            Ok((u, u - coef * sol.ku(&t, &e.tri.n)?))
        })
        .collect();
    let (u, rhs): (Vec<f64>, Vec<f64>) = ue.map_err(TableError::Emission)?.into_iter().unzip();
    let t_emission = t0.elapsed().as_secs_f64();
    let c = vec![coef; u.len()];
    let t0 = Instant::now();
    let b = solve::solve_lu(&a, &c, &rhs)?;
    let t_solve = t0.elapsed().as_secs_f64();
    let residual = solve::residual(&a, &c, &rhs, &b)?;
    let diff: Vec<f64> = u.iter().zip(&b).map(|(x, y)| (x - y).abs()).collect();
    Ok(Errors1 {
        n: elems.len(),
        unknowns: u.len(),
        e1: diff.iter().sum::<f64>() / diff.len() as f64,
        einf: diff.iter().copied().fold(0.0, f64::max),
        residual,
        t_assemble,
        t_emission,
        t_solve,
    })
}

/// Model 2, u = z^β, uniform k×k meshing with the given diagonals.
pub fn model2_row(
    beta: f64,
    k: usize,
    diag: &[Diagonals; 2],
    coef: f64,
) -> Result<Errors1, TableError> {
    let elems = crate::radiosity::mesh(&super::models::model(2).expect("model 2"), k, diag);
    errors1(&super::testsol::model2(beta), &elems, coef, None)
}

/// Model 3 (uniform or discontinuity meshing), exact visibility behind the wall.
pub fn model3_row(
    k: usize,
    discontinuity: bool,
    diag: Diagonals,
    coef: f64,
) -> Result<Errors1, TableError> {
    let elems = mesh3(k, discontinuity, diag);
    let wall = super::tables56::wall();
    let h = degree1::visibility_hook(&elems, &wall);
    errors1(
        &super::testsol::model3(discontinuity),
        &elems,
        coef,
        Some(&h),
    )
}

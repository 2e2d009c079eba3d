//! The centroid-collocation errors of the paper's Tables 3–6 (docs/conventions.md §4–5): for a test solution
//! u ([`super::testsol`]) and a mesh, assemble A_ij ([`crate::radiosity::assemble_with`]), take the
//! emission E_i = E(t_i), solve (I − c A) b = E ([`crate::radiosity::solve::solve_lu`]) and measure at the
//! nodes
//!
//! ```text
//! e₁ = (1/n) Σ_i |u(t_i) − b_i|,     e∞ = max_i |u(t_i) − b_i|.
//! ```
//!
//! The coefficient c = ρ/π is one number for every node (the paper's Tables 3–4 need c = 1/2,
//! docs/conventions.md §5). Tables 3–4 are [`table34_row`] (model 2); model 3 (Tables 5–6) needs an occlusion
//! override for the S1–S4 entries, which [`errors`] accepts but this module does not provide.

use super::testsol::{TestSolError, TestSolution};
use crate::geometry::V3;
use crate::radiosity::solve::{self, SolveError};
use crate::radiosity::{Diagonals, Element, Method, Override};
use rayon::prelude::*;
use std::fmt;
use std::time::Instant;

/// Why a table row could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum TableError {
    Solve(SolveError),
    Emission(TestSolError),
    /// c is not finite.
    BadCoefficient(f64),
    /// The mesh has no elements (k = 0).
    EmptyMesh,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::Solve(e) => write!(f, "solve: {e}"),
            TableError::Emission(e) => write!(f, "emission: {e}"),
            TableError::BadCoefficient(c) => {
                write!(f, "the kernel coefficient ρ/π = {c} is not a finite number")
            }
            TableError::EmptyMesh => write!(f, "the mesh has no elements (k must be ≥ 1)"),
        }
    }
}

impl std::error::Error for TableError {}

impl From<SolveError> for TableError {
    fn from(e: SolveError) -> Self {
        TableError::Solve(e)
    }
}
impl From<TestSolError> for TableError {
    fn from(e: TestSolError) -> Self {
        TableError::Emission(e)
    }
}

/// One computed row.
#[derive(Clone, Debug)]
pub struct Errors {
    pub n: usize,
    /// (1/n) Σ |u(t_i) − b_i|.
    pub e1: f64,
    /// max |u(t_i) − b_i|.
    pub einf: f64,
    /// ‖c A‖∞ (the contraction number of the system).
    pub contraction: f64,
    /// ‖E − M b‖∞ of the LU solution.
    pub residual: f64,
    pub t_assemble: f64,
    pub t_emission: f64,
    pub t_solve: f64,
    /// The same two metrics over a dense sample of every element ([`DENSE`]² points per
    /// element, the centroids of its congruent subtriangles): mean and max of |u(q) − b_i|.
    pub e1_dense: f64,
    pub einf_dense: f64,
}

/// Subdivisions per element side of the dense error sample (16 points per element).
pub const DENSE: usize = 4;

/// Mean and max of |u(q) − b_i| over the centroids of the DENSE² congruent subtriangles of
/// every element (equal areas: the mean is the L¹ mean of the error over the surface part
/// covered, per element, and all elements count alike as in the paper's (1/n)‖·‖₁).
pub fn dense_errors(sol: &TestSolution, elems: &[Element], b: &[f64]) -> (f64, f64) {
    let m = DENSE as f64;
    let per: Vec<(f64, f64)> = elems
        .par_iter()
        .zip(b)
        .map(|(e, bi)| {
            let (mut sum, mut max, mut count) = (0.0, 0.0f64, 0.0);
            for j in 0..DENSE {
                for i in 0..DENSE - j {
                    // upright and (if any) inverted subtriangles of the barycentric grid
                    let mut pts = vec![[i as f64 + 1.0 / 3.0, j as f64 + 1.0 / 3.0]];
                    if i + j + 1 < DENSE {
                        pts.push([i as f64 + 2.0 / 3.0, j as f64 + 2.0 / 3.0]);
                    }
                    for [s, t] in pts {
                        let (l1, l2) = (s / m, t / m);
                        let q: V3<f64> = std::array::from_fn(|c| {
                            e.tri.v[0][c]
                                + l1 * (e.tri.v[1][c] - e.tri.v[0][c])
                                + l2 * (e.tri.v[2][c] - e.tri.v[0][c])
                        });
                        let d = (sol.u(e.rect, &q) - bi).abs();
                        sum += d;
                        max = max.max(d);
                        count += 1.0;
                    }
                }
            }
            (sum / count, max)
        })
        .collect();
    (
        per.iter().map(|p| p.0).sum::<f64>() / elems.len() as f64,
        per.iter().map(|p| p.1).fold(0.0, f64::max),
    )
}

/// u and E at the nodes (centroids) of `elems`, in parallel.
pub fn nodes(
    sol: &TestSolution,
    elems: &[Element],
    coef: f64,
) -> Result<(Vec<f64>, Vec<f64>), TestSolError> {
    let pairs: Result<Vec<(f64, f64)>, TestSolError> = elems
        .par_iter()
        .map(|e| {
            let u = sol.u(e.rect, &e.centroid);
            let ku = sol.ku(&e.centroid, &e.tri.n)?;
            Ok((u, u - coef * ku))
        })
        .collect();
    Ok(pairs?.into_iter().unzip())
}

/// The errors of centroid collocation for `sol` on `elems` with coefficient `coef` (and an
/// optional visibility override of the entries).
pub fn errors(
    sol: &TestSolution,
    elems: &[Element],
    coef: f64,
    vis: Option<Override<'_>>,
) -> Result<Errors, TableError> {
    if !coef.is_finite() {
        return Err(TableError::BadCoefficient(coef));
    }
    if elems.is_empty() {
        return Err(TableError::EmptyMesh);
    }
    let n = elems.len();
    let t0 = Instant::now();
    let a = crate::radiosity::assemble_with(elems, Method::Analytic, vis);
    let t_assemble = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let (u, e) = nodes(sol, elems, coef)?;
    let t_emission = t0.elapsed().as_secs_f64();
    let c = vec![coef; n];
    let t0 = Instant::now();
    let b = solve::solve_lu(&a, &c, &e)?;
    let t_solve = t0.elapsed().as_secs_f64();
    let residual = solve::residual(&a, &c, &e, &b)?;
    let diff: Vec<f64> = u.iter().zip(&b).map(|(x, y)| (x - y).abs()).collect();
    let (e1_dense, einf_dense) = dense_errors(sol, elems, &b);
    Ok(Errors {
        e1_dense,
        einf_dense,
        n,
        e1: diff.iter().sum::<f64>() / n as f64,
        einf: diff.iter().copied().fold(0.0, f64::max),
        contraction: solve::contraction_norm(&a, &c),
        residual,
        t_assemble,
        t_emission,
        t_solve,
    })
}

/// The meshing of the paper's n = 16 rows of Tables 3–4, found by exhaustive search over all
/// 2⁸ diagonal choices of the 2×2 grids: S1 Main except cell (0,1), S2 Main except cell (1,0)
/// (up to the mirror x ↦ 200 − x). It reproduces all eight printed digits of e₁ and e∞ of both
/// tables; no other choice comes within 0.8%. Its shared edge has 1 of 2 columns matched,
/// like [`super::models::PAPER_PATTERN`].
pub const PAPER_16: [Diagonals; 2] = [
    Diagonals::Cells { bits: 0b1011, k: 2 },
    Diagonals::Cells { bits: 0b1101, k: 2 },
];

/// Table 3 (β = 0.5) or 4 (β = 0.9): model 2, u = z^β on S2, uniform k×k meshing (n = 4k²).
pub fn table34_row(
    beta: f64,
    k: usize,
    diag: &[Diagonals; 2],
    coef: f64,
) -> Result<Errors, TableError> {
    let rects = super::models::model(2).expect("model 2");
    let elems = crate::radiosity::mesh(&rects, k, diag);
    errors(&super::testsol::model2(beta), &elems, coef, None)
}

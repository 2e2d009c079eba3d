//! The collocation system of the radiosity equation (docs/conventions.md §1, the paper's (22)):
//!
//! ```text
//! M b = E,   M = I − diag(c) A,   A_ij = ∫_{Δ_j} V G(t_i, q) dS_q,   c_i = ρ(t_i)/π
//! ```
//!
//! with A the row-major matrix of [`super::assemble`]. Two independent solvers:
//! - [`solve_lu`]: dense LU with partial pivoting (faer) on a copy; [`solve_lu_in_place`]
//!   the same on the matrix's own storage (no copy: what the pipeline runs);
//! - [`solve_iterative`]: the fixed-point (Jacobi / Neumann) iteration b ← E + K b, K = diag(c) A,
//!   which converges whenever ‖K‖∞ = max_i |c_i| Σ_j |A_ij| < 1, with the a-posteriori bound
//!   ‖b* − b_{k+1}‖∞ ≤ ‖K‖/(1 − ‖K‖) · ‖b_{k+1} − b_k‖∞ as its stopping test.
//!
//! Bad input (non-finite entries, wrong lengths, a singular M, ‖K‖ ≥ 1 for the iteration) is a
//! [`SolveError`], never a panic or a NaN.

use faer::Mat;
use rayon::prelude::*;
use std::fmt;

/// Why the system has no (computed) solution.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// An entry of A, c or E is NaN or infinite.
    NonFinite { what: &'static str, index: usize },
    /// The lengths do not fit: A must be n×n, c and E of length n.
    Dimension {
        matrix: usize,
        coefficients: usize,
        rhs: usize,
    },
    /// ‖K‖∞ ≥ 1: the fixed-point iteration is not a contraction.
    NotContractive { norm: f64 },
    /// M is singular to working precision (LU pivot `pivot` of size `size`).
    Singular { pivot: usize, size: f64 },
    /// The iteration did not reach the tolerance within the iteration budget.
    NoConvergence { iterations: usize, bound: f64 },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::NonFinite { what, index } => {
                write!(f, "{what}[{index}] is not a finite number")
            }
            SolveError::Dimension {
                matrix,
                coefficients,
                rhs,
            } => write!(
                f,
                "dimension mismatch: the matrix has {matrix} entries (needs n² for n = {coefficients} coefficients), the right-hand side has {rhs}"
            ),
            SolveError::NotContractive { norm } => write!(
                f,
                "not contractive: ‖diag(c) A‖∞ = {norm} ≥ 1, the fixed-point iteration need not converge (use the LU solver)"
            ),
            SolveError::Singular { pivot, size } => write!(
                f,
                "the system matrix I − diag(c) A is singular to working precision (LU pivot {pivot} is {size:e})"
            ),
            SolveError::NoConvergence { iterations, bound } => write!(
                f,
                "no convergence after {iterations} iterations (error bound {bound:e})"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

/// Check lengths and finiteness; returns n.
pub(crate) fn validate(a: &[f64], c: &[f64], e: &[f64]) -> Result<usize, SolveError> {
    let n = c.len();
    if a.len() != n * n || e.len() != n {
        return Err(SolveError::Dimension {
            matrix: a.len(),
            coefficients: n,
            rhs: e.len(),
        });
    }
    for (what, v) in [("A", a), ("c", c), ("E", e)] {
        if let Some(index) = v.iter().position(|x| !x.is_finite()) {
            return Err(SolveError::NonFinite { what, index });
        }
    }
    Ok(n)
}

/// ‖K‖∞ = max_i |c_i| Σ_j |A_ij| (A row-major n×n, n = c.len()).
pub fn contraction_norm(a: &[f64], c: &[f64]) -> f64 {
    let n = c.len();
    if n == 0 {
        return 0.0;
    }
    a.par_chunks(n)
        .zip(c.par_iter())
        .map(|(row, ci)| ci.abs() * row.iter().map(|x| x.abs()).sum::<f64>())
        .reduce(|| 0.0, f64::max)
}

/// r = E − M b = E − b + diag(c) A b, its ∞-norm.
pub fn residual(a: &[f64], c: &[f64], e: &[f64], b: &[f64]) -> Result<f64, SolveError> {
    let n = validate(a, c, e)?;
    if b.len() != n {
        return Err(SolveError::Dimension {
            matrix: a.len(),
            coefficients: n,
            rhs: b.len(),
        });
    }
    Ok(a.par_chunks(n)
        .enumerate()
        .map(|(i, row)| {
            let kb: f64 = row.iter().zip(b).map(|(x, y)| x * y).sum();
            (e[i] - b[i] + c[i] * kb).abs()
        })
        .reduce(|| 0.0, f64::max))
}

/// Solve M b = E by dense LU with partial pivoting, on a copy of A ([`solve_lu_in_place`]
/// on A's own storage needs no copy).
pub fn solve_lu(a: &[f64], c: &[f64], e: &[f64]) -> Result<Vec<f64>, SolveError> {
    validate(a, c, e)?;
    solve_lu_in_place(&mut a.to_vec(), c, e)
}

/// Solve M b = E by dense LU with partial pivoting on `a` itself: `a` (A, row-major) is
/// overwritten by M = I − diag(c) A and then by its LU factors; nothing of the size of A is
/// allocated. The row-major buffer is M's transpose seen column-major (faer's fast layout):
/// it factors P Mᵀ = L U (partial pivoting over M's columns) and solves M b = Uᵀ Lᵀ P b = E.
/// `a` is consumed: a residual or check against A must come before.
pub fn solve_lu_in_place(a: &mut [f64], c: &[f64], e: &[f64]) -> Result<Vec<f64>, SolveError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::lu::partial_pivoting::{factor, solve};
    let n = validate(a, c, e)?;
    if n == 0 {
        return Ok(Vec::new());
    }
    // M in place, and its ∞-norm (max row sum)
    let scale = a
        .par_chunks_mut(n)
        .zip(c.par_iter())
        .enumerate()
        .map(|(i, (row, ci))| {
            for x in row.iter_mut() {
                *x *= -ci;
            }
            row[i] += 1.0;
            row.iter().map(|x| x.abs()).sum::<f64>()
        })
        .reduce(|| 0.0, f64::max);
    let par = faer::get_global_parallelism();
    let mt = faer::MatMut::from_column_major_slice_mut(a, n, n);
    let mut perm = vec![0usize; n];
    let mut perm_inv = vec![0usize; n];
    let mut buf = MemBuffer::new(factor::lu_in_place_scratch::<usize, f64>(
        n,
        n,
        par,
        Default::default(),
    ));
    let (_, p) = factor::lu_in_place(
        mt,
        &mut perm,
        &mut perm_inv,
        par,
        MemStack::new(&mut buf),
        Default::default(),
    );
    let lu = faer::MatRef::from_column_major_slice(a, n, n);
    for k in 0..n {
        let piv = lu[(k, k)];
        if !crate::geometry::positive(&(piv.abs() - n as f64 * f64::EPSILON * scale)) {
            return Err(SolveError::Singular {
                pivot: k,
                size: piv.abs(),
            });
        }
    }
    let mut rhs = Mat::<f64>::from_fn(n, 1, |i, _| e[i]);
    let mut buf = MemBuffer::new(solve::solve_transpose_in_place_scratch::<usize, f64>(
        n, 1, par,
    ));
    solve::solve_transpose_in_place(lu, lu, p, rhs.as_mut(), par, MemStack::new(&mut buf));
    let b: Vec<f64> = (0..n).map(|i| rhs[(i, 0)]).collect();
    if let Some(index) = b.iter().position(|x| !x.is_finite()) {
        return Err(SolveError::Singular {
            pivot: index,
            size: f64::NAN,
        });
    }
    Ok(b)
}

/// The result of [`solve_iterative`].
#[derive(Clone, Debug)]
pub struct Iterated {
    pub b: Vec<f64>,
    pub iterations: usize,
    /// ‖K‖∞.
    pub norm: f64,
    /// The a-posteriori bound on ‖b* − b‖∞ at the last step (rounding aside).
    pub bound: f64,
}

/// Solve M b = E by b_{k+1} = E + K b_k from b_0 = E, stopping when the bound
/// ‖K‖/(1−‖K‖)·‖b_{k+1} − b_k‖∞ is at most `tol`·max(‖b_{k+1}‖∞, min positive).
/// `max_iter` caps the work ([`SolveError::NoConvergence`] beyond it).
pub fn solve_iterative(
    a: &[f64],
    c: &[f64],
    e: &[f64],
    tol: f64,
    max_iter: usize,
) -> Result<Iterated, SolveError> {
    let n = validate(a, c, e)?;
    if !tol.is_finite() || tol < 0.0 {
        return Err(SolveError::NonFinite {
            what: "tol",
            index: 0,
        });
    }
    let norm = contraction_norm(a, c);
    if norm >= 1.0 {
        return Err(SolveError::NotContractive { norm });
    }
    let factor = norm / (1.0 - norm);
    let mut b = e.to_vec();
    let mut next = vec![0.0; n];
    let mut bound = f64::INFINITY;
    for it in 1..=max_iter {
        if n > 0 {
            next.par_iter_mut()
                .zip(a.par_chunks(n))
                .enumerate()
                .for_each(|(i, (x, row))| {
                    let kb: f64 = row.iter().zip(&b).map(|(p, q)| p * q).sum();
                    *x = e[i] + c[i] * kb;
                });
        }
        let step = next
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        let size = next.iter().map(|x| x.abs()).fold(0.0, f64::max);
        std::mem::swap(&mut b, &mut next);
        bound = factor * step;
        if bound <= tol * size.max(f64::MIN_POSITIVE) {
            return Ok(Iterated {
                b,
                iterations: it,
                norm,
                bound,
            });
        }
    }
    Err(SolveError::NoConvergence {
        iterations: max_iter,
        bound,
    })
}

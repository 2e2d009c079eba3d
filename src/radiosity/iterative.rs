//! Restarted GMRES for the collocation system M b = E, M = I − diag(c) A (the paper's (22)),
//! on the assembled A in place: each product M x = x − c ⊙ (A x) reads A once (row-parallel),
//! nothing of the size of A is allocated. The default solver of large systems
//! ([`super::memory::Solver`]).
//!
//! Stopping test: the true residual r = E − M b, recomputed at every restart and at the end,
//! with ‖r‖∞ ≤ tol · max(‖E‖∞, min positive). When ‖K‖∞ = ‖diag(c) A‖∞ < 1 (a physical scene,
//! ρ < 1), M⁻¹ = Σ K^k gives the a-posteriori bound ‖b* − b‖∞ ≤ ‖r‖∞ / (1 − ‖K‖∞), reported
//! with the solution; without a contraction the residual is all there is (and is reported).
//!
//! GMRES(m): Arnoldi with modified Gram–Schmidt (one re-orthogonalisation pass), Givens
//! rotations on the Hessenberg matrix, restart after m = [`RESTART`] products.

use super::solve::{SolveError, contraction_norm};
use rayon::prelude::*;

/// Krylov dimension before a restart.
pub const RESTART: usize = 40;

/// The result of [`solve_gmres`].
#[derive(Clone, Debug)]
pub struct Gmres {
    pub b: Vec<f64>,
    /// Products M x computed (one read of A each).
    pub matvecs: usize,
    pub restarts: usize,
    /// ‖E − M b‖∞ of the returned b (recomputed, not the Arnoldi estimate).
    pub residual_inf: f64,
    /// ‖diag(c) A‖∞.
    pub norm: f64,
    /// ‖r‖∞/(1 − ‖K‖∞) when ‖K‖∞ < 1: a bound on ‖b* − b‖∞ (rounding in r aside).
    pub error_bound: Option<f64>,
}

/// y = M x = x − c ⊙ (A x), A row-major n×n.
fn apply(a: &[f64], c: &[f64], x: &[f64], y: &mut [f64]) {
    let n = x.len();
    y.par_iter_mut()
        .zip(a.par_chunks(n))
        .enumerate()
        .for_each(|(i, (yi, row))| {
            let ax: f64 = row.iter().zip(x).map(|(p, q)| p * q).sum();
            *yi = x[i] - c[i] * ax;
        });
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn inf_norm(a: &[f64]) -> f64 {
    a.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

/// Solve M b = E by restarted GMRES from b₀ = E to ‖E − M b‖∞ ≤ tol·‖E‖∞, at most
/// `max_matvecs` products; `progress(matvecs, Arnoldi estimate of ‖r‖₂)` after each product.
pub fn solve_gmres(
    a: &[f64],
    c: &[f64],
    e: &[f64],
    tol: f64,
    max_matvecs: usize,
    progress: Option<&dyn Fn(usize, f64)>,
) -> Result<Gmres, SolveError> {
    let n = super::solve::validate(a, c, e)?;
    if !tol.is_finite() || tol <= 0.0 {
        return Err(SolveError::NonFinite {
            what: "tol",
            index: 0,
        });
    }
    let norm = contraction_norm(a, c);
    let bound = |r: f64| (norm < 1.0).then(|| r / (1.0 - norm));
    let target = tol * inf_norm(e).max(f64::MIN_POSITIVE);
    let mut b = e.to_vec();
    let mut r = vec![0.0; n];
    let mut w = vec![0.0; n];
    let mut matvecs = 0;
    let mut restarts = 0;
    let m = RESTART.min(n.max(1));
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(m + 1);
    loop {
        // true residual r = E − M b
        apply(a, c, &b, &mut w);
        matvecs += 1;
        for i in 0..n {
            r[i] = e[i] - w[i];
        }
        let rinf = inf_norm(&r);
        if rinf <= target || n == 0 {
            return Ok(Gmres {
                b,
                matvecs,
                restarts,
                residual_inf: rinf,
                norm,
                error_bound: bound(rinf),
            });
        }
        if matvecs >= max_matvecs {
            return Err(SolveError::NoConvergence {
                iterations: matvecs,
                bound: bound(rinf).unwrap_or(rinf),
            });
        }
        let beta = dot(&r, &r).sqrt();
        basis.clear();
        basis.push(r.iter().map(|x| x / beta).collect());
        // Hessenberg columns, rotated as they come
        let mut h: Vec<Vec<f64>> = Vec::with_capacity(m);
        let mut cs: Vec<(f64, f64)> = Vec::with_capacity(m);
        let mut g = vec![0.0; m + 1];
        g[0] = beta;
        let mut k = 0;
        while k < m && matvecs < max_matvecs {
            apply(a, c, &basis[k], &mut w);
            matvecs += 1;
            let mut col = vec![0.0; k + 2];
            for _pass in 0..2 {
                for (j, v) in basis.iter().enumerate() {
                    let hj = dot(&w, v);
                    col[j] += hj;
                    for (wi, vi) in w.iter_mut().zip(v) {
                        *wi -= hj * vi;
                    }
                }
            }
            let hn = dot(&w, &w).sqrt();
            col[k + 1] = hn;
            for (j, &(cj, sj)) in cs.iter().enumerate() {
                let (x, y) = (col[j], col[j + 1]);
                col[j] = cj * x + sj * y;
                col[j + 1] = -sj * x + cj * y;
            }
            let (x, y) = (col[k], col[k + 1]);
            let d = x.hypot(y);
            let (ck, sk) = if d == 0.0 { (1.0, 0.0) } else { (x / d, y / d) };
            col[k] = d;
            col[k + 1] = 0.0;
            g[k + 1] = -sk * g[k];
            g[k] *= ck;
            cs.push((ck, sk));
            h.push(col);
            k += 1;
            if let Some(f) = progress {
                f(matvecs, g[k].abs());
            }
            // the 2-norm estimate bounds the ∞-norm: stop the cycle when it meets the target
            if g[k].abs() <= target * 0.5 || hn == 0.0 {
                break;
            }
            basis.push(w.iter().map(|x| x / hn).collect());
        }
        // back substitution H y = g, b += V y
        let mut y = vec![0.0; k];
        for i in (0..k).rev() {
            let mut s = g[i];
            for (j, yj) in y.iter().enumerate().skip(i + 1) {
                s -= h[j][i] * yj;
            }
            y[i] = s / h[i][i];
        }
        for (j, yj) in y.iter().enumerate() {
            for (bi, vi) in b.iter_mut().zip(&basis[j]) {
                *bi += yj * vi;
            }
        }
        if b.iter().any(|x| !x.is_finite()) {
            return Err(SolveError::Singular {
                pivot: 0,
                size: f64::NAN,
            });
        }
        restarts += 1;
    }
}

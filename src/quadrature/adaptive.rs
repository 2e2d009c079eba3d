//! Globally adaptive Gauss–Legendre quadrature on an interval, generic over [`Real`].
//!
//! Each panel is estimated by the n-point rule on its two halves; its error by the difference
//! from the rule on the whole panel. The panel with the largest error is split until the sum
//! of the error estimates is below `tol·|I|` (or a panel budget runs out, which is reported).
//! Breakpoints given by the caller (near-singular points) start as panel ends.

use super::gauss::gl_interval;
use crate::precision::Real;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Result of an adaptive integration.
#[derive(Clone, Debug)]
pub struct Estimate<R> {
    pub value: R,
    /// Sum of the panels' error estimates.
    pub error: R,
    pub evaluations: usize,
    /// False when the panel budget ran out before the tolerance was met.
    pub converged: bool,
}

struct Panel<R> {
    lo: R,
    hi: R,
    value: R,
    err: R,
    key: f64,
}

impl<R> PartialEq for Panel<R> {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key
    }
}
impl<R> Eq for Panel<R> {}
impl<R> PartialOrd for Panel<R> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<R> Ord for Panel<R> {
    fn cmp(&self, o: &Self) -> Ordering {
        self.key.total_cmp(&o.key)
    }
}

fn panel<R: Real, F: FnMut(&R) -> R>(
    lo: R,
    hi: R,
    n: usize,
    f: &mut F,
    evals: &mut usize,
) -> Panel<R> {
    let mid = (lo.clone() + &hi).ldexp(-1);
    let whole = gl_interval(&lo, &hi, n, &mut *f);
    let left = gl_interval(&lo, &mid, n, &mut *f);
    let right = gl_interval(&mid, &hi, n, &mut *f);
    *evals += 3 * n;
    let value = left + right;
    let err = (value.clone() - whole).abs();
    let key = err.to_f64();
    Panel {
        lo,
        hi,
        value,
        err,
        key,
    }
}

/// ∫ f over [points\[0\], points\[last\]] with the given interior breakpoints (sorted, duplicates
/// and out-of-range points ignored), to relative tolerance `tol`.
pub fn integrate<R: Real, F: FnMut(&R) -> R>(
    mut f: F,
    points: &[R],
    n: usize,
    tol: &R,
    max_panels: usize,
) -> Estimate<R> {
    let mut pts: Vec<R> = points.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap_or(Ordering::Equal));
    pts.dedup_by(|a, b| a == b);
    let mut evals = 0;
    let mut heap = BinaryHeap::new();
    for w in pts.windows(2) {
        if w[1] > w[0] {
            heap.push(panel(w[0].clone(), w[1].clone(), n, &mut f, &mut evals));
        }
    }
    let sum = |heap: &BinaryHeap<Panel<R>>| {
        heap.iter().fold((R::zero(), R::zero()), |(v, e), p| {
            (v + &p.value, e + &p.err)
        })
    };
    // running sums, refreshed exactly whenever they claim convergence
    let (mut total, mut err) = sum(&heap);
    loop {
        let done = err <= tol.clone() * total.abs() || heap.len() >= max_panels;
        if done {
            (total, err) = sum(&heap);
            let converged = err <= tol.clone() * total.abs();
            if converged || heap.len() >= max_panels {
                return Estimate {
                    value: total,
                    error: err,
                    evaluations: evals,
                    converged,
                };
            }
        }
        let worst = heap.pop().expect("at least one panel");
        let mid = (worst.lo.clone() + &worst.hi).ldexp(-1);
        if !(mid > worst.lo && mid < worst.hi) || worst.key == 0.0 {
            // cannot split further at this precision: accept the panel as it is
            err -= &worst.err;
            heap.push(Panel {
                key: 0.0,
                err: R::zero(),
                ..worst
            });
            if heap.iter().all(|p| p.key == 0.0) {
                let (value, error) = sum(&heap);
                let converged = error <= tol.clone() * value.abs();
                return Estimate {
                    value,
                    error,
                    evaluations: evals,
                    converged,
                };
            }
            continue;
        }
        total -= &worst.value;
        err -= &worst.err;
        let l = panel(worst.lo, mid.clone(), n, &mut f, &mut evals);
        let r = panel(mid, worst.hi, n, &mut f, &mut evals);
        total += l.value.clone() + &r.value;
        err += l.err.clone() + &r.err;
        heap.push(l);
        heap.push(r);
    }
}

/// A Gauss order suited to the working precision (more nodes per panel at more bits).
pub fn order_for_precision<R: Real>() -> usize {
    (R::precision_bits() as usize / 5).clamp(10, 120)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_a_near_singular_peak() {
        // ∫_{-1}^{1} ε/(x² + ε²) dx = 2 atan(1/ε), exactly known
        let eps = 1e-9;
        let tol = 1e-14;
        let r = integrate(
            |x: &f64| eps / (x * x + eps * eps),
            &[-1.0, 0.0, 1.0],
            10,
            &tol,
            4000,
        );
        let want = 2.0 * (1.0 / eps).atan();
        assert!(r.converged);
        assert!(
            (r.value - want).abs() < 1e-13 * want,
            "{} vs {}",
            r.value,
            want
        );
    }
}

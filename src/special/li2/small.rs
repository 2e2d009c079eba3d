//! Im Li₂(w) for small |w| by the defining power series, Im Σ_{k≥1} w^k/k² (|w| ≤ 1/8):
//! the powers w^k by complex multiplication, each term's imaginary part over k².
//!
//! What H_{0,0,2} needs per edge end (Im Li₂(q e^{iψ}), q < 1, often tiny beside Δ: q ≈ z²/4h²
//! for z ≪ |h|) without the general route's −ln(1 − w) (a ln1p and an atan2) and region
//! dispatch. Error: w^k by k − 1 complex products carries ≲ 2.3(k − 1)·u of |w|^k (u the unit
//! roundoff), so the sum's absolute error is ≲ 2·u·|w| with the truncation (the series stops
//! once |w|^k/k² is below u/4 of |w|: 17 terms at |w| = 1/8, 9 at 10⁻²), against
//! |Li₂(w)| ≥ 0.96·|w| on |w| ≤ 1/8: normwise a few ulps, as the general route (see mod.rs).
//! Checked against 256-bit MPFR in tests/li2.rs.

use crate::precision::Real;

/// Largest |w| [`im_small`] serves.
pub const SMALL_MAX: f64 = 0.125;

/// Im Li₂(w) for |w| ≤ [`SMALL_MAX`] (w = wr + i·wi), at the working precision.
pub fn im_small<R: Real>(wr: &R, wi: &R) -> R {
    // |w| by hypot: |w|² underflows for |w| below ~1e-154
    let r = wr.hypot(wi);
    if r.is_zero() {
        return R::zero();
    }
    let stop = R::epsilon().ldexp(-3) * &r;
    let (mut pr, mut pi) = (wr.clone(), wi.clone());
    let mut mag = r.clone();
    let mut sum = wi.clone();
    for k in 2..10_000i64 {
        let nr = pr.clone() * wr - pi.clone() * wi;
        pi = pr * wi + pi * wr;
        pr = nr;
        let k2 = R::from_i64(k * k);
        sum += pi.clone() / &k2;
        mag *= &r;
        if mag.clone() / k2 <= stop {
            break;
        }
    }
    sum
}

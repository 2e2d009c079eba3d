//! The complex dilogarithm Li₂(z) = −∫_0^z ln(1−t)/t dt and the Clausen function
//! Cl₂(θ) = Im Li₂(e^{iθ}), generic over [`Real`]: f64, and `rug::Float` at the thread's
//! precision ([`crate::precision::Precision::set`]).
//!
//! # Branch convention
//!
//! Principal branch, cut [1, ∞). On the cut, Li₂(x) for x > 1 is the limit **from below**,
//!
//! ```text
//! Li₂(x) = lim_{ε→0+} Li₂(x − iε) = π²/6 − ln x ln(x−1) − Li₂(1−x) − iπ ln x,
//! ```
//!
//! i.e. Im Li₂(x) = −π ln x (Li₂(x + i0) has Im = +π ln x). This is the value the integral
//! gives with the principal ln(1−t) along the real axis (ln(1−t) = ln(t−1) + iπ for t > 1),
//! and the convention of both mpmath (`polylog(2, 2)` = 2.4674… − 2.1776…i) and the polylog
//! crate (`Complex::new(2.0, 0.0).li2()`, and also for Im z = −0.0). Here too a zero
//! imaginary part of either sign counts as on the cut: z = x ± 0i, x > 1, gives −π ln x.
//! For Im z ≠ 0, however small, the value is the one of that half-plane.
//!
//! # Regions (one file each)
//!
//! With w = 1 − z:
//!
//! | region                                        | file            | method                                   |
//! |-----------------------------------------------|-----------------|------------------------------------------|
//! | Im z = 0                                      | `real.rs`       | real transforms + real series            |
//! | A: 0.3 ≤ \|w\| ≤ 3 and \|arg w\| ≤ 110°         | `series.rs`     | Bernoulli series in u = −ln(1−z)         |
//! | B: \|w\| ≤ 1.2, not A (around z = 1, and right of it) | `reflection.rs` | π²/6 − ln z ln(1−z) − Li₂(1−z)   |
//! | C: the rest (\|w\| > 3, or \|w\| > 1.2 right of 1) | `inversion.rs`  | −π²/6 − ½ln²(−z) − Li₂(1/z)             |
//! | Cl₂(θ)                                        | `clausen.rs`    | two real Bernoulli series (θ ~ 0, θ ~ π) |
//! | (test route) \|z\| < 1                          | `power.rs`      | Σ z^k/k²                                 |
//! | Im Li₂(z), \|z\| ≤ 1/8 (H_{0,0,2} in f64)       | `small.rs`      | Im Σ z^k/k²                              |
//!
//! Every region ends in the Bernoulli series S(u) = Li₂(1 − e^{−u}), which converges for
//! |u| < 2π: u = −ln(1−z) (A), −ln z (B, the series of Li₂(1−z)), −ln(1−1/z) (C, of Li₂(1/z)).
//! Region A is wide on purpose: the series alone adds no terms to cancel, and measured in f64
//! it is the most accurate route wherever |u| ≲ 2.3, while the reflection and inversion
//! formulas lose up to ~2 ulp to the cancellation of π²/6 and ½ln²(−z) against the result
//! (e.g. 4.5 ulp at z = 1.22 − 1.07i by inversion, 0.9 by the series). On A, |u| ≤ 2.25
//! (reached at the corners |w| = 0.3 and |w| = 3 of the 110° sector), so a term is ≤ 0.13 of
//! the one before; B and C keep |u| ≤ 0.9. The three regions meet where |w| = 1.2 and
//! arg w = ±110°, i.e. z = 1 + 1.2e^{∓i70°}; the classical split (|z| ≤ 1 ∧ Re z ≤ ½ / |1−z| ≤ 1 /
//! the rest, meeting at e^{±iπ/3}) is the special case of a 60° sector.
//!
//! The Landen map z ↦ z/(z−1) is built into the series (it is odd in u but for −u²/4, and
//! u ↦ −u under Landen), so it has no file. Coefficients (Bernoulli numbers from tangent
//! numbers) and the term counts, which follow the precision and |u|, are in `coeffs.rs`.
//!
//! # Precision
//!
//! In multiple precision the evaluation runs [`coeffs::GUARD_BITS`] = 32 bits above the
//! thread's precision on copies of the inputs rounded to that precision, and the result is
//! rounded back: the result is then accurate to about an ulp at the thread's precision
//! (measured against mpmath: 5e−20 relative at 64 bits, 3e−39 at 128). f64 runs directly;
//! measured against 256-bit values (`tests/li2.rs`), normwise |error|/ulp(|Li₂|): ≤ 2.8 ulp on
//! the test grid (|z| ≤ 1e3, unit circle, real axis near 1, region borders), ≤ 3.6 ulp over
//! 10⁶ random points (worst in B, near the real axis at z ≈ 0.74, where π²/6 cancels against
//! Li₂ ≈ 0.9); Cl₂ ≤ 3.1 ulp. A component much smaller than |Li₂| (Re Li₂ crosses zero along
//! curves) is only accurate relative to |Li₂|. Non-finite inputs give NaN.

pub mod clausen;
pub mod coeffs;
pub mod inversion;
pub mod power;
pub mod real;
pub mod reflection;
pub mod series;
pub mod small;

use crate::precision::{Complex, Real, with_guard_bits};

/// Li₂(z), principal branch, z = x ± 0i with x > 1 taken from below (see the module docs).
pub fn li2<R: Real>(z: &Complex<R>) -> Complex<R> {
    with_guard_bits::<R, _, _>(coeffs::GUARD_BITS, z, li2_core)
}

/// Li₂(x) for real x as (Re, Im): Im = −π ln x for x > 1 (from below), 0 otherwise.
pub fn li2_real<R: Real>(x: &R) -> Complex<R> {
    with_guard_bits::<R, _, _>(coeffs::GUARD_BITS, x, |x| {
        if !x.is_finite() {
            return nan();
        }
        let (re, im) = coeffs::with_tables(|t| real::li2(x, t));
        Complex::new(re, im)
    })
}

/// Cl₂(θ) = Im Li₂(e^{iθ}) = Σ sin(kθ)/k².
pub fn cl2<R: Real>(theta: &R) -> R {
    with_guard_bits::<R, _, _>(coeffs::GUARD_BITS, theta, |th| {
        coeffs::with_tables(|t| clausen::cl2(th, t))
    })
}

/// Region A: 0.3 ≤ |1−z| ≤ 3 and |arg(1−z)| ≤ 110° (cos² 110° = 0.117).
const A_MIN_SQ: f64 = 0.09;
const A_MAX_SQ: f64 = 9.0;
const A_COS_SQ: f64 = 0.116_977_778_440_511_1;
/// Region B: |1−z| ≤ 1.2 (outside A).
const B_MAX_SQ: f64 = 1.44;

fn nan<R: Real>() -> Complex<R> {
    let n = R::zero() / R::zero();
    Complex::new(n.clone(), n)
}

/// Li₂(z) at the current precision, no guard bits: the region dispatch.
fn li2_core<R: Real>(z: &Complex<R>) -> Complex<R> {
    if !z.is_finite() {
        return nan();
    }
    coeffs::with_tables(|t| {
        if z.im.is_zero() {
            let (re, im) = real::li2(&z.re, t);
            return Complex::new(re, im);
        }
        // w = 1 − z (rounded when Re z < 1/2, which only moves the region borders)
        let wr = R::one() - &z.re;
        let nw = wr.sqr() + z.im.sqr();
        if nw >= R::from_f64(A_MIN_SQ)
            && nw <= R::from_f64(A_MAX_SQ)
            && (wr >= R::zero() || wr.sqr() <= nw.clone() * R::from_f64(A_COS_SQ))
        {
            series::li2(z, t)
        } else if nw <= R::from_f64(B_MAX_SQ) {
            reflection::li2(z, t)
        } else {
            inversion::li2(z, t)
        }
    })
}

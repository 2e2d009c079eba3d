//! The Clausen function Cl₂(θ) = Im Li₂(e^{iθ}) = Σ_{k≥1} sin(kθ)/k² = −∫_0^θ ln|2 sin(t/2)| dt,
//! by two real series, so that it keeps full relative accuracy where it vanishes (θ → 0, π).
//!
//! θ is first reduced to [−π, π] as θ − k·2π = hi + lo with 2π carried to twice the working
//! precision (two_pi + two_pi_lo) and the two parts kept apart: exact up to the last rounding
//! for |θ| ≤ 3π; for larger |θ| the absolute error grows like ulp(θ), as for any reduction
//! without Payne–Hanek. Cl₂ is odd, so a = |θ − k·2π| ∈ [0, π] is what remains:
//!
//! - 0 < a ≤ 2π/3, from ln(sin x/x) = −Σ 2^{2k−1}|B_{2k}| x^{2k}/(k (2k)!) (Abramowitz & Stegun
//!   4.3.71) integrated term by term (A&S 27.8.2; Lewin 1981, §4.2):
//!   Cl₂(a) = a − a ln a + Σ_{k≥1} |B_{2k}| a^{2k+1}/(2k (2k+1)!)   (converges for a < 2π;
//!   ratio (a/2π)² ≤ 1/9)
//! - 2π/3 < a ≤ π, with φ = π − a (π carried as pi + pi_lo, so φ is accurate when a is the
//!   float nearest π), from the duplication Cl₂(π−φ) = Cl₂(φ) − ½Cl₂(2φ):
//!   Cl₂(π − φ) = φ ln 2 − Σ_{k≥1} (4^k − 1)|B_{2k}| φ^{2k+1}/(2k (2k+1)!)   (converges for
//!   φ < π; ratio (φ/π)² ≤ 1/9)
//!
//! At most 14 terms in f64 and 77 at 256 bits; the coefficients are coeffs.rs's d_k and e_k.

use super::coeffs::Tables;
use crate::precision::Real;
use std::f64::consts::PI;

/// Cl₂(θ) for finite θ (NaN for non-finite θ).
pub fn cl2<R: Real>(theta: &R, t: &Tables<R>) -> R {
    if !theta.is_finite() {
        return R::zero() / R::zero();
    }
    // θ − k·2π as hi + lo (lo collects −k·two_pi_lo), so that φ = π − |θ − k·2π| below is
    // formed from exact differences also when θ is near an odd multiple of π
    let mut hi = theta.clone();
    let mut lo = R::zero();
    // |θ| ≤ π needs none: k = 0 below π, and at θ = ±π the loop below only alternates
    // between ±π (k = ±1 in turn) and ends, after an even count, where it began
    let reduce = hi.abs() > t.pi;
    for _ in 0..if reduce { 64 } else { 0 } {
        let k = ((hi.to_f64() + lo.to_f64()) / (2.0 * PI)).round();
        if k == 0.0 || !k.is_finite() {
            break;
        }
        let kr = R::from_f64(k);
        hi -= kr.clone() * &t.two_pi;
        lo -= kr * &t.two_pi_lo;
    }
    let negative = hi.clone() + &lo < R::zero();
    let (hi, lo) = if negative { (-hi, -lo) } else { (hi, lo) };
    let a = hi.clone() + &lo;
    if a.is_zero() {
        return R::zero();
    }
    let v = if a <= t.two_pi_3 {
        let tt = a.sqr();
        let n = t.n_cl2(tt.to_f64() / (4.0 * PI * PI));
        let mut q = t.d[n - 1].clone();
        for dk in t.d[..n - 1].iter().rev() {
            q = q * &tt + dk;
        }
        a.clone() * (R::one() - a.ln() + tt * &q)
    } else {
        // π − a = (pi − hi) + (pi_lo − lo), the first difference exact (Sterbenz)
        let phi = (t.pi.clone() - &hi) + (t.pi_lo.clone() - &lo);
        let tt = phi.sqr();
        let n = t.n_cl2(tt.to_f64() / (PI * PI));
        let mut q = t.e[n - 1].clone();
        for ek in t.e[..n - 1].iter().rev() {
            q = q * &tt + ek;
        }
        phi * (t.ln2.clone() - tt * &q)
    };
    if negative { -v } else { v }
}

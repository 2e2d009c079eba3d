//! Region C, outside regions A and B: |1 − z| > 3, and 1.2 < |1 − z| ≤ 3 with
//! |arg(z − 1)| < 70° (right of 1): the inversion formula
//!
//! ```text
//! Li₂(z) = −π²/6 − ½ ln²(−z) − Li₂(1/z)          (z ∉ [0, ∞))
//! ```
//!
//! Source: Lewin, "Polylogarithms and associated functions" (1981), ch. 1; DLMF §25.12(i).
//! v = 1/z then has |v| < 0.56 (|z| > 1.8 on the region) and Re v < 1/2 (⇔ |1 − z| > 1): the
//! Bernoulli series (series.rs) in u = −ln(1 − v), |u| ≤ 0.8, computed by `neg_ln_1m` so that u
//! stays accurate relative to |v| when |z| is large. ln(−z) is the principal logarithm; for Im z ≠ 0 (the only case that reaches here;
//! the real axis has its own path) −z is off the negative axis and no branch question arises.
//!
//! Near the positive real axis, |arg z| < π/6, ln(−z) = ln z − iπσ with σ = sign(Im z) turns
//! the formula into Li₂(z) = π²/3 − ½ln²z + iπσ ln z − Li₂(1/z): there Im ln(−z) is close to
//! ±π, and squaring it makes an intermediate ~π²/2 larger than the result (worth ~2 ulp at
//! z = 2.7 − 0.05i); ln z has a small imaginary part instead. The largest intermediate is
//! π²/6 + ½(π − a)² in the first form and π²/3 + ½a² + πa in the second (a = |arg z|): they
//! are equal at a = π/6, the switch.

use super::coeffs::Tables;
use super::series;
use crate::precision::{Complex, Real};

/// Li₂(z) in region C (|z| > 1, |1 − z| > 1, Im z ≠ 0; accurate where |z| ≳ 1.5).
#[inline]
pub fn li2<R: Real>(z: &Complex<R>, t: &Tables<R>) -> Complex<R> {
    let v = Complex::from_real(R::one()) / z.clone();
    let s = series::bernoulli(&series::neg_ln_1m(&v), t); // Li₂(1/z)
    if z.re > R::zero() && z.im.sqr() * R::from_f64(3.0) < z.re.sqr() {
        let l = z.ln();
        // π²/3 − ½ l² + iπσ l − s
        let pl_re = t.pi.clone() * &l.im; // π Im l
        let pl_im = t.pi.clone() * &l.re; // π Re l
        let (pl_re, pl_im) = if z.im > R::zero() {
            (-pl_re, pl_im)
        } else {
            (pl_re, -pl_im)
        };
        let h = (l.re.clone() * &l.re - l.im.clone() * &l.im).ldexp(-1);
        let re = t.pi2_3.clone() - h + pl_re - s.re;
        let im = pl_im - l.re * l.im - s.im;
        return Complex::new(re, im);
    }
    let l = Complex::new(-z.re.clone(), -z.im.clone()).ln(); // ln(−z)
    // −π²/6 − ½ l² − s
    let h = (l.re.clone() * &l.re - l.im.clone() * &l.im).ldexp(-1);
    let re = -(t.zeta2.clone() + h + s.re);
    let im = -(l.re * l.im + s.im);
    Complex::new(re, im)
}

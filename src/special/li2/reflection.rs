//! Region B, |1 − z| ≤ 1.2 outside region A: the disk |1 − z| < 0.3 around z = 1 and the part
//! of |1 − z| ≤ 1.2 with |arg(z − 1)| < 70° (right of 1): the reflection (Euler) formula
//!
//! ```text
//! Li₂(z) = π²/6 − ln z · ln(1−z) − Li₂(1−z)
//! ```
//!
//! Source: Lewin, "Polylogarithms and associated functions" (1981), ch. 1; DLMF §25.12(i).
//! With w = 1 − z, Li₂(w) is the Bernoulli series (series.rs) in u = −ln(1−w) = −ln z, and
//! ln z = −u; on the region |u| ≤ 0.9 (at z = 1 + 1.2e^{±i70°}). w is exact in binary
//! floating point (0.7 < Re z ≤ 2.2 on the region, and 1 − x is exact for x ∈ [1/2, 4]), so u is accurate relative to |z − 1| near
//! z = 1, where ln z → 0 and the product ln z · ln(1−z) → 0 like w ln w. At z = 1 (real axis)
//! the real path returns π²/6.

use super::coeffs::Tables;
use super::series;
use crate::precision::{Complex, Real};

/// Li₂(z) in region B (|1 − z| ≤ 1.2 and 0.7 < Re z ≤ 2.2, Im z ≠ 0).
#[inline]
pub fn li2<R: Real>(z: &Complex<R>, t: &Tables<R>) -> Complex<R> {
    let w = Complex::new(R::one() - &z.re, -z.im.clone());
    let u = series::neg_ln_1m(&w); // −ln z
    let lw = w.ln(); // ln(1 − z)
    let s = series::bernoulli(&u, t); // Li₂(1 − z)
    // π²/6 + u·ln w − s
    let re = t.zeta2.clone() + (u.re.clone() * &lw.re - u.im.clone() * &lw.im) - s.re;
    let im = (u.re * lw.im + u.im * lw.re) - s.im;
    Complex::new(re, im)
}

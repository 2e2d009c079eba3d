//! The real axis, z = x + 0i: real arithmetic only, and the value on the cut x > 1 fixed by
//! the branch convention (see the module documentation): Im Li₂(x) = −π ln x, the limit
//! from below, Li₂(x − i0).
//!
//! | x            | formula                                                     | series argument |
//! |--------------|-------------------------------------------------------------|-----------------|
//! | x < −2       | inversion: −π²/6 − ½ln²(−x) − Li₂(1/x)                       | 1/x ∈ (−½, 0)   |
//! | −2 ≤ x ≤ 0.7 | Bernoulli series                                            | x               |
//! | 0.7 < x < 1  | reflection: π²/6 − ln x ln(1−x) − Li₂(1−x)                   | 1−x ∈ (0, 0.3)  |
//! | x = 1        | ζ(2) = π²/6                                                 |                 |
//! | 1 < x ≤ 2    | reflection: Re = π²/6 − ln x ln(x−1) − Li₂(1−x)              | 1−x ∈ [−1, 0)   |
//! | x > 2        | inversion: Re = π²/3 − ½ln²x − Li₂(1/x)                      | 1/x ∈ (0, 1/2)  |
//!
//! On every row the Bernoulli series (series.rs) runs in u = −ln(1 − s) ∈ [−ln 3, −ln 0.3]
//! for the series argument s, so each term is ≤ (1.2/2π)² ≈ 1/27 of the one before (at most
//! 10 terms in f64). The rows follow the complex regions of mod.rs on the axis (the series
//! wherever 0.3 ≤ |1 − x| ≤ 3): the reflection would cancel π²/6 against Li₂(x) ≈ 0.8 at
//! x ∈ (1/2, 0.7) and lose ~2 ulp. For 1 < x: ln(1 − x) = ln(x − 1) + iπ and ln(−x) = ln x + iπ (principal logarithms of
//! the limit from below), which gives the two rows' real parts and Im = −π ln x.
//! Sources: Lewin (1981) ch. 1, DLMF §25.12(i); the same table as the polylog crate's real Li₂,
//! which uses a rational approximation on [0, 1/2] where this uses the series.

use super::coeffs::Tables;
use super::series::bernoulli_real;
use crate::precision::Real;

/// (Re, Im) of Li₂(x) for real x (Im = −π ln x for x > 1, else 0).
pub fn li2<R: Real>(x: &R, t: &Tables<R>) -> (R, R) {
    let one = R::one();
    let s = |v: &R| bernoulli_real(&(-(-v.clone()).ln_1p()), t); // Li₂(v), v ∈ [−2, 0.7]
    if *x < R::from_f64(-2.0) {
        let v = one / x;
        let l = (-x.clone()).ln();
        (-(t.zeta2.clone() + l.sqr().ldexp(-1) + s(&v)), R::zero())
    } else if *x <= R::from_f64(0.7) {
        if x.is_zero() {
            return (R::zero(), R::zero());
        }
        (s(x), R::zero())
    } else if *x < one {
        let w = one - x; // exact
        let l = x.ln();
        let u = -l.clone();
        (
            t.zeta2.clone() - l * w.ln() - bernoulli_real(&u, t),
            R::zero(),
        )
    } else if *x == one {
        (t.zeta2.clone(), R::zero())
    } else if *x <= R::from_f64(2.0) {
        let l = x.ln();
        let w = x.clone() - &one; // exact
        let re = t.zeta2.clone() - l.clone() * w.ln() - bernoulli_real(&(-l.clone()), t);
        (re, -(t.pi.clone() * &l))
    } else {
        let v = one / x;
        let l = x.ln();
        let re = t.pi2_3.clone() - l.sqr().ldexp(-1) - s(&v);
        (re, -(t.pi.clone() * &l))
    }
}

//! Error-free transformations of f64 arithmetic (Knuth's TwoSum): the exact rounding error of
//! a sum, for the compensated heights and frames of the f64 routes (collocation's Lambert
//! route and double-double heights, the kernels' needle frame).

/// s + e = a + b exactly, with s = fl(a + b) (Knuth's TwoSum: no condition on |a|, |b|).
#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

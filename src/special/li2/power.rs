//! The defining power series Li₂(z) = Σ_{k≥1} z^k/k² (|z| < 1), term count from the working
//! precision: the tail after n terms is ≤ |z|^{n+1}/((n+1)²(1 − |z|)).
//!
//! Not used by [`li2`](super::li2), whose Bernoulli series converges faster on the same disk;
//! kept as an independent route (it shares only the arithmetic) for the tests, which compare
//! the two inside |z| ≤ 1/2 at 256 and 1024 bits.

use crate::precision::{Complex, Real};

/// Σ_{k≥1} z^k/k² at the current precision, for |z| < 1 (panics otherwise).
pub fn li2<R: Real>(z: &Complex<R>) -> Complex<R> {
    let r = z.abs().to_f64();
    assert!(r < 1.0, "power series needs |z| < 1, got {r}");
    if r == 0.0 {
        return Complex::new(R::zero(), R::zero());
    }
    let bits = R::precision_bits() as f64 + 4.0;
    // tail after n terms ≤ |z|^{n+1}/(1 − |z|) ≤ 2^{−bits}·|z|/3 ≤ 2^{−bits}|Li₂(z)|
    // (|Li₂(z)| ≥ (2 − ζ(2))|z| > |z|/3 for |z| < 1)
    let n = ((bits * std::f64::consts::LN_2 + 3f64.ln() - (-r).ln_1p()) / -r.ln()).ceil() as usize;
    let mut p = z.clone();
    let mut s = z.clone();
    for k in 2..=n.max(1) {
        p = p * z.clone();
        let k2 = R::from_i64((k * k) as i64);
        s = s + Complex::new(p.re.clone() / &k2, p.im.clone() / &k2);
    }
    s
}

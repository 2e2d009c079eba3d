//! Cl₂(θ) in f64 for the edge-pair formula, where it is called 16 times per edge pair: the
//! two series of `special::li2::clausen` (Cl₂(a) = a − a ln a + Σ d_k a^{2k+1} for
//! a ≤ 2π/3, Cl₂(π − φ) = φ ln 2 − Σ e_k φ^{2k+1} above), with their coefficients copied once
//! into flat arrays and a fixed term count, and a plain reduction to [0, π] (absolute error
//! ~ulp(θ) · |ln|2 sin(θ/2)||, which the edge-pair error scale accounts for). The generic
//! [`crate::special::cl2`] stays the route for MPFR. Checked against it in `tests/viewfactor.rs`.

use crate::special::li2::coeffs::with_tables;
use std::f64::consts::{LN_2, PI};
use std::sync::OnceLock;

/// Terms of each series: (1/9)^17 < 2^-53 (ratio bound at the split a = 2π/3, φ = π/3).
const N: usize = 17;

fn tables() -> &'static ([f64; N], [f64; N]) {
    static T: OnceLock<([f64; N], [f64; N])> = OnceLock::new();
    T.get_or_init(|| {
        with_tables::<f64, _>(|t| {
            let mut d = [0.0; N];
            let mut e = [0.0; N];
            let m = N.min(t.d.len());
            d[..m].copy_from_slice(&t.d[..m]);
            e[..m].copy_from_slice(&t.e[..m]);
            (d, e)
        })
    })
}

/// Cl₂(θ) for finite θ.
#[inline]
pub fn cl2(theta: f64) -> f64 {
    let two_pi = 2.0 * PI;
    let mut a = theta - two_pi * (theta / two_pi).round();
    let neg = a < 0.0;
    if neg {
        a = -a;
    }
    if a == 0.0 {
        return 0.0;
    }
    let (d, e) = tables();
    let v = if a <= 2.0 * PI / 3.0 {
        let t = a * a;
        let mut q = d[N - 1];
        for k in (0..N - 1).rev() {
            q = q * t + d[k];
        }
        a * (1.0 - a.ln() + t * q)
    } else {
        let phi = PI - a;
        let t = phi * phi;
        let mut q = e[N - 1];
        for k in (0..N - 1).rev() {
            q = q * t + e[k];
        }
        phi * (LN_2 - t * q)
    };
    if neg { -v } else { v }
}

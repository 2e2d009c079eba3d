//! Special functions that neither MPFR (real Li₂ only) nor the `special` crate (none) provide,
//! written once, generic over [`Real`](crate::precision::Real): f64 and `rug::Float` at any
//! precision.
//!
//! - [`li2`](mod@li2): the complex dilogarithm Li₂(z) (principal branch) and the Clausen function
//!   Cl₂(θ) = Im Li₂(e^{iθ}), which H_{0,0,2} needs (paper, eqs. 70–80).

pub mod li2;

pub use li2::{cl2, li2, li2_real};

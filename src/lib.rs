//! radcol: analytic collocation integrals of the radiosity equation (Seol & Atkinson), each
//! value checked by an independent route.
//!
//! Layout, bottom-up:
//! - [`precision`]: the `Real` trait (f64, rug::Float at run-time precision) and `Complex`.
//! - [`kernels`]: the H functions of eq. (49), stable and paper forms (§4.1).
//! - [`quadrature`]: Gauss–Legendre at any precision, adaptive quadrature, and the quadrature
//!   routes that check the kernels.
//! - [`verify`]: reference data (`reference/`), error measures, sweeps.
//! - [`validate`]: the checks every entry point's input and every returned value pass, the
//!   batch driver, output files and exit codes.
//! - [`cli`]: the `radcol` command line.

pub mod cli;
pub mod collocation;
pub mod geometry;
pub mod kernels;
pub mod paper;
pub mod precision;
pub mod quadrature;
pub mod radiosity;
pub mod special;
pub mod validate;
pub mod verify;

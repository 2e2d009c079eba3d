//! Quadrature: the independent route to every value radcol computes in closed form.
//!
//! - [`gauss`]: Gauss–Legendre nodes at any precision, the collapsed product rule on triangles.
//! - [`adaptive`]: globally adaptive Gauss–Legendre on an interval, generic over [`crate::precision::Real`].
//! - [`check`]: H_{m,n,4} by quadrature — the paper's inner integral (51)–(54) in η taken
//!   analytically and the outer ξ integral adaptively (any precision), and a fully numerical
//!   2-D route in f64 through the `quadrature` crate's double-exponential rule.

pub mod adaptive;
pub mod check;
pub mod check2;
pub mod gauss;
pub mod stroud;

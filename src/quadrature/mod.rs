//! Quadrature rules, generic over precision and independent of the integrals they serve.
//!
//! - [`gauss`]: Gauss–Legendre nodes at any precision, the collapsed product rule on triangles.
//! - [`adaptive`]: globally adaptive Gauss–Legendre on an interval, generic over
//!   [`crate::precision::Real`].
//! - [`stroud`]: Stroud's T2:5-1 7-point rule on the triangle, composite over 4^μ subtriangles
//!   (the paper's numerical route, Tables 1–2).
//!
//! The kernels use these rules (the far-field and panel routes of [`crate::kernels`]); the
//! quadrature of the H functions that checks the kernels is in [`crate::verify::hquad`].

pub mod adaptive;
pub mod gauss;
pub mod stroud;

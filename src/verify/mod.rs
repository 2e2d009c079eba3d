//! Verification: reference data and error measurement.

pub mod rng;
pub mod sweep;

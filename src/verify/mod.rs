//! Verification: reference data and error measurement.

pub mod reference;
pub mod rng;
pub mod sweep;

//! Verification: reference data and error measurement.

pub mod reference;
pub mod report;
pub mod rng;
pub mod sweep;

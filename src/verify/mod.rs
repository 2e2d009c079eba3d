//! Verification: reference data and error measurement.

pub mod catalogue;
pub mod grid;
pub mod grid_sweep;
pub mod hunt;
pub mod methods;
pub mod pareto;
pub mod reference;
pub mod report;
pub mod rng;
pub mod sweep;

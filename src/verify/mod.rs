//! Verification: the independent routes and what they measure. H by quadrature ([`hquad`]),
//! reference tables with their provenance ([`reference`](mod@reference), `reference/`), error measures and
//! sweeps (random [`sweep`], grids [`grid`], [`grid_sweep`], every method [`methods`]), the
//! extreme-case catalogue ([`catalogue`]), cost against accuracy ([`pareto`]), a seeded
//! generator ([`rng`]), the classical view-factor closed forms ([`classical`]) and pyviewfactor's
//! rule as a baseline ([`sa30`]), and the pages of docs/ ([`report`]).

pub mod catalogue;
pub mod classical;
pub mod grid;
pub mod grid_sweep;
pub mod hquad;
pub mod hunt;
pub mod lambert;
pub mod methods;
pub mod pareto;
pub mod reference;
pub mod report;
pub mod rng;
pub mod sa30;
pub mod sweep;

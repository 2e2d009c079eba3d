//! The paper's own problems, as radcol reproduces them: models 1–3 ([`models`], [`model3`]),
//! the test solutions of Tables 3–6 and their emission ([`testsol`]), the collocation errors
//! of Tables 3–6 ([`tables`], [`tables56`]) and, beyond the paper, with piecewise linear
//! collocation ([`degree1_tables`]), the rows of every table ([`rows`]) and the numbers the
//! paper prints, misprints included ([`printed`]).
//!
//! This layer uses the radiosity engine ([`crate::radiosity`]) and everything below it; only
//! the verification reports and the command line use it. Conventions, and what the paper
//! leaves open: docs/conventions.md.

pub mod degree1_tables;
pub mod model3;
pub mod models;
pub mod printed;
pub mod rows;
pub mod tables;
pub mod tables56;
pub mod testsol;

//! radcol: analytic collocation integrals of the radiosity equation (J. Seol and
//! K. E. Atkinson, *Analytic Evaluation of Collocation Integrals for the Radiosity Equation*),
//! each value checked by an independent route.
//!
//! Layers, bottom-up; each uses only those below it (docs/architecture.md):
//! 1. [`precision`]: the `Real` trait (f64, `rug::Float` at run-time precision), `Complex`,
//!    the one way to add guard bits ([`precision::with_guard_bits`]).
//! 2. [`special`]: the complex dilogarithm Li₂ and Clausen's Cl₂ (eqs. 70–80).
//! 3. [`geometry`]: vectors, convex polygons and their clipper, the split of a triangle into
//!    the paper's standard right triangles (§3).
//! 4. [`quadrature`]: Gauss–Legendre at any precision, adaptive quadrature, Stroud's 7-point
//!    rule.
//! 5. [`kernels`]: the H functions of eq. (49): one dispatcher, one file per route (stable and
//!    paper forms §4.1, far field, panels, H_{m,n,2}, the recursion of Lemma 4.2).
//! 6. [`collocation`]: the collocation integral (84) for any triangle, point and normal, and
//!    its linear-weighted form.
//! 7. [`radiosity`]: the engine for any scene — scene files, meshing, visibility, the plan,
//!    assembly, the solve of eq. (22), output — and [`radiosity::solve()`], the whole path.
//! 8. On the engine, beside each other: [`viewfactor`] (exact polygon-to-polygon view factors,
//!    a scene's view-factor matrix), [`import`] (OBJ, STL and PLY meshes as scenes),
//!    [`validate`] (the validation layer of every entry point) and [`paper`] (the paper's
//!    models 1–3, test solutions and Tables 1–6).
//! 9. [`verify`]: quadrature of the kernels, reference data (`reference/`), error measures,
//!    sweeps, the extreme-case catalogue, the pages of docs/.
//! 10. [`validate`]: the checks every entry point's input and every returned value pass (flags,
//!     batch lines, scene files, `validate::checked` for the Rust API), the batch driver, output
//!     files, exit codes.
//! 11. [`cli`]: the `radcol` command line (parses, calls one library function, formats).

pub mod cli;
pub mod collocation;
pub mod geometry;
pub mod import;
pub mod kernels;
pub mod paper;
pub mod precision;
pub mod quadrature;
pub mod radiosity;
pub mod special;
pub mod validate;
pub mod verify;
pub mod viewfactor;

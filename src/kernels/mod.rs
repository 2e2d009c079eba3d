//! The H functions of the paper (Definition 4.1, eq. 49) on the standard integral domain
//! Δ = {(ξ, η): 0 ≤ ξ ≤ a, 0 ≤ η ≤ (b/a) ξ}, the right triangle (0,0), (a,0), (a,b):
//!
//! ```text
//! H_{m,n,p}(x, y, z) = ∫∫_Δ ξ^m η^n / ((x−ξ)² + (y−η)² + z²)^{p/2} dξ dη
//! ```
//!
//! Two forms are implemented, both generic over [`crate::precision::Real`]:
//! - [`Form::Stable`] (default): the edge decomposition of [`stable`] with the subtended angle
//!   taken exactly and no O(1/z²) terms that cancel; in f64, points far from Δ switch to the
//!   Gauss rule of [`farfield`] where the closed form would cancel, and points farther from a
//!   needle (b/a or a/b ≤ 1/8) than its local width to the Gauss rules of [`needle`], in the
//!   needle's own frame (the two long edges' terms cancel by 1/angle there).
//! - [`Form::Paper`]: the textbook route of §4.1 (H_{0,0} as a sum of arctangents with 1/z²
//!   factors, H_{1,0} = x·H_{0,0} − (56), H_{0,1} by the paper's printed formula, H_{1,1} from
//!   (61)–(62)), kept for comparison: it cancels catastrophically as z → 0 and far away.
//!
//! Beyond m, n ≤ 1 (one stable form each): [`h2`] gives H_{m,n,2} for m + n ≤ 2 (H_{0,0,2} by
//! Li₂/Clausen per edge), and [`recursion`] H_{m,n,4} for m + n ≤ 4 by Lemma 4.2 (eqs. 63–64).
//!
//! Scale: in f64 every entry point ([`h`], [`h00`], [`moments`], [`about_p`], [`moments2`],
//! [`h002`], [`h4_table`]) computes at scale ~1 by the exact power-of-two
//! normalisation of [`scale`] (H_{m,n,p} is homogeneous of degree m + n + 2 − p), so lengths
//! of 1e±300 are as accurate as lengths of 1; a value beyond f64's range is
//! [`HError::OutOfRange`].

pub mod counters;
pub mod dispatch;
pub mod edges;
pub mod farfield;
pub mod h2;
pub mod needle;
pub mod panels;
pub mod paper;
pub mod polar;
pub mod query;
pub mod recursion;
pub mod scale;
pub mod stable;
pub mod table;

pub use dispatch::{about_p, h, h00, h002, h4, h4_table, moments, moments2, moments2_checked};
pub use query::{Form, HError, Moments, Query};
pub use recursion::mpfr_fallbacks;

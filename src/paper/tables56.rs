//! The paper's Tables 5–6 (docs/conventions.md §4–5): centroid collocation on model 3 with the test
//! solution u = e^{−γ(x−d)}(x−d)^β on S4 (β = 0.5, γ = 0.02, d = 240), uniform meshing
//! (Table 5, n = 8k²) and discontinuity meshing (Table 6, S4 cut at x = 240, n = 10k²).
//!
//! The wall S2/S3 hides part of S4 from S1, so the S1–S4 entries are the integrals over the
//! visible part of each element ([`crate::radiosity::visibility::visible_integral`], exact for planar
//! occluders); every other pair is unoccluded. `visibility = false` treats the wall as glass
//! (V = 1), to show what occlusion changes. The emission E = u − cKu needs no visibility
//! (u's support is seen whole from every node, [`super::testsol`]).

use super::model3::{mesh3, model3};
use super::tables::{Errors, TableError, errors};
use crate::radiosity::visibility::{self, Occluder};
use crate::radiosity::{Diagonals, Element};

/// One row of Table 5 (`discontinuity = false`) or 6 (`true`) at k cells per rectangle side.
pub fn table56_row(
    k: usize,
    discontinuity: bool,
    diag: Diagonals,
    coef: f64,
    use_visibility: bool,
) -> Result<Errors, TableError> {
    let elems = mesh3(k, discontinuity, diag);
    let wall = wall();
    let sol = super::testsol::model3(discontinuity);
    if !use_visibility {
        return errors(&sol, &elems, coef, None);
    }
    let hook = |i: usize, j: usize| occluded_entry(&elems[i], &elems[j], &wall);
    errors(&sol, &elems, coef, Some(&hook))
}

/// Model 3's only possible occluders: the wall's two faces S2 and S3.
pub fn wall() -> Vec<Occluder> {
    model3(false).0[1..3]
        .iter()
        .map(|r| Occluder::from_rect(r).expect("model 3's wall"))
        .collect()
}

/// The entry over the visible part when the wall may block the pair, `None` otherwise.
fn occluded_entry(ei: &Element, ej: &Element, wall: &[Occluder]) -> Option<f64> {
    if !wall
        .iter()
        .any(|o| visibility::may_occlude(&[ei.centroid], &ei.tri.n, &ej.tri.v, &ej.tri.n, o))
    {
        return None;
    }
    Some(
        visibility::visible_integral(&ei.centroid, &ei.tri.n, &ej.tri, wall)
            .expect("node off the element's plane")
            .0,
    )
}

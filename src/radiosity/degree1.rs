//! Piecewise linear discontinuous collocation (degree r = 1 of docs/conventions.md §2): on each
//! triangle Δ_j the approximation is linear, with its own three nodes inside Δ_j, and the
//! collocation matrix (no ρ/π factor, same-surface pairs 0, as [`super::assemble`]) is
//!
//! ```text
//! A_{(i,a),(j,b)} = ∫_{Δ_j} G(t_{ia}, q) ℓ_{jb}(q) dS_q,      row 3i + a, column 3j + b
//! ```
//!
//! with every entry analytic ([`crate::collocation::linear`]: one call per node–element pair
//! gives ∫G and the three ∫Gλ_k).
//!
//! **Nodes**: barycentric (2/3, 1/6, 1/6) and its permutations, which are the nodes of the
//! 3-point degree-2 Gauss rule on the triangle (Strang–Fix). They lie inside Δ (so a node is
//! never on an edge shared with a neighbour, where the discontinuous approximation has two
//! values, and never on a vertex, where the kernel of a neighbouring surface is largest), and
//! interpolating at them integrates quadratics exactly, the property behind the
//! superconvergence of collocation at Gauss-type points (Atkinson & Chien). The Lagrange basis
//! on them is simply ℓ_b = 2λ_b − 1/3 (so ℓ_b(node_c) = δ_bc, Σ_b ℓ_b = 1).
//!
//! **Visibility**: [`assemble`] takes an optional hook `(node, node normal, element index)`
//! → `Option<PairOverride>`; `None` keeps the unoccluded entries, otherwise the pair is hidden,
//! restricted to visible triangles of Δ_j (exact visibility, src/radiosity/visibility.rs, is
//! written separately), or given directly.

use super::Element;
use super::visibility::{self, Occluder, polygon};
use crate::collocation::linear::{LinearMoments, lambda_moments, lambda_moments_prepared};
use crate::collocation::{CollocationError, Triangle, barycentric};
use crate::geometry::{V3, add, dot, norm, scale, sub};
use rayon::prelude::*;
use std::fmt;

/// Barycentric coordinates of the three nodes of every element (node a has 2/3 at vertex a).
pub const NODES: [[f64; 3]; 3] = [
    [2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0],
    [1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
    [1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0],
];

/// The nodes of a triangle in R³.
pub fn nodes(tri: &Triangle<f64>) -> [V3<f64>; 3] {
    NODES.map(|l| {
        add(
            &add(&scale(&tri.v[0], &l[0]), &scale(&tri.v[1], &l[1])),
            &scale(&tri.v[2], &l[2]),
        )
    })
}

/// The Lagrange basis on [`NODES`] at barycentric coordinates λ: ℓ_b = 2λ_b − 1/3.
pub fn basis(l: [f64; 3]) -> [f64; 3] {
    l.map(|lb| 2.0 * lb - 1.0 / 3.0)
}

/// What a visibility hook says about one node–element pair.
#[derive(Clone, Debug)]
pub enum PairOverride {
    /// The element is wholly hidden from the node: the three entries are 0.
    Hidden,
    /// Only these triangles of the element (in its plane, e.g. from exact visibility) are seen:
    /// the entries are ∫ G ℓ_{jb} over them, ℓ_{jb} still the element's own basis.
    Visible(Vec<[V3<f64>; 3]>),
    /// The three entries, given directly.
    Values([f64; 3]),
}

/// A per-pair visibility hook: (node point, node normal, element index) → override or None.
pub type Visibility<'a> = &'a (dyn Fn(&V3<f64>, &V3<f64>, usize) -> Option<PairOverride> + Sync);

/// Why the degree-1 matrix or an interpolated value has no value.
#[derive(Clone, Debug, PartialEq)]
pub enum Degree1Error {
    /// The integral from node `node` of element `row` over element `element` failed (a node in
    /// the closed triangle of another surface's element: the surfaces intersect).
    Pair {
        row: usize,
        node: usize,
        element: usize,
        source: CollocationError,
    },
    /// [`interpolate`] needs 3 coefficients per element.
    CoefficientCount { got: usize, want: usize },
    /// No element with this index.
    ElementIndex { index: usize, len: usize },
    /// The point is not a finite point of the element (off its plane or outside it).
    PointOffElement { element: usize },
}

impl fmt::Display for Degree1Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Degree1Error::Pair {
                row,
                node,
                element,
                source,
            } => write!(
                f,
                "node {node} of element {row} over element {element}: {source}"
            ),
            Degree1Error::CoefficientCount { got, want } => write!(
                f,
                "a degree-1 approximation has 3 coefficients per element: expected {want}, got {got}"
            ),
            Degree1Error::ElementIndex { index, len } => {
                write!(f, "element {index} does not exist (there are {len})")
            }
            Degree1Error::PointOffElement { element } => write!(
                f,
                "the point is not on element {element} (off its plane, outside it, or not finite)"
            ),
        }
    }
}

impl std::error::Error for Degree1Error {}

/// From (∫G, ∫Gλ_k) to the entries ∫G ℓ_b = 2∫Gλ_b − ∫G/3.
fn to_basis(m: &LinearMoments<f64>) -> [f64; 3] {
    m.lambda.map(|l| 2.0 * l - m.g / 3.0)
}

/// The three entries ∫_{Δ_j} G(node, q) ℓ_{jb}(q) dS_q of one node–element pair, unoccluded.
pub fn pair_entries(
    node: &V3<f64>,
    normal: &V3<f64>,
    elem: &Element,
) -> Result<[f64; 3], CollocationError> {
    let m = lambda_moments_prepared(node, normal, &elem.tri, &elem.pieces)?;
    Ok(to_basis(&m))
}

/// The entries of one pair restricted to triangles `parts` of the element: each part's own
/// ∫Gλ^part_m is mapped to the element's weights by λ_k = Σ_m λ_k(w_m) λ^part_m.
pub fn partial_entries(
    node: &V3<f64>,
    normal: &V3<f64>,
    elem: &Element,
    parts: &[[V3<f64>; 3]],
) -> Result<[f64; 3], CollocationError> {
    let mut total = LinearMoments {
        g: 0.0,
        lambda: [0.0; 3],
    };
    for part in parts {
        let t = match Triangle::with_normal(*part, &elem.tri.n) {
            Ok(t) => t,
            Err(CollocationError::DegenerateTriangle) => continue, // a null set
            Err(e) => return Err(e),
        };
        let m = lambda_moments(node, normal, &t)?;
        let w = part.map(|v| barycentric(&elem.tri, &v));
        total.g += m.g;
        for (k, tk) in total.lambda.iter_mut().enumerate() {
            *tk += w
                .iter()
                .zip(&m.lambda)
                .map(|(wm, lm)| wm[k] * lm)
                .sum::<f64>();
        }
    }
    Ok(to_basis(&total))
}

/// The 3n×3n degree-1 collocation matrix, row-major (row 3i + a: node a of element i; column
/// 3j + b: basis function b of element j), in parallel over the rows' elements.
pub fn assemble(elems: &[Element], vis: Option<Visibility>) -> Result<Vec<f64>, Degree1Error> {
    let n = elems.len();
    let dim = 3 * n;
    let mut out = vec![0.0; dim * dim];
    out.par_chunks_mut(3 * dim).enumerate().try_for_each(
        |(i, rows)| -> Result<(), Degree1Error> {
            let ei = &elems[i];
            for (a, t) in nodes(&ei.tri).iter().enumerate() {
                let row = &mut rows[a * dim..(a + 1) * dim];
                for (j, ej) in elems.iter().enumerate() {
                    if ej.surface == ei.surface {
                        continue;
                    }
                    let entries = match vis.and_then(|h| h(t, &ei.tri.n, j)) {
                        None => pair_entries(t, &ei.tri.n, ej),
                        Some(PairOverride::Hidden) => Ok([0.0; 3]),
                        Some(PairOverride::Values(v)) => Ok(v),
                        Some(PairOverride::Visible(parts)) => {
                            partial_entries(t, &ei.tri.n, ej, &parts)
                        }
                    }
                    .map_err(|source| Degree1Error::Pair {
                        row: i,
                        node: a,
                        element: j,
                        source,
                    })?;
                    row[3 * j..3 * j + 3].copy_from_slice(&entries);
                }
            }
            Ok(())
        },
    )?;
    Ok(out)
}

/// The value at `point` (on element `element`) of the degree-1 approximation with nodal
/// values `coeffs` (3 per element, in [`assemble`]'s order).
pub fn interpolate(
    elems: &[Element],
    coeffs: &[f64],
    element: usize,
    point: &V3<f64>,
) -> Result<f64, Degree1Error> {
    if coeffs.len() != 3 * elems.len() {
        return Err(Degree1Error::CoefficientCount {
            got: coeffs.len(),
            want: 3 * elems.len(),
        });
    }
    let e = elems.get(element).ok_or(Degree1Error::ElementIndex {
        index: element,
        len: elems.len(),
    })?;
    let off = Degree1Error::PointOffElement { element };
    if point.iter().any(|c| !c.is_finite()) {
        return Err(off);
    }
    let diam = (0..3)
        .map(|k| norm(&sub(&e.tri.v[(k + 1) % 3], &e.tri.v[k])))
        .fold(0.0, f64::max);
    let tol = 1e-9;
    let height = dot(&sub(point, &e.tri.v[0]), &e.tri.n);
    let l = barycentric(&e.tri, point);
    if height.abs() > tol * diam || l.iter().any(|&lk| lk < -tol) {
        return Err(off);
    }
    let phi = basis(l);
    Ok((0..3).map(|b| coeffs[3 * element + b] * phi[b]).sum())
}

/// The exact-visibility hook for degree 1 against `occ`: `None` when no occluder can block
/// the pair or the front part is fully visible.
pub fn visibility_hook<'a>(
    elems: &'a [Element],
    occ: &'a [Occluder],
) -> impl Fn(&V3<f64>, &V3<f64>, usize) -> Option<PairOverride> + Sync + 'a {
    move |t, nt, j| {
        let ej = &elems[j];
        if !occ
            .iter()
            .any(|o| visibility::may_occlude(&[*t], nt, &ej.tri.v, &ej.tri.n, o))
        {
            return None;
        }
        match visibility::visible_front(t, nt, &ej.tri, occ) {
            visibility::Visibility::Full => None,
            visibility::Visibility::Hidden => Some(PairOverride::Hidden),
            visibility::Visibility::Partial(pieces) => Some(PairOverride::Visible(
                pieces
                    .iter()
                    .flat_map(|p| polygon::fan(p).collect::<Vec<_>>())
                    .collect(),
            )),
        }
    }
}

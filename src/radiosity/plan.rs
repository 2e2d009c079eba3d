//! A scene plan: what the collocation system of a meshed scene needs, and what it leaves out
//! (issue: "compute only what a scene needs").
//!
//! Every ordered node–element pair (node t_i of element i, element Δ_j, i ≠ j) is put in one
//! class, with the cheapest test that decides it:
//! - **coplanar**: t_i lies in Δ_j's plane (z = 0; same surface, or coplanar surfaces): the
//!   entry is 0 (docs/conventions.md §1, G = 0 there);
//! - **facing away**: t_i behind Δ_j (z < 0), or Δ_j wholly behind t_i's tangent plane: 0;
//! - **unoccluded**: no surface can block a segment from t_i to Δ_j
//!   ([`visibility::may_occlude`], decided first per surface pair, then per element pair):
//!   the plain analytic integral, no visibility work;
//! - otherwise the pair **needs visibility**: the exact visible part is computed once here
//!   ([`visibility::visible_front`]) and the pair is **fully visible** (plain integral),
//!   **fully hidden** (0, nothing evaluated) or **partial** (the integral over the visible
//!   convex pieces, [`visibility::visible_integral`]).
//!
//! The kernels listed are those the degree needs for the pairs that are evaluated in closed
//! form: degree 0 uses the moments about P, J₀₀, J₁₀, J₀₁ (H_{0,0,4}, H_{1,0,4}, H_{0,1,4};
//! eq. (84) per piece, no dilogarithm); far pairs take the far-field Gauss rule of G and need
//! no H function at all (degree 0: at least two diameters by the distance lower bound of
//! [`lambert::far_applies`]; degree 1: one diameter). Degree-0 near pairs take Lambert's
//! formula where its error bound allows, the closed forms otherwise
//! ([`lambert::integral_fast`]).

use super::degree1::{self, PairOverride};
use super::scene_mesh::MeshedScene;
use super::visibility::{self, Occluder, VisClass};
use crate::collocation::{self, Triangle, lambert};
use crate::geometry::{V3, dot, norm, sub};
use rayon::prelude::*;
use serde::Serialize;

/// The class of one node–element pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Pair {
    SameElement,
    Coplanar,
    FacingAway,
    Unoccluded,
    Visible,
    Hidden,
    Partial,
}

/// What a scene needs (counts over ordered node–element pairs, i ≠ j).
#[derive(Clone, Debug, Serialize)]
pub struct Plan {
    pub scene: String,
    pub degree: u32,
    pub elements: usize,
    pub nodes: usize,
    pub pairs: usize,
    pub coplanar: usize,
    pub facing_away: usize,
    /// Evaluated with no visibility work (no surface can occlude them).
    pub unoccluded: usize,
    pub needs_visibility: usize,
    pub fully_visible: usize,
    pub fully_hidden: usize,
    pub partial: usize,
    /// Evaluated pairs that take the far-field Gauss rule (no H function).
    pub far_field: usize,
    /// The other evaluated pairs (degree 0: Lambert's formula or the closed-form kernels,
    /// whichever [`lambert::integral_fast`] admits; degree 1: the closed-form kernels).
    pub closed_form: usize,
    pub kernels: Vec<&'static str>,
    /// Occluders (surfaces) the visibility work was done against.
    pub occluders: usize,
    /// What is not computed, in words.
    pub left_out: Vec<String>,
    /// Seconds spent planning (classification and visibility).
    pub seconds: f64,
    /// The classes are not stored per pair (that would be one byte per pair, 0.27 GB at
    /// 16 384 elements): the cheap tests are repeated when a pair is asked for, and only the
    /// pairs that needed visibility work keep their class, sorted by pair index.
    #[serde(skip)]
    pub visibility_classes: Vec<(u64, Pair)>,
    /// The nodes (point, unit normal, element), and per element its triangle, surface and
    /// longest edge: what the cheap tests need.
    #[serde(skip)]
    node_list: Vec<(V3<f64>, V3<f64>, usize)>,
    #[serde(skip)]
    element_data: Vec<(Triangle<f64>, usize, f64)>,
    #[serde(skip)]
    surfaces: usize,
    /// Per (surface of node, surface of element): the occluders that may block that pair.
    #[serde(skip)]
    pub candidates: Vec<Vec<Occluder>>,
}

impl Plan {
    /// The class of node i (degree 0: element i's centroid; degree 1: node i % 3 of element
    /// i / 3) against element j.
    pub fn pair(&self, i: usize, j: usize) -> Pair {
        let (t, nt, ei) = &self.node_list[i];
        if *ei == j {
            return Pair::SameElement;
        }
        let (tri, sj, diam) = &self.element_data[j];
        let si = self.element_data[*ei].1;
        match classify_cheap(t, nt, tri, *diam, &self.candidates[si * self.surfaces + sj]) {
            Some(c) => c,
            None => {
                let k = (i * self.elements + j) as u64;
                self.visibility_classes
                    .binary_search_by_key(&k, |v| v.0)
                    .map(|at| self.visibility_classes[at].1)
                    .expect("every pair that needs visibility was classified by the plan")
            }
        }
    }
}

/// The occluders of a scene: its validated surfaces.
pub fn occluders(ms: &MeshedScene) -> Vec<Occluder> {
    ms.surfaces
        .iter()
        .map(|s| Occluder::new(s.vertices.clone(), s.normal).expect("validated surface"))
        .collect()
}

/// Relative tolerance for "t lies in Δ's plane".
const PLANE_TOL: f64 = 1e-12;

/// The cheap tests of one node (point t, normal nt) against element tri (longest edge
/// `diam`); `cand` are the occluders that may block the pair's two surfaces (no allocation per
/// pair: visibility's own cheap rejects dismiss those that cannot block this element). None:
/// an occluder may block the pair, the visibility work decides.
#[inline]
fn classify_cheap(
    t: &V3<f64>,
    nt: &V3<f64>,
    tri: &Triangle<f64>,
    diam: f64,
    cand: &[Occluder],
) -> Option<Pair> {
    let d0 = sub(t, &tri.v[0]);
    let z = dot(&d0, &tri.n);
    let scale = diam.max(norm(&d0));
    if z.abs() <= PLANE_TOL * scale {
        return Some(Pair::Coplanar);
    }
    if z < 0.0 || tri.v.iter().all(|v| dot(&sub(v, t), nt) <= 0.0) {
        return Some(Pair::FacingAway);
    }
    if !cand
        .iter()
        .any(|o| visibility::may_occlude(&[*t], nt, &tri.v, &tri.n, o))
    {
        return Some(Pair::Unoccluded);
    }
    None
}

/// The visibility work of a pair [`classify_cheap`] left open.
fn classify_visibility(t: &V3<f64>, nt: &V3<f64>, tri: &Triangle<f64>, cand: &[Occluder]) -> Pair {
    match visibility::visible_front(t, nt, tri, cand).class() {
        VisClass::Full => Pair::Visible,
        VisClass::Hidden => Pair::Hidden,
        VisClass::Partial => Pair::Partial,
    }
}

fn longest_edge(tri: &Triangle<f64>) -> f64 {
    (0..3)
        .map(|k| norm(&sub(&tri.v[(k + 1) % 3], &tri.v[k])))
        .fold(0.0, f64::max)
}

/// The plan of a degree-0 (centroid collocation) system; `use_visibility = false` treats
/// every surface as transparent (V = 1), to show what occlusion changes.
pub fn plan(ms: &MeshedScene, use_visibility: bool) -> Plan {
    plan_degree(ms, use_visibility, 0)
}

/// The collocation nodes of a degree: (point, normal, element) — the centroids for degree 0,
/// the three Gauss points of each triangle for degree 1 ([`super::degree1::nodes`]).
pub fn nodes(ms: &MeshedScene, degree: u32) -> Vec<(V3<f64>, V3<f64>, usize)> {
    ms.elements
        .iter()
        .enumerate()
        .flat_map(|(j, e)| {
            let pts: Vec<V3<f64>> = if degree == 0 {
                vec![e.centroid]
            } else {
                super::degree1::nodes(&e.tri).to_vec()
            };
            pts.into_iter().map(move |p| (p, e.tri.n, j))
        })
        .collect()
}

/// The plan of a degree-0 or degree-1 system (node–element pairs over that degree's nodes;
/// a node and its own element are not a pair).
pub fn plan_degree(ms: &MeshedScene, use_visibility: bool, degree: u32) -> Plan {
    let t0 = std::time::Instant::now();
    let n = ms.elements.len();
    let nodes = nodes(ms, degree);
    let nn = nodes.len();
    let occ = if use_visibility {
        occluders(ms)
    } else {
        Vec::new()
    };
    let ns = ms.surfaces.len();
    // per surface pair: occluders other than the two surfaces that may block some segment
    let mut candidates = vec![Vec::new(); ns * ns];
    for a in 0..ns {
        for b in 0..ns {
            let (sa, sb) = (&ms.surfaces[a], &ms.surfaces[b]);
            candidates[a * ns + b] = (0..occ.len())
                .filter(|&k| k != a && k != b)
                .filter(|&k| {
                    visibility::may_occlude(
                        &sa.vertices,
                        &sa.normal,
                        &sb.vertices,
                        &sb.normal,
                        &occ[k],
                    )
                })
                .map(|k| occ[k].clone())
                .collect();
        }
    }
    let element_data: Vec<(Triangle<f64>, usize, f64)> = ms
        .elements
        .iter()
        .map(|e| (e.tri.clone(), e.surface, longest_edge(&e.tri)))
        .collect();
    // degree 0: the far-field test of the assembly route (lambert::far_applies, one square
    // root per pair); degree 1: that of the linear moments
    let prep: Vec<lambert::Prepared> = if degree == 0 {
        ms.elements
            .iter()
            .map(|e| lambert::Prepared::new(&e.tri))
            .collect()
    } else {
        Vec::new()
    };
    // one pass over the pairs: the counts per class and of far pairs, and the classes of the
    // pairs that needed visibility work (nothing per pair is kept otherwise)
    const CLASSES: usize = 7;
    type NodeCounts = ([usize; CLASSES + 1], Vec<(u64, Pair)>);
    let per_node: Vec<NodeCounts> = nodes
        .par_iter()
        .enumerate()
        .map(|(node, (t, nt, i))| {
            let si = ms.elements[*i].surface;
            let mut counts = [0usize; CLASSES + 1];
            let mut vis = Vec::new();
            for (j, (tri, sj, diam)) in element_data.iter().enumerate() {
                if *i == j {
                    counts[Pair::SameElement as usize] += 1;
                    continue;
                }
                let cand = &candidates[si * ns + sj];
                let class = classify_cheap(t, nt, tri, *diam, cand).unwrap_or_else(|| {
                    let c = classify_visibility(t, nt, tri, cand);
                    vis.push(((node * n + j) as u64, c));
                    c
                });
                counts[class as usize] += 1;
                let far = matches!(class, Pair::Unoccluded | Pair::Visible)
                    && if degree == 0 {
                        lambert::far_applies(t, &prep[j])
                    } else {
                        collocation::far_field_applies(t, tri)
                    };
                counts[CLASSES] += usize::from(far);
            }
            (counts, vis)
        })
        .collect();
    let mut counts = [0usize; CLASSES + 1];
    let mut visibility_classes = Vec::new();
    for (c, v) in per_node {
        for (a, b) in counts.iter_mut().zip(c) {
            *a += b;
        }
        visibility_classes.extend(v);
    }
    let count = |p: Pair| counts[p as usize];
    let far_field = counts[CLASSES];
    let n_eval = count(Pair::Unoccluded) + count(Pair::Visible) + count(Pair::Partial);
    let (coplanar, facing_away) = (count(Pair::Coplanar), count(Pair::FacingAway));
    let (visible, hidden, partial) = (
        count(Pair::Visible),
        count(Pair::Hidden),
        count(Pair::Partial),
    );
    let needs_visibility = visible + hidden + partial;
    let closed_form = n_eval - far_field;
    let mut left_out = vec![
        format!("{coplanar} coplanar and {facing_away} facing-away pairs: zero, not evaluated"),
        if degree == 0 {
            "no dilogarithm and no H_{m,n,4} with m+n ≥ 2: degree 0 needs J00, J10, J01 only"
                .to_string()
        } else {
            "no H_{m,n,4} with m+n ≥ 3: degree 1 needs the moments about P up to degree 2"
                .to_string()
        },
    ];
    if !use_visibility {
        left_out
            .push("visibility switched off: every surface treated as transparent (V = 1)".into());
    } else if needs_visibility == 0 {
        left_out.push("no visibility work: no surface can occlude any evaluated pair".into());
    } else {
        left_out.push(format!(
            "visibility only for {needs_visibility} pairs that an occluder may block; {hidden} fully hidden: not evaluated"
        ));
    }
    if far_field > 0 {
        left_out.push(format!(
            "{far_field} pairs far apart (degree 0: two diameters; degree 1: one): far-field Gauss rule of G, no H function"
        ));
    }
    let kernels = match (closed_form > 0, degree) {
        (false, _) => Vec::new(),
        (true, 0) => vec!["H_0_0_4", "H_1_0_4", "H_0_1_4"],
        // J20 + J02 from H_{0,0,2} (Li₂, Clausen), J20 − J02 from edge integrals
        // (src/collocation/linear/second.rs): the m+n ≤ 2 moments of docs/conventions.md §1
        (true, _) => vec![
            "H_0_0_4", "H_1_0_4", "H_0_1_4", "H_1_1_4", "H_2_0_4", "H_0_2_4", "H_0_0_2",
        ],
    };
    Plan {
        scene: ms.name.clone(),
        degree,
        elements: n,
        nodes: nn,
        pairs: nn * (n - 1),
        coplanar,
        facing_away,
        unoccluded: count(Pair::Unoccluded),
        needs_visibility,
        fully_visible: visible,
        fully_hidden: hidden,
        partial,
        far_field,
        closed_form,
        kernels,
        occluders: occ.len(),
        left_out,
        seconds: t0.elapsed().as_secs_f64(),
        visibility_classes,
        node_list: nodes,
        element_data,
        surfaces: ns,
        candidates,
    }
}

/// The n×n matrix of I_ij = ∫_{Δ_j} V(t_i, q) G(t_i, q) dS_q (no ρ/π), computing only the
/// pairs the plan keeps (degree 0): [`assemble_system`] without progress. A node in the
/// closed triangle of another surface's element (intersecting surfaces) is an error naming
/// the pair.
pub fn assemble(ms: &MeshedScene, plan: &Plan) -> Result<Vec<f64>, String> {
    assemble_system(ms, plan, None)
}

/// The collocation matrix of the plan's degree, row-major, computing only the pairs the plan
/// keeps: n×n entries I_ij for degree 0; for degree 1, 3n×3n entries ∫_{Δ_j} V G ℓ_{jb}
/// (row 3i + a: node a of element i; column 3j + b: basis function b of element j,
/// [`super::degree1`]). `row_done` is called after each element's rows (for a progress bar).
/// An error names the pair that has no integral (a node in the closed triangle of another
/// surface's element: the surfaces intersect).
pub fn assemble_system(
    ms: &MeshedScene,
    plan: &Plan,
    row_done: Option<&(dyn Fn() + Sync)>,
) -> Result<Vec<f64>, String> {
    let n = ms.elements.len();
    let (prep, per) = row_data(ms, plan);
    let dim = per * n;
    let mut out = vec![0.0; dim * dim];
    // the lowest failing element's error, so the message does not depend on the threads
    let first = out
        .par_chunks_mut((per * dim).max(1))
        .enumerate()
        .filter_map(|(i, rows)| {
            let r = element_rows(ms, plan, &prep, i, rows);
            if let Some(f) = row_done {
                f();
            }
            r.err().map(|e| (i, e))
        })
        .min_by_key(|(i, _)| *i);
    match first {
        Some((_, e)) => Err(e),
        None => Ok(out),
    }
}

/// What every element's rows need: for degree 0 the per-element data of the fast route
/// (computed once, not per pair), and the number of rows per element (1, or 3 for degree 1).
fn row_data(ms: &MeshedScene, plan: &Plan) -> (Vec<lambert::Prepared>, usize) {
    if plan.degree == 0 {
        let prep = ms.elements.iter().map(|e| lambert::Prepared::new(&e.tri));
        (prep.collect(), 1)
    } else {
        (Vec::new(), 3)
    }
}

/// ‖E − M b‖∞, M = I − diag(c) A, with A's rows assembled again one element at a time (the
/// same entries as [`assemble_system`], in O(n) memory per thread): the residual of a solve
/// that consumed A (the in-place LU).
pub fn residual_reassembled(
    ms: &MeshedScene,
    plan: &Plan,
    c: &[f64],
    e: &[f64],
    b: &[f64],
) -> Result<f64, String> {
    let n = ms.elements.len();
    let (prep, per) = row_data(ms, plan);
    let dim = per * n;
    (0..n)
        .into_par_iter()
        .map_init(
            || vec![0.0; per * dim],
            |rows, i| -> Result<f64, String> {
                rows.fill(0.0);
                element_rows(ms, plan, &prep, i, rows)?;
                Ok((0..per)
                    .map(|a| {
                        let k = per * i + a;
                        let kb: f64 = rows[a * dim..(a + 1) * dim]
                            .iter()
                            .zip(b)
                            .map(|(x, y)| x * y)
                            .sum();
                        (e[k] - b[k] + c[k] * kb).abs()
                    })
                    .fold(0.0, f64::max))
            },
        )
        .try_reduce(|| 0.0, |x, y| Ok(x.max(y)))
}

/// The rows of element i's nodes (`per` rows of length per·n, zero where the plan computes
/// nothing).
fn element_rows(
    ms: &MeshedScene,
    plan: &Plan,
    prep: &[lambert::Prepared],
    i: usize,
    rows: &mut [f64],
) -> Result<(), String> {
    let ns = ms.surfaces.len();
    let per = if plan.degree == 0 { 1 } else { 3 };
    let dim = per * ms.elements.len();
    let ei = &ms.elements[i];
    let nodes = plan_nodes(ei, plan.degree);
    for (a, t) in nodes.iter().enumerate() {
        let row = &mut rows[a * dim..(a + 1) * dim];
        let node = per * i + a;
        let fast = if plan.degree == 0 {
            Some(
                lambert::Node::new(t, &ei.tri.n)
                    .map_err(|e| format!("node {a} of element {i}: {e}"))?,
            )
        } else {
            None
        };
        for (j, ej) in ms.elements.iter().enumerate() {
            let class = plan.pair(node, j);
            if !matches!(class, Pair::Unoccluded | Pair::Visible | Pair::Partial) {
                continue;
            }
            let occ = &plan.candidates[ei.surface * ns + ej.surface];
            let fail = |e: &dyn std::fmt::Display| {
                format!("node {a} of element {i} over element {j}: {e}")
            };
            if plan.degree == 0 {
                row[j] = match class {
                    Pair::Partial => {
                        visibility::visible_integral(t, &ei.tri.n, &ej.tri, occ)
                            .map_err(|e| fail(&e))?
                            .0
                    }
                    _ => match &fast {
                        Some(nd) => lambert::integral_fast(nd, &prep[j], &ej.pieces),
                        None => collocation::integral_prepared(t, &ei.tri.n, &ej.tri, &ej.pieces),
                    }
                    .map_err(|e| fail(&e))?,
                };
                continue;
            }
            let entries = match class {
                Pair::Partial => match degree1::visibility_hook(&ms.elements, occ)(t, &ei.tri.n, j)
                {
                    Some(PairOverride::Visible(parts)) => {
                        degree1::partial_entries(t, &ei.tri.n, ej, &parts)
                    }
                    Some(PairOverride::Hidden) => Ok([0.0; 3]),
                    Some(PairOverride::Values(v)) => Ok(v),
                    None => degree1::pair_entries(t, &ei.tri.n, ej),
                },
                _ => degree1::pair_entries(t, &ei.tri.n, ej),
            }
            .map_err(|e| fail(&e))?;
            row[3 * j..3 * j + 3].copy_from_slice(&entries);
        }
    }
    Ok(())
}

/// The collocation nodes of one element for a degree (see [`nodes`]).
fn plan_nodes(e: &super::Element, degree: u32) -> Vec<V3<f64>> {
    if degree == 0 {
        vec![e.centroid]
    } else {
        super::degree1::nodes(&e.tri).to_vec()
    }
}

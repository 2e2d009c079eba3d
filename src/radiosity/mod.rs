//! The radiosity engine: scenes, meshes, plans, visibility, assembly, solve and output, for
//! any scene of planar convex polygons. The whole path in one call is [`solve()`]
//! ([`pipeline`]); its stages are public for those who need one of them:
//!
//! - [`scene`]: the scene file format and its validation (docs/scenes.md);
//! - [`scene_mesh`]: meshing into triangle elements (k×k cells, discontinuity cuts);
//! - this module: the mesh element ([`Element`]), the rectangle grid mesher ([`mesh`]) and
//!   the plain assembly of I_ij = ∫_{Δ_j} G(t_i, q) dS_q over every pair of elements on
//!   different surfaces, analytically ([`Method::Analytic`]) or by the composite Stroud T2:5-1
//!   rule over 4^μ subtriangles ([`Method::Stroud`]), in parallel with rayon;
//! - [`visibility`]: exact visibility against planar convex occluders;
//! - [`plan`]: which node–element pairs a scene needs, and the assembly of only those
//!   (degree 0 and 1);
//! - [`degree1`]: piecewise linear collocation, three nodes per triangle;
//! - [`solve`](mod@solve): the system M b = E of eq. (22), LU and the contraction iteration;
//! - [`export`]: VTK (UNSTRUCTURED_GRID) and PLY files with shared points.
//!
//! Conventions (normals, kernel, units): docs/conventions.md.

pub mod export;
pub mod iterative;
pub mod memory;
pub mod solve;

pub mod pipeline;
pub mod plan;
pub mod scene;
pub mod scene_checks;
pub mod scene_mesh;
pub mod visibility;

pub mod degree1;

pub use pipeline::{Error, Options, Solution, SurfaceSummary, solve};

use crate::collocation::{self, Triangle, kernel_g, lambert};
use crate::geometry::{V3, add, scale, sub};
use crate::quadrature::stroud;
use rayon::prelude::*;
use scene::SceneError;
use std::fmt;
use std::str::FromStr;

/// A planar rectangle {c + u e_u + v e_v : u, v ∈ \[0,1\]} with its normal (into the room).
/// The side v = 0 is the edge shared with the other surface in models 1–2.
#[derive(Clone, Debug)]
pub struct Rect {
    pub corner: V3<f64>,
    pub eu: V3<f64>,
    pub ev: V3<f64>,
    pub normal: V3<f64>,
}

/// How the cells of a k×k grid are cut. Cell (i, j): i along e_u, j along e_v (j = 0 at the
/// shared edge). `Main` cuts (i,j)–(i+1,j+1) (the diagonal leaves the v = 0 edge from the
/// cell's u-lower vertex), `Anti` cuts (i+1,j)–(i,j+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Diagonals {
    Main,
    Anti,
    /// Main where i + j is even.
    Checker0,
    /// Main where i + j is odd.
    Checker1,
    /// Row j = 0 (along the shared edge) from a bit mask (bit i set: cell (i,0) is Main), the
    /// other rows Checker0. Written `edge:` followed by one `1` (main) or `0` (anti) per
    /// column, column 0 first: lets the number of matched columns be chosen freely.
    Edge {
        bits: u64,
        len: u8,
    },
    /// Every cell of a k×k grid (k ≤ 8) given: bit j·k + i set ⇒ cell (i, j) is Main; cells
    /// beyond the grid Checker0. Written `cells:` followed by k² letters `M`/`A`, row j = 0
    /// (the shared edge) first, i increasing within a row (e.g. `cells:MMAM` for k = 2).
    Cells {
        bits: u64,
        k: u8,
    },
}

impl Diagonals {
    pub fn main_at(self, i: usize, j: usize) -> bool {
        match self {
            Diagonals::Main => true,
            Diagonals::Anti => false,
            Diagonals::Checker0 => (i + j).is_multiple_of(2),
            Diagonals::Checker1 => !(i + j).is_multiple_of(2),
            Diagonals::Edge { bits, .. } => {
                if j == 0 {
                    i < 64 && bits >> i & 1 == 1
                } else {
                    (i + j).is_multiple_of(2)
                }
            }
            Diagonals::Cells { bits, k } => {
                let k = k as usize;
                if i < k && j < k {
                    bits >> (j * k + i) & 1 == 1
                } else {
                    (i + j).is_multiple_of(2)
                }
            }
        }
    }
}

impl FromStr for Diagonals {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "main" => Ok(Diagonals::Main),
            "anti" => Ok(Diagonals::Anti),
            "checker0" => Ok(Diagonals::Checker0),
            "checker1" => Ok(Diagonals::Checker1),
            o => {
                if let Some(m) = o.strip_prefix("edge:")
                    && !m.is_empty()
                    && m.len() <= 64
                    && m.chars().all(|c| c == '0' || c == '1')
                {
                    let bits = m
                        .chars()
                        .enumerate()
                        .filter(|(_, c)| *c == '1')
                        .fold(0u64, |b, (i, _)| b | 1 << i);
                    return Ok(Diagonals::Edge {
                        bits,
                        len: m.len() as u8,
                    });
                }
                if let Some(m) = o.strip_prefix("cells:") {
                    let k = (1..=8).find(|k| k * k == m.len());
                    if let Some(k) = k
                        && m.chars().all(|c| c == 'M' || c == 'A')
                    {
                        let bits = m
                            .chars()
                            .enumerate()
                            .filter(|(_, c)| *c == 'M')
                            .fold(0u64, |b, (i, _)| b | 1 << i);
                        return Ok(Diagonals::Cells { bits, k: k as u8 });
                    }
                    return Err(format!(
                        "bad cell pattern '{o}': cells: needs k² letters M/A (k = 1..8)"
                    ));
                }
                Err(format!(
                    "unknown diagonal pattern '{o}' (main, anti, checker0, checker1, edge:0110…, cells:MMAM…)"
                ))
            }
        }
    }
}

impl fmt::Display for Diagonals {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Diagonals::Edge { bits, len } = self {
            f.write_str("edge:")?;
            for i in 0..*len {
                f.write_str(if bits >> i & 1 == 1 { "1" } else { "0" })?;
            }
            return Ok(());
        }
        if let Diagonals::Cells { bits, k } = self {
            f.write_str("cells:")?;
            for i in 0..(*k as usize).pow(2) {
                f.write_str(if bits >> i & 1 == 1 { "M" } else { "A" })?;
            }
            return Ok(());
        }
        f.write_str(match self {
            Diagonals::Main => "main",
            Diagonals::Anti => "anti",
            Diagonals::Checker0 => "checker0",
            Diagonals::Checker1 => "checker1",
            Diagonals::Edge { .. } | Diagonals::Cells { .. } => unreachable!("written above"),
        })
    }
}

/// A mesh element: its triangle and the surface it lies on.
#[derive(Clone, Debug)]
pub struct Element {
    pub tri: Triangle<f64>,
    /// The plane group of its rectangle: pairs with the same `surface` are 0 (same plane; in
    /// models 1–2 one group per rectangle, in model 3 S2/S3 and the halves of S4 share one).
    pub surface: usize,
    /// The index of its rectangle in the list given to [`mesh`] / [`mesh_grouped`].
    pub rect: usize,
    pub centroid: V3<f64>,
    /// The triangle's standard pieces, split once.
    pub pieces: Vec<crate::geometry::Piece<f64>>,
}

/// Uniform k×k meshing of each rectangle, two triangles per cell (n = 2k² per surface),
/// vertices ordered counter-clockwise about the surface normal.
///
/// # Panics
/// If a rectangle is degenerate or not finite (a cell is not a triangle); [`try_mesh_grouped`]
/// reports that as an error instead. The paper's models never are.
pub fn mesh(rects: &[Rect], k: usize, diag: &[Diagonals]) -> Vec<Element> {
    let groups: Vec<usize> = (0..rects.len()).collect();
    mesh_grouped(rects, &groups, k, diag)
}

/// [`mesh`] with the plane group of each rectangle given (`groups[r]` becomes
/// [`Element::surface`]; rectangles in one plane must share a group, or [`assemble`] meets a
/// node inside a coplanar element). A missing group is the rectangle's own index.
///
/// # Panics
/// As [`mesh`]; [`try_mesh_grouped`] is the checked form.
pub fn mesh_grouped(
    rects: &[Rect],
    groups: &[usize],
    k: usize,
    diag: &[Diagonals],
) -> Vec<Element> {
    try_mesh_grouped(rects, groups, k, diag).expect("a rectangle of the paper's models")
}

/// [`mesh_grouped`] for rectangles from outside: a rectangle whose cells are not triangles
/// (zero or non-finite edge vectors, parallel edges, a zero or non-finite normal) is an
/// [`Error::Scene`] naming it, never a panic.
pub fn try_mesh_grouped(
    rects: &[Rect],
    groups: &[usize],
    k: usize,
    diag: &[Diagonals],
) -> Result<Vec<Element>, Error> {
    let mut out = Vec::with_capacity(2 * k * k * rects.len());
    for (ri, r) in rects.iter().enumerate() {
        let si = groups.get(ri).copied().unwrap_or(ri);
        let d = diag.get(ri).copied().unwrap_or(Diagonals::Main);
        let pt = |i: usize, j: usize| {
            let u = i as f64 / k as f64;
            let v = j as f64 / k as f64;
            add(&r.corner, &add(&scale(&r.eu, &u), &scale(&r.ev, &v)))
        };
        for j in 0..k {
            for i in 0..k {
                let (a, b, c, e) = (pt(i, j), pt(i + 1, j), pt(i + 1, j + 1), pt(i, j + 1));
                let tris = if d.main_at(i, j) {
                    [[a, b, c], [a, c, e]]
                } else {
                    [[a, b, e], [b, c, e]]
                };
                for mut t in tris {
                    let av = crate::geometry::area_vector(&t);
                    if crate::geometry::dot(&av, &r.normal) < 0.0 {
                        t.swap(1, 2);
                    }
                    let tri = Triangle::with_normal(t, &r.normal).map_err(|e| {
                        let surface = format!("rectangle {ri}");
                        Error::Scene(match e {
                            collocation::CollocationError::NonFinite => SceneError::NonFinite {
                                surface,
                                what: "a corner, edge vector or normal",
                            },
                            collocation::CollocationError::BadNormal => {
                                SceneError::ZeroNormal { surface }
                            }
                            _ => SceneError::ZeroArea { surface },
                        })
                    })?;
                    let centroid = tri.centroid();
                    let pieces = crate::geometry::split_right(&tri.v);
                    out.push(Element {
                        tri,
                        surface: si,
                        rect: ri,
                        centroid,
                        pieces,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// How I_ij is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The default degree-0 route: far-field Gauss rule, stable Lambert, or the closed forms,
    /// whichever keeps f64 accuracy at the least cost ([`collocation::lambert::integral_fast`]).
    Analytic,
    /// The closed forms of the paper for every pair ([`collocation::integral_prepared`]).
    Closed,
    /// Lambert's formula in plain f64 ([`collocation::lambert::lambert`]): a cost baseline.
    Lambert,
    /// Composite T2:5-1 over 4^μ subtriangles.
    Stroud(u32),
}

impl FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "analytic" => return Ok(Method::Analytic),
            "closed" => return Ok(Method::Closed),
            "lambert" => return Ok(Method::Lambert),
            _ => {}
        }
        if let Some(m) = s.strip_prefix("stroud:") {
            return m
                .parse::<u32>()
                .ok()
                .filter(|&m| m <= 8)
                .map(Method::Stroud)
                .ok_or_else(|| format!("bad μ in '{s}' (0..=8)"));
        }
        Err(format!(
            "unknown method '{s}' (analytic, closed, lambert or stroud:MU)"
        ))
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Method::Analytic => f.write_str("analytic"),
            Method::Closed => f.write_str("closed"),
            Method::Lambert => f.write_str("lambert"),
            Method::Stroud(mu) => write!(f, "stroud:{mu}"),
        }
    }
}

/// I(p, n_p, Δ) by a prepared composite rule on the unit simplex (q = v₀ + s(v₁−v₀) + t(v₂−v₀)).
pub fn stroud_integral(
    p: &V3<f64>,
    np: &V3<f64>,
    tri: &Triangle<f64>,
    rule: &[(f64, f64, f64)],
) -> f64 {
    let o = &tri.v[0];
    let e1 = sub(&tri.v[1], o);
    let e2 = sub(&tri.v[2], o);
    let jac = 2.0 * tri.area();
    jac * stroud::apply(rule, |s, t| {
        let q = [
            o[0] + s * e1[0] + t * e2[0],
            o[1] + s * e1[1] + t * e2[1],
            o[2] + s * e1[2] + t * e2[2],
        ];
        kernel_g(p, np, &q, &tri.n)
    })
}

/// The n×n matrix of I_ij, row-major (rows: collocation nodes t_i; columns: elements Δ_j).
pub fn assemble(elems: &[Element], method: Method) -> Vec<f64> {
    assemble_with(elems, method, None)
}

/// A visibility hook for [`assemble_with`]: `Some(v)` replaces I_ij by v (e.g. the integral over
/// the visible part of Δ_j), `None` keeps the unoccluded value (V = 1).
pub type Override<'a> = &'a (dyn Fn(usize, usize) -> Option<f64> + Sync);

/// [`assemble`] with an optional per-entry override (the hook for occluded scenes such as
/// model 3, where part of S1 and S4 hide each other behind the wall). Same-surface pairs stay 0
/// and are not offered to the hook.
///
/// # Panics
/// If a node has no integral against an element (a centroid in the closed triangle of another
/// surface's element, or a non-finite element); [`try_assemble_with`] reports that as an error
/// instead. Meshes of the paper's models never do.
pub fn assemble_with(elems: &[Element], method: Method, vis: Option<Override<'_>>) -> Vec<f64> {
    try_assemble_with(elems, method, vis).expect("a mesh of the paper's models")
}

/// [`assemble_with`] for elements from outside: a pair without an integral is an
/// [`Error::Assembly`] naming the node and the element (the lowest row that fails, so the
/// message does not depend on the thread count), never a panic.
pub fn try_assemble_with(
    elems: &[Element],
    method: Method,
    vis: Option<Override<'_>>,
) -> Result<Vec<f64>, Error> {
    let n = elems.len();
    let rule = match method {
        Method::Stroud(mu) => stroud::composite(mu),
        _ => Vec::new(),
    };
    let prep: Vec<lambert::Prepared> = match method {
        Method::Analytic => elems
            .iter()
            .map(|e| lambert::Prepared::new(&e.tri))
            .collect(),
        _ => Vec::new(),
    };
    let mut out = vec![0.0; n * n];
    let pair_error = |i: usize, j: usize, e: collocation::CollocationError| {
        Error::Assembly(format!("node {i} against element {j}: {e}"))
    };
    let fill = |i: usize, row: &mut [f64]| -> Result<(), Error> {
        let ei = &elems[i];
        let node = lambert::Node::new(&ei.centroid, &ei.tri.n).map_err(|e| pair_error(i, i, e))?;
        for (j, ej) in elems.iter().enumerate() {
            if ej.surface == ei.surface {
                continue;
            }
            if let Some(v) = vis.and_then(|f| f(i, j)) {
                row[j] = v;
                continue;
            }
            row[j] = match method {
                Method::Analytic => lambert::integral_fast(&node, &prep[j], &ej.pieces)
                    .map_err(|e| pair_error(i, j, e))?,
                Method::Closed => {
                    collocation::integral_prepared(&ei.centroid, &ei.tri.n, &ej.tri, &ej.pieces)
                        .map_err(|e| pair_error(i, j, e))?
                }
                Method::Lambert => lambert::lambert_node(&node, &ej.tri),
                Method::Stroud(_) => stroud_integral(&ei.centroid, &ei.tri.n, &ej.tri, &rule),
            };
        }
        Ok(())
    };
    let first = out
        .par_chunks_mut(n.max(1))
        .enumerate()
        .filter_map(|(i, row)| fill(i, row).err().map(|e| (i, e)))
        .min_by_key(|(i, _)| *i);
    match first {
        Some((_, e)) => Err(e),
        None => Ok(out),
    }
}

/// Run `f` on a rayon pool with `threads` threads (0 = rayon's default).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    if threads == 0 {
        return f();
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

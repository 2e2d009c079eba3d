//! Scenes as data: a JSON format of planar convex polygons with normals, reflectivity ρ and
//! emission (constant per surface), and a meshing rule; its validation; the paper's models
//! 1–3 (docs/conventions.md §4) built in.
//!
//! ```json
//! {
//!   "name": "two squares",
//!   "surfaces": [
//!     {"name": "floor", "vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]],
//!      "normal": [0,0,1], "rho": 0.5, "emission": 1.0},
//!     {"name": "ceiling", "vertices": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "rho": 0.5}
//!   ],
//!   "mesh": {"k": 4, "diagonals": "main",
//!            "cuts": [{"surface": "floor", "point": [0.5,0,0], "normal": [1,0,0]}]}
//! }
//! ```
//!
//! - `vertices`: a planar convex polygon (≥ 3 vertices, in order); `normal` (optional) is the
//!   side that sees the room — without it, the right-hand rule of the vertex order. A given
//!   normal must be perpendicular to the polygon (it only chooses the side).
//! - `rho` ∈ [0, 1) (default 0), `emission` ≥ 0 (default 0).
//! - `mesh.k` (default 1): a parallelogram becomes a k×k grid of cells, each cut along one
//!   diagonal (`diagonals`: main, anti, checker0, checker1; default main, as in the paper's
//!   Tables 3–6); a triangle becomes k² congruent triangles; any other convex polygon is fanned
//!   from its first vertex and each triangle refined likewise.
//! - a surface's own `"k"` (1 to 256) or `"h"` (a target edge length > 0) overrides `mesh.k`
//!   on that surface: with `"h"`, k = ⌈d / h⌉ for d the polygon's diameter (largest
//!   vertex-to-vertex distance), so every element edge — a segment inside the polygon,
//!   shortened k times — is at most h. Giving both is an error.
//! - `mesh.cuts`: discontinuity meshing — the named surface is first cut into two polygons by
//!   the plane through `point` with normal `normal` (model 3 cuts S4 at x = 240, docs/conventions.md §4).
//!
//! Unknown fields are errors (a misspelt key must not be silently ignored), as are non-finite
//! numbers, non-planar or non-convex polygons, zero area, and ρ outside [0, 1): each with a
//! [`SceneError`] naming the surface and the problem.

use crate::geometry::{V3, cross, dot, norm, scale, sub, unit};
use serde::{Deserialize, Serialize};
use std::fmt;

/// A scene file as written by a user.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    #[serde(default)]
    pub name: String,
    pub surfaces: Vec<Surface>,
    #[serde(default)]
    pub mesh: MeshRule,
}

/// One planar convex polygon.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    #[serde(default)]
    pub name: String,
    pub vertices: Vec<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub normal: Option<[f64; 3]>,
    #[serde(default)]
    pub rho: f64,
    #[serde(default)]
    pub emission: f64,
    /// This surface's cells per side, overriding `mesh.k` (1 to 256).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k: Option<usize>,
    /// A target edge length for this surface's elements, overriding `mesh.k`: k = ⌈d / h⌉ with
    /// d the polygon's diameter (its largest vertex-to-vertex distance), so that no element
    /// edge is longer than h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
}

/// How surfaces are cut into triangles.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MeshRule {
    #[serde(default = "one")]
    pub k: usize,
    #[serde(default = "main_diag")]
    pub diagonals: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cuts: Vec<Cut>,
}

fn one() -> usize {
    1
}
fn main_diag() -> String {
    "main".into()
}

impl Default for MeshRule {
    fn default() -> Self {
        MeshRule {
            k: 1,
            diagonals: main_diag(),
            cuts: Vec::new(),
        }
    }
}

/// A discontinuity cut: surface `surface` (by name) split by a plane.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Cut {
    pub surface: String,
    pub point: [f64; 3],
    pub normal: [f64; 3],
}

/// What is wrong with a scene.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneError {
    /// The file is not valid JSON or does not have the scene's shape (unknown field, wrong
    /// type, missing `surfaces`, NaN or Infinity written as a number).
    Parse(String),
    Empty,
    NonFinite {
        surface: String,
        what: &'static str,
    },
    TooFewVertices {
        surface: String,
        count: usize,
    },
    ZeroArea {
        surface: String,
    },
    NonPlanar {
        surface: String,
        deviation: f64,
    },
    NonConvex {
        surface: String,
    },
    /// The given normal is not perpendicular to the polygon.
    NormalNotPerpendicular {
        surface: String,
        cosine: f64,
    },
    ZeroNormal {
        surface: String,
    },
    Rho {
        surface: String,
        value: f64,
    },
    Emission {
        surface: String,
        value: f64,
    },
    MeshK {
        k: usize,
    },
    Diagonals(String),
    UnknownCutSurface {
        name: String,
    },
    CutMisses {
        surface: String,
    },
    DuplicateName {
        name: String,
    },
    /// Two consecutive vertices coincide (`index` repeats the vertex before it, cyclically).
    RepeatedVertex {
        surface: String,
        index: usize,
    },
    /// A vertex lies on the line through its two neighbours (a zero-angle corner).
    CollinearVertex {
        surface: String,
        index: usize,
    },
    /// A coordinate or the polygon's size is beyond what radcol computes with (see
    /// `validate::limits`), or the emission is too large for the radiosity to stay finite.
    Magnitude {
        surface: String,
        what: &'static str,
        value: f64,
        limit: String,
    },
    /// Meshing produced a zero-area triangle (a cut through a vertex, a sliver).
    DegenerateElement {
        surface: String,
    },
    /// A surface's own mesh size ("k" or "h") is invalid.
    SurfaceMesh {
        surface: String,
        problem: String,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use SceneError::*;
        match self {
            Parse(m) => write!(f, "scene file: {m}"),
            Empty => write!(f, "the scene has no surfaces"),
            NonFinite { surface, what } => {
                write!(f, "surface '{surface}': {what} is not a finite number")
            }
            TooFewVertices { surface, count } => write!(
                f,
                "surface '{surface}': a polygon needs at least 3 vertices, got {count}"
            ),
            ZeroArea { surface } => write!(
                f,
                "surface '{surface}': the polygon has zero area (collinear or repeated vertices)"
            ),
            NonPlanar { surface, deviation } => write!(
                f,
                "surface '{surface}': the vertices are not coplanar (a vertex is {deviation:.3e} × the polygon's size off its plane)"
            ),
            NonConvex { surface } => write!(
                f,
                "surface '{surface}': the polygon is not convex (or its vertices are not in order); split it into convex polygons"
            ),
            NormalNotPerpendicular { surface, cosine } => write!(
                f,
                "surface '{surface}': the normal is not perpendicular to the polygon (cosine with the polygon's own normal {cosine:.6})"
            ),
            ZeroNormal { surface } => {
                write!(f, "surface '{surface}': the normal is the zero vector")
            }
            Rho { surface, value } => write!(
                f,
                "surface '{surface}': reflectivity rho = {value} is outside [0, 1) (rho ≥ 1 makes the radiosity equation non-contractive)"
            ),
            Emission { surface, value } => write!(
                f,
                "surface '{surface}': emission = {value} must be a finite number ≥ 0"
            ),
            MeshK { k } => write!(f, "mesh.k = {k}: must be between 1 and 256"),
            Diagonals(m) => write!(f, "mesh.diagonals: {m}"),
            UnknownCutSurface { name } => {
                write!(f, "mesh.cuts: no surface is named '{name}'")
            }
            CutMisses { surface } => write!(
                f,
                "mesh.cuts: the cutting plane does not cross surface '{surface}'"
            ),
            DuplicateName { name } => write!(f, "two surfaces are named '{name}'"),
            RepeatedVertex { surface, index } => write!(
                f,
                "surface '{surface}': vertex {index} repeats the vertex before it; remove it"
            ),
            CollinearVertex { surface, index } => write!(
                f,
                "surface '{surface}': vertex {index} lies on the line through its neighbours (a straight corner); remove it"
            ),
            Magnitude {
                surface,
                what,
                value,
                limit,
            } => write!(
                f,
                "surface '{surface}': {what} = {value:e} is out of range ({limit})"
            ),
            SurfaceMesh { surface, problem } => write!(f, "surface '{surface}': {problem}"),
            DegenerateElement { surface } => write!(
                f,
                "surface '{surface}': meshing produced a zero-area triangle (is a cut through a vertex, or the polygon a sliver?)"
            ),
        }
    }
}

impl std::error::Error for SceneError {}

/// A validated surface: oriented polygon (counter-clockwise about `normal`), unit normal.
#[derive(Clone, Debug)]
pub struct Polygon {
    pub name: String,
    pub vertices: Vec<V3<f64>>,
    pub normal: V3<f64>,
    pub rho: f64,
    pub emission: f64,
}

pub use crate::geometry::area_vector;

fn surface_label(s: &Surface, i: usize) -> String {
    if s.name.is_empty() {
        format!("#{i}")
    } else {
        s.name.clone()
    }
}

/// Relative tolerance for planarity and convexity (of the polygon's size).
const TOL: f64 = 1e-9;

impl Surface {
    /// Check and orient the polygon.
    pub fn validate(&self, index: usize) -> Result<Polygon, SceneError> {
        let name = surface_label(self, index);
        let nf = |what| SceneError::NonFinite {
            surface: name.clone(),
            what,
        };
        if self.vertices.iter().flatten().any(|c| !c.is_finite()) {
            return Err(nf("a vertex coordinate"));
        }
        if let Some(n) = &self.normal
            && n.iter().any(|c| !c.is_finite())
        {
            return Err(nf("the normal"));
        }
        if !self.rho.is_finite() {
            return Err(nf("rho"));
        }
        if !self.emission.is_finite() {
            return Err(nf("emission"));
        }
        if !(0.0..1.0).contains(&self.rho) {
            return Err(SceneError::Rho {
                surface: name,
                value: self.rho,
            });
        }
        if self.emission < 0.0 {
            return Err(SceneError::Emission {
                surface: name,
                value: self.emission,
            });
        }
        if self.vertices.len() < 3 {
            return Err(SceneError::TooFewVertices {
                surface: name,
                count: self.vertices.len(),
            });
        }
        super::scene_checks::magnitudes(&name, &self.vertices, self.emission)?;
        let mut v = self.vertices.clone();
        let av = area_vector(&v);
        let size = v
            .iter()
            .map(|p| norm(&sub(p, &v[0])))
            .fold(0.0f64, f64::max);
        let own = match unit(&av) {
            Some(n) if norm(&av) > 1e-12 * size * size => n,
            _ => return Err(SceneError::ZeroArea { surface: name }),
        };
        let dev = v
            .iter()
            .map(|p| dot(&sub(p, &v[0]), &own).abs() / size)
            .fold(0.0f64, f64::max);
        if dev > TOL {
            return Err(SceneError::NonPlanar {
                surface: name,
                deviation: dev,
            });
        }
        let normal = match &self.normal {
            None => own,
            Some(n) => {
                let n = unit(n).ok_or_else(|| SceneError::ZeroNormal {
                    surface: name.clone(),
                })?;
                let c = dot(&n, &own);
                if c.abs() < 1.0 - 1e-9 {
                    return Err(SceneError::NormalNotPerpendicular {
                        surface: name,
                        cosine: c,
                    });
                }
                if c < 0.0 {
                    v.reverse();
                }
                if c < 0.0 { scale(&own, &-1.0) } else { own }
            }
        };
        super::scene_checks::corners(&name, &self.vertices, size)?;
        // Convex, counter-clockwise about the normal: every corner turns left.
        let m = v.len();
        for i in 0..m {
            let a = &v[i];
            let b = &v[(i + 1) % m];
            let c = &v[(i + 2) % m];
            let turn = dot(&cross(&sub(b, a), &sub(c, b)), &normal);
            if turn < -TOL * size * size {
                return Err(SceneError::NonConvex { surface: name });
            }
        }
        Ok(Polygon {
            name,
            vertices: v,
            normal,
            rho: self.rho,
            emission: self.emission,
        })
    }
}

/// Largest cells per side, globally (`mesh.k`) and per surface.
pub const MAX_K: usize = 256;

impl Surface {
    /// The cells per side of this surface (validated as `poly`): its own `k`, the k its `h`
    /// gives, or the scene's `mesh_k`.
    pub fn cells_per_side(&self, poly: &Polygon, mesh_k: usize) -> Result<usize, SceneError> {
        let bad = |problem: String| SceneError::SurfaceMesh {
            surface: poly.name.clone(),
            problem,
        };
        match (self.k, self.h) {
            (Some(_), Some(_)) => Err(bad(
                "give \"k\" (cells per side) or \"h\" (a target edge length), not both".into(),
            )),
            (Some(k), None) if (1..=MAX_K).contains(&k) => Ok(k),
            (Some(k), None) => Err(bad(format!("k = {k}: must be between 1 and {MAX_K}"))),
            (None, Some(h)) => {
                if !(h.is_finite() && h > 0.0) {
                    return Err(bad(format!("h = {h}: must be a finite length > 0")));
                }
                let d = diameter(&poly.vertices);
                let k = (d / h).ceil();
                if k > MAX_K as f64 {
                    return Err(bad(format!(
                        "h = {h}: the surface (diameter {d:.6e}) would need k = {k:e} cells per side, more than {MAX_K}; give a larger h"
                    )));
                }
                Ok((k as usize).max(1))
            }
            (None, None) => Ok(mesh_k),
        }
    }
}

/// The largest distance between two vertices of a polygon (its diameter, for a convex one).
pub fn diameter(v: &[V3<f64>]) -> f64 {
    let mut d = 0.0f64;
    for (i, a) in v.iter().enumerate() {
        for b in &v[i + 1..] {
            d = d.max(norm(&sub(a, b)));
        }
    }
    d
}

impl Scene {
    /// Parse a scene file (JSON); NaN/Infinity and unknown fields are rejected with a message.
    pub fn from_json(text: &str) -> Result<Scene, SceneError> {
        serde_json::from_str(text).map_err(|e| {
            let m = e.to_string();
            let bad_number = ["NaN", "nan", "Infinity", "inf"]
                .iter()
                .any(|t| text.contains(t));
            if bad_number && e.classify() == serde_json::error::Category::Syntax {
                SceneError::Parse(format!(
                    "{m} (NaN and Infinity are not numbers in JSON; every coordinate must be finite)"
                ))
            } else {
                SceneError::Parse(m)
            }
        })
    }

    /// The scene as JSON, one surface per line (readable, and parsed back to the same scene).
    pub fn to_json(&self) -> String {
        let surfaces: Vec<String> = self
            .surfaces
            .iter()
            .map(|s| format!("    {}", compact(s)))
            .collect();
        format!(
            "{{\n  \"name\": {},\n  \"surfaces\": [\n{}\n  ],\n  \"mesh\": {}\n}}",
            compact(&self.name),
            surfaces.join(",\n"),
            compact(&self.mesh)
        )
    }

    /// Check every surface and the mesh rule.
    pub fn validate(&self) -> Result<Vec<Polygon>, SceneError> {
        if self.surfaces.is_empty() {
            return Err(SceneError::Empty);
        }
        if self.mesh.k == 0 || self.mesh.k > 256 {
            return Err(SceneError::MeshK { k: self.mesh.k });
        }
        self.mesh
            .diagonals
            .parse::<super::Diagonals>()
            .map_err(SceneError::Diagonals)?;
        let mut names = std::collections::HashSet::new();
        for s in &self.surfaces {
            if !s.name.is_empty() && !names.insert(s.name.as_str()) {
                return Err(SceneError::DuplicateName {
                    name: s.name.clone(),
                });
            }
        }
        let polys = self
            .surfaces
            .iter()
            .enumerate()
            .map(|(i, s)| s.validate(i))
            .collect::<Result<Vec<_>, _>>()?;
        for (s, p) in self.surfaces.iter().zip(&polys) {
            s.cells_per_side(p, self.mesh.k)?;
        }
        for c in &self.mesh.cuts {
            let p = polys.iter().find(|p| p.name == c.surface).ok_or_else(|| {
                SceneError::UnknownCutSurface {
                    name: c.surface.clone(),
                }
            })?;
            if c.point
                .iter()
                .chain(c.normal.iter())
                .any(|x| !x.is_finite())
            {
                return Err(SceneError::NonFinite {
                    surface: c.surface.clone(),
                    what: "a cut's point or normal",
                });
            }
            if split_polygon(&p.vertices, &c.point, &c.normal).is_none() {
                return Err(SceneError::CutMisses {
                    surface: c.surface.clone(),
                });
            }
        }
        Ok(polys)
    }
}

/// The two sides of a cut polygon.
pub type Halves = (Vec<V3<f64>>, Vec<V3<f64>>);

/// Cut a convex polygon by the plane through `point` with normal `n`: both sides, or `None`
/// when the plane does not pass through the polygon's interior.
pub fn split_polygon(v: &[V3<f64>], point: &V3<f64>, n: &V3<f64>) -> Option<Halves> {
    let n = unit(n)?;
    let size = v.iter().map(|p| norm(&sub(p, &v[0]))).fold(0.0, f64::max);
    let d: Vec<f64> = v.iter().map(|p| dot(&sub(p, point), &n)).collect();
    let eps = 1e-12 * size;
    if d.iter().all(|&x| x >= -eps) || d.iter().all(|&x| x <= eps) {
        return None;
    }
    Some(crate::geometry::polygon::split(v, &d, &eps))
}

/// Compact JSON of a part of a scene (for [`Scene::to_json`]).
fn compact<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).expect("a scene serialises")
}

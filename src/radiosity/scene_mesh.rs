//! Meshing a validated [`Scene`] into triangle elements (docs/conventions.md §4):
//! discontinuity cuts first, then each parallelogram into a k×k grid of cells cut along one
//! diagonal (the paper's uniform meshing: n = 2k² per rectangle), each triangle into k²
//! congruent triangles, other convex polygons fanned and refined likewise; k is the scene's
//! mesh.k or the surface's own "k" or "h" ([`super::scene::Surface::cells_per_side`]).

use super::scene::{Polygon, Scene, SceneError, split_polygon};
use super::{Diagonals, Element, Rect, mesh};
use crate::collocation::Triangle;
use crate::geometry::{V3, add, norm, scale, sub};

/// A scene cut into elements, with what the solver needs per element.
#[derive(Clone, Debug)]
pub struct MeshedScene {
    pub name: String,
    /// The validated surfaces (the occluders of the visibility test).
    pub surfaces: Vec<Polygon>,
    pub elements: Vec<Element>,
    /// ρ and emission of each element's surface.
    pub rho: Vec<f64>,
    pub emission: Vec<f64>,
}

fn is_parallelogram(v: &[V3<f64>]) -> bool {
    if v.len() != 4 {
        return false;
    }
    let size = norm(&sub(&v[2], &v[0])).max(norm(&sub(&v[3], &v[1])));
    norm(&sub(&add(&v[0], &v[2]), &add(&v[1], &v[3]))) <= 1e-12 * size
}

/// k² congruent triangles of one triangle (barycentric grid).
fn refine_triangle(t: [V3<f64>; 3], k: usize) -> Vec<[V3<f64>; 3]> {
    let pt = |i: usize, j: usize| {
        let e1 = scale(&sub(&t[1], &t[0]), &(i as f64 / k as f64));
        let e2 = scale(&sub(&t[2], &t[0]), &(j as f64 / k as f64));
        add(&t[0], &add(&e1, &e2))
    };
    let mut out = Vec::with_capacity(k * k);
    for j in 0..k {
        for i in 0..k - j {
            out.push([pt(i, j), pt(i + 1, j), pt(i, j + 1)]);
            if i + j + 1 < k {
                out.push([pt(i + 1, j), pt(i + 1, j + 1), pt(i, j + 1)]);
            }
        }
    }
    out
}

fn element(
    t: [V3<f64>; 3],
    normal: &V3<f64>,
    surface: usize,
    part: usize,
) -> Result<Element, crate::collocation::CollocationError> {
    let tri = Triangle::with_normal(t, normal)?;
    Ok(Element {
        centroid: tri.centroid(),
        pieces: crate::geometry::split_right(&tri.v),
        tri,
        surface,
        rect: part,
    })
}

/// Mesh one convex polygon (already validated) of surface index `si`; `part` numbers the
/// polygons after the cuts (stored in [`Element::rect`]).
fn mesh_polygon(
    v: &[V3<f64>],
    normal: &V3<f64>,
    si: usize,
    part: usize,
    k: usize,
    d: Diagonals,
) -> Result<Vec<Element>, crate::collocation::CollocationError> {
    if is_parallelogram(v) {
        let r = Rect {
            corner: v[0],
            eu: sub(&v[1], &v[0]),
            ev: sub(&v[3], &v[0]),
            normal: *normal,
        };
        return Ok(mesh(&[r], k, &[d])
            .into_iter()
            .map(|mut e| {
                e.surface = si;
                e.rect = part;
                e
            })
            .collect());
    }
    let mut out = Vec::new();
    for i in 1..v.len() - 1 {
        for t in refine_triangle([v[0], v[i], v[i + 1]], k) {
            out.push(element(t, normal, si, part)?);
        }
    }
    Ok(out)
}

impl Scene {
    /// The convex parts of a validated surface after the scene's discontinuity cuts on it.
    fn cut_parts(&self, s: &Polygon) -> Vec<Vec<V3<f64>>> {
        let mut parts = vec![s.vertices.clone()];
        for c in self.mesh.cuts.iter().filter(|c| c.surface == s.name) {
            parts = parts
                .into_iter()
                .flat_map(|p| match split_polygon(&p, &c.point, &c.normal) {
                    Some((a, b)) => vec![a, b],
                    None => vec![p],
                })
                .collect();
        }
        parts
    }

    /// Validate and mesh.
    pub fn mesh(&self) -> Result<MeshedScene, SceneError> {
        let surfaces = self.validate()?;
        let diag: Diagonals = self.mesh.diagonals.parse().map_err(SceneError::Diagonals)?;
        let (mut elements, mut rho, mut emission) = (Vec::new(), Vec::new(), Vec::new());
        let mut part = 0;
        for (si, s) in surfaces.iter().enumerate() {
            let k = self.surfaces[si].cells_per_side(s, self.mesh.k)?;
            let parts = self.cut_parts(s);
            for p in parts {
                let es = mesh_polygon(&p, &s.normal, si, part, k, diag).map_err(|_| {
                    SceneError::DegenerateElement {
                        surface: s.name.clone(),
                    }
                })?;
                part += 1;
                rho.extend(std::iter::repeat_n(s.rho, es.len()));
                emission.extend(std::iter::repeat_n(s.emission, es.len()));
                elements.extend(es);
            }
        }
        Ok(MeshedScene {
            name: self.name.clone(),
            surfaces,
            elements,
            rho,
            emission,
        })
    }
}

impl Scene {
    /// The number of elements [`Scene::mesh`] would make, without making them (for the
    /// memory check before any work); saturates instead of overflowing.
    pub fn element_count(&self) -> Result<usize, SceneError> {
        let surfaces = self.validate()?;
        let mut n = 0usize;
        for (si, s) in surfaces.iter().enumerate() {
            let k = self.surfaces[si].cells_per_side(s, self.mesh.k)?;
            let k2 = k.saturating_mul(k);
            let parts = self.cut_parts(s);
            for p in parts {
                let per = if is_parallelogram(&p) { 2 } else { p.len() - 2 };
                n = n.saturating_add(per.saturating_mul(k2));
            }
        }
        Ok(n)
    }
}

//! The surface-to-surface view-factor matrix of a scene, with occlusion by its other surfaces.
//!
//! For each ordered pair (i, j), i ≠ j, with both surfaces clipped to the front of each other
//! (as in [`super::view_factors`]):
//!
//! - **unoccluded pairs** (no other surface can cut a segment between them): F_ij by the exact
//!   polygon-to-polygon closed form of [`super`]. A surface k cannot block when it lies wholly
//!   behind (or in) the plane of i or of j, when i and j lie wholly on one closed side of k's
//!   plane, or when its bounding box misses the box of i ∪ j — sufficient conditions, checked
//!   in that order. A closed convex room has no occluded pair.
//! - **occluded pairs**: F_ij = (1/A_i) ∫_{A_i} F_{dA(p)→V_j(p)} dA_p, where V_j(p), the part of
//!   j that p sees, is computed exactly as convex pieces by radcol's visibility code
//!   ([`crate::radiosity::visibility::split_polygon`]: the shadows of the blocking surfaces
//!   cut out of j's polygon from p), and F_{dA→V} is Lambert's closed form on each piece
//!   ([`super::far::point_to_polygon`]). The integrand is continuous but has kinks where p
//!   crosses a penumbra boundary, so the outer integral is adaptive: collapsed Gauss product
//!   rules (order 5) on the fan of i, a triangle split into four while the rule and the sum over
//!   its children differ by more than [`OCCLUDED_TOL`] × its share of A_i (at most
//!   [`MAX_DEPTH`] levels). The estimated error of each such pair is reported.
//!
//! The matrix is then checked, not forced: reciprocity max |A_i F_ij − A_j F_ji| / max(A_i F_ij)
//! and closure Σ_j F_ij (1 for a closed scene) are reported as computed.

use super::far::point_to_polygon;
use super::{Polygon as VfPolygon, clip_front, polygon, view_factors};
use crate::collocation::Triangle;
use crate::geometry::{V3, cross, dot, norm, sub};
use crate::quadrature::gauss::gauss_legendre;
use crate::radiosity::scene::Polygon;
use crate::radiosity::visibility::{Occluder, split_polygon};
use rayon::prelude::*;

/// Absolute tolerance of the adaptive outer integral of an occluded pair, on F_ij.
pub const OCCLUDED_TOL: f64 = 1e-10;
/// Deepest subdivision of the adaptive outer integral.
pub const MAX_DEPTH: u32 = 9;

/// (i, j, estimated absolute error of F_ij) of a pair computed with occlusion.
pub type OccludedPair = (usize, usize, f64);

/// The matrix and its checks.
#[derive(Clone, Debug)]
pub struct Matrix {
    pub names: Vec<String>,
    pub areas: Vec<f64>,
    /// F\[i\]\[j\]: from surface i to surface j.
    pub f: Vec<Vec<f64>>,
    /// Pairs (i, j) computed with occlusion, and the estimated absolute error of F_ij.
    pub occluded: Vec<OccludedPair>,
}

impl Matrix {
    /// Σ_j F_ij per row.
    pub fn closure(&self) -> Vec<f64> {
        self.f.iter().map(|r| r.iter().sum()).collect()
    }
    /// max |A_i F_ij − A_j F_ji| / max_ij A_i F_ij.
    pub fn reciprocity(&self) -> f64 {
        let n = self.f.len();
        let mut worst: f64 = 0.0;
        let mut big: f64 = 0.0;
        for i in 0..n {
            for j in 0..n {
                big = big.max(self.areas[i] * self.f[i][j]);
                worst =
                    worst.max((self.areas[i] * self.f[i][j] - self.areas[j] * self.f[j][i]).abs());
            }
        }
        if big > 0.0 { worst / big } else { 0.0 }
    }
}

fn bbox(v: &[V3<f64>]) -> (V3<f64>, V3<f64>) {
    let mut lo = v[0];
    let mut hi = v[0];
    for p in v {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// Can surface `o` cut a segment from a point of `a` to a point of `b`? (false: surely not)
pub fn may_block(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>, o: &Polygon) -> bool {
    let size = {
        let (lo, hi) = bbox(&[a, b, &o.vertices].concat());
        norm(&sub(&hi, &lo))
    };
    let tol = 1e-12 * size;
    // wholly behind or in the plane of a (or of b): segments between the front parts stay in
    // front of it
    for (p, n) in [(a, na), (b, nb)] {
        if o.vertices.iter().all(|v| dot(&sub(v, &p[0]), n) <= tol) {
            return false;
        }
    }
    // a and b wholly on one closed side of o's plane
    let side: Vec<f64> = a
        .iter()
        .chain(b.iter())
        .map(|v| dot(&sub(v, &o.vertices[0]), &o.normal))
        .collect();
    if side.iter().all(|s| *s <= tol) || side.iter().all(|s| *s >= -tol) {
        return false;
    }
    let (lo, hi) = bbox(&[a, b].concat());
    let (olo, ohi) = bbox(&o.vertices);
    if (0..3).any(|k| ohi[k] < lo[k] - tol || olo[k] > hi[k] + tol) {
        return false;
    }
    true
}

/// F_{dA(p)→ visible part of b}, the visible pieces from radcol's visibility code.
fn seen(p: &V3<f64>, np: &V3<f64>, tri_b: &Triangle<f64>, b: &[V3<f64>], occ: &[Occluder]) -> f64 {
    let split = split_polygon(p, tri_b, b.to_vec(), occ);
    split
        .visible
        .iter()
        .map(|piece| point_to_polygon(p, np, piece).abs())
        .sum()
}

/// Order-5 collapsed Gauss rule of `seen` on a triangle.
fn rule(t: &[V3<f64>; 3], f: &impl Fn(&V3<f64>) -> f64) -> f64 {
    let g = gauss_legendre::<f64>(5);
    let e1 = sub(&t[1], &t[0]);
    let e2 = sub(&t[2], &t[1]);
    let jac = norm(&cross(&e1, &e2)) * 0.25;
    let mut s = 0.0;
    for (xs, ws) in g {
        let u = 0.5 * (1.0 + xs);
        for (xt, wt) in g {
            let v = 0.5 * (1.0 + xt);
            let p: V3<f64> = std::array::from_fn(|k| t[0][k] + u * e1[k] + u * v * e2[k]);
            s += ws * wt * u * jac * f(&p);
        }
    }
    s
}

fn mid(a: &V3<f64>, b: &V3<f64>) -> V3<f64> {
    std::array::from_fn(|k| 0.5 * (a[k] + b[k]))
}

/// Adaptive integral of f over t; returns (value, error estimate).
fn adaptive(
    t: &[V3<f64>; 3],
    f: &impl Fn(&V3<f64>) -> f64,
    whole: f64,
    tol: f64,
    depth: u32,
) -> (f64, f64) {
    let coarse = rule(t, f);
    let (m01, m12, m20) = (mid(&t[0], &t[1]), mid(&t[1], &t[2]), mid(&t[2], &t[0]));
    let kids = [
        [t[0], m01, m20],
        [m01, t[1], m12],
        [m20, m12, t[2]],
        [m01, m12, m20],
    ];
    let fine: f64 = kids.iter().map(|k| rule(k, f)).sum();
    let area = 0.5 * norm(&cross(&sub(&t[1], &t[0]), &sub(&t[2], &t[0])));
    let err = (fine - coarse).abs();
    if err <= tol * area / whole || depth >= MAX_DEPTH {
        return (fine, err);
    }
    kids.iter()
        .map(|k| adaptive(k, f, whole, tol, depth + 1))
        .fold((0.0, 0.0), |(v, e), (v2, e2)| (v + v2, e + e2))
}

/// A_i F_ij with occlusion by `occ`, and its estimated error (on A_i F_ij).
fn occluded_exchange(
    a: &[V3<f64>],
    na: &V3<f64>,
    b: &[V3<f64>],
    occ: &[Occluder],
    area_a: f64,
) -> (f64, f64) {
    let Ok(tri_b) = Triangle::from_vertices([b[0], b[1], b[2]]) else {
        return (0.0, 0.0);
    };
    let f = |p: &V3<f64>| seen(p, na, &tri_b, b, occ);
    let clipped_area: f64 = (1..a.len() - 1)
        .map(|k| 0.5 * norm(&cross(&sub(&a[k], &a[0]), &sub(&a[k + 1], &a[0]))))
        .sum();
    let mut v = 0.0;
    let mut e = 0.0;
    for k in 1..a.len() - 1 {
        let (vk, ek) = adaptive(
            &[a[0], a[k], a[k + 1]],
            &f,
            clipped_area,
            OCCLUDED_TOL * area_a,
            0,
        );
        v += vk;
        e += ek;
    }
    (v, e)
}

/// The view-factor matrix of validated scene surfaces (see the module docs). `visibility`
/// false treats every surface as transparent.
pub fn matrix(surfaces: &[Polygon], visibility: bool) -> Result<Matrix, super::ViewFactorError> {
    let n = surfaces.len();
    let polys: Vec<VfPolygon<f64>> = surfaces
        .iter()
        .map(|s| polygon::<f64>(&s.vertices, 'a'))
        .collect::<Result<_, _>>()?;
    let rows: Vec<(Vec<f64>, Vec<OccludedPair>)> = (0..n)
        .into_par_iter()
        .map(|i| {
            let mut row = vec![0.0; n];
            let mut occ_pairs = Vec::new();
            for j in 0..n {
                if i == j {
                    continue;
                }
                let (pi, pj) = (&polys[i], &polys[j]);
                let ca = clip_front(&pi.v, &pj.v[0], &pj.n);
                let cb = clip_front(&pj.v, &pi.v[0], &pi.n);
                if ca.is_empty() || cb.is_empty() {
                    continue;
                }
                let blockers: Vec<Occluder> = if visibility {
                    (0..n)
                        .filter(|&k| k != i && k != j)
                        .filter(|&k| may_block(&ca, &pi.n, &cb, &pj.n, &surfaces[k]))
                        .filter_map(|k| {
                            Occluder::new(surfaces[k].vertices.clone(), surfaces[k].normal).ok()
                        })
                        .collect()
                } else {
                    Vec::new()
                };
                if blockers.is_empty() {
                    row[j] = view_factors(&surfaces[i].vertices, &surfaces[j].vertices)
                        .map(|f| f.f_ab)
                        .unwrap_or(0.0);
                } else {
                    let (x, e) = occluded_exchange(&ca, &pi.n, &cb, &blockers, pi.area);
                    row[j] = x / pi.area;
                    occ_pairs.push((i, j, e / pi.area));
                }
            }
            (row, occ_pairs)
        })
        .collect();
    let mut f = Vec::with_capacity(n);
    let mut occluded = Vec::new();
    for (r, o) in rows {
        f.push(r);
        occluded.extend(o);
    }
    Ok(Matrix {
        names: surfaces
            .iter()
            .enumerate()
            .map(|(i, s)| {
                if s.name.is_empty() {
                    format!("#{i}")
                } else {
                    s.name.clone()
                }
            })
            .collect(),
        areas: polys.iter().map(|p| p.area).collect(),
        f,
        occluded,
    })
}

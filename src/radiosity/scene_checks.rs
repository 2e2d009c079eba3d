//! Checks of a scene file's surfaces beyond their shape (which [`super::scene`] checks):
//! magnitudes radcol can compute with, and polygons whose fan triangulation has no
//! zero-area triangle. Called from `Surface::validate`, so the Rust API (`Scene::mesh`) and
//! the command line refuse the same files with the same [`SceneError`].

use super::scene::SceneError;
use crate::geometry::{V3, cross, norm, sub};

/// Largest emission accepted in a scene: the radiosity b ≤ E_max / (1 − ρ_max) must stay
/// far inside f64's range.
pub const MAX_EMISSION: f64 = 1e250;
/// Largest coordinate magnitude accepted in a scene (squares of lengths and r⁴ of the
/// kernel stay inside f64's range at scale ~1 only after rescaling; a scene spans a range
/// of magnitudes, so its coordinates are bounded instead).
pub const MAX_COORDINATE: f64 = 1e100;
/// Smallest extent of a scene polygon (its largest vertex distance from its first vertex).
pub const MIN_SURFACE_SIZE: f64 = 1e-100;

/// Coordinates within ±[`MAX_COORDINATE`], emission ≤ [`MAX_EMISSION`] (finite, ≥ 0 and the
/// vertex count are checked by the caller).
pub fn magnitudes(surface: &str, vertices: &[V3<f64>], emission: f64) -> Result<(), SceneError> {
    let big = vertices
        .iter()
        .flatten()
        .fold(0.0f64, |m, c| m.max(c.abs()));
    if big > MAX_COORDINATE {
        return Err(SceneError::Magnitude {
            surface: surface.to_string(),
            what: "a vertex coordinate",
            value: big,
            limit: format!("|coordinate| ≤ {MAX_COORDINATE:e}; rescale the scene"),
        });
    }
    if emission > MAX_EMISSION {
        return Err(SceneError::Magnitude {
            surface: surface.to_string(),
            what: "emission",
            value: emission,
            limit: format!(
                "emission ≤ {MAX_EMISSION:e}, so that the radiosity stays finite; the solution is linear in E, so scale it"
            ),
        });
    }
    Ok(())
}

/// No vertex repeats its predecessor and none lies on the line through its neighbours (each
/// would give a zero-area triangle in the fan); `size` is the polygon's extent, at least
/// [`MIN_SURFACE_SIZE`].
pub fn corners(surface: &str, v: &[V3<f64>], size: f64) -> Result<(), SceneError> {
    if size < MIN_SURFACE_SIZE {
        return Err(SceneError::Magnitude {
            surface: surface.to_string(),
            what: "the polygon's size",
            value: size,
            limit: format!("at least {MIN_SURFACE_SIZE:e}; rescale the scene"),
        });
    }
    let m = v.len();
    for i in 0..m {
        let prev = &v[(i + m - 1) % m];
        if norm(&sub(&v[i], prev)) <= 1e-12 * size {
            return Err(SceneError::RepeatedVertex {
                surface: surface.to_string(),
                index: i,
            });
        }
    }
    for i in 0..m {
        let prev = &v[(i + m - 1) % m];
        let next = &v[(i + 1) % m];
        let turn = norm(&cross(&sub(&v[i], prev), &sub(next, &v[i])));
        if turn <= 1e-9 * size * size {
            return Err(SceneError::CollinearVertex {
                surface: surface.to_string(),
                index: i,
            });
        }
    }
    Ok(())
}

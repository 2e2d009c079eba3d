//! Hostile input through the Rust API of the paper's rectangle meshes (`radiosity::mesh`,
//! `radiosity::assemble_with`): the checked forms `try_mesh_grouped` and `try_assemble_with`
//! answer degenerate rectangles and intersecting surfaces with a typed error, never a panic.
//! The expected outcomes follow from the geometry alone (stated per case), not from radcol's
//! output.

use radcol::radiosity::{self, Diagonals, Error, Method, Rect};

fn rect(corner: [f64; 3], eu: [f64; 3], ev: [f64; 3], normal: [f64; 3]) -> Rect {
    Rect {
        corner,
        eu,
        ev,
        normal,
    }
}

fn floor() -> Rect {
    rect([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
}

#[test]
fn degenerate_rectangles_are_scene_errors() {
    // parallel edge vectors: every cell has zero area
    let flat = rect([0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    // a zero normal
    let unnormal = rect([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0; 3]);
    // a NaN in the corner
    let nan = rect(
        [f64::NAN, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    );
    for (r, want) in [(flat, "zero"), (unnormal, "normal"), (nan, "finite")] {
        let rs = [floor(), r];
        let e = radiosity::try_mesh_grouped(&rs, &[0, 1], 2, &[Diagonals::Main; 2])
            .expect_err("a degenerate rectangle is refused");
        assert!(matches!(e, Error::Scene(_)), "{e:?}");
        let text = e.to_string();
        assert!(text.contains("rectangle 1"), "names the rectangle: {text}");
        assert!(text.to_lowercase().contains(want), "says why: {text}");
    }
    // the valid pair meshes into 2·k² triangles per rectangle
    let ok = radiosity::try_mesh_grouped(&[floor()], &[0], 3, &[Diagonals::Main])
        .expect("a unit square meshes");
    assert_eq!(ok.len(), 18);
}

#[test]
fn a_centroid_inside_another_surface_is_an_assembly_error() {
    // A wall in the plane x = 1/2 that crosses the floor z = 0. With k = 1 its first
    // triangle has vertices at z = −1, −1, 2, so its centroid lies exactly on z = 0, at
    // (0.5, 7/12, 0): inside the floor's closed unit square, where the collocation integral
    // over the floor's elements is singular (the point is in the element's plane).
    let wall = rect(
        [0.5, 0.25, -1.0],
        [0.0, 0.5, 0.0],
        [0.0, 0.0, 3.0],
        [1.0, 0.0, 0.0],
    );
    let elems = radiosity::try_mesh_grouped(&[floor(), wall], &[0, 1], 1, &[Diagonals::Main; 2])
        .expect("both rectangles are valid");
    let c = elems[2].centroid;
    assert_eq!(
        c[2], 0.0,
        "the construction puts the centroid on the floor's plane"
    );
    for method in [Method::Analytic, Method::Closed] {
        let e = radiosity::try_assemble_with(&elems, method, None)
            .expect_err("an intersecting pair has no integral");
        assert!(matches!(e, Error::Assembly(_)), "{e:?}");
        assert!(e.to_string().contains("node 2"), "names the node: {e}");
        // the same answer on one and two threads
        let e1 = radiosity::with_threads(1, || radiosity::try_assemble_with(&elems, method, None));
        let e2 = radiosity::with_threads(2, || radiosity::try_assemble_with(&elems, method, None));
        assert_eq!(
            e1.unwrap_err().to_string(),
            e2.unwrap_err().to_string(),
            "the reported pair does not depend on the thread count"
        );
    }
    // without the crossing wall the floor assembles (its own pairs are 0: one plane)
    let floor_only =
        radiosity::try_mesh_grouped(&[floor()], &[0], 2, &[Diagonals::Main]).expect("valid");
    let m = radiosity::try_assemble_with(&floor_only, Method::Analytic, None).expect("no pair");
    assert!(m.iter().all(|&v| v == 0.0));
}

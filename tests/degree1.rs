//! Checks of degree-1 (piecewise linear, discontinuous) collocation, `radiosity::degree1`:
//! - closed cube, normals inward: every node sees the whole closed surface, so
//!   ∫_S G(t, q) dS_q = π (the view factors from a point of a convex enclosure sum to 1), and
//!   since Σ_b ℓ_b = 1 every row of the 3n×3n matrix sums to π;
//! - model 2 with u = z on S2 and u = 0 on S1: u is linear on every element, so it lies in the
//!   degree-1 space and the collocation solution of u − ½Ku = E is u at the nodes exactly; E
//!   at the nodes is computed independently (∫G u by `collocation::weighted`, the constant part
//!   analytic and the rest by adaptive Gauss), the system solved densely with faer;
//! - the Lagrange basis (ℓ_b(node_c) = δ_bc) and `interpolate` reproducing a linear function;
//! - the visibility hook: hidden pairs give 0, and an element given as two visible halves
//!   gives the same entries as the whole (additivity of the integral over a split).
//!
//! Measured (this commit): cube rows |Σ − π|/π ≤ 8.5e-16 (36 and 144 nodes); model 2 (n = 16,
//! 48 unknowns) |A u − Ku| ≤ 7.5e-16 of max|Ku|, max|b − u| ≤ 7.8e-16 of max|u|.

use faer::Mat;
use faer::linalg::solvers::Solve;
use radcol::collocation::{Phi, weighted};
use radcol::geometry::{V3, add, scale};
use radcol::paper::models::PAPER_PATTERN;
use radcol::radiosity::degree1::{
    Degree1Error, NODES, PairOverride, assemble, basis, interpolate, nodes,
};
use radcol::radiosity::{self, Diagonals, Element, Rect};
use std::f64::consts::PI;

fn cube(k: usize) -> Vec<Element> {
    let r = |corner: V3<f64>, eu: V3<f64>, ev: V3<f64>, normal: V3<f64>| Rect {
        corner,
        eu,
        ev,
        normal,
    };
    let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    let faces = vec![
        r([0.0; 3], x, y, z),
        r([0.0, 0.0, 1.0], x, y, [0.0, 0.0, -1.0]),
        r([0.0; 3], x, z, y),
        r([0.0, 1.0, 0.0], x, z, [0.0, -1.0, 0.0]),
        r([0.0; 3], y, z, x),
        r([1.0, 0.0, 0.0], y, z, [-1.0, 0.0, 0.0]),
    ];
    radiosity::mesh(&faces, k, &[Diagonals::Checker0; 6])
}

#[test]
fn closed_cube_rows_sum_to_pi() {
    for k in [1, 2] {
        let elems = cube(k);
        let a = assemble(&elems, None).unwrap();
        let dim = 3 * elems.len();
        let mut worst = 0.0f64;
        for row in a.chunks(dim) {
            let s: f64 = row.iter().sum();
            worst = worst.max((s - PI).abs() / PI);
        }
        println!(
            "cube k={k} ({} nodes): worst |Σ_row − π|/π = {worst:.2e}",
            dim
        );
        assert!(worst < 1e-13, "k = {k}: {worst:e}");
    }
}

#[test]
fn basis_is_lagrange_on_the_nodes_and_interpolation_reproduces_linear_functions() {
    for (c, l) in NODES.iter().enumerate() {
        let phi = basis(*l);
        for (b, v) in phi.iter().enumerate() {
            let want = if b == c { 1.0 } else { 0.0 };
            assert!((v - want).abs() < 1e-15, "ℓ_{b}(node {c}) = {v}");
        }
    }
    // u(q) = 1 + 2x − 3y + z, nodal values → interpolate at other points of each element,
    // compared with u itself there
    let elems = cube(1);
    let u = |q: &V3<f64>| 1.0 + 2.0 * q[0] - 3.0 * q[1] + q[2];
    let coeffs: Vec<f64> = elems
        .iter()
        .flat_map(|e| nodes(&e.tri).map(|t| u(&t)))
        .collect();
    for (j, e) in elems.iter().enumerate() {
        for l in [[1.0, 0.0, 0.0], [0.2, 0.3, 0.5], [0.0, 0.5, 0.5]] {
            let q = add(
                &add(&scale(&e.tri.v[0], &l[0]), &scale(&e.tri.v[1], &l[1])),
                &scale(&e.tri.v[2], &l[2]),
            );
            let got = interpolate(&elems, &coeffs, j, &q).unwrap();
            assert!(
                (got - u(&q)).abs() < 1e-13,
                "element {j}: {got} vs {}",
                u(&q)
            );
        }
    }
    // bad input: typed errors
    assert_eq!(
        interpolate(&elems, &coeffs[1..], 0, &elems[0].centroid),
        Err(Degree1Error::CoefficientCount {
            got: coeffs.len() - 1,
            want: coeffs.len()
        })
    );
    assert_eq!(
        interpolate(&elems, &coeffs, elems.len(), &elems[0].centroid),
        Err(Degree1Error::ElementIndex {
            index: elems.len(),
            len: elems.len()
        })
    );
    let off = add(&elems[0].centroid, &[0.0, 0.0, 0.5]);
    assert_eq!(
        interpolate(&elems, &coeffs, 0, &off),
        Err(Degree1Error::PointOffElement { element: 0 })
    );
    assert_eq!(
        interpolate(&elems, &coeffs, 0, &[f64::NAN, 0.0, 0.0]),
        Err(Degree1Error::PointOffElement { element: 0 })
    );
}

#[test]
fn model2_linear_solution_is_reproduced() {
    let rects = radcol::paper::models::model(2).unwrap();
    let elems = radiosity::mesh(&rects, 2, &PAPER_PATTERN);
    let n = elems.len();
    let dim = 3 * n;
    let u = |e: &Element, q: &V3<f64>| if e.surface == 1 { q[2] } else { 0.0 };
    let a = assemble(&elems, None).unwrap();
    // nodal values, and K u at the nodes by `weighted` (adaptive Gauss for the linear part)
    let mut unodes = vec![0.0; dim];
    let mut ku = vec![0.0; dim];
    for (i, ei) in elems.iter().enumerate() {
        for (a_, t) in nodes(&ei.tri).iter().enumerate() {
            unodes[3 * i + a_] = u(ei, t);
            ku[3 * i + a_] = elems
                .iter()
                .filter(|ej| ej.surface != ei.surface)
                .map(|ej| {
                    let f = ej.tri.v.map(|v| u(ej, &v));
                    weighted(t, &ei.tri.n, &ej.tri, &Phi::Linear(f)).unwrap()
                })
                .sum();
        }
    }
    // A u_nodes = K u at the nodes (u in the degree-1 space)
    let scale_ku = ku.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut worst_mv = 0.0f64;
    for r in 0..dim {
        let s: f64 = (0..dim).map(|c| a[r * dim + c] * unodes[c]).sum();
        worst_mv = worst_mv.max((s - ku[r]).abs() / scale_ku);
    }
    // solve (I − ½A) b = E, E = u − ½Ku (the paper's coefficient ρ/π = 1/2, docs/conventions.md §4)
    let m = Mat::<f64>::from_fn(dim, dim, |i, j| {
        (if i == j { 1.0 } else { 0.0 }) - 0.5 * a[i * dim + j]
    });
    let rhs = Mat::<f64>::from_fn(dim, 1, |i, _| unodes[i] - 0.5 * ku[i]);
    let x = m.partial_piv_lu().solve(&rhs);
    let umax = unodes.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = (0..dim)
        .map(|i| (x[(i, 0)] - unodes[i]).abs() / umax)
        .fold(0.0, f64::max);
    println!(
        "model 2, n = {n} ({dim} unknowns), u = z on S2: |A u − Ku|/max|Ku| = {worst_mv:.2e}, max|b − u|/max|u| = {worst:.2e}"
    );
    assert!(worst_mv < 1e-11, "{worst_mv:e}");
    assert!(worst < 1e-11, "{worst:e}");
}

#[test]
fn visibility_hook_hides_and_splits() {
    let elems = cube(1);
    let dim = 3 * elems.len();
    let full = assemble(&elems, None).unwrap();
    // element 0 hidden from every node; element 3 given as its two halves (median from v0)
    let halves = |e: &Element| {
        let m = scale(&add(&e.tri.v[1], &e.tri.v[2]), &0.5);
        vec![[e.tri.v[0], e.tri.v[1], m], [e.tri.v[0], m, e.tri.v[2]]]
    };
    let e3 = elems[3].clone();
    let hook = move |_t: &V3<f64>, _n: &V3<f64>, j: usize| match j {
        0 => Some(PairOverride::Hidden),
        3 => Some(PairOverride::Visible(halves(&e3))),
        5 => Some(PairOverride::Values([1.0, 2.0, 3.0])),
        _ => None,
    };
    let got = assemble(&elems, Some(&hook)).unwrap();
    for r in 0..dim {
        let surface_r = elems[r / 3].surface;
        for c in 0..dim {
            let (g, f) = (got[r * dim + c], full[r * dim + c]);
            let j = c / 3;
            if elems[j].surface == surface_r || j == 0 {
                assert_eq!(g, 0.0);
            } else if j == 5 {
                assert_eq!(g, [1.0, 2.0, 3.0][c % 3]);
            } else {
                assert!(
                    (g - f).abs() <= 1e-13 * f.abs().max(1e-3),
                    "({r},{c}): {g} vs {f}"
                );
            }
        }
    }
}

#[test]
fn intersecting_surfaces_are_a_typed_error() {
    // a node of one surface lying in the closed triangle of another surface's element
    let rects = vec![
        Rect {
            corner: [0.0; 3],
            eu: [1.0, 0.0, 0.0],
            ev: [0.0, 1.0, 0.0],
            normal: [0.0, 0.0, 1.0],
        },
        Rect {
            corner: [0.0; 3],
            eu: [1.0, 0.0, 0.0],
            ev: [0.0, 1.0, 0.0],
            normal: [0.0, 0.0, -1.0],
        },
    ];
    let elems = radiosity::mesh(&rects, 1, &[Diagonals::Main; 2]);
    let err = assemble(&elems, None).unwrap_err();
    assert!(matches!(err, Degree1Error::Pair { .. }), "{err}");
}

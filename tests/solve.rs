//! The collocation system solvers (radiosity::solve): LU and the contraction iteration against
//! each other, against closed-form solutions, and their errors.
//! Independent routes: a 2×2 system solved by Cramer's rule; a closed cube, where Nusselt's
//! identity ∫_S cos θ_p cos θ_q / r² dS_q = π (the whole hemisphere is seen) makes every row sum
//! of A equal π, so E ≡ 1 has the exact solution b ≡ 1/(1 − cπ); residuals ‖E − M b‖∞.

use radcol::radiosity::solve::{
    SolveError, contraction_norm, residual, solve_iterative, solve_lu, solve_lu_in_place,
};
use radcol::radiosity::{self, Diagonals, Method, Rect};

fn cube(l: f64) -> Vec<Rect> {
    let r = |corner: [f64; 3], eu: [f64; 3], ev: [f64; 3], normal: [f64; 3]| Rect {
        corner,
        eu,
        ev,
        normal,
    };
    vec![
        r([0.0; 3], [l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, 1.0]),
        r(
            [0.0, 0.0, l],
            [l, 0.0, 0.0],
            [0.0, l, 0.0],
            [0.0, 0.0, -1.0],
        ),
        r([0.0; 3], [l, 0.0, 0.0], [0.0, 0.0, l], [0.0, 1.0, 0.0]),
        r(
            [0.0, l, 0.0],
            [l, 0.0, 0.0],
            [0.0, 0.0, l],
            [0.0, -1.0, 0.0],
        ),
        r([0.0; 3], [0.0, l, 0.0], [0.0, 0.0, l], [1.0, 0.0, 0.0]),
        r(
            [l, 0.0, 0.0],
            [0.0, l, 0.0],
            [0.0, 0.0, l],
            [-1.0, 0.0, 0.0],
        ),
    ]
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn two_by_two_matches_cramers_rule() {
    let a = [0.0, 0.7, 0.4, 0.0];
    let c = [0.9, 0.5];
    let e = [1.0, -2.0];
    // M = [[1, −c₀a₀₁], [−c₁a₁₀, 1]], det = 1 − c₀c₁a₀₁a₁₀
    let det = 1.0 - c[0] * c[1] * a[1] * a[2];
    let want = [
        (e[0] + c[0] * a[1] * e[1]) / det,
        (e[1] + c[1] * a[2] * e[0]) / det,
    ];
    let lu = solve_lu(&a, &c, &e).unwrap();
    let it = solve_iterative(&a, &c, &e, 1e-15, 1000).unwrap();
    assert!(max_diff(&lu, &want) < 1e-15, "{lu:?} vs {want:?}");
    assert!(max_diff(&it.b, &want) < 1e-14, "{:?} vs {want:?}", it.b);
    assert!((it.norm - 0.63).abs() < 1e-15);
}

#[test]
fn closed_cube_has_row_sums_pi_and_the_constant_solution() {
    let rects = cube(100.0);
    let elems = radiosity::mesh(&rects, 3, &[Diagonals::Checker0; 6]);
    let n = elems.len();
    assert_eq!(n, 6 * 18);
    let a = radiosity::assemble(&elems, Method::Analytic);
    for (i, row) in a.chunks(n).enumerate() {
        let s: f64 = row.iter().sum();
        assert!(
            (s - std::f64::consts::PI).abs() < 1e-12,
            "row {i}: Σ_j A_ij = {s}"
        );
    }
    let c = vec![0.3; n];
    let e = vec![1.0; n];
    let exact = 1.0 / (1.0 - 0.3 * std::f64::consts::PI);
    let lu = solve_lu(&a, &c, &e).unwrap();
    let it = solve_iterative(&a, &c, &e, 1e-15, 10_000).unwrap();
    assert!(max_diff(&lu, &vec![exact; n]) < 1e-11 * exact);
    assert!(max_diff(&it.b, &vec![exact; n]) < 1e-11 * exact);
    assert!((contraction_norm(&a, &c) - 0.3 * std::f64::consts::PI).abs() < 1e-12);
}

/// Model 2 at n = 256, ρ/π = 1/2 and a varying right-hand side: both solvers agree to 1e-13
/// (relative to ‖b‖∞), the residuals are at rounding level, and the iteration's a-posteriori
/// bound holds at a loose tolerance (true error against LU ≤ bound).
#[test]
fn lu_and_iteration_agree_on_model2() {
    let rects = radcol::paper::models::model(2).unwrap();
    let elems = radiosity::mesh(&rects, 8, &radcol::paper::models::PAPER_PATTERN);
    let n = elems.len();
    let a = radiosity::assemble(&elems, Method::Analytic);
    let c = vec![0.5; n];
    let e: Vec<f64> = elems
        .iter()
        .map(|el| 1.0 + (el.centroid[0] / 37.0).sin() + el.centroid[2] / 200.0)
        .collect();
    let lu = solve_lu(&a, &c, &e).unwrap();
    let it = solve_iterative(&a, &c, &e, 1e-15, 10_000).unwrap();
    let size = lu.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let d = max_diff(&lu, &it.b);
    assert!(d < 1e-13 * size, "LU vs iteration: {d:e}");
    assert!(residual(&a, &c, &e, &lu).unwrap() < 1e-13 * size);
    assert!(residual(&a, &c, &e, &it.b).unwrap() < 1e-13 * size);
    assert!(it.norm < 1.0 && it.norm > 0.5, "‖K‖ = {}", it.norm);
    let loose = solve_iterative(&a, &c, &e, 1e-6, 10_000).unwrap();
    let true_err = max_diff(&loose.b, &lu);
    assert!(
        true_err <= loose.bound * (1.0 + 1e-9) + 1e-14 * size,
        "{true_err:e} > bound {:e}",
        loose.bound
    );
    assert!(loose.iterations < it.iterations);
}

#[test]
fn bad_systems_are_typed_errors() {
    // ‖K‖ = 1.5 ≥ 1: the iteration refuses, LU still solves (M = [[1, −1.5], [−1.5, 1]])
    let a = [0.0, 1.0, 1.0, 0.0];
    let e = [1.0, 1.0];
    let c = [1.5, 1.5];
    let err = solve_iterative(&a, &c, &e, 1e-14, 100).unwrap_err();
    assert_eq!(err, SolveError::NotContractive { norm: 1.5 });
    assert!(err.to_string().contains("not contractive"));
    let b = solve_lu(&a, &c, &e).unwrap();
    assert!(max_diff(&b, &[-2.0, -2.0]) < 1e-15);
    // c = 1: M = [[1, −1], [−1, 1]] is singular
    let err = solve_lu(&a, &[1.0, 1.0], &e).unwrap_err();
    assert!(matches!(err, SolveError::Singular { .. }), "{err:?}");
    assert!(err.to_string().contains("singular"));
    // dimensions
    let err = solve_lu(&a, &[0.5, 0.5, 0.5], &e).unwrap_err();
    assert!(matches!(err, SolveError::Dimension { .. }));
    assert!(err.to_string().contains("dimension mismatch"));
    assert!(matches!(
        solve_iterative(&a, &c, &[1.0], 1e-14, 10),
        Err(SolveError::Dimension { .. })
    ));
    // non-finite input
    let err = solve_lu(&[0.0, f64::NAN, 1.0, 0.0], &[0.5, 0.5], &e).unwrap_err();
    assert_eq!(
        err,
        SolveError::NonFinite {
            what: "A",
            index: 1
        }
    );
    assert!(matches!(
        solve_iterative(&a, &[0.5, 0.5], &[f64::INFINITY, 0.0], 1e-14, 10),
        Err(SolveError::NonFinite { what: "E", .. })
    ));
    // iteration budget
    let err = solve_iterative(&a, &[0.9, 0.9], &e, 1e-15, 3).unwrap_err();
    assert!(matches!(
        err,
        SolveError::NoConvergence { iterations: 3, .. }
    ));
    // the empty system
    assert_eq!(solve_lu(&[], &[], &[]).unwrap(), Vec::<f64>::new());
}

/// A system whose M has zeros on its diagonal (c_i A_ii = 1), so LU must pivot: the in-place
/// LU's solution has a residual at rounding level, computed independently from A (the
/// residual reads the original A, the solve overwrote its own copy).
#[test]
fn in_place_lu_pivots() {
    let n = 40;
    let mut rng = 0x1234_5678_u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut a: Vec<f64> = (0..n * n).map(|_| next() - 0.5).collect();
    let c: Vec<f64> = (0..n).map(|_| 0.5 + next()).collect();
    for i in 0..n {
        a[i * n + i] = 1.0 / c[i];
    }
    let e: Vec<f64> = (0..n).map(|_| next()).collect();
    let mut work = a.clone();
    let b = solve_lu_in_place(&mut work, &c, &e).unwrap();
    assert_ne!(work, a, "the factors overwrite the matrix");
    let size = b.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let r = residual(&a, &c, &e, &b).unwrap();
    assert!(r < 1e-12 * size.max(1.0), "residual {r:e}");
    assert_eq!(solve_lu(&a, &c, &e).unwrap(), b);
}

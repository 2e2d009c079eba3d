//! Exact polygon-to-polygon view factors (`radcol::viewfactor`) against independent routes:
//!
//! - the classical closed forms for rectangles from the heat-transfer literature
//!   (`radcol::verify::classical`: Howell's catalogue C-11 and C-14; Gross, Spindler & Hahne
//!   1981 for parallel rectangles at any offset; each its own textbook formula at 256 bits),
//!   with view-factor algebra for offsets of perpendicular ones;
//! - the edge-pair closed form against a Gauss–Legendre product rule of ln r² on separated
//!   edges;
//! - radcol's collocation integral (eq. 84, an independent analytic route) integrated over
//!   the emitter by Gauss quadrature: π A_A F_AB = ∫_A I(p, n_A, B) dA_p.

use radcol::collocation::{self, Triangle};
use radcol::precision::{Precision, Real};
use radcol::verify::classical::{
    parallel_general, parallel_opposed, perpendicular_common_edge, rect_x, rect_z,
};
use radcol::viewfactor::{self, ViewFactorError, edges, view_factors, view_factors_at};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

type M = rug::Float;

/// The f64 route on (a, b) and its relative error against the closed form for every edge pair
/// at 300 bits (`view_factors_at`, MPFR: the independent route).
fn against_300_bits(a: &[[f64; 3]], b: &[[f64; 3]]) -> (viewfactor::ViewFactors, f64, f64) {
    let f = view_factors(a, b).unwrap();
    let _g = Precision::set(300);
    let (x, _, _) = view_factors_at::<M>(a, b).unwrap();
    let x = x.to_f64();
    let e = rel(f.exchange, x);
    (f, x, e)
}

#[test]
fn unit_cube_opposite_and_adjacent_faces() {
    // the values, also Howell C-11 and C-14 with unit sides (checked below)
    let opp = 0.199_824_895_698_387_38;
    let adj = 0.200_043_776_075_403_16;
    assert!(rel(parallel_opposed(1.0, 1.0, 1.0), opp) < 2e-15);
    assert!(rel(perpendicular_common_edge(1.0, 1.0, 1.0), adj) < 2e-15);
    let bottom = rect_z([0.0, 1.0], [0.0, 1.0], 0.0, true);
    let top = rect_z([0.0, 1.0], [0.0, 1.0], 1.0, false);
    let f = view_factors(&bottom, &top).unwrap();
    assert!(rel(f.f_ab, opp) < 1e-14, "opposite {:e}", f.f_ab);
    assert!(rel(f.f_ba, opp) < 1e-14);
    // the wall x = 0 (normal +x) and the floor (normal +z) share the edge x = z = 0
    let wall = rect_x([0.0, 1.0], [0.0, 1.0], 0.0);
    let f = view_factors(&bottom, &wall).unwrap();
    assert!(
        rel(f.f_ab, adj) < 1e-14,
        "adjacent {:e} ({} bits)",
        f.f_ab,
        f.bits
    );
}

#[test]
fn parallel_rectangles_opposed_and_offset() {
    for &(a, b, c) in &[
        (1.0, 2.0, 0.5),
        (3.0, 0.2, 1.7),
        (10.0, 10.0, 0.1),
        (0.3, 0.4, 5.0),
    ] {
        let lo = rect_z([0.0, a], [0.0, b], 0.0, true);
        let hi = rect_z([0.0, a], [0.0, b], c, false);
        let want = parallel_opposed(a, b, c);
        // the two textbook forms agree with each other (both at 256 bits)
        let g = parallel_general([0.0, a], [0.0, b], [0.0, a], [0.0, b], c) / (a * b);
        assert!(rel(g, want) < 1e-15);
        let f = view_factors(&lo, &hi).unwrap();
        assert!(
            rel(f.f_ab, want) < 1e-13,
            "{a} {b} {c}: {:e} vs {want:e}",
            f.f_ab
        );
    }
    // offsets (partial overlap, no overlap)
    for &(x, y, xi, eta, c) in &[
        ([0.0, 1.0], [0.0, 1.0], [0.5, 2.0], [0.25, 1.5], 1.0),
        ([0.0, 1.0], [0.0, 2.0], [2.0, 3.0], [-1.0, 0.5], 0.7),
        ([-1.0, 1.0], [0.0, 0.5], [3.0, 4.0], [2.0, 2.5], 0.3),
    ] {
        let lo = rect_z(x, y, 0.0, true);
        let hi = rect_z(xi, eta, c, false);
        let want = parallel_general(x, y, xi, eta, c);
        let f = view_factors(&lo, &hi).unwrap();
        assert!(
            rel(f.exchange, want) < 1e-13,
            "{:e} vs {want:e}",
            f.exchange
        );
    }
}

#[test]
fn perpendicular_rectangles_shared_edge_and_gaps() {
    for &(w, h, l) in &[(1.0, 2.0, 1.0), (0.1, 3.0, 2.0), (5.0, 0.2, 0.5)] {
        let floor = rect_z([0.0, w], [0.0, l], 0.0, true);
        let wall = rect_x([0.0, l], [0.0, h], 0.0);
        let want = perpendicular_common_edge(w, h, l);
        let f = view_factors(&floor, &wall).unwrap();
        assert!(
            rel(f.f_ab, want) < 1e-13,
            "{w} {h} {l}: {:e} vs {want:e}",
            f.f_ab
        );
        // reciprocity against the formula with the roles swapped
        let back = perpendicular_common_edge(h, w, l);
        assert!(rel(f.f_ba, back) < 1e-13);
    }
    // a wall strip z ∈ [h1, h2] (a gap above the common edge), by algebra: F(0..h2) − F(0..h1)
    let (w, l, h1, h2) = (1.0, 1.5, 0.4, 1.3);
    let floor = rect_z([0.0, w], [0.0, l], 0.0, true);
    let strip = rect_x([0.0, l], [h1, h2], 0.0);
    let want = perpendicular_common_edge(w, h2, l) - perpendicular_common_edge(w, h1, l);
    let f = view_factors(&floor, &strip).unwrap();
    assert!(rel(f.f_ab, want) < 1e-13, "{:e} vs {want:e}", f.f_ab);
    // and a floor strip x ∈ [w1, w2] seeing the wall, by reciprocity and the same algebra
    let (w1, w2, h) = (0.3, 2.0, 0.8);
    let fstrip = rect_z([w1, w2], [0.0, l], 0.0, true);
    let wall = rect_x([0.0, l], [0.0, h], 0.0);
    let a_wall = l * h;
    let want = (perpendicular_common_edge(h, w2, l) - perpendicular_common_edge(h, w1, l)) * a_wall;
    let f = view_factors(&fstrip, &wall).unwrap();
    assert!(
        rel(f.exchange, want) < 1e-13,
        "{:e} vs {want:e}",
        f.exchange
    );
}

/// Gauss–Legendre nodes on [0, 1] (Golub–Welsch would do; Newton on P_n is enough here).
fn gl01(n: usize) -> Vec<(f64, f64)> {
    radcol::quadrature::gauss::gauss_legendre::<f64>(n)
        .iter()
        .map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w))
        .collect()
}

#[test]
fn edge_pair_matches_a_product_rule_on_separated_edges() {
    let cases: [[[f64; 3]; 4]; 4] = [
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.2, 0.0],
            [0.3, 1.0, 0.7],
            [-0.5, 1.4, 1.1],
        ],
        [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, 0.5],
            [2.0, 1.0, 0.5],
        ], // parallel
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, 3.0, 0.0],
        ], // coplanar
        [
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 1.0],
            [3.0, 0.0, 1.0],
            [3.0, 2.0, -1.0],
        ],
    ];
    let g = gl01(48);
    for c in &cases {
        let e = edges::edge_pair(&c[0], &c[1], &c[2], &c[3]);
        let ea = [c[1][0] - c[0][0], c[1][1] - c[0][1], c[1][2] - c[0][2]];
        let eb = [c[3][0] - c[2][0], c[3][1] - c[2][1], c[3][2] - c[2][2]];
        let dotab = ea[0] * eb[0] + ea[1] * eb[1] + ea[2] * eb[2];
        let mut q = 0.0;
        for (s, ws) in &g {
            for (t, wt) in &g {
                let r2: f64 = (0..3)
                    .map(|k| {
                        let d = c[0][k] + s * ea[k] - c[2][k] - t * eb[k];
                        d * d
                    })
                    .sum();
                q += ws * wt * r2.ln();
            }
        }
        q *= dotab;
        assert!(
            (e.value - q).abs() < 1e-13 * q.abs().max(1.0),
            "{:e} vs {q:e}",
            e.value
        );
    }
}

/// π A_A F_AB = ∫_A I(p, n_A, B) dA_p, A and B axis rectangles fanned into triangles; the
/// emitter rectangle by a tensor Gauss rule graded (x = u⁴, y a smoothstep) toward the edge x = 0 of A.
fn by_collocation(a: &[[f64; 3]], na: [f64; 3], b: &[[f64; 3]], n: usize) -> f64 {
    let tris: Vec<Triangle<f64>> = (1..b.len() - 1)
        .map(|k| Triangle::from_vertices([b[0], b[k], b[k + 1]]).unwrap())
        .collect();
    let e1 = [a[1][0] - a[0][0], a[1][1] - a[0][1], a[1][2] - a[0][2]];
    let e2 = [a[3][0] - a[0][0], a[3][1] - a[0][1], a[3][2] - a[0][2]];
    let area =
        (e1.iter().map(|x| x * x).sum::<f64>() * e2.iter().map(|x| x * x).sum::<f64>()).sqrt();
    let g = gl01(n);
    let mut s = 0.0;
    for (u, wu) in &g {
        for (t, wt) in &g {
            // graded toward the edge x = 0 of A (x = u⁴, dx = 4u³ du) and toward both ends
            // in y (quintic smoothstep, dy = 30 t²(1−t)² dt), where the shared edge ends
            let (x, y) = (u.powi(4), t.powi(3) * (10.0 - 15.0 * t + 6.0 * t * t));
            let w = wu * wt * 4.0 * u.powi(3) * 30.0 * t * t * (1.0 - t) * (1.0 - t);
            let p = [
                a[0][0] + x * e1[0] + y * e2[0],
                a[0][1] + x * e1[1] + y * e2[1],
                a[0][2] + x * e1[2] + y * e2[2],
            ];
            let i: f64 = tris
                .iter()
                .map(|tr| {
                    collocation::integral(&p, &na, tr).unwrap_or_else(|e| panic!("{e} at {p:?}"))
                })
                .sum();
            s += w * i;
        }
    }
    s * area / PI
}

#[test]
fn agrees_with_the_collocation_integral_over_the_emitter() {
    // separated, tilted pair
    let a = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    // o, o + e2, o + e1 + e2, o + e1 with e1 = (1, 0.1, −0.2), e2 = (−0.1, 1.2, 0.6): normal
    // −e1 × e2 = (−0.3, 0.58, −1.21), toward A
    let b = vec![
        [0.2, -0.3, 1.0],
        [0.1, 0.9, 1.6],
        [1.1, 1.0, 1.4],
        [1.2, -0.2, 0.8],
    ];
    let f = view_factors(&a, &b).unwrap();
    let q = by_collocation(&a, [0.0, 0.0, 1.0], &b, 24);
    assert!(rel(f.exchange, q) < 1e-12, "{:e} vs {q:e}", f.exchange);
    // shared edge (floor and wall of the unit cube), graded toward the shared edge x = 0
    let wall = rect_x([0.0, 1.0], [0.0, 1.0], 0.0);
    let floor = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let f = view_factors(&floor, &wall).unwrap();
    let q = by_collocation(&floor, [0.0, 0.0, 1.0], &wall, 40);
    // measured: 8.8e-14 (the graded rule's own error dominates)
    assert!(rel(f.exchange, q) < 1e-12, "{:e} vs {q:e}", f.exchange);
}

#[test]
fn multiple_precision_agrees_and_is_generic() {
    let bottom = rect_z([0.0, 1.0], [0.0, 1.0], 0.0, true);
    let wall = rect_x([0.0, 1.0], [0.0, 1.0], 0.0);
    let _g = Precision::set(200);
    let (x, aa, _) = view_factors_at::<rug::Float>(&bottom, &wall).unwrap();
    let f = (x / aa).to_f64();
    assert!(rel(f, 0.200_043_776_075_403_16) < 1e-16, "{f:e}");
}

#[test]
fn clipping_and_bad_input() {
    // B half behind A's plane: only its front half counts (the collocation integral's rule)
    let floor = rect_z([0.0, 1.0], [0.0, 1.0], 0.0, true);
    let through = rect_x([0.0, 1.0], [-1.0, 1.0], 2.0);
    let front = rect_x([0.0, 1.0], [0.0, 1.0], 2.0);
    // the wall at x = 2 faces +x, away from the floor's x < 2 side: F = 0
    assert_eq!(view_factors(&floor, &through).unwrap().exchange, 0.0);
    // flipped (facing −x), the clipped wall equals its upper half
    let mut t = through.clone();
    t.reverse();
    let mut fr = front.clone();
    fr.reverse();
    let a = view_factors(&floor, &t).unwrap().exchange;
    let b = view_factors(&floor, &fr).unwrap().exchange;
    assert!(rel(a, b) < 1e-14, "{a:e} vs {b:e}");
    assert!(b > 0.0);
    assert!(matches!(
        view_factors(&floor[..2], &front),
        Err(ViewFactorError::TooFewVertices { which: 'a', n: 2 })
    ));
    let dart = vec![
        [0.0, 0.0, 1.0],
        [0.5, 1.0, 1.0],
        [0.0, 2.0, 1.0],
        [2.0, 1.0, 1.0],
    ];
    assert!(matches!(
        view_factors(&floor, &dart),
        Err(ViewFactorError::NotConvex { which: 'b' })
    ));
    let warped = vec![
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 1.3],
        [0.0, 1.0, 1.0],
    ];
    assert!(matches!(
        view_factors(&floor, &warped),
        Err(ViewFactorError::NotPlanar { .. })
    ));
    let line = vec![[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [2.0, 0.0, 1.0]];
    assert!(matches!(
        view_factors(&floor, &line),
        Err(ViewFactorError::Degenerate { .. })
    ));
    let nan = vec![[0.0, 0.0, 1.0], [f64::NAN, 0.0, 1.0], [2.0, 1.0, 1.0]];
    assert!(matches!(
        view_factors(&floor, &nan),
        Err(ViewFactorError::NonFinite { .. })
    ));
    let _ = viewfactor::F64_TOLERANCE;
}

/// The f64 routes (closed form, Gauss over the exact inner integral, Lambert over the
/// emitter, each where it is chosen) against the closed form for every edge pair at 300 bits,
/// on random triangle pairs from touching distance to 30 sizes apart.
#[test]
fn f64_routes_agree_with_the_multiple_precision_closed_form() {
    let mut rng = radcol::verify::rng::SplitMix64::new(0x7f_0a_c7);
    let mut worst: f64 = 0.0;
    for k in 0..60 {
        let dz = [0.05, 0.3, 1.0, 3.0, 10.0, 30.0][k % 6];
        let a = vec![
            [rng.range(0.0, 1.0), rng.range(0.0, 1.0), 0.0],
            [rng.range(1.0, 2.0), rng.range(0.0, 1.0), 0.0],
            [rng.range(0.0, 1.0), rng.range(1.0, 2.0), 0.0],
        ];
        let mut b = vec![
            [
                rng.range(0.0, 1.0),
                rng.range(0.0, 1.0),
                dz + rng.range(0.0, 1.0),
            ],
            [
                rng.range(0.0, 1.0),
                rng.range(1.0, 2.0),
                dz + rng.range(0.0, 1.0),
            ],
            [
                rng.range(1.0, 2.0),
                rng.range(0.0, 1.0),
                dz + rng.range(0.0, 1.0),
            ],
        ];
        // B's normal toward A (z component < 0)
        let (u, v) = (
            [b[1][0] - b[0][0], b[1][1] - b[0][1]],
            [b[2][0] - b[0][0], b[2][1] - b[0][1]],
        );
        if u[0] * v[1] - u[1] * v[0] > 0.0 {
            b.reverse();
        }
        let (f, x, e) = against_300_bits(&a, &b);
        worst = worst.max(e);
        assert!(
            e < 1e-13,
            "dz {dz}: {:e} vs {x:e} ({} bits)",
            f.exchange,
            f.bits
        );
    }
    assert!(
        worst > 0.0,
        "the comparison saw no rounding at all: not a comparison"
    );
}

#[test]
fn hard_geometry_shared_vertex_thin_nearly_coplanar() {
    let check = |a: &[[f64; 3]], b: &[[f64; 3]], what: &str| {
        let (f, x, e) = against_300_bits(a, b);
        assert!(e < 1e-13, "{what}: {:e} vs {x:e}", f.exchange);
        assert!(f.exchange > 0.0, "{what}");
    };
    // two triangles meeting at one vertex, at an angle
    check(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0.0, 0.0, 0.0], [-0.3, 0.2, 1.0], [0.6, -0.4, 1.0]],
        "shared vertex",
    );
    // a sliver 1e-6 wide facing a unit square
    check(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        &[[0.2, 0.5, 0.7], [0.2, 0.500001, 0.7], [0.9, 0.5, 0.7]],
        "thin",
    );
    // nearly coplanar: a unit square and its neighbour along x = 1 hinged up by 1e-3 rad,
    // and the same neighbour with a gap of 0.1
    let h = 1e-3f64.sin();
    let square = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    check(
        &square,
        &[
            [1.0, 0.0, 0.0],
            [2.0, 0.0, h],
            [2.0, 1.0, h],
            [1.0, 1.0, 0.0],
        ],
        "nearly coplanar, shared edge",
    );
    check(
        &square,
        &[
            [1.1, 0.0, 0.1 * h],
            [2.1, 0.0, 1.1 * h],
            [2.1, 1.0, 1.1 * h],
            [1.1, 1.0, 0.1 * h],
        ],
        "nearly coplanar, gap",
    );
}

#[test]
fn flat_clausen_matches_the_generic_one() {
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        let th = -13.0 + 26.0 * k as f64 / 1999.0;
        let a = viewfactor::clausen::cl2(th);
        let _g = Precision::set(200);
        let b = radcol::special::cl2(&M::from_f64(th)).to_f64();
        worst = worst.max((a - b).abs());
    }
    // absolute: the reduction mod 2π in f64 costs ~ulp(13)·|ln|2 sin(θ/2)||
    assert!(worst < 1e-14, "{worst:e}");
}

/// The branch-free ln and atan2 of the f64 Gauss route (four lanes with AVX2 where the CPU has
/// it) against the standard library's, over 40 binades and every quadrant of [0, π].
#[test]
fn lane_ln_and_atan2_match_the_standard_library() {
    let mut rng = radcol::verify::rng::SplitMix64::new(0x1a_4e5);
    let (mut worst_ln, mut worst_at): (f64, f64) = (0.0, 0.0);
    for _ in 0..20_000 {
        let x: [f64; 4] = std::array::from_fn(|_| rng.log_range(1e-20, 1e20));
        let y: [f64; 4] = std::array::from_fn(|_| rng.log_range(1e-12, 1e3));
        let xa: [f64; 4] =
            std::array::from_fn(|_| rng.range(-1.0, 1.0) * rng.log_range(1e-12, 1e3));
        let (l, a) = viewfactor::lanes::ln_atan2_4(x, y, xa);
        for k in 0..4 {
            // ln: error relative to max(|ln x|, 1) (near x = 1 the absolute error is what counts)
            let want = x[k].ln();
            worst_ln = worst_ln.max((l[k] - want).abs() / want.abs().max(1.0) / f64::EPSILON);
            let want = y[k].atan2(xa[k]);
            worst_at = worst_at.max((a[k] - want).abs() / want.abs() / f64::EPSILON);
        }
    }
    assert!(worst_ln <= 2.0, "ln: {worst_ln} ε");
    assert!(worst_at <= 2.0, "atan2: {worst_at} ε");
    assert!(
        worst_ln > 0.0 && worst_at > 0.0,
        "no rounding seen: not a comparison"
    );
}

/// `lanes::atan2_ratio` (atan2(y, x)/y with one division, the far route's θ_k/|c_k|) against
/// the standard library's atan2 divided by y, over every quadrant and both reductions.
#[test]
fn atan2_ratio_matches_std() {
    let mut rng = radcol::verify::rng::SplitMix64::new(0xa7a2);
    let mut worst: f64 = 0.0;
    let mut seen = 0;
    for _ in 0..20_000 {
        let scale = rng.log_range(1e-12, 1e12);
        let y: [f64; 4] = std::array::from_fn(|_| scale * rng.log_range(1e-6, 1e3));
        let x: [f64; 4] =
            std::array::from_fn(|_| scale * rng.range(-1.0, 1.0) * rng.log_range(1e-6, 1e3));
        let q = viewfactor::lanes::atan2_ratio_4(y, x);
        if q[0].is_nan() {
            continue;
        }
        seen += 1;
        for k in 0..4 {
            let want = y[k].atan2(x[k]) / y[k];
            worst = worst.max((q[k] - want).abs() / want.abs() / f64::EPSILON);
        }
    }
    assert!(seen > 10_000, "{seen} groups in range");
    assert!(worst <= 4.0, "atan2_ratio: {worst} ε");
    assert!(worst > 0.0, "no rounding seen: not a comparison");
}

/// `lanes::half_angle_ratio` (θ/|R₀ × R₁| from tan(θ/2) and a polynomial, the far route's
/// θ_k/|c_k| where every lane's edge subtends at most 67°) against MPFR at 160 bits:
/// atan2(|R₀ × R₁|, R₀·R₁)/|R₀ × R₁| from the exact inputs (an independent atan2). Vectors at
/// scales 1e-12…1e12, angles from 1e-9 rad to beyond the range (those lanes must come back NaN,
/// so that the kernel takes its other path).
#[test]
fn half_angle_ratio_matches_mpfr() {
    use rug::Float;
    let mut rng = radcol::verify::rng::SplitMix64::new(0x4a1f);
    let (mut worst, mut seen, mut beyond): (f64, usize, usize) = (0.0, 0, 0);
    let reference = |r0: &[f64; 3], r1: &[f64; 3]| -> f64 {
        let f = |x: f64| Float::with_val(160, x);
        let (a, b) = (r0.map(f), r1.map(f));
        let c = [
            Float::with_val(160, &a[1] * &b[2]) - Float::with_val(160, &a[2] * &b[1]),
            Float::with_val(160, &a[2] * &b[0]) - Float::with_val(160, &a[0] * &b[2]),
            Float::with_val(160, &a[0] * &b[1]) - Float::with_val(160, &a[1] * &b[0]),
        ];
        let cn = (Float::with_val(160, &c[0] * &c[0])
            + Float::with_val(160, &c[1] * &c[1])
            + Float::with_val(160, &c[2] * &c[2]))
        .sqrt();
        let d = Float::with_val(160, &a[0] * &b[0])
            + Float::with_val(160, &a[1] * &b[1])
            + Float::with_val(160, &a[2] * &b[2]);
        (cn.clone().atan2(&d) / cn).to_f64()
    };
    for _ in 0..5000 {
        let scale = rng.log_range(1e-12, 1e12);
        let mut r0 = [[0.0; 3]; 4];
        let mut r1 = [[0.0; 3]; 4];
        for k in 0..4 {
            let u = rng.dir();
            // a direction at angle θ from u, θ log-uniform in 1e-9…1.4 rad (80°)
            let th = rng.log_range(1e-9, 1.4);
            let w = rng.dir();
            let wu: f64 = (0..3).map(|i| w[i] * u[i]).sum();
            let p: [f64; 3] = std::array::from_fn(|i| w[i] - wu * u[i]);
            let pn = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            let v: [f64; 3] = std::array::from_fn(|i| th.cos() * u[i] + th.sin() * p[i] / pn);
            let (l0, l1) = (
                scale * rng.log_range(0.1, 10.0),
                scale * rng.log_range(0.1, 10.0),
            );
            r0[k] = u.map(|x| l0 * x);
            r1[k] = v.map(|x| l1 * x);
        }
        let q = viewfactor::lanes::half_angle_ratio_4(r0, r1);
        if q[0].is_nan() {
            assert!(q.iter().all(|x| x.is_nan()), "{q:?}");
            beyond += 1;
            continue;
        }
        seen += 1;
        for k in 0..4 {
            let want = reference(&r0[k], &r1[k]);
            worst = worst.max((q[k] - want).abs() / want.abs() / f64::EPSILON);
        }
    }
    assert!(
        seen > 1000 && beyond > 100,
        "{seen} groups in range, {beyond} beyond"
    );
    assert!(worst <= 4.0, "half_angle_ratio: {worst} ε");
    assert!(worst > 0.0, "no rounding seen: not a comparison");
}

/// The f64 route (Gauss along edges, the closed form for touching edges, Lambert or MPFR
/// where its error scale asks) against the closed form for every edge pair at 300 bits, on
/// random triangles and quadrilaterals in random orientations, from 0.05 to 20 sizes apart.
#[test]
fn f64_route_agrees_with_300_bits_on_random_polygons_in_any_orientation() {
    use radcol::verify::rng::place_facing;
    let mut rng = radcol::verify::rng::SplitMix64::new(0x0c_7a_11);
    let (mut worst, mut tried, mut mpfr) = (0.0f64, 0, 0);
    while tried < 80 {
        let ka = 3 + rng.below(2);
        let kb = 3 + rng.below(2);
        let a: Vec<[f64; 3]> = rng
            .convex_polygon(ka)
            .iter()
            .map(|p| [p[0], p[1], 0.0])
            .collect();
        // B: in the plane spanned by a random orthonormal pair (u, v), moved off by a random
        // vector; only pairs wholly in front of each other, B's normal toward A
        let Some(frame) = rng.plane_frame() else {
            continue;
        };
        let s = rng.log_range(0.2, 3.0);
        let dist = rng.log_range(0.05, 20.0);
        let off = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), dist];
        let Some(b) = place_facing(&a, &rng.convex_polygon(kb), frame, s, off) else {
            continue;
        };
        tried += 1;
        let (f, x, e) = against_300_bits(&a, &b);
        if f.bits > 53 {
            mpfr += 1;
        }
        worst = worst.max(e);
        assert!(
            e < 1e-13,
            "{a:?} {b:?}: {:e} vs {x:e} ({} bits)",
            f.exchange,
            f.bits
        );
    }
    eprintln!("random polygons: worst relative error {worst:.1e}, {mpfr} of {tried} took MPFR");
    assert!(worst > 0.0, "no rounding seen: not a comparison");
}

//! The test solutions' emission integrals ∫_S G u dS (paper::testsol), each against an
//! independent route:
//! - a 2-D composite Gauss–Legendre tensor rule on G itself (kernel_g, no closed form inside),
//!   panels graded geometrically toward the singular edge of u's support and toward p's foot;
//! - for β = 0 (u = const on a rectangle) the analytic collocation integrals over its two
//!   triangles (collocation::integral), for β = 1 (u linear) collocation::weighted;
//! - the wall's shadow in model 3 by brute-force segment–rectangle intersection.
//!
//! The claimed accuracy is 1e-10 relative to ∫ G u. Measured: every tensor-rule and analytic
//! comparison here agrees to < 1e-14 except p = (100, 1e-3, 0) at 3.5e-13, where the tensor
//! rule itself moves by 1e-13 between 16 and 30 points per panel.

use radcol::collocation::{self, Phi, Triangle, kernel_g};
use radcol::geometry::V3;
use radcol::paper::model3::{self, segment_hits_rect, shadow_edge};
use radcol::paper::testsol::{self, Profile, TestSolError};
use radcol::quadrature::gauss::gauss_legendre;
use radcol::radiosity::{self, Diagonals};

/// Panel ends on [lo, hi]: graded toward `sing` (u's singular endpoint) down to 2⁻⁶⁰ of the
/// length, and toward `foot` on the scale `h` (both sides), 2^k h for k = −8..24.
fn panels(lo: f64, hi: f64, sing: Option<f64>, foot: f64, h: f64) -> Vec<f64> {
    let mut p = vec![lo, hi, foot];
    if let Some(s) = sing {
        for k in 0..60 {
            p.push(s + (hi - s) * 0.5f64.powi(k));
        }
    }
    for k in -8..=24 {
        let g = h * 2f64.powi(k);
        p.push(foot - g);
        p.push(foot + g);
    }
    p.retain(|x| *x >= lo && *x <= hi);
    p.sort_by(f64::total_cmp);
    p.dedup();
    p
}

/// ∫∫ G(p, q(a,s)) u(s) da ds by 16-point Gauss on every tensor panel.
fn tensor(
    p: &V3<f64>,
    np: &V3<f64>,
    q: impl Fn(f64, f64) -> V3<f64>,
    nq: &V3<f64>,
    a_panels: &[f64],
    s_panels: &[f64],
    u: impl Fn(f64) -> f64,
) -> f64 {
    let g = gauss_legendre::<f64>(16);
    let mut total = 0.0;
    for sw in s_panels.windows(2) {
        let (sm, sh) = (0.5 * (sw[0] + sw[1]), 0.5 * (sw[1] - sw[0]));
        for (xs, ws) in g {
            let s = sm + sh * xs;
            let us = u(s);
            if us == 0.0 {
                continue;
            }
            let mut inner = 0.0;
            for aw in a_panels.windows(2) {
                let (am, ah) = (0.5 * (aw[0] + aw[1]), 0.5 * (aw[1] - aw[0]));
                let mut part = 0.0;
                for (xa, wa) in g {
                    part += wa * kernel_g(p, np, &q(am + ah * xa, s), nq);
                }
                inner += part * ah;
            }
            total += ws * sh * us * inner;
        }
    }
    total
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Points of S1 in model 2: nodes of the k = 16 mesh nearest the shared edge, and points much
/// nearer the edge (y down to 1e-3).
fn model2_points() -> Vec<V3<f64>> {
    let mut pts = Vec::new();
    let rects = radcol::paper::models::model(2).unwrap();
    let elems = radiosity::mesh(&rects, 16, &[Diagonals::Main, Diagonals::Checker0]);
    for e in elems.iter().filter(|e| e.rect == 0).take(5) {
        pts.push(e.centroid);
    }
    for (x, y) in [
        (100.0, 1e-3),
        (3.0, 0.05),
        (199.0, 0.7),
        (57.3, 31.0),
        (150.0, 99.0),
    ] {
        pts.push([x, y, 0.0]);
    }
    pts
}

#[test]
fn model2_matches_the_2d_tensor_rule() {
    let np = [0.0, 0.0, 1.0];
    let nq = [0.0, 1.0, 0.0];
    for beta in [0.5, 0.9] {
        let sol = testsol::model2(beta);
        for p in model2_points() {
            let got = sol.ku(&p, &np).unwrap();
            let (x, y) = (p[0], p[1]);
            let want = tensor(
                &p,
                &np,
                |a, s| [a, 0.0, s],
                &nq,
                &panels(0.0, 200.0, None, x, y),
                &panels(0.0, 200.0, Some(0.0), 0.0, y),
                |s| s.powf(beta),
            );
            let r = rel(got, want);
            assert!(
                r < 1e-10,
                "β={beta} p={p:?}: {got:e} vs {want:e} (rel {r:e})"
            );
        }
    }
}

#[test]
fn model2_constant_and_linear_u_match_the_analytic_collocation_integrals() {
    // S2 = [0,200]×{0}×[0,200] as two triangles, normal (0,1,0)
    let nq = [0.0, 1.0, 0.0];
    let v = [
        [0.0, 0.0, 0.0],
        [200.0, 0.0, 0.0],
        [200.0, 0.0, 200.0],
        [0.0, 0.0, 200.0],
    ];
    let tris = [
        Triangle::with_normal([v[0], v[1], v[2]], &nq).unwrap(),
        Triangle::with_normal([v[0], v[2], v[3]], &nq).unwrap(),
    ];
    let np = [0.0, 0.0, 1.0];
    for p in model2_points() {
        let sol0 = testsol::model2(0.0);
        let got = sol0.ku(&p, &np).unwrap();
        let want: f64 = tris
            .iter()
            .map(|t| collocation::integral(&p, &np, t).unwrap())
            .sum();
        assert!(rel(got, want) < 1e-12, "β=0 p={p:?}: {got:e} vs {want:e}");
        if p[1] < 0.5 {
            continue; // collocation::weighted's adaptive rule stops at depth 14 near the edge
        }
        let sol1 = testsol::model2(1.0);
        let got = sol1.ku(&p, &np).unwrap();
        let want: f64 = tris
            .iter()
            .map(|t| {
                let phi = Phi::Linear([t.v[0][2], t.v[1][2], t.v[2][2]]);
                collocation::weighted(&p, &np, t, &phi).unwrap()
            })
            .sum();
        assert!(rel(got, want) < 1e-10, "β=1 p={p:?}: {got:e} vs {want:e}");
    }
}

/// Model 3: nodes on S1 and S3 (the only ones that see u's support) against the tensor rule,
/// uniform and discontinuity meshing; γ = 0, β = 0 against the analytic integral.
#[test]
fn model3_matches_the_2d_tensor_rule_and_the_analytic_integral() {
    let nq = [0.0, 1.0, 0.0];
    for disc in [false, true] {
        let sol = testsol::model3(disc);
        let elems = model3::mesh3(2, disc, Diagonals::Main);
        let mut checked = 0;
        for e in &elems {
            let (p, np) = (e.centroid, e.tri.n);
            let got = sol.ku(&p, &np).unwrap();
            if e.rect == 1 || e.rect >= 3 {
                // S2 (behind S4) and S4 itself (coplanar): nothing
                assert_eq!(got, 0.0, "rect {}", e.rect);
                continue;
            }
            let want = tensor(
                &p,
                &np,
                |a, s| [s, 0.0, a],
                &nq,
                &panels(0.0, 280.0, None, p[2], p[1]),
                &panels(240.0, 400.0, Some(240.0), p[0], p[1]),
                |s| sol.profile.at(s),
            );
            assert!(rel(got, want) < 1e-10, "p={p:?}: {got:e} vs {want:e}");
            checked += 1;
        }
        assert_eq!(checked, 16);
    }
    // γ = 0, β = 0: u = 1 on [240,400]×[0,280] of S4
    let mut sol = testsol::model3(true);
    sol.profile = Profile {
        beta: 0.0,
        gamma: 0.0,
        d: 240.0,
    };
    let v = [
        [240.0, 0.0, 0.0],
        [400.0, 0.0, 0.0],
        [400.0, 0.0, 280.0],
        [240.0, 0.0, 280.0],
    ];
    let tris = [
        Triangle::with_normal([v[0], v[1], v[2]], &nq).unwrap(),
        Triangle::with_normal([v[0], v[2], v[3]], &nq).unwrap(),
    ];
    for (p, np) in [
        ([10.0, 240.0, 17.0], [0.0, -1.0, 0.0]),
        ([119.0, 240.0, 270.0], [0.0, -1.0, 0.0]),
        ([60.0, 120.0, 140.0], [0.0, -1.0, 0.0]),
    ] {
        let got = sol.ku(&p, &np).unwrap();
        let want: f64 = tris
            .iter()
            .map(|t| collocation::integral(&p, &np, t).unwrap())
            .sum();
        assert!(rel(got, want) < 1e-12, "p={p:?}: {got:e} vs {want:e}");
    }
}

/// The geometric claim behind V = 1 in model 3's emission: u's support (S4, x > 240) is seen
/// from all of S1, and S4's part x < 240 − x₁ is hidden from S1's point x₁ (brute force over a
/// grid of segments against the wall rectangle).
#[test]
fn model3_wall_shadow_is_x_below_240_minus_x1() {
    let (rects, _) = model3::model3(false);
    let wall = &rects[1];
    for i in 0..=12 {
        let x1 = 10.0 * i as f64;
        for z1 in [0.0, 90.0, 280.0] {
            let p = [x1, 240.0, z1];
            for j in 0..=56 {
                let x4 = 120.0 + 5.0 * j as f64;
                for z4 in [0.0, 140.0, 280.0] {
                    let q = [x4, 0.0, z4];
                    let hit = segment_hits_rect(&p, &q, wall);
                    if x4 > 240.0 {
                        assert!(!hit, "{p:?} → {q:?}");
                    }
                    if x4 < shadow_edge(x1) - 1e-9 {
                        assert!(hit, "{p:?} → {q:?}");
                    } else if x4 > shadow_edge(x1) + 1e-9 {
                        assert!(!hit, "{p:?} → {q:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn emission_on_the_source_is_u_and_bad_input_is_an_error() {
    // model 2, p on S2: every source point is coplanar with p, so E = u (no integral)
    let sol = testsol::model2(0.5);
    let p = [50.0, 0.0, 16.0];
    assert_eq!(sol.emission(1, &p, &[0.0, 1.0, 0.0], 0.5).unwrap(), 4.0);
    assert_eq!(
        sol.ku(&[f64::NAN, 1.0, 0.0], &[0.0, 0.0, 1.0]),
        Err(TestSolError::NonFinite)
    );
    let bad = testsol::model2(-1.0);
    assert!(matches!(
        bad.ku(&[1.0, 1.0, 0.0], &[0.0, 0.0, 1.0]),
        Err(TestSolError::BadProfile { .. })
    ));
    let mut skew = testsol::model2(0.5);
    skew.axis = [0.6, 0.0, 0.8];
    assert!(matches!(
        skew.ku(&[1.0, 1.0, 0.0], &[0.0, 0.0, 1.0]),
        Err(TestSolError::BadAxis { rect: 1 })
    ));
    let e = skew.ku(&[1.0, 1.0, 0.0], &[0.0, 0.0, 1.0]).unwrap_err();
    assert!(e.to_string().contains("not parallel"));
}

//! Scene plans: the pair counts against counts derived by hand from the geometry (docs/conventions.md §4),
//! the zero classes against the unplanned integral, hidden pairs against ray tests, and the
//! planned assembly against the plain one.

use radcol::collocation;
use radcol::paper::models::builtin;
use radcol::radiosity::plan::{Pair, assemble, plan};
use radcol::radiosity::visibility::segment_visible;

#[test]
fn model3_counts_follow_from_the_geometry() {
    // Model 3, m = 2k² elements per surface. Same surface: 4·m(m−1) coplanar pairs; S2 and
    // S3 are the same rectangle: 2m² more. S1 (y=240, facing −y) and S2 (y=120, facing +y)
    // face each other, as do S3 and S4; S1–S4 face each other across the wall, the only
    // pairs an occluder (the wall) can block; all remaining ordered pairs face away:
    // S1–S3, S2–S4 and S2–S3's complement… counted as the rest.
    for k in [1, 2, 4] {
        let m = 2 * k * k;
        let ms = builtin(3, k, false).unwrap().mesh().unwrap();
        let p = plan(&ms, true);
        let n = 4 * m;
        assert_eq!(p.pairs, n * (n - 1));
        assert_eq!(p.coplanar, 4 * m * (m - 1) + 2 * m * m, "k {k}");
        assert_eq!(p.unoccluded, 4 * m * m, "S1↔S2, S3↔S4");
        assert_eq!(p.needs_visibility, 2 * m * m, "S1↔S4");
        assert_eq!(
            p.facing_away,
            p.pairs - p.coplanar - p.unoccluded - p.needs_visibility
        );
        assert_eq!(p.facing_away, 4 * m * m, "S1↔S3, S2↔S4");
        assert_eq!(
            p.needs_visibility,
            p.fully_visible + p.fully_hidden + p.partial
        );
        // the wall hides some S4 elements from some S1 nodes, and some only in part
        assert!(p.partial > 0 && p.fully_visible > 0, "k {k}: {p:?}");
        if k > 1 {
            assert!(p.fully_hidden > 0, "k {k}");
        }
        assert_eq!(p.kernels, ["H_0_0_4", "H_1_0_4", "H_0_1_4"]);
    }
}

#[test]
fn models_1_and_2_need_no_visibility_and_no_dilogarithm() {
    for model in [1, 2] {
        let ms = builtin(model, 4, false).unwrap().mesh().unwrap();
        let p = plan(&ms, true);
        let m = 32;
        assert_eq!(p.needs_visibility, 0);
        assert_eq!(p.coplanar, 2 * m * (m - 1));
        assert_eq!(p.unoccluded, 2 * m * m);
        assert!(p.kernels.iter().all(|k| k.ends_with("_4")));
        assert!(p.left_out.iter().any(|l| l.contains("no visibility work")));
        // planned assembly = the plain assembly of Tables 1–2 (every pair evaluated)
        let a = assemble(&ms, &p).expect("a valid scene assembles");
        let b = radcol::radiosity::assemble(&ms.elements, radcol::radiosity::Method::Analytic);
        assert_eq!(a, b, "model {model}");
    }
}

#[test]
fn zero_classes_are_zero_and_hidden_pairs_are_hidden() {
    let ms = builtin(3, 2, true).unwrap().mesh().unwrap();
    let p = plan(&ms, true);
    let occ = radcol::radiosity::plan::occluders(&ms);
    let n = ms.elements.len();
    let mut checked_hidden = 0;
    for i in 0..n {
        let ei = &ms.elements[i];
        for j in 0..n {
            let ej = &ms.elements[j];
            match p.pair(i, j) {
                Pair::Coplanar | Pair::FacingAway => {
                    // the unplanned integral (clipping, z test) gives 0 on its own, or
                    // refuses (S2 and S3 are the same rectangle: a node inside Δ_j)
                    match collocation::integral(&ei.centroid, &ei.tri.n, &ej.tri) {
                        Ok(v) => assert_eq!(v, 0.0, "pair {i},{j}"),
                        Err(e) => assert_eq!(e, collocation::CollocationError::Singular),
                    }
                }
                Pair::Hidden => {
                    // rays from the node to a grid of points of Δ_j all cross an occluder
                    for a in 1..8 {
                        for b in 1..8 - a {
                            let (s, t) = (a as f64 / 8.0, b as f64 / 8.0);
                            let q: Vec<f64> = (0..3)
                                .map(|c| {
                                    ej.tri.v[0][c]
                                        + s * (ej.tri.v[1][c] - ej.tri.v[0][c])
                                        + t * (ej.tri.v[2][c] - ej.tri.v[0][c])
                                })
                                .collect();
                            assert!(!segment_visible(&ei.centroid, &[q[0], q[1], q[2]], &occ));
                        }
                    }
                    checked_hidden += 1;
                }
                _ => {}
            }
        }
    }
    assert!(checked_hidden > 0);
}

#[test]
fn visibility_changes_model3_and_only_there() {
    // Without visibility the S1–S4 pairs are all evaluated as if the wall were glass.
    let ms = builtin(3, 2, false).unwrap().mesh().unwrap();
    let with = assemble(&ms, &plan(&ms, true)).expect("a valid scene assembles");
    let without = assemble(&ms, &plan(&ms, false)).expect("a valid scene assembles");
    let n = ms.elements.len();
    let mut differ = 0;
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (with[i * n + j], without[i * n + j]);
            let s1s4 = [ms.elements[i].surface, ms.elements[j].surface];
            if s1s4 == [0, 3] || s1s4 == [3, 0] {
                assert!(
                    a <= b * (1.0 + 1e-14),
                    "visibility can only remove: {a} > {b}"
                );
                if a < b * (1.0 - 1e-9) {
                    differ += 1;
                }
            } else {
                assert_eq!(a, b, "pair {i},{j} is not across the wall");
            }
        }
    }
    assert!(differ > 0);
}

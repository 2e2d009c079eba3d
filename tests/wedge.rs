//! Points near the small-angle vertex of a thin wedge: V0 of a flat triangle (b/a small) and V2
//! of a tall one (a/b small). There the two long edges' line integrals A_e = ∫ dl/D are nearly
//! equal, and J_{0,1} (J_{1,0} at V2) takes their difference; before the pair regrouping of
//! `kernels::edges::WedgePair` the f64 stable form lost up to ~5e-13 in H_{0,1} and H_{1,1}.
//!
//! The reference is the 256-bit stable closed form. It is not the same arithmetic as the f64
//! value: the cancellations that cost f64 its digits cost 256 bits the same few digits of 77.
//! Every reference used here is also confirmed independently, by the semi-analytic quadrature of
//! `verify::hquad::h_semi_analytic` (inner η integral in closed form, outer ξ integral by
//! adaptive Gauss–Legendre at 256 bits, no edge decomposition), to 1e-40.

use radcol::kernels::edges::{Edges, line_a};
use radcol::kernels::{Form, Query, moments};
use radcol::precision::{Precision, Real, rel_err};
use radcol::verify::hquad::h_semi_analytic;
use rug::Float;

const KERNELS: [(u32, u32); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

fn query_mp(c: [f64; 5]) -> Query<Float> {
    Query::new(mp(c[0]), mp(c[1]), mp(c[2]), mp(c[3]), mp(c[4]))
}

/// f64 stable form within `tol` of the 256-bit closed form, and the 256-bit closed form within
/// 1e-40 of the independent quadrature, for all four moments.
fn check(c: [f64; 5], tol: f64) {
    let _g = Precision::set(256);
    let qf = Query::new(c[0], c[1], c[2], c[3], c[4]);
    let qm = query_mp(c);
    let got = moments(&qf, Form::Stable).expect("valid input");
    let want = moments(&qm, Form::Stable).expect("valid input");
    let quad_tol = mp(1e-41);
    for (m, n) in KERNELS {
        let w = want.get(m, n).unwrap();
        let quad = h_semi_analytic(m, n, &qm, &quad_tol).expect("valid input");
        assert!(
            quad.converged,
            "quadrature did not converge for H{m}{n} at {c:?}"
        );
        let agree = rel_err(w, &quad.value);
        assert!(
            agree <= 1e-40,
            "256-bit closed form and quadrature differ by {agree:.2e} in H{m}{n} at {c:?}"
        );
        let err = rel_err(&mp(*got.get(m, n).unwrap()), w);
        assert!(
            err <= tol,
            "f64 H{m}{n} relative error {err:.2e} > {tol:.0e} at {c:?}"
        );
    }
}

// [a, b, x, y, z]

#[test]
fn flat_wedge_at_v0() {
    // H01 was 2.1e-13 off
    check(
        [
            0.9793667158313419,
            0.05009817445817828,
            0.0,
            0.0,
            4.24836213006517e-8,
        ],
        1e-14,
    );
}

#[test]
fn flat_wedge_on_hypotenuse_extension_behind_v0() {
    // H01 was 4.9e-13 off
    check(
        [
            2.8347902348241583,
            0.15434306138435772,
            -0.014473337202545377,
            -0.0007880156862567771,
            8.598051417904409e-11,
        ],
        1e-14,
    );
    // H11 was 1.2e-13 off
    check(
        [
            0.5349619173218383,
            0.031079313169983306,
            -0.0936764511210688,
            -0.005442256106041292,
            4.308730914013784e-5,
        ],
        1e-14,
    );
}

#[test]
fn flat_wedge_on_bottom_extension_in_the_plane() {
    // z = 0, P on the line of the bottom edge behind V0: that edge's s is exactly 0
    check([1.3, 0.07, -0.02, 0.0, 0.0], 1e-14);
}

#[test]
fn tall_wedge_at_v2() {
    // the mirror images (ξ, η) ↦ (b − η, a − ξ) of cases above: V2 of a tall triangle, J10
    // and the logarithms of J11 (H10 was 2.1e-14 off, H11 3.2e-14; in the second, J10 was
    // 2e-13 off, hidden in H10 by x·H00)
    check(
        [
            0.031079313169983306,
            0.5349619173218383,
            0.036521569276,
            0.628638368443,
            4.308730914013784e-5,
        ],
        1e-14,
    );
    check(
        [
            0.05009817445817828,
            0.9793667158313419,
            0.05009817445817828,
            0.9793667158313419,
            4.24836213006517e-8,
        ],
        1e-14,
    );
}

#[test]
fn flat_wedge_seen_from_above_v2() {
    // P above the far end of both edges from V0 (the hypotenuse's foot beyond the bottom's
    // length): H11 was 1.5e-14 off
    check(
        [
            0.2829420813225452,
            0.035141937966805745,
            0.2829420813225452,
            0.035141937966805745,
            0.12208407502456288,
        ],
        1e-14,
    );
}

/// The pair difference A_p − A_hyp itself (p the bottom edge at V0, the vertical one at V2), at
/// 256 bits, against the plain difference of the two edge integrals (which at 256 bits keeps far
/// more than 60 digits here), over points that reach each of its branches: small and wide
/// far-end angles, one of each, a lifted point on a ray's backward extension (s = 0), the
/// angle expansion about either edge, and the hypotenuse's foot beyond ℓ.
#[test]
fn pair_difference_matches_plain_difference_at_256_bits() {
    let _g = Precision::set(256);
    // (at V2?, [a, b, x, y, z])
    let cases: [(bool, [f64; 5]); 10] = [
        (false, [1.0, 0.05, 0.0, 0.0, 1e-7]),
        (false, [1.0, 0.05, 0.0, 0.0, 0.7]),
        (false, [1.0, 0.05, -0.3, 0.01, 1e-9]),
        (false, [0.55, 1.18, -0.51, 0.0, 1.6e-12]),
        (false, [0.55, 1.18, -1.0, 0.0, 1.6e-12]),
        (false, [1.3, 0.07, -0.02, 0.0, 0.0]),
        (false, [1.0, 0.1, 0.999, 0.0999, 0.05]),
        (false, [1.0, 0.1, 0.9995, 0.1003, 1e-3]),
        (false, [2.0, 0.3, 0.5, -0.4, 0.2]),
        (true, [0.05, 1.0, 0.06, 1.01, 1e-6]),
    ];
    for (at_v2, c) in cases {
        let q = query_mp(c);
        let e = Edges::new(&q);
        let (pair, p) = if at_v2 {
            (e.pair_at_v2(&q), 1)
        } else {
            (e.pair_at_v0(&q), 0)
        };
        assert!(pair.applies(), "{c:?} should be in the pair's domain");
        let z2 = q.z.sqr();
        let a = |i: usize| line_a(&(e.edges[i].h.sqr() + &z2).sqrt(), &e.edges[i]);
        let plain = a(p) - a(2);
        let err = rel_err(&pair.difference(), &plain);
        assert!(err <= 1e-60, "pair difference off by {err:.2e} at {c:?}");
    }
}

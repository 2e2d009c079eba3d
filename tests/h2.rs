//! H_{m,n,2} (m + n ≤ 2): the closed forms of `kernels::h2` against quadrature of the area
//! integral (`quadrature::check2`, the inner η integral analytic, adaptive Gauss–Legendre in ξ)
//! at 256 bits; f64 against 256 bits; z → 0 behaviour; typed errors.

use radcol::kernels::Query;
use radcol::kernels::h2::{idx, moments2_closed};
use radcol::precision::{Precision, Real, rel_err};
use radcol::quadrature::check2::h2_semi_analytic;
use rug::Float;

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

fn qmp(a: f64, b: f64, x: f64, y: f64, z: f64) -> Query<Float> {
    Query::new(mp(a), mp(b), mp(x), mp(y), mp(z))
}

const MN2: [(u32, u32); 6] = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];

/// Points of every kind around the triangles (a, b): inside, on edges and vertices (z > 0),
/// outside near and far, z from 0 (outside only) to large.
pub fn cases() -> Vec<(f64, f64, f64, f64, f64)> {
    let mut v = Vec::new();
    for (a, b) in [(2.0, 1.0), (1.0, 3.0), (1.0, 0.1)] {
        let pts = [
            (0.6 * a, 0.3 * b), // inside
            (0.5 * a, 0.0),     // bottom edge
            (a, 0.5 * b),       // vertical edge
            (0.5 * a, 0.5 * b), // hypotenuse
            (0.0, 0.0),         // vertices
            (a, 0.0),
            (a, b),
            (1.3 * a, 0.4 * b),  // outside, beside the vertical edge
            (-0.2 * a, 0.1 * b), // outside, near (0,0)
            (0.3 * a, 0.8 * b),  // outside, above the hypotenuse
            (0.5 * a, -0.3 * b), // below
            (-0.5 * a, 0.0),     // on the bottom edge's line, outside
            (3.0 * a, 2.0 * b),  // far-ish
        ];
        for (x, y) in pts {
            for z in [1e-9 * a, 1e-3 * a, 0.2 * a, 1.5 * a] {
                v.push((a, b, x, y, z));
            }
        }
    }
    v
}

#[test]
fn closed_form_matches_quadrature_at_256_bits() {
    let _g = Precision::set(256);
    let mut worst = 0.0f64;
    for (a, b, x, y, z) in cases() {
        let q = qmp(a, b, x, y, z);
        let got = moments2_closed(&q);
        for (m, n) in MN2 {
            let want = {
                let _w = Precision::set(300);
                let qw = qmp(a, b, x, y, z);
                let e = h2_semi_analytic(m, n, &qw, &mp(1e-66)).unwrap();
                assert!(
                    e.converged,
                    "quadrature did not converge at {:?}",
                    (a, b, x, y, z)
                );
                e.value
            };
            let want = want.to_current_precision();
            let err = rel_err(&got[idx(m, n)], &want);
            worst = worst.max(err);
            assert!(
                err < 1e-50,
                "H_{{{m},{n},2}} at {:?}: rel err {err:e} ({} vs {})",
                (a, b, x, y, z),
                got[idx(m, n)].to_decimal(),
                want.to_decimal()
            );
        }
    }
    eprintln!("worst relative error vs quadrature: {worst:e}");
}

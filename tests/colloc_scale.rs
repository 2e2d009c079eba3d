//! The collocation integral is dimensionless: I(λp, n_p, λΔ) = I(p, n_p, Δ). In f64 huge and
//! tiny scenes are evaluated at scale ~1 by an exact power of two, so the identity holds to
//! the last bit where the scale-1 evaluation takes the same route (independent check: the
//! unscaled value, itself checked against Lambert's formula in tests/colloc_grid.rs).

use radcol::collocation::{Triangle, integral};

/// p, n_p and the triangle's vertices.
type Case = ([f64; 3], [f64; 3], [[f64; 3]; 3]);

#[test]
fn scaling_by_powers_of_two_leaves_the_integral_unchanged() {
    let cases: [Case; 3] = [
        // over the centroid, facing
        (
            [0.4, 0.3, 0.5],
            [0.0, 0.0, -1.0],
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.2, 0.9, 0.0]],
        ),
        // tilted normal: clipped by p's tangent plane
        (
            [0.4, 0.3, 0.05],
            [0.6, 0.0, -0.8],
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.2, 0.9, 0.0]],
        ),
        // perpendicular wall sharing an edge line
        (
            [0.5, 0.2, 0.0],
            [0.0, 0.0, 1.0],
            [[0.0, 0.0, 0.1], [0.0, 0.0, 1.0], [1.0, 0.0, 0.1]],
        ),
    ];
    for (p, np, v) in cases {
        let tri = Triangle::from_vertices(v).unwrap();
        let want = integral(&p, &np, &tri).unwrap();
        assert!(want > 0.0);
        for e in [-900, -600, -300, -120, 120, 300, 600, 900] {
            let s = 2f64.powi(e.clamp(-1000, 1000) / 2) * 2f64.powi(e - e / 2);
            let sp = p.map(|c| c * s);
            let sv = v.map(|q| q.map(|c| c * s));
            let st = Triangle::from_vertices(sv).unwrap_or_else(|e2| panic!("2^{e}: {e2}"));
            let got = integral(&sp, &np, &st).unwrap();
            assert!(
                (got - want).abs() <= 4.0 * f64::EPSILON * want,
                "2^{e}: {got} vs {want}"
            );
        }
    }
}

//! Degree-1 collocation on the test problems of Tables 3–6: exact (to the emission's
//! quadrature accuracy) when the true solution is linear on every element, and more accurate
//! than centroid collocation on the paper's problems.

use radcol::paper::degree1_tables::{model2_row, model3_row};
use radcol::paper::tables::table34_row;
use radcol::paper::tables56::table56_row;
use radcol::radiosity::Diagonals;

const PATTERN: [Diagonals; 2] = [Diagonals::Main, Diagonals::Checker0];

#[test]
fn linear_true_solution_is_reproduced() {
    // u = z (β = 1) is linear on every element of model 2, so the degree-1 collocation
    // solution is u itself: the only error is that of E = u − ½Ku (testsol: ≤ 1e-12
    // relative), amplified by ‖M⁻¹‖ ≤ 1/(1 − ‖K‖) (‖K‖ ≈ 0.25).
    for k in [1, 2, 4] {
        let r = model2_row(1.0, k, &PATTERN, 0.5).unwrap();
        assert!(r.einf < 1e-9, "k {k}: {}", r.einf);
        // centroid collocation is not exact for u = z (u_n is piecewise constant)
        let d0 = table34_row(1.0, k, &PATTERN, 0.5).unwrap();
        assert!(d0.einf > 1e-3);
    }
}

#[test]
fn degree1_beats_degree0_on_the_papers_problems() {
    for (beta, k) in [(0.5, 4), (0.9, 4)] {
        let d1 = model2_row(beta, k, &PATTERN, 0.5).unwrap();
        let d0 = table34_row(beta, k, &PATTERN, 0.5).unwrap();
        assert!(d1.e1 < d0.e1 / 3.0 && d1.einf < d0.einf, "β {beta}");
    }
    for dm in [false, true] {
        let d1 = model3_row(4, dm, Diagonals::Main, 0.5).unwrap();
        let d0 = table56_row(4, dm, Diagonals::Main, 0.5, true).unwrap();
        assert!(d1.e1 < d0.e1 / 3.0 && d1.einf < d0.einf / 3.0, "dm {dm}");
        assert_eq!(d1.unknowns, 3 * d1.n);
    }
}

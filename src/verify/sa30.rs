//! pyviewfactor's view-factor rule (its "SA-30" kernel, pyviewfactor 1.1), written here from
//! its description, as the baseline radcol's exact view factors are timed and compared
//! against: the contour double integral of Stokes' theorem,
//!
//! ```text
//! 4π A_A F_AB = Σ_ij (e_i·e_j) ∫₀¹ ∫₀¹ ln |p_i + s e_i − q_j − t e_j|² dt ds,
//! ```
//!
//! with the inner integral over t in closed form and a fixed 30-point Gauss–Legendre rule in s
//! on every edge pair, whatever the geometry. It is fast and uniform in cost, and its error
//! grows where the integrand of the outer rule is not smooth on the scale of the edge: edges
//! that touch or nearly touch (shared edges and vertices, nearly coplanar neighbours).
//! benches/viewfactor.rs times pyviewfactor's own numba kernel beside this one when a Python
//! with pyviewfactor is given; `docs/viewfactors.md` uses this one for the accuracy and cost
//! columns that every machine can regenerate.

use crate::quadrature::gauss::gauss_legendre;

/// ∫₀¹ ln(A y² + B y + C) dy for A > 0 and a positive quadratic (4AC > B²).
fn inner(a: f64, b: f64, c: f64) -> f64 {
    let disc = 4.0 * a * c - b * b;
    let sq = disc.max(0.0).sqrt();
    let f = |y: f64| {
        let p = a * y * y + b * y + c;
        (y + b / (2.0 * a)) * p.ln() - 2.0 * y + sq / a * ((2.0 * a * y + b) / sq).atan()
    };
    f(1.0) - f(0.0)
}

/// The rule's 30 Gauss–Legendre nodes and weights on [0, 1].
pub fn nodes() -> Vec<(f64, f64)> {
    gauss_legendre::<f64>(30)
        .iter()
        .map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w))
        .collect()
}

/// A_A F_AB by the SA-30 rule on polygons `p` (A) and `q` (B), vertices in order, `nodes`
/// from [`nodes`].
pub fn exchange(p: &[[f64; 3]], q: &[[f64; 3]], nodes: &[(f64, f64)]) -> f64 {
    let mut total = 0.0;
    for i in 0..p.len() {
        let e1: [f64; 3] = std::array::from_fn(|k| p[(i + 1) % p.len()][k] - p[i][k]);
        let nq: f64 = e1.iter().map(|x| x * x).sum();
        for j in 0..q.len() {
            let e2: [f64; 3] = std::array::from_fn(|k| q[(j + 1) % q.len()][k] - q[j][k]);
            let np: f64 = e2.iter().map(|x| x * x).sum();
            let spq: f64 = (0..3).map(|k| e1[k] * e2[k]).sum();
            let d: [f64; 3] = std::array::from_fn(|k| q[j][k] - p[i][k]);
            let sqpq: f64 = (0..3).map(|k| d[k] * e1[k]).sum();
            let sqpp: f64 = (0..3).map(|k| d[k] * e2[k]).sum();
            let nqp: f64 = d.iter().map(|x| x * x).sum();
            let mut s = 0.0;
            for (x, w) in nodes {
                let b = -2.0 * sqpq - 2.0 * x * spq;
                let c = x * x * np + 2.0 * x * sqpp + nqp;
                s += w * inner(nq, b, c);
            }
            total += s * spq;
        }
    }
    total / (4.0 * std::f64::consts::PI)
}

//! Stroud's T2:5-1 rule (Radon's 7-point, degree-5 formula) on the unit simplex
//! σ = {(s,t): s, t ≥ 0, s + t ≤ 1}, and its composite form over 4^μ subtriangles (μ levels
//! of midpoint subdivision), the numerical scheme of the paper's Tables 1–2.
//!
//! Source: A. H. Stroud, *Approximate Calculation of Multiple Integrals*, Prentice-Hall 1971,
//! formula T2:5-1 (Radon's formula, J. Radon, Monatsh. Math. 52 (1948) 286–300); the values
//! below are checked by exactness for all monomials of degree ≤ 5 (tests). With
//! r = (6−√15)/21, s = (9+2√15)/21, t = (6+√15)/21, u = (9−2√15)/21, on σ (area ½):
//!
//! | nodes | weight |
//! |---|---|
//! | (1/3, 1/3) | 9/80 |
//! | (r, r), (r, s), (s, r) | (155 − √15)/2400 |
//! | (t, t), (t, u), (u, t) | (155 + √15)/2400 |
//!
//! Midpoint subdivision of a triangle μ times gives the same 4^μ subtriangles as the uniform
//! barycentric grid with 2^μ divisions per edge (upright and inverted cells); the rule is
//! invariant under the vertex permutations, so the composite rule is built on that grid.

use std::sync::OnceLock;

/// The 7 nodes (s, t) and weights of T2:5-1 on the unit simplex (weights sum to ½).
pub fn t2_5_1() -> &'static [(f64, f64, f64); 7] {
    static RULE: OnceLock<[(f64, f64, f64); 7]> = OnceLock::new();
    RULE.get_or_init(|| {
        let q = 15f64.sqrt();
        let (r, s) = ((6.0 - q) / 21.0, (9.0 + 2.0 * q) / 21.0);
        let (t, u) = ((6.0 + q) / 21.0, (9.0 - 2.0 * q) / 21.0);
        let (w1, w2) = ((155.0 - q) / 2400.0, (155.0 + q) / 2400.0);
        [
            (1.0 / 3.0, 1.0 / 3.0, 9.0 / 80.0),
            (r, r, w1),
            (r, s, w1),
            (s, r, w1),
            (t, t, w2),
            (t, u, w2),
            (u, t, w2),
        ]
    })
}

/// Nodes (s, t) and weights of the composite rule over 4^μ subtriangles of σ (weights sum
/// to ½). Build once and reuse: 7·4^μ nodes.
pub fn composite(mu: u32) -> Vec<(f64, f64, f64)> {
    let k = 1usize << mu;
    let h = 1.0 / k as f64;
    let w_scale = h * h; // each subtriangle has area h²/2 = (area of σ)·h²
    let rule = t2_5_1();
    let mut out = Vec::with_capacity(7 * k * k);
    for i in 0..k {
        for j in 0..k - i {
            // upright cell: (i,j), (i+1,j), (i,j+1)
            for &(a, b, w) in rule {
                out.push(((i as f64 + a) * h, (j as f64 + b) * h, w * w_scale));
            }
            if i + j + 1 < k {
                // inverted cell: (i+1,j+1), (i,j+1), (i+1,j) — map (a,b) ↦ v0 − a e1 − b e2
                for &(a, b, w) in rule {
                    out.push((
                        (i as f64 + 1.0 - a) * h,
                        (j as f64 + 1.0 - b) * h,
                        w * w_scale,
                    ));
                }
            }
        }
    }
    out
}

/// ∫_σ g by a prepared rule (from [`t2_5_1`] or [`composite`]).
pub fn apply<F: FnMut(f64, f64) -> f64>(rule: &[(f64, f64, f64)], mut g: F) -> f64 {
    rule.iter().map(|&(s, t, w)| w * g(s, t)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫_σ s^i t^j = i! j! / (i+j+2)!
    fn exact(i: u32, j: u32) -> f64 {
        let f = |n: u32| (1..=n).map(f64::from).product::<f64>();
        f(i) * f(j) / f(i + j + 2)
    }

    #[test]
    fn exact_for_degree_five_not_six() {
        for mu in 0..4 {
            let rule = composite(mu);
            assert_eq!(rule.len(), 7 << (2 * mu));
            for i in 0..=5u32 {
                for j in 0..=5 - i {
                    let got = apply(&rule, |s, t| s.powi(i as i32) * t.powi(j as i32));
                    assert!(
                        (got - exact(i, j)).abs() < 2e-15,
                        "mu={mu} s^{i} t^{j}: {got} vs {}",
                        exact(i, j)
                    );
                }
            }
        }
        let got = apply(&composite(0), |s, _| s.powi(6));
        assert!((got - exact(6, 0)).abs() > 1e-6);
    }
}

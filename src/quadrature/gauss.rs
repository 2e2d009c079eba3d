//! Gauss–Legendre rules over [`Real`]: nodes by Newton's iteration on P_n at the working
//! precision (cached per precision and order), and the collapsed (Duffy) product rule on a
//! triangle, q = v₀ + s(v₁ − v₀) + st(v₂ − v₁), dS = 2|Δ| s ds dt.

use crate::precision::Real;
use std::any::{Any, TypeId};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// Largest order kept in the f64 table.
const F64_TABLE: usize = 64;

/// Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1], at the current precision.
pub fn gauss_legendre<R: Real>(n: usize) -> &'static [(R, R)] {
    assert!(n >= 1, "a Gauss rule needs at least one node");
    if R::FIXED && n <= F64_TABLE {
        // one lazily built rule per order: building all 64 at 128 bits up front costs ~0.1 s
        static TABLE: [OnceLock<&'static [(f64, f64)]>; F64_TABLE + 1] =
            [const { OnceLock::new() }; F64_TABLE + 1];
        let nodes: &'static [(f64, f64)] =
            TABLE[n].get_or_init(|| Box::leak(f64_nodes(n).into_boxed_slice()));
        return (&nodes as &dyn Any)
            .downcast_ref::<&'static [(R, R)]>()
            .copied()
            .expect("R is f64 here");
    }
    type Cache = Mutex<HashMap<(TypeId, u32, usize), Box<dyn Any + Send + Sync>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = (TypeId::of::<R>(), R::precision_bits(), n);
    let mut cache = CACHE
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    let entry = cache
        .entry(key)
        .or_insert_with(|| Box::new(&*Box::leak(compute::<R>(n).into_boxed_slice())));
    entry
        .downcast_ref::<&'static [(R, R)]>()
        .copied()
        .expect("keyed by type")
}

/// The f64 rule, computed at 128 bits and rounded: Newton in f64 leaves nodes and weights a
/// few ulps off, and that error is systematic (every panel uses the same rule).
fn f64_nodes(n: usize) -> Vec<(f64, f64)> {
    let _g = crate::precision::Precision::set(128);
    compute::<rug::Float>(n)
        .into_iter()
        .map(|(x, w)| (x.to_f64(), w.to_f64()))
        .collect()
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre<R: Real>(n: usize, x: &R) -> (R, R) {
    let mut p0 = R::one();
    let mut p1 = x.clone();
    for k in 2..=n {
        let kf = R::from_i64(k as i64);
        let p2 = ((kf.clone() * R::from_f64(2.0) - R::one()) * x * &p1
            - (kf.clone() - R::one()) * &p0)
            / kf;
        p0 = p1;
        p1 = p2;
    }
    let (pn, pm1) = if n == 0 {
        (R::one(), R::zero())
    } else if n == 1 {
        (x.clone(), R::one())
    } else {
        (p1, p0)
    };
    let nf = R::from_i64(n as i64);
    let d = nf * (x.clone() * &pn - pm1) / (x.sqr() - R::one());
    (pn, d)
}

fn compute<R: Real>(n: usize) -> Vec<(R, R)> {
    let eps = R::epsilon();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        // Tricomi's initial guess, then Newton at the working precision
        let guess = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut x = R::from_f64(guess);
        let mut d = R::one();
        for _ in 0..200 {
            let (p, dp) = legendre(n, &x);
            let dx = p / &dp;
            x -= &dx;
            d = dp;
            if dx.abs() <= eps.clone() * R::from_f64(4.0) {
                let (_, dp) = legendre(n, &x);
                d = dp;
                break;
            }
        }
        let w = R::from_f64(2.0) / ((R::one() - x.sqr()) * d.sqr());
        out.push((x, w));
    }
    if n % 2 == 1 {
        out[n / 2].0 = R::zero();
    }
    out
}

/// ∫_lo^hi f by the n-point Gauss–Legendre rule.
pub fn gl_interval<R: Real, F: FnMut(&R) -> R>(lo: &R, hi: &R, n: usize, mut f: F) -> R {
    let half = (hi.clone() - lo).ldexp(-1);
    let mid = (hi.clone() + lo).ldexp(-1);
    let mut sum = R::zero();
    for (x, w) in gauss_legendre::<R>(n) {
        let t = mid.clone() + half.clone() * x;
        sum += w.clone() * f(&t);
    }
    sum * half
}

/// Collapsed n×n product rule on the triangle (v₀, v₁, v₂): calls `f(ξ, η, weight)` for each
/// node, with weights that sum to the triangle's area.
pub fn triangle_nodes<R: Real, F: FnMut(&R, &R, &R)>(v: &[(R, R); 3], n: usize, mut f: F) {
    let [(x0, y0), (x1, y1), (x2, y2)] = v;
    let (ax, ay) = (x1.clone() - x0, y1.clone() - y0);
    let (bx, by) = (x2.clone() - x1, y2.clone() - y1);
    let jac = (ax.clone() * &by - ay.clone() * &bx).abs().ldexp(-2); // 2|Δ| · (1/2)(1/2)
    let rule = gauss_legendre::<R>(n);
    for (xs, ws) in rule {
        let s = (R::one() + xs).ldexp(-1);
        let ws = ws.clone() * &s * &jac;
        for (xt, wt) in rule {
            let t = (R::one() + xt).ldexp(-1);
            let st = s.clone() * &t;
            let xi = x0.clone() + s.clone() * &ax + st.clone() * &bx;
            let eta = y0.clone() + s.clone() * &ay + st * &by;
            f(&xi, &eta, &(ws.clone() * wt));
        }
    }
}

/// The one order rule of radcol's Gauss routes: the number of Gauss–Legendre nodes n with
/// ρ^(−2n) ≤ 2^(−56) (19.5 ≈ 28 ln 2), ρ = 2r + √(4r² − 1) the Bernstein-ellipse parameter of
/// an integrand whose nearest singularity lies at r interval lengths from the interval's
/// centre (r ≥ ½). Callers add the nodes their weights need and clamp to their range.
pub fn order_for_ratio(r: f64) -> usize {
    let rho = 2.0 * r + (4.0 * r * r - 1.0).max(0.0).sqrt();
    (19.5 / rho.ln()).ceil() as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_monomials_exactly() {
        // ∫_{-1}^{1} x^k = 2/(k+1) for even k: the rule of order n is exact to degree 2n−1
        for n in [1usize, 2, 5, 10, 20] {
            for k in (0..2 * n).step_by(2) {
                let got: f64 = gauss_legendre::<f64>(n)
                    .iter()
                    .map(|(x, w)| w * x.powi(k as i32))
                    .sum();
                let want = 2.0 / (k as f64 + 1.0);
                assert!(
                    (got - want).abs() < 1e-14 * want.max(1.0),
                    "n={n} k={k}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn triangle_rule_gives_area_and_centroid() {
        let tri = [(0.0f64, 0.0), (3.0, 0.0), (3.0, 2.0)];
        let (mut area, mut mx) = (0.0, 0.0);
        triangle_nodes(&tri, 4, |x, _y, w| {
            area += w;
            mx += w * x;
        });
        assert!((area - 3.0).abs() < 1e-14);
        assert!((mx / area - 2.0).abs() < 1e-14); // centroid x = (0+3+3)/3
    }
}

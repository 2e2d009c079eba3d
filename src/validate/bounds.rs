//! The ranges the integrals can take, from elementary bounds independent of the formulas that
//! compute them; a computed value outside is refused ([`super::Error::Impossible`]).
//!
//! - H_{m,n,p} (eq. (49)) on Δ = {0 ≤ ξ ≤ a, 0 ≤ η ≤ (b/a) ξ}: the weight ξ^m η^n is ≥ 0 on Δ
//!   and its integral is M = a^{m+1} b^{n+1} / ((n+1)(m+n+2)) exactly; the distance D from
//!   (x, y, z) to a point of Δ lies between D_min (the distance to the closed triangle) and
//!   D_max (the largest distance to a vertex: D is convex), so
//!   M / D_max^p ≤ H_{m,n,p} ≤ M / D_min^p.
//! - The collocation integral I = ∫_Δ G dS (eq. (84)) is the projected solid angle of Δ seen
//!   from p: 0 ≤ I ≤ π. With a weight φ, |∫ G φ| ≤ max|φ| · I, and on Δ max|φ| is at most
//!   max|f| (linear: φ is a convex combination of its vertex values) or Σ|f| (quadratic: each
//!   Lagrange basis function lies in [−1/8, 1]).
//!
//! The H bounds are computed in MPFR at 192 bits on inputs scaled by a power of two (exact),
//! so they hold for f64 and multiple-precision inputs alike, whatever their magnitude; the
//! rounding of the bounds themselves is absorbed by a relative slack of 2⁻⁶⁰ on each distance.

use super::Error;
use rug::Float;

const BITS: u32 = 192;

/// log₂ of the lower and upper bounds of H_{m,n,p} (the upper is +∞ when D_min = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HRange {
    pub log2_lo: f64,
    pub log2_hi: f64,
}

fn f(v: &Float) -> Float {
    Float::with_val(BITS, v)
}

/// Distance from (px, py) to the segment from a to b (all scaled, 192 bits).
fn seg_dist(px: &Float, py: &Float, a: (&Float, &Float), b: (&Float, &Float)) -> Float {
    let (ax, ay) = a;
    let (bx, by) = b;
    let dx = f(bx) - ax;
    let dy = f(by) - ay;
    let qx = f(px) - ax;
    let qy = f(py) - ay;
    let len2 = f(&dx).square() + f(&dy).square();
    let mut t = (f(&qx) * &dx + f(&qy) * &dy) / len2;
    if t.is_nan() || t < 0 {
        t = Float::with_val(BITS, 0);
    } else if t > 1 {
        t = Float::with_val(BITS, 1);
    }
    let ex = qx - f(&dx) * &t;
    let ey = qy - dy * t;
    ex.hypot(&ey)
}

/// The range of H_{m,n,p}(x, y, z) on the standard triangle with legs a, b > 0 (inputs
/// validated: finite, a, b > 0, z ≥ 0).
pub fn h_range(m: u32, n: u32, p: u32, q: [&Float; 5]) -> HRange {
    let [a, b, x, y, z] = q;
    // scale every input by 2^-s (exact): the largest becomes < 1
    let s = q
        .iter()
        .filter(|v| !v.is_zero())
        .filter_map(|v| v.get_exp())
        .max()
        .unwrap_or(0);
    let sc = |v: &Float| Float::with_val(BITS, v) >> s;
    let (a, b, x, y, z) = (sc(a), sc(b), sc(x), sc(y), sc(z));
    let zero = Float::with_val(BITS, 0);
    let dist_to = |vx: &Float, vy: &Float| {
        let dx = f(&x) - vx;
        let dy = f(&y) - vy;
        (dx.square() + dy.square() + f(&z).square()).sqrt()
    };
    let dmax = [(&zero, &zero), (&a, &zero), (&a, &b)]
        .iter()
        .map(|(vx, vy)| dist_to(vx, vy))
        .fold(Float::with_val(BITS, 0), |m, d| m.max(&d));
    // (x, y) in the closed triangle: 0 ≤ y and y·a ≤ b·x (which implies 0 ≤ x ≤ a with y ≤ b)
    let inside = y >= 0 && f(&y) * &a <= f(&b) * &x && x <= a;
    let d2 = if inside {
        Float::with_val(BITS, 0)
    } else {
        let e1 = seg_dist(&x, &y, (&zero, &zero), (&a, &zero));
        let e2 = seg_dist(&x, &y, (&a, &zero), (&a, &b));
        let e3 = seg_dist(&x, &y, (&zero, &zero), (&a, &b));
        e1.min(&e2).min(&e3)
    };
    // the rounding of d2 (absolute, the inputs being < 1) is far below 2^-180
    let d2 = (d2 - Float::with_val(BITS, 1) / Float::with_val(BITS, 2).pow(180u32)).max(&zero);
    let slack = Float::with_val(BITS, 1) >> 60u32;
    let dmin = (d2.square() + f(&z).square()).sqrt() * (Float::with_val(BITS, 1) - &slack);
    let dmax = dmax * (Float::with_val(BITS, 1) + &slack);
    let log2 = |v: Float| v.log2().to_f64() + s as f64;
    let log2_m = (m + 1) as f64 * log2(f(&a)) + (n + 1) as f64 * log2(f(&b))
        - (((n + 1) * (m + n + 2)) as f64).log2();
    let log2_lo = log2_m - p as f64 * log2(dmax);
    let log2_hi = if dmin.is_zero() {
        f64::INFINITY
    } else {
        log2_m - p as f64 * log2(dmin)
    };
    HRange { log2_lo, log2_hi }
}

use rug::ops::Pow;

/// Slack (in log₂) on the H bounds for the computed value itself: a value may exceed a bound
/// by this much (about 1e-6 relative) before it is refused; the bounds are tight only in
/// degenerate limits, where the value is already accurate to far better than this.
const LOG2_SLACK: f64 = 1.5e-6;

/// Accept `value` as H_{m,n,p} at q, or say why it is impossible.
pub fn check_h(m: u32, n: u32, p: u32, q: [&Float; 5], value: &Float) -> Result<(), Error> {
    let r = h_range(m, n, p, q);
    let range = || {
        let hi = if r.log2_hi.is_finite() {
            format!("2^{:.3}", r.log2_hi)
        } else {
            "∞".to_string()
        };
        format!("[2^{:.3}, {hi}]", r.log2_lo)
    };
    let shown = || value.to_string_radix(10, Some(10));
    if !value.is_finite() {
        return Err(Error::Impossible {
            value: shown(),
            range: range(),
            why: "the value is not finite".into(),
        });
    }
    if *value <= 0 {
        return Err(Error::Impossible {
            value: shown(),
            range: range(),
            why: "H is the integral of a non-negative weight over a triangle: it is positive"
                .into(),
        });
    }
    let lv = Float::with_val(BITS, value).log2().to_f64();
    if lv < r.log2_lo - LOG2_SLACK || lv > r.log2_hi + LOG2_SLACK {
        return Err(Error::Impossible {
            value: shown(),
            range: range(),
            why: "outside M/D_max^p ≤ H ≤ M/D_min^p: the closed form lost its accuracy here".into(),
        });
    }
    Ok(())
}

/// Accept an f64 H value (see [`check_h`]).
pub fn check_h_f64(m: u32, n: u32, p: u32, q: [f64; 5], value: f64) -> Result<f64, Error> {
    let fl = q.map(|v| Float::with_val(53, v));
    let [a, b, x, y, z] = &fl;
    check_h(m, n, p, [a, b, x, y, z], &Float::with_val(53, value))?;
    Ok(value)
}

/// Bound of max|φ| on Δ from the given values: 1 (no weight), max|f| (1 or 3 values: constant
/// or linear) or Σ|f| (6 values: quadratic).
pub fn weight_bound(f: Option<&[f64]>) -> f64 {
    match f {
        None => 1.0,
        Some(v) if v.len() == 6 => v.iter().map(|x| x.abs()).sum(),
        Some(v) => v.iter().fold(0.0f64, |m, x| m.max(x.abs())),
    }
}

/// Accept `value` as a collocation integral ∫_Δ G φ dS: finite, and |value| ≤ `wmax` · I
/// where `unweighted` is I = ∫_Δ G (itself checked to lie in [0, π]); `height` is p's
/// distance from Δ's plane relative to Δ's size, for the message.
pub fn check_collocation(
    value: f64,
    unweighted: f64,
    wmax: f64,
    rel_height: f64,
) -> Result<f64, Error> {
    use std::f64::consts::PI;
    let why_plane = || {
        if rel_height < 1e-10 {
            format!(
                "p lies in the triangle's plane to within {rel_height:.1e} of the triangle's size, where f64 cannot decide the side p is on"
            )
        } else {
            "the evaluation lost its accuracy".to_string()
        }
    };
    if !(unweighted.is_finite() && (0.0..=PI * (1.0 + 1e-12)).contains(&unweighted)) {
        return Err(Error::Impossible {
            value: format!("{unweighted}"),
            range: "[0, π] (∫ G is the projected solid angle of the triangle)".into(),
            why: why_plane(),
        });
    }
    let cap = wmax * unweighted * (1.0 + 1e-9) + 1e-300;
    if !value.is_finite() || value.abs() > cap {
        return Err(Error::Impossible {
            value: format!("{value}"),
            range: format!("[−{cap:e}, {cap:e}] (max|φ| · ∫ G)"),
            why: if value.is_finite() {
                why_plane()
            } else {
                "the value is not finite (are the weights f within f64's range?)".into()
            },
        });
    }
    Ok(value)
}

//! The input sensitivity of the collocation integral, shared by the tests that allow 4× it
//! as their bound where the integral is ill-conditioned in its inputs (colloc_mpmath,
//! hunt_finds).

use radcol::collocation::{Triangle, integral};
use radcol::geometry::lift;
use radcol::precision::Precision;
use rug::Float;

/// Σ over the 15 input coordinates (p, n_p, the three vertices) of |I(x + ulp(x)) − I(x)| / |I|,
/// from radcol's multiple-precision route at 256 bits (the kernel-based star or altitude
/// split; the f64 routes are not used there); 0 where I = 0.
pub fn collocation_sensitivity(p: [f64; 3], np: [f64; 3], tri: [[f64; 3]; 3]) -> f64 {
    let _g = Precision::set(256);
    let eval = |p: [f64; 3], np: [f64; 3], tri: [[f64; 3]; 3]| -> Float {
        let t = Triangle::<Float>::from_vertices([lift(&tri[0]), lift(&tri[1]), lift(&tri[2])])
            .unwrap();
        integral(&lift::<Float>(&p), &lift::<Float>(&np), &t).unwrap()
    };
    let base = eval(p, np, tri);
    if base.is_zero() {
        return 0.0;
    }
    let up = |x: f64| {
        if x == 0.0 {
            f64::from_bits(1)
        } else {
            x + x.abs() * f64::EPSILON / 2.0
        }
    };
    let mut k = 0.0;
    for i in 0..15 {
        let (mut p, mut np, mut tri) = (p, np, tri);
        match i {
            0..=2 => p[i] = up(p[i]),
            3..=5 => np[i - 3] = up(np[i - 3]),
            _ => tri[(i - 6) / 3][(i - 6) % 3] = up(tri[(i - 6) / 3][(i - 6) % 3]),
        }
        let v = eval(p, np, tri);
        k += ((v - &base).abs() / base.clone().abs()).to_f64();
    }
    k
}

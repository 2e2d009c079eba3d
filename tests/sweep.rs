//! f64 stable form against the 256-bit closed form over a seeded random sweep of 105 000
//! points (15 000 per region: inside, on edges, at vertices, on edge extensions, near and
//! far outside, thin triangles; z from 1e-12·a to 1e3·a and z = 0 off the triangle). The
//! 256-bit closed form is itself checked against quadrature in tests/reference.rs and
//! tests/properties.rs. The same sweep, with the paper form beside it, is in docs/accuracy.md.
//!
//! Bound: 1e-14 relative, except in one documented region where it is not met: P outside a
//! thin-ish triangle (diam/width > 3.5, width = 2·area/diam) and within two widths of its
//! bounding box. There neither Gauss route applies (the needle panels need δ ≥ 2 widths, the
//! round bisection a round triangle), and the closed form's long edges cancel, by up to
//! ~1/(angle) beside a small-angle vertex. Measured (this seed): 67 of the 66 892 samples in
//! that region exceed 1e-14, worst 1.15e-13 (≈ 520 ulp); the test asserts 2e-13 there and
//! prints the count.

use radcol::kernels::{self, Form, Moments};
use radcol::precision::{Precision, Real, rel_err};
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};
use rayon::prelude::*;
use rug::Float;

fn kappa(m: u32, n: u32, x: &Float, y: &Float, h: &Moments<Float>, j: &Moments<Float>) -> f64 {
    let f = |v: &Float| v.to_f64().abs();
    let (hx, hy, h0) = (f(x), f(y), f(&h.h00));
    match (m, n) {
        (0, 0) => 1.0,
        (1, 0) => (hx * h0 + f(&j.h10)) / f(&h.h10),
        (0, 1) => (hy * h0 + f(&j.h01)) / f(&h.h01),
        _ => (hx * hy * h0 + hx * f(&j.h01) + hy * f(&j.h10) + f(&j.h11)) / f(&h.h11),
    }
}

/// (region index, kernel index, relative error, shift condition κ, in the documented region)
type Sample = (usize, usize, f64, f64, bool);

/// The documented region: a thin-ish triangle (diam/width > 3.5) and P within two widths of
/// its bounding box [0,a]×[0,b].
fn near_thin(a: f64, b: f64, x: f64, y: f64) -> bool {
    let (l2, w) = (a * a + b * b, a * b / a.hypot(b));
    let (dx, dy) = ((-x).max(x - a).max(0.0), (-y).max(y - b).max(0.0));
    l2 > 3.5 * a * b && dx.hypot(dy) < 2.0 * w
}

#[test]
fn stable_f64_within_1e14_over_105k_random_points() {
    let per_region = 15_000;
    let results: Vec<Vec<Sample>> = REGIONS
        .par_iter()
        .enumerate()
        .map(|(ri, r)| {
            let _g = Precision::set(256);
            let mut rng = SplitMix64::new(0xacc0 + ri as u64);
            let mut out = Vec::new();
            for _ in 0..per_region {
                let c = sample(*r, &mut rng);
                let qm = c.query_mp();
                let Ok(want) = kernels::moments(&qm, Form::Stable) else {
                    continue;
                };
                let j = kernels::about_p(&qm).expect("valid");
                let got = kernels::moments(&c.query(), Form::Stable).expect("valid");
                let hard = near_thin(c.a, c.b, c.x, c.y) && !c.query().in_closed_triangle();
                for (ki, (m, n)) in [(0, 0), (1, 0), (0, 1), (1, 1)].into_iter().enumerate() {
                    let g = *got.get(m, n).unwrap();
                    assert!(g.is_finite(), "{c:?}: H{m}{n} = {g}");
                    let e = rel_err(&<Float as Real>::from_f64(g), want.get(m, n).unwrap());
                    out.push((ri, ki, e, kappa(m, n, &qm.x, &qm.y, &want, &j), hard));
                }
            }
            out
        })
        .collect();
    let all: Vec<_> = results.into_iter().flatten().collect();
    assert!(all.len() >= 4 * 100_000, "{} samples", all.len());
    let mut bad = Vec::new();
    let (mut in_region, mut worst_region, mut over) = (0usize, 0.0f64, 0usize);
    for &(ri, ki, e, k, hard) in &all {
        if hard {
            in_region += 1;
            worst_region = worst_region.max(e);
            over += usize::from(e > 1e-14);
            if e > 2e-13 {
                bad.push(format!(
                    "{:?} kernel {ki} (hard region): {e:.2e}",
                    REGIONS[ri]
                ));
            }
        } else if e > 1e-14 {
            bad.push(format!(
                "{:?} kernel {ki}: {e:.2e} (shift condition κ = {k:.1})",
                REGIONS[ri]
            ));
        }
    }
    eprintln!(
        "{} samples; {in_region} in the documented region (thin-ish, P within two widths), \
         {over} of them above 1e-14, worst {worst_region:.2e}",
        all.len()
    );
    assert!(bad.is_empty(), "{} failures: {:#?}", bad.len(), bad);
}

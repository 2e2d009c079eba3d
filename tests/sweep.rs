//! f64 stable form against the 256-bit closed form over a seeded random sweep of 105 000
//! points (15 000 per region: inside, on edges, at vertices, on edge extensions, near and
//! far outside, thin triangles; z from 1e-12·a to 1e3·a and z = 0 off the triangle). The
//! 256-bit closed form is itself checked against quadrature in tests/reference.rs and
//! tests/properties.rs. The same sweep, with the paper form beside it, is in docs/accuracy.md.

use radcol::verify::sweep::{REGIONS, sweep};
use rayon::prelude::*;

#[test]
fn stable_f64_within_1e14_over_105k_random_points() {
    let per_region = 15_000;
    let stats: Vec<_> = REGIONS
        .par_iter()
        .enumerate()
        .flat_map(|(i, r)| sweep(per_region, 0xacc0 + i as u64, &[*r]))
        .collect();
    let mut bad = Vec::new();
    let mut total = 0;
    for s in stats.iter().filter(|s| s.method == "stable-f64") {
        total += s.cases;
        assert_eq!(
            s.failures, 0,
            "{} {:?}: {} inputs gave no finite value",
            s.kernel, s.worst_region, s.failures
        );
        if s.worst_rel_err > 1e-14 {
            bad.push(format!(
                "{} {:?}: {:.3e} ({:.0} ulp) at {:?}",
                s.kernel, s.worst_region, s.worst_rel_err, s.worst_ulps, s.worst_case
            ));
        }
    }
    assert_eq!(total, 4 * per_region * REGIONS.len());
    assert!(bad.is_empty(), "{bad:#?}");
}

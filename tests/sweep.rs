//! f64 stable form against the 256-bit closed form over a seeded random sweep of 105 000
//! points (15 000 per region: inside, on edges, at vertices, on edge extensions, near and
//! far outside, thin triangles; z from 1e-12·a to 1e3·a and z = 0 off the triangle), all four
//! kernels (420 000 values). The 256-bit closed form is itself checked against quadrature in
//! tests/reference.rs and tests/properties.rs; docs/accuracy.md shows the same sweep with the
//! paper form beside it.
//!
//! Bound: 1e-14 relative everywhere, also in the region that used to miss it
//! (`radcol::verify::sweep::in_hard_region`: P outside a thin-ish triangle, within two widths
//! of it), which is still reported on its own. Measured with this seed: 66 892 values in that
//! region, none above 1e-14, worst 8.9e-15 (it was 1.54e-13, ≈ 700 ulp, before the panel
//! route for shifted moments and the wider series range of the outside edge terms);
//! elsewhere 4.6e-15.

use radcol::verify::sweep::region_split;

#[test]
fn stable_f64_within_1e14_over_105k_random_points() {
    let s = region_split(15_000, 0xacc0);
    eprintln!("{s:#?}");
    assert!(s.samples >= 4 * 100_000, "{} values", s.samples);
    assert!(
        s.worst_elsewhere <= 1e-14,
        "outside the documented region: {:.3e} at {:?}",
        s.worst_elsewhere,
        s.worst_elsewhere_case
    );
    assert!(
        s.worst_in_region <= 1e-14,
        "in the documented region: {:.3e} at {:?}",
        s.worst_in_region,
        s.worst_in_region_case
    );
}

//! A bounded worst-case hunt (radcol::verify::hunt) in CI: random starts plus local search over
//! the collocation integral's input space (log-scales of the triangle's width, the foot's
//! distance from a vertex or an edge, the height, the normal's tilt), f64 against the 384-bit
//! closed form; the worst find's reference is checked against Lambert's formula at 512 bits.
//! The strict test fails on any find above its bound, 1e-14 relative or 4× the find's input
//! sensitivity where that is larger (`verify::hunt::sensitivity`), on the seeds whose earlier
//! finds are fixed and kept in tests/hunt_finds.rs (seed 4 found 0.84, seed 7 4.6e-8, seed 3
//! 9.6e-7 at budget 400). The other test checks the hunter itself: its worst find's 384-bit
//! reference agrees with Lambert's formula at 512 bits.

use radcol::verify::hunt;
use radcol::verify::methods::Kernel;

#[test]
fn hunt_reference_agrees_with_lambert() {
    let h = hunt::hunt(Kernel::Colloc, 200, 3);
    let w = h.worst.expect("some point has a value");
    let (how, digits) = hunt::independent_check(Kernel::Colloc, &w);
    assert!(h.evaluations >= 200);
    assert!(
        digits >= 30.0,
        "reference disagrees with {how}: {digits} digits"
    );
}

#[test]
fn bounded_collocation_hunt_finds_nothing_above_the_bound() {
    for seed in [3, 4, 7] {
        let h = hunt::hunt(Kernel::Colloc, 400, seed);
        let w = h.worst.expect("some point has a value");
        let (how, digits) = hunt::independent_check(Kernel::Colloc, &w);
        let bound = 1e-14f64.max(4.0 * w.sensitivity);
        eprintln!(
            "seed {seed}, {} evaluations: worst {:.2e} (bound {bound:.1e}, route {}) at {} ({how}: {digits:.0} digits)",
            h.evaluations, w.rel, w.route, w.inputs
        );
        assert!(
            digits >= 30.0,
            "reference disagrees with {how}: {digits} digits"
        );
        assert!(
            w.rel <= bound,
            "seed {seed}: hunt find {:.2e} > {bound:.1e} at {}",
            w.rel,
            w.inputs
        );
    }
}

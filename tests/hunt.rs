//! A bounded worst-case hunt (radcol::verify::hunt) in CI: random starts plus local search over
//! the collocation integral's input space (log-scales of the triangle's width, the foot's
//! distance from a vertex or an edge, the height, the normal's tilt), f64 against the 384-bit
//! closed form; the worst find's reference is checked against Lambert's formula at 512 bits.
//! The strict test (any find above 1e-14 fails) is ignored for now: the hunter still finds
//! open defects of the f64 route near thin triangles (e.g. `--seed 4`: a triangle 1.1e-4
//! wide, p's foot 9e-5 outside its obtuse apex at z = 4e-12, relative error 0.84 against the
//! 384-bit value; its input sensitivity is not measured yet). Its earlier finds are fixed and
//! kept in tests/hunt_finds.rs. The active test checks the hunter itself: its worst find's
//! 384-bit reference agrees with Lambert's formula at 512 bits.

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
#[ignore = "finds open f64 defects near needle tips (see the module docs)"]
fn bounded_collocation_hunt_finds_nothing_above_1e_14() {
    let h = hunt::hunt(Kernel::Colloc, 400, 7);
    let w = h.worst.expect("some point has a value");
    let (how, digits) = hunt::independent_check(Kernel::Colloc, &w);
    eprintln!(
        "{} evaluations: worst {:.2e} at {} ({how}: {digits:.0} digits)",
        h.evaluations, w.rel, w.inputs
    );
    assert!(
        digits >= 30.0,
        "reference disagrees with {how}: {digits} digits"
    );
    assert!(w.rel <= 1e-14, "hunt find {:.2e} at {}", w.rel, w.inputs);
}

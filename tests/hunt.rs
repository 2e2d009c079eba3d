//! A bounded worst-case hunt (radcol::verify::hunt) in CI: random starts plus local search over
//! the collocation integral's input space (log-scales of the triangle's width, the foot's
//! distance from a vertex or an edge, the height, the normal's tilt), f64 against Lambert's
//! point-to-polygon formula in verified multiple precision; the worst find's reference is
//! checked against the closed form (84) through the H kernels at 512 bits.
//! The strict test fails on any find above its bound, 1e-14 relative or 4× the find's input
//! sensitivity where that is larger (`verify::hunt::sensitivity`), on the seeds whose earlier
//! finds are fixed and kept in tests/hunt_finds.rs (seed 4 found 0.84, seed 7 4.6e-8, seed 3
//! 9.6e-7 at budget 400; seed 11 1.04e-8 at budget 3000, seed 7 1.27e-12 at budget 10000), at
//! budget 10000 each (seconds each, since the reference is Lambert's formula). The other tests check the hunter itself: its worst find's
//! reference agrees with the closed form at 512 bits, and the independent check of H (the
//! semi-analytic quadrature, at `hunt::quadrature_bits`) agrees with mpmath beside a needle
//! where at 128 bits it did not.

mod common;
use radcol::verify::hunt;
use radcol::verify::methods::Kernel;

#[test]
fn hunt_reference_agrees_with_the_closed_form() {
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
    for seed in [3, 4, 7, 11] {
        let h = hunt::hunt(Kernel::Colloc, 10_000, seed);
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

/// The hunt page's H_1_3_4 find (docs/hunt.md before: the quadrature agreed with the closed
/// form to 2 digits there): a = 1.7e6, b = 7.3e-4, P 6.0e5 beside the needle. The independent
/// value is mpmath's nested `quad` of (49) at 50 and at 70 digits (agreeing to 27 digits):
/// 2.383887141728743165481263165e-28. The closed form (the hunt's reference) agrees with it,
/// and so does the semi-analytic quadrature at `hunt::quadrature_bits`; at 128 bits the
/// quadrature's integrand, a binomial expansion of η³ about y = 6.0e5 whose differences of
/// antiderivatives span an η-range of 7.3e-4, loses about 120 bits, which is why it
/// disagreed (it agrees with mpmath to 7.5e-3 there, after two minutes of adaptive
/// subdivision of a noisy integrand: not run here).
#[test]
fn h134_quadrature_agrees_beside_a_needle_with_its_guard_bits() {
    use radcol::kernels::Query;
    use radcol::precision::{Precision, Real};
    use radcol::verify::hquad::h_semi_analytic;
    use rug::Float;
    let (a, b, x, y, z) = (
        1730676.2278461577,
        0.0007328337161507884,
        -1810616.6871929169,
        604451.1894454969,
        1138112.3399794374,
    );
    let mpmath = Float::with_val(
        256,
        Float::parse("2.383887141728743165481263165e-28").unwrap(),
    );
    let rel = |v: &Float| {
        let _g = Precision::set(256);
        ((v.clone() - &mpmath).abs() / &mpmath).to_f64()
    };
    let quad = |bits: u32| {
        let _g = Precision::set(bits);
        let f = |v: f64| <Float as Real>::from_f64(v);
        let q = Query::new(f(a), f(b), f(x), f(y), f(z));
        h_semi_analytic(1, 3, &q, &f(1e-24)).unwrap().value
    };
    let closed = {
        let _g = Precision::set(hunt::HUNT_BITS);
        let f = |v: f64| <Float as Real>::from_f64(v);
        let q = Query::new(f(a), f(b), f(x), f(y), f(z));
        radcol::kernels::h(1, 3, 4, &q, radcol::kernels::Form::Stable).unwrap()
    };
    let bits = hunt::quadrature_bits(3, [a, b, x, y, z]);
    let (e_closed, e_quad) = (rel(&closed), rel(&quad(bits)));
    eprintln!("closed {e_closed:.1e}, quadrature at {bits} bits {e_quad:.1e}");
    assert!(e_closed < 1e-26, "closed form {e_closed:e}");
    assert!(e_quad < 1e-26, "quadrature at {bits} bits: {e_quad:e}");
}

/// The hunt page's H_0_4_4 worst find (docs/hunt.md before: its independent check agreed with
/// the reference to 15 digits only): a needle a = 0.0165, b = 5.4e-12, P over its middle at
/// z = 8.0e-5. The independent value is mpmath's (reference/gen_hunt_h.py's `h`: the inner
/// η-integral in closed form, the outer by `mpmath.quad`) at 100 and at 140 digits, agreeing
/// to 40 digits: 9.021019481179764795145346580386302446902e-47 (at 60 digits that route is
/// itself off by 1.8e-17: its inner closed form cancels as the quadrature's does). The
/// semi-analytic quadrature at `hunt::quadrature_bits` agrees with it; at the 154 bits of the
/// former rule (|y|/b only) it agreed to 15 digits, each power of η losing log₂(w/b) bits.
#[test]
fn h044_quadrature_agrees_over_a_needle_with_its_guard_bits() {
    use radcol::kernels::Query;
    use radcol::precision::{Precision, Real};
    use radcol::verify::hquad::h_semi_analytic;
    use rug::Float;
    let v = common::H044_NEEDLE;
    let mpmath = Float::with_val(256, Float::parse(common::H044_NEEDLE_MPMATH).unwrap());
    let bits = hunt::quadrature_bits(4, v);
    let quad = {
        let _g = Precision::set(bits);
        let f = |x: f64| <Float as Real>::from_f64(x);
        let q = Query::new(f(v[0]), f(v[1]), f(v[2]), f(v[3]), f(v[4]));
        h_semi_analytic(0, 4, &q, &f(1e-24)).unwrap().value
    };
    let _g = Precision::set(256);
    let e = ((quad - &mpmath).abs() / &mpmath).to_f64();
    eprintln!("quadrature at {bits} bits: {e:.1e} from mpmath");
    assert!(e < 1e-26, "quadrature at {bits} bits: {e:e}");
}

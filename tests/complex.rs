//! radcol's generic complex arithmetic (`precision::Complex<R>`, written because
//! `num_complex::Complex<T>` needs `T: Num`, which `rug::Float` cannot implement) against an
//! independent implementation: `num_complex::Complex64`, on seeded random operands over many
//! magnitudes. Every operation must agree to a few ulps of the result's modulus.

use num_complex::Complex64;
use radcol::precision::Complex;
use radcol::verify::rng::SplitMix64;

fn close(a: &Complex<f64>, b: Complex64, ulps: f64) -> bool {
    let scale = b.norm().max(f64::MIN_POSITIVE);
    ((a.re - b.re).abs() + (a.im - b.im).abs()) <= ulps * f64::EPSILON * scale
}

#[test]
fn arithmetic_agrees_with_num_complex() {
    let mut rng = SplitMix64::new(0xc0);
    let mut draw = || {
        let mag = 10f64.powf(rng.range(-8.0, 8.0));
        Complex64::from_polar(mag, rng.range(-std::f64::consts::PI, std::f64::consts::PI))
    };
    for _ in 0..20_000 {
        let (x, y) = (draw(), draw());
        let (a, b) = (Complex::new(x.re, x.im), Complex::new(y.re, y.im));
        assert!(close(&(a.clone() + b.clone()), x + y, 2.0), "{x} + {y}");
        assert!(close(&(a.clone() - b.clone()), x - y, 2.0), "{x} - {y}");
        assert!(close(&(a.clone() * b.clone()), x * y, 4.0), "{x} * {y}");
        assert!(close(&(a.clone() / b.clone()), x / y, 8.0), "{x} / {y}");
        assert!(close(&a.recip(), x.inv(), 8.0), "1/{x}");
        assert!(close(&a.ln(), x.ln(), 4.0), "ln {x}");
        assert!(
            (a.abs() - x.norm()).abs() <= 2.0 * f64::EPSILON * x.norm(),
            "|{x}|"
        );
        assert!(
            (a.arg() - x.arg()).abs() <= 4.0 * f64::EPSILON * 3.2,
            "arg {x}"
        );
        let small = x / x.norm(); // |z| = 1 keeps exp in range
        let s = Complex::new(small.re, small.im);
        assert!(close(&s.exp(), small.exp(), 4.0), "exp {small}");
    }
}

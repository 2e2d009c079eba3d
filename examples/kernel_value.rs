//! One kernel value three ways: H_{1,0,4} on the standard triangle (0,0), (2,0), (2,1) seen
//! from (x, y, z) = (0.5, 0.2, 1e-6), in f64 and at 256 bits by the same generic closed form
//! (radcol::kernels::h), and at 256 bits by an independent route, the semi-analytic quadrature
//! of radcol::verify::hquad (inner integral of eq. (49) in closed form, outer adaptive
//! Gauss–Legendre). Prints the f64 error against the checked 256-bit value.
//!
//!     cargo run --release --example kernel_value

use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use radcol::verify::hquad::h_semi_analytic;
use rug::Float;

fn main() {
    let (m, n) = (1, 0);
    let (a, b, x, y, z) = (2.0, 1.0, 0.5, 0.2, 1e-6);
    let f64_value = kernels::h(m, n, 4, &Query::new(a, b, x, y, z), Form::Stable)
        .expect("a point off the triangle's plane has a value");

    let _bits = Precision::set(256);
    let f = <Float as Real>::from_f64;
    let q = Query::new(f(a), f(b), f(x), f(y), f(z));
    let closed = kernels::h(m, n, 4, &q, Form::Stable).expect("same point at 256 bits");
    let quad = h_semi_analytic(m, n, &q, &f(1e-60)).expect("quadrature of the same integral");

    let rel = |v: &Float| (v.clone() - &closed).abs().to_f64() / closed.to_f64().abs();
    let agree = -rel(&quad.value).max(1e-77).log10();
    println!("H_{{{m},{n},4}}(a = {a}, b = {b}; x = {x}, y = {y}, z = {z})");
    println!("  f64 closed form        {f64_value:.17e}");
    println!("  256-bit closed form    {}", closed.to_decimal());
    println!(
        "  256-bit quadrature     {} ({} evaluations)",
        quad.value.to_decimal(),
        quad.evaluations
    );
    println!("  closed form and quadrature agree to {agree:.1} digits");
    println!(
        "  f64 relative error     {:.2e}",
        rel(&<Float as Real>::from_f64(f64_value))
    );
    assert!(agree > 50.0, "the two 256-bit routes disagree");
}

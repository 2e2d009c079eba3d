//! Bad input gets a typed error with a message that names the problem — never a panic or NaN.

use radcol::kernels::{self, Form, HError, Query};

#[allow(clippy::too_many_arguments)] // mirrors the CLI: m, n, p, a, b, x, y, z and the form
fn h(
    m: u32,
    n: u32,
    p: u32,
    a: f64,
    b: f64,
    x: f64,
    y: f64,
    z: f64,
    form: Form,
) -> Result<f64, HError> {
    kernels::h(m, n, p, &Query::new(a, b, x, y, z), form)
}

#[test]
fn non_finite_inputs_are_named() {
    for (i, name) in ["a", "b", "x", "y", "z"].iter().enumerate() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut v = [2.0, 1.0, 0.5, 0.2, 0.1];
            v[i] = bad;
            let e = h(0, 0, 4, v[0], v[1], v[2], v[3], v[4], Form::Stable).unwrap_err();
            assert_eq!(e, HError::NonFinite { name });
            assert!(e.to_string().contains(&format!("'{name}'")), "{e}");
        }
    }
}

#[test]
fn degenerate_triangles_are_rejected() {
    for (a, b) in [(0.0, 1.0), (1.0, 0.0), (-1.0, 1.0), (1.0, -2.0)] {
        let e = h(0, 0, 4, a, b, 0.5, 0.2, 0.1, Form::Stable).unwrap_err();
        assert!(matches!(e, HError::BadTriangle { .. }), "{e:?}");
        assert!(e.to_string().contains("a > 0 and b > 0"));
    }
}

#[test]
fn negative_height_is_rejected() {
    let e = h(1, 0, 4, 2.0, 1.0, 0.5, 0.2, -1e-3, Form::Stable).unwrap_err();
    assert!(matches!(e, HError::NegativeZ { .. }));
}

#[test]
fn point_on_the_triangle_with_zero_height_is_singular() {
    // interior, on each edge, at each vertex: the integral diverges
    for (x, y) in [
        (1.0, 0.25),
        (1.0, 0.0),
        (2.0, 0.5),
        (1.0, 0.5),
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
    ] {
        for form in [Form::Stable, Form::Paper] {
            let e = h(0, 0, 4, 2.0, 1.0, x, y, 0.0, form).unwrap_err();
            assert!(matches!(e, HError::Singular { .. }), "({x},{y}): {e:?}");
            assert!(e.to_string().contains("diverges"));
        }
    }
}

#[test]
fn zero_height_off_the_triangle_is_a_finite_number() {
    for (x, y) in [
        (-1.0, 0.3),
        (5.0, 0.0),
        (-1.0, -0.5),
        (2.0, 1.5),
        (1.0, 0.5000001),
    ] {
        let v = h(1, 1, 4, 2.0, 1.0, x, y, 0.0, Form::Stable).unwrap();
        assert!(v.is_finite() && v > 0.0, "({x},{y}): {v}");
    }
}

#[test]
fn paper_form_at_zero_height_is_an_error_not_nan() {
    let e = h(0, 0, 4, 2.0, 1.0, -1.0, 0.3, 0.0, Form::Paper).unwrap_err();
    assert_eq!(e, HError::PaperAtZeroZ);
}

#[test]
fn unsupported_kernels_say_what_is_supported() {
    for (m, n, p) in [(5, 0, 4), (0, 5, 4), (3, 2, 4), (0, 0, 3), (2, 1, 2)] {
        let e = h(m, n, p, 2.0, 1.0, 0.5, 0.2, 0.1, Form::Stable).unwrap_err();
        assert_eq!(e, HError::Unsupported { m, n, p });
        assert!(e.to_string().contains("supported"));
    }
}

#[test]
fn extreme_but_valid_inputs_give_finite_values() {
    // huge and tiny scales, far offsets: finite and positive (the values themselves are
    // checked against 256 bits in tests/properties.rs and tests/sweep.rs)
    for (a, b, x, y, z) in [
        (1e-150, 1e-150, 5e-151, 1e-151, 1e-150),
        (1e100, 1e100, 5e99, 1e99, 1e98),
        (1.0, 1.0, 1e12, -1e12, 1.0),
        (1.0, 1e-12, 0.5, 1e-13, 1e-14),
    ] {
        let m = kernels::moments(&Query::new(a, b, x, y, z), Form::Stable).unwrap();
        for v in [m.h00, m.h10, m.h01, m.h11] {
            assert!(v.is_finite() && v > 0.0, "({a},{b},{x},{y},{z}): {v}");
        }
    }
}

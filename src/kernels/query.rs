//! The query and result types of the H functions: which form ([`Form`]), the standard
//! triangle and point ([`Query`], eq. (49)), the four moments of degree ≤ 1 ([`Moments`]) and
//! why a value does not exist ([`HError`]). A leaf of the kernel layer.

use crate::precision::Real;
use std::fmt;

/// Which formula evaluates an H function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Form {
    /// Stable closed form (with the far-field Gauss switch in f64).
    #[default]
    Stable,
    /// The paper's direct route, for comparison.
    Paper,
}

impl std::str::FromStr for Form {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "stable" => Ok(Form::Stable),
            "paper" => Ok(Form::Paper),
            other => Err(format!(
                "unknown form '{other}' (expected 'stable' or 'paper')"
            )),
        }
    }
}

/// Why an H function has no value for the given input.
#[derive(Clone, Debug, PartialEq)]
pub enum HError {
    /// An input was NaN or infinite.
    NonFinite { name: &'static str },
    /// a or b was not strictly positive.
    BadTriangle { a: f64, b: f64 },
    /// z < 0 (z is a distance above the plane of Δ; use |z|).
    NegativeZ { z: f64 },
    /// z = 0 with (x, y) in the closed triangle: the integral diverges.
    Singular { x: f64, y: f64 },
    /// The (m, n, p) combination is not implemented.
    Unsupported { m: u32, n: u32, p: u32 },
    /// The paper form divides by z² and has no value at z = 0.
    PaperAtZeroZ,
    /// The value exists but lies beyond f64's range (above `f64::MAX`, or a positive value
    /// below the smallest normal f64): `log2` is log₂ of its magnitude (see [`super::scale`]).
    OutOfRange { log2: f64 },
}

impl fmt::Display for HError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HError::NonFinite { name } => write!(f, "input '{name}' is not a finite number"),
            HError::BadTriangle { a, b } => write!(
                f,
                "the standard triangle needs legs a > 0 and b > 0 (got a = {a}, b = {b})"
            ),
            HError::NegativeZ { z } => write!(
                f,
                "z = {z} is negative: z is the height of the point above the triangle's plane (use |z|)"
            ),
            HError::Singular { x, y } => write!(
                f,
                "the integral diverges: z = 0 and (x, y) = ({x}, {y}) lies in the closed triangle"
            ),
            HError::Unsupported { m, n, p } => {
                write!(
                    f,
                    "H_{{{m},{n},{p}}} is not implemented (supported: p = 2 with m + n ≤ 2, p = 4 with m + n ≤ 4)"
                )
            }
            HError::PaperAtZeroZ => write!(
                f,
                "the paper form divides by z² and has no value at z = 0 (use --form stable)"
            ),
            HError::OutOfRange { log2 } => write!(
                f,
                "the value (about 2^{log2:.0} = 1e{:.0}) is beyond the range of f64 (normal numbers 2.2e-308 to 1.8e308); evaluate at higher precision",
                log2 * std::f64::consts::LOG10_2
            ),
        }
    }
}

impl std::error::Error for HError {}

/// A point (x, y, z) in the local frame of the standard triangle with legs a, b.
#[derive(Clone, Debug)]
pub struct Query<R> {
    pub a: R,
    pub b: R,
    pub x: R,
    pub y: R,
    pub z: R,
}

impl<R: Real> Query<R> {
    pub fn new(a: R, b: R, x: R, y: R, z: R) -> Self {
        Query { a, b, x, y, z }
    }

    /// The same query rounded to f64 (for the f64 route policies and f64-only routes).
    pub fn to_f64(&self) -> Query<f64> {
        Query::new(
            self.a.to_f64(),
            self.b.to_f64(),
            self.x.to_f64(),
            self.y.to_f64(),
            self.z.to_f64(),
        )
    }

    /// Check the input: finite, a, b > 0, z ≥ 0, and not (z = 0 with (x, y) in Δ).
    pub fn validate(&self) -> Result<(), HError> {
        for (name, v) in [
            ("a", &self.a),
            ("b", &self.b),
            ("x", &self.x),
            ("y", &self.y),
            ("z", &self.z),
        ] {
            if !v.is_finite() {
                return Err(HError::NonFinite { name });
            }
        }
        if self.a <= R::zero() || self.b <= R::zero() {
            return Err(HError::BadTriangle {
                a: self.a.to_f64(),
                b: self.b.to_f64(),
            });
        }
        if self.z < R::zero() {
            return Err(HError::NegativeZ { z: self.z.to_f64() });
        }
        if self.z.is_zero() && self.in_closed_triangle() {
            return Err(HError::Singular {
                x: self.x.to_f64(),
                y: self.y.to_f64(),
            });
        }
        Ok(())
    }

    /// The signed distance h = (b x − a y)/√(a² + b²) from P to the hypotenuse's line (> 0 on
    /// the triangle's side), as [`super::edges::Edges::new`] computes it: [`Real::mul_sub`]
    /// (one rounding where the products cancel) times 1/ℓ as [`Real::recip_hypot`]. The
    /// inside test [`Query::in_closed_triangle`] uses this too, so that the two agree in sign.
    pub fn hyp_h(&self) -> R {
        self.hyp_h_with(&R::recip_hypot(&self.a, &self.b))
    }

    /// [`Query::hyp_h`] with 1/ℓ given (as [`Real::recip_hypot`] returns it).
    pub fn hyp_h_with(&self, il: &(R, R)) -> R {
        R::mul_hi_lo(&R::mul_sub(&self.b, &self.x, &self.a, &self.y), il)
    }

    /// (x, y) ∈ closed Δ, decided from the signs of the three signed edge distances h, each
    /// computed as [`super::edges::Edges::new`] computes it (y, a − x and [`Query::hyp_h`]),
    /// so that the two always agree.
    pub fn in_closed_triangle(&self) -> bool {
        let (a, x, y) = (&self.a, &self.x, &self.y);
        let h_hyp = self.hyp_h();
        *y >= R::zero() && a.clone() - x >= R::zero() && h_hyp >= R::zero()
    }
}

/// The moments radcol evaluates for p = 4 with m, n ∈ {0, 1}.
#[derive(Clone, Debug, PartialEq)]
pub struct Moments<R> {
    pub h00: R,
    pub h10: R,
    pub h01: R,
    pub h11: R,
}

impl<R: Real> Moments<R> {
    /// Each moment rounded to the current working precision.
    pub fn to_current_precision(&self) -> Self {
        Moments {
            h00: self.h00.to_current_precision(),
            h10: self.h10.to_current_precision(),
            h01: self.h01.to_current_precision(),
            h11: self.h11.to_current_precision(),
        }
    }

    /// [h00, h10, h01, h11].
    pub fn into_vec(self) -> Vec<R> {
        vec![self.h00, self.h10, self.h01, self.h11]
    }

    /// From [h00, h10, h01, h11] (the order of [`Moments::into_vec`]).
    pub fn from_vec(v: Vec<R>) -> Self {
        assert_eq!(v.len(), 4, "four moments");
        let mut it = v.into_iter();
        let mut next = || it.next().expect("four moments");
        Moments {
            h00: next(),
            h10: next(),
            h01: next(),
            h11: next(),
        }
    }

    pub fn get(&self, m: u32, n: u32) -> Option<&R> {
        match (m, n) {
            (0, 0) => Some(&self.h00),
            (1, 0) => Some(&self.h10),
            (0, 1) => Some(&self.h01),
            (1, 1) => Some(&self.h11),
            _ => None,
        }
    }
}

impl<R: Real> crate::precision::Rounded for Query<R> {
    fn rounded(&self) -> Self {
        let w = |v: &R| v.to_current_precision();
        Query::new(w(&self.a), w(&self.b), w(&self.x), w(&self.y), w(&self.z))
    }
}

impl<R: Real> crate::precision::Rounded for Moments<R> {
    fn rounded(&self) -> Self {
        self.to_current_precision()
    }
}

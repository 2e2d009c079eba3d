//! The H functions of the paper (Definition 4.1, eq. 49) on the standard integral domain
//! Δ = {(ξ, η): 0 ≤ ξ ≤ a, 0 ≤ η ≤ (b/a) ξ}, the right triangle (0,0), (a,0), (a,b):
//!
//! ```text
//! H_{m,n,p}(x, y, z) = ∫∫_Δ ξ^m η^n / ((x−ξ)² + (y−η)² + z²)^{p/2} dξ dη
//! ```
//!
//! Two forms are implemented, both generic over [`Real`]:
//! - [`Form::Stable`] (default): the edge decomposition of [`stable`] with the subtended angle
//!   taken exactly and no O(1/z²) terms that cancel; in f64, points far from Δ (or from a thin
//!   Δ) switch to the Gauss rule of [`farfield`] where the closed form would cancel.
//! - [`Form::Paper`]: the textbook route of §4.1 (H_{0,0} as a sum of arctangents with 1/z²
//!   factors, H_{1,0} = x·H_{0,0} − (56), H_{0,1} by the paper's printed formula, H_{1,1} from
//!   (61)–(62)), kept for comparison: it cancels catastrophically as z → 0 and far away.
//!
//! Beyond m, n ≤ 1 (one stable form each): [`h2`] gives H_{m,n,2} for m + n ≤ 2 (H_{0,0,2} by
//! Li₂/Clausen per edge), and [`recursion`] H_{m,n,4} for m + n ≤ 4 by Lemma 4.2 (eqs. 63–64).
//!
//! Scale: in f64 every entry point ([`h`], [`h00`], [`moments`], [`about_p`], [`h2::moments2`],
//! [`h2::h002`], [`recursion::h4_table`]) computes at scale ~1 by the exact power-of-two
//! normalisation of [`scale`] (H_{m,n,p} is homogeneous of degree m + n + 2 − p), so lengths
//! of 1e±300 are as accurate as lengths of 1; a value beyond f64's range is
//! [`HError::OutOfRange`].

pub mod edges;
pub mod farfield;
pub mod h2;
pub mod panels;
pub mod paper;
pub mod recursion;
pub mod scale;
pub mod stable;

use crate::precision::{Precision, Real};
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
    /// below the smallest normal f64): `log2` is log₂ of its magnitude (see [`scale`]).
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

    /// (x, y) ∈ closed Δ, decided exactly from the signs the edge decomposition uses.
    pub fn in_closed_triangle(&self) -> bool {
        let e = edges::Edges::new(self);
        e.edges.iter().all(|ed| ed.h >= R::zero())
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

/// Guard bits for a multiple-precision closed-form evaluation at `q` (0 in f64).
fn guard_bits<R: Real>(q: &Query<R>) -> u32 {
    if R::precision_bits() > 64 {
        farfield::cancellation_bits(q)
    } else {
        0
    }
}

/// Run `f` on `q` with `extra` guard bits (multiple precision only), rounding the result back.
fn with_guard_bits<R: Real, T, F, B>(q: &Query<R>, extra: u32, f: F, back: B) -> T
where
    F: FnOnce(&Query<R>) -> T,
    B: FnOnce(T) -> T,
{
    if extra == 0 || R::precision_bits() <= 64 {
        return f(q);
    }
    let wide = {
        let _g = Precision::set(R::precision_bits() + extra + 16);
        let w = |v: &R| v.to_current_precision();
        f(&Query::new(w(&q.a), w(&q.b), w(&q.x), w(&q.y), w(&q.z)))
    };
    back(wide)
}

/// H_{0,0,4}, H_{1,0,4}, H_{0,1,4}, H_{1,1,4} at one point, sharing the edge geometry.
pub fn moments<R: Real>(q: &Query<R>, form: Form) -> Result<Moments<R>, HError> {
    q.validate()?;
    let outs = [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(m, n)| scale::Out::h(m, n, 4));
    let v = scale::run(q, &outs, |q| moments_at(q, form).map(|m| m.into_vec()))?;
    Ok(Moments::from_vec(v))
}

/// [`moments`] at the caller's scale (input validated).
fn moments_at<R: Real>(q: &Query<R>, form: Form) -> Result<Moments<R>, HError> {
    match form {
        Form::Stable => {
            if let Some(m) = farfield::moments_if_far(q) {
                return Ok(m);
            }
            if R::precision_bits() <= 64 {
                let (h, j, mag) = stable::moments_about_p_and_magnitude(q);
                return Ok(farfield::refine(q, h, &j, Some(&mag)));
            }
            let extra = farfield::cancellation_bits(q);
            Ok(with_guard_bits(q, extra, stable::moments, |m| {
                m.to_current_precision()
            }))
        }
        Form::Paper => {
            if q.z.is_zero() {
                return Err(HError::PaperAtZeroZ);
            }
            Ok(paper::moments(q))
        }
    }
}

/// The moments about P, J_{i,j} = ∫∫_Δ (ξ−x)^i (η−y)^j / D² (i, j ≤ 1), stored in a
/// [`Moments`] as (h00, h10, h01, h11) = (J00, J10, J01, J11). This is what the collocation
/// integral of SPEC §2 needs, and it is computed directly (edge line integrals, or the Gauss
/// rule with relative weights far away) rather than as H_{1,0} − x·H_{0,0}, which cancels
/// when P is far from Δ. Stable form only.
pub fn about_p<R: Real>(q: &Query<R>) -> Result<Moments<R>, HError> {
    q.validate()?;
    let outs = [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(i, j)| scale::Out::j(i, j, 4));
    let v = scale::run(q, &outs, |q| Ok(about_p_at(q).into_vec()))?;
    Ok(Moments::from_vec(v))
}

/// [`about_p`] at the caller's scale (input validated).
fn about_p_at<R: Real>(q: &Query<R>) -> Moments<R> {
    if let Some(m) = farfield::about_p_if_far(q) {
        return m;
    }
    let extra = guard_bits(q);
    with_guard_bits(
        q,
        extra,
        |q| {
            let e = edges::Edges::new(q);
            let (h00, mag) = stable::h00_and_magnitude(&e, q);
            let h00 = farfield::refine_h00(q, h00, &mag);
            let (j10, j01, j11) = stable::moments_about_p(&e, q);
            Moments {
                h00,
                h10: j10,
                h01: j01,
                h11: j11,
            }
        },
        |m| m.to_current_precision(),
    )
}

/// H_{0,0,4} alone (the degree-0 collocation kernel): the cheapest entry point.
pub fn h00<R: Real>(q: &Query<R>, form: Form) -> Result<R, HError> {
    q.validate()?;
    scale::run1(q, scale::Out::h(0, 0, 4), |q| h00_at(q, form))
}

/// [`h00`] at the caller's scale (input validated).
fn h00_at<R: Real>(q: &Query<R>, form: Form) -> Result<R, HError> {
    match form {
        Form::Stable => {
            if let Some(m) = farfield::h00_if_far(q) {
                return Ok(m);
            }
            let extra = guard_bits(q);
            Ok(with_guard_bits(
                q,
                extra,
                |q| {
                    let (v, mag) = stable::h00_and_magnitude(&edges::Edges::new(q), q);
                    farfield::refine_h00(q, v, &mag)
                },
                |v| v.to_current_precision(),
            ))
        }
        Form::Paper => {
            if q.z.is_zero() {
                return Err(HError::PaperAtZeroZ);
            }
            Ok(paper::h00(&edges::Edges::new(q), q))
        }
    }
}

/// H_{m,n,p}(x, y, z) on the standard triangle with legs a, b.
///
/// - p = 4, m, n ≤ 1: [`h00`] / [`moments`] in the requested form;
/// - p = 4, m + n ≤ 4 otherwise: the recursion of Lemma 4.2 ([`recursion`]);
/// - p = 2, m + n ≤ 2: the closed forms of [`h2`].
///
/// The p = 2 and recursion paths have one (stable) form; `form` only selects for m, n ≤ 1, p = 4.
pub fn h<R: Real>(m: u32, n: u32, p: u32, q: &Query<R>, form: Form) -> Result<R, HError> {
    // in u64: m + n of two u32 cannot wrap (m = 2³² − 1, n = 1 would otherwise pass as 0)
    let degree = m as u64 + n as u64;
    let supported = match p {
        2 => degree <= 2,
        4 => degree <= 4,
        _ => false,
    };
    if !supported {
        return Err(HError::Unsupported { m, n, p });
    }
    q.validate()?;
    // scaled here for this one value, so that another entry of the same table being beyond
    // f64's range (H_{0,0,4} ~ λ⁻² beside H_{1,1,4} ~ λ⁰) does not make this one an error
    scale::run1(q, scale::Out::h(m, n, p), |q| h_at(m, n, p, q, form))
}

/// [`h`] at the caller's scale (supported and validated).
fn h_at<R: Real>(m: u32, n: u32, p: u32, q: &Query<R>, form: Form) -> Result<R, HError> {
    match p {
        2 => {
            if (m, n) == (0, 0) {
                return h2::h002(q);
            }
            return Ok(h2::moments2(q)?.swap_remove(h2::idx(m, n)));
        }
        _ if m > 1 || n > 1 => return recursion::h4(m, n, q),
        _ => {}
    }
    if (m, n) == (0, 0) {
        return h00(q, form);
    }
    let all = moments(q, form)?;
    Ok(all.get(m, n).cloned().expect("m, n checked above"))
}

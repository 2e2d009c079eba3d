//! Multiple precision: `rug::Float` (MPFR, correctly rounded) as a [`Real`], at a precision
//! chosen at run time.
//!
//! The precision of newly created constants is a per-thread setting, changed with the guard
//! [`Precision::set`]; arithmetic on existing values keeps the precision of its left operand,
//! as MPFR does. Code that starts a computation at a given precision should hold the guard for
//! its whole duration.

use super::Real;
use rug::Float;
use rug::float::Constant;
use rug::ops::Pow;
use std::cell::Cell;

/// Default precision of a thread that never set one (bits).
pub const DEFAULT_BITS: u32 = 256;

thread_local! {
    static BITS: Cell<u32> = const { Cell::new(DEFAULT_BITS) };
    /// The thread's work budget in bits (see [`WorkBudget`]).
    static CAP: Cell<u32> = const { Cell::new(1 << 20) };
    /// Whether a precision above the budget was asked for since the budget was set.
    static CAPPED: Cell<bool> = const { Cell::new(false) };
}

/// The current thread's multiple-precision working precision, in bits.
pub fn bits() -> u32 {
    BITS.with(|b| b.get())
}

/// A guard that sets the thread's working precision and restores the previous one on drop.
#[must_use = "the precision is restored when the guard is dropped"]
pub struct Precision {
    previous: u32,
}

impl Precision {
    /// Set the working precision to `bits` (at least 2, at most 1<<20) until the guard drops.
    ///
    /// Under a [`WorkBudget`], a precision above the budget is lowered to it and the budget
    /// records that it was exceeded: the caller then discards the result.
    pub fn set(bits: u32) -> Precision {
        let mut bits = bits.clamp(2, 1 << 20);
        let cap = CAP.with(|c| c.get());
        if bits > cap {
            CAPPED.with(|c| c.set(true));
            bits = cap;
        }
        let previous = BITS.with(|b| b.replace(bits));
        Precision { previous }
    }

    /// [`Precision::set`] outside the [`WorkBudget`], for the series tables of
    /// `special::li2::coeffs` only: they are built at a fixed offset from a working precision
    /// that is itself under the budget (its own 32 guard bits, and π's hi/lo split at twice
    /// it), so their cost stays bounded by the budget's, and counting them against it made a
    /// working precision at the budget's edge fail that needed nothing more (H_{0,4,4} by a
    /// needle at `--prec 384`: the evaluation at 1408 bits within a cap of 1408, π's split
    /// asked for 1440; issue 11).
    pub fn set_for_tables(bits: u32) -> Precision {
        let bits = bits.clamp(2, 1 << 21);
        let previous = BITS.with(|b| b.replace(bits));
        Precision { previous }
    }
}

/// A bound on the working precision of everything this thread computes until the guard drops:
/// the cost of multiple precision grows with the square of the bits or faster, so a bound on
/// them bounds the work of an evaluation whose fallbacks ask for ever more bits. A precision
/// asked for above the bound is lowered to it and [`WorkBudget::exceeded`] turns true — the
/// result computed under it is then not to be trusted (the checked entry points of
/// `validate::checked` answer with a work-limit error instead).
#[must_use = "the budget is lifted when the guard is dropped"]
pub struct WorkBudget {
    previous_cap: u32,
    previous_capped: bool,
}

impl WorkBudget {
    pub fn set(max_bits: u32) -> WorkBudget {
        let previous_cap = CAP.with(|c| c.replace(max_bits.max(2)));
        let previous_capped = CAPPED.with(|c| c.replace(false));
        WorkBudget {
            previous_cap,
            previous_capped,
        }
    }

    /// Whether a precision above the budget was asked for since it was set.
    pub fn exceeded(&self) -> bool {
        CAPPED.with(|c| c.get())
    }
}

impl Drop for WorkBudget {
    fn drop(&mut self) {
        CAP.with(|c| c.set(self.previous_cap));
        CAPPED.with(|c| c.set(self.previous_capped));
    }
}

impl Drop for Precision {
    fn drop(&mut self) {
        BITS.with(|b| b.set(self.previous));
    }
}

/// Decimal digits that carry information at `bits` of binary precision (plus one guard digit).
pub fn decimal_digits(bits: u32) -> usize {
    ((bits as f64) * std::f64::consts::LOG10_2).ceil() as usize + 1
}

impl Real for Float {
    const FIXED: bool = false;
    fn from_f64(v: f64) -> Self {
        Float::with_val(bits().max(53), v)
    }
    fn from_i64(v: i64) -> Self {
        Float::with_val(bits().max(64), v)
    }
    fn to_f64(&self) -> f64 {
        Float::to_f64(self)
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        let parsed = Float::parse(s.trim()).ok()?;
        Some(Float::with_val(bits(), parsed))
    }
    fn to_decimal(&self) -> String {
        self.to_string_radix(10, Some(decimal_digits(self.prec())))
    }
    fn precision_bits() -> u32 {
        bits()
    }
    fn to_current_precision(&self) -> Self {
        Float::with_val(bits(), self)
    }
    fn pi() -> Self {
        Float::with_val(bits(), Constant::Pi)
    }
    fn sqrt(&self) -> Self {
        self.clone().sqrt()
    }
    fn abs(&self) -> Self {
        self.clone().abs()
    }
    fn ln(&self) -> Self {
        self.clone().ln()
    }
    fn ln_1p(&self) -> Self {
        self.clone().ln_1p()
    }
    fn exp(&self) -> Self {
        self.clone().exp()
    }
    fn sin(&self) -> Self {
        self.clone().sin()
    }
    fn cos(&self) -> Self {
        self.clone().cos()
    }
    fn atan(&self) -> Self {
        self.clone().atan()
    }
    fn atan2(&self, x: &Self) -> Self {
        self.clone().atan2(x)
    }
    fn ldexp(&self, e: i32) -> Self {
        self.clone() << e
    }
    fn powi(&self, n: i32) -> Self {
        self.clone().pow(n)
    }
    fn is_finite(&self) -> bool {
        Float::is_finite(self)
    }
    fn is_zero(&self) -> bool {
        Float::is_zero(self)
    }
    fn hypot(&self, other: &Self) -> Self {
        self.clone().hypot(other)
    }
    fn sqr(&self) -> Self {
        self.clone().square()
    }
    fn mul_add(a: &Self, b: &Self, c: &Self) -> Self {
        a.clone().mul_add(b, c)
    }
    /// a·b − c·d with one rounding (MPFR's fmms). Extra working bits do not make the plain
    /// two-rounding form safe: where the products cancel, its error is an ulp of a·b, which
    /// is as large relative to the result at 256 bits as at 53 (this made the edge distance
    /// h = (b x − a y)/L of the kernels wrong in sign ulps from a vertex, and the collocation
    /// integral over a vertex differ by 15 % between 256, 384 and 512 bits).
    fn mul_sub(a: &Self, b: &Self, c: &Self, d: &Self) -> Self {
        a.clone().mul_sub_mul(b, c, d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guard_sets_and_restores() {
        let outer = bits();
        {
            let _g = Precision::set(512);
            assert_eq!(bits(), 512);
            assert_eq!(<Float as Real>::pi().prec(), 512);
        }
        assert_eq!(bits(), outer);
    }

    #[test]
    fn pi_digits_match_known_value() {
        // π to 60 digits, from the OEIS entry A000796 (independent of MPFR).
        let _g = Precision::set(256);
        let want = "3.14159265358979323846264338327950288419716939937510582097494";
        let got = <Float as Real>::pi().to_decimal();
        assert!(got.starts_with(&want[..60]), "{got}");
    }
}

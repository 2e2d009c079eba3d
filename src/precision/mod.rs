//! Precision layer: the [`Real`] trait that every formula in radcol is written against, its two
//! implementations (`f64`, and `rug::Float` at a precision chosen at run time, see [`mp`]), and a
//! complex type over it ([`Complex`]).
//!
//! Writing each formula once, generic over `Real`, is what lets radcol check an f64 result by
//! recomputing it at 256 or 512 bits with the *same* code path (the mpmath way), and it keeps the
//! stable and the paper forms of the H functions comparable term by term.
//!
//! Constants (`from_f64`, `pi`, …) of a multiple-precision `Real` are created at the precision
//! set for the current thread (see [`mp::Precision`]); f64 ignores it.

pub mod complex;
pub mod eft;
pub mod mp;

pub use complex::Complex;
pub use mp::{Precision, WorkBudget};

use std::fmt::{Debug, Display};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real number type radcol can compute with: `f64`, or `rug::Float` (MPFR).
///
/// Operations are by value (cloning is free for f64); the `&Self` right-hand sides avoid clones
/// in multiple precision.
pub trait Real:
    Rounded
    + Clone
    + Debug
    + Display
    + PartialOrd
    + PartialEq
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + for<'a> Div<&'a Self, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + for<'a> AddAssign<&'a Self>
    + for<'a> SubAssign<&'a Self>
    + for<'a> MulAssign<&'a Self>
    + for<'a> DivAssign<&'a Self>
{
    /// The value `v`, exactly (every f64 is representable at ≥ 53 bits).
    fn from_f64(v: f64) -> Self;
    /// The integer `v`, exactly for |v| < 2^53.
    fn from_i64(v: i64) -> Self {
        Self::from_f64(v as f64)
    }
    /// Nearest f64.
    fn to_f64(&self) -> f64;
    /// Parse a decimal string at the current precision (correctly rounded for rug).
    fn parse_decimal(s: &str) -> Option<Self>;
    /// All the digits this precision carries, as a decimal string that parses back exactly.
    fn to_decimal(&self) -> String;
    /// This value rounded to the current working precision (identity for f64).
    fn to_current_precision(&self) -> Self {
        self.clone()
    }
    /// Mantissa bits of this type at the current precision (53 for f64).
    fn precision_bits() -> u32;
    /// True for a type whose precision and exponent range are fixed by the type (f64: IEEE
    /// double); false for MPFR, whose precision is chosen at run time — so a computation can
    /// add guard bits ([`with_guard_bits`]) — and whose exponent range holds anything radcol
    /// computes. Generic code asks this, never the type or its precision, to choose between a
    /// route that needs no extra precision and one that buys it.
    const FIXED: bool;
    /// Unit roundoff 2^(1−p).
    fn epsilon() -> Self {
        let p = Self::precision_bits() as i32;
        Self::one().ldexp(1 - p)
    }

    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    fn one() -> Self {
        Self::from_f64(1.0)
    }
    fn pi() -> Self;

    fn sqrt(&self) -> Self;
    fn abs(&self) -> Self;
    fn ln(&self) -> Self;
    /// ln(1 + self), accurate for small self.
    fn ln_1p(&self) -> Self;
    fn exp(&self) -> Self;
    fn sin(&self) -> Self;
    fn cos(&self) -> Self;
    fn atan(&self) -> Self;
    /// atan2(self, x): the angle of (x, self), in (−π, π].
    fn atan2(&self, x: &Self) -> Self;
    /// self · 2^e, exactly.
    fn ldexp(&self, e: i32) -> Self;
    fn powi(&self, n: i32) -> Self {
        let mut base = self.clone();
        let mut k = n.unsigned_abs();
        let mut acc = Self::one();
        while k > 0 {
            if k & 1 == 1 {
                acc *= &base;
            }
            base = base.clone() * &base;
            k >>= 1;
        }
        if n < 0 { Self::one() / acc } else { acc }
    }
    fn is_finite(&self) -> bool;
    /// a·b − c·d with one rounding's worth of error where the products nearly cancel
    /// (Kahan's fused-multiply-add algorithm in f64; MPFR's fused a·b − c·d in multiple
    /// precision). This default (two roundings) is for implementations without either.
    fn mul_sub(a: &Self, b: &Self, c: &Self, d: &Self) -> Self {
        a.clone() * b - c.clone() * d
    }
    /// a·b + c with a single rounding (fused multiply-add).
    fn mul_add(a: &Self, b: &Self, c: &Self) -> Self {
        a.clone() * b + c
    }
    fn is_zero(&self) -> bool {
        *self == Self::zero()
    }
    fn max(self, other: Self) -> Self {
        if other > self { other } else { self }
    }
    fn min(self, other: Self) -> Self {
        if other < self { other } else { self }
    }
    fn sqr(&self) -> Self {
        self.clone() * self
    }
    fn hypot(&self, other: &Self) -> Self {
        (self.sqr() + other.sqr()).sqrt()
    }
    /// 1/√(a² + b²) as an unevaluated sum hi + lo: in f64 a double-double (relative error
    /// ~2⁻¹⁰⁴ where a², b² are normal: 1/hypot rounds twice, up to 2 ulps, and the
    /// hypotenuse's direction, normal and distances of [`crate::kernels::edges`], each a
    /// product with it, inherited that: [`Real::mul_hi_lo`] rounds each once); this
    /// default (multiple precision, at its working precision) is (1/hypot, 0).
    fn recip_hypot(a: &Self, b: &Self) -> (Self, Self) {
        (Self::one() / &a.hypot(b), Self::zero())
    }
    /// v·(hi + lo) for a pair of [`Real::recip_hypot`], rounded about once (v·hi + v·lo
    /// with one fused multiply-add; v·hi, correctly rounded, where lo = 0).
    fn mul_hi_lo(v: &Self, (hi, lo): &(Self, Self)) -> Self {
        if lo.is_zero() {
            v.clone() * hi
        } else {
            Self::mul_add(v, hi, &(v.clone() * lo))
        }
    }
    /// 1, 0 or −1.
    fn signum0(&self) -> Self {
        if *self > Self::zero() {
            Self::one()
        } else if *self < Self::zero() {
            -Self::one()
        } else {
            Self::zero()
        }
    }
}

impl Real for f64 {
    const FIXED: bool = true;
    #[inline]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline]
    fn from_i64(v: i64) -> Self {
        v as f64
    }
    #[inline]
    fn to_f64(&self) -> f64 {
        *self
    }
    fn parse_decimal(s: &str) -> Option<Self> {
        s.trim().parse().ok()
    }
    fn to_decimal(&self) -> String {
        format!("{:e}", self)
    }
    #[inline]
    fn precision_bits() -> u32 {
        53
    }
    #[inline]
    fn epsilon() -> Self {
        f64::EPSILON
    }
    #[inline]
    fn zero() -> Self {
        0.0
    }
    #[inline]
    fn one() -> Self {
        1.0
    }
    #[inline]
    fn pi() -> Self {
        std::f64::consts::PI
    }
    #[inline]
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
    #[inline]
    fn abs(&self) -> Self {
        f64::abs(*self)
    }
    #[inline]
    fn ln(&self) -> Self {
        f64::ln(*self)
    }
    #[inline]
    fn ln_1p(&self) -> Self {
        f64::ln_1p(*self)
    }
    #[inline]
    fn exp(&self) -> Self {
        f64::exp(*self)
    }
    #[inline]
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    #[inline]
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    #[inline]
    fn atan(&self) -> Self {
        f64::atan(*self)
    }
    #[inline]
    fn atan2(&self, x: &Self) -> Self {
        f64::atan2(*self, *x)
    }
    #[inline]
    fn ldexp(&self, e: i32) -> Self {
        if (-1022..=1023).contains(&e) {
            // 2^e built from its exponent bits (exact, and cheaper than powi)
            self * f64::from_bits(((e + 1023) as u64) << 52)
        } else {
            // 2^e itself is not a normal f64: two steps (exact unless the result is subnormal)
            let e = e.clamp(-2200, 2200);
            let half = e / 2;
            self * 2f64.powi(half) * 2f64.powi(e - half)
        }
    }
    #[inline]
    fn powi(&self, n: i32) -> Self {
        f64::powi(*self, n)
    }
    #[inline]
    fn is_finite(&self) -> bool {
        f64::is_finite(*self)
    }
    #[inline]
    fn mul_add(a: &Self, b: &Self, c: &Self) -> Self {
        f64::mul_add(*a, *b, *c)
    }
    fn recip_hypot(a: &Self, b: &Self) -> (Self, Self) {
        // ℓ² = a² + b² in double-double (products exact by FMA), ℓ = r + r_lo by one Newton
        // step on its square root, 1/ℓ = i + i·(1 − i·r − i·r_lo) (1 − i·r exact by FMA)
        let (a, b) = (*a, *b);
        let (p1, p2) = (a * a, b * b);
        let (e1, e2) = (a.mul_add(a, -p1), b.mul_add(b, -p2));
        let (s, t) = eft::two_sum(p1, p2);
        // outside this range the error terms are subnormal or the squares overflow
        if !(1e-280..=1e280).contains(&s) {
            return (1.0 / a.hypot(b), 0.0);
        }
        let t = t + e1 + e2;
        let r = s.sqrt();
        let r_lo = ((-r).mul_add(r, s) + t) / (2.0 * r);
        let i = 1.0 / r;
        let lo = i * ((-i).mul_add(r, 1.0) - i * r_lo);
        (i, lo)
    }
    #[inline]
    fn mul_hi_lo(v: &Self, (hi, lo): &(Self, Self)) -> Self {
        v.mul_add(*hi, v * lo)
    }
    #[inline]
    fn mul_sub(a: &Self, b: &Self, c: &Self, d: &Self) -> Self {
        let w = c * d;
        let e = (-c).mul_add(*d, w); // c·d − w exactly
        let f = a.mul_add(*b, -w); // a·b − w exactly
        f + e
    }
    #[inline]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline]
    fn min(self, other: Self) -> Self {
        f64::min(self, other)
    }
    #[inline]
    fn hypot(&self, other: &Self) -> Self {
        // f64::hypot is slow; the plain formula is as accurate (≤ 1 ulp) while the squares
        // neither overflow nor underflow
        let (a, b) = (self.abs(), other.abs());
        let m = a.max(b);
        if m < 1e150 && m > 1e-150 {
            (a * a + b * b).sqrt()
        } else {
            f64::hypot(a, b)
        }
    }
}

/// Relative error |got − want| / |want| computed in the precision of `want` (absolute when
/// want = 0), returned as f64.
pub fn rel_err<R: Real>(got: &R, want: &R) -> f64 {
    let d = (got.clone() - want).abs();
    if want.is_zero() {
        d.to_f64()
    } else {
        (d / want.abs()).to_f64()
    }
}

/// Error of an f64 result in units in the last place of the (high-precision) true value:
/// |got − want| / ulp(want), with ulp(w) = 2^(exponent(w) − 52).
pub fn ulp_err(got: f64, want: &rug::Float) -> f64 {
    if want.is_zero() {
        return if got == 0.0 { 0.0 } else { f64::INFINITY };
    }
    let d = rug::Float::with_val(want.prec(), got) - want;
    d.abs().to_f64() / ulp_of(want.to_f64())
}

/// ulp(w) = 2^(exponent(w) − 52), down to the smallest subnormal 2^−1074 (built from bits,
/// since 2.0.powi(k) underflows to 0 for k < −1022).
pub fn ulp_of(w: f64) -> f64 {
    let w = w.abs();
    if w == 0.0 || !w.is_finite() {
        return f64::from_bits(1);
    }
    let e = if w >= f64::MIN_POSITIVE {
        ((w.to_bits() >> 52) as i64) - 1023
    } else {
        -1022
    };
    let k = e - 52;
    if k >= -1022 {
        f64::from_bits(((k + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (k + 1074))
    }
}

/// Values carried from one working precision to another: every number rounded to the
/// thread's current precision (the identity in f64).
pub trait Rounded {
    fn rounded(&self) -> Self;
}

impl Rounded for f64 {
    fn rounded(&self) -> Self {
        *self
    }
}

impl Rounded for rug::Float {
    fn rounded(&self) -> Self {
        self.to_current_precision()
    }
}

impl<T: Rounded> Rounded for Vec<T> {
    fn rounded(&self) -> Self {
        self.iter().map(Rounded::rounded).collect()
    }
}

impl<T: Rounded, const N: usize> Rounded for [T; N] {
    fn rounded(&self) -> Self {
        std::array::from_fn(|i| self[i].rounded())
    }
}

impl<T: Rounded, E: Clone> Rounded for Result<T, E> {
    fn rounded(&self) -> Self {
        self.as_ref().map(Rounded::rounded).map_err(Clone::clone)
    }
}

impl<A: Rounded, B: Rounded> Rounded for (A, B) {
    fn rounded(&self) -> Self {
        (self.0.rounded(), self.1.rounded())
    }
}

impl<A: Rounded, B: Rounded, C: Rounded> Rounded for (A, B, C) {
    fn rounded(&self) -> Self {
        (self.0.rounded(), self.1.rounded(), self.2.rounded())
    }
}

/// The one way radcol buys precision: evaluate `f` on `input` carried to the working
/// precision of `R` plus `extra` bits, and carry the result back rounded to the working
/// precision. For a type of fixed precision ([`Real::FIXED`], f64), or `extra = 0`, it is
/// `f(input)`.
pub fn with_guard_bits<R: Real, I: Rounded, O: Rounded>(
    extra: u32,
    input: &I,
    f: impl FnOnce(&I) -> O,
) -> O {
    if R::FIXED || extra == 0 {
        return f(input);
    }
    let wide = {
        let _g = Precision::set(R::precision_bits() + extra);
        f(&input.rounded())
    };
    wide.rounded()
}

#[cfg(test)]
mod tests {
    use super::ulp_of;

    #[test]
    fn ulp_matches_the_spacing_of_doubles() {
        for w in [
            1.0f64,
            1.5,
            3.0,
            1e-300,
            1e300,
            5e-324,
            2.2250738585072014e-308,
            0.1,
        ] {
            let next = f64::from_bits(w.to_bits() + 1);
            assert_eq!(ulp_of(w), next - w, "{w:e}");
        }
    }

    /// f64's double-double 1/√(a² + b²) against MPFR at 256 bits (an independent route: one
    /// correctly rounded square root and division), on legs of ratio up to 10¹²: within
    /// 2⁻¹⁰⁰ relative; and the products of [`super::Real::mul_hi_lo`] within one rounding.
    #[test]
    fn recip_hypot_is_double_double_accurate() {
        use super::Real;
        use rug::Float;
        let mut st = 0x9e3779b97f4a7c15u64;
        let mut rnd = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut worst, mut worst_mul) = (0.0f64, 0.0f64);
        for _ in 0..2000 {
            let a = 10f64.powf(-6.0 + 12.0 * rnd());
            let b = 10f64.powf(-6.0 + 12.0 * rnd());
            let (hi, lo) = <f64 as Real>::recip_hypot(&a, &b);
            let exact = Float::with_val(256, a)
                .hypot(&Float::with_val(256, b))
                .recip();
            let got = Float::with_val(256, hi) + lo;
            worst = worst.max(((got - &exact).abs() / &exact).to_f64());
            let v = -3.0 + 6.0 * rnd();
            let p = <f64 as Real>::mul_hi_lo(&v, &(hi, lo));
            let pe = exact * v;
            worst_mul = worst_mul.max(((Float::with_val(256, p) - &pe).abs() / pe.abs()).to_f64());
        }
        assert!(worst < 2f64.powi(-100), "recip_hypot {worst:e}");
        assert!(
            worst_mul <= 1.01 * f64::EPSILON / 2.0,
            "mul_hi_lo {worst_mul:e}"
        );
    }
}

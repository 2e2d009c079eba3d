//! Complex numbers over any [`Real`] (what the dilogarithm of H_{0,0,2}, eqs. 70–80, needs).
//!
//! `num_complex::Complex<T>` needs `T: num_traits::Num`, which `rug::Float` cannot implement
//! here (orphan rule), so radcol carries this small type of its own.

use super::Real;
use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Debug, PartialEq)]
pub struct Complex<R> {
    pub re: R,
    pub im: R,
}

impl<R: Real> Complex<R> {
    pub fn new(re: R, im: R) -> Self {
        Complex { re, im }
    }
    pub fn from_real(re: R) -> Self {
        Complex { re, im: R::zero() }
    }
    pub fn norm_sqr(&self) -> R {
        self.re.sqr() + self.im.sqr()
    }
    pub fn abs(&self) -> R {
        self.re.hypot(&self.im)
    }
    /// Principal argument in (−π, π].
    pub fn arg(&self) -> R {
        self.im.atan2(&self.re)
    }
    pub fn conj(&self) -> Self {
        Complex::new(self.re.clone(), -self.im.clone())
    }
    pub fn scale(&self, k: &R) -> Self {
        Complex::new(self.re.clone() * k, self.im.clone() * k)
    }
    /// Principal logarithm ln|z| + i arg z.
    pub fn ln(&self) -> Self {
        Complex::new(self.abs().ln(), self.arg())
    }
    pub fn exp(&self) -> Self {
        let r = self.re.exp();
        Complex::new(r.clone() * self.im.cos(), r * self.im.sin())
    }
    pub fn recip(&self) -> Self {
        let d = self.norm_sqr();
        Complex::new(self.re.clone() / &d, -(self.im.clone() / d))
    }
    pub fn is_finite(&self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

impl<R: Real> Add for Complex<R> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}
impl<R: Real> Sub for Complex<R> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}
impl<R: Real> Mul for Complex<R> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let re = self.re.clone() * &o.re - self.im.clone() * &o.im;
        let im = self.re * o.im + self.im * o.re;
        Complex::new(re, im)
    }
}
impl<R: Real> Div for Complex<R> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        // Smith's algorithm: no overflow for large |o|.
        if o.re.abs() >= o.im.abs() {
            let r = o.im.clone() / &o.re;
            let d = o.re.clone() + r.clone() * &o.im;
            Complex::new(
                (self.re.clone() + self.im.clone() * &r) / &d,
                (self.im - self.re * r) / d,
            )
        } else {
            let r = o.re.clone() / &o.im;
            let d = o.im.clone() + r.clone() * &o.re;
            Complex::new(
                (self.re.clone() * &r + &self.im) / &d,
                (self.im * r - self.re) / d,
            )
        }
    }
}
impl<R: Real> Neg for Complex<R> {
    type Output = Self;
    fn neg(self) -> Self {
        Complex::new(-self.re, -self.im)
    }
}

impl<R: Real> super::Rounded for Complex<R> {
    fn rounded(&self) -> Self {
        Complex::new(self.re.rounded(), self.im.rounded())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_of_minus_one_is_i_pi() {
        let z = Complex::new(-1.0f64, 0.0);
        let l = z.ln();
        assert_eq!(l.re, 0.0);
        assert_eq!(l.im, std::f64::consts::PI);
    }

    #[test]
    fn division_inverts_multiplication() {
        let a = Complex::new(3.0f64, -4.0);
        let b = Complex::new(1e200, 2e200);
        let q = (a.clone() * b.clone()) / b;
        assert!((q.re - 3.0).abs() < 1e-15 && (q.im + 4.0).abs() < 1e-15);
    }
}

//! Region A, 0.3 ≤ |1−z| ≤ 3 and |arg(1−z)| ≤ 110° (it contains the disk |z| ≤ 1 ∩ Re z ≤ 1/2
//! and the half-plane Re z ≤ 1/2 as far as |1−z| ≤ 3): the Bernoulli-number series in
//! u = −ln(1−z), and the accurate −ln(1−v) it (and the other regions) start from.
//!
//! ```text
//! Li₂(z) = Σ_{n≥0} B_n u^{n+1}/(n+1)! = u − u²/4 + Σ_{k≥1} B_{2k} u^{2k+1}/(2k+1)!,  u = −ln(1−z)
//! ```
//!
//! Source: 't Hooft & Veltman, "Scalar one-loop integrals", Nucl. Phys. B153 (1979) 365, App. A;
//! the same series as SPheno and the polylog crate, with the coefficients and the number of
//! terms here following the working precision instead of a fixed f64 table.
//! It converges for |u| < 2π (B_{2k}/(2k+1)! ~ 2(−1)^{k+1}/((2k+1)(2π)^{2k})), and equals the
//! principal Li₂(1 − e^{−u}) on |u| < 2π, |Im u| < π, which holds for u = −ln(1−z) with the
//! principal logarithm. The number of terms is chosen per call from r = |u|²/(4π²) and the
//! precision (coeffs.rs): in f64, 2 terms at |u| = 0.01, 10 at |u| = π/3, 17 at the region's
//! worst |u| = 2.25; at 256 bits 13, 48 and 84.
//!
//! The series is odd in u apart from −u²/4. Since u(z/(z−1)) = −u(z), it contains the
//! Landen identity Li₂(z) + Li₂(z/(z−1)) = −½ln²(1−z) exactly: with this series the Landen
//! map z ↦ z/(z−1) (the half-plane Re z ≤ 1/2 onto the unit disk) needs no code of its own,
//! and region A may be read as "Re z ≤ 1/2, |z| ≤ 1, or its Landen image".

use super::coeffs::Tables;

const INV_4PI2: f64 = 1.0 / (4.0 * std::f64::consts::PI * std::f64::consts::PI);
use crate::precision::{Complex, Real};

/// −ln(1 − v), accurate relative to |v| for small v: with q = |1−v|², Re = −½ ln q and
/// Im = atan2(v_y, 1 − v_x). ln q = ln1p(v_x(v_x − 2) + v_y²), in which no rounding of 1 − v
/// enters, except for q < 1/2 (v near 1), where ln1p of the difference would amplify its
/// rounding by |q−1|/q: there ln((1 − v_x)² + v_y²) directly.
#[inline]
pub fn neg_ln_1m<R: Real>(v: &Complex<R>) -> Complex<R> {
    let wr = R::one() - &v.re;
    let a = v.re.clone() * (v.re.clone() - R::from_f64(2.0)) + v.im.sqr();
    let lq = if a >= R::from_f64(-0.5) {
        a.ln_1p()
    } else {
        (wr.sqr() + v.im.sqr()).ln()
    };
    let re = -(lq.ldexp(-1));
    let im = v.im.atan2(&wr);
    Complex::new(re, im)
}

/// S(u) = Σ B_n u^{n+1}/(n+1)! (= Li₂(1 − e^{−u})) for |u| ≤ 2.4 (converges for |u| < 2π):
/// S = u + u²(−1/4 + u·Σ_{k≥1} c_k u^{2k−2}), Horner in t = u².
#[inline]
pub fn bernoulli<R: Real>(u: &Complex<R>, t: &Tables<R>) -> Complex<R> {
    let tr = u.re.clone() * &u.re - u.im.clone() * &u.im;
    let ti = (u.re.clone() * &u.im).ldexp(1);
    let n = t.n_li2(u.norm_sqr().to_f64() * INV_4PI2);
    // Q = Σ_{k=1}^n c_k t^{k−1}
    let mut qr = t.c[n - 1].clone();
    let mut qi = R::zero();
    for ck in t.c[..n - 1].iter().rev() {
        let nr = qr.clone() * &tr - qi.clone() * &ti + ck;
        qi = qr * &ti + qi * &tr;
        qr = nr;
    }
    // p = −1/4 + u Q
    let pr = u.re.clone() * &qr - u.im.clone() * &qi - R::from_f64(0.25);
    let pi = u.re.clone() * &qi + u.im.clone() * &qr;
    // S = u + t p
    let sr = tr.clone() * &pr - ti.clone() * &pi + &u.re;
    let si = tr * &pi + ti * &pr + &u.im;
    Complex::new(sr, si)
}

/// The same series for real u, |u| ≤ ln 2 (the real-axis path).
#[inline]
pub fn bernoulli_real<R: Real>(u: &R, t: &Tables<R>) -> R {
    let tt = u.sqr();
    let n = t.n_li2(tt.to_f64() * INV_4PI2);
    let mut q = t.c[n - 1].clone();
    for ck in t.c[..n - 1].iter().rev() {
        q = q * &tt + ck;
    }
    let p = u.clone() * &q - R::from_f64(0.25);
    tt * &p + u
}

/// Li₂(z) in region A (0.3 ≤ |1−z| ≤ 3, |arg(1−z)| ≤ 110°).
#[inline]
pub fn li2<R: Real>(z: &Complex<R>, t: &Tables<R>) -> Complex<R> {
    bernoulli(&neg_ln_1m(z), t)
}

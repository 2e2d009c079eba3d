//! f64 lanes for the Gauss route of the contour integral ([`super::contour`]): one f64
//! ([`S1`], any CPU) or four in an AVX2 register (`S4`, x86-64 with AVX2 and FMA, checked at
//! run time by the caller), or two of either side by side ([`Two`]), with the operations the
//! kernel needs, and branch-free ln and atan2 built from them so that four (or eight) Gauss
//! nodes go through one instruction stream:
//!
//! - [`ln`]: x = 2^k m with m ∈ [√½, √2), ln m = 2 atanh s = 2s + s R(s²) with
//!   s = (m − 1)/(m + 1), |s| ≤ 0.1716, and R the degree-7 polynomial of fdlibm's `log`
//!   (Sun Microsystems; error below 2⁻⁵⁸·⁴⁵ on that range), and k ln 2 in two parts; for
//!   positive normal x only (the caller guarantees it).
//! - [`atan2_pos`]: y ≥ 0, reduced to t = min(y,|x|)/max(y,|x|) ∈ [0, 1], t > 0.66 further to
//!   (t − 1)/(t + 1), then the rational approximation of Cephes' `atan` (S. Moshier; relative
//!   error about 2e-16 on |t| ≤ 0.66), and the quadrant from the comparisons.
//!
//! Both are checked against the standard library's `ln` and `atan2` (a few ulps) in
//! `tests/viewfactor.rs`.

// the constants are quoted with the digits of their sources (fdlibm's ln 2 split and log
// polynomial, Cephes)
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// The lane operations (all lane-wise).
pub trait Lanes: Copy {
    const N: usize;
    fn splat(x: f64) -> Self;
    fn load(x: &[f64]) -> Self;
    fn store(self, out: &mut [f64]);
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    fn div(self, o: Self) -> Self;
    /// self · a + b
    fn fma(self, a: Self, b: Self) -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn max(self, o: Self) -> Self;
    fn min(self, o: Self) -> Self;
    /// lane-wise `if self > o { a } else { b }`
    fn gt_select(self, o: Self, a: Self, b: Self) -> Self;
    /// self ≤ o in every lane (false where a lane is NaN)
    fn le_all(self, o: Self) -> bool;
    /// x = 2^k · m with m ∈ [√½, √2): (k as f64, m), for positive normal x.
    fn frexp_sqrt2(self) -> (Self, Self);
    fn sum(self) -> f64;
}

#[derive(Clone, Copy)]
pub struct S1(pub f64);

impl Lanes for S1 {
    const N: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        S1(x)
    }
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        S1(x[0])
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = self.0
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        S1(self.0 + o.0)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        S1(self.0 - o.0)
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        S1(self.0 * o.0)
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        S1(self.0 / o.0)
    }
    #[inline(always)]
    fn fma(self, a: Self, b: Self) -> Self {
        S1(self.0 * a.0 + b.0)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        S1(self.0.sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        S1(self.0.abs())
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        S1(self.0.max(o.0))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        S1(self.0.min(o.0))
    }
    #[inline(always)]
    fn gt_select(self, o: Self, a: Self, b: Self) -> Self {
        if self.0 > o.0 { a } else { b }
    }
    #[inline(always)]
    fn le_all(self, o: Self) -> bool {
        self.0 <= o.0
    }
    #[inline(always)]
    fn frexp_sqrt2(self) -> (Self, Self) {
        let (k, m) = frexp_bits(self.0.to_bits());
        (S1(k), S1(m))
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        self.0
    }
}

/// (k, m) with x = 2^k m, m ∈ [√½, √2), from the bits of a positive normal x.
#[inline(always)]
fn frexp_bits(b: u64) -> (f64, f64) {
    // shift so that the mantissa range [1, 2) becomes [√½, √2): add the bits of 2 − √2 to
    // the mantissa field's carry point (0x3fe6a09e667f3bcd = √½)
    let t = b.wrapping_sub(0x3fe6_a09e_667f_3bcd);
    let k = (t as i64) >> 52;
    let m = f64::from_bits(b.wrapping_sub((k as u64) << 52));
    (k as f64, m)
}

#[cfg(target_arch = "x86_64")]
pub(super) use x86::S4;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    /// Four f64 lanes. Only `contour`'s AVX2 kernel makes these (after checking the CPU
    /// with `is_x86_feature_detected!`), which is what makes the intrinsics below sound.
    #[derive(Clone, Copy)]
    pub struct S4(__m256d);

    // SAFETY (every `unsafe` below): S4 values exist only inside the kernel compiled with
    // AVX2 and FMA, reached after the run-time feature check; loads and stores check length.
    impl Lanes for S4 {
        const N: usize = 4;
        #[inline(always)]
        fn splat(x: f64) -> Self {
            unsafe { S4(_mm256_set1_pd(x)) }
        }
        #[inline(always)]
        fn load(x: &[f64]) -> Self {
            assert!(x.len() >= 4);
            unsafe { S4(_mm256_loadu_pd(x.as_ptr())) }
        }
        #[inline(always)]
        fn store(self, out: &mut [f64]) {
            assert!(out.len() >= 4);
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            unsafe { S4(_mm256_add_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            unsafe { S4(_mm256_sub_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            unsafe { S4(_mm256_mul_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn div(self, o: Self) -> Self {
            unsafe { S4(_mm256_div_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn fma(self, a: Self, b: Self) -> Self {
            unsafe { S4(_mm256_fmadd_pd(self.0, a.0, b.0)) }
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            unsafe { S4(_mm256_sqrt_pd(self.0)) }
        }
        #[inline(always)]
        fn abs(self) -> Self {
            unsafe { S4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0)) }
        }
        #[inline(always)]
        fn max(self, o: Self) -> Self {
            unsafe { S4(_mm256_max_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn min(self, o: Self) -> Self {
            unsafe { S4(_mm256_min_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn gt_select(self, o: Self, a: Self, b: Self) -> Self {
            unsafe {
                S4(_mm256_blendv_pd(
                    b.0,
                    a.0,
                    _mm256_cmp_pd::<_CMP_GT_OQ>(self.0, o.0),
                ))
            }
        }
        #[inline(always)]
        fn le_all(self, o: Self) -> bool {
            unsafe { _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LE_OQ>(self.0, o.0)) == 0xf }
        }
        #[inline(always)]
        fn frexp_sqrt2(self) -> (Self, Self) {
            unsafe {
                let b = _mm256_castpd_si256(self.0);
                let t = _mm256_sub_epi64(b, _mm256_set1_epi64x(0x3fe6_a09e_667f_3bcd));
                // arithmetic shift of 64-bit lanes is AVX-512: shift logically and
                // sign-extend through the exponent's bias instead (k + 2048 < 4096)
                let kb =
                    _mm256_srli_epi64::<52>(_mm256_add_epi64(t, _mm256_set1_epi64x(2048i64 << 52)));
                let m = _mm256_sub_epi64(
                    b,
                    _mm256_slli_epi64::<52>(_mm256_sub_epi64(kb, _mm256_set1_epi64x(2048))),
                );
                // k + 2048 (a small integer) to f64: or it into the mantissa of 2^52
                let kf = _mm256_sub_pd(
                    _mm256_castsi256_pd(_mm256_or_si256(
                        kb,
                        _mm256_set1_epi64x(0x4330_0000_0000_0000),
                    )),
                    _mm256_set1_pd(4503599627370496.0 + 2048.0),
                );
                (S4(kf), S4(_mm256_castsi256_pd(m)))
            }
        }
        #[inline(always)]
        fn sum(self) -> f64 {
            let mut o = [0.0; 4];
            self.store(&mut o);
            (o[0] + o[1]) + (o[2] + o[3])
        }
    }
}

/// ln 2 split: LN2_HI has 11 trailing zero bits, so k · LN2_HI is exact for |k| < 2^11.
const LN2_HI: f64 = 0.693_147_180_369_123_816_49;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;

/// fdlibm's `__ieee754_log` polynomial (Lg1…Lg7): R(z) ≈ (ln((1+s)/(1−s)) − 2s)/s, z = s²,
/// with |R(z) − that| ≤ 2^-58.45 for |s| ≤ 0.1716.
const LG: [f64; 7] = [
    6.666666666666735130e-01,
    3.999999999940941908e-01,
    2.857142874366239149e-01,
    2.222219843214978396e-01,
    1.818357216161805012e-01,
    1.531383769920937332e-01,
    1.479819860511658591e-01,
];

/// ln x for positive normal x: x = 2^k m, m ∈ [√½, √2), s = (m − 1)/(m + 1), |s| ≤ 0.1716,
/// ln m = 2s + s R(s²) with fdlibm's R.
#[inline(always)]
pub fn ln<L: Lanes>(x: L) -> L {
    let (k, m) = x.frexp_sqrt2();
    let one = L::splat(1.0);
    let f = m.sub(one).div(m.add(one));
    let z = f.mul(f);
    let mut p = L::splat(LG[6]);
    for c in LG[..6].iter().rev() {
        p = p.fma(z, L::splat(*c));
    }
    let lnm = f.mul(z.mul(p)).add(f.add(f));
    k.fma(L::splat(LN2_HI), k.fma(L::splat(LN2_LO), lnm))
}

const AP: [f64; 5] = [
    -8.750_608_600_031_904_122_785e-1,
    -1.615_753_718_733_365_076_637e1,
    -7.500_855_792_314_704_667_340e1,
    -1.228_866_684_490_136_173_410e2,
    -6.485_021_904_942_025_371_773e1,
];
const AQ: [f64; 5] = [
    2.485_846_490_142_306_297_962e1,
    1.650_270_098_316_988_542_046e2,
    4.328_810_604_912_902_668_951e2,
    4.853_903_996_359_136_964_868e2,
    1.945_506_571_482_613_964_425e2,
];
/// π/4 − fl(π/4) (the low part of π/4).
const PIO4_LO: f64 = 3.061_616_997_868_383e-17;

/// atan2(y, x) ∈ [0, π] for y ≥ 0, branch-free: reduce to t = min/max ∈ [0, 1], then
/// t > 0.66 to (t − 1)/(t + 1), and the rational approximation of Cephes' atan (relative
/// error ≤ 2e-16 on |t| ≤ 0.66).
#[inline(always)]
pub fn atan2_pos<L: Lanes>(y: L, x: L) -> L {
    let ax = x.abs();
    let a = y.min(ax);
    let b = y.max(ax);
    let big = L::splat(0.66).mul(b);
    let num = a.gt_select(big, a.sub(b), a);
    let den = a.gt_select(big, a.add(b), b);
    let t = num.div(den);
    let z = t.mul(t);
    let p = z
        .fma(L::splat(AP[0]), L::splat(AP[1]))
        .fma(z, L::splat(AP[2]))
        .fma(z, L::splat(AP[3]))
        .fma(z, L::splat(AP[4]));
    let q = z
        .add(L::splat(AQ[0]))
        .fma(z, L::splat(AQ[1]))
        .fma(z, L::splat(AQ[2]))
        .fma(z, L::splat(AQ[3]))
        .fma(z, L::splat(AQ[4]));
    let r = t.fma(z.mul(p).div(q), t);
    let zero = L::splat(0.0);
    let at = a.gt_select(big, L::splat(FRAC_PI_4).add(r.add(L::splat(PIO4_LO))), r);
    // y > |x|: π/2 − at;  x < 0: π − that
    let th = y.gt_select(
        ax,
        L::splat(FRAC_PI_2).sub(at).add(L::splat(2.0 * PIO4_LO)),
        at,
    );
    zero.gt_select(x, L::splat(PI).sub(th).add(L::splat(4.0 * PIO4_LO)), th)
}

/// Whether every lane of (y, x) is in the range of [`atan2_ratio`]: b = max(y, |x|) in
/// `[1e-20, 1e20]` and y ≥ 1e-60 b (so y > 0).
#[inline(always)]
pub fn atan2_ratio_in_range<L: Lanes>(y: L, x: L) -> bool {
    let b = y.max(x.abs());
    L::splat(1e-20).le_all(b) && b.le_all(L::splat(1e20)) && b.mul(L::splat(1e-60)).le_all(y)
}

/// atan2(y, x)/y for y > 0 (any x) with one division, in the range of
/// [`atan2_ratio_in_range`] (the caller checks it). The reduction of [`atan2_pos`]
/// (a = min(y, |x|), b = max(y, |x|); t = a/b, or past 0.66 atan t = π/4 + atan w,
/// w = (a − b)/(a + b)) with w = u/v, and Cephes' atan w = w + w z P(z)/Q(z) (z = w²) made
/// homogeneous in U = u², V = v² (z P/Q = U P̃/Q̃, P̃ = V⁴ P(U/V), Q̃ = V⁵ Q(U/V)): with
/// N = Q̃ + U P̃, atan t = c + u N/(v Q̃) (c = 0 or π/4), θ = K ± atan t (K = 0, π/2 or π by
/// the quadrant), so θ/y = (K v Q̃ ± (c v Q̃ + u N))/(y v Q̃). The coefficients of P̃ share one
/// sign and those of Q̃ the other (neither sum cancels), U P̃/Q̃ ∈ [−0.11, 0], and every
/// combination of the constants adds terms of at most the size of the result; the range
/// keeps y v Q̃ ~ y v¹¹ finite and normal.
#[inline(always)]
pub fn atan2_ratio<L: Lanes>(y: L, x: L) -> L {
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    let ax = x.abs();
    let a = y.min(ax);
    let b = y.max(ax);
    let big = L::splat(0.66).mul(b);
    let u = a.gt_select(big, a.sub(b), a);
    let v = a.gt_select(big, a.add(b), b);
    let c = a.gt_select(big, L::splat(FRAC_PI_4), zero);
    let uu = u.mul(u);
    let v1 = v.mul(v);
    let v2 = v1.mul(v1);
    let v3 = v2.mul(v1);
    let v4 = v2.mul(v2);
    let v5 = v4.mul(v1);
    // no closure here: one the compiler does not inline runs outside the AVX2 context
    let p = uu
        .fma(L::splat(AP[0]), v1.mul(L::splat(AP[1])))
        .fma(uu, v2.mul(L::splat(AP[2])))
        .fma(uu, v3.mul(L::splat(AP[3])))
        .fma(uu, v4.mul(L::splat(AP[4])));
    let q = uu
        .add(v1.mul(L::splat(AQ[0])))
        .fma(uu, v2.mul(L::splat(AQ[1])))
        .fma(uu, v3.mul(L::splat(AQ[2])))
        .fma(uu, v4.mul(L::splat(AQ[3])))
        .fma(uu, v5.mul(L::splat(AQ[4])));
    let n = uu.fma(p, q);
    let vq = v.mul(q);
    // atan t · v Q̃
    let at = c.fma(vq, u.mul(n));
    // θ = K + σ atan t: y ≤ |x|, x > 0: atan t; y > |x|: π/2 ∓ atan t; y ≤ |x|, x < 0: π − atan t
    let steep = y.gt_select(ax, one, zero);
    let back = zero.gt_select(x, one, zero);
    let k = steep.gt_select(
        zero,
        L::splat(FRAC_PI_2),
        back.gt_select(zero, L::splat(PI), zero),
    );
    // σ = −1 where exactly one of steep, back
    let sigma = one.sub(L::splat(2.0).mul(steep.sub(back).abs()));
    k.fma(vq, sigma.mul(at)).div(y.mul(vq))
}

/// Largest z = tan²(θ/2) of [`half_angle_ratio`]: tan(θ/2) ≤ 0.66, θ ≤ 67°.
pub const HALF_ZMAX: f64 = 0.4356;

/// g(z) = atan(√z)/√z on [0, [`HALF_ZMAX`]]: the degree-14 polynomial interpolating g at the
/// Chebyshev points at 50 digits, from `reference/gen_atan_half.py`, which checks its Horner
/// evaluation (fused multiply-adds) against g at 50 digits on 20 000 doubles: worst 0.52 ulp.
const HALF_G: [f64; 15] = [
    1.0,
    -0.3333333333333167,
    0.19999999999714313,
    -0.14285714266227398,
    0.11111110412189663,
    -0.09090893923275513,
    0.07692091597471803,
    -0.06664539513942584,
    0.058674032618830585,
    -0.05186579143800126,
    0.04472553859941307,
    -0.03536577649160276,
    0.023067126957886853,
    -0.010517443118812884,
    0.002414822043865017,
];

/// θ/|c| for the angle θ between R₀ and R₁, |c| = |R₀ × R₁|, from the half angle, with no
/// atan2 and no square root of |c|²: with S = |R₀||R₁| + R₀·R₁ (= |R₀||R₁|(1 + cos θ), no
/// cancellation for θ < π), tan(θ/2) = |c|/S, so θ/|c| = 2 atan(τ)/(τ S) = 2 g(z)/S with
/// z = τ² = |c|²/S². Takes `inv_s` = 1/S and z; valid where z ≤ [`HALF_ZMAX`] in every lane
/// (the caller checks it; NaN, from S = 0 at θ = π, fails the check). Every step is a few
/// ε relative: S and |c|² to a few ε for θ ≤ 67° (1 + cos θ ≥ 1.39), z g′(z)/g(z) ≤ 0.13,
/// and g itself to 0.52 ulp.
#[inline(always)]
pub fn half_angle_ratio<L: Lanes>(inv_s: L, z: L) -> L {
    let mut g = L::splat(HALF_G[14]);
    for &c in HALF_G[..14].iter().rev() {
        g = g.fma(z, L::splat(c));
    }
    L::splat(2.0).mul(inv_s).mul(g)
}

/// [`half_angle_ratio`] from R₀, R₁ on four values through the lanes the kernel uses on this
/// CPU, NaN where a lane is outside its range: for tests against the standard library.
pub fn half_angle_ratio_4(r0: [[f64; 3]; 4], r1: [[f64; 3]; 4]) -> [f64; 4] {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA (checked just above)
        return unsafe { half_angle_ratio_avx2(r0, r1) };
    }
    std::array::from_fn(|k| {
        half_angle_from::<S1>(r0[k].map(S1), r1[k].map(S1)).map_or(f64::NAN, |x| x.0)
    })
}

/// θ/|c| by [`half_angle_ratio`] from |c|² = `c2`, |R₀| = `n0`, |R₁| = `n1` and R₀·R₁ = `d`
/// (S = n0·n1 + d), None unless every lane is in its range (z ≤ [`HALF_ZMAX`]; NaN fails).
#[inline(always)]
pub fn half_angle_try<L: Lanes>(c2: L, n0: L, n1: L, d: L) -> Option<L> {
    let inv_s = L::splat(1.0).div(n0.fma(n1, d));
    let z = c2.mul(inv_s).mul(inv_s);
    if z.le_all(L::splat(HALF_ZMAX)) {
        Some(half_angle_ratio(inv_s, z))
    } else {
        None
    }
}

/// θ/|c| from R₀ and R₁ by [`half_angle_try`] (c = R₀ × R₁).
#[inline(always)]
fn half_angle_from<L: Lanes>(r0: [L; 3], r1: [L; 3]) -> Option<L> {
    let cx = r0[1].mul(r1[2]).sub(r0[2].mul(r1[1]));
    let cy = r0[2].mul(r1[0]).sub(r0[0].mul(r1[2]));
    let cz = r0[0].mul(r1[1]).sub(r0[1].mul(r1[0]));
    let c2 = cx.fma(cx, cy.fma(cy, cz.mul(cz)));
    let n0 = r0[0].fma(r0[0], r0[1].fma(r0[1], r0[2].mul(r0[2]))).sqrt();
    let n1 = r1[0].fma(r1[0], r1[1].fma(r1[1], r1[2].mul(r1[2]))).sqrt();
    let d = r0[0].fma(r1[0], r0[1].fma(r1[1], r0[2].mul(r1[2])));
    half_angle_try(c2, n0, n1, d)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn half_angle_ratio_avx2(r0: [[f64; 3]; 4], r1: [[f64; 3]; 4]) -> [f64; 4] {
    let lanes = |r: &[[f64; 3]; 4]| -> [S4; 3] {
        std::array::from_fn(|c| S4::load(&[r[0][c], r[1][c], r[2][c], r[3][c]]))
    };
    let Some(q) = half_angle_from(lanes(&r0), lanes(&r1)) else {
        return [f64::NAN; 4];
    };
    let mut o = [0.0; 4];
    q.store(&mut o);
    o
}

/// [`atan2_ratio`] on four values through the lanes the kernel uses on this CPU (as
/// [`ln_atan2_4`]), NaN where a value is outside its range: for tests against the standard
/// library.
pub fn atan2_ratio_4(y: [f64; 4], x: [f64; 4]) -> [f64; 4] {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA (checked just above)
        return unsafe { atan2_ratio_avx2(y, x) };
    }
    std::array::from_fn(|k| {
        let (yk, xk) = (S1(y[k]), S1(x[k]));
        if atan2_ratio_in_range(yk, xk) {
            atan2_ratio(yk, xk).0
        } else {
            f64::NAN
        }
    })
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn atan2_ratio_avx2(y: [f64; 4], x: [f64; 4]) -> [f64; 4] {
    let (ys, xs) = (S4::load(&y), S4::load(&x));
    if !atan2_ratio_in_range(ys, xs) {
        return [f64::NAN; 4];
    }
    let mut o = [0.0; 4];
    atan2_ratio(ys, xs).store(&mut o);
    o
}

/// [`ln`] and [`atan2_pos`] on four values through the lanes the kernel uses on this CPU
/// (four-wide with AVX2 and FMA, else one at a time): for tests against the standard library.
pub fn ln_atan2_4(x: [f64; 4], y: [f64; 4], xa: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA (checked just above)
        return unsafe { ln_atan2_avx2(x, y, xa) };
    }
    let mut l = [0.0; 4];
    let mut a = [0.0; 4];
    for k in 0..4 {
        l[k] = ln(S1(x[k])).0;
        a[k] = atan2_pos(S1(y[k]), S1(xa[k])).0;
    }
    (l, a)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn ln_atan2_avx2(x: [f64; 4], y: [f64; 4], xa: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    let (mut l, mut a) = ([0.0; 4], [0.0; 4]);
    ln(S4::load(&x)).store(&mut l);
    atan2_pos(S4::load(&y), S4::load(&xa)).store(&mut a);
    (l, a)
}

/// Two lane groups side by side: every operation twice, on independent registers, so that
/// the processor overlaps the two dependency chains (the kernel's ln and atan2 are long
/// chains of dependent operations).
#[derive(Clone, Copy)]
pub struct Two<L>(pub L, pub L);

impl<L: Lanes> Lanes for Two<L> {
    const N: usize = 2 * L::N;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Two(L::splat(x), L::splat(x))
    }
    #[inline(always)]
    fn load(x: &[f64]) -> Self {
        Two(L::load(x), L::load(&x[L::N..]))
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        self.0.store(out);
        self.1.store(&mut out[L::N..]);
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Two(self.0.add(o.0), self.1.add(o.1))
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Two(self.0.sub(o.0), self.1.sub(o.1))
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Two(self.0.mul(o.0), self.1.mul(o.1))
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        Two(self.0.div(o.0), self.1.div(o.1))
    }
    #[inline(always)]
    fn fma(self, a: Self, b: Self) -> Self {
        Two(self.0.fma(a.0, b.0), self.1.fma(a.1, b.1))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Two(self.0.sqrt(), self.1.sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Two(self.0.abs(), self.1.abs())
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Two(self.0.max(o.0), self.1.max(o.1))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Two(self.0.min(o.0), self.1.min(o.1))
    }
    #[inline(always)]
    fn gt_select(self, o: Self, a: Self, b: Self) -> Self {
        Two(
            self.0.gt_select(o.0, a.0, b.0),
            self.1.gt_select(o.1, a.1, b.1),
        )
    }
    #[inline(always)]
    fn le_all(self, o: Self) -> bool {
        self.0.le_all(o.0) && self.1.le_all(o.1)
    }
    #[inline(always)]
    fn frexp_sqrt2(self) -> (Self, Self) {
        let (k0, m0) = self.0.frexp_sqrt2();
        let (k1, m1) = self.1.frexp_sqrt2();
        (Two(k0, k1), Two(m0, m1))
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        self.0.sum() + self.1.sum()
    }
}

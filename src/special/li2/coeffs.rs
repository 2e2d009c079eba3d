//! Coefficient tables and constants of the Li₂ / Cl₂ series, computed at the working precision
//! and cached per (type, precision); term counts that scale with the precision.
//!
//! **Bernoulli numbers** come from the tangent numbers T_k (tan x = Σ T_k x^{2k−1}/(2k−1)!),
//! computed by the all-positive recurrence of Knuth & Buckholtz (1967) in the form of
//! Brent & Harvey, "Fast computation of Bernoulli, Tangent and Secant numbers" (2011), Alg. 2:
//!
//! ```text
//! T_1 = 1;  T_k = (k−1) T_{k−1}                      (k = 2..n)
//! T_j = (j−k) T_{j−1} + (j−k+2) T_j                  (k = 2..n, j = k..n)
//! B_{2k} = (−1)^{k−1} 2k T_k / (4^k (4^k − 1))
//! ```
//!
//! Every operation adds or multiplies positive numbers, so the relative error stays at a few
//! n·ulp (no cancellation, unlike the Akiyama–Tanigawa or the binomial recurrence); the tables
//! are computed 32 bits above the working precision and then rounded to it. From them:
//!
//! ```text
//! c_k = B_{2k} / (2k+1)!                  Li₂ Bernoulli series (series.rs, real.rs)
//! d_k = |B_{2k}| / (2k (2k+1)!)           Cl₂ near 0           (clausen.rs)
//! e_k = (4^k − 1) d_k                     Cl₂ near π           (clausen.rs)
//! ```
//!
//! f64 uses one process-wide table computed once with MPFR at 85 bits and rounded to f64
//! (so each coefficient and constant is correctly rounded up to a double rounding); other
//! types use a thread-local cache keyed by (TypeId, precision in bits), built at multiples of
//! 32 bits and rounded down from the next multiple for the precisions between.

use crate::precision::{Precision, Real};
use std::any::{Any, TypeId};
use std::cell::RefCell;
use std::collections::HashMap;
use std::f64::consts::LN_2;
use std::rc::Rc;
use std::sync::OnceLock;

/// Bits by which a multiple-precision evaluation runs above the caller's precision.
pub const GUARD_BITS: u32 = 32;

/// Largest r = |u|²/(4π²) the Li₂ tables serve: |u| ≤ π (each term ≤ 1/4 of the one before;
/// the regions of mod.rs keep |u| well below, see there).
pub const R_MAX_LI2: f64 = 0.25;
/// Largest r of both Cl₂ series (θ ≤ 2π/3: r = (θ/2π)² ≤ 1/9; φ = π − θ ≤ π/3: r = (φ/π)² ≤ 1/9).
pub const R_MAX_CL2: f64 = 1.0 / 8.9;

/// Bound (relative to the result) on the n-th coefficient factor of the Li₂ series tail:
/// |c_k| ≤ 2ζ(2)/((2π)^{2k}(2k+1)) and |S(u)| ≥ 0.4|u| for |u| ≤ 2.4 (the regions' largest
/// |u|, S(u) = u − u²/4 + …), so the tail after n terms is ≤ a(n) r^{n+1}/(1−r) · |Li₂| with
/// a(n) = 8.3/(2n+3).
pub fn tail_li2(n: usize) -> f64 {
    8.3 / (2.0 * n as f64 + 3.0)
}

/// The same for the Cl₂ series (d_k, e_k ≤ 2ζ(2)/(…·2k(2k+1)), Cl₂(θ)/θ ≥ 0.32 on (0, 2π/3]
/// and Cl₂(π−φ)/φ ≥ 0.64 on (0, π/3]).
pub fn tail_cl2(n: usize) -> f64 {
    let n = n as f64;
    10.4 / ((2.0 * n + 2.0) * (2.0 * n + 3.0))
}

/// Smallest n ≥ 1 with a(n) r^{n+1}/(1−r) ≤ 2^{−bits} (a(n) decreasing, a(n) ≤ 2), at most
/// `cap`: the number of series terms that puts the truncation below the unit roundoff.
pub fn terms(bits: u32, r: f64, a: fn(usize) -> f64, cap: usize) -> usize {
    if r.is_nan() || r >= 1.0 {
        return cap;
    }
    if r <= 0.0 {
        return 1.min(cap);
    }
    let lr = r.ln();
    let lim = -(bits as f64 + 1.0) * LN_2 + (-r).ln_1p();
    // (n+1) ln r ≤ lim suffices since a(n) ≤ 2; then drop the terms that a(n) < 2 saves.
    let mut n = ((lim / lr).ceil() as usize).saturating_sub(1).max(1);
    while n > 1 && a(n - 1).ln() + (n as f64) * lr <= lim + LN_2 {
        n -= 1;
    }
    n.min(cap)
}

/// thr[n−1] = the largest r for which n terms suffice (a(n) r^{n+1}/(1−r) ≤ 2^{−bits}), for
/// n = 1 … nmax (bisection in ln r; increasing in n).
fn thresholds(bits: u32, a: fn(usize) -> f64, nmax: usize) -> Vec<f64> {
    let lim = -(bits as f64) * LN_2;
    (1..=nmax)
        .map(|n| {
            // bisection in ln r ∈ (−bits·ln 2 − 50, 0), where g is increasing
            let g = |lr: f64| a(n).ln() + (n as f64 + 1.0) * lr - (-lr.exp()).ln_1p();
            let (mut lo, mut hi) = (lim - 50.0, 0.0f64);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if g(mid) <= lim { lo = mid } else { hi = mid }
            }
            lo.exp()
        })
        .collect()
}

/// The number of terms for r from a threshold table (the last entry if r exceeds them all).
#[inline]
fn pick(thr: &[f64], r: f64) -> usize {
    for (i, &t) in thr.iter().enumerate() {
        if r <= t {
            return i + 1;
        }
    }
    thr.len()
}

/// Series coefficients and constants at one precision (all values at that precision).
#[derive(Clone, Debug)]
pub struct Tables<R> {
    /// Working precision of the values (bits).
    pub bits: u32,
    /// c[k−1] = B_{2k}/(2k+1)!.
    pub c: Vec<R>,
    /// d[k−1] = |B_{2k}|/(2k (2k+1)!).
    pub d: Vec<R>,
    /// e[k−1] = (4^k − 1)|B_{2k}|/(2k (2k+1)!).
    pub e: Vec<R>,
    /// Term-count thresholds of the Li₂ and Cl₂ series (see `thresholds`).
    pub thr_li2: Vec<f64>,
    pub thr_cl2: Vec<f64>,
    /// ζ(2) = π²/6, π²/3.
    pub zeta2: R,
    pub pi2_3: R,
    /// π = pi + pi_lo and 2π = two_pi + two_pi_lo to twice the precision.
    pub pi: R,
    pub pi_lo: R,
    pub two_pi: R,
    pub two_pi_lo: R,
    /// 2π/3 (the split of the two Cl₂ series).
    pub two_pi_3: R,
    pub ln2: R,
}

impl<R> Tables<R> {
    /// Terms of the Li₂ Bernoulli series for r = |u|²/(4π²).
    #[inline]
    pub fn n_li2(&self, r: f64) -> usize {
        pick(&self.thr_li2, r)
    }
    /// Terms of the Cl₂ series for r = (θ/2π)² or (φ/π)².
    #[inline]
    pub fn n_cl2(&self, r: f64) -> usize {
        pick(&self.thr_cl2, r)
    }
}

/// Rounds `x` to the current thread precision (rug: the left operand sets the precision;
/// f64: exact).
fn round<R: Real>(x: &R) -> R {
    R::zero() + x
}

/// Builds the tables at `bits` (the thread precision must be `bits` for rug types).
pub fn build<R: Real>(bits: u32) -> Tables<R> {
    let n_li2 = terms(bits, R_MAX_LI2, tail_li2, usize::MAX);
    let n_cl2 = terms(bits, R_MAX_CL2, tail_cl2, usize::MAX);
    let n = n_li2.max(n_cl2);

    let (c, d, e) = {
        let _g = Precision::set_for_tables(bits + 32);
        // tangent numbers t[j−1] = T_j
        let mut t: Vec<R> = Vec::with_capacity(n);
        t.push(R::one());
        for k in 2..=n {
            let v = t[k - 2].clone() * R::from_i64(k as i64 - 1);
            t.push(v);
        }
        for k in 2..=n {
            for j in k..=n {
                let v = t[j - 2].clone() * R::from_i64((j - k) as i64)
                    + t[j - 1].clone() * R::from_i64((j - k + 2) as i64);
                t[j - 1] = v;
            }
        }
        let mut fact = R::one(); // (2k+1)!
        let (mut c, mut d, mut e) = (Vec::new(), Vec::new(), Vec::new());
        for (i, tk) in t.iter().enumerate() {
            let k = i as i64 + 1;
            fact *= R::from_i64(2 * k) * R::from_i64(2 * k + 1);
            let four_k = R::one().ldexp(2 * k as i32);
            let ek = tk.clone() / (fact.clone() * &four_k);
            let dk = ek.clone() / (four_k - R::one());
            let ck = dk.clone() * R::from_i64(2 * k);
            let ck = if k % 2 == 1 { ck } else { -ck };
            c.push(ck);
            d.push(dk);
            e.push(ek);
        }
        (c, d, e)
    };
    let (c, d, e) = (
        c.iter().map(round).collect(),
        d.iter().map(round).collect(),
        e.iter().map(round).collect(),
    );

    let (pi, pi_lo) = hi_lo(bits, |_| R::pi());
    let (two_pi, two_pi_lo) = hi_lo(bits, |_| R::pi().ldexp(1));
    let (zeta2, pi2_3, two_pi_3, ln2) = {
        let _g = Precision::set_for_tables(bits + 32);
        let p2 = R::pi().sqr();
        let z2 = p2.clone() / R::from_i64(6);
        let p23 = p2 / R::from_i64(3);
        let tp3 = R::pi().ldexp(1) / R::from_i64(3);
        let l2 = R::from_i64(2).ln();
        (z2, p23, tp3, l2)
    };
    Tables {
        bits,
        c,
        d,
        e,
        thr_li2: thresholds(bits, tail_li2, n_li2),
        thr_cl2: thresholds(bits, tail_cl2, n_cl2),
        zeta2: round(&zeta2),
        pi2_3: round(&pi2_3),
        pi,
        pi_lo,
        two_pi,
        two_pi_lo,
        two_pi_3: round(&two_pi_3),
        ln2: round(&ln2),
    }
}

/// A constant as hi + lo, hi rounded to `bits`, lo the rest rounded to `bits`.
fn hi_lo<R: Real>(bits: u32, f: impl Fn(()) -> R) -> (R, R) {
    let _g = Precision::set_for_tables(2 * bits + 32);
    let full = f(());
    let hi = {
        let _g = Precision::set_for_tables(bits);
        round(&full)
    };
    let lo = full - &hi;
    let _g = Precision::set_for_tables(bits);
    (hi, round(&lo))
}

fn f64_tables() -> &'static Tables<f64> {
    static T: OnceLock<Tables<f64>> = OnceLock::new();
    T.get_or_init(|| {
        let _g = Precision::set(53);
        let t: Tables<rug::Float> = build(53);
        let v = |x: &Vec<rug::Float>| x.iter().map(|y| y.to_f64()).collect::<Vec<f64>>();
        Tables {
            bits: 53,
            c: v(&t.c),
            d: v(&t.d),
            e: v(&t.e),
            thr_li2: t.thr_li2,
            thr_cl2: t.thr_cl2,
            zeta2: t.zeta2.to_f64(),
            pi2_3: t.pi2_3.to_f64(),
            pi: t.pi.to_f64(),
            pi_lo: t.pi_lo.to_f64(),
            two_pi: t.two_pi.to_f64(),
            two_pi_lo: t.two_pi_lo.to_f64(),
            two_pi_3: t.two_pi_3.to_f64(),
            ln2: t.ln2.to_f64(),
        }
    })
}

/// Precisions are built in steps of this many bits: a precision that is not a multiple of it
/// takes the tables of the next multiple, rounded down to it (`derive`). The guard bits of
/// the multiple-precision H routes depend on the point, so a hunt over 10⁵ points asks for
/// hundreds of distinct precisions; building each (the O(n²) tangent-number recurrence,
/// n ≈ 0.3·bits terms) cost 0.05–3 s at 400–2400 bits and was most of the reference's time.
pub const BUCKET_BITS: u32 = 32;

/// How many derived tables (precisions off the [`BUCKET_BITS`] grid) a thread keeps.
const DERIVED_KEPT: usize = 8;

type Key = (TypeId, u32);

thread_local! {
    /// Tables built at precisions on the grid (and at any precision below 64 bits).
    static CACHE: RefCell<HashMap<Key, Rc<dyn Any>>> = RefCell::new(HashMap::new());
    /// The most recently used derived tables, newest first.
    static DERIVED: RefCell<Vec<(Key, Rc<dyn Any>)>> = const { RefCell::new(Vec::new()) };
}

/// The tables at `bits` (thread precision `bits`) from tables `t` built at a higher
/// precision: every value rounded to `bits` (a double rounding: within one ulp of the value
/// built at `bits` directly, which the 32 guard bits of the series absorb), π and 2π split
/// again as hi + lo at `bits`, and `t`'s term-count thresholds, which ask for at least as
/// many terms as `bits` needs (they put the truncation below 2^−t.bits).
fn derive<R: Real>(t: &Tables<R>, bits: u32) -> Tables<R> {
    let resplit = |hi: &R, lo: &R| {
        let h = round(hi);
        // hi − h is exact at t's precision (h is hi rounded), then + lo once rounded
        let rest = (hi.clone() - &h) + lo;
        (h, round(&rest))
    };
    let (pi, pi_lo) = resplit(&t.pi, &t.pi_lo);
    let (two_pi, two_pi_lo) = resplit(&t.two_pi, &t.two_pi_lo);
    Tables {
        bits,
        c: t.c.iter().map(round).collect(),
        d: t.d.iter().map(round).collect(),
        e: t.e.iter().map(round).collect(),
        thr_li2: t.thr_li2.clone(),
        thr_cl2: t.thr_cl2.clone(),
        zeta2: round(&t.zeta2),
        pi2_3: round(&t.pi2_3),
        pi,
        pi_lo,
        two_pi,
        two_pi_lo,
        two_pi_3: round(&t.two_pi_3),
        ln2: round(&t.ln2),
    }
}

/// The tables built at `bits` exactly (cached per thread for good).
fn built<R: Real>(bits: u32) -> Rc<dyn Any> {
    let key = (TypeId::of::<R>(), bits);
    if let Some(a) = CACHE.with(|c| c.borrow().get(&key).cloned()) {
        return a;
    }
    let a: Rc<dyn Any> = {
        // outside the work budget: a table built under it at a lowered precision would be
        // cached under `bits` for good (Precision::set_for_tables)
        let _g = Precision::set_for_tables(bits);
        Rc::new(build::<R>(bits))
    };
    CACHE.with(|c| c.borrow_mut().insert(key, a.clone()));
    a
}

/// The tables of `R` at the current precision (f64: the static table; others: per thread,
/// built on first use at each multiple of [`BUCKET_BITS`] and derived from the next one up
/// for the precisions between, see `derive`).
pub fn with_tables<R: Real, T>(f: impl FnOnce(&Tables<R>) -> T) -> T {
    if TypeId::of::<R>() == TypeId::of::<f64>() {
        let t: &dyn Any = f64_tables();
        return f(t.downcast_ref::<Tables<R>>().expect("R is f64"));
    }
    let bits = R::precision_bits();
    let any = if bits < 64 || bits % BUCKET_BITS == 0 {
        built::<R>(bits)
    } else {
        let key = (TypeId::of::<R>(), bits);
        let found = DERIVED.with(|d| {
            let mut d = d.borrow_mut();
            let i = d.iter().position(|(k, _)| *k == key)?;
            let e = d.remove(i);
            d.insert(0, e.clone());
            Some(e.1)
        });
        match found {
            Some(a) => a,
            None => {
                let base = built::<R>(bits.div_ceil(BUCKET_BITS) * BUCKET_BITS);
                let base = base.downcast::<Tables<R>>().expect("cache keyed by TypeId");
                let a: Rc<dyn Any> = Rc::new(derive(&base, bits));
                DERIVED.with(|d| {
                    let mut d = d.borrow_mut();
                    d.insert(0, (key, a.clone()));
                    d.truncate(DERIVED_KEPT);
                });
                a
            }
        }
    };
    let t = any.downcast::<Tables<R>>().expect("cache keyed by TypeId");
    f(&t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn bernoulli_numbers_exact() {
        // B_2 … B_20 (exact rationals, e.g. Abramowitz & Stegun Table 23.2).
        let b: [(f64, f64); 10] = [
            (1.0, 6.0),
            (-1.0, 30.0),
            (1.0, 42.0),
            (-1.0, 30.0),
            (5.0, 66.0),
            (-691.0, 2730.0),
            (7.0, 6.0),
            (-3617.0, 510.0),
            (43867.0, 798.0),
            (-174611.0, 330.0),
        ];
        let _g = Precision::set(200);
        let t: Tables<rug::Float> = build(200);
        let mut fact = rug::Float::with_val(200, 1);
        for (i, (num, den)) in b.iter().enumerate() {
            let k = i as u32 + 1;
            fact *= (2 * k) * (2 * k + 1);
            let got = t.c[i].clone() * &fact;
            let want = rug::Float::with_val(200, *num) / *den;
            let rel = ((got - &want) / want).abs().to_f64();
            assert!(rel < 1e-55, "B_{} rel err {rel}", 2 * k);
        }
    }

    #[test]
    fn term_counts_scale_with_precision() {
        // f64 at |u| = π/3 (the classical regions' worst case): 10 terms (SPheno/polylog's
        // fixed table has 9, with a less conservative tail bound); 17 at |u| = 2.25.
        assert_eq!(terms(53, 1.0 / 36.0, tail_li2, 100), 10);
        assert_eq!(
            terms(53, 2.25f64.powi(2) / (4.0 * PI * PI), tail_li2, 100),
            17
        );
        let n256 = terms(256, 1.0 / 36.0, tail_li2, 1000);
        let n1024 = terms(1024, 1.0 / 36.0, tail_li2, 1000);
        assert!((45..=52).contains(&n256), "{n256}");
        assert!((190..=205).contains(&n1024), "{n1024}");
        assert_eq!(terms(256, 0.0, tail_li2, 1000), 1);
        // the threshold tables agree with `terms`
        let thr = thresholds(256, tail_li2, 60);
        for r in [1e-30, 1e-6, 0.001, 0.01, 1.0 / 36.0, 0.05] {
            assert_eq!(pick(&thr, r), terms(256, r, tail_li2, 60), "r = {r}");
        }
    }
}

//! Exact power-of-two normalisation of the f64 kernels, so that no square over- or underflows
//! merely because the triangle is huge or tiny.
//!
//! Eq. (49) is homogeneous: substituting (ξ, η) = λ(ξ', η') gives
//!
//! ```text
//! H_{m,n,p}(λa, λb, λx, λy, λz) = λ^{m+n+2−p} H_{m,n,p}(a, b, x, y, z)
//! ```
//!
//! and the moments about P, J_{i,j} = ∫∫ (ξ−x)^i (η−y)^j / D^{p/2}, scale the same way with
//! degree i + j + 2 − p. Every f64 entry point ([`super::h00`], [`super::moments`],
//! [`super::about_p`], [`super::moments2`], [`super::h002`],
//! [`super::h4_table`], and the linear collocation's `about_p2`) runs its
//! computation on the query scaled by λ = 2^k, k chosen so that the largest of |a|, |b|, |x|,
//! |y|, z lies in [1, 2). With λ a power of two the scaling is exact in binary, and so is the
//! way back (ldexp by −k·(m+n+2−p)): wherever nothing over- or underflows, the scaled and the
//! unscaled computations round identically, so the result is bit for bit the one at scale ~1.
//!
//! Range: H_{m,n,p} > 0 always (ξ, η ≥ 0 on Δ) and J_{0,0} > 0. A result whose magnitude is
//! above `f64::MAX` — or, for these positive quantities, below the smallest normal f64
//! (`f64::MIN_POSITIVE`, where relative accuracy is lost and 0 would be silently wrong) — is
//! [`HError::OutOfRange`], never inf, nor a 0 or subnormal made by the way back. Signed moments (J_{1,0}, J_{0,1}, J_{1,1}, …) may be
//! legitimately tiny by symmetry; for them only overflow is an error and an underflow is
//! returned as IEEE gradual underflow.
//!
//! Multiple precision needs no scaling: MPFR's exponent range (±2³⁰ bits) holds every
//! square and fourth power of any f64 input, so there the entry points run unscaled and
//! without the range check (the f64 helper estimates they use internally are normalised here
//! too, see [`f64_query`]). A value that is exactly 0 at scale ~1 (the paper form
//! cancelling, a point ≳ 2^500 diameters away) is returned as 0.
//!
//! Instead, at multiple precision every entry point is *verified* (the mpmath way, Ziv's
//! strategy): the routes pick their guard bits from a-priori estimates of the cancellation
//! (edge terms, thin triangles, the recursion's x and y factors), and an estimate can fall
//! short — on a needle 10¹⁴ long, H_{0,1,4} at 64 bits with the estimated guard bits was off
//! by a factor of 10⁴. So [`run`] evaluates at the working precision P and again at P + 32,
//! P + 64, P + 128, … bits until two successive values agree to within 4 ulps of P (relative,
//! for the positive outputs; for a signed moment, relative to the bound |J_{0,0}|·L^{i+j} its
//! integrand obeys, L the largest input), and returns the wider one rounded to P. The doubling
//! stops at [`MAX_VERIFY_BITS`] extra bits or where a [`crate::precision::WorkBudget`] caps
//! the precision (the budget then reports it, and the checked entry points answer with a
//! work-limit error). Two agreeing precisions are evidence, not proof; the tests check the
//! outcome against mpmath (reference/needle.tsv, tests/mp_verified.rs).

use super::query::{HError, Query};
use crate::precision::{Precision, Real, Rounded};

/// ⌊log₂ |v|⌋ for a finite nonzero f64 (subnormals included).
/// ⌊log₂ |v|⌋ for finite non-zero v (subnormals included), from the exponent bits.
pub fn ilogb(v: f64) -> i32 {
    let v = v.abs();
    if v < f64::MIN_POSITIVE {
        return ilogb(v * 2f64.powi(64)) - 64;
    }
    ((v.to_bits() >> 52) & 0x7ff) as i32 - 1023
}

/// k with 2^k · max(|a|, |b|, |x|, |y|, z) in [1, 2) (0 when every entry is 0 or not finite;
/// validated queries have a, b > 0).
pub fn exponent<R: Real>(q: &Query<R>) -> i32 {
    let m = [&q.a, &q.b, &q.x, &q.y, &q.z]
        .iter()
        .map(|v| v.to_f64().abs())
        .fold(0.0, f64::max);
    if m > 0.0 && m.is_finite() {
        -ilogb(m)
    } else {
        0
    }
}

/// The query with every length multiplied by 2^k (exact).
pub fn scaled<R: Real>(q: &Query<R>, k: i32) -> Query<R> {
    Query::new(
        q.a.ldexp(k),
        q.b.ldexp(k),
        q.x.ldexp(k),
        q.y.ldexp(k),
        q.z.ldexp(k),
    )
}

/// The f64 copy of a query, normalised (for the f64 error estimates that multiple precision
/// uses to pick guard bits: relative errors do not depend on the scale).
pub fn f64_query<R: Real>(q: &Query<R>) -> Query<f64> {
    let k = exponent(q);
    let f = |v: &R| v.ldexp(k).to_f64();
    Query::new(f(&q.a), f(&q.b), f(&q.x), f(&q.y), f(&q.z))
}

/// What one output of an entry point is: its degree of homogeneity m + n + 2 − p and whether
/// it is positive by definition (then underflow is an error too).
#[derive(Clone, Copy, Debug)]
pub struct Out {
    pub degree: i32,
    pub positive: bool,
}

impl Out {
    /// H_{m,n,p}: degree m + n + 2 − p, positive.
    pub fn h(m: u32, n: u32, p: u32) -> Self {
        Out {
            degree: (m + n + 2) as i32 - p as i32,
            positive: true,
        }
    }
    /// J_{i,j} about P for power p: degree i + j + 2 − p, positive only for i = j = 0 (and,
    /// for p = 2 and 4, the even moments J_{2,0}, J_{0,2}).
    pub fn j(i: u32, j: u32, p: u32) -> Self {
        Out {
            degree: (i + j + 2) as i32 - p as i32,
            positive: i.is_multiple_of(2) && j.is_multiple_of(2),
        }
    }
}

/// `v` (computed on the query scaled by 2^k) brought back to the caller's scale, or
/// [`HError::OutOfRange`] (see the module docs). A value that is exactly 0 at scale ~1 (the
/// paper form's cancellation, or a point ≳ 2^500 diameters away) is returned as computed.
pub fn back(v: f64, k: i32, out: Out) -> Result<f64, HError> {
    if v == 0.0 {
        return Ok(v);
    }
    let e = -k.saturating_mul(out.degree);
    let r = ldexp(v, e);
    let bad = !r.is_finite() || (out.positive && r.abs() < f64::MIN_POSITIVE);
    if bad {
        let log2 = if v.is_finite() {
            v.abs().log2() + e as f64
        } else {
            f64::INFINITY
        };
        return Err(HError::OutOfRange { log2 });
    }
    Ok(r)
}

/// v·2^e for any e ([`Real::ldexp`] of f64, exact wherever the result is a normal f64).
pub fn ldexp(v: f64, e: i32) -> f64 {
    Real::ldexp(&v, e)
}

/// Run the f64 computation `f` of outputs `outs` at scale ~1 and scale each result back (see
/// the module docs); at multiple precision `f` runs on `q` as it is.
pub fn run<R: Real, F>(q: &Query<R>, outs: &[Out], f: F) -> Result<Vec<R>, HError>
where
    F: Fn(&Query<R>) -> Result<Vec<R>, HError>,
{
    if !R::FIXED {
        return verified(q, outs, f);
    }
    let k = exponent(q);
    let v = if k == 0 { f(q)? } else { f(&scaled(q, k))? };
    debug_assert_eq!(v.len(), outs.len());
    v.iter()
        .zip(outs)
        .map(|(v, o)| back(v.to_f64(), k, *o).map(R::from_f64))
        .collect()
}

/// [`run`] for one output (no allocation: [`super::h00`] is the assembly's hot path).
pub fn run1<R: Real, F>(q: &Query<R>, out: Out, f: F) -> Result<R, HError>
where
    F: Fn(&Query<R>) -> Result<R, HError>,
{
    if !R::FIXED {
        return verified(q, &[out], |q| f(q).map(|v| vec![v])).map(|mut v| v.swap_remove(0));
    }
    let k = exponent(q);
    let v = if k == 0 { f(q)? } else { f(&scaled(q, k))? };
    back(v.to_f64(), k, out).map(R::from_f64)
}

/// Most extra bits the verification of [`run`] at multiple precision adds to the working
/// precision (then it returns its widest value; see the module docs).
pub const MAX_VERIFY_BITS: u32 = 4096;

/// Multiple precision: `f` at the working precision P, then at P + 32, P + 64, P + 128, …
/// until two successive values agree to within 4 ulps of P, the wider one rounded to P (see
/// the module docs).
fn verified<R: Real, F>(q: &Query<R>, outs: &[Out], f: F) -> Result<Vec<R>, HError>
where
    F: Fn(&Query<R>) -> Result<Vec<R>, HError>,
{
    let p = R::precision_bits();
    let mut prev = f(q)?;
    let mut extra = 32;
    loop {
        let (wide, reached) = {
            let _g = Precision::set(p + extra);
            let reached = R::precision_bits() == p + extra;
            (f(&q.rounded())?, reached)
        };
        if !reached || extra >= MAX_VERIFY_BITS || agree(q, outs, &prev, &wide, p) {
            return Ok(wide.rounded());
        }
        prev = wide;
        extra *= 2;
    }
}

/// Whether `lo` (the narrower evaluation) and `hi` agree to within 4 ulps of `p` bits: relative
/// for positive outputs; a signed moment of degree d relative to max(|v|, |v₀|·L^{d − d₀})
/// over the positive outputs v₀ of degree d₀, the bound its integrand obeys (|ξ − x| ≤ 2L,
/// L the largest |input|).
fn agree<R: Real>(q: &Query<R>, outs: &[Out], lo: &[R], hi: &[R], p: u32) -> bool {
    let tol = R::one().ldexp(2 - p as i32);
    let l = [&q.a, &q.b, &q.x, &q.y, &q.z]
        .iter()
        .map(|v| v.abs())
        .fold(R::zero(), |m, v| if v > m { v } else { m })
        .ldexp(1);
    lo.iter().zip(hi).zip(outs).all(|((a, b), o)| {
        let mut scale = b.abs();
        if !o.positive {
            for (v0, o0) in hi.iter().zip(outs).filter(|(_, o0)| o0.positive) {
                let s = v0.abs() * l.powi(o.degree - o0.degree);
                if s > scale {
                    scale = s;
                }
            }
        }
        (a.clone() - b).abs() <= tol.clone() * &scale
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ilogb_matches_log2_floor() {
        // independent route: f64::log2 of exact powers of two and their neighbours
        for e in [-1074, -1060, -1022, -3, 0, 1, 52, 1023] {
            let v = 2f64.powi(e.max(-1022)) * if e < -1022 { 2f64.powi(e + 1022) } else { 1.0 };
            assert_eq!(ilogb(v), e, "2^{e}");
            if e > -1074 {
                // (1.5·2^-1074 is not representable: it rounds to 2^-1073)
                assert_eq!(ilogb(v * 1.5), e, "1.5·2^{e}");
            }
        }
    }

    #[test]
    fn ldexp_beyond_one_power() {
        // independent route: two exact steps of f64 multiplication by representable powers
        let v = 1.25f64;
        assert_eq!(ldexp(v, 1500), f64::INFINITY);
        assert_eq!(ldexp(ldexp(v, 1500), -1500), f64::INFINITY);
        assert_eq!(ldexp(ldexp(v, -1000), 1500), v * 2f64.powi(500));
        assert_eq!(ldexp(v * 2f64.powi(1000), -1500), v * 2f64.powi(-500));
    }
}

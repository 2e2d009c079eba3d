//! The kernels and methods `radcol sweep` compares, and how one method's result is scored
//! against the high-precision reference.
//!
//! Kernels: every H function radcol has (H_{m,n,4} m+n ≤ 4, H_{m,n,2} m+n ≤ 2; eq. 49, the
//! recursion of Lemma 4.2, eqs. 63–64, and Li₂ for H_{0,0,2}, eqs. 70–80), Li₂ itself, and the
//! collocation integral I(p, n_p, Δ) of (84). Methods: the stable closed form in f64, the
//! paper's form in f64 (eqs. 51–62, H_{m,n,4} with m, n ≤ 1 only), the 7-point rule T2:5-1
//! composite over 4^μ subtriangles (μ = 0…6), adaptive quadrature in ξ with the η integral
//! analytic (tolerances 1e-6, 1e-10, 1e-14; H only), and the closed form in MPFR at 64, 128 and
//! 256 bits. The reference is the closed form at [`REF_BITS`] = 384 bits, more than any method
//! under test; errors are computed at that precision (an MPFR result is never rounded to f64
//! before its error is taken).

use super::grid::{CollocCase, HCase, Li2Case, Meta};
use crate::collocation::{self, Triangle};
use crate::geometry::V3;
use crate::kernels::{self, Form, Query};
use crate::precision::{Complex, Precision, Real};
use crate::quadrature::stroud;
use crate::verify::hquad;
use rug::Float;
use serde_json::Value;
use std::sync::OnceLock;
use std::time::Instant;

/// Precision of the reference values (bits).
pub const REF_BITS: u32 = 384;
pub const MP_BITS: [u32; 3] = [64, 128, 256];
pub const MUS: std::ops::RangeInclusive<u32> = 0..=6;
pub const TOLS: [f64; 3] = [1e-6, 1e-10, 1e-14];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    H { m: u32, n: u32, p: u32 },
    Li2,
    Colloc,
}

impl Kernel {
    pub fn name(&self) -> String {
        match self {
            Kernel::H { m, n, p } => format!("H_{m}_{n}_{p}"),
            Kernel::Li2 => "Li2".into(),
            Kernel::Colloc => "collocation".into(),
        }
    }
}

/// The kernels of `--quick`: the four closed forms, one recursion kernel per degree, two
/// p = 2 kernels, Li₂ and the collocation integral.
pub fn quick_kernels() -> Vec<Kernel> {
    let h = |m, n, p| Kernel::H { m, n, p };
    vec![
        h(0, 0, 4),
        h(1, 0, 4),
        h(0, 1, 4),
        h(1, 1, 4),
        h(2, 0, 4),
        h(2, 1, 4),
        h(2, 2, 4),
        h(0, 0, 2),
        h(1, 1, 2),
        Kernel::Li2,
        Kernel::Colloc,
    ]
}

/// Every kernel of the sweep, in report order.
pub fn all_kernels() -> Vec<Kernel> {
    let mut k = Vec::new();
    for s in 0..=4u32 {
        for m in (0..=s).rev() {
            k.push(Kernel::H { m, n: s - m, p: 4 });
        }
    }
    for s in 0..=2u32 {
        for m in (0..=s).rev() {
            k.push(Kernel::H { m, n: s - m, p: 2 });
        }
    }
    k.push(Kernel::Li2);
    k.push(Kernel::Colloc);
    k
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    StableF64,
    PaperF64,
    Stroud(u32),
    Adaptive(f64),
    Mp(u32),
}

impl Method {
    pub fn name(&self) -> String {
        match self {
            Method::StableF64 => "stable-f64".into(),
            Method::PaperF64 => "paper-f64".into(),
            Method::Stroud(mu) => format!("stroud-mu{mu}"),
            Method::Adaptive(t) => format!("adaptive-{t:.0e}"),
            Method::Mp(b) => format!("mp{b}"),
        }
    }
    /// Bits of the result (53 for f64 methods), for ulps.
    pub fn bits(&self) -> u32 {
        match self {
            Method::Mp(b) => *b,
            _ => 53,
        }
    }
}

/// The methods that apply to `k`.
pub fn methods_for(k: Kernel) -> Vec<Method> {
    let mut v = vec![Method::StableF64];
    if let Kernel::H { m, n, p: 4 } = k
        && m <= 1
        && n <= 1
    {
        v.push(Method::PaperF64);
    }
    if k != Kernel::Li2 {
        v.extend(MUS.map(Method::Stroud));
    }
    // adaptive quadrature only for H_{0,0,4}, H_{0,1,4}, H_{1,1,4} and
    // H_{0,0,2}: at 1e-14 it costs 10⁴–10⁵× the closed form, which the sweep's budget
    // cannot pay for all 21 kernels (tests/recursion.rs and tests/h2.rs use it on the rest)
    if let Kernel::H { m, n, p } = k
        && ((p == 4 && m <= 1 && n <= 1 && (m, n) != (1, 0)) || (p == 2 && m + n == 0))
    {
        v.extend(TOLS.map(Method::Adaptive));
    }
    v.extend(MP_BITS.map(Method::Mp));
    v
}

/// The grid families on which only the cheaper methods run: every f64 method (closed forms,
/// 7-point rule) and the MPFR closed form at 64 bits, not the adaptive quadrature nor MPFR at
/// 128 and 256 bits (10²–10⁵× the closed form per value there; their accuracy is swept on the
/// rest of the grid). On the H functions' "near outside" family (1 218 points per kernel) MPFR
/// at 64 bits does not run either: with its verifying second precision it cost 3/4 of the
/// family's time; it runs on the needles, where MPFR used to go wrong.
pub const LARGE_FAMILIES: [&str; 5] = [
    "near outside",
    "needle",
    "near-plane outside",
    "rotated near-plane outside",
    "tilted-plane outside",
];

/// Whether `method` runs on a case of this family (see [`LARGE_FAMILIES`]).
pub fn runs_on(method: Method, meta: &Meta) -> bool {
    if !LARGE_FAMILIES.contains(&meta.family) {
        return true;
    }
    match method {
        Method::Adaptive(_) | Method::Mp(128 | 256) => false,
        Method::Mp(_) => meta.family != "near outside",
        _ => true,
    }
}

/// One input of any kernel.
#[derive(Clone, Debug)]
pub enum Case {
    H(HCase),
    Li2(Li2Case),
    Colloc(CollocCase),
}

impl Case {
    pub fn meta(&self) -> &Meta {
        match self {
            Case::H(c) => &c.meta,
            Case::Li2(c) => &c.meta,
            Case::Colloc(c) => &c.meta,
        }
    }
    pub fn inputs(&self) -> Value {
        match self {
            Case::H(c) => c.inputs(),
            Case::Li2(c) => c.inputs(),
            Case::Colloc(c) => c.inputs(),
        }
    }
}

/// A result: real or complex, f64 or MPFR.
#[derive(Clone, Debug)]
pub enum Val {
    F(f64),
    M(Float),
    C(Float, Float),
}

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

fn stroud_rule(mu: u32) -> &'static [(f64, f64, f64)] {
    static RULES: OnceLock<Vec<Vec<(f64, f64, f64)>>> = OnceLock::new();
    &RULES.get_or_init(|| MUS.map(stroud::composite).collect())[mu as usize]
}

/// H_{m,n,p} by the composite 7-point rule on (0,0), (a,0), (a,b): ξ = a(s+t), η = bt.
fn h_stroud(m: u32, n: u32, p: u32, c: &HCase, mu: u32) -> f64 {
    let z2 = c.z * c.z;
    c.a * c.b
        * stroud::apply(stroud_rule(mu), |s, t| {
            let (xi, eta) = (c.a * (s + t), c.b * t);
            let d = (c.x - xi).powi(2) + (c.y - eta).powi(2) + z2;
            let den = if p == 4 { d * d } else { d };
            xi.powi(m as i32) * eta.powi(n as i32) / den
        })
}

fn h_query_mp(c: &HCase) -> Query<Float> {
    Query::new(mp(c.a), mp(c.b), mp(c.x), mp(c.y), mp(c.z))
}

fn lift(v: &[f64; 3]) -> V3<Float> {
    v.map(mp)
}

fn colloc_mp(c: &CollocCase) -> Option<Float> {
    let tri = Triangle::with_normal(
        [lift(&c.tri[0]), lift(&c.tri[1]), lift(&c.tri[2])],
        &lift(&c.nq),
    )
    .ok()?;
    collocation::integral(&lift(&c.p), &lift(&c.np), &tri).ok()
}

/// The reference value of `k` at `c` (None where the integral has no value).
pub fn reference(k: Kernel, c: &Case) -> Option<Val> {
    let _g = Precision::set(REF_BITS);
    match (k, c) {
        (Kernel::H { m, n, p }, Case::H(h)) => kernels::h(m, n, p, &h_query_mp(h), Form::Stable)
            .ok()
            .map(Val::M),
        (Kernel::Li2, Case::Li2(l)) => {
            let w = crate::special::li2::li2(&Complex::new(mp(l.re), mp(l.im)));
            Some(Val::C(w.re, w.im))
        }
        // The multiple-precision collocation path is stable under a change of precision
        // (tests/colloc_grid.rs checks 384 against 512 bits and Lambert's formula on this
        // grid); it used not to be, through the two-rounding a·b − c·d of rug::Float.
        (Kernel::Colloc, Case::Colloc(cc)) => colloc_mp(cc).map(Val::M),
        _ => None,
    }
}

/// Evaluate `method` for `k` at `c` (None: the method returned an error).
pub fn evaluate(k: Kernel, method: Method, c: &Case) -> Option<Val> {
    match (k, c) {
        (Kernel::H { m, n, p }, Case::H(h)) => {
            let q = Query::new(h.a, h.b, h.x, h.y, h.z);
            match method {
                Method::StableF64 => kernels::h(m, n, p, &q, Form::Stable).ok().map(Val::F),
                Method::PaperF64 => kernels::h(m, n, p, &q, Form::Paper).ok().map(Val::F),
                Method::Stroud(mu) => Some(Val::F(h_stroud(m, n, p, h, mu))),
                Method::Adaptive(tol) => {
                    let e = if p == 4 {
                        hquad::h_semi_analytic(m, n, &q, &tol).ok()?
                    } else {
                        hquad::h2_semi_analytic(m, n, &q, &tol).ok()?
                    };
                    Some(Val::F(e.value))
                }
                Method::Mp(bits) => {
                    let _g = Precision::set(bits);
                    kernels::h(m, n, p, &h_query_mp(h), Form::Stable)
                        .ok()
                        .map(Val::M)
                }
            }
        }
        (Kernel::Li2, Case::Li2(l)) => match method {
            Method::StableF64 => {
                let w = crate::special::li2::li2(&Complex::new(l.re, l.im));
                Some(Val::C(mp(w.re), mp(w.im)))
            }
            Method::Mp(bits) => {
                let _g = Precision::set(bits);
                let w = crate::special::li2::li2(&Complex::new(mp(l.re), mp(l.im)));
                Some(Val::C(w.re, w.im))
            }
            _ => None,
        },
        (Kernel::Colloc, Case::Colloc(cc)) => match method {
            Method::StableF64 => {
                let tri = Triangle::with_normal(cc.tri, &cc.nq).ok()?;
                collocation::integral(&cc.p, &cc.np, &tri).ok().map(Val::F)
            }
            Method::Stroud(mu) => {
                let tri = Triangle::with_normal(cc.tri, &cc.nq).ok()?;
                let np = crate::geometry::unit(&cc.np)?;
                Some(Val::F(crate::radiosity::stroud_integral(
                    &cc.p,
                    &np,
                    &tri,
                    stroud_rule(mu),
                )))
            }
            Method::Mp(bits) => {
                let _g = Precision::set(bits);
                colloc_mp(cc).map(Val::M)
            }
            _ => None,
        },
        _ => None,
    }
}

/// `evaluate` with its cost: the call is timed once, and repeated 16 times when it took
/// under 3 µs (so that the clock's own cost does not dominate cheap f64 calls).
pub fn timed(k: Kernel, method: Method, c: &Case) -> (Option<Val>, f64) {
    let t = Instant::now();
    let v = evaluate(k, method, c);
    let ns = t.elapsed().as_nanos() as f64;
    if ns >= 3000.0 {
        return (v, ns);
    }
    let reps = 16;
    let t = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(evaluate(k, method, std::hint::black_box(c)));
    }
    (v, t.elapsed().as_nanos() as f64 / reps as f64)
}

/// The error of one result, computed at [`REF_BITS`].
#[derive(Clone, Copy, Debug)]
pub struct Score {
    /// |got − want| / |want| (normwise for complex; absolute where want = 0).
    pub rel: f64,
    /// |got − want| in units of the last place of want at the method's precision.
    pub ulps: f64,
    /// The pass/fail measure: `rel`, except for the collocation integral, where it is
    /// |got − want| / max(|want|, π/10), so that 1e-14 means "relative 1e-14, or absolute
    /// 1e-15·π where the value is near 0".
    pub crit: f64,
}

/// Score `got` against `want`; None when got is not finite.
pub fn score(k: Kernel, method: Method, got: &Val, want: &Val) -> Option<Score> {
    let _g = Precision::set(REF_BITS);
    let hp = |v: &Float| Float::with_val(REF_BITS, v);
    let (diff, wabs) = match (got, want) {
        (Val::F(g), Val::M(w)) => {
            if !g.is_finite() {
                return None;
            }
            ((mp(*g) - w).abs(), w.clone().abs())
        }
        (Val::M(g), Val::M(w)) => {
            if !g.is_finite() {
                return None;
            }
            ((hp(g) - w).abs(), w.clone().abs())
        }
        (Val::C(gr, gi), Val::C(wr, wi)) => {
            if !gr.is_finite() || !gi.is_finite() {
                return None;
            }
            let dr = hp(gr) - wr;
            let di = hp(gi) - wi;
            (dr.hypot(&di), wr.clone().hypot(wi))
        }
        _ => return None,
    };
    let rel = if wabs.is_zero() {
        diff.to_f64()
    } else {
        (diff.clone() / &wabs).to_f64()
    };
    let ulps = match wabs.get_exp() {
        Some(e) => (diff.clone() >> (e - method.bits() as i32)).to_f64(),
        None => {
            if diff.is_zero() {
                0.0
            } else {
                f64::INFINITY
            }
        }
    };
    let crit = if k == Kernel::Colloc {
        let floor = Float::with_val(REF_BITS, rug::float::Constant::Pi) / 10u32;
        (diff / wabs.max(&floor)).to_f64()
    } else {
        rel
    };
    Some(Score { rel, ulps, crit })
}

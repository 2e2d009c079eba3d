//! Tests of radcol::special::li2: the complex dilogarithm Li₂ and the Clausen function Cl₂.
//!
//! Three independent routes:
//! 1. f64 against 256-bit values of the same implementation (the error of the f64 arithmetic,
//!    in ulps) and against the polylog crate (an independent f64 implementation, SPheno's);
//! 2. f64 and multiple precision against reference/li2.csv (mpmath 1.3.0, 50 digits, generated
//!    by reference/gen_li2.py);
//! 3. functional identities (reflection, inversion, Landen, duplication) as proptest properties
//!    in f64 and at 256 bits, Cl₂ against its Fourier series, special values, and the power
//!    series Σ z^k/k² (power.rs) against the Bernoulli series at 256 and 1024 bits.
//!
//! Error measures (f64 result g against a value w of ≥ 256 bits):
//! - normwise: |g − w| / ulp(|w|), ulp(a) = 2^(⌊log₂ a⌋ − 52) (complex modulus on top);
//! - componentwise: |g_re − w_re| / ulp(w_re), and the same for Im (radcol's `ulp_err`);
//!   reported, and bounded only where the component is not much smaller than |w|, since a
//!   component crossing zero (Re Li₂ does, along curves) has no relative accuracy to keep.
//!
//! Run with `cargo test --release --test li2 -- --nocapture` to see the measured worst errors.

use num_complex::Complex as NC;
use polylog::Li2;
use proptest::prelude::*;
use radcol::precision::{Complex, Precision, Real};
use radcol::special::li2::{power, series};
use radcol::special::{cl2, li2, li2_real};
use rug::Float;
use std::f64::consts::PI;

const REF_BITS: u32 = 256;

fn c64(x: f64, y: f64) -> Complex<f64> {
    Complex::new(x, y)
}

/// z at `bits` (exact), with the thread precision set to `bits` for as long as the guard lives.
fn lift(z: &Complex<f64>, bits: u32) -> Complex<Float> {
    Complex::new(Float::with_val(bits, z.re), Float::with_val(bits, z.im))
}

fn li2_mp(z: &Complex<f64>, bits: u32) -> Complex<Float> {
    let _g = Precision::set(bits);
    li2(&lift(z, bits))
}

/// ulp(a) = 2^(⌊log₂|a|⌋ − 52), down to the subnormal spacing 2^−1074. (Built from bits:
/// `2f64.powi(e)` returns 0 for e < −1022 or so, as it inverts 2^−e; radcol's `ulp_err`
/// has that flaw for |want| < ~2^−970, hence this helper.)
fn ulp_of(a: f64) -> f64 {
    let b = a.abs();
    if b == 0.0 || b < f64::MIN_POSITIVE {
        return f64::from_bits(1);
    }
    let e = ((b.to_bits() >> 52) & 0x7ff) as i64 - 1023; // ⌊log₂ b⌋
    if e - 52 >= -1022 {
        f64::from_bits(((e - 52 + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (e - 52 + 1074))
    }
}

/// |g − w| / ulp(w) for a real value (what `ulp_err` measures, with `ulp_of`).
fn ulp_real(g: f64, w: &Float) -> f64 {
    let d = (Float::with_val(w.prec(), g) - w).abs().to_f64();
    let u = ulp_of(w.to_f64());
    if d == 0.0 { 0.0 } else { d / u }
}

/// |g − w| / ulp(|w|).
fn ulp_norm(g: &Complex<f64>, w: &Complex<Float>) -> f64 {
    let p = w.re.prec();
    let dr = Float::with_val(p, g.re) - &w.re;
    let di = Float::with_val(p, g.im) - &w.im;
    let d = dr.hypot(&di).to_f64();
    let m = w.re.clone().hypot(&w.im).to_f64();
    if m == 0.0 {
        return if d == 0.0 { 0.0 } else { f64::INFINITY };
    }
    d / ulp_of(m)
}

/// Componentwise ulp errors (Re, Im), each only where |component| ≥ |w|/8 (else 0).
fn ulp_comp(g: &Complex<f64>, w: &Complex<Float>) -> (f64, f64) {
    let m = w.re.clone().hypot(&w.im).to_f64();
    let er = if w.re.to_f64().abs() >= m / 8.0 {
        ulp_real(g.re, &w.re)
    } else {
        0.0
    };
    let ei = if w.im.to_f64().abs() >= m / 8.0 {
        ulp_real(g.im, &w.im)
    } else {
        0.0
    };
    (er, ei)
}

/// The f64 test grid (documented in the report):
/// - polar: |z| = 10^(k/8), k = −64..=24 (1e−8 … 1e3), at 96 angles 2πj/96 + 0.003 and on
///   the four half-axes;
/// - Cartesian: x, y ∈ [−3, 3] in steps of 0.05;
/// - the unit circle: (cos θ, sin θ), θ = 2πj/4096;
/// - the real axis: x = 1 ± 2^−k (k = 1…52) with y ∈ {0, ±2^−30, ±1e−300}, and x ∈ [−8, 8] in
///   steps of 1/64 with y = 0;
/// - around e^{±iπ/3} (where the classical regions meet): e^{±iπ/3} + 2^−k e^{iφ},
///   k ∈ {8, 16, …, 48}, φ = 2πj/16, and e^{±iπ/3} itself;
/// - on the borders of li2's regions (mod.rs), 256 points on each, nudged by ±1e−13:
///   |1−z| ∈ {0.3, 1.2, 3}, arg(1−z) = ±110° (|1−z| ∈ [0.3, 3]), arg z = ±π/6 (|z| ∈ [1.5, 1e3]).
fn grid() -> Vec<Complex<f64>> {
    let mut v = Vec::new();
    for k in -64..=24 {
        let r = 10f64.powf(k as f64 / 8.0);
        for j in 0..96 {
            let a = 2.0 * PI * j as f64 / 96.0 + 0.003;
            v.push(c64(r * a.cos(), r * a.sin()));
        }
        v.extend([c64(r, 0.0), c64(-r, 0.0), c64(0.0, r), c64(0.0, -r)]);
    }
    for i in -60..=60 {
        for j in -60..=60 {
            v.push(c64(i as f64 * 0.05, j as f64 * 0.05));
        }
    }
    for j in 0..4096 {
        let a = 2.0 * PI * j as f64 / 4096.0;
        v.push(c64(a.cos(), a.sin()));
    }
    for k in 1..=52 {
        for x in [1.0 + 2f64.powi(-k), 1.0 - 2f64.powi(-k)] {
            for y in [0.0, 2f64.powi(-30), -(2f64.powi(-30)), 1e-300, -1e-300] {
                v.push(c64(x, y));
            }
        }
    }
    for i in -512..=512 {
        v.push(c64(i as f64 / 64.0, 0.0));
    }
    for s in [1.0, -1.0] {
        let w = c64(0.5, s * 3f64.sqrt() / 2.0);
        v.push(w.clone());
        for k in (8..=48).step_by(8) {
            for j in 0..16 {
                let a = 2.0 * PI * j as f64 / 16.0;
                let d = 2f64.powi(-k);
                v.push(c64(w.re + d * a.cos(), w.im + d * a.sin()));
            }
        }
    }
    for j in 0..256 {
        let a = 2.0 * PI * (j as f64 + 0.5) / 256.0;
        let t = j as f64 / 255.0;
        for e in [1.0 + 1e-13, 1.0 - 1e-13] {
            for r in [0.3, 1.2, 3.0] {
                v.push(c64(1.0 - e * r * a.cos(), -e * r * a.sin()));
            }
            let r = 0.3 * 10f64.powf(t);
            for b in [110f64.to_radians() * e, -110f64.to_radians() * e] {
                v.push(c64(1.0 - r * b.cos(), -r * b.sin()));
            }
            let r = 1.5 * (1e3f64 / 1.5).powf(t);
            for b in [PI / 6.0 * e, -PI / 6.0 * e] {
                v.push(c64(r * b.cos(), r * b.sin()));
            }
        }
    }
    v
}

fn polylog_li2(z: &Complex<f64>) -> Complex<f64> {
    let w = NC::new(z.re, z.im).li2();
    c64(w.re, w.im)
}

struct Worst {
    what: &'static str,
    err: f64,
    at: Complex<f64>,
}

impl Worst {
    fn new(what: &'static str) -> Self {
        Worst {
            what,
            err: 0.0,
            at: c64(0.0, 0.0),
        }
    }
    fn see(&mut self, e: f64, z: &Complex<f64>) {
        if e > self.err || e.is_nan() {
            self.err = e;
            self.at = z.clone();
        }
    }
    fn report(&self) {
        eprintln!(
            "  {:<44} {:>9.3} ulp at z = {:e} {:+e}i",
            self.what, self.err, self.at.re, self.at.im
        );
    }
}

#[test]
fn f64_grid_against_256_bits_and_polylog() {
    let pts = grid();
    let mut ours = Worst::new("radcol f64 vs 256-bit, normwise");
    let mut ours_re = Worst::new("radcol f64 vs 256-bit, Re (|Re| ≥ |Li₂|/8)");
    let mut ours_im = Worst::new("radcol f64 vs 256-bit, Im (|Im| ≥ |Li₂|/8)");
    let mut theirs = Worst::new("polylog f64 vs 256-bit, normwise");
    let mut theirs_far = Worst::new("polylog f64 vs 256-bit, normwise, |z| ≥ 1/2");
    let mut theirs_re = Worst::new("polylog f64 vs 256-bit, Re (|Re| ≥ |Li₂|/8)");
    let mut theirs_im = Worst::new("polylog f64 vs 256-bit, Im (|Im| ≥ |Li₂|/8)");
    let mut agree = Worst::new("radcol vs polylog, normwise, |z| ≥ 1/2");
    let mut agree_all = Worst::new("radcol vs polylog, normwise, all");
    for z in &pts {
        let w = li2_mp(z, REF_BITS);
        let g = li2(z);
        let p = polylog_li2(z);
        ours.see(ulp_norm(&g, &w), z);
        let (er, ei) = ulp_comp(&g, &w);
        ours_re.see(er, z);
        ours_im.see(ei, z);
        theirs.see(ulp_norm(&p, &w), z);
        let (er, ei) = ulp_comp(&p, &w);
        theirs_re.see(er, z);
        theirs_im.see(ei, z);
        let pw = lift(&p, 53);
        let a = ulp_norm(&g, &pw);
        agree_all.see(a, z);
        if z.abs() >= 0.5 {
            agree.see(a, z);
            theirs_far.see(ulp_norm(&p, &w), z);
        }
    }
    eprintln!("f64 grid, {} points:", pts.len());
    for w in [
        &ours, &ours_re, &ours_im, &theirs, &theirs_re, &theirs_im, &agree, &agree_all,
    ] {
        w.report();
    }
    assert!(
        ours.err <= 4.0,
        "normwise error {} ulp at {:?}",
        ours.err,
        ours.at
    );
}

/// Region of z as li2's dispatch sees it (for reporting only).
fn region(z: &Complex<f64>) -> &'static str {
    let wr = 1.0 - z.re;
    let nw = wr * wr + z.im * z.im;
    if z.im == 0.0 {
        "real axis"
    } else if (0.09..=9.0).contains(&nw) && (wr >= 0.0 || wr * wr <= 0.116_977_778_440_511_1 * nw) {
        "A (series)"
    } else if nw <= 1.44 {
        "B (reflection)"
    } else if z.re > 0.0 && 3.0 * z.im * z.im < z.re * z.re {
        "C (inversion, |arg z| < pi/6)"
    } else {
        "C (inversion)"
    }
}

/// Random sweep (ignored, slow): 4·10⁵ points, log-uniform |z| ∈ [1e−3, 1e3], uniform angle,
/// plus 4·10⁵ uniform in the square |x|, |y| ≤ 2; worst normwise error per region.
#[test]
#[ignore]
fn random_sweep() {
    use radcol::verify::rng::SplitMix64;
    use rayon::prelude::*;
    let mut rng = SplitMix64::new(20240611);
    let mut pts = Vec::new();
    for _ in 0..400_000 {
        let r = rng.log_range(1e-3, 1e3);
        let a = rng.range(-PI, PI);
        pts.push(c64(r * a.cos(), r * a.sin()));
        pts.push(c64(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)));
    }
    for _ in 0..100_000 {
        let x = rng.log_range(1e-3, 1e3);
        pts.push(c64(if rng.uniform() < 0.5 { -x } else { x }, 0.0));
    }
    let errs: Vec<(f64, &'static str, Complex<f64>)> = pts
        .par_iter()
        .map(|z| {
            (
                ulp_norm(&li2(z), &li2_mp(z, REF_BITS)),
                region(z),
                z.clone(),
            )
        })
        .collect();
    let mut worst: std::collections::BTreeMap<&str, (f64, Complex<f64>, usize, usize)> =
        Default::default();
    for (e, r, z) in errs {
        let w = worst.entry(r).or_insert((0.0, c64(0.0, 0.0), 0, 0));
        w.2 += 1;
        if e > 2.0 {
            w.3 += 1;
        }
        if e > w.0 {
            w.0 = e;
            w.1 = z;
        }
    }
    for (r, (e, z, n, n2)) in worst {
        eprintln!(
            "{r:<32} n = {n:>7}  worst {e:.3} ulp at {:e} {:+e}i  (> 2 ulp: {n2})",
            z.re, z.im
        );
    }
    let th: Vec<f64> = (0..200_000).map(|_| rng.range(-7.0, 7.0)).collect();
    let (e, at) = th
        .par_iter()
        .map(|&t| {
            let w = {
                let _g = Precision::set(REF_BITS);
                cl2(&Float::with_val(REF_BITS, t))
            };
            (ulp_real(cl2(&t), &w), t)
        })
        .reduce(|| (0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    eprintln!("Cl2, theta uniform in [-7, 7]       n =  200000  worst {e:.3} ulp at {at:e}");
}

// ---------------------------------------------------------------------------------------------
// reference/li2.csv (mpmath)

struct Row {
    kind: String,
    x: f64,
    y: f64,
    re: String,
    im: String,
}

fn csv_rows() -> Vec<Row> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/reference/li2.csv");
    let text = std::fs::read_to_string(path).expect("reference/li2.csv");
    let mut rows = Vec::new();
    for line in text.lines() {
        if line.starts_with('#') || line.starts_with("kind,") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 5, "{line}");
        rows.push(Row {
            kind: f[0].to_string(),
            x: f[1].parse().unwrap(),
            y: f[2].parse().unwrap(),
            re: f[3].to_string(),
            im: f[4].to_string(),
        });
    }
    rows
}

fn parse(s: &str, bits: u32) -> Float {
    Float::with_val(bits, Float::parse(s).expect("decimal"))
}

/// |g − w| / |w| (absolute when w = 0), complex modulus, at w's precision.
fn rel_norm(g: &Complex<Float>, w: &Complex<Float>) -> f64 {
    let d = (g.re.clone() - &w.re).hypot(&(g.im.clone() - &w.im));
    let m = w.re.clone().hypot(&w.im);
    if m.is_zero() {
        d.to_f64()
    } else {
        (d / m).to_f64()
    }
}

#[test]
fn against_mpmath_csv() {
    let rows = csv_rows();
    assert!(rows.iter().filter(|r| r.kind == "li2").count() > 500);
    assert!(rows.iter().filter(|r| r.kind == "cl2").count() > 20);
    let mut f64_worst = Worst::new("f64 vs mpmath, normwise");
    let mut cl_worst = Worst::new("Cl₂ f64 vs mpmath");
    let mut mp_worst = [(0.0f64, 0.0f64, 0.0f64); 3];
    for (i, bits) in [64u32, 128, 256].into_iter().enumerate() {
        for r in &rows {
            let _g = Precision::set(bits);
            // the csv carries ≥ 45 correct digits (≈ 150 bits): held at 200 bits
            let want = Complex::new(parse(&r.re, 200), parse(&r.im, 200));
            if r.kind == "li2" {
                let got = li2(&lift(&c64(r.x, r.y), bits));
                let got =
                    Complex::new(Float::with_val(200, &got.re), Float::with_val(200, &got.im));
                let e = rel_norm(&got, &want);
                if e > mp_worst[i].0 {
                    mp_worst[i] = (e, r.x, r.y);
                }
            } else {
                let got = Float::with_val(200, cl2(&Float::with_val(bits, r.x)));
                let e = rel_norm(&Complex::new(got, Float::new(200)), &want);
                if e > mp_worst[i].0 {
                    mp_worst[i] = (e, r.x, r.y);
                }
            }
        }
    }
    for r in &rows {
        let want = Complex::new(parse(&r.re, 200), parse(&r.im, 200));
        if r.kind == "li2" {
            let z = c64(r.x, r.y);
            f64_worst.see(ulp_norm(&li2(&z), &want), &z);
        } else {
            cl_worst.see(ulp_real(cl2(&r.x), &want.re), &c64(r.x, 0.0));
        }
    }
    eprintln!("reference/li2.csv ({} rows):", rows.len());
    f64_worst.report();
    cl_worst.report();
    for (bits, (e, x, y)) in [64, 128, 256].iter().zip(mp_worst) {
        eprintln!(
            "  {bits:>4}-bit vs mpmath: worst relative {e:.2e} at z = {x:e} {y:+e}i (2^-{bits} = {:.1e})",
            2f64.powi(-*bits)
        );
    }
    assert!(f64_worst.err <= 4.0 && cl_worst.err <= 4.0);
    assert!(mp_worst[0].0 <= 2f64.powi(-62));
    assert!(mp_worst[1].0 <= 2f64.powi(-126));
    // 256 bits: limited by the csv's 50 digits
    assert!(mp_worst[2].0 <= 1e-48);
}

// ---------------------------------------------------------------------------------------------
// multiple precision: scaling with the precision, and the power series as a second route

fn probe_points() -> Vec<Complex<f64>> {
    let mut v = vec![
        c64(0.3, 0.2),
        c64(-0.45, 0.1),
        c64(0.5, 0.8660254037844386),
        c64(0.9, 0.05),
        c64(1.0, 1e-20),
        c64(1.3, -0.4),
        c64(2.5, 0.7),
        c64(-3.0, -2.0),
        c64(40.0, 1.0),
        c64(1e5, -3e4),
        c64(1e-12, 3e-13),
        c64(0.0, 1.0),
        c64(-1.0, 0.0),
        c64(3.0, 0.0),
        c64(0.8, 0.0),
    ];
    for j in 0..12 {
        let a = 2.0 * PI * (j as f64 + 0.25) / 12.0;
        v.push(c64(a.cos(), a.sin()));
    }
    v
}

#[test]
fn precision_scaling_1024_vs_2048_bits() {
    for z in probe_points() {
        let a = li2_mp(&z, 1024);
        let b = li2_mp(&z, 2048);
        let b = Complex::new(Float::with_val(2048, &b.re), Float::with_val(2048, &b.im));
        let a = Complex::new(Float::with_val(2048, &a.re), Float::with_val(2048, &a.im));
        let e = rel_norm(&a, &b);
        assert!(e <= 2f64.powi(-1020), "z = {z:?}: {e:e}");
    }
    for th in [1e-30, 0.3, 2.0, 2.1, 3.0, PI, 5.0, -1.5] {
        let _g = Precision::set(2048);
        let b = cl2(&Float::with_val(2048, th));
        let _h = Precision::set(1024);
        let a = Float::with_val(2048, cl2(&Float::with_val(1024, th)));
        let e = ((a - &b) / &b).abs().to_f64();
        assert!(e <= 2f64.powi(-1020), "θ = {th}: {e:e}");
    }
}

#[test]
fn power_series_agrees_with_bernoulli_series() {
    for bits in [256u32, 1024] {
        for z in probe_points()
            .into_iter()
            .filter(|z| z.abs() <= 0.5 && z.abs() > 0.0)
        {
            let _g = Precision::set(bits);
            let zm = lift(&z, bits);
            let a = li2(&zm);
            let b = power::li2(&zm);
            let e = rel_norm(&b, &a);
            assert!(
                e <= 2f64.powi(4 - bits as i32),
                "{bits} bits, z = {z:?}: {e:e}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// special values, branch, edge cases

#[test]
fn special_values() {
    let _g = Precision::set(256);
    let pi = <Float as Real>::pi();
    let pi2 = pi.clone().square();
    let ln2 = Float::with_val(256, 2).ln();
    let g = Float::with_val(256, rug::float::Constant::Catalan);
    let phi = (Float::with_val(256, 5).sqrt() + 1u32) / 2u32;
    let lphi2 = phi.clone().ln().square();
    let z = |x: f64, y: f64| Complex::new(Float::with_val(256, x), Float::with_val(256, y));
    let cases: Vec<(Complex<Float>, Complex<Float>)> = vec![
        (
            z(1.0, 0.0),
            Complex::new(pi2.clone() / 6u32, Float::new(256)),
        ),
        (
            z(-1.0, 0.0),
            Complex::new(-(pi2.clone() / 12u32), Float::new(256)),
        ),
        (
            z(0.5, 0.0),
            Complex::new(
                pi2.clone() / 12u32 - ln2.clone().square() / 2u32,
                Float::new(256),
            ),
        ),
        (
            z(2.0, 0.0),
            Complex::new(pi2.clone() / 4u32, -(pi.clone() * &ln2)),
        ),
        (z(0.0, 1.0), Complex::new(-(pi2.clone() / 48u32), g.clone())),
        (
            z(0.0, -1.0),
            Complex::new(-(pi2.clone() / 48u32), -g.clone()),
        ),
        (
            Complex::new(Float::with_val(256, 1u32) / &phi, Float::new(256)),
            Complex::new(pi2.clone() / 10u32 - &lphi2, Float::new(256)),
        ),
        (
            Complex::new(-phi.clone(), Float::new(256)),
            Complex::new(-(pi2.clone() / 10u32) - &lphi2, Float::new(256)),
        ),
    ];
    for (arg, want) in &cases {
        let got = li2(arg);
        let e = rel_norm(&got, want);
        assert!(e <= 2f64.powi(-254), "Li₂({arg:?}) rel err {e:e}");
        // f64 (the argument rounded to f64 first: only exact cases)
        let zf = c64(arg.re.to_f64(), arg.im.to_f64());
        if Float::with_val(256, zf.re) == arg.re {
            let gf = li2(&zf);
            assert!(ulp_norm(&gf, want) <= 2.0, "f64 Li₂({zf:?}) = {gf:?}");
        }
    }
    // Li₂(0) = 0 exactly, Cl₂(π/2) = G, Cl₂(0) = Cl₂(2π·0) = 0, Cl₂(−θ) = −Cl₂(θ)
    assert_eq!(li2(&c64(0.0, 0.0)), c64(0.0, 0.0));
    assert!(li2(&z(0.0, 0.0)).re.is_zero());
    let e = ((cl2(&(pi.clone() / 2u32)) - &g) / &g).abs().to_f64();
    assert!(e <= 2f64.powi(-254), "{e:e}");
    assert!(ulp_real(cl2(&(PI / 2.0)), &(cl2(&Float::with_val(256, PI / 2.0)))) <= 1.0);
    assert_eq!(cl2(&0.0), 0.0);
    assert!(cl2(&Float::new(256)).is_zero());
    for th in [0.1, 1.0, 2.5, 3.1, 10.0] {
        assert_eq!(cl2(&-th), -cl2(&th));
    }
    // extreme magnitudes (|z|² overflows or underflows; f64 vs 256 bits)
    for (x, y) in [
        (1e300, 1e300),
        (-1e300, 3e299),
        (1e-300, 1e-300),
        (-2e-310, 5e-320),
        (1e200, -1e-200),
    ] {
        let zf = c64(x, y);
        let g = li2(&zf);
        assert!(g.is_finite(), "{zf:?}: {g:?}");
        assert!(ulp_norm(&g, &li2_mp(&zf, 256)) <= 4.0, "{zf:?}: {g:?}");
    }
    // non-finite input
    assert!(li2(&c64(f64::NAN, 0.0)).re.is_nan());
    assert!(li2(&c64(f64::INFINITY, 1.0)).im.is_nan());
    assert!(cl2(&f64::NAN).is_nan());
}

#[test]
fn branch_cut_is_taken_from_below() {
    for x in [1.0 + 1e-9, 1.5, 2.0, 7.0, 1e3, 1e12] {
        let lx = x.ln();
        for y in [0.0, -0.0] {
            let v = li2(&c64(x, y));
            assert!(
                (v.im + PI * lx).abs() <= 4.0 * f64::EPSILON * PI * lx,
                "x = {x}, y = {y}: {v:?}"
            );
            assert_eq!(li2_real(&x), v);
        }
        // continuous from below, and the conjugate above
        let on = li2(&c64(x, 0.0));
        let below = li2(&c64(x, -1e-300));
        let above = li2(&c64(x, 1e-300));
        let w = li2_mp(&c64(x, 0.0), 256);
        assert!(ulp_norm(&below, &w) <= 4.0, "x = {x}: {below:?} vs {on:?}");
        assert!((above.im - PI * lx).abs() <= 4.0 * f64::EPSILON * PI * lx);
        assert!((above.re - on.re).abs() <= 4.0 * f64::EPSILON * on.re.abs());
        // and the same at 256 bits
        let _g = Precision::set(256);
        let xm = Float::with_val(256, x);
        let v = li2(&Complex::new(xm.clone(), Float::new(256)));
        let want = -(<Float as Real>::pi() * xm.clone().ln());
        assert!(((v.im.clone() - &want) / &want).abs().to_f64() <= 2f64.powi(-254));
        let b = li2(&Complex::new(xm, Float::with_val(256, -1e-300)));
        assert!(rel_norm(&b, &v) <= 1e-290);
    }
    // below 1 the real axis is not a cut: Im = 0 from both sides
    for x in [-1e6, -3.0, -1.0, 0.0, 0.5, 0.999] {
        assert_eq!(li2(&c64(x, 0.0)).im, 0.0);
        assert!(li2(&c64(x, 1e-300)).im.abs() < 1e-290);
    }
}

#[test]
fn unit_circle_real_part_is_a_polynomial() {
    // Re Li₂(e^{iθ}) = π²/6 − θ(2π − θ)/4, 0 ≤ θ ≤ 2π; Im Li₂(e^{iθ}) = Cl₂(θ)
    let _g = Precision::set(256);
    let pi = <Float as Real>::pi();
    for j in 0..64 {
        let th = Float::with_val(256, 2 * j + 1) * &pi / 64u32;
        let z = Complex::new(th.clone().cos(), th.clone().sin());
        let v = li2(&z);
        let want_re = pi.clone().square() / 6u32 - th.clone() * (pi.clone() * 2u32 - &th) / 4u32;
        let want_im = cl2(&th);
        let e = rel_norm(&v, &Complex::new(want_re, want_im));
        assert!(e <= 2f64.powi(-250), "θ = {}: {e:e}", th.to_f64());
    }
}

#[test]
fn clausen_against_fourier_series() {
    // S_K(θ) = Σ_{k≤K} sin(kθ)/k²; |Cl₂(θ) − S_K(θ)| ≤ 1/((K+1)² |sin(θ/2)|) (Abel summation:
    // the partial sums of sin(kθ) are bounded by 1/|sin(θ/2)|)
    for th in [0.5f64, 1.0, 2.0, 2.5, 3.0, 4.0, 5.5, -1.2] {
        let k_max = 200_000usize;
        let mut s = 0.0f64;
        let mut c = 0.0f64; // Kahan
        for k in 1..=k_max {
            let t = (k as f64 * th).sin() / (k as f64 * k as f64) - c;
            let n = s + t;
            c = (n - s) - t;
            s = n;
        }
        let bound = 1.0 / (((k_max + 1) as f64).powi(2) * (th / 2.0).sin().abs()) + 1e-14;
        let got = cl2(&th);
        assert!(
            (got - s).abs() <= bound,
            "θ = {th}: Cl₂ = {got}, S_K = {s}, bound {bound:e}"
        );
    }
    let _g = Precision::set(128);
    for th in [1.0f64, 2.5] {
        let t = Float::with_val(128, th);
        let k_max = 20_000u32;
        let mut s = Float::new(128);
        for k in 1..=k_max {
            s += Float::with_val(128, &t * k).sin() / (Float::with_val(128, k) * k);
        }
        let bound = 1.0 / (((k_max + 1) as f64).powi(2) * (th / 2.0).sin().abs());
        let d = (cl2(&t) - s).abs().to_f64();
        assert!(d <= bound, "θ = {th}: {d:e} > {bound:e}");
    }
}

#[test]
fn tables_at_odd_precisions_and_threads() {
    // any precision works (tables built per precision), and per thread
    let h = std::thread::spawn(|| {
        let z = c64(0.3, 0.4);
        let a = li2_mp(&z, 77);
        let b = li2_mp(&z, 300);
        let e = rel_norm(
            &Complex::new(Float::with_val(300, &a.re), Float::with_val(300, &a.im)),
            &b,
        );
        assert!(e <= 2f64.powi(-75), "{e:e}");
        assert_eq!(a.re.prec(), 77);
    });
    h.join().unwrap();
    // series::neg_ln_1m keeps relative accuracy for tiny arguments
    let u = series::neg_ln_1m(&c64(1e-20, 1e-20));
    assert!(
        (u.re - 1e-20).abs() <= 1e-36 && (u.im - 1e-20).abs() <= 1e-36,
        "{u:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// identities (proptest)

fn zeta2<R: Real>() -> R {
    R::pi().sqr() / R::from_f64(6.0)
}

fn cmod<R: Real>(z: &Complex<R>) -> f64 {
    z.abs().to_f64()
}

/// The four identities at z, each as (lhs − rhs, scale): scale = Σ|terms| + Σ|ln(1 − w)| over
/// the transformed arguments w (the sensitivity of Li₂(w) to a relative rounding of w).
fn identities<R: Real>(z: &Complex<R>) -> Vec<(&'static str, f64, f64)> {
    let one = Complex::from_real(R::one());
    let half = R::from_f64(0.5);
    let l = |w: &Complex<R>| cmod(&(one.clone() - w.clone()).ln());
    let a = li2(z);
    let mut out = Vec::new();
    // reflection: Li₂(z) + Li₂(1−z) = π²/6 − ln z ln(1−z)
    let w = one.clone() - z.clone();
    let b = li2(&w);
    let p = z.ln() * w.ln();
    let d = a.clone() + b.clone() + p.clone() - Complex::from_real(zeta2());
    out.push((
        "reflection",
        cmod(&d),
        cmod(&a) + cmod(&b) + cmod(&p) + 1.7 + l(&w),
    ));
    // inversion: Li₂(z) + Li₂(1/z) = −π²/6 − ½ln²(−z)
    let w = one.clone() / z.clone();
    let b = li2(&w);
    let m = (-z.clone()).ln();
    let q = (m.clone() * m).scale(&half);
    let d = a.clone() + b.clone() + q.clone() + Complex::from_real(zeta2());
    out.push((
        "inversion",
        cmod(&d),
        cmod(&a) + cmod(&b) + cmod(&q) + 1.7 + l(&w),
    ));
    // Landen: Li₂(z) + Li₂(z/(z−1)) = −½ln²(1−z)
    let w = z.clone() / (z.clone() - one.clone());
    let b = li2(&w);
    let m = (one.clone() - z.clone()).ln();
    let q = (m.clone() * m).scale(&half);
    let d = a.clone() + b.clone() + q.clone();
    out.push(("Landen", cmod(&d), cmod(&a) + cmod(&b) + cmod(&q) + l(&w)));
    // duplication: Li₂(z) + Li₂(−z) = ½Li₂(z²)
    let b = li2(&-z.clone());
    let w = z.clone() * z.clone();
    let c = li2(&w).scale(&half);
    let d = a.clone() + b.clone() - c.clone();
    out.push((
        "duplication",
        cmod(&d),
        cmod(&a) + cmod(&b) + cmod(&c) + l(&w) + l(&-z.clone()),
    ));
    out
}

fn check_identities<R: Real>(z: &Complex<R>, eps: f64, k: f64) -> Result<(), TestCaseError> {
    for (name, d, scale) in identities(z) {
        prop_assert!(
            d <= k * eps * scale,
            "{name} at {z:?}: |lhs − rhs| = {d:e}, scale {scale:e}"
        );
    }
    Ok(())
}

/// z off the real axis (|Im z| ≥ 1e−3, where the identities' branches agree) and away from 0.
fn arg_strategy() -> impl Strategy<Value = (f64, f64)> {
    prop_oneof![
        (-4.0f64..4.0, prop_oneof![-4.0f64..-1e-3, 1e-3f64..4.0]),
        (-3.0f64..3.0, -PI..PI).prop_map(|(lr, a)| {
            let r = 10f64.powf(lr);
            let a = if a.abs() < 1e-3 { 1e-3 } else { a };
            let a = if (PI - a.abs()) < 1e-3 {
                a.signum() * (PI - 1e-3)
            } else {
                a
            };
            (r * a.cos(), r * a.sin())
        }),
    ]
    .prop_filter("off the axis", |(x, y)| y.abs() >= 1e-6 * x.abs().max(1.0))
}

proptest! {
    #[test]
    fn identities_f64((x, y) in arg_strategy()) {
        check_identities(&c64(x, y), f64::EPSILON, 16.0)?;
    }

    #[test]
    fn identities_256_bits((x, y) in arg_strategy()) {
        let _g = Precision::set(256);
        check_identities(&lift(&c64(x, y), 256), 2f64.powi(-255), 16.0)?;
    }

    #[test]
    fn cl2_is_im_li2_on_the_circle(th in -7.0f64..7.0) {
        let _g = Precision::set(256);
        let t = Float::with_val(256, th);
        let z = Complex::new(t.clone().cos(), t.clone().sin());
        let a = li2(&z).im;
        let b = cl2(&t);
        // near θ = 0 mod 2π, Li₂ has a log-singular derivative: allow for the rounding of e^{iθ}
        let scale = 1.0 + ((th / 2.0).sin().abs().ln()).abs();
        prop_assert!((a - b).abs().to_f64() <= 16.0 * 2f64.powi(-255) * scale);
        // and the f64 Cl₂ within 4 ulp of the 256-bit one
        prop_assert!(ulp_real(cl2(&th), &cl2(&t)) <= 4.0);
    }
}

/// `small::im_small` (the power series H_{0,0,2} uses in f64 for |w| ≤ 1/8) against the
/// mpmath rows of reference/li2.csv with |z| ≤ 1/8 and against 256-bit MPFR (the Bernoulli
/// series, another route) on 20 000 random points of the disk (|w| log-uniform from 1e-300,
/// all arguments): normwise |error of Im| / ulp(|Li₂(w)|), as for the general route.
#[test]
fn small_disk_power_series_imaginary_part() {
    use radcol::special::li2::small::{SMALL_MAX, im_small};
    let mut csv_worst = 0.0f64;
    let mut csv_rows_seen = 0;
    for r in csv_rows() {
        if r.kind != "li2" || r.x.hypot(r.y) > SMALL_MAX {
            continue;
        }
        csv_rows_seen += 1;
        let want = Complex::new(parse(&r.re, 200), parse(&r.im, 200));
        let got = Complex::new(want.re.to_f64(), im_small(&r.x, &r.y));
        csv_worst = csv_worst.max(ulp_norm(&got, &want));
    }
    let mut rng = radcol::verify::rng::SplitMix64::new(0x5a11);
    let mut worst = (0.0f64, 0.0, 0.0);
    for _ in 0..20_000 {
        let r = rng.log_range(1e-300, SMALL_MAX);
        let t = rng.range(-PI, PI);
        let z = c64(r * t.cos(), r * t.sin());
        if z.re.hypot(z.im) > SMALL_MAX {
            continue;
        }
        let want = li2_mp(&z, 256);
        // the real part is not computed here: take the reference's, so that the normwise
        // measure sees the imaginary part's error only
        let got = Complex::new(want.re.to_f64(), im_small(&z.re, &z.im));
        let e = ulp_norm(&got, &want);
        if e > worst.0 {
            worst = (e, z.re, z.im);
        }
    }
    eprintln!(
        "im_small: {csv_rows_seen} mpmath rows, worst {csv_worst:.2} ulp; 20 000 random, worst {:.2} ulp at {:e} {:+e}i",
        worst.0, worst.1, worst.2
    );
    assert!(csv_worst <= 4.0 && worst.0 <= 4.0);
}

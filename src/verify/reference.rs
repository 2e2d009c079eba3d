//! The reference table `reference/h4.tsv`: high-precision values of H_{m,n,4} (m, n ≤ 1) on a
//! fixed, documented set of adversarial cases, each produced by the 512-bit closed form AND
//! confirmed by the 512-bit quadrature of [`crate::verify::hquad::h_semi_analytic`]; the
//! number of digits on which the two agree is stored in the row.
//!
//! Regenerate with `radcol reference --out reference/h4.tsv` (takes about a minute).

use crate::kernels::{self, Form, Query};
use crate::precision::{Precision, Real, rel_err, ulp_err};
use crate::verify::hquad::h_semi_analytic;
use rug::Float;
use serde::Serialize;

/// One reference case: inputs as f64 (exactly representable), and why it is in the table.
#[derive(Clone, Debug)]
pub struct RefCase {
    pub id: &'static str,
    pub why: &'static str,
    pub a: f64,
    pub b: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

macro_rules! case {
    ($id:expr, $why:expr, $a:expr, $b:expr, $x:expr, $y:expr, $z:expr) => {
        RefCase {
            id: $id,
            why: $why,
            a: $a,
            b: $b,
            x: $x,
            y: $y,
            z: $z,
        }
    };
}

/// The documented case list (inputs chosen by hand; see `why`).
pub fn cases() -> Vec<RefCase> {
    vec![
        case!(
            "generic",
            "interior point, moderate height",
            2.0,
            1.0,
            1.5,
            0.3,
            0.5
        ),
        case!(
            "in-z1e-6",
            "interior, z = 1e-6: H00 ~ pi/z^2",
            2.0,
            1.0,
            0.5,
            0.2,
            1e-6
        ),
        case!(
            "in-z1e-12",
            "interior, z = 1e-12",
            2.0,
            1.0,
            1.0,
            0.25,
            1e-12
        ),
        case!(
            "out-z1e-12",
            "outside, z = 1e-12: textbook form cancels O(1/z^2) terms",
            2.0,
            1.0,
            3.0,
            -1.0,
            1e-12
        ),
        case!(
            "out-left-z1e-12",
            "outside left of V0, z = 1e-12",
            2.0,
            1.0,
            -0.5,
            0.2,
            1e-12
        ),
        case!(
            "out-z0",
            "outside, z = 0 (finite integral)",
            2.0,
            1.0,
            -1.0,
            0.3,
            0.0
        ),
        case!(
            "out-near-hyp-z0",
            "just outside the hypotenuse, z = 0",
            2.0,
            1.0,
            1.0,
            0.5000001,
            0.0
        ),
        case!(
            "edge-bottom-z1e-6",
            "on the bottom edge, z = 1e-6",
            2.0,
            1.0,
            1.0,
            0.0,
            1e-6
        ),
        case!(
            "edge-bottom-z1e-12",
            "on the bottom edge, z = 1e-12",
            2.0,
            1.0,
            1.0,
            0.0,
            1e-12
        ),
        case!(
            "edge-vert-z1e-12",
            "on the vertical edge, z = 1e-12",
            2.0,
            1.0,
            2.0,
            0.5,
            1e-12
        ),
        case!(
            "edge-hyp-z1e-12",
            "on the hypotenuse (exactly: y = x/2), z = 1e-12",
            2.0,
            1.0,
            1.0,
            0.5,
            1e-12
        ),
        case!(
            "v0-z1e-8",
            "at vertex (0,0), z = 1e-8",
            2.0,
            1.0,
            0.0,
            0.0,
            1e-8
        ),
        case!(
            "v1-z1e-8",
            "at vertex (a,0), z = 1e-8",
            2.0,
            1.0,
            2.0,
            0.0,
            1e-8
        ),
        case!(
            "v2-z1e-8",
            "at vertex (a,b), z = 1e-8",
            2.0,
            1.0,
            2.0,
            1.0,
            1e-8
        ),
        case!("v2-z1", "at vertex (a,b), z = 1", 2.0, 1.0, 2.0, 1.0, 1.0),
        case!(
            "ext-bottom-z1e-12",
            "bottom edge extended beyond (a,0), z = 1e-12",
            2.0,
            1.0,
            3.0,
            0.0,
            1e-12
        ),
        case!(
            "ext-bottom-z0",
            "bottom edge extended beyond (a,0), z = 0",
            2.0,
            1.0,
            5.0,
            0.0,
            0.0
        ),
        case!(
            "ext-hyp-z0",
            "hypotenuse extended beyond (0,0), z = 0",
            2.0,
            1.0,
            -1.0,
            -0.5,
            0.0
        ),
        case!(
            "ext-vert-z1e-12",
            "vertical edge extended beyond (a,b), z = 1e-12",
            2.0,
            1.0,
            2.0,
            2.0,
            1e-12
        ),
        case!(
            "thin-in",
            "thin triangle b/a = 1e-6, interior, z = 1e-9",
            1.0,
            1e-6,
            0.5,
            2.5e-7,
            1e-9
        ),
        case!(
            "thin-above",
            "thin triangle b/a = 1e-6, z = 1e-3 above it",
            1.0,
            1e-6,
            0.5,
            2.5e-7,
            1e-3
        ),
        case!(
            "thin-side",
            "thin triangle b/a = 1e-6, point 0.1 to the side",
            1.0,
            1e-6,
            0.5,
            0.1,
            0.01
        ),
        case!(
            "thin-far",
            "thin triangle b/a = 1e-6, point far away",
            1.0,
            1e-6,
            30.0,
            40.0,
            5.0
        ),
        case!(
            "thin-end",
            "thin triangle b/a = 1e-6, beyond its tip on its axis",
            1.0,
            1e-6,
            -0.01,
            0.0,
            1e-4
        ),
        case!(
            "tall-in",
            "tall triangle a/b = 1e-3, interior, z = 1e-6",
            1e-3,
            1.0,
            0.9e-3,
            0.5e-3,
            1e-6
        ),
        case!(
            "tall-side",
            "tall triangle a/b = 1e-3, point to the side",
            1e-3,
            1.0,
            0.05,
            0.5,
            0.01
        ),
        case!(
            "offset-1e4",
            "point 1e4 sizes away diagonally",
            1.0,
            1.0,
            1e4,
            1e4,
            1.0
        ),
        case!(
            "offset-1e4-x",
            "point 1e4 sizes away along -x, low",
            1.0,
            1.0,
            -1e4,
            0.3,
            0.1
        ),
        case!(
            "high-z1e2",
            "z = 100 sizes above the interior",
            1.0,
            1.0,
            0.5,
            0.25,
            100.0
        ),
        case!(
            "high-z1e4",
            "z = 1e4 sizes above the interior",
            1.0,
            1.0,
            0.5,
            0.25,
            1e4
        ),
        case!(
            "moderate-z",
            "z = 2 sizes above a flat triangle",
            3.0,
            0.5,
            2.0,
            0.2,
            6.0
        ),
        case!(
            "wedge-v0",
            "thin wedge b/a = 0.05 seen from its vertex (0,0), z = 1e-8",
            1.0,
            0.05,
            0.0,
            0.0,
            1e-8
        ),
    ]
}

pub const KERNELS: [(u32, u32); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

/// Every (m, n, p) beyond the four closed forms of the table: p = 2 with m+n ≤ 2 (via Li₂),
/// p = 4 with m+n ≤ 4 (by Lemma 4.2).
pub fn higher_kernels() -> Vec<(u32, u32, u32)> {
    let mut k = Vec::new();
    for s in 0..=2u32 {
        for m in 0..=s {
            k.push((m, s - m, 2));
        }
    }
    for s in 2..=4u32 {
        for m in 0..=s {
            if m > 1 || s - m > 1 {
                k.push((m, s - m, 4));
            }
        }
    }
    k
}

/// One row of the table.
#[derive(Clone, Debug)]
pub struct RefRow {
    pub id: String,
    pub m: u32,
    pub n: u32,
    pub a: f64,
    pub b: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    /// The value, as a decimal string with ≥ 40 significant digits.
    pub value: String,
    /// Decimal digits on which the closed form and the quadrature agreed at generation.
    pub agree_digits: f64,
}

impl RefRow {
    pub fn query(&self) -> Query<f64> {
        Query::new(self.a, self.b, self.x, self.y, self.z)
    }
    pub fn query_mp(&self) -> Query<Float> {
        let f = |v: f64| <Float as Real>::from_f64(v);
        Query::new(f(self.a), f(self.b), f(self.x), f(self.y), f(self.z))
    }
    pub fn value_mp(&self) -> Float {
        <Float as Real>::parse_decimal(&self.value).expect("reference value parses")
    }
}

/// Digits of agreement −log₁₀|p − q|/|q| (capped at the precision's digits).
pub fn agree_digits(p: &Float, q: &Float) -> f64 {
    let rel = crate::precision::rel_err(p, q);
    if rel == 0.0 {
        (p.prec() as f64 * std::f64::consts::LOG10_2).floor()
    } else {
        -rel.log10()
    }
}

/// Compute the table at `bits` of precision; `progress` is called after each case.
pub fn generate(bits: u32, mut progress: impl FnMut(usize, usize)) -> Vec<RefRow> {
    let _g = Precision::set(bits);
    let tol = <Float as Real>::from_f64(2.0).ldexp(-(bits as i32) + 40);
    let list = cases();
    let mut rows = Vec::new();
    for (i, c) in list.iter().enumerate() {
        let f = |v: f64| <Float as Real>::from_f64(v);
        let q = Query::new(f(c.a), f(c.b), f(c.x), f(c.y), f(c.z));
        let closed = kernels::moments(&q, Form::Stable).expect("reference cases are valid inputs");
        for (m, n) in KERNELS {
            let v = closed.get(m, n).expect("kernel").clone();
            let quad = h_semi_analytic(m, n, &q, &tol).expect("valid input");
            rows.push(RefRow {
                id: c.id.to_string(),
                m,
                n,
                a: c.a,
                b: c.b,
                x: c.x,
                y: c.y,
                z: c.z,
                value: v.to_string_radix(10, Some(45)),
                agree_digits: agree_digits(&quad.value, &v).floor(),
            });
        }
        progress(i + 1, list.len());
    }
    rows
}

pub const HEADER: &str = "\
# radcol reference values of H_{m,n,4}(x,y,z) = ∫∫_Δ ξ^m η^n / ((x−ξ)²+(y−η)²+z²)² over the
# triangle (0,0), (a,0), (a,b)  (Seol & Atkinson, eq. 49).
# Provenance: each value is radcol's closed form (src/kernels/stable.rs) evaluated in 512-bit MPFR
# arithmetic, printed to 45 significant digits, and confirmed by an independent route: the
# 512-bit adaptive quadrature of src/quadrature/check.rs (inner η integral analytic as in the
# paper's eqs. 51–54, outer ξ integral by adaptive Gauss–Legendre with breakpoints at the
# near-singular points). Column agree_digits is the number of decimal digits on which the two
# agreed when the file was made (the quadrature's tolerance was 2^-472).
# Inputs a, b, x, y, z are f64 values written in shortest round-trip form (exact).
# Regenerate: cargo run --release -- reference --out reference/h4.tsv
# The case list and the reason for each case: src/verify/reference.rs, cases().
# columns: id m n a b x y z value agree_digits";

/// The table as text (header + one tab-separated row per value).
pub fn to_tsv(rows: &[RefRow]) -> String {
    let mut s = String::from(HEADER);
    s.push('\n');
    for r in rows {
        s.push_str(&format!(
            "{}\t{}\t{}\t{:e}\t{:e}\t{:e}\t{:e}\t{:e}\t{}\t{}\n",
            r.id, r.m, r.n, r.a, r.b, r.x, r.y, r.z, r.value, r.agree_digits
        ));
    }
    s
}

/// Parse the table (comment lines start with '#').
pub fn parse_tsv(text: &str) -> Result<Vec<RefRow>, String> {
    let mut rows = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() != 10 {
            return Err(format!(
                "line {}: expected 10 tab-separated fields, got {}",
                ln + 1,
                f.len()
            ));
        }
        let num = |i: usize| {
            f[i].parse::<f64>()
                .map_err(|e| format!("line {}: field {}: {e}", ln + 1, i + 1))
        };
        let int = |i: usize| {
            f[i].parse::<u32>()
                .map_err(|e| format!("line {}: field {}: {e}", ln + 1, i + 1))
        };
        rows.push(RefRow {
            id: f[0].to_string(),
            m: int(1)?,
            n: int(2)?,
            a: num(3)?,
            b: num(4)?,
            x: num(5)?,
            y: num(6)?,
            z: num(7)?,
            value: f[8].to_string(),
            agree_digits: num(9)?,
        });
    }
    Ok(rows)
}

/// The table shipped in the repository.
pub fn shipped() -> Vec<RefRow> {
    parse_tsv(include_str!("../../reference/h4.tsv")).expect("reference/h4.tsv parses")
}

/// f64 errors of one reference row.
#[derive(Serialize, Debug, Clone)]
pub struct RowCheck {
    pub id: String,
    pub kernel: String,
    pub stable_rel_err: f64,
    pub stable_ulps: f64,
    pub paper_rel_err: Option<f64>,
    /// Digits on which radcol's 256-bit closed form matches the 512-bit table value.
    pub mp256_digits: f64,
}

pub fn check_reference(rows: &[RefRow]) -> Vec<RowCheck> {
    let _g = Precision::set(256);
    rows.iter()
        .map(|r| {
            let want = r.value_mp();
            let st = kernels::h(r.m, r.n, 4, &r.query(), Form::Stable).expect("valid");
            let pp = kernels::h(r.m, r.n, 4, &r.query(), Form::Paper).ok();
            let mp = kernels::h(r.m, r.n, 4, &r.query_mp(), Form::Stable).expect("valid");
            RowCheck {
                id: r.id.clone(),
                kernel: super::sweep::kernel_name(r.m, r.n),
                stable_rel_err: rel_err(&<Float as Real>::from_f64(st), &want),
                stable_ulps: ulp_err(st, &want),
                paper_rel_err: pp.map(|p| rel_err(&<Float as Real>::from_f64(p), &want)),
                mp256_digits: agree_digits(&mp, &want),
            }
        })
        .collect()
}

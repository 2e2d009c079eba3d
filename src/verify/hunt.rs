//! The worst-case hunter behind `radcol hunt`: a search of the whole input space of a kernel
//! for the inputs that maximise the error of its f64 route against a multiple-precision value
//! (128 bits, verified at a second precision: [`reference()`]; the closed form for H,
//! Lambert's point-to-polygon formula for the collocation integral),
//! because every grid (the sweep's included) has blind spots between its points.
//!
//! Parameters are searched on log scales, relative to the features where the formulas are
//! weak: for H_{m,n,p} on the standard triangle (0,0), (a,0), (a,b): log₁₀ a ∈ [−3, 14],
//! log₁₀ b/a ∈ [−12, 1], the point placed at log₁₀(distance/size) ∈ [−14, 1] from a vertex,
//! an edge's midpoint or the centroid in a direction θ, height log₁₀(z/size) ∈ [−15, 1] (or
//! z = 0); for the collocation integral (84): the triangle (0,0,0), (1,0,0), (s, w, 0) with
//! log₁₀ w ∈ [−8, 0], the point's foot at a distance from a vertex or an edge's midpoint,
//! height, and the normal −e_z tilted by log₁₀ angle ∈ [−8, 0.2] in an azimuth; then the
//! whole (triangle, point, normal) placed in f64 as it is (a third of the starts), rotated
//! about e_z (a third: Δ in the plane z = 0 with no edge on an axis), or rotated about any
//! axis (a third: a general plane), each rotated placement also scaled by 10^[−6, 6] and
//! shifted by up to 100 diameters. The placed, rounded coordinates are the inputs, and the
//! reference and the sensitivity are those of these binary inputs (n_q the normal of the
//! placed vertices' own plane). Search:
//! random starts (a fifth of the budget), then a local search from the worst starts (steps on
//! one coordinate at a time, widened on success and halved on failure), keeping the overall
//! worst. Everything is deterministic given the seed.
//!
//! The search maximises the error against the bound, not the bare error: where the integral is
//! ill-conditioned in its inputs, a relative error within 4× its input sensitivity (the sum
//! over the inputs of the relative change of the reference under one ulp of that input, at
//! the reference's precision; [`sensitivity`]) is the binary inputs' own uncertainty, not a defect. The score of a
//! point is rel / max(1e-14, 4·sensitivity) (the sensitivity is measured only where rel >
//! 1e-14, and counts as 0 below), so a score above 1 is a find above the bound
//! ([`SCORE_FLOOR`]). For the collocation integral each find also names the f64 route that
//! produced it ([`crate::collocation::Route`]).
//!
//! Each find carries an independent check of its reference: the closed form (84) through the
//! H kernels at 512 bits for the collocation integral, the semi-analytic adaptive quadrature of
//! `verify::hquad` (p = 4 and p = 2) at 128 bits, tolerance 1e-24, for H.

use super::grid::{CollocCase, HCase, Meta};
use super::methods::{self, Case, Kernel, Method, Val};
use super::rng::SplitMix64;
use crate::geometry::{V3, lift, unit};
use crate::precision::{Precision, Real};
use rug::Float;
use serde_json::{Value, json};

/// One evaluated point of the search.
#[derive(Clone, Debug)]
pub struct Find {
    pub kernel: String,
    pub params: Vec<f64>,
    pub inputs: Value,
    pub f64_value: f64,
    pub reference: String,
    /// |f64 − reference| / |reference|.
    pub rel: f64,
    /// The input sensitivity of the reference ([`sensitivity`]); 0 when rel ≤ [`SCORE_FLOOR`]
    /// (not measured).
    pub sensitivity: f64,
    /// rel / max([`SCORE_FLOOR`], 4·sensitivity): above 1, a find above the bound.
    pub score: f64,
    /// The collocation integral's f64 route ("" for the H kernels).
    pub route: &'static str,
}

/// The bound the score is measured against where the inputs are well-conditioned.
pub const SCORE_FLOOR: f64 = 1e-14;

/// Σ over the f64 inputs of |ref(x + ulp) − ref(x)| / |ref(x)| (one input moved up by one ulp
/// at a time; 0 moves to the least subnormal), the reference that of [`reference()`]: for H,
/// the five inputs a, b, x, y, z; for the collocation integral the fifteen coordinates of p,
/// n_p and the vertices (n_q the normal of the moved vertices' plane). None where a moved reference has no value.
pub fn sensitivity(k: Kernel, c: &Case) -> Option<f64> {
    let base = match reference(k, c)? {
        Val::M(w) => w,
        _ => return None,
    };
    if base.is_zero() {
        return Some(0.0);
    }
    let up = |x: f64| {
        if x == 0.0 {
            f64::from_bits(1)
        } else {
            x + x.abs() * f64::EPSILON / 2.0
        }
    };
    let moved: Vec<Case> = match c {
        Case::H(h) => (0..5)
            .map(|i| {
                let mut m = h.clone();
                match i {
                    0 => m.a = up(m.a),
                    1 => m.b = up(m.b),
                    2 => m.x = up(m.x),
                    3 => m.y = up(m.y),
                    _ => m.z = up(m.z),
                }
                Case::H(m)
            })
            .collect(),
        Case::Colloc(cc) => (0..15)
            .map(|i| {
                let mut m = cc.clone();
                match i {
                    0..=2 => m.p[i] = up(m.p[i]),
                    3..=5 => m.np[i - 3] = up(m.np[i - 3]),
                    _ => {
                        let (v, j) = ((i - 6) / 3, (i - 6) % 3);
                        m.tri[v][j] = up(m.tri[v][j]);
                    }
                }
                Case::Colloc(m)
            })
            .collect(),
        Case::Li2(_) => return None,
    };
    let _p = Precision::set(HUNT_BITS + 64);
    let mut sum = 0.0;
    for m in &moved {
        let Val::M(v) = reference(k, m)? else {
            return None;
        };
        sum += ((v - &base).abs() / base.clone().abs()).to_f64();
    }
    Some(sum)
}

/// The result of a hunt on one kernel.
#[derive(Clone, Debug)]
pub struct Hunt {
    pub kernel: String,
    pub evaluations: usize,
    pub worst: Option<Find>,
    /// The worst point of each route among all evaluated (by score; one entry for H, whose
    /// route is ""), in the order of the route names.
    pub by_route: Vec<Find>,
}

/// Keep `f` in `by_route` if it is its route's worst so far.
fn note_route(by_route: &mut Vec<Find>, f: &Find) {
    match by_route.iter_mut().find(|w| w.route == f.route) {
        Some(w) if f.score > w.score => *w = f.clone(),
        Some(_) => {}
        None => by_route.push(f.clone()),
    }
}

const H_LO: [f64; 6] = [-3.0, -12.0, 0.0, -14.0, 0.0, -16.0];
const H_HI: [f64; 6] = [14.0, 1.0, 7.0, 1.0, 1.0, 1.0];
const C_LO: [f64; 16] = [
    0.0, -8.0, 0.0, -12.0, 0.0, -14.0, -8.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, -6.0, -4.0, 0.0,
];
const C_HI: [f64; 16] = [
    1.0, 0.0, 6.0, 0.0, 1.0, 1.0, 0.2, 1.0, 3.0, 1.0, 1.0, 1.0, 1.0, 6.0, 2.0, 1.0,
];

fn bounds(k: Kernel) -> (&'static [f64], &'static [f64]) {
    match k {
        Kernel::Colloc => (&C_LO, &C_HI),
        _ => (&H_LO, &H_HI),
    }
}

/// The case of H parameters: [log a, log b/a, feature, log d/size, θ/2π, log z/size (< −15: 0)].
fn h_case(x: &[f64]) -> HCase {
    let a = 10f64.powf(x[0]);
    let b = a * 10f64.powf(x[1]);
    let size = a.max(b);
    let feats = [
        (0.0, 0.0),
        (a, 0.0),
        (a, b),
        (0.5 * a, 0.0),
        (a, 0.5 * b),
        (0.5 * a, 0.5 * b),
        (2.0 * a / 3.0, b / 3.0),
    ];
    let (fx, fy) = feats[(x[2].floor() as usize).min(6)];
    let d = size * 10f64.powf(x[3]);
    let th = std::f64::consts::TAU * x[4];
    let z = if x[5] < -15.0 {
        0.0
    } else {
        size * 10f64.powf(x[5])
    };
    HCase {
        a,
        b,
        x: fx + d * th.cos(),
        y: fy + d * th.sin(),
        z,
        meta: meta("hunt"),
    }
}

fn meta(family: &'static str) -> Meta {
    Meta {
        family,
        position: String::new(),
        z_over_size: 0.0,
        aspect: 0.0,
    }
}

/// The case of collocation parameters: [s, log w, feature, log d, θ/2π, log z, log tilt,
/// azimuth/2π] in the local frame (triangle (0,0,0), (1,0,0), (s, w, 0), normal +e_z), then
/// the placement [mode, φ/2π, cos ϑ, ψ/2π, ω/2π, log scale, log shift, χ/2π] of
/// [`place`].
fn colloc_case(x: &[f64]) -> CollocCase {
    let w = 10f64.powf(x[1]);
    let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [x[0], w, 0.0]];
    let feats = [
        (0.0, 0.0),
        (1.0, 0.0),
        (x[0], w),
        (0.5, 0.0),
        (0.5 * (1.0 + x[0]), 0.5 * w),
        (0.5 * x[0], 0.5 * w),
    ];
    let (fx, fy) = feats[(x[2].floor() as usize).min(5)];
    let d = 10f64.powf(x[3]);
    let th = std::f64::consts::TAU * x[4];
    let tilt = 10f64.powf(x[6]);
    let az = std::f64::consts::TAU * x[7];
    let p = [fx + d * th.cos(), fy + d * th.sin(), 10f64.powf(x[5])];
    let np = [tilt.sin() * az.cos(), tilt.sin() * az.sin(), -tilt.cos()];
    let pl = place(&x[8..16]);
    let tri = t.map(|v| pl.point(&v));
    CollocCase {
        p: pl.point(&p),
        np: pl.dir(&np),
        nq: pl.dir(&[0.0, 0.0, 1.0]),
        tri,
        meta: meta("hunt"),
    }
}

/// A rigid motion with a scale, applied in f64 to the local frame's triangle, point and
/// normal (the rounded results are the case's binary inputs: the reference and the
/// sensitivity are those of the placed inputs).
struct Placement {
    rot: [[f64; 3]; 3],
    scale: f64,
    shift: [f64; 3],
}

impl Placement {
    fn dir(&self, v: &[f64; 3]) -> [f64; 3] {
        let r = &self.rot;
        [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
    }
    fn point(&self, v: &[f64; 3]) -> [f64; 3] {
        let d = self.dir(v);
        [0, 1, 2].map(|i| self.scale * d[i] + self.shift[i])
    }
}

/// The placement of parameters [mode, φ/2π, cos ϑ, ψ/2π, ω/2π, log₁₀ scale, log₁₀ shift,
/// χ/2π]: mode 0 leaves the local frame as it is (the base on the x-axis, the plane z = 0),
/// mode 1 rotates it by φ about e_z (Δ stays in z = 0, its edges off the axes), mode 2 by ω
/// about the axis (sin ϑ cos ψ, sin ϑ sin ψ, cos ϑ) (a general plane); modes 1 and 2 also
/// scale by 10^scale and shift by 10^shift·scale along (cos χ, sin χ, 0) (mode 1, Δ stays in
/// z = 0) or (cos χ, sin χ, 0.7) (mode 2); no shift below 10⁻³.
fn place(x: &[f64]) -> Placement {
    let mode = x[0].floor() as usize;
    if mode == 0 {
        return Placement {
            rot: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            scale: 1.0,
            shift: [0.0; 3],
        };
    }
    let tau = std::f64::consts::TAU;
    let (axis, ang) = if mode == 1 {
        ([0.0, 0.0, 1.0], tau * x[1])
    } else {
        let c = x[2].clamp(-1.0, 1.0);
        let s = (1.0 - c * c).sqrt();
        let psi = tau * x[3];
        ([s * psi.cos(), s * psi.sin(), c], tau * x[4])
    };
    // Rodrigues' rotation matrix
    let (s, c) = ang.sin_cos();
    let k = axis;
    let mut rot = [[0.0; 3]; 3];
    for (i, row) in rot.iter_mut().enumerate() {
        for (j, r) in row.iter_mut().enumerate() {
            let cross = match (i, j) {
                (0, 1) => -k[2],
                (0, 2) => k[1],
                (1, 0) => k[2],
                (1, 2) => -k[0],
                (2, 0) => -k[1],
                (2, 1) => k[0],
                _ => 0.0,
            };
            let id = if i == j { 1.0 } else { 0.0 };
            *r = c * id + s * cross + (1.0 - c) * k[i] * k[j];
        }
    }
    let scale = 10f64.powf(x[5]);
    let chi = tau * x[7];
    let shift = if x[6] < -3.0 {
        [0.0; 3]
    } else {
        let m = scale * 10f64.powf(x[6]);
        let up = if mode == 2 { 0.7 } else { 0.0 };
        [m * chi.cos(), m * chi.sin(), m * up]
    };
    Placement { rot, scale, shift }
}

fn case_of(k: Kernel, x: &[f64]) -> Case {
    match k {
        Kernel::Colloc => Case::Colloc(colloc_case(x)),
        _ => Case::H(h_case(x)),
    }
}

/// The precision of the hunt's references (bits): each is verified at a second, wider
/// precision (see [`reference()`]), so that it is correct to far below the 1e-16 the f64 routes
/// are measured at, at a fraction of the cost of 384 bits.
pub const HUNT_BITS: u32 = 128;

/// The reference at `bits` (no verification of its own beyond the H entry points'): for the
/// collocation integral Lambert's point-to-polygon formula ([`super::lambert`]: a few
/// arctangents per edge of the clipped polygon, sharing no code with the analytic routes but
/// the clip) on the placed vertices with the normal of their own plane at `bits` (a placed
/// triangle's f64 normal is perpendicular to it only to rounding; the f64 route under test
/// takes the vertices' own plane too, [`crate::collocation::Triangle::from_vertices`]); for
/// H, the closed form [`crate::kernels::h`].
pub fn reference_at(k: Kernel, c: &Case, bits: u32) -> Option<Float> {
    let _p = Precision::set(bits);
    match (k, c) {
        (Kernel::Colloc, Case::Colloc(cc)) => {
            let tri =
                crate::collocation::Triangle::<Float>::from_vertices(cc.tri.map(|v| lift(&v)))
                    .ok()?;
            let np = unit(&lift::<Float>(&cc.np))?;
            Some(super::lambert::lambert(&lift(&cc.p), &np, &tri.n, &tri.v))
        }
        (Kernel::H { m, n, p }, Case::H(h)) => {
            let f = |v: f64| <Float as Real>::from_f64(v);
            let q = crate::kernels::Query::new(f(h.a), f(h.b), f(h.x), f(h.y), f(h.z));
            crate::kernels::h(m, n, p, &q, crate::kernels::Form::Stable).ok()
        }
        _ => None,
    }
}

/// Most bits a collocation reference escalates to before it gives up (None).
pub const MAX_HUNT_BITS: u32 = 2048;

/// The first precision of a collocation reference.
pub const COLLOC_START_BITS: u32 = HUNT_BITS;

/// The relative agreement of two precisions at which a collocation reference is accepted:
/// 2⁻⁹⁰ ≈ 8·10⁻²⁸, far below the 1e-16 the f64 routes are measured at, and loose enough that
/// a point losing up to ~40 of 128 bits passes at the first two precisions (at 2⁻¹²⁰, half
/// of the hunt's random starts needed a third evaluation).
pub const COLLOC_AGREE_LOG2: i32 = -90;

/// The hunt's reference, verified the mpmath way (Ziv's strategy): for H,
/// [`crate::kernels::h`] at [`HUNT_BITS`], which evaluates at P and P + 32, P + 64, … bits
/// until two agree to 4 ulps of P (see `kernels::scale`); for the collocation integral,
/// Lambert's formula, which picks no guard bits of its own where the geometry cancels (its
/// edge terms near Δ's plane and far from Δ, the height of p over a plane 10⁸ diameters away,
/// the clip), the same here: at b = [`COLLOC_START_BITS`] and at b + 32, accepted when they agree to
/// 2^[`COLLOC_AGREE_LOG2`] relative, else again at b + 64, b + 128, … up to
/// [`MAX_HUNT_BITS`]; the wider value is returned. (The collocation reference was the closed
/// form through the H kernels until Lambert's formula, some hundred times cheaper, took its
/// place; the closed form became the independent check of the worst find. Before that, every
/// reference was the closed form at 384 bits,
/// verified for H at 416 — and inside that again by each table's own entry point: 0.01–0.1 s
/// each for the recursion kernels, most of it in building the Li₂/Cl₂ series tables anew
/// at each point's precision.)
pub fn reference(k: Kernel, c: &Case) -> Option<Val> {
    if k != Kernel::Colloc {
        return reference_at(k, c, HUNT_BITS).map(Val::M);
    }
    let tol = Float::with_val(HUNT_BITS, 2f64.powi(COLLOC_AGREE_LOG2));
    let mut bits = COLLOC_START_BITS;
    let mut lo = reference_at(k, c, bits)?;
    let mut extra = 32;
    loop {
        let hi = reference_at(k, c, bits + extra)?;
        let d = Float::with_val(bits + extra, &hi - &lo).abs();
        if d <= tol.clone() * hi.clone().abs() {
            return Some(Val::M(hi));
        }
        if bits + extra >= MAX_HUNT_BITS {
            return None;
        }
        bits += extra;
        lo = hi;
        extra *= 2;
    }
}

/// The f64 route's relative error at x (None where the integral has no value).
fn evaluate(k: Kernel, x: &[f64]) -> Option<Find> {
    let c = case_of(k, x);
    let want = reference(k, &c)?;
    let (got, route) = match &c {
        Case::Colloc(cc) => {
            let t = crate::collocation::Triangle::from_vertices(cc.tri).ok()?;
            let (v, r) = crate::collocation::integral_route(&cc.p, &cc.np, &t).ok()?;
            (Val::F(v), r.name())
        }
        _ => (methods::evaluate(k, Method::StableF64, &c)?, ""),
    };
    let (Val::F(g), Val::M(w)) = (&got, &want) else {
        return None;
    };
    if w.is_zero() || !g.is_finite() {
        return None;
    }
    let rel = {
        let _p = Precision::set(w.prec());
        ((Float::with_val(w.prec(), *g) - w).abs() / w.clone().abs()).to_f64()
    };
    let sens = if rel > SCORE_FLOOR {
        sensitivity(k, &c).unwrap_or(0.0)
    } else {
        0.0
    };
    Some(Find {
        kernel: k.name(),
        params: x.to_vec(),
        inputs: c.inputs(),
        f64_value: *g,
        reference: w.to_string_radix(10, Some(40)),
        rel,
        sensitivity: sens,
        score: rel / SCORE_FLOOR.max(4.0 * sens),
        route,
    })
}

/// The first `n` random starts a hunt on `k` from `seed` draws (its parameters and their
/// cases), for measuring the cost of the reference and of the f64 route on them.
pub fn random_starts(k: Kernel, n: usize, seed: u64) -> Vec<(Vec<f64>, Case)> {
    let (lo, hi) = bounds(k);
    let mut rng = SplitMix64::new(seed ^ 0x005e_ed0f_4a11);
    (0..n)
        .map(|_| {
            let x: Vec<f64> = (0..lo.len()).map(|i| rng.range(lo[i], hi[i])).collect();
            let c = case_of(k, &x);
            (x, c)
        })
        .collect()
}

/// Hunt on `k` with `budget` evaluations from `seed`.
pub fn hunt(k: Kernel, budget: usize, seed: u64) -> Hunt {
    let (lo, hi) = bounds(k);
    let dim = lo.len();
    let mut rng = SplitMix64::new(seed ^ 0x005e_ed0f_4a11);
    let mut evals = 0;
    let mut starts: Vec<Find> = Vec::new();
    let mut by_route: Vec<Find> = Vec::new();
    let n_random = (budget / 5).max(1);
    while evals < n_random {
        let x: Vec<f64> = (0..dim).map(|i| rng.range(lo[i], hi[i])).collect();
        evals += 1;
        if let Some(f) = evaluate(k, &x) {
            note_route(&mut by_route, &f);
            starts.push(f);
        }
    }
    starts.sort_by(|a, b| b.score.total_cmp(&a.score));
    let mut worst = starts.first().cloned();
    let n_local = starts.len().min(8);
    let per_start = (budget.saturating_sub(evals)) / n_local.max(1);
    for s in starts.into_iter().take(n_local) {
        let mut cur = s;
        let mut step: Vec<f64> = (0..dim).map(|i| (hi[i] - lo[i]) / 16.0).collect();
        for _ in 0..per_start {
            let i = (rng.next_u64() % dim as u64) as usize;
            let dir = if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
            let mut x = cur.params.clone();
            x[i] = (x[i] + dir * step[i] * (0.5 + rng.uniform())).clamp(lo[i], hi[i]);
            evals += 1;
            let f = evaluate(k, &x);
            if let Some(f) = &f {
                note_route(&mut by_route, f);
            }
            match f {
                Some(f) if f.score > cur.score => {
                    cur = f;
                    step[i] *= 1.5;
                }
                _ => step[i] = (step[i] * 0.7).max(1e-6),
            }
        }
        if worst.as_ref().is_none_or(|w| cur.score > w.score) {
            worst = Some(cur);
        }
    }
    by_route.sort_by(|a, b| a.route.cmp(b.route));
    Hunt {
        kernel: k.name(),
        evaluations: evals,
        worst,
        by_route,
    }
}

/// The collocation integral's closed form at the current precision (the multiple-precision
/// route of [`crate::collocation::integral`], through the H kernels): the independent check
/// of a collocation find, whose reference is Lambert's formula.
fn closed_form(c: &CollocCase) -> Option<Float> {
    let v: Vec<V3<Float>> = c.tri.iter().map(lift).collect();
    let t = crate::collocation::Triangle::<Float>::from_vertices([
        v[0].clone(),
        v[1].clone(),
        v[2].clone(),
    ])
    .ok()?;
    crate::collocation::integral(&lift(&c.p), &lift(&c.np), &t).ok()
}

/// The precision of the semi-analytic quadrature of H_{m,n,p} at `[a, b, x, y, z]`: 128 bits
/// plus what its integrand loses. The inner η-integral is expanded in v = η − y,
/// η^n = Σ_k C(n,k) y^{n−k} v^k, and each ∫ v^k/(w² + v²)^{p/2} dv over the range
/// [−y, bξ/a − y] (w² = (ξ − x)² + z²) is a difference of antiderivatives at its two ends:
/// beside a thin triangle each of the n + 1 factors of |y|/b costs its bits (H_{1,3,4} at
/// b = 7.3e-4, y = 6.0e5: 30 bits each, 120 of 128 — the quadrature agreed with the closed
/// form and with mpmath to 2 digits there; with these guard bits, to 30), and so does each
/// factor of w/b, the antiderivatives being ~v while the integral is ~v^{k+1}/w^k: over a
/// needle of b = 5.4e-12 at z = 8e-5 (w/b ≥ 1.5e7, up to a/b = 3e9 along it) H_{0,4,4} at
/// 154 bits agreed with the closed form to 15 digits only. Hence the ratio
/// (|y| + z + |x| + a)/b, w's bound over Δ against the η-range.
pub fn quadrature_bits(n: u32, [a, b, x, y, z]: [f64; 5]) -> u32 {
    let ratio = (2.0 + (y.abs() + z.abs() + x.abs() + a.abs()) / b)
        .log2()
        .ceil();
    let lost = if ratio.is_finite() {
        ((n + 1) as f64 * ratio).min(4096.0) as u32
    } else {
        4096
    };
    128 + lost + 16
}

/// The independent check of a find's reference: (how, digits agreeing with the reference).
pub fn independent_check(k: Kernel, f: &Find) -> (String, f64) {
    let c = case_of(k, &f.params);
    let _p = Precision::set(methods::REF_BITS);
    let want = Float::with_val(
        methods::REF_BITS,
        Float::parse(&f.reference).expect("digits"),
    );
    let digits = |other: &Float| -> f64 {
        let d = (other.clone() - &want).abs() / want.clone().abs();
        if d.is_zero() {
            40.0
        } else {
            -d.to_f64().log10()
        }
    };
    match (k, &c) {
        (Kernel::Colloc, Case::Colloc(cc)) => {
            let _q = Precision::set(512);
            match closed_form(cc) {
                Some(v) => (
                    "the closed form (84) at 512 bits".into(),
                    digits(&Float::with_val(methods::REF_BITS, &v)),
                ),
                None => ("the closed form (84) at 512 bits: no value".into(), 0.0),
            }
        }
        (Kernel::H { m, n, p }, Case::H(h)) => {
            let bits = quadrature_bits(n, [h.a, h.b, h.x, h.y, h.z]);
            let _q = Precision::set(bits);
            let f = |v: f64| <Float as Real>::from_f64(v);
            let q = crate::kernels::Query::new(f(h.a), f(h.b), f(h.x), f(h.y), f(h.z));
            let tol = f(1e-24);
            let e = if p == 4 {
                crate::verify::hquad::h_semi_analytic(m, n, &q, &tol).map(|e| e.value)
            } else {
                crate::verify::hquad::h2_semi_analytic(m, n, &q, &tol).map(|e| e.value)
            };
            match e {
                Ok(v) => (
                    format!("semi-analytic adaptive quadrature ({bits} bits, tol 1e-24)"),
                    digits(&Float::with_val(methods::REF_BITS, &v)),
                ),
                Err(e) => (format!("quadrature failed: {e}"), 0.0),
            }
        }
        _ => ("none".into(), 0.0),
    }
}

impl Find {
    pub fn to_json(&self) -> Value {
        json!({"kernel": self.kernel, "inputs": self.inputs, "f64": self.f64_value,
               "reference": self.reference, "rel": self.rel, "sensitivity": self.sensitivity,
               "score": self.score, "route": self.route})
    }
}

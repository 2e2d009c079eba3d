//! Checks of the analytic linear-weighted collocation integrals
//! (`collocation::linear::lambda_moments`: ∫_Δ G and ∫_Δ G λ_k), each against an independent
//! route:
//! - a polar-coordinate reference at 128 bits written here: about the foot p* of p, Δ is the
//!   signed sum of the triangles (p*, edge); on each ray the radial integral of
//!   G·φ·r = z(r a − zγ)(φ₀ + r c) r/(r² + z²)² is elementary, the clipping behind p's tangent
//!   plane is a radial limit (r a > zγ), and the angle is integrated by adaptive
//!   Gauss–Legendre along each edge with breakpoints where the integrand is not analytic. It
//!   shares no code with the H functions, the piece split or `clip_front`; the weight's
//!   gradient is solved here from the vertex values;
//! - `collocation::weighted` (the constant part analytic, the rest by adaptive Gauss in f64);
//! - the same generic code at 256 bits, for the f64 error;
//! - the identity Σ_k λ_k = 1 (Σ_k ∫Gλ_k = ∫G, and ∫G = `collocation::integral`).
//!
//! Measured (this commit, the star route about P* shared with `collocation::integral`):
//! 256-bit analytic vs the 128-bit reference ≤ 8e-37 of ∫G. f64 vs the reference: ≤ 2e-15
//! relative over 33 configurations (interior, edges at z down to 1e-8, within 1e-5 / 1e-7 of a
//! vertex, clipped, perpendicular walls, a needle; 1.4e-14 of ∫G beside the needle), except
//! p's foot 1e-6 outside an edge at z = 1e-8: 1.6e-13, inside the documented hard region
//! (star.rs) where `collocation::integral` has the same error. 150 random configurations: f64
//! vs 256 bits ≤ 1.5e-13 of ∫G; `weighted` is off by up to 1.8e-7 of ∫G on 16 of 450
//! weights, each time farther from 256 bits than the analytic value.

use radcol::collocation::linear::{lambda_moments, linear_moments};
use radcol::collocation::{CollocationError, Phi, Triangle, integral, weighted};
use radcol::geometry::{V3, add, cross, dot, lift, scale, sub, unit};
use radcol::precision::{Precision, Real};
use radcol::quadrature::adaptive;
use radcol::verify::rng::SplitMix64;
use rug::Float;

/// Radial antiderivatives F_k(r) of r^k/(r² + z²)², k = 1, 2, 3.
fn f1<R: Real>(r: &R, z2: &R) -> R {
    -(R::one() / (r.sqr() + z2)).ldexp(-1)
}
fn f2<R: Real>(r: &R, z: &R, z2: &R) -> R {
    (r.clone() / z).atan() / z.ldexp(1) - (r.clone() / (r.sqr() + z2)).ldexp(-1)
}
fn f3<R: Real>(r: &R, z2: &R) -> R {
    let d = r.sqr() + z2;
    (d.ln() + z2.clone() / &d).ldexp(-1)
}

/// ∫_Δ G(p,q) φ(q) dS_q by the polar route of the module docs; φ(q) = phi0 + g·(q − p*), g in
/// Δ's plane. `v` counter-clockwise about `n`, p in front (z > 0).
fn polar<R: Real>(p: &V3<R>, np: &V3<R>, v: &[V3<R>; 3], n: &V3<R>, g: &V3<R>, phi0: &R) -> R {
    let z = dot(&sub(p, &v[0]), n);
    assert!(z > R::zero());
    let z2 = z.sqr();
    let zg = z.clone() * dot(n, np);
    let foot = sub(p, &scale(n, &z));
    let tol = R::from_f64(1e-32);
    let mut total = R::zero();
    for e in 0..3 {
        let x0 = sub(&v[e], &foot);
        let ed = sub(&v[(e + 1) % 3], &v[e]);
        let ce = dot(&cross(&x0, &ed), n);
        if ce.is_zero() {
            continue;
        }
        let radial = |s: &R| {
            let x = add(&x0, &scale(&ed, s));
            let r2 = dot(&x, &x);
            let r = r2.sqrt();
            let a = dot(&x, np) / &r;
            let c = dot(&x, g) / &r;
            // front part of [0, r]: r' a > zγ
            let (lo, hi) = if a > R::zero() {
                ((zg.clone() / &a).max(R::zero()), r.clone())
            } else if a < R::zero() {
                (R::zero(), (zg.clone() / &a).min(r.clone()))
            } else if zg < R::zero() {
                (R::zero(), r.clone())
            } else {
                return R::zero();
            };
            if lo >= hi {
                return R::zero();
            }
            let d3 = f3(&hi, &z2) - f3(&lo, &z2);
            let d2 = f2(&hi, &z, &z2) - f2(&lo, &z, &z2);
            let d1 = f1(&hi, &z2) - f1(&lo, &z2);
            let val =
                a.clone() * &c * d3 + (a * phi0 - zg.clone() * &c) * d2 - zg.clone() * phi0 * d1;
            ce.clone() * z.clone() * val / r2
        };
        // breakpoints: foot of the perpendicular, a = 0, the tangent plane's crossing
        let mut pts = vec![R::zero(), R::one()];
        let een = dot(&ed, np);
        let mut cand = vec![-(dot(&x0, &ed) / dot(&ed, &ed))];
        if !een.is_zero() {
            cand.push(-(dot(&x0, np) / &een));
            cand.push((zg.clone() - dot(&x0, np)) / &een);
        }
        for s in cand {
            if s > R::zero() && s < R::one() {
                pts.push(s);
            }
        }
        let est = adaptive::integrate(radial, &pts, 30, &tol, 200_000);
        assert!(est.converged, "polar reference did not converge");
        total += est.value;
    }
    total
}

/// The reference [∫G, ∫Gλ₀, ∫Gλ₁, ∫Gλ₂] at 128 bits, rounded to f64.
fn reference(p: &V3<f64>, np: &V3<f64>, tri: &Triangle<f64>) -> [f64; 4] {
    let _g = Precision::set(128);
    reference_hp(p, np, tri).map(|v| v.to_f64())
}

/// The reference at the current (multiple) precision. λ_k's in-plane gradient is solved from
/// its vertex values in a frame (e₁, n × e₁) of Δ's plane.
fn reference_hp(p: &V3<f64>, np: &V3<f64>, tri: &Triangle<f64>) -> [Float; 4] {
    let np: V3<Float> = unit(&lift(np)).unwrap();
    let n: V3<Float> = unit(&lift(&tri.n)).unwrap();
    let mut v: [V3<Float>; 3] = [lift(&tri.v[0]), lift(&tri.v[1]), lift(&tri.v[2])];
    let mut order = [0usize, 1, 2];
    if dot(&cross(&sub(&v[1], &v[0]), &sub(&v[2], &v[0])), &n) < Float::zero() {
        v.swap(1, 2);
        order.swap(1, 2);
    }
    let p: V3<Float> = lift(p);
    let z = dot(&sub(&p, &v[0]), &n);
    let foot = sub(&p, &scale(&n, &z));
    let e1 = unit(&sub(&v[1], &v[0])).unwrap();
    let e2 = cross(&n, &e1);
    let loc = |q: &V3<Float>| (dot(&sub(q, &v[0]), &e1), dot(&sub(q, &v[0]), &e2));
    let (x1, y1) = loc(&v[1]);
    let (x2, y2) = loc(&v[2]);
    let det = x1.clone() * &y2 - x2.clone() * &y1;
    let zero = Float::zero();
    let mut out = [zero.clone(), zero.clone(), zero.clone(), zero.clone()];
    out[0] = polar(
        &p,
        &np,
        &v,
        &n,
        &[zero.clone(), zero.clone(), zero.clone()],
        &Float::one(),
    );
    for (pos, &k) in order.iter().enumerate() {
        // φ = λ_k: values f at the (reordered) vertices, φ = f₀ + gx·x + gy·y locally
        let f: Vec<Float> = (0..3)
            .map(|m| Float::from_f64(if m == pos { 1.0 } else { 0.0 }))
            .collect();
        let (d1, d2) = (f[1].clone() - &f[0], f[2].clone() - &f[0]);
        let gx = (d1.clone() * &y2 - d2.clone() * &y1) / &det;
        let gy = (x1.clone() * &d2 - x2.clone() * &d1) / &det;
        let g = add(&scale(&e1, &gx), &scale(&e2, &gy));
        let (fx, fy) = loc(&foot);
        let phi0 = f[0].clone() + gx * fx + gy * fy;
        out[1 + k] = polar(&p, &np, &v, &n, &g, &phi0);
    }
    out
}

/// Whether p's foot on Δ's plane lies outside the closed triangle (signs of the sub-areas,
/// computed here in f64 from the vertices).
fn foot_outside(p: &V3<f64>, tri: &Triangle<f64>) -> bool {
    (0..3).any(|i| {
        let (a, b) = (&tri.v[i], &tri.v[(i + 1) % 3]);
        dot(&cross(&sub(b, a), &sub(p, a)), &tri.n) < 0.0
    })
}

/// The accepted f64 error of a component `want` (∫G = `g`), a fixed bound: 1e-13 relative plus
/// 1e-13 of ∫G (a λ-weighted part can be much smaller than ∫G; grazing configurations with
/// ∫G ≪ its parts measure up to 8e-14 of ∫G, as `collocation::integral` there); with p's foot
/// outside Δ, plus
/// the documented hard region of the collocation integral (src/collocation/star.rs: between
/// the star and the altitude split the loss is at most ε·(|Δ|/z)^{2/3}, taken ×4).
fn allowed(want: f64, g: f64, p: &V3<f64>, tri: &Triangle<f64>) -> f64 {
    let mut tol = 1e-13 * want.abs() + 1e-13 * g.abs();
    if foot_outside(p, tri) {
        let diam = (0..3)
            .map(|i| radcol::geometry::norm(&sub(&tri.v[(i + 1) % 3], &tri.v[i])))
            .fold(0.0, f64::max);
        let z = dot(&sub(p, &tri.v[0]), &tri.n).abs();
        tol += 4.0 * f64::EPSILON * (diam / z).powf(2.0 / 3.0) * g.abs();
    }
    tol
}

/// Δ at 256 bits with the exact normal of the plane through its (f64) vertices, oriented like
/// `tri.n`: the f64 route measures heights from that plane (double-double), so a rounded unit
/// normal lifted to 256 bits would be a different problem by ε·|p − v|/z.
fn tri_256(tri: &Triangle<f64>) -> Triangle<Float> {
    let v: [V3<Float>; 3] = [lift(&tri.v[0]), lift(&tri.v[1]), lift(&tri.v[2])];
    let mut n = unit(&cross(&sub(&v[1], &v[0]), &sub(&v[2], &v[0]))).unwrap();
    if dot(&n, &lift(&tri.n)) < Float::zero() {
        n = scale(&n, &Float::from_f64(-1.0));
    }
    Triangle::with_normal(v, &n).unwrap()
}

fn analytic_f64(p: &V3<f64>, np: &V3<f64>, tri: &Triangle<f64>) -> [f64; 4] {
    let m = lambda_moments(p, np, tri).unwrap();
    [m.g, m.lambda[0], m.lambda[1], m.lambda[2]]
}

fn analytic_256(p: &V3<f64>, np: &V3<f64>, tri: &Triangle<f64>) -> [Float; 4] {
    let _g = Precision::set(256);
    let t = tri_256(tri);
    let m = lambda_moments(&lift::<Float>(p), &lift(np), &t).unwrap();
    let [l0, l1, l2] = m.lambda;
    [m.g, l0, l1, l2]
}

fn tri_flat() -> Triangle<f64> {
    Triangle::with_normal(
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.8, 0.0]],
        &[0.0, 0.0, 1.0],
    )
    .unwrap()
}

/// A triangle in the plane y = 0 facing +y, sharing the x axis with the plane z = 0 (model 2).
fn tri_wall() -> Triangle<f64> {
    Triangle::with_normal(
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.4, 0.0, 0.9]],
        &[0.0, 1.0, 0.0],
    )
    .unwrap()
}

/// (label, p, n_p, triangle).
type Case = (String, V3<f64>, V3<f64>, Triangle<f64>);

/// Hard and ordinary configurations.
fn cases() -> Vec<Case> {
    let down = unit(&[0.3, -0.2, -1.0]).unwrap();
    let mut out = Vec::new();
    let t = tri_flat();
    for z in [1.0, 0.1, 1e-2, 1e-4, 1e-6, 1e-8] {
        out.push((format!("interior z={z:e}"), [0.4, 0.3, z], down, t.clone()));
    }
    for z in [1e-3, 1e-6, 1e-8] {
        for (side, y) in [("on", 0.0), ("in", 1e-6), ("out", -1e-6)] {
            out.push((format!("edge {side} z={z:e}"), [0.5, y, z], down, t.clone()));
        }
    }
    out.push((
        "vertex v2 z=1e-5".into(),
        [0.3, 0.8 + 1e-5, 1e-5],
        down,
        t.clone(),
    ));
    out.push((
        "vertex v0 z=1e-7".into(),
        [-1e-7, 1e-7, 1e-7],
        down,
        t.clone(),
    ));
    out.push(("beside".into(), [1.5, 0.5, 0.2], down, t.clone()));
    out.push((
        "far".into(),
        [3.0, 2.0, 4.0],
        unit(&[-0.5, -0.4, -1.0]).unwrap(),
        t.clone(),
    ));
    // tangent plane through the triangle: clipping (⟨q − p, n_p⟩ > 0 ⇔ q_x > 0.34)
    let tilt = unit(&[1.0, 0.0, -0.3]).unwrap();
    out.push(("clipped".into(), [0.4, 0.3, 0.2], tilt, t.clone()));
    out.push((
        "clipped low".into(),
        [0.4, 0.3, 1e-4],
        unit(&[1.0, 0.5, -1e-3]).unwrap(),
        t,
    ));
    // perpendicular surfaces near their shared edge (model 2): p on z = 0 facing +z
    let w = tri_wall();
    for y in [0.3, 1e-3, 1e-6] {
        out.push((
            format!("wall y={y:e}"),
            [0.5, y, 0.0],
            [0.0, 0.0, 1.0],
            w.clone(),
        ));
    }
    out.push((
        "wall corner".into(),
        [1.0 + 1e-4, 1e-4, 0.0],
        [0.0, 0.0, 1.0],
        w,
    ));
    // a needle (aspect 1000): above it, beside its long edge, beyond its tip
    let needle = Triangle::with_normal(
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-3, 0.0]],
        &[0.0, 0.0, 1.0],
    )
    .unwrap();
    let back = unit(&[-1.0, 0.0, -0.3]).unwrap(); // facing the needle from beyond its tip
    for (name, p, np) in [
        ("needle above", [0.3, 4e-4, 1e-4], down),
        ("needle beside", [0.5, 3e-3, 1e-3], down),
        ("needle beyond tip", [1.01, 1e-4, 1e-3], back),
        ("needle far beside", [0.4, 0.05, 0.02], down),
    ] {
        out.push((name.into(), p, np, needle.clone()));
    }
    out
}

#[test]
fn matches_the_polar_reference_in_f64_and_at_256_bits() {
    let mut worst64 = 0.0f64; // relative to |component|
    let mut worst64_g = 0.0f64; // relative to ∫G
    let mut worst256 = 0.0f64;
    let mut failures = Vec::new();
    for (label, p, np, tri) in cases() {
        let want = reference(&p, &np, &tri);
        let got = analytic_f64(&p, &np, &tri);
        let hp = analytic_256(&p, &np, &tri);
        for k in 0..4 {
            let e64 = (got[k] - want[k]).abs();
            let r64 = e64 / want[k].abs();
            let rg = e64 / want[0].abs();
            let r256 = (hp[k].to_f64() - want[k]).abs() / want[k].abs();
            worst64 = worst64.max(r64);
            worst64_g = worst64_g.max(rg);
            worst256 = worst256.max(r256);
            if !(e64 <= allowed(want[k], want[0], &p, &tri) && r256 < 1e-15) {
                failures.push(format!(
                    "{label} [{k}]: f64 {} 256 {} reference {} (rel {r64:e}, {r256:e})",
                    got[k],
                    hp[k].to_f64(),
                    want[k]
                ));
            }
        }
        println!(
            "{label:>22}: f64 rel err [{}]",
            (0..4)
                .map(|k| format!("{:.1e}", (got[k] - want[k]).abs() / want[k].abs()))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    assert!(failures.is_empty(), "{failures:#?}");
    println!(
        "worst relative error vs the 128-bit polar reference: f64 {worst64:.2e} (of ∫G: {worst64_g:.2e}), 256-bit analytic {worst256:.2e} (f64 rounding of the reference)"
    );
}

#[test]
fn agrees_with_256_bits_far_below_f64() {
    // the 256-bit analytic values against the reference at full 128-bit precision (adaptive
    // tolerance 1e-32), every third configuration
    let _g = Precision::set(128);
    let mut worst = 0.0f64;
    for (label, p, np, tri) in cases().into_iter().step_by(3) {
        let hp = analytic_256(&p, &np, &tri);
        let want = reference_hp(&p, &np, &tri);
        for k in 0..4 {
            let r = ((hp[k].clone() - &want[k]) / &want[0]).abs().to_f64();
            worst = worst.max(r);
            assert!(
                r < 1e-28,
                "{label} [{k}]: 256-bit off the reference by {r:e} of ∫G"
            );
        }
    }
    println!("256-bit vs 128-bit polar reference: worst {worst:.2e} of ∫G");
}

#[test]
fn matches_adaptive_gauss_weighted_and_256_bits_on_random_configurations() {
    // `weighted` integrates the non-constant part by adaptive Gauss (tolerance 1e-13 of ∫G, an
    // estimate it does not always meet near Δ's plane): where it differs from the analytic
    // value by more than 1e-11 of ∫G, it must be the farther of the two from 256 bits
    let mut weighted_off = 0;
    let mut rng = SplitMix64::new(7);
    let (mut worst_w, mut worst_hp, mut worst_hp_rel) = (0.0f64, 0.0f64, 0.0f64);
    let mut count = 0;
    while count < 150 {
        let v = [rng.v3(1.0), rng.v3(1.0), rng.v3(1.0)];
        let Ok(tri) = Triangle::from_vertices(v) else {
            continue;
        };
        let c = tri.centroid();
        // p in front, at heights from 1e-6 to 2 diameters, foot anywhere near Δ
        let h = 10f64.powf(rng.range(-6.0, 0.3));
        let p = add(&add(&c, &rng.v3(0.8)), &scale(&tri.n, &h));
        let p = add(&p, &scale(&tri.n, &(-dot(&sub(&p, &c), &tri.n) + h)));
        let np = unit(&rng.v3(1.0)).unwrap();
        let got = analytic_f64(&p, &np, &tri);
        if got[0] <= 0.0 {
            continue;
        }
        count += 1;
        let hp = analytic_256(&p, &np, &tri);
        for k in 0..3 {
            let mut f = [0.0; 3];
            f[k] = 1.0;
            let w = weighted(&p, &np, &tri, &Phi::Linear(f)).unwrap();
            let e = (got[1 + k] - w).abs() / got[0];
            worst_w = worst_w.max(e);
            let ehp_w = (w - hp[1 + k].to_f64()).abs();
            let ehp_a = (got[1 + k] - hp[1 + k].to_f64()).abs();
            if e > 1e-11 {
                weighted_off += 1;
            }
            assert!(
                e < 1e-11 || ehp_a <= ehp_w,
                "λ{k}: analytic {} weighted {w} 256-bit {} (of ∫G {e:e}) p={p:?} np={np:?} tri={:?}",
                got[1 + k],
                hp[1 + k],
                tri.v
            );
        }
        for k in 0..4 {
            let e = (got[k] - hp[k].to_f64()).abs();
            worst_hp = worst_hp.max(e / got[0]);
            if hp[k].to_f64().abs() > 1e-3 * got[0] {
                worst_hp_rel = worst_hp_rel.max(e / hp[k].to_f64().abs());
            }
            assert!(
                e <= allowed(hp[k].to_f64(), got[0], &p, &tri),
                "[{k}] f64 {} vs 256-bit {} (∫G {}) p={p:?} np={np:?} tri={:?}",
                got[k],
                hp[k],
                got[0],
                tri.v
            );
        }
    }
    println!(
        "150 random configurations: vs weighted (adaptive Gauss) worst {worst_w:.2e} of ∫G ({weighted_off} weights off by > 1e-11, each time weighted is the farther from 256 bits); f64 vs 256 bits worst {worst_hp:.2e} of ∫G, {worst_hp_rel:.2e} relative (components > 1e-3 ∫G)"
    );
}

#[test]
fn weights_sum_to_the_plain_integral() {
    // Σ_k λ_k = 1: Σ_k ∫Gλ_k = ∫G, and ∫G = collocation::integral (J00, J10, J01 only)
    for (label, p, np, tri) in cases() {
        let m = lambda_moments(&p, &np, &tri).unwrap();
        let s: f64 = m.lambda.iter().sum();
        let i = integral(&p, &np, &tri).unwrap();
        assert!(
            (s - m.g).abs() <= 1e-13 * m.g,
            "{label}: Σ {s} vs g {}",
            m.g
        );
        // both carry their own f64 error, each within `allowed`
        assert!(
            (i - m.g).abs() <= 2.0 * allowed(i, i, &p, &tri),
            "{label}: integral {i} vs g {}",
            m.g
        );
        let l = linear_moments(&p, &np, &tri).unwrap();
        assert_eq!(l, [m.g, m.lambda[1], m.lambda[2]]);
    }
}

#[test]
fn bad_input_is_a_typed_error_and_hidden_points_give_zero() {
    let t = tri_flat();
    let down = [0.0, 0.0, -1.0];
    assert_eq!(
        lambda_moments(&[0.4, 0.3, 0.0], &down, &t),
        Err(CollocationError::Singular)
    );
    assert_eq!(
        lambda_moments(&[1.0, 0.0, 0.0], &down, &t),
        Err(CollocationError::Singular),
        "a vertex is in the closed triangle"
    );
    assert_eq!(
        lambda_moments(&[f64::NAN, 0.3, 1.0], &down, &t),
        Err(CollocationError::NonFinite)
    );
    assert_eq!(
        lambda_moments(&[0.4, 0.3, 1.0], &[0.0, 0.0, 0.0], &t),
        Err(CollocationError::BadNormal)
    );
    // behind Δ, in its plane outside, and facing away: all exactly 0
    for (p, np) in [
        ([0.4, 0.3, -1.0], [0.0, 0.0, 1.0]),
        ([2.0, 0.3, 0.0], down),
        ([0.4, 0.3, 1.0], [0.0, 0.0, 1.0]),
    ] {
        let m = lambda_moments(&p, &np, &t).unwrap();
        assert!(
            m.g == 0.0 && m.lambda.iter().all(|l| *l == 0.0),
            "{p:?}: {m:?}"
        );
    }
}

#[test]
fn second_moments_match_the_recursion_at_256_bits() {
    // J₂₀ = H₂₀ − 2x H₁₀ + x² H₀₀ etc. from kernels::h (H_{m,n,4} by Lemma 4.2's recursion),
    // against second::about_p2 (H_{0,0,2} and edge sums); at 256 bits the shift loses nothing
    use radcol::collocation::linear::second::about_p2;
    use radcol::kernels::{Form, Query, h};
    let _g = Precision::set(256);
    let c = |v: f64| Float::with_val(256, v);
    for (x, y, z) in [
        (0.4, 0.1, 0.05),
        (0.5, 0.0, 1e-6),
        (1.3, 0.2, 0.1),
        (-0.2, 0.7, 1e-3),
        (0.9, 0.5, 2.0),
    ] {
        let q = Query::new(c(1.0), c(0.6), c(x), c(y), c(z));
        let hh = |m: u32, n: u32| h(m, n, 4, &q, Form::Stable).unwrap();
        let (xf, yf) = (c(x), c(y));
        let j20 = hh(2, 0) - (xf.clone() * hh(1, 0)).ldexp(1) + xf.sqr() * hh(0, 0);
        let j02 = hh(0, 2) - (yf.clone() * hh(0, 1)).ldexp(1) + yf.sqr() * hh(0, 0);
        let j11 = hh(1, 1) - xf.clone() * hh(0, 1) - yf.clone() * hh(1, 0) + xf * yf * hh(0, 0);
        let got = about_p2(&q).unwrap();
        for (name, a, b) in [
            ("J20", &got.j20, j20),
            ("J02", &got.j02, j02),
            ("J11", &got.j11, j11),
        ] {
            let r = ((a.clone() - &b) / &b).abs().to_f64();
            assert!(r < 1e-60, "({x}, {y}, {z}) {name}: {a} vs {b} ({r:e})");
        }
    }
}

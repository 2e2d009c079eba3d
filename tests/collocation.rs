//! Independent checks of the collocation integral I(p, n_p, Δ) = ∫_Δ G dS:
//! - Lambert's closed form for the point-to-polygon form factor (Baum, Rushmeier & Winget
//!   1989; Schröder & Hanrahan 1993), evaluated at 256 bits, on triangles entirely in front of p;
//! - the closed-box identity Σ_faces I = π (clipping exercised);
//! - the same generic code at 256 bits (kernels at 256 bits) against the f64 path;
//! - nested adaptive Gauss–Legendre at 128 bits for the weighted (linear, quadratic) integrals;
//! - the composite Stroud rule converging to the analytic value.

use radcol::collocation::{self, Phi, Triangle, clip_front, integral, weighted};
use radcol::geometry::{V3, add, cross, dot, lift, norm, scale, sub, unit};
use radcol::precision::{Precision, Real};
use radcol::quadrature::adaptive;
use radcol::radiosity::{self, Diagonals, Method};
use radcol::verify::rng::SplitMix64;
use rug::Float;

/// Lambert: I = −½ Σ γ_i n_p·unit(R_i × R_{i+1}), R_i = v_i − p, vertices counter-clockwise
/// about n_q (p in front of the polygon, polygon entirely in front of p).
fn lambert<R: Real>(p: &V3<R>, np: &V3<R>, poly: &[V3<R>]) -> R {
    let np = unit(np).unwrap();
    let mut s = R::zero();
    for i in 0..poly.len() {
        let a = sub(&poly[i], p);
        let b = sub(&poly[(i + 1) % poly.len()], p);
        let c = cross(&a, &b);
        let cn = norm(&c);
        let gamma = cn.atan2(&dot(&a, &b));
        s += gamma * dot(&np, &c) / cn;
    }
    -s.ldexp(-1)
}

fn lambert_256(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>) -> f64 {
    let _g = Precision::set(256);
    let v: Vec<V3<Float>> = tri.v.iter().map(lift).collect();
    lambert(&lift::<Float>(p), &lift(np), &v).to_f64()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// All of the triangle strictly in front of p, and p strictly in front of the triangle.
fn fully_visible(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>) -> bool {
    tri.v.iter().all(|v| dot(&sub(v, p), np) >= 0.0)
        && tri.v.iter().all(|v| dot(&sub(p, v), &tri.n) > 0.0)
}

/// Check one configuration against Lambert; returns the relative error.
fn check_lambert(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>) -> f64 {
    assert!(fully_visible(p, np, tri));
    let got = integral(p, np, tri).unwrap();
    let want = lambert_256(p, np, tri);
    rel(got, want)
}

#[test]
fn lambert_random_configurations() {
    let mut rng = SplitMix64::new(1);
    let mut worst: f64 = 0.0;
    let mut count = 0;
    while count < 3000 {
        let tri = Triangle::from_vertices([rng.v3(1.0), rng.v3(1.0), rng.v3(1.0)]).unwrap();
        let p = add(&tri.centroid(), &scale(&rng.v3(2.0), &1.0));
        let np = rng.dir();
        if !fully_visible(&p, &np, &tri) {
            continue;
        }
        count += 1;
        worst = worst.max(check_lambert(&p, &np, &tri));
    }
    eprintln!("random: worst relative error {worst:.3e} over {count}");
    assert!(worst < 1e-14, "{worst}");
}

#[test]
fn lambert_nearly_coplanar_and_far() {
    let mut rng = SplitMix64::new(2);
    let (mut worst_near, mut worst_far): (f64, f64) = (0.0, 0.0);
    for _ in 0..400 {
        // triangle in z = 0 (normal +z), p beside it at tiny height, n_p tilted toward it
        let tri = Triangle::from_vertices([
            [0.0, 0.0, 0.0],
            [rng.range(0.5, 2.0), rng.range(-0.2, 0.2), 0.0],
            [rng.range(-0.5, 1.0), rng.range(0.5, 2.0), 0.0],
        ])
        .unwrap();
        let h = 10f64.powf(rng.range(-12.0, -1.0));
        let p = [rng.range(-3.0, -0.5), rng.range(-1.0, 1.0), h];
        let np = unit(&[1.0, rng.range(-0.3, 0.3), rng.range(-0.3, 0.3)]).unwrap();
        if fully_visible(&p, &np, &tri) {
            worst_near = worst_near.max(check_lambert(&p, &np, &tri));
        }
        // far: distance 1e2..1e6 times the size
        let d = 10f64.powf(rng.range(2.0, 6.0));
        let dir = rng.dir();
        let p = scale(&dir, &d);
        let np = scale(&dir, &-1.0);
        let tri = if dot(&sub(&p, &tri.v[0]), &tri.n) > 0.0 {
            tri
        } else {
            Triangle::from_vertices([tri.v[0], tri.v[2], tri.v[1]]).unwrap()
        };
        if fully_visible(&p, &np, &tri) {
            worst_far = worst_far.max(check_lambert(&p, &np, &tri));
        }
    }
    eprintln!("nearly coplanar: {worst_near:.3e}; far: {worst_far:.3e}");
    assert!(worst_near < 1e-14, "{worst_near}");
    assert!(worst_far < 1e-14, "{worst_far}");
}

#[test]
fn lambert_around_the_far_field_switch() {
    // p at 0.5–4 diameters from Δ: both sides of the switch to the whole-triangle Gauss rule
    let mut rng = SplitMix64::new(6);
    let mut worst: f64 = 0.0;
    let mut count = 0;
    while count < 2000 {
        let tri = Triangle::from_vertices([rng.v3(1.0), rng.v3(1.0), rng.v3(1.0)]).unwrap();
        let diam = (0..3)
            .map(|i| norm(&sub(&tri.v[i], &tri.v[(i + 1) % 3])))
            .fold(0.0, f64::max);
        let dir = unit(&add(&tri.n, &scale(&rng.dir(), &0.9))).unwrap();
        let p = add(&tri.centroid(), &scale(&dir, &(diam * rng.range(0.5, 4.0))));
        let np = unit(&add(&scale(&dir, &-1.0), &scale(&rng.dir(), &0.5))).unwrap();
        if !fully_visible(&p, &np, &tri) {
            continue;
        }
        count += 1;
        worst = worst.max(check_lambert(&p, &np, &tri));
    }
    eprintln!("around the far-field switch: worst relative error {worst:.3e}");
    assert!(worst < 1e-14, "{worst}");
}

#[test]
fn lambert_adjacent_triangles_down_to_one_degree() {
    // Δ₁ in z = 0 (normal +z) and Δ₂ sharing the edge on the x axis, folded up by the
    // dihedral opening angle θ; p = centroid of Δ₁ (n_p = +z) or of Δ₂ (n_p = n₂).
    let mut worst: f64 = 0.0;
    let mut rng = SplitMix64::new(3);
    for k in 0..300 {
        let theta = if k < 10 {
            (1.0 + k as f64).to_radians()
        } else {
            rng.range(1.0, 179.0).to_radians()
        };
        let (c, s) = (theta.cos(), theta.sin());
        let l = rng.range(0.5, 2.0);
        let x1 = rng.range(0.0, 1.0);
        let x2 = rng.range(0.0, 1.0);
        let t1 = Triangle::from_vertices([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [x1, l, 0.0]]).unwrap();
        // Δ₂ with vertex at distance l along (0, c, s), normal facing Δ₁'s side
        let apex = [x2, l * c, l * s];
        let t2 = Triangle::from_vertices([[0.0, 0.0, 0.0], apex, [1.0, 0.0, 0.0]]).unwrap();
        for (from, to) in [(&t1, &t2), (&t2, &t1)] {
            let p = from.centroid();
            if fully_visible(&p, &from.n, to) {
                worst = worst.max(check_lambert(&p, &from.n, to));
            }
        }
    }
    eprintln!("adjacent: worst relative error {worst:.3e}");
    assert!(worst < 1e-14, "{worst}");
}

/// The faces of the box [0,1]³ (each as two triangles) with inward normals.
fn box_faces() -> Vec<Triangle<f64>> {
    let mut out = Vec::new();
    for axis in 0..3 {
        for side in [0.0, 1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let pt = |a: f64, b: f64| {
                let mut q = [0.0; 3];
                q[axis] = side;
                q[u] = a;
                q[v] = b;
                q
            };
            let mut n = [0.0; 3];
            n[axis] = if side == 0.0 { 1.0 } else { -1.0 };
            for t in [
                [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0)],
                [pt(0.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)],
            ] {
                out.push(Triangle::with_normal(t, &n).unwrap());
            }
        }
    }
    out
}

#[test]
fn closed_box_sums_to_pi() {
    let faces = box_faces();
    let mut rng = SplitMix64::new(4);
    let mut worst: f64 = 0.0;
    for k in 0..500 {
        let p = if k % 5 == 0 {
            // near a face or a corner
            [
                rng.range(0.0, 1.0),
                rng.range(0.0, 1.0),
                10f64.powf(rng.range(-8.0, -1.0)),
            ]
        } else {
            [
                rng.range(0.05, 0.95),
                rng.range(0.05, 0.95),
                rng.range(0.05, 0.95),
            ]
        };
        let np = rng.dir();
        let total: f64 = faces.iter().map(|t| integral(&p, &np, t).unwrap()).sum();
        worst = worst.max(rel(total, std::f64::consts::PI));
    }
    eprintln!("box: worst |Σ I − π|/π = {worst:.3e}");
    assert!(worst < 1e-13, "{worst}");
}

#[test]
fn f64_path_matches_256_bit_path_with_clipping() {
    let mut rng = SplitMix64::new(5);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let tri = Triangle::from_vertices([rng.v3(1.0), rng.v3(1.0), rng.v3(1.0)]).unwrap();
        let p = add(&tri.centroid(), &rng.v3(1.5));
        let np = rng.dir();
        let got = integral(&p, &np, &tri).unwrap();
        let want = {
            let _g = Precision::set(256);
            let t = Triangle::<Float>::from_f64(&tri);
            integral(&lift::<Float>(&p), &lift(&np), &t)
                .unwrap()
                .to_f64()
        };
        if want == 0.0 {
            assert_eq!(got, 0.0);
            continue;
        }
        // clipped cases: compare also with Lambert on the (256-bit) clipped polygon
        let lam = {
            let _g = Precision::set(256);
            let t = Triangle::<Float>::from_f64(&tri);
            let (pp, nn) = (lift::<Float>(&p), lift::<Float>(&np));
            let z = dot(&sub(&pp, &t.v[0]), &t.n);
            if z > Float::zero() {
                lambert(&pp, &nn, &clip_front(&pp, &nn, &t.v)).to_f64()
            } else {
                0.0
            }
        };
        worst = worst.max(rel(got, want)).max(rel(got, lam));
    }
    eprintln!("f64 vs 256-bit (and clipped Lambert): {worst:.3e}");
    assert!(worst < 1e-13, "{worst}");
}

#[test]
fn behind_coplanar_and_singular() {
    let tri = Triangle::from_vertices([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).unwrap();
    let up = [0.0, 0.0, 1.0];
    // behind the triangle
    assert_eq!(integral(&[0.2, 0.2, -1.0], &up, &tri).unwrap(), 0.0);
    // coplanar, outside
    assert_eq!(
        integral(&[2.0, 2.0, 0.0], &[-1.0, 0.0, 0.0], &tri).unwrap(),
        0.0
    );
    // in the triangle's plane, inside: singular
    assert_eq!(
        integral(&[0.2, 0.2, 0.0], &up, &tri),
        Err(collocation::CollocationError::Singular)
    );
    // tangent plane facing away: everything clipped
    assert_eq!(integral(&[0.2, 0.2, 1.0], &up, &tri).unwrap(), 0.0);
}

/// ∫_Δ G φ by nested adaptive Gauss–Legendre at 128 bits (q = v₀ + u e₁ + v e₂).
fn weighted_reference(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>, phi: &Phi) -> f64 {
    let _g = Precision::set(128);
    let t = Triangle::<Float>::from_f64(tri);
    let (pp, nn) = (lift::<Float>(p), lift::<Float>(&unit(np).unwrap()));
    let e1 = sub(&t.v[1], &t.v[0]);
    let e2 = sub(&t.v[2], &t.v[0]);
    let jac = norm(&cross(&e1, &e2));
    let tol = Float::from_f64(1e-24);
    let order = 20;
    let phi_at = |u: &Float, v: &Float| -> Float {
        // φ in barycentric (1−u−v, u, v), in 128 bits
        let l = [Float::one() - u - v, u.clone(), v.clone()];
        match phi {
            Phi::One => Float::one(),
            Phi::Linear(f) => {
                let mut s = Float::zero();
                for k in 0..3 {
                    s += l[k].clone() * Float::from_f64(f[k]);
                }
                s
            }
            Phi::Quadratic(f) => {
                let mut s = Float::zero();
                for k in 0..3 {
                    s += Float::from_f64(f[k]) * &l[k] * (l[k].clone().ldexp(1) - Float::one());
                }
                let four = Float::from_f64(4.0);
                s + four
                    * (Float::from_f64(f[3]) * &l[0] * &l[1]
                        + Float::from_f64(f[4]) * &l[1] * &l[2]
                        + Float::from_f64(f[5]) * &l[2] * &l[0])
            }
        }
    };
    let outer = adaptive::integrate(
        |u: &Float| {
            let top = Float::one() - u;
            adaptive::integrate(
                |v: &Float| {
                    let q = add(&t.v[0], &add(&scale(&e1, u), &scale(&e2, v)));
                    collocation::kernel_g(&pp, &nn, &q, &t.n) * phi_at(u, v)
                },
                &[Float::zero(), top],
                order,
                &tol,
                400,
            )
            .value
        },
        &[Float::zero(), Float::one()],
        order,
        &tol,
        400,
    );
    (outer.value * jac).to_f64()
}

#[test]
fn weighted_integrals_against_128_bit_quadrature() {
    let tri = Triangle::from_vertices([[0.0, 0.0, 0.0], [2.0, 0.2, 0.0], [0.5, 1.5, 0.3]]).unwrap();
    let cases: [([f64; 3], [f64; 3]); 3] = [
        (add(&tri.centroid(), &scale(&tri.n, &0.7)), [0.1, 0.2, -1.0]),
        ([3.0, -1.0, 1.0], [-1.0, 0.3, -0.2]),
        (
            add(&tri.centroid(), &scale(&tri.n, &0.2)),
            scale(&tri.n, &-1.0),
        ),
    ];
    let phis = [
        Phi::Linear([1.0, -2.0, 0.5]),
        Phi::Quadratic([1.0, 0.5, -1.0, 2.0, 0.3, -0.7]),
    ];
    let mut worst: f64 = 0.0;
    for (p, np) in &cases {
        let np = unit(np).unwrap();
        // the constant weight through both routes
        let c = weighted(p, &np, &tri, &Phi::Linear([1.0; 3])).unwrap();
        let a = integral(p, &np, &tri).unwrap();
        assert!(rel(c, a) < 1e-13, "{c} vs {a}");
        for phi in &phis {
            let got = weighted(p, &np, &tri, phi).unwrap();
            let want = weighted_reference(p, &np, &tri, phi);
            worst = worst.max(rel(got, want));
        }
    }
    eprintln!("weighted vs 128-bit quadrature: {worst:.3e}");
    assert!(worst < 1e-11, "{worst}");
}

#[test]
fn stroud_converges_to_analytic_on_the_models() {
    for model in [1, 2] {
        let rects = radcol::paper::models::model(model).unwrap();
        let elems = radiosity::mesh(&rects, 2, &[Diagonals::Main, Diagonals::Main]);
        let a = radiosity::assemble(&elems, Method::Analytic);
        let s = radiosity::assemble(&elems, Method::Stroud(7));
        let n = elems.len();
        // far pairs (no shared vertex) converge fast
        for i in 0..n {
            for j in 0..n {
                let share = elems[i]
                    .tri
                    .v
                    .iter()
                    .any(|v| elems[j].tri.v.iter().any(|w| norm(&sub(v, w)) < 1e-9));
                if !share && a[i * n + j] != 0.0 {
                    assert!(
                        rel(s[i * n + j], a[i * n + j]) < 1e-9,
                        "model {model} ({i},{j}): {} vs {}",
                        s[i * n + j],
                        a[i * n + j]
                    );
                }
            }
        }
    }
}

#[test]
fn weighted_partition_of_unity_near_the_triangle() {
    // the three linear hat functions (and the six quadratic ones) sum to 1: their weighted
    // integrals must sum to the analytic constant-weight integral, also for p very close to Δ
    let tri = Triangle::from_vertices([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.2, 0.9, 0.0]]).unwrap();
    for z in [0.5, 1e-2, 1e-4, 1e-6] {
        let p = [0.35, 0.3, z];
        let np = unit(&[0.1, 0.2, -1.0]).unwrap();
        let total = integral(&p, &np, &tri).unwrap();
        let lin: f64 = (0..3)
            .map(|k| {
                let mut f = [0.0; 3];
                f[k] = 1.0;
                weighted(&p, &np, &tri, &Phi::Linear(f)).unwrap()
            })
            .sum();
        let quad: f64 = (0..6)
            .map(|k| {
                let mut f = [0.0; 6];
                f[k] = 1.0;
                weighted(&p, &np, &tri, &Phi::Quadratic(f)).unwrap()
            })
            .sum();
        assert!(rel(lin, total) < 1e-12, "z={z}: {lin} vs {total}");
        assert!(rel(quad, total) < 1e-12, "z={z}: {quad} vs {total}");
    }
}

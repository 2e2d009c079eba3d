//! The default degree-0 assembly route (`collocation::lambert::integral_fast`: far-field
//! Gauss rule, stable Lambert, closed-form fallback) against an independent value: Lambert's
//! formula at 256 bits on the clipped polygon (the reference of tests/colloc_grid.rs), on every
//! node–element pair of models 1–3 on small meshes and on the sweep's collocation grid.
//!
//! `cargo test --release --test fast_route -- --ignored --nocapture` runs the survey behind
//! the performance page's accuracy table (larger meshes, and where plain Lambert loses digits;
//! with `RADCOL_SURVEY_MP=1` also the 256-bit closed forms against the reference).

use radcol::collocation::lambert::{
    Node, Plain, Prepared, Route, far_at_order, far_params, integral_route, lambert, lambert_plain,
    lambert_stable,
};
use radcol::collocation::{Triangle, integral};
use radcol::geometry::{V3, lift, unit};
use radcol::paper::model3;
use radcol::paper::models::PAPER_PATTERN;
use radcol::precision::Precision;
use radcol::radiosity::{self, Element};
use radcol::verify::grid::colloc_cases;
use radcol::verify::hunt::sensitivity;
use radcol::verify::lambert::lambert as lambert_mp;
use radcol::verify::methods::{Case, Kernel};
use rug::Float;

/// Lambert's formula at 256 bits on Δ clipped by p's tangent plane (the route of
/// tests/colloc_grid.rs): exact, and at 256 bits its cancellation costs nothing that shows.
fn reference(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>) -> Float {
    let _g = Precision::set(256);
    let (p, np) = (lift::<Float>(p), lift::<Float>(&unit(np).unwrap()));
    let v: Vec<V3<Float>> = tri.v.iter().map(lift).collect();
    let nq = lift::<Float>(&tri.n);
    lambert_mp(&p, &np, &nq, &[v[0].clone(), v[1].clone(), v[2].clone()])
}

/// The closed forms at 256 bits (for the survey: how far they are from Lambert at 256 bits).
fn closed_mp(p: &[f64; 3], np: &[f64; 3], tri: &Triangle<f64>) -> Float {
    let _g = Precision::set(256);
    integral(
        &lift::<Float>(p),
        &lift(np),
        &Triangle::<Float>::from_f64(tri),
    )
    .unwrap()
}

fn rel(got: f64, want: &Float, floor: f64) -> f64 {
    let scale = want.to_f64().abs().max(floor);
    ((Float::with_val(256, got) - want).abs() / scale).to_f64()
}

/// Worst relative error of the fast route and of plain Lambert over every pair on
/// different surfaces, and the route counts.
struct Survey {
    worst_fast: (f64, String),
    /// The fast route's worst on the pairs it sends to the far-field rule.
    worst_far: f64,
    worst_lambert: (f64, String),
    /// The cost baseline (`lambert_plain`: textbook cross products).
    worst_plain: (f64, String),
    worst_closed_mp: (f64, String),
    routes: [usize; 4],
    pairs: usize,
    /// (Σγ/|I|, error of the stable Lambert sum) for every pair it applies to.
    cond: Vec<(f64, f64, f64)>,
}

fn survey(name: &str, elems: &[Element], stride: usize, mp_check: bool) -> Survey {
    let prep: Vec<Prepared> = elems.iter().map(|e| Prepared::new(&e.tri)).collect();
    let plain: Vec<Plain> = elems.iter().map(|e| Plain::new(&e.tri)).collect();
    let mut s = Survey {
        worst_fast: (0.0, String::new()),
        worst_far: 0.0,
        worst_lambert: (0.0, String::new()),
        worst_plain: (0.0, String::new()),
        worst_closed_mp: (0.0, String::new()),
        routes: [0; 4],
        pairs: 0,
        cond: Vec::new(),
    };
    let mut k = 0usize;
    for (i, ei) in elems.iter().enumerate() {
        let node = Node::new(&ei.centroid, &ei.tri.n).unwrap();
        for (j, ej) in elems.iter().enumerate() {
            if ei.surface == ej.surface {
                continue;
            }
            k += 1;
            if !k.is_multiple_of(stride) {
                continue;
            }
            let (got, route) = integral_route(&node, &prep[j], &ej.pieces).unwrap();
            s.routes[route as usize] += 1;
            s.pairs += 1;
            let want = reference(&ei.centroid, &ei.tri.n, &ej.tri);
            // relative error; a pair whose value is 0 (facing away) must come out 0
            let e = rel(got, &want, f64::MIN_POSITIVE);
            if e > s.worst_fast.0 {
                s.worst_fast = (e, format!("{name} node {i} element {j} ({route:?})"));
            }
            if route == Route::Far {
                s.worst_far = s.worst_far.max(e);
            }
            if mp_check {
                let cm = closed_mp(&ei.centroid, &ei.tri.n, &ej.tri);
                let e = ((cm - &want).abs()
                    / want.clone().abs().max(&Float::with_val(256, 1e-300)))
                .to_f64();
                if e > s.worst_closed_mp.0 {
                    s.worst_closed_mp = (e, format!("{name} node {i} element {j}"));
                }
            }
            if let Some((v, c)) = lambert_stable(&node, &prep[j]) {
                let zr =
                    radcol::geometry::dot(
                        &radcol::geometry::sub(&ei.centroid, &ej.tri.v[0]),
                        &ej.tri.n,
                    ) / radcol::geometry::norm(&radcol::geometry::sub(&ei.centroid, &ej.centroid));
                s.cond.push((c, rel(v, &want, f64::MIN_POSITIVE), zr));
            }
            let el = rel(
                lambert(&ei.centroid, &ei.tri.n, &ej.tri),
                &want,
                f64::MIN_POSITIVE,
            );
            if el > s.worst_lambert.0 {
                s.worst_lambert = (el, format!("{name} node {i} element {j}"));
            }
            let ep = rel(lambert_plain(&node, &plain[j]), &want, f64::MIN_POSITIVE);
            if ep > s.worst_plain.0 {
                s.worst_plain = (ep, format!("{name} node {i} element {j}"));
            }
        }
    }
    s
}

fn model_meshes(k12: usize, k3: usize) -> Vec<(String, Vec<Element>)> {
    let mut out = Vec::new();
    for m in [1, 2] {
        let rects = radcol::paper::models::model(m).unwrap();
        out.push((
            format!("model {m}, n = {}", 4 * k12 * k12),
            radiosity::mesh(&rects, k12, &PAPER_PATTERN),
        ));
    }
    for disc in [false, true] {
        let e = model3::mesh3(k3, disc, radiosity::Diagonals::Main);
        out.push((format!("model 3 (disc {disc}), n = {}", e.len()), e));
    }
    out
}

#[test]
fn every_pair_of_models_1_to_3_to_1e_14() {
    for (name, elems) in model_meshes(4, 2) {
        let s = survey(&name, &elems, 1, false);
        eprintln!(
            "{name}: {} pairs (zero/far/lambert/closed {:?}), worst {:.2e} at {}",
            s.pairs, s.routes, s.worst_fast.0, s.worst_fast.1
        );
        assert!(
            s.worst_fast.0 <= 1e-14,
            "{name}: {:.2e} at {}",
            s.worst_fast.0,
            s.worst_fast.1
        );
        // the cheap branches are taken (else this checks only the fallback)
        assert!(s.routes[Route::Far as usize] > 0 && s.routes[Route::Lambert as usize] > 0);
    }
}

#[test]
fn sweep_grid_to_1e_14_or_4x_sensitivity() {
    // the grid's criterion (tests/colloc_grid.rs): relative to max(|I|, π/10); where a value
    // misses 1e-14, the bound is 4× the integral's input sensitivity (verify::hunt::sensitivity:
    // one ulp on each of the fifteen input coordinates, 384 bits). Beside a vertex at d = z =
    // 1e-12 of the unit right triangle, one ulp of p_y (2.2e-16) moves the exact value by
    // 2.7e-4 relative, so such a point has no more digits than that to give.
    let (mut worst, mut worst_ratio, mut n, mut by_sens) = (0.0f64, 0.0f64, 0, 0);
    let mut routes = [0usize; 4];
    for c in colloc_cases(false) {
        let Ok(tri) = Triangle::with_normal(c.tri, &c.nq) else {
            continue;
        };
        let Ok(node) = Node::new(&c.p, &c.np) else {
            continue;
        };
        let pieces = radcol::geometry::split_right(&tri.v);
        let Ok((got, route)) = integral_route(&node, &Prepared::new(&tri), &pieces) else {
            assert!(integral(&c.p, &c.np, &tri).is_err(), "{}", c.meta.position);
            continue;
        };
        routes[route as usize] += 1;
        let want = reference(&c.p, &c.np, &tri);
        let e = rel(got, &want, std::f64::consts::PI / 10.0);
        n += 1;
        if e <= 1e-14 {
            worst = worst.max(e);
            continue;
        }
        let case = Case::Colloc(c.clone());
        let sens = sensitivity(Kernel::Colloc, &case).expect("the moved inputs have values");
        assert!(
            e <= 4.0 * sens,
            "{} {} ({route:?}): {got} vs {want:.20}: {e:.2e}, input sensitivity {sens:.2e}",
            c.meta.position,
            c.meta.z_over_size
        );
        by_sens += 1;
        worst_ratio = worst_ratio.max(e / sens);
    }
    eprintln!(
        "{n} grid cases (zero/far/lambert/closed {routes:?}): worst {worst:.2e} where within 1e-14; \
         {by_sens} within 4× their input sensitivity (worst ratio {worst_ratio:.2})"
    );
    assert!(n > 4000);
}

/// The rounding floor of the far-field sum (its error at orders well above the one taken
/// reaches 1.1e-15 on these meshes).
const ROUNDING: f64 = 1e-15;

/// The far-field order's estimate (collocation::lambert's module docs): on every far pair
/// (every `stride`-th), the error of the Gauss rule at one and two orders below the one taken
/// stays under C·κ·ρ^(−2(m′−1)) + [`ROUNDING`] against 256-bit Lambert, with C ≤ 10, so the order
/// taken truncates at most 10·κ·ρ^(−2m) ≤ 1e-15. Returns the largest C seen and the count of
/// far pairs.
fn far_order_constant(elems: &[Element], stride: usize) -> (f64, usize) {
    let prep: Vec<Prepared> = elems.iter().map(|e| Prepared::new(&e.tri)).collect();
    let (mut worst, mut n, mut k) = (0.0f64, 0, 0usize);
    for ei in elems {
        let node = Node::new(&ei.centroid, &ei.tri.n).unwrap();
        for (j, ej) in elems.iter().enumerate() {
            if ei.surface == ej.surface {
                continue;
            }
            let (_, route) = integral_route(&node, &prep[j], &ej.pieces).unwrap();
            if route != Route::Far {
                continue;
            }
            k += 1;
            if !k.is_multiple_of(stride) {
                continue;
            }
            let (r, kappa, m) = far_params(&node, &prep[j]);
            let rho = 2.0 * r + (4.0 * r * r - 1.0).sqrt();
            let want = reference(&ei.centroid, &ei.tri.n, &ej.tri);
            // e ≤ C·κ·ρ^(−2(m′−1)) + ROUNDING at m′ = m − 1 and m − 2
            for below in [m - 1, m - 2] {
                let e = rel(
                    far_at_order(&node, &prep[j], below),
                    &want,
                    f64::MIN_POSITIVE,
                );
                let c = (e - ROUNDING).max(0.0) * rho.powi(2 * (below as i32 - 1)) / kappa;
                worst = worst.max(c);
            }
            n += 1;
        }
    }
    (worst, n)
}

#[test]
fn far_order_estimate_holds_on_models_1_to_3() {
    let mut seen = 0;
    for (name, elems) in model_meshes(4, 4) {
        let (c, n) = far_order_constant(&elems, 1);
        eprintln!("{name}: {n} far pairs, largest constant {c:.2}");
        assert!(c <= 10.0, "{name}: constant {c}");
        seen += n;
    }
    assert!(seen > 10_000, "{seen} far pairs");
}

/// Larger meshes, sampled: the numbers behind the performance page.
#[test]
#[ignore]
fn survey_larger_meshes() {
    for (k12, k3, stride) in [(8, 4, 1), (16, 8, 7), (32, 16, 97)] {
        for (name, elems) in model_meshes(k12, k3) {
            let (c, n) = far_order_constant(&elems, stride);
            eprintln!(
                "{name}: far-field order estimate, {n} far pairs: largest constant {c:.2} (≤ 10 asked)"
            );
            // the 256-bit closed forms beside the reference only on request (slow)
            let s = survey(
                &name,
                &elems,
                stride,
                std::env::var_os("RADCOL_SURVEY_MP").is_some(),
            );
            eprintln!(
                "{name}: {} pairs sampled (zero/far/lambert/closed {:?}); fast route worst {:.2e} at {}; plain Lambert worst {:.2e} at {}",
                s.pairs,
                s.routes,
                s.worst_fast.0,
                s.worst_fast.1,
                s.worst_lambert.0,
                s.worst_lambert.1
            );
            eprintln!("   far-field pairs: worst {:.2e}", s.worst_far);
            eprintln!(
                "   the cost baseline (lambert_plain) worst {:.2e} at {}",
                s.worst_plain.0, s.worst_plain.1
            );
            eprintln!(
                "   256-bit closed forms vs 256-bit Lambert: worst {:.2e} at {}",
                s.worst_closed_mp.0, s.worst_closed_mp.1
            );
            let mut c = s.cond.clone();
            c.sort_by(|a, b| a.0.total_cmp(&b.0));
            for lim in [2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 1e9] {
                let w = c
                    .iter()
                    .filter(|x| x.0 <= lim)
                    .map(|x| x.1)
                    .fold(0.0, f64::max);
                let cnt = c.iter().filter(|x| x.0 <= lim).count();
                let wz = c
                    .iter()
                    .filter(|x| x.0 <= lim && x.2 >= 0.05)
                    .map(|x| x.1)
                    .fold(0.0, f64::max);
                eprintln!(
                    "   stable Lambert, Σγ/|I| ≤ {lim}: {cnt} pairs, worst {w:.2e} (z/d ≥ 0.05: {wz:.2e})"
                );
            }
        }
    }
}

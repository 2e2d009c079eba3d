//! `docs/viewfactors.md` (`radcol report --page viewfactors`): what radcol's exact
//! polygon-to-polygon view factors ([`crate::viewfactor::view_factors`]) are worth against
//! independent values, and what they cost, beside pyviewfactor's rule ([`crate::verify::sa30`],
//! the fixed 30-point contour rule of pyviewfactor 1.1) on the same pairs in the same run:
//!
//! - **classical configurations**: the closed forms of the heat-transfer literature
//!   ([`crate::verify::classical`]: Howell C-11, C-14, Gross–Spindler–Hahne, at 256 bits) for
//!   the unit cube, opposed, offset and perpendicular rectangles, shared edges and strips;
//! - **random pairs**: triangles and quadrilaterals in random orientations, 0.05–20 apart
//!   ([`crate::verify::rng::facing_pair`]), against the edge-pair closed form at 300 bits
//!   ([`crate::viewfactor::view_factors_at`] on MPFR numbers: the same contour form of the view
//!   factor, but none of the f64 routes' arithmetic), per route, with a plot of the error
//!   against distance;
//! - **cost per pair** on the bench's random set and pairs (the set of `benches/viewfactor.rs`),
//!   best of several loops on the calling thread, and the ratio to the SA-30 rule timed in the
//!   same run. pyviewfactor's own numba kernel is timed by the bench (it needs Python).

use super::{Curve, FLOOR, machine_and_date, plot_loglog};
use crate::precision::Precision;
use crate::verify::classical::{
    parallel_general, parallel_opposed, perpendicular_common_edge, rect_x, rect_z,
};
use crate::verify::rng::{SplitMix64, facing_pair};
use crate::verify::sa30;
use crate::viewfactor::{Route, view_factors, view_factors_at};
use plotters::prelude::{RGBColor, SeriesLabelPosition};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

type Poly = Vec<[f64; 3]>;

/// A classical configuration: name, emitter, receiver, the closed form's value and whether
/// it is F_AB (`true`) or A_A F_AB (`false`).
struct Case {
    name: String,
    a: Poly,
    b: Poly,
    want: f64,
    is_f: bool,
}

fn classical_cases() -> Vec<Case> {
    let mut v = Vec::new();
    let bottom = rect_z([0.0, 1.0], [0.0, 1.0], 0.0, true);
    v.push(Case {
        name: "unit cube, opposite faces (C-11)".into(),
        a: bottom.clone(),
        b: rect_z([0.0, 1.0], [0.0, 1.0], 1.0, false),
        want: parallel_opposed(1.0, 1.0, 1.0),
        is_f: true,
    });
    v.push(Case {
        name: "unit cube, adjacent faces: a shared edge (C-14)".into(),
        a: bottom,
        b: rect_x([0.0, 1.0], [0.0, 1.0], 0.0),
        want: perpendicular_common_edge(1.0, 1.0, 1.0),
        is_f: true,
    });
    for (a, b, c) in [
        (1.0, 2.0, 0.5),
        (3.0, 0.2, 1.7),
        (10.0, 10.0, 0.1),
        (0.3, 0.4, 5.0),
        (0.01, 0.02, 1.0),
    ] {
        v.push(Case {
            name: format!("opposed {a} × {b} at {c} (C-11)"),
            a: rect_z([0.0, a], [0.0, b], 0.0, true),
            b: rect_z([0.0, a], [0.0, b], c, false),
            want: parallel_opposed(a, b, c),
            is_f: true,
        });
    }
    for (x, y, xi, eta, c) in [
        ([0.0, 1.0], [0.0, 1.0], [0.5, 2.0], [0.25, 1.5], 1.0),
        ([0.0, 1.0], [0.0, 2.0], [2.0, 3.0], [-1.0, 0.5], 0.7),
        ([-1.0, 1.0], [0.0, 0.5], [3.0, 4.0], [2.0, 2.5], 0.3),
    ] {
        v.push(Case {
            name: format!(
                "parallel, offset: [{}, {}]×[{}, {}] and [{}, {}]×[{}, {}] at {c} (GSH)",
                x[0], x[1], y[0], y[1], xi[0], xi[1], eta[0], eta[1]
            ),
            a: rect_z(x, y, 0.0, true),
            b: rect_z(xi, eta, c, false),
            want: parallel_general(x, y, xi, eta, c),
            is_f: false,
        });
    }
    for (w, h, l) in [(1.0, 2.0, 1.0), (0.1, 3.0, 2.0), (5.0, 0.2, 0.5)] {
        v.push(Case {
            name: format!("perpendicular, shared edge {l}: {w} wide, {h} high (C-14)"),
            a: rect_z([0.0, w], [0.0, l], 0.0, true),
            b: rect_x([0.0, l], [0.0, h], 0.0),
            want: perpendicular_common_edge(w, h, l),
            is_f: true,
        });
    }
    let (w, l, h1, h2) = (1.0, 1.5, 0.4, 1.3);
    v.push(Case {
        name: format!("perpendicular, wall strip {h1}–{h2} above the edge (C-14 algebra)"),
        a: rect_z([0.0, w], [0.0, l], 0.0, true),
        b: rect_x([0.0, l], [h1, h2], 0.0),
        want: perpendicular_common_edge(w, h2, l) - perpendicular_common_edge(w, h1, l),
        is_f: true,
    });
    v
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b { 0.0 } else { (a - b).abs() / b.abs() }
}

fn at_300_bits(a: &[[f64; 3]], b: &[[f64; 3]]) -> Option<f64> {
    let _g = Precision::set(300);
    view_factors_at::<rug::Float>(a, b)
        .ok()
        .map(|(x, _, _)| x.to_f64())
}

/// One loop over `pairs`, in µs per pair.
fn loop_us(pairs: &[(Poly, Poly)], f: &impl Fn(&Poly, &Poly) -> f64) -> f64 {
    let t = Instant::now();
    let mut s = 0.0;
    for (a, b) in pairs {
        s += f(black_box(a), black_box(b));
    }
    black_box(s);
    t.elapsed().as_secs_f64() * 1e6 / pairs.len().max(1) as f64
}

/// Best of `runs` loops over `pairs` of each of `f` and `g`, alternated (f, g, f, g, …) so
/// that a drift of the machine's speed reaches both; µs per pair.
fn us_per_pair(
    pairs: &[(Poly, Poly)],
    runs: usize,
    f: impl Fn(&Poly, &Poly) -> f64,
    g: impl Fn(&Poly, &Poly) -> f64,
) -> (f64, f64) {
    let (mut bf, mut bg) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..runs {
        bf = bf.min(loop_us(pairs, &f));
        bg = bg.min(loop_us(pairs, &g));
    }
    (bf, bg)
}

fn route_name(r: Route) -> &'static str {
    match r {
        Route::Contour => "contour (f64)",
        Route::Far => "far: Lambert over a Gauss rule (f64)",
        Route::Mpfr => "MPFR closed form",
    }
}

/// The diameter of a polygon.
fn diameter(p: &[[f64; 3]]) -> f64 {
    let mut d: f64 = 0.0;
    for u in p {
        for v in p {
            d = d.max((0..3).map(|k| (u[k] - v[k]).powi(2)).sum::<f64>().sqrt());
        }
    }
    d
}

/// The distance between the two centroids over the larger diameter.
fn separation(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let c = |p: &[[f64; 3]]| -> [f64; 3] {
        std::array::from_fn(|k| p.iter().map(|v| v[k]).sum::<f64>() / p.len() as f64)
    };
    let (ca, cb) = (c(a), c(b));
    let d = (0..3).map(|k| (ca[k] - cb[k]).powi(2)).sum::<f64>().sqrt();
    d / diameter(a).max(diameter(b))
}

/// Write `dir/viewfactors.md` and its plot; returns the page's file name.
pub fn write_page(
    dir: &Path,
    quick: bool,
    progress: &mut dyn FnMut(&str),
) -> Result<String, String> {
    let t0 = Instant::now();
    let nodes = sa30::nodes();
    let mut md = String::new();
    let cmd = format!(
        "radcol report --page viewfactors --out {}{}",
        dir.display(),
        if quick { " --quick" } else { "" }
    );
    writeln!(md, "# Exact view factors between polygons\n").ok();
    writeln!(
        md,
        "Generated by `{cmd}` on {} (load {}).\n",
        machine_and_date(),
        super::perf_page::loadavg()
    )
    .ok();
    writeln!(
        md,
        "`radcol viewfactor --batch` (one pair per JSON line) and `radcol viewfactors SCENE` (a \
         scene's matrix) compute F_AB = (1/A_A) ∫_A ∫_B cos θ_a cos θ_b / (π r²) dB dA between \
         planar convex polygons, each clipped to the front of the other, by the contour form of \
         Stokes' theorem with one closed form per edge pair (Schröder & Hanrahan 1993, \
         Narayanaswamy 2015) and three f64 routes: the contour sum, Lambert's point-to-polygon \
         formula over a Gauss rule on one polygon when they are far apart, and the closed form \
         in MPFR when neither route's own error estimate is below 1e-13 relative \
         (src/viewfactor/mod.rs says how each is chosen). The baseline is pyviewfactor's rule \
         (pyviewfactor 1.1, `compute_viewfactor_sa30`: a fixed 30-point Gauss rule along one \
         polygon's edges, the inner edge integral in closed form), written in Rust from its \
         description (`radcol::verify::sa30`) and run on the same pairs in the same process.\n"
    )
    .ok();

    // 1. classical configurations
    progress("classical configurations");
    writeln!(md, "## Classical configurations\n").ok();
    writeln!(
        md,
        "Reference: the closed forms of the heat-transfer literature at 256 bits \
         (`radcol::verify::classical`: Howell's catalogue C-11 and C-14, Gross, Spindler & \
         Hahne 1981 (GSH) for offset parallel rectangles). F is F_AB, or A_A F_AB where the \
         reference is that (the offsets). Relative errors; 0 means the f64 value is the \
         reference's f64 rounding.\n"
    )
    .ok();
    writeln!(
        md,
        "| configuration | reference | radcol, relative error | route | pyviewfactor's rule (SA-30), relative error |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|---|").ok();
    let mut worst_classical: f64 = 0.0;
    let mut worst_sa30_classical: f64 = 0.0;
    for c in classical_cases() {
        let f = view_factors(&c.a, &c.b).map_err(|e| format!("{}: {e}", c.name))?;
        let got = if c.is_f { f.f_ab } else { f.exchange };
        let s = sa30::exchange(&c.a, &c.b, &nodes);
        let s = if c.is_f { s / f.area_a } else { s };
        let (e, es) = (rel(got, c.want), rel(s, c.want));
        worst_classical = worst_classical.max(e);
        worst_sa30_classical = worst_sa30_classical.max(es);
        writeln!(
            md,
            "| {} | {:.17} | {e:.1e} | {} | {es:.1e} |",
            c.name,
            c.want,
            route_name(f.route)
        )
        .ok();
    }
    writeln!(
        md,
        "\nWorst: radcol {worst_classical:.1e}, pyviewfactor's rule {worst_sa30_classical:.1e}.\n"
    )
    .ok();

    // 2. random pairs against 300 bits
    progress("random pairs");
    let n = if quick { 40 } else { 300 };
    let mut rng = SplitMix64::new(0x0f_ac_70_75);
    let mut pairs = Vec::with_capacity(n);
    for i in 0..n {
        let sides = (3 + i % 2, 3 + (i / 2) % 2);
        pairs.push(facing_pair(&mut rng, sides, (0.2, 3.0), (0.05, 20.0)));
    }
    // per route: count, worst error, sum of errors' logs for a geometric mean
    let routes = [Route::Contour, Route::Far, Route::Mpfr];
    let mut count = [0usize; 3];
    let mut worst = [0.0f64; 3];
    let mut worst_sa = [0.0f64; 3];
    let mut ours_pts = Vec::new();
    let mut sa_pts = Vec::new();
    for (a, b) in &pairs {
        let f = view_factors(a, b).map_err(|e| format!("random pair: {e}"))?;
        let Some(x) = at_300_bits(a, b) else {
            continue;
        };
        let r = routes.iter().position(|r| *r == f.route).unwrap_or(2);
        let e = rel(f.exchange, x);
        let es = rel(sa30::exchange(a, b, &nodes), x);
        count[r] += 1;
        worst[r] = worst[r].max(e);
        worst_sa[r] = worst_sa[r].max(es);
        let sep = separation(a, b);
        ours_pts.push((sep, e.max(FLOOR)));
        sa_pts.push((sep, es.max(FLOOR)));
    }
    writeln!(md, "## Random pairs against 300 bits\n").ok();
    writeln!(
        md,
        "{n} pairs (seed 0x0fac7075): A a triangle or quadrilateral inscribed in the unit circle \
         in z = 0, B one scaled 0.2–3, turned to a random orientation and moved off by \
         (±1, ±1, d), d log-uniform in 0.05–20, each wholly in front of the other. Reference: \
         the edge-pair closed form at 300 bits (`view_factors_at` on MPFR numbers), which \
         `tests/viewfactor.rs` checks against the classical forms above and against radcol's \
         collocation integral (eq. 84) integrated over the emitter.\n"
    )
    .ok();
    writeln!(
        md,
        "| route | pairs | radcol, worst relative error | SA-30 on the same pairs, worst |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|").ok();
    for (i, r) in routes.iter().enumerate() {
        if count[i] == 0 {
            continue;
        }
        writeln!(
            md,
            "| {} | {} | {:.1e} | {:.1e} |",
            route_name(*r),
            count[i],
            worst[i],
            worst_sa[i]
        )
        .ok();
    }
    let plot_name = "plots/viewfactor_error.svg";
    let plots = dir.join("plots");
    std::fs::create_dir_all(&plots)
        .map_err(|e| format!("cannot create {}: {e}", plots.display()))?;
    let curves: Vec<Curve> = vec![
        (
            "pyviewfactor's rule (SA-30)".into(),
            RGBColor(200, 60, 0),
            true,
            sa_pts,
        ),
        ("radcol (f64)".into(), RGBColor(0, 90, 200), true, ours_pts),
    ];
    plot_loglog(
        &dir.join(plot_name),
        "View factors of random pairs: error against 300 bits",
        (
            "centroid distance / larger diameter",
            "relative error (floor 1e-17)",
        ),
        ((0.02, 50.0), (FLOOR, 1.0)),
        &curves,
        &[(1e-13, RGBColor(0, 150, 0))],
        SeriesLabelPosition::UpperRight,
    )?;
    writeln!(
        md,
        "\n![error against distance]({plot_name})\n\nThe green line is 1e-13, the bound radcol's \
         routes are held to.\n"
    )
    .ok();

    // 3. cost
    progress("cost");
    let runs = if quick { 3 } else { 7 };
    let mut brng = SplitMix64::new(0x07e5_75e7);
    let bench_set: Vec<(Poly, Poly)> = (0..64)
        .map(|_| facing_pair(&mut brng, (3, 3), (0.5, 2.0), (0.5, 5.0)))
        .collect();
    let tri = (
        vec![[0.0, 0.0, 0.0], [1.0, 0.1, 0.0], [0.2, 0.9, 0.0]],
        vec![[0.1, 0.2, 1.0], [0.3, 1.1, 1.2], [1.2, 0.1, 0.9]],
    );
    let quad = (
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.1],
            [1.1, 1.0, 0.2],
            [0.1, 1.0, 0.1],
        ],
        vec![
            [0.2, -0.3, 1.0],
            [0.1, 0.9, 1.6],
            [1.1, 1.0, 1.4],
            [1.2, -0.2, 0.8],
        ],
    );
    let ours = |a: &Poly, b: &Poly| view_factors(a, b).map_or(0.0, |f| f.f_ab);
    let theirs = |a: &Poly, b: &Poly| sa30::exchange(a, b, &nodes);
    writeln!(md, "## Cost per pair\n").ok();
    writeln!(
        md,
        "Best of {runs} loops over each set on the calling thread, the two alternated, µs per pair: radcol's \
         `view_factors` (f64, with whatever MPFR fallback it takes) and the SA-30 rule in the \
         same run. The random set is `benches/viewfactor.rs`'s (64 triangle pairs, seed \
         0x07e575e7: B scaled 0.5–2, d log-uniform in 0.5–5); the bench also times \
         pyviewfactor's own numba kernel (`RADCOL_PYTHON=python3 cargo bench --bench \
         viewfactor`), which the issue measured at about 12 µs per triangle pair and 23 µs per \
         quadrilateral pair.\n"
    )
    .ok();
    writeln!(
        md,
        "| pairs | radcol µs per pair | SA-30 µs per pair | radcol's speed-up |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|").ok();
    let reps = |p: &(Poly, Poly), k: usize| vec![p.clone(); k];
    for (name, set) in [
        ("the bench's triangle pair".to_string(), reps(&tri, 2000)),
        (
            "the bench's quadrilateral pair".to_string(),
            reps(&quad, 2000),
        ),
        (
            "the bench's 64 random triangle pairs, all".to_string(),
            bench_set.clone(),
        ),
    ] {
        let (o, t) = us_per_pair(&set, runs, ours, theirs);
        writeln!(md, "| {name} | {o:.2} | {t:.2} | {:.2}× |", t / o).ok();
    }
    for r in routes {
        let sub: Vec<(Poly, Poly)> = bench_set
            .iter()
            .filter(|(a, b)| view_factors(a, b).is_ok_and(|f| f.route == r))
            .cloned()
            .collect();
        if sub.is_empty() {
            continue;
        }
        let (o, t) = us_per_pair(&sub, runs, ours, theirs);
        writeln!(
            md,
            "| … the {} of them on the {} route | {o:.2} | {t:.2} | {:.2}× |",
            sub.len(),
            route_name(r),
            t / o
        )
        .ok();
    }
    writeln!(md, "\nThe page took {:.0} s.", t0.elapsed().as_secs_f64()).ok();
    let page = dir.join("viewfactors.md");
    std::fs::write(&page, md).map_err(|e| format!("cannot write {}: {e}", page.display()))?;
    Ok("viewfactors.md".into())
}

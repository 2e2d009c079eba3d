//! `radcol report`: regenerate the accuracy pages in `docs/` — Markdown with tables and SVG
//! plots (plotters, SVG backend only), each page saying the command that made it and the
//! machine it ran on.
//!
//! Pages: `docs/accuracy.md` (reference table, random sweep per region, error against z per
//! position, error against aspect ratio, cost per evaluation against error), `docs/tables.md`
//! ([`tables`]), `docs/sweep.md` ([`sweep_page`]: the deterministic all-kernel, all-method sweep,
//! error against z, against aspect ratio and against run time), and whatever
//! [`extra_pages`] adds (Tables 3–6, built elsewhere), and `docs/performance.md`
//! ([`perf_page`]: cost per pair and the solve at scale; it alone: `radcol report --page
//! performance`), and `docs/hunt.md` ([`hunt_page`]: the worst-case hunter's worst finds; it
//! alone: `radcol report --page hunt`), and `docs/viewfactors.md` ([`vf_page`]: the exact view
//! factors against the classical closed forms, 300 bits and pyviewfactor's rule; it alone:
//! `radcol report --page viewfactors`).

pub mod hunt_page;
pub mod perf_page;
pub mod solve_page;
pub mod sweep_page;
pub mod tables;
pub mod vf_page;

use super::reference;
use super::sweep::{self, REGIONS};
use crate::kernels::{self, Form, Query};
use crate::precision::{Precision, Real, rel_err};
use crate::verify::hquad::h_semi_analytic;
use plotters::prelude::*;
use rug::Float;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

pub(crate) const FLOOR: f64 = 1e-17;

fn mp(v: f64) -> Float {
    <Float as Real>::from_f64(v)
}

/// Relative errors (stable, paper) of the four moments at one input, against 256 bits.
fn errors_at(a: f64, b: f64, x: f64, y: f64, z: f64) -> [(f64, Option<f64>); 4] {
    let _g = Precision::set(256);
    let want = kernels::moments(&Query::new(mp(a), mp(b), mp(x), mp(y), mp(z)), Form::Stable)
        .expect("valid");
    let q = Query::new(a, b, x, y, z);
    let st = kernels::moments(&q, Form::Stable).expect("valid");
    let pp = kernels::moments(&q, Form::Paper).ok();
    let mut out = [(0.0, None); 4];
    for (i, (m, n)) in sweep::KERNELS.iter().enumerate() {
        let w = want.get(*m, *n).expect("kernel");
        let e = |v: f64| {
            if v.is_finite() {
                rel_err(&mp(v), w).max(FLOOR)
            } else {
                1.0
            }
        };
        out[i] = (
            e(*st.get(*m, *n).expect("kernel")),
            pp.as_ref().map(|p| e(*p.get(*m, *n).expect("kernel"))),
        );
    }
    out
}

/// (a, b, x, y, z).
type Input = (f64, f64, f64, f64, f64);

/// Positions around the triangle (a, b) = (2, 1) for the error-against-z study.
pub const POSITIONS: [(&str, f64, f64); 7] = [
    ("centroid", 4.0 / 3.0, 1.0 / 3.0),
    ("near edge (1e-3 inside)", 1.0, 1e-3),
    ("on edge", 1.0, 0.0),
    ("vertex (0,0)", 0.0, 0.0),
    ("edge extension", 3.0, 0.0),
    ("outside (3,-1)", 3.0, -1.0),
    ("far (30,12)", 30.0, 12.0),
];

pub(crate) const COLORS: [RGBColor; 7] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

pub(crate) fn logspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

pub(crate) type Curve = (String, RGBColor, bool, Vec<(f64, f64)>);

pub(crate) fn plot(
    path: &Path,
    title: &str,
    xdesc: &str,
    xr: (f64, f64),
    curves: &[Curve],
) -> Result<(), String> {
    plot_y(path, title, xdesc, "relative error vs 256-bit", xr, curves)
}

/// [`plot`] with a y-axis label of its own (log–log, y from 1e-17 to 10, the 1e-8 and 1e-14
/// levels drawn).
pub(crate) fn plot_y(
    path: &Path,
    title: &str,
    xdesc: &str,
    ydesc: &str,
    xr: (f64, f64),
    curves: &[Curve],
) -> Result<(), String> {
    let levels = [(1e-8, RGBColor(200, 0, 0)), (1e-14, RGBColor(0, 150, 0))];
    plot_loglog(
        path,
        title,
        (xdesc, ydesc),
        (xr, (FLOOR, 10.0)),
        curves,
        &levels,
        SeriesLabelPosition::UpperRight,
    )
}

/// A log–log SVG plot: curves drawn as lines (or dots), horizontal reference `levels`.
pub(crate) fn plot_loglog(
    path: &Path,
    title: &str,
    (xdesc, ydesc): (&str, &str),
    (xr, yr): ((f64, f64), (f64, f64)),
    curves: &[Curve],
    levels: &[(f64, RGBColor)],
    legend: SeriesLabelPosition,
) -> Result<(), String> {
    let root = SVGBackend::new(path, (760, 460)).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())
        .map_err(|e| err(&e))?;
    ch.configure_mesh()
        .x_desc(xdesc)
        .y_desc(ydesc)
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(|e| err(&e))?;
    for (label, color, dots, pts) in curves {
        let c = *color;
        if *dots {
            ch.draw_series(pts.iter().map(|p| Circle::new(*p, 3, c.filled())))
                .map_err(|e| err(&e))?
                .label(label.clone())
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
        } else {
            ch.draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                .map_err(|e| err(&e))?
                .label(label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
    }
    for (lvl, col) in levels {
        ch.draw_series(LineSeries::new([(xr.0, *lvl), (xr.1, *lvl)], col.mix(0.4)))
            .map_err(|e| err(&e))?;
    }
    ch.configure_series_labels()
        .position(legend)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 11))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

pub(crate) fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!(
        "{cpu}, {cores} cores, {} {}",
        std::env::consts::OS,
        std::env::consts::ARCH
    )
}

fn ns_per_eval(mut f: impl FnMut(usize)) -> f64 {
    let n = 2000;
    f(0);
    let t = Instant::now();
    for i in 0..n {
        f(i);
    }
    t.elapsed().as_secs_f64() * 1e9 / n as f64
}

/// The steps of [`write()`], in order: each is announced to its `progress` callback.
pub const STEPS: [&str; 23] = [
    "reference table",
    "random sweep",
    "higher moments",
    "error against z",
    "thin triangles",
    "cost",
    "tables 1-2",
    "sweep",
    "assembly",
    "sweep plots",
    "table 3",
    "table 4",
    "table 5",
    "table 6",
    "solution plots",
    "visibility",
    "degree 1, table 3",
    "degree 1, table 4",
    "degree 1, table 5",
    "degree 1, table 6",
    "performance",
    "hunt",
    "view factors",
];

/// Write docs/accuracy.md and its plots under `dir`; `progress` gets a message per step.
/// Write every page under `dir` (`quick`: the sweep page on the reduced grid and kernels);
/// returns the page file names. `progress` gets a message per step.
pub fn write(
    dir: &Path,
    points_per_region: usize,
    quick: bool,
    mut progress: impl FnMut(&str),
) -> Result<Vec<String>, String> {
    let plots = dir.join("plots");
    std::fs::create_dir_all(&plots)
        .map_err(|e| format!("cannot create {}: {e}", plots.display()))?;
    let t0 = Instant::now();
    let mut md = String::new();
    let cmd = format!(
        "radcol report --out {} --points {points_per_region}",
        dir.display()
    );
    writeln!(md, "# Accuracy of the H functions\n").ok();
    writeln!(
        md,
        "Generated by `{cmd}` on {} (radcol {}).\n",
        machine(),
        env!("CARGO_PKG_VERSION")
    )
    .ok();
    writeln!(
        md,
        "Every error below is the relative error of an f64 result against radcol's 256-bit closed form, \
         which is itself confirmed by the 256-bit quadrature (tests/reference.rs: ≥ 60 digits on every \
         reference case) and by identities (tests/properties.rs). ulps are units in the last place of the \
         true value.\n"
    )
    .ok();

    progress("reference table");
    let checks = reference::check_reference(&reference::shipped());
    writeln!(md, "## Reference table (`reference/h4.tsv`)\n").ok();
    writeln!(md, "{} values on {} hand-picked adversarial cases (z = 1e-12 inside and outside, edges, vertices, edge extensions, thin triangles b/a = 1e-6, offsets 1e4, z up to 1e4).\n", checks.len(), checks.len() / 4).ok();
    writeln!(md, "| kernel | stable f64: worst rel. error | worst ulps | at | paper f64: worst rel. error | at |").ok();
    writeln!(md, "|---|---|---|---|---|---|").ok();
    for (m, n) in sweep::KERNELS {
        let k = sweep::kernel_name(m, n);
        let rows: Vec<_> = checks.iter().filter(|c| c.kernel == k).collect();
        let ws = rows
            .iter()
            .max_by(|a, b| a.stable_rel_err.total_cmp(&b.stable_rel_err))
            .expect("rows");
        let wu = rows.iter().map(|r| r.stable_ulps).fold(0.0, f64::max);
        let wp = rows
            .iter()
            .max_by(|a, b| {
                a.paper_rel_err
                    .unwrap_or(0.0)
                    .total_cmp(&b.paper_rel_err.unwrap_or(0.0))
            })
            .expect("rows");
        writeln!(
            md,
            "| {k} | {:.2e} | {:.1} | {} | {:.2e} | {} |",
            ws.stable_rel_err,
            wu,
            ws.id,
            wp.paper_rel_err.unwrap_or(f64::NAN),
            wp.id
        )
        .ok();
    }

    progress("random sweep");
    writeln!(
        md,
        "\n## Random sweep ({points_per_region} points per region, seed 0x5eed + region index)\n"
    )
    .ok();
    writeln!(md, "z log-uniform in [1e-12·a, 1e3·a] (1/8 of the off-triangle points at z = 0), a in [0.1, 10], b/a in [0.05, 20] (thin: [1e-6, 1e-2]).\n").ok();
    writeln!(md, "| region | kernel | stable: worst rel. error | ulps | median | paper: worst rel. error | worst stable case (a, b, x, y, z) |").ok();
    writeln!(md, "|---|---|---|---|---|---|---|").ok();
    for (i, r) in REGIONS.iter().enumerate() {
        let st = sweep::sweep(points_per_region, 0x5eed + i as u64, &[*r]);
        for (m, n) in sweep::KERNELS {
            let k = sweep::kernel_name(m, n);
            let s = st
                .iter()
                .find(|s| s.kernel == k && s.method == "stable-f64")
                .expect("stat");
            let p = st
                .iter()
                .find(|s| s.kernel == k && s.method == "paper-f64")
                .expect("stat");
            let c = s
                .worst_case
                .map(|c| format!("({:e}, {:e}, {:e}, {:e}, {:e})", c.a, c.b, c.x, c.y, c.z))
                .unwrap_or_default();
            writeln!(
                md,
                "| {r:?} | {k} | {:.2e} | {:.1} | {:.1e} | {:.2e} | {c} |",
                s.worst_rel_err, s.worst_ulps, s.median_rel_err, p.worst_rel_err
            )
            .ok();
        }
    }

    let split = sweep::region_split(points_per_region, 0xacc0);
    writeln!(md, "\n### The former hard region\n").ok();
    writeln!(
        md,
        "`radcol::verify::sweep::in_hard_region`: P outside a thin-ish triangle (diam/width > 3.5, \
         width = 2·area/diam) within two widths of its bounding box, where the closed form's long \
         edges cancel (by up to ~1/angle beside a small-angle vertex). Since the Gauss panel engine \
         (src/kernels/panels.rs) takes over where the edge sum is ill-conditioned, this region is \
         measured separately only to show it is no longer special. Over {} values \
         ({points_per_region} points per region, seed 0xacc0, all four kernels): {} lie in the region, \
         {} of them above 1e-14, worst {:.2e} at {:?}; everywhere else the worst is {:.2e} at {:?}. \
         tests/sweep.rs asserts 1e-14 in both.\n",
        split.samples,
        split.in_region,
        split.in_region_over_1e14,
        split.worst_in_region,
        split.worst_in_region_case,
        split.worst_elsewhere,
        split.worst_elsewhere_case
    )
    .ok();

    progress("higher moments");
    writeln!(md, "\n## Higher moments: H_{{m,n,4}} (m+n ≤ 4, by Lemma 4.2) and H_{{m,n,2}} (m+n ≤ 2, via Li₂)\n").ok();
    let n_hi = (points_per_region / 40).max(50);
    writeln!(
        md,
        "f64 against 256 bits on the inputs of the reference cases and on {n_hi} random points per region \
         (same regions as above). The 256-bit values are checked against quadrature in tests/h2.rs and \
         tests/recursion.rs.\n"
    )
    .ok();
    writeln!(
        md,
        "| kernel | values | worst relative error | at (a, b, x, y, z) |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|").ok();
    for (m, n, p) in reference::higher_kernels() {
        let mut inputs: Vec<Input> = reference::cases()
            .iter()
            .map(|c| (c.a, c.b, c.x, c.y, c.z))
            .collect();
        let mut rng =
            super::rng::SplitMix64::new(0x41 + u64::from(p) * 16 + u64::from(m) * 4 + u64::from(n));
        for r in REGIONS {
            for _ in 0..n_hi {
                let c = sweep::sample(r, &mut rng);
                inputs.push((c.a, c.b, c.x, c.y, c.z));
            }
        }
        let errs: Vec<(f64, Input)> = {
            use rayon::prelude::*;
            inputs
                .par_iter()
                .filter_map(|&(a, b, x, y, z)| {
                    let _g = Precision::set(256);
                    let want = kernels::h(
                        m,
                        n,
                        p,
                        &Query::new(mp(a), mp(b), mp(x), mp(y), mp(z)),
                        Form::Stable,
                    )
                    .ok()?;
                    let got = kernels::h(m, n, p, &Query::new(a, b, x, y, z), Form::Stable).ok()?;
                    Some((rel_err(&mp(got), &want), (a, b, x, y, z)))
                })
                .collect()
        };
        let w = errs
            .iter()
            .copied()
            .fold((0.0, (0.0, 0.0, 0.0, 0.0, 0.0)), |acc, e| {
                if e.0 > acc.0 { e } else { acc }
            });
        writeln!(
            md,
            "| H_{m}_{n}_{p} | {} | {:.2e} | {:?} |",
            errs.len(),
            w.0,
            w.1
        )
        .ok();
    }

    progress("error against z");
    writeln!(
        md,
        "\n## Error against z, by position (triangle a = 2, b = 1)\n"
    )
    .ok();
    writeln!(
        md,
        "Lines: stable form; dots: paper form. Red line 1e-8, green line 1e-14.\n"
    )
    .ok();
    let zs = logspace(-14.0, 4.0, 73);
    let mut crossing = Vec::new();
    for (ki, (m, n)) in sweep::KERNELS.iter().enumerate() {
        let mut curves = Vec::new();
        for (pi, (name, x, y)) in POSITIONS.iter().enumerate() {
            let mut st = Vec::new();
            let mut pp = Vec::new();
            for &z in &zs {
                let e = errors_at(2.0, 1.0, *x, *y, z)[ki];
                st.push((z, e.0));
                if let Some(p) = e.1 {
                    pp.push((z, p));
                }
            }
            // largest z at which the paper form is worse than 1e-8
            let cross = pp
                .iter()
                .filter(|p| p.1 > 1e-8)
                .map(|p| p.0)
                .fold(None, |acc: Option<f64>, z| {
                    Some(acc.map_or(z, |a| a.max(z)))
                });
            crossing.push((
                sweep::kernel_name(*m, *n),
                name.to_string(),
                cross,
                st.iter().map(|p| p.1).fold(0.0, f64::max),
            ));
            curves.push((format!("{name} stable"), COLORS[pi], false, st));
            curves.push((format!("{name} paper"), COLORS[pi], true, pp));
        }
        let file = format!("error-vs-z-{}.svg", sweep::kernel_name(*m, *n));
        plot(
            &plots.join(&file),
            &format!(
                "{}: f64 relative error against z",
                sweep::kernel_name(*m, *n)
            ),
            "z",
            (1e-14, 1e4),
            &curves,
        )?;
        writeln!(md, "![{}](plots/{file})\n", sweep::kernel_name(*m, *n)).ok();
    }
    writeln!(md, "Where the paper form passes 1e-8 (the largest z on the grid at which its error exceeds 1e-8), against the stable form's worst error on the same grid:\n").ok();
    writeln!(md, "| kernel | position | largest grid z with paper error > 1e-8 | stable worst over z ∈ [1e-14, 1e4] |").ok();
    writeln!(md, "|---|---|---|---|").ok();
    for (k, pos, c, sw) in &crossing {
        let c = c.map_or("never".to_string(), |z| format!("{z:.1e}"));
        writeln!(md, "| {k} | {pos} | {c} | {sw:.1e} |").ok();
    }

    progress("thin triangles");
    writeln!(
        md,
        "\n## Error against aspect ratio (thin triangles a = 1, b = ratio)\n"
    )
    .ok();
    let ratios = logspace(-8.0, 0.0, 33);
    let thin_pos: [(&str, f64, f64, f64); 4] = [
        ("above the middle, z = 10b", 0.5, 0.25, 10.0),
        ("above the middle, z = b/10", 0.5, 0.25, 0.1),
        ("beside, 0.1 away", 0.5, -0.1, 0.0),
        ("beyond the tip", -0.05, 0.0, 0.0),
    ];
    let mut curves = Vec::new();
    for (pi, (name, x, yf, zf)) in thin_pos.iter().enumerate() {
        let mut st = Vec::new();
        let mut pp = Vec::new();
        for &r in &ratios {
            // y scales with b for the "above" points; z = zf·b, or 1e-3 for the side points
            let (y, z) = if *zf > 0.0 {
                (yf * r, zf * r)
            } else {
                (*yf, 1e-3)
            };
            let e = errors_at(1.0, r, *x, y, z)[0];
            st.push((r, e.0));
            if let Some(p) = e.1 {
                pp.push((r, p));
            }
        }
        curves.push((format!("{name} stable"), COLORS[pi], false, st));
        curves.push((format!("{name} paper"), COLORS[pi], true, pp));
    }
    plot(
        &plots.join("error-vs-aspect-H_0_0_4.svg"),
        "H_0_0_4: f64 relative error against aspect ratio b/a",
        "b/a",
        (1e-8, 1.0),
        &curves,
    )?;
    writeln!(md, "![aspect](plots/error-vs-aspect-H_0_0_4.svg)\n").ok();

    progress("cost");
    writeln!(md, "## Cost per evaluation against error\n").ok();
    writeln!(md, "Measured in this run (ns per call, single thread, {} calls each; machines are noisy: compare rows, not runs). Point: a = 2, b = 1, (x, y, z) = (3, −1, 1e-9), outside; error relative to 256 bits.\n", 2000).ok();
    writeln!(md, "| method | ns per H_0_0_4 | relative error |").ok();
    writeln!(md, "|---|---|---|").ok();
    let q = Query::new(2.0, 1.0, 3.0, -1.0, 1e-9);
    let want = {
        let _g = Precision::set(256);
        kernels::h00(
            &Query::new(mp(2.0), mp(1.0), mp(3.0), mp(-1.0), mp(1e-9)),
            Form::Stable,
        )
        .expect("valid")
    };
    let mut row = |name: &str, ns: f64, v: f64| {
        let _g = Precision::set(256);
        writeln!(md, "| {name} | {ns:.0} | {:.1e} |", rel_err(&mp(v), &want)).ok();
    };
    let v = kernels::h00(&q, Form::Stable).expect("valid");
    row(
        "stable closed form, f64",
        ns_per_eval(|_| {
            std::hint::black_box(kernels::h00(std::hint::black_box(&q), Form::Stable).ok());
        }),
        v,
    );
    let v = kernels::h00(&q, Form::Paper).expect("valid");
    row(
        "paper form, f64",
        ns_per_eval(|_| {
            std::hint::black_box(kernels::h00(std::hint::black_box(&q), Form::Paper).ok());
        }),
        v,
    );
    for tol in [1e-6, 1e-10, 1e-14] {
        let v = h_semi_analytic(0, 0, &q, &tol).expect("valid").value;
        let ns = ns_per_eval(|_| {
            std::hint::black_box(h_semi_analytic(0, 0, std::hint::black_box(&q), &tol).ok());
        });
        row(
            &format!("adaptive quadrature (inner analytic), f64, tol {tol:.0e}"),
            ns,
            v,
        );
    }
    for bits in [64u32, 128, 256] {
        let _g = Precision::set(bits);
        let qm = Query::new(mp(2.0), mp(1.0), mp(3.0), mp(-1.0), mp(1e-9));
        let v = kernels::h00(&qm, Form::Stable).expect("valid").to_f64();
        let ns = ns_per_eval(|_| {
            std::hint::black_box(kernels::h00(std::hint::black_box(&qm), Form::Stable).ok());
        });
        drop(_g);
        row(&format!("stable closed form, MPFR {bits} bits"), ns, v);
    }

    writeln!(
        md,
        "\n(report generated in {:.0} s)",
        t0.elapsed().as_secs_f64()
    )
    .ok();
    let page = dir.join("accuracy.md");
    std::fs::write(&page, md).map_err(|e| format!("cannot write {}: {e}", page.display()))?;

    progress("tables 1-2");
    let page = dir.join("tables.md");
    std::fs::write(&page, tables::tables_page(dir))
        .map_err(|e| format!("cannot write {}: {e}", page.display()))?;
    let mut pages = vec!["accuracy.md".to_string(), "tables.md".to_string()];
    progress("sweep");
    let kernels = if quick {
        crate::verify::methods::quick_kernels()
    } else {
        crate::verify::methods::all_kernels()
    };
    pages.push(sweep_page::write_page(dir, &kernels, quick, &mut progress)?);
    extra_pages(dir, quick, &mut pages, &mut progress)?;
    progress("performance");
    let exe = perf_page::radcol_exe();
    pages.push(perf_page::write_page(
        dir,
        exe.as_deref(),
        quick,
        &mut |_| {},
    )?);
    pages.push(hunt_page::write_page(dir, quick, &mut progress)?);
    progress("view factors");
    pages.push(vf_page::write_page(dir, quick, &mut |_| {})?);
    Ok(pages)
}

/// The pages of the radiosity solutions: Tables 3–6 (docs/solutions.md) and degree-1
/// collocation (docs/degree1.md).
pub fn extra_pages(
    dir: &Path,
    quick: bool,
    pages: &mut Vec<String>,
    progress: &mut dyn FnMut(&str),
) -> Result<(), String> {
    pages.extend(solve_page::write_pages(dir, quick, progress)?);
    Ok(())
}

/// `uname -a`-like machine line and the UTC date, for page headers.
pub(crate) fn machine_and_date() -> String {
    let rd = |p: &str| {
        std::fs::read_to_string(p)
            .map(|s| s.trim().to_string())
            .unwrap_or_default()
    };
    let date = std::process::Command::new("date")
        .args(["-u", "+%Y-%m-%d %H:%M UTC"])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown date".into());
    format!(
        "{} (kernel {} {} {}), {date}",
        machine(),
        rd("/proc/sys/kernel/ostype"),
        rd("/proc/sys/kernel/osrelease"),
        rd("/proc/sys/kernel/version")
    )
}

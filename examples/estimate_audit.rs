//! Audit of the f64 closed forms' running error estimate (`kernels::recursion::Estimate`)
//! against their actual error (256-bit MPFR closed forms with guard bits, `kernels::h4_table`
//! and `kernels::moments2` on MPFR numbers), per kernel of the per-value entry points that
//! test the estimate (H_{m,n,4} with m or n > 1, H_{m,n,2} with m + n ≥ 1).
//!
//! The same arithmetic as `dispatch::h4_one` / `moment2_checked_one`, on the query the f64
//! route sees (normalised by `scale::f64_query`, exact), and only at points that reach the
//! closed forms (not far, not the needle route). For each kernel it prints the points that
//! reach the estimate, those that leave (per-value estimate > ONE_TOL and the table's worst >
//! F64_TOL), the worst error/estimate ratio, the worst actual error of the leavers and of the
//! kept, and how many of the leavers' actual errors are below 5e-15.
//!
//! `cargo run --release --example estimate_audit -- N [SEED]`: N per sweep region (default
//! 200), plus as many needles from the small-angle tip, the grid's families and N hunt starts.
//! `AUDIT_WORST=k` lists the k highest ratios per kernel (among estimates above ONE_TOL / 2);
//! `AUDIT_BENCH=1` with `N = 64`, `SEED = 49239` (0xc057) takes the cost benches' queries alone.
//! `estimate_audit pt a b x y z` breaks one point down instead (see [`point`]), `estimate_audit
//! j01 a b x y z` splits J₀₁'s error into its sums' rounding and its terms' (see [`j01`]).

use radcol::kernels::edges::Edges;
use radcol::kernels::farfield::{self, Route};
use radcol::kernels::h2::moments2_closed_parts;
use radcol::kernels::recursion::{
    Estimate, F64_TOL, Need, Order, edge_moments_from, f64_error_estimates_from, h4_table_from,
    worst_relative,
};
use radcol::kernels::table::{idx, table_len};
use radcol::kernels::{self, Query, needle, scale, stable};
use radcol::precision::{Precision, Real};
use radcol::verify::methods::{Case, Kernel};
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};
use rug::Float;

const ONE_TOL: f64 = F64_TOL / 2.0;

fn reference(q: &Query<f64>) -> (Vec<Float>, Vec<Float>) {
    let _g = Precision::set(256);
    let f = |v: f64| <Float as Real>::from_f64(v);
    let qq = Query::new(f(q.a), f(q.b), f(q.x), f(q.y), f(q.z));
    let v4 = kernels::h4_table(&qq, 4).expect("a 256-bit value");
    let v2 = kernels::moments2(&qq).expect("a 256-bit value");
    (v4, v2)
}

fn rel(got: f64, want: &Float) -> f64 {
    let _g = Precision::set(256);
    ((Float::with_val(256, got) - want).abs() / want.clone().abs()).to_f64()
}

/// Whether f64 reaches the closed forms' estimate at q (normalised) for weight power p.
fn reaches(q: &Query<f64>, p: u32) -> bool {
    if farfield::geometric_route(q) != Route::ClosedForm {
        return false;
    }
    !(farfield::far_ratio(q).is_none() && needle::first_panels_fit(q, p))
}

#[derive(Default, Clone)]
struct Stat {
    reached: usize,
    leave: usize,
    leave_ok: usize,
    worst_ratio: f64,
    worst_leave_err: f64,
    worst_kept_err: f64,
    worst: Vec<(f64, f64, f64, String)>,
    over_half: usize,
    /// worst ratio among estimates above ONE_TOL / 2 (where the decision is made)
    worst_ratio_hi: f64,
    /// leavers whose actual error is below ONE_TOL / 2 (an estimate at ratio 0.5 would keep them)
    leave_ideal_keep: usize,
    /// leavers whose actual error is above F64_TOL (no estimate may keep them)
    leave_must: usize,
    /// list the worst ratios at every estimate, not only above ONE_TOL / 2 (the base
    /// H_{0,0,4}, whose share enters every estimate above it)
    list_all: bool,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("pt") {
        let v: Vec<f64> = args[2..7]
            .iter()
            .map(|s| s.parse().expect("a number"))
            .collect();
        point(&Query::new(v[0], v[1], v[2], v[3], v[4]));
        return;
    }
    if args.get(1).map(String::as_str) == Some("j01") {
        let v: Vec<f64> = args[2..7]
            .iter()
            .map(|s| s.parse().expect("a number"))
            .collect();
        j01(&Query::new(v[0], v[1], v[2], v[3], v[4]));
        return;
    }
    let per: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(200);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0xa0d1);
    let nworst: usize = std::env::var("AUDIT_WORST")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    // `AUDIT_BENCH=1`: the sweep regions and needles alone (with seed 0xc057 and N = 64, the
    // query set of benches/h_cost.rs and benches/h_median.rs)
    let bench_only = std::env::var("AUDIT_BENCH").is_ok_and(|v| v == "1");
    let mut qs: Vec<(String, Query<f64>)> = Vec::new();
    for (ri, &region) in REGIONS.iter().enumerate() {
        let mut rng = SplitMix64::new(seed + ri as u64);
        for _ in 0..per {
            let c = sample(region, &mut rng);
            qs.push((format!("{region:?}"), Query::new(c.a, c.b, c.x, c.y, c.z)));
        }
    }
    let mut rng = SplitMix64::new(if bench_only { 0xc057 + 99 } else { seed + 99 });
    for _ in 0..per {
        let a = rng.log_range(1e4, 1e14);
        let b = rng.log_range(1.0, 100.0);
        let x = rng.range(-4.0, 4.0);
        let y = rng.range(-4.0, 4.0);
        let z = rng.log_range(1e-6, 1.0);
        qs.push(("needle-tip".into(), Query::new(a, b, x, y, z)));
    }
    for c in radcol::verify::grid::h_cases(false)
        .into_iter()
        .filter(|_| !bench_only)
    {
        qs.push((
            c.meta.family.to_string(),
            Query::new(c.a, c.b, c.x, c.y, c.z),
        ));
    }
    let hunt_n = if bench_only { 0 } else { per };
    for (_, c) in radcol::verify::hunt::random_starts(Kernel::H { m: 2, n: 2, p: 4 }, hunt_n, seed)
    {
        if let Case::H(h) = c {
            qs.push(("hunt".into(), Query::new(h.a, h.b, h.x, h.y, h.z)));
        }
    }
    qs.retain(|(_, q)| q.validate().is_ok());
    let k4: Vec<(u32, u32)> = (2..=4u32)
        .flat_map(|d| (0..=d).map(move |n| (d - n, n)))
        .filter(|&(m, n)| m > 1 || n > 1)
        .collect();
    let k2: Vec<(u32, u32)> = vec![(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
    let mut st4 = vec![Stat::default(); k4.len()];
    let mut st2 = vec![Stat::default(); k2.len()];
    // the recursion's base H_{0,0,4} (stable::h00, unrefined) against its share e4[0]
    let mut st00 = Stat {
        list_all: true,
        ..Stat::default()
    };
    let mut total = 0usize;
    let mut js: [(f64, String); 6] = std::array::from_fn(|_| (0.0, String::new()));
    let mut jhist = [[0usize; 8]; 5];
    let _ = &mut jhist;
    for (fam, q0) in &qs {
        let q = scale::f64_query(q0);
        let (r4, r2) = (reaches(&q, 4), reaches(&q, 2));
        if !r4 && !r2 {
            continue;
        }
        total += 1;
        let (ref4, ref2) = reference(&q);
        let e = Edges::new(&q);
        let em = edge_moments_from(&e, &q);
        let l0 = em.each_ref().map(|m| m.l[0]);
        let (h2, mag0, logs) = moments2_closed_parts(&e, &q, &l0);
        let label = format!(
            "{fam} a={:e} b={:e} x={:e} y={:e} z={:e}",
            q0.a, q0.b, q0.x, q0.y, q0.z
        );
        if r2 {
            // the p = 2 estimate once, for the J parts' statistics and the decision alike
            let (e2, _) = f64_error_estimates_from(
                &q,
                &e,
                &em,
                mag0,
                0.0,
                &h2,
                &[0.0],
                0,
                Need::All,
                Some(&logs),
            );
            jstat(&q, &h2, mag0, &ref2, &e2, &mut js, &label);
            let tw = worst_relative(&h2, &e2);
            for (s, &(m, n)) in st2.iter_mut().zip(&k2) {
                let i = idx(m, n);
                if !h2[i].is_finite() || h2[i] == 0.0 {
                    continue;
                }
                s.reached += 1;
                let est = e2[i] / h2[i].abs();
                let err = rel(h2[i], &ref2[i]);
                let leaves = est > ONE_TOL && tw > F64_TOL;
                record(s, err, est, leaves, &label, nworst);
            }
        }
        if r4 {
            let (h00, mag00) = stable::h00_and_magnitude_with(&e, &q, Some(&l0));
            let est = Estimate::new(&q, &e, &em, mag0, &h2, Some(&logs));
            let h4all = h4_table_from(&q, 4, Order::XiFirst, &h2, &em, h00, Need::All);
            if h00.is_finite() && h00 != 0.0 {
                let e00 = est.e4(&h2, &h4all, mag00, 0, Need::All)[0];
                st00.reached += 1;
                record(
                    &mut st00,
                    rel(h00, &ref4[0]),
                    e00 / h00.abs(),
                    false,
                    &label,
                    nworst,
                );
            }
            for (s, &(m, n)) in st4.iter_mut().zip(&k4) {
                let deg = m + n;
                let h4 = h4_table_from(&q, deg, Order::XiFirst, &h2, &em, h00, Need::All);
                let e4 = est.e4(&h2, &h4, mag00, deg, Need::All);
                let i = idx(m, n);
                debug_assert_eq!(h4[i], h4all[i]);
                if !h4[i].is_finite() || h4[i] == 0.0 || !e4[i].is_finite() {
                    continue;
                }
                s.reached += 1;
                let r = e4[i] / h4[i].abs();
                let tw = worst_relative(&h4[..table_len(deg)], &e4[..table_len(deg)]);
                let err = rel(h4[i], &ref4[i]);
                let leaves = r > ONE_TOL && tw > F64_TOL;
                record(s, err, r, leaves, &label, nworst);
            }
        }
    }
    for (k, (r, l)) in ["H002", "J10", "J01", "J11", "J20", "J02"].iter().zip(&js) {
        println!("{k}: worst |err| / (its estimate's magnitude, U units per unit) {r:.3}  {l}");
    }
    println!(
        "{} queries, {total} reach the closed forms' estimate",
        qs.len()
    );
    println!(
        "kernel     reached  leave  leave(err<5e-15)  worst err/est  >0.5  worst err leaving  worst err kept  | ratio(est>2.5e-15)  leave(err<2.5e-15)  leave(err>1e-14)"
    );
    let show = |name: String, s: &Stat| {
        println!(
            "{name:10} {:7} {:6} {:9} {:>18.3e} {:5} {:>14.3e} {:>14.3e}  | {:.3} {:6} {:6}",
            s.reached,
            s.leave,
            s.leave_ok,
            s.worst_ratio,
            s.over_half,
            s.worst_leave_err,
            s.worst_kept_err,
            s.worst_ratio_hi,
            s.leave_ideal_keep,
            s.leave_must
        );
        for (r, err, est, l) in &s.worst {
            println!("    ratio {r:.3e} err {err:.3e} est {est:.3e}  {l}");
        }
    };
    show("H_0_0_4*".into(), &st00);
    for (s, &(m, n)) in st4.iter().zip(&k4) {
        show(format!("H_{m}_{n}_4"), s);
    }
    for (s, &(m, n)) in st2.iter().zip(&k2) {
        show(format!("H_{m}_{n}_2"), s);
    }
}

fn record(s: &mut Stat, err: f64, est: f64, leaves: bool, label: &str, nworst: usize) {
    let r = if est > 0.0 { err / est } else { f64::INFINITY };
    if r > 0.5 {
        s.over_half += 1;
    }
    s.worst_ratio = s.worst_ratio.max(r);
    if est > ONE_TOL / 2.0 {
        s.worst_ratio_hi = s.worst_ratio_hi.max(r);
    }
    if leaves && err > F64_TOL {
        s.leave_must += 1;
    }
    if leaves && err < ONE_TOL / 2.0 {
        s.leave_ideal_keep += 1;
    }
    if leaves {
        s.leave += 1;
        if err < 5e-15 {
            s.leave_ok += 1;
        }
        s.worst_leave_err = s.worst_leave_err.max(err);
    } else {
        s.worst_kept_err = s.worst_kept_err.max(err);
    }
    if s.list_all || est > ONE_TOL / 2.0 {
        s.worst.push((r, err, est, label.to_string()));
    }
    s.worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    s.worst.truncate(nworst);
}

/// One point's breakdown (`estimate_audit pt a b x y z`): every kernel's value, actual
/// (signed) error and estimate, the p = 2 estimate's parts and, per recursion step, the
/// boundary integral's actual error against its magnitude bound.
pub fn point(q0: &Query<f64>) {
    use radcol::kernels::recursion::{boundary_eta, boundary_xi, edge_moments};
    const U: f64 = f64::EPSILON / 2.0;
    let q = scale::f64_query(q0);
    let (ref4, ref2) = reference(&q);
    let e = Edges::new(&q);
    let em = edge_moments_from(&e, &q);
    let l0 = em.each_ref().map(|m| m.l[0]);
    let (h2, mag0, logs) = moments2_closed_parts(&e, &q, &l0);
    let (h00, mag00) = stable::h00_and_magnitude_with(&e, &q, Some(&l0));
    let est = Estimate::new(&q, &e, &em, mag0, &h2, Some(&logs));
    let h4 = h4_table_from(&q, 4, Order::XiFirst, &h2, &em, h00, Need::All);
    let e4 = est.e4(&h2, &h4, mag00, 4, Need::All);
    let sgn = |got: f64, want: &Float| {
        let _g = Precision::set(256);
        ((Float::with_val(256, got) - want) / want.clone().abs()).to_f64()
    };
    println!(
        "scaled q = {q:?}; reaches p4 {} p2 {}",
        reaches(&q, 4),
        reaches(&q, 2)
    );
    let (ax, ay) = (q.x.abs(), q.y.abs());
    let eh = 3.0 * U * mag0;
    let hh = h2[0].abs();
    let e2 = &est.e2;
    let ej10 = e2[1] - ax * eh - 2.0 * U * (ax * hh + h2[1].abs());
    let ej01 = e2[2] - ay * eh - 2.0 * U * (ay * hh + h2[2].abs());
    println!(
        "p=2: mag0/|H002| {:.3}  eh {:.2}U ej10 {:.2}U ej01 {:.2}U (in ulps of the value's units: /|v|)",
        mag0 / hh,
        eh / hh / U,
        ej10 / h2[1].abs() / U,
        ej01 / h2[2].abs() / U
    );
    for (m, n) in [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)] {
        let i = idx(m, n);
        println!(
            "  H_{m}_{n}_2 = {:.6e} err {:+.3e} est {:.3e} ratio {:.3}",
            h2[i],
            sgn(h2[i], &ref2[i]),
            e2[i] / h2[i].abs(),
            sgn(h2[i], &ref2[i]).abs() / (e2[i] / h2[i].abs())
        );
    }
    // boundary integrals at 256 bits
    let emp = {
        let _g = Precision::set(256);
        let f = |v: f64| <Float as Real>::from_f64(v);
        let qq = Query::new(f(q.a), f(q.b), f(q.x), f(q.y), f(q.z));
        edge_moments(&qq)
    };
    let bnd = |i: u32, j: u32, k: usize| -> (f64, f64) {
        let _g = Precision::set(256);
        let (f, m) = if k == 0 {
            (boundary_xi(&em, i, j), boundary_xi(&emp, i, j))
        } else {
            (boundary_eta(&em, i, j), boundary_eta(&emp, i, j))
        };
        (f, (Float::with_val(256, f) - &m).to_f64())
    };
    println!(
        "H00_4 = {:.6e} err {:+.3e} est {:.3e} (mag00/|h| {:.2})",
        h4[0],
        sgn(h4[0], &ref4[0]),
        e4[0] / h4[0].abs(),
        mag00 / h4[0].abs()
    );
    for d in 1..=4u32 {
        for n in 0..=d {
            let m = d - n;
            let i = idx(m, n);
            // the step that made it: (64) at m = 0, else (63)
            let (prev, xf, k, bi, bj) = if m == 0 {
                (idx(0, n - 1), ay, 1, 0, n - 1)
            } else {
                (idx(m - 1, n), ax, 0, m - 1, n)
            };
            let (bv, berr) = bnd(bi, bj, k);
            let c = if m == 0 {
                n as f64 - 1.0
            } else {
                m as f64 - 1.0
            };
            let (ee2, v2) = if c > 0.0 {
                let j = if m == 0 { idx(0, n - 2) } else { idx(m - 2, n) };
                (e2[j], h2[j].abs())
            } else {
                (0.0, 0.0)
            };
            let bound = 2.0
                * (e4[i]
                    - xf * e4[prev]
                    - c * ee2 / 2.0
                    - U * (xf * h4[prev].abs() + c * v2 + h4[i].abs()));
            println!(
                "  H_{m}_{n}_4 = {:.6e} err {:+.3e} est {:.3e} ratio {:.3} | |x|·prev/|v| {:.2e} L {:.3e} err(L)/|v| {:+.2e} bound/2/|v| {:.2e} (ratio {:.3}) p2 part/|v| {:.2e}",
                h4[i],
                sgn(h4[i], &ref4[i]),
                e4[i] / h4[i].abs(),
                sgn(h4[i], &ref4[i]).abs() / (e4[i] / h4[i].abs()),
                xf * e4[prev] / h4[i].abs(),
                bv,
                berr / 2.0 / h4[i].abs(),
                bound / 2.0 / h4[i].abs(),
                berr.abs() / bound,
                c * ee2 / 2.0 / h4[i].abs(),
            );
        }
    }
}

/// The p = 2 parts' actual absolute errors (from the kernels' signed errors, less what the
/// assembly passes on) in units of U × the magnitude the estimate uses (eh = 3U·mag0, so
/// mag0; ej = 2U·jm with J = ½Σ: jm/2, the J's own magnitude).
fn jstat(
    q: &Query<f64>,
    h2: &[f64; 6],
    mag0: f64,
    ref2: &[Float],
    e2: &[f64; 6],
    js: &mut [(f64, String); 6],
    label: &str,
) {
    const U: f64 = f64::EPSILON / 2.0;
    let d = |i: usize| {
        let _g = Precision::set(256);
        (Float::with_val(256, h2[i]) - &ref2[i]).to_f64()
    };
    let (x, y) = (q.x, q.y);
    let (ax, ay) = (x.abs(), y.abs());
    let eh = 3.0 * U * mag0;
    let hh = h2[0].abs();
    let ej10 = e2[1] - ax * eh - 2.0 * U * (ax * hh + h2[1].abs());
    let ej01 = e2[2] - ay * eh - 2.0 * U * (ay * hh + h2[2].abs());
    let ej11 =
        e2[4] - (ax * ay * eh + ax * ej01 + ay * ej10 + 2.0 * U * (ax * ay * hh + h2[4].abs()));
    let ej20 = e2[3] - (ax * ax * eh + 2.0 * ax * ej10 + 2.0 * U * (ax * ax * hh + h2[3].abs()));
    let dh = d(0);
    let dj10 = d(1) - x * dh;
    let dj01 = d(2) - y * dh;
    let dj11 = d(4) - x * y * dh - x * dj01 - y * dj10;
    let dj20 = d(3) - x * x * dh - 2.0 * x * dj10;
    let ej02 = e2[5] - (ay * ay * eh + 2.0 * ay * ej01 + 2.0 * U * (ay * ay * hh + h2[5].abs()));
    let dj02 = d(5) - y * y * dh - 2.0 * y * dj01;
    let r = [
        dh.abs() / (U * mag0),
        dj10.abs() / (ej10 / 4.0),
        dj01.abs() / (ej01 / 4.0),
        dj11.abs() / (ej11 / 4.0),
        dj20.abs() / (ej20 / 4.0),
        dj02.abs() / (ej02 / 4.0),
    ];
    // the assembly's own roundings (what the subtraction above cannot separate), per part
    let noise = [
        0.0,
        4.0 * U * (ax * hh + h2[1].abs()) + ax * dh.abs() * 1e-3,
        4.0 * U * (ay * hh + h2[2].abs()) + ay * dh.abs() * 1e-3,
        4.0 * U * (ax * ay * hh + h2[4].abs() + ax * dj01.abs() + ay * dj10.abs()),
        4.0 * U * (ax * ax * hh + h2[3].abs() + 2.0 * ax * dj10.abs()),
        4.0 * U * (ay * ay * hh + h2[5].abs() + 2.0 * ay * dj01.abs()),
    ];
    let scale = [
        U * mag0,
        ej10 / 4.0,
        ej01 / 4.0,
        ej11 / 4.0,
        ej20 / 4.0,
        ej02 / 4.0,
    ];
    for (k, v) in r.iter().enumerate() {
        if noise[k] > 0.1 * scale[k] {
            continue;
        }
        if v.is_finite() && *v > js[k].0 {
            js[k] = (*v, label.to_string());
        }
    }
}

/// J₀₁ = ½ Σ ν_v m₀ at one point (`estimate_audit j01 a b x y z`): as h2.rs computes it in
/// f64, and with the same f64 terms (t·λ, 2len, 2s²L₀, each one rounding) summed exactly,
/// against the 256-bit J₀₁ = H_{0,1,2} − y H_{0,0,2}: whether its error is the sums' rounding
/// (which compensated sums would remove) or the terms' own.
pub fn j01(q0: &Query<f64>) {
    let q = scale::f64_query(q0);
    let (_, ref2) = reference(&q);
    let e = Edges::new(&q);
    let em = edge_moments_from(&e, &q);
    let ell2 = q.a * q.a + q.b * q.b;
    let _g = Precision::set(512);
    let mut plain = 0.0f64;
    let mut exact = Float::with_val(512, 0);
    let mut exact_terms = Float::with_val(512, 0);
    let mut mag = 0.0;
    for (ed, m) in e.edges.iter().zip(&em) {
        let s = ed.h.hypot(q.z);
        let s2 = s * s;
        let d1 = s2 + ed.t1 * ed.t1;
        let d2 = s2 + ed.t2 * ed.t2;
        let lam = |d: f64| if d == 0.0 { 0.0 } else { (d / ell2).ln() };
        let (l1, l2) = (lam(d1), lam(d2));
        let l0 = m.l[0];
        let terms = [ed.t2 * l2, -(ed.t1 * l1), -2.0 * ed.len, 2.0 * (s2 * l0)];
        let m0 = ed.t2 * l2 - ed.t1 * l1 - 2.0 * ed.len + 2.0 * (s2 * l0);
        plain += ed.nu_v * m0;
        let mut sm = Float::with_val(512, 0);
        for t in terms {
            sm += t;
        }
        exact += Float::with_val(512, ed.nu_v) * &sm;
        // the terms from unrounded products (only λ, s², L₀ rounded)
        let mut st = Float::with_val(512, ed.t2) * l2;
        st -= Float::with_val(512, ed.t1) * l1;
        st -= 2.0 * ed.len;
        st += Float::with_val(512, s2) * l0 * 2.0;
        exact_terms += Float::with_val(512, ed.nu_v) * st;
        mag += ed.nu_v.abs() * terms.iter().map(|t| t.abs()).sum::<f64>();
    }
    let want = {
        let mut w = Float::with_val(512, &ref2[2]);
        w -= Float::with_val(512, q.y) * &ref2[0];
        w * 2.0
    };
    let u = f64::EPSILON / 2.0 * mag;
    let d = |v: Float| -> f64 {
        let r: Float = v - &want;
        r.to_f64() / u
    };
    println!(
        "Σν_v m0 = {plain:.6e}, magnitude {mag:.3e}; errors in U·magnitude: plain {:.3}, exact sums of the rounded terms {:.3}, exact products too {:.3}",
        d(Float::with_val(512, plain)),
        d(exact),
        d(exact_terms)
    );
}

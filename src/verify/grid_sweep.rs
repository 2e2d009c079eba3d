//! `radcol sweep`: every kernel × every method over the deterministic grids of [`super::grid`],
//! scored against the 384-bit reference ([`super::methods`]), summarised per (kernel, method)
//! with its cost per evaluation measured in the same run.
//!
//! The 1e-14 target applies to the f64 closed forms (`stable-f64`); where it is missed the
//! summary lists every position that misses it, with the count and whether the inputs lie in
//! the documented hard region ([`super::sweep::in_hard_region`]) — nothing is filtered out.
//! Where `stable-f64`'s relative error exceeds 1e-14 the input sensitivity of the reference is
//! measured ([`super::hunt::sensitivity`]: one ulp on each input at 384 bits), and a value
//! counts against the bound max(1e-14, 4 × sensitivity) (`over_bound`), on the relative error
//! itself (no absolute floor, also for the collocation integral): above it, the error is the
//! route's, not the binary inputs' own uncertainty. Every summary also breaks its numbers
//! down by grid family (`families`), MPFR fallbacks included.
//!
//! The large families of the grid (the H functions' feet just outside edges and vertices and
//! needles, the collocation integral's feet outside edges and vertices, axis-aligned and
//! turned) run every method but the adaptive quadrature and the MPFR closed forms at 128 and
//! 256 bits ([`methods::runs_on`]): those cost 10²–10⁵× the closed form per value there, and
//! their accuracy is already swept on the rest of the grid.

use super::grid::{self, Meta};
use super::methods::{self, Case, Kernel, Method};
use rayon::prelude::*;
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

pub const TARGET: f64 = 1e-14;

/// One scored evaluation.
#[derive(Clone, Debug)]
pub struct Rec {
    pub method: usize,
    /// None: the method failed (error or non-finite).
    pub score: Option<methods::Score>,
    pub ns: f64,
    /// The evaluation switched to MPFR at least once ([`crate::kernels::mpfr_fallbacks`]).
    pub fell_back: bool,
    /// The method ran on this case (see [`methods::runs_on`]).
    pub ran: bool,
}

/// All evaluations of one kernel: its cases (with reference), methods, and per case the
/// records of every method.
pub struct KernelRun {
    pub kernel: Kernel,
    pub methods: Vec<Method>,
    pub cases: Vec<Case>,
    /// recs\[case\]\[method\]
    pub recs: Vec<Vec<Rec>>,
    /// Per case, the input sensitivity of the reference, measured where `stable-f64` misses
    /// [`TARGET`] (None elsewhere, or where a moved input has no reference).
    pub sensitivity: Vec<Option<f64>>,
    /// Grid points where the reference itself has no value (none expected on the grid).
    pub no_reference: usize,
}

/// Where the f64 closed form misses the target (`crit` > 1e-14) or the bound (relative error
/// > max(1e-14, 4 × sensitivity)).
#[derive(Clone, Debug, Serialize)]
pub struct Miss {
    pub family: String,
    pub position: String,
    pub count: usize,
    /// The worst `crit` (relative; for the collocation integral with the π/10 floor).
    pub worst: f64,
    /// The worst relative error (no floor).
    pub worst_rel: f64,
    /// The largest input sensitivity of the reference over these values.
    pub sensitivity: Option<f64>,
    /// Values above max(1e-14, 4 × their sensitivity).
    pub over_bound: usize,
    /// The inputs of the worst value.
    pub worst_case: Value,
    /// The collocation integral's f64 route at the worst value
    /// ([`crate::collocation::integral_route`]; None for the H functions).
    pub route: Option<&'static str>,
    /// In the documented hard region (thin-ish triangle, P outside within two widths).
    pub hard_region: bool,
}

/// One (kernel, method)'s numbers over one grid family.
#[derive(Clone, Debug, Serialize)]
pub struct FamilyStat {
    pub family: String,
    pub cases: usize,
    pub failures: usize,
    pub worst_crit_err: f64,
    pub over_target: usize,
    /// `stable-f64` only: values above max(1e-14, 4 × input sensitivity).
    pub over_bound: Option<usize>,
    pub mpfr_fallbacks: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub kernel: String,
    pub method: String,
    pub cases: usize,
    /// Grid points left out because the reference has no (trustworthy) value there.
    pub no_reference: usize,
    pub failures: usize,
    pub worst_rel_err: f64,
    pub worst_ulps: f64,
    /// The pass/fail measure (relative; for the collocation integral relative to
    /// max(|I|, π/10), i.e. absolute 1e-15·π near 0).
    pub worst_crit_err: f64,
    pub worst_case: Option<Value>,
    pub median_rel_err: f64,
    pub ns_per_eval: f64,
    /// ns_per_eval / the stable f64 closed form's, same kernel, same cases.
    pub cost_ratio: f64,
    pub over_target: usize,
    /// `stable-f64` only: values whose relative error (no absolute floor) exceeds max(1e-14,
    /// 4 × their input sensitivity) (None for the other methods, whose sensitivity is not
    /// measured).
    pub over_bound: Option<usize>,
    /// Cases whose evaluation switched from f64 to MPFR at least once (0 for the MPFR
    /// methods, which are MPFR throughout).
    pub mpfr_fallbacks: usize,
    pub misses: Vec<Miss>,
    /// The same numbers per grid family.
    pub families: Vec<FamilyStat>,
}

fn cases_for(k: Kernel, quick: bool) -> Vec<Case> {
    match k {
        Kernel::H { .. } => grid::h_cases(quick).into_iter().map(Case::H).collect(),
        Kernel::Li2 => grid::li2_cases(quick).into_iter().map(Case::Li2).collect(),
        Kernel::Colloc => grid::colloc_cases(quick)
            .into_iter()
            .map(Case::Colloc)
            .collect(),
    }
}

/// The f64 route the collocation integral takes at `c` (None for the other kernels).
fn route_of(c: &Case) -> Option<&'static str> {
    let Case::Colloc(cc) = c else {
        return None;
    };
    let t = crate::collocation::Triangle::with_normal(cc.tri, &cc.nq).ok()?;
    let (_, r) = crate::collocation::integral_route(&cc.p, &cc.np, &t).ok()?;
    Some(r.name())
}

fn hard(c: &Case) -> bool {
    match c {
        Case::H(h) => super::sweep::in_hard_region(&super::sweep::Case {
            a: h.a,
            b: h.b,
            x: h.x,
            y: h.y,
            z: h.z,
        }),
        _ => false,
    }
}

/// Run the sweep over `kernels`; `tick(done, total)` after each (kernel, case).
pub fn run(
    kernels: &[Kernel],
    quick: bool,
    tick: &(dyn Fn(usize, usize) + Sync),
) -> Vec<KernelRun> {
    run_filtered(kernels, quick, &|_| true, tick)
}

/// [`run`] on the cases whose [`Meta`] passes `keep` (e.g. one family).
pub fn run_filtered(
    kernels: &[Kernel],
    quick: bool,
    keep: &(dyn Fn(&Meta) -> bool + Sync),
    tick: &(dyn Fn(usize, usize) + Sync),
) -> Vec<KernelRun> {
    let jobs: Vec<(Kernel, Vec<Method>, Vec<Case>)> = kernels
        .iter()
        .map(|&k| {
            let cases = cases_for(k, quick)
                .into_iter()
                .filter(|c| keep(c.meta()))
                .collect();
            (k, methods::methods_for(k), cases)
        })
        .collect();
    let total: usize = jobs.iter().map(|j| j.2.len()).sum();
    let done = std::sync::atomic::AtomicUsize::new(0);
    jobs.into_iter()
        .map(|(kernel, ms, cases)| {
            type Scored = (Vec<Rec>, Option<f64>);
            let per: Vec<Option<Scored>> = cases
                .par_iter()
                .map(|c| {
                    let out = methods::reference(kernel, c).map(|want| {
                        let recs: Vec<Rec> = ms
                            .iter()
                            .enumerate()
                            .map(|(mi, &m)| {
                                if !methods::runs_on(m, c.meta()) {
                                    return Rec {
                                        method: mi,
                                        score: None,
                                        ns: 0.0,
                                        fell_back: false,
                                        ran: false,
                                    };
                                }
                                let f0 = crate::kernels::mpfr_fallbacks();
                                let (got, ns) = methods::timed(kernel, m, c);
                                let fell_back = crate::kernels::mpfr_fallbacks() > f0;
                                let score = got.and_then(|g| methods::score(kernel, m, &g, &want));
                                Rec {
                                    method: mi,
                                    score,
                                    ns,
                                    fell_back,
                                    ran: true,
                                }
                            })
                            .collect();
                        // the stable f64 form is method 0; its misses get their sensitivity
                        let missed = recs[0].score.is_none_or(|s| s.rel > TARGET);
                        let sens = if missed && kernel != Kernel::Li2 {
                            super::hunt::sensitivity(kernel, c)
                        } else {
                            None
                        };
                        (recs, sens)
                    });
                    let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                    tick(d, total);
                    out
                })
                .collect();
            let no_reference = per.iter().filter(|p| p.is_none()).count();
            let mut kept = Vec::new();
            let (mut recs, mut sensitivity) = (Vec::new(), Vec::new());
            for (c, r) in cases.into_iter().zip(per) {
                if let Some((r, s)) = r {
                    kept.push(c);
                    recs.push(r);
                    sensitivity.push(s);
                }
            }
            KernelRun {
                kernel,
                methods: ms,
                cases: kept,
                recs,
                sensitivity,
                no_reference,
            }
        })
        .collect()
}

impl KernelRun {
    /// (meta, score) of one method over the cases it ran on, in grid order.
    pub fn series(&self, method: Method) -> Vec<(&Meta, Option<methods::Score>)> {
        let Some(mi) = self.methods.iter().position(|m| *m == method) else {
            return Vec::new();
        };
        self.cases
            .iter()
            .zip(&self.recs)
            .filter(|(_, r)| r[mi].ran)
            .map(|(c, r)| (c.meta(), r[mi].score))
            .collect()
    }

    /// Whether case `ci`'s `stable-f64` value has a relative error (no absolute floor) above
    /// max([`TARGET`], 4 × its input sensitivity). A failed value (a typed error such as a
    /// value beyond f64's range) is counted under `failures`, not here.
    pub fn over_bound(&self, ci: usize) -> bool {
        match self.recs[ci][0].score {
            None => false,
            Some(s) => s.rel > TARGET && self.sensitivity[ci].is_none_or(|sens| s.rel > 4.0 * sens),
        }
    }

    pub fn summaries(&self) -> Vec<Summary> {
        (0..self.methods.len())
            .map(|mi| {
                let is_closed_f64 = self.methods[mi] == Method::StableF64;
                let mut rels = Vec::new();
                let (mut failures, mut worst_ulps) = (0, 0.0f64);
                let mut worst: Option<(f64, f64, usize)> = None;
                let mut misses: BTreeMap<(String, String), Miss> = BTreeMap::new();
                let mut fams: BTreeMap<&str, FamilyStat> = BTreeMap::new();
                let (mut over, mut over_b, mut cases, mut fallbacks) = (0, 0, 0, 0);
                for (ci, r) in self.recs.iter().enumerate() {
                    let r = &r[mi];
                    if !r.ran {
                        continue;
                    }
                    let meta = self.cases[ci].meta();
                    let f = fams.entry(meta.family).or_insert(FamilyStat {
                        family: meta.family.to_string(),
                        cases: 0,
                        failures: 0,
                        worst_crit_err: 0.0,
                        over_target: 0,
                        over_bound: is_closed_f64.then_some(0),
                        mpfr_fallbacks: 0,
                    });
                    cases += 1;
                    f.cases += 1;
                    if r.fell_back {
                        fallbacks += 1;
                        f.mpfr_fallbacks += 1;
                    }
                    let ob = is_closed_f64 && self.over_bound(ci);
                    if ob {
                        over_b += 1;
                        if let Some(n) = f.over_bound.as_mut() {
                            *n += 1;
                        }
                    }
                    let Some(s) = r.score else {
                        failures += 1;
                        f.failures += 1;
                        continue;
                    };
                    rels.push(s.rel);
                    worst_ulps = worst_ulps.max(s.ulps);
                    f.worst_crit_err = f.worst_crit_err.max(s.crit);
                    if worst.is_none_or(|w| s.crit > w.0) {
                        worst = Some((s.crit, s.rel, ci));
                    }
                    if s.crit > TARGET {
                        over += 1;
                        f.over_target += 1;
                    }
                    if s.crit > TARGET || ob {
                        let sens = self.sensitivity[ci];
                        let e = misses
                            .entry((meta.family.to_string(), meta.position.clone()))
                            .or_insert(Miss {
                                family: meta.family.to_string(),
                                position: meta.position.clone(),
                                count: 0,
                                worst: 0.0,
                                worst_rel: 0.0,
                                sensitivity: None,
                                over_bound: 0,
                                worst_case: Value::Null,
                                route: None,
                                hard_region: true,
                            });
                        e.count += 1;
                        e.worst_rel = e.worst_rel.max(s.rel);
                        if s.crit > e.worst {
                            e.worst = s.crit;
                            e.worst_case = self.cases[ci].inputs();
                            e.route = route_of(&self.cases[ci]);
                        }
                        if let Some(x) = sens {
                            e.sensitivity = Some(e.sensitivity.map_or(x, |y| y.max(x)));
                        }
                        e.over_bound += usize::from(ob);
                        e.hard_region &= hard(&self.cases[ci]);
                    }
                }
                rels.sort_by(f64::total_cmp);
                let ns = self.mean_ns(mi, mi);
                // the stable form's cost over the same cases
                let base_ns = self.mean_ns(0, mi);
                Summary {
                    kernel: self.kernel.name(),
                    method: self.methods[mi].name(),
                    cases,
                    no_reference: self.no_reference,
                    failures,
                    worst_rel_err: worst.map_or(f64::NAN, |w| w.1),
                    worst_ulps,
                    worst_crit_err: worst.map_or(f64::NAN, |w| w.0),
                    worst_case: worst.map(|w| self.cases[w.2].inputs()),
                    median_rel_err: rels.get(rels.len() / 2).copied().unwrap_or(f64::NAN),
                    ns_per_eval: ns,
                    cost_ratio: ns / base_ns,
                    over_target: over,
                    over_bound: is_closed_f64.then_some(over_b),
                    mpfr_fallbacks: fallbacks,
                    misses: if is_closed_f64 {
                        misses.into_values().collect()
                    } else {
                        Vec::new()
                    },
                    families: fams.into_values().collect(),
                }
            })
            .collect()
    }

    /// Mean cost of method `mi` over the cases method `on` ran on.
    fn mean_ns(&self, mi: usize, on: usize) -> f64 {
        let ran: Vec<f64> = self
            .recs
            .iter()
            .filter(|r| r[on].ran)
            .map(|r| r[mi].ns)
            .collect();
        ran.iter().sum::<f64>() / ran.len().max(1) as f64
    }
}

/// Summaries of every run, in order.
pub fn summaries(runs: &[KernelRun]) -> Vec<Summary> {
    runs.iter().flat_map(KernelRun::summaries).collect()
}

/// Human-readable table.
pub fn to_table(s: &[Summary]) -> String {
    use std::fmt::Write as _;
    let mut out = String::new();
    writeln!(
        out,
        "{:<12} {:<15} {:>6} {:>5} {:>10} {:>10} {:>10} {:>10} {:>8} {:>6} {:>6} {:>5}",
        "kernel",
        "method",
        "cases",
        "fail",
        "worst rel",
        "worst ulp",
        "median",
        "ns/eval",
        "×stable",
        ">1e-14",
        ">bound",
        "mpfr"
    )
    .ok();
    for r in s.iter().filter(|r| r.cases > 0) {
        writeln!(
            out,
            "{:<12} {:<15} {:>6} {:>5} {:>10.2e} {:>10.1e} {:>10.1e} {:>10.0} {:>8.1} {:>6} {:>6} {:>5}",
            r.kernel,
            r.method,
            r.cases,
            r.failures,
            r.worst_crit_err,
            r.worst_ulps,
            r.median_rel_err,
            r.ns_per_eval,
            r.cost_ratio,
            r.over_target,
            r.over_bound.map_or("—".to_string(), |n| n.to_string()),
            r.mpfr_fallbacks
        )
        .ok();
    }
    let misses: Vec<_> = s.iter().filter(|r| !r.misses.is_empty()).collect();
    if misses.is_empty() {
        writeln!(
            out,
            "\nstable-f64 meets 1e-14 on every grid point of every kernel."
        )
        .ok();
    } else {
        writeln!(
            out,
            "\nWhere stable-f64 misses 1e-14 (or its relative error exceeds max(1e-14, 4×sensitivity)):"
        )
        .ok();
        for r in misses {
            for m in &r.misses {
                writeln!(
                    out,
                    "  {:<12} {:<12} {:<40} {:>4} × worst {:.2e} (relative {:.2e}), sensitivity {}, {} above max(1e-14, 4×sens){}{}",
                    r.kernel,
                    m.family,
                    m.position,
                    m.count,
                    m.worst,
                    m.worst_rel,
                    m.sensitivity
                        .map_or("not measured".to_string(), |x| format!("{x:.1e}")),
                    m.over_bound,
                    m.route.map_or(String::new(), |r| format!(", route {r}")),
                    if m.hard_region {
                        "  (documented hard region)"
                    } else {
                        ""
                    }
                )
                .ok();
            }
        }
    }
    out
}

/// CSV, one row per (kernel, method).
pub fn to_csv(s: &[Summary]) -> String {
    let mut out = String::from(
        "kernel,method,cases,failures,worst_rel_err,worst_ulps,worst_crit_err,median_rel_err,ns_per_eval,cost_ratio,over_target,worst_case\n",
    );
    for r in s {
        let wc = r
            .worst_case
            .as_ref()
            .map(|v| v.to_string().replace('"', "\"\""))
            .unwrap_or_default();
        out.push_str(&format!(
            "{},{},{},{},{:e},{:e},{:e},{:e},{:.1},{:.3},{},\"{}\"\n",
            r.kernel,
            r.method,
            r.cases,
            r.failures,
            r.worst_rel_err,
            r.worst_ulps,
            r.worst_crit_err,
            r.median_rel_err,
            r.ns_per_eval,
            r.cost_ratio,
            r.over_target,
            wc
        ));
    }
    out
}

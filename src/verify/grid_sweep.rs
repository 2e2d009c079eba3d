//! `radcol sweep`: every kernel × every method over the deterministic grids of [`super::grid`],
//! scored against the 384-bit reference ([`super::methods`]), summarised per (kernel, method)
//! with its cost per evaluation measured in the same run.
//!
//! The 1e-14 target applies to the f64 closed forms (`stable-f64`); where it is missed the
//! summary lists every position that misses it, with the count and whether the inputs lie in
//! the documented hard region ([`super::sweep::in_hard_region`]) — nothing is filtered out.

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
}

/// All evaluations of one kernel: its cases (with reference), methods, and per case the
/// records of every method.
pub struct KernelRun {
    pub kernel: Kernel,
    pub methods: Vec<Method>,
    pub cases: Vec<Case>,
    /// recs\[case\]\[method\]
    pub recs: Vec<Vec<Rec>>,
    /// Grid points where the reference itself has no value (none expected on the grid).
    pub no_reference: usize,
}

/// Where the f64 closed form misses the target.
#[derive(Clone, Debug, Serialize)]
pub struct Miss {
    pub family: String,
    pub position: String,
    pub count: usize,
    pub worst: f64,
    /// In the documented hard region (thin-ish triangle, P outside within two widths).
    pub hard_region: bool,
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
    /// ns_per_eval / the stable f64 closed form's, same kernel.
    pub cost_ratio: f64,
    pub over_target: usize,
    /// Cases whose evaluation switched from f64 to MPFR at least once (0 for the MPFR
    /// methods, which are MPFR throughout).
    pub mpfr_fallbacks: usize,
    pub misses: Vec<Miss>,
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
    let jobs: Vec<(Kernel, Vec<Method>, Vec<Case>)> = kernels
        .iter()
        .map(|&k| (k, methods::methods_for(k), cases_for(k, quick)))
        .collect();
    let total: usize = jobs.iter().map(|j| j.2.len()).sum();
    let done = std::sync::atomic::AtomicUsize::new(0);
    jobs.into_iter()
        .map(|(kernel, ms, cases)| {
            let per: Vec<Option<Vec<Rec>>> = cases
                .par_iter()
                .map(|c| {
                    let out = methods::reference(kernel, c).map(|want| {
                        ms.iter()
                            .enumerate()
                            .map(|(mi, &m)| {
                                let f0 = crate::kernels::mpfr_fallbacks();
                                let (got, ns) = methods::timed(kernel, m, c);
                                let fell_back = crate::kernels::mpfr_fallbacks() > f0;
                                let score = got.and_then(|g| methods::score(kernel, m, &g, &want));
                                Rec {
                                    method: mi,
                                    score,
                                    ns,
                                    fell_back,
                                }
                            })
                            .collect()
                    });
                    let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                    tick(d, total);
                    out
                })
                .collect();
            let no_reference = per.iter().filter(|p| p.is_none()).count();
            let (cases, recs): (Vec<Case>, Vec<Vec<Rec>>) = cases
                .into_iter()
                .zip(per)
                .filter_map(|(c, r)| r.map(|r| (c, r)))
                .unzip();
            KernelRun {
                kernel,
                methods: ms,
                cases,
                recs,
                no_reference,
            }
        })
        .collect()
}

impl KernelRun {
    /// (meta, score) of one method over the cases, in grid order.
    pub fn series(&self, method: Method) -> Vec<(&Meta, Option<methods::Score>)> {
        let Some(mi) = self.methods.iter().position(|m| *m == method) else {
            return Vec::new();
        };
        self.cases
            .iter()
            .zip(&self.recs)
            .map(|(c, r)| (c.meta(), r[mi].score))
            .collect()
    }

    pub fn summaries(&self) -> Vec<Summary> {
        let base_ns = self.mean_ns(0);
        (0..self.methods.len())
            .map(|mi| {
                let mut rels = Vec::new();
                let (mut failures, mut worst_ulps) = (0, 0.0f64);
                let mut worst: Option<(f64, f64, usize)> = None;
                let mut misses: BTreeMap<(String, String), Miss> = BTreeMap::new();
                let mut over = 0;
                for (ci, r) in self.recs.iter().enumerate() {
                    let Some(s) = r[mi].score else {
                        failures += 1;
                        continue;
                    };
                    rels.push(s.rel);
                    worst_ulps = worst_ulps.max(s.ulps);
                    if worst.is_none_or(|w| s.crit > w.0) {
                        worst = Some((s.crit, s.rel, ci));
                    }
                    if s.crit > TARGET {
                        over += 1;
                        let m = self.cases[ci].meta();
                        let e = misses
                            .entry((m.family.to_string(), m.position.clone()))
                            .or_insert(Miss {
                                family: m.family.to_string(),
                                position: m.position.clone(),
                                count: 0,
                                worst: 0.0,
                                hard_region: true,
                            });
                        e.count += 1;
                        e.worst = e.worst.max(s.crit);
                        e.hard_region &= hard(&self.cases[ci]);
                    }
                }
                rels.sort_by(f64::total_cmp);
                let ns = self.mean_ns(mi);
                let is_closed_f64 = self.methods[mi] == Method::StableF64;
                Summary {
                    kernel: self.kernel.name(),
                    method: self.methods[mi].name(),
                    cases: self.recs.len(),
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
                    mpfr_fallbacks: self.recs.iter().filter(|r| r[mi].fell_back).count(),
                    misses: if is_closed_f64 {
                        misses.into_values().collect()
                    } else {
                        Vec::new()
                    },
                }
            })
            .collect()
    }

    fn mean_ns(&self, mi: usize) -> f64 {
        let n = self.recs.len().max(1) as f64;
        self.recs.iter().map(|r| r[mi].ns).sum::<f64>() / n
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
        "{:<12} {:<15} {:>6} {:>5} {:>10} {:>10} {:>10} {:>10} {:>8} {:>6}",
        "kernel",
        "method",
        "cases",
        "fail",
        "worst rel",
        "worst ulp",
        "median",
        "ns/eval",
        "×stable",
        ">1e-14"
    )
    .ok();
    for r in s {
        writeln!(
            out,
            "{:<12} {:<15} {:>6} {:>5} {:>10.2e} {:>10.1e} {:>10.1e} {:>10.0} {:>8.1} {:>6}",
            r.kernel,
            r.method,
            r.cases,
            r.failures,
            r.worst_crit_err,
            r.worst_ulps,
            r.median_rel_err,
            r.ns_per_eval,
            r.cost_ratio,
            r.over_target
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
        writeln!(out, "\nWhere stable-f64 misses 1e-14:").ok();
        for r in misses {
            for m in &r.misses {
                writeln!(
                    out,
                    "  {:<12} {:<12} {:<40} {:>4} × worst {:.2e}{}",
                    r.kernel,
                    m.family,
                    m.position,
                    m.count,
                    m.worst,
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

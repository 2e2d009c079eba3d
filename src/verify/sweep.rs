//! Accuracy sweeps of the H functions: f64 (stable and paper forms) against the 256-bit
//! closed form, over random points in every region the kernels must handle.
//!
//! Regions ([`Region`]): inside Δ, on an edge, at a vertex, on an edge's extension, near
//! outside, far outside, thin triangles; z log-uniform from 1e-12·a to 1e3·a (and z = 0 off
//! the closed triangle). Errors are relative and in ulps of the true value; the worst case is
//! kept with its input so that it can be rerun.

use super::rng::SplitMix64;
use crate::kernels::{self, Form, Query};
use crate::precision::{Precision, Real, ulp_err};
use rug::Float;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Region {
    Inside,
    OnEdge,
    Vertex,
    EdgeExtension,
    NearOutside,
    FarOutside,
    Thin,
}

pub const REGIONS: [Region; 7] = [
    Region::Inside,
    Region::OnEdge,
    Region::Vertex,
    Region::EdgeExtension,
    Region::NearOutside,
    Region::FarOutside,
    Region::Thin,
];

/// One sampled input (a, b, x, y, z).
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
pub struct Case {
    pub a: f64,
    pub b: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl Case {
    pub fn query(&self) -> Query<f64> {
        Query::new(self.a, self.b, self.x, self.y, self.z)
    }
    pub fn query_mp(&self) -> Query<Float> {
        let f = |v: f64| <Float as Real>::from_f64(v);
        Query::new(f(self.a), f(self.b), f(self.x), f(self.y), f(self.z))
    }
}

/// Draw a case in `region`.
pub fn sample(region: Region, rng: &mut SplitMix64) -> Case {
    let a = rng.log_range(0.1, 10.0);
    let ratio = if region == Region::Thin {
        rng.log_range(1e-6, 1e-2)
    } else {
        rng.log_range(0.05, 20.0)
    };
    let b = a * ratio;
    let l = a.hypot(b);
    let z_small = || 0.0;
    let _ = z_small;
    let mut z = a * rng.log_range(1e-12, 1e3);
    let (x, y) = match region {
        Region::Inside | Region::Thin => {
            // uniform in Δ: ξ = a·max(r1, r2), η = (b/a)ξ·min/max
            let (r1, r2) = (rng.uniform(), rng.uniform());
            let (hi, lo) = if r1 > r2 { (r1, r2) } else { (r2, r1) };
            if region == Region::Thin && rng.below(2) == 0 {
                // thin triangle seen from anywhere around it
                let ang = rng.range(0.0, std::f64::consts::TAU);
                let d = l * rng.log_range(1e-4, 1e3);
                (a * 0.5 + d * ang.cos(), b * 0.5 + d * ang.sin())
            } else {
                (a * hi, b * hi * (lo / hi.max(1e-300)))
            }
        }
        Region::OnEdge => match rng.below(3) {
            0 => (a * rng.uniform(), 0.0),
            1 => (a, b * rng.uniform()),
            _ => {
                let t = rng.uniform();
                (a * t, b * t)
            }
        },
        Region::Vertex => [(0.0, 0.0), (a, 0.0), (a, b)][rng.below(3)],
        Region::EdgeExtension => {
            let t = if rng.below(2) == 0 {
                -rng.log_range(1e-6, 1e2)
            } else {
                1.0 + rng.log_range(1e-6, 1e2)
            };
            match rng.below(3) {
                0 => (a * t, 0.0),
                1 => (a, b * t),
                _ => (a * t, b * t),
            }
        }
        Region::NearOutside | Region::FarOutside => {
            let d = if region == Region::NearOutside {
                l * rng.log_range(1e-6, 2.0)
            } else {
                l * rng.log_range(2.0, 1e4)
            };
            // outward from a random boundary point
            let k = rng.below(3);
            let t = rng.uniform();
            let (px, py, nx, ny) = match k {
                0 => (a * t, 0.0, 0.0, -1.0),
                1 => (a, b * t, 1.0, 0.0),
                _ => (a * t, b * t, -b / l, a / l),
            };
            (px + d * nx, py + d * ny)
        }
    };
    if matches!(
        region,
        Region::EdgeExtension | Region::NearOutside | Region::FarOutside
    ) && rng.below(8) == 0
    {
        z = 0.0;
    }
    Case { a, b, x, y, z }
}

/// Error statistics of one (kernel, method) over a set of cases.
#[derive(Clone, Debug, Serialize)]
pub struct Stats {
    pub kernel: String,
    pub method: String,
    pub cases: usize,
    pub worst_rel_err: f64,
    pub worst_ulps: f64,
    pub worst_case: Option<Case>,
    pub worst_region: Option<Region>,
    pub median_rel_err: f64,
    /// Inputs for which the method returned an error or a non-finite number.
    pub failures: usize,
}

/// (relative error, ulps, input, region) of one evaluation.
type Sample = (f64, f64, Case, Region);

pub const KERNELS: [(u32, u32); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

pub fn kernel_name(m: u32, n: u32) -> String {
    format!("H_{m}_{n}_4")
}

/// Sweep `per_region` random cases in each region; f64 stable and paper forms vs 256 bits.
pub fn sweep(per_region: usize, seed: u64, regions: &[Region]) -> Vec<Stats> {
    let _g = Precision::set(256);
    let mut rng = SplitMix64::new(seed);
    // errs[form][kernel] = (rel, ulps, case, region)
    let mut errs: Vec<Vec<Vec<Sample>>> = vec![vec![Vec::new(); 4]; 2];
    let mut failures = [[0usize; 4]; 2];
    for &region in regions {
        for _ in 0..per_region {
            let case = sample(region, &mut rng);
            let Ok(want) = kernels::moments(&case.query_mp(), Form::Stable) else {
                continue;
            };
            for (fi, form) in [Form::Stable, Form::Paper].into_iter().enumerate() {
                let got = kernels::moments(&case.query(), form);
                for (ki, &(m, n)) in KERNELS.iter().enumerate() {
                    let w = want.get(m, n).expect("kernel");
                    match got.as_ref().ok().and_then(|g| g.get(m, n).copied()) {
                        Some(g) if g.is_finite() => {
                            let rel = crate::precision::rel_err(&<Float as Real>::from_f64(g), w);
                            errs[fi][ki].push((rel, ulp_err(g, w), case, region));
                        }
                        _ => failures[fi][ki] += 1,
                    }
                }
            }
        }
    }
    let mut out = Vec::new();
    for (fi, method) in ["stable-f64", "paper-f64"].iter().enumerate() {
        for (ki, &(m, n)) in KERNELS.iter().enumerate() {
            let v = &mut errs[fi][ki];
            v.sort_by(|p, q| p.0.total_cmp(&q.0));
            let worst = v.last().copied();
            out.push(Stats {
                kernel: kernel_name(m, n),
                method: method.to_string(),
                cases: v.len() + failures[fi][ki],
                worst_rel_err: worst.map_or(0.0, |w| w.0),
                worst_ulps: v.iter().map(|e| e.1).fold(0.0, f64::max),
                worst_case: worst.map(|w| w.2),
                worst_region: worst.map(|w| w.3),
                median_rel_err: if v.is_empty() { 0.0 } else { v[v.len() / 2].0 },
                failures: failures[fi][ki],
            });
        }
    }
    out
}

/// The region that used to be the one where the f64 stable form did not meet 1e-14: a
/// thin-ish triangle (diam/width > 3.5, width = 2·area/diam) and P outside it, within two
/// widths of its bounding box \[0,a\]×\[0,b\]. It is kept as a named region because it is still
/// the hardest: the closed form's long edges cancel there, by up to ~1/(angle) beside a
/// small-angle vertex, and the shifted moments H_{1,0} = x·H_{0,0} + J_{1,0} (and the like)
/// have condition numbers of 10–40. Since the shifted moments are recomputed there by the
/// Gauss panels of `kernels::panels` and the outside edge terms take their series from
/// t/s ≥ 2 (`kernels::stable::edge_e`), it meets 1e-14: over tests/sweep.rs's 420 000
/// values (seed 0xacc0) 66 892 lie in the region, none above 1e-14, worst 8.9e-15
/// (before: 76 above, worst 1.54e-13); elsewhere the worst is 4.6e-15.
pub fn in_hard_region(c: &Case) -> bool {
    let (a, b) = (c.a, c.b);
    let (l2, w) = (a * a + b * b, a * b / a.hypot(b));
    let (dx, dy) = ((-c.x).max(c.x - a).max(0.0), (-c.y).max(c.y - b).max(0.0));
    l2 > 3.5 * a * b && dx.hypot(dy) < 2.0 * w && !c.query().in_closed_triangle()
}

/// Errors of the f64 stable form against 256 bits, split by [`in_hard_region`].
#[derive(Clone, Debug, Serialize)]
pub struct RegionSplit {
    pub samples: usize,
    pub in_region: usize,
    pub in_region_over_1e14: usize,
    pub worst_in_region: f64,
    pub worst_in_region_case: Option<Case>,
    pub worst_elsewhere: f64,
    pub worst_elsewhere_case: Option<Case>,
}

/// Sweep every region with `per_region` points (seeds `seed + region index`), all four
/// kernels, and split the errors by [`in_hard_region`].
pub fn region_split(per_region: usize, seed: u64) -> RegionSplit {
    use rayon::prelude::*;
    let parts: Vec<Vec<(f64, Case, bool)>> = REGIONS
        .par_iter()
        .enumerate()
        .map(|(ri, r)| {
            let _g = Precision::set(256);
            let mut rng = SplitMix64::new(seed + ri as u64);
            let mut out = Vec::new();
            for _ in 0..per_region {
                let c = sample(*r, &mut rng);
                let Ok(want) = kernels::moments(&c.query_mp(), Form::Stable) else {
                    continue;
                };
                let got = kernels::moments(&c.query(), Form::Stable).expect("valid input");
                let hard = in_hard_region(&c);
                for (m, n) in KERNELS {
                    let g = *got.get(m, n).expect("kernel");
                    let e = if g.is_finite() {
                        crate::precision::rel_err(
                            &<Float as Real>::from_f64(g),
                            want.get(m, n).expect("kernel"),
                        )
                    } else {
                        f64::INFINITY
                    };
                    out.push((e, c, hard));
                }
            }
            out
        })
        .collect();
    let all: Vec<_> = parts.into_iter().flatten().collect();
    let mut s = RegionSplit {
        samples: all.len(),
        in_region: 0,
        in_region_over_1e14: 0,
        worst_in_region: 0.0,
        worst_in_region_case: None,
        worst_elsewhere: 0.0,
        worst_elsewhere_case: None,
    };
    for (e, c, hard) in all {
        if hard {
            s.in_region += 1;
            s.in_region_over_1e14 += usize::from(e > 1e-14);
            if e > s.worst_in_region {
                (s.worst_in_region, s.worst_in_region_case) = (e, Some(c));
            }
        } else if e > s.worst_elsewhere {
            (s.worst_elsewhere, s.worst_elsewhere_case) = (e, Some(c));
        }
    }
    s
}

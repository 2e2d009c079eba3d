//! Error against run time of a whole matrix assembly (the paper's Tables 1–2 setting): model 1
//! at n = 4k², `radiosity::assemble` with the analytic closed form (84) against the 7-point
//! rule T2:5-1 composite at μ = 0…6. The error of an assembly is E_n = (1/n) Σ|ΔI_ij|
//! against the **analytic f64 assembly** (whose entries `radcol sweep` measures against
//! 384-bit values); its cost is the wall time of the assembly on all cores.

use crate::paper::models::PAPER_PATTERN;
use crate::radiosity::{self, Method};
use serde::Serialize;
use std::time::Instant;

#[derive(Clone, Debug, Serialize)]
pub struct AssemblyPoint {
    pub method: String,
    pub n: usize,
    pub seconds: f64,
    /// seconds / the analytic assembly's seconds.
    pub cost_ratio: f64,
    /// E_n against the analytic f64 assembly (0 for the analytic row itself).
    pub e_n: f64,
}

/// Assemble model 1 with k×k cells per surface (n = 4k²) by every method, timing each.
pub fn assembly_points(k: usize, max_mu: u32) -> Vec<AssemblyPoint> {
    let rects = crate::paper::models::model(1).expect("model 1");
    let elems = radiosity::mesh(&rects, k, &PAPER_PATTERN);
    let n = elems.len();
    let _ = crate::quadrature::gauss::gauss_legendre::<f64>(2);
    let time = |m: Method| {
        let t = Instant::now();
        let a = radiosity::assemble(&elems, m);
        (t.elapsed().as_secs_f64(), a)
    };
    let (ta, reference) = time(Method::Analytic);
    let mut out = vec![AssemblyPoint {
        method: "analytic-f64".into(),
        n,
        seconds: ta,
        cost_ratio: 1.0,
        e_n: 0.0,
    }];
    for mu in 0..=max_mu {
        let (t, a) = time(Method::Stroud(mu));
        out.push(AssemblyPoint {
            method: format!("stroud-mu{mu}"),
            n,
            seconds: t,
            cost_ratio: t / ta,
            e_n: crate::paper::models::e_n(&a, &reference, n),
        });
    }
    out
}

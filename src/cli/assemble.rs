//! `radcol assemble --model 1|2 --n N --method analytic|stroud:MU [--threads T] --json`:
//! assemble the n×n collocation entries I_ij once and print
//! {"seconds": \<wall time of the assembly>, "entries": <n²>, "sum": <Σ_ij I_ij>}.

use crate::radiosity::{self, Diagonals, Method};
use std::time::Instant;

pub fn run(
    model: u32,
    n: usize,
    method: Method,
    threads: usize,
    diag: [Diagonals; 2],
    json_out: bool,
) -> i32 {
    let Some(rects) = crate::paper::models::model(model) else {
        eprintln!("radcol assemble: --model must be 1 or 2");
        return 2;
    };
    let k = ((n / 4) as f64).sqrt().round() as usize;
    if k == 0 || 4 * k * k != n {
        eprintln!("radcol assemble: --n must be 4k² (4, 16, 64, 256, …), got {n}");
        return 2;
    }
    let elems = radiosity::mesh(&rects, k, &diag);
    // build the Gauss tables outside the timing
    let _ = crate::quadrature::gauss::gauss_legendre::<f64>(2);
    let (seconds, a) = radiosity::with_threads(threads, || {
        let t0 = Instant::now();
        let a = radiosity::assemble(&elems, method);
        (t0.elapsed().as_secs_f64(), a)
    });
    let sum: f64 = a.iter().sum();
    if json_out {
        println!(
            "{}",
            serde_json::json!({"seconds": seconds, "entries": a.len(), "sum": sum})
        );
    } else {
        println!(
            "model {model}, n = {n}, {method:?}: {seconds:.4} s, {} entries, sum {sum:.16e}",
            a.len()
        );
    }
    0
}

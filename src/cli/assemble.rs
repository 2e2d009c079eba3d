//! `radcol assemble --model 1|2 --n N --method analytic|closed|lambert|stroud:MU [--threads T] --json`:
//! assemble the n×n collocation entries I_ij once and print
//! {"method", "n", "threads", "seconds": \<wall time of the assembly>, "entries": \<n²>,
//! "pairs": \<node–element pairs on different surfaces, the ones evaluated>,
//! "ns_per_pair": \<wall ns per evaluated pair; with --threads 1 the cost of one pair>,
//! "repeat": \<runs; times are the best of them>,
//! "cpu_seconds", "ns_per_pair_cpu": \<the same from the process's CPU time (Linux, 10 ms
//! resolution; null elsewhere): on a loaded machine the better measure of one thread's cost>,
//! "sum": \<Σ_ij I_ij>}.

use crate::radiosity::{self, Diagonals, Method};
use std::time::Instant;

pub fn run(
    model: u32,
    size: super::flags::MeshSize,
    method: Method,
    threads: usize,
    diag: [Diagonals; 2],
    json_out: bool,
    repeat: usize,
) -> i32 {
    let Some(rects) = crate::paper::models::model(model) else {
        eprintln!("radcol assemble: --model must be 1 or 2");
        return 2;
    };
    let k = match (size.n, size.k) {
        (Some(n), _) => {
            let k = ((n / 4) as f64).sqrt().round() as usize;
            if k == 0 || 4 * k * k != n {
                eprintln!("radcol assemble: --n must be 4k² (4, 16, 64, 256, …), got {n}");
                return 2;
            }
            k
        }
        (None, Some(k)) if (1..=256).contains(&k) => k,
        (None, Some(k)) => {
            eprintln!("radcol assemble: --k {k}: must be between 1 and 256");
            return 2;
        }
        (None, None) => {
            eprintln!("radcol assemble: give the mesh size, --n (elements, 4k²) or --k");
            return 2;
        }
    };
    let n = 4 * k * k;
    // the n×n matrix, before any work
    let bytes = (n as u64).saturating_mul(n as u64).saturating_mul(8);
    if let Some(avail) = crate::radiosity::memory::available_bytes()
        && bytes > avail
    {
        eprintln!(
            "radcol assemble: n = {n}: the {n}×{n} matrix needs {:.2} GiB, more than the {:.2} GiB available",
            bytes as f64 / (1u64 << 30) as f64,
            avail as f64 / (1u64 << 30) as f64
        );
        return 2;
    }
    let elems = radiosity::mesh(&rects, k, &diag);
    // build the Gauss tables outside the timing
    let _ = crate::quadrature::gauss::gauss_legendre::<f64>(2);
    // best of `repeat` runs (wall and CPU separately): on a shared machine the least
    // disturbed run is the closest to the cost
    let (mut seconds, mut cpu, mut a) = (f64::INFINITY, None::<f64>, Vec::new());
    for _ in 0..repeat.max(1) {
        let cpu0 = cpu_seconds();
        let (s, m) = radiosity::with_threads(threads, || {
            let t0 = Instant::now();
            let a = radiosity::assemble(&elems, method);
            (t0.elapsed().as_secs_f64(), a)
        });
        let c = cpu0.zip(cpu_seconds()).map(|(a, b)| b - a);
        seconds = seconds.min(s);
        cpu = match (cpu, c) {
            (Some(x), Some(y)) => Some(x.min(y)),
            (x, y) => x.or(y),
        };
        a = m;
    }
    let sum: f64 = a.iter().sum();
    // node–element pairs on different surfaces: the ones evaluated (same-surface pairs are 0)
    let pairs = elems
        .iter()
        .map(|ei| elems.iter().filter(|ej| ej.surface != ei.surface).count())
        .sum::<usize>();
    let used = radiosity::with_threads(threads, rayon::current_num_threads);
    let ns_per_pair = seconds * 1e9 / pairs.max(1) as f64;
    if json_out {
        println!(
            "{}",
            serde_json::json!({"method": method.to_string(), "n": n, "threads": used,
                "seconds": seconds, "repeat": repeat.max(1), "entries": a.len(), "pairs": pairs,
                "ns_per_pair": ns_per_pair, "cpu_seconds": cpu,
                "ns_per_pair_cpu": cpu.map(|c| c * 1e9 / pairs.max(1) as f64), "sum": sum})
        );
    } else {
        println!(
            "model {model}, n = {n}, {method}, {used} thread(s): {seconds:.4} s, {} entries, {pairs} pairs evaluated, {ns_per_pair:.1} ns/pair (wall), sum {sum:.16e}",
            a.len()
        );
    }
    0
}

/// User + system CPU time of this process (all threads), from /proc/self/stat (Linux).
pub fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    // fields after the parenthesised command name; utime and stime are fields 14 and 15
    let rest = &s[s.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

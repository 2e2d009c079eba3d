//! The kernels and random H queries the cost benches share (`h_cost`, `h_median`), so that
//! their timings are of the same inputs: `H_COST_N` per sweep region (`verify::sweep::sample`, seed
//! 0xc057 + region) and as many needles seen from by the tip (a = 10^4…10^14, b = 1…100).

use radcol::kernels::Query;
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};

/// The query set (invalid draws dropped).
pub fn queries() -> Vec<Query<f64>> {
    let per: usize = std::env::var("H_COST_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(64);
    let mut out = Vec::new();
    for (ri, &region) in REGIONS.iter().enumerate() {
        let mut rng = SplitMix64::new(0xc057 + ri as u64);
        for _ in 0..per {
            let c = sample(region, &mut rng);
            out.push(Query::new(c.a, c.b, c.x, c.y, c.z));
        }
    }
    // needles seen from by the tip
    let mut rng = SplitMix64::new(0xc057 + 99);
    for _ in 0..per {
        let a = rng.log_range(1e4, 1e14);
        let b = rng.log_range(1.0, 100.0);
        let x = rng.range(-4.0, 4.0);
        let y = rng.range(-4.0, 4.0);
        let z = rng.log_range(1e-6, 1.0);
        out.push(Query::new(a, b, x, y, z));
    }
    out.retain(|q| q.validate().is_ok());
    out
}

/// The kernels timed: H_{m,n,4} for m + n ≤ 4 and H_{m,n,2} for m + n ≤ 2, by degree.
pub fn kernels_list() -> Vec<(u32, u32, u32)> {
    let mut v = Vec::new();
    for d in 0..=4u32 {
        for n in 0..=d {
            v.push((d - n, n, 4));
        }
    }
    for d in 0..=2u32 {
        for n in 0..=d {
            v.push((d - n, n, 2));
        }
    }
    v
}

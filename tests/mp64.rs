//! MPFR at 64 bits on every H_{m,n,4}, m + n ≤ 4: within 1e-17 relative (about 2⁶⁴·1e-17 ≈
//! 180 ulps of 64 bits, a bound the guard bits must keep) of the same kernels at 512 bits, over
//! the sweep's regions (`verify::sweep::sample`, 8 points each, seed 0x64 + region) and the
//! thin-triangle point where 64 bits lost 21 bits before |y|/b entered the guard bits. The
//! 512-bit values are themselves checked against quadrature and mpmath (tests/recursion.rs,
//! tests/needle.rs); this test checks that a low working precision stays honest.

use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real};
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};
use rug::Float;

fn at(bits: u32, q: [f64; 5], m: u32, n: u32) -> Float {
    let _g = Precision::set(bits);
    let f = |v: f64| <Float as Real>::from_f64(v);
    let qq = Query::new(f(q[0]), f(q[1]), f(q[2]), f(q[3]), f(q[4]));
    Float::with_val(
        512,
        kernels::h(m, n, 4, &qq, Form::Stable).expect("a value"),
    )
}

#[test]
fn mp64_within_1e_17_on_every_h4_up_to_degree_4() {
    let mut pts = vec![[
        5.161706504806362,
        2.156583275674885e-5,
        2.9383387101006315,
        0.8372262455394234,
        2.536018616004041e-7,
    ]];
    for (ri, &region) in REGIONS.iter().enumerate() {
        let mut rng = SplitMix64::new(0x64 + ri as u64);
        for _ in 0..8 {
            let c = sample(region, &mut rng);
            if Query::new(c.a, c.b, c.x, c.y, c.z).validate().is_ok() {
                pts.push([c.a, c.b, c.x, c.y, c.z]);
            }
        }
    }
    let mut worst = (0.0f64, String::new());
    for q in &pts {
        for d in 0..=4u32 {
            for n in 0..=d {
                let m = d - n;
                let want = at(512, *q, m, n);
                let got = at(64, *q, m, n);
                let e = (Float::with_val(512, &got - &want) / &want).to_f64().abs();
                if e > worst.0 {
                    worst = (e, format!("H_{m}_{n}_4 at {q:?}"));
                }
            }
        }
    }
    assert!(worst.0 <= 1e-17, "worst {:.2e}: {}", worst.0, worst.1);
}

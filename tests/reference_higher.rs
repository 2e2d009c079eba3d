//! The kernels added by the recursion (H_{m,n,4}, m+n ≤ 4) and the dilogarithm (H_{m,n,2},
//! m+n ≤ 2), in f64, on the inputs of every reference case of reference/h4.tsv, against
//! radcol's 256-bit values — which tests/h2.rs and tests/recursion.rs check against the
//! independent quadrature of src/quadrature/check.rs and check2.rs.

use radcol::kernels::{self, Form, Query};
use radcol::precision::{Precision, Real, rel_err};
use radcol::verify::reference::cases;
use rayon::prelude::*;
use rug::Float;

#[test]
fn higher_kernels_within_1e13_on_the_reference_cases() {
    let bad: Vec<String> = cases()
        .par_iter()
        .flat_map(|c| {
            let _g = Precision::set(256);
            let f = |v: f64| <Float as Real>::from_f64(v);
            let qm = Query::new(f(c.a), f(c.b), f(c.x), f(c.y), f(c.z));
            let qf = Query::new(c.a, c.b, c.x, c.y, c.z);
            let mut out = Vec::new();
            for (m, n, p) in radcol::verify::reference::higher_kernels() {
                let want = match kernels::h(m, n, p, &qm, Form::Stable) {
                    Ok(v) => v,
                    // z = 0 with P in the closed triangle is singular for p = 2 as for p = 4
                    Err(e) => {
                        assert!(
                            kernels::h(m, n, p, &qf, Form::Stable).is_err(),
                            "{}: f64 accepts what 256 bits rejects ({e})",
                            c.id
                        );
                        continue;
                    }
                };
                let got =
                    kernels::h(m, n, p, &qf, Form::Stable).expect("same validity as at 256 bits");
                let e = rel_err(&<Float as Real>::from_f64(got), &want);
                if e.is_nan() || e > 1e-13 {
                    out.push(format!("{} H_{m}_{n}_{p}: {e:.2e}", c.id));
                }
            }
            out
        })
        .collect();
    assert!(bad.is_empty(), "{bad:#?}");
}

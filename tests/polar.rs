//! The polar route of `kernels::polar` (foot of P in the triangle, z > 0) against radcol's
//! closed forms at 512 bits (`kernels::h4_table`, `kernels::moments2` on MPFR numbers: the
//! recursion of Lemma 4.2 and the edge formulas of H_{m,n,2}, with guard bits — a route that
//! shares no arithmetic with the polar split; those 512-bit values are themselves checked
//! against quadrature and mpmath in tests/recursion.rs, tests/h2.rs and tests/needle.rs).
//! Points: random feet in the triangle (uniform, and at log-scaled distances 1e-12…1e-1 from
//! an edge or the vertex (0,0)) and outside it (1e-12…1e-1 beyond each edge and by each
//! vertex, a quarter of them at z = 0), on triangles of aspect b/a from 1 down to 1e-4 and
//! a/b from 1 down to 1e-4, heights z = 10^U(−14, 0.5)·diameter; every H_{m,n,4} with
//! m + n ≤ 4 and H_{m,n,2} with m + n ≤ 2, bound 1e-14 relative (measured worst 3.0e-15
//! with the τ orders by panel length, 1.5e-15 before).

use radcol::kernels::{self, Query, polar};
use radcol::precision::{Precision, Real};
use radcol::verify::rng::SplitMix64;
use rug::Float;

fn mp(q: [f64; 5], p: u32) -> Vec<Float> {
    let _g = Precision::set(512);
    let f = |v: f64| <Float as Real>::from_f64(v);
    let qq = Query::new(f(q[0]), f(q[1]), f(q[2]), f(q[3]), f(q[4]));
    let v = if p == 4 {
        kernels::h4_table(&qq, 4)
    } else {
        kernels::moments2(&qq)
    };
    v.expect("a value")
        .into_iter()
        .map(|x| Float::with_val(512, x))
        .collect()
}

fn points() -> Vec<[f64; 5]> {
    let mut rng = SplitMix64::new(0x901a);
    let mut u = || rng.uniform();
    let mut pts = Vec::new();
    for &(a, b) in &[
        (1.0, 1.0),
        (1.0, 0.3),
        (1.0, 0.13),
        (1.0, 1e-2),
        (1.0, 1e-4),
        (0.13, 1.0),
        (1e-2, 1.0),
        (1e-4, 1.0),
    ] {
        for k in 0..15 {
            // barycentric weights w1, w2 of (a,0), (a,b) (the rest on (0,0))
            let (mut w1, mut w2) = (u(), u());
            if w1 + w2 > 1.0 {
                (w1, w2) = (1.0 - w1, 1.0 - w2);
            }
            let d = 10f64.powf(-12.0 + 11.0 * u());
            match k % 5 {
                1 => w2 *= d,                        // near the bottom edge
                2 => (w1, w2) = (d * w1, d * w2),    // near the vertex (0,0)
                3 => w1 *= d,                        // near the hypotenuse
                4 => w1 = 1.0 - w2 - d * (1.0 - w2), // near the vertical edge
                _ => {}
            }
            let x = (w1 + w2) * a;
            let y = w2 * b;
            let z = 10f64.powf(-14.0 + 14.5 * u()) * a.hypot(b);
            pts.push([a, b, x, y, z]);
        }
        // feet outside: d = 1e-12…1e-1 (times the diameter) beyond an edge or a vertex
        let l = a.hypot(b);
        for k in 0..14 {
            let d = 10f64.powf(-12.0 + 11.0 * u()) * l;
            let w = u();
            let (x, y) = match k % 7 {
                0 => (w * a, -d),                            // below the bottom edge
                1 => (a + d, w * b),                         // beyond the vertical edge
                2 => (w * a - d * b / l, w * b + d * a / l), // above the hypotenuse
                3 => (-d, -d * w),                           // by the vertex (0,0)
                4 => (-d * w, d * w * 0.5),                  // by (0,0), in the wedge
                5 => (a + d * w, -d),                        // by the vertex (a,0)
                _ => (a + d * w, b + d),                     // by the vertex (a,b)
            };
            let z = if k % 4 == 3 {
                0.0
            } else {
                10f64.powf(-14.0 + 14.5 * u()) * l
            };
            pts.push([a, b, x, y, z]);
        }
    }
    pts
}

/// The polar route's tables (p = 4 to degree 4, p = 2 to degree 2) and each of their values
/// alone at `pts` against the 512-bit closed forms: (tables the route gave, worst relative
/// error and where).
fn against_512_bits(pts: &[[f64; 5]]) -> (usize, (f64, String)) {
    let mut worst = (0.0f64, String::new());
    let mut count = 0;
    for q in pts {
        let qq = Query::new(q[0], q[1], q[2], q[3], q[4]);
        for (p, deg) in [(4u32, 4u32), (2, 2)] {
            let Some(got) = polar::integrate(&qq, p, deg) else {
                continue;
            };
            count += 1;
            let want = mp(*q, p);
            for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                let e = (Float::with_val(512, *g - w) / w).to_f64().abs();
                if e > worst.0 || e.is_nan() {
                    worst = (e, format!("p {p} slot {i} at {q:?}"));
                }
            }
            // and each value alone (`polar::integrate_one`, the per-value entry points' route)
            for d in 0..=deg {
                for n in 0..=d {
                    let m = d - n;
                    let i = radcol::kernels::table::idx(m, n);
                    let one = polar::integrate_one(&qq, p, m, n).expect("as the table");
                    let e = (Float::with_val(512, one - &want[i]) / &want[i])
                        .to_f64()
                        .abs();
                    if e > worst.0 || e.is_nan() {
                        worst = (e, format!("p {p} ({m}, {n}) alone at {q:?}"));
                    }
                }
            }
        }
    }
    (count, worst)
}

#[test]
fn polar_within_1e_14_of_512_bits() {
    let (count, worst) = against_512_bits(&points());
    assert!(count >= 300, "the route applied to only {count} tables");
    assert!(worst.0 <= 1e-14, "worst {:.2e}: {}", worst.0, worst.1);
    eprintln!("polar: {count} tables, worst {:.2e}: {}", worst.0, worst.1);
}

/// The split outside Δ where its rays take the closed-form radial moments at every S = r/√c
/// from 8 up (feet 1e-4…1 diameters beyond an edge or a vertex, z = 0 or up to a diameter, on
/// fat and thin triangles): the same 512-bit closed forms, the same bound (measured worst
/// 1.4e-15, 224 tables).
#[test]
fn outside_split_within_1e_14_of_512_bits() {
    let mut rng = SplitMix64::new(0x0d7);
    let mut pts = Vec::new();
    for &(a, b) in &[(1.0, 1.0), (1.0, 0.3), (0.13, 1.0), (1.0, 1e-3)] {
        let l = f64::hypot(a, b);
        for k in 0..28 {
            let d = 10f64.powf(-4.0 + 4.0 * rng.uniform()) * l;
            let w = rng.uniform();
            let (x, y) = match k % 7 {
                0 => (w * a, -d),
                1 => (a + d, w * b),
                2 => (w * a - d * b / l, w * b + d * a / l),
                3 => (-d, -d * w),
                4 => (-d * w, d * w * 0.5),
                5 => (a + d * w, -d),
                _ => (a + d * w, b + d),
            };
            let z = if k % 3 == 0 {
                0.0
            } else {
                10f64.powf(-14.0 + 14.0 * rng.uniform()) * l
            };
            pts.push([a, b, x, y, z]);
        }
    }
    let (count, worst) = against_512_bits(&pts);
    assert!(count >= 200, "the route applied to only {count} tables");
    assert!(worst.0 <= 1e-14, "worst {:.2e}: {}", worst.0, worst.1);
    eprintln!(
        "outside: {count} tables, worst {:.2e}: {}",
        worst.0, worst.1
    );
}

/// Thin flat triangles (b/a = 1e-2…1e-7) with the foot inside and z small against the
/// distance to the triangle's ends: the points where the split integrates only the part
/// within a few local widths (or heights) of the foot in polar form and the two pieces
/// beyond by Gauss rules graded in ln|ξ − x|. Feet uniform in the triangle, near the
/// bottom edge or the hypotenuse (1e-9…1e-1 widths), near the apex, z = 1e-14…1e-1 times
/// the local width; plus the slowest inside points of `benches/h_cost.rs`. The same 512-bit
/// closed forms and bound.
#[test]
fn thin_split_within_1e_14_of_512_bits() {
    let mut rng = SplitMix64::new(0x5b17);
    let mut pts = vec![
        [
            1.4410924149479373e-1,
            2.1414678165785405e-5,
            5.368683009291936e-2,
            5.5882290178167005e-6,
            2.0540798622019644e-6,
        ],
        [
            3.1243807084454994e-1,
            3.183545547045436e-5,
            2.8199810250827795e-1,
            8.185623907438227e-6,
            1.33991349129939e-5,
        ],
        [
            4.0882057825799506e-1,
            8.11823424896573e-7,
            2.7732176966136535e-1,
            1.4140740756897798e-7,
            2.542272830889246e-9,
        ],
        [
            3.3095537703437417e-1,
            4.012824976502761e-7,
            2.530948958033861e-1,
            2.9515320196349956e-7,
            8.080177990879605e-13,
        ],
    ];
    for k in 0..64 {
        let a = 10f64.powf(-1.0 + 2.0 * rng.uniform());
        let theta = 10f64.powf(-7.0 + 5.0 * rng.uniform());
        let b = theta * a;
        let x = a * match k % 4 {
            3 => 10f64.powf(-4.0 * rng.uniform()),
            _ => 0.05 + 0.9 * rng.uniform(),
        };
        let w = theta * x;
        let d = 10f64.powf(-9.0 + 8.0 * rng.uniform());
        let y = match k % 4 {
            1 => d * w,
            2 => w * (1.0 - d),
            _ => w * rng.uniform(),
        };
        let z = 10f64.powf(-14.0 + 13.0 * rng.uniform()) * w;
        pts.push([a, b, x, y, z]);
    }
    let (count, worst) = against_512_bits(&pts);
    assert!(count >= 120, "the route applied to only {count} tables");
    assert!(worst.0 <= 1e-14, "worst {:.2e}: {}", worst.0, worst.1);
    eprintln!(
        "thin split: {count} tables, worst {:.2e}: {}",
        worst.0, worst.1
    );
}

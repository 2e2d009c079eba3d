//! Inputs the worst-case hunter (`radcol hunt --kernel collocation --budget 400 --seed S`)
//! found where radcol's f64 collocation integral was far off: needles 1e-8…2.5e-7 wide with
//! p low beside the tip or beside a sliver left by the tangent-plane clip (relative errors
//! before the graded route, in the order below: 5.6 (−1.5e-16 against 3.26e-17), 2.2e-3,
//! 4.8e-8, 1.5e-4, 4.5e-1, and for the open one a negative value, −9e-16 against 4.1e-18).
//! The seeds name the hunts that found them. The expected values are
//! Lambert's point-to-polygon formula at 512 bits (`verify::lambert`, which uses no H function
//! and none of the f64 routes); the bound is 1e-14 relative, or 4× the input sensitivity (one
//! ulp of each of the 15 inputs, at 256 bits) where that is larger, as in tests/colloc_mpmath.

use radcol::collocation::{Triangle, integral};
use radcol::geometry::{lift, unit};
use radcol::precision::Precision;
use rug::Float;

mod sensitivity;

type Case = (&'static str, [f64; 3], [f64; 3], [[f64; 3]; 3]);

const FINDS: [Case; 5] = [
    (
        "tip of a 3.6e-8 needle, tilted normal (the note's find)",
        [
            -7.723432811273827e-7,
            0.00002912555205464872,
            1.623363090861481e-7,
        ],
        [
            -0.14170996582171605,
            -0.0005020850517918425,
            -0.9899080934598974,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5958827074611597, 3.6387036655701133e-8, 0.0],
        ],
    ),
    (
        "seed 7",
        [
            0.9999999881225634,
            5.081437972857418e-09,
            4.52373079299134e-12,
        ],
        [
            -0.0012870824684412963,
            0.0035617211127470672,
            -0.9999928287550038,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.6473224850771101, 2.5474308228609065e-07, 0.0],
        ],
    ),
    (
        "seed 11",
        [
            7.1831669301708255e-09,
            -1.058826140055855e-09,
            2.305852074514206e-12,
        ],
        [
            -0.0007609051825582474,
            -0.00040447073989333706,
            -0.999999628713293,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.20969658572956276, 4.566647264581608e-05, 0.0],
        ],
    ),
    (
        "seed 1",
        [
            0.9999999999505462,
            5.996887338491945e-10,
            1.6529077934684042e-13,
        ],
        [-0.7997625953867294, 0.2779639991712801, -0.53208627701247],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.4429040692022646, 1.0849181147599877e-08, 0.0],
        ],
    ),
    (
        "seed 2",
        [4.633723735514654e-11, 8.328402281205646e-11, 1e-14],
        [
            -1.3793479858006993e-07,
            -1.493996909956882e-07,
            -0.9999999999999793,
        ],
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.2746785568031061, 1e-08, 0.0],
        ],
    ),
];

/// Open: p 2.2e-10 beside the tip of a 1e-8 needle at z = 1e-14, the tangent plane cutting
/// the tip at 6.6e-11: 1.4e-9 relative (was 2.2e2, a negative value), input sensitivity 2.3e-15.
const OPEN: Case = (
    "seed 3",
    [-8.066259185061173e-12, 2.2354489416091075e-10, 1e-14],
    [
        1.064875900194359e-05,
        4.900854026268888e-05,
        -0.9999999987423834,
    ],
    [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.6761460632343731, 1e-08, 0.0],
    ],
);
const OPEN_BOUND: f64 = 4e-9;

fn lambert_512(c: &Case) -> Float {
    let _g = Precision::set(512);
    let v: Vec<[Float; 3]> = c.3.iter().map(lift).collect();
    let t = Triangle::<Float>::from_vertices([v[0].clone(), v[1].clone(), v[2].clone()]).unwrap();
    let np = unit(&lift::<Float>(&c.2)).unwrap();
    radcol::verify::lambert::lambert(&lift(&c.1), &np, &t.n, &t.v)
}

/// The input sensitivity of I at a case (`tests/sensitivity`).
fn sensitivity(c: &Case) -> f64 {
    sensitivity::collocation_sensitivity(c.1, c.2, c.3)
}

fn rel(c: &Case) -> f64 {
    let t = Triangle::from_vertices(c.3).unwrap();
    let got = integral(&c.1, &c.2, &t).unwrap();
    let want = lambert_512(c);
    assert!(want > 0.0, "{}: the reference is positive", c.0);
    let _g = Precision::set(512);
    ((Float::with_val(512, got) - &want).abs() / want).to_f64()
}

#[test]
fn hunter_finds_beside_needle_tips_within_bound() {
    for c in &FINDS {
        let e = rel(c);
        let bound = 1e-14f64.max(4.0 * sensitivity(c));
        eprintln!("{}: {e:.2e} (bound {bound:.1e})", c.0);
        assert!(e <= bound, "{}: {e:.2e} > {bound:.1e}", c.0);
    }
    let e = rel(&OPEN);
    eprintln!("{} (open): {e:.2e} (bound {OPEN_BOUND:e})", OPEN.0);
    assert!(e <= OPEN_BOUND, "{}: {e:.2e}", OPEN.0);
}

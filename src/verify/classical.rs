//! Classical closed-form view factors of rectangles, from the heat-transfer literature, as
//! the independent reference for radcol's polygon-to-polygon view factors
//! ([`crate::viewfactor`]): Howell's catalogue C-11 (directly opposed parallel rectangles) and
//! C-14 (perpendicular rectangles with a common edge), and Gross, Spindler & Hahne (1981) for
//! parallel rectangles at any offset. None of them shares code with the contour sum of
//! [`crate::viewfactor`]: each is its own textbook formula.
//!
//! The textbook forms cancel in f64 when the rectangles are small against their distance, so
//! each is evaluated at 256 bits (MPFR) and rounded to f64 once. `tests/viewfactor.rs` checks
//! the unit-cube values of C-11 and C-14 against the published digits and C-11 against the
//! offset form of Gross et al.; `docs/viewfactors.md` (`radcol report --page viewfactors`) uses
//! them as its reference column.

use crate::precision::{Precision, Real};
use rug::Float as M;

/// A closed form evaluated at 256 bits, rounded to f64.
fn at256(f: impl FnOnce() -> M) -> f64 {
    let _g = Precision::set(256);
    f().to_f64()
}

fn m(x: f64) -> M {
    M::from_f64(x)
}

/// Howell C-11: F between directly opposed parallel rectangles a × b at distance c.
pub fn parallel_opposed(a: f64, b: f64, c: f64) -> f64 {
    at256(|| {
        let (x, y) = (m(a) / m(c), m(b) / m(c));
        let (x2, y2) = (x.sqr(), y.sqr());
        let one = M::one();
        let sy = (one.clone() + &y2).sqrt();
        let sx = (one.clone() + &x2).sqrt();
        let t = ((one.clone() + &x2) * (one.clone() + &y2) / (one.clone() + &x2 + &y2)).ln()
            * m(0.5)
            + x.clone() * &sy * (x.clone() / &sy).atan()
            + y.clone() * &sx * (y.clone() / &sx).atan()
            - x.clone() * Real::atan(&x)
            - y.clone() * Real::atan(&y);
        t * m(2.0) / (M::pi() * x * y)
    })
}

/// Howell C-14: perpendicular rectangles with a common edge of length l; the emitter is
/// w wide, the receiver h high. Returns F from the w × l rectangle to the h × l one.
pub fn perpendicular_common_edge(w: f64, h: f64, l: f64) -> f64 {
    at256(|| {
        let (ww, hh) = (m(w) / m(l), m(h) / m(l));
        let (w2, h2) = (ww.sqr(), hh.sqr());
        let one = M::one();
        let s = (w2.clone() + &h2).sqrt();
        let a = (one.clone() + &w2) * (one.clone() + &h2) / (one.clone() + &w2 + &h2);
        let b = w2.clone() * (one.clone() + &w2 + &h2) / ((one.clone() + &w2) * (w2.clone() + &h2));
        let c = h2.clone() * (one.clone() + &h2 + &w2) / ((one.clone() + &h2) * (h2.clone() + &w2));
        let t = ww.clone() * (one.clone() / &ww).atan() + hh.clone() * (one.clone() / &hh).atan()
            - s.clone() * (one.clone() / &s).atan()
            + (a.ln() + w2 * b.ln() + h2 * c.ln()) * m(0.25);
        t / (M::pi() * ww)
    })
}

/// Gross, Spindler & Hahne (1981): parallel rectangles `[x1,x2]×[y1,y2]` at z = 0 and
/// `[ξ1,ξ2]×[η1,η2]` at z = c; returns A_1 F_12.
pub fn parallel_general(x: [f64; 2], y: [f64; 2], xi: [f64; 2], eta: [f64; 2], c: f64) -> f64 {
    at256(|| {
        let c = m(c);
        let g = |u: M, v: M| {
            let pv = (v.sqr() + c.sqr()).sqrt();
            let pu = (u.sqr() + c.sqr()).sqrt();
            (u.clone() * &pv * (u.clone() / &pv).atan()
                + v.clone() * &pu * (v.clone() / &pu).atan()
                - c.sqr() * m(0.5) * (u.sqr() + v.sqr() + c.sqr()).ln())
                / (M::pi() * m(2.0))
        };
        let mut s = M::zero();
        for (i, xi_) in x.iter().enumerate() {
            for (j, yj) in y.iter().enumerate() {
                for (k, xk) in xi.iter().enumerate() {
                    for (l, el) in eta.iter().enumerate() {
                        let t = g(m(*xi_) - m(*xk), m(*yj) - m(*el));
                        if (i + j + k + l) % 2 == 0 {
                            s += t;
                        } else {
                            s -= t;
                        }
                    }
                }
            }
        }
        s
    })
}

/// Axis rectangle in the plane z = z0 with normal ±z (counter-clockwise about it).
pub fn rect_z(x: [f64; 2], y: [f64; 2], z0: f64, up: bool) -> Vec<[f64; 3]> {
    let mut v = vec![
        [x[0], y[0], z0],
        [x[1], y[0], z0],
        [x[1], y[1], z0],
        [x[0], y[1], z0],
    ];
    if !up {
        v.reverse();
    }
    v
}

/// Rectangle in the plane x = x0, normal +x: y ∈ `[y0,y1]`, z ∈ `[z0,z1]`.
pub fn rect_x(y: [f64; 2], z: [f64; 2], x0: f64) -> Vec<[f64; 3]> {
    vec![
        [x0, y[0], z[0]],
        [x0, y[1], z[0]],
        [x0, y[1], z[1]],
        [x0, y[0], z[1]],
    ]
}

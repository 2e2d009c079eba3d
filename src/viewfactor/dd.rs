//! Double-double numbers (an unevaluated sum hi + lo of two f64, about 106 bits) for the
//! few exact-input polynomials of the far route ([`super::far`]): the triple products of
//! vertex differences whose f64 rounding would dominate its error where a polygon is seen
//! nearly edge-on. Knuth's TwoSum ([`crate::precision::eft::two_sum`]) and the FMA product
//! error; each operation's relative error is below about 2⁻¹⁰⁴ (Dekker 1971).

use crate::precision::eft::two_sum;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

impl Dd {
    pub fn new(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }
    /// a − b exactly (two f64 inputs).
    pub fn diff(a: f64, b: f64) -> Dd {
        let (hi, lo) = two_sum(a, -b);
        Dd { hi, lo }
    }
    pub fn scale(self, x: f64) -> Dd {
        self * Dd::new(x)
    }
}

impl std::ops::Add for Dd {
    type Output = Dd;
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (hi, lo) = two_sum(s, e + self.lo + o.lo);
        Dd { hi, lo }
    }
}

impl std::ops::Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl std::ops::Sub for Dd {
    type Output = Dd;
    fn sub(self, o: Dd) -> Dd {
        self + (-o)
    }
}

impl std::ops::Mul for Dd {
    type Output = Dd;
    fn mul(self, o: Dd) -> Dd {
        let p = self.hi * o.hi;
        let e = self.hi.mul_add(o.hi, -p);
        let (hi, lo) = two_sum(p, e + (self.hi * o.lo + self.lo * o.hi));
        Dd { hi, lo }
    }
}

pub type V3dd = [Dd; 3];

/// u − v exactly for f64 vectors.
pub fn vdiff(u: &[f64; 3], v: &[f64; 3]) -> V3dd {
    std::array::from_fn(|i| Dd::diff(u[i], v[i]))
}

pub fn cross(u: &V3dd, v: &V3dd) -> V3dd {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

pub fn dot(u: &V3dd, v: &V3dd) -> Dd {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

//! The paper's test solutions (docs/conventions.md §4) and their emission, for Tables 3–6:
//!
//! ```text
//! u(q) = e^{−γ(s−d)} (s−d)^β  for s = ⟨q, axis⟩ > d,  0 otherwise      (on the source rectangles)
//! E(p) = u(p) − c ∫_S G(p,q) u(q) dS_q                                   (the paper's (1), V = 1)
//! ```
//!
//! - model 2 ([`model2`]): u = z^β on S2 (the plane y = 0), 0 on S1 (axis z, d = 0, γ = 0);
//!   there is no occluder.
//! - model 3 ([`model3`]): u = e^{−γ(x−d)}(x−d)^β on S4, d = 240, γ = 0.02, β = 0.5. u's support
//!   (S4, x > 240) is seen whole from every point of S1 (the wall's shadow from S1's point x₁
//!   is x < 240 − x₁ ≤ 240, [`super::model3::shadow_edge`]) and from S3 (nothing lies between
//!   y = 0 and the wall), and S2 is behind S4: so V = 1 in ∫ G u is exact for every node.
//!
//! **How ∫ G u is computed** ([`TestSolution::ku`]). On a source rectangle, with a the
//! coordinate along the edge ⟂ axis and s along the axis, q − p = (a−a₀) ê_a + (s−s_p) axis
//! − h n_q (h the height of p above the rectangle, (a₀, s_p) its foot), so
//! G = h (λ(s) + n_a x) / (x² + B(s))², x = a − a₀, B = (s−s_p)² + h², λ = (s−s_p) n_s − h n_n.
//! The a-integral is closed-form (restricted to ⟨q−p, n_p⟩ > 0, the clipping half-line):
//!
//! ```text
//! ∫_{x₁}^{x₂} (λ + n_a x)/(x²+B)² dx = λ [ (x₂−x₁)(B−x₁x₂) / (2B D) + atan2((x₂−x₁)√B, B+x₁x₂) / (2B^{3/2}) ]
//!                                     + n_a (x₂−x₁)(x₁+x₂) / (2D),     D = (x₁²+B)(x₂²+B)
//! ```
//!
//! (differences taken in closed form: no cancellation). The s-integral is adaptive
//! Gauss–Legendre ([`crate::quadrature::adaptive`], 10 points, relative tolerance 1e-14) after
//! s = d + L σ² when the support starts inside the rectangle's s-range (removes the (s−d)^β
//! endpoint singularity: the integrand becomes σ^{2β+1}·smooth), with breakpoints graded
//! geometrically toward p's foot s_p (s_p ± h·2^k, k = −6..20), where B is smallest. Accuracy:
//! better than 1e-12 relative to ∫ G u, checked in tests/testsol.rs against a 2-D graded tensor
//! Gauss rule on G itself (no closed form inside) and, for β = 0 and β = 1, against the analytic
//! collocation integrals of [`crate::collocation`].

use crate::geometry::{V3, dot, norm, positive, scale, sub};
use crate::quadrature::adaptive;
use crate::radiosity::Rect;
use std::fmt;

/// Why E(p) has no value.
#[derive(Clone, Debug, PartialEq)]
pub enum TestSolError {
    /// A coordinate or parameter is NaN or infinite.
    NonFinite,
    /// β ≤ −1 (u not integrable) or γ, d not finite.
    BadProfile { beta: f64 },
    /// The axis is not parallel to an edge of a source rectangle (or the edges are not
    /// perpendicular).
    BadAxis { rect: usize },
    /// A rectangle index beyond the scene.
    NoSuchRect { rect: usize },
    /// The adaptive rule did not reach 1e-12 relative.
    NoConvergence { value: f64, error: f64 },
}

impl fmt::Display for TestSolError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TestSolError::NonFinite => write!(f, "an input is not a finite number"),
            TestSolError::BadProfile { beta } => write!(
                f,
                "bad test solution: β = {beta} must be > −1 and γ, d finite"
            ),
            TestSolError::BadAxis { rect } => write!(
                f,
                "the axis of u is not parallel to an edge of source rectangle {rect} (or its edges are not perpendicular)"
            ),
            TestSolError::NoSuchRect { rect } => write!(f, "no rectangle {rect} in the scene"),
            TestSolError::NoConvergence { value, error } => write!(
                f,
                "the emission integral did not converge: {value:e} ± {error:e}"
            ),
        }
    }
}

impl std::error::Error for TestSolError {}

/// u(s) = e^{−γ(s−d)} (s−d)^β for s > d, else 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    pub beta: f64,
    pub gamma: f64,
    pub d: f64,
}

impl Profile {
    pub fn at(&self, s: f64) -> f64 {
        if s > self.d {
            let t = s - self.d;
            (-self.gamma * t).exp() * t.powf(self.beta)
        } else {
            0.0
        }
    }
    fn check(&self) -> Result<(), TestSolError> {
        if !positive(&(self.beta + 1.0))
            || !self.beta.is_finite()
            || !self.gamma.is_finite()
            || !self.d.is_finite()
        {
            return Err(TestSolError::BadProfile { beta: self.beta });
        }
        Ok(())
    }
}

/// A test solution on a scene of rectangles: u = profile(⟨q, axis⟩) on `sources`, 0 elsewhere.
#[derive(Clone, Debug)]
pub struct TestSolution {
    pub rects: Vec<Rect>,
    pub sources: Vec<usize>,
    /// Unit vector.
    pub axis: V3<f64>,
    pub profile: Profile,
}

/// Model 2's test solution u = z^β on S2.
pub fn model2(beta: f64) -> TestSolution {
    TestSolution {
        rects: super::models::model(2).expect("model 2"),
        sources: vec![1],
        axis: [0.0, 0.0, 1.0],
        profile: Profile {
            beta,
            gamma: 0.0,
            d: 0.0,
        },
    }
}

/// Model 3's test solution u = e^{−γ(x−d)}(x−d)^β on S4 (β = 0.5, γ = 0.02, d = 240), on the
/// rectangles of [`super::model3::model3`] (S4 whole, or its two halves).
pub fn model3(discontinuity: bool) -> TestSolution {
    let (rects, _) = super::model3::model3(discontinuity);
    let sources = if discontinuity { vec![3, 4] } else { vec![3] };
    TestSolution {
        rects,
        sources,
        axis: [1.0, 0.0, 0.0],
        profile: Profile {
            beta: 0.5,
            gamma: 0.02,
            d: super::model3::D,
        },
    }
}

/// The geometry of one source rectangle in the (a, s) coordinates of the module docs.
struct Frame {
    origin: V3<f64>,
    ea: V3<f64>,
    la: f64,
    s0: f64,
    s1: f64,
    nq: V3<f64>,
}

impl TestSolution {
    /// u at a point q of rectangle `rect` (0 off the sources).
    pub fn u(&self, rect: usize, q: &V3<f64>) -> f64 {
        if self.sources.contains(&rect) {
            self.profile.at(dot(q, &self.axis))
        } else {
            0.0
        }
    }

    fn frame(&self, rect: usize) -> Result<Frame, TestSolError> {
        let r = self
            .rects
            .get(rect)
            .ok_or(TestSolError::NoSuchRect { rect })?;
        let (lu, lv) = (norm(&r.eu), norm(&r.ev));
        let (cu, cv) = (dot(&r.eu, &self.axis) / lu, dot(&r.ev, &self.axis) / lv);
        let ortho = dot(&r.eu, &r.ev).abs() <= 1e-12 * lu * lv;
        let (ea, la, es) = if ortho && (cu.abs() - 1.0).abs() < 1e-12 && cv.abs() < 1e-12 {
            (scale(&r.ev, &(1.0 / lv)), lv, r.eu)
        } else if ortho && (cv.abs() - 1.0).abs() < 1e-12 && cu.abs() < 1e-12 {
            (scale(&r.eu, &(1.0 / lu)), lu, r.ev)
        } else {
            return Err(TestSolError::BadAxis { rect });
        };
        let sc = dot(&r.corner, &self.axis);
        let se = sc + dot(&es, &self.axis);
        Ok(Frame {
            origin: r.corner,
            ea,
            la,
            s0: sc.min(se),
            s1: sc.max(se),
            nq: scale(&r.normal, &(1.0 / norm(&r.normal))),
        })
    }

    /// ∫_S G(p,q) u(q) dS_q over all source rectangles (V = 1; see the module docs).
    pub fn ku(&self, p: &V3<f64>, np: &V3<f64>) -> Result<f64, TestSolError> {
        if p.iter().chain(np.iter()).any(|x| !x.is_finite()) {
            return Err(TestSolError::NonFinite);
        }
        self.profile.check()?;
        let nn = norm(np);
        if !positive(&nn) {
            return Err(TestSolError::NonFinite);
        }
        let np = scale(np, &(1.0 / nn));
        let mut sum = 0.0;
        for &r in &self.sources {
            sum += self.ku_rect(r, p, &np)?;
        }
        Ok(sum)
    }

    /// E(p) = u(p) − c ∫ G u for a point p of rectangle `rect` with normal np.
    pub fn emission(
        &self,
        rect: usize,
        p: &V3<f64>,
        np: &V3<f64>,
        c: f64,
    ) -> Result<f64, TestSolError> {
        if !c.is_finite() {
            return Err(TestSolError::NonFinite);
        }
        Ok(self.u(rect, p) - c * self.ku(p, np)?)
    }

    fn ku_rect(&self, rect: usize, p: &V3<f64>, np: &V3<f64>) -> Result<f64, TestSolError> {
        let f = self.frame(rect)?;
        let pr = sub(p, &f.origin);
        // h = ⟨p − q, n_q⟩ for every q of the rectangle; h ≤ 0: p behind (or in) it, G = 0
        let h = dot(&pr, &f.nq);
        if !positive(&h) {
            return Ok(0.0);
        }
        let a0 = dot(&pr, &f.ea);
        let sp = dot(p, &self.axis);
        let (na, ns, nnq) = (dot(&f.ea, np), dot(&self.axis, np), dot(&f.nq, np));
        let (x1, x2) = (-a0, f.la - a0);
        let prof = self.profile;
        // ∫ over a at fixed s, closed form, clipped to λ + n_a x > 0
        let inner = move |s: f64| -> f64 {
            let ds = s - sp;
            let b = ds * ds + h * h;
            let lam = ds * ns - h * nnq;
            let (mut lo, mut hi) = (x1, x2);
            if na == 0.0 {
                if !positive(&lam) {
                    return 0.0;
                }
            } else {
                let root = -lam / na;
                if na > 0.0 {
                    lo = lo.max(root);
                } else {
                    hi = hi.min(root);
                }
            }
            if !positive(&(hi - lo)) {
                return 0.0;
            }
            let d = (lo * lo + b) * (hi * hi + b);
            let w = hi - lo;
            let r = b.sqrt();
            let f0 = w * (b - lo * hi) / (2.0 * b * d) + (w * r).atan2(b + lo * hi) / (2.0 * b * r);
            let f1 = w * (lo + hi) / (2.0 * d);
            h * (lam * f0 + na * f1)
        };
        let s_lo = f.s0.max(prof.d);
        let s_hi = f.s1;
        if !positive(&(s_hi - s_lo)) {
            return Ok(0.0);
        }
        // breakpoints in s: graded toward the foot s_p, and where the clipping line meets
        // the a-range's ends (kinks of the integrand)
        let mut pts = vec![s_lo, s_hi];
        for k in -6..=20 {
            let g = h * 2f64.powi(k);
            pts.push(sp - g);
            pts.push(sp + g);
        }
        pts.push(sp);
        if ns != 0.0 {
            for x in [x1, x2] {
                pts.push(sp + (h * nnq - na * x) / ns);
            }
        }
        let singular = prof.d >= f.s0 && prof.beta != 0.0;
        let len = s_hi - s_lo;
        let est = if singular {
            // s = s_lo + L σ², ds = 2Lσ dσ
            let mut sig: Vec<f64> = pts
                .iter()
                .filter(|s| **s >= s_lo && **s <= s_hi)
                .map(|s| ((s - s_lo) / len).sqrt())
                .collect();
            sig.extend([0.0, 1.0]);
            let g = |t: &f64| {
                let s = s_lo + len * t * t;
                prof.at(s) * inner(s) * 2.0 * len * t
            };
            adaptive::integrate(g, &sig, 10, &1e-14, 4000)
        } else {
            let ss: Vec<f64> = pts
                .into_iter()
                .filter(|s| *s >= s_lo && *s <= s_hi)
                .collect();
            let g = |s: &f64| prof.at(*s) * inner(*s);
            adaptive::integrate(g, &ss, 10, &1e-14, 4000)
        };
        let value = est.value;
        if !value.is_finite() || !(est.converged || est.error <= 1e-12 * value.abs()) {
            return Err(TestSolError::NoConvergence {
                value,
                error: est.error,
            });
        }
        Ok(value)
    }
}

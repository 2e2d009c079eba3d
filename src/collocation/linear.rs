//! Linear-weighted collocation integrals, fully analytic (docs/conventions.md §2: degree r = 1 needs
//! H_{m,n,4} with m + n ≤ 2; the paper's (84) with a linear weight):
//!
//! ```text
//! ∫_Δ G(p,q) λ_k(q) dS_q,   k = 0, 1, 2   (λ_k the barycentric coordinates of Δ)
//! ```
//!
//! On each standard piece ([`crate::geometry::split_right`]) with legs e₁, e₂ and p at local
//! (x, y, z), q − p = u e₁ + v e₂ − z n_q with (u, v) = (ξ − x, η − y), and a linear λ is
//! λ(p*) + u (∇λ·e₁) + v (∇λ·e₂) with p* the foot of p on Δ's plane. With
//! G = z (α u + β v − z γ)/D² (α = e₁·n_p, β = e₂·n_p, γ = n_q·n_p), the piece gives
//!
//! ```text
//! ∫ G     = z K₀,               K₀ = α J₁₀ + β J₀₁ − zγ J₀₀
//! ∫ G u   = z K₁,               K₁ = α J₂₀ + β J₁₁ − zγ J₁₀
//! ∫ G v   = z K₂,               K₂ = α J₁₁ + β J₀₂ − zγ J₀₁
//! ```
//!
//! with the moments about P of degree ≤ 2 of [`second`] (J₂₀, J₀₂ through H_{0,0,2}). Summed
//! over the pieces, S = Σ K₀ and the in-plane vector M = Σ (K₁ e₁ + K₂ e₂) = ∫ G (q − p*)/z
//! do not depend on the piece frames, and ∫ G λ_k = z [λ_k(p*) S + ∇λ_k · M].
//!
//! The parts are those of [`super::integral`]: the star about P* (`super::star::plan` and
//! `super::star::for_each_part`: signed right triangles with P* at the corner, edge
//! distances from the double-double triple product, recentring near edges and vertices), so
//! P is at (x, y) = (0, 0) (or a small offset ≤ 4z) in every part's frame and loses nothing
//! to local coordinates; the altitude split ([`crate::geometry::split_right`]) where the plan
//! falls back to it, and also where P* is outside and the star's parts cancel (Σ|K₀|/|S|)
//! by more than the split's loss |Δ|/d (thin triangles seen from beside), and for z ≥ |Δ|/16
//! (the split then loses ≤ 16ε and its pieces are cheaper: without that rule the star's thin
//! far parts made the model-1 pairs 20× slower). Clipping behind
//! p's tangent plane, z < 0 / z = 0 and the singular case are as in [`super::integral`] (the
//! weights stay those of the whole Δ). In f64, when p is at least one diameter from Δ and Δ
//! is wholly in front, one
//! collapsed Gauss rule gives all four integrals (`far`). Everything else is generic over
//! [`Real`]; multiple precision adds guard bits for the final combination (it cancels like
//! distance/diameter).

mod far;
pub mod second;

use super::{CollocationError, Triangle, clip_front, height, in_closed};
use crate::geometry::polygon::fan;
use crate::geometry::{
    Piece, V3, add, area_vector, cross, dot, norm, scale, split_right, sub, unit,
};
use crate::kernels::Query;
use crate::precision::{Real, with_guard_bits};

/// ∫_Δ G and ∫_Δ G λ_k for the three barycentric coordinates of Δ (Σ_k λ_k = 1, so the three
/// weighted integrals sum to `g` up to rounding; `g` itself is formed directly).
#[derive(Clone, Debug, PartialEq)]
pub struct LinearMoments<R> {
    pub g: R,
    pub lambda: [R; 3],
}

impl<R: Real> LinearMoments<R> {
    fn zero() -> Self {
        LinearMoments {
            g: R::zero(),
            lambda: [R::zero(), R::zero(), R::zero()],
        }
    }
    /// ∫_Δ G φ for the linear φ with vertex values `f` (φ = Σ f_k λ_k).
    pub fn apply(&self, f: &[R; 3]) -> R {
        self.lambda[0].clone() * &f[0]
            + self.lambda[1].clone() * &f[1]
            + self.lambda[2].clone() * &f[2]
    }
}

/// (∫_Δ G, ∫_Δ G λ₁, ∫_Δ G λ₂) with clipping (module docs); ∫ G λ₀ is the first minus the
/// other two, or take [`lambda_moments`].
pub fn linear_moments<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
) -> Result<[R; 3], CollocationError> {
    let m = lambda_moments(p, np, tri)?;
    let [_, l1, l2] = m.lambda;
    Ok([m.g, l1, l2])
}

/// ∫_Δ G and the three ∫_Δ G λ_k in one call (module docs).
pub fn lambda_moments<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
) -> Result<LinearMoments<R>, CollocationError> {
    guarded(p, np, tri, None)
}

/// [`lambda_moments`] with Δ's standard pieces computed once by the caller (matrix assembly);
/// they are used whenever no clipping is needed.
pub fn lambda_moments_prepared<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
    pieces: &[Piece<R>],
) -> Result<LinearMoments<R>, CollocationError> {
    guarded(p, np, tri, Some(pieces))
}

/// Multiple precision: run at extra bits (the combination λ(p*)·S + ∇λ·M cancels like
/// |p − centroid|/diam), rounding the result back. f64: as it is.
fn guarded<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
    pieces: Option<&[Piece<R>]>,
) -> Result<LinearMoments<R>, CollocationError> {
    if p.iter().chain(np.iter()).any(|c| !c.is_finite()) {
        return Err(CollocationError::NonFinite);
    }
    if R::FIXED {
        return evaluate(p, np, tri, pieces);
    }
    let diam = (0..3)
        .map(|i| norm(&sub(&tri.v[(i + 1) % 3], &tri.v[i])).to_f64())
        .fold(0.0, f64::max);
    let dist = norm(&sub(p, &tri.centroid())).to_f64();
    let lev = (dist / diam).max(1.0).log2().ceil().min(1024.0) as u32;
    let input = (p.clone(), np.clone(), (tri.v.clone(), tri.n.clone()));
    // the prepared pieces are at the working precision: split again at the wide one
    let wide = with_guard_bits::<R, _, _>(2 * lev + 16, &input, |(p, np, t)| {
        let tri = Triangle {
            v: t.0.clone(),
            n: t.1.clone(),
        };
        evaluate(p, np, &tri, None).map(|m| {
            [
                m.g,
                m.lambda[0].clone(),
                m.lambda[1].clone(),
                m.lambda[2].clone(),
            ]
        })
    });
    let [g, l0, l1, l2] = wide?;
    Ok(LinearMoments {
        g,
        lambda: [l0, l1, l2],
    })
}

fn evaluate<R: Real>(
    p: &V3<R>,
    np: &V3<R>,
    tri: &Triangle<R>,
    pieces: Option<&[Piece<R>]>,
) -> Result<LinearMoments<R>, CollocationError> {
    let np = unit(np).ok_or(CollocationError::BadNormal)?;
    let z = height(p, tri);
    if z < R::zero() {
        return Ok(LinearMoments::zero());
    }
    if z.is_zero() {
        return if in_closed(p, tri) {
            Err(CollocationError::Singular)
        } else {
            Ok(LinearMoments::zero())
        };
    }
    let unclipped = tri.v.iter().all(|q| dot(&sub(q, p), &np) >= R::zero());
    if unclipped && R::FIXED {
        let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
        let t = [f(&tri.v[0]), f(&tri.v[1]), f(&tri.v[2])];
        if let Some([g, l0, l1, l2]) = far::moments(&f(p), &f(&np), &t, &f(&tri.n), z.to_f64()) {
            return Ok(LinearMoments {
                g: R::from_f64(g),
                lambda: [R::from_f64(l0), R::from_f64(l1), R::from_f64(l2)],
            });
        }
    }
    let mut acc = Acc::new();
    // the altitude split loses ~ε|Δ|/z in P's local coordinates: at most 16ε for z ≥ |Δ|/16,
    // where it is kept (its per-piece moments are much cheaper than the star's thin parts)
    let diam = (0..3)
        .map(|i| norm(&sub(&tri.v[(i + 1) % 3], &tri.v[i])))
        .fold(R::zero(), |a, b| a.max(b));
    let plan = if z.clone().ldexp(4) >= diam {
        if tri.v.iter().all(|q| dot(&sub(q, p), &np) <= R::zero()) {
            return Ok(LinearMoments::zero());
        }
        super::star::Plan::Split
    } else {
        super::star::plan(p, &np, tri, &z)
    };
    if matches!(plan, super::star::Plan::Empty) {
        return Ok(LinearMoments::zero());
    }
    let mut split = true;
    if let super::star::Plan::Star(segs, off, split_loss) = plan {
        let zg = dot(&tri.n, &np) * &z;
        super::star::for_each_part(&segs, &off, &z, |part| {
            acc.add(&part.e1, &part.e2, &part.query, &np, &zg, part.positive)
        })?;
        // P* outside: the signed parts cancel, by Σ|parts|/|S| (measured here: thin polygons
        // seen from beside cancel far more than the plan's (d/z)² model); the altitude split
        // loses ~|Δ|/d instead, so it is taken when that is the smaller loss
        split = split_loss.is_some_and(|loss| {
            let cancel = acc.mag.to_f64() / acc.s.to_f64().abs();
            cancel.is_nan() || cancel > loss
        });
        if split {
            acc = Acc::new();
        }
    }
    if split {
        match pieces {
            Some(pieces) if unclipped => acc.add_pieces(p, &np, &tri.n, &z, pieces)?,
            _ => {
                // about a local origin (a vertex of Δ), as `collocation::integral`: S and M
                // do not depend on it, and the pieces' coordinates carry errors of Δ's size
                let o = &tri.v[0];
                let pl = sub(p, o);
                let vl = [sub(&tri.v[0], o), sub(&tri.v[1], o), sub(&tri.v[2], o)];
                let poly = clip_front(&pl, &np, &vl);
                for t in fan(&poly) {
                    acc.add_pieces(&pl, &np, &tri.n, &z, &split_right(&t))?;
                }
            }
        }
    }
    // ∇λ_k = n × (v_{k+2} − v_{k+1}) / (2|Δ|) (signed area, so either vertex order works);
    // λ_k(p*) = ∇λ_k·(p − w) for w = v_{k+1} or v_{k+2} (λ_k = 0 there, ∇λ_k ⟂ n): the one
    // nearer p, so that λ_k(p*) ≈ 0 near that edge is not a difference of O(1) terms
    let area2 = dot(&area_vector(&tri.v), &tri.n);
    let lambda = [0, 1, 2].map(|k| {
        let (a, b) = (&tri.v[(k + 1) % 3], &tri.v[(k + 2) % 3]);
        let grad = scale(&cross(&tri.n, &sub(b, a)), &(R::one() / &area2));
        let (da, db) = (sub(p, a), sub(p, b));
        let near = if dot(&db, &db) < dot(&da, &da) {
            db
        } else {
            da
        };
        let foot = dot(&grad, &near);
        (foot * &acc.s + dot(&grad, &acc.m)) * &z
    });
    Ok(LinearMoments {
        g: acc.s * &z,
        lambda,
    })
}

/// S = Σ K₀ and M = Σ (K₁ e₁ + K₂ e₂) over the pieces (module docs).
struct Acc<R> {
    s: R,
    m: V3<R>,
    /// Σ |K₀| over the parts (the cancellation in S).
    mag: R,
}

impl<R: Real> Acc<R> {
    fn new() -> Self {
        Acc {
            s: R::zero(),
            m: [R::zero(), R::zero(), R::zero()],
            mag: R::zero(),
        }
    }

    /// One (signed) right triangle with unit legs e₁, e₂ and P at the query's (x, y, z).
    fn add(
        &mut self,
        e1: &V3<R>,
        e2: &V3<R>,
        q: &Query<R>,
        np: &V3<R>,
        zg: &R,
        positive: bool,
    ) -> Result<(), CollocationError> {
        let j = second::about_p2(q)?;
        let alpha = dot(e1, np);
        let beta = dot(e2, np);
        let k0 = super::piece_kernel(&alpha, &beta, zg, &j.j10, &j.j01, &j.j00);
        let k1 = super::piece_kernel(&alpha, &beta, zg, &j.j20, &j.j11, &j.j10);
        let k2 = super::piece_kernel(&alpha, &beta, zg, &j.j11, &j.j02, &j.j01);
        let m = add(&scale(e1, &k1), &scale(e2, &k2));
        self.mag += k0.abs();
        if positive {
            self.s += k0;
            self.m = add(&self.m, &m);
        } else {
            self.s -= k0;
            self.m = sub(&self.m, &m);
        }
        Ok(())
    }

    fn add_pieces(
        &mut self,
        p: &V3<R>,
        np: &V3<R>,
        nq: &V3<R>,
        z: &R,
        pieces: &[Piece<R>],
    ) -> Result<(), CollocationError> {
        let zg = dot(nq, np) * z;
        for piece in pieces {
            let (x, y) = piece.local_xy(p);
            let q = Query::new(piece.a.clone(), piece.b.clone(), x, y, z.clone());
            self.add(&piece.e1, &piece.e2, &q, np, &zg, true)?;
        }
        Ok(())
    }
}

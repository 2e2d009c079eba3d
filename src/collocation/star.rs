//! The P-centred ("star") decomposition of the collocation integral (docs/conventions.md §3, the paper's (84)
//! through the H functions of (49)), for p whose foot P* on Δ's plane lies in the visible
//! polygon or close to it.
//!
//! The altitude split of [`crate::geometry::split_right`] hands the kernels P's coordinates
//! (x, y) in each piece's frame. They carry an absolute rounding error ε·|Δ|, and the kernels
//! see P's position relative to the edges and vertices at the scale of the height z: over an
//! edge or a vertex at z = 1e-14 that is a relative error ε|Δ|/z ≈ 1e-2 in I. Here instead the
//! (clipped) polygon is written as lines relative to P* (Lambert's decomposition, but with the
//! exact integrals of the paper on each part): for each edge line, its inward unit normal n,
//! P*'s signed distance a (> 0 on the inner side) and the interval [t₁, t₂] of the edge along
//! τ measured from the foot F = P* − a n. Each edge with P* is two signed right triangles
//! (P*, F, end) with P* at the (0,0) vertex of the standard domain, so the kernels get
//! x = y = 0 exactly and the legs (|a|, |t|). Only a needs care: in f64 it is the triple
//! product det(v_i − p, v_j − p, n̂)/|v_j − v_i| in double-double from the input coordinates
//! (no translated or rounded vertices, so a triangle far from the origin loses nothing); the
//! tangent-plane clip line has a = −zγ/|n_p∥| with z from the double-double height.
//!
//! Where P* is outside the polygon the signed parts cancel: their subtended angles sum to 0
//! and I ~ (z/d)² for P* at distance d, so this route loses (d/z)²·ε. The altitude split
//! loses ε·|Δ|/d instead, and [`plan`] takes whichever is smaller: this route for
//! d ≤ (|Δ| z²)^{1/3}. Between the two (P* outside, within ~(|Δ| z²)^{1/3} of Δ) either
//! would lose up to ε·(|Δ|/z)^{2/3}; that region is what the edge-tail route covers.
//!
//! In f64, [`super::tail`] takes the same edges about P* (from [`edges`], before any move of
//! the centre) with the wedges' sum replaced by its exact value: no cancellation when P* is
//! outside, and no kernel calls; this star remains the route where that one cancels (z large
//! against P*'s distances) and the route of every multiple-precision evaluation.
//!
//! [`integral`] also measures the route's condition, Σ over the parts of
//! |α J₁₀| + |β J₀₁| + |zγ J₀₀| over the sum: the kernels give each moment to a few ε, so ε
//! times it bounds the error. It is large where P* lies inside a polygon far narrower than z
//! around it (a sliver 2.5e-9 wide that the clip leaves of a needle, z = 3.2e-6, the centre
//! moved onto the sliver's 8.6e-4-rad vertex: two parts of angle ~π/2 whose difference is the
//! sliver, condition 2.4e6, 1.4e-9 lost), a shape that no global measure of Δ or of the
//! visible polygon sees; there the f64 caller takes the graded cells. On the clip edge
//! β = ⟨τ, n_p⟩ = 0 exactly (τ ⊥ n_p∥ and τ ⊥ n̂) and is taken so, not as its rounding.
//!
//! The parts are visited by [`for_each_part`], shared by [`integral`] (moments of degree ≤ 1)
//! and `linear::lambda_moments` (degree ≤ 2, `linear::second::about_p2`).

use super::{CollocationError, Triangle};
use crate::geometry::{V3, cross, dot, norm, scale, sub, unit};
use crate::kernels::Query;
use crate::precision::Real;

/// One edge of the visible polygon, relative to P*.
pub(super) struct Seg<R> {
    /// Inward unit normal (in Δ's plane).
    pub(super) n: V3<R>,
    /// Unit direction along the edge (counter-clockwise about n̂).
    pub(super) tau: V3<R>,
    /// Signed distance from P* to the edge line (> 0 on the polygon's side).
    pub(super) a: R,
    /// The edge's ends along τ, measured from the foot of P* on its line (t₁ < t₂).
    pub(super) t1: R,
    pub(super) t2: R,
    /// ⟨w, n_p⟩ (w = q − P*, in Δ's plane) at the ends t₁ and t₂: g(q) + zγ from the
    /// double-double g at a vertex of Δ, zγ exactly at a clip point (g = 0 there). The edge
    /// tails integrate ⟨w, n_p⟩ along the edge from its nearer end instead of as α l + β t
    /// (see `super::tail`).
    pub(super) wm: [R; 2],
    /// The tangent-plane clip line (⟨q − p, n_p⟩ = 0 on it): τ ⊥ n_p exactly, so ⟨τ, n_p⟩ is
    /// taken as 0, not as its rounding (see the module docs).
    pub(super) clip: bool,
}

/// P*'s signed distance to the line through v_i, v_j (counter-clockwise about n̂).
fn line_distance<R: Real>(p: &V3<R>, vi: &V3<R>, vj: &V3<R>, nhat: &V3<R>, len: &R) -> R {
    if R::FIXED {
        let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
        let det = super::dd::det_relative(&f(p), &f(vi), &f(vj), &f(nhat));
        return R::from_f64(det / len.to_f64());
    }
    dot(&cross(&sub(vi, p), &sub(vj, p)), nhat) / len
}

/// Narrow [lo, hi] on the line (a_e, n_e, τ_e) to the half-plane {w : a_k + w·n_k ≥ 0};
/// false if nothing is left.
fn restrict<R: Real>(
    lo: &mut Option<R>,
    hi: &mut Option<R>,
    line: (&R, &V3<R>, &V3<R>),
    half: (&R, &V3<R>),
) -> bool {
    let (ae, ne, te) = line;
    let (ak, nk) = half;
    // on the line, w = −a_e n_e + t τ_e: a_k − a_e (n_e·n_k) + t (τ_e·n_k) ≥ 0
    let num = ak.clone() - ae.clone() * dot(ne, nk);
    let c = dot(te, nk);
    if c.is_zero() {
        return num >= R::zero();
    }
    let t = -(num / &c);
    if c > R::zero() {
        if lo.as_ref().is_none_or(|l| t > *l) {
            *lo = Some(t);
        }
    } else if hi.as_ref().is_none_or(|h| t < *h) {
        *hi = Some(t);
    }
    true
}

/// What [`plan`] decided.
pub(super) enum Plan<R> {
    /// Nothing of Δ is in front of p.
    Empty,
    /// P* is far from the visible polygon: use the altitude split.
    Split,
    /// The star decomposition about a centre O, with its edges relative to O, the in-plane
    /// offset P* − O, and (P* outside the polygon) |Δ|/d for P* at distance d: the loss of
    /// the altitude split, against which a caller can weigh the star's measured cancellation.
    Star(Vec<Seg<R>>, V3<R>, Option<f64>),
}

/// The visible polygon as edges relative to P*, or why there is none.
pub(super) enum Edges<R> {
    Empty,
    /// An ill-conditioned clip (the clip line nearly along an edge): use the altitude split.
    Split,
    /// `inside`: P* in the closed polygon (every a ≥ 0); `d`: the distance from P* to the
    /// polygon (0 inside); `diam`: Δ's longest edge.
    Polygon {
        segs: Vec<Seg<R>>,
        inside: bool,
        d: R,
        diam: R,
    },
}

/// The visible polygon's edges relative to P*, unmoved (see the module docs); `np` unit,
/// `z` > 0 the height of p above Δ.
pub(super) fn edges<R: Real>(p: &V3<R>, np: &V3<R>, tri: &Triangle<R>, z: &R) -> Edges<R> {
    let Some(nhat) = unit(&super::area_vector_stable(&tri.v)) else {
        return Edges::Empty;
    };
    let v = &tri.v;
    // the edges are measured from P* = p − z n̂, not from p: the signed distances
    // det(v_i − c, v_j − c, n̂)/|v_j − v_i| and the ends ⟨v_i − c, τ⟩ carry an error
    // |c − P*|·ε from n̂'s and τ's rounding off the plane, and with c = p those were
    // inconsistent by ε·z across the edges: P* 7e-7 from a vertex of a tilted triangle with p
    // 90 above it (z ≫ the distances, every tail O(1)) lost 3e-8 that way
    let foot = sub(p, &scale(&nhat, z));
    let mut lines: Vec<(R, V3<R>, V3<R>)> = Vec::with_capacity(4);
    let mut ends: Vec<(R, R)> = Vec::with_capacity(4);
    let mut diam = R::zero();
    for i in 0..3 {
        let j = (i + 1) % 3;
        let e = sub(&v[j], &v[i]);
        let len = norm(&e);
        diam = diam.max(len.clone());
        let tau = scale(&e, &(R::one() / &len));
        let n = cross(&nhat, &tau);
        let a = line_distance(&foot, &v[i], &v[j], &nhat, &len);
        ends.push((dot(&sub(&v[i], &foot), &tau), dot(&sub(&v[j], &foot), &tau)));
        lines.push((a, n, tau));
    }
    let g: Vec<R> = v.iter().map(|q| dot(&sub(q, p), np)).collect();
    if g.iter().all(|gi| *gi <= R::zero()) {
        return Edges::Empty;
    }
    // ⟨w, n_p⟩ = g + zγ at the vertices and at clip points (g = 0), for the tails, with the
    // magnitude its rounding is relative to (|g| + |zγ|)
    let zgamma = z.clone() * dot(&tri.n, np);
    let wm_vertex: Vec<(R, R)> = (0..3)
        .map(|k| {
            let gk = if R::FIXED {
                let f = |v: &V3<R>| [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()];
                R::from_f64(super::dd::dot_relative(&f(&v[k]), &f(p), &f(np)))
            } else {
                g[k].clone()
            };
            let size = gk.abs() + zgamma.abs();
            (gk + &zgamma, size)
        })
        .collect();
    let wm_clip = (zgamma.clone(), zgamma.abs());
    let clipped = g.iter().any(|gi| *gi < R::zero());
    let mut clip = None;
    if clipped {
        let gamma = dot(&tri.n, np);
        // n_p's part in Δ's plane, projected twice: after one projection it keeps a normal
        // component ~ε|⟨n_p, n̂⟩| (n̂ is a unit vector only to rounding), which is no longer
        // small against a nearly normal n_p's in-plane part (tilt t: a relative error ε/t in
        // the clip line's direction and in every ⟨e₁, n_p⟩ along it); the second projection
        // leaves ε² of it
        let par = sub(np, &scale(&nhat, &dot(np, &nhat)));
        let par = sub(&par, &scale(&nhat, &dot(&par, &nhat)));
        let lp = norm(&par);
        let u = scale(&par, &(R::one() / &lp));
        let a = -(z.clone() * gamma / &lp);
        let tau = cross(&u, &nhat);
        // a clip line (nearly) along an edge has an ill-conditioned intersection: leave it
        // to the altitude split, whose clipping interpolates between vertices
        let tol = R::from_f64(1e-9);
        if lines.iter().any(|(ae, ne, te)| {
            let gap = a.clone() - ae.clone() * dot(ne, &u);
            dot(te, &u).abs() < tol && gap.abs() <= tol.clone() * (a.abs() + ae.abs())
        }) {
            return Edges::Split;
        }
        clip = Some((a, u, tau));
    }
    let mut segs = Vec::with_capacity(4);
    for (k, (a, n, tau)) in lines.iter().enumerate() {
        let (mut lo, mut hi) = (Some(ends[k].0.clone()), Some(ends[k].1.clone()));
        if let Some((ac, u, _)) = &clip
            && !restrict(&mut lo, &mut hi, (a, n, tau), (ac, u))
        {
            continue;
        }
        let (lo, hi) = (lo.expect("set"), hi.expect("set"));
        if hi > lo {
            // an end moved by the clip is a clip point, else Δ's vertex; ⟨w, n_p⟩ there from
            // that point's g or as −a⟨n, n_p⟩ + t⟨τ, n_p⟩, whichever sums smaller terms: the
            // first where the end is far from P* against its g (a corner seen from 0.5 away,
            // g = 2.7e-7 there), the second where it is near P* with p high (g + zγ, each ~1,
            // cancelled to 3e-13 beside a vertex with z = 1.1)
            let (an, bt) = (dot(n, np), dot(tau, np));
            let pick = |t: &R, end: &(R, R)| {
                let (x, y) = (-(a.clone() * &an), t.clone() * &bt);
                if x.abs() + y.abs() < end.1 {
                    x + y
                } else {
                    end.0.clone()
                }
            };
            let wm = [
                pick(
                    &lo,
                    if lo == ends[k].0 {
                        &wm_vertex[k]
                    } else {
                        &wm_clip
                    },
                ),
                pick(
                    &hi,
                    if hi == ends[k].1 {
                        &wm_vertex[(k + 1) % 3]
                    } else {
                        &wm_clip
                    },
                ),
            ];
            segs.push(Seg {
                n: n.clone(),
                tau: tau.clone(),
                a: a.clone(),
                t1: lo,
                t2: hi,
                wm,
                clip: false,
            });
        }
    }
    if let Some((ac, u, tau)) = clip {
        let (mut lo, mut hi) = (None, None);
        let mut live = true;
        for (a, n, _) in &lines {
            live &= restrict(&mut lo, &mut hi, (&ac, &u, &tau), (a, n));
        }
        if let (true, Some(lo), Some(hi)) = (live, lo, hi)
            && hi > lo
        {
            segs.push(Seg {
                n: u,
                tau,
                a: ac,
                t1: lo,
                t2: hi,
                wm: [wm_clip.0.clone(), wm_clip.0.clone()],
                clip: true,
            });
        }
    }
    // the clipped polygon keeps the edges of the vertices in front and gains the clip edge
    let front = g.iter().filter(|gi| **gi > R::zero()).count();
    let touching = g.iter().any(|gi| gi.is_zero());
    let want = if clipped { front + 2 } else { 3 };
    if segs.len() != want || (clipped && touching) {
        return Edges::Split;
    }
    // distance from P* to the polygon (0 inside)
    let inside = segs.iter().all(|s| s.a >= R::zero());
    let mut d = R::zero();
    if !inside {
        let mut best: Option<R> = None;
        for s in &segs {
            let along = if s.t1 > R::zero() {
                s.t1.clone()
            } else if s.t2 < R::zero() {
                -s.t2.clone()
            } else {
                R::zero()
            };
            let ds = s.a.hypot(&along);
            best = Some(match best {
                Some(b) => b.min(ds),
                None => ds,
            });
        }
        d = best.expect("three edges");
    }
    Edges::Polygon {
        segs,
        inside,
        d,
        diam,
    }
}

/// The route of the kernel-based star (see the module docs): the edges of [`edges`], the
/// centre moved onto a nearby edge line or vertex.
pub(super) fn plan<R: Real>(p: &V3<R>, np: &V3<R>, tri: &Triangle<R>, z: &R) -> Plan<R> {
    let (mut segs, inside, d, diam) = match edges(p, np, tri, z) {
        Edges::Empty => return Plan::Empty,
        Edges::Split => return Plan::Split,
        Edges::Polygon {
            segs,
            inside,
            d,
            diam,
        } => (segs, inside, d, diam),
    };
    let mut split_loss = None;
    if !inside {
        // star for d³ ≤ |Δ| z²
        if d.clone() * &d * &d > diam.clone() * z * z {
            return Plan::Split;
        }
        split_loss = Some(diam.to_f64() / d.to_f64());
    }
    let off = recentre(&mut segs, z);
    Plan::Star(segs, off, split_loss)
}

/// Move the centre of the star from P* onto the nearest edge line (and then onto the nearest
/// vertex) when it is within 4z: an edge line at a distance |a| ≲ z from the centre would give
/// parts with legs (|a|, |t|), |a| ≪ |t|, on which the kernels lose accuracy (their foot
/// coordinate along the hypotenuse carries an ulp of |t|, which is not small against the tail
/// a²/|t|). On the line the edge's parts vanish; P is then at (x, y) = the offset, of size
/// ≤ 4z, in each part's frame: an accurate small coordinate. Returns P* − O.
fn recentre<R: Real>(segs: &mut [Seg<R>], z: &R) -> V3<R> {
    let mut off = [R::zero(), R::zero(), R::zero()];
    let near = z.clone().ldexp(2);
    let mut fixed: Option<usize> = None;
    for _ in 0..2 {
        let mut best: Option<(usize, R)> = None;
        for (k, s) in segs.iter().enumerate() {
            if Some(k) == fixed || s.a.is_zero() {
                continue;
            }
            let d = s.a.abs();
            if d <= near && best.as_ref().is_none_or(|(_, b)| d < *b) {
                best = Some((k, d));
            }
        }
        let Some((k, _)) = best else { break };
        // the shift w (O_new − O_old) that puts line k through the centre, along line
        // `fixed` when there is one (so that it stays there)
        let w = match fixed {
            None => scale(&segs[k].n, &(-segs[k].a.clone())),
            Some(f) => {
                let c = dot(&segs[f].tau, &segs[k].n);
                if c.is_zero() {
                    break;
                }
                scale(&segs[f].tau, &(-(segs[k].a.clone() / c)))
            }
        };
        for (j, s) in segs.iter_mut().enumerate() {
            if j == k || Some(j) == fixed {
                s.a = if j == k { R::zero() } else { s.a.clone() };
            } else {
                s.a += dot(&w, &s.n);
            }
            let dt = dot(&w, &s.tau);
            s.t1 -= &dt;
            s.t2 -= dt;
        }
        segs[k].a = R::zero();
        off = sub(&off, &w);
        fixed = Some(k);
    }
    off
}

/// One signed right triangle (O, F, end) of the star: O the centre, F the foot of O on an edge
/// line, `e1` the unit leg O → F, `e2` the unit leg F → end, and the kernel query with the
/// legs (|a|, |t|) and P's foot at (x, y) = (off·e₁, off·e₂) in this frame (0 unless the
/// centre was moved, and then ≤ 4z: no large local coordinate).
pub(super) struct Part<R> {
    pub e1: V3<R>,
    pub e2: V3<R>,
    pub query: Query<R>,
    /// +1 (counter-clockwise about n̂) or −1.
    pub positive: bool,
    /// A part of the clip edge: ⟨e₂, n_p⟩ = 0 exactly.
    pub clip: bool,
}

/// Visit the signed parts of the star of `segs` (see the module docs); what [`integral`] and
/// the linear-weighted moments both sum over.
pub(super) fn for_each_part<R: Real, E>(
    segs: &[Seg<R>],
    off: &V3<R>,
    z: &R,
    mut visit: impl FnMut(Part<R>) -> Result<(), E>,
) -> Result<(), E> {
    for s in segs {
        if s.a.is_zero() {
            continue; // the centre on this edge's line: its two parts have no area
        }
        let outer = s.a > R::zero();
        // e₁: from the centre to the foot F = O − a n
        let e1 = if outer {
            scale(&s.n, &-R::one())
        } else {
            s.n.clone()
        };
        let la = s.a.abs();
        let x = dot(off, &e1);
        for (t, forward) in [(&s.t2, true), (&s.t1, false)] {
            if t.is_zero() {
                continue;
            }
            let pos = *t > R::zero();
            let e2 = if pos {
                s.tau.clone()
            } else {
                scale(&s.tau, &-R::one())
            };
            let query = Query::new(la.clone(), t.abs(), x.clone(), dot(off, &e2), z.clone());
            // (O, F, end) is counter-clockwise iff a > 0 and the end lies forward of F
            // along τ for the edge's far end (t₂), backward for its near end (t₁)
            visit(Part {
                e1: e1.clone(),
                e2,
                query,
                positive: outer == (pos == forward),
                clip: s.clip,
            })?;
        }
    }
    Ok(())
}

/// ∫ G over the polygon of `segs` (p at height z above P*, n_p unit, n_q = tri.n), and its
/// condition: Σ over the parts of |α J₁₀| + |β J₀₁| + |zγ J₀₀|, over
/// the sum's magnitude (∞ for a zero sum). The kernels give each moment to a few ε of
/// itself, so ε times this bounds the route's error; where P* lies inside a polygon far
/// narrower than z around it, the parts are O(1) and their sum is not.
pub(super) fn integral<R: Real>(
    segs: &[Seg<R>],
    off: &V3<R>,
    np: &V3<R>,
    nq: &V3<R>,
    z: &R,
) -> Result<(R, f64), CollocationError> {
    let gamma = dot(nq, np);
    let mut sum = R::zero();
    let mut mag = 0.0;
    for_each_part(segs, off, z, |part| {
        // a sliver part below f64's range contributes nothing (see the helper)
        let Some(j) = super::about_p_unless_negligible(&part.query)? else {
            return Ok(());
        };
        let alpha = dot(&part.e1, np);
        let beta = if part.clip {
            R::zero()
        } else {
            dot(&part.e2, np)
        };
        let zg = gamma.clone() * z;
        let k0 = super::piece_kernel(&alpha, &beta, &zg, &j.h10, &j.h01, &j.h00);
        mag += (alpha.clone() * &j.h10).to_f64().abs()
            + (beta.clone() * &j.h01).to_f64().abs()
            + (zg * &j.h00).to_f64().abs();
        if part.positive {
            sum += k0;
        } else {
            sum -= k0;
        }
        Ok::<(), CollocationError>(())
    })?;
    let s = sum.to_f64().abs();
    let cond = if s > 0.0 { mag / s } else { f64::INFINITY };
    Ok((sum * z, cond))
}

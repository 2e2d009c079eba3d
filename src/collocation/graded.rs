//! The collocation integral (84) by Gauss rules on cells graded towards P* (f64): the route
//! for p whose foot P* lies outside the visible polygon where the edge tails of `super::tail`
//! cancel — P* some widths beside a needle (the tails of its two long edges nearly cancel),
//! beside a needle's tip, or beside a visible polygon that the tangent plane has cut down to a
//! sliver far smaller than its distance from P*.
//!
//! On the visible polygon V (Δ clipped by p's tangent plane) the integrand
//!
//! ```text
//! G = z g(w) / (|w|² + z²)²,   g(w) = ⟨q − p, n_p⟩ ≥ 0,   w = q − P* ∈ Δ's plane,
//! ```
//!
//! is nonnegative, so any rule with positive weights sums positive terms: no cancellation at
//! all, whatever the geometry. As a function of w it is analytic except where |w|² + z² = 0,
//! which for complex w = u + iv needs |v|² = |u|² + z²: around a real point u the integrand is
//! analytic in a complex neighbourhood of radius √(|u|² + z²), the distance from p.
//!
//! Cells: V is cut at its vertices' abscissae along an axis τ (the direction of V's edge nearest
//! P*) into pieces on which the cross-section is [lo(u), lo(u) + w(u)], lo and w linear. A cell
//! is a part u ∈ [a, b], t ∈ [t₀, t₁] of a piece (v = lo + t w); it is integrated by a
//! Gauss–Legendre product rule (order along u for the distance/length ratio, one more node for
//! the linear Jacobian, across for the distance/width ratio, each from the Bernstein-ellipse
//! bound 2⁻⁵⁶ of the far field's `order_with`) once its distance from p is at least [`RATIO`]
//! times its diameter, and else halved along u or across, whichever is longer. Halving towards
//! P* grades the cells geometrically, and a needle is cut into slabs across its whole width
//! (a triangulation by longest-edge bisection would stack slivers across it): P* at distance
//! d needs O(log(|V|/d)) cells. A budget, [`MAX_CELLS`], bounds the work; the caller falls back
//! to the other routes when it runs out (P* too close to V for this route).
//!
//! Accuracy: u and lo are relative to P*, but the width w comes from V's vertices in the local
//! frame (a needle's width near its tip, 10⁻¹⁸ at 10⁻¹⁰ from P*, is far below the rounding of a
//! coordinate relative to P*); lo and w are interpolated from the nearer end of their piece,
//! and are exactly the vertex's values at a vertex (both edges through a tip give width 0
//! there). At each node g = u m_τ + v m_ν − zγ (m the in-plane part of n_p, γ = n_q·n_p) from
//! the node's own coordinates relative to P*, and z is the caller's double-double height. The
//! roundings are then those of coordinates relative to P* or to a vertex of Δ, i.e. the
//! integral's own sensitivity to its inputs at the ulp level, plus a few ε.
//!
//! The vertices' coordinates come from the input coordinates, not from the local frame (the
//! differences from Δ's vertex nearest p are rounded by ε times their size, and that vertex
//! may be far from the visible polygon): u = ⟨v − p, τ⟩ + z⟨n_q, τ⟩ and g = ⟨v − p, n_p⟩ in
//! double-double, v a determinant about the axis line, whose ends, when the axis is the clip
//! edge, are interpolated between the input vertices. A clip point is recomputed from P*'s
//! foot on its edge only where it is nearer P* than the edge's vertices; else the split's
//! interpolation from the nearer vertex, with those g, is the more accurate. Where the
//! tangent plane cuts off a corner 0.5 from P* as a sliver 2e-6 high, the local frame's
//! roundings put its far vertex off by 9e-19 across and the recomputed clip point off by ε·0.5
//! along its edge: 1.4e-12 of I, now 2e-15.

use crate::geometry::{V3, add, cross, dot, norm, scale, sub};
use crate::quadrature::gauss::gauss_legendre;

/// A cell is integrated directly when its distance from p is at least this many diameters.
pub(super) const RATIO: f64 = 1.0;

/// Gauss nodes added to each direction's order beyond the Bernstein-ellipse bound: the bound's
/// constant (the integrand's maximum on the ellipse against the integral) is large for a cell
/// at the acceptance ratio with p high above it (z ~ the cell's distance), where the bare
/// orders left errors up to 6·10⁻¹⁴ on fat triangles; two more nodes leave ≤ 4·10⁻¹⁶ there.
pub(super) const EXTRA_ORDER: usize = 2;

/// The most cells one integral may use (a few per level of grading: P* 10⁻¹² of |V| away
/// needs ~40 levels, and P* 3·10⁻¹² beside a thin vertex at z = 10⁻¹⁴ took 65).
pub(super) const MAX_CELLS: usize = 256;

/// One piece of the visible polygon between two consecutive vertex abscissae: u ∈ [ua, ub]
/// along the axis, and across it v ∈ [lo(u), lo(u) + w(u)] with lo, w linear; u and lo
/// relative to P* (u − P*_u, v − P*_v), the width w from the vertices' own coordinates (a
/// needle's width near its tip is far below the rounding of a coordinate relative to P*).
struct Piece {
    ua: f64,
    ub: f64,
    lo: [f64; 2],
    w: [f64; 2],
}

/// A cell of a piece: u ∈ [a, b] ⊂ [ua, ub], and the fraction t ∈ [t0, t1] of the piece's
/// cross-section.
#[derive(Clone, Copy)]
struct Cell {
    a: f64,
    b: f64,
    t0: f64,
    t1: f64,
}

impl Piece {
    /// (lo(u), w(u)) of the piece, interpolated from the nearer end (near a needle's tip the
    /// section is far narrower than its values at the other end).
    fn at(&self, u: f64) -> (f64, f64) {
        let h = self.ub - self.ua;
        if h <= 0.0 {
            return (self.lo[0], self.w[0]);
        }
        let (fa, fb) = ((u - self.ua) / h, (self.ub - u) / h);
        let (dl, dw) = (self.lo[1] - self.lo[0], self.w[1] - self.w[0]);
        if fa <= fb {
            (self.lo[0] + fa * dl, (self.w[0] + fa * dw).max(0.0))
        } else {
            (self.lo[1] - fb * dl, (self.w[1] - fb * dw).max(0.0))
        }
    }
    /// The cell's cross-section at u: (v₀, width).
    fn cell_at(&self, c: &Cell, u: f64) -> (f64, f64) {
        let (lo, w) = self.at(u);
        (lo + c.t0 * w, (c.t1 - c.t0) * w)
    }
}

/// Distance from P* (the origin) to a cell in the plane, from below (the cell lies in the box
/// of its corners, and its v-range is linear in u), and the cell's diameter from above.
fn reach(pc: &Piece, c: &Cell) -> (f64, f64) {
    let (l0, w0) = pc.cell_at(c, c.a);
    let (l1, w1) = pc.cell_at(c, c.b);
    let (h0, h1) = (l0 + w0, l1 + w1);
    let du = if c.a > 0.0 {
        c.a
    } else if c.b < 0.0 {
        -c.b
    } else {
        0.0
    };
    let dv = if l0 > 0.0 && l1 > 0.0 {
        l0.min(l1)
    } else if h0 < 0.0 && h1 < 0.0 {
        (-h0).min(-h1)
    } else {
        0.0
    };
    let diam = (c.b - c.a).hypot(h0.max(h1) - l0.min(l1));
    (du.hypot(dv), diam)
}

/// The Gauss product rule on a cell: orders `nu` along the axis and `nv` across;
/// ∫ z g / (u² + v² + z²)² du dv with g = u m_u + v m_v − zγ ≥ 0 from the node's own
/// coordinates relative to P*.
#[allow(clippy::too_many_arguments)]
fn cell_rule(pc: &Piece, c: &Cell, mu: f64, mv: f64, zg: f64, z: f64, nu: usize, nv: usize) -> f64 {
    let ru = gauss_legendre::<f64>(nu);
    let rv = gauss_legendre::<f64>(nv);
    let (cu, hu) = (0.5 * (c.a + c.b), 0.5 * (c.b - c.a));
    let z2 = z * z;
    let mut sum = 0.0;
    for (xs, ws) in ru {
        let u = cu + hu * xs;
        let (v0, wv) = pc.cell_at(c, u);
        let hv = 0.5 * wv;
        let cv = v0 + hv;
        let gu = u * mu - zg;
        let ru2 = u * u + z2;
        let mut inner = 0.0;
        for (xt, wt) in rv {
            let v = cv + hv * xt;
            let r2 = ru2 + v * v;
            // g ≥ 0 on the visible polygon: a negative value is rounding at the clip line
            let g = (gu + v * mv).max(0.0);
            inner += wt * g / (r2 * r2);
        }
        sum += ws * hv * inner;
    }
    sum * hu * z
}

/// The visible polygon's cross-section pieces along its longest edge's direction, relative
/// to P* (see the module docs).
fn pieces(
    global: (&V3<f64>, &[V3<f64>; 3]),
    vl: &[V3<f64>; 3],
    g: &[f64; 3],
    poly: &[V3<f64>],
    foot: &V3<f64>,
    nq: &V3<f64>,
    (np, z): (&V3<f64>, f64),
) -> Option<(Vec<Piece>, V3<f64>, V3<f64>)> {
    let n = poly.len();
    // the axis: along the edge nearest P* (its cross-coordinate then carries the rounding of
    // that edge's own ends only), among the long edges (at least 1/8 of the longest): a short
    // edge (a clip line across a needle's tip) at an angle to a needle would make the
    // cross-section of its far part a difference of coordinates ~ε|V| against a width ≪ |V|
    let lmax2 = (0..n)
        .map(|i| {
            let e = sub(&poly[(i + 1) % n], &poly[i]);
            dot(&e, &e)
        })
        .fold(0.0, f64::max);
    // the polygon's barycentric coordinates, split as the vertices were: which of its edges
    // lie on Δ's edges (a coordinate 0 at both ends)
    let bary = clip_like(
        &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        g,
        poly.len(),
    )?;
    let on_delta = |i: usize| {
        let (ba, bb) = (&bary[i], &bary[(i + 1) % n]);
        (0..3).any(|m| ba[m] == 0.0 && bb[m] == 0.0)
    };
    let mut dists = vec![f64::INFINITY; n];
    for (i, di) in dists.iter_mut().enumerate() {
        let a = sub(&poly[i], foot);
        let e = sub(&poly[(i + 1) % n], &poly[i]);
        let l2 = dot(&e, &e);
        if l2 == 0.0 || 64.0 * l2 < lmax2 {
            continue;
        }
        let t = (-dot(&a, &e) / l2).clamp(0.0, 1.0);
        let r = add(&a, &scale(&e, &t));
        *di = norm(&sub(&r, &scale(nq, &dot(&r, nq))));
    }
    let nearest = |delta_only: bool| {
        (0..n)
            .filter(|&i| dists[i].is_finite() && (!delta_only || on_delta(i)))
            .min_by(|&i, &j| dists[i].total_cmp(&dists[j]))
    };
    let mut axis = nearest(false)?;
    // a tie (P* nearest to the vertex that the clip edge shares with an edge of Δ) goes to
    // Δ's edge: its line is exact in the input coordinates, while in the clip edge's frame Δ's
    // edge is a line through vertices 0.5 away, each rounded by ε|v| across, and the clip
    // point on it, 4e-7 from P*, sat 8e-17 off the integrand's line g = 0 (5e-10 of I)
    if !on_delta(axis)
        && let Some(k) = nearest(true)
        && dists[k] <= dists[axis] * (1.0 + 1e-6)
    {
        axis = k;
    }
    // the axis line: through the two vertices of Δ whose edge the axis edge lies on (the
    // clip points are rounded off their edges by ε|V|, which rotates a line through them), or
    // the clip edge's own ends
    let (ba, bb) = (&bary[axis], &bary[(axis + 1) % n]);
    let on_edge_of = (0..3).find(|&m| ba[m] == 0.0 && bb[m] == 0.0);
    // (the axis line's ends, the point whose projection along n_q is P*, Δ's vertices) in
    // the coordinates the determinants take: the input coordinates for an edge of Δ (the
    // local ones, differences from a vertex, are rounded by ε|Δ| across a needle far from
    // that vertex; the determinant takes differences exactly, and that of p along n̂ is P*'s
    // own), for the clip edge too: its ends interpolated between Δ's input vertices, then
    // every cross-coordinate a determinant of input coordinates about the line through them
    // (the local vertices, rounded differences from the vertex nearest p, put a sliver's far
    // vertex, 0.5 from P* and 2e-6 from the clip line, off by 9e-19 across: 1.4e-12 of I)
    let (pg, vg) = global;
    let (va, vb, pc, vc) = match on_edge_of {
        Some(m) => {
            // Δ's edge opposite vertex m, oriented like the polygon's axis edge
            let (i, j) = ((m + 1) % 3, (m + 2) % 3);
            let (i, j) = if dot(
                &sub(&vl[j], &vl[i]),
                &sub(&poly[(axis + 1) % n], &poly[axis]),
            ) >= 0.0
            {
                (i, j)
            } else {
                (j, i)
            };
            (vg[i], vg[j], *pg, *vg)
        }
        None => {
            let pgl = clip_like(vg, g, n)?;
            (pgl[axis], pgl[(axis + 1) % n], *pg, *vg)
        }
    };
    let e = sub(&vb, &va);
    let len = norm(&e);
    let tau = scale(&e, &(1.0 / len));
    let nu = cross(nq, &tau);
    // u along τ from P* (a rounding of ε|V| at most, against distances along the axis); v,
    // across, the signed distance from the axis line by the double-double determinant of the
    // coordinates (exactly 0 at the axis edge's ends, and P*'s own v its distance from that
    // line to a few ε): ⟨q, ν⟩ − ⟨P*, ν⟩ along an axis that is not a coordinate axis carried
    // an error ε|V| against P*'s distance d from the edge, and a clip point's coordinates one
    // of ε|V| across a needle of width w ≪ |V| (the hunter found 1.4e-10 beside a 7e-6 needle
    // rotated in the plane). The clipped polygon's (u, v) are those of Δ's vertices, clipped
    // in the (u, v) plane as the vertices were in space: a clip point's v is then interpolated
    // between two accurate v's
    let across = |q: &V3<f64>| super::dd::det_relative(q, &va, &vb, nq) / len;
    let fv = across(&pc);
    // u = ⟨v − P*, τ⟩ = ⟨v − p, τ⟩ + z⟨n_q, τ⟩, from the input coordinates too (the local
    // differences would shift each vertex along the axis by ε|v − o|)
    let zt = z * dot(nq, &tau);
    let tri_uv = [0, 1, 2].map(|k| {
        [
            super::dd::dot_relative(&vg[k], pg, &tau) + zt,
            across(&vc[k]),
            0.0,
        ]
    });
    // a clip point interpolated between two of Δ's vertices is off the line ⟨q − p, n_p⟩ = 0
    // by ε times their distance from P*, and the integrand's g, from coordinates relative to
    // P*, vanishes on that line, not at the point: where the clip passes close by P* (a
    // needle clipped 1e-10 from P*, its vertices 0.5 away), g on the cells then carried a
    // constant offset ε|Δ||m| (1e-19 against a clip 1e-10 away: the integral off by 1.3e-12,
    // the hunter's seed 7 at budget 10000). So each clip point is recomputed as the crossing
    // of its edge's line, parametrised from P*'s foot on that line (its signed distance by the
    // double-double determinant), with the line g = 0 of the integrand's own coefficients:
    // then its error is ε times its own distance from P*. Only the position along the edge
    // moves: across the edge, the point stays on the segment between the vertices' (u, v).
    let m = (dot(np, &tau), dot(np, &nu));
    let zg = z * dot(nq, np);
    let uv: Vec<(f64, f64)> = clip_like(&tri_uv, g, n)?
        .iter()
        .zip(&bary)
        .map(|(q, b)| {
            let q = (q[0], q[1]);
            let zeros: Vec<usize> = (0..3).filter(|&i| b[i] == 0.0).collect();
            if zeros.len() != 1 {
                return q;
            }
            let (i, j) = ((zeros[0] + 1) % 3, (zeros[0] + 2) % 3);
            let (a, b) = (&tri_uv[i], &tri_uv[j]);
            let x = clip_point(pg, vg, vl, (i, j), (&tau, &nu), nq, m, zg, fv, q);
            // the interpolated point is within ε of its distance from the nearer vertex (the
            // split interpolates from the end with the smaller |g|), the recomputed crossing
            // within ε of its distance from P*: the nearer anchor wins (a sliver cut off a
            // corner 0.5 from P*, X 4e-4 from the corner's vertex: the crossing from P*'s foot
            // put X off the clip line by ε·0.5 against a sliver 2e-6 wide, 1.4e-12 of I)
            let near_v = (q.0 - a[0])
                .hypot(q.1 - a[1])
                .min((q.0 - b[0]).hypot(q.1 - b[1]));
            let from_p = q.0.hypot(q.1 - fv);
            let x = x.filter(|_| from_p < near_v);
            x.map_or(q, |x| {
                // the crossing's position along the segment, the segment's own line across it
                // (a clip point across a sliver must stay on the sliver's edge as its
                // vertices give it: off it by ε|X − P*|, it moved the integral by 2.5e-7 of
                // a sliver 7e-13 wide)
                let (du, dv) = (b[0] - a[0], b[1] - a[1]);
                let l = du.hypot(dv);
                let (eu, ev) = (du / l, dv / l);
                let along = (x.0 - q.0) * eu + (x.1 - q.1) * ev;
                (q.0 + along * eu, q.1 + along * ev)
            })
        })
        .collect();
    let mut us: Vec<f64> = uv.iter().map(|x| x.0).collect();
    us.sort_by(f64::total_cmp);
    us.dedup();
    // v on edge i at u, from the nearer end (exactly the vertex's v at its own abscissa)
    let on_edge = |i: usize, u: f64| -> f64 {
        let (a, b) = (uv[i], uv[(i + 1) % n]);
        if u == a.0 {
            return a.1;
        }
        if u == b.0 {
            return b.1;
        }
        let slope = (b.1 - a.1) / (b.0 - a.0);
        if (u - a.0).abs() <= (b.0 - u).abs() {
            a.1 + (u - a.0) * slope
        } else {
            b.1 + (u - b.0) * slope
        }
    };
    let mut out = Vec::new();
    for k in 0..us.len().saturating_sub(1) {
        let (ua, ub) = (us[k], us[k + 1]);
        // the piece's lower and upper edges: those spanning its middle
        let mid = 0.5 * (ua + ub);
        let (mut lo_e, mut hi_e) = (None::<(usize, f64)>, None::<(usize, f64)>);
        for i in 0..n {
            let (a, b) = (uv[i], uv[(i + 1) % n]);
            if !(a.0.min(b.0) < mid && mid < a.0.max(b.0)) {
                continue;
            }
            let v = on_edge(i, mid);
            if lo_e.is_none_or(|(_, w)| v < w) {
                lo_e = Some((i, v));
            }
            if hi_e.is_none_or(|(_, w)| v > w) {
                hi_e = Some((i, v));
            }
        }
        let (Some((li, _)), Some((hi_i, _))) = (lo_e, hi_e) else {
            continue;
        };
        out.push(Piece {
            ua,
            ub,
            lo: [on_edge(li, ua) - fv, on_edge(li, ub) - fv],
            w: [
                (on_edge(hi_i, ua) - on_edge(li, ua)).max(0.0),
                (on_edge(hi_i, ub) - on_edge(li, ub)).max(0.0),
            ],
        });
    }
    Some((out, tau, nu))
}

/// The crossing of Δ's edge (i, j) with the line g = ⟨w, m⟩ − zγ = 0 (w = q − P*, m the
/// in-plane part of n_p in the (τ, ν) frame, `zg` = zγ) in the pieces' coordinates (u from
/// P*, v from the axis line, P* at v = `fv`): X = F + s e, F the foot of P* on the edge's line
/// (its signed distance from the double-double determinant), e the edge's direction, so that
/// X is within ε of its own distance from P*. None where the edge is nearly parallel to the
/// clip line or the crossing is not near the interpolated point `q` (then `q` stands).
#[allow(clippy::too_many_arguments)]
fn clip_point(
    pg: &V3<f64>,
    vg: &[V3<f64>; 3],
    vl: &[V3<f64>; 3],
    (i, j): (usize, usize),
    (tau, nu): (&V3<f64>, &V3<f64>),
    nq: &V3<f64>,
    m: (f64, f64),
    zg: f64,
    fv: f64,
    q: (f64, f64),
) -> Option<(f64, f64)> {
    let e3 = sub(&vl[j], &vl[i]);
    let len = norm(&e3);
    let e = (dot(&e3, tau) / len, dot(&e3, nu) / len);
    let en = (-e.1, e.0);
    let em = e.0 * m.0 + e.1 * m.1;
    // P*'s signed distance from the edge's line, along en (= n_q × e)
    let dp = super::dd::det_relative(pg, &vg[i], &vg[j], nq) / len;
    let s = (zg + dp * (en.0 * m.0 + en.1 * m.1)) / em;
    let x = (s * e.0 - dp * en.0, fv + (s * e.1 - dp * en.1));
    let off = (x.0 - q.0).hypot(x.1 - q.1);
    (x.0.is_finite() && x.1.is_finite() && off <= 1e-10 * len).then_some(x)
}

/// The polygon that [`super::clip_front`] makes of Δ's vertices with the values `g` of
/// ⟨q − p, n_p⟩ at them, made of the points `pts` instead (the same interpolation weights:
/// Δ's vertices in other coordinates, or barycentric unit vectors); None when it does not have
/// `n` vertices (cannot happen for the same `g`).
fn clip_like(pts: &[V3<f64>; 3], g: &[f64; 3], n: usize) -> Option<Vec<V3<f64>>> {
    let out = if g.iter().all(|gi| *gi >= 0.0) {
        pts.to_vec()
    } else {
        crate::geometry::polygon::split(pts, g, &0.0).1
    };
    (out.len() == n).then_some(out)
}

/// I(p, n_p, Δ) by graded cells (module docs): `np` unit, `z` > 0 the height of p above Δ
/// (double-double accurate). None when the cells would exceed [`MAX_CELLS`] (P* inside or
/// too close to the visible polygon for this route) or the value is not finite.
pub(super) fn integral(
    p: &V3<f64>,
    np: &V3<f64>,
    v: &[V3<f64>; 3],
    nq: &V3<f64>,
    z: f64,
) -> Option<f64> {
    integral_opts(p, np, v, nq, z, RATIO, EXTRA_ORDER).map(|x| x.0)
}

/// [`integral`] with the acceptance ratio and extra Gauss orders as parameters, returning
/// also the cells split and the nodes used (for the module's tests).
fn integral_opts(
    p: &V3<f64>,
    np: &V3<f64>,
    v: &[V3<f64>; 3],
    nq: &V3<f64>,
    z: f64,
    ratio_min: f64,
    extra: usize,
) -> Option<(f64, usize, usize)> {
    let mut nodes = 0;
    // local origin: Δ's vertex nearest p (differences of input coordinates near the polygon
    // stay exact or nearly so; p − o is one rounding, a rigid shift of p by ≤ one ulp)
    let k0 = (0..3)
        .min_by(|&i, &j| {
            let di = sub(&v[i], p);
            let dj = sub(&v[j], p);
            dot(&di, &di).total_cmp(&dot(&dj, &dj))
        })
        .unwrap_or(0);
    let o = v[k0];
    let pl = sub(p, &o);
    let vl = [sub(&v[0], &o), sub(&v[1], &o), sub(&v[2], &o)];
    // ⟨q − p, n_p⟩ at Δ's vertices from the input coordinates in double-double: the clip
    // interpolates with these values, and the local differences q − o, p − o carry ε|q − o|
    // each (o the vertex nearest p, 0.3 from a corner that the clip leaves as a sliver 2e-6
    // high: its clip point, 4e-4 from the corner's vertex, interpolated with g off by
    // ε·0.3|n_p∥| against g = 2.7e-7 there, moved across the sliver by 1.5e-11 of its height)
    let g = [0, 1, 2].map(|k| super::dd::dot_relative(&v[k], p, np));
    let poly = if g.iter().all(|gi| *gi >= 0.0) {
        vl.to_vec()
    } else {
        crate::geometry::polygon::split(&vl, &g, &0.0).1
    };
    if poly.len() < 3 {
        return Some((0.0, 0, 0));
    }
    let foot = sub(&pl, &scale(nq, &z));
    let (pcs, tau, nu) = pieces((p, v), &vl, &g, &poly, &foot, nq, (np, z))?;
    let gamma = dot(nq, np);
    let (mu, mv) = (dot(np, &tau), dot(np, &nu));
    let zg = z * gamma;
    let mut cells = 0;
    let mut sum = 0.0;
    for pc in &pcs {
        // split at P*'s abscissa, so that every cell's distance bound is sharp
        let mut stack: Vec<Cell> = Vec::new();
        let full = |a: f64, b: f64| Cell {
            a,
            b,
            t0: 0.0,
            t1: 1.0,
        };
        if pc.ua < 0.0 && pc.ub > 0.0 {
            stack.push(full(pc.ua, 0.0));
            stack.push(full(0.0, pc.ub));
        } else {
            stack.push(full(pc.ua, pc.ub));
        }
        while let Some(c) = stack.pop() {
            let (d, diam) = reach(pc, &c);
            if diam == 0.0 {
                continue;
            }
            let dist = d.hypot(z);
            if dist >= ratio_min * diam {
                let wmax = pc.cell_at(&c, c.a).1.max(pc.cell_at(&c, c.b).1);
                let nu = super::far::order_with(dist / (c.b - c.a).max(1e-300), 1 + extra);
                let nv = super::far::order_with(dist / wmax.max(1e-300), extra);
                nodes += nu * nv;
                sum += cell_rule(pc, &c, mu, mv, zg, z, nu, nv);
                continue;
            }
            cells += 1;
            if cells > MAX_CELLS {
                return None;
            }
            let width = pc.cell_at(&c, c.a).1.max(pc.cell_at(&c, c.b).1);
            if c.b - c.a >= width {
                // halve along the axis (towards P*: the recursion grades geometrically)
                let m = 0.5 * (c.a + c.b);
                stack.push(Cell { b: m, ..c });
                stack.push(Cell { a: m, ..c });
            } else {
                let m = 0.5 * (c.t0 + c.t1);
                stack.push(Cell { t1: m, ..c });
                stack.push(Cell { t0: m, ..c });
            }
        }
    }
    sum.is_finite().then_some((sum, cells, nodes))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The integral for a facing normal (n_p = −n_q), from the classical form factor of a
    /// rectangle parallel to a differential area over its corner (at 256 bits): for the axis-aligned rectangle
    /// [x₀, x₁] × [y₀, y₁] and p at height h above the origin,
    /// ∫∫ h² / (x² + y² + h²)² = Σ± F(x, y), F = (x/2A) atan(y/A) + (y/2B) atan(x/B),
    /// A = √(x² + h²), B = √(y² + h²) (an independent closed form, not radcol's).
    fn rect(x0: f64, x1: f64, y0: f64, y1: f64, h: f64) -> f64 {
        use rug::Float;
        // at 256 bits: the four corner terms are O(1) and the sum can be 10⁻¹⁵
        let b = 256;
        let hh = Float::with_val(b, h);
        let f = |x: f64, y: f64| -> Float {
            let (x, y) = (Float::with_val(b, x), Float::with_val(b, y));
            let a = Float::with_val(b, x.clone().hypot(&hh));
            let c = Float::with_val(b, y.clone().hypot(&hh));
            let t1 = Float::with_val(b, &y / &a).atan() * &x / &a;
            let t2 = Float::with_val(b, &x / &c).atan() * &y / &c;
            (t1 + t2) / 2
        };
        (f(x1, y1) - f(x0, y1) - f(x1, y0) + f(x0, y0)).to_f64()
    }

    #[test]
    fn rectangle_beside_p_matches_its_closed_form() {
        // a rectangle 1 × 1e-4 with p's foot 1e-3 beside its long side, low and high
        for h in [1e-10, 1e-6, 1e-3] {
            let (x0, x1, y0, y1) = (0.0, 1.0, 1e-3, 1.1e-3);
            let want = rect(x0 - 0.3, x1 - 0.3, y0, y1, h);
            let p = [0.3, 0.0, h];
            let np = [0.0, 0.0, -1.0];
            let nq = [0.0, 0.0, 1.0];
            let mut got = 0.0;
            for t in [
                [[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0]],
                [[x0, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]],
            ] {
                got += integral(&p, &np, &t, &nq, h).expect("within budget");
            }
            let rel = (got - want).abs() / want;
            assert!(rel < 4e-15, "h = {h:e}: {got:e} vs {want:e} ({rel:.1e})");
        }
    }

    #[test]
    fn cells_grow_like_the_log_of_the_distance() {
        // P* beside a needle's tip at distance d: the number of split cells grows by a
        // bounded amount per decade of d (not like 1/d)
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.6, 1e-6, 0.0]];
        let (np, nq) = ([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]);
        let mut prev = 0;
        for k in 2..10 {
            let d = 10f64.powi(-k);
            let p = [-d, d, 1e-3 * d];
            let (_, cells, _) =
                integral_opts(&p, &np, &t, &nq, 1e-3 * d, RATIO, 0).expect("within budget");
            if k > 2 {
                assert!(cells <= prev + 8, "d = {d:e}: {cells} cells after {prev}");
            }
            prev = cells;
        }
    }
}

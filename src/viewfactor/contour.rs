//! The f64 contour sum 4π A_A F_AB = Σ_{edges i of A, j of B} ∫_{e_i} ∫_{e_j} ln r² (da·db)
//! for two clipped polygons (each wholly in front of the other), by Gauss–Legendre along the
//! edges of one polygon (the outer) with the inner edge integral in closed form:
//!
//! ```text
//! ∫₀¹ ln|w − y e|² dy = ln P₁ + h (ln P₁ − ln P₀) − 2 + (2|w × e|/|e|²) θ,
//! P₀ = |w|², P₁ = |w − e|², h = −(w·e)/|e|², θ = ∠(w, w − e) ∈ [0, π],
//! ```
//!
//! w = a(x) − q_j, e = q_{j+1} − q_j (the formula of pyviewfactor's SA-30 rule, with
//! atan((2A+B)/√Δ) − atan(B/√Δ) written as the angle θ the edge subtends at a(x)). Per Gauss
//! node the logarithm ln P of each inner vertex is computed once and shared by the two inner
//! edges that meet there, and one angle per inner edge: with four nodes per AVX2 lane group
//! ([`super::lanes`]), the whole sum over one outer edge is one pass.
//!
//! **Which edge pairs, which order.** The integrand along an outer edge of length L is
//! analytic with its nearest complex singularity at least δ/L (in units of the edge) off the
//! real axis, δ the distance from the edge to the inner polygon; over the edge's centre is the
//! worst place, so the Bernstein ellipse ρ = h + (1 + h²)^{1/2}, h = 2δ/L, bounds the rule's
//! convergence. The order is n = ⌈15/ln ρ⌉ + 1 ([`order`]); n = ⌈15/ln ρ⌉ on 315 random edge–polygon
//! pairs (h from 0.3 to 40) kept the rule's error below 2⁻⁵³ times the sum of the terms'
//! magnitudes (the rounding scale reported with the value), so the error scale the driver
//! checks covers truncation too. δ is first bounded below by the two planes (the inner polygon's
//! distance from the outer plane, the outer edge's from the inner plane); where that bound
//! is too small, per inner edge by the segment distance, and inner edges closer than order
//! [`MAX_ORDER`] allows (touching, sharing a vertex or an edge, nearly so) take the exact
//! closed form of [`super::edges`] with its own limits.
//!
//! The outer polygon is the one with the shorter longest edge (larger h). The sum is
//! symmetric in A and B, so the choice changes only the rounding.

use super::edges;
use super::lanes::{Lanes, S1, atan2_pos, ln};
use crate::geometry::{V3, dot, sub};
use crate::quadrature::gauss::gauss_legendre;
use std::sync::OnceLock;

/// Highest Gauss order along an edge (beyond it the pair takes the closed form).
pub const MAX_ORDER: usize = 24;

/// Polygons with more vertices than this use heap buffers (fewer: the stack).
const STACK: usize = 16;

/// Gauss order for an outer edge of length `l` at distance ≥ `delta` from the inner polygon
/// (module docs), or None when it would exceed [`MAX_ORDER`].
pub fn order(delta: f64, l: f64) -> Option<usize> {
    if !(delta > 0.0 && l > 0.0) {
        return None;
    }
    let h = 2.0 * delta / l;
    let rho = h + (1.0 + h * h).sqrt();
    let n = (15.0 / rho.ln()).ceil() + 1.0;
    if n.is_finite() && n <= MAX_ORDER as f64 {
        Some((n as usize).max(4))
    } else {
        None
    }
}

/// The order-n rule on [0, 1] padded with zero-weight nodes at ½ to a multiple of 4.
struct Rule {
    x: Vec<f64>,
    w: Vec<f64>,
}

fn rule(n: usize) -> &'static Rule {
    static RULES: OnceLock<Vec<Rule>> = OnceLock::new();
    &RULES.get_or_init(|| {
        (0..=MAX_ORDER)
            .map(|n| {
                let padded = n.div_ceil(4) * 4;
                let mut x = vec![0.5; padded];
                let mut w = vec![0.0; padded];
                if n > 0 {
                    for (k, (xk, wk)) in gauss_legendre::<f64>(n).iter().enumerate() {
                        x[k] = 0.5 * (1.0 + xk);
                        w[k] = 0.5 * wk;
                    }
                }
                Rule { x, w }
            })
            .collect()
    })[n]
}

/// The inner polygon as the kernel reads it.
struct Inner<'a> {
    v: &'a [V3<f64>],
    e: &'a [V3<f64>],
    inv_a: &'a [f64],
}

/// Which inner edges one outer edge integrates by Gauss (bit j), and at which order.
#[derive(Clone, Copy)]
struct Plan {
    mask: u64,
    n: usize,
}

/// Σ_{j ∈ mask} (e·e_j) ∫₀¹∫₀¹ ln|p0 + x e − q_j − y e_j|² dy dx with the rule's first
/// `len` nodes (a multiple of L::N), and the sum of the terms' magnitudes.
#[inline(always)]
fn edge_sum<L: Lanes>(
    p0: &V3<f64>,
    e: &V3<f64>,
    inner: &Inner,
    mask: u64,
    r: &Rule,
    len: usize,
) -> (f64, f64) {
    let m = inner.v.len();
    let two = L::splat(2.0);
    let zero = L::splat(0.0);
    let (mut tot, mut sct) = (zero, zero);
    let mut k = 0;
    while k < len {
        let x = L::load(&r.x[k..]);
        let w = L::load(&r.w[k..]);
        let a = [
            x.fma(L::splat(e[0]), L::splat(p0[0])),
            x.fma(L::splat(e[1]), L::splat(p0[1])),
            x.fma(L::splat(e[2]), L::splat(p0[2])),
        ];
        let first = vertex(&a, &inner.v[0]);
        let (mut w0, mut l0) = first;
        let (mut acc, mut sc) = (zero, zero);
        for j in 0..m {
            let (w1, l1) = if j + 1 < m {
                vertex(&a, &inner.v[j + 1])
            } else {
                first
            };
            if (mask >> j) & 1 == 1 {
                let ej = &inner.e[j];
                let (ex, ey, ez) = (L::splat(ej[0]), L::splat(ej[1]), L::splat(ej[2]));
                let cx = w0[1].mul(ez).sub(w0[2].mul(ey));
                let cy = w0[2].mul(ex).sub(w0[0].mul(ez));
                let cz = w0[0].mul(ey).sub(w0[1].mul(ex));
                let crn = cx.fma(cx, cy.fma(cy, cz.mul(cz))).sqrt();
                let dt = w0[0].fma(w1[0], w0[1].fma(w1[1], w0[2].mul(w1[2])));
                let th = atan2_pos(crn, dt);
                let ia = L::splat(inner.inv_a[j]);
                let h = zero.sub(w0[0].fma(ex, w0[1].fma(ey, w0[2].mul(ez))).mul(ia));
                let t3 = two.mul(ia).mul(crn).mul(th);
                let v = l1.add(h.mul(l1.sub(l0))).add(t3).sub(two);
                let cj = L::splat(dot(e, ej));
                acc = cj.fma(v, acc);
                let s = l1
                    .abs()
                    .add(h.abs().mul(l1.abs().add(l0.abs())))
                    .add(t3)
                    .add(two);
                sc = cj.abs().fma(s, sc);
            }
            w0 = w1;
            l0 = l1;
        }
        tot = w.fma(acc, tot);
        sct = w.fma(sc, sct);
        k += L::N;
    }
    (tot.sum(), sct.sum())
}

/// a − q and ln |a − q|² per lane.
#[inline(always)]
fn vertex<L: Lanes>(a: &[L; 3], q: &V3<f64>) -> ([L; 3], L) {
    let w = [
        a[0].sub(L::splat(q[0])),
        a[1].sub(L::splat(q[1])),
        a[2].sub(L::splat(q[2])),
    ];
    let p = w[0].fma(w[0], w[1].fma(w[1], w[2].mul(w[2])));
    (w, ln(p))
}

/// The Gauss part of the sum over all outer edges, one lane type.
#[inline(always)]
fn gauss_all<L: Lanes>(
    outer: &[V3<f64>],
    oe: &[V3<f64>],
    inner: &Inner,
    plans: &[Plan],
) -> (f64, f64) {
    let (mut v, mut s) = (0.0, 0.0);
    for (i, p) in plans.iter().enumerate() {
        if p.mask == 0 {
            continue;
        }
        let r = rule(p.n);
        let len = if L::N == 1 { p.n } else { r.x.len() };
        let (vi, si) = edge_sum::<L>(&outer[i], &oe[i], inner, p.mask, r, len);
        v += vi;
        s += si;
    }
    (v, s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn gauss_avx2(outer: &[V3<f64>], oe: &[V3<f64>], inner: &Inner, plans: &[Plan]) -> (f64, f64) {
    gauss_all::<super::lanes::S4>(outer, oe, inner, plans)
}

fn gauss(
    outer: &[V3<f64>],
    oe: &[V3<f64>],
    inner: &Inner,
    plans: &[Plan],
    simd: bool,
) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is true only when the CPU has AVX2 and FMA (see `simd()`)
        return unsafe { gauss_avx2(outer, oe, inner, plans) };
    }
    let _ = simd;
    gauss_all::<S1>(outer, oe, inner, plans)
}

/// Whether the four-lane kernel can run here.
fn simd() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Distance between the segments p0p1 and q0q1 (clamped closest points).
pub fn segment_distance(p0: &V3<f64>, p1: &V3<f64>, q0: &V3<f64>, q1: &V3<f64>) -> f64 {
    let d1 = sub(p1, p0);
    let d2 = sub(q1, q0);
    let r = sub(p0, q0);
    let a = dot(&d1, &d1);
    let e = dot(&d2, &d2);
    let f = dot(&d2, &r);
    let c = dot(&d1, &r);
    let b = dot(&d1, &d2);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-14 * a * e {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    let w: V3<f64> = std::array::from_fn(|k| r[k] + s * d1[k] - t * d2[k]);
    dot(&w, &w).sqrt()
}

/// 4π A_A F_AB for clipped polygons a, b (unit normals na, nb facing each other), and the
/// sum of the magnitudes of its terms (the rounding scale: ε · scale bounds the error).
pub fn exchange4pi(a: &[V3<f64>], na: &V3<f64>, b: &[V3<f64>], nb: &V3<f64>) -> (f64, f64) {
    let longest = |p: &[V3<f64>]| {
        (0..p.len())
            .map(|i| {
                dot(
                    &sub(&p[(i + 1) % p.len()], &p[i]),
                    &sub(&p[(i + 1) % p.len()], &p[i]),
                )
            })
            .fold(0.0, f64::max)
    };
    let (outer, no, inner_v, ni) = if longest(a) <= longest(b) {
        (a, na, b, nb)
    } else {
        (b, nb, a, na)
    };
    let (ko, m) = (outer.len(), inner_v.len());
    if m > 64 {
        // the edge mask is one u64: such polygons take the closed form throughout
        return closed_only(outer, inner_v);
    }
    let mut buf = [[0.0; 3]; 2 * STACK];
    let mut bufa = [0.0; STACK];
    let mut plans_buf = [Plan { mask: 0, n: 0 }; STACK];
    let mut heap: (Vec<V3<f64>>, Vec<f64>, Vec<Plan>);
    let (edges_all, inv_a, plans): (&mut [V3<f64>], &mut [f64], &mut [Plan]) =
        if ko <= STACK && m <= STACK {
            (&mut buf[..ko + m], &mut bufa[..m], &mut plans_buf[..ko])
        } else {
            heap = (
                vec![[0.0; 3]; ko + m],
                vec![0.0; m],
                vec![Plan { mask: 0, n: 0 }; ko],
            );
            (&mut heap.0[..], &mut heap.1[..], &mut heap.2[..])
        };
    let (oe, ie) = edges_all.split_at_mut(ko);
    for i in 0..ko {
        oe[i] = sub(&outer[(i + 1) % ko], &outer[i]);
    }
    for j in 0..m {
        ie[j] = sub(&inner_v[(j + 1) % m], &inner_v[j]);
        inv_a[j] = 1.0 / dot(&ie[j], &ie[j]);
    }
    // the inner polygon's distance from the outer plane bounds every δ below
    let inner_off = inner_v
        .iter()
        .map(|q| dot(&sub(q, &outer[0]), no))
        .fold(f64::INFINITY, f64::min);
    let simd = simd();
    let (mut sum, mut scale) = (0.0, 0.0);
    for i in 0..ko {
        let (p0, p1) = (&outer[i], &outer[(i + 1) % ko]);
        let l = dot(&oe[i], &oe[i]).sqrt();
        let edge_off = dot(&sub(p0, &inner_v[0]), ni).min(dot(&sub(p1, &inner_v[0]), ni));
        let bound = inner_off.max(edge_off);
        let plan = if let Some(n) = order(bound, l) {
            Plan {
                mask: if m == 64 { u64::MAX } else { (1u64 << m) - 1 },
                n,
            }
        } else {
            let mut p = Plan { mask: 0, n: 0 };
            for j in 0..m {
                let (q0, q1) = (&inner_v[j], &inner_v[(j + 1) % m]);
                match order(segment_distance(p0, p1, q0, q1), l) {
                    Some(n) => {
                        p.mask |= 1 << j;
                        p.n = p.n.max(n);
                    }
                    None => {
                        let c = edges::edge_pair(p0, p1, q0, q1);
                        sum += c.value;
                        scale += c.scale;
                    }
                }
            }
            p
        };
        plans[i] = Plan {
            n: if simd && plan.n > 0 {
                plan.n.div_ceil(4) * 4
            } else {
                plan.n
            },
            ..plan
        };
    }
    let (g, gs) = gauss(
        outer,
        oe,
        &Inner {
            v: inner_v,
            e: ie,
            inv_a,
        },
        plans,
        simd,
    );
    (sum + g, scale + gs)
}

/// Every edge pair by the closed form.
fn closed_only(a: &[V3<f64>], b: &[V3<f64>]) -> (f64, f64) {
    let (mut s, mut sc) = (0.0, 0.0);
    for i in 0..a.len() {
        for j in 0..b.len() {
            let c = edges::edge_pair(&a[i], &a[(i + 1) % a.len()], &b[j], &b[(j + 1) % b.len()]);
            s += c.value;
            sc += c.scale;
        }
    }
    (s, sc)
}

//! Independent checks of exact visibility (radiosity::visibility):
//! - identities: no occluder, or occluders that cannot block (behind p, behind Δ, beside the
//!   cone, rejected by `may_occlude`), give exactly the plain `collocation::integral`;
//!   an occluder covering the cone gives 0 (checked point by point by `segment_visible`);
//! - brute force: random node–element pairs with 1–3 random convex occluders against an
//!   adaptive ray-sampled quadrature of V·G (V from `segment_visible`, G from `kernel_g`,
//!   collapsed Gauss rules on quadrisected cells, refined where the samples disagree), with
//!   an error estimate from two refinements of every unresolved cell;
//! - partition: ∫ over the visible pieces + ∫ over the hidden pieces = ∫ over Δ;
//! - model 3 of the paper (docs/conventions.md §4): the shadow line x = 240 − x₁ of the wall, and the
//!   visible part of a straddling element against Lambert's closed form for the polygon
//!   worked out by hand;
//! - bad occluder input gives a typed error.

use radcol::collocation::{Triangle, integral, kernel_g};
use radcol::geometry::{V3, add, cross, dot, norm, scale, sub, unit};
use radcol::quadrature::gauss::triangle_nodes;
use radcol::radiosity::visibility::{
    Occluder, OccluderError, VisClass, Visibility, may_occlude, pieces_integral, polygon,
    segment_visible, split_front, visible_integral, visible_part,
};
use radcol::verify::rng::SplitMix64;

fn dir(r: &mut SplitMix64) -> V3<f64> {
    loop {
        let v = [r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0)];
        let n = norm(&v);
        if n > 0.1 && n < 1.0 {
            return scale(&v, &(1.0 / n));
        }
    }
}

/// Two unit vectors completing n to an orthonormal frame.
fn frame(n: &V3<f64>) -> (V3<f64>, V3<f64>) {
    let a = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = unit(&cross(n, &a)).unwrap();
    (e1, cross(n, &e1))
}

/// Lambert's closed form of ∫_P G dS for a polygon P wholly in front of p (vertices
/// counter-clockwise about P's normal): −½ Σ γᵢ ⟨n_p, unit(Rᵢ × Rᵢ₊₁)⟩, Rᵢ = vᵢ − p.
fn lambert(p: &V3<f64>, np: &V3<f64>, poly: &[V3<f64>]) -> f64 {
    let np = unit(np).unwrap();
    let mut s = 0.0;
    for i in 0..poly.len() {
        let a = sub(&poly[i], p);
        let b = sub(&poly[(i + 1) % poly.len()], p);
        let c = cross(&a, &b);
        let cn = norm(&c);
        s += cn.atan2(dot(&a, &b)) * dot(&np, &c) / cn;
    }
    -0.5 * s
}

/// Point of the cell (3D triangle) at reference coordinates (ξ, η) of (0,0), (1,0), (0,1).
fn at(c: &[V3<f64>; 3], xi: f64, eta: f64) -> V3<f64> {
    add(
        &c[0],
        &add(
            &scale(&sub(&c[1], &c[0]), &xi),
            &scale(&sub(&c[2], &c[0]), &eta),
        ),
    )
}

/// Collapsed Gauss rule of order `n` of f on the cell.
fn gauss(c: &[V3<f64>; 3], n: usize, f: &dyn Fn(&V3<f64>) -> f64) -> f64 {
    let area2 = norm(&cross(&sub(&c[1], &c[0]), &sub(&c[2], &c[0])));
    let mut s = 0.0;
    triangle_nodes(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)], n, |x, y, w| {
        s += w * f(&at(c, *x, *y))
    });
    s * area2
}

fn quarter(c: &[V3<f64>; 3]) -> [[V3<f64>; 3]; 4] {
    let m = |a: &V3<f64>, b: &V3<f64>| scale(&add(a, b), &0.5);
    let (m01, m12, m20) = (m(&c[0], &c[1]), m(&c[1], &c[2]), m(&c[2], &c[0]));
    [
        [c[0], m01, m20],
        [m01, c[1], m12],
        [m20, m12, c[2]],
        [m01, m12, m20],
    ]
}

/// Brute force ∫_Δ V G dS: cells are quadrisected to depth ≥ `dmin`; a cell whose samples
/// (vertices, 3 points on each edge, 36 interior nodes) agree on "V = 1 and G > 0" is integrated by
/// the order-5 Gauss rule of G (or is 0); a disagreeing cell is split down to `dmax`, where its
/// value is the order-4 rule of V·G summed over its 4 children and |children − parent| is added
/// to the error estimate (a sum of absolute values: it cannot cancel).
struct Brute<'a> {
    p: V3<f64>,
    np: V3<f64>,
    nq: V3<f64>,
    occ: &'a [Occluder],
    dmin: u32,
    dmax: u32,
}

impl Brute<'_> {
    fn vg(&self, q: &V3<f64>) -> f64 {
        if segment_visible(&self.p, q, self.occ) {
            kernel_g(&self.p, &self.np, q, &self.nq)
        } else {
            0.0
        }
    }
    fn lit(&self, q: &V3<f64>) -> bool {
        self.vg(q) > 0.0
    }
    fn cell(&self, c: &[V3<f64>; 3], depth: u32, err: &mut f64) -> f64 {
        if depth < self.dmin {
            return quarter(c)
                .iter()
                .map(|k| self.cell(k, depth + 1, err))
                .sum();
        }
        let mut samples: Vec<V3<f64>> = c.to_vec();
        for (a, b) in [(0, 1), (1, 2), (2, 0)] {
            samples.push(scale(&add(&c[a], &c[b]), &0.5));
        }
        for (a, b) in [(0, 1), (1, 2), (2, 0)] {
            for t in [0.25, 0.75] {
                samples.push(add(&c[a], &scale(&sub(&c[b], &c[a]), &t)));
            }
        }
        triangle_nodes(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)], 6, |x, y, _| {
            samples.push(at(c, *x, *y))
        });
        let first = self.lit(&samples[0]);
        if samples.iter().all(|q| self.lit(q) == first) {
            return if first {
                gauss(c, 5, &|q| kernel_g(&self.p, &self.np, q, &self.nq))
            } else {
                0.0
            };
        }
        if depth < self.dmax {
            return quarter(c)
                .iter()
                .map(|k| self.cell(k, depth + 1, err))
                .sum();
        }
        let parent = gauss(c, 4, &|q| self.vg(q));
        let kids: f64 = quarter(c)
            .iter()
            .map(|k| gauss(k, 4, &|q| self.vg(q)))
            .sum();
        *err += (kids - parent).abs();
        kids
    }
    fn run(&self, tri: &Triangle<f64>) -> (f64, f64) {
        let mut err = 0.0;
        let v = self.cell(&tri.v, 0, &mut err);
        (v, err)
    }
}

/// A random convex polygon (k vertices on an ellipse at sorted angles) centred at c in the
/// plane with normal n.
fn random_polygon(r: &mut SplitMix64, c: &V3<f64>, n: &V3<f64>, radius: f64) -> Vec<V3<f64>> {
    let (e1, e2) = frame(n);
    let k = 3 + r.below(4);
    let (ra, rb) = (radius * r.range(0.5, 1.0), radius * r.range(0.5, 1.0));
    let mut ang: Vec<f64> = (0..k)
        .map(|_| r.range(0.0, std::f64::consts::TAU))
        .collect();
    ang.sort_by(|a, b| a.partial_cmp(b).unwrap());
    ang.iter()
        .map(|t| {
            add(
                c,
                &add(&scale(&e1, &(ra * t.cos())), &scale(&e2, &(rb * t.sin()))),
            )
        })
        .collect()
}

/// A random triangle of area ≥ 0.3 in a random plane, a node above it and a normal that
/// sees its centroid.
fn random_pair(r: &mut SplitMix64) -> (V3<f64>, V3<f64>, Triangle<f64>) {
    loop {
        let n = dir(r);
        let (e1, e2) = frame(&n);
        let o = [r.range(-5.0, 5.0), r.range(-5.0, 5.0), r.range(-5.0, 5.0)];
        let pt = |x: f64, y: f64, z: f64| {
            add(
                &o,
                &add(&scale(&e1, &x), &add(&scale(&e2, &y), &scale(&n, &z))),
            )
        };
        let v = [0, 1, 2].map(|_| pt(r.range(-1.0, 1.0), r.range(-1.0, 1.0), 0.0));
        let Ok(tri) = Triangle::with_normal(v, &n) else {
            continue;
        };
        if tri.area() < 0.3 || dot(&radcol::geometry::area_vector(&v), &n) < 0.0 {
            continue;
        }
        let p = pt(r.range(-1.5, 1.5), r.range(-1.5, 1.5), r.range(0.3, 2.0));
        let mut np = dir(r);
        if dot(&np, &sub(&tri.centroid(), &p)) < 0.0 {
            np = scale(&np, &-1.0);
        }
        return (p, np, tri);
    }
}

fn random_point_in(r: &mut SplitMix64, tri: &Triangle<f64>) -> V3<f64> {
    let (mut a, mut b) = (r.uniform(), r.uniform());
    if a + b > 1.0 {
        (a, b) = (1.0 - a, 1.0 - b);
    }
    at(&tri.v, a, b)
}

#[test]
fn no_or_irrelevant_occluders_give_the_plain_integral_exactly() {
    // identity: V = 1 everywhere, so the result must be the unoccluded integral, bit for bit
    let mut r = SplitMix64::new(11);
    for _ in 0..200 {
        let (p, np, tri) = random_pair(&mut r);
        let plain = integral(&p, &np, &tri).unwrap();
        assert_eq!(
            visible_integral(&p, &np, &tri, &[]).unwrap(),
            (plain, VisClass::Full)
        );
        let hp = dot(&sub(&p, &tri.v[0]), &tri.n);
        let c = tri.centroid();
        let mut occ = Vec::new();
        // behind p (above its height, over the cone), behind Δ, and far beside the cone
        let above = add(&p, &scale(&tri.n, &(0.5 * hp)));
        occ.push(Occluder::new(random_polygon(&mut r, &above, &tri.n, 3.0), tri.n).unwrap());
        let below = sub(&c, &scale(&tri.n, &0.3));
        let n = dir(&mut r);
        occ.push(Occluder::new(random_polygon(&mut r, &below, &n, 0.25), n).unwrap());
        let (e1, _) = frame(&tri.n);
        let beside = add(&add(&c, &scale(&e1, &20.0)), &scale(&tri.n, &(0.5 * hp)));
        let n = dir(&mut r);
        occ.push(Occluder::new(random_polygon(&mut r, &beside, &n, 1.0), n).unwrap());
        let got = visible_integral(&p, &np, &tri, &occ).unwrap();
        assert_eq!(got, (plain, VisClass::Full));
        assert_eq!(visible_part(&p, &tri, &occ), Visibility::Full);
        // the ray test agrees: every sampled segment is free
        for _ in 0..20 {
            let q = random_point_in(&mut r, &tri);
            assert!(segment_visible(&p, &q, &occ));
        }
    }
}

#[test]
fn an_occluder_covering_the_cone_hides_everything() {
    // geometric route: a square parallel to Δ at half p's height, centred on the segment from
    // p to Δ's centroid, of half-side 2·diam(Δ), contains the cone's section (Δ scaled by ½)
    let mut r = SplitMix64::new(12);
    for _ in 0..100 {
        let (p, np, tri) = random_pair(&mut r);
        let hp = dot(&sub(&p, &tri.v[0]), &tri.n);
        let mid = scale(&add(&p, &tri.centroid()), &0.5);
        let (e1, e2) = frame(&tri.n);
        let d = 2.0 * 2.0_f64.sqrt() * 2.0 + hp; // ≥ 2·diam (vertices in a 2×2 square)
        let sq = [(-d, -d), (d, -d), (d, d), (-d, d)]
            .map(|(a, b)| add(&mid, &add(&scale(&e1, &a), &scale(&e2, &b))))
            .to_vec();
        let occ = [Occluder::new(sq, tri.n).unwrap()];
        assert_eq!(visible_part(&p, &tri, &occ), Visibility::Hidden);
        let plain = integral(&p, &np, &tri).unwrap();
        let (v, class) = visible_integral(&p, &np, &tri, &occ).unwrap();
        if plain > 0.0 {
            assert_eq!((v, class), (0.0, VisClass::Hidden));
        }
        for _ in 0..20 {
            let q = random_point_in(&mut r, &tri);
            assert!(!segment_visible(&p, &q, &occ));
        }
    }
}

#[test]
fn random_occluders_agree_with_ray_sampled_quadrature() {
    let mut r = SplitMix64::new(13);
    let (mut worst_ratio, mut worst_rel, mut worst_split) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut counts = [0usize; 3];
    let cases = 40;
    for case in 0..cases {
        let (p, np, tri) = random_pair(&mut r);
        let k = 1 + r.below(3);
        let occ: Vec<Occluder> = (0..k)
            .map(|_| {
                let q = random_point_in(&mut r, &tri);
                let t = r.range(0.15, 0.85);
                let c = add(&p, &scale(&sub(&q, &p), &t));
                let radius = r.range(0.1, 0.5) * norm(&sub(&q, &p));
                let n = dir(&mut r);
                Occluder::from_vertices(random_polygon(&mut r, &c, &n, radius)).unwrap()
            })
            .collect();
        let (got, class) = visible_integral(&p, &np, &tri, &occ).unwrap();
        counts[class as usize] += 1;
        let brute = Brute {
            p,
            np,
            nq: tri.n,
            occ: &occ,
            dmin: 7,
            dmax: 11,
        };
        let (want, err) = brute.run(&tri);
        let plain = integral(&p, &np, &tri).unwrap();
        let floor = 1e-10 * plain;
        let diff = (got - want).abs();
        assert!(
            diff <= 3.0 * err + floor,
            "case {case} ({class:?}): visible {got} vs brute {want} ± {err}"
        );
        worst_ratio = worst_ratio.max(diff / (err + floor));
        worst_rel = worst_rel.max(diff / plain);
        // partition identity: visible + hidden = plain
        let s = split_front(&p, &np, &tri, &occ);
        let sum = pieces_integral(&p, &np, &tri, &s.visible).unwrap()
            + pieces_integral(&p, &np, &tri, &s.hidden).unwrap();
        let e = (sum - plain).abs() / plain;
        assert!(
            e < 1e-13,
            "case {case}: visible + hidden = {sum} vs {plain}"
        );
        worst_split = worst_split.max(e);
        // may_occlude is conservative: dropping what it rejects changes nothing
        let kept: Vec<Occluder> = occ
            .iter()
            .filter(|o| may_occlude(&[p], &np, &tri.v, &tri.n, o))
            .cloned()
            .collect();
        assert_eq!(
            visible_integral(&p, &np, &tri, &kept).unwrap(),
            (got, class)
        );
    }
    eprintln!(
        "visibility vs brute force, {cases} cases (full/hidden/partial {counts:?}): worst \
         |diff|/estimate {worst_ratio:.3}, worst |diff|/I {worst_rel:.2e}, worst partition \
         error {worst_split:.2e}"
    );
    assert!(counts[VisClass::Partial as usize] >= cases / 2);
}

#[test]
fn an_occluder_sharing_an_edge_with_the_triangle() {
    // brute force as above; leaning away from Δ, or upright (p and Δ on the same side of
    // its plane), it must change nothing at all
    let tri = Triangle::with_normal(
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[0.0, 0.0, 1.0],
    )
    .unwrap();
    let p = [0.3, 0.4, 1.0];
    let np = unit(&[0.1, -0.2, -1.0]).unwrap();
    let plain = integral(&p, &np, &tri).unwrap();
    // wall on edge v0v1 (y = 0) leaning away (to y < 0): no shadow on Δ
    let away =
        Occluder::from_vertices(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, -0.3, 0.5]]).unwrap();
    assert_eq!(
        visible_integral(&p, &np, &tri, std::slice::from_ref(&away)).unwrap(),
        (plain, VisClass::Full)
    );
    // leaning over Δ (to y > 0): a shadow starting at the edge
    for top in [[0.5, 0.3, 0.5], [0.2, 0.3, 0.4], [0.5, 0.0, 0.6]] {
        let over = Occluder::from_vertices(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], top]).unwrap();
        let occ = [over];
        let (got, class) = visible_integral(&p, &np, &tri, &occ).unwrap();
        let brute = Brute {
            p,
            np,
            nq: tri.n,
            occ: &occ,
            dmin: 7,
            dmax: 11,
        };
        let (want, err) = brute.run(&tri);
        assert!(
            (got - want).abs() <= 3.0 * err + 1e-10 * plain,
            "{got} vs {want} ± {err}"
        );
        assert_eq!(
            class,
            if top[1] == 0.0 {
                VisClass::Full
            } else {
                VisClass::Partial
            }
        );
    }
}

/// Model 3 (docs/conventions.md §4) as triangles: each rectangle c + u·eu + v·ev cut along its diagonal,
/// counter-clockwise about its normal.
fn rect_tris(c: V3<f64>, eu: V3<f64>, ev: V3<f64>, n: V3<f64>) -> Vec<Triangle<f64>> {
    let (a, b, d, e) = (c, add(&c, &eu), add(&add(&c, &eu), &ev), add(&c, &ev));
    [[a, b, d], [a, d, e]]
        .into_iter()
        .map(|mut t| {
            if dot(&radcol::geometry::area_vector(&t), &n) < 0.0 {
                t.swap(1, 2);
            }
            Triangle::with_normal(t, &n).unwrap()
        })
        .collect()
}

fn tri_on_s4(v: [[f64; 2]; 3]) -> Triangle<f64> {
    // S4: y = 0, normal +y; (x, z) given
    let mut t = v.map(|[x, z]| [x, 0.0, z]);
    if dot(&radcol::geometry::area_vector(&t), &[0.0, 1.0, 0.0]) < 0.0 {
        t.swap(1, 2);
    }
    Triangle::with_normal(t, &[0.0, 1.0, 0.0]).unwrap()
}

#[test]
fn model3_wall_casts_the_shadow_line_240_minus_x1() {
    let s1 = rect_tris(
        [0.0, 240.0, 0.0],
        [120.0, 0.0, 0.0],
        [0.0, 0.0, 280.0],
        [0.0, -1.0, 0.0],
    );
    let s2 = rect_tris(
        [0.0, 120.0, 0.0],
        [120.0, 0.0, 0.0],
        [0.0, 0.0, 280.0],
        [0.0, 1.0, 0.0],
    );
    let s3 = rect_tris(
        [0.0, 120.0, 0.0],
        [120.0, 0.0, 0.0],
        [0.0, 0.0, 280.0],
        [0.0, -1.0, 0.0],
    );
    let s4 = rect_tris(
        [120.0, 0.0, 0.0],
        [280.0, 0.0, 0.0],
        [0.0, 0.0, 280.0],
        [0.0, 1.0, 0.0],
    );
    // every scene triangle is an occluder (own surface, target's surface included)
    let occ: Vec<Occluder> = s1
        .iter()
        .chain(&s2)
        .chain(&s3)
        .chain(&s4)
        .map(|t| Occluder::from_triangle(t).unwrap())
        .collect();
    let np = [0.0, -1.0, 0.0];
    // from p = (x₁, 240, z) the wall edge x = 120 projects to x = 240 − x₁ on S4 (similar
    // triangles: y = 120 is half-way), so q on S4 is hidden iff x < 240 − x₁
    let p = [100.0, 240.0, 140.0];
    let partial = tri_on_s4([[130.0, 100.0], [150.0, 100.0], [150.0, 180.0]]);
    let full = tri_on_s4([[250.0, 20.0], [300.0, 20.0], [280.0, 90.0]]);
    let hidden = tri_on_s4([[121.0, 10.0], [138.0, 10.0], [130.0, 270.0]]);
    let (v_full, c) = visible_integral(&p, &np, &full, &occ).unwrap();
    assert_eq!(
        (v_full, c),
        (integral(&p, &np, &full).unwrap(), VisClass::Full)
    );
    let (v_hid, c) = visible_integral(&p, &np, &hidden, &occ).unwrap();
    assert_eq!((v_hid, c), (0.0, VisClass::Hidden));
    assert!(integral(&p, &np, &hidden).unwrap() > 0.0);
    let (v_part, c) = visible_integral(&p, &np, &partial, &occ).unwrap();
    assert_eq!(c, VisClass::Partial);
    // by hand: the triangle (130,100), (150,100), (150,180) cut by x = 140 leaves the
    // quadrilateral (140,100), (150,100), (150,180), (140,140); Lambert's formula over it
    let quad = [
        [140.0, 100.0],
        [150.0, 100.0],
        [150.0, 180.0],
        [140.0, 140.0],
    ]
    .map(|[x, z]| [x, 0.0, z]);
    let mut quad = quad.to_vec();
    if dot(&polygon::area_vector(&quad), &[0.0, 1.0, 0.0]) < 0.0 {
        quad.reverse();
    }
    let want = lambert(&p, &np, &quad);
    assert!(
        (v_part - want).abs() <= 1e-13 * want,
        "{v_part} vs Lambert {want}"
    );
    let plain = integral(&p, &np, &partial).unwrap();
    assert!(v_part < plain && v_part > 0.0);
    // from S1's edge x₁ = 0 the line is x = 240: an element straddling it is partial, one
    // beyond it full, one just before it hidden
    for x1 in [0.0, 60.0, 119.0] {
        let p = [x1, 240.0, 200.0];
        let d = 240.0 - x1;
        let straddle = tri_on_s4([[d - 5.0, 100.0], [d + 5.0, 100.0], [d, 150.0]]);
        let beyond = tri_on_s4([[d + 1.0, 100.0], [d + 9.0, 100.0], [d + 5.0, 150.0]]);
        let before = tri_on_s4([[d - 9.0, 100.0], [d - 1.0, 100.0], [d - 5.0, 150.0]]);
        assert_eq!(
            visible_integral(&p, &np, &straddle, &occ).unwrap().1,
            VisClass::Partial
        );
        assert_eq!(
            visible_integral(&p, &np, &beyond, &occ).unwrap().1,
            VisClass::Full
        );
        assert_eq!(
            visible_integral(&p, &np, &before, &occ).unwrap().1,
            VisClass::Hidden
        );
    }
    // may_occlude: the wall can block S1 → S4 pairs; S3 cannot block S1 → S2 (coplanar with
    // the target) and S4 cannot block S1 → S2 (behind the target)
    let wall = Occluder::from_triangle(&s2[0]).unwrap();
    assert!(may_occlude(&s1[0].v, &np, &s4[0].v, &s4[0].n, &wall));
    let s3o = Occluder::from_triangle(&s3[0]).unwrap();
    assert!(!may_occlude(&s1[0].v, &np, &s2[0].v, &s2[0].n, &s3o));
    let s4o = Occluder::from_triangle(&s4[0]).unwrap();
    assert!(!may_occlude(&s1[0].v, &np, &s2[0].v, &s2[0].n, &s4o));
}

#[test]
fn bad_occluders_are_typed_errors() {
    let ok = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    assert!(Occluder::from_vertices(ok.clone()).is_ok());
    let mut nan = ok.clone();
    nan[1][2] = f64::NAN;
    assert_eq!(
        Occluder::from_vertices(nan).unwrap_err(),
        OccluderError::NonFinite
    );
    assert_eq!(
        Occluder::new(ok.clone(), [0.0, 0.0, f64::INFINITY]).unwrap_err(),
        OccluderError::NonFinite
    );
    assert_eq!(
        Occluder::from_vertices(ok[..2].to_vec()).unwrap_err(),
        OccluderError::TooFewVertices { n: 2 }
    );
    let collinear = vec![[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]];
    assert_eq!(
        Occluder::from_vertices(collinear).unwrap_err(),
        OccluderError::Degenerate
    );
    let skew = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.1],
        [0.0, 1.0, 0.0],
    ];
    assert!(matches!(
        Occluder::from_vertices(skew).unwrap_err(),
        OccluderError::NonPlanar { .. }
    ));
    // a pentagram: every turn has the same sign, but it winds twice
    let star: Vec<V3<f64>> = (0..5)
        .map(|k| {
            let t = (k * 2) as f64 * std::f64::consts::TAU / 5.0;
            [t.cos(), t.sin(), 0.0]
        })
        .collect();
    assert_eq!(
        Occluder::from_vertices(star).unwrap_err(),
        OccluderError::NotConvex
    );
    let dent = vec![
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [1.0, 0.5, 0.0],
        [2.0, 2.0, 0.0],
        [0.0, 2.0, 0.0],
    ];
    assert_eq!(
        Occluder::from_vertices(dent).unwrap_err(),
        OccluderError::NotConvex
    );
    assert!(matches!(
        Occluder::new(ok.clone(), [1.0, 0.0, 0.0]).unwrap_err(),
        OccluderError::BadNormal { .. }
    ));
    assert!(matches!(
        Occluder::new(ok.clone(), [0.0, 0.0, 0.0]).unwrap_err(),
        OccluderError::BadNormal { .. }
    ));
    // the messages say what is wrong
    let msg = Occluder::from_vertices(ok[..1].to_vec())
        .unwrap_err()
        .to_string();
    assert!(msg.contains("at least 3 vertices"), "{msg}");
    // bad node input to visible_integral: typed collocation errors, not NaN
    let tri = Triangle::from_vertices([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).unwrap();
    let occ = [Occluder::from_vertices(ok).unwrap()];
    assert!(visible_integral(&[f64::NAN, 0.0, 1.0], &[0.0, 0.0, -1.0], &tri, &occ).is_err());
    assert!(visible_integral(&[0.2, 0.2, 1.0], &[0.0, 0.0, 0.0], &tri, &occ).is_err());
}

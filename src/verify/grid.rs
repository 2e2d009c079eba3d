//! The deterministic input grids of `radcol sweep` (no randomness: every run sees the same
//! points, and a worst case can be named by its family and position).
//!
//! - [`h_cases`]: inputs (a, b, x, y, z) of the H functions (eq. 49) on the standard triangle:
//!   z/size log-spaced 1e-14 … 1e4 at positions inside, at the centroid, near and on each edge,
//!   at and near each vertex, on edge extensions, near and far outside (and z = 0 off the
//!   closed triangle); thin triangles b/a down to 1e-8; scales 1e±150; family "near outside":
//!   P's foot 1e-12 … 1e-3 outside each edge and vertex of a fat and a thin triangle, z = 0 and
//!   1e-14 … 1e-4; family "needle": a = 1e4 … 1e14, b = 1 and 100, P by the small-angle tip,
//!   along the needle and beyond its wide end, z = 1 and 1e-6.
//! - [`li2_cases`]: complex z for Li₂ (eqs. 70–80): rays, the unit circle from both sides,
//!   around z = 1 and around e^{iπ/3}.
//! - [`colloc_cases`]: (p, n_p, Δ) for the collocation integral (84): acute, right (type D:
//!   foot of the altitude at an end point), nearly right (a piece of width 1e-12), obtuse and
//!   thin triangles, p over the centroid, an edge, a vertex, an edge extension, far away, with
//!   facing, tilted (clipped) and grazing (value → 0) normals; offsets 1e6 and scales 1e±150;
//!   p's foot 1e-12 … 1e-3 outside each edge and vertex of a fat and a thin triangle at heights
//!   1e-14 … 1e-4, facing and tilted, with the triangles on the axes and turned in their plane.

use serde_json::{Value, json};

/// Where a case sits, for reports: its family, a position label, and the two numbers the
/// plots use (height over size, aspect ratio).
#[derive(Clone, Debug)]
pub struct Meta {
    pub family: &'static str,
    pub position: String,
    pub z_over_size: f64,
    pub aspect: f64,
}

#[derive(Clone, Debug)]
pub struct HCase {
    pub a: f64,
    pub b: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub meta: Meta,
}

impl HCase {
    pub fn inputs(&self) -> Value {
        json!({"family": self.meta.family, "position": self.meta.position,
               "a": self.a, "b": self.b, "x": self.x, "y": self.y, "z": self.z})
    }
}

fn logspace(lo: f64, hi: f64, per_decade: f64) -> Vec<f64> {
    let n = ((hi - lo) * per_decade).round() as usize;
    (0..=n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / n as f64))
        .collect()
}

/// Positions (label, x, y) around the triangle (0,0), (2,0), (2,1); `inside` says whether
/// (x, y) is in the closed triangle (then z = 0 is excluded).
pub const H_POSITIONS: [(&str, f64, f64, bool); 20] = [
    ("centroid", 4.0 / 3.0, 1.0 / 3.0, true),
    ("inside", 1.7, 0.2, true),
    ("near edge, 1e-3 inside", 1.0, 1e-3, true),
    ("near edge, 1e-9 inside", 1.0, 1e-9, true),
    ("near edge, 1e-3 outside", 1.0, -1e-3, false),
    ("on edge η=0", 1.0, 0.0, true),
    ("on edge ξ=a", 2.0, 0.5, true),
    ("on hypotenuse", 1.0, 0.5, true),
    ("vertex (0,0)", 0.0, 0.0, true),
    ("vertex (a,0)", 2.0, 0.0, true),
    ("vertex (a,b)", 2.0, 1.0, true),
    ("near vertex (0,0), outside", -1e-6, 0.0, false),
    ("near vertex (a,b), inside", 2.0 - 1e-6, 1.0 - 1e-6, true),
    ("extension of η=0", 3.0, 0.0, false),
    ("extension of η=0 behind", -1.0, 0.0, false),
    ("extension of ξ=a", 2.0, 2.0, false),
    ("extension of hypotenuse", 4.0, 2.0, false),
    ("outside (3,-1)", 3.0, -1.0, false),
    ("far (30,12)", 30.0, 12.0, false),
    ("far (1e6,0)", 1e6, 3e5, false),
];

/// The H-function grid; `quick` thins z to one point per two decades.
pub fn h_cases(quick: bool) -> Vec<HCase> {
    let per_decade = if quick { 1.0 / 3.0 } else { 1.0 };
    let zs = logspace(-14.0, 4.0, per_decade);
    let (a, b) = (2.0, 1.0);
    let mut out = Vec::new();
    for (label, x, y, inside) in H_POSITIONS {
        let mut hs: Vec<f64> = zs.iter().map(|z| z * a).collect();
        if !inside {
            hs.insert(0, 0.0);
        }
        for z in hs {
            out.push(HCase {
                a,
                b,
                x,
                y,
                z,
                meta: Meta {
                    family: "z-scan",
                    position: label.into(),
                    z_over_size: z / a,
                    aspect: b / a,
                },
            });
        }
    }
    // thin triangles a = 1, b = r
    let ratios: &[f64] = if quick {
        &[1e-8, 1e-4, 1e-1]
    } else {
        &[1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0]
    };
    for &r in ratios {
        let pos: [(&str, f64, f64, &[f64]); 5] = [
            (
                "thin: above the middle",
                0.5,
                0.25 * r,
                &[10.0 * r, 0.1 * r, 1e-3 * r],
            ),
            ("thin: beside, 0.1 away", 0.5, -0.1, &[0.0, 1e-3, 1.0]),
            ("thin: beside, 2 widths away", 0.5, -r, &[0.0, 1e-2 * r, r]),
            ("thin: beyond the tip", -0.05, 0.0, &[0.0, 1e-3, 1.0]),
            (
                "thin: beyond the wide end",
                1.0 + r,
                0.5 * r,
                &[0.0, r, 1.0],
            ),
        ];
        for (label, x, y, hs) in pos {
            for &z in hs {
                out.push(HCase {
                    a: 1.0,
                    b: r,
                    x,
                    y,
                    z,
                    meta: Meta {
                        family: "thin",
                        position: label.into(),
                        z_over_size: z,
                        aspect: r,
                    },
                });
            }
        }
    }
    h_near_outside(quick, &mut out);
    h_needles(quick, &mut out);
    // huge and tiny scales: the z-scan's centroid, outside and edge points scaled by s
    for s in [1e150, 1e-150] {
        for (label, x, y, z) in [
            ("scaled: centroid", 4.0 / 3.0, 1.0 / 3.0, 1e-3),
            ("scaled: centroid", 4.0 / 3.0, 1.0 / 3.0, 1.0),
            ("scaled: outside (3,-1)", 3.0, -1.0, 1e-6),
            ("scaled: on edge η=0", 1.0, 0.0, 1e-9),
            ("scaled: extension of η=0", 3.0, 0.0, 0.0),
        ] {
            out.push(HCase {
                a: 2.0 * s,
                b: s,
                x: x * s,
                y: y * s,
                z: z * s,
                meta: Meta {
                    family: if s > 1.0 {
                        "scale 1e150"
                    } else {
                        "scale 1e-150"
                    },
                    position: label.into(),
                    z_over_size: z / 2.0,
                    aspect: 0.5,
                },
            });
        }
    }
    out
}

/// (label, base point, outward unit direction, sideways unit direction) of a foot.
pub type Foot = (String, [f64; 2], [f64; 2], [f64; 2]);

/// The feet just outside the triangle `v` (counter-clockwise): outside each edge's midpoint
/// (along its outward normal), outside each vertex along the outer bisector of its angle, and beyond each vertex
/// on the extension of each of its two edges (moved sideways, outward, by 1/1000 of the
/// distance, so that the foot is off the line).
pub fn outside_feet(v: [[f64; 2]; 3]) -> Vec<Foot> {
    let u = |a: [f64; 2], b: [f64; 2]| {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l = dx.hypot(dy);
        [dx / l, dy / l]
    };
    let out_n = |i: usize| {
        let e = u(v[i], v[(i + 1) % 3]);
        [e[1], -e[0]]
    };
    let mut feet = Vec::new();
    for i in 0..3 {
        let (a, b) = (v[i], v[(i + 1) % 3]);
        feet.push((
            format!("outside edge {i}'s midpoint"),
            [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
            out_n(i),
            [0.0, 0.0],
        ));
    }
    for i in 0..3 {
        let (prev, next) = ((i + 2) % 3, (i + 1) % 3);
        let (p, q) = (u(v[next], v[i]), u(v[prev], v[i]));
        let (bx, by) = (p[0] + q[0], p[1] + q[1]);
        let l = bx.hypot(by);
        feet.push((
            format!("outside vertex {i}, bisector"),
            v[i],
            [bx / l, by / l],
            [0.0, 0.0],
        ));
        // beyond v_i on edge i's line (away from v_{i+1}), offset off edge i outward
        feet.push((
            format!("beyond vertex {i} on edge {i}'s extension"),
            v[i],
            p,
            out_n(i),
        ));
        // beyond v_i on edge (i−1)'s line (away from v_{i−1}), offset off that edge outward
        feet.push((
            format!("beyond vertex {i} on edge {prev}'s extension"),
            v[i],
            q,
            out_n(prev),
        ));
    }
    feet
}

/// Family "near outside" of the H functions: P's foot at in-plane distance d = 1e-12 … 1e-3
/// just outside each edge and each vertex ([`outside_feet`]) of a fat triangle (a, b) = (2, 1)
/// and thin ones (1, 1e-4) and (1, 1e-8), at heights z = 0 and 1e-14 … 1e-4 (the regions of the polar
/// split and the nearby panels, where the closed forms' edge terms cancel).
fn h_near_outside(quick: bool, out: &mut Vec<HCase>) {
    let ds: &[f64] = if quick {
        &[1e-12, 1e-6]
    } else {
        &[1e-12, 1e-9, 1e-6, 1e-3]
    };
    let zs: &[f64] = if quick {
        &[0.0, 1e-14, 1e-8]
    } else {
        &[0.0, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4]
    };
    for (tname, a, b) in [
        ("fat 2×1", 2.0, 1.0),
        ("thin 1e-4", 1.0, 1e-4),
        ("thin 1e-8", 1.0, 1e-8),
    ] {
        if quick && b == 1e-8 {
            continue;
        }
        let feet = outside_feet([[0.0, 0.0], [a, 0.0], [a, b]]);
        for (k, (fname, base, o, side)) in feet.iter().enumerate() {
            // --quick: the three edges and the three bisectors of the fat triangle, the
            // small-angle vertex's three feet of the thin one
            // --quick: the fat triangle's edges and bisectors, the thin one's long edges and
            // the three feet at its small-angle vertex
            let keep = if tname.starts_with("fat") {
                k < 3 || (k - 3) % 3 == 0
            } else {
                k == 0 || k == 2 || (3..6).contains(&k)
            };
            // the thinnest triangle (full grid only) at the same feet as the thin one in --quick
            if (quick || b == 1e-8) && !keep {
                continue;
            }
            for &d in ds {
                for &z in zs {
                    out.push(HCase {
                        a,
                        b,
                        x: base[0] + d * o[0] + 1e-3 * d * side[0],
                        y: base[1] + d * o[1] + 1e-3 * d * side[1],
                        z,
                        meta: Meta {
                            family: "near outside",
                            position: format!("{tname}: {fname}, d = {d:e}"),
                            z_over_size: z / a,
                            aspect: b / a,
                        },
                    });
                }
            }
        }
    }
}

/// Family "needle" of the H functions: (0,0), (a,0), (a,b) with a = 1e4 … 1e14 and b = 1, 100;
/// P by the small-angle tip (beside it, on the axis before it, above the tip's first unit),
/// beside and over the needle's middle, and beyond its wide end; z = 1 and 1e-6; and tall
/// needles (a ≪ b: the small angle at (a, b)) with P by that tip, beyond it, beside the middle
/// and beyond the wide end (the edge η = 0). Long needles
/// at large absolute scale, where the closed forms' long edges cancel by a/b and the tip's
/// angle b/a enters the error of every edge term.
fn h_needles(quick: bool, out: &mut Vec<HCase>) {
    let avals: &[f64] = if quick {
        &[1e4, 1e14]
    } else {
        &[1e4, 1e6, 1e8, 1e10, 1e12, 1e14]
    };
    for &a in avals {
        for b in [1.0, 100.0] {
            let pos: [(&str, f64, f64); 7] = [
                ("by the tip (0.5, −2)", 0.5, -2.0),
                ("by the tip (4, 2)", 4.0, 2.0),
                ("before the tip on the axis", -1.0, 0.0),
                ("over the tip (1e-3, 1e-9)", 1e-3, 1e-9),
                ("beside the middle", a / 2.0, -1.0),
                ("over the middle", a / 2.0, b / 4.0),
                ("beyond the wide end", a + 1.0, b / 2.0),
            ];
            for (k, (pname, x, y)) in pos.into_iter().enumerate() {
                if quick && k % 2 == 1 {
                    continue;
                }
                for z in [1.0, 1e-6] {
                    out.push(HCase {
                        a,
                        b,
                        x,
                        y,
                        z,
                        meta: Meta {
                            family: "needle",
                            position: format!("a = {a:e}, b = {b}: {pname}"),
                            z_over_size: z / a,
                            aspect: b / a,
                        },
                    });
                }
            }
        }
    }
    let tall: &[(f64, f64)] = if quick {
        &[(1.0, 1e14)]
    } else {
        &[(1.0, 1e8), (1.0, 1e14), (100.0, 1e12)]
    };
    for &(a, b) in tall {
        for (pname, x, y) in [
            ("tall: beside the tip", a + 2.0, b - 0.5),
            ("tall: beyond the tip", a - 0.5, b + 1.0),
            ("tall: beside the middle", a + 1.0, b / 2.0),
            ("tall: beyond the wide end", 0.5 * a, -1.0),
        ] {
            for z in [1.0, 1e-6] {
                out.push(HCase {
                    a,
                    b,
                    x,
                    y,
                    z,
                    meta: Meta {
                        family: "needle",
                        position: format!("a = {a}, b = {b:e}: {pname}"),
                        z_over_size: z / b,
                        aspect: a / b,
                    },
                });
            }
        }
    }
}

#[derive(Clone, Debug)]
pub struct Li2Case {
    pub re: f64,
    pub im: f64,
    pub meta: Meta,
}

impl Li2Case {
    pub fn inputs(&self) -> Value {
        json!({"family": self.meta.family, "position": self.meta.position, "re": self.re, "im": self.im})
    }
}

/// The Li₂ grid.
pub fn li2_cases(quick: bool) -> Vec<Li2Case> {
    let mut out = Vec::new();
    let mut push = |family: &'static str, position: String, re: f64, im: f64| {
        out.push(Li2Case {
            re,
            im,
            meta: Meta {
                family,
                position,
                z_over_size: re.hypot(im),
                aspect: 1.0,
            },
        })
    };
    let pd = if quick { 0.5 } else { 1.0 };
    let rays = [
        0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0, -60.0, -90.0, -150.0,
    ];
    for deg in rays {
        let th = f64::to_radians(deg);
        for r in logspace(-8.0, 8.0, pd) {
            push("ray", format!("arg {deg}°"), r * th.cos(), r * th.sin());
        }
    }
    let n_th = if quick { 8 } else { 24 };
    for k in 0..n_th {
        let th = std::f64::consts::TAU * k as f64 / n_th as f64;
        for d in [-1e-3, -1e-9, 0.0, 1e-9, 1e-3] {
            let r = 1.0 + d;
            push(
                "unit circle",
                format!("|z| = 1{d:+e}"),
                r * th.cos(),
                r * th.sin(),
            );
        }
    }
    let e3 = (0.5, 3f64.sqrt() / 2.0);
    for (fam, c) in [("near z = 1", (1.0, 0.0)), ("near e^{iπ/3}", e3)] {
        for d in [1e-14, 1e-10, 1e-6, 1e-3, 0.1] {
            for k in 0..8 {
                let ph = std::f64::consts::TAU * k as f64 / 8.0;
                push(
                    fam,
                    format!("δ = {d:e}"),
                    c.0 + d * ph.cos(),
                    c.1 + d * ph.sin(),
                );
            }
        }
    }
    push("near z = 1", "z = 1".into(), 1.0, 0.0);
    push("near e^{iπ/3}", "z = e^{iπ/3}".into(), e3.0, e3.1);
    out
}

pub type V = [f64; 3];

#[derive(Clone, Debug)]
pub struct CollocCase {
    pub p: V,
    pub np: V,
    pub tri: [V; 3],
    pub nq: V,
    pub meta: Meta,
}

impl CollocCase {
    pub fn inputs(&self) -> Value {
        json!({"family": self.meta.family, "position": self.meta.position,
               "p": self.p, "np": self.np, "tri": self.tri, "nq": self.nq})
    }
}

/// Triangles in the plane z = 0 (normal +e₃), diameter ≈ 1.
pub fn colloc_triangles() -> Vec<(&'static str, [V; 3], f64)> {
    vec![
        (
            "acute",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 0.8, 0.0]],
            0.8,
        ),
        // right angle at (1,0): the foot of the altitude is an end point (type D)
        (
            "right (type D)",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.6, 0.0]],
            0.6,
        ),
        // foot of the altitude 1e-12 from an end point: a piece of width 1e-12 (type A/C edge)
        (
            "nearly right",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0 - 1e-12, 0.6, 0.0]],
            0.6,
        ),
        (
            "obtuse",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.4, 0.3, 0.0]],
            0.3,
        ),
        (
            "thin 1e-4",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-4, 0.0]],
            1e-4,
        ),
        (
            "thin 1e-8",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-8, 0.0]],
            1e-8,
        ),
    ]
}

/// Families "near-plane outside" and "rotated near-plane outside": p's foot at in-plane
/// distance d = 1e-12 … 1e-3 just outside each edge and each vertex of Δ ([`outside_feet`]),
/// at heights z = 1e-14 … 1e-4, facing and tilted normals, on the unit right triangle and the
/// thin 1e-4 triangle (where the signed parts of Lambert's decomposition about the foot cancel
/// as (d/z)²). The rotated family turns both triangles in their plane (by 0.5 and 2 rad about
/// the origin, vertices rounded to f64; the normal stays e₃, so heights are exact), so that no
/// edge lies on an axis: the graded cells and edge tails follow the edges' directions there.
fn near_plane_outside(quick: bool, out: &mut Vec<CollocCase>) {
    let ds: &[f64] = if quick {
        &[1e-12, 1e-8, 1e-4]
    } else {
        &[1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3]
    };
    let zs: &[f64] = if quick {
        &[1e-14, 1e-10, 1e-6]
    } else {
        &[1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4]
    };
    let tris: [(&str, [[f64; 2]; 3], f64); 2] = [
        ("unit right", [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], 1.0),
        ("thin 1e-4", [[0.0, 0.0], [1.0, 0.0], [0.5, 1e-4]], 1e-4),
    ];
    tilted_plane_outside(quick, ds, zs, &tris, out);
    for (family, angle) in [
        ("near-plane outside", 0.0),
        ("rotated near-plane outside", 0.5),
    ] {
        for (ti, (tname, t0, width)) in tris.into_iter().enumerate() {
            let th = if angle == 0.0 {
                0.0
            } else {
                angle + 1.5 * ti as f64
            };
            let (c, s) = (th.cos(), th.sin());
            let t = t0.map(|q| {
                if th == 0.0 {
                    q
                } else {
                    [c * q[0] - s * q[1], s * q[0] + c * q[1]]
                }
            });
            let tri = t.map(|q| [q[0], q[1], 0.0]);
            let tlabel = if th == 0.0 {
                tname.to_string()
            } else {
                format!("{tname} turned {th} rad")
            };
            for (k, (fname, b, o, side)) in outside_feet(t).into_iter().enumerate() {
                // --quick: every edge, and the feet at vertex 0 (the small angle of the thin
                // triangle); the rotated family only the edges and vertex 0's bisector
                if quick && !(k < 4 || (angle == 0.0 && k < 6)) {
                    continue;
                }
                for &d in ds {
                    for &z in zs {
                        for np in [[0.0, 0.0, -1.0], unit([0.5, 0.2, -1.0])] {
                            out.push(CollocCase {
                                p: [
                                    b[0] + d * o[0] + 1e-3 * d * side[0],
                                    b[1] + d * o[1] + 1e-3 * d * side[1],
                                    z,
                                ],
                                np,
                                tri,
                                nq: [0.0, 0.0, 1.0],
                                meta: Meta {
                                    family,
                                    position: format!(
                                        "{tlabel}: {fname}, d = {d:e}, {}",
                                        if np[0] == 0.0 { "facing" } else { "tilted" }
                                    ),
                                    z_over_size: z,
                                    aspect: width,
                                },
                            });
                        }
                    }
                }
            }
        }
    }
}

/// Family "tilted-plane outside": the feet of [`near_plane_outside`] (edges' midpoints and
/// vertices' bisectors) with the whole configuration (triangle, p, n_p) turned in 3-D by 0.7
/// rad about (1, 2, 3)/√14, so that Δ's plane is no coordinate plane: n_q is the rounded unit
/// normal and every coordinate is rounded, so p's height is known only to ~ε·|p|, and at
/// small heights the bound is the input sensitivity (which the sweep measures).
fn tilted_plane_outside(
    quick: bool,
    ds: &[f64],
    zs: &[f64],
    tris: &[(&str, [[f64; 2]; 3], f64); 2],
    out: &mut Vec<CollocCase>,
) {
    let (c, s) = (0.7f64.cos(), 0.7f64.sin());
    let k = unit([1.0, 2.0, 3.0]);
    // Rodrigues: R v = v cos + (k × v) sin + k (k·v)(1 − cos)
    let rot = |v: V| -> V {
        let kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
        let kx = [
            k[1] * v[2] - k[2] * v[1],
            k[2] * v[0] - k[0] * v[2],
            k[0] * v[1] - k[1] * v[0],
        ];
        [0, 1, 2].map(|i| v[i] * c + kx[i] * s + k[i] * kv * (1.0 - c))
    };
    for (tname, t, width) in tris {
        let tri = t.map(|q| rot([q[0], q[1], 0.0]));
        let nq = unit(rot([0.0, 0.0, 1.0]));
        for (fi, (fname, b, o, _)) in outside_feet(*t).into_iter().enumerate() {
            // edges' midpoints and vertices' bisectors (--quick: edge 0 and vertex 0)
            let keep = if quick {
                fi == 0 || fi == 3
            } else {
                fi < 3 || (fi - 3) % 3 == 0
            };
            if !keep {
                continue;
            }
            for &d in ds {
                for &z in zs {
                    for np in [[0.0, 0.0, -1.0], unit([0.5, 0.2, -1.0])] {
                        out.push(CollocCase {
                            p: rot([b[0] + d * o[0], b[1] + d * o[1], z]),
                            np: rot(np),
                            tri,
                            nq,
                            meta: Meta {
                                family: "tilted-plane outside",
                                position: format!(
                                    "{tname} in a tilted plane: {fname}, d = {d:e}, {}",
                                    if np[0] == 0.0 { "facing" } else { "tilted" }
                                ),
                                z_over_size: z,
                                aspect: *width,
                            },
                        });
                    }
                }
            }
        }
    }
}

fn unit(v: V) -> V {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

/// The collocation grid.
pub fn colloc_cases(quick: bool) -> Vec<CollocCase> {
    let hs = logspace(-14.0, 4.0, if quick { 1.0 / 3.0 } else { 1.0 });
    let mut out = Vec::new();
    let nq = [0.0, 0.0, 1.0];
    for (tname, t, width) in colloc_triangles() {
        let c = [
            (t[0][0] + t[1][0] + t[2][0]) / 3.0,
            (t[0][1] + t[1][1] + t[2][1]) / 3.0,
        ];
        let mid01 = [0.5, 0.0];
        let far = [10.0, 5.0];
        let ext = [1.5 + t[1][0], 0.0];
        let positions: [(&str, [f64; 2], V); 6] = [
            ("over centroid, facing", c, [0.0, 0.0, -1.0]),
            ("over centroid, tilted (clipped)", c, unit([1.0, 0.0, -0.3])),
            ("over edge midpoint, facing", mid01, [0.0, 0.0, -1.0]),
            (
                "over vertex (0,0), tilted",
                [0.0, 0.0],
                unit([0.5, 0.2, -1.0]),
            ),
            (
                "beside, grazing (value → 0)",
                [-0.5, 0.5 * width],
                [1.0, 0.0, 0.0],
            ),
            ("over edge extension, facing", ext, [0.0, 0.0, -1.0]),
        ];
        for (pname, xy, np) in positions {
            for &h in &hs {
                out.push(CollocCase {
                    p: [xy[0], xy[1], h],
                    np,
                    tri: t,
                    nq,
                    meta: Meta {
                        family: "height-scan",
                        position: format!("{tname}: {pname}"),
                        z_over_size: h,
                        aspect: width,
                    },
                });
            }
        }
        for &h in &[1e-6, 1.0] {
            out.push(CollocCase {
                p: [far[0], far[1], h],
                np: unit([-1.0, -0.5, 0.0]),
                tri: t,
                nq,
                meta: Meta {
                    family: "far",
                    position: format!("{tname}: far (10,5), grazing"),
                    z_over_size: h,
                    aspect: width,
                },
            });
        }
    }
    near_plane_outside(quick, &mut out);
    // offsets (triangle 1e6 sizes from the origin) and scales 1e±150, on the acute triangle
    let (_, t, _) = colloc_triangles()[0];
    let base: Vec<(&str, V, V)> = vec![
        (
            "over centroid, facing",
            [13.0 / 30.0, 0.8 / 3.0, 1e-3],
            [0.0, 0.0, -1.0],
        ),
        (
            "over centroid, facing",
            [13.0 / 30.0, 0.8 / 3.0, 1.0],
            [0.0, 0.0, -1.0],
        ),
        (
            "over centroid, tilted",
            [13.0 / 30.0, 0.8 / 3.0, 0.1],
            unit([1.0, 0.0, -0.3]),
        ),
        ("beside, grazing", [-0.5, 0.4, 1e-6], [1.0, 0.0, 0.0]),
    ];
    for (family, off, s) in [
        ("offset 1e6", [1e6, -7e5, 3e5], 1.0),
        ("scale 1e150", [0.0; 3], 1e150),
        ("scale 1e-150", [0.0; 3], 1e-150),
    ] {
        let tr = |v: V| [v[0] * s + off[0], v[1] * s + off[1], v[2] * s + off[2]];
        for (pname, p, np) in &base {
            out.push(CollocCase {
                p: tr(*p),
                np: *np,
                tri: [tr(t[0]), tr(t[1]), tr(t[2])],
                nq,
                meta: Meta {
                    family,
                    position: format!("acute: {pname}"),
                    z_over_size: p[2],
                    aspect: 0.8,
                },
            });
        }
    }
    out
}

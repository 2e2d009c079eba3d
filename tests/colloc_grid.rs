//! The collocation integral on the whole `radcol sweep` grid (src/verify/grid.rs) against an
//! independent route: Lambert's closed form for the point-to-polygon form factor,
//! ½ Σ_edges γ_e n_p·(unit normal of the plane through p and the edge), on the polygon
//! clipped by p's tangent plane, at 512 bits. Checks the f64 path to 1e-14 (relative, or
//! absolute 1e-15·π near 0) and the multiple-precision path to 1e-16 at 256, 384 and 512 bits
//! (it used to differ by 15 % between precisions over a vertex).

use radcol::collocation::{Triangle, clip_front, integral};
use radcol::geometry::{V3, cross, dot, lift, norm, sub, unit};
use radcol::precision::{Precision, Real};
use radcol::verify::grid::colloc_cases;
use rug::Float;

/// Lambert: I = −½ Σ γ_i n_p·unit(R_i × R_{i+1}), R_i = v_i − p (counter-clockwise about n_q).
fn lambert(p: &V3<Float>, np: &V3<Float>, poly: &[V3<Float>]) -> Float {
    let np = unit(np).unwrap();
    let mut s = Float::zero();
    for i in 0..poly.len() {
        let a = sub(&poly[i], p);
        let b = sub(&poly[(i + 1) % poly.len()], p);
        let c = cross(&a, &b);
        let cn = norm(&c);
        if cn.is_zero() {
            continue;
        }
        let gamma = Real::atan2(&cn, &dot(&a, &b));
        s += gamma * dot(&np, &c) / cn;
    }
    -s.ldexp(-1)
}

#[test]
fn sweep_grid_against_lambert() {
    let (mut worst_f64, mut worst_mp) = (0.0f64, 0.0f64);
    let mut n = 0;
    for c in colloc_cases(false) {
        let Ok(tri) = Triangle::with_normal(c.tri, &c.nq) else {
            continue;
        };
        let Ok(got) = integral(&c.p, &c.np, &tri) else {
            continue;
        };
        let want = {
            let _g = Precision::set(512);
            let v: Vec<V3<Float>> = c.tri.iter().map(lift).collect();
            let (p, np) = (lift::<Float>(&c.p), lift::<Float>(&unit(&c.np).unwrap()));
            let nq = lift::<Float>(&c.nq);
            if dot(&sub(&p, &v[0]), &nq) <= Float::zero() {
                Float::zero()
            } else {
                let mut poly = clip_front(&p, &np, &[v[0].clone(), v[1].clone(), v[2].clone()]);
                // counter-clockwise about n_q
                if poly.len() >= 3
                    && dot(
                        &cross(&sub(&poly[1], &poly[0]), &sub(&poly[2], &poly[0])),
                        &nq,
                    ) < Float::zero()
                {
                    poly.reverse();
                }
                lambert(&p, &np, &poly)
            }
        };
        let floor = Float::with_val(512, rug::float::Constant::Pi) / 10u32;
        let scale = want.clone().abs().max(&floor);
        let e = ((Float::with_val(512, got) - &want).abs() / &scale).to_f64();
        assert!(
            e <= 1e-14,
            "{} {}: f64 {got} vs Lambert {want:.20}: {e:.2e}",
            c.meta.position,
            c.meta.z_over_size
        );
        worst_f64 = worst_f64.max(e);
        for bits in [256, 384, 512] {
            let _g = Precision::set(bits);
            let t = Triangle::<Float>::with_normal(
                [lift(&c.tri[0]), lift(&c.tri[1]), lift(&c.tri[2])],
                &lift(&c.nq),
            )
            .unwrap();
            let m = integral(&lift::<Float>(&c.p), &lift(&c.np), &t).unwrap();
            let e = ((Float::with_val(512, &m) - &want).abs() / &scale).to_f64();
            assert!(
                e <= 1e-16,
                "{} {} at {bits} bits: {e:.2e}",
                c.meta.position,
                c.meta.z_over_size
            );
            worst_mp = worst_mp.max(e);
        }
        n += 1;
    }
    eprintln!("{n} grid cases: worst f64 {worst_f64:.2e}, worst MP {worst_mp:.2e}");
    assert!(n > 690);
}

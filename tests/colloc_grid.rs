//! The collocation integral on the whole `radcol sweep` grid (src/verify/grid.rs) against an
//! independent route: Lambert's closed form for the point-to-polygon form factor,
//! ½ Σ_edges γ_e n_p·(unit normal of the plane through p and the edge), on the polygon
//! clipped by p's tangent plane, at 512 bits (`verify::lambert`, which shares no code with the
//! analytic routes but the clip). Checks the f64 path to 1e-14 (relative, or
//! absolute 1e-15·π near 0), or to 4× the input sensitivity where the integral is that
//! ill-conditioned, and the multiple-precision path to 1e-16 at 256, 384 and 512 bits
//! (it used to differ by 15 % between precisions over a vertex).

use radcol::collocation::{Triangle, integral};
use radcol::geometry::{V3, lift, unit};
use radcol::precision::Precision;
use radcol::verify::grid::colloc_cases;
use radcol::verify::hunt::sensitivity;
use radcol::verify::lambert::lambert;
use radcol::verify::methods::{Case, Kernel};
use rug::Float;

#[test]
fn sweep_grid_against_lambert() {
    let (mut worst_f64, mut worst_mp) = (0.0f64, 0.0f64);
    let (mut n, mut by_sens) = (0, 0);
    // where a value misses 1e-14 (the turned families beside a vertex or edge, where one ulp
    // of an input coordinate moves the exact value by more than that), the bound is 4× the
    // integral's input sensitivity (verify::hunt::sensitivity: one ulp on each of the fifteen
    // input coordinates, 384 bits)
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
            lambert(&p, &np, &nq, &[v[0].clone(), v[1].clone(), v[2].clone()])
        };
        let floor = Float::with_val(512, rug::float::Constant::Pi) / 10u32;
        let scale = want.clone().abs().max(&floor);
        let e = ((Float::with_val(512, got) - &want).abs() / &scale).to_f64();
        if e <= 1e-14 {
            worst_f64 = worst_f64.max(e);
        } else {
            let sens = sensitivity(Kernel::Colloc, &Case::Colloc(c.clone()))
                .expect("the moved inputs have values");
            assert!(
                e <= 4.0 * sens,
                "{} {}: f64 {got} vs Lambert {want:.20}: {e:.2e}, input sensitivity {sens:.2e}",
                c.meta.position,
                c.meta.z_over_size
            );
            by_sens += 1;
        }
        for bits in [256, 384, 512] {
            let _g = Precision::set(bits);
            // the normal from the vertices at this precision, so that the triangle is the one
            // Lambert's formula integrates over (the grid's f64 n_q is perpendicular to the
            // turned triangles only to rounding, which moves p's height by ~1e-17: a relative
            // 1e-3 of z = 1e-14)
            let t = Triangle::<Float>::from_vertices([
                lift(&c.tri[0]),
                lift(&c.tri[1]),
                lift(&c.tri[2]),
            ])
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
    eprintln!(
        "{n} grid cases: worst f64 {worst_f64:.2e} where within 1e-14, {by_sens} within 4× their input sensitivity; worst MP {worst_mp:.2e}"
    );
    assert!(n > 4000);
}

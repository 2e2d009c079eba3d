//! Checked entry points of the Rust API: the same checks as the command line, in front of the
//! kernels (eq. (49)) and the collocation integral (eq. (84)). Each returns a finite value
//! inside the integral's range ([`super::bounds`]) or a typed [`Error`]; none panics, and the
//! work of each is bounded ([`super::limits`]).

use super::{Error, bounds, f64_input, h_indices, limits, mp_input};
use crate::collocation::{self, Phi, Triangle};
use crate::geometry::{dot, norm, sub};
use crate::kernels::{self, Form, Query};
use crate::precision::WorkBudget;
use rug::Float;

const H_NAMES: [&str; 5] = ["a", "b", "x", "y", "z"];

/// H_{m,n,p}(x, y, z) in f64 on the standard triangle with legs a, b (`q` = [a, b, x, y, z]).
pub fn h(m: u64, n: u64, p: u64, q: [f64; 5], form: Form) -> Result<f64, Error> {
    let (m, n, p) = h_indices(m, n, p)?;
    for (name, v) in H_NAMES.iter().zip(q) {
        f64_input(name, v)?;
    }
    let [a, b, x, y, z] = q;
    let budget = WorkBudget::set(limits::F64_FALLBACK_BITS);
    let v = kernels::h(m, n, p, &Query::new(a, b, x, y, z), form);
    if budget.exceeded() {
        return Err(over_budget(limits::F64_FALLBACK_BITS));
    }
    bounds::check_h_f64(m, n, p, q, v?)
}

fn over_budget(bits: u32) -> Error {
    Error::Budget {
        what: format!(
            "the closed forms cancel so much at this point that an accurate value needs more than {bits} bits of working precision"
        ),
    }
}

/// H_{m,n,p} in multiple precision: `q` holds the inputs at the caller's working precision
/// (held by a [`crate::precision::Precision`] guard, checked by [`super::precision`]).
pub fn h_mp(m: u64, n: u64, p: u64, q: [Float; 5], form: Form) -> Result<Float, Error> {
    let (m, n, p) = h_indices(m, n, p)?;
    for (name, v) in H_NAMES.iter().zip(&q) {
        mp_input(name, v)?;
    }
    let [a, b, x, y, z] = &q;
    let cap = crate::precision::mp::bits() + limits::MP_GUARD_BITS;
    let budget = WorkBudget::set(cap);
    let v = kernels::h(
        m,
        n,
        p,
        &Query::new(a.clone(), b.clone(), x.clone(), y.clone(), z.clone()),
        form,
    );
    if budget.exceeded() {
        return Err(over_budget(cap));
    }
    let v = v?;
    bounds::check_h(m, n, p, [a, b, x, y, z], &v)?;
    Ok(v)
}

/// The collocation integral ∫_Δ G φ dS at p with normal `np` over the triangle `tri` (normal
/// by the right-hand rule of its vertex order), φ = 1 without `f`, else 1 value (a constant),
/// 3 (linear: at the vertices) or 6 (quadratic: vertices, then midpoints of edges 01, 12, 20).
pub fn collocation(
    p: [f64; 3],
    np: [f64; 3],
    tri: [[f64; 3]; 3],
    f: Option<&[f64]>,
) -> Result<f64, Error> {
    for (name, v) in [("p", &p), ("np", &np)] {
        if v.iter().any(|c| !c.is_finite()) {
            return Err(Error::field(
                name,
                "every coordinate must be a finite number",
            ));
        }
    }
    if tri.iter().flatten().any(|c| !c.is_finite()) {
        return Err(Error::field(
            "tri",
            "every coordinate must be a finite number",
        ));
    }
    if let Some(f) = f {
        if !matches!(f.len(), 1 | 3 | 6) {
            return Err(collocation::CollocationError::BadWeights { len: f.len() }.into());
        }
        if f.iter().any(|v| !v.is_finite()) {
            return Err(Error::field("f", "every weight must be a finite number"));
        }
    }
    let t = Triangle::from_vertices(tri)?;
    let budget = WorkBudget::set(limits::F64_FALLBACK_BITS);
    let base = collocation::integral(&p, &np, &t);
    if budget.exceeded() {
        return Err(over_budget(limits::F64_FALLBACK_BITS));
    }
    let base = base?;
    let size = (0..3)
        .map(|k| norm(&sub(&t.v[(k + 1) % 3], &t.v[k])))
        .fold(0.0, f64::max);
    let rel_height = (dot(&sub(&p, &t.v[0]), &t.n) / size).abs();
    let wmax = bounds::weight_bound(f);
    bounds::check_collocation(base, base, 1.0, rel_height)?;
    let value = match f {
        None => base,
        Some(f) if f.len() == 1 => base * f[0],
        Some(f) => {
            let v = collocation::weighted(&p, &np, &t, &Phi::from_values(f)?);
            if budget.exceeded() {
                return Err(over_budget(limits::F64_FALLBACK_BITS));
            }
            v?
        }
    };
    bounds::check_collocation(value, base, wmax, rel_height)
}

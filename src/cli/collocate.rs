//! `radcol collocate --batch`: JSON lines in, JSON lines out, in order.
//!
//! Input: {"p":\[x,y,z\],"np":[…],"tri":[[…],[…],[…]],"f":[…]} — the triangle's normal is
//! (v₁−v₀)×(v₂−v₀) normalised; `f` is optional: absent = 1 (analytic), 3 values = linear φ
//! (at v₀, v₁, v₂), 6 values = quadratic φ (v₀, v₁, v₂, then the midpoints of v₀v₁, v₁v₂,
//! v₂v₀). Linear and quadratic weights take the constant part analytically and the rest by
//! adaptive Gauss quadrature (the closed-form linear-weighted integrals of
//! `collocation::linear` serve the degree-1 assembly; a quadratic φ needs degree-3 moments).
//! Output: {"value": \<number>} or {"error": "\<message>"}.

use crate::collocation::{self, Phi, Triangle};
use serde::Deserialize;
use std::io::{BufRead, Write};

#[derive(Deserialize)]
struct Line {
    p: [f64; 3],
    np: [f64; 3],
    tri: [[f64; 3]; 3],
    #[serde(default)]
    f: Option<Vec<f64>>,
}

fn eval(line: &str) -> Result<f64, String> {
    let l: Line = serde_json::from_str(line).map_err(|e| format!("bad input: {e}"))?;
    let tri = Triangle::from_vertices(l.tri).map_err(|e| e.to_string())?;
    let phi = match &l.f {
        None => Phi::One,
        Some(f) if f.len() == 1 => {
            return collocation::integral(&l.p, &l.np, &tri)
                .map(|v| v * f[0])
                .map_err(|e| e.to_string());
        }
        Some(f) => Phi::from_values(f).map_err(|e| e.to_string())?,
    };
    collocation::weighted(&l.p, &l.np, &tri, &phi).map_err(|e| e.to_string())
}

pub fn run_batch<R: BufRead, W: Write>(input: R, mut out: W) -> std::io::Result<()> {
    for line in input.lines() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let v = match eval(&line) {
            Ok(v) if v.is_finite() => serde_json::json!({ "value": v }),
            Ok(v) => serde_json::json!({ "error": format!("non-finite result {v}") }),
            Err(e) => serde_json::json!({ "error": e }),
        };
        writeln!(out, "{v}")?;
    }
    out.flush()
}

//! `radcol plan`: what a scene's collocation system needs and what radcol leaves out
//! (pair classes, visibility work, kernels), as text or JSON.

use crate::radiosity::plan::plan_degree;
use crate::radiosity::scene::Scene;
use std::fmt::Write as _;

/// The mesh.k that gives `n` elements: n = n₁ k² with n₁ the element count at k = 1.
pub fn k_for_n(scene: &Scene, n: usize) -> Result<usize, String> {
    let mut s1 = scene.clone();
    s1.mesh.k = 1;
    let n1 = s1.mesh().map_err(|e| e.to_string())?.elements.len();
    let k = ((n as f64 / n1 as f64).sqrt()).round() as usize;
    if k == 0 || n1 * k * k != n {
        let options: Vec<String> = (1..=6).map(|k| (n1 * k * k).to_string()).collect();
        return Err(format!(
            "--n {n}: this scene meshes into {n1}·k² elements ({}, …)",
            options.join(", ")
        ));
    }
    Ok(k)
}

#[allow(clippy::too_many_arguments)]
pub fn run(
    scene_arg: &str,
    n: Option<usize>,
    k: Option<usize>,
    degree: u32,
    discontinuity: bool,
    no_visibility: bool,
    json: bool,
) -> i32 {
    let scene = match super::scene::load(scene_arg, k, discontinuity) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("radcol plan: {e}");
            return 2;
        }
    };
    let mut scene = scene;
    if let Some(n) = n {
        match k_for_n(&scene, n) {
            Ok(k) => scene.mesh.k = k,
            Err(e) => {
                eprintln!("radcol plan: {e}");
                return 2;
            }
        }
    }
    if degree > 1 {
        eprintln!("radcol plan: --degree {degree}: radcol has degrees 0 and 1");
        return 2;
    }
    let ms = match scene.mesh() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("radcol plan: {scene_arg}: {e}");
            return 2;
        }
    };
    let p = plan_degree(&ms, !no_visibility, degree);
    if json {
        let text = serde_json::to_string(&p).expect("plan serialises");
        return crate::validate::files::print_exit("plan", &format!("{text}\n"));
    }
    let mut text = String::new();
    let _ = writeln!(
        text,
        "scene: {} (degree {}, mesh k = {})",
        p.scene, p.degree, scene.mesh.k
    );
    let _ = writeln!(
        text,
        "elements: {}   nodes: {}   ordered node–element pairs (i ≠ j): {}",
        p.elements, p.nodes, p.pairs
    );
    let pct = |c: usize| 100.0 * c as f64 / p.pairs.max(1) as f64;
    let rows = [
        ("coplanar (zero)", p.coplanar),
        ("facing away (zero)", p.facing_away),
        ("unoccluded (no visibility work)", p.unoccluded),
        ("need visibility", p.needs_visibility),
        ("  fully visible", p.fully_visible),
        ("  fully hidden (zero)", p.fully_hidden),
        ("  partially visible", p.partial),
        ("evaluated by far-field Gauss rule", p.far_field),
        ("evaluated in closed form", p.closed_form),
    ];
    for (name, c) in rows {
        let _ = writeln!(text, "  {name:<36} {c:>10}  {:>6.2} %", pct(c));
    }
    let _ = writeln!(
        text,
        "kernels: {}",
        if p.kernels.is_empty() {
            "none".to_string()
        } else {
            p.kernels.join(", ")
        }
    );
    let _ = writeln!(text, "occluders checked: {}", p.occluders);
    let _ = writeln!(text, "left out:");
    for l in &p.left_out {
        let _ = writeln!(text, "  - {l}");
    }
    let _ = writeln!(text, "planned in {:.3} s", p.seconds);
    crate::validate::files::print_exit("plan", &text)
}

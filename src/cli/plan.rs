//! `radcol plan`: what a scene's collocation system needs and what radcol leaves out
//! (pair classes, visibility work, kernels), as text or JSON.

use super::flags::SceneSetup;
use crate::radiosity::plan::plan_degree;
use std::fmt::Write as _;

pub fn run(setup: &SceneSetup, json: bool) -> i32 {
    let scene_arg = &setup.scene;
    let scene = match setup.load() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("radcol plan: {e}");
            return e.code;
        }
    };
    let ms = match scene.mesh() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("radcol plan: {scene_arg}: {e}");
            return 2;
        }
    };
    let p = plan_degree(&ms, !setup.no_visibility, setup.degree);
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

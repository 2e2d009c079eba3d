//! `radcol viewfactors SCENE`: the surface-to-surface view-factor matrix of a scene, with
//! occlusion by its other surfaces (see [`crate::viewfactor::matrix`] for how), and its
//! reciprocity and closure.
//!
//! Output: a table (default); `--json`: {"surfaces": \[names\], "area": [...], "F": [[...]],
//! "closure": [Σ_j F_ij], "reciprocity": max |A_i F_ij − A_j F_ji| / max A_i F_ij,
//! "occluded": [{"i", "j", "error"}]}; `--csv`: a header of names, one row per surface.

use crate::viewfactor::matrix::matrix;
use serde_json::json;

pub fn run(scene_arg: &str, json_out: bool, csv: bool, no_visibility: bool, threads: usize) -> i32 {
    let scene = match super::flags::scene(scene_arg, Default::default(), false) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("radcol viewfactors: {e}");
            return e.code;
        }
    };
    let polys = match scene.validate() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("radcol viewfactors: {scene_arg}: {e}");
            return 2;
        }
    };
    let m = match crate::radiosity::with_threads(threads, || matrix(&polys, !no_visibility)) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("radcol viewfactors: {scene_arg}: {e}");
            return 2;
        }
    };
    let closure = m.closure();
    let recip = m.reciprocity();
    if json_out {
        let occ: Vec<_> = m
            .occluded
            .iter()
            .map(|(i, j, e)| json!({"i": i, "j": j, "error": e}))
            .collect();
        println!(
            "{}",
            json!({
                "surfaces": m.names,
                "area": m.areas,
                "F": m.f,
                "closure": closure,
                "reciprocity": recip,
                "occluded": occ,
            })
        );
    } else if csv {
        let esc = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
        let head: Vec<String> = m.names.iter().map(|s| esc(s)).collect();
        println!("from,{}", head.join(","));
        for (i, row) in m.f.iter().enumerate() {
            let vals: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
            println!("{},{}", esc(&m.names[i]), vals.join(","));
        }
    } else {
        let w = m.names.iter().map(|s| s.len()).max().unwrap_or(4).max(4);
        print!("{:w$}", "F");
        for s in &m.names {
            print!("  {s:>20}");
        }
        println!("  {:>20}", "Σ_j F_ij");
        for (i, row) in m.f.iter().enumerate() {
            print!("{:w$}", m.names[i]);
            for v in row {
                print!("  {v:>20.17}");
            }
            println!("  {:>20.17}", closure[i]);
        }
        println!("reciprocity: max |A_i F_ij − A_j F_ji| / max A_i F_ij = {recip:.2e}");
        if m.occluded.is_empty() {
            println!("occlusion: none (every pair by the exact closed form)");
        } else {
            let worst = m.occluded.iter().map(|o| o.2).fold(0.0, f64::max);
            println!(
                "occlusion: {} pairs by exact visible parts and adaptive emitter quadrature (estimated error ≤ {worst:.1e})",
                m.occluded.len()
            );
        }
    }
    0
}

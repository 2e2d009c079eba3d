//! `radcol scene`: print a built-in scene (the paper's models 1–3, docs/conventions.md §4) as a scene file,
//! and the shared loader that `radcol plan` and `radcol solve` use for their scene argument
//! (a model number or a JSON file).

use crate::paper::models::builtin;
use crate::radiosity::scene::Scene;

/// A model number (`1`, `2`, `3`, also `model3`), a path to a scene file, or a mesh file
/// (.obj, .stl, .ply: read by [`crate::import`] with ρ and emission from its materials or 0). `k` overrides the
/// file's mesh.k; `discontinuity` asks for model 3's discontinuity meshing.
pub fn load(arg: &str, k: Option<usize>, discontinuity: bool) -> Result<Scene, String> {
    let model = arg.strip_prefix("model").unwrap_or(arg).parse::<u32>().ok();
    let mut scene = match model {
        Some(m) => {
            if discontinuity && m != 3 {
                return Err("--discontinuity applies to model 3 only".into());
            }
            builtin(m, 1, discontinuity)
                .ok_or_else(|| format!("there is no built-in model {m} (1, 2 or 3)"))?
        }
        None => {
            if discontinuity {
                return Err(
                    "--discontinuity applies to model 3; a scene file states its cuts in mesh.cuts"
                        .into(),
                );
            }
            if crate::import::is_mesh_path(arg) {
                let im = crate::import::import_file(
                    std::path::Path::new(arg),
                    &crate::import::Options::default(),
                )
                .map_err(|e| e.to_string())?;
                if im.dropped > 0 {
                    eprintln!("radcol: {arg}: {} degenerate faces dropped", im.dropped);
                }
                im.scene
            } else {
                let text = std::fs::read_to_string(arg)
                    .map_err(|e| format!("cannot read scene file '{arg}': {e}"))?;
                Scene::from_json(&text).map_err(|e| format!("{arg}: {e}"))?
            }
        }
    };
    if let Some(k) = k {
        scene.mesh.k = k;
    }
    Ok(scene)
}

/// Print model `model` as JSON, its mesh.k set by `size` (default 1).
pub fn run(model: u32, size: super::flags::MeshSize, discontinuity: bool) -> i32 {
    if discontinuity && model != 3 {
        eprintln!("radcol scene: --discontinuity applies to model 3 only");
        return 2;
    }
    match builtin(model, 1, discontinuity) {
        Some(mut s) => {
            if let Err(e) = size
                .apply(&mut s)
                .and_then(|()| s.validate().map(|_| ()).map_err(|e| e.to_string()))
            {
                eprintln!("radcol scene: {e}");
                return 2;
            }
            crate::validate::files::print_exit("scene", &format!("{}\n", s.to_json()))
        }
        None => {
            eprintln!("radcol scene: there is no built-in model {model} (1, 2 or 3)");
            2
        }
    }
}

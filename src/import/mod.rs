//! Mesh files as scenes: Wavefront OBJ (with its .mtl), STL (ASCII and binary) and PLY
//! (ASCII), read into radcol's scene format ([`crate::radiosity::scene::Scene`]).
//!
//! - Every face becomes one surface, named after its OBJ object/group (`group#k`, k counting
//!   the group's faces; `face#k` without a group, and for STL and PLY). A face that is not a
//!   planar convex polygon (to the scene format's tolerance) is fanned into triangles, each a
//!   surface; faces of zero area are dropped and counted ([`Imported::dropped`]).
//! - Orientation: a face's normal is the right-hand rule of its vertex order (OBJ, PLY, and
//!   STL's vertex order — its stored facet normal is ignored, as most writers fill it
//!   carelessly); it must point into the room. [`Options::flip`] reverses every face.
//! - ρ and emission: [`Options::rho`] and [`Options::emission`] for every face, except that in
//!   an OBJ with materials, a face whose material (`usemtl`) has `Kd` gets ρ = mean of its
//!   three components and one with `Ke` gets emission = their mean (command-line values, when
//!   given, win).
//!
//! Errors name the file, the line and what is wrong ([`ImportError`]).

use crate::radiosity::scene::{MeshRule, Scene, Surface};
use std::collections::HashMap;
use std::fmt;
use std::path::Path;

/// How faces become surfaces.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// ρ for every face (overrides the material's Kd).
    pub rho: Option<f64>,
    /// Emission for every face (overrides the material's Ke).
    pub emission: Option<f64>,
    /// Reverse every face's vertex order (its normal).
    pub flip: bool,
}

/// The scene read from a mesh, and how many faces were dropped as degenerate.
#[derive(Clone, Debug)]
pub struct Imported {
    pub scene: Scene,
    pub dropped: usize,
}

/// Why a mesh file cannot be read.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportError {
    pub file: String,
    pub line: Option<usize>,
    pub message: String,
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for ImportError {}

/// The mesh formats radcol reads, by file extension.
pub fn is_mesh_path(path: &str) -> bool {
    let l = path.to_ascii_lowercase();
    l.ends_with(".obj") || l.ends_with(".stl") || l.ends_with(".ply")
}

/// A face before it becomes surfaces.
struct Face {
    group: String,
    vertices: Vec<[f64; 3]>,
    rho: Option<f64>,
    emission: Option<f64>,
}

/// Read a mesh file (format by extension).
pub fn import_file(path: &Path, opts: &Options) -> Result<Imported, ImportError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ImportError {
        file: file.clone(),
        line: None,
        message: format!("cannot read: {e}"),
    })?;
    let lower = file.to_ascii_lowercase();
    let format = ["obj", "stl", "ply"]
        .into_iter()
        .find(|x| lower.ends_with(&format!(".{x}")))
        .unwrap_or("");
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    import_bytes(&bytes, format, &file, &name, path.parent(), opts)
}

/// Read a mesh from bytes in `format` ("obj", "stl" or "ply"): `file` names it in errors,
/// `name` is the scene's name, `dir` is where an OBJ's material library is looked for.
pub fn import_bytes(
    bytes: &[u8],
    format: &str,
    file: &str,
    name: &str,
    dir: Option<&Path>,
    opts: &Options,
) -> Result<Imported, ImportError> {
    let err = |line: Option<usize>, message: String| ImportError {
        file: file.to_string(),
        line,
        message,
    };
    let faces = match format {
        "obj" => {
            let text = String::from_utf8_lossy(bytes);
            obj(&text, dir, &err)?
        }
        "stl" => stl(bytes, &err)?,
        "ply" => {
            let text = String::from_utf8_lossy(bytes);
            ply(&text, &err)?
        }
        _ => {
            return Err(err(
                None,
                "unknown mesh format (radcol reads .obj, .stl and .ply)".into(),
            ));
        }
    };
    if faces.is_empty() {
        return Err(err(None, "the file has no faces".into()));
    }
    Ok(to_scene(name.to_string(), faces, opts))
}

/// Faces → surfaces (see the module docs).
fn to_scene(name: String, faces: Vec<Face>, opts: &Options) -> Imported {
    let mut counts: HashMap<String, usize> = HashMap::new();
    let mut surfaces = Vec::new();
    let mut dropped = 0;
    for f in faces {
        let mut v = f.vertices;
        if opts.flip {
            v.reverse();
        }
        let rho = opts.rho.or(f.rho).unwrap_or(0.0);
        let emission = opts.emission.or(f.emission).unwrap_or(0.0);
        let group = if f.group.is_empty() {
            "face".to_string()
        } else {
            f.group
        };
        let mut push = |verts: Vec<[f64; 3]>, surfaces: &mut Vec<Surface>| {
            let c = counts.entry(group.clone()).or_insert(0);
            let s = Surface {
                name: format!("{group}#{c}"),
                vertices: verts,
                normal: None,
                rho,
                emission,
                k: None,
                h: None,
            };
            *c += 1;
            surfaces.push(s);
        };
        let whole = Surface {
            name: String::new(),
            vertices: v.clone(),
            normal: None,
            rho,
            emission,
            k: None,
            h: None,
        };
        if whole.validate(0).is_ok() {
            push(v, &mut surfaces);
            continue;
        }
        let mut any = false;
        for k in 1..v.len().saturating_sub(1) {
            let t = vec![v[0], v[k], v[k + 1]];
            let s = Surface {
                name: String::new(),
                vertices: t.clone(),
                normal: None,
                rho,
                emission,
                k: None,
                h: None,
            };
            if s.validate(0).is_ok() {
                push(t, &mut surfaces);
                any = true;
            }
        }
        if !any {
            dropped += 1;
        }
    }
    Imported {
        scene: Scene {
            name,
            surfaces,
            mesh: MeshRule::default(),
        },
        dropped,
    }
}

type ErrFn<'a> = dyn Fn(Option<usize>, String) -> ImportError + 'a;

fn parse_f(s: &str, line: usize, err: &ErrFn) -> Result<f64, ImportError> {
    let v: f64 = s
        .parse()
        .map_err(|_| err(Some(line), format!("'{s}' is not a number")))?;
    if !v.is_finite() {
        return Err(err(Some(line), format!("'{s}' is not a finite number")));
    }
    Ok(v)
}

/// Materials of an .mtl file: name → (mean Kd, mean Ke).
fn mtl(text: &str) -> HashMap<String, (Option<f64>, Option<f64>)> {
    let mut out: HashMap<String, (Option<f64>, Option<f64>)> = HashMap::new();
    let mut cur: Option<String> = None;
    for line in text.lines() {
        let mut it = line.split_whitespace();
        let Some(key) = it.next() else { continue };
        let mean = |it: std::str::SplitWhitespace| {
            let v: Vec<f64> = it.filter_map(|s| s.parse().ok()).collect();
            (!v.is_empty() && v.iter().all(|x| x.is_finite()))
                .then(|| v.iter().take(3).sum::<f64>() / v.len().min(3) as f64)
        };
        match key {
            "newmtl" => {
                let n = it.collect::<Vec<_>>().join(" ");
                out.entry(n.clone()).or_default();
                cur = Some(n);
            }
            "Kd" => {
                if let Some(c) = &cur {
                    out.entry(c.clone()).or_default().0 = mean(it);
                }
            }
            "Ke" => {
                if let Some(c) = &cur {
                    out.entry(c.clone()).or_default().1 = mean(it);
                }
            }
            _ => {}
        }
    }
    out
}

fn obj(text: &str, dir: Option<&Path>, err: &ErrFn) -> Result<Vec<Face>, ImportError> {
    let mut verts: Vec<[f64; 3]> = Vec::new();
    let mut faces = Vec::new();
    let mut group = String::new();
    let mut materials: HashMap<String, (Option<f64>, Option<f64>)> = HashMap::new();
    let mut material: (Option<f64>, Option<f64>) = (None, None);
    for (i, line) in text.lines().enumerate() {
        let ln = i + 1;
        let line = line.split('#').next().unwrap_or("");
        let mut it = line.split_whitespace();
        let Some(key) = it.next() else { continue };
        match key {
            "v" => {
                let c: Vec<&str> = it.collect();
                if c.len() < 3 {
                    return Err(err(Some(ln), "a vertex needs x, y and z".into()));
                }
                verts.push([
                    parse_f(c[0], ln, err)?,
                    parse_f(c[1], ln, err)?,
                    parse_f(c[2], ln, err)?,
                ]);
            }
            "o" | "g" => {
                group = it.collect::<Vec<_>>().join(" ");
            }
            "mtllib" => {
                for name in it {
                    let p = dir.map(|d| d.join(name)).unwrap_or_else(|| name.into());
                    if let Ok(t) = std::fs::read_to_string(&p) {
                        materials.extend(mtl(&t));
                    } else {
                        eprintln!(
                            "radcol import: material library {} not found; ρ and emission from the command line",
                            p.display()
                        );
                    }
                }
            }
            "usemtl" => {
                let n = it.collect::<Vec<_>>().join(" ");
                material = materials.get(&n).copied().unwrap_or((None, None));
            }
            "f" => {
                let mut v = Vec::new();
                for tok in it {
                    let idx = tok.split('/').next().unwrap_or("");
                    let k: i64 = idx
                        .parse()
                        .map_err(|_| err(Some(ln), format!("'{tok}' is not a vertex index")))?;
                    let n = verts.len() as i64;
                    let j = if k > 0 { k - 1 } else { n + k };
                    if k == 0 || j < 0 || j >= n {
                        return Err(err(
                            Some(ln),
                            format!("vertex index {k} out of range (1..={n} or negative)"),
                        ));
                    }
                    v.push(verts[j as usize]);
                }
                if v.len() < 3 {
                    return Err(err(Some(ln), "a face needs at least 3 vertices".into()));
                }
                faces.push(Face {
                    group: group.clone(),
                    vertices: v,
                    rho: material.0,
                    emission: material.1,
                });
            }
            _ => {}
        }
    }
    Ok(faces)
}

fn stl(bytes: &[u8], err: &ErrFn) -> Result<Vec<Face>, ImportError> {
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(512)]).to_string();
    let binary_len = if bytes.len() >= 84 {
        Some(84 + 50 * u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize)
    } else {
        None
    };
    let looks_ascii = head.trim_start().starts_with("solid") && head.contains("facet");
    if !looks_ascii || binary_len == Some(bytes.len()) {
        let Some(n) = binary_len else {
            return Err(err(None, "too short for a binary STL".into()));
        };
        if n != bytes.len() {
            return Err(err(
                None,
                format!(
                    "binary STL of {} triangles should be {n} bytes, is {}",
                    (n - 84) / 50,
                    bytes.len()
                ),
            ));
        }
        let f = |o: usize| {
            f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]) as f64
        };
        let mut faces = Vec::new();
        for t in 0..(n - 84) / 50 {
            let o = 84 + 50 * t + 12;
            let v: Vec<[f64; 3]> = (0..3)
                .map(|k| [f(o + 12 * k), f(o + 12 * k + 4), f(o + 12 * k + 8)])
                .collect();
            if v.iter().flatten().any(|c| !c.is_finite()) {
                return Err(err(
                    None,
                    format!("triangle {t} has a non-finite coordinate"),
                ));
            }
            faces.push(Face {
                group: String::new(),
                vertices: v,
                rho: None,
                emission: None,
            });
        }
        return Ok(faces);
    }
    let text = String::from_utf8_lossy(bytes);
    let mut faces = Vec::new();
    let mut cur: Vec<[f64; 3]> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let ln = i + 1;
        let mut it = line.split_whitespace();
        match it.next() {
            Some("vertex") => {
                let c: Vec<&str> = it.collect();
                if c.len() < 3 {
                    return Err(err(Some(ln), "a vertex needs x, y and z".into()));
                }
                cur.push([
                    parse_f(c[0], ln, err)?,
                    parse_f(c[1], ln, err)?,
                    parse_f(c[2], ln, err)?,
                ]);
            }
            Some("endloop") => {
                if cur.len() < 3 {
                    return Err(err(Some(ln), "a facet needs at least 3 vertices".into()));
                }
                faces.push(Face {
                    group: String::new(),
                    vertices: std::mem::take(&mut cur),
                    rho: None,
                    emission: None,
                });
            }
            _ => {}
        }
    }
    Ok(faces)
}

fn ply(text: &str, err: &ErrFn) -> Result<Vec<Face>, ImportError> {
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, l)) if l.trim() == "ply" => {}
        _ => return Err(err(Some(1), "not a PLY file (no 'ply' line)".into())),
    }
    let mut n_vert = 0usize;
    let mut n_face = 0usize;
    let mut vprops: Vec<String> = Vec::new();
    let mut in_vertex = false;
    for (i, l) in lines.by_ref() {
        let t: Vec<&str> = l.split_whitespace().collect();
        match t.as_slice() {
            ["format", f, ..] if *f != "ascii" => {
                return Err(err(
                    Some(i + 1),
                    format!("PLY format '{f}': radcol reads ASCII PLY only"),
                ));
            }
            ["element", "vertex", n] => {
                n_vert = n
                    .parse()
                    .map_err(|_| err(Some(i + 1), "bad vertex count".into()))?;
                in_vertex = true;
            }
            ["element", "face", n] => {
                n_face = n
                    .parse()
                    .map_err(|_| err(Some(i + 1), "bad face count".into()))?;
                in_vertex = false;
            }
            ["element", ..] => in_vertex = false,
            ["property", .., name] if in_vertex => vprops.push(name.to_string()),
            ["end_header"] => break,
            _ => {}
        }
    }
    let pos = |name: &str| vprops.iter().position(|p| p == name);
    let (Some(ix), Some(iy), Some(iz)) = (pos("x"), pos("y"), pos("z")) else {
        return Err(err(
            None,
            "the vertex element has no x, y, z properties".into(),
        ));
    };
    let mut verts = Vec::with_capacity(n_vert);
    let mut faces = Vec::with_capacity(n_face);
    for (i, l) in lines {
        let ln = i + 1;
        let t: Vec<&str> = l.split_whitespace().collect();
        if t.is_empty() {
            continue;
        }
        if verts.len() < n_vert {
            if t.len() < vprops.len() {
                return Err(err(Some(ln), "a vertex line has too few values".into()));
            }
            verts.push([
                parse_f(t[ix], ln, err)?,
                parse_f(t[iy], ln, err)?,
                parse_f(t[iz], ln, err)?,
            ]);
        } else if faces.len() < n_face {
            let k: usize = t[0]
                .parse()
                .map_err(|_| err(Some(ln), "a face line starts with its vertex count".into()))?;
            if k < 3 || t.len() < k + 1 {
                return Err(err(
                    Some(ln),
                    "a face needs at least 3 vertex indices".into(),
                ));
            }
            let mut v = Vec::with_capacity(k);
            for s in &t[1..=k] {
                let j: usize = s
                    .parse()
                    .map_err(|_| err(Some(ln), format!("'{s}' is not a vertex index")))?;
                if j >= verts.len() {
                    return Err(err(Some(ln), format!("vertex index {j} out of range")));
                }
                v.push(verts[j]);
            }
            faces.push(Face {
                group: String::new(),
                vertices: v,
                rho: None,
                emission: None,
            });
        }
    }
    if verts.len() < n_vert || faces.len() < n_face {
        return Err(err(
            None,
            format!(
                "the header promises {n_vert} vertices and {n_face} faces, the file has {} and {}",
                verts.len(),
                faces.len()
            ),
        ));
    }
    Ok(faces)
}

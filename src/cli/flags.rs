//! What the subcommands share on the command line, so that a flag means the same thing
//! everywhere: `--threads`, the mesh size (`--n` elements or `--k` cells per side), the
//! scene argument (a model number, a scene or mesh file, or `-` for standard input), the exit
//! codes each command's `--help` ends with, and the flag names in `eval h`'s errors.
//!
//! The one name clash the command line had, `--n` as an element count (plan, assemble) and as
//! the exponent of η in `eval h`, is resolved in favour of the element count: `--n` is an
//! element count wherever it appears, and H_{m,n,p}'s exponents are `eval h --moment M,N`
//! (the weight ξ^M η^N is the (M, N) moment of the kernel; JSON batch lines keep the paper's
//! field names "m", "n", "p").

use crate::radiosity::scene::Scene;
use crate::validate::{Error, exit};
use clap::Args;

/// `--threads`, shared by every command whose work runs in parallel.
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct Threads {
    /// Worker threads: 0 (the default) = all cores (or RAYON_NUM_THREADS when set), at most
    /// 1024. The numbers printed do not depend on it (each value is computed by one thread in
    /// the same order; sums are taken serially); timings do.
    #[arg(long, default_value_t = 0, value_name = "T", value_parser = parse_threads)]
    pub threads: usize,
}

fn parse_threads(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(t) if t <= 1024 => Ok(t),
        Ok(t) => Err(format!("{t} threads: at most 1024 (0 = all cores)")),
        Err(_) => Err(format!(
            "'{s}' is not a whole number of threads (0 = all cores)"
        )),
    }
}

/// The mesh size, shared by `plan`, `solve` and `assemble`: an element count or cells per
/// side (one of the two).
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct MeshSize {
    /// Number of elements: sets the scene's mesh.k to the k that meshes it into exactly N
    /// triangles (models 1 and 2: N = 4k²; model 3: 8k²; surfaces with their own "k" or "h"
    /// keep it); an N that no k gives is refused with the counts that exist.
    #[arg(long, value_name = "N", conflicts_with = "k")]
    pub n: Option<usize>,
    /// Cells per side: every parallelogram surface becomes a k×k grid of cells cut into two
    /// triangles, every triangle k² triangles (sets mesh.k, 1 to 256; surfaces with their own
    /// "k" or "h" keep it).
    #[arg(long, value_name = "K")]
    pub k: Option<usize>,
}

impl MeshSize {
    /// Set `scene.mesh.k` from `--k` or `--n` (nothing when neither is given).
    pub fn apply(&self, scene: &mut Scene) -> Result<(), String> {
        if let Some(k) = self.k {
            let max = crate::radiosity::scene::MAX_K;
            if !(1..=max).contains(&k) {
                return Err(format!("--k {k}: must be between 1 and {max}"));
            }
            scene.mesh.k = k;
        }
        if let Some(n) = self.n {
            scene.mesh.k = k_for_n(scene, n)?;
        }
        Ok(())
    }
}

/// The scene a computing command works on and how it is meshed, shared by `plan` and `solve`
/// so that their flags are one definition: the SCENE argument, the mesh size, the collocation
/// degree, model 3's discontinuity meshing and `--no-visibility`.
#[derive(Args, Debug, Clone)]
pub struct SceneSetup {
    /// A model number (1, 2, 3), a scene file (JSON, see `radcol scene`), a mesh file
    /// (.obj, .stl, .ply) or - (a scene file on standard input).
    pub scene: String,
    #[command(flatten)]
    pub size: MeshSize,
    /// Collocation degree: 0 (piecewise constant, centroids) or 1 (piecewise linear, three
    /// Gauss nodes per triangle).
    #[arg(long, default_value_t = 0)]
    pub degree: u32,
    /// Model 3's discontinuity meshing (S4 cut at x = 240).
    #[arg(long)]
    pub discontinuity: bool,
    /// Treat every surface as transparent (V = 1).
    #[arg(long)]
    pub no_visibility: bool,
}

impl SceneSetup {
    /// The scene with the mesh size applied, after checking the degree (0 or 1).
    pub fn load(&self) -> Result<Scene, LoadError> {
        if self.degree > 1 {
            return Err(LoadError {
                code: exit::BAD_INPUT,
                message: format!("--degree {}: radcol has degrees 0 and 1", self.degree),
            });
        }
        scene(&self.scene, self.size, self.discontinuity)
    }
}

/// The global mesh.k that meshes `scene` into exactly `n` elements (the count grows with k;
/// surfaces with their own size do not change with it).
pub fn k_for_n(scene: &Scene, n: usize) -> Result<usize, String> {
    let mut s = scene.clone();
    let mut count = |k: usize| {
        s.mesh.k = k;
        s.element_count().map_err(|e| e.to_string())
    };
    for k in 1..=crate::radiosity::scene::MAX_K {
        let c = count(k)?;
        if c == n {
            return Ok(k);
        }
        if c > n {
            break;
        }
    }
    let counts = (1..=6).map(&mut count).collect::<Result<Vec<_>, _>>()?;
    let shown: Vec<String> = counts.iter().map(|c| c.to_string()).collect();
    let quadratic = counts[0] > 0 && (1..6).all(|i| counts[i] == (i + 1) * (i + 1) * counts[0]);
    let rule = if quadratic {
        format!("{}·k² elements", counts[0])
    } else {
        "elements".to_string()
    };
    Err(format!(
        "--n {n}: no mesh.k gives {n} elements; this scene meshes into {rule} ({}, … for k = 1, 2, …); or give --k",
        shown.join(", ")
    ))
}

/// A scene argument that could not be turned into a scene: the exit code and the message.
#[derive(Debug)]
pub struct LoadError {
    pub code: i32,
    pub message: String,
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// The scene of a command's SCENE argument with `size` applied: a model number (1, 2, 3), a
/// scene file (JSON), a mesh file (.obj, .stl, .ply) or `-` (a scene file on standard input).
/// An input that cannot be read gives exit code 3, an invalid one 2.
pub fn scene(arg: &str, size: MeshSize, discontinuity: bool) -> Result<Scene, LoadError> {
    let bad = |message: String| LoadError {
        code: exit::BAD_INPUT,
        message,
    };
    let mut scene = if arg == "-" {
        if discontinuity {
            return Err(bad(
                "--discontinuity applies to model 3; a scene file states its cuts in mesh.cuts"
                    .into(),
            ));
        }
        let mut text = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut text).map_err(|e| LoadError {
            code: exit::IO,
            message: format!("cannot read a scene from standard input: {e}"),
        })?;
        Scene::from_json(&text).map_err(|e| bad(format!("standard input: {e}")))?
    } else {
        let is_model = arg
            .strip_prefix("model")
            .unwrap_or(arg)
            .parse::<u32>()
            .is_ok();
        if !is_model && !std::path::Path::new(arg).exists() {
            return Err(LoadError {
                code: exit::IO,
                message: format!(
                    "cannot read scene file '{arg}': no such file (give a file, a model number 1–3, or - for standard input)"
                ),
            });
        }
        super::scene::load(arg, None, discontinuity).map_err(|e| {
            let code = if e.starts_with("cannot read") {
                exit::IO
            } else {
                exit::BAD_INPUT
            };
            LoadError { code, message: e }
        })?
    };
    size.apply(&mut scene).map_err(bad)?;
    Ok(scene)
}

/// An `eval h` or `eval li2` error with the flag named as it is given (`--a`, `--moment`), not as the JSON
/// field of a batch line ("a", "m"), and a value shown as the user typed it (`given`: flag
/// name without dashes → the text given).
pub fn flag_error(e: &Error, given: &[(&str, &str)]) -> String {
    let typed = |f: &str| given.iter().find(|(k, _)| *k == f).map(|(_, v)| *v);
    let flag = |f: &str| match f {
        "m" | "n" => "--moment".to_string(),
        other => format!("--{other}"),
    };
    match e {
        Error::Range {
            field,
            value,
            expected,
        } => match typed(field) {
            Some(t) if t.trim() != value => {
                format!(
                    "{} {t}: out of range ({value} as read): {expected}",
                    flag(field)
                )
            }
            _ => format!("{} {value}: out of range: {expected}", flag(field)),
        },
        Error::Field { field, problem } => format!("{}: {problem}", flag(field)),
        Error::MissingField(f) => format!("{} is required", flag(f)),
        Error::Kernel(k) => {
            use crate::kernels::HError;
            let flags = match k {
                HError::Unsupported { .. } => "--moment, --p",
                HError::BadTriangle { .. } => "--a, --b",
                HError::NegativeZ { .. } => "--z",
                HError::Singular { .. } | HError::PaperAtZeroZ => "--x, --y, --z",
                HError::NonFinite { name } => return format!("--{name}: {k}"),
                HError::OutOfRange { .. } => return k.to_string(),
            };
            format!("{flags}: {k}")
        }
        other => other.to_string(),
    }
}

/// Parse `--moment M,N` (the exponents of ξ^M η^N in H_{M,N,p}).
pub fn parse_moment(s: &str) -> Result<[u64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let bad =
        || format!("'{s}': expected two non-negative integers M,N (the weight ξ^M η^N), e.g. 1,0");
    if parts.len() != 2 {
        return Err(bad());
    }
    let m = parts[0].parse::<u64>().map_err(|_| bad())?;
    let n = parts[1].parse::<u64>().map_err(|_| bad())?;
    Ok([m, n])
}

/// The end of every command's `--help`: its exit codes.
pub mod exit_help {
    /// The codes every command shares.
    macro_rules! common {
        () => {
            "2 bad input or usage (a flag, a value out of range, an invalid file); 3 an input \
             could not be read or an output not written (missing file, permission, disk full, \
             an output path that is an input); 141 standard output closed by its reader \
             (`radcol … | head`)."
        };
    }
    pub const TOP: &str = concat!(
        "Exit codes (every command; each command's --help says which apply): 0 ok; 1 a check \
         failed or a result could not be given (verify, hunt; a solve with a \
         singular or non-finite system); ",
        common!(),
        " Batch modes (eval --batch, collocate --batch, viewfactor --batch) answer a bad line \
         with {\"error\": …} and go on; they exit 0 once every line is answered."
    );
    pub const EVAL: &str = concat!(
        "Exit codes: 0 the value printed, or with --batch every line answered (a bad line gets \
         {\"error\": …}); 1 no reliable value (the work limit reached, or the computation \
         left the integral's range); ",
        common!()
    );
    pub const BATCH: &str = concat!(
        "Exit codes: 0 every input line answered, in order (a bad line gets {\"error\": …}); ",
        common!()
    );
    pub const VERIFY: &str = concat!(
        "Exit codes: 0 every check passed; 1 a check failed (a reference value or a sweep's \
         worst error of the stable form above --tolerance, an evaluation that failed, or the \
         256-bit closed form matching the reference table to fewer than 40 digits); ",
        common!()
    );
    pub const HUNT: &str = concat!(
        "Exit codes: 0 no find above --bound; 1 a find above --bound (or the catalogue could \
         not be appended to); ",
        common!()
    );
    pub const REPORT: &str = concat!(
        "Exit codes: 0 every page written; 1 a page could not be generated or written; ",
        common!()
    );
    pub const SOLVE: &str = concat!(
        "Exit codes: 0 solved; 1 no reliable solution (a singular system, no convergence, or a \
         radiosity beyond f64's range); ",
        common!(),
        " A system too large for this machine's memory is refused before any work, with 2."
    );
    pub const TABLES: &str = concat!(
        "Exit codes: 0 the tables printed; 1 a table's solve had no result; ",
        common!()
    );
    pub const PLAIN: &str = concat!("Exit codes: 0 ok; ", common!());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moment_parses_two_indices_and_refuses_the_rest() {
        assert_eq!(parse_moment("1,0"), Ok([1, 0]));
        assert_eq!(parse_moment(" 2 , 2 "), Ok([2, 2]));
        for bad in ["1", "1,2,3", "a,0", "-1,0", ""] {
            assert!(parse_moment(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn threads_are_bounded() {
        assert_eq!(parse_threads("0"), Ok(0));
        assert_eq!(parse_threads("1024"), Ok(1024));
        assert!(parse_threads("1025").is_err());
        assert!(parse_threads("-1").is_err());
    }

    #[test]
    fn flag_errors_name_the_flag() {
        let e = Error::Range {
            field: "z".into(),
            value: "inf".into(),
            expected: "a finite number".into(),
        };
        assert!(flag_error(&e, &[]).starts_with("--z inf"));
        let shown = flag_error(&e, &[("z", "1e400")]);
        assert!(
            shown.starts_with("--z 1e400: out of range (inf as read)"),
            "{shown}"
        );
        let e = Error::Range {
            field: "m".into(),
            value: "4294967295".into(),
            expected: "…".into(),
        };
        assert!(flag_error(&e, &[]).starts_with("--moment"));
    }
}

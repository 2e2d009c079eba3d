//! The `radcol` command line: argument parsing (clap) and the subcommands' drivers.
//!
//! Output contracts that scripts rely on are documented on each subcommand and kept stable.

pub mod assemble;
pub mod collocate;
#[cfg(test)]
mod consistency_tests;
pub mod eval;
pub mod flags;
pub mod hunt;
pub mod plan;
pub mod scene;
pub mod solve;
pub mod sweep;
pub mod tables;
pub mod tables_deg1;
pub mod tables_solve;
pub mod verify;
pub mod viewfactor;
pub mod viewfactors;

use crate::kernels::Form;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// The exit codes (crate::validate::exit), shown by `radcol --help`; each command's `--help`
/// ends with its own ([`flags::exit_help`]).
pub const EXIT_CODES: &str = flags::exit_help::TOP;

use flags::exit_help;

#[derive(Parser, Debug)]
#[command(
    name = "radcol",
    version,
    about = "Analytic collocation integrals of the radiosity equation (Seol & Atkinson), each number checked by an independent route",
    long_about = None,
    after_help = EXIT_CODES
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Evaluate H_{m,n,p} on the standard triangle (0,0), (a,0), (a,b): one value from flags
    /// (`radcol eval h ...`) or JSON lines on stdin (`radcol eval --batch`).
    ///
    /// Runs on one thread (one value, or batch lines answered in order as they arrive; run
    /// several processes on parts of a batch to use more cores).
    #[command(args_conflicts_with_subcommands = true, after_help = exit_help::EVAL)]
    Eval(EvalArgs),
    /// Check radcol against its reference table and run a quick accuracy sweep: f64 stable
    /// and paper forms against 256-bit values, 256-bit closed form against quadrature. Fails
    /// (exit 1) when the stable form's worst relative error, on the table or in the sweep,
    /// exceeds --tolerance, when an evaluation fails, or when the 256-bit closed form matches
    /// the table to fewer than 40 digits; the paper form is reported, not checked (it cancels
    /// by design).
    #[command(after_help = exit_help::VERIFY)]
    Verify {
        /// Random points per region in the sweep.
        #[arg(long, default_value_t = 2000)]
        points: usize,
        /// Largest relative error of the f64 stable form that passes.
        #[arg(long, default_value_t = 1e-14, value_name = "REL")]
        tolerance: f64,
        /// Print the summary as JSON (with "passed" and "failures").
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// Every kernel (H functions, Li₂, the collocation integral) × every method (closed forms in
    /// f64 and MPFR, 7-point rule, adaptive quadrature) against 384-bit references on a
    /// deterministic grid, with the cost of each: a table (default), --json or --csv.
    #[command(after_help = exit_help::PLAIN)]
    Sweep {
        /// A reduced grid (< 1 min on 2 cores).
        #[arg(long)]
        quick: bool,
        /// Print the results as JSON.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// Print the results as CSV.
        #[arg(long)]
        csv: bool,
        /// Only this kernel (H_m_n_p, Li2 or collocation).
        #[arg(long)]
        kernel: Option<String>,
        /// Only this grid family (e.g. "needle", "near outside", "near-plane outside").
        #[arg(long)]
        family: Option<String>,
        /// Instead of the sweep, write the extreme-case catalogue to this file.
        #[arg(long, value_name = "FILE")]
        write_catalogue: Option<PathBuf>,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// Search each kernel's input space (log-scales of sizes, distances and heights, positions
    /// relative to vertices, edges and tips, the normal) for the worst f64 error against a
    /// verified 128-bit value (the closed form for H, Lambert's formula for the collocation
    /// integral): random starts plus local search; the worst find's reference is
    /// checked by an independent route. Exit code 1 if a find exceeds --bound. Runs on one
    /// thread (the search is sequential).
    #[command(after_help = exit_help::HUNT)]
    Hunt {
        /// Only this kernel (H_m_n_p or collocation).
        #[arg(long)]
        kernel: Option<String>,
        /// Evaluations per kernel.
        #[arg(long, default_value_t = 2000)]
        budget: usize,
        /// Seed of the random starts (the same seed, the same search).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Relative error above which a find counts.
        #[arg(long, default_value_t = 1e-14)]
        bound: f64,
        /// Print the finds as JSON.
        #[arg(long)]
        json: bool,
        /// Append finds above the bound to this catalogue (reference/extreme.tsv).
        #[arg(long, value_name = "FILE")]
        catalogue: Option<PathBuf>,
    },
    /// Regenerate every page of docs/ (accuracy, sweep, Tables 1–6, degree 1: Markdown + SVG
    /// plots), with a progress bar; about 2–7 minutes on two cores.
    #[command(after_help = exit_help::REPORT)]
    Report {
        /// Directory to write into.
        #[arg(long, default_value = "docs")]
        out: PathBuf,
        /// Random points per region in the sweep.
        #[arg(long, default_value_t = 20000)]
        points: usize,
        /// Reduced sweep page (quick grid and kernels); with --page performance, small sizes.
        #[arg(long)]
        quick: bool,
        /// Write only this page: `performance` (docs/performance.md: cost per pair and the
        /// solve at scale, about 1–3 minutes), `hunt` (docs/hunt.md: the worst-case hunter's
        /// worst finds per kernel and route, about a minute) or `viewfactors`
        /// (docs/viewfactors.md: exact view factors against the classical closed forms, 300
        /// bits and pyviewfactor's rule, with their cost; under a minute).
        #[arg(long)]
        page: Option<String>,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// The paper's Tables 1–6 beside radcol's numbers: 1–2 (matrix set-up time and E_n,
    /// analytic vs 7-point μ = 3, 5), 3–4 (collocation errors for u = z^β on model 2), 5–6
    /// (model 3 with exact visibility, uniform and discontinuity meshing).
    #[command(after_help = exit_help::TABLES)]
    Tables {
        /// 1 (model 1) or 2 (model 2): set-up; 3 (β = 0.5) or 4 (β = 0.9): collocation errors
        /// on model 2; 5 (uniform) or 6 (discontinuity meshing): model 3. Without it, all six
        /// (radcol's main job on its built-in scenes; with --json, one JSON object per line).
        #[arg(long)]
        table: Option<u32>,
        /// Print JSON (one object per table and line).
        #[arg(long)]
        json: bool,
        /// Diagonal patterns of S1 and S2 (`--diag` for short): main, anti, checker0, checker1,
        /// edge:0110…, cells:MMAM… (e.g. "main,checker0").
        #[arg(long, alias = "diag", default_value = "main,checker0", value_parser = parse_diagonals)]
        diagonals: [crate::radiosity::Diagonals; 2],
        /// Tables 3–6 with piecewise linear collocation (degree 1, beyond the paper) beside
        /// degree 0 on the same meshes.
        #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u32).range(0..=1))]
        degree: u32,
        /// Tables 3–6: the kernel coefficient ρ/π of the solved equation u − (ρ/π) K u = E
        /// (the paper's is 1/2, docs/conventions.md §5).
        #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
        rho_over_pi: f64,
        /// Threads for every table, the timed assemblies of Tables 1–2 included (0 = all
        /// cores, the default; the paper's times are of serial code: compare them with
        /// --threads 1). E_n and the errors do not depend on it.
        #[command(flatten)]
        threads: flags::Threads,
        /// Tables 1–2: print E_n for every pair of diagonal patterns instead.
        #[arg(long)]
        scan: bool,
        /// Tables 1–2: at n = 256 use main,edge:11111000 (5 of 8 shared-edge columns matched),
        /// the meshing the paper's n = 256 entries need. Tables 3–4: at n = 16 use the paper's
        /// meshing cells:MMAM,cells:MAMM (found by exhaustive search).
        #[arg(long)]
        fit: bool,
    },
    /// Assemble the collocation entries I_ij of model 1 or 2 once; print time, count and sum.
    /// The mesh: --n (elements, 4k²) or --k (cells per side).
    #[command(after_help = exit_help::PLAIN)]
    Assemble {
        /// The paper's model 1 or 2.
        #[arg(long)]
        model: u32,
        #[command(flatten)]
        size: flags::MeshSize,
        /// analytic (default: far-field Gauss, stable Lambert or closed forms, whichever is
        /// accurate and cheapest), closed (the closed forms for every pair), lambert (plain
        /// f64 Lambert formula, a cost baseline) or stroud:MU.
        #[arg(long, default_value = "analytic", value_parser = parse_method)]
        method: crate::radiosity::Method,
        #[command(flatten)]
        threads: flags::Threads,
        /// Diagonal patterns of S1 and S2 (`--diag` for short), as in `radcol tables`.
        #[arg(long, alias = "diag", default_value = "main,checker0", value_parser = parse_diagonals)]
        diagonals: [crate::radiosity::Diagonals; 2],
        /// Print JSON (keys in `radcol assemble`'s module docs: method, n, threads, seconds, …).
        #[arg(long)]
        json: bool,
        /// Assemble this many times and report the best time (wall and CPU separately).
        #[arg(long, default_value_t = 1)]
        repeat: usize,
    },
    /// Collocation integrals ∫_Δ G φ dS from JSON lines on stdin (see `radcol collocate --help`):
    /// {"p":[..],"np":[..],"tri":[[..],[..],[..]],"f":[..]} → {"value":..} or {"error":".."}.
    ///
    /// One answer line per input line, in order (blank or non-UTF-8 lines get an error).
    /// Values are finite and in the integral's range ([0, π] for ∫ G), else an error says
    /// why. Limits: lines up to 1 MiB; with "f", the adaptive quadrature may use 4096 cells
    /// down to depth 20, else the line is answered with a work-limit error.
    ///
    /// The integral: I = ∫_Δ G(p,q) φ(q) dS_q with G(p,q) = ⟨q−p, n_p⟩ ⟨p−q, n_q⟩ / |p−q|⁴
    /// = cos θ_p cos θ_q / |p−q|² (n_p the point's unit normal, given as "np" and normalised;
    /// n_q the triangle's unit normal (v₁−v₀)×(v₂−v₀)/|…|), φ = 1 without "f". The part of Δ
    /// behind p's tangent plane (⟨q−p, n_p⟩ ≤ 0) is clipped away, and a point behind Δ's
    /// plane (⟨p−v₀, n_q⟩ < 0) or in it gets 0, so for φ = 1, I = π × the view factor from
    /// a differential area at p (normal n_p) to the triangle, in [0, π]; a point in the
    /// closed triangle itself is singular (an error). This is the integral of the radiosity
    /// equation u − (ρ/π) ∫ G V u = E (docs/conventions.md).
    ///
    /// Runs on one thread (lines answered in order as they arrive).
    #[command(after_help = exit_help::BATCH)]
    Collocate {
        /// Read JSON lines from stdin (the only mode).
        #[arg(long)]
        batch: bool,
        /// Recompute each value at 53 + 64 bits (with --prec P: at P + 64) and add "digits":
        /// the decimal digits on which the two agree (plain and linear-weighted lines).
        #[arg(long)]
        check: bool,
        /// Working precision in bits (MPFR), 16 to 2048: values as decimal strings with all
        /// their digits (plain and linear-weighted lines).
        #[arg(long, value_name = "BITS", value_parser = crate::validate::parse_precision)]
        prec: Option<u32>,
    },
    /// Print a built-in scene (the paper's model 1, 2 or 3) as a scene file (JSON): a starting
    /// point for your own scenes (`radcol scene 3 > room.json`).
    #[command(after_help = exit_help::PLAIN)]
    Scene {
        /// 1, 2 or 3.
        model: u32,
        /// The mesh size written into the file's mesh.k (default 1).
        #[command(flatten)]
        size: flags::MeshSize,
        /// Model 3's discontinuity meshing (S4 cut at x = 240).
        #[arg(long)]
        discontinuity: bool,
    },
    /// What a scene's collocation system needs and what radcol leaves out: pairs that are
    /// zero (coplanar, facing away), pairs that need visibility work (fully visible, fully
    /// hidden, partial), far-field vs closed-form pairs, and the kernels used.
    /// JSON (--json): {"elements", "pairs", "coplanar", "facing_away", "needs_visibility",
    /// "fully_hidden", "kernels", …}; pairs are ordered node–element pairs, i ≠ j.
    #[command(after_help = exit_help::PLAIN)]
    Plan {
        #[command(flatten)]
        setup: flags::SceneSetup,
        /// Print the plan as JSON (keys above).
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// Solve the radiosity equation on a scene (centroid collocation, or piecewise linear with
    /// --degree 1; exact visibility; only the pairs the plan keeps): radiosity per element as
    /// text or JSON, and a VTK (ParaView) or PLY (MeshLab) file with per-face values.
    #[command(after_help = exit_help::SOLVE)]
    Solve {
        #[command(flatten)]
        setup: flags::SceneSetup,
        /// JSON: {"scene", "elements", "plan", "residual_inf", "radiosity": [{"surface",
        /// "centroid", "area", "radiosity"}, …], …}.
        #[arg(long)]
        json: bool,
        /// Write a legacy VTK UNSTRUCTURED_GRID file (ParaView, meshio, pyvista): shared
        /// points; cell data radiosity, surface, rho, emission; degree 1 adds point data
        /// radiosity.
        #[arg(long)]
        vtk: Option<PathBuf>,
        /// Write an ASCII PLY file (per-face quality and grey colour).
        #[arg(long)]
        ply: Option<PathBuf>,
        /// auto (LU up to 2048 unknowns, GMRES above), lu, or gmres (on the matrix in place,
        /// with the a-posteriori error bound).
        #[arg(long, default_value = "auto", value_parser = parse_solver)]
        solver: crate::radiosity::memory::Solver,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// Exact view factors between planar convex polygons, JSON lines on stdin:
    /// {"a": [\[x,y,z\],…], "b": [\[x,y,z\],…]} → {"f_ab": …, "f_ba": …, "bits": …} or {"error": …}.
    /// Vertices in order; each polygon's normal is the right-hand one of its order, the two
    /// facing each other; the part of each polygon behind the other's plane is clipped away.
    /// Closed form (contour integral, dilogarithms per edge pair); f64 falls back to MPFR
    /// where its own error bound exceeds 1e-13 ("bits" says which ran).
    ///
    /// Runs on one thread (lines answered in order as they arrive).
    #[command(after_help = exit_help::BATCH)]
    Viewfactor {
        /// Read JSON lines from stdin (the only mode).
        #[arg(long)]
        batch: bool,
        /// Working precision in bits (MPFR; values printed as strings with all digits), 16 to
        /// 2048 as everywhere in radcol; without it, f64.
        #[arg(long, value_name = "BITS", value_parser = crate::validate::parse_precision)]
        prec: Option<u32>,
    },
    /// The surface-to-surface view-factor matrix of a scene, with occlusion by its other
    /// surfaces: unoccluded pairs by the exact closed form, occluded pairs by the exact visible
    /// part of the receiver from each emitter point integrated adaptively over the emitter.
    /// Prints reciprocity and closure (Σ_j F_ij, 1 for a closed scene).
    #[command(after_help = exit_help::PLAIN)]
    Viewfactors {
        /// A model number (1, 2, 3), a scene file (JSON, see `radcol scene`), a mesh file
        /// (.obj, .stl, .ply) or - (a scene file on standard input).
        scene: String,
        /// JSON: {"surfaces", "area", "F", "closure", "reciprocity", "occluded"}.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV: a header row of surface names, then one row of F_ij per surface.
        #[arg(long)]
        csv: bool,
        /// Treat every surface as transparent (no occlusion).
        #[arg(long)]
        no_visibility: bool,
        #[command(flatten)]
        threads: flags::Threads,
    },
    /// Read a mesh (Wavefront OBJ with its .mtl, STL ASCII or binary, PLY ASCII) and print it
    /// as a scene file: one surface per face, named after its OBJ object/group; non-planar or
    /// non-convex faces fanned into triangles. `radcol plan`, `solve` and `viewfactors` also
    /// accept a mesh file directly (with ρ and emission from its materials, else 0).
    #[command(after_help = exit_help::PLAIN)]
    Import {
        /// The mesh file (.obj, .stl, .ply), or - to read the mesh from stdin (with --format).
        mesh: PathBuf,
        /// The mesh format, obj, stl or ply (needed with -; for a file it overrides the
        /// extension).
        #[arg(long, value_parser = ["obj", "stl", "ply"])]
        format: Option<String>,
        /// ρ for every face, 0 ≤ ρ < 1 (default: the material's Kd mean, else 0).
        #[arg(long)]
        rho: Option<f64>,
        /// Emission for every face, ≥ 0 (default: the material's Ke mean, else 0).
        #[arg(long)]
        emission: Option<f64>,
        /// Reverse every face (normals are the right-hand rule of the vertex order and must
        /// point into the room).
        #[arg(long)]
        flip: bool,
    },
    /// Regenerate the reference table (512-bit closed form, confirmed by 512-bit quadrature).
    /// Runs on one thread.
    #[command(after_help = exit_help::PLAIN)]
    Reference {
        /// Where to write the table.
        #[arg(long, default_value = "reference/h4.tsv")]
        out: PathBuf,
        /// Working precision in bits, 16 to 2048.
        #[arg(long, default_value_t = 512, value_name = "BITS", value_parser = crate::validate::parse_precision)]
        prec: u32,
    },
}

#[derive(Args, Debug)]
pub struct EvalArgs {
    /// Read JSON lines {"m":0,"n":0,"p":4,"a":2,"b":1,"x":0.5,"y":0.2,"z":1e-6} ("p" may be
    /// left out: 4, as in `eval h`; {"fn":"li2","re":…,"im":…} for Li₂) from stdin and
    /// write one line per input line, in order: {"value": \<number>} (f64), {"value":
    /// "\<digits>"} (with --prec), or {"error": "\<message>"} (also for a blank, non-UTF-8 or
    /// over-long line: lines up to 1 MiB). A value is always finite and positive, inside
    /// M/D_max^p ≤ H ≤ M/D_min^p; otherwise the line gets an error saying why. f64 inputs
    /// must be 0 or normal numbers (|v| ≥ 2.2e-308). Work budget: an f64 evaluation's
    /// multiple-precision fallbacks use at most 1280 bits (P + 1024 at --prec P); a point that
    /// needs more is answered with a work-limit error.
    #[arg(long)]
    pub batch: bool,
    /// Working precision in bits (MPFR), 16 to 2048; without it, f64. Inputs at --prec must
    /// be 0 or of magnitude 2^±1048576 (about 10^±315 000).
    #[arg(long, global = true, value_name = "BITS", value_parser = crate::validate::parse_precision)]
    pub prec: Option<u32>,
    /// With --batch: recompute each line at 53 + 64 bits (with --prec P: P + 64) and add
    /// "digits", the decimal digits on which the two agree.
    #[arg(long)]
    pub check: bool,
    /// H lines' formula: stable (default) or paper (the textbook route, for comparison);
    /// Li₂ lines have one formula.
    #[arg(long, default_value = "stable", value_parser = parse_form)]
    pub form: Form,
    #[command(subcommand)]
    pub what: Option<EvalWhat>,
}

fn parse_form(s: &str) -> Result<Form, String> {
    s.parse()
}

fn parse_solver(s: &str) -> Result<crate::radiosity::memory::Solver, String> {
    s.parse()
}

fn parse_method(s: &str) -> Result<crate::radiosity::Method, String> {
    s.parse()
}

fn parse_diagonals(s: &str) -> Result<[crate::radiosity::Diagonals; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err(format!("expected two patterns 'S1,S2', got '{s}'"));
    }
    Ok([parts[0].parse()?, parts[1].parse()?])
}

#[derive(Subcommand, Debug)]
pub enum EvalWhat {
    /// H_{m,n,p}(x, y, z) = ∫∫ ξ^m η^n / ((x−ξ)²+(y−η)²+z²)^{p/2} over the standard triangle
    /// (0,0), (a,0), (a,b): `radcol eval h --moment 1,0 --a 2 --b 1 --x 0.5 --y 0.2 --z 1e-6`.
    ///
    /// The exponents m, n are given as --moment M,N, not as --m/--n: everywhere else in radcol
    /// --n is an element count (plan, solve, assemble), so it cannot also be an exponent here.
    /// JSON batch lines keep the paper's names "m", "n", "p".
    #[command(after_help = exit_help::EVAL)]
    H {
        /// The exponents M,N of the weight ξ^M η^N (m + n ≤ 4 for p = 4, ≤ 2 for p = 2).
        #[arg(long, value_name = "M,N", default_value = "0,0", value_parser = flags::parse_moment)]
        moment: [u64; 2],
        /// The power p of the distance: 4 (default) or 2.
        #[arg(long, default_value_t = 4)]
        p: u64,
        /// Not a flag of `eval h`: the exponents are --moment M,N (refused with that advice).
        #[arg(long, hide = true, allow_hyphen_values = true)]
        m: Option<String>,
        /// Not a flag of `eval h` (see --m).
        #[arg(long, hide = true, allow_hyphen_values = true)]
        n: Option<String>,
        /// Leg along ξ (> 0).
        #[arg(long, allow_hyphen_values = true)]
        a: String,
        /// Leg along η (> 0).
        #[arg(long, allow_hyphen_values = true)]
        b: String,
        /// ξ-coordinate of the point (its foot in the triangle's plane).
        #[arg(long, allow_hyphen_values = true)]
        x: String,
        /// η-coordinate of the point.
        #[arg(long, allow_hyphen_values = true)]
        y: String,
        /// Height above the plane (≥ 0).
        #[arg(long, allow_hyphen_values = true)]
        z: String,
        /// Print {"value": ...} instead of the bare number.
        #[arg(long)]
        json: bool,
        /// Formula: stable (default) or paper (the textbook route, for comparison).
        #[arg(long, default_value = "stable", value_parser = parse_form)]
        form: Form,
    },
    /// The complex dilogarithm Li₂(re + i·im) (principal branch), printed as
    /// {"re": ..., "im": ...} (numbers in f64, strings with all digits under --prec). It has
    /// one formula (no --form).
    #[command(after_help = exit_help::EVAL)]
    Li2 {
        /// Real part of the argument.
        #[arg(long, allow_hyphen_values = true)]
        re: String,
        /// Imaginary part of the argument.
        #[arg(long, allow_hyphen_values = true)]
        im: String,
        /// Not a flag of `eval li2` (refused with a usage error: Li₂ has one formula).
        #[arg(long, hide = true)]
        form: Option<String>,
    },
}

impl Command {
    /// The `--threads` of a command that has it (0 = all cores).
    fn threads(&self) -> usize {
        match self {
            Command::Verify { threads, .. }
            | Command::Sweep { threads, .. }
            | Command::Report { threads, .. }
            | Command::Tables { threads, .. }
            | Command::Assemble { threads, .. }
            | Command::Plan { threads, .. }
            | Command::Solve { threads, .. }
            | Command::Viewfactors { threads, .. } => threads.threads,
            _ => 0,
        }
    }
}

/// Run the command line; returns the process exit code. A command with `--threads T` runs on
/// a pool of T threads (0: rayon's default pool, all cores).
pub fn run(cli: Cli) -> i32 {
    let threads = cli.command.threads();
    crate::radiosity::with_threads(threads, move || run_command(cli.command))
}

fn run_command(command: Command) -> i32 {
    match command {
        Command::Eval(args) => run_eval(args),
        Command::Verify {
            points,
            tolerance,
            json,
            threads: _,
        } => verify::run(points, tolerance, json),
        Command::Sweep {
            quick,
            json,
            csv,
            kernel,
            family,
            write_catalogue,
            threads: _,
        } => match write_catalogue {
            Some(f) => sweep::write_catalogue(&f),
            None => sweep::run(quick, json, csv, kernel, family),
        },
        Command::Hunt {
            kernel,
            budget,
            seed,
            bound,
            json,
            catalogue,
        } => hunt::run(kernel, budget, seed, bound, json, catalogue),
        Command::Reference { out, prec } => verify::write_reference(&out, prec),
        Command::Report {
            out,
            points,
            quick,
            page: None,
            threads: _,
        } => verify::write_report(&out, points, quick),
        Command::Report {
            out,
            quick,
            page: Some(page),
            ..
        } => verify::write_page(&out, &page, quick),
        Command::Tables {
            table,
            json,
            diagonals,
            threads,
            scan,
            fit,
            rho_over_pi,
            degree,
        } => match table {
            Some(t) if degree == 1 => tables_deg1::run(t, json, diagonals, rho_over_pi),
            None if degree == 1 => {
                eprintln!("radcol tables: --degree 1 needs --table 3, 4, 5 or 6");
                2
            }
            Some(t @ 3..=6) => tables_solve::run(t, json, diagonals, rho_over_pi, fit),
            Some(t) => tables::run(t, json, diagonals, threads.threads, scan, fit),
            None => {
                let mut code = 0;
                for t in 1..=6 {
                    code = code.max(if t <= 2 {
                        tables::run(t, json, diagonals, threads.threads, scan, fit)
                    } else {
                        tables_solve::run(t, json, diagonals, rho_over_pi, fit)
                    });
                    if !json {
                        println!();
                    }
                }
                code
            }
        },
        Command::Assemble {
            model,
            size,
            method,
            threads,
            diagonals,
            json,
            repeat,
        } => assemble::run(
            model,
            size,
            method,
            threads.threads,
            diagonals,
            json,
            repeat,
        ),
        Command::Scene {
            model,
            size,
            discontinuity,
        } => scene::run(model, size, discontinuity),
        Command::Plan {
            setup,
            json,
            threads: _,
        } => plan::run(&setup, json),
        Command::Solve {
            setup,
            json,
            vtk,
            ply,
            solver,
            threads: _,
        } => solve::run(solve::SolveOpts {
            setup,
            json,
            vtk,
            ply,
            solver,
        }),
        Command::Viewfactors {
            scene,
            json,
            csv,
            no_visibility,
            threads,
        } => viewfactors::run(&scene, json, csv, no_visibility, threads.threads),
        Command::Import {
            mesh,
            format,
            rho,
            emission,
            flip,
        } => {
            let opts = crate::import::Options {
                rho,
                emission,
                flip,
            };
            let stdin = mesh.as_os_str() == "-";
            if stdin && format.is_none() {
                eprintln!("radcol import: a mesh on stdin (-) needs --format obj, stl or ply");
                return 2;
            }
            if !stdin && !mesh.is_file() {
                eprintln!(
                    "radcol import: cannot read '{}': no such file",
                    mesh.display()
                );
                return crate::validate::exit::IO;
            }
            let imported = if stdin || format.is_some() {
                let bytes = if stdin {
                    let mut b = Vec::new();
                    if let Err(e) = std::io::Read::read_to_end(&mut std::io::stdin(), &mut b) {
                        eprintln!("radcol import: cannot read stdin: {e}");
                        return crate::validate::exit::IO;
                    }
                    b
                } else {
                    match std::fs::read(&mesh) {
                        Ok(b) => b,
                        Err(e) => {
                            eprintln!("radcol import: cannot read '{}': {e}", mesh.display());
                            return crate::validate::exit::IO;
                        }
                    }
                };
                let (file, name) = if stdin {
                    ("stdin".to_string(), "stdin".to_string())
                } else {
                    let stem = mesh.file_stem().map(|s| s.to_string_lossy().into_owned());
                    (mesh.display().to_string(), stem.unwrap_or_default())
                };
                let dir = if stdin { None } else { mesh.parent() };
                let format = format.as_deref().unwrap_or("");
                crate::import::import_bytes(&bytes, format, &file, &name, dir, &opts)
            } else {
                crate::import::import_file(&mesh, &opts)
            };
            match imported {
                Ok(im) => {
                    if im.dropped > 0 {
                        eprintln!("radcol import: {} degenerate faces dropped", im.dropped);
                    }
                    if let Err(e) = im.scene.validate() {
                        eprintln!("radcol import: {}: {e}", mesh.display());
                        return 2;
                    }
                    println!("{}", im.scene.to_json());
                    0
                }
                Err(e) => {
                    eprintln!("radcol import: {e}");
                    2
                }
            }
        }
        Command::Viewfactor { batch, prec } => {
            if !batch {
                eprintln!("radcol viewfactor: only --batch (JSON lines on stdin) is supported");
                return 2;
            }
            let stdin = std::io::stdin();
            let stdout = std::io::stdout();
            match viewfactor::run_batch(stdin.lock(), stdout.lock(), prec) {
                Ok(_) => 0,
                Err(e) => crate::validate::batch::io_exit(&e),
            }
        }
        Command::Collocate { batch, check, prec } => {
            if !batch {
                eprintln!("radcol collocate: only --batch (JSON lines on stdin) is supported");
                return 2;
            }
            let stdin = std::io::stdin();
            let stdout = std::io::stdout();
            let run = if let Some(bits) = prec {
                collocate::run_batch_prec(stdin.lock(), stdout.lock(), bits, check)
            } else if check {
                collocate::run_batch_check(stdin.lock(), stdout.lock())
            } else {
                collocate::run_batch(stdin.lock(), stdout.lock())
            };
            match run {
                Ok(_) => 0,
                Err(e) => crate::validate::batch::io_exit(&e),
            }
        }
    }
}

fn run_eval(args: EvalArgs) -> i32 {
    if args.batch {
        let stdin = std::io::stdin();
        let stdout = std::io::stdout();
        let run = if args.check {
            eval::run_batch_check(stdin.lock(), stdout.lock(), args.prec, args.form)
        } else {
            eval::run_batch(stdin.lock(), stdout.lock(), args.prec, args.form)
        };
        return match run {
            Ok(_) => 0,
            Err(e) => crate::validate::batch::io_exit(&e),
        };
    }
    if let Some(EvalWhat::Li2 { re, im, form }) = &args.what {
        if let Some(f) = form {
            eprintln!(
                "radcol eval li2: --form {f}: Li₂ has one formula; --form chooses between H's stable and paper forms (eval h, eval --batch)"
            );
            return crate::validate::exit::BAD_INPUT;
        }
        return match eval::eval_li2_json(
            &eval::Num::Text(re.clone()),
            &eval::Num::Text(im.clone()),
            args.prec,
        ) {
            Ok(v) => crate::validate::files::print_exit("eval", &format!("{v}\n")),
            Err(e) => {
                eprintln!(
                    "radcol eval li2: {}",
                    flags::flag_error(&e, &[("re", re), ("im", im)])
                );
                e.exit_code()
            }
        };
    }
    let Some(EvalWhat::H {
        moment: [m, n],
        p,
        m: old_m,
        n: old_n,
        a,
        b,
        x,
        y,
        z,
        json,
        form,
    }) = args.what
    else {
        eprintln!("radcol eval: give a function (`radcol eval h --help`) or --batch");
        return 2;
    };
    if old_m.is_some() || old_n.is_some() {
        eprintln!(
            "radcol eval h: the exponents of ξ^m η^n are given as --moment M,N (e.g. --moment {},{}); --n is an element count elsewhere in radcol",
            old_m.as_deref().unwrap_or("0"),
            old_n.as_deref().unwrap_or("0")
        );
        return crate::validate::exit::BAD_INPUT;
    }
    let given = [
        ("a", a.clone()),
        ("b", b.clone()),
        ("x", x.clone()),
        ("y", y.clone()),
        ("z", z.clone()),
    ];
    let nums = [a, b, x, y, z].map(eval::Num::Text);
    if args.prec.is_none() {
        for (name, v) in ["a", "b", "x", "y", "z"].iter().zip(&nums) {
            if v.as_f64().is_none() {
                let eval::Num::Text(t) = v else { continue };
                eprintln!("radcol eval h: --{name} '{t}' is not a number");
                return crate::validate::exit::BAD_INPUT;
            }
        }
    }
    match eval::eval_h_json(m, n, p, nums, args.prec, form) {
        Ok(v) => {
            let text = if json {
                serde_json::json!({ "value": v }).to_string()
            } else {
                match v {
                    serde_json::Value::String(s) => s,
                    other => other.to_string(),
                }
            };
            crate::validate::files::print_exit("eval", &format!("{text}\n"))
        }
        Err(e) => {
            let given: Vec<(&str, &str)> = given.iter().map(|(k, v)| (*k, v.as_str())).collect();
            eprintln!("radcol eval h: {}", flags::flag_error(&e, &given));
            e.exit_code()
        }
    }
}

/// A progress bar of `len` steps on stderr, hidden when stderr is not a terminal.
pub(crate) fn progress_bar(len: u64, what: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    let b = if len > 0 && std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(len)
    } else {
        indicatif::ProgressBar::hidden()
    };
    b.set_message(what.to_string());
    b
}

/// One step of a [`progress_bar`], announced by `msg`.
pub(crate) fn advance(bar: &indicatif::ProgressBar, msg: &str) {
    bar.set_message(msg.to_string());
    bar.inc(1);
}

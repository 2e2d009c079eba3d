//! What a collocation system needs in memory, what the machine has, and which solver serves
//! a system of a given size.
//!
//! - [`Solver`]: dense LU (faer, on the matrix's own storage: [`super::solve::solve_lu_in_place`])
//!   or restarted GMRES on the assembled matrix in place ([`super::iterative`]); either needs
//!   1 × the matrix plus O(n·m) vectors. [`Solver::Auto`] takes LU up to [`LU_MAX`] unknowns and
//!   GMRES above.
//! - [`need`]: the bytes of a solve before any work: the matrix (dim² f64), the plan (O(1) per
//!   node and element: no per-pair array) and the vectors.
//! - [`available_bytes`]: the memory the process may still take: the smaller of the kernel's
//!   MemAvailable (/proc/meminfo) and the cgroup's limit less its usage (cgroup v2
//!   memory.max − memory.current, or v1 limit_in_bytes − usage_in_bytes). None off Linux.
//! - [`peak_rss`]: the process's peak resident set (what `radcol solve --json` reports).
//! - [`check`]: a clear refusal ([`MemoryError`]) when the need exceeds what is available.

use std::fmt;

/// Largest system [`Solver::Auto`] solves by LU (unknowns): 2048² f64 = 32 MiB, about a
/// second of factorisation on two cores; above it GMRES (O(n²) per product, about 25
/// products) is faster than LU's O(n³).
pub const LU_MAX: usize = 2048;

/// How M b = E is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Solver {
    /// LU up to [`LU_MAX`] unknowns, GMRES above.
    #[default]
    Auto,
    Lu,
    Gmres,
}

impl Solver {
    /// The solver actually used for `dim` unknowns (Auto resolved).
    pub fn resolve(self, dim: usize) -> Solver {
        match self {
            Solver::Auto if dim <= LU_MAX => Solver::Lu,
            Solver::Auto => Solver::Gmres,
            s => s,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Solver::Auto => "auto",
            Solver::Lu => "lu",
            Solver::Gmres => "gmres",
        }
    }
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(Solver::Auto),
            "lu" => Ok(Solver::Lu),
            "gmres" => Ok(Solver::Gmres),
            o => Err(format!("unknown solver '{o}' (auto, lu or gmres)")),
        }
    }
}

/// The bytes a solve needs, by part.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Need {
    pub unknowns: u64,
    pub matrix: u64,
    pub plan: u64,
    /// Vectors: right-hand side, solution, Krylov basis.
    pub vectors: u64,
    pub total: u64,
}

/// Bytes needed to solve a system of `dim` unknowns over `elements` elements with `solver`.
/// The plan keeps per node and per element a few hundred bytes (points, normals, the
/// triangle, the fast route's prepared data), plus 16 bytes per pair that needed visibility
/// work (not known before the plan; not counted). Both solvers work on the matrix in place.
/// Saturates instead of overflowing.
pub fn need(dim: usize, elements: usize, solver: Solver) -> Need {
    let _ = solver;
    let d = dim as u64;
    let matrix = d.saturating_mul(d).saturating_mul(8);
    let plan = d
        .saturating_add(elements as u64)
        .saturating_mul(PLAN_BYTES_PER_ITEM);
    let vectors = d.saturating_mul(8 * (super::iterative::RESTART as u64 + 8));
    Need {
        unknowns: d,
        matrix,
        plan,
        vectors,
        total: matrix.saturating_add(plan).saturating_add(vectors),
    }
}

/// Bytes the plan keeps per node and per element (an upper estimate).
const PLAN_BYTES_PER_ITEM: u64 = 512;

/// The peak resident set of this process so far, in bytes (VmHWM of /proc/self/status:
/// Linux; None elsewhere).
pub fn peak_rss() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kib: u64 = s
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()?;
    Some(kib * 1024)
}

fn read_u64(path: &str) -> Option<u64> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
}

/// Memory this process may still allocate, in bytes (see the module docs); None when the
/// system does not say.
pub fn available_bytes() -> Option<u64> {
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok().and_then(|s| {
        s.lines()
            .find(|l| l.starts_with("MemAvailable:"))
            .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
            .map(|kib| kib * 1024)
    });
    let v2 = read_u64("/sys/fs/cgroup/memory.max")
        .zip(read_u64("/sys/fs/cgroup/memory.current"))
        .map(|(max, cur)| max.saturating_sub(cur));
    let v1 = read_u64("/sys/fs/cgroup/memory/memory.limit_in_bytes")
        .zip(read_u64("/sys/fs/cgroup/memory/memory.usage_in_bytes"))
        .map(|(max, cur)| max.saturating_sub(cur));
    [meminfo, v2, v1].into_iter().flatten().min()
}

/// A system that does not fit.
#[derive(Clone, Debug, PartialEq)]
pub struct MemoryError {
    pub need: Need,
    pub available: u64,
    pub solver: Solver,
    pub elements: usize,
}

fn gib(b: u64) -> f64 {
    b as f64 / (1u64 << 30) as f64
}

impl fmt::Display for MemoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = &self.need;
        write!(
            f,
            "the system does not fit in memory: {} unknowns ({} elements) need {:.2} GiB \
             (matrix {:.2} GiB, plan {:.2} GiB",
            n.unknowns,
            self.elements,
            gib(n.total),
            gib(n.matrix),
            gib(n.plan)
        )?;
        write!(f, "), but only {:.2} GiB is available", gib(self.available))?;
        // the largest mesh that fits, by the n² scaling of the matrix
        let ratio = (self.available as f64 / n.total.max(1) as f64).sqrt();
        write!(
            f,
            "; a mesh of at most about {} elements would fit",
            (self.elements as f64 * ratio).floor() as u64
        )
    }
}

impl std::error::Error for MemoryError {}

/// Refuse a system whose [`need`] exceeds `available` (None: not known, accepted).
pub fn check(
    dim: usize,
    elements: usize,
    solver: Solver,
    available: Option<u64>,
) -> Result<Need, MemoryError> {
    let n = need(dim, elements, solver);
    match available {
        Some(av) if n.total > av => Err(MemoryError {
            need: n,
            available: av,
            solver,
            elements,
        }),
        _ => Ok(n),
    }
}

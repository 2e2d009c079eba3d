//! One validation layer for every entry point: command-line flags, batch lines (`radcol eval
//! --batch`, `radcol collocate --batch`), scene files and the Rust API all pass their input
//! through the checks here and get a typed [`Error`] that says what is wrong, never a panic,
//! a hang or a silent non-finite value.
//!
//! What it guarantees, and where:
//! - inputs: finite, in range, of bounded size ([`limits`]; the limits are stated in `--help`);
//! - results: every value returned is finite and inside the range the integral can take
//!   ([`bounds`]: H_{m,n,p} between M/D_max^p and M/D_min^p with M = ∫_Δ ξ^m η^n exactly, the
//!   collocation integral of G in [0, π]); a value outside is an [`Error::Impossible`], not an
//!   answer;
//! - work: adaptive quadrature and multiple precision run on a budget ([`limits`]); when it
//!   runs out the answer is [`Error::Budget`];
//! - batches ([`batch`]): every input line gets one answer line, in order — blank lines,
//!   invalid UTF-8 and over-long lines included;
//! - output files ([`files`]): paths checked before the work, written whole or not at all
//!   (temporary file and rename), never over an input;
//! - exit codes ([`exit`]).

pub mod batch;
pub mod bounds;
pub mod checked;
pub mod files;
pub mod lines;

use crate::collocation::CollocationError;
use crate::kernels::HError;
use crate::radiosity::scene::SceneError;
use std::fmt;

/// The limits that bound the work of one call (stated in `radcol eval --help` and
/// `radcol collocate --help`).
pub mod limits {
    pub use crate::radiosity::scene_checks::{MAX_COORDINATE, MAX_EMISSION, MIN_SURFACE_SIZE};
    /// Smallest working precision accepted by `--prec` (bits).
    pub const MIN_PREC_BITS: u32 = 16;
    /// Largest working precision accepted by `--prec` (bits): about 617 decimal digits (the
    /// dilogarithm's tables at this precision take about a second to build, once).
    pub const MAX_PREC_BITS: u32 = 2048;
    /// Work budget of one f64 evaluation: the most bits its multiple-precision fallbacks may
    /// use (where the closed forms cancel); a point that needs more is answered with a
    /// work-limit error (use `--prec`).
    pub const F64_FALLBACK_BITS: u32 = 1280;
    /// Work budget of one evaluation at `--prec P`: the most guard bits above P.
    pub const MP_GUARD_BITS: u32 = 1024;
    /// With `--prec`, inputs must lie within 2^±MAX_MP_EXPONENT (about 10^±315 000) or be 0:
    /// beyond that, powers of the inputs leave MPFR's exponent range.
    pub const MAX_MP_EXPONENT: i32 = 1 << 20;
    /// Longest batch line read (bytes); a longer line is answered with an error and skipped.
    pub const MAX_LINE_BYTES: usize = 1 << 20;
    /// Largest number of triangles the adaptive quadrature of a weighted collocation integral
    /// (`"f"` in `radcol collocate`) may split its triangle into before it answers with an
    /// error instead of a value.
    pub const MAX_ADAPTIVE_CELLS: usize = crate::collocation::MAX_ADAPTIVE_CELLS;
    /// Deepest subdivision level of that quadrature (a cell 4^-20 of the triangle's area).
    pub const MAX_ADAPTIVE_DEPTH: u32 = crate::collocation::MAX_ADAPTIVE_DEPTH;
}

/// Process exit codes of `radcol` (documented in `radcol --help` and the README).
pub mod exit {
    /// Success.
    pub const OK: i32 = 0;
    /// A check failed (`radcol verify`, `radcol reference`), or a computation had no valid
    /// result (a solve whose radiosity is not finite).
    pub const CHECKS_FAILED: i32 = 1;
    /// Bad input or usage: a flag, a scene file, an argument out of range.
    pub const BAD_INPUT: i32 = 2;
    /// An input could not be read or an output could not be written (disk full, permission,
    /// an output path that is an input).
    pub const IO: i32 = 3;
    /// Standard output was closed by the reader (`radcol … | head`): the code of a process
    /// ended by SIGPIPE.
    pub const BROKEN_PIPE: i32 = 141;
}

/// What is wrong with an input, or why a result cannot be given.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A batch line is not JSON, or not of the expected shape.
    Json(String),
    /// A batch line is not valid UTF-8 (`offset`: the first bad byte in the line).
    NotUtf8 { offset: usize },
    /// A blank batch line (the batch answers it rather than skipping it).
    Blank,
    /// A batch line longer than [`limits::MAX_LINE_BYTES`].
    LineTooLong { bytes: usize },
    /// A required field is absent.
    MissingField(String),
    /// A field that the line's kind does not have (a misspelt key is not silently ignored).
    UnknownField { field: String, expected: String },
    /// A field is of the wrong type or cannot be read.
    Field { field: String, problem: String },
    /// A field's value is outside what the computation accepts.
    Range {
        field: String,
        value: String,
        expected: String,
    },
    /// `--prec` (or a precision) outside [`limits::MIN_PREC_BITS`]..=[`limits::MAX_PREC_BITS`].
    Precision { bits: u64 },
    /// An H function refused its input.
    Kernel(HError),
    /// The collocation integral refused its input.
    Collocation(CollocationError),
    /// A scene file is invalid.
    Scene(SceneError),
    /// The computed value is impossible (not finite, or outside the integral's range): no
    /// value is given.
    Impossible {
        value: String,
        range: String,
        why: String,
    },
    /// The work budget ran out before the result reached its accuracy.
    Budget { what: String },
    /// An output cannot be written where asked.
    Output { path: String, problem: String },
    /// A bug: a panic caught at a batch line (reported, never silent).
    Internal(String),
}

impl Error {
    /// The process exit code this error ends a command with.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Output { .. } => exit::IO,
            Error::Impossible { .. } | Error::Budget { .. } | Error::Internal(_) => {
                exit::CHECKS_FAILED
            }
            _ => exit::BAD_INPUT,
        }
    }

    pub(crate) fn range(field: &str, value: impl fmt::Display, expected: &str) -> Error {
        Error::Range {
            field: field.to_string(),
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }

    pub(crate) fn field(field: &str, problem: impl Into<String>) -> Error {
        Error::Field {
            field: field.to_string(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Json(m) => write!(f, "not valid JSON: {m}"),
            Error::NotUtf8 { offset } => write!(
                f,
                "the line is not valid UTF-8 (bad byte at offset {offset}); each line must be a JSON object in UTF-8"
            ),
            Error::Blank => write!(f, "blank line: expected a JSON object"),
            Error::LineTooLong { bytes } => write!(
                f,
                "the line is {bytes} bytes long, more than the limit of {} bytes",
                limits::MAX_LINE_BYTES
            ),
            Error::MissingField(k) => write!(f, "missing field '{k}'"),
            Error::UnknownField { field, expected } => {
                write!(f, "unknown field '{field}' (expected {expected})")
            }
            Error::Field { field, problem } => write!(f, "field '{field}': {problem}"),
            Error::Range {
                field,
                value,
                expected,
            } => write!(f, "{field} = {value} is out of range: {expected}"),
            Error::Precision { bits } => write!(
                f,
                "precision {bits} bits is out of range: radcol works at {} to {} bits",
                limits::MIN_PREC_BITS,
                limits::MAX_PREC_BITS
            ),
            Error::Kernel(e) => write!(f, "{e}"),
            Error::Collocation(e) => write!(f, "{e}"),
            Error::Scene(e) => write!(f, "{e}"),
            Error::Impossible { value, range, why } => write!(
                f,
                "no reliable value: the computation gave {value}, outside the integral's range {range} ({why})"
            ),
            Error::Budget { what } => write!(f, "work limit reached: {what}"),
            Error::Output { path, problem } => write!(f, "cannot write '{path}': {problem}"),
            Error::Internal(m) => write!(
                f,
                "internal error (a bug in radcol; please report this input): {m}"
            ),
        }
    }
}

impl std::error::Error for Error {}

impl From<HError> for Error {
    fn from(e: HError) -> Self {
        Error::Kernel(e)
    }
}

impl From<CollocationError> for Error {
    fn from(e: CollocationError) -> Self {
        match e {
            CollocationError::Kernel(k) => Error::Kernel(k),
            other => Error::Collocation(other),
        }
    }
}

impl From<SceneError> for Error {
    fn from(e: SceneError) -> Self {
        Error::Scene(e)
    }
}

/// Check a working precision (`--prec`, or a batch's precision) in bits.
pub fn precision(bits: u64) -> Result<u32, Error> {
    if (limits::MIN_PREC_BITS as u64..=limits::MAX_PREC_BITS as u64).contains(&bits) {
        Ok(bits as u32)
    } else {
        Err(Error::Precision { bits })
    }
}

/// clap value parser for `--prec`: the same check as [`precision`].
pub fn parse_precision(s: &str) -> Result<u32, String> {
    let bits: u64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a whole number of bits"))?;
    precision(bits).map_err(|e| e.to_string())
}

/// Check the indices of H_{m,n,p}: p ∈ {2, 4}, m + n ≤ 2 (p = 2) or ≤ 4 (p = 4). Indices
/// beyond u32 are out of range; the others that radcol lacks are [`HError::Unsupported`]. The
/// sum m + n is taken in u64, so a huge m cannot wrap it.
pub fn h_indices(m: u64, n: u64, p: u64) -> Result<(u32, u32, u32), Error> {
    for (name, v) in [("m", m), ("n", n), ("p", p)] {
        if v > 64 {
            return Err(Error::range(
                name,
                v,
                "radcol has H_{m,n,p} for p = 2 (m + n ≤ 2) and p = 4 (m + n ≤ 4)",
            ));
        }
    }
    let (m, n, p) = (m as u32, n as u32, p as u32);
    let supported = match p {
        2 => m + n <= 2,
        4 => m + n <= 4,
        _ => false,
    };
    if !supported {
        return Err(Error::Kernel(HError::Unsupported { m, n, p }));
    }
    Ok((m, n, p))
}

/// Check one f64 input of the standard triangle: finite and, if not zero, a normal number
/// (a subnormal has fewer than 53 significant bits and its square is 0).
pub fn f64_input(name: &str, v: f64) -> Result<f64, Error> {
    if !v.is_finite() {
        return Err(Error::range(name, v, "a finite number"));
    }
    if v != 0.0 && v.abs() < f64::MIN_POSITIVE {
        return Err(Error::range(
            name,
            format!("{v:e}"),
            "0 or a normal f64 (|v| ≥ 2.2e-308); subnormal numbers carry too few bits — use --prec for such magnitudes",
        ));
    }
    Ok(v)
}

/// Check one multiple-precision input: finite, and 0 or within 2^±[`limits::MAX_MP_EXPONENT`].
pub fn mp_input(name: &str, v: &rug::Float) -> Result<(), Error> {
    if !v.is_finite() {
        return Err(Error::range(name, v.to_f64(), "a finite number"));
    }
    if let Some(e) = v.get_exp()
        && e.abs() > limits::MAX_MP_EXPONENT
    {
        return Err(Error::range(
            name,
            format!("about 2^{e}"),
            &format!(
                "0 or a magnitude between 2^-{m} and 2^{m} (about 10^±315 000)",
                m = limits::MAX_MP_EXPONENT
            ),
        ));
    }
    Ok(())
}

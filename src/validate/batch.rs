//! The batch driver of `radcol eval --batch` and `radcol collocate --batch`: one answer line per
//! input line, in order, whatever the line holds.
//!
//! A line is read as bytes (at most [`limits::MAX_LINE_BYTES`]; the rest of a longer line is
//! skipped and the line answered with [`Error::LineTooLong`]), its `\n` or `\r\n` removed;
//! invalid UTF-8 is answered with [`Error::NotUtf8`], a blank line with [`Error::Blank`], and
//! everything else by the caller's function. A panic in that function (a bug) is caught,
//! counted and answered with [`Error::Internal`], so that one line never ends the batch.
//! Only a failure to read the input or to write the answers stops it (an `io::Error`).

use super::{Error, limits};
use serde_json::{Value, json};
use std::io::{self, BufRead, Write};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// What a batch did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Input lines read (= answer lines written).
    pub lines: usize,
    /// Lines answered with {"error": …}.
    pub errors: usize,
    /// Lines whose evaluation panicked (each answered with an internal error).
    pub panics: usize,
}

/// The answer line of an error.
pub fn error_line(e: &Error) -> Value {
    json!({ "error": e.to_string() })
}

/// Read the next line (without its line end) into `buf`: `Ok(None)` at the end of the input,
/// `Ok(Some(Err(..)))` for a line longer than the limit (its rest skipped).
fn next_line<R: BufRead>(
    input: &mut R,
    buf: &mut Vec<u8>,
) -> io::Result<Option<Result<(), Error>>> {
    buf.clear();
    let n = <&mut R as io::Read>::take(input, limits::MAX_LINE_BYTES as u64 + 1)
        .read_until(b'\n', buf)?;
    if n == 0 {
        return Ok(None);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
        return Ok(Some(Ok(())));
    }
    if buf.len() <= limits::MAX_LINE_BYTES {
        // the last line, without a line end
        return Ok(Some(Ok(())));
    }
    let mut total = buf.len();
    loop {
        let (found, used) = {
            let b = input.fill_buf()?;
            if b.is_empty() {
                (true, 0)
            } else {
                match b.iter().position(|&c| c == b'\n') {
                    Some(i) => (true, i + 1),
                    None => (false, b.len()),
                }
            }
        };
        input.consume(used);
        total += used;
        if found {
            break;
        }
    }
    buf.clear();
    Ok(Some(Err(Error::LineTooLong { bytes: total })))
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<String>()
        .cloned()
        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "panic".to_string())
}

/// Answer every line of `input` with `answer(line)` (a JSON value written as one line), in
/// order; see the module docs for the lines `answer` never sees.
pub fn run<R: BufRead, W: Write, F: FnMut(&str) -> Value>(
    mut input: R,
    mut out: W,
    mut answer: F,
) -> io::Result<Stats> {
    let mut stats = Stats::default();
    let mut buf = Vec::new();
    while let Some(read) = next_line(&mut input, &mut buf)? {
        let v = match read {
            Err(e) => error_line(&e),
            Ok(()) => match std::str::from_utf8(&buf) {
                Err(e) => error_line(&Error::NotUtf8 {
                    offset: e.valid_up_to(),
                }),
                Ok(line) if line.trim().is_empty() => error_line(&Error::Blank),
                Ok(line) => match catch_unwind(AssertUnwindSafe(|| answer(line))) {
                    Ok(v) => v,
                    Err(p) => {
                        stats.panics += 1;
                        error_line(&Error::Internal(panic_message(&*p)))
                    }
                },
            },
        };
        if v.get("error").is_some() {
            stats.errors += 1;
        }
        stats.lines += 1;
        writeln!(out, "{v}")?;
    }
    out.flush()?;
    Ok(stats)
}

/// The exit code and message for a batch's I/O failure: a closed reader ends quietly with
/// [`super::exit::BROKEN_PIPE`], anything else is [`super::exit::IO`].
pub fn io_exit(e: &io::Error) -> i32 {
    if e.kind() == io::ErrorKind::BrokenPipe {
        super::exit::BROKEN_PIPE
    } else {
        eprintln!("radcol: {e}");
        super::exit::IO
    }
}

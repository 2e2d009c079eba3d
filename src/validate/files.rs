//! Output files and standard output, written so that nothing is lost or half-written:
//!
//! - [`prepare`] checks every output path *before* the work: not a directory, not the same
//!   file as an input (e.g. `--vtk` onto the scene file), not the same file twice, and its
//!   directory writable — by creating the temporary file the result will be written to;
//! - [`commit`] writes every temporary file whole first, and only when all are written renames
//!   them onto their destinations: a full disk leaves the destinations as they were (no file
//!   of the pair written and the other not); outputs that are not regular files (`/dev/null`,
//!   a pipe) are written directly;
//! - [`print()`] writes to standard output with the error returned rather than a panic
//!   (`> /dev/full`), and [`print_exit`] turns it into the exit code.

use super::{Error, exit};
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// An output file prepared before the work.
#[derive(Debug)]
pub struct Output {
    dest: PathBuf,
    /// The temporary file (same directory) renamed onto `dest` by [`commit`]; `None` when
    /// `dest` is not a regular file and is written directly.
    tmp: Option<PathBuf>,
    file: Option<File>,
}

impl Drop for Output {
    fn drop(&mut self) {
        if let Some(t) = &self.tmp {
            let _ = fs::remove_file(t);
        }
    }
}

fn err(path: &Path, problem: impl Into<String>) -> Error {
    Error::Output {
        path: path.display().to_string(),
        problem: problem.into(),
    }
}

/// The absolute path a (possibly not yet existing) file would have.
fn resolved(p: &Path) -> PathBuf {
    if let Ok(c) = fs::canonicalize(p) {
        return c;
    }
    let parent = match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let base = fs::canonicalize(&parent).unwrap_or(parent);
    match p.file_name() {
        Some(n) => base.join(n),
        None => base,
    }
}

#[cfg(unix)]
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
        _ => resolved(a) == resolved(b),
    }
}

#[cfg(not(unix))]
fn same_file(a: &Path, b: &Path) -> bool {
    resolved(a) == resolved(b)
}

/// Check the output paths against each other and the inputs, and create their temporary
/// files; nothing is written to the destinations yet.
pub fn prepare(outputs: &[&Path], inputs: &[&Path]) -> Result<Vec<Output>, Error> {
    let mut prepared = Vec::with_capacity(outputs.len());
    for (k, &dest) in outputs.iter().enumerate() {
        if let Some(i) = inputs.iter().find(|i| same_file(dest, i)) {
            return Err(err(
                dest,
                format!(
                    "it is the input '{}'; radcol never writes over its input",
                    i.display()
                ),
            ));
        }
        if outputs[..k].iter().any(|o| same_file(dest, o)) {
            return Err(err(dest, "the same file is given for two outputs"));
        }
        let meta = fs::metadata(dest).ok();
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(err(dest, "it is a directory"));
        }
        if meta.as_ref().is_some_and(|m| !m.is_file()) {
            // a device or a pipe: written directly (a rename would replace it)
            let file = OpenOptions::new()
                .write(true)
                .open(dest)
                .map_err(|e| err(dest, e.to_string()))?;
            prepared.push(Output {
                dest: dest.to_path_buf(),
                tmp: None,
                file: Some(file),
            });
            continue;
        }
        let name = dest
            .file_name()
            .ok_or_else(|| err(dest, "not a file name"))?
            .to_string_lossy();
        let tmp = dest.with_file_name(format!(".{name}.radcol-{}-{k}.tmp", std::process::id()));
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
            .map_err(|e| err(dest, format!("cannot create a file in its directory: {e}")))?;
        prepared.push(Output {
            dest: dest.to_path_buf(),
            tmp: Some(tmp),
            file: Some(file),
        });
    }
    Ok(prepared)
}

impl Output {
    pub fn path(&self) -> &Path {
        &self.dest
    }
}

/// Write `contents[i]` to `outputs[i]`: every temporary file whole first, then the renames;
/// on any failure no destination has been replaced (temporary files are removed).
pub fn commit(mut outputs: Vec<Output>, contents: &[&[u8]]) -> Result<(), Error> {
    assert_eq!(outputs.len(), contents.len(), "one content per output");
    for (o, c) in outputs.iter_mut().zip(contents) {
        if o.tmp.is_none() {
            continue;
        }
        let mut f = o.file.take().expect("prepared file");
        f.write_all(c)
            .and_then(|_| f.sync_all())
            .map_err(|e| err(&o.dest, e.to_string()))?;
    }
    for (o, c) in outputs.iter_mut().zip(contents) {
        match o.tmp.take() {
            Some(tmp) => {
                if let Err(e) = fs::rename(&tmp, &o.dest) {
                    o.tmp = Some(tmp);
                    return Err(err(&o.dest, e.to_string()));
                }
            }
            None => {
                let mut f = o.file.take().expect("prepared file");
                f.write_all(c)
                    .and_then(|_| f.flush())
                    .map_err(|e| err(&o.dest, e.to_string()))?;
            }
        }
    }
    Ok(())
}

/// Write `text` to standard output and flush it.
pub fn print(text: &str) -> io::Result<()> {
    let stdout = io::stdout();
    let mut lock = stdout.lock();
    lock.write_all(text.as_bytes())?;
    lock.flush()
}

/// [`print()`], with a failure reported on stderr and turned into an exit code ([`exit::IO`],
/// or [`exit::BROKEN_PIPE`] quietly when the reader closed the pipe).
pub fn print_exit(command: &str, text: &str) -> i32 {
    match print(text) {
        Ok(()) => exit::OK,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => exit::BROKEN_PIPE,
        Err(e) => {
            eprintln!("radcol {command}: cannot write to standard output: {e}");
            exit::IO
        }
    }
}

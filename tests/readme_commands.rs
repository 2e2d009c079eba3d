//! Every command in README.md runs as written: the indented and fenced shell lines that start
//! with `radcol `, `cargo run` or `echo … | radcol` are run in order (room.json is made by an
//! earlier line) by `sh -c` in a fresh directory, with the built `radcol` first on PATH and
//! the repository's `reference/` linked in; each must exit 0 and print something (or fill the
//! file it redirects to). The few that take minutes are listed in [`EXCEPTIONS`] with the
//! reason, and either skipped or run as a stated quick variant.

use std::path::{Path, PathBuf};
use std::process::Command;

/// README lines not run as written: (the line, a quick variant to run instead or None to
/// skip, why).
const EXCEPTIONS: &[(&str, Option<&str>, &str)] = &[
    (
        "cargo run --release -- tables",
        None,
        "Tables 1–6 in full (about 30 s on 2 cores, more in CI); its tables run below as `radcol tables --table N`",
    ),
    (
        "cargo test --release",
        None,
        "the test suite this test is part of",
    ),
    (
        "radcol report",
        None,
        "regenerates every page of docs/ (minutes); tests/report_pages.rs covers the pages",
    ),
    (
        "radcol reference --out reference/h4.tsv",
        None,
        "minutes at 512 bits, and it would write into the repository; tests/reference.rs checks the table",
    ),
    (
        "radcol solve 1 --k 64 --json > /dev/null",
        Some("radcol solve 1 --k 8 --solver gmres --json > /dev/null"),
        "16 384 elements take 20–80 s and 1.4 GB; the variant runs the same GMRES path on 256",
    ),
    (
        "radcol sweep --quick --json",
        Some("radcol sweep --quick --kernel Li2 --json"),
        "every kernel takes minutes on a loaded machine; the variant sweeps one kernel",
    ),
    (
        "radcol verify",
        Some("radcol verify --points 200"),
        "2000 points per region take about 10 s under load; the same checks on fewer points",
    ),
    (
        "radcol verify --json",
        Some("radcol verify --json --points 200"),
        "as `radcol verify`",
    ),
];

/// README lines whose documented outcome includes exit code 1: (the line, why).
const MAY_EXIT_1: &[(&str, &str)] = &[(
    "radcol hunt --kernel collocation --budget 400",
    "the README says it exits 1 on a find above --bound, and the hunt for issue 11's defects finds some",
)];

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The shell command lines of the README, in order, with trailing `# comments` removed.
fn readme_commands(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fence: Option<String> = None;
    for line in text.lines() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("```") {
            fence = match fence {
                Some(_) => None,
                None => Some(rest.trim().to_string()),
            };
            continue;
        }
        let in_shell_fence = matches!(
            fence.as_deref(),
            Some("" | "sh" | "bash" | "shell" | "console")
        );
        let indented = fence.is_none() && line.starts_with("    ");
        if !(in_shell_fence || indented) {
            continue;
        }
        let t = t.strip_prefix("$ ").unwrap_or(t);
        let is_cmd = t.starts_with("radcol ")
            || t.starts_with("cargo run")
            || t.starts_with("cargo test")
            || (t.starts_with("echo ") && t.contains("| radcol"));
        if !is_cmd {
            continue;
        }
        out.push(strip_comment(t).to_string());
    }
    out
}

/// The line without a trailing shell comment (a `#` after whitespace, outside quotes).
fn strip_comment(line: &str) -> &str {
    let (mut single, mut double) = (false, false);
    let mut prev_space = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' if !double => single = !single,
            '"' if !single => double = !double,
            '#' if !single && !double && prev_space => return line[..i].trim_end(),
            _ => {}
        }
        prev_space = c.is_whitespace();
    }
    line.trim_end()
}

/// Where the line sends its standard output: `None` for the terminal, `Some(path)` for
/// `> path`.
fn redirect(line: &str) -> Option<&str> {
    let i = line.rfind(" > ")?;
    line[i + 3..].split_whitespace().next()
}

#[test]
fn comment_stripping_and_redirects() {
    assert_eq!(
        strip_comment("radcol scene 3 > room.json   # a scene"),
        "radcol scene 3 > room.json"
    );
    assert_eq!(
        strip_comment("echo '{\"a\": \"#1\"}' | radcol eval --batch"),
        "echo '{\"a\": \"#1\"}' | radcol eval --batch"
    );
    assert_eq!(redirect("radcol scene 3 > room.json"), Some("room.json"));
    assert_eq!(redirect("radcol plan room.json --n 512"), None);
}

#[test]
fn every_readme_command_runs() {
    let text = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let commands = readme_commands(&text);
    assert!(
        commands.len() >= 20,
        "found only {} README commands: {commands:#?}",
        commands.len()
    );
    for (line, _, _) in EXCEPTIONS {
        assert!(
            commands.iter().any(|c| c == line),
            "exception '{line}' is no longer in the README: remove it"
        );
    }
    let dir = std::env::temp_dir().join(format!("radcol-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::os::unix::fs::symlink(repo().join("reference"), dir.join("reference")).unwrap();
    let bin = Path::new(env!("CARGO_BIN_EXE_radcol")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut failures = Vec::new();
    let mut ran = 0;
    for line in &commands {
        let run = match EXCEPTIONS.iter().find(|(l, _, _)| l == line) {
            Some((_, None, why)) => {
                eprintln!("skipped: {line} ({why})");
                continue;
            }
            Some((_, Some(variant), why)) => {
                eprintln!("quick variant: {variant} for {line} ({why})");
                variant.to_string()
            }
            None => line.clone(),
        };
        let out = Command::new("sh")
            .arg("-c")
            .arg(&run)
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap();
        ran += 1;
        let code = out.status.code();
        let ok_codes: &[i32] = if MAY_EXIT_1.iter().any(|(l, _)| l == line) {
            &[0, 1]
        } else {
            &[0]
        };
        if !code.is_some_and(|c| ok_codes.contains(&c)) {
            failures.push(format!(
                "{run}: exit {code:?}\n{}",
                String::from_utf8_lossy(&out.stderr)
            ));
            continue;
        }
        let printed = match redirect(&run) {
            Some("/dev/null") => true,
            Some(file) => std::fs::metadata(dir.join(file)).is_ok_and(|m| m.len() > 0),
            None => !out.stdout.is_empty(),
        };
        if !printed {
            failures.push(format!("{run}: printed nothing"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(ran >= 15, "only {ran} commands ran");
    assert!(
        failures.is_empty(),
        "README commands failed:\n{}",
        failures.join("\n")
    );
}

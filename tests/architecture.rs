//! The layering of docs/architecture.md, checked on the source text: no file outside
//! `src/cli/` (tests, benches and examples included) uses the command line; the kernel files
//! import each other without a cycle; no file cites the team's notes or a path outside the
//! repository. Independent of the code it checks: it reads the files as text.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// What the layering forbids, spelt in pieces so that this file does not contain it.
const CLI_PATHS: [&str; 2] = [concat!("crate", "::cli"), concat!("radcol", "::cli")];
const CITATIONS: [&str; 4] = [
    concat!("SP", "EC §"),
    concat!("SP", "EC.md"),
    concat!("sha", "red/"),
    concat!("paper", ".txt"),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The file's text without comment lines (so that prose naming a module is not an import).
fn code(p: &Path) -> String {
    std::fs::read_to_string(p)
        .unwrap()
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn nothing_outside_the_cli_uses_it() {
    let mut files = Vec::new();
    for d in ["src", "tests", "benches", "examples"] {
        rust_files(&root().join(d), &mut files);
    }
    let cli = root().join("src/cli");
    let offenders: Vec<_> = files
        .iter()
        .filter(|p| !p.starts_with(&cli) && !p.ends_with("src/main.rs"))
        .filter(|p| {
            let c = code(p);
            CLI_PATHS.iter().any(|x| c.contains(x))
        })
        .collect();
    assert!(offenders.is_empty(), "files using the CLI: {offenders:?}");
}

#[test]
fn kernel_files_import_each_other_without_a_cycle() {
    let dir = root().join("src/kernels");
    let mut files = Vec::new();
    rust_files(&dir, &mut files);
    let name = |p: &Path| p.file_stem().unwrap().to_string_lossy().into_owned();
    let mods: BTreeSet<String> = files.iter().map(|p| name(p)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for p in &files {
        let m = name(p);
        if m == "mod" {
            continue; // the module root declares and re-exports, it computes nothing
        }
        let c = code(p);
        let mut deps = BTreeSet::new();
        for prefix in ["super::", "crate::kernels::"] {
            for (i, _) in c.match_indices(prefix) {
                let rest = &c[i + prefix.len()..];
                // `super::{a, b::c}` or `super::a`
                let items: Vec<&str> = if let Some(inner) = rest.strip_prefix('{') {
                    inner.split('}').next().unwrap().split(',').collect()
                } else {
                    vec![rest]
                };
                for it in items {
                    let id: String = it
                        .trim()
                        .chars()
                        .take_while(|ch| ch.is_alphanumeric() || *ch == '_')
                        .collect();
                    if mods.contains(&id) && id != m && id != "mod" {
                        deps.insert(id);
                    }
                }
            }
        }
        graph.insert(m, deps);
    }
    assert!(graph.len() >= 10, "kernel files found: {:?}", graph.keys());
    // depth-first search for a back edge
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) {
        if done.contains(n) {
            return;
        }
        stack.push(n.to_string());
        for d in g.get(n).into_iter().flatten() {
            assert!(
                !stack.contains(d),
                "import cycle among the kernel files: {stack:?} → {d}"
            );
            visit(d, g, stack, done);
        }
        stack.pop();
        done.insert(n.to_string());
    }
    let mut done = BTreeSet::new();
    for n in graph.keys() {
        visit(n, &graph, &mut Vec::new(), &mut done);
    }
    // no route calls back into the dispatcher
    for (m, deps) in &graph {
        assert!(
            !deps.contains("dispatch"),
            "{m} calls back into the dispatcher"
        );
    }
}

#[test]
fn no_file_cites_the_team_notes_or_a_path_outside_the_repository() {
    let mut files = Vec::new();
    for d in ["src", "tests", "benches", "examples", "docs", "reference"] {
        rust_files(&root().join(d), &mut files);
    }
    for d in ["docs", "reference"] {
        for e in walk(&root().join(d)) {
            if e.extension().is_some_and(|x| x == "md" || x == "py") {
                files.push(e);
            }
        }
    }
    files.push(root().join("README.md"));
    for p in files {
        let text = std::fs::read_to_string(&p).unwrap();
        for bad in CITATIONS {
            assert!(!text.contains(bad), "{} cites '{bad}'", p.display());
        }
    }
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

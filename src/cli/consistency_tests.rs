//! The command line's consistency, on clap's command tree: help on every flag and subcommand,
//! every command's `--help` ending with its exit codes, `--threads` (default all cores) on
//! exactly the commands whose work runs in parallel, and the decision of `radcol verify`'s
//! exit code. The binary's behaviour is tested in tests/cli_consistency.rs.

use clap::CommandFactory;

/// Every argument of `cmd` and of its subcommands, recursively: (path, argument id, help).
fn walk(cmd: &clap::Command, path: &str, out: &mut Vec<(String, String, bool)>) {
    for a in cmd.get_arguments() {
        let id = a.get_id().as_str();
        if id == "help" || id == "version" {
            continue;
        }
        let has = a
            .get_help()
            .is_some_and(|h| !h.to_string().trim().is_empty())
            || a.get_long_help()
                .is_some_and(|h| !h.to_string().trim().is_empty());
        out.push((path.to_string(), id.to_string(), has));
    }
    for s in cmd.get_subcommands() {
        if s.get_name() == "help" {
            continue;
        }
        walk(s, &format!("{path} {}", s.get_name()), out);
    }
}

#[test]
fn every_argument_and_subcommand_has_help_and_exit_codes() {
    let cmd = super::Cli::command();
    let mut args = Vec::new();
    walk(&cmd, "radcol", &mut args);
    assert!(
        args.len() > 60,
        "the walk found only {} arguments",
        args.len()
    );
    let missing: Vec<_> = args
        .iter()
        .filter(|(_, _, has)| !has)
        .map(|(p, id, _)| format!("{p} --{id}"))
        .collect();
    assert!(missing.is_empty(), "arguments without help: {missing:?}");
    fn subs(cmd: &clap::Command, path: &str, bad: &mut Vec<String>) {
        for s in cmd.get_subcommands() {
            let p = format!("{path} {}", s.get_name());
            if s.get_about().is_none() {
                bad.push(format!("{p}: no about"));
            }
            let after = s
                .get_after_help()
                .map(|h| h.to_string())
                .unwrap_or_default();
            if !after.starts_with("Exit codes: 0") {
                bad.push(format!("{p}: --help does not end with its exit codes"));
            }
            subs(s, &p, bad);
        }
    }
    let mut bad = Vec::new();
    subs(&cmd, "radcol", &mut bad);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn threads_is_on_every_parallel_command_and_nowhere_else() {
    let cmd = super::Cli::command();
    let parallel = [
        "verify",
        "sweep",
        "report",
        "tables",
        "assemble",
        "plan",
        "solve",
        "viewfactors",
    ];
    for s in cmd.get_subcommands() {
        let has = s.get_arguments().any(|a| a.get_id() == "threads");
        let name = s.get_name();
        assert_eq!(
            has,
            parallel.contains(&name),
            "radcol {name}: --threads {}",
            if has { "present" } else { "missing" }
        );
        if has {
            let a = s.get_arguments().find(|a| a.get_id() == "threads").unwrap();
            let d: Vec<_> = a.get_default_values().iter().collect();
            assert_eq!(
                d,
                ["0"],
                "radcol {name}: --threads defaults to all cores (0)"
            );
        }
    }
}

#[test]
fn verify_failure_decision() {
    use super::verify::failures;
    use crate::verify::reference::RowCheck;
    let row = |err: f64, digits: f64| RowCheck {
        id: "t".into(),
        kernel: "H_0_0_4".into(),
        stable_rel_err: err,
        stable_ulps: 0.0,
        paper_rel_err: Some(1.0),
        mp256_digits: digits,
    };
    // the paper form's error (1.0) is not checked
    assert!(failures(&[row(1e-16, 45.0)], &[], 1e-14).is_empty());
    assert_eq!(failures(&[row(2e-14, 45.0)], &[], 1e-14).len(), 1);
    assert_eq!(failures(&[row(1e-16, 30.0)], &[], 1e-14).len(), 1);
    // a NaN error is a failure, not a pass
    assert_eq!(failures(&[row(f64::NAN, f64::NAN)], &[], 1e-14).len(), 2);
}

#[test]
fn the_walk_finds_an_argument_without_help() {
    // the check above can fail: a bare argument, one level down, is reported
    let c = clap::Command::new("x")
        .arg(clap::Arg::new("documented").long("documented").help("h"))
        .subcommand(clap::Command::new("s").arg(clap::Arg::new("bare").long("bare")));
    let mut v = Vec::new();
    walk(&c, "x", &mut v);
    assert!(
        v.contains(&("x".into(), "documented".into(), true)),
        "{v:?}"
    );
    assert!(v.contains(&("x s".into(), "bare".into(), false)), "{v:?}");
}

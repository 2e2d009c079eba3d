//! docs/hunt.md as the report's hunt page writes it (`verify::report::hunt_page`), on a small
//! budget: one row per kernel and, for the collocation integral, one per f64 route the hunt
//! met, each with the `radcol hunt` command that reproduces it; and the command does: the
//! CLI's JSON for it names the same worst relative error and the same routes.

use radcol::verify::methods::Kernel;
use radcol::verify::report::hunt_page;
use std::process::Command;

mod common;

#[test]
fn hunt_page_rows_reproduce_with_their_command() {
    let dir = std::env::temp_dir().join(format!("radcol-hunt-page-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let kernels = [Kernel::Colloc, Kernel::H { m: 0, n: 0, p: 4 }];
    let page = hunt_page::write_page_with(&dir, &kernels, (60, 8), true, &mut |_| {}).unwrap();
    let md = std::fs::read_to_string(dir.join(&page)).unwrap();
    common::assert_tables_not_ragged(&md);
    let cmd = "radcol hunt --kernel collocation --budget 60 --seed 1";
    assert!(md.contains(cmd), "{md}");
    assert!(
        md.contains("radcol hunt --kernel H_0_0_4 --budget 8 --seed 1"),
        "{md}"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_radcol"))
        .args([
            "hunt",
            "--kernel",
            "collocation",
            "--budget",
            "60",
            "--seed",
            "1",
        ])
        .arg("--json")
        .output()
        .unwrap();
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = &j["results"][0];
    let worst_row = md
        .lines()
        .find(|l| l.starts_with("| collocation | all |"))
        .expect("the worst row");
    assert!(
        worst_row.contains(&format!("{:.2e}", r["rel"].as_f64().unwrap())),
        "{worst_row} against {r}"
    );
    let routes = r["routes"].as_array().unwrap();
    assert!(!routes.is_empty());
    for f in routes {
        let route = f["route"].as_str().unwrap();
        let line = md
            .lines()
            .find(|l| l.starts_with(&format!("| collocation | {route} |")))
            .unwrap_or_else(|| panic!("no row for route {route}"));
        assert!(line.contains(&format!("{:.2e}", f["rel"].as_f64().unwrap())));
    }
    std::fs::remove_dir_all(&dir).ok();
}

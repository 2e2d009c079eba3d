//! docs/viewfactors.md as `radcol report --page viewfactors` writes it
//! (`verify::report::vf_page`), in its quick form: the classical rows carry the published
//! unit-cube values (the digits, also Howell C-11 and C-14), radcol's error on every
//! classical row is within the 1e-13 it is held to, and the page says the command that made it.

use radcol::verify::report::vf_page;

mod common;

/// The number in column `col` (0-based, between the pipes) of the row starting with `start`.
fn cell(md: &str, start: &str, col: usize) -> f64 {
    let line = md
        .lines()
        .find(|l| l.starts_with(start))
        .unwrap_or_else(|| panic!("no row {start}"));
    let cells: Vec<&str> = line.split('|').map(str::trim).collect();
    cells[col + 1]
        .trim_end_matches('×')
        .parse()
        .unwrap_or_else(|e| panic!("{line}: column {col}: {e}"))
}

#[test]
fn viewfactor_page_rows_match_the_classical_values() {
    let dir = std::env::temp_dir().join(format!("radcol-vf-page-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = vf_page::write_page(&dir, true, &mut |_| {}).unwrap();
    let md = std::fs::read_to_string(dir.join(&page)).unwrap();
    common::assert_tables_not_ragged(&md);
    assert!(md.contains("radcol report --page viewfactors"), "{md}");
    // the values for the unit cube (Howell C-11 and C-14 with unit sides)
    let opp = cell(&md, "| unit cube, opposite faces", 1);
    let adj = cell(&md, "| unit cube, adjacent faces", 1);
    assert!((opp - 0.199_824_895_698_387_38).abs() < 1e-16, "{opp}");
    assert!((adj - 0.200_043_776_075_403_16).abs() < 1e-16, "{adj}");
    // radcol's column on every classical row
    let mut rows = 0;
    let section = md
        .split("## Classical configurations")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .unwrap();
    for line in section
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| configuration"))
    {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let e: f64 = cells[3].parse().unwrap_or_else(|e| panic!("{line}: {e}"));
        assert!(e <= 1e-13, "{line}");
        rows += 1;
    }
    assert!(rows >= 10, "{rows} classical rows");
    assert!(dir.join("plots/viewfactor_error.svg").exists());
    std::fs::remove_dir_all(&dir).ok();
}

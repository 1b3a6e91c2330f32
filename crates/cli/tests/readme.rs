//! The README shows what the binary prints: the `simulate` example and the demo table.

mod common;

#[test]
fn readme_simulate_example_is_current() {
    let readme = include_str!("../../../README.md");
    let scenario = readme
        .split("cat > scenario.json <<'EOF'\n")
        .nth(1)
        .and_then(|rest| rest.split("\nEOF\n").next())
        .expect("the README has the scenario");
    let shown = readme
        .split("prints one line (wrapped here at each state):\n\n```json\n")
        .nth(1)
        .and_then(|rest| rest.split("\n```").next())
        .expect("the README shows the output");
    let out = common::simulate(scenario);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(out.stdout.trim_end(), shown.replace("\n ", ""));
}

#[test]
fn readme_demo_table_is_current() {
    let readme = include_str!("../../../README.md");
    let path = common::temp_path("readme-demo.svg");
    let mut table = Vec::new();
    kinetics2d_cli::demo::run_demo(&mut table, &path).unwrap();
    std::fs::remove_file(&path).unwrap();
    let table = String::from_utf8(table).unwrap();
    let mut lines = 0;
    for line in table.lines().filter(|l| !l.starts_with("plot written to")) {
        assert!(
            readme.contains(line),
            "the README lacks the demo line `{line}`"
        );
        lines += 1;
    }
    assert_eq!(lines, 6);
}

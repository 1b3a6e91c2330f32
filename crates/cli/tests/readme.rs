//! The README's `simulate` example prints exactly the output the README shows.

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

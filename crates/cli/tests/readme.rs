//! The README shows what the binary prints: the `simulate` example, the demo table and the
//! dataset example of `verify`.

mod common;

/// The text of `readme` between the first `start` and the next `end`.
fn between<'a>(readme: &'a str, start: &str, end: &str) -> &'a str {
    readme
        .split(start)
        .nth(1)
        .and_then(|rest| rest.split(end).next())
        .unwrap_or_else(|| panic!("the README has {start:?} ... {end:?}"))
}

/// The README's JSON block after the paragraph ending in `intro`.
fn shown_json<'a>(readme: &'a str, intro: &str) -> &'a str {
    between(readme, &format!("{intro}\n\n```json\n"), "\n```")
}

#[test]
fn readme_simulate_example_is_current() {
    let readme = include_str!("../../../README.md");
    let scenario = between(readme, "cat > scenario.json <<'EOF'\n", "\nEOF\n");
    let shown = shown_json(readme, "prints one line (wrapped here at each state):");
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

/// The shell block of the README that starts with `first_line`, up to its closing fence.
fn readme_block(first_line: &str) -> String {
    let readme = include_str!("../../../README.md");
    let block = between(readme, &format!("```sh\n{first_line}\n"), "\n```");
    format!("{first_line}\n{block}\n")
}

#[test]
fn readme_plot_is_made_by_the_command_it_prints() {
    let dir = common::temp_dir("readme-turn");
    std::fs::create_dir(dir.join("docs")).unwrap();
    let out = common::shell(&readme_block("cat > turn.json <<'EOF'"), &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    let made = std::fs::read_to_string(dir.join("docs/turn.svg")).unwrap();
    let shown = include_str!("../../../docs/turn.svg");
    assert!(
        made == shown,
        "docs/turn.svg is not what the README's command makes: run the block in the README's \
         `Plots` paragraph from the repository's top folder"
    );
    let readme = include_str!("../../../README.md");
    assert!(readme.contains("![The U-turn"), "the README shows the plot");
    // The pipe the README prints verifies the run.
    let pipe = "kinetics2d simulate turn.json --actions turn.csv | kinetics2d verify -";
    assert!(readme.contains(pipe));
    let out = common::shell(pipe, &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(common::json(&out.stdout)["valid"], true);
    // The CSV error the README shows is the one the binary prints.
    let csv = std::fs::read_to_string(dir.join("turn.csv")).unwrap();
    let mut lines: Vec<&str> = csv.lines().collect();
    lines[2] = "1.0,fast";
    std::fs::write(dir.join("turn.csv"), lines.join("\n")).unwrap();
    let out = common::shell("kinetics2d simulate turn.json --actions turn.csv", &dir);
    assert_eq!(out.code, Some(2), "{out:?}");
    let shown = "error: turn.csv row 3, column steer: \"fast\" is not a number";
    assert!(readme.contains(&format!("`{shown}`")));
    assert_eq!(out.stderr.trim_end(), shown);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn readme_help_claims_hold() {
    // "`simulate --help` and `verify --help` list every model's parameters with their units
    // and defaults".
    for sub in ["simulate", "verify"] {
        let out = common::run(&[sub, "--help"], b"");
        assert!(
            out.stdout
                .contains("single_track_drift\n    lf  (number, required)"),
            "{sub}"
        );
    }
}

#[test]
fn readme_dataset_example_is_current() {
    let dir = common::temp_dir("readme-dataset");
    let out = common::shell(&readme_block("cat > car.json <<'EOF'"), &dir);
    let readme = include_str!("../../../README.md");
    let shown = shown_json(
        readme,
        "prints one line (wrapped here at each track and at the summary) and exits 1:",
    );
    assert_eq!(out.code, Some(1), "{out:?}");
    assert_eq!(out.stdout.trim_end(), shown.replace("\n ", ""));
    // The figures of the sentence after it.
    let report = common::json(&out.stdout);
    let rejected = &report["tracks"][1]["transitions"][1]["violations"][0];
    assert_eq!(rejected["check"], "displacement");
    assert!(readme.contains("Track 8 moves 3.58 m from frame 100 to 200"));
    assert!((rejected["value"].as_f64().unwrap() - 3.58).abs() < 1e-9);
    assert!((rejected["limit"].as_f64().unwrap() - (0.555 + 0.2)).abs() < 1e-3);
    std::fs::remove_dir_all(&dir).unwrap();
}

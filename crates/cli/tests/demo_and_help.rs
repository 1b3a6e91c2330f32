//! `kinetics2d demo`, `--help` and `--version` through the built binary.

mod common;

#[test]
fn demo_writes_the_svg_and_prints_the_table() {
    let path = common::temp_path("demo.svg");
    let out = common::run(&["demo", "--output", path.to_str().unwrap()], b"");
    assert_eq!(out.code, Some(0), "{out:?}");
    let svg = std::fs::read_to_string(&path).expect("the SVG is written");
    std::fs::remove_file(&path).unwrap();
    assert!(
        out.stdout
            .contains(&format!("plot written to {}", path.display())),
        "{}",
        out.stdout
    );
    for name in [
        "point_mass",
        "single_track_kinematics",
        "single_track_dynamics",
        "single_track_drift",
    ] {
        assert!(out.stdout.contains(name), "{name} not in {}", out.stdout);
    }
    assert!(!out.stdout.contains("not run"), "{}", out.stdout);
    assert!(out.stdout.contains("verify"));
    assert!(!out.stdout.contains("REFUSED"), "{}", out.stdout);
    assert!(svg.starts_with("<?xml"));
    assert!(svg.trim_end().ends_with("</svg>"));
    for label in [
        "x [m]",
        "y [m]",
        "speed [m/s]",
        "heading [rad]",
        "time t [s]",
    ] {
        assert!(svg.contains(label), "no `{label}` in the SVG");
    }
    // The legend names every model that ran, in its colour.
    for line in out.stdout.lines().skip(2) {
        if let Some(name) = line.split_whitespace().next().filter(|n| n.contains('_')) {
            if !line.starts_with("not run") {
                assert!(
                    svg.contains(&format!(">{name}</text>")),
                    "{name} not in the legend"
                );
            }
        }
    }
    assert!(svg.matches("<polyline").count() >= 4);
}

#[test]
fn demo_refuses_an_unwritable_path() {
    let out = common::run(&["demo", "--output", "/nonexistent/dir/demo.svg"], b"");
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty());
    assert!(
        out.stderr
            .starts_with("error: --output /nonexistent/dir/demo.svg: cannot write"),
        "{out:?}"
    );
}

#[test]
fn the_demo_ends_at_rest_and_verifies() {
    let path = common::temp_path("demo-rest.svg");
    let runs = kinetics2d_cli::demo::run_demo(Vec::new(), &path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(runs.len(), 4);
    for run in &runs {
        let last = run.states.last().unwrap();
        assert!(
            last.speed.abs() < 1e-9,
            "{} ends at {} m/s",
            run.name,
            last.speed
        );
        assert!(run.verified, "{} refused by its own verify", run.name);
        // A left turn of about 90°: the car ends up north of the start, moving north.
        assert!(
            last.position.y > 20.0,
            "{}: y = {}",
            run.name,
            last.position.y
        );
        assert!(run.max_lateral_accel > 1.0 && run.max_lateral_accel < 8.0);
    }
}

#[test]
fn help_explains_with_examples() {
    let out = common::run(&["--help"], b"");
    assert_eq!(out.code, Some(0), "{out:?}");
    for word in ["simulate", "verify", "demo", "Examples:", "kinetics2d demo"] {
        assert!(out.stdout.contains(word), "no `{word}` in --help");
    }
    for sub in ["simulate", "verify", "plot", "demo"] {
        let out = common::run(&[sub, "--help"], b"");
        assert_eq!(out.code, Some(0), "{out:?}");
        assert!(
            out.stdout.contains("Example:") || out.stdout.contains("Examples:"),
            "{sub} --help: {}",
            out.stdout
        );
        assert!(out.stdout.contains(&format!("kinetics2d {sub}")));
    }
}

#[test]
fn version() {
    let out = common::run(&["--version"], b"");
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(
        out.stdout.trim(),
        format!("kinetics2d {}", env!("CARGO_PKG_VERSION"))
    );
}

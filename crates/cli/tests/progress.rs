//! The progress bar as a user sees it: drawn on a terminal's stderr (a pseudo-terminal made by
//! `script` from util-linux, which every Debian system has), never in a pipe, never with
//! `--quiet`, never for a short run. `KINETICS2D_PROGRESS_DELAY_MS=0` stands for a run longer
//! than the delay (the delay itself is tested in `src/progress.rs`).

mod common;

use std::process::Command;

/// A scenario of `n` kinematic steps, its actions as CSV.
fn write_scenario(dir: &std::path::Path, n: usize) {
    std::fs::write(
        dir.join("s.json"),
        r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}}"#,
    )
    .unwrap();
    let mut csv = String::from("accel,steer\n");
    for _ in 0..n {
        csv.push_str("0.1,0.05\n");
    }
    std::fs::write(dir.join("a.csv"), csv).unwrap();
}

/// Runs `command` (a shell command line) under a pseudo-terminal with `script`, asserts that
/// it exits with 0, and returns everything the terminal received.
fn under_terminal(command: &str, dir: &std::path::Path, delay_ms: Option<u32>) -> String {
    let bin = env!("CARGO_BIN_EXE_kinetics2d");
    let mut cmd = Command::new("script");
    cmd.args(["-qec", &command.replace("kinetics2d", bin), "/dev/null"])
        .current_dir(dir)
        .env_remove("KINETICS2D_PROGRESS_DELAY_MS");
    if let Some(ms) = delay_ms {
        cmd.env("KINETICS2D_PROGRESS_DELAY_MS", ms.to_string());
    }
    let out = cmd
        .output()
        .expect("`script` (util-linux) runs the command under a pseudo-terminal");
    let screen = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(0), "{screen}");
    screen
}

/// A fresh temporary folder `name` holding the scenario of `n` steps ([`write_scenario`]).
fn scenario_dir(name: &str, n: usize) -> std::path::PathBuf {
    let dir = common::temp_dir(name);
    write_scenario(&dir, n);
    dir
}

/// [`under_terminal`] with a progress delay of 0 ms: every run counts as long work.
fn long_run(command: &str, dir: &std::path::Path) -> String {
    under_terminal(command, dir, Some(0))
}

#[test]
fn a_terminal_gets_a_bar_for_long_work() {
    let dir = scenario_dir("progress-tty", 3000);
    let screen = long_run(
        "kinetics2d simulate s.json --actions a.csv > out.json",
        &dir,
    );
    assert!(
        screen.contains("/3,000 steps"),
        "no bar on the terminal: {screen:?}"
    );
    // The bar is cleared before the process ends: the terminal's last line is wiped.
    assert!(screen.contains("\u{1b}[2K"), "{screen:?}");
    // The output itself is complete.
    let doc = common::json(&std::fs::read_to_string(dir.join("out.json")).unwrap());
    assert_eq!(doc["states"].as_array().unwrap().len(), 3001);
    // verify draws one over its transitions.
    let screen = long_run("kinetics2d verify out.json > report.json", &dir);
    assert!(screen.contains("/3,000 transitions"), "{screen:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn quiet_pipes_and_short_runs_get_none() {
    let dir = scenario_dir("progress-none", 3000);
    // --quiet on a terminal.
    let screen = long_run(
        "kinetics2d simulate --quiet s.json --actions a.csv > out.json",
        &dir,
    );
    assert!(!screen.contains("steps"), "{screen:?}");
    let screen = long_run("kinetics2d -q verify out.json > /dev/null", &dir);
    assert!(!screen.contains("transitions"), "{screen:?}");
    // A short run on a terminal, with the real delay of about a second.
    write_scenario(&dir, 20);
    let screen = under_terminal(
        "kinetics2d simulate s.json --actions a.csv > /dev/null",
        &dir,
        None,
    );
    assert!(screen.is_empty(), "{screen:?}");
    // A pipe: stderr is not a terminal, so no bar even when the work is long.
    write_scenario(&dir, 3000);
    let out = common::run_env(
        &[
            "simulate",
            dir.join("s.json").to_str().unwrap(),
            "--actions",
            dir.join("a.csv").to_str().unwrap(),
        ],
        b"",
        &[("KINETICS2D_PROGRESS_DELAY_MS", "0")],
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    assert!(out.stderr.is_empty(), "a pipe got {:?}", out.stderr);
    std::fs::remove_dir_all(&dir).unwrap();
}

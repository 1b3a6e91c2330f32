//! Developer tasks of kinetics2d (matklad's cargo-xtask pattern).
//!
//! - `cargo xtask ci`: exactly what `.ci/run` runs: the tidy check (every `.rs` file begins with
//!   `//!`), `cargo fmt --check`, clippy with `-D warnings` on all targets and features, the
//!   tests with all features (the README's test command) and with default features, and
//!   `cargo doc` with `-D warnings`. `--skip-readme-tests` leaves out the README's test command
//!   (`.ci/run` runs it itself first, so its output opens the log). Last come the Python
//!   bindings' checks, `crates/python/ci.sh` (a fresh venv, maturin, pytest); `--skip-python`
//!   leaves them out for a quick local run.
//! - `cargo xtask bench [criterion args]`: the criterion benches of the facade crate, then a
//!   summary table read from `target/criterion`.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("ci") => ci(&args[1..]),
        Some("bench") => bench(&args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask ci [--skip-readme-tests] [--skip-python] | cargo xtask bench [criterion args]"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root, found from this crate's manifest directory.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

fn cargo() -> Command {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()));
    cmd.current_dir(root());
    cmd
}

fn run(description: &str, mut cmd: Command) -> Result<(), String> {
    eprintln!("==> {description}");
    let status = cmd.status().map_err(|e| format!("{description}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{description} failed ({status})"))
    }
}

/// The README's test command.
pub const README_TEST: [&str; 3] = ["test", "--workspace", "--all-features"];

fn ci(args: &[String]) -> Result<(), String> {
    let skip_readme_tests = args.iter().any(|a| a == "--skip-readme-tests");
    tidy()?;
    let mut fmt = cargo();
    fmt.args(["fmt", "--all", "--", "--check"]);
    run("cargo fmt --check", fmt)?;
    let mut clippy = cargo();
    clippy.args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--all-features",
        "--",
        "-D",
        "warnings",
    ]);
    run("cargo clippy -D warnings", clippy)?;
    if !skip_readme_tests {
        let mut test = cargo();
        test.args(README_TEST);
        run("cargo test --workspace --all-features", test)?;
    }
    let mut test = cargo();
    test.args(["test", "--workspace"]);
    run("cargo test --workspace (default features)", test)?;
    let mut doc = cargo();
    doc.args(["doc", "--workspace", "--no-deps", "--all-features"])
        .env("RUSTDOCFLAGS", "-D warnings");
    run("cargo doc -D warnings", doc)?;
    if !args.iter().any(|a| a == "--skip-python") {
        let mut python = Command::new("bash");
        python
            .arg(root().join("crates/python/ci.sh"))
            .current_dir(root());
        run(
            "python bindings: maturin + pytest (crates/python/ci.sh)",
            python,
        )?;
    }
    Ok(())
}

/// Every `.rs` file of the workspace begins with a `//!` doc (or `#![doc` include).
fn tidy() -> Result<(), String> {
    eprintln!("==> tidy: every .rs file begins with //!");
    let mut bad = Vec::new();
    let mut stack = vec![root().join("crates"), root().join("xtask")];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                if path.file_name().is_some_and(|n| n != "target") {
                    stack.push(path);
                }
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
                if !(first.starts_with("//!") || first.starts_with("#![doc")) {
                    bad.push(path.display().to_string());
                }
            }
        }
    }
    if bad.is_empty() {
        Ok(())
    } else {
        bad.sort();
        Err(format!("files without a //! doc:\n  {}", bad.join("\n  ")))
    }
}

fn bench(args: &[String]) -> Result<(), String> {
    let mut cmd = cargo();
    cmd.args(["bench", "-p", "kinetics2d", "--bench", "main", "--"])
        .args(args);
    run("cargo bench", cmd)?;
    summary()
}

/// Prints the point estimates of every benchmark under `target/criterion`.
fn summary() -> Result<(), String> {
    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| root().join("target"), PathBuf::from)
        .join("criterion");
    let mut rows = Vec::new();
    collect_estimates(&dir, &dir, &mut rows);
    rows.sort_by(|a, b| a.0.cmp(&b.0));
    println!();
    println!("{:<60} {:>14}", "benchmark", "mean [ns]");
    for (name, ns) in &rows {
        println!("{name:<60} {ns:>14.1}");
    }
    if rows.is_empty() {
        return Err(format!("no criterion estimates under {}", dir.display()));
    }
    Ok(())
}

fn collect_estimates(base: &Path, dir: &Path, rows: &mut Vec<(String, f64)>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if !path.is_dir() {
            continue;
        }
        let estimates = path.join("new").join("estimates.json");
        if let Some(ns) = std::fs::read_to_string(&estimates)
            .ok()
            .and_then(|t| mean_point_estimate(&t))
        {
            let name = path
                .strip_prefix(base)
                .unwrap_or(&path)
                .display()
                .to_string();
            rows.push((name, ns));
        } else if path
            .file_name()
            .is_some_and(|n| n != "report" && n != "new" && n != "base")
        {
            collect_estimates(base, &path, rows);
        }
    }
}

/// `"mean":{..."point_estimate":X` from criterion's estimates.json, without a JSON crate.
fn mean_point_estimate(text: &str) -> Option<f64> {
    let mean = text.find("\"mean\"")?;
    let rest = &text[mean..];
    let key = rest.find("\"point_estimate\"")?;
    let rest = &rest[key + "\"point_estimate\"".len()..];
    let rest = rest.trim_start().strip_prefix(':')?.trim_start();
    let end =
        rest.find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))?;
    rest[..end].parse().ok()
}

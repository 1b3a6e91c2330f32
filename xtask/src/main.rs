//! Developer tasks of kinetics2d (matklad's cargo-xtask pattern).
//!
//! - `cargo xtask ci`: exactly what `.ci/run` runs: the tidy check (every `.rs` file begins with
//!   `//!`), `cargo fmt --check`, clippy with `-D warnings` on all targets and features, the
//!   tests with all features (the README's test command) and with default features, and
//!   `cargo doc` with `-D warnings` (public, then private items). `--skip-readme-tests` leaves
//!   out the README's test command (`.ci/run` runs it itself first, so its output opens the
//!   log). Last come the Python
//!   bindings' checks, `crates/python/ci.sh` (a fresh venv, maturin, pytest); `--skip-python`
//!   leaves them out for a quick local run. Any other argument is a usage error.
//! - `cargo xtask bench [--native] [--quick] [--compare-tactics2d] [--install-tactics2d]
//!   [criterion args] [-- criterion args]`: the criterion benches of the facade crate (with
//!   `parallel`), then a summary table read from criterion's output (ns per iteration, per
//!   agent step, per agent-sub-step, and agent-sub-steps per second). `--native` builds with
//!   `RUSTFLAGS=-C target-cpu=native` into `target/native`; `--compare-tactics2d` runs
//!   tactics2d 0.1.9's step loop on the same scenarios (`xtask/tactics2d_step.py`, in
//!   `.venv-tactics2d`, created by `--install-tactics2d` or when missing) and prints the ratios.
//!   Any other argument goes to criterion; after `--` every argument does, xtask's flags and
//!   `--help` included.
//!
//! `cargo xtask --help`, `cargo xtask ci --help` and `cargo xtask bench --help` print the help
//! without building or running anything.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The options of `cargo xtask ci`, with their one-line help.
const CI_FLAGS: [(&str, &str); 3] = [
    (
        "--skip-readme-tests",
        "leave out `cargo test --workspace --all-features` (.ci/run runs it first)",
    ),
    (
        "--skip-python",
        "leave out the Python bindings' checks (crates/python/ci.sh), for a quick run",
    ),
    ("-h, --help", "print this help (nothing is run)"),
];

/// The options of `cargo xtask bench`, with their one-line help.
const BENCH_FLAGS: [(&str, &str); 5] = [
    (
        "--native",
        "build with RUSTFLAGS=\"-C target-cpu=native\" into target/native",
    ),
    (
        "--quick",
        "shorter criterion warm-up (1 s) and measurement (2 s)",
    ),
    (
        "--compare-tactics2d",
        "also time tactics2d 0.1.9's step loop (.venv-tactics2d), print the ratios",
    ),
    (
        "--install-tactics2d",
        "(re)install tactics2d==0.1.9 in .venv-tactics2d; implies --compare-tactics2d",
    ),
    ("-h, --help", "print this help (nothing is built or run)"),
];

/// The top-level usage.
fn main_help() -> String {
    "usage: cargo xtask <task> [options]\n\n\
     tasks:\n  \
     ci        everything CI checks: tidy, fmt, clippy -D warnings, tests, docs, Python bindings\n  \
     bench     the criterion benches with a summary table (and tactics2d's step loop, on request)\n  \
     help      print this help; `cargo xtask help <task>` (or `<task> --help`) for a task's options\n"
        .to_owned()
}

/// The lines `  FLAG  description` of a flag table, aligned.
fn flag_lines(flags: &[(&str, &str)]) -> String {
    let width = flags.iter().map(|(f, _)| f.len()).max().unwrap_or(0);
    let mut out = String::new();
    for (flag, text) in flags {
        // Writing into a String cannot fail.
        let _ = writeln!(out, "  {flag:<width$}  {text}");
    }
    out
}

/// The help of `cargo xtask ci`.
fn ci_help() -> String {
    format!(
        "usage: cargo xtask ci [--skip-readme-tests] [--skip-python]\n\n\
         Runs what .ci/run runs: the tidy check (every .rs file begins with //!), cargo fmt \
         --check,\nclippy -D warnings on all targets and features, the tests with all and with \
         default features,\ncargo doc -D warnings (public and private items), then the Python \
         bindings' checks.\n\n\
         options:\n{}",
        flag_lines(&CI_FLAGS)
    )
}

/// The help of `cargo xtask bench`.
fn bench_help() -> String {
    format!(
        "usage: cargo xtask bench [--native] [--quick] [--compare-tactics2d] \
         [--install-tactics2d]\n                         [CRITERION ARGS] [-- CRITERION ARGS]\n\n\
         Builds and runs the criterion benches of crates/kinetics2d (feature parallel) and \
         crates/cli,\nthen prints a summary table: ns per iteration, per agent step and per agent-sub-step.\n\n\
         options:\n{}\n\
         Any other argument goes to criterion unchanged, e.g. a filter: \
         `cargo xtask bench batch_dynamics`.\n\
         After `--` every argument goes to criterion, these flags and --help included\n\
         (`cargo xtask bench -- --help` builds the benches and prints criterion's help).\n",
        flag_lines(&BENCH_FLAGS)
    )
}

/// What the command line asks for.
#[derive(Debug, PartialEq)]
enum Task {
    /// Print this text on stdout and succeed.
    Help(String),
    /// `cargo xtask ci`.
    Ci(CiOptions),
    /// `cargo xtask bench`.
    Bench(BenchOptions),
}

/// A usage error: the message and the usage to print with it.
#[derive(Debug, PartialEq)]
struct Usage {
    message: String,
    usage: String,
}

fn is_help(arg: &str) -> bool {
    matches!(arg, "-h" | "--help")
}

/// Reads the command line (without the program name).
fn parse(args: &[String]) -> Result<Task, Usage> {
    let Some(first) = args.first() else {
        return Err(Usage {
            message: "no task given".to_owned(),
            usage: main_help(),
        });
    };
    let rest = &args[1..];
    match first.as_str() {
        "ci" => ci_options(rest),
        "bench" => Ok(bench_options(rest)),
        "help" | "-h" | "--help" => match rest.first().map(String::as_str) {
            None => Ok(Task::Help(main_help())),
            Some("ci") => Ok(Task::Help(ci_help())),
            Some("bench") => Ok(Task::Help(bench_help())),
            Some(other) => Err(Usage {
                message: format!("unknown task `{other}`"),
                usage: main_help(),
            }),
        },
        other => Err(Usage {
            message: format!("unknown task `{other}`"),
            usage: main_help(),
        }),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match parse(&args) {
        Ok(Task::Help(text)) => {
            print!("{text}");
            return ExitCode::SUCCESS;
        }
        Ok(Task::Ci(options)) => ci(&options),
        Ok(Task::Bench(options)) => bench(&options),
        Err(Usage { message, usage }) => {
            eprintln!("xtask: {message}\n\n{usage}");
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

/// The options of `cargo xtask ci`.
#[derive(Debug, Default, PartialEq)]
struct CiOptions {
    skip_readme_tests: bool,
    skip_python: bool,
}

/// Reads `cargo xtask ci`'s arguments: its flags, `--help`, and nothing else.
fn ci_options(args: &[String]) -> Result<Task, Usage> {
    let mut o = CiOptions::default();
    for a in args {
        match a.as_str() {
            "--skip-readme-tests" => o.skip_readme_tests = true,
            "--skip-python" => o.skip_python = true,
            a if is_help(a) => return Ok(Task::Help(ci_help())),
            other => {
                return Err(Usage {
                    message: format!("ci: unknown argument `{other}`"),
                    usage: ci_help(),
                });
            }
        }
    }
    Ok(Task::Ci(o))
}

fn ci(o: &CiOptions) -> Result<(), String> {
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
    if !o.skip_readme_tests {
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
    // The private items' links too (a module's helpers document their invariants).
    let mut private = cargo();
    private
        .args(["doc", "--workspace", "--no-deps", "--all-features"])
        .arg("--document-private-items")
        .env("RUSTDOCFLAGS", "-D warnings");
    run("cargo doc --document-private-items -D warnings", private)?;
    if !o.skip_python {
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

/// The options of `cargo xtask bench`; everything it does not know goes to criterion.
// Four independent command-line switches: flags, not a state machine.
#[allow(clippy::struct_excessive_bools)]
#[derive(Debug, Default, PartialEq)]
struct BenchOptions {
    native: bool,
    compare: bool,
    install: bool,
    quick: bool,
    criterion: Vec<String>,
}

/// Reads `cargo xtask bench`'s arguments: before `--`, its own flags and `-h`/`--help` (which
/// asks for its help, so nothing is built), every other argument kept for criterion; after
/// `--`, every argument for criterion.
fn bench_options(args: &[String]) -> Task {
    let mut o = BenchOptions::default();
    let mut args = args.iter();
    for a in args.by_ref() {
        match a.as_str() {
            "--" => break,
            "--native" => o.native = true,
            "--compare-tactics2d" => o.compare = true,
            "--install-tactics2d" => {
                o.install = true;
                o.compare = true;
            }
            "--quick" => o.quick = true,
            a if is_help(a) => return Task::Help(bench_help()),
            _ => o.criterion.push(a.clone()),
        }
    }
    o.criterion.extend(args.cloned());
    if o.quick {
        o.criterion.extend(
            ["--warm-up-time", "1", "--measurement-time", "2"]
                .iter()
                .map(|s| (*s).to_owned()),
        );
    }
    Task::Bench(o)
}

/// `cargo xtask bench [--native] [--quick] [--compare-tactics2d] [--install-tactics2d]
/// [criterion args]`: the facade's criterion benches with the `parallel` feature, a summary
/// table, and optionally tactics2d's step loop on the same scenarios in the same run.
///
/// `--native` builds with `RUSTFLAGS=-C target-cpu=native` into `target/native` (a separate
/// target directory, so the two builds do not invalidate each other; criterion's results then
/// live in `target/native/criterion`). `--quick` shortens criterion's warm-up and measurement.
fn bench(o: &BenchOptions) -> Result<(), String> {
    let base =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), PathBuf::from);
    let target = if o.native { base.join("native") } else { base };
    let mut cmd = cargo();
    cmd.args([
        "bench",
        "-p",
        "kinetics2d",
        "--features",
        "parallel",
        "--bench",
        "main",
        "--",
    ])
    .args(&o.criterion)
    .env("CARGO_TARGET_DIR", &target);
    if o.native {
        cmd.env("RUSTFLAGS", "-C target-cpu=native");
    }
    run("cargo bench", cmd)?;
    // The command line on a one-million-action scenario (parse, simulate, write).
    let mut cli = cargo();
    cli.args(["bench", "-p", "kinetics2d-cli", "--bench", "cli", "--"])
        .args(&o.criterion)
        .env("CARGO_TARGET_DIR", &target);
    if o.native {
        cli.env("RUSTFLAGS", "-C target-cpu=native");
    }
    run("cargo bench (command line)", cli)?;
    let rows = summary(&target.join("criterion"))?;
    verification_summary(&rows);
    if o.compare {
        compare_tactics2d(&rows, o.install, o.quick)?;
    }
    Ok(())
}

/// One benchmark's result: its name, mean time per iteration (ns) and criterion throughput
/// (elements per iteration: agent-sub-steps for the step and batch groups).
struct Row {
    name: String,
    ns: f64,
    elements: Option<f64>,
}

impl Row {
    /// The number of agents of a batch benchmark (`.../serial/4096`), 1 otherwise.
    fn agents(&self) -> f64 {
        if self.name.contains("/serial/") || self.name.contains("/parallel/") {
            self.name
                .rsplit('/')
                .next()
                .and_then(|n| n.parse().ok())
                .unwrap_or(1.0)
        } else {
            1.0
        }
    }
}

/// Prints every benchmark under `dir` (criterion's output) with ns per iteration, ns per agent
/// step, ns per element (agent-sub-step) and elements per second.
fn summary(dir: &Path) -> Result<Vec<Row>, String> {
    let mut rows = Vec::new();
    collect_estimates(dir, dir, &mut rows);
    rows.sort_by(|a, b| a.name.cmp(&b.name));
    println!();
    println!(
        "{:<48} {:>14} {:>14} {:>16} {:>14}",
        "benchmark", "mean [ns]", "ns/agent-step", "ns/agent-substep", "agent-substeps/s"
    );
    for r in &rows {
        let per_agent = r.ns / r.agents();
        let (per_element, rate) = r.elements.map_or((String::new(), String::new()), |e| {
            (
                format!("{:.2}", r.ns / e),
                format!("{:.3e}", e / r.ns * 1e9),
            )
        });
        println!(
            "{:<48} {:>14.1} {:>14.1} {:>16} {:>14}",
            r.name, r.ns, per_agent, per_element, rate
        );
    }
    if rows.is_empty() {
        return Err(format!("no criterion estimates under {}", dir.display()));
    }
    Ok(rows)
}

/// The verification rows (`verify_noisy/*`, `cli_verify/*`: elements are transitions) as
/// transitions per second, per thread where the row names its threads, against issue 13's
/// targets (point mass 1 000 000 and kinematic 200 000 transitions per second per core), and
/// the speed-up of 2 threads over 1 in the same run.
fn verification_summary(rows: &[Row]) {
    let verify: Vec<&Row> = rows
        .iter()
        .filter(|r| r.name.starts_with("verify_noisy/") || r.name.starts_with("cli_verify/"))
        .collect();
    if verify.is_empty() {
        return;
    }
    println!();
    println!(
        "{:<48} {:>14} {:>16} {:>10} {:>8}",
        "verification (noisy tracks)", "transitions/s", "per thread", "target", "2 vs 1"
    );
    for r in &verify {
        let Some(e) = r.elements else { continue };
        let rate = e / r.ns * 1e9;
        let threads = if r.name.ends_with("_2_threads") {
            Some(2.0)
        } else if r.name.ends_with("_1_thread") {
            Some(1.0)
        } else {
            None
        };
        let per = threads.map_or(String::new(), |t| format!("{:.3e}", rate / t));
        let target = if r.name.contains("point_mass") {
            "1.0e6"
        } else if r.name.contains("kinematics") && threads.is_some() {
            "2.0e5"
        } else {
            ""
        };
        let speedup = r
            .name
            .strip_suffix("_2_threads")
            .and_then(|base| verify.iter().find(|o| o.name == format!("{base}_1_thread")))
            .map_or(String::new(), |one| format!("{:.2}x", one.ns / r.ns));
        println!(
            "{:<48} {:>14.3e} {:>16} {:>10} {:>8}",
            r.name, rate, per, target, speedup
        );
    }
}

fn collect_estimates(base: &Path, dir: &Path, rows: &mut Vec<Row>) {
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
            let elements = std::fs::read_to_string(path.join("new").join("benchmark.json"))
                .ok()
                .and_then(|t| number_after(&t, "\"Elements\""));
            rows.push(Row { name, ns, elements });
        } else if path
            .file_name()
            .is_some_and(|n| n != "report" && n != "new" && n != "base")
        {
            collect_estimates(base, &path, rows);
        }
    }
}

/// The number after `key` and a colon in a JSON text, without a JSON crate.
fn number_after(text: &str, key: &str) -> Option<f64> {
    let rest = &text[text.find(key)? + key.len()..];
    let rest = rest.trim_start().strip_prefix(':')?.trim_start();
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
        .unwrap_or(rest.len());
    rest[..end].parse().ok()
}

/// The Python of the local tactics2d venv (`.venv-tactics2d`), created with tactics2d 0.1.9 when
/// `install` is set or it is missing.
fn tactics2d_python(install: bool) -> Result<PathBuf, String> {
    let venv = root().join(".venv-tactics2d");
    let python = venv.join("bin").join("python");
    if python.exists() && !install {
        return Ok(python);
    }
    if !python.exists() {
        let mut cmd = Command::new("python3");
        cmd.args(["-m", "venv"]).arg(&venv);
        run("python3 -m venv .venv-tactics2d", cmd)?;
    }
    let mut pip = Command::new(&python);
    pip.args(["-m", "pip", "install", "--quiet", "tactics2d==0.1.9"]);
    run("pip install tactics2d==0.1.9", pip)?;
    Ok(python)
}

/// Runs `xtask/tactics2d_step.py` (tactics2d's `step()` on the single-agent scenarios of the
/// benches, 5 repeats) and prints its times next to ours with the speed ratio. The batch rows
/// set tactics2d's single-agent step against our cost per agent in a 4096-agent batch.
fn compare_tactics2d(rows: &[Row], install: bool, quick: bool) -> Result<(), String> {
    let python = tactics2d_python(install)?;
    eprintln!("==> tactics2d step loop");
    let mut cmd = Command::new(&python);
    cmd.arg(root().join("xtask").join("tactics2d_step.py"));
    if quick {
        cmd.arg("--quick");
    }
    let out = cmd
        .output()
        .map_err(|e| format!("running {}: {e}", python.display()))?;
    if !out.status.success() {
        return Err(format!(
            "tactics2d_step.py failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let ours = |name: &str| rows.iter().find(|r| r.name == name);
    // tactics2d scenario, our single-agent benchmark, our batch benchmark.
    let pairs = [
        (
            "point_mass_newton",
            "point_mass_step/newton",
            "batch_point_mass_newton/parallel/4096",
        ),
        (
            "point_mass_euler",
            "point_mass_step/euler",
            "batch_point_mass_euler/parallel/4096",
        ),
        (
            "kinematics_rk4",
            "single_track_step/kinematics_rk4",
            "batch_kinematics_rk4/parallel/4096",
        ),
        (
            "dynamics_rk4",
            "single_track_step/dynamics_rk4",
            "batch_dynamics_rk4/parallel/4096",
        ),
        (
            "drift_rk4",
            "single_track_drift_step/rk4",
            "batch_drift_rk4/parallel/4096",
        ),
    ];
    println!();
    for line in text.lines().filter(|l| l.starts_with('#')) {
        println!("{line}");
    }
    println!(
        "{:<20} {:>16} {:>16} {:>10} {:>18} {:>10}",
        "scenario", "tactics2d [ns]", "ours [ns]", "ratio", "ours batch [ns/ag]", "ratio"
    );
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let mut parts = line.split('\t');
        let (Some(name), Some(ns)) = (
            parts.next(),
            parts.next().and_then(|v| v.parse::<f64>().ok()),
        ) else {
            continue;
        };
        let Some(&(_, single, batch)) = pairs.iter().find(|p| p.0 == name) else {
            continue;
        };
        let fmt = |r: Option<&Row>| {
            r.map_or(("-".to_owned(), "-".to_owned()), |r| {
                let per = r.ns / r.agents();
                (format!("{per:.1}"), format!("{:.0}x", ns / per))
            })
        };
        let (s, sr) = fmt(ours(single));
        let (b, br) = fmt(ours(batch));
        println!("{name:<20} {ns:>16.1} {s:>16} {sr:>10} {b:>18} {br:>10}");
    }
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| (*s).to_owned()).collect()
    }

    fn bench_of(list: &[&str]) -> BenchOptions {
        match parse(&args(list)) {
            Ok(Task::Bench(o)) => o,
            other => panic!("{list:?}: {other:?}"),
        }
    }

    #[test]
    fn help_is_intercepted_everywhere() {
        for list in [
            &["--help"][..],
            &["-h"],
            &["help"],
            &["help", "ci"],
            &["help", "bench"],
            &["ci", "--help"],
            &["ci", "--skip-python", "-h"],
            &["bench", "--help"],
            &["bench", "-h"],
            &["bench", "--native", "verify", "--help"],
        ] {
            assert!(matches!(parse(&args(list)), Ok(Task::Help(_))), "{list:?}");
        }
        assert_eq!(
            parse(&args(&["bench", "--help"])),
            Ok(Task::Help(bench_help()))
        );
        assert_eq!(parse(&args(&["ci", "-h"])), Ok(Task::Help(ci_help())));
    }

    #[test]
    fn every_flag_has_one_help_line_and_is_parsed() {
        for (flags, help) in [(&CI_FLAGS[..], ci_help()), (&BENCH_FLAGS[..], bench_help())] {
            for (flag, text) in flags {
                let lines: Vec<_> = help
                    .lines()
                    .filter(|l| l.trim_start().starts_with(flag))
                    .collect();
                assert_eq!(lines.len(), 1, "{flag}: {lines:?}");
                assert!(lines[0].ends_with(text), "{flag}");
            }
        }
        let o = bench_of(&["bench", "--native", "--quick", "--install-tactics2d"]);
        assert!(o.native && o.quick && o.install && o.compare);
        assert_eq!(
            parse(&args(&["ci", "--skip-readme-tests", "--skip-python"])),
            Ok(Task::Ci(CiOptions {
                skip_readme_tests: true,
                skip_python: true,
            }))
        );
    }

    #[test]
    fn bench_passes_other_arguments_and_everything_after_the_separator_to_criterion() {
        let o = bench_of(&["bench", "batch_dynamics", "--warm-up-time", "1"]);
        assert_eq!(
            o.criterion,
            args(&["batch_dynamics", "--warm-up-time", "1"])
        );
        let o = bench_of(&["bench", "--native", "--", "--help", "--native", "verify"]);
        assert!(o.native);
        assert_eq!(o.criterion, args(&["--help", "--native", "verify"]));
        let o = bench_of(&["bench", "--quick", "verify"]);
        assert_eq!(
            o.criterion,
            args(&["verify", "--warm-up-time", "1", "--measurement-time", "2"])
        );
    }

    #[test]
    fn unknown_arguments_are_usage_errors() {
        let err = parse(&args(&["ci", "--skip-pyhton"])).expect_err("typo");
        assert!(err.message.contains("--skip-pyhton"));
        assert_eq!(err.usage, ci_help());
        assert!(parse(&args(&["ci", "extra"])).is_err());
        assert!(parse(&args(&["test"])).is_err());
        assert!(parse(&args(&["help", "test"])).is_err());
        assert!(parse(&[]).is_err());
    }
}

//! Helpers of the command-line tests: run the built `kinetics2d` binary with arguments and a
//! standard input, and collect its exit code and output.

#![allow(dead_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// What one run of the binary gave.
#[derive(Debug)]
pub struct Output {
    /// The exit code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

impl Output {
    /// Asserts a usage error: exit code 2 and a standard error that starts with `prefix`.
    pub fn assert_usage_error(&self, prefix: &str) {
        assert_eq!(self.code, Some(2), "{self:?}");
        assert!(self.stderr.starts_with(prefix), "{prefix:?}: {self:?}");
    }
}

/// Runs `kinetics2d args...` with `stdin` as standard input.
pub fn run(args: &[&str], stdin: &[u8]) -> Output {
    run_env(args, stdin, &[])
}

/// Runs `kinetics2d simulate -` on `scenario`.
pub fn simulate(scenario: &str) -> Output {
    run(&["simulate", "-"], scenario.as_bytes())
}

/// Runs `kinetics2d verify -` on `file`.
pub fn verify(file: &str) -> Output {
    run(&["verify", "-"], file.as_bytes())
}

/// A path in the temporary folder that no other test uses.
pub fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("kinetics2d-cli-test-{}-{name}", std::process::id()))
}

/// Parses a JSON document.
pub fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// Runs `kinetics2d args...` with extra environment variables.
pub fn run_env(args: &[&str], stdin: &[u8], env: &[(&str, &str)]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kinetics2d"))
        .args(args)
        .envs(env.iter().copied())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    {
        let mut input = child.stdin.take().expect("stdin is piped");
        // The binary may exit before reading everything (a usage error): ignore EPIPE.
        let _ = input.write_all(stdin);
    }
    let out = child.wait_with_output().expect("the binary finishes");
    Output {
        code: out.status.code(),
        stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
    }
}

/// Runs a shell script with `sh -c` in `dir`, the binary's folder first on `PATH` (so the
/// script says `kinetics2d` as a user does).
pub fn shell(script: &str, dir: &std::path::Path) -> Output {
    let bin = std::path::Path::new(env!("CARGO_BIN_EXE_kinetics2d"))
        .parent()
        .expect("the binary has a folder")
        .to_path_buf();
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut paths = vec![bin];
    paths.extend(std::env::split_paths(&path));
    let out = Command::new("sh")
        .arg("-c")
        .arg(script)
        .current_dir(dir)
        .env("PATH", std::env::join_paths(paths).expect("a valid PATH"))
        .stdin(Stdio::null())
        .output()
        .expect("sh runs");
    Output {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// A fresh, empty folder in the temporary folder that no other test uses.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = temp_path(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("the temporary folder is writable");
    dir
}

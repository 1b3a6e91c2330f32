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

/// Runs `kinetics2d args...` with `stdin` as standard input.
pub fn run(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kinetics2d"))
        .args(args)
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

//! Pinned results that a reader can check: a few printed numbers and the hash of all of them.
//!
//! A pinned batch result is written as the state of a few agents, every value as `{:?}` (the
//! shortest decimal that reads back to the same f64, so the text pins the exact bits), then
//! the FNV-1a hash of every column of every agent ([`crate::measure::fnv1a`]). A change
//! anywhere moves the hash line; the agent lines show what moved and by how much.
//!
//! The pins live in text files beside the tests' other data (`tests/data/pinned/*.txt`), where
//! lines starting with `#` say what was run; [`assert_pinned_file`] compares against them.

use std::fmt::Write as _;
use std::path::Path;

use crate::measure::fnv1a;

/// The pinned text of `columns` (named `names`): one line per agent of `agents`, then the hash
/// of all columns.
#[must_use]
pub fn pinned<const N: usize>(
    names: [&str; N],
    columns: &[Vec<f64>; N],
    agents: &[usize],
) -> String {
    let mut text = String::new();
    for &i in agents {
        let values: Vec<String> = names
            .iter()
            .zip(columns)
            .map(|(name, c)| format!("{name} {:?}", c[i]))
            .collect();
        let _ = writeln!(text, "agent {i}: {}", values.join(", "));
    }
    let _ = writeln!(
        text,
        "fnv1a of all {} agents: {:#018x}",
        columns[0].len(),
        fnv1a(columns)
    );
    text
}

/// `got` equals the pinned `want`; otherwise a panic listing the lines that moved and the
/// whole new text.
pub fn assert_pinned(got: &str, want: &str) {
    if got == want {
        return;
    }
    let mut moved = String::new();
    for (g, w) in got.lines().zip(want.lines()) {
        if g != w {
            let _ = writeln!(moved, "  pinned {w}\n  now    {g}");
        }
    }
    panic!("pinned values moved:\n{moved}the new text:\n{got}");
}

/// The pinned text of `columns` ([`pinned`]) equals the file at `path`, its `#` lines left
/// out; otherwise a panic listing the lines that moved and the new text.
pub fn assert_pinned_file<const N: usize>(
    names: [&str; N],
    columns: &[Vec<f64>; N],
    agents: &[usize],
    path: impl AsRef<Path>,
) {
    let path = path.as_ref();
    let file = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut want = String::new();
    for line in file.lines().filter(|l| !l.starts_with('#')) {
        want.push_str(line);
        want.push('\n');
    }
    let got = pinned(names, columns, agents);
    if got != want {
        eprintln!("{}: the pinned values moved", path.display());
    }
    assert_pinned(&got, &want);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_exact_values_and_the_hash() {
        let cols = [vec![0.1, 1.0 / 3.0], vec![-0.0, 2.5e-300]];
        let text = pinned(["x", "y"], &cols, &[1, 0]);
        assert_eq!(
            text,
            format!(
                "agent 1: x 0.3333333333333333, y 2.5e-300\nagent 0: x 0.1, y -0.0\nfnv1a of all 2 agents: {:#018x}\n",
                fnv1a(&cols)
            )
        );
        // The printed values read back to the same bits.
        assert_eq!("0.3333333333333333".parse::<f64>(), Ok(1.0 / 3.0));
        assert_pinned(&text, &text);
        let moved = std::panic::catch_unwind(|| assert_pinned("a\nb\n", "a\nc\n"));
        let message = *moved.unwrap_err().downcast::<String>().unwrap();
        assert!(message.contains("pinned c\n  now    b"), "{message}");
    }
}

//! Criterion benchmarks: std against kinetics2d-math over 4096-element slices, per function.
fn main() {}

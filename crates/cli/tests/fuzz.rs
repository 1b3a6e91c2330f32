//! Seeded random scenarios through `run_simulate` and `run_verify`, in-process: valid ones
//! across every model, backend, range shape and action form (JSON, or a CSV file of actions
//! with its columns in any order), and ones with a single absurd or malformed value mixed in
//! (a JSON value or a CSV cell). Whatever the input: no panic; either a complete JSON document
//! with every state number finite and every heading in [0, 2π) (exit 0/1) or one error line
//! naming a field (exit 2); actions read from CSV give the run the same actions in JSON give;
//! and a trajectory the model produced itself, left untouched, verifies as valid, whether its
//! states are copied into a verify file or the `simulate` output is piped in as it is.
//!
//! A fuzz run of this kind found that a steering range wholly beyond ±π/2 made the kinematic
//! model's verification panic (`single-track-kinematics/tests/verify.rs` pins that case).

use kinetics2d_testkit::Rng;
use serde_json::{Value, json};

/// Values that stand where a number is expected in the malformed cases.
fn absurd(rng: &mut Rng) -> Value {
    rng.pick(&[
        json!(-1.0),
        json!(0.0),
        json!(-0.0),
        json!(1e308),
        json!(-1e308),
        json!(5e-324),
        json!(1e20),
        json!(2.5),
        json!(u64::MAX),
        json!(i64::MIN),
        json!("x"),
        json!(null),
        json!(true),
        json!([]),
        json!({}),
        json!([1.0]),
        json!([1.0, 2.0, 3.0]),
        json!([2.0, 1.0]),
        json!([-1.0, -2.0]),
    ])
}

/// A range as a number, a pair, or (rarely) absent-in-effect shapes the lenient rule drops.
fn range(rng: &mut Rng) -> Value {
    if rng.chance(0.3) {
        json!(rng.uniform(-2.0, 40.0))
    } else {
        let (a, b) = (rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0));
        json!([a.min(b), a.max(b)])
    }
}

fn model(rng: &mut Rng) -> Value {
    let kind = rng.pick(&[
        "point_mass",
        "single_track_kinematics",
        "single_track_dynamics",
        "single_track_drift",
    ]);
    let mut m = serde_json::Map::new();
    m.insert("type".into(), json!(kind));
    let vehicle = kind != "point_mass";
    for key in ["speed_range", "accel_range"] {
        if rng.chance(0.6) {
            m.insert(key.into(), range(rng));
        }
    }
    if vehicle {
        m.insert("lf".into(), json!(rng.uniform(0.2, 3.0)));
        m.insert("lr".into(), json!(rng.uniform(0.2, 3.0)));
        if rng.chance(0.6) {
            m.insert("steer_range".into(), range(rng));
        }
    }
    if kind == "single_track_dynamics" || kind == "single_track_drift" {
        m.insert("mass".into(), json!(rng.uniform(50.0, 4000.0)));
        m.insert("mass_height".into(), json!(rng.uniform(0.0, 1.5)));
        if rng.chance(0.4) {
            m.insert("I_z".into(), json!(rng.uniform(100.0, 5000.0)));
        }
    }
    if kind == "single_track_dynamics" {
        for key in ["mu", "cf", "cr"] {
            if rng.chance(0.3) {
                m.insert(key.into(), json!(rng.uniform(0.1, 30.0)));
            }
        }
    }
    if kind == "single_track_drift" {
        for key in ["T_sb", "T_se"] {
            if rng.chance(0.3) {
                m.insert(key.into(), json!(rng.unit()));
            }
        }
        if rng.chance(0.3) {
            m.insert("radius".into(), json!(rng.uniform(0.2, 0.5)));
        }
    }
    if rng.chance(0.5) {
        m.insert("interval".into(), json!(rng.pick(&[1, 7, 33, 100, 250])));
    }
    if rng.chance(0.5) {
        m.insert("delta_t".into(), json!(rng.pick(&[1, 5, 10, 40])));
    }
    if rng.chance(0.5) {
        let backends: &[&str] = if vehicle {
            &["rk4", "euler"]
        } else {
            &["newton", "euler"]
        };
        m.insert("backend".into(), json!(rng.pick(backends)));
    }
    Value::Object(m)
}

fn state(rng: &mut Rng, frame: u64) -> Value {
    let mut s = serde_json::Map::new();
    s.insert("frame".into(), json!(frame));
    for key in ["x", "y"] {
        s.insert(key.into(), json!(rng.uniform(-100.0, 100.0)));
    }
    s.insert("heading".into(), json!(rng.uniform(-20.0, 20.0)));
    s.insert("speed".into(), json!(rng.uniform(-5.0, 40.0)));
    if rng.chance(0.2) {
        s.insert("vx".into(), json!(rng.uniform(-30.0, 30.0)));
        s.insert("vy".into(), json!(rng.uniform(-30.0, 30.0)));
    }
    for key in ["yaw_rate", "slip_angle", "omega_front", "omega_rear"] {
        if rng.chance(0.25) {
            s.insert(key.into(), json!(rng.uniform(-30.0, 30.0)));
        }
    }
    Value::Object(s)
}

fn action(rng: &mut Rng) -> Value {
    let a = json!([rng.uniform(-20.0, 20.0), rng.uniform(-1.5, 1.5)]);
    if rng.chance(0.15) {
        json!({"action": a, "interval": rng.pick(&[1, 33, 100, 250])})
    } else {
        a
    }
}

/// The actions of `doc` as a CSV file with the model's column names, the columns in a random
/// order, an `interval` column when some action has one (empty cells for the others), and,
/// when `spoil`, one cell or row made malformed. Returns `None` when an action is not a
/// plain pair or `{"action", "interval"}` (a spoiled JSON action).
fn actions_csv(rng: &mut Rng, doc: &Value, spoil: bool) -> Option<String> {
    let point_mass = doc["model"]["type"] == "point_mass";
    let names = if point_mass {
        ["ax", "ay"]
    } else {
        ["accel", "steer"]
    };
    let mut rows = Vec::new();
    for a in doc["actions"].as_array()? {
        let (pair, interval) = match a {
            Value::Array(p) => (p, None),
            Value::Object(m) => (m.get("action")?.as_array()?, m.get("interval")),
            _ => return None,
        };
        let [x, y] = [pair.first()?.as_f64()?, pair.get(1)?.as_f64()?];
        let interval =
            interval.map_or(Some(String::new()), |i| i.as_u64().map(|v| v.to_string()))?;
        rows.push([format!("{x:?}"), format!("{y:?}"), interval]);
    }
    let with_interval = rows.iter().any(|r| !r[2].is_empty()) || rng.chance(0.2);
    let mut order: Vec<usize> = if with_interval {
        vec![0, 1, 2]
    } else {
        vec![0, 1]
    };
    for i in (1..order.len()).rev() {
        let j = rng.index(i + 1);
        order.swap(i, j);
    }
    let header = [names[0], names[1], "interval"];
    let mut lines = vec![
        order
            .iter()
            .map(|&c| header[c])
            .collect::<Vec<_>>()
            .join(","),
    ];
    for r in &rows {
        lines.push(
            order
                .iter()
                .map(|&c| r[c].as_str())
                .collect::<Vec<_>>()
                .join(","),
        );
    }
    if spoil {
        let line = 1 + rng.index(rows.len().max(1));
        let bad = rng.pick(&[
            "x", "nan", "inf", "", "1e999", "0.5.1", "\"q\"", "1,2", "-0",
        ]);
        let mut cells: Vec<String> = lines[line.min(lines.len() - 1)]
            .split(',')
            .map(str::to_owned)
            .collect();
        let c = rng.index(cells.len());
        bad.clone_into(&mut cells[c]);
        let i = line.min(lines.len() - 1);
        lines[i] = cells.join(",");
        if rng.chance(0.1) {
            lines[0] = lines[0].replace(names[1], "stear");
        }
    }
    Some(lines.join("\n") + "\n")
}

/// Replaces one number somewhere in `doc` (model, a state or an action) by an absurd value.
fn spoil(rng: &mut Rng, doc: &mut Value) {
    let target = rng.pick(&["model", "initial_state", "actions", "states"]);
    let Some(slot) = doc.get_mut(target) else {
        return;
    };
    let bad = absurd(rng);
    match slot {
        Value::Object(map) => {
            let keys: Vec<String> = map.keys().cloned().collect();
            let key = rng.pick(&keys);
            if key != "type" || rng.chance(0.2) {
                map.insert(key, bad);
            }
        }
        Value::Array(items) if !items.is_empty() => {
            let i = rng.index(items.len());
            items[i] = bad;
        }
        _ => *slot = bad,
    }
}

/// What a case is: a simulation, or a verification, and then whether its states are the
/// model's own trajectory left untouched (which verification must accept).
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Simulate,
    Verify { own: bool },
}

/// How a case's input is handed over.
#[derive(Clone, PartialEq)]
enum Input {
    /// One JSON document.
    Json(String),
    /// A simulate scenario without actions, and its actions as CSV (`spoiled`: one bad cell);
    /// `reference`: the same scenario with JSON actions, when the CSV is clean.
    Csv {
        scenario: String,
        csv: String,
        reference: Option<String>,
    },
}

/// The model's own run of `doc`'s actions from its first output: the generated first state may
/// lie outside the model's ranges, which verification rightly refuses (docs/verification.md:
/// true states are states of the model), so `doc` is moved on by its first action and run
/// again. `None` when the scenario fails or has a single action.
fn own_run(doc: &mut Value) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    kinetics2d_cli::run_simulate(doc.to_string().as_bytes(), &mut out, Vec::new(), false).ok()?;
    let mut start = serde_json::from_slice::<Value>(&out).ok()?["states"]
        .get(1)?
        .clone();
    if doc["actions"].as_array().map_or(0, Vec::len) < 2 {
        return None;
    }
    if let Value::Object(m) = &mut start {
        m.retain(|_, v| !v.is_null());
    }
    doc["initial_state"] = start;
    doc["actions"].as_array_mut()?.remove(0);
    out.clear();
    kinetics2d_cli::run_simulate(doc.to_string().as_bytes(), &mut out, Vec::new(), false).ok()?;
    Some(out)
}

fn scenario(rng: &mut Rng) -> (Kind, Input) {
    let mut own = false;
    let simulate = rng.chance(0.6);
    let mut doc = json!({"model": model(rng), "initial_state": state(rng, 0)});
    let n = rng.index(12) + 1;
    doc["actions"] = Value::Array((0..n).map(|_| action(rng)).collect());
    if !simulate && rng.chance(0.6) {
        // A trajectory the model itself produced (so that verification gets as far as its
        // action search), each state nudged a little now and then.
        if let Some(out) = own_run(&mut doc) {
            if rng.chance(0.4) {
                // The pipe: `simulate | verify -`, the output as it is.
                return (
                    Kind::Verify { own: true },
                    Input::Json(String::from_utf8(out).unwrap_or_default()),
                );
            }
            if let Ok(Value::Object(mut run)) = serde_json::from_slice::<Value>(&out) {
                let mut states = run.remove("states").unwrap_or(Value::Null);
                if let Value::Array(items) = &mut states {
                    items.remove(0);
                    own = true;
                    for s in items.iter_mut() {
                        if rng.chance(0.2) {
                            s["x"] = json!(s["x"].as_f64().unwrap_or(0.0) + rng.uniform(-1.0, 1.0));
                            own = false;
                        }
                        // The output's null fields (absent for the model) are left out.
                        if let Value::Object(m) = s {
                            m.retain(|_, v| !v.is_null());
                        }
                    }
                }
                doc["states"] = states;
            }
        }
    }
    if !simulate && doc.get("states").is_none() {
        let mut frame = 0;
        let n = rng.below(6) + 1;
        doc["states"] = Value::Array(
            (0..n)
                .map(|_| {
                    frame += rng.pick(&[100, 100, 200, 33]);
                    state(rng, frame)
                })
                .collect(),
        );
    }
    if !simulate {
        doc.as_object_mut().map(|m| m.remove("actions"));
    }
    if simulate && rng.chance(0.3) {
        // Actions from CSV, now and then with a bad cell, and the scenario left whole.
        let spoiled = rng.chance(0.3);
        if let Some(csv) = actions_csv(rng, &doc, spoiled) {
            let mut reference = (!spoiled).then(|| doc.to_string());
            if let Some(m) = doc.as_object_mut() {
                m.remove("actions");
            }
            if rng.chance(0.2) {
                spoil(rng, &mut doc);
                reference = None;
            }
            return (
                Kind::Simulate,
                Input::Csv {
                    scenario: doc.to_string(),
                    csv,
                    reference,
                },
            );
        }
    }
    if rng.chance(0.25) {
        spoil(rng, &mut doc);
        own = false;
    }
    let kind = if simulate {
        Kind::Simulate
    } else {
        Kind::Verify { own }
    };
    (kind, Input::Json(doc.to_string()))
}

/// Every number of every state in a simulate document is finite (`serde_json` writes NaN as
/// `null`, so a null where the model has the field is a failure too), and every heading after
/// the initial state lies in `[0, 2π)`.
fn states_are_finite(doc: &Value) -> bool {
    doc["states"].as_array().is_some_and(|states| {
        states.iter().enumerate().all(|(i, s)| {
            let heading = s["heading"].as_f64().unwrap_or(f64::NAN);
            ["frame", "x", "y", "heading", "speed", "vx", "vy", "accel"]
                .iter()
                .all(|k| s[*k].as_f64().is_some_and(f64::is_finite))
                && (i == 0 || (0.0..core::f64::consts::TAU).contains(&heading))
        })
    })
}

/// `run()`'s result, or None where it panicked.
fn without_panic<T>(run: impl FnOnce() -> T) -> Option<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)).ok()
}

/// A run's standard output as the one JSON document it must be.
fn stdout_json(case: u64, out: &[u8], text: &str) -> Value {
    serde_json::from_slice(out)
        .unwrap_or_else(|e| panic!("case {case}: stdout is not JSON ({e}): {text}"))
}

/// A refusal as the contract says: nothing on stdout, the error names a field, its message is
/// one line.
fn assert_clean_refusal(case: u64, text: &str, out: &[u8], e: &kinetics2d_cli::CliError) {
    assert!(out.is_empty(), "case {case}: partial stdout for {text}");
    assert!(!e.field.is_empty(), "case {case}: no field in {e:?}");
    assert!(!e.message.contains('\n'), "case {case}: {e:?}");
}

/// `FUZZ_CASES` and `FUZZ_SEED` (environment) widen a local run, e.g.
/// `FUZZ_CASES=50000 FUZZ_SEED=7 cargo test --release -p kinetics2d-cli --test fuzz`.
fn setting(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_scenarios_never_panic_and_answer_in_the_contract() {
    let cases = setting("FUZZ_CASES", 600);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ setting("FUZZ_SEED", 0).wrapping_mul(0x2545_F491));
    let (mut simulated, mut verified, mut rejected, mut own_accepted) = (0, 0, 0, 0);
    let (mut from_csv, mut csv_matched) = (0, 0);
    for case in 0..cases {
        let (kind, input) = scenario(&mut rng);
        let simulate = kind == Kind::Simulate;
        let (mut out, mut diag) = (Vec::new(), Vec::new());
        let text = match &input {
            Input::Json(text) => text.clone(),
            Input::Csv { scenario, csv, .. } => format!("{scenario} with actions.csv:\n{csv}"),
        };
        let result = without_panic(|| match &input {
            Input::Json(text) if simulate => {
                kinetics2d_cli::run_simulate(text.as_bytes(), &mut out, &mut diag, false)
                    .map(|_| true)
            }
            Input::Json(text) => kinetics2d_cli::run_verify(text.as_bytes(), &mut out, &mut diag),
            Input::Csv { scenario, csv, .. } => {
                let options = kinetics2d_cli::SimulateOptions {
                    actions: Some(kinetics2d_cli::Source {
                        name: "actions.csv",
                        bytes: csv.as_bytes(),
                    }),
                    ..kinetics2d_cli::SimulateOptions::default()
                };
                kinetics2d_cli::run_simulate_with(
                    scenario.as_bytes(),
                    &options,
                    &mut out,
                    &mut diag,
                )
                .map(|_| true)
            }
        })
        .unwrap_or_else(|| panic!("case {case} panicked on {text}"));
        match result {
            Ok(_) => {
                let doc = stdout_json(case, &out, &text);
                if simulate {
                    assert!(states_are_finite(&doc), "case {case}: {doc} from {text}");
                    simulated += 1;
                    if let Input::Csv { reference, .. } = &input {
                        from_csv += 1;
                        if let Some(reference) = reference {
                            // The same actions in JSON give the same run, byte for byte.
                            let mut json_out = Vec::new();
                            let json = kinetics2d_cli::run_simulate(
                                reference.as_bytes(),
                                &mut json_out,
                                Vec::new(),
                                false,
                            );
                            if json.is_ok() {
                                assert_eq!(
                                    json_out, out,
                                    "case {case}: CSV and JSON actions differ: {text}"
                                );
                                csv_matched += 1;
                            }
                        }
                    }
                } else {
                    assert!(doc["valid"].is_boolean(), "case {case}: {doc}");
                    if kind == (Kind::Verify { own: true }) {
                        // No false rejection: the model's own trajectory is feasible.
                        assert_eq!(doc["valid"], json!(true), "case {case}: {doc} for {text}");
                        own_accepted += 1;
                    }
                    verified += 1;
                }
            }
            Err(e) => {
                assert_clean_refusal(case, &text, &out, &e);
                rejected += 1;
            }
        }
    }
    // The generator reaches every outcome often enough to mean something (per 600 cases; low
    // enough that other seeds pass too: FUZZ_SEED 1 to 10 checked).
    let share = |n: u64| n * 600 / cases.max(1);
    assert!(
        share(simulated) > 100
            && share(verified) > 20
            && share(rejected) > 30
            && share(own_accepted) > 10
            && share(from_csv) > 15
            && share(csv_matched) > 8,
        "{simulated} {verified} {rejected} {own_accepted} {from_csv} {csv_matched} of {cases}"
    );
}

/// The input forms of a dataset case.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Form {
    /// `{"model", "tracks": [...]}`.
    Tracks,
    /// JSON Lines, the model from `--model`.
    Jsonl,
    /// CSV with a column mapping, the model from `--model`.
    Csv,
}

/// The CSV of `tracks` with renamed columns in a random order, time in ms or s, and the
/// `--columns` mapping that reads it back; `spoil`: one bad cell.
fn dataset_csv(
    rng: &mut Rng,
    tracks: &[(String, Vec<Value>)],
    spoil: bool,
) -> (String, String, bool) {
    let keys = kinetics2d_cli::dataset::COLUMN_KEYS;
    let seconds = rng.chance(0.3);
    let mut order: Vec<usize> = (0..keys.len()).collect();
    for i in (1..order.len()).rev() {
        let j = rng.index(i + 1);
        order.swap(i, j);
    }
    let header = |k: usize| format!("c_{}", keys[k]);
    let columns = order
        .iter()
        .map(|&k| format!("{}={}", keys[k], header(k)))
        .collect::<Vec<_>>()
        .join(",");
    let mut lines = vec![
        order
            .iter()
            .map(|&k| header(k))
            .collect::<Vec<_>>()
            .join(","),
    ];
    for (id, states) in tracks {
        for s in states {
            let cell = |k: usize| -> String {
                match keys[k] {
                    "id" => id.clone(),
                    "time" => {
                        let ms = s["frame"].as_i64().unwrap_or(0);
                        if seconds {
                            format!("{:?}", ms as f64 / 1000.0)
                        } else {
                            ms.to_string()
                        }
                    }
                    key => s
                        .get(key)
                        .and_then(Value::as_f64)
                        .map_or(String::new(), |v| format!("{v:?}")),
                }
            };
            lines.push(order.iter().map(|&k| cell(k)).collect::<Vec<_>>().join(","));
        }
    }
    if spoil && lines.len() > 1 {
        let line = 1 + rng.index(lines.len() - 1);
        let mut cells: Vec<String> = lines[line].split(',').map(str::to_owned).collect();
        let c = rng.index(cells.len());
        let bad = rng.pick(&["x", "nan", "inf", "1e999", "0.5.1", "1,2", "-"]);
        bad.clone_into(&mut cells[c]);
        lines[line] = cells.join(",");
        if rng.chance(0.2) {
            lines[0] = lines[0].replacen("c_x", "c_q", 1);
        }
    }
    (lines.join("\n") + "\n", columns, seconds)
}

/// Seeded random datasets through `run_verify_reader` in every form (a `tracks` document,
/// JSON Lines, CSV with a random column mapping and time unit), with noise from the file, the
/// flags or neither, now and then one spoiled value, line or cell, a repeated frame or a track
/// id that comes back: no panic; a complete document with a summary whose counts add up
/// (exit 0/1), or one error line naming a field (exit 2) and nothing on stdout; and tracks the
/// model produced itself, left untouched, verify as valid in every form.
#[test]
#[allow(clippy::too_many_lines)]
fn random_datasets_never_panic_and_answer_in_the_contract() {
    let cases = setting("FUZZ_CASES", 600) / 4;
    let mut rng = Rng(0x2545_F491_4F6C_DD1D ^ setting("FUZZ_SEED", 0).wrapping_mul(0x9E37_79B9));
    let (mut answered, mut refused, mut own_accepted) = (0u64, 0u64, 0u64);
    for case in 0..cases {
        let model_value = model(&mut rng);
        let n_tracks = rng.index(4) + 1;
        let mut own = true;
        let mut tracks: Vec<(String, Vec<Value>)> = Vec::new();
        for k in 0..n_tracks {
            let mut doc = json!({"model": model_value, "initial_state": state(&mut rng, 0)});
            let n = rng.index(10) + 2;
            doc["actions"] = Value::Array((0..n).map(|_| action(&mut rng)).collect());
            let states = own_run(&mut doc)
                .and_then(|out| serde_json::from_slice::<Value>(&out).ok())
                .and_then(|v| v["states"].as_array().cloned());
            let states = if let Some(mut s) = states {
                for st in &mut s {
                    if let Value::Object(m) = st {
                        m.retain(|_, v| !v.is_null());
                    }
                }
                s
            } else {
                own = false;
                let mut frame = 0;
                (0..=rng.below(5))
                    .map(|_| {
                        frame += rng.pick(&[40, 100, 400]);
                        state(&mut rng, frame)
                    })
                    .collect()
            };
            tracks.push((format!("t{k}"), states));
        }
        let spoiled = rng.chance(0.3);
        if spoiled {
            own = false;
            let (_, states) = &mut tracks[rng.index(n_tracks)];
            let i = rng.index(states.len());
            match rng.below(3) {
                0 => {
                    let keys: Vec<String> = states[i]
                        .as_object()
                        .map(|m| m.keys().cloned().collect())
                        .unwrap_or_default();
                    let key = rng.pick(&keys);
                    states[i][key] = absurd(&mut rng);
                }
                1 => {
                    let again = states[i].clone();
                    states.insert(i, again);
                }
                _ => states[i]["x"] = json!(states[i]["x"].as_f64().unwrap_or(0.0) + 50.0),
            }
        }
        let noise = rng.pick(&[0.0, 0.0, 0.01, 0.1, 0.5]);
        let form = rng.pick(&[Form::Tracks, Form::Jsonl, Form::Csv]);
        let model_text = json!({"model": model_value}).to_string();
        let mut options = kinetics2d_cli::VerifyOptions::default();
        let flags = rng.chance(0.5);
        if flags {
            options.noise = kinetics2d_cli::NoiseFlags {
                position: Some(noise),
                heading: Some(noise),
                speed: Some(noise),
                ..kinetics2d_cli::NoiseFlags::default()
            };
        }
        let (text, columns, seconds) = match form {
            Form::Tracks => {
                let mut doc = json!({
                    "model": model_value,
                    "tracks": tracks.iter().map(|(id, s)| json!({"id": id, "states": s})).collect::<Vec<_>>(),
                });
                if !flags {
                    doc["noise"] = json!({"position": noise, "heading": noise, "speed": noise});
                }
                (doc.to_string(), String::new(), false)
            }
            Form::Jsonl => {
                let mut text: String = tracks
                    .iter()
                    .map(|(id, s)| json!({"id": id, "states": s}).to_string() + "\n")
                    .collect();
                if rng.chance(0.1) {
                    text.push_str("{\"id\": \"broken\", \"states\": [\n");
                    own = false;
                }
                (text, String::new(), false)
            }
            Form::Csv => {
                let spoil_cell = rng.chance(0.2);
                own &= !spoil_cell;
                if rng.chance(0.1) && tracks.len() > 1 {
                    // A track that comes back after another one.
                    let again = tracks[0].clone();
                    tracks.push(again);
                    own = false;
                }
                dataset_csv(&mut rng, &tracks, spoil_cell)
            }
        };
        let model_with_noise = if flags || form == Form::Tracks {
            model_text
        } else {
            json!({"model": model_value, "noise": {"position": noise, "heading": noise, "speed": noise}}).to_string()
        };
        options.format = match form {
            Form::Tracks => kinetics2d_cli::InputFormat::Json,
            Form::Jsonl => kinetics2d_cli::InputFormat::Jsonl,
            Form::Csv => kinetics2d_cli::InputFormat::Csv,
        };
        if form != Form::Tracks {
            options.model = Some(kinetics2d_cli::Source {
                name: "model.json",
                bytes: model_with_noise.as_bytes(),
            });
        }
        if form == Form::Csv {
            options.columns = Some(&columns);
            if seconds {
                options.time_unit = kinetics2d_cli::dataset::TimeUnit::Seconds;
            }
        }
        options.name = "data";
        let (mut out, mut diag) = (Vec::new(), Vec::new());
        let result = without_panic(|| {
            kinetics2d_cli::run_verify_reader(text.as_bytes(), None, &options, &mut out, &mut diag)
        })
        .unwrap_or_else(|| panic!("case {case} ({form:?}) panicked on {text}"));
        match result {
            Ok(valid) => {
                let doc = stdout_json(case, &out, &text);
                let s = &doc["summary"];
                let count = |k: &str| s[k].as_u64().unwrap_or(u64::MAX);
                assert_eq!(
                    count("accepted") + count("rejected"),
                    count("transitions"),
                    "case {case}: {s}"
                );
                // Every transition has one decision, every rejection one deciding check.
                let total = |k: &str| -> u64 {
                    s[k].as_object()
                        .unwrap()
                        .values()
                        .filter_map(Value::as_u64)
                        .sum()
                };
                assert_eq!(
                    total("by_decision"),
                    count("transitions"),
                    "case {case}: {s}"
                );
                assert_eq!(total("by_check"), count("rejected"), "case {case}: {s}");
                assert_eq!(doc["valid"], json!(valid), "case {case}");
                assert_eq!(
                    doc["tracks"].as_array().map(Vec::len),
                    usize::try_from(count("tracks")).ok()
                );
                if own {
                    assert!(
                        valid,
                        "case {case} ({form:?}): the model's own tracks rejected: {doc} for {text}"
                    );
                    own_accepted += 1;
                }
                answered += 1;
            }
            Err(e) => {
                assert!(
                    !own || text.is_empty(),
                    "case {case} ({form:?}): own tracks refused: {e} for {text}"
                );
                assert_clean_refusal(case, &text, &out, &e);
                refused += 1;
            }
        }
    }
    let share = |n: u64| n * 150 / cases.max(1);
    assert!(
        share(answered) > 30 && share(refused) > 15 && share(own_accepted) > 15,
        "{answered} {refused} {own_accepted} of {cases}"
    );
}

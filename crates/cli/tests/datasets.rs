//! Recorded datasets through the command line (issue 13 items 3 and 6): many tracks in one run
//! from a `tracks` document, JSON Lines and CSV with a column mapping, the measurement noise
//! from the file, the `--model` file or the flags, headings and speeds derived from positions,
//! the summary, exit codes, one error line naming the line, row or column for bad input, a
//! stream that never ends (nothing is slurped), and the committed CommonRoad vehicles at the
//! recommended noise.

mod common;

use std::fmt::Write as _;

use kinetics2d::prelude::*;
use kinetics2d_testkit::Rng;
use rstest::rstest;
use serde_json::{Value, json};

/// A pedestrian (point mass, "strict": 3 m/s, 3 m/s²).
const WALKER: &str = r#"{"type": "point_mass", "speed_range": 3, "accel_range": 3}"#;

/// A passenger car (kinematic, the limits of docs/verification.md's real-data figures).
const CAR: &str = r#"{"type": "single_track_kinematics", "lf": 1.3, "lr": 1.5,
    "steer_range": 0.6, "speed_range": [0, 50], "accel_range": [-9, 4]}"#;

fn write(name: &str, text: &str) -> String {
    let path = common::temp_path(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

/// `n` walks of the point mass, 400 ms apart, positions perturbed by up to `noise` m and the
/// velocity by up to `noise` m/s in norm and `noise` rad in direction (inside the bounds).
fn walks(n: usize, steps: usize, noise: f64, seed: u64) -> Vec<(String, Vec<State>)> {
    let model = PointMass::new(PointMassParams {
        speed_range: 3.0.into(),
        accel_range: 3.0.into(),
        interval: 400,
        ..PointMassParams::default()
    })
    .unwrap();
    let mut rng = Rng(seed);
    (0..n)
        .map(|k| {
            let mut s = State::new(
                0,
                rng.uniform(-50.0, 50.0),
                rng.uniform(-50.0, 50.0),
                0.0,
                0.0,
            );
            let heading = rng.uniform(0.0, core::f64::consts::TAU);
            s.velocity = DVec2::new(heading.cos(), heading.sin()) * rng.uniform(0.5, 2.0);
            s.heading = heading;
            s.speed = s.velocity.length();
            let mut states = vec![s];
            for _ in 0..steps {
                let a = DVec2::new(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
                s = model.step(&s, a, None).unwrap().state;
                states.push(s);
            }
            for st in &mut states {
                let d = rng.uniform(0.0, noise);
                let angle = rng.uniform(0.0, core::f64::consts::TAU);
                st.position += DVec2::new(angle.cos(), angle.sin()) * d;
                let v = st.velocity.length();
                let dir = st.velocity.y.atan2(st.velocity.x) + rng.uniform(-noise, noise);
                let r = (v + rng.uniform(-noise, noise)).max(0.0);
                st.velocity = DVec2::new(dir.cos(), dir.sin()) * r;
                st.speed = r;
                st.heading = dir.rem_euclid(core::f64::consts::TAU);
            }
            (format!("walker-{k}"), states)
        })
        .collect()
}

fn state_json(s: &State) -> Value {
    json!({"frame": s.frame, "x": s.position.x, "y": s.position.y, "heading": s.heading,
           "speed": s.speed, "vx": s.velocity.x, "vy": s.velocity.y})
}

fn tracks_doc(model: &str, tracks: &[(String, Vec<State>)], noise: Option<f64>) -> String {
    let mut doc = json!({
        "model": serde_json::from_str::<Value>(model).unwrap(),
        "tracks": tracks.iter().map(|(id, states)| json!({
            "id": id, "states": states.iter().map(state_json).collect::<Vec<_>>()
        })).collect::<Vec<_>>(),
    });
    if let Some(n) = noise {
        doc["noise"] = json!({"position": n, "heading": n, "speed": n});
    }
    doc.to_string()
}

fn jsonl(tracks: &[(String, Vec<State>)]) -> String {
    tracks
        .iter()
        .map(|(id, states)| {
            json!({"id": id, "source": "test", "states": states.iter().map(state_json).collect::<Vec<_>>()})
                .to_string()
                + "\n"
        })
        .collect()
}

/// CSV with a dataset's own headers (time in seconds): `track_id, t_s, px, py, vx, vy, extra`.
fn csv_seconds(tracks: &[(String, Vec<State>)]) -> String {
    let mut out = String::from("track_id,t_s,px,py,vx,vy,agent_type\n");
    for (id, states) in tracks {
        for s in states {
            let _ = writeln!(
                out,
                "{id},{},{:?},{:?},{:?},{:?},pedestrian",
                s.frame as f64 / 1000.0,
                s.position.x,
                s.position.y,
                s.velocity.x,
                s.velocity.y
            );
        }
    }
    out
}

const CSV_COLUMNS: &str = "id=track_id,time=t_s,x=px,y=py,vx=vx,vy=vy";

/// The noise flags of the walkers' tracks: 0.05 for position, heading and speed.
const NOISE_005: [&str; 6] = [
    "--noise-position",
    "0.05",
    "--noise-heading",
    "0.05",
    "--noise-speed",
    "0.05",
];

#[test]
fn tracks_in_every_format_give_the_same_report() {
    let tracks = walks(40, 12, 0.05, 1);
    let model = write("walker-model.json", &format!(r#"{{"model": {WALKER}}}"#));
    let noise = NOISE_005;
    let doc = common::run(
        &["verify", "-"],
        tracks_doc(WALKER, &tracks, Some(0.05)).as_bytes(),
    );
    let lines = common::run(
        &[
            &["verify", "--model", &model, "--format", "jsonl", "-"][..],
            &noise,
        ]
        .concat(),
        jsonl(&tracks).as_bytes(),
    );
    let csv = common::run(
        &[
            &[
                "verify",
                "--model",
                &model,
                "--format",
                "csv",
                "--columns",
                CSV_COLUMNS,
                "--time-unit",
                "s",
                "-",
            ][..],
            &noise,
        ]
        .concat(),
        csv_seconds(&tracks).as_bytes(),
    );
    for out in [&doc, &lines, &csv] {
        assert_eq!(out.code, Some(0), "{out:?}");
        assert!(out.stderr.is_empty(), "{out:?}");
    }
    let d = common::json(&doc.stdout);
    assert_eq!(d, common::json(&lines.stdout));
    // CSV headings come from the velocities here (no heading column): the point mass checks
    // the velocity, so the verdicts are the same.
    let c = common::json(&csv.stdout);
    assert_eq!(d["summary"], c["summary"]);
    let summary = &d["summary"];
    assert_eq!(summary["tracks"], 40);
    assert_eq!(summary["valid_tracks"], 40);
    assert_eq!(summary["transitions"], 40 * 12);
    assert_eq!(summary["accepted"], 40 * 12);
    assert_eq!(d["valid"], true);
    let first = &d["tracks"][0];
    assert_eq!(first["id"], "walker-0");
    let t = &first["transitions"][0];
    assert_eq!(t["frame"], 400);
    assert!(["reproduced", "outer_bounds"].contains(&t["decided_by"].as_str().unwrap()));
    assert!(t["violations"].as_array().unwrap().is_empty());
    if t["decided_by"] == "reproduced" {
        assert!(t["inferred"]["residual"].as_f64().unwrap() <= 1.0, "{t}");
        assert_eq!(t["inferred"]["action"].as_array().unwrap().len(), 2);
    }
}

#[test]
fn teleports_are_rejected_and_counted_and_the_worst_tracks_named() {
    let mut tracks = walks(10, 10, 0.05, 2);
    // Track 3 jumps 5 m sideways twice, track 7 once.
    for (k, frames) in [(3, vec![4, 8]), (7, vec![5])] {
        for f in frames {
            for s in &mut tracks[k].1[f..] {
                s.position.y += 5.0;
            }
        }
    }
    let out = common::run(
        &["verify", "-"],
        tracks_doc(WALKER, &tracks, Some(0.05)).as_bytes(),
    );
    assert_eq!(out.code, Some(1), "{out:?}");
    let d = common::json(&out.stdout);
    let s = &d["summary"];
    assert_eq!(
        (s["tracks"].as_u64(), s["valid_tracks"].as_u64()),
        (Some(10), Some(8))
    );
    assert_eq!(s["rejected"], 3);
    assert_eq!(s["by_decision"]["rejected"], 3);
    let by_check: u64 = s["by_check"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(by_check, 3);
    assert_eq!(
        s["worst_tracks"],
        json!([{"id": "walker-3", "rejected": 2, "transitions": 10},
               {"id": "walker-7", "rejected": 1, "transitions": 10}])
    );
    let bad = &d["tracks"][3]["transitions"][3];
    assert_eq!(
        (bad["frame"].as_i64(), bad["valid"].as_bool()),
        (Some(1600), Some(false))
    );
    assert_eq!(bad["decided_by"], "rejected");
    assert!(
        bad["violations"][0]["value"].as_f64().unwrap()
            > bad["violations"][0]["limit"].as_f64().unwrap()
    );
    assert_eq!(d["tracks"][3]["valid"], false);
    // --summary-only: the same summary, no tracks.
    let only = common::run(
        &["verify", "--summary-only", "-"],
        tracks_doc(WALKER, &tracks, Some(0.05)).as_bytes(),
    );
    let o = common::json(&only.stdout);
    assert_eq!(o["summary"], d["summary"]);
    assert!(o.get("tracks").is_none());
    // Without noise the noisy walks are mostly rejected: the noise matters.
    let exact = common::run(
        &[
            "verify",
            "--noise-position",
            "0",
            "--noise-heading",
            "0",
            "--noise-speed",
            "0",
            "-",
        ],
        tracks_doc(WALKER, &tracks, Some(0.05)).as_bytes(),
    );
    let e = common::json(&exact.stdout);
    assert!(
        e["summary"]["rejected"].as_u64().unwrap() > 50,
        "{}",
        e["summary"]
    );
}

#[test]
fn one_thread_and_two_give_the_same_bytes() {
    let tracks = walks(300, 8, 0.08, 3);
    let text = jsonl(&tracks);
    let model = write("walker-model-threads.json", WALKER);
    let args = |threads: &'static str| {
        let head = [
            "verify",
            "--model",
            model.as_str(),
            "--format",
            "jsonl",
            "--threads",
            threads,
        ];
        [&head[..], &NOISE_005, &["-"]].concat()
    };
    let one = common::run(&args("1"), text.as_bytes());
    let two = common::run(&args("2"), text.as_bytes());
    assert_eq!(one.code, two.code);
    assert_eq!(one.stdout, two.stdout);
}

#[test]
fn the_single_trajectory_output_gains_decided_by_and_inferred() {
    let scenario = r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
        "steer_range": 0.5, "speed_range": [0, 30], "accel_range": [-8, 3]},
        "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10},
        "actions": [[1.0, 0.1], [0.5, 0.05]]}"#;
    let sim = common::simulate(scenario);
    let out = common::verify(&sim.stdout);
    assert_eq!(out.code, Some(0), "{out:?}");
    let d = common::json(&out.stdout);
    assert_eq!(
        d.as_object().unwrap().keys().collect::<Vec<_>>(),
        ["transitions", "valid"]
    );
    let t = &d["transitions"][0];
    assert_eq!(t["decided_by"], "reproduced");
    let action = t["inferred"]["action"].as_array().unwrap();
    assert!((action[0].as_f64().unwrap() - 1.0).abs() < 1e-5, "{t}");
    assert!((action[1].as_f64().unwrap() - 0.1).abs() < 1e-5, "{t}");
    // The same file with "noise": accepted, and a negative bound is refused naming the field.
    let mut doc = common::json(&sim.stdout);
    doc["noise"] = json!({"position": 0.1});
    assert_eq!(common::verify(&doc.to_string()).code, Some(0));
    doc["noise"] = json!({"position": -0.1});
    let bad = common::verify(&doc.to_string());
    assert_eq!(bad.code, Some(2));
    assert!(bad.stderr.starts_with("error: noise.position: "), "{bad:?}");
}

#[test]
fn the_committed_commonroad_vehicles_verify_through_the_command_line() {
    // docs/verification.md's recommendation for such data: 0.1 m, 0.05 rad, 0.5 m/s.
    let data = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../single-track-kinematics/tests/data/real/commonroad_vehicles.jsonl"
    );
    let model = write("car.json", &format!(r#"{{"model": {CAR}}}"#));
    let out = common::run(
        &[
            "verify",
            "--model",
            &model,
            "--noise-position",
            "0.1",
            "--noise-heading",
            "0.05",
            "--noise-speed",
            "0.5",
            data,
        ],
        b"",
    );
    // A few transitions are rejected (speed changes beyond the acceleration range, jumps).
    assert_eq!(out.code, Some(1), "{}", out.stderr);
    assert!(out.stderr.is_empty(), "{out:?}");
    let d = common::json(&out.stdout);
    let s = &d["summary"];
    assert_eq!(s["tracks"], 36);
    assert_eq!(s["transitions"], 1286);
    let accepted = s["accepted"].as_u64().unwrap();
    assert!(accepted * 100 >= 97 * 1286, "{s}");
    let reproduced = s["by_decision"]["reproduced"].as_u64().unwrap();
    assert!(reproduced * 100 >= 99 * accepted, "{s}");
    // Every rejection names a check with its value beyond its limit.
    for t in d["tracks"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|t| t["transitions"].as_array().unwrap())
    {
        if t["valid"] == false {
            let v = &t["violations"][0];
            assert!(
                v["check"].is_string() && v["value"].as_f64() != v["limit"].as_f64(),
                "{t}"
            );
        }
    }
    // Without noise, most are rejected (docs/verification.md: 6.3 % accepted).
    let exact = common::run(&["verify", "--model", &model, "--summary-only", data], b"");
    let e = common::json(&exact.stdout);
    assert!(
        e["summary"]["accepted"].as_u64().unwrap() * 10 < 1286,
        "{}",
        e["summary"]
    );
    // stats reads the same file and suggests a noise of the recommended size.
    let stats = common::run(&["stats", data], b"");
    assert_eq!(stats.code, Some(0), "{stats:?}");
    assert!(
        stats
            .stdout
            .starts_with("36 tracks, 1322 states, 1286 transitions"),
        "{}",
        stats.stdout
    );
    let suggestion = stats.stdout.lines().last().unwrap();
    let value = |flag: &str| -> f64 {
        suggestion
            .split(flag)
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!(
        (0.05..0.3).contains(&value("--noise-position ")),
        "{suggestion}"
    );
    assert!(
        (0.02..0.1).contains(&value("--noise-heading ")),
        "{suggestion}"
    );
}

#[test]
fn positions_alone_verify_with_derive() {
    // A walk recorded as positions only (ETH/UCY-like, 2.5 Hz), and the same with a 3 m jump.
    let tracks = walks(20, 15, 0.0, 4);
    let mut text = String::from("ped,frame_ms,x,y\n");
    for (id, states) in &tracks {
        for s in states {
            let _ = writeln!(
                text,
                "{id},{},{:?},{:?}",
                s.frame, s.position.x, s.position.y
            );
        }
    }
    let model = write("walker-derive.json", WALKER);
    let args = [
        "verify",
        "--model",
        model.as_str(),
        "--format",
        "csv",
        "--columns",
        "id=ped,time=frame_ms",
        "--derive",
        "--noise-position",
        "0.02",
        "--summary-only",
        "-",
    ];
    let out = common::run(&args, text.as_bytes());
    assert_eq!(out.code, Some(0), "{out:?}");
    let d = common::json(&out.stdout);
    assert_eq!(d["summary"]["accepted"], 20 * 15);
    // Without --derive the file has no heading: refused, naming the missing column.
    let without: Vec<&str> = args.iter().copied().filter(|a| *a != "--derive").collect();
    let no = common::run(&without, text.as_bytes());
    assert_eq!(no.code, Some(2), "{no:?}");
    assert!(no.stderr.contains("--derive"), "{no:?}");
    // A 3 m jump in one track is rejected.
    let jumped: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if (8..=40).contains(&i) && l.starts_with("walker-0,") {
                let mut c: Vec<String> = l.split(',').map(str::to_owned).collect();
                c[2] = format!("{:?}", c[2].parse::<f64>().unwrap() + 3.0);
                c.join(",") + "\n"
            } else {
                l.to_owned() + "\n"
            }
        })
        .collect();
    let out = common::run(&args, jumped.as_bytes());
    assert_eq!(out.code, Some(1), "{out:?}");
    let d = common::json(&out.stdout);
    assert_eq!(d["summary"]["worst_tracks"][0]["id"], "walker-0");
    // The kinematic model bounds the acceleration only loosely: a warning says so.
    let car = write("car-derive.json", CAR);
    let out = common::run(
        &[
            "verify",
            "--model",
            &car,
            "--format",
            "csv",
            "--columns",
            "id=ped,time=frame_ms",
            "--derive",
            "--summary-only",
            "-",
        ],
        text.as_bytes(),
    );
    assert!(out.stderr.contains("--derive-accel"), "{out:?}");
    // The dynamic model bounds none: --derive-accel is required.
    let dynamic = write(
        "dyn-derive.json",
        r#"{"type": "single_track_dynamics", "lf": 1.2, "lr": 1.4, "mass": 1200, "mass_height": 0.5}"#,
    );
    let out = common::run(
        &[
            "verify",
            "--model",
            &dynamic,
            "--format",
            "csv",
            "--columns",
            "id=ped,time=frame_ms",
            "--derive",
            "-",
        ],
        text.as_bytes(),
    );
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stderr.starts_with("error: --derive: "), "{out:?}");
}

/// Bad input in each form: exit 2, one stderr line naming where, nothing on stdout.
#[rstest]
#[case::jsonl_syntax(
    "jsonl",
    "{\"id\": 1, \"states\": [S]}\n{\"id\": 2, \"states\": [S,}\n",
    "FILE line 2, states[1]"
)]
#[case::jsonl_field(
    "jsonl",
    "{\"id\": 1, \"states\": [S, {\"frame\": 100, \"x\": 0, \"y\": \"a\", \"heading\": 0, \"speed\": 1}]}\n",
    "FILE line 1, states[1].y"
)]
#[case::jsonl_frames(
    "jsonl",
    "{\"id\": 1, \"states\": [S, S]}\n",
    "FILE line 1, states[1].frame"
)]
#[case::jsonl_missing_speed(
    "jsonl",
    "{\"id\": 1, \"states\": [{\"frame\": 0, \"x\": 0, \"y\": 0, \"heading\": 0}]}\n",
    "FILE line 1, states[0].speed"
)]
#[case::jsonl_not_a_track("jsonl", "[1, 2]\n", "FILE line 1")]
#[case::jsonl_empty("jsonl", "\n\n", "FILE")]
#[case::csv_missing_column("csv", "frame,x,heading,speed\n0,0,0,1\n", "FILE row 1")]
#[case::csv_bad_cell(
    "csv",
    "id,frame,x,y,heading,speed\na,0,0,0,0,1\na,100,0,x,0,1\n",
    "FILE row 3, column y"
)]
#[case::csv_non_finite(
    "csv",
    "id,frame,x,y,heading,speed\na,0,0,0,0,inf\n",
    "FILE row 2, column speed"
)]
#[case::csv_frames(
    "csv",
    "id,frame,x,y,heading,speed\na,0,0,0,0,1\na,0,0,0,0,1\n",
    "FILE row 3, column frame"
)]
#[case::csv_regrouped(
    "csv",
    "id,frame,x,y,heading,speed\na,0,0,0,0,1\nb,0,0,0,0,1\na,100,0,0,0,1\n",
    "FILE row 4, column id"
)]
#[case::csv_short_row("csv", "id,frame,x,y,heading,speed\na,0,0,0,0\n", "FILE row 2")]
#[case::csv_half_ms(
    "csv",
    "id,frame,x,y,heading,speed\na,0.5,0,0,0,1\n",
    "FILE row 2, column frame"
)]
#[case::csv_vx_alone(
    "csv",
    "id,frame,x,y,heading,speed,vx\na,0,0,0,0,1,2\n",
    "FILE row 2, column vy"
)]
fn bad_streamed_input_names_where(#[case] format: &str, #[case] text: &str, #[case] field: &str) {
    let text = text.replace(
        'S',
        r#"{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}"#,
    );
    let file = write(&format!("bad-{}.{format}", field.len() + text.len()), &text);
    let model = write(&format!("bad-model-{format}.json"), WALKER);
    let out = common::run(&["verify", "--model", &model, &file], b"");
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty(), "{out:?}");
    assert_eq!(out.stderr.lines().count(), 1, "{out:?}");
    let expected = format!("error: {}: ", field.replace("FILE", &file));
    assert!(
        out.stderr.starts_with(&expected),
        "{expected}: {}",
        out.stderr
    );
}

#[rstest]
#[case::noise_nan(&["--noise-position", "NaN"], "--noise-position")]
#[case::noise_negative(&["--noise-speed=-1"], "--noise-speed")]
#[case::columns_unknown(&["--format", "csv", "--columns", "psi=heading"], "--columns")]
#[case::columns_on_json(&["--columns", "x=px"], "--columns")]
#[case::no_model_for_jsonl(&["--format", "jsonl"], "--model")]
#[case::threads_zero(&["--threads", "0"], "--threads")]
fn bad_flags_name_the_flag(#[case] flags: &[&str], #[case] field: &str) {
    let mut args = vec!["verify"];
    args.extend_from_slice(flags);
    args.push("-");
    let doc = format!(
        r#"{{"model": {WALKER}, "states": [{{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}}]}}"#
    );
    let out = common::run(&args, doc.as_bytes());
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(
        out.stderr.starts_with(&format!("error: {field}")),
        "{out:?}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn tracks_documents_refuse_what_is_not_a_track() {
    let s = r#"{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}"#;
    for (doc, field) in [
        (format!(r#"{{"model": {WALKER}, "tracks": []}}"#), "tracks"),
        (
            format!(r#"{{"model": {WALKER}, "tracks": [{{"id": 1, "states": []}}]}}"#),
            "tracks[0].states",
        ),
        (
            format!(r#"{{"model": {WALKER}, "tracks": [{{"states": [{s}]}}]}}"#),
            "tracks[0].id",
        ),
        (
            format!(r#"{{"model": {WALKER}, "tracks": [{{"id": 1, "states": [{s}, {s}]}}]}}"#),
            "tracks[0].states[1].frame",
        ),
        (
            format!(
                r#"{{"model": {WALKER}, "tracks": [{{"id": 1, "states": [{s}]}}], "states": [{s}]}}"#
            ),
            "tracks",
        ),
        (format!(r#"{{"model": {WALKER}}}"#), "states"),
    ] {
        let out = common::verify(&doc);
        assert_eq!(out.code, Some(2), "{doc}: {out:?}");
        assert!(
            out.stderr.starts_with(&format!("error: {field}: ")),
            "{doc}: {out:?}"
        );
    }
}

/// A reader of tracks that never ends, and a writer that fails after a while: the run stops
/// with the writer's error, so neither the input nor the output is held whole.
#[test]
fn an_endless_stream_is_verified_as_it_comes() {
    struct Endless {
        line: Vec<u8>,
        at: usize,
    }
    impl std::io::Read for Endless {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let mut n = 0;
            while n < buf.len() {
                buf[n] = self.line[self.at];
                self.at = (self.at + 1) % self.line.len();
                n += 1;
            }
            Ok(n)
        }
    }
    struct Failing(usize);
    impl std::io::Write for Failing {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0 += buf.len();
            if self.0 > 40 << 20 {
                Err(std::io::Error::other("disk full"))
            } else {
                Ok(buf.len())
            }
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let line = jsonl(&walks(1, 50, 0.0, 5));
    let options = kinetics2d_cli::VerifyOptions {
        model: Some(kinetics2d_cli::Source {
            name: "walker.json",
            bytes: WALKER.as_bytes(),
        }),
        format: kinetics2d_cli::InputFormat::Jsonl,
        name: "endless.jsonl",
        ..kinetics2d_cli::VerifyOptions::default()
    };
    let mut sink = Failing(0);
    let err = kinetics2d_cli::run_verify_reader(
        Endless {
            line: line.into_bytes(),
            at: 0,
        },
        None,
        &options,
        &mut sink,
        std::io::sink(),
    )
    .unwrap_err();
    assert_eq!(err.field, "output", "{err}");
    assert!(sink.0 > 16 << 20);
}

//! Plots as a user makes them (`simulate --plot`, `plot`, `demo --output`), checked on the
//! image: the PNG decoded (its size, and the trace's colour where the trajectory is and equal
//! scales on the path's axes), the SVG parsed (the path's points where the states map to, the
//! start and end markers).

// Pixel coordinates and colour channels are small non-negative numbers cast on purpose.
#![allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

mod common;

use kinetics2d::state::State;
use kinetics2d_cli::plot::{Layout, PathMap, Rect, Trace, WIDTH, style};
use resvg::tiny_skia::Pixmap;
use resvg::usvg::roxmltree;
use serde_json::Value;

/// A kinematic car on an arc: 10 m/s, a constant steer, 60 steps.
const ARC: &str = r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
    "steer_range": 0.5, "speed_range": [0, 30], "accel_range": [-8, 3]},
    "initial_state": {"frame": 0, "x": 5, "y": -3, "heading": 0, "speed": 10},
    "actions": [[0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2],
                [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2],
                [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2],
                [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2], [0, 0.2]]}"#;

/// The states of a `simulate` output.
fn states_of(doc: &Value) -> Vec<State> {
    doc["states"]
        .as_array()
        .expect("states")
        .iter()
        .map(|s| {
            let f = |k: &str| s[k].as_f64().unwrap();
            let mut state = State::new(
                s["frame"].as_i64().unwrap(),
                f("x"),
                f("y"),
                f("heading"),
                f("speed"),
            );
            state.yaw_rate = s["yaw_rate"].as_f64();
            state.slip_angle = s["slip_angle"].as_f64();
            state
        })
        .collect()
}

fn rgb(hex: &str) -> [u8; 3] {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).unwrap();
    [(v >> 16) as u8, (v >> 8) as u8, v as u8]
}

/// Whether the pixel at `(x, y)` is within a small distance of `colour`.
fn is_colour(png: &Pixmap, x: u32, y: u32, colour: [u8; 3]) -> bool {
    png.pixel(x, y).is_some_and(|p| {
        let p = p.demultiply();
        let d = |a: u8, b: u8| i32::from(a).abs_diff(i32::from(b));
        p.alpha() > 200
            && d(p.red(), colour[0]) + d(p.green(), colour[1]) + d(p.blue(), colour[2]) < 60
    })
}

/// Whether a pixel of `colour` lies within `r` px of `(x, y)`.
fn colour_near(png: &Pixmap, (x, y): (f64, f64), r: i64, colour: [u8; 3]) -> bool {
    let (cx, cy) = (x.round() as i64, y.round() as i64);
    (-r..=r).any(|dx| {
        (-r..=r).any(|dy| {
            let (px, py) = (cx + dx, cy + dy);
            px >= 0 && py >= 0 && is_colour(png, px as u32, py as u32, colour)
        })
    })
}

/// The bounding box, px, of the pixels of `colour` inside `rect` (shrunk by 2 px, off the
/// frame).
fn colour_box(png: &Pixmap, rect: Rect, colour: [u8; 3]) -> Option<(u32, u32, u32, u32)> {
    let mut b: Option<(u32, u32, u32, u32)> = None;
    for y in (rect.top as u32 + 2)..(rect.top + rect.height) as u32 - 2 {
        for x in (rect.left as u32 + 2)..(rect.left + rect.width) as u32 - 2 {
            if is_colour(png, x, y, colour) {
                b = Some(match b {
                    None => (x, x, y, y),
                    Some((a, c, d, e)) => (a.min(x), c.max(x), d.min(y), e.max(y)),
                });
            }
        }
    }
    b
}

#[test]
fn simulate_plot_png_draws_the_trajectory_where_it_is() {
    let dir = common::temp_dir("plot-png");
    let scenario = dir.join("arc.json");
    std::fs::write(&scenario, ARC).unwrap();
    let png_path = dir.join("arc.png");
    let out = common::run(
        &[
            "simulate",
            scenario.to_str().unwrap(),
            "--plot",
            png_path.to_str().unwrap(),
        ],
        b"",
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    let states = states_of(&common::json(&out.stdout));
    let png = Pixmap::decode_png(&std::fs::read(&png_path).unwrap()).expect("a PNG");
    std::fs::remove_dir_all(&dir).unwrap();

    let traces = [Trace {
        label: "single_track_kinematics",
        states: &states,
    }];
    let layout = Layout::new(&traces);
    assert_eq!(png.width(), WIDTH as u32);
    assert_eq!(png.height(), layout.height.ceil() as u32);
    // The kinematic model has a yaw rate and a slip angle: four panels over time.
    assert_eq!(layout.panels.len(), 4);
    let colour = rgb(style(0).0);
    let map = PathMap::new(layout.path, &traces);
    for (i, s) in states.iter().enumerate() {
        let pixel = map.to_pixel(s.position.x, s.position.y);
        assert!(layout.path.contains(pixel.0, pixel.1));
        // The start marker is a circle open in the middle: its ring is 4 to 6 px out.
        let r = if i == 0 { 6 } else { 2 };
        assert!(
            colour_near(&png, pixel, r, colour),
            "no trace colour near {pixel:?} for ({}, {})",
            s.position.x,
            s.position.y
        );
    }
    // Away from the arc (its centre, the panel's corners) there is none.
    let xs: Vec<f64> = states.iter().map(|s| s.position.x).collect();
    let ys: Vec<f64> = states.iter().map(|s| s.position.y).collect();
    let (x_lo, x_hi) = (
        xs.iter().copied().fold(f64::MAX, f64::min),
        xs.iter().copied().fold(f64::MIN, f64::max),
    );
    let (y_lo, y_hi) = (
        ys.iter().copied().fold(f64::MAX, f64::min),
        ys.iter().copied().fold(f64::MIN, f64::max),
    );
    let far = map.to_pixel(x_hi + 0.3 * (x_hi - x_lo), y_lo - 0.3 * (y_hi - y_lo));
    assert!(!colour_near(&png, far, 3, colour), "colour at {far:?}");
    // Equal scales: the drawn path's box has the data's aspect ratio (±4 px, the line width
    // and the markers).
    let (bx0, bx1, by0, by1) = colour_box(&png, layout.path, colour).expect("the path is drawn");
    let (w, h) = (f64::from(bx1 - bx0), f64::from(by1 - by0));
    let expected_h = w * (y_hi - y_lo) / (x_hi - x_lo);
    assert!(
        (h - expected_h).abs() < 12.0,
        "box {w} x {h}, expected height {expected_h}"
    );
}

#[test]
fn the_svg_path_and_markers_are_at_the_states() {
    let dir = common::temp_dir("plot-svg");
    let svg_path = dir.join("arc.svg");
    let out = common::run(
        &["simulate", "-", "--plot", svg_path.to_str().unwrap()],
        ARC.as_bytes(),
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    let states = states_of(&common::json(&out.stdout));
    let text = std::fs::read_to_string(&svg_path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the SVG is well-formed XML");
    let traces = [Trace {
        label: "single_track_kinematics",
        states: &states,
    }];
    let layout = Layout::new(&traces);
    let map = PathMap::new(layout.path, &traces);
    let colour = style(0).0;
    // The first polyline in the trace's colour is the path; its points are the states'.
    let path = doc
        .descendants()
        .find(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(colour))
        .expect("the path's polyline");
    let points: Vec<(f64, f64)> = path
        .attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    assert_eq!(points.len(), states.len());
    for (p, s) in points.iter().zip(&states) {
        let (x, y) = map.to_pixel(s.position.x, s.position.y);
        assert!(
            (p.0 - x).abs() < 0.01 && (p.1 - y).abs() < 0.01,
            "{p:?} vs ({x}, {y})"
        );
    }
    // Start: an open circle at the first state; end: a filled square at the last.
    let start = doc
        .descendants()
        .find(|n| n.has_tag_name("circle") && n.attribute("stroke") == Some(colour))
        .expect("a start marker");
    let (x, y) = map.to_pixel(states[0].position.x, states[0].position.y);
    let cx: f64 = start.attribute("cx").unwrap().parse().unwrap();
    let cy: f64 = start.attribute("cy").unwrap().parse().unwrap();
    assert!((cx - x).abs() < 0.1 && (cy - y).abs() < 0.1);
    let last = states.last().unwrap();
    let (x, y) = map.to_pixel(last.position.x, last.position.y);
    let end = doc
        .descendants()
        .find(|n| n.has_tag_name("rect") && n.attribute("fill") == Some(colour))
        .expect("an end marker");
    let ex: f64 = end.attribute("x").unwrap().parse().unwrap();
    let ey: f64 = end.attribute("y").unwrap().parse().unwrap();
    assert!((ex + 4.5 - x).abs() < 0.1 && (ey + 4.5 - y).abs() < 0.1);
    // Panels with units, the yaw rate and slip angle among them.
    for label in [
        "x [m]",
        "y [m]",
        "speed [m/s]",
        "heading [rad]",
        "yaw rate [rad/s]",
        "slip angle [rad]",
        "time t [s]",
    ] {
        assert!(
            doc.descendants()
                .any(|n| n.has_tag_name("text") && n.text() == Some(label)),
            "no `{label}`"
        );
    }
}

#[test]
fn plot_draws_several_files_over_each_other() {
    let dir = common::temp_dir("plot-many");
    // The arc by the kinematic model (JSON) and by the point mass (CSV), both from the user's
    // files.
    let kin = common::simulate(ARC);
    assert_eq!(kin.code, Some(0), "{kin:?}");
    std::fs::write(dir.join("kin.json"), &kin.stdout).unwrap();
    let pm_scenario = r#"{"model": {"type": "point_mass"},
        "initial_state": {"frame": 0, "x": 5, "y": -3, "heading": 0, "speed": 10},
        "actions": [[0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3],
                    [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3], [0, 3]]}"#;
    let pm = common::run(
        &["simulate", "-", "--format", "csv"],
        pm_scenario.as_bytes(),
    );
    assert_eq!(pm.code, Some(0), "{pm:?}");
    std::fs::write(dir.join("pm.csv"), &pm.stdout).unwrap();
    let out = common::shell("kinetics2d plot kin.json pm.csv --output both.png", &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(out.stdout, "plot written to both.png\n");
    let png = Pixmap::decode_png(&std::fs::read(dir.join("both.png")).unwrap()).unwrap();

    let kin_states = states_of(&common::json(&kin.stdout));
    let pm_states: Vec<State> = pm
        .stdout
        .lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .take(5)
                .map(|c| c.parse().unwrap())
                .collect();
            State::new(v[0] as i64, v[1], v[2], v[3], v[4])
        })
        .collect();
    assert_eq!(pm_states.len(), 19);
    let traces = [
        Trace {
            label: "kin.json",
            states: &kin_states,
        },
        Trace {
            label: "pm.csv",
            states: &pm_states,
        },
    ];
    let layout = Layout::new(&traces);
    assert_eq!(png.height(), layout.height.ceil() as u32);
    let map = PathMap::new(layout.path, &traces);
    for (i, trace) in traces.iter().enumerate() {
        let colour = rgb(style(i).0);
        // The end markers are solid squares of the trace's colour: easy to find exactly.
        let last = trace.states.last().unwrap();
        let end = map.to_pixel(last.position.x, last.position.y);
        assert!(
            colour_near(&png, end, 1, colour),
            "trace {i}: no end marker at {end:?}"
        );
        // The line passes by every state (the second trace is dashed: look a little wider).
        let hits = trace
            .states
            .iter()
            .filter(|s| colour_near(&png, map.to_pixel(s.position.x, s.position.y), 4, colour))
            .count();
        assert!(
            hits * 10 >= trace.states.len() * 8,
            "trace {i}: {hits} of {}",
            trace.states.len()
        );
    }
    // The SVG of the same names the files in the legend.
    let out = common::shell("kinetics2d plot kin.json pm.csv -o both.svg", &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    let svg = std::fs::read_to_string(dir.join("both.svg")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        svg.contains(">kin.json (single_track_kinematics)</text>"),
        "{svg}"
    );
    assert!(svg.contains(">pm.csv</text>"));
}

#[test]
fn an_unknown_extension_is_an_error_before_anything_is_written() {
    let dir = common::temp_dir("plot-ext");
    for (args, field) in [
        (vec!["simulate", "-", "--plot", "out.jpg"], "--plot out.jpg"),
        (vec!["simulate", "-", "--plot", "out"], "--plot out"),
        (vec!["demo", "--output", "demo.pdf"], "--output demo.pdf"),
        (vec!["plot", "-", "--output", "x.gif"], "--output x.gif"),
    ] {
        let script = format!("kinetics2d {}", args.join(" "));
        let out = common::shell(&format!("{script} < /dev/null"), &dir);
        assert_eq!(out.code, Some(2), "{script}: {out:?}");
        assert!(out.stdout.is_empty(), "{script}: {out:?}");
        assert_eq!(out.stderr.lines().count(), 1, "{out:?}");
        assert!(
            out.stderr.starts_with(&format!("error: {field}: ")),
            "{script}: {}",
            out.stderr
        );
        assert!(out.stderr.contains(".svg or .png"), "{}", out.stderr);
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "a file was written"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn demo_writes_a_png_into_a_png() {
    let path = common::temp_path("demo.png");
    let out = common::run(&["demo", "--output", path.to_str().unwrap()], b"");
    assert_eq!(out.code, Some(0), "{out:?}");
    let bytes = std::fs::read(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
    let png = Pixmap::decode_png(&bytes).unwrap();
    assert_eq!(png.width(), WIDTH as u32);
    // Every model's colour is in the path panel.
    let runs =
        kinetics2d_cli::demo::run_demo(Vec::new(), &common::temp_path("demo-ref.svg")).unwrap();
    std::fs::remove_file(common::temp_path("demo-ref.svg")).unwrap();
    let traces = kinetics2d_cli::demo::ModelRun::traces(&runs);
    let layout = Layout::new(&traces);
    assert_eq!(png.height(), layout.height.ceil() as u32);
    let map = PathMap::new(layout.path, &traces);
    for (i, run) in runs.iter().enumerate() {
        let last = run.states.last().unwrap();
        let end = map.to_pixel(last.position.x, last.position.y);
        assert!(
            colour_near(&png, end, 2, rgb(style(i).0)),
            "{}: no end marker at {end:?}",
            run.name
        );
    }
}

#[test]
fn plot_refuses_a_scenario_and_names_the_file() {
    let out = common::run(
        &["plot", "-", "-o", "/tmp/never-written.svg"],
        ARC.as_bytes(),
    );
    out.assert_usage_error("error: FILE -: a scenario");
    assert!(out.stderr.contains("simulate FILE --plot PATH"), "{out:?}");
    let bad = r#"{"states": [{"frame": 0, "x": "a", "y": 0, "heading": 0, "speed": 1}]}"#;
    let out = common::run(
        &["plot", "-", "-o", "/tmp/never-written.svg"],
        bad.as_bytes(),
    );
    out.assert_usage_error("error: standard input states[0].x: ");
    let csv = "frame_ms,x_m,y_m,heading_rad,speed_m_s\n0,0,0,0,1\n100,x,0,0,1\n";
    let out = common::run(
        &["plot", "-", "-o", "/tmp/never-written.svg"],
        csv.as_bytes(),
    );
    out.assert_usage_error("error: standard input row 3, column x_m: ");
    assert!(!std::path::Path::new("/tmp/never-written.svg").exists());
}

//! The figure of a run (`demo`, `simulate --plot`, `plot`): the path with start and end
//! markers, speed and heading over time, and yaw rate and slip angle over time when a trace
//! has them; written as SVG ([`Svg`], no dependency) or rendered to PNG by resvg.
//!
//! One figure for every command: [`figure`] lays out the panels for any number of traces
//! ([`Trace`]: a label and its states), the path panel with one metre as long on both axes.
//! [`ImageFormat::from_path`] chooses SVG or PNG by the file's extension (any other is an
//! error, before any work is done) and [`write_figure`] writes the file.
//!
//! Long runs are thinned for drawing ([`thin`]): each series keeps at most
//! [`MAX_POINTS`] points, the first, the last and every bucket's extremes, so a spike is never
//! lost. Values beyond ±[`MAX_ABS`] are drawn at ±[`MAX_ABS`] (the axes stay finite).

use std::fmt::Write as _;
use std::path::Path;

use kinetics2d::state::State;

use crate::CliError;

/// Width of the figure, px (the PNG has this size).
pub const WIDTH: f64 = 1200.0;

/// The most points one series is drawn with.
pub const MAX_POINTS: usize = 4000;

/// Values are drawn clamped to `[-MAX_ABS, MAX_ABS]`.
pub const MAX_ABS: f64 = 1e150;

/// The colours and dash patterns of the traces, in order (repeated after eight).
pub const PALETTE: [(&str, &str); 8] = [
    ("#1f77b4", ""),
    ("#ff7f0e", "8 4"),
    ("#2ca02c", "2 3"),
    ("#d62728", "10 3 2 3"),
    ("#9467bd", "6 2"),
    ("#8c564b", "1 3"),
    ("#e377c2", "12 3"),
    ("#7f7f7f", "4 2 1 2"),
];

/// The colour and dash pattern of trace `index`.
#[must_use]
pub fn style(index: usize) -> (&'static str, &'static str) {
    PALETTE[index % PALETTE.len()]
}

/// One line of the figure: a label for the legend and the states, in frame order.
#[derive(Debug, Clone, Copy)]
pub struct Trace<'a> {
    /// The legend's text (a model's name, a file name).
    pub label: &'a str,
    /// The states.
    pub states: &'a [State],
}

/// A rectangle on the page, px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
}

impl Rect {
    /// Whether `(x, y)` lies inside.
    #[must_use]
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.left
            && x <= self.left + self.width
            && y >= self.top
            && y <= self.top + self.height
    }
}

/// A quantity over time drawn in a panel of its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Speed, m/s.
    Speed,
    /// Heading, rad, unwrapped (no jumps at the `[0, 2π)` wrap).
    Heading,
    /// Yaw rate, rad/s (single-track models).
    YawRate,
    /// Slip angle, rad (single-track models).
    SlipAngle,
}

impl Quantity {
    /// The panel's title and its axis label.
    fn title_and_label(self) -> (&'static str, &'static str) {
        match self {
            Self::Speed => ("speed over time", "speed [m/s]"),
            Self::Heading => ("heading over time", "heading [rad]"),
            Self::YawRate => ("yaw rate over time", "yaw rate [rad/s]"),
            Self::SlipAngle => ("slip angle over time", "slip angle [rad]"),
        }
    }

    /// The series of `states` (time in s, value); states without the value are left out.
    fn series(self, states: &[State]) -> Vec<(f64, f64)> {
        let time = |s: &State| s.frame as f64 / 1000.0;
        match self {
            Self::Speed => states.iter().map(|s| (time(s), s.speed)).collect(),
            Self::Heading => states
                .iter()
                .zip(unwrapped_headings(states))
                .map(|(s, h)| (time(s), h))
                .collect(),
            Self::YawRate => states
                .iter()
                .filter_map(|s| Some((time(s), s.yaw_rate?)))
                .collect(),
            Self::SlipAngle => states
                .iter()
                .filter_map(|s| Some((time(s), s.slip_angle?)))
                .collect(),
        }
    }
}

/// Where the panels of a figure go.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The page's height, px (its width is [`WIDTH`]).
    pub height: f64,
    /// The path panel.
    pub path: Rect,
    /// The panels over time, top to bottom.
    pub panels: Vec<(Quantity, Rect)>,
    /// The top of the legend.
    pub legend_top: f64,
}

/// Legend entries per row, and their spacing, px.
const LEGEND_COLUMNS: usize = 3;
const LEGEND_SPACING: f64 = 360.0;
/// The longest label the legend writes whole (longer ones end in `…`).
const LEGEND_CHARS: usize = 42;

impl Layout {
    /// The layout for `traces`: speed and heading always, yaw rate and slip angle when some
    /// trace has them.
    #[must_use]
    pub fn new(traces: &[Trace<'_>]) -> Self {
        let any = |f: fn(&State) -> bool| traces.iter().any(|t| t.states.iter().any(f));
        let mut quantities = vec![Quantity::Speed, Quantity::Heading];
        if any(|s| s.yaw_rate.is_some()) {
            quantities.push(Quantity::YawRate);
        }
        if any(|s| s.slip_angle.is_some()) {
            quantities.push(Quantity::SlipAngle);
        }
        let (top, bottom, gap) = (60.0, 620.0, 50.0);
        let n = quantities.len() as f64;
        let height = (bottom - top - (n - 1.0) * gap) / n;
        let panels = quantities
            .into_iter()
            .enumerate()
            .map(|(i, q)| {
                let rect = Rect {
                    left: 700.0,
                    top: top + i as f64 * (height + gap),
                    width: 460.0,
                    height,
                };
                (q, rect)
            })
            .collect();
        let rows = traces.len().div_ceil(LEGEND_COLUMNS).max(1);
        let legend_top = 695.0;
        Self {
            height: legend_top + 22.0 * rows as f64 + 30.0,
            path: Rect {
                left: 80.0,
                top,
                width: 500.0,
                height: bottom - top,
            },
            panels,
            legend_top,
        }
    }
}

/// The path panel's map from metres to pixels (equal scales on both axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathMap {
    x_min: f64,
    y_min: f64,
    /// Metres per pixel, the same on both axes.
    pub scale: f64,
    rect: Rect,
}

impl PathMap {
    /// The map of the path panel `rect` for `traces`: their bounding box, centred, the
    /// narrower side widened so that a metre is as long on both axes, with a margin of 4 %.
    #[must_use]
    pub fn new(rect: Rect, traces: &[Trace<'_>]) -> Self {
        let points = traces.iter().flat_map(|t| t.states.iter()).map(|s| {
            (
                s.position.x.clamp(-MAX_ABS, MAX_ABS),
                s.position.y.clamp(-MAX_ABS, MAX_ABS),
            )
        });
        let (x_min, x_max, y_min, y_max) = extent(points).unwrap_or((0.0, 1.0, 0.0, 1.0));
        let (xc, yc) = (0.5 * (x_min + x_max), 0.5 * (y_min + y_max));
        let scale = ((x_max - x_min) / rect.width)
            .max((y_max - y_min) / rect.height)
            .max(1e-9)
            * 1.08;
        Self {
            x_min: xc - 0.5 * scale * rect.width,
            y_min: yc - 0.5 * scale * rect.height,
            scale,
            rect,
        }
    }

    /// The pixel of the point `(x, y)` m (y up on the page).
    #[must_use]
    pub fn to_pixel(&self, x: f64, y: f64) -> (f64, f64) {
        let x = x.clamp(-MAX_ABS, MAX_ABS);
        let y = y.clamp(-MAX_ABS, MAX_ABS);
        (
            self.rect.left + (x - self.x_min) / self.scale,
            self.rect.top + self.rect.height - (y - self.y_min) / self.scale,
        )
    }

    fn x_range(&self) -> (f64, f64) {
        (self.x_min, self.x_min + self.scale * self.rect.width)
    }

    fn y_range(&self) -> (f64, f64) {
        (self.y_min, self.y_min + self.scale * self.rect.height)
    }
}

/// `(x_min, x_max, y_min, y_max)` of the points, or `None` for none.
fn extent(points: impl Iterator<Item = (f64, f64)>) -> Option<(f64, f64, f64, f64)> {
    points.fold(None, |acc, (x, y)| {
        Some(match acc {
            None => (x, x, y, y),
            Some((a, b, c, d)) => (a.min(x), b.max(x), c.min(y), d.max(y)),
        })
    })
}

/// Heading without the jumps of the `[0, 2π)` wrap.
#[must_use]
pub fn unwrapped_headings(states: &[State]) -> Vec<f64> {
    use core::f64::consts::{PI, TAU};
    let mut out: Vec<f64> = Vec::with_capacity(states.len());
    for s in states {
        let h = match out.last() {
            None => s.heading,
            Some(&prev) => prev + (s.heading - prev + PI).rem_euclid(TAU) - PI,
        };
        out.push(h);
    }
    out
}

/// At most about `max` points of `points` for drawing: all of them when there are few;
/// otherwise per bucket of consecutive points the first, the last and those with the
/// smallest and largest x and y, in their order.
#[must_use]
pub fn thin(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points.to_vec();
    }
    let buckets = (max / 6).max(1);
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(buckets * 6);
    for chunk in points.chunks(size) {
        let by = |key: fn(&(f64, f64)) -> f64, largest: bool| {
            let mut best = 0;
            for (i, p) in chunk.iter().enumerate() {
                let (k, b) = (key(p), key(&chunk[best]));
                if (largest && k > b) || (!largest && k < b) {
                    best = i;
                }
            }
            best
        };
        let mut keep = [
            0,
            chunk.len() - 1,
            by(|p| p.0, false),
            by(|p| p.0, true),
            by(|p| p.1, false),
            by(|p| p.1, true),
        ];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for i in keep {
            if i != last {
                out.push(chunk[i]);
                last = i;
            }
        }
    }
    out
}

/// The figure of `traces` as an SVG document titled `title`.
#[must_use]
pub fn figure(title: &str, traces: &[Trace<'_>]) -> String {
    let layout = Layout::new(traces);
    let mut svg = Svg::new(WIDTH, layout.height);
    svg.text(WIDTH / 2.0, 30.0, title, "middle", 18.0, 0.0);
    // The path, with its markers.
    let map = PathMap::new(layout.path, traces);
    let paths: Vec<Vec<(f64, f64)>> = traces
        .iter()
        .map(|t| {
            t.states
                .iter()
                .map(|s| (s.position.x, s.position.y))
                .collect()
        })
        .collect();
    let path_panel = Panel {
        rect: layout.path,
        title: "path",
        x_label: Some("x [m]"),
        y_label: "y [m]",
        range: Some((map.x_range(), map.y_range())),
    };
    svg.panel(&path_panel, &paths, |body| {
        for (i, t) in traces.iter().enumerate() {
            let (colour, _) = style(i);
            if let (Some(first), Some(last)) = (t.states.first(), t.states.last()) {
                let (x, y) = map.to_pixel(first.position.x, first.position.y);
                start_marker(body, x, y, colour);
                let (x, y) = map.to_pixel(last.position.x, last.position.y);
                end_marker(body, x, y, colour);
            }
        }
    });
    // The quantities over time.
    let last = layout.panels.len().saturating_sub(1);
    for (k, &(quantity, rect)) in layout.panels.iter().enumerate() {
        let series: Vec<Vec<(f64, f64)>> =
            traces.iter().map(|t| quantity.series(t.states)).collect();
        let (title, y_label) = quantity.title_and_label();
        let panel = Panel {
            rect,
            title,
            x_label: (k == last).then_some("time t [s]"),
            y_label,
            range: None,
        };
        svg.panel(&panel, &series, |_| {});
    }
    svg.legend(layout.path.left, layout.legend_top, traces);
    svg.finish()
}

/// A circle open in the middle: where a trace starts.
fn start_marker(body: &mut String, x: f64, y: f64, colour: &str) {
    let _ = write!(
        body,
        r#"<circle cx="{x:.1}" cy="{y:.1}" r="5" fill="white" stroke="{colour}" stroke-width="2"/>"#
    );
}

/// A filled square: where a trace ends.
fn end_marker(body: &mut String, x: f64, y: f64, colour: &str) {
    let _ = write!(
        body,
        r#"<rect x="{:.1}" y="{:.1}" width="9" height="9" fill="{colour}"/>"#,
        x - 4.5,
        y - 4.5
    );
}

/// A panel's place on the page and labels.
struct Panel<'a> {
    rect: Rect,
    title: &'a str,
    /// The x axis label (`None`: tick labels only, a panel above another with the same axis).
    x_label: Option<&'a str>,
    y_label: &'a str,
    /// The data ranges, when fixed by the caller (the path's equal scales); otherwise round
    /// ticks around the data.
    range: Option<((f64, f64), (f64, f64))>,
}

/// Round tick positions covering `[min, max]` with about `count` intervals (steps of 1, 2 or
/// 5 times a power of ten); returns the ticks, widened to include both ends, and never fewer
/// than two.
#[must_use]
pub fn nice_ticks(min: f64, max: f64, count: f64) -> Vec<f64> {
    let (min, max) = if max - min < 1e-9 * (1.0 + min.abs().max(max.abs())) {
        let pad = 1.0_f64.max(min.abs() * 1e-6);
        (min - pad, max + pad)
    } else {
        (min, max)
    };
    let raw = (max - min) / count;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (min / step).floor();
    let last = (max / step).ceil();
    if !(step.is_finite() && step > 0.0 && first.is_finite() && last - first <= 100.0) {
        return vec![min, max];
    }
    let mut ticks = Vec::new();
    let mut k = first;
    while k <= last + 1e-9 {
        ticks.push(k * step);
        k += 1.0;
    }
    if ticks.len() < 2 {
        return vec![min, max];
    }
    ticks
}

/// A tick's text with enough decimals to tell ticks `step` apart.
#[must_use]
pub fn tick_label(value: f64, step: f64) -> String {
    if value != 0.0 && (value.abs() >= 1e6 || step.abs() < 1e-6) {
        return format!("{value:.2e}");
    }
    let decimals = if step >= 1.0 {
        0
    } else {
        // Steps below 1: 1 to 6 decimals.
        let mut decimals = 1;
        while decimals < 6 && step * 10f64.powi(i32::try_from(decimals).unwrap_or(6)) < 0.999 {
            decimals += 1;
        }
        decimals
    };
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_owned()
    } else {
        text
    }
}

/// A small SVG writer: text, lines, polylines, panels with axes, a legend.
pub struct Svg {
    body: String,
    width: f64,
    height: f64,
}

impl Svg {
    /// An empty white page of `width` × `height` px.
    #[must_use]
    pub fn new(width: f64, height: f64) -> Self {
        let mut body = String::new();
        let _ = write!(
            body,
            r#"<rect x="0" y="0" width="{width}" height="{height}" fill="white"/>"#
        );
        Self {
            body,
            width,
            height,
        }
    }

    /// Text at `(x, y)` with an anchor (`start`, `middle`, `end`), a size and a rotation.
    pub fn text(&mut self, x: f64, y: f64, text: &str, anchor: &str, size: f64, rotate: f64) {
        let escaped = text
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        let transform = if rotate == 0.0 {
            String::new()
        } else {
            format!(r#" transform="rotate({rotate:.1} {x:.1} {y:.1})""#)
        };
        let _ = write!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}"{transform}>{escaped}</text>"#
        );
    }

    fn line(&mut self, (x1, y1): (f64, f64), (x2, y2): (f64, f64), stroke: &str, width: f64) {
        let _ = write!(
            self.body,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{stroke}" stroke-width="{width}"/>"#
        );
    }

    /// A line through `points` in `colour`, dashed by `dash` (solid when empty).
    fn polyline(&mut self, points: &[(f64, f64)], colour: &str, dash: &str) {
        let mut coords = String::with_capacity(points.len() * 16);
        for (x, y) in points {
            let _ = write!(coords, "{x:.2},{y:.2} ");
        }
        let dash = if dash.is_empty() {
            String::new()
        } else {
            format!(r#" stroke-dasharray="{dash}""#)
        };
        let _ = write!(
            self.body,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"{dash} stroke-linejoin="round"/>"#,
            coords.trim_end()
        );
    }

    /// The grid line, tick mark and label of each of `ticks` whose pixel `to_px(t)` lies in
    /// `span` (with half a pixel of slack): `at(pixel)` gives the grid line's two ends, the
    /// tick mark's two ends and the label's point (the label anchored there by `anchor`).
    fn axis_ticks(
        &mut self,
        ticks: &[f64],
        to_px: impl Fn(f64) -> f64,
        span: (f64, f64),
        anchor: &str,
        at: impl Fn(f64) -> [(f64, f64); 5],
    ) {
        let step = ticks.get(1).map_or(1.0, |t| t - ticks[0]);
        for &t in ticks {
            let p = to_px(t);
            if !(span.0 - 0.5..=span.1 + 0.5).contains(&p) {
                continue;
            }
            let [grid_from, grid_to, mark_from, mark_to, label] = at(p);
            self.line(grid_from, grid_to, "#e4e4e4", 1.0);
            self.line(mark_from, mark_to, "#333", 1.0);
            self.text(label.0, label.1, &tick_label(t, step), anchor, 12.0, 0.0);
        }
    }

    /// A panel: grid, tick labels, the series (trace `i` in [`style`]`(i)`, clipped to the
    /// panel), then `extra` (markers) inside the clip, the frame, title and axis labels.
    fn panel(
        &mut self,
        panel: &Panel<'_>,
        series: &[Vec<(f64, f64)>],
        extra: impl FnOnce(&mut String),
    ) {
        let rect = panel.rect;
        let clamp = |(x, y): (f64, f64)| (x.clamp(-MAX_ABS, MAX_ABS), y.clamp(-MAX_ABS, MAX_ABS));
        let (x_min, x_max, y_min, y_max) =
            extent(series.iter().flatten().copied().map(clamp)).unwrap_or((0.0, 1.0, 0.0, 1.0));
        let y_count = (rect.height / 45.0).clamp(2.0, 8.0).floor();
        let ((x_lo, x_hi), (y_lo, y_hi), x_ticks, y_ticks) = if let Some((xr, yr)) = panel.range {
            (
                xr,
                yr,
                nice_ticks(xr.0, xr.1, 6.0),
                nice_ticks(yr.0, yr.1, y_count + 2.0),
            )
        } else {
            let xt = nice_ticks(x_min, x_max, 6.0);
            let yt = nice_ticks(y_min, y_max, y_count);
            ((xt[0], xt[xt.len() - 1]), (yt[0], yt[yt.len() - 1]), xt, yt)
        };
        let px = |x: f64| rect.left + (x - x_lo) / (x_hi - x_lo) * rect.width;
        let py = |y: f64| rect.top + rect.height - (y - y_lo) / (y_hi - y_lo) * rect.height;
        let (left, top, right, bottom) = (
            rect.left,
            rect.top,
            rect.left + rect.width,
            rect.top + rect.height,
        );
        // Grid and tick labels.
        self.axis_ticks(&x_ticks, px, (left, right), "middle", |x| {
            [
                (x, top),
                (x, bottom),
                (x, bottom),
                (x, bottom + 5.0),
                (x, bottom + 19.0),
            ]
        });
        self.axis_ticks(&y_ticks, py, (top, bottom), "end", |y| {
            [
                (left, y),
                (right, y),
                (left - 5.0, y),
                (left, y),
                (left - 8.0, y + 4.0),
            ]
        });
        // Data, clipped to the panel.
        let _ = write!(
            self.body,
            r#"<svg x="{left:.1}" y="{top:.1}" width="{w:.1}" height="{h:.1}" viewBox="{left:.1} {top:.1} {w:.1} {h:.1}" overflow="hidden">"#,
            w = rect.width,
            h = rect.height
        );
        for (i, points) in series.iter().enumerate() {
            let (colour, dash) = style(i);
            let pixels: Vec<(f64, f64)> = thin(points, MAX_POINTS)
                .into_iter()
                .map(clamp)
                .map(|(x, y)| (px(x), py(y)))
                .collect();
            self.polyline(&pixels, colour, dash);
        }
        extra(&mut self.body);
        self.body.push_str("</svg>");
        // Frame, title, axis labels.
        let _ = write!(
            self.body,
            r##"<rect x="{left:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#333"/>"##,
            rect.width, rect.height
        );
        let x_mid = 0.5 * (left + right);
        self.text(x_mid, top - 10.0, panel.title, "middle", 14.0, 0.0);
        if let Some(label) = panel.x_label {
            self.text(x_mid, bottom + 40.0, label, "middle", 13.0, 0.0);
        }
        let y_mid = 0.5 * (top + bottom);
        self.text(left - 56.0, y_mid, panel.y_label, "middle", 13.0, -90.0);
    }

    /// The legend: each trace's line and label, three to a row, then the markers' meaning.
    fn legend(&mut self, left: f64, top: f64, traces: &[Trace<'_>]) {
        for (i, trace) in traces.iter().enumerate() {
            let (colour, dash) = style(i);
            let x = left + LEGEND_SPACING * (i % LEGEND_COLUMNS) as f64;
            let y = top + 22.0 * (i / LEGEND_COLUMNS) as f64;
            self.polyline(&[(x, y), (x + 36.0, y)], colour, dash);
            let label: String = if trace.label.chars().count() > LEGEND_CHARS {
                let head: String = trace.label.chars().take(LEGEND_CHARS - 1).collect();
                format!("{head}…")
            } else {
                trace.label.to_owned()
            };
            self.text(x + 44.0, y + 4.0, &label, "start", 13.0, 0.0);
        }
        let y = top + 22.0 * traces.len().div_ceil(LEGEND_COLUMNS).max(1) as f64;
        start_marker(&mut self.body, left + 5.0, y, "#555");
        self.text(left + 16.0, y + 4.0, "start", "start", 12.0, 0.0);
        end_marker(&mut self.body, left + 65.0, y, "#555");
        self.text(left + 76.0, y + 4.0, "end", "start", 12.0, 0.0);
    }

    /// The complete SVG document.
    #[must_use]
    pub fn finish(self) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Arial, sans-serif">
{body}
</svg>
"#,
            w = self.width,
            h = self.height,
            body = self.body
        )
    }
}

/// The file format of a plot, by its extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// `.svg`: the document as written.
    Svg,
    /// `.png`: the SVG rendered by resvg at one pixel per SVG unit.
    Png,
}

impl ImageFormat {
    /// The format of `path` by its extension (`.svg` or `.png`, any case); `flag` names the
    /// option in the error (`--plot`, `--output`).
    ///
    /// # Errors
    /// A [`CliError`] at `{flag} {path}` for another or no extension.
    pub fn from_path(path: &Path, flag: &str) -> Result<Self, CliError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("svg") => Ok(Self::Svg),
            Some("png") => Ok(Self::Png),
            Some(other) => Err(CliError::new(
                format!("{flag} {}", path.display()),
                format!("unknown plot format `.{other}`; the file name must end in .svg or .png"),
            )),
            None => Err(CliError::new(
                format!("{flag} {}", path.display()),
                "no extension; the file name must end in .svg or .png",
            )),
        }
    }
}

/// The SVG document rendered to PNG bytes by resvg (text with the system's fonts), and a
/// warning when the system has none (the PNG then has no text).
///
/// # Errors
/// A [`CliError`] at `field` if resvg refuses the document (it does not refuse ours).
pub fn render_png(svg: &str, field: &str) -> Result<(Vec<u8>, Option<String>), CliError> {
    use resvg::{tiny_skia, usvg};
    let mut options = usvg::Options::default();
    options.fontdb_mut().load_system_fonts();
    let warning = (options.fontdb.is_empty())
        .then(|| "warning: no system fonts found: the PNG's text is left out".to_owned());
    let tree = usvg::Tree::from_str(svg, &options)
        .map_err(|e| CliError::new(field, format!("cannot render the plot: {e}")))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| CliError::new(field, "cannot render the plot: empty page"))?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let png = pixmap
        .encode_png()
        .map_err(|e| CliError::new(field, format!("cannot encode the PNG: {e}")))?;
    Ok((png, warning))
}

/// Writes the figure of `traces` to `path` in `format`; `flag` names the option in errors.
/// Returns a warning to print, if any (no fonts for a PNG's text).
///
/// # Errors
/// A [`CliError`] at `{flag} {path}` when the file cannot be written.
pub fn write_figure(
    path: &Path,
    format: ImageFormat,
    flag: &str,
    title: &str,
    traces: &[Trace<'_>],
) -> Result<Option<String>, CliError> {
    let field = format!("{flag} {}", path.display());
    let svg = figure(title, traces);
    let (bytes, warning) = match format {
        ImageFormat::Svg => (svg.into_bytes(), None),
        ImageFormat::Png => render_png(&svg, &field)?,
    };
    std::fs::write(path, bytes).map_err(|e| CliError::new(field, format!("cannot write: {e}")))?;
    Ok(warning)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let t = nice_ticks(0.3, 9.7, 5.0);
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&10.0));
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(-0.0, 0.5), "0");
        assert_eq!(nice_ticks(2.0, 2.0, 4.0).len(), 5);
        // Absurd ranges still give two finite ticks.
        let t = nice_ticks(-1e150, 1e150, 6.0);
        assert!(t.len() >= 2 && t.iter().all(|v| v.is_finite()), "{t:?}");
        let t = nice_ticks(1e300, 1e300, 4.0);
        assert!(t.len() >= 2 && t[0] < t[t.len() - 1], "{t:?}");
    }

    #[test]
    fn thinning_keeps_the_ends_and_the_extremes() {
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (f64::from(i), if i == 54_321 { 1e3 } else { 0.0 }))
            .collect();
        let thin = thin(&points, 600);
        assert!(thin.len() <= 600, "{}", thin.len());
        assert_eq!(thin.first(), points.first());
        assert_eq!(thin.last(), points.last());
        assert!(thin.contains(&(54_321.0, 1e3)));
        assert!(thin.windows(2).all(|w| w[0].0 < w[1].0));
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a/b.SVG"), "--plot"),
            Ok(ImageFormat::Svg)
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("b.png"), "--plot"),
            Ok(ImageFormat::Png)
        );
        let e = ImageFormat::from_path(Path::new("b.jpg"), "--plot").unwrap_err();
        assert_eq!(e.field, "--plot b.jpg");
        assert!(e.message.contains(".svg or .png"), "{e}");
        assert!(ImageFormat::from_path(Path::new("plot"), "--output").is_err());
    }

    #[test]
    fn equal_scales_on_the_path() {
        let states = [
            State::new(0, 0.0, 0.0, 0.0, 1.0),
            State::new(100, 100.0, 10.0, 0.0, 1.0),
        ];
        let traces = [Trace {
            label: "a",
            states: &states,
        }];
        let layout = Layout::new(&traces);
        let map = PathMap::new(layout.path, &traces);
        let (x0, y0) = map.to_pixel(0.0, 0.0);
        let (x1, y1) = map.to_pixel(10.0, 10.0);
        assert!(((x1 - x0) - (y0 - y1)).abs() < 1e-9);
        assert!(layout.path.contains(x0, y0) && layout.path.contains(x1, y1));
        // No yaw rate: two panels over time.
        assert_eq!(layout.panels.len(), 2);
    }
}

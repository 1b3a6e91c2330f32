//! The recorded tracks `verify` and `stats` read: a verify document's `tracks` (or its one
//! `states` list), JSON Lines (one track a line) and CSV with a column mapping, streamed one
//! track at a time.
//!
//! - [`JsonlReader`]: `{"id", "states": [...]}` per line (other keys ignored; blank lines
//!   skipped); errors name the line (`tracks.jsonl line 7, states[3].speed`).
//! - [`CsvReader`]: one row per state, columns by name through a [`ColumnMap`]
//!   (`--columns id=track_id,time=timestamp_ms,x=x,y=y,heading=psi_rad`), time in ms or s
//!   ([`TimeUnit`]); consecutive rows with the same id form a track (a file without an id column
//!   is one track), and an id that comes back after other tracks is an error (rows must be
//!   grouped by track). Other columns are ignored. Errors name the row and column.
//! - Every state is checked as it is read (finite numbers, `vx` with `vy`, frames increasing
//!   within a track by at most `u32::MAX` ms), so a bad row is found where it is, whatever
//!   comes after it.
//!
//! Headings and speeds: recorded; or, where a state has none and carries `vx`, `vy`, the
//! velocity's direction (held below [`HOLD_SPEED`]) and norm ([`RawTrack::from_velocity`]
//! marks those states, whose heading noise the caller propagates); or, with `--derive`, made
//! from the positions for every state (`kinetics2d_verify::derive`). A track is held in memory
//! whole; a file of any number of tracks streams in the memory of its largest track (and, for
//! CSV, the set of ids seen).

use std::collections::HashSet;
use std::io::BufRead;

use kinetics2d::state::State;

use crate::scenario::{self, RecordedState, TrackId, TrackLine};
use crate::table::{Column, Others, Table};
use crate::{CliError, InputFormat};

/// Below this speed, m/s, a heading made from a velocity is held at the previous one (at a
/// track's start: the first one above it); the `--derive` default too.
pub const HOLD_SPEED: f64 = 0.2;

/// One track as read: its id, where it starts (for errors), its states (validated, frames
/// increasing) and which of them got their heading from their velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct RawTrack {
    /// The track's id.
    pub id: TrackId,
    /// Where it starts: `tracks[2]`, `tracks.jsonl line 7`, `data.csv row 10`.
    pub origin: String,
    /// The states, frames increasing.
    pub states: Vec<State>,
    /// Per state, whether its heading (and speed, when missing) was made from `vx`, `vy`.
    pub from_velocity: Vec<bool>,
}

/// A source of tracks, one at a time.
pub trait TrackSource {
    /// The next track, or `None` at the end.
    ///
    /// # Errors
    /// A [`CliError`] naming the line, row, column or field of the first bad input.
    fn next_track(&mut self) -> Result<Option<RawTrack>, CliError>;

    /// The source's name, for errors about it as a whole.
    fn name(&self) -> String;
}

/// Whether headings and speeds are made from the positions (`--derive`): then a state needs
/// only its frame and position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Derive(pub bool);

/// A recorded state as a model state. `field` names a field of it for errors.
///
/// # Errors
/// A [`CliError`] at the field: a missing heading or speed (without `vx`, `vy` or `--derive`),
/// `vx` without `vy`, a non-finite number.
pub fn to_state(
    r: &RecordedState,
    derive: Derive,
    field: &dyn Fn(&str) -> String,
) -> Result<(State, bool), CliError> {
    let velocity = r.velocity(field)?;
    let missing = |name: &str| {
        CliError::new(
            field(name),
            "missing: give heading and speed, or vx and vy, or --derive to make them from the \
             positions",
        )
    };
    let mut from_velocity = false;
    let heading = match (r.heading, velocity, derive.0) {
        (_, _, true) => 0.0,
        (Some(h), _, _) => h,
        (None, Some(v), _) => {
            from_velocity = true;
            v.y.atan2(v.x)
        }
        (None, None, false) => return Err(missing("heading")),
    };
    let speed = match (r.speed, velocity, derive.0) {
        (_, _, true) => 0.0,
        (Some(s), _, _) => s,
        (None, Some(v), _) => v.length(),
        (None, None, false) => return Err(missing("speed")),
    };
    let mut state = State::new(r.frame.0, r.x, r.y, heading, speed);
    if let Some(v) = velocity {
        state.velocity = v;
    }
    let state = r.complete(state);
    state.validate().map_err(|e| {
        let name = match e {
            kinetics2d::state::Error::NonFinite { field, .. } => field,
            _ => "x",
        };
        CliError::new(field(name), e.to_string())
    })?;
    Ok((state, from_velocity))
}

/// Appends `state` to a track, or the error at `frame_field` when its frame does not increase
/// over the previous one, or lies more than `u32::MAX` ms after it.
///
/// # Errors
/// A [`CliError`] at `frame_field`.
pub fn push_state(
    states: &mut Vec<State>,
    state: State,
    frame_field: &dyn Fn() -> String,
) -> Result<(), CliError> {
    if let Some(last) = states.last() {
        if state.frame <= last.frame {
            return Err(CliError::new(
                frame_field(),
                format!(
                    "frame {} does not increase over the previous state's frame {} (frames \
                     must increase within a track)",
                    state.frame, last.frame
                ),
            ));
        }
        let gap = state.frame.saturating_sub(last.frame);
        if gap > i64::from(u32::MAX) {
            return Err(CliError::new(
                frame_field(),
                format!(
                    "frame {} is {gap} ms after the previous state's; the longest interval is \
                     {} ms",
                    state.frame,
                    u32::MAX
                ),
            ));
        }
    }
    states.push(state);
    Ok(())
}

/// Holds headings made from velocities below [`HOLD_SPEED`] at the previous heading (at the
/// start: the first made above it, else a recorded one, else 0).
pub fn hold_velocity_headings(states: &mut [State], from_velocity: &[bool]) {
    let fast = |s: &State| s.velocity.length() >= HOLD_SPEED;
    let first = states
        .iter()
        .zip(from_velocity)
        .find(|(s, made)| !**made || fast(s))
        .map_or(0.0, |(s, _)| s.heading);
    let mut heading = first;
    for (s, &made) in states.iter_mut().zip(from_velocity) {
        if made && !fast(s) {
            s.heading = heading;
        }
        heading = s.heading;
    }
}

/// A verify document's tracks (or its one trajectory), already parsed.
#[derive(Debug)]
pub struct DocumentTracks {
    tracks: std::vec::IntoIter<(TrackId, String, Vec<RecordedState>)>,
    derive: Derive,
}

impl DocumentTracks {
    /// The tracks of a document: `(id, path, states)` where `path` is the JSON path of the
    /// track's `states` (`tracks[2].states`).
    #[must_use]
    pub fn new(tracks: Vec<(TrackId, String, Vec<RecordedState>)>, derive: Derive) -> Self {
        Self {
            tracks: tracks.into_iter(),
            derive,
        }
    }
}

impl TrackSource for DocumentTracks {
    fn name(&self) -> String {
        "tracks".to_owned()
    }

    fn next_track(&mut self) -> Result<Option<RawTrack>, CliError> {
        let Some((id, path, recorded)) = self.tracks.next() else {
            return Ok(None);
        };
        let origin = path
            .strip_suffix(".states")
            .map_or_else(|| path.clone(), str::to_owned);
        track_of(id, origin, &recorded, self.derive, &|i, f| {
            format!("{path}[{i}].{f}")
        })
        .map(Some)
    }
}

/// A track of recorded states; `field(i, name)` names field `name` of state `i`.
fn track_of(
    id: TrackId,
    origin: String,
    recorded: &[RecordedState],
    derive: Derive,
    field: &dyn Fn(usize, &str) -> String,
) -> Result<RawTrack, CliError> {
    let mut states = Vec::with_capacity(recorded.len());
    let mut from_velocity = Vec::with_capacity(recorded.len());
    for (i, r) in recorded.iter().enumerate() {
        let (state, made) = to_state(r, derive, &|f| field(i, f))?;
        push_state(&mut states, state, &|| field(i, "frame"))?;
        from_velocity.push(made);
    }
    if states.is_empty() {
        return Err(CliError::new(
            field(0, "").trim_end_matches("[0].").to_owned(),
            "must hold at least one state",
        ));
    }
    Ok(RawTrack {
        id,
        origin,
        states,
        from_velocity,
    })
}

/// JSON Lines: one track `{"id", "states": [...]}` a line.
#[derive(Debug)]
pub struct JsonlReader<R> {
    reader: R,
    source: String,
    line: u64,
    buffer: String,
    derive: Derive,
}

impl<R: BufRead> JsonlReader<R> {
    /// Reads `reader`, named `source` in errors.
    pub fn new(reader: R, source: &str, derive: Derive) -> Self {
        Self {
            reader,
            source: source.to_owned(),
            line: 0,
            buffer: String::new(),
            derive,
        }
    }
}

impl<R: BufRead> TrackSource for JsonlReader<R> {
    fn name(&self) -> String {
        self.source.clone()
    }

    fn next_track(&mut self) -> Result<Option<RawTrack>, CliError> {
        loop {
            self.buffer.clear();
            self.line += 1;
            let at = format!("{} line {}", self.source, self.line);
            let read = self.reader.read_line(&mut self.buffer).map_err(|e| {
                let what = if e.kind() == std::io::ErrorKind::InvalidData {
                    "is not valid UTF-8".to_owned()
                } else {
                    format!("cannot read: {e}")
                };
                CliError::new(&at, what)
            })?;
            if read == 0 {
                return Ok(None);
            }
            let text = self.buffer.trim();
            if text.is_empty() {
                continue;
            }
            let line: TrackLine = scenario::parse_object(text).map_err(|e| {
                let field = if e.field == "input" {
                    at.clone()
                } else {
                    format!("{at}, {}", e.field)
                };
                let message = if e.field == "input" {
                    format!("{} (one track per line: {{\"id\", \"states\"}})", e.message)
                } else {
                    e.message
                };
                CliError::new(field, message)
            })?;
            let id = line.id.unwrap_or(TrackId::Number(
                i64::try_from(self.line).unwrap_or(i64::MAX),
            ));
            let track = track_of(id, at.clone(), &line.states, self.derive, &|i, f| {
                if f.is_empty() {
                    format!("{at}, states")
                } else {
                    format!("{at}, states[{i}].{f}")
                }
            })?;
            return Ok(Some(track));
        }
    }
}

/// The input of `verify` and `stats`: its name (`input` when empty), its format (resolved by
/// the name's extension) and its CSV columns.
///
/// # Errors
/// A [`CliError`] at `--columns` when they are given for input that is not CSV, or are
/// malformed ([`ColumnMap::parse`]).
pub fn input<'a>(
    name: &'a str,
    format: InputFormat,
    columns: Option<&str>,
) -> Result<(&'a str, InputFormat, ColumnMap), CliError> {
    let name = if name.is_empty() { "input" } else { name };
    let format = format.resolve(name);
    if format != InputFormat::Csv && columns.is_some() {
        return Err(CliError::new("--columns", "applies to CSV input only"));
    }
    Ok((name, format, ColumnMap::parse(columns.unwrap_or(""))?))
}

/// The tracks of a JSON Lines (`csv` false) or CSV stream `input`, named `name` in errors.
///
/// # Errors
/// A [`CliError`] for a CSV header that lacks a column ([`CsvReader::new`]).
pub fn stream<'a, R: std::io::Read + 'a>(
    input: R,
    name: &str,
    csv: bool,
    columns: &ColumnMap,
    unit: TimeUnit,
    derive: Derive,
) -> Result<Box<dyn TrackSource + 'a>, CliError> {
    Ok(if csv {
        Box::new(CsvReader::new(input, name, columns, unit, derive)?)
    } else {
        Box::new(JsonlReader::new(
            std::io::BufReader::new(input),
            name,
            derive,
        ))
    })
}

/// The time column's unit (`--time-unit`; each `help` is its `--help` text).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum TimeUnit {
    /// Whole milliseconds (default).
    #[default]
    #[value(name = "ms", help = "Whole milliseconds")]
    Millis,
    /// Seconds, rounded to the nearest millisecond.
    #[value(name = "s", help = "Seconds (rounded to the nearest millisecond)")]
    Seconds,
}

/// The quantities a CSV column may hold, as `--columns` names them.
pub const COLUMN_KEYS: [&str; 13] = [
    "id",
    "time",
    "x",
    "y",
    "heading",
    "speed",
    "vx",
    "vy",
    "accel",
    "yaw_rate",
    "slip_angle",
    "omega_front",
    "omega_rear",
];

/// Which header holds each quantity ([`COLUMN_KEYS`]), and whether it was named explicitly
/// (then the file must have it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColumnMap {
    headers: [String; 13],
    explicit: [bool; 13],
}

impl Default for ColumnMap {
    fn default() -> Self {
        Self {
            headers: COLUMN_KEYS.map(|k| if k == "time" { "frame" } else { k }.to_owned()),
            explicit: [false; 13],
        }
    }
}

impl ColumnMap {
    /// Parses `key=header,key=header,...` over the defaults (each quantity in the column of its
    /// own name, the time in `frame`).
    ///
    /// # Errors
    /// A [`CliError`] at `--columns` for an unknown key, a key given twice, or an entry without
    /// `=`.
    pub fn parse(text: &str) -> Result<Self, CliError> {
        let mut map = Self::default();
        for entry in text.split(',').map(str::trim).filter(|e| !e.is_empty()) {
            let Some((key, header)) = entry.split_once('=') else {
                return Err(CliError::new(
                    "--columns",
                    format!("`{entry}` is not key=header (e.g. id=track_id,time=timestamp_ms)"),
                ));
            };
            let (key, header) = (key.trim(), header.trim());
            let key = if key == "frame" { "time" } else { key };
            let Some(k) = COLUMN_KEYS.iter().position(|c| *c == key) else {
                return Err(CliError::new(
                    "--columns",
                    format!("unknown key `{key}`; expected {}", COLUMN_KEYS.join(", ")),
                ));
            };
            if map.explicit[k] {
                return Err(CliError::new(
                    "--columns",
                    format!("`{key}` is given twice"),
                ));
            }
            if header.is_empty() {
                return Err(CliError::new(
                    "--columns",
                    format!("`{key}=` names no column"),
                ));
            }
            header.clone_into(&mut map.headers[k]);
            map.explicit[k] = true;
        }
        Ok(map)
    }

    fn index(key: &str) -> usize {
        COLUMN_KEYS.iter().position(|c| *c == key).unwrap_or(0)
    }

    /// The header of `key`.
    #[must_use]
    pub fn header(&self, key: &str) -> &str {
        &self.headers[Self::index(key)]
    }
}

/// A CSV row read: `(id, row number, state, heading from velocity)`.
type CsvRow = (Option<String>, u64, State, bool);

/// CSV, one row per state, consecutive rows of one id a track.
#[derive(Debug)]
pub struct CsvReader<R: std::io::Read> {
    table: Table<R>,
    source: String,
    unit: TimeUnit,
    derive: Derive,
    /// The row that started the next track: its id, origin, state and whether its heading came
    /// from its velocity.
    pending: Option<CsvRow>,
    seen: HashSet<String>,
    done: bool,
}

impl<R: std::io::Read> CsvReader<R> {
    /// Reads the header of `reader` (named `source` in errors) and maps the columns.
    ///
    /// # Errors
    /// A [`CliError`] at `{source} row 1` for a missing time or position column, a column named
    /// in `--columns` that is not there, or (without `--derive`) neither a heading and a speed
    /// nor `vx` and `vy`.
    pub fn new(
        reader: R,
        source: &str,
        map: &ColumnMap,
        unit: TimeUnit,
        derive: Derive,
    ) -> Result<Self, CliError> {
        let columns: Vec<Column> = COLUMN_KEYS
            .iter()
            .enumerate()
            .map(|(k, key)| {
                let header = map.headers[k].as_str();
                let motion = matches!(*key, "heading" | "speed" | "vx" | "vy");
                if matches!(*key, "time" | "x" | "y") || (map.explicit[k] && !(derive.0 && motion))
                {
                    Column::required(header)
                } else {
                    Column::optional(header)
                }
            })
            .collect();
        let table = Table::new(reader, source, columns, Others::Ignore)?;
        let has = |key: &str| table.has(ColumnMap::index(key));
        if !derive.0 {
            let velocity = has("vx") && has("vy");
            for key in ["heading", "speed"] {
                if !has(key) && !velocity {
                    return Err(CliError::new(
                        format!("{source} row 1"),
                        format!(
                            "no {key} column (`{}`) and no vx and vy: name one with --columns \
                             {key}=NAME (or vx=NAME,vy=NAME), or give --derive to make headings \
                             and speeds from the positions",
                            map.header(key)
                        ),
                    ));
                }
            }
        }
        Ok(Self {
            table,
            source: source.to_owned(),
            unit,
            derive,
            pending: None,
            seen: HashSet::new(),
            done: false,
        })
    }

    /// The next row as `(id, row number, state, heading from velocity)`.
    fn next_state(&mut self) -> Result<Option<CsvRow>, CliError> {
        let unit = self.unit;
        let derive = self.derive;
        let has_id = self.table.has(ColumnMap::index("id"));
        let Some(row) = self.table.next_row()? else {
            return Ok(None);
        };
        let i = ColumnMap::index;
        let frame = match unit {
            TimeUnit::Millis => row.millis(i("time"))?,
            TimeUnit::Seconds => row.seconds_as_millis(i("time"))?,
        }
        .ok_or_else(|| CliError::new(row.field(i("time")), "empty; a time is required"))?;
        let skip = |key: &str| derive.0 && matches!(key, "heading" | "speed" | "vx" | "vy");
        let number = |key: &str| -> Result<Option<f64>, CliError> {
            if skip(key) {
                Ok(None)
            } else {
                row.number(i(key))
            }
        };
        let recorded = RecordedState {
            frame: kinetics2d::state::serde_fields::Millis(frame),
            x: row.required_number(i("x"))?,
            y: row.required_number(i("y"))?,
            heading: number("heading")?,
            speed: number("speed")?,
            vx: number("vx")?,
            vy: number("vy")?,
            accel: number("accel")?,
            yaw_rate: number("yaw_rate")?,
            slip_angle: number("slip_angle")?,
            omega_front: number("omega_front")?,
            omega_rear: number("omega_rear")?,
        };
        let (state, made) = to_state(&recorded, derive, &|f| row.field(i(f)))?;
        let id = if has_id {
            Some(
                row.text(i("id"))
                    .ok_or_else(|| CliError::new(row.field(i("id")), "empty; an id is required"))?
                    .to_owned(),
            )
        } else {
            None
        };
        Ok(Some((id, row.row, state, made)))
    }

    fn row_field(&self, row: u64, key: &str) -> String {
        let header = self
            .table
            .header(ColumnMap::index(key))
            .unwrap_or(key)
            .to_owned();
        format!("{} row {row}, column {header}", self.source)
    }
}

impl<R: std::io::Read> TrackSource for CsvReader<R> {
    fn name(&self) -> String {
        self.source.clone()
    }

    fn next_track(&mut self) -> Result<Option<RawTrack>, CliError> {
        if self.done {
            return Ok(None);
        }
        let first = if let Some(p) = self.pending.take() {
            p
        } else if let Some(p) = self.next_state()? {
            p
        } else {
            self.done = true;
            return Ok(None);
        };
        let (id, first_row, state, made) = first;
        if let Some(id) = &id {
            if !self.seen.insert(id.clone()) {
                return Err(CliError::new(
                    self.row_field(first_row, "id"),
                    format!(
                        "track `{id}` comes back after other tracks: rows must be grouped by \
                         track (sorted by id, then time)"
                    ),
                ));
            }
        }
        let mut states = vec![state];
        let mut from_velocity = vec![made];
        loop {
            match self.next_state()? {
                None => {
                    self.done = true;
                    break;
                }
                Some(next) if next.0 != id => {
                    self.pending = Some(next);
                    break;
                }
                Some((_, row, state, made)) => {
                    push_state(&mut states, state, &|| self.row_field(row, "time"))?;
                    from_velocity.push(made);
                }
            }
        }
        let id = id.map_or_else(
            || TrackId::Text(self.source.clone()),
            |id| match id.parse::<i64>() {
                Ok(n) if n.to_string() == id => TrackId::Number(n),
                _ => TrackId::Text(id),
            },
        );
        Ok(Some(RawTrack {
            id,
            origin: format!("{} row {first_row}", self.source),
            states,
            from_velocity,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn csv(text: &str, columns: &str, derive: bool) -> Result<Vec<RawTrack>, CliError> {
        let map = ColumnMap::parse(columns)?;
        let mut r = CsvReader::new(
            text.as_bytes(),
            "t.csv",
            &map,
            TimeUnit::Millis,
            Derive(derive),
        )?;
        let mut out = Vec::new();
        while let Some(t) = r.next_track()? {
            out.push(t);
        }
        Ok(out)
    }

    #[test]
    fn csv_rows_group_by_consecutive_id() {
        let text = "track_id,t,x,y,psi,v,extra\n1,0,0,0,0,1,a\n1,100,0.1,0,0,1,b\n7,0,5,5,1,2,c\n";
        let tracks = csv(text, "id=track_id,time=t,heading=psi,speed=v", false).unwrap();
        assert_eq!(tracks.len(), 2);
        assert_eq!(tracks[0].id, TrackId::Number(1));
        assert_eq!(tracks[0].states.len(), 2);
        assert_eq!(tracks[1].states[0].heading, 1.0);
        assert_eq!(tracks[1].origin, "t.csv row 4");
        // An id that comes back is an error naming the row.
        let e = csv(
            &format!("{text}1,200,0,0,0,1,d\n"),
            "id=track_id,time=t,heading=psi,speed=v",
            false,
        )
        .unwrap_err();
        assert_eq!(e.field, "t.csv row 5, column track_id");
        // Frames that do not increase within a track.
        let e = csv(
            "id,frame,x,y,heading,speed\na,0,0,0,0,0\na,0,1,0,0,0\n",
            "",
            false,
        )
        .unwrap_err();
        assert_eq!(e.field, "t.csv row 3, column frame");
        // A missing named column, a missing heading, an unknown key.
        let e = csv("frame,x,y\n0,0,0\n", "heading=psi", false).unwrap_err();
        assert!(e.message.contains("no column `psi`"), "{e}");
        let e = csv("frame,x,y,speed\n0,0,0,1\n", "", false).unwrap_err();
        assert!(e.message.contains("no heading column"), "{e}");
        assert!(
            ColumnMap::parse("psi=x")
                .unwrap_err()
                .message
                .contains("unknown key")
        );
        // With --derive, positions are enough; without an id, the file is one track.
        let tracks = csv("frame,x,y\n0,0,0\n400,0.4,0\n", "", true).unwrap();
        assert_eq!(tracks.len(), 1);
        assert_eq!(tracks[0].id, TrackId::Text("t.csv".into()));
    }

    #[test]
    fn velocity_headings_are_held_when_slow() {
        let text = "frame,x,y,vx,vy\n0,0,0,0,0.01\n100,0,0,1,1\n200,0.1,0.1,0.05,0\n";
        let mut tracks = csv(text, "", false).unwrap();
        let t = &mut tracks[0];
        assert_eq!(t.from_velocity, [true, true, true]);
        hold_velocity_headings(&mut t.states, &t.from_velocity);
        let quarter = core::f64::consts::FRAC_PI_4;
        assert!(t.states.iter().all(|s| (s.heading - quarter).abs() < 1e-12));
        assert!((t.states[1].speed - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn jsonl_errors_name_the_line() {
        let text = "{\"id\": 3, \"source\": \"x\", \"states\": [{\"frame\": 0, \"x\": 0, \"y\": 0, \"heading\": 0, \"speed\": 1}]}\n\n{\"states\": [{\"frame\": 0, \"x\": 0, \"y\": \"a\", \"heading\": 0, \"speed\": 1}]}\n";
        let mut r = JsonlReader::new(text.as_bytes(), "t.jsonl", Derive(false));
        let t = r.next_track().unwrap().unwrap();
        assert_eq!(t.id, TrackId::Number(3));
        let e = r.next_track().unwrap_err();
        assert_eq!(e.field, "t.jsonl line 3, states[0].y");
        let mut r = JsonlReader::new(&b"{\"states\": []}\n"[..], "t.jsonl", Derive(false));
        let e = r.next_track().unwrap_err();
        assert_eq!(e.field, "t.jsonl line 1, states");
    }
}

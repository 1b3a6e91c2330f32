//! The trajectories `plot` reads: a `simulate` output or a verify-style file of states (JSON,
//! [`crate::scenario::PlotFile`]), or the CSV of `simulate --format csv` (read with
//! [`crate::table`]: `frame_ms, x_m, y_m, heading_rad, speed_m_s` required, `yaw_rate_rad_s`
//! and `slip_angle_rad` used when present, the other columns skipped). A file whose first
//! character (after spaces and a byte-order mark) is `{` is JSON; anything else is CSV.

use kinetics2d::state::State;

use crate::scenario::{self, PlotFile};
use crate::table::{Column, Others, Table};
use crate::{CliError, Source};

/// The states of one file, and its model's type when it names one.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    /// The states, in file order.
    pub states: Vec<State>,
    /// The `model.type` of a JSON file (`None` for CSV or a file without a model).
    pub model: Option<&'static str>,
}

/// Reads `source` as JSON or CSV (see the module docs). Errors name the file first:
/// `run.json states[2].x`, `run.csv row 4, column x_m`.
///
/// # Errors
/// A [`CliError`] for malformed input, a scenario (it has `actions`, not `states`), or a file
/// without states.
pub fn read(source: &Source<'_>) -> Result<Recorded, CliError> {
    let text = source
        .bytes
        .strip_prefix(b"\xEF\xBB\xBF")
        .unwrap_or(source.bytes);
    let first = text.iter().find(|b| !b.is_ascii_whitespace());
    let recorded = if first == Some(&b'{') {
        read_json(source)?
    } else {
        read_csv(source)?
    };
    if recorded.states.is_empty() {
        return Err(CliError::new(
            format!("FILE {}", source.name),
            "holds no states",
        ));
    }
    Ok(recorded)
}

fn read_json(source: &Source<'_>) -> Result<Recorded, CliError> {
    let name = crate::display_name(source.name);
    let within = |e: CliError| CliError::new(format!("{name} {}", e.field), e.message);
    let file: PlotFile = scenario::parse_document(source.bytes).map_err(within)?;
    let model = match file.model {
        Some(value) => Some(scenario::parse_model(value).map_err(within)?.name()),
        None => None,
    };
    let Some(states_in) = file.states else {
        let message = if file.actions.is_some() {
            "a scenario (it has `actions`): plot draws states; \
             `kinetics2d simulate FILE --plot PATH` plots a scenario's run"
        } else {
            "has no `states`"
        };
        return Err(CliError::new(format!("FILE {}", source.name), message));
    };
    let mut states = Vec::with_capacity(states_in.len() + 1);
    if let Some(first) = &file.initial_state {
        states.push(first.to_state("initial_state").map_err(within)?);
    }
    for (i, s) in states_in.iter().enumerate() {
        states.push(s.to_state(&format!("states[{i}]")).map_err(within)?);
    }
    Ok(Recorded { states, model })
}

/// The columns of a states CSV, in this order.
const STATE_COLUMNS: [(&str, bool); 7] = [
    ("frame_ms", true),
    ("x_m", true),
    ("y_m", true),
    ("heading_rad", true),
    ("speed_m_s", true),
    ("yaw_rate_rad_s", false),
    ("slip_angle_rad", false),
];

fn read_csv(source: &Source<'_>) -> Result<Recorded, CliError> {
    let columns = STATE_COLUMNS
        .iter()
        .map(|&(name, required)| {
            if required {
                Column::required(name)
            } else {
                Column::optional(name)
            }
        })
        .collect();
    let name = crate::display_name(source.name);
    let mut table = Table::new(source.bytes, name, columns, Others::Ignore)?;
    let mut states = Vec::new();
    while let Some(row) = table.next_row()? {
        let frame = row
            .millis(0)?
            .ok_or_else(|| CliError::new(row.field(0), "empty; a frame (ms) is required"))?;
        let mut state = State::new(
            frame,
            row.required_number(1)?,
            row.required_number(2)?,
            row.required_number(3)?,
            row.required_number(4)?,
        );
        state.yaw_rate = row.number(5)?;
        state.slip_angle = row.number(6)?;
        states.push(state);
    }
    Ok(Recorded {
        states,
        model: None,
    })
}

//! CSV input read with the `csv` crate: a header row, columns found by name, rows streamed one
//! at a time, and every error naming the source, the row and the column.
//!
//! The reader knows nothing of actions or states. A caller describes the columns it wants
//! ([`Column`]: the name it uses in code, the header it looks for, whether it is required) and
//! what to do with other headers ([`Others`]); [`Table::new`] reads the header and maps each
//! column to its position; [`Table::next_row`] hands out one [`Row`] at a time (one reused
//! record, so a file of any length streams in constant memory), whose getters parse a cell
//! ([`Row::number`], [`Row::millis`], [`Row::seconds_as_millis`], [`Row::text`]). A column
//! mapping such as `--columns id=track_id,time=timestamp_ms` is a list of [`Column`]s with
//! other headers.
//!
//! Rows are numbered as a spreadsheet shows them: the header is row 1, the first data row is
//! row 2 (for files without quoted line breaks, the line number). Errors read
//! `actions.csv row 3, column steer: "fast" is not a number`. Numbers are finite decimal
//! numbers (`1`, `-0.5`, `2e-3`; surrounding spaces are ignored); `NaN` and `inf` are refused.

use std::io::Read;

use crate::CliError;

/// A column the caller wants.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// The header to look for (compared exactly, after trimming spaces).
    pub header: String,
    /// Whether a file without it is an error.
    pub required: bool,
}

impl Column {
    /// A required column.
    #[must_use]
    pub fn required(header: &str) -> Self {
        Self {
            header: header.to_owned(),
            required: true,
        }
    }

    /// An optional column.
    #[must_use]
    pub fn optional(header: &str) -> Self {
        Self {
            header: header.to_owned(),
            required: false,
        }
    }
}

/// What to do with a header that is none of the wanted columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Others {
    /// An error naming the header (a typo must not pass silently).
    Refuse,
    /// Skip the column.
    Ignore,
}

/// A CSV source with its header read.
#[derive(Debug)]
pub struct Table<R: Read> {
    reader: csv::Reader<R>,
    source: String,
    columns: Vec<Column>,
    /// Per wanted column, its position in the record.
    positions: Vec<Option<usize>>,
    record: csv::StringRecord,
}

impl<R: Read> Table<R> {
    /// Reads the header of `reader` (named `source` in errors) and finds `columns` in it.
    ///
    /// # Errors
    /// A [`CliError`] at `{source} row 1` for an empty file, a duplicate header, a required
    /// column that is missing or (with [`Others::Refuse`]) a header that is not wanted.
    pub fn new(
        reader: R,
        source: &str,
        columns: Vec<Column>,
        others: Others,
    ) -> Result<Self, CliError> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_reader(reader);
        let header_field = format!("{source} row 1");
        let headers = reader.headers().map_err(|e| csv_error(source, &e))?.clone();
        if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
            return Err(CliError::new(
                header_field,
                "no header row (the file is empty)",
            ));
        }
        let wanted = || {
            columns
                .iter()
                .map(|c| c.header.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        for (i, name) in headers.iter().enumerate() {
            if headers.iter().take(i).any(|n| n == name) {
                return Err(CliError::new(
                    header_field,
                    format!("column `{name}` appears twice"),
                ));
            }
            if others == Others::Refuse && !columns.iter().any(|c| c.header == name) {
                return Err(CliError::new(
                    header_field,
                    format!("unknown column `{name}`; expected {}", wanted()),
                ));
            }
        }
        let positions: Vec<Option<usize>> = columns
            .iter()
            .map(|c| headers.iter().position(|h| h == c.header))
            .collect();
        if let Some(missing) = columns
            .iter()
            .zip(&positions)
            .find(|(c, p)| c.required && p.is_none())
        {
            return Err(CliError::new(
                header_field,
                format!(
                    "no column `{}`; the header has {}",
                    missing.0.header,
                    headers.iter().collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        Ok(Self {
            reader,
            source: source.to_owned(),
            columns,
            positions,
            record: csv::StringRecord::new(),
        })
    }

    /// Whether wanted column `column` (an index into the caller's list) is in the file.
    #[must_use]
    pub fn has(&self, column: usize) -> bool {
        self.positions.get(column).is_some_and(Option::is_some)
    }

    /// The header of wanted column `column` (an index into the caller's list).
    #[must_use]
    pub fn header(&self, column: usize) -> Option<&str> {
        self.columns.get(column).map(|c| c.header.as_str())
    }

    /// The next data row, or `None` at the end.
    ///
    /// # Errors
    /// A [`CliError`] at `{source} row R` for a row with another number of fields than the
    /// header, invalid UTF-8 (naming the column) or an I/O error.
    pub fn next_row(&mut self) -> Result<Option<Row<'_>>, CliError> {
        match self.reader.read_record(&mut self.record) {
            Ok(false) => Ok(None),
            Ok(true) => {
                let row = self.record.position().map_or(0, |p| p.record() + 1);
                Ok(Some(Row {
                    record: &self.record,
                    source: &self.source,
                    columns: &self.columns,
                    positions: &self.positions,
                    row,
                }))
            }
            Err(e) => Err(csv_error(&self.source, &e)),
        }
    }
}

/// The csv crate's error as a [`CliError`] naming the row.
fn csv_error(source: &str, err: &csv::Error) -> CliError {
    let row = err.position().map(|p| p.record() + 1);
    let field = row.map_or_else(|| source.to_owned(), |r| format!("{source} row {r}"));
    let message = match err.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("{len} fields, but the header has {expected_len}"),
        csv::ErrorKind::Utf8 { err, .. } => {
            format!("field {} is not valid UTF-8", err.field() + 1)
        }
        csv::ErrorKind::Io(e) => format!("cannot read: {e}"),
        _ => err.to_string(),
    };
    CliError::new(field, message)
}

/// One data row.
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    record: &'a csv::StringRecord,
    source: &'a str,
    columns: &'a [Column],
    positions: &'a [Option<usize>],
    /// The row as a spreadsheet numbers it (the header is row 1).
    pub row: u64,
}

impl Row<'_> {
    /// The error field of `column`: `{source} row R, column NAME`.
    #[must_use]
    pub fn field(&self, column: usize) -> String {
        let name = self.columns.get(column).map_or("?", |c| c.header.as_str());
        format!("{} row {}, column {name}", self.source, self.row)
    }

    /// The cell of `column`, trimmed; `None` when the column is not in the file or the cell is
    /// empty.
    #[must_use]
    pub fn text(&self, column: usize) -> Option<&str> {
        let position = (*self.positions.get(column)?)?;
        self.record.get(position).filter(|s| !s.is_empty())
    }

    /// The number in `column`; `None` for an absent column or an empty cell.
    ///
    /// # Errors
    /// A [`CliError`] naming the row and column for anything but a finite number.
    pub fn number(&self, column: usize) -> Result<Option<f64>, CliError> {
        let Some(text) = self.text(column) else {
            return Ok(None);
        };
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            Ok(_) => Err(CliError::new(
                self.field(column),
                format!("{text:?} is not a finite number"),
            )),
            Err(_) => Err(CliError::new(
                self.field(column),
                format!("{text:?} is not a number"),
            )),
        }
    }

    /// The number in `column`, which must be there.
    ///
    /// # Errors
    /// As [`Row::number`], and for an empty cell.
    pub fn required_number(&self, column: usize) -> Result<f64, CliError> {
        self.number(column)?
            .ok_or_else(|| CliError::new(self.field(column), "empty; a number is required"))
    }

    /// A whole number of milliseconds (`33` or `33.0`, not `33.5`); `None` for an absent
    /// column or an empty cell.
    ///
    /// # Errors
    /// A [`CliError`] naming the row and column otherwise.
    pub fn millis(&self, column: usize) -> Result<Option<i64>, CliError> {
        let Some(v) = self.number(column)? else {
            return Ok(None);
        };
        whole_millis(v).map(Some).ok_or_else(|| {
            CliError::new(
                self.field(column),
                format!("{v} is not a whole number of milliseconds"),
            )
        })
    }

    /// A time in seconds converted to whole milliseconds (rounded to the nearest ms, for
    /// files whose time column is in seconds); `None` for an absent column or an empty cell.
    ///
    /// # Errors
    /// A [`CliError`] naming the row and column for a non-number or a time out of range.
    pub fn seconds_as_millis(&self, column: usize) -> Result<Option<i64>, CliError> {
        let Some(v) = self.number(column)? else {
            return Ok(None);
        };
        whole_millis((v * 1000.0).round())
            .map(Some)
            .ok_or_else(|| CliError::new(self.field(column), format!("{v} s is out of range")))
    }
}

/// `v` as whole milliseconds, if it is a whole number within `i64`.
#[allow(clippy::cast_possible_truncation)]
fn whole_millis(v: f64) -> Option<i64> {
    // 2^63 as f64; every whole f64 below it in magnitude converts exactly.
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    (v.fract() == 0.0 && (-LIMIT..LIMIT).contains(&v)).then_some(v as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str, columns: Vec<Column>, others: Others) -> Result<Table<&[u8]>, CliError> {
        Table::new(text.as_bytes(), "t.csv", columns, others)
    }

    #[test]
    fn columns_by_name_in_any_order() {
        let mut t = table(
            "b, a ,extra\n2,1,x\n 4 ,3.5,y\n",
            vec![
                Column::required("a"),
                Column::required("b"),
                Column::optional("c"),
            ],
            Others::Ignore,
        )
        .unwrap();
        assert!(!t.has(2));
        let row = t.next_row().unwrap().unwrap();
        assert_eq!(row.row, 2);
        assert_eq!(row.number(0).unwrap(), Some(1.0));
        assert_eq!(row.number(1).unwrap(), Some(2.0));
        assert_eq!(row.number(2).unwrap(), None);
        let row = t.next_row().unwrap().unwrap();
        assert_eq!((row.row, row.number(0).unwrap()), (3, Some(3.5)));
        assert_eq!(row.number(1).unwrap(), Some(4.0));
        assert!(t.next_row().unwrap().is_none());
    }

    #[test]
    fn errors_name_the_row_and_column() {
        let cols = || vec![Column::required("a"), Column::optional("ms")];
        let mut t = table("a,ms\n1,2\nx,3\n", cols(), Others::Refuse).unwrap();
        t.next_row().unwrap();
        let e = t.next_row().unwrap().unwrap().number(0).unwrap_err();
        assert_eq!(e.field, "t.csv row 3, column a");
        assert!(e.message.contains("\"x\" is not a number"), "{e}");
        let mut t = table("a,ms\nNaN,1\n", cols(), Others::Refuse).unwrap();
        let e = t.next_row().unwrap().unwrap().number(0).unwrap_err();
        assert!(e.message.contains("finite"), "{e}");
        let mut t = table("a,ms\n1,2.5\n", cols(), Others::Refuse).unwrap();
        let e = t.next_row().unwrap().unwrap().millis(1).unwrap_err();
        assert_eq!(e.field, "t.csv row 2, column ms");
        let mut t = table("a,ms\n1,2\n1,2,3\n", cols(), Others::Refuse).unwrap();
        t.next_row().unwrap();
        let e = t.next_row().unwrap_err();
        assert_eq!(e.field, "t.csv row 3");
        assert!(e.message.contains("3 fields"), "{e}");
        let e = table("a,b\n", cols(), Others::Refuse).unwrap_err();
        assert_eq!(e.field, "t.csv row 1");
        assert!(e.message.contains("unknown column `b`"), "{e}");
        let e = table("ms\n", cols(), Others::Refuse).unwrap_err();
        assert!(e.message.contains("no column `a`"), "{e}");
        let e = table("a,a\n", cols(), Others::Ignore).unwrap_err();
        assert!(e.message.contains("twice"), "{e}");
        let e = table("", cols(), Others::Ignore).unwrap_err();
        assert!(e.message.contains("empty"), "{e}");
    }

    #[test]
    fn seconds_become_milliseconds() {
        let mut t = table(
            "t\n0.1\n1.0005\n",
            vec![Column::required("t")],
            Others::Refuse,
        )
        .unwrap();
        assert_eq!(
            t.next_row().unwrap().unwrap().seconds_as_millis(0).unwrap(),
            Some(100)
        );
        assert_eq!(
            t.next_row().unwrap().unwrap().seconds_as_millis(0).unwrap(),
            Some(1001)
        );
    }
}

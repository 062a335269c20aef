//! Times of day: `HH:MM[:SS]` with an optional `am`/`pm`, time cells, fractions of a day and
//! ODS durations (`PT07H36M44S`).

use super::numbers::{digits, number};
use crate::cell::Cell;

/// A time of day in seconds: `HH:MM[:SS]` (optionally `am`/`pm`), a spreadsheet time
/// cell, a fraction of a day, or an ODS duration `PT07H36M44S`.
pub(crate) fn time(cell: &Cell) -> Result<u32, String> {
    match cell {
        Cell::Empty => Err("no time".to_owned()),
        Cell::DateTime { time_s, .. } => Ok(*time_s),
        Cell::Number(fraction) => serial_time(*fraction).ok_or_else(|| not_a_time(&cell.display())),
        Cell::Text(text) => match time_text(text) {
            Ok(seconds) => Ok(seconds),
            Err(TimeError::OutOfRange) => Err(format!("time {text} is not a time of day")),
            Err(TimeError::Shape) => number(text, false)
                .and_then(serial_time)
                .ok_or_else(|| not_a_time(text)),
        },
        Cell::Bool(_) => Err(not_a_time(&cell.display())),
    }
}

fn not_a_time(text: &str) -> String {
    format!("time '{text}' is not a time (use HH:MM or HH:MM:SS)")
}

pub(super) enum TimeError {
    /// Not written like a time at all.
    Shape,
    /// Written like a time, but no such time of day (`25:61`).
    OutOfRange,
}

/// `H:MM`, `HH:MM:SS`, `HH:MM:SS.fff` (fraction dropped), with an optional `am`/`pm`,
/// or an ODS duration `PT07H36M44S`.
pub(super) fn time_text(text: &str) -> Result<u32, TimeError> {
    if let Some(duration) = text.strip_prefix("PT") {
        return iso_duration(duration);
    }
    let b = text.as_bytes();
    let mut i = 0;
    let hour = clock_digits(b, &mut i)?;
    expect(b, &mut i, b':')?;
    let minute = clock_digits(b, &mut i)?;
    let second = if b.get(i) == Some(&b':') {
        i += 1;
        let second = clock_digits(b, &mut i)?;
        if b.get(i) == Some(&b'.') {
            i += 1;
            while b.get(i).is_some_and(u8::is_ascii_digit) {
                i += 1;
            }
        }
        second
    } else {
        0
    };
    let hour = match text[i..].trim().to_ascii_lowercase().as_str() {
        "" => hour,
        "am" | "a.m." if (1..=12).contains(&hour) => hour % 12,
        "pm" | "p.m." if (1..=12).contains(&hour) => hour % 12 + 12,
        "am" | "a.m." | "pm" | "p.m." => return Err(TimeError::OutOfRange),
        _ => return Err(TimeError::Shape),
    };
    if hour < 24 && minute < 60 && second < 60 {
        Ok(hour * 3600 + minute * 60 + second)
    } else {
        Err(TimeError::OutOfRange)
    }
}

fn clock_digits(b: &[u8], i: &mut usize) -> Result<u32, TimeError> {
    match digits(b, i) {
        Some((value, 1..=2)) => Ok(value),
        _ => Err(TimeError::Shape),
    }
}

fn expect(b: &[u8], i: &mut usize, c: u8) -> Result<(), TimeError> {
    if b.get(*i) == Some(&c) {
        *i += 1;
        Ok(())
    } else {
        Err(TimeError::Shape)
    }
}

/// The part after `PT` of an ISO duration, as a time of day.
fn iso_duration(text: &str) -> Result<u32, TimeError> {
    let mut seconds = 0.0;
    let mut rest = text;
    for (unit, scale) in [('H', 3600.0), ('M', 60.0), ('S', 1.0)] {
        if let Some((value, after)) = rest.split_once(unit) {
            seconds += value.parse::<f64>().map_err(|_| TimeError::Shape)? * scale;
            rest = after;
        }
    }
    if !rest.is_empty() || text.is_empty() {
        Err(TimeError::Shape)
    } else if (0.0..86_400.0).contains(&seconds) {
        Ok(seconds as u32)
    } else {
        Err(TimeError::OutOfRange)
    }
}

/// The time of day of a spreadsheet serial or fraction of a day, to the nearest second.
pub(crate) fn serial_time(serial: f64) -> Option<u32> {
    if !(0.0..2_958_466.0).contains(&serial) {
        return None;
    }
    // Rounding 23:59:59.6 up would give 24:00:00, which is no time of day.
    Some((((serial - serial.floor()) * 86_400.0).round() as u32).min(86_399))
}

//! Dates: ISO, day first or in the caller's format, date cells, spreadsheet serial numbers and
//! ISO weeks, and the form each date was written in.

use chrono::{Datelike, Days, NaiveDate, Weekday};

use super::Conventions;
use super::numbers::{digits, number, to_u32};
use super::times::{TimeError, serial_time, time_text};
use crate::cell::Cell;
use crate::forms::DateForm;

/// A calendar date: ISO `YYYY-MM-DD` (spaces around the dashes allowed, as in the
/// paper's `2020 - 05 - 04`), `DD/MM/YYYY` (or the caller's format), a spreadsheet date
/// cell, or a spreadsheet serial number. A time after the date is ignored.
pub(crate) fn date(cell: &Cell, conventions: &Conventions) -> Result<NaiveDate, String> {
    match cell {
        Cell::Empty => Err("no date".to_owned()),
        Cell::DateTime {
            date: Some(date), ..
        } => Ok(*date),
        Cell::Number(serial) => serial_date(*serial).ok_or_else(|| not_a_date(&cell.display())),
        Cell::Text(text) => date_text(text, conventions).map(|(date, _)| date),
        Cell::DateTime { date: None, .. } | Cell::Bool(_) => Err(not_a_date(&cell.display())),
    }
}

/// The form a date cell that [`date`], [`timestamp`] or [`week`] read is written in.
pub(crate) fn date_form(cell: &Cell, conventions: &Conventions) -> Option<DateForm> {
    match cell {
        Cell::DateTime { date: Some(_), .. } => Some(DateForm::DateCell),
        Cell::Number(_) => Some(DateForm::SerialNumber),
        Cell::Text(text) => Some(match scan_date(text) {
            Some((digits, _)) if digits.first.1 == 4 => DateForm::Iso,
            Some(_) if conventions.date_format.is_none() => DateForm::DayFirst,
            _ if find_iso_week(text).is_some() => DateForm::IsoWeek,
            _ if conventions.date_format.is_some() && number(text, false).is_none() => {
                DateForm::GivenFormat
            }
            _ => DateForm::SerialNumber,
        }),
        Cell::Empty | Cell::DateTime { date: None, .. } | Cell::Bool(_) => None,
    }
}

/// A date and time in one cell: `2021-05-04 07:36:44`, `2021-05-04T07:36:44`,
/// `04/05/2021 07:36`, a spreadsheet date-time cell or serial number.
pub(crate) fn timestamp(
    cell: &Cell,
    conventions: &Conventions,
) -> Result<(NaiveDate, u32), String> {
    match cell {
        Cell::Empty => Err("no timestamp".to_owned()),
        Cell::DateTime {
            date: Some(date),
            time_s,
        } => Ok((*date, *time_s)),
        Cell::Number(serial) => match (serial_date(*serial), serial_time(*serial)) {
            (Some(date), Some(time_s)) => Ok((date, time_s)),
            _ => Err(format!("timestamp {serial} is not a date and time")),
        },
        Cell::Text(text) => match date_text(text, conventions)? {
            (date, Some(time_s)) => Ok((date, time_s)),
            (_, None) => Err(format!("timestamp {text} has no time of day")),
        },
        Cell::DateTime { date: None, .. } | Cell::Bool(_) => Err(format!(
            "timestamp '{}' is not a date and time",
            cell.display()
        )),
    }
}

/// The Monday of the week a cell names: an ISO week `2021-W18` or any date in the week.
/// `None` when the cell is empty.
pub(crate) fn week(cell: &Cell, conventions: &Conventions) -> Result<Option<NaiveDate>, String> {
    if *cell == Cell::Empty {
        return Ok(None);
    }
    if let Cell::Text(text) = cell
        && let Some(monday) = find_iso_week(text)
    {
        return Ok(Some(monday));
    }
    date(cell, conventions)
        .map(|d| Some(monday_of(d)))
        .map_err(|_| {
            format!(
                "week '{}' is not a date or an ISO week like 2021-W18",
                cell.display()
            )
        })
}

/// The Monday of the ISO week containing `date`.
pub(crate) fn monday_of(date: NaiveDate) -> NaiveDate {
    date - Days::new(u64::from(date.weekday().num_days_from_monday()))
}

/// The Monday of the first ISO week `YYYY-Www` (any case) found in `text`, such as the
/// file name `workers_week_2021-W18.csv`.
pub(crate) fn find_iso_week(text: &str) -> Option<NaiveDate> {
    let b = text.as_bytes();
    (0..b.len().saturating_sub(7)).find_map(|i| {
        let w = &b[i..i + 8];
        let digits = |r: std::ops::Range<usize>| w[r].iter().all(u8::is_ascii_digit);
        if digits(0..4) && w[4] == b'-' && (w[5] | 0x20) == b'w' && digits(6..8) {
            let year = to_u32(&w[0..4]) as i32;
            NaiveDate::from_isoywd_opt(year, to_u32(&w[6..8]), Weekday::Mon)
        } else {
            None
        }
    })
}

fn not_a_date(text: &str) -> String {
    format!("date '{text}' is not a date (use YYYY-MM-DD or DD/MM/YYYY)")
}

/// A date written as text, with the time of day if one follows it.
fn date_text(text: &str, conventions: &Conventions) -> Result<(NaiveDate, Option<u32>), String> {
    if let Some((parts, rest)) = scan_date(text)
        && let Some((year, month, day)) = parts.order(conventions.date_format.is_none())
    {
        let date = NaiveDate::from_ymd_opt(year, month, day)
            .ok_or_else(|| format!("date {} does not exist", date_part(text, rest)))?;
        return Ok((date, time_after_date(text, rest)?));
    }
    if let Some(format) = &conventions.date_format {
        if let Ok(date) = NaiveDate::parse_from_str(text, format) {
            return Ok((date, None));
        }
        // A custom date followed by a time: split at the last space.
        if let Some((day, clock)) = text.rsplit_once(' ')
            && let Ok(date) = NaiveDate::parse_from_str(day.trim(), format)
        {
            return Ok((date, time_after_date(text, clock)?));
        }
    }
    match number(text, false) {
        Some(serial) if scan_date(text).is_none() => serial_date(serial)
            .map(|date| (date, serial_time(serial).filter(|_| serial.fract() != 0.0)))
            .ok_or_else(|| not_a_date(text)),
        _ => Err(not_a_date(text)),
    }
}

fn date_part<'t>(text: &'t str, rest: &str) -> &'t str {
    text[..text.len() - rest.len()].trim_end()
}

/// The time after a date (`rest`), `None` when nothing follows.
fn time_after_date(text: &str, rest: &str) -> Result<Option<u32>, String> {
    let clock = rest
        .trim_start()
        .trim_start_matches(['T', 't'])
        .trim()
        .trim_end_matches(['Z', 'z']);
    if clock.is_empty() {
        return Ok(None);
    }
    match time_text(clock) {
        Ok(seconds) => Ok(Some(seconds)),
        Err(TimeError::OutOfRange) => Err(format!("time {clock} is not a time of day")),
        Err(TimeError::Shape) => Err(not_a_date(text)),
    }
}

/// The digit groups of a date such as `04/05/2021` or `2020 - 05 - 04`.
struct DateDigits {
    first: (u32, usize),
    second: (u32, usize),
    third: (u32, usize),
}

impl DateDigits {
    /// `(year, month, day)`: year first when the first group has four digits, else day
    /// first (UK) when `day_first` — a two-digit year is 20YY.
    fn order(&self, day_first: bool) -> Option<(i32, u32, u32)> {
        let (a, b, c) = (self.first, self.second, self.third);
        let short = |(_, n): (u32, usize)| (1..=2).contains(&n);
        if a.1 == 4 && short(b) && short(c) {
            Some((a.0 as i32, b.0, c.0))
        } else if day_first && short(a) && short(b) && (c.1 == 4 || c.1 == 2) {
            let year = if c.1 == 2 { 2000 + c.0 } else { c.0 };
            Some((year as i32, b.0, a.0))
        } else {
            None
        }
    }
}

/// Three digit groups separated twice by the same `-`, `/` or `.` (spaces around the
/// separators allowed), and what follows them.
fn scan_date(text: &str) -> Option<(DateDigits, &str)> {
    let b = text.as_bytes();
    let mut i = 0;
    let first = digits(b, &mut i)?;
    let sep = separator(b, &mut i)?;
    let second = digits(b, &mut i)?;
    (separator(b, &mut i)? == sep).then_some(())?;
    let third = digits(b, &mut i)?;
    Some((
        DateDigits {
            first,
            second,
            third,
        },
        &text[i..],
    ))
}

fn separator(b: &[u8], i: &mut usize) -> Option<u8> {
    skip_spaces(b, i);
    let sep = *b.get(*i).filter(|c| matches!(c, b'-' | b'/' | b'.'))?;
    *i += 1;
    skip_spaces(b, i);
    Some(sep)
}

fn skip_spaces(b: &[u8], i: &mut usize) {
    while b.get(*i) == Some(&b' ') {
        *i += 1;
    }
}

/// The date of a spreadsheet serial number (days since 1899-12-30, the 1900 system;
/// serials before 1 March 1900 are refused because of the spreadsheet leap-year bug).
pub(crate) fn serial_date(serial: f64) -> Option<NaiveDate> {
    if !(61.0..2_958_466.0).contains(&serial) {
        return None;
    }
    NaiveDate::from_ymd_opt(1899, 12, 30)?.checked_add_days(Days::new(serial.floor() as u64))
}

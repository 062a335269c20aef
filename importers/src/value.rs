//! Reading one value out of a cell: ids, dates, times, weights, flags, geometry. Each
//! reader returns the value or the reason a person reads in the rejects list.
//!
//! Reasons follow one rule: a value of the right shape but out of range is shown as
//! written (`weight -400 g is not positive`, `date 31/02/2021 does not exist`); a value
//! of the wrong shape is quoted (`weight 'abc' is not a number`).

use chrono::{Datelike, Days, NaiveDate, Weekday};

use crate::cell::Cell;
use crate::forms::DateForm;
use crate::options::{UNIT_WORDS, WeightUnit};
use crate::records::Fruit;

/// The heaviest tray we accept, in grams: a tray over 50 kg is a scale or typing error.
pub(crate) const MAX_TRAY_G: f64 = 50_000.0;

/// How numbers and dates are written in the file being read.
#[derive(Clone, Debug, Default)]
pub(crate) struct Conventions {
    /// A chrono format for dates that are not ISO; `None` reads them as `DD/MM/YYYY`.
    pub(crate) date_format: Option<String>,
    /// A comma is the decimal point (semicolon-separated files come from such locales).
    pub(crate) decimal_comma: bool,
}

/// A required id (`no worker id` when empty).
pub(crate) fn id(cell: &Cell, what: &str) -> Result<String, String> {
    optional_text(cell).ok_or_else(|| format!("no {what}"))
}

/// Free text such as a name; `None` when empty.
pub(crate) fn optional_text(cell: &Cell) -> Option<String> {
    match cell {
        Cell::Empty => None,
        other => Some(other.display().into_owned()),
    }
}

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

/// A tray weight in whole grams, over 0 and at most [`MAX_TRAY_G`]. `unit` applies
/// unless the cell names its own (`4.1 kg`).
pub(crate) fn weight_g(
    cell: &Cell,
    unit: WeightUnit,
    conventions: &Conventions,
) -> Result<u32, String> {
    let (value, unit, shown) = quantity(cell, unit, conventions, "weight")?;
    let grams = (value * unit.grams()).round();
    if value <= 0.0 {
        Err(format!("weight {shown} {unit} is not positive"))
    } else if grams < 1.0 {
        Err(format!("weight {shown} {unit} is less than 1 g"))
    } else if grams > MAX_TRAY_G {
        Err(format!(
            "weight {shown} {unit} is over the 50 kg limit for one tray"
        ))
    } else {
        Ok(grams as u32)
    }
}

/// An estimated yield in whole grams (zero allowed: nothing to pick).
pub(crate) fn yield_g(
    cell: &Cell,
    unit: WeightUnit,
    conventions: &Conventions,
) -> Result<u64, String> {
    let (value, unit, shown) = quantity(cell, unit, conventions, "estimated yield")?;
    let grams = (value * unit.grams()).round();
    if value < 0.0 {
        Err(format!("estimated yield {shown} {unit} is negative"))
    } else if grams > 1e15 {
        Err(format!("estimated yield {shown} {unit} is too large"))
    } else {
        Ok(grams as u64)
    }
}

/// A number with an optional unit of its own, and how to show it in a reason.
fn quantity<'c>(
    cell: &'c Cell,
    unit: WeightUnit,
    conventions: &Conventions,
    what: &str,
) -> Result<(f64, WeightUnit, std::borrow::Cow<'c, str>), String> {
    match cell {
        Cell::Empty => Err(format!("no {what}")),
        Cell::Number(value) => Ok((*value, unit, cell.display())),
        Cell::Text(text) => {
            let (digits, unit) = split_unit(text).unwrap_or((text, unit));
            match number(digits, conventions.decimal_comma) {
                Some(value) => Ok((value, unit, std::borrow::Cow::Borrowed(digits))),
                None => Err(format!("{what} '{text}' is not a number")),
            }
        }
        Cell::DateTime { .. } | Cell::Bool(_) => {
            Err(format!("{what} '{}' is not a number", cell.display()))
        }
    }
}

/// `4.1 kg` → (`4.1`, kg); `None` when the text does not end in a unit word.
fn split_unit(text: &str) -> Option<(&str, WeightUnit)> {
    let letters = text
        .bytes()
        .rev()
        .take_while(u8::is_ascii_alphabetic)
        .count();
    if letters == 0 {
        return None;
    }
    let (digits, word) = text.split_at(text.len() - letters);
    let word = word.to_ascii_lowercase();
    UNIT_WORDS
        .iter()
        .find(|(name, _)| *name == word)
        .map(|&(_, unit)| (digits.trim_end(), unit))
}

/// Whether a worker is on this week's list.
///
/// Yes: `yes`, `y`, `true`, `1`, `x`, `✓`, `available`. No: `no`, `n`, `false`, `0`,
/// `-`, `unavailable` — and an empty cell, because lists are commonly marked with an `x`
/// against those coming and nothing against the rest. Anything else is a reject.
pub(crate) fn available(cell: &Cell) -> Result<bool, String> {
    let text = match cell {
        Cell::Empty => return Ok(false),
        Cell::Bool(b) => return Ok(*b),
        Cell::Number(n) if *n == 1.0 => return Ok(true),
        Cell::Number(n) if *n == 0.0 => return Ok(false),
        other => other.display(),
    };
    match text.to_lowercase().as_str() {
        "yes" | "y" | "true" | "t" | "1" | "x" | "✓" | "✔" | "available" => Ok(true),
        "no" | "n" | "false" | "f" | "0" | "-" | "unavailable" => Ok(false),
        _ => Err(format!("available '{text}' is not yes or no")),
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

/// A fruit we grow.
pub(crate) fn fruit(cell: &Cell) -> Result<Fruit, String> {
    match cell {
        Cell::Empty => Err("no fruit".to_owned()),
        other => {
            let text = other.display();
            Fruit::parse(&text).ok_or_else(|| {
                let names: Vec<&str> = Fruit::ALL.iter().map(|f| f.as_str()).collect();
                format!("fruit '{text}' is not one we grow ({})", names.join(", "))
            })
        }
    }
}

/// A whole number above zero (rows of a field).
pub(crate) fn positive_count(cell: &Cell, what: &str) -> Result<u32, String> {
    let value = plain_number(cell, what)?;
    if value.fract() != 0.0 {
        Err(format!("{what} '{}' is not a whole number", cell.display()))
    } else if value <= 0.0 {
        Err(format!("{what} {} is not positive", cell.display()))
    } else if value > f64::from(u32::MAX) {
        Err(format!("{what} {} is too large", cell.display()))
    } else {
        Ok(value as u32)
    }
}

/// A length in metres above zero.
pub(crate) fn positive_metres(cell: &Cell, what: &str) -> Result<f64, String> {
    let value = plain_number(cell, what)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(format!("{what} {} m is not positive", cell.display()))
    }
}

fn plain_number(cell: &Cell, what: &str) -> Result<f64, String> {
    match cell {
        Cell::Empty => Err(format!("no {what}")),
        Cell::Number(n) => Ok(*n),
        Cell::Text(text) => {
            number(text, false).ok_or_else(|| format!("{what} '{text}' is not a number"))
        }
        other => Err(format!("{what} '{}' is not a number", other.display())),
    }
}

/// Packing stations as `x:y` pairs in metres, separated by `;` (or `,`). Empty: none.
pub(crate) fn stations(cell: &Cell) -> Result<Vec<(f64, f64)>, String> {
    let text = match cell {
        Cell::Empty => return Ok(Vec::new()),
        other => other.display(),
    };
    text.split([';', ','])
        .map(str::trim)
        .filter(|pair| !pair.is_empty())
        .map(|pair| {
            let (x, y) = pair.split_once(':')?;
            Some((number(x.trim(), false)?, number(y.trim(), false)?))
        })
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| format!("stations '{text}' is not a list of x:y pairs in metres"))
}

fn not_a_date(text: &str) -> String {
    format!("date '{text}' is not a date (use YYYY-MM-DD or DD/MM/YYYY)")
}

fn not_a_time(text: &str) -> String {
    format!("time '{text}' is not a time (use HH:MM or HH:MM:SS)")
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

/// A run of one to nine ASCII digits: its value and length.
fn digits(b: &[u8], i: &mut usize) -> Option<(u32, usize)> {
    let start = *i;
    while b.get(*i).is_some_and(u8::is_ascii_digit) {
        *i += 1;
    }
    let n = *i - start;
    (1..=9).contains(&n).then(|| (to_u32(&b[start..*i]), n))
}

fn to_u32(digits: &[u8]) -> u32 {
    digits
        .iter()
        .fold(0, |acc, d| acc * 10 + u32::from(d - b'0'))
}

enum TimeError {
    /// Not written like a time at all.
    Shape,
    /// Written like a time, but no such time of day (`25:61`).
    OutOfRange,
}

/// `H:MM`, `HH:MM:SS`, `HH:MM:SS.fff` (fraction dropped), with an optional `am`/`pm`,
/// or an ODS duration `PT07H36M44S`.
fn time_text(text: &str) -> Result<u32, TimeError> {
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

/// The date of a spreadsheet serial number (days since 1899-12-30, the 1900 system;
/// serials before 1 March 1900 are refused because of the spreadsheet leap-year bug).
pub(crate) fn serial_date(serial: f64) -> Option<NaiveDate> {
    if !(61.0..2_958_466.0).contains(&serial) {
        return None;
    }
    NaiveDate::from_ymd_opt(1899, 12, 30)?.checked_add_days(Days::new(serial.floor() as u64))
}

/// The time of day of a spreadsheet serial or fraction of a day, to the nearest second.
pub(crate) fn serial_time(serial: f64) -> Option<u32> {
    if !(0.0..2_958_466.0).contains(&serial) {
        return None;
    }
    // Rounding 23:59:59.6 up would give 24:00:00, which is no time of day.
    Some((((serial - serial.floor()) * 86_400.0).round() as u32).min(86_399))
}

/// A number as written in a file: an optional sign, digits, one decimal point and an
/// optional exponent. With `decimal_comma` the point may be `,` or `.` and there are no
/// thousands separators; otherwise `,` separates thousands (`4,000`) and only `.` is
/// a decimal point. `inf`, `nan` and anything else are refused.
pub(crate) fn number(text: &str, decimal_comma: bool) -> Option<f64> {
    let b = text.as_bytes();
    if !b.is_empty() && b.len() <= 15 && b.iter().all(u8::is_ascii_digit) {
        return Some(b.iter().fold(0u64, |acc, d| acc * 10 + u64::from(d - b'0')) as f64);
    }
    let mut out = [0u8; 64];
    let mut len = 0;
    let mut push = |c: u8| {
        if len < out.len() {
            out[len] = c;
            len += 1;
        }
    };
    let (sign, body) = match b.first() {
        Some(b'-') => (true, &b[1..]),
        Some(b'+') => (false, &b[1..]),
        _ => (false, b),
    };
    if sign {
        push(b'-');
    }
    let (mantissa, exponent) = match body.iter().position(|c| matches!(c, b'e' | b'E')) {
        Some(at) => (&body[..at], Some(&body[at + 1..])),
        None => (body, None),
    };
    let is_point = |c: &u8| *c == b'.' || (decimal_comma && *c == b',');
    let (whole, fraction) = match mantissa.iter().position(is_point) {
        Some(at) => (&mantissa[..at], Some(&mantissa[at + 1..])),
        None => (mantissa, None),
    };
    if !decimal_comma && whole.contains(&b',') {
        let mut groups = whole.split(|c| *c == b',');
        let lead = groups.next()?;
        if !(1..=3).contains(&lead.len()) || !groups.all(|g| g.len() == 3) {
            return None;
        }
    }
    let mut digit_count = 0;
    for &c in whole.iter().filter(|c| **c != b',' || decimal_comma) {
        if !c.is_ascii_digit() {
            return None;
        }
        digit_count += 1;
        push(c);
    }
    if let Some(fraction) = fraction {
        push(b'.');
        for &c in fraction {
            if !c.is_ascii_digit() {
                return None;
            }
            digit_count += 1;
            push(c);
        }
    }
    if digit_count == 0 || digit_count > 40 {
        return None;
    }
    if let Some(exponent) = exponent {
        push(b'e');
        let digits = exponent.strip_prefix(b"+").unwrap_or(exponent);
        let (minus, digits) = match digits.strip_prefix(b"-") {
            Some(d) => (true, d),
            None => (false, digits),
        };
        if digits.is_empty() || digits.len() > 3 || !digits.iter().all(u8::is_ascii_digit) {
            return None;
        }
        if minus {
            push(b'-');
        }
        digits.iter().for_each(|&c| push(c));
    }
    let value: f64 = std::str::from_utf8(&out[..len]).ok()?.parse().ok()?;
    value.is_finite().then_some(value)
}

#[cfg(test)]
mod tests {
    use std::borrow::Cow;

    use super::*;

    fn text(s: &str) -> Cell<'_> {
        Cell::text(Cow::Borrowed(s))
    }

    fn uk() -> Conventions {
        Conventions::default()
    }

    fn ymd(y: i32, m: u32, d: u32) -> NaiveDate {
        NaiveDate::from_ymd_opt(y, m, d).unwrap()
    }

    #[test]
    fn iso_uk_paper_and_serial_dates_all_read_as_the_same_day() {
        for written in [
            "2020-05-04",
            "04/05/2020",
            "4/5/2020",
            "2020 - 05 - 04",
            "04.05.2020",
            "04/05/20",
            "43955",
        ] {
            assert_eq!(
                date(&text(written), &uk()),
                Ok(ymd(2020, 5, 4)),
                "{written}"
            );
        }
        assert_eq!(date(&Cell::Number(43955.0), &uk()), Ok(ymd(2020, 5, 4)));
    }

    #[test]
    fn a_custom_date_format_reads_us_dates() {
        let us = Conventions {
            date_format: Some("%m/%d/%Y".into()),
            ..uk()
        };
        assert_eq!(date(&text("05/04/2020"), &us), Ok(ymd(2020, 5, 4)));
        assert_eq!(date(&text("2020-05-04"), &us), Ok(ymd(2020, 5, 4)));
    }

    #[test]
    fn an_impossible_date_is_named_as_written() {
        assert_eq!(
            date(&text("31/02/2021"), &uk()),
            Err("date 31/02/2021 does not exist".into())
        );
        assert_eq!(
            date(&text("2021 - 13 - 01"), &uk()),
            Err("date 2021 - 13 - 01 does not exist".into())
        );
    }

    #[test]
    fn text_that_is_no_date_is_quoted() {
        assert_eq!(
            date(&text("tomorrow"), &uk()),
            Err("date 'tomorrow' is not a date (use YYYY-MM-DD or DD/MM/YYYY)".into())
        );
        assert_eq!(date(&Cell::Empty, &uk()), Err("no date".into()));
    }

    #[test]
    fn times_read_in_every_written_form() {
        let t = 7 * 3600 + 36 * 60 + 44;
        for written in [
            "07:36:44",
            "7:36:44",
            "07:36:44.250",
            "7:36:44 am",
            "PT07H36M44S",
        ] {
            assert_eq!(time(&text(written)), Ok(t), "{written}");
        }
        assert_eq!(time(&text("07:36")), Ok(t - 44));
        assert_eq!(time(&text("7:36 PM")), Ok(t - 44 + 12 * 3600));
        assert_eq!(time(&text("12:00 am")), Ok(0));
        assert_eq!(time(&Cell::Number(0.5)), Ok(43_200));
        assert_eq!(time(&text("0.25")), Ok(21_600));
    }

    #[test]
    fn an_impossible_time_is_named_as_written() {
        assert_eq!(
            time(&text("25:61")),
            Err("time 25:61 is not a time of day".into())
        );
        assert_eq!(
            time(&text("24:00")),
            Err("time 24:00 is not a time of day".into())
        );
        assert_eq!(
            time(&text("noon")),
            Err("time 'noon' is not a time (use HH:MM or HH:MM:SS)".into())
        );
        assert_eq!(time(&Cell::Empty), Err("no time".into()));
    }

    #[test]
    fn timestamps_carry_date_and_time() {
        let expected = (ymd(2020, 5, 4), 7 * 3600 + 36 * 60 + 44);
        for written in [
            "2020-05-04 07:36:44",
            "2020-05-04T07:36:44",
            "2020-05-04T07:36:44Z",
            "04/05/2020 07:36:44",
            "2020 - 05 - 04 07:36:44",
        ] {
            assert_eq!(timestamp(&text(written), &uk()), Ok(expected), "{written}");
        }
        let serial = 43955.0 + f64::from(expected.1) / 86_400.0;
        assert_eq!(timestamp(&Cell::Number(serial), &uk()), Ok(expected));
        assert_eq!(
            timestamp(&text("2020-05-04"), &uk()),
            Err("timestamp 2020-05-04 has no time of day".into())
        );
        assert_eq!(
            timestamp(&text("2020-05-04 25:61"), &uk()),
            Err("time 25:61 is not a time of day".into())
        );
    }

    #[test]
    fn a_custom_format_timestamp_splits_at_the_last_space() {
        let us = Conventions {
            date_format: Some("%b %d %Y".into()),
            ..uk()
        };
        assert_eq!(
            timestamp(&text("May 04 2020 07:36"), &us),
            Ok((ymd(2020, 5, 4), 7 * 3600 + 36 * 60))
        );
    }

    #[test]
    fn weights_convert_to_whole_grams() {
        let g = WeightUnit::Grams;
        assert_eq!(weight_g(&text("4000"), g, &uk()), Ok(4000));
        assert_eq!(weight_g(&text("4,000"), g, &uk()), Ok(4000));
        assert_eq!(
            weight_g(&text("4.2"), WeightUnit::Kilograms, &uk()),
            Ok(4200)
        );
        assert_eq!(weight_g(&text("4.2 kg"), g, &uk()), Ok(4200));
        assert_eq!(weight_g(&text("9"), WeightUnit::Pounds, &uk()), Ok(4082));
        assert_eq!(weight_g(&Cell::Number(3999.6), g, &uk()), Ok(4000));
        let comma = Conventions {
            decimal_comma: true,
            ..uk()
        };
        assert_eq!(
            weight_g(&text("4,25"), WeightUnit::Kilograms, &comma),
            Ok(4250)
        );
    }

    #[test]
    fn bad_weights_get_plain_reasons() {
        let g = WeightUnit::Grams;
        assert_eq!(
            weight_g(&text("-400"), g, &uk()),
            Err("weight -400 g is not positive".into())
        );
        assert_eq!(
            weight_g(&text("0"), g, &uk()),
            Err("weight 0 g is not positive".into())
        );
        assert_eq!(
            weight_g(&text("60000"), g, &uk()),
            Err("weight 60000 g is over the 50 kg limit for one tray".into())
        );
        assert_eq!(
            weight_g(&text("60"), WeightUnit::Kilograms, &uk()),
            Err("weight 60 kg is over the 50 kg limit for one tray".into())
        );
        assert_eq!(weight_g(&text("50000"), g, &uk()), Ok(50_000));
        assert_eq!(
            weight_g(&text("abc"), g, &uk()),
            Err("weight 'abc' is not a number".into())
        );
        assert_eq!(
            weight_g(&text("4,2"), g, &uk()),
            Err("weight '4,2' is not a number".into())
        );
        assert_eq!(
            weight_g(&text("inf"), g, &uk()),
            Err("weight 'inf' is not a number".into())
        );
        assert_eq!(weight_g(&Cell::Empty, g, &uk()), Err("no weight".into()));
    }

    #[test]
    fn yields_allow_zero_but_not_negative() {
        let kg = WeightUnit::Kilograms;
        assert_eq!(yield_g(&text("0"), kg, &uk()), Ok(0));
        assert_eq!(yield_g(&text("812.5"), kg, &uk()), Ok(812_500));
        assert_eq!(
            yield_g(&text("-5"), kg, &uk()),
            Err("estimated yield -5 kg is negative".into())
        );
    }

    #[test]
    fn availability_reads_yes_no_marks_and_blank_as_no() {
        for yes in ["yes", "Y", "TRUE", "1", "x", "X", "✓"] {
            assert_eq!(available(&text(yes)), Ok(true), "{yes}");
        }
        for no in ["no", "N", "false", "0", "-"] {
            assert_eq!(available(&text(no)), Ok(false), "{no}");
        }
        assert_eq!(available(&Cell::Empty), Ok(false));
        assert_eq!(available(&Cell::Bool(true)), Ok(true));
        assert_eq!(
            available(&text("maybe")),
            Err("available 'maybe' is not yes or no".into())
        );
    }

    #[test]
    fn weeks_are_iso_weeks_or_any_day_of_the_week() {
        let monday = ymd(2021, 5, 3);
        assert_eq!(week(&text("2021-W18"), &uk()), Ok(Some(monday)));
        assert_eq!(week(&text("06/05/2021"), &uk()), Ok(Some(monday)));
        assert_eq!(week(&Cell::Empty, &uk()), Ok(None));
        assert_eq!(find_iso_week("workers_week_2021-w18.csv"), Some(monday));
        assert_eq!(find_iso_week("workers.csv"), None);
        assert!(week(&text("soon"), &uk()).is_err());
    }

    #[test]
    fn fruits_we_do_not_grow_are_named() {
        assert_eq!(fruit(&text("Strawberries")), Ok(Fruit::Strawberry));
        assert_eq!(
            fruit(&text("banana")),
            Err(
                "fruit 'banana' is not one we grow (strawberry, raspberry, blackberry, cherry)"
                    .into()
            )
        );
    }

    #[test]
    fn geometry_must_be_positive_and_rows_whole() {
        assert_eq!(positive_count(&text("24"), "rows"), Ok(24));
        assert_eq!(
            positive_count(&text("12.5"), "rows"),
            Err("rows '12.5' is not a whole number".into())
        );
        assert_eq!(
            positive_count(&text("0"), "rows"),
            Err("rows 0 is not positive".into())
        );
        assert_eq!(
            positive_metres(&text("-3"), "row length"),
            Err("row length -3 m is not positive".into())
        );
        assert_eq!(positive_metres(&text("1.5"), "row spacing"), Ok(1.5));
    }

    #[test]
    fn stations_are_x_y_pairs() {
        assert_eq!(
            stations(&text("0:0; 50.5:10")),
            Ok(vec![(0.0, 0.0), (50.5, 10.0)])
        );
        assert_eq!(stations(&Cell::Empty), Ok(vec![]));
        assert_eq!(
            stations(&text("0:0;x")),
            Err("stations '0:0;x' is not a list of x:y pairs in metres".into())
        );
    }

    #[test]
    fn numbers_refuse_anything_but_plain_decimals() {
        assert_eq!(number("1,234,567.5", false), Some(1_234_567.5));
        assert_eq!(number("4.00E+03", false), Some(4000.0));
        assert_eq!(number("-0.5", false), Some(-0.5));
        for bad in [
            "", "-", ".", "1,23", "12,3456", "NaN", "1e", "1.2.3", "0x10", "1e999",
        ] {
            assert_eq!(number(bad, false), None, "{bad}");
        }
    }

    #[test]
    fn serials_before_march_1900_are_not_dates() {
        assert_eq!(serial_date(61.0), Some(ymd(1900, 3, 1)));
        assert_eq!(serial_date(12.0), None);
        assert_eq!(serial_time(0.999_999_9), Some(86_399));
    }
}

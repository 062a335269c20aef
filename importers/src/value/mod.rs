//! Reading one value out of a cell: ids, dates, times, weights, flags, geometry. Each
//! reader returns the value or the reason a person reads in the rejects list.
//!
//! Reasons follow one rule: a value of the right shape but out of range is shown as
//! written (`weight -400 g is not positive`, `date 31/02/2021 does not exist`); a value
//! of the wrong shape is quoted (`weight 'abc' is not a number`).
//!
//! Dates ([`dates`]), times of day ([`times`]) and numbers ([`numbers`]) are read from text in
//! modules of their own; this one reads the other values and holds the conventions they share.

mod dates;
mod numbers;
mod times;

pub(crate) use dates::{date, date_form, find_iso_week, monday_of, timestamp, week};
pub(crate) use times::{serial_time, time};

use crate::cell::Cell;
use crate::options::{UNIT_WORDS, WeightUnit};
use crate::records::Fruit;
use numbers::number;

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

/// Whole minutes, zero or more (an empty cell is none), at most a day's.
pub(crate) fn minutes(cell: &Cell, what: &str) -> Result<u32, String> {
    if matches!(cell, Cell::Empty) {
        return Ok(0);
    }
    let value = plain_number(cell, what)?;
    if value.fract() != 0.0 {
        Err(format!(
            "{what} '{}' is not a whole number of minutes",
            cell.display()
        ))
    } else if value < 0.0 {
        Err(format!("{what} {} min is negative", cell.display()))
    } else if value > 1440.0 {
        Err(format!(
            "{what} {} min is longer than a day",
            cell.display()
        ))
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

#[cfg(test)]
mod tests;

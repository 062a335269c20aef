//! How figures and instants are written for people, the same on every page and in the CLI's
//! text output: durations as `H:MM`, kilograms as typed, instants in UTC, dates as ISO.

use chrono::NaiveDate;

/// Seconds as `H:MM`, rounded to the minute (`never` when infinite): an execution time, an
/// ept, or a moment of a field plan counted from the start of picking.
pub fn hours(seconds: f64) -> String {
    if !seconds.is_finite() {
        return "never".into();
    }
    let minutes = (seconds / 60.0).round() as i64;
    format!("{}:{:02}", minutes / 60, minutes % 60)
}

/// A change of seconds as a signed `H:MM`: `+0:08`, `−0:08` (a minus sign), `±0:00`.
pub fn hours_change(delta_s: f64) -> String {
    if !delta_s.is_finite() {
        return String::new();
    }
    let minutes = (delta_s / 60.0).round() as i64;
    let sign = match minutes.signum() {
        1 => "+",
        -1 => "−",
        _ => "±",
    };
    let minutes = minutes.abs();
    format!("{sign}{}:{:02}", minutes / 60, minutes % 60)
}

/// Grams as kilograms the way a person types them: `2100`, `2100.5`.
pub fn kilograms(grams: u64) -> String {
    let kg = grams as f64 / 1000.0;
    let text = format!("{kg:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// A date as `YYYY-MM-DD` (surrounding blanks allowed).
pub fn parse_date(text: &str) -> Option<NaiveDate> {
    NaiveDate::parse_from_str(text.trim(), "%Y-%m-%d").ok()
}

/// A stored RFC 3339 instant as `2026-06-05 21:03 UTC`.
pub fn instant(text: &str) -> String {
    rfc3339_to(text, 16)
}

/// A stored RFC 3339 instant to the second, `2026-05-04 21:03:11 UTC`.
pub fn instant_s(text: &str) -> String {
    rfc3339_to(text, 19)
}

fn rfc3339_to(text: &str, length: usize) -> String {
    let text = text.replace('T', " ");
    match text.get(..length) {
        Some(cut) => format!("{cut} UTC"),
        None => text,
    }
}

/// Seconds since the Unix epoch as `2026-05-04 21:03 UTC`.
pub fn unix_instant(seconds: i64) -> String {
    chrono::DateTime::from_timestamp(seconds, 0).map_or_else(
        || seconds.to_string(),
        |time| time.format("%Y-%m-%d %H:%M UTC").to_string(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_show_hours_and_minutes() {
        assert_eq!(hours(0.0), "0:00");
        assert_eq!(hours(3_930.0), "1:06");
        assert_eq!(hours(28_192.0), "7:50");
        assert_eq!(hours(f64::INFINITY), "never");
        assert_eq!(hours_change(-480.0), "−0:08");
        assert_eq!(hours_change(20.0), "±0:00");
    }

    #[test]
    fn kilograms_drop_trailing_zeros() {
        assert_eq!(kilograms(2_100_000), "2100");
        assert_eq!(kilograms(2_100_500), "2100.5");
    }

    #[test]
    fn instants_are_written_in_utc() {
        assert_eq!(instant("2026-06-05T21:03:11Z"), "2026-06-05 21:03 UTC");
        assert_eq!(
            instant_s("2026-06-05T21:03:11.250Z"),
            "2026-06-05 21:03:11 UTC"
        );
        assert_eq!(unix_instant(0), "1970-01-01 00:00 UTC");
        assert_eq!(
            parse_date(" 2026-06-05 "),
            NaiveDate::from_ymd_opt(2026, 6, 5)
        );
        assert_eq!(parse_date("05/06/2026"), None);
    }
}

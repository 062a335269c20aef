//! Numbers as written in a file, and the runs of digits that dates and times are scanned in.

/// A run of one to nine ASCII digits: its value and length.
pub(super) fn digits(b: &[u8], i: &mut usize) -> Option<(u32, usize)> {
    let start = *i;
    while b.get(*i).is_some_and(u8::is_ascii_digit) {
        *i += 1;
    }
    let n = *i - start;
    (1..=9).contains(&n).then(|| (to_u32(&b[start..*i]), n))
}

/// The value of a run of ASCII digits.
pub(super) fn to_u32(digits: &[u8]) -> u32 {
    digits
        .iter()
        .fold(0, |acc, d| acc * 10 + u32::from(d - b'0'))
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

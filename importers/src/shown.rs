//! Text from a file as a message may repeat it: bounded, and with its control characters
//! written out, so that a 10 MB cell makes a short reply and log line, and a NUL (which
//! PostgreSQL's text cannot hold) never reaches a stored reject.

/// The most characters of a reject's reason or a file's problem repeated in a message.
pub const MESSAGE_CHARS: usize = 300;
/// The most characters of a rejected row kept as its raw text.
pub const RAW_CHARS: usize = 2000;

/// `text` with every control character but the tab written as its escape (`\u{0}`), cut
/// after `max_chars` characters with a note of how long it was.
pub fn shown(text: &str, max_chars: usize) -> String {
    let mut out = String::new();
    for (shown, c) in text.chars().enumerate() {
        if shown == max_chars {
            let total = text.chars().count();
            out.push_str(&format!("… (cut: {total} characters in all)"));
            return out;
        }
        if c.is_control() && c != '\t' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// The first control character of `text` that no value of a farm's file has (any but the
/// tab and the line breaks of a quoted CSV cell), if any.
pub fn control_character(text: &str) -> Option<char> {
    text.chars()
        .find(|c| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_text_is_cut_with_its_length_and_control_characters_are_written_out() {
        let cell = "9".repeat(10_000_000);
        let message = shown(&cell, MESSAGE_CHARS);
        assert!(message.len() < 400, "{}", message.len());
        assert!(
            message.ends_with("(cut: 10000000 characters in all)"),
            "{message}"
        );
        assert_eq!(shown("Ana\0Horvat\u{7}", 100), "Ana\\u{0}Horvat\\u{7}");
        assert_eq!(shown("tab\there", 100), "tab\there");
        assert_eq!(shown("short", 5), "short");
    }

    #[test]
    fn a_nul_or_bell_is_found_and_a_tab_or_line_break_is_not() {
        assert_eq!(control_character("Ana\0"), Some('\0'));
        assert_eq!(control_character("bell\u{7}"), Some('\u{7}'));
        assert_eq!(control_character("a\tb\r\nc"), None);
        assert_eq!(control_character("Łukasz"), None);
    }
}

//! The text encodings farm files come in, and decoding them to UTF-8 as they stream
//! (with `encoding_rs`, the WHATWG decoders browsers use).

use std::io::Read;

use crate::kind::UnknownName;

/// A text encoding of a CSV file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum TextEncoding {
    /// UTF-8, with or without a byte order mark.
    #[serde(rename = "UTF-8")]
    Utf8,
    /// UTF-16, little-endian ("Unicode text" from Excel on Windows).
    #[serde(rename = "UTF-16LE")]
    Utf16Le,
    /// UTF-16, big-endian.
    #[serde(rename = "UTF-16BE")]
    Utf16Be,
    /// Windows-1250: Central European (Polish, Czech, Slovak, Hungarian, Romanian, …).
    #[serde(rename = "Windows-1250")]
    Windows1250,
    /// Windows-1251: Cyrillic (Bulgarian, Ukrainian, Russian, …).
    #[serde(rename = "Windows-1251")]
    Windows1251,
    /// Windows-1252: Western European, what Excel on Windows writes as plain "CSV".
    #[serde(rename = "Windows-1252")]
    Windows1252,
    /// ISO-8859-2 (Latin-2): Central European on older systems.
    #[serde(rename = "ISO-8859-2")]
    Iso8859_2,
}

/// Names a person may type for each encoding, normalised (lower case, no `-`, `_` or spaces).
const NAMES: &[(&str, TextEncoding)] = &[
    ("utf8", TextEncoding::Utf8),
    ("utf16", TextEncoding::Utf16Le),
    ("utf16le", TextEncoding::Utf16Le),
    ("unicode", TextEncoding::Utf16Le),
    ("utf16be", TextEncoding::Utf16Be),
    ("windows1250", TextEncoding::Windows1250),
    ("cp1250", TextEncoding::Windows1250),
    ("1250", TextEncoding::Windows1250),
    ("windows1251", TextEncoding::Windows1251),
    ("cp1251", TextEncoding::Windows1251),
    ("1251", TextEncoding::Windows1251),
    ("windows1252", TextEncoding::Windows1252),
    ("cp1252", TextEncoding::Windows1252),
    ("1252", TextEncoding::Windows1252),
    ("iso88592", TextEncoding::Iso8859_2),
    ("latin2", TextEncoding::Iso8859_2),
];

impl TextEncoding {
    /// Every encoding, in the order a menu lists them.
    pub const ALL: [TextEncoding; 7] = [
        TextEncoding::Utf8,
        TextEncoding::Utf16Le,
        TextEncoding::Utf16Be,
        TextEncoding::Windows1250,
        TextEncoding::Windows1251,
        TextEncoding::Windows1252,
        TextEncoding::Iso8859_2,
    ];

    /// The encoding's usual name: `UTF-8`, `Windows-1250`, `ISO-8859-2`, ….
    pub fn as_str(self) -> &'static str {
        match self {
            TextEncoding::Utf8 => "UTF-8",
            TextEncoding::Utf16Le => "UTF-16LE",
            TextEncoding::Utf16Be => "UTF-16BE",
            TextEncoding::Windows1250 => "Windows-1250",
            TextEncoding::Windows1251 => "Windows-1251",
            TextEncoding::Windows1252 => "Windows-1252",
            TextEncoding::Iso8859_2 => "ISO-8859-2",
        }
    }

    /// Reads an encoding's name as a person types it, any case, with or without dashes:
    /// `utf-8`, `utf-16` (little-endian), `utf-16be`, `windows-1250`, `cp1250`, `1250`,
    /// `iso-8859-2`, `latin2`, ….
    pub fn parse(text: &str) -> Option<TextEncoding> {
        let word: String = text
            .chars()
            .filter(|c| !matches!(c, '-' | '_' | ' '))
            .map(|c| c.to_ascii_lowercase())
            .collect();
        NAMES
            .iter()
            .find(|(name, _)| *name == word)
            .map(|&(_, encoding)| encoding)
    }

    fn decoder(self) -> &'static encoding_rs::Encoding {
        match self {
            TextEncoding::Utf8 => encoding_rs::UTF_8,
            TextEncoding::Utf16Le => encoding_rs::UTF_16LE,
            TextEncoding::Utf16Be => encoding_rs::UTF_16BE,
            TextEncoding::Windows1250 => encoding_rs::WINDOWS_1250,
            TextEncoding::Windows1251 => encoding_rs::WINDOWS_1251,
            TextEncoding::Windows1252 => encoding_rs::WINDOWS_1252,
            TextEncoding::Iso8859_2 => encoding_rs::ISO_8859_2,
        }
    }
}

impl std::str::FromStr for TextEncoding {
    type Err = UnknownName;

    /// As [`TextEncoding::parse`], for command-line parsers.
    fn from_str(text: &str) -> Result<TextEncoding, UnknownName> {
        TextEncoding::parse(text).ok_or_else(|| UnknownName {
            what: "encoding",
            name: text.to_owned(),
            choices: "utf-8, utf-16, utf-16be, windows-1250, windows-1251, windows-1252 or iso-8859-2",
        })
    }
}

impl std::fmt::Display for TextEncoding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How the encoding of a text file was settled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EncodingSource {
    /// The file starts with a byte order mark, which wins over anything given.
    ByteOrderMark,
    /// The caller gave it ([`crate::ReadOptions::encoding`]).
    Given,
    /// The start of the file is valid UTF-8.
    ValidUtf8,
    /// The start of the file is not UTF-8 and no encoding was given: Windows-1252 is
    /// assumed, the commonest for such files. Names may be wrong; a report says so.
    Assumed,
}

/// The encoding a text file starts with, the length of its byte order mark, and how the
/// encoding was settled. A byte order mark wins; then `given`; then UTF-8 when `head` is
/// valid UTF-8 (or only cut off mid-character at its end); else Windows-1252, assumed.
pub(crate) fn settle(
    head: &[u8],
    given: Option<TextEncoding>,
) -> (TextEncoding, usize, EncodingSource) {
    if head.starts_with(&[0xEF, 0xBB, 0xBF]) {
        return (TextEncoding::Utf8, 3, EncodingSource::ByteOrderMark);
    }
    if head.starts_with(&[0xFF, 0xFE]) {
        return (TextEncoding::Utf16Le, 2, EncodingSource::ByteOrderMark);
    }
    if head.starts_with(&[0xFE, 0xFF]) {
        return (TextEncoding::Utf16Be, 2, EncodingSource::ByteOrderMark);
    }
    if let Some(given) = given {
        return (given, 0, EncodingSource::Given);
    }
    match std::str::from_utf8(head) {
        Ok(_) => (TextEncoding::Utf8, 0, EncodingSource::ValidUtf8),
        Err(error) if error.error_len().is_none() => {
            (TextEncoding::Utf8, 0, EncodingSource::ValidUtf8)
        }
        Err(_) => (TextEncoding::Windows1252, 0, EncodingSource::Assumed),
    }
}

/// Bytes in `encoding` read as UTF-8, decoded a chunk at a time; malformed input becomes
/// U+FFFD. The input starts after any byte order mark.
pub(crate) struct Decoded<R> {
    inner: R,
    decoder: encoding_rs::Decoder,
    input: Vec<u8>,
    output: Vec<u8>,
    /// The part of `output` not yet handed out.
    start: usize,
    end: usize,
    finished: bool,
}

impl<R: Read> Decoded<R> {
    pub(crate) fn new(inner: R, encoding: TextEncoding) -> Decoded<R> {
        Decoded {
            inner,
            decoder: encoding.decoder().new_decoder_without_bom_handling(),
            input: vec![0; 1 << 14],
            output: Vec::new(),
            start: 0,
            end: 0,
            finished: false,
        }
    }
}

impl<R: Read> Read for Decoded<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        // A chunk can decode to nothing (half a UTF-16 unit): read on until text or the end.
        while self.start == self.end && !self.finished {
            let read = self.inner.read(&mut self.input)?;
            self.finished = read == 0;
            let room = self
                .decoder
                .max_utf8_buffer_length(read)
                .ok_or_else(|| std::io::Error::other("text too long to decode"))?;
            self.output.resize(room, 0);
            let (_, _, written, _) =
                self.decoder
                    .decode_to_utf8(&self.input[..read], &mut self.output, self.finished);
            self.start = 0;
            self.end = written;
        }
        let n = buf.len().min(self.end - self.start);
        buf[..n].copy_from_slice(&self.output[self.start..self.start + n]);
        self.start += n;
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decode(bytes: &[u8], encoding: TextEncoding) -> String {
        let mut text = String::new();
        Decoded::new(bytes, encoding)
            .read_to_string(&mut text)
            .unwrap();
        text
    }

    #[test]
    fn each_encoding_decodes_its_own_letters() {
        assert_eq!(
            decode(b"Wi\x9cniewska", TextEncoding::Windows1250),
            "Wiśniewska"
        );
        assert_eq!(
            decode(b"Wi\xb6niewska", TextEncoding::Iso8859_2),
            "Wiśniewska"
        );
        assert_eq!(
            decode(b"\xc8\xe2\xe0\xed", TextEncoding::Windows1251),
            "Иван"
        );
        assert_eq!(decode(b"Jos\xe9 \x80", TextEncoding::Windows1252), "José €");
        let utf16: Vec<u8> = "Žofie".encode_utf16().flat_map(u16::to_be_bytes).collect();
        assert_eq!(decode(&utf16, TextEncoding::Utf16Be), "Žofie");
    }

    #[test]
    fn utf16_split_across_chunks_decodes_whole() {
        let text = "Łucja,".repeat(5000);
        let bytes: Vec<u8> = text.encode_utf16().flat_map(u16::to_le_bytes).collect();
        assert_eq!(decode(&bytes, TextEncoding::Utf16Le), text);
    }

    #[test]
    fn a_byte_order_mark_wins_and_bad_utf8_is_assumed_windows_1252() {
        let given = Some(TextEncoding::Windows1250);
        assert_eq!(
            settle(b"\xff\xfeW\0", given),
            (TextEncoding::Utf16Le, 2, EncodingSource::ByteOrderMark)
        );
        assert_eq!(
            settle(b"Jos\xe9,y", None),
            (TextEncoding::Windows1252, 0, EncodingSource::Assumed)
        );
        assert_eq!(
            settle("José".as_bytes(), None),
            (TextEncoding::Utf8, 0, EncodingSource::ValidUtf8)
        );
        assert_eq!(
            settle(b"Jos\xe9", given),
            (TextEncoding::Windows1250, 0, EncodingSource::Given)
        );
    }

    #[test]
    fn encoding_names_read_as_people_type_them() {
        assert_eq!(
            TextEncoding::parse("Windows-1250"),
            Some(TextEncoding::Windows1250)
        );
        assert_eq!(
            TextEncoding::parse("cp1251"),
            Some(TextEncoding::Windows1251)
        );
        assert_eq!(
            TextEncoding::parse("ISO-8859-2"),
            Some(TextEncoding::Iso8859_2)
        );
        assert_eq!(TextEncoding::parse("utf-16"), Some(TextEncoding::Utf16Le));
        assert_eq!(TextEncoding::parse("ebcdic"), None);
        for encoding in TextEncoding::ALL {
            assert_eq!(TextEncoding::parse(encoding.as_str()), Some(encoding));
        }
    }
}

//! The crew's languages: every message a page shows, from Fluent files (`locales/CODE/AREA.ftl`,
//! a folder per language, compiled in by `build.rs`), with each language's
//! plural rules (Fluent's, from CLDR: a Polish "2 zbieracze" is not a "5 zbieraczy"), its
//! decimal separator and its long date.
//!
//! A page takes a [`Lang`] and asks it for each message by key: `lang.t("log-in")`,
//! `lang.t1("team-of", "leader", name)`. Names and worker ids are arguments, never translated:
//! they stay as the farm wrote them. Askama escapes what a message returns, so a translation
//! cannot add markup; where a page bolds a value, the value is outside the message.
//!
//! Which language a person sees ([`Lang::negotiate`]): their own setting (the People page,
//! `harvest user add --language`), else the first language of their browser's
//! `Accept-Language` that we have (`pl-PL` finds `pl`), else English.
//!
//! A language's folder holds [`CREW`], everything a team leader sees, which every language
//! has whole; and, as they are translated, the manager's areas (`planning.ftl`,
//! `imports.ftl`, …), which only English has whole. A message a language lacks (a manager's
//! page, a farm's file in progress) is shown in English; `tests/i18n.rs` keeps the shipped
//! files complete.
//!
//! Times are the 24-hour `h:mm` of [`crate::format::hours`] in every language, as the
//! packhouse's scanners print them. Digits stay Latin in Nepali too (CLDR's default for `ne`
//! is Devanagari): the times and tray numbers on the page are the ones on the tickets and the
//! scanners, which are Latin.
//!
//! [`PSEUDO`] is a test language: English lengthened by 40 % with accents, for checking that
//! the pages still fit a phone when a translation runs long. It is never offered.

use std::borrow::Cow;
use std::sync::LazyLock;

use chrono::{Datelike, NaiveDate};
use fluent_bundle::concurrent::FluentBundle;
use fluent_bundle::{FluentArgs, FluentResource, FluentValue};
use unic_langid::LanguageIdentifier;

/// The message files as `(language code, [(area, text)])`, from `locales/CODE/AREA.ftl`
/// (see `build.rs`).
pub static FILES: &[(&str, &[(&str, &str)])] = include!(concat!(env!("OUT_DIR"), "/locales.rs"));

/// The area every language has whole: the team leader's pages, the printed sheets, the login
/// and password pages and the header every page shares.
pub const CREW: &str = "crew";

/// The language every other falls back to, and the pages' source language.
pub const ENGLISH: &str = "en";

/// The pseudo-locale's code (a private-use region, as pseudo-locales use).
pub const PSEUDO: &str = "en-XA";

/// The keys this module asks for by itself (the rest are asked for by the pages, as
/// `lang.t("key")`, `lang.t1("key", …)` or `lang.msg("key")`; `tests/i18n.rs` finds them).
pub const OWN_KEYS: &[&str] = &[
    "language-name",
    "decimal-separator",
    "date",
    "weekday-1",
    "weekday-2",
    "weekday-3",
    "weekday-4",
    "weekday-5",
    "weekday-6",
    "weekday-7",
    "month-1",
    "month-2",
    "month-3",
    "month-4",
    "month-5",
    "month-6",
    "month-7",
    "month-8",
    "month-9",
    "month-10",
    "month-11",
    "month-12",
];

/// The most entries of an `Accept-Language` header looked at.
const MOST_ACCEPTED: usize = 16;

/// One language: its messages and what its file says about it.
pub struct Language {
    code: &'static str,
    bundle: FluentBundle<FluentResource>,
    /// Its own name for itself (`language-name`), as the switcher offers it.
    name: String,
    /// `decimal-separator`: `.` or `,`.
    decimal: String,
    /// Offered in the switcher and the People page (not the pseudo-locale).
    offered: bool,
}

static LANGUAGES: LazyLock<Vec<Language>> = LazyLock::new(|| {
    let mut languages: Vec<Language> = FILES
        .iter()
        .map(|(code, text)| language(code, text, true))
        .collect();
    // English first: the default and the fallback; then the rest by code (build.rs sorts).
    languages.sort_by_key(|l| l.code != ENGLISH);
    let english = FILES
        .iter()
        .find(|(code, _)| *code == ENGLISH)
        .expect("locales/en/");
    let mut pseudo = language(PSEUDO, english.1, false);
    pseudo.bundle.set_transform(Some(pseudo_text));
    pseudo.name = "Ƥşèèũũđố".to_owned();
    languages.push(pseudo);
    languages
});

/// Builds a language from its files; a file that does not parse, or defines a message
/// another of its files has, stops the program, naming it (the files are compiled in, and
/// `tests/i18n.rs` parses every one).
fn language(code: &'static str, files: &[(&str, &str)], offered: bool) -> Language {
    let id: LanguageIdentifier = code
        .parse()
        .unwrap_or_else(|e| panic!("locales/{code}/: {code} is not a language tag: {e}"));
    let mut bundle = FluentBundle::new_concurrent(vec![id]);
    // The pages are HTML with `lang` set: no invisible isolation marks around names.
    bundle.set_use_isolating(false);
    for (area, text) in files {
        let resource = FluentResource::try_new((*text).to_owned()).unwrap_or_else(|(_, errors)| {
            panic!("locales/{code}/{area}.ftl does not parse: {errors:?}")
        });
        bundle
            .add_resource(resource)
            .unwrap_or_else(|errors| panic!("locales/{code}/{area}.ftl: {errors:?}"));
    }
    let meta = |key: &str| {
        plain(&bundle, key).unwrap_or_else(|| panic!("locales/{code}/{CREW}.ftl has no {key}"))
    };
    Language {
        code,
        name: meta("language-name"),
        decimal: meta("decimal-separator"),
        offered,
        bundle,
    }
}

fn plain(bundle: &FluentBundle<FluentResource>, key: &str) -> Option<String> {
    let pattern = bundle.get_message(key)?.value()?;
    let mut errors = Vec::new();
    Some(
        bundle
            .format_pattern(pattern, None, &mut errors)
            .into_owned(),
    )
}

/// A language as a page uses it: cheap to copy, shared by every request.
#[derive(Clone, Copy)]
pub struct Lang(&'static Language);

impl std::fmt::Debug for Lang {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Lang({})", self.0.code)
    }
}

impl PartialEq for Lang {
    fn eq(&self, other: &Lang) -> bool {
        self.0.code == other.0.code
    }
}

impl Eq for Lang {}

impl Default for Lang {
    fn default() -> Lang {
        Lang::english()
    }
}

impl Lang {
    /// English.
    pub fn english() -> Lang {
        Lang(&LANGUAGES[0])
    }

    /// The languages a person may choose, English first.
    pub fn offered() -> impl Iterator<Item = Lang> {
        LANGUAGES.iter().filter(|l| l.offered).map(Lang)
    }

    /// The language of `tag` (any case; `pl-PL` finds `pl` when there is no `pl-PL`), if we
    /// have it. The pseudo-locale is found only by its exact code.
    pub fn find(tag: &str) -> Option<Lang> {
        let tag = tag.trim();
        if tag.is_empty() || tag.len() > 35 {
            return None;
        }
        let exact = LANGUAGES.iter().find(|l| l.code.eq_ignore_ascii_case(tag));
        let primary = tag.split(['-', '_']).next().unwrap_or(tag);
        exact
            .or_else(|| {
                LANGUAGES
                    .iter()
                    .filter(|l| l.offered)
                    .find(|l| l.code.eq_ignore_ascii_case(primary))
            })
            .map(Lang)
    }

    /// The language a person sees: their `setting`, else the first of `accept_language` (an
    /// HTTP `Accept-Language` header, by its weights) that we have, else English.
    pub fn negotiate(setting: Option<&str>, accept_language: Option<&str>) -> Lang {
        setting
            .and_then(Lang::find)
            .or_else(|| accept_language.and_then(Lang::accepted))
            .unwrap_or_else(Lang::english)
    }

    /// The best language of an `Accept-Language` header that we have.
    fn accepted(header: &str) -> Option<Lang> {
        let mut wanted: Vec<(&str, f32)> = header
            .split(',')
            .take(MOST_ACCEPTED)
            .filter_map(|entry| {
                let mut parts = entry.split(';');
                let tag = parts.next()?.trim();
                let weight = parts
                    .find_map(|p| p.trim().strip_prefix("q="))
                    .map_or(Some(1.0), |q| q.trim().parse::<f32>().ok())?;
                (weight > 0.0 && tag != "*").then_some((tag, weight))
            })
            .collect();
        // Stable: among equal weights the header's order stands.
        wanted.sort_by(|a, b| b.1.total_cmp(&a.1));
        wanted.into_iter().find_map(|(tag, _)| Lang::find(tag))
    }

    /// Its code, as the page's `lang` and the setting store it (`en`, `ru`, …).
    pub fn code(&self) -> &'static str {
        self.0.code
    }

    /// Its own name for itself ("Русский").
    pub fn name(&self) -> &str {
        &self.0.name
    }

    /// The message `key`.
    pub fn t(&self, key: &str) -> String {
        self.format(key, None)
    }

    /// The message `key` with one argument.
    pub fn t1<'a>(&self, key: &'a str, name: &'a str, value: impl Arg<'a>) -> String {
        self.msg(key).arg(name, value).to_string()
    }

    /// The message `key`, to be given arguments: `lang.msg("plan-pickup").arg("tray", 3)`;
    /// it is formatted when shown.
    pub fn msg<'a>(&self, key: &'a str) -> Message<'a> {
        Message {
            lang: *self,
            key,
            args: FluentArgs::new(),
        }
    }

    /// The message `key` with `args`, from English when this language lacks it; the key
    /// itself when English lacks it too (a test keeps that from shipping).
    pub fn format(&self, key: &str, args: Option<&FluentArgs>) -> String {
        let english = &LANGUAGES[0];
        for language in [self.0, english] {
            if let Some(pattern) = language.bundle.get_message(key).and_then(|m| m.value()) {
                let mut errors = Vec::new();
                let text = language.bundle.format_pattern(pattern, args, &mut errors);
                return text.into_owned();
            }
        }
        key.to_owned()
    }

    /// The errors formatting `key` with `args` gives (a missing argument, an unknown
    /// reference), for the tests of the files.
    pub fn errors(&self, key: &str, args: Option<&FluentArgs>) -> Vec<String> {
        let Some(pattern) = self.0.bundle.get_message(key).and_then(|m| m.value()) else {
            return vec![format!("{key} is missing")];
        };
        let mut errors = Vec::new();
        self.0.bundle.format_pattern(pattern, args, &mut errors);
        errors.iter().map(ToString::to_string).collect()
    }

    /// `x` with `decimals` digits after this language's decimal separator: `12.5`, `12,5`.
    pub fn number(&self, x: impl std::borrow::Borrow<f64>, decimals: usize) -> String {
        let x = *x.borrow();
        let text = format!("{x:.decimals$}");
        if self.0.decimal == "." {
            text
        } else {
            text.replace('.', &self.0.decimal)
        }
    }

    /// A date as this language writes it in full: "Saturday 6 June 2026".
    pub fn date(&self, date: impl std::borrow::Borrow<NaiveDate>) -> String {
        let date = *date.borrow();
        let mut args = FluentArgs::new();
        let weekday = self.t(&format!("weekday-{}", date.weekday().number_from_monday()));
        let month = self.t(&format!("month-{}", date.month()));
        args.set("weekday", weekday);
        args.set("day", date.day().to_string());
        args.set("month", month);
        args.set("year", date.year().to_string());
        self.format("date", Some(&args))
    }
}

/// A message with its arguments, formatted in its language when shown.
pub struct Message<'a> {
    lang: Lang,
    key: &'a str,
    args: FluentArgs<'a>,
}

impl<'a> Message<'a> {
    /// The message with the argument `name` set to `value`.
    pub fn arg(mut self, name: &'a str, value: impl Arg<'a>) -> Self {
        self.args.set(name, value.value());
        self
    }
}

impl std::fmt::Display for Message<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.lang.format(self.key, Some(&self.args)))
    }
}

/// What a message's argument can be: text (a name, an id, a time) or a number (a count,
/// which selects the plural form). References are taken as the templates pass them.
pub trait Arg<'a> {
    /// The argument as Fluent takes it.
    fn value(self) -> FluentValue<'a>;
}

impl<'a> Arg<'a> for &'a str {
    fn value(self) -> FluentValue<'a> {
        FluentValue::from(self)
    }
}

impl<'a> Arg<'a> for &'a String {
    fn value(self) -> FluentValue<'a> {
        FluentValue::from(self.as_str())
    }
}

impl<'a> Arg<'a> for String {
    fn value(self) -> FluentValue<'a> {
        FluentValue::from(self)
    }
}

macro_rules! number_arg {
    ($($t:ty),*) => {$(
        impl<'a> Arg<'a> for $t {
            fn value(self) -> FluentValue<'a> {
                FluentValue::from(self)
            }
        }
        impl<'a> Arg<'a> for &$t {
            fn value(self) -> FluentValue<'a> {
                FluentValue::from(*self)
            }
        }
    )*};
}

number_arg!(i32, i64, u32, u64, usize);

/// The message keys a Fluent file defines (not its terms), in order.
pub fn keys_of(text: &str) -> Vec<String> {
    let resource = match FluentResource::try_new(text.to_owned()) {
        Ok(resource) | Err((resource, _)) => resource,
    };
    resource
        .entries()
        .filter_map(|entry| match entry {
            fluent_syntax::ast::Entry::Message(message) => Some(message),
            _ => None,
        })
        .map(|message| message.id.name.to_owned())
        .collect()
}

/// The pseudo-locale's text: every letter accented, every word 40 % longer (rounded up) by
/// doubling its vowels, or its last letter when it has too few.
fn pseudo_text(text: &str) -> Cow<'_, str> {
    let mut out = String::with_capacity(text.len() * 2);
    for (i, word) in text.split(' ').enumerate() {
        if i > 0 {
            out.push(' ');
        }
        let letters = word.chars().filter(char::is_ascii_alphabetic).count();
        let mut extra = (letters * 2).div_ceil(5);
        let mut last = None;
        for c in word.chars() {
            let accented = accent(c);
            out.push(accented);
            if extra > 0 && "aeiouAEIOU".contains(c) {
                out.push(accented);
                extra -= 1;
            }
            if c.is_ascii_alphabetic() {
                last = Some(accented);
            }
        }
        if let Some(last) = last {
            out.extend(std::iter::repeat_n(last, extra));
        }
    }
    Cow::Owned(out)
}

fn accent(c: char) -> char {
    const PLAIN: &str = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
    const ACCENTED: &str = "àƀçđèƒĝĥìĵķĺɱñòƥʠŕšţùʋŵẋýžÀƁÇĐÈƑĜĤÌĴĶĹṀÑÒƤɊŔŠŢÙṼŴẊÝŽ";
    PLAIN
        .chars()
        .position(|p| p == c)
        .and_then(|i| ACCENTED.chars().nth(i))
        .unwrap_or(c)
}

#[cfg(test)]
mod tests;

//! The message files against the code that uses them: every key a template or the code asks
//! for is in every language's file, no file has a key nobody asks for, and every message
//! formats in every language with the arguments the English one takes.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use fluent_bundle::{FluentArgs, FluentValue};
use harvest::i18n::{self, ENGLISH, FILES, Lang, OWN_KEYS};

/// The keys asked for in `text`: `.t("key"`, `.t1("key"` and `.msg("key"`.
fn asked_in(text: &str, keys: &mut BTreeMap<String, String>, file: &str) {
    for call in [".t(\"", ".t1(\"", ".msg(\""] {
        for (at, _) in text.match_indices(call) {
            let rest = &text[at + call.len()..];
            let key: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
                .collect();
            if rest[key.len()..].starts_with('"') && !key.is_empty() {
                keys.entry(key).or_insert_with(|| file.to_owned());
            }
        }
    }
}

fn walk(dir: &Path, ext: &str, found: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("a folder") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            walk(&path, ext, found);
        } else if path.extension().is_some_and(|e| e == ext) {
            found.push(path);
        }
    }
}

/// Every key asked for, with a file that asks for it.
fn asked_keys() -> BTreeMap<String, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(&root.join("templates"), "html", &mut files);
    walk(&root.join("src"), "rs", &mut files);
    let mut keys = BTreeMap::new();
    for file in files {
        let name = file
            .strip_prefix(root)
            .unwrap_or(&file)
            .display()
            .to_string();
        if name.ends_with("tests.rs") || name.contains("/tests/") {
            continue;
        }
        let text = std::fs::read_to_string(&file).expect("a source file");
        // Code only: a doc comment's example asks for nothing.
        let code: String = text
            .lines()
            .filter(|line| !line.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n");
        asked_in(&code, &mut keys, &name);
    }
    for key in OWN_KEYS {
        keys.insert((*key).to_owned(), "src/i18n/mod.rs".to_owned());
    }
    keys
}

fn file_keys(code: &str) -> BTreeSet<String> {
    let (_, text) = FILES.iter().find(|(c, _)| *c == code).expect("a file");
    i18n::keys_of(text).into_iter().collect()
}

#[test]
fn every_key_asked_for_is_in_every_language_and_no_file_has_a_key_nobody_asks_for() {
    let asked = asked_keys();
    assert!(
        asked.len() > 100,
        "the scan found the pages' keys: {}",
        asked.len()
    );
    let english = file_keys(ENGLISH);
    let missing: Vec<String> = asked
        .iter()
        .filter(|(key, _)| !english.contains(*key))
        .map(|(key, file)| format!("{key} (asked for in {file})"))
        .collect();
    assert!(missing.is_empty(), "not in locales/en.ftl: {missing:#?}");
    let unused: Vec<&String> = english.iter().filter(|k| !asked.contains_key(*k)).collect();
    assert!(
        unused.is_empty(),
        "in locales/en.ftl but asked for nowhere: {unused:?}"
    );
    for (code, text) in FILES {
        let keys = file_keys(code);
        let lacking: Vec<&String> = english.difference(&keys).collect();
        let extra: Vec<&String> = keys.difference(&english).collect();
        assert!(lacking.is_empty(), "locales/{code}.ftl lacks {lacking:?}");
        assert!(
            extra.is_empty(),
            "locales/{code}.ftl has keys English lacks: {extra:?}"
        );
        assert_eq!(
            i18n::keys_of(text).len(),
            keys.len(),
            "locales/{code}.ftl defines a key twice"
        );
    }
}

/// The variables (`$name`) a message of `text` uses, by key.
fn variables(text: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut by_key: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut key = String::new();
    for line in text.lines().filter(|line| !line.starts_with('#')) {
        if let Some((name, _)) = line.split_once(" =")
            && !line.starts_with([' ', '#', '*', '['])
        {
            key = name.trim().to_owned();
            by_key.entry(key.clone()).or_default();
        }
        for (at, _) in line.match_indices('$') {
            let name: String = line[at + 1..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == '_')
                .collect();
            by_key.entry(key.clone()).or_default().insert(name);
        }
    }
    by_key
}

#[test]
fn every_message_formats_in_every_language_with_the_english_messages_arguments() {
    let english = variables(
        FILES
            .iter()
            .find(|(c, _)| *c == ENGLISH)
            .expect("English")
            .1,
    );
    let numeric = ["count", "runners", "pickers", "tray", "row", "more"];
    for (code, text) in FILES {
        let lang = Lang::find(code).expect("the file's language");
        for (key, used) in variables(text) {
            let allowed = &english[&key];
            let strangers: Vec<&String> = used.difference(allowed).collect();
            assert!(
                strangers.is_empty(),
                "locales/{code}.ftl {key} uses {strangers:?}, which the page does not give"
            );
            for n in [0, 1, 2, 5, 22] {
                let mut args = FluentArgs::new();
                for name in allowed {
                    if numeric.contains(&name.as_str()) {
                        args.set(name.as_str(), FluentValue::from(n));
                    } else {
                        args.set(name.as_str(), FluentValue::from("X"));
                    }
                }
                let errors = lang.errors(&key, Some(&args));
                assert!(
                    errors.is_empty(),
                    "locales/{code}.ftl {key} with {n}: {errors:?}"
                );
                let shown = lang.format(&key, Some(&args));
                assert!(
                    !shown.trim().is_empty(),
                    "locales/{code}.ftl {key} is empty"
                );
            }
        }
    }
}

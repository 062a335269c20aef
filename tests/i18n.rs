//! The message files against the code that uses them: every key a template or the code asks
//! for is in English, every key the crew's pages ask for is in every language's `crew.ftl`,
//! each area a language has holds English's keys of it, no file has a key nobody asks for,
//! and every message formats in every language with the arguments the English one takes.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use fluent_bundle::{FluentArgs, FluentValue};
use harvest::i18n::{self, CREW, ENGLISH, FILES, Lang, OWN_KEYS};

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

/// The templates of the manager's pages: English only for now, so their keys may stay in
/// English's own areas (`locales/en/plan.ftl`, …). Every other page is the crew's: its keys
/// must be in `crew.ftl`, which every language has whole.
const MANAGER_PAGES: &[&str] = &[
    "templates/overview.html",
    "templates/imports.html",
    "templates/import.html",
    "templates/_import_report.html",
    "templates/_import_history.html",
    "templates/_rejects.html",
    "templates/workers.html",
    "templates/worker.html",
    "templates/_worker.html",
    "templates/people.html",
    "templates/_audit.html",
    "templates/settings.html",
    "templates/plan_form.html",
    "templates/plan_pick.html",
    "templates/plan_show.html",
    "templates/_plan_move_options.html",
    "templates/today.html",
    "templates/day_after.html",
    "templates/review.html",
    "templates/_review_result.html",
    "templates/fleet.html",
    "templates/_fleet_result.html",
    "templates/pay.html",
];

/// A language's message files: area, text.
fn areas(code: &str) -> &'static [(&'static str, &'static str)] {
    FILES
        .iter()
        .find(|(c, _)| *c == code)
        .map(|(_, files)| *files)
        .expect("a language")
}

/// A language's keys, each with its area.
fn keys_by_area(code: &str) -> BTreeMap<String, String> {
    let mut keys = BTreeMap::new();
    for (area, text) in areas(code) {
        for key in i18n::keys_of(text) {
            let twice = keys.insert(key.clone(), (*area).to_owned());
            assert!(twice.is_none(), "locales/{code}/ defines {key} twice");
        }
    }
    keys
}

#[test]
fn every_key_asked_for_is_in_every_language_and_no_file_has_a_key_nobody_asks_for() {
    let asked = asked_keys();
    assert!(
        asked.len() > 100,
        "the scan found the pages' keys: {}",
        asked.len()
    );
    let english = keys_by_area(ENGLISH);
    let missing: Vec<String> = asked
        .iter()
        .filter(|(key, _)| !english.contains_key(*key))
        .map(|(key, file)| format!("{key} (asked for in {file})"))
        .collect();
    assert!(missing.is_empty(), "not in locales/en/: {missing:#?}");
    let unused: Vec<&String> = english.keys().filter(|k| !asked.contains_key(*k)).collect();
    assert!(
        unused.is_empty(),
        "in locales/en/ but asked for nowhere: {unused:?}"
    );
    let not_crew: Vec<String> = asked
        .iter()
        .filter(|(key, file)| !MANAGER_PAGES.contains(&file.as_str()) && english[*key] != CREW)
        .map(|(key, file)| format!("{key} (asked for in {file}, in {}.ftl)", english[key]))
        .collect();
    assert!(
        not_crew.is_empty(),
        "the crew's pages ask for keys outside locales/en/{CREW}.ftl: {not_crew:#?}"
    );
    for (code, files) in FILES {
        assert!(
            files.iter().any(|(area, _)| *area == CREW),
            "locales/{code}/ has no {CREW}.ftl"
        );
        let keys = keys_by_area(code);
        for (area, _) in *files {
            let theirs: BTreeSet<&String> = keys
                .iter()
                .filter(|(_, a)| *a == area)
                .map(|(k, _)| k)
                .collect();
            let ours: BTreeSet<&String> = english
                .iter()
                .filter(|(_, a)| *a == area)
                .map(|(k, _)| k)
                .collect();
            assert!(
                !ours.is_empty(),
                "locales/{code}/{area}.ftl is an area English lacks"
            );
            let lacking: Vec<&&String> = ours.difference(&theirs).collect();
            let extra: Vec<&&String> = theirs.difference(&ours).collect();
            assert!(
                lacking.is_empty(),
                "locales/{code}/{area}.ftl lacks {lacking:?}"
            );
            assert!(
                extra.is_empty(),
                "locales/{code}/{area}.ftl has keys English's lacks: {extra:?}"
            );
        }
    }
}

/// The variables (`$name`) each message of a language uses, by key.
fn variables(code: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut by_key: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut key = String::new();
    let lines = areas(code).iter().flat_map(|(_, text)| text.lines());
    for line in lines.filter(|line| !line.starts_with('#')) {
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
    let english = variables(ENGLISH);
    let numeric = ["count", "runners", "pickers", "tray", "row", "more"];
    for (code, _) in FILES {
        let lang = Lang::find(code).expect("the folder's language");
        for (key, used) in variables(code) {
            let allowed = &english[&key];
            let strangers: Vec<&String> = used.difference(allowed).collect();
            assert!(
                strangers.is_empty(),
                "locales/{code}/ {key} uses {strangers:?}, which the page does not give"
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
                    "locales/{code}/ {key} with {n}: {errors:?}"
                );
                let shown = lang.format(&key, Some(&args));
                assert!(!shown.trim().is_empty(), "locales/{code}/ {key} is empty");
            }
        }
    }
}

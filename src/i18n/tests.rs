use super::*;

fn lang(code: &str) -> Lang {
    Lang::find(code).unwrap_or_else(|| panic!("no language {code}"))
}

#[test]
fn every_language_file_is_offered_english_first_and_the_pseudo_locale_is_not() {
    let offered: Vec<&str> = Lang::offered().map(|l| l.code()).collect();
    assert_eq!(offered[0], ENGLISH);
    for code in ["ru", "uk", "ro", "bg", "pl", "ne", "es"] {
        assert!(offered.contains(&code), "{code} in {offered:?}");
    }
    assert_eq!(offered.len(), FILES.len());
    assert!(!offered.contains(&PSEUDO));
    assert_eq!(lang(PSEUDO).code(), PSEUDO, "found by its exact code");
    assert_eq!(lang("ru").name(), "Русский");
}

#[test]
fn a_setting_wins_then_the_browser_by_weight_then_english() {
    let of = |setting, accept| Lang::negotiate(setting, accept).code();
    assert_eq!(of(Some("ru"), Some("pl")), "ru");
    assert_eq!(of(None, Some("pl")), "pl");
    assert_eq!(
        of(None, Some("pl-PL,pl;q=0.9,en;q=0.8")),
        "pl",
        "a region finds its language"
    );
    assert_eq!(
        of(None, Some("de-DE,de;q=0.9,es;q=0.5")),
        "es",
        "the first we have"
    );
    assert_eq!(
        of(None, Some("en;q=0.1, uk;q=0.9")),
        "uk",
        "by weight, not by order"
    );
    assert_eq!(
        of(None, Some("fr, *;q=0.5")),
        "en",
        "an unknown language falls back to English"
    );
    assert_eq!(of(None, Some("ru;q=0")), "en", "q=0 means not wanted");
    assert_eq!(
        of(None, Some("ru;q=zzz")),
        "en",
        "a weight that does not parse is skipped"
    );
    assert_eq!(
        of(Some("xx"), Some("bg")),
        "bg",
        "a setting we do not have is passed over"
    );
    assert_eq!(of(None, None), "en");
    assert_eq!(of(None, Some("en-XA")), PSEUDO);
    assert_eq!(of(None, Some("en-GB")), "en");
    let long = "x".repeat(10_000);
    assert_eq!(of(None, Some(&long)), "en");
}

#[test]
fn plural_forms_follow_each_language() {
    // The field plan's line names its pickers: "(…; 1 runner, 2 pickers)".
    let pickers = |code: &str, n: usize| {
        let line = lang(code)
            .msg("plan-with-split")
            .arg("start", "7:00")
            .arg("field", "F1");
        let line = line.arg("runners", 1).arg("pickers", n).to_string();
        let (_, pickers) = line.rsplit_once(", ").expect("runners, then pickers");
        pickers.trim_end_matches(['.', ')', '।']).to_owned()
    };
    assert_eq!(pickers("en", 1), "1 picker");
    assert_eq!(pickers("en", 2), "2 pickers");
    // Polish: 2–4 and 22–24 take one form, 5–21 and 25–31 another.
    assert_eq!(pickers("pl", 1), "1 zbieracz");
    assert_eq!(pickers("pl", 2), "2 zbieracze");
    assert_eq!(pickers("pl", 5), "5 zbieraczy");
    assert_eq!(pickers("pl", 12), "12 zbieraczy");
    assert_eq!(pickers("pl", 22), "22 zbieracze");
    // Russian: 1 and 21 one form, 2–4 another, 5–20 a third.
    assert_eq!(pickers("ru", 1), "1 сборщик");
    assert_eq!(pickers("ru", 3), "3 сборщика");
    assert_eq!(pickers("ru", 11), "11 сборщиков");
    assert_eq!(pickers("ru", 21), "21 сборщик");
    assert_eq!(pickers("uk", 2), "2 збирачі");
    assert_eq!(pickers("uk", 5), "5 збирачів");
    // Romanian: from 20 the noun takes "de".
    assert_eq!(pickers("ro", 5), "5 culegători");
    assert_eq!(pickers("ro", 20), "20 de culegători");
    assert_eq!(pickers("bg", 2), "2 берачи");
    assert_eq!(pickers("es", 1), "1 recolector");
}

#[test]
fn numbers_take_each_languages_decimal_separator_and_dates_its_words() {
    assert_eq!(lang("en").number(12.25, 1), "12.2");
    assert_eq!(lang("ru").number(12.25, 1), "12,2");
    assert_eq!(lang("pl").number(7.0, 2), "7,00");
    assert_eq!(lang("ne").number(3.5, 1), "3.5");
    let day = NaiveDate::from_ymd_opt(2026, 6, 6).expect("a date");
    assert_eq!(lang("en").date(day), "Saturday 6 June 2026");
    assert_eq!(lang("ru").date(day), "суббота, 6 июня 2026 г.");
    assert_eq!(lang("pl").date(day), "sobota, 6 czerwca 2026");
    assert_eq!(lang("es").date(day), "sábado, 6 de junio de 2026");
}

#[test]
fn names_are_arguments_kept_as_written_and_not_isolated() {
    let text = lang("ru").t1("team-of", "leader", "Gabriela Wiśniewska");
    assert_eq!(text, "Бригада: Gabriela Wiśniewska");
    assert!(
        !text.contains('\u{2068}'),
        "no bidi isolation marks in HTML"
    );
}

#[test]
fn a_message_missing_from_a_language_is_shown_in_english_and_an_unknown_key_as_itself() {
    // Russian has the crew's area whole but not the manager's: those come in English.
    assert_eq!(lang("ru").t("overview-heading"), "The season at a glance");
    assert_eq!(
        lang("pl").t1("overview-rejects-waiting", "count", 2),
        "2 rejected rows waiting",
        "with English's plural rules"
    );
    assert_ne!(lang("ru").t("log-in"), Lang::english().t("log-in"));
    assert_eq!(lang("ru").t("no-such-key"), "no-such-key");
    assert_eq!(
        Lang::english()
            .msg("plan-pickup")
            .arg("picker", "Ana")
            .arg("tray", 3)
            .arg("row", 7)
            .to_string(),
        "Ana tray 3 · row 7"
    );
}

#[test]
fn the_pseudo_locale_lengthens_words_by_forty_percent_with_accents_but_keeps_arguments() {
    let pseudo = lang(PSEUDO);
    let english = Lang::english().t("plan-pickers-heading");
    let text = pseudo.t("plan-pickers-heading");
    assert!(
        text.chars().count() * 10 >= english.chars().count() * 13,
        "{text}"
    );
    assert!(
        !text.chars().any(|c| c.is_ascii_alphabetic()),
        "every letter accented: {text}"
    );
    assert_eq!(
        text.split(' ').count(),
        english.split(' ').count(),
        "no word is split or joined"
    );
    let named = pseudo.t1("team-of", "leader", "Andrei Brown");
    assert!(
        named.ends_with("Andrei Brown"),
        "a name is not pseudo-translated: {named}"
    );
}

//! Turns on the PostgreSQL variants of the database tests when `TEST_DATABASE_URL` is set;
//! without it they are compiled as ignored (and reported as such), never as passes. Lists
//! the message files `locales/CODE/*.ftl` for `crate::i18n`, so that a language is added by
//! adding its folder.

use std::fmt::Write as _;

fn main() {
    println!("cargo::rerun-if-changed=migrations");
    println!("cargo::rerun-if-changed=locales");
    // locales/CODE/AREA.ftl: a folder per language, a file per area of the product.
    let mut languages: Vec<_> = std::fs::read_dir("locales")
        .expect("the folder locales/ of message files")
        .map(|entry| entry.expect("a folder of locales/").path())
        .filter(|path| path.is_dir())
        .collect();
    languages.sort();
    let mut list = String::from("&[\n");
    for folder in languages {
        let code = folder
            .file_name()
            .and_then(|s| s.to_str())
            .expect("a UTF-8 folder name");
        let mut files: Vec<_> = std::fs::read_dir(&folder)
            .expect("a language's folder")
            .map(|entry| entry.expect("a message file").path())
            .filter(|path| path.extension().is_some_and(|ext| ext == "ftl"))
            .collect();
        files.sort();
        writeln!(list, "    ({code:?}, &[").expect("a string");
        for path in files {
            let area = path
                .file_stem()
                .and_then(|s| s.to_str())
                .expect("a UTF-8 file name");
            let full = std::fs::canonicalize(&path).expect("a message file's path");
            writeln!(
                list,
                "        ({area:?}, include_str!({:?})),",
                full.display().to_string()
            )
            .expect("a string");
        }
        list.push_str("    ]),\n");
    }
    list.push(']');
    let out =
        std::path::Path::new(&std::env::var_os("OUT_DIR").expect("OUT_DIR")).join("locales.rs");
    std::fs::write(out, list).expect("OUT_DIR/locales.rs");
    println!("cargo::rerun-if-env-changed=TEST_DATABASE_URL");
    println!("cargo::rustc-check-cfg=cfg(postgres_tests)");
    if std::env::var_os("TEST_DATABASE_URL").is_some_and(|url| !url.is_empty()) {
        println!("cargo::rustc-cfg=postgres_tests");
    }
}

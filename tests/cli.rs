//! The command line as a person meets it: help everywhere.

use crate::util::{harvest, harvest_bin};

const COMMANDS: [&str; 15] = [
    "demo",
    "serve",
    "import",
    "model",
    "plan",
    "evaluate",
    "simulate",
    "status",
    "robots",
    "sample-data",
    "user",
    "export",
    "backup",
    "restore",
    "pay",
];

#[test]
fn help_lists_every_planned_command() {
    let output = std::process::Command::new(harvest_bin())
        .arg("--help")
        .output()
        .expect("run harvest --help");
    assert!(output.status.success());
    let help = String::from_utf8(output.stdout).expect("UTF-8 help");
    for command in COMMANDS {
        assert!(
            help.lines()
                .any(|line| line.trim_start().starts_with(command)),
            "`harvest --help` does not list {command}:\n{help}"
        );
    }
}

#[test]
fn every_command_has_its_own_help() {
    for command in COMMANDS {
        let output = std::process::Command::new(harvest_bin())
            .args([command, "--help"])
            .output()
            .expect("run harvest COMMAND --help");
        assert!(output.status.success(), "`harvest {command} --help` failed");
        let help = String::from_utf8_lossy(&output.stdout);
        assert!(
            help.contains(&format!("Usage: harvest {command}")),
            "`harvest {command} --help` shows no usage line:\n{help}"
        );
    }
}

#[test]
fn an_unknown_database_url_is_refused_in_one_line() {
    let output = harvest(
        "mysql://localhost/farm",
        &["serve", "--bind", "127.0.0.1:0"],
    );
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("unsupported database URL"), "{stderr}");
}

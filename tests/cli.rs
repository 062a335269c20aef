//! The command line as a person meets it: help everywhere.

use crate::util::{harvest, harvest_bin};

const COMMANDS: [&str; 16] = [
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
    "today",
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

#[test]
fn harvest_robots_simulates_the_crew_it_reports_and_refuses_each_mistake_with_its_reason() {
    let url = "sqlite::memory:";
    let robots = |extra: &[&str]| {
        let mut args = vec!["robots", "--scenario", "peng-2021"];
        args.extend_from_slice(extra);
        if !extra.contains(&"--runs") {
            args.extend(["--runs", "1"]);
        }
        harvest(url, &args)
    };
    // 150 pickers on the block's 100 furrows: all 150 pick (50 start in the upper halves).
    let big = robots(&["--policy", "manual", "--pickers", "150", "--json"]);
    assert!(
        big.status.success(),
        "{}",
        String::from_utf8_lossy(&big.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&big.stdout).expect("JSON");
    assert_eq!(doc["results"][0]["pickers"], 150);
    // The fill ratio from 0, as the thesis sweeps it.
    let from_zero = robots(&["--policy", "srpt", "--robots", "4", "--fr", "0", "--json"]);
    assert!(
        from_zero.status.success(),
        "{}",
        String::from_utf8_lossy(&from_zero.stderr)
    );
    for (extra, said) in [
        (
            &["--pickers", "201"][..],
            "a crew of 201 pickers on a block of 100 furrows",
        ),
        (
            &["--robots", "0,4"][..],
            "--robots 0: a harvest without robots is --policy manual",
        ),
        (
            &["--runs", "0"][..],
            "--runs must be from 1 to 100000, not 0",
        ),
        (
            &["--policy", "msa", "--robots", "4", "--location-noise=-1"][..],
            "the location noise must be a number of 0 or more, not -1",
        ),
        (
            &["--fr", "1.2"][..],
            "the fill ratio must be from 0 to 1, not 1.2",
        ),
    ] {
        let output = robots(extra);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{extra:?}: {stderr}");
        assert!(stderr.contains(said), "{extra:?}: {stderr}");
    }
}

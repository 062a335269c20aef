//! The integration tests, in one binary (ripgrep style): the command line, both database
//! backends and the HTTP server, each against real parts.

mod util;

mod architecture;
mod auth;
mod backup;
mod browser;
mod browser_jobs;
mod browser_languages;
mod browser_print;
mod browser_today;
mod cli;
mod db;
mod faults;
mod field_days;
mod hardening;
mod i18n;
mod import_command;
mod imports;
mod jobs;
mod languages;
mod migrations;
mod page_cache;
mod people;
mod plan_pages;
mod planning;
mod planning_opt;
mod sample_data;
mod serving;
mod settings;
mod simulate;
mod team;
mod timesheets;
mod today;
mod transport;
mod two_servers;
mod web;
mod web_imports;
mod web_pages;
mod worker_model;

//! Harvest planner: tomorrow's picking teams, runner splits and robot transport for
//! soft-fruit farms, from the farm's own tray check-ins.
//!
//! The domain modules ([`workforce`], [`planning`], [`pay`], [`sample_data`]) and the crates
//! `importers` and `sim` take plain data and return plain data; [`db`], [`web`] and [`cli`]
//! are the thin layers around them. ARCHITECTURE.md has the map.

pub mod charts;
pub mod cli;
pub mod day_after;
pub mod db;
pub mod error;
pub mod export;
pub mod format;
pub mod i18n;
pub mod import;
pub mod jobs;
pub mod pay;
pub mod payroll;
pub mod planner;
pub mod planning;
pub mod sample_data;
pub mod season;
pub mod team;
pub mod today;
pub mod web;
pub mod workforce;

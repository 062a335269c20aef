//! Integration tests of the simulator, one binary (modules by subject).

mod api;
mod edges;
mod field;
mod invariants;
mod jps;
mod mechanisms;
mod robots;
mod robots_reproduce;
mod robots_schedule;
mod shapes;
mod util;

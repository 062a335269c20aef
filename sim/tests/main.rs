//! Integration tests of the simulator, one binary (modules by subject).

mod api;
mod edges;
mod field;
mod invariants;
mod jps;
mod mechanisms;
mod shapes;
mod util;

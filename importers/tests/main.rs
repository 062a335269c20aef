//! Integration tests of the importers: every file format, header and value form, bad row
//! and bad file, and a property test that random input never panics.

mod bad_files;
mod csv_files;
mod fuzz;
mod kinds;
mod read_as;
mod timesheets;
mod util;
mod workbooks;

//! Where rows come from: delimited text, streamed, or a workbook sheet.

pub(crate) mod csv;
pub(crate) mod sheet;
pub(crate) mod unpacked;

//! Crop-transport robots (Seyyedhasani et al. 2020 §3–4; Peng 2021 Ch. 2–3): a furrow model
//! of pickers and tray-transport robots, and the robots' schedulers.
//!
//! Unlike the auction simulator's grid, this is the papers' furrow model: a straight segment on
//! the headland plus one inside the furrow (Manhattan travel).

pub mod schedule;

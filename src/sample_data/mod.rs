//! A synthetic but realistic season of farm files, deterministic for a seed
//! (`harvest sample-data`).
//!
//! [`generate`] turns [`SeasonParams`] into a [`Season`] in memory (pure: no I/O);
//! [`write_season`] writes it as the files a farm sends (field map, nightly check-in
//! exports, a few weeks of check-ins as XLSX, evening yield sheets, weekly worker lists,
//! time clock exports, and the last day's morning push of the check-ins scanned by 10:00)
//! plus a `truth/` folder with the latent values behind them.
//!
//! The model, and the choices where the papers are silent:
//! - **Farm.** Crops tabletop and ground strawberries, raspberries, blackberries and
//!   cherries (shares 30/20/25/12.5/12.5 % of fields); each field one crop and one owning
//!   team leader; leaders are dealt crops so most own one crop. Strawberry crews work in one
//!   system (tabletop or ground), so a worker's strawberry speed is one number.
//! - **Workers.** Latent speed per fruit, log-normal around the crop's median (tabletop
//!   5.0, ground 3.3, raspberry 2.4, blackberry 2.1, cherry 3.4 g/s) with a general skill
//!   (σ 0.25) shared across fruits and a fruit part (σ 0.15). A worker picks their home
//!   leader's and second leader's crops, and each other fruit with probability 0.3 (never
//!   observed: the farm does not send them there); the rest they never pick. 80 % start on
//!   day one, the rest join on a Monday in the first 70 % of the season; 8 % leave.
//! - **Speeds in the records.** The latent speed is the long-run rate at which a worker's
//!   check-ins accumulate while picking — walking trays to the station included, as the
//!   picker carries on picking. A worker's speed on a day is the latent speed times a
//!   mean-1 factor exp(N(−σ²/2, σ)), σ 0.12; each tray's time spreads mean-1 (σ 0.1); the
//!   scan is 1–4 min (uniform) after the tray is full. There are no breaks, so the paper's
//!   estimate (§3.1: weight after the first check-in ÷ time from first to last, averaged
//!   over dates) is unbiased except on days a team moves between two fields of one fruit:
//!   the 2–4 min walk between them counts as picking time and biases that day's speed low
//!   by walks ÷ shift. Measured with seed 1: median error −0.5 % on the default season
//!   (17 % of team-days have two fields or more), −1.2 % on 600 workers × 40 fields
//!   (80 % do).
//! - **Crop.** Each field ripens fruit daily following its crop's seasonal shape (mean 1
//!   over the season), farm-wide weather (σ 0.15) and field noise (σ 0.1), sized so that a
//!   leader's home team has about six hours' work on a mean day; unpicked ripe fruit loses
//!   20 % a day.
//! - **Evening before.** The manager estimates each field log-normally around the truth
//!   (median +3 %, σ 0.18; written to the nearest 5 kg) and plans each leader's fields: a
//!   field is due 2–3 picking days after its last pick (blackberries 2–4, cherries 3–4);
//!   the team takes every due field, most overdue first, while it has under 1.2 days' work,
//!   one due tomorrow if it would otherwise have under 0.6 of a day, and the nearest to due
//!   when none is: one to three fields per team, and fields are not picked every day.
//! - **Weekly list** (sent the weekend before): everyone employed at the week's start or
//!   arriving in it; 3 % of worker-weeks on holiday (unavailable). Leavers stay on the list
//!   until the next one, so they show up as missing.
//! - **Day.** Each expected worker fails to turn up with their own no-show rate (2–12 %).
//!   Teams form by habit: everyone goes to their home leader, except 5 % lent to their
//!   second leader (35 % when the home team has under half the work per picker). A team
//!   starts 05:50–06:20, picks its fields in order, each until its actual ripe yield is
//!   picked (the last tray part-full), and walks to the next; nobody picks after 20:00.
//!   Trays are nominally 4,000 g: σ 100 g plus each picker's habit (σ 50 g), clipped to
//!   3,600–4,500 g.

mod farm;
mod generate;
mod names;
mod params;
mod picking;
mod season;
mod write;

#[cfg(test)]
mod tests;

pub use farm::{Crop, Field, Growing, Worker};
pub use generate::{generate, generate_with_progress};
pub use params::{ParamsError, SeasonParams};
pub use season::{Attendance, Day, FieldDay, Season, Team, TrayScan, WeeklyList};
pub use write::{
    FileKind, MORNING_PUSH_UNTIL_S, WriteError, WriteSummary, WrittenFile, file_count, write_season,
};

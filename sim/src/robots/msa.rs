//! One MSA decision (Peng Ch. 3 §2–4): sample M scenarios of the open requests from their
//! predictions, solve each by SRLPT with rejection and combine them by consensus
//! ([`super::schedule::msa`]).

use rand::Rng;

use super::block::{Block, Place};
use super::crew::Distribution;
use super::policy::MsaSettings;
use super::schedule::{self, Job, ScenarioJob};

/// An open request as the stochastic scheduler sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpenRequest {
    /// The request's id.
    pub id: usize,
    /// The believed mean time until the tray is full, s from now: the load cells' biased
    /// prediction combined with the picker's fill-time estimate
    /// ([`super::FillEstimate::remaining_belief`]).
    pub mean_fill_s: f64,
    /// The standard deviation of that belief, s (σ_e when the estimate adds nothing).
    pub sd_fill_s: f64,
    /// Where the picker is now (the furrow and depth the tray fills along).
    pub picker_at: Place,
    /// The picker's picking speed, m/s (the GPS-estimated v_y).
    pub pick_speed_m_per_s: f64,
}

/// The travel and tray constants of a decision.
#[derive(Clone, Copy, Debug)]
pub struct MsaContext<'a> {
    /// The block.
    pub block: &'a Block,
    /// The active station of each section (index by [`super::Section::index`]).
    pub stations: [Place; 2],
    /// Robot speed on the headland, m/s.
    pub headland_speed_m_per_s: f64,
    /// Robot speed in the furrows, m/s.
    pub furrow_speed_m_per_s: f64,
    /// The pickers' estimated self-transport walking speed, m/s (Eq. 23's v_p).
    pub self_speed_m_per_s: f64,
    /// Δt_L, s.
    pub load_s: f64,
    /// Δt_UL, s.
    pub unload_s: f64,
}

/// The consensus serving order of one decision: each scenario draws every request's fill time
/// from its belief N(`mean_fill_s`, `sd_fill_s`) cut at 0 (the tray is not full yet; redrawn
/// as [`Distribution::Normal`] does) and its full-tray point from the picker's speed plus
/// U(±l) along the furrow; a robot would wait `safety_m` short of that point and drive the
/// rest once the tray is full; a picker carrying the tray walks there and back and stops
/// Δt_UL at the station (Eq. 23); a point nearer than `safety_m` to the furrow's end is
/// rejected. Requests the consensus rejects are left out.
pub fn msa_decision(
    ctx: &MsaContext<'_>,
    requests: &[OpenRequest],
    available_s: &[f64],
    m: &MsaSettings,
    rng: &mut impl Rng,
) -> Vec<usize> {
    let (l, ul) = (ctx.load_s, ctx.unload_s);
    let scenarios: Vec<Vec<ScenarioJob>> = (0..m.scenarios)
        .map(|_| {
            requests
                .iter()
                .map(|req| {
                    let fill_s = Distribution::Normal {
                        mean: req.mean_fill_s,
                        sd: req.sd_fill_s,
                        min: 0.0,
                        max: f64::INFINITY,
                    }
                    .sample(rng);
                    let noise = if m.location_noise_m > 0.0 {
                        rng.gen_range(-m.location_noise_m..=m.location_noise_m)
                    } else {
                        0.0
                    };
                    let depth = req.picker_at.depth_m - req.pick_speed_m_per_s * fill_s + noise;
                    let mut fill_place = req.picker_at;
                    fill_place.depth_m = depth.max(0.0);
                    let station = ctx.stations[fill_place.section.index()];
                    let mut wait_place = fill_place;
                    wait_place.depth_m = (depth - m.safety_m).max(0.0);
                    // Out to the waiting point, then the last stretch once the tray is full.
                    let u = ctx
                        .block
                        .route(station, wait_place)
                        .duration_s(ctx.headland_speed_m_per_s, ctx.furrow_speed_m_per_s)
                        + (fill_place.depth_m - wait_place.depth_m) / ctx.furrow_speed_m_per_s;
                    let walk_m = ctx.block.route(fill_place, station).length_m();
                    ScenarioJob {
                        job: Job {
                            id: req.id,
                            release_s: (fill_s - u).max(0.0),
                            processing_s: 2.0 * u + l + ul,
                        },
                        full_s: fill_s,
                        resume_delay_s: u + l,
                        self_transport_s: 2.0 * walk_m / ctx.self_speed_m_per_s + ul,
                        near_row_end: depth < m.safety_m,
                    }
                })
                .collect()
        })
        .collect();
    schedule::msa(&scenarios, available_s).order
}

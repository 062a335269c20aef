//! One harvest of a block by a crew, with or without carriers: the coupled picker and robot
//! automata (Peng Ch. 3 Tables 8–9, containing Ch. 2 Tables 1–2 and Seyyedhasani Tables 1–3)
//! stepped at Δt (Seyyedhasani §4.3.1: a global clock in 0.5 s steps).
//!
//! Continuous state (Seyyedhasani Eq. 4–7): while picking, a picker's depth falls by v^p · Δt
//! per step (Eq. 4–5 along the furrow), the tray's fill W = picking time / Δt_pick rises by
//! Δt / Δt_pick (Eq. 6, weight as a fraction of the tray) and the time in state by Δt (Eq. 7).
//! Walking and driving advance the distance along a [`Route`] by speed · Δt, part by part (the
//! headland at its speed, furrows at theirs). A transition happens at the first step its
//! condition holds; what overshoots that step is not carried over, as in the papers' stepped
//! simulators.
//!
//! Rules the papers leave open, chosen here:
//! - Pickers start at t = 0 at the split line of the first N furrows of the lower section,
//!   with empty trays. After a furrow a picker takes the nearest open furrow of the section
//!   (by |Δy|, ties to the lower index); when the lower section has none, the nearest of the
//!   upper one, walking along the lower headland and up the harvested half (§4.2.2: "the
//!   whole crew transitions to the other section").
//! - The active station of a section is the one nearest the mean y of the furrows taken in it
//!   (Block::active_station), fixed when a trip starts; idle robots are wherever the active
//!   station is (the papers move the stations and robots with the crew; the move is not
//!   simulated).
//! - Non-productive time of a tray runs from the instant it is full to the instant the picker
//!   picks again with an empty tray (or, for the last tray, stops). A relocation with a partly
//!   full tray, or with an empty tray after an exchange at a furrow's end, belongs to the next
//!   tray's productive time (Peng Ch. 2 §6.1). A manual picker whose furrow is finished walks
//!   from the station straight to the next furrow; that walk is non-productive (Seyyedhasani
//!   Eq. 9 counts states 1–3 and 7–8).
//! - A tray partly full when the block is finished is not counted.
//! - Each collection station is a line served by one worker, shared by pickers carrying
//!   their trays and robots ([`station`]): a tray's time at the station is its wait in the
//!   line plus its service (a picker's drawn Δt_iq service part, a robot's Δt_UL). Before,
//!   a picker's Δt_iq was drawn whole and robots never queued (Peng Ch. 2 §2 assumes "very few
//!   – if any – robots arrive together"), so a larger crew never waited longer.
//! - The scheduler runs when a robot is available and, since its last run, a request entered
//!   or a robot came back (Peng Ch. 2 §5.2 names the first; without the second a robot that
//!   returns after the last run would stand idle beside open requests). A due dispatch goes to
//!   any available robot: robots are identical.
//!
//! The run is one [`World`] stepped at Δt: its pickers' automaton is in [`picker`], its robots'
//! in [`robot`], the scheduling and dispatch of requests in [`scheduling`], the stations'
//! lines in [`station`].

mod picker;
mod robot;
mod scheduling;
mod station;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::block::{Block, Place, Route, Section};
use super::crew::{Harvest, TrayDraw};
use super::estimate::FillEstimate;
use super::policy::{Carriers, RunSetup};
use crate::error::SimError;

/// The simulated time after which a run is declared stalled (a guard; a block takes hours).
const TIME_LIMIT_S: f64 = 7.0 * 24.0 * 3600.0;

/// How a full tray reached the station.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum CarriedBy {
    /// The picker walked it there.
    Picker,
    /// A robot or runner took it.
    Carrier,
}

/// One full tray as it happened.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrayRecord {
    /// The picker's index in the crew.
    pub picker: usize,
    /// When the picker started it empty, s.
    pub started_s: f64,
    /// When it was full, s.
    pub full_s: f64,
    /// When the picker picked again with an empty tray (or stopped), s.
    pub resumed_s: f64,
    /// Time the picker waited for a carrier (0 when carrying it), s.
    pub wait_s: f64,
    /// Time the picker carrying it waited in the station's line before its service (0 when a
    /// carrier took it), s.
    pub station_wait_s: f64,
    /// Who carried it.
    pub carried_by: CarriedBy,
    /// Carried by the picker although a carrier policy was in force (a rejected request).
    pub rejected: bool,
    /// Manhattan distance from the active station to where it filled (Peng's D_i), m.
    pub distance_m: f64,
}

impl TrayRecord {
    /// Δt_ef: productive time (picking and relocating), s.
    pub fn productive_s(&self) -> f64 {
        self.full_s - self.started_s
    }

    /// Δt_fe: non-productive time, s.
    pub fn nonproductive_s(&self) -> f64 {
        self.resumed_s - self.full_s
    }
}

/// What one run produced.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunOutcome {
    /// Every full tray, in the order the pickers picked again.
    pub trays: Vec<TrayRecord>,
    /// When the last picker stopped and the last full tray was at the station, s.
    pub block_time_s: f64,
    /// Pickers who picked (the crew less its runners).
    pub pickers: usize,
    /// Branch and bound's decisions (none under the other policies), and how many of them
    /// searched to the end, so that their schedule is proven optimal; the others stopped at
    /// the node limit with the best schedule found.
    pub searches: Searches,
}

/// How many branch-and-bound decisions a run made, and how many were proven optimal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Searches {
    /// Decisions made by branch and bound.
    pub decisions: u64,
    /// Of those, the ones that searched to the end.
    pub proven: u64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FurrowState {
    Open,
    Taken,
    Done,
}

/// A route being travelled: its three parts, their speeds, and how far along it is.
#[derive(Clone, Copy, Debug)]
struct Leg {
    parts_m: [f64; 3],
    speeds: [f64; 3],
    part: usize,
    along_m: f64,
}

impl Leg {
    fn new(route: Route, headland_speed: f64, furrow_speed: f64) -> Self {
        Self {
            parts_m: [route.furrow_out_m, route.headland_m, route.furrow_in_m],
            speeds: [furrow_speed, headland_speed, furrow_speed],
            part: 0,
            along_m: 0.0,
        }
    }

    /// Advances by one step; true when arrived.
    fn advance(&mut self, mut dt: f64) -> bool {
        while self.part < 3 {
            let left = self.parts_m[self.part] - self.along_m;
            let can = self.speeds[self.part] * dt;
            if can < left {
                self.along_m += can;
                return false;
            }
            dt -= left / self.speeds[self.part];
            self.part += 1;
            self.along_m = 0.0;
        }
        true
    }

    fn remaining_s(&self) -> f64 {
        (self.part..3)
            .map(|i| {
                let done = if i == self.part { self.along_m } else { 0.0 };
                (self.parts_m[i] - done) / self.speeds[i]
            })
            .sum()
    }
}

/// Picker states of Peng Table 8 (headland and furrow parts of a walk are one state with its
/// route; `phase` is in the leg).
#[derive(Clone, Copy, Debug)]
enum PickerMode {
    /// Picking.
    Picking,
    /// Walk-Partly-Full-Tray-Headland/Furrow, or Walk-Empty-Tray-Headland/Furrow after an
    /// exchange at a furrow's end: to `place`'s split line.
    Relocating(Leg),
    /// Waiting-For-Robot.
    WaitingForRobot,
    /// Exchange-Trays (timed by the robot).
    Exchanging,
    /// Transport-Full-Tray-Furrow/Headland, to this station.
    CarryingFull { leg: Leg, station: Place },
    /// Idle-In-Queue: the wait in the station's line and the service still to come.
    IdleInQueue { left_s: f64 },
    /// Empty-Tray-Back-Headland/Furrow (to the fill point or to a new furrow).
    EmptyTrayBack(Leg),
    /// Stop.
    Stopped,
}

#[derive(Clone, Copy, Debug)]
struct Picker {
    mode: PickerMode,
    /// Where picking goes on: the current furrow and depth (while walking, the destination).
    spot: Place,
    tray: usize,
    picked_s: f64,
    tray_started_s: f64,
    full_s: f64,
    distance_m: f64,
    /// The furrow in which this tray's request was last considered.
    asked_in: Option<(Section, usize)>,
    request: Option<usize>,
    rejected: bool,
    /// This tray's wait in the station's line.
    station_wait_s: f64,
}

/// Robot states of Peng Table 9.
#[derive(Clone, Copy, Debug)]
enum RobotMode {
    /// Available (at the active station with an empty tray).
    Available,
    /// Transp-Empty-Tray-to-Dispatch-Location.
    ToDispatch { leg: Leg, request: usize },
    /// Wait-At-Dispatch-Location.
    WaitAtDispatch { request: usize },
    /// Drive-To-Full-Tray-Location.
    DriveToTray { leg: Leg, request: usize },
    /// Exchange-Trays.
    Exchanging { left_s: f64, request: usize },
    /// Transp-Full-Tray-Back, to this station.
    FullTrayBack { leg: Leg, station: Place },
    /// Empty-Tray-Back.
    EmptyTrayBack(Leg),
    /// Idle-In-Queue: the wait in the station's line and the unloading (Δt_UL) still to come.
    IdleInQueue { left_s: f64 },
}

#[derive(Clone, Copy, Debug)]
struct Robot {
    mode: RobotMode,
    /// Where it stands or last stopped in a furrow.
    at: Place,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum RequestState {
    Open,
    Dispatched,
    Closed,
}

/// A tray-transport request: the picker, the predicted fill instant and place (exact for the
/// deterministic policies; for MSA the belief combining the load cells' biased prediction and
/// the picker's fill-time estimate, [`FillEstimate::remaining_belief`]).
#[derive(Clone, Copy, Debug)]
struct Request {
    picker: usize,
    fill_at_s: f64,
    /// MSA: the standard deviation of the belief about the fill instant (0 for the
    /// deterministic policies).
    fill_sd_s: f64,
    place: Place,
    state: RequestState,
}

/// One run in progress: the block and the crew's draws, the furrows, pickers, robots and
/// requests, the trays recorded so far and the clock.
struct World<'a> {
    block: &'a Block,
    draws: &'a [Vec<TrayDraw>],
    setup: RunSetup,
    headland_speed: f64,
    furrow_speed: f64,
    /// The crew's mean walking speed: runners' speed and the MSA's self-transport estimate.
    mean_walk_speed: f64,
    mean_pick_s: f64,
    /// MSA's running estimate of each picker's fill time.
    fill: Vec<FillEstimate>,
    furrows: [Vec<FurrowState>; 2],
    pickers: Vec<Picker>,
    robots: Vec<Robot>,
    requests: Vec<Request>,
    /// Due dispatches: (request, instant), earliest first.
    table: Vec<(usize, f64)>,
    dirty: bool,
    trays: Vec<TrayRecord>,
    stations: station::Stations,
    last_event_s: f64,
    rng: ChaCha8Rng,
    t: f64,
    searches: Searches,
}

/// Harvests `block` with the first `harvest.pickers() − runners` pickers of `harvest` under
/// `setup`; `seed` drives the stochastic policy's scenario sampling only (the harvest itself
/// is all in `harvest`).
pub fn run(
    block: &Block,
    harvest: &Harvest,
    setup: &RunSetup,
    seed: u64,
) -> Result<RunOutcome, SimError> {
    block.validate()?;
    setup.validate(harvest.pickers())?;
    let crew = harvest.pickers() - setup.carriers.runners();
    if crew == 0 || harvest.trays.iter().any(|t| t.is_empty()) {
        return Err(SimError::InvalidTeam("no pickers or no trays drawn".into()));
    }
    if harvest.fill_priors.len() != harvest.pickers() {
        return Err(SimError::InvalidTeam(format!(
            "{} fill-time priors for {} pickers",
            harvest.fill_priors.len(),
            harvest.pickers()
        )));
    }
    for prior in &harvest.fill_priors {
        prior.validate("fill_prior")?;
    }
    let all: Vec<&TrayDraw> = harvest.trays.iter().flatten().collect();
    let mean_walk_speed = all.iter().map(|d| d.walk_speed_m_per_s).sum::<f64>() / all.len() as f64;
    let mean_pick_s = all.iter().map(|d| d.pick_s).sum::<f64>() / all.len() as f64;
    let (headland_speed, furrow_speed, carriers) = match setup.carriers {
        Carriers::None => (1.0, 1.0, 0),
        Carriers::Robots {
            count,
            headland_speed_m_per_s,
            furrow_speed_m_per_s,
        } => (headland_speed_m_per_s, furrow_speed_m_per_s, count),
        Carriers::Runners { count } => (mean_walk_speed, mean_walk_speed, count),
    };
    let mut furrows = [
        vec![FurrowState::Open; block.furrows],
        vec![FurrowState::Open; block.furrows],
    ];
    // One picker a furrow half: the lower halves first, then (a crew larger than the block's
    // furrows) the upper halves, as two pickers share a row from either end.
    if crew > 2 * block.furrows {
        return Err(SimError::InvalidTeam(format!(
            "a crew of {crew} pickers on a block of {} furrows: at most two a furrow, one in each half",
            block.furrows
        )));
    }
    let pickers = (0..crew)
        .map(|p| {
            let (section, furrow) = if p < block.furrows {
                (Section::Lower, p)
            } else {
                (Section::Upper, p - block.furrows)
            };
            furrows[section.index()][furrow] = FurrowState::Taken;
            Picker {
                mode: PickerMode::Picking,
                spot: block.place(section, furrow, block.split_depth_m()),
                tray: 0,
                picked_s: 0.0,
                tray_started_s: 0.0,
                full_s: 0.0,
                distance_m: 0.0,
                asked_in: None,
                request: None,
                rejected: false,
                station_wait_s: 0.0,
            }
        })
        .collect();
    let station = block.active_station(Section::Lower, 0.0);
    let mut world = World {
        block,
        draws: &harvest.trays,
        setup: *setup,
        headland_speed,
        furrow_speed,
        mean_walk_speed,
        mean_pick_s,
        fill: harvest.fill_priors[..crew]
            .iter()
            .map(|&prior| FillEstimate::new(prior))
            .collect(),
        furrows,
        pickers,
        robots: vec![
            Robot {
                mode: RobotMode::Available,
                at: station,
            };
            carriers
        ],
        requests: Vec::new(),
        table: Vec::new(),
        dirty: false,
        trays: Vec::new(),
        stations: station::Stations::new(block),
        last_event_s: 0.0,
        rng: ChaCha8Rng::seed_from_u64(seed),
        t: 0.0,
        searches: Searches::default(),
    };
    world.simulate()?;
    let pickers = world.pickers.len();
    Ok(RunOutcome {
        trays: world.trays,
        block_time_s: world.last_event_s,
        pickers,
        searches: world.searches,
    })
}

impl World<'_> {
    fn simulate(&mut self) -> Result<(), SimError> {
        let dt = self.setup.step_s;
        loop {
            self.t += dt;
            for r in 0..self.robots.len() {
                self.step_robot(r);
            }
            for p in 0..self.pickers.len() {
                self.step_picker(p)?;
            }
            // A tray that filled this step meets a robot already waiting for it this step.
            for r in 0..self.robots.len() {
                self.meet(r);
            }
            self.schedule()?;
            self.dispatch();
            let pickers_done = self
                .pickers
                .iter()
                .all(|p| matches!(p.mode, PickerMode::Stopped));
            let robots_done = self
                .robots
                .iter()
                .all(|r| matches!(r.mode, RobotMode::Available));
            if pickers_done && robots_done {
                return Ok(());
            }
            if self.t > TIME_LIMIT_S {
                return Err(SimError::Stalled(self.t));
            }
        }
    }

    fn draw(&self, p: usize) -> Result<TrayDraw, SimError> {
        self.draws[p]
            .get(self.pickers[p].tray)
            .copied()
            .ok_or_else(|| {
                SimError::InvalidTeam(format!(
                    "picker {p} used up the {} trays drawn for them",
                    self.draws[p].len()
                ))
            })
    }

    /// The active station of `section`: nearest the mean y of the furrows taken in it (or,
    /// when none is, in the other section).
    fn station(&self, section: Section) -> Place {
        let mean = |s: usize| {
            let ys: Vec<f64> = (0..self.block.furrows)
                .filter(|&f| self.furrows[s][f] == FurrowState::Taken)
                .map(|f| self.block.furrow_y_m(f))
                .collect();
            (!ys.is_empty()).then(|| ys.iter().sum::<f64>() / ys.len() as f64)
        };
        let y = mean(section.index())
            .or_else(|| mean(1 - section.index()))
            .unwrap_or(0.0);
        self.block.active_station(section, y)
    }

    fn walk_leg(&self, from: Place, to: Place, speed: f64) -> Leg {
        Leg::new(self.block.route(from, to), speed, speed)
    }

    fn carrier_leg(&self, from: Place, to: Place) -> Leg {
        Leg::new(
            self.block.route(from, to),
            self.headland_speed,
            self.furrow_speed,
        )
    }

    fn carrier_time_s(&self, from: Place, to: Place) -> f64 {
        self.block
            .route(from, to)
            .duration_s(self.headland_speed, self.furrow_speed)
    }

    /// Takes the nearest open furrow for a picker at `from` (the current section first).
    fn take_furrow(&mut self, from: Place) -> Option<Place> {
        let sections = match from.section {
            Section::Lower => [Section::Lower, Section::Upper],
            Section::Upper => [Section::Upper, Section::Upper],
        };
        for section in sections {
            let s = section.index();
            let best = (0..self.block.furrows)
                .filter(|&f| self.furrows[s][f] == FurrowState::Open)
                .min_by(|&a, &b| {
                    let da = (self.block.furrow_y_m(a) - from.y_m).abs();
                    let db = (self.block.furrow_y_m(b) - from.y_m).abs();
                    da.total_cmp(&db).then(a.cmp(&b))
                });
            if let Some(f) = best {
                self.furrows[s][f] = FurrowState::Taken;
                return Some(self.block.place(section, f, self.block.split_depth_m()));
            }
        }
        None
    }

    fn finish_furrow(&mut self, spot: Place) {
        if let Some(f) = spot.furrow {
            self.furrows[spot.section.index()][f] = FurrowState::Done;
        }
    }

    fn close_request(&mut self, p: usize) {
        if let Some(id) = self.pickers[p].request.take() {
            self.requests[id].state = RequestState::Closed;
            self.table.retain(|(r, _)| *r != id);
        }
    }
}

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
//! - Robots unload one at a time in Δt_UL with no queue (Peng Ch. 2 §2 assumes very few arrive
//!   together).
//! - The scheduler runs when a robot is available and, since its last run, a request entered
//!   or a robot came back (Peng Ch. 2 §5.2 names the first; without the second a robot that
//!   returns after the last run would stand idle beside open requests). A due dispatch goes to
//!   any available robot: robots are identical.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::block::{Block, Place, Route, Section};
use super::crew::{Harvest, TrayDraw};
use super::msa::{MsaContext, OpenRequest, msa_decision};
use super::policy::{Carriers, MsaSettings, Policy, RunSetup, Solver};
use super::schedule::{self, Job};
use crate::error::SimError;

/// Nodes the branch-and-bound solver may visit per decision before it settles for the best
/// schedule found (it starts from SRPT-CONVERT's): with many open requests at a low fill ratio
/// the exact search would not end in a simulation's lifetime.
const BAB_NODE_LIMIT: u64 = 200_000;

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
    /// Transport-Full-Tray-Furrow/Headland.
    CarryingFull(Leg),
    /// Idle-In-Queue.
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
    /// Transp-Full-Tray-Back.
    FullTrayBack(Leg),
    /// Empty-Tray-Back.
    EmptyTrayBack(Leg),
    /// Idle-In-Queue (unloading, Δt_UL).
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
/// deterministic policies, the biased mean for MSA).
#[derive(Clone, Copy, Debug)]
struct Request {
    picker: usize,
    fill_at_s: f64,
    place: Place,
    state: RequestState,
}

struct World<'a> {
    block: &'a Block,
    draws: &'a [Vec<TrayDraw>],
    setup: RunSetup,
    headland_speed: f64,
    furrow_speed: f64,
    /// The crew's mean walking speed: runners' speed and the MSA's self-transport estimate.
    mean_walk_speed: f64,
    mean_pick_s: f64,
    furrows: [Vec<FurrowState>; 2],
    pickers: Vec<Picker>,
    robots: Vec<Robot>,
    requests: Vec<Request>,
    /// Due dispatches: (request, instant), earliest first.
    table: Vec<(usize, f64)>,
    dirty: bool,
    trays: Vec<TrayRecord>,
    last_event_s: f64,
    rng: ChaCha8Rng,
    t: f64,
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
    let pickers = (0..crew.min(block.furrows))
        .map(|p| {
            furrows[0][p] = FurrowState::Taken;
            Picker {
                mode: PickerMode::Picking,
                spot: block.place(Section::Lower, p, block.split_depth_m()),
                tray: 0,
                picked_s: 0.0,
                tray_started_s: 0.0,
                full_s: 0.0,
                distance_m: 0.0,
                asked_in: None,
                request: None,
                rejected: false,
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
        last_event_s: 0.0,
        rng: ChaCha8Rng::seed_from_u64(seed),
        t: 0.0,
    };
    world.simulate()?;
    let pickers = world.pickers.len();
    Ok(RunOutcome {
        trays: world.trays,
        block_time_s: world.last_event_s,
        pickers,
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

    // ----- pickers -----

    fn step_picker(&mut self, p: usize) -> Result<(), SimError> {
        let dt = self.setup.step_s;
        let t = self.t;
        let mut picker = self.pickers[p];
        match &mut picker.mode {
            PickerMode::Picking => {
                let draw = self.draw(p)?;
                picker.picked_s += dt;
                picker.spot.depth_m -= draw.pick_speed_m_per_s * dt;
                let full = picker.picked_s >= draw.pick_s - 1e-9;
                let end = picker.spot.depth_m <= 1e-9;
                if end {
                    picker.spot.depth_m = 0.0;
                }
                self.pickers[p] = picker;
                if full {
                    self.consider_request(p, draw);
                    self.on_full(p)?;
                } else if end {
                    self.finish_furrow(picker.spot);
                    self.close_request(p);
                    self.relocate(p)?;
                } else {
                    self.consider_request(p, draw);
                }
                return Ok(());
            }
            PickerMode::Relocating(leg) => {
                if leg.advance(dt) {
                    picker.mode = PickerMode::Picking;
                }
            }
            PickerMode::CarryingFull(leg) => {
                if leg.advance(dt) {
                    picker.mode = PickerMode::IdleInQueue {
                        left_s: self.draw(p)?.queue_s,
                    };
                }
            }
            PickerMode::IdleInQueue { left_s } => {
                *left_s -= dt;
                if *left_s <= 1e-9 {
                    self.last_event_s = self.last_event_s.max(t);
                    let station = self.station(picker.spot.section);
                    let speed = self.draw(p)?.walk_speed_m_per_s;
                    if picker.spot.depth_m <= 1e-9 {
                        self.finish_furrow(picker.spot);
                        match self.take_furrow(picker.spot) {
                            Some(next) => {
                                picker.mode =
                                    PickerMode::EmptyTrayBack(self.walk_leg(station, next, speed));
                                picker.spot = next;
                            }
                            None => {
                                self.pickers[p] = picker;
                                self.end_tray(p, 0.0, false);
                                self.stop(p);
                                return Ok(());
                            }
                        }
                    } else {
                        picker.mode =
                            PickerMode::EmptyTrayBack(self.walk_leg(station, picker.spot, speed));
                    }
                }
            }
            PickerMode::EmptyTrayBack(leg) => {
                if leg.advance(dt) {
                    self.pickers[p] = picker;
                    self.end_tray(p, 0.0, false);
                    self.pickers[p].mode = PickerMode::Picking;
                    return Ok(());
                }
            }
            PickerMode::WaitingForRobot | PickerMode::Exchanging | PickerMode::Stopped => {}
        }
        self.pickers[p] = picker;
        Ok(())
    }

    fn stop(&mut self, p: usize) {
        self.pickers[p].mode = PickerMode::Stopped;
        self.last_event_s = self.last_event_s.max(self.t);
    }

    /// After a furrow: walk to the next one, or stop when the block is done.
    fn relocate(&mut self, p: usize) -> Result<(), SimError> {
        let from = self.pickers[p].spot;
        match self.take_furrow(from) {
            Some(next) => {
                let speed = self.draw(p)?.walk_speed_m_per_s;
                self.pickers[p].mode = PickerMode::Relocating(self.walk_leg(from, next, speed));
                self.pickers[p].spot = next;
            }
            None => self.stop(p),
        }
        Ok(())
    }

    /// Enters this tray's request once its fill ratio is reached, if the tray will fill in
    /// this furrow (Peng Ch. 2 §5.1; MSA: if its biased mean says so).
    fn consider_request(&mut self, p: usize, draw: TrayDraw) {
        let Some(fr) = self.setup.policy.fill_ratio() else {
            return;
        };
        let picker = self.pickers[p];
        let here = picker.spot.furrow.map(|f| (picker.spot.section, f));
        if picker.request.is_some()
            || picker.asked_in == here
            || picker.picked_s < fr * draw.pick_s - 1e-9
        {
            return;
        }
        self.pickers[p].asked_in = here;
        let remaining_s = (draw.pick_s - picker.picked_s).max(0.0);
        let predicted_s = match self.setup.policy {
            Policy::Msa(m) => {
                (remaining_s + draw.bias_unit * m.bias_fraction * self.mean_pick_s).max(0.0)
            }
            _ => remaining_s,
        };
        let depth = picker.spot.depth_m - draw.pick_speed_m_per_s * predicted_s;
        if depth < -1e-6 {
            return;
        }
        let mut place = picker.spot;
        place.depth_m = depth.max(0.0);
        self.requests.push(Request {
            picker: p,
            fill_at_s: self.t + predicted_s,
            place,
            state: RequestState::Open,
        });
        self.pickers[p].request = Some(self.requests.len() - 1);
        self.dirty = true;
    }

    fn on_full(&mut self, p: usize) -> Result<(), SimError> {
        let spot = self.pickers[p].spot;
        let station = self.station(spot.section);
        self.pickers[p].full_s = self.t;
        self.pickers[p].distance_m = self.block.route(station, spot).length_m();
        let request = self.pickers[p].request;
        let dispatched =
            request.is_some_and(|id| self.requests[id].state == RequestState::Dispatched);
        let carry = match self.setup.policy {
            Policy::Manual => true,
            // A picker with no robot sent by the fill instant carries the tray (Ch. 3 §2.3).
            Policy::Msa(_) => !dispatched,
            Policy::Predictive { .. } => request.is_none(),
        };
        if carry {
            self.close_request(p);
            self.pickers[p].rejected = !matches!(self.setup.policy, Policy::Manual);
            let speed = self.draw(p)?.walk_speed_m_per_s;
            self.pickers[p].mode = PickerMode::CarryingFull(self.walk_leg(spot, station, speed));
        } else {
            self.pickers[p].mode = PickerMode::WaitingForRobot;
        }
        Ok(())
    }

    /// Records the tray that just ended and starts the next one.
    fn end_tray(&mut self, p: usize, wait_s: f64, by_carrier: bool) {
        let picker = &mut self.pickers[p];
        self.trays.push(TrayRecord {
            picker: p,
            started_s: picker.tray_started_s,
            full_s: picker.full_s,
            resumed_s: self.t,
            wait_s,
            carried_by: if by_carrier {
                CarriedBy::Carrier
            } else {
                CarriedBy::Picker
            },
            rejected: picker.rejected,
            distance_m: picker.distance_m,
        });
        picker.tray += 1;
        picker.picked_s = 0.0;
        picker.tray_started_s = self.t;
        picker.asked_in = None;
        picker.request = None;
        picker.rejected = false;
    }

    // ----- robots -----

    fn step_robot(&mut self, r: usize) {
        let dt = self.setup.step_s;
        let mut robot = self.robots[r];
        match &mut robot.mode {
            RobotMode::Available => {}
            RobotMode::ToDispatch { leg, request } => {
                if leg.advance(dt) {
                    robot.mode = RobotMode::WaitAtDispatch { request: *request };
                    self.robots[r] = robot;
                    self.meet(r);
                    return;
                }
            }
            RobotMode::WaitAtDispatch { .. } => {
                self.robots[r] = robot;
                self.meet(r);
                return;
            }
            RobotMode::DriveToTray { leg, request } => {
                if leg.advance(dt) {
                    let request = *request;
                    robot.at = self.pickers[self.requests[request].picker].spot;
                    robot.mode = RobotMode::Exchanging {
                        left_s: self.setup.load_s,
                        request,
                    };
                    self.robots[r] = robot;
                    self.start_exchange(request);
                    return;
                }
            }
            RobotMode::Exchanging { left_s, request } => {
                *left_s -= dt;
                if *left_s <= 1e-9 {
                    let request = *request;
                    let p = self.requests[request].picker;
                    let spot = self.pickers[p].spot;
                    let station = self.station(spot.section);
                    robot.mode = RobotMode::FullTrayBack(self.carrier_leg(spot, station));
                    self.robots[r] = robot;
                    self.requests[request].state = RequestState::Closed;
                    let wait_s = self.pickers[p].request_wait_s(self.t, self.setup.load_s);
                    self.end_tray(p, wait_s, true);
                    if spot.depth_m <= 1e-9 {
                        self.finish_furrow(spot);
                        // Relocating after the exchange; `draw` cannot fail for a tray that
                        // was just started unless the draws ran out, which the next step reports.
                        if self.relocate(p).is_err() {
                            self.pickers[p].mode = PickerMode::Picking;
                        }
                    } else {
                        self.pickers[p].mode = PickerMode::Picking;
                    }
                    return;
                }
            }
            RobotMode::FullTrayBack(leg) => {
                if leg.advance(dt) {
                    robot.mode = RobotMode::IdleInQueue {
                        left_s: self.setup.unload_s,
                    };
                }
            }
            RobotMode::EmptyTrayBack(leg) => {
                if leg.advance(dt) {
                    robot.mode = RobotMode::Available;
                    self.dirty = true;
                }
            }
            RobotMode::IdleInQueue { left_s } => {
                *left_s -= dt;
                if *left_s <= 1e-9 {
                    robot.mode = RobotMode::Available;
                    self.last_event_s = self.last_event_s.max(self.t);
                    self.dirty = true;
                }
            }
        }
        self.robots[r] = robot;
    }

    /// A robot at its dispatch point: drive to the picker once the tray is full, or go back
    /// empty if the picker left the furrow without filling it (Peng Table 9).
    fn meet(&mut self, r: usize) {
        let RobotMode::WaitAtDispatch { request } = self.robots[r].mode else {
            return;
        };
        let p = self.requests[request].picker;
        let picker = self.pickers[p];
        if picker.request != Some(request) {
            let at = self.robots[r].at;
            let station = self.station(at.section);
            self.robots[r].mode = RobotMode::EmptyTrayBack(self.carrier_leg(at, station));
            return;
        }
        if !matches!(picker.mode, PickerMode::WaitingForRobot) {
            return;
        }
        let route = self.block.route(self.robots[r].at, picker.spot);
        if route.length_m() <= 1e-6 {
            self.robots[r].mode = RobotMode::Exchanging {
                left_s: self.setup.load_s,
                request,
            };
            self.start_exchange(request);
        } else {
            self.robots[r].mode = RobotMode::DriveToTray {
                leg: self.carrier_leg(self.robots[r].at, picker.spot),
                request,
            };
        }
    }

    fn start_exchange(&mut self, request: usize) {
        let p = self.requests[request].picker;
        self.pickers[p].mode = PickerMode::Exchanging;
    }

    /// Δt_A of robot `r` (Peng Eq. 9), predicted from its request's predicted fill instant.
    fn available_in_s(&self, r: usize) -> f64 {
        let back = |request: usize| {
            let place = self.requests[request].place;
            self.carrier_time_s(place, self.station(place.section))
        };
        let (l, ul) = (self.setup.load_s, self.setup.unload_s);
        match self.robots[r].mode {
            RobotMode::Available => 0.0,
            RobotMode::ToDispatch { leg, request } => {
                let arrive = self.t + leg.remaining_s();
                arrive.max(self.requests[request].fill_at_s) - self.t + l + back(request) + ul
            }
            RobotMode::WaitAtDispatch { request } => {
                (self.requests[request].fill_at_s - self.t).max(0.0) + l + back(request) + ul
            }
            RobotMode::DriveToTray { leg, request } => leg.remaining_s() + l + back(request) + ul,
            RobotMode::Exchanging { left_s, request } => left_s + back(request) + ul,
            RobotMode::FullTrayBack(leg) => leg.remaining_s() + ul,
            RobotMode::EmptyTrayBack(leg) => leg.remaining_s(),
            RobotMode::IdleInQueue { left_s } => left_s,
        }
    }

    // ----- scheduling -----

    fn schedule(&mut self) -> Result<(), SimError> {
        if !self.dirty
            || !self
                .robots
                .iter()
                .any(|r| matches!(r.mode, RobotMode::Available))
        {
            return Ok(());
        }
        self.dirty = false;
        let open: Vec<usize> = (0..self.requests.len())
            .filter(|&i| self.requests[i].state == RequestState::Open)
            .collect();
        if open.is_empty() {
            self.table.clear();
            return Ok(());
        }
        let available: Vec<f64> = (0..self.robots.len())
            .map(|r| self.available_in_s(r))
            .collect();
        match self.setup.policy {
            Policy::Manual => {}
            Policy::Predictive { solver, .. } => {
                self.schedule_deterministic(&open, &available, solver)
            }
            Policy::Msa(m) => self.schedule_msa(&open, &available, m),
        }
        Ok(())
    }

    /// Pm | r_i | Σ C_i over the open requests (Peng Ch. 2 §3, Eq. 7–16).
    fn schedule_deterministic(&mut self, open: &[usize], available: &[f64], solver: Solver) {
        let (l, ul) = (self.setup.load_s, self.setup.unload_s);
        let jobs: Vec<Job> = open
            .iter()
            .map(|&id| {
                let req = self.requests[id];
                let u = self.carrier_time_s(self.station(req.place.section), req.place);
                Job {
                    id,
                    release_s: (req.fill_at_s - self.t - u).max(0.0),
                    processing_s: 2.0 * u + l + ul,
                }
            })
            .collect();
        let schedule = match solver {
            Solver::SrptConvert => schedule::srpt_convert(&jobs, available),
            Solver::BranchAndBound => {
                schedule::branch_and_bound_limited(&jobs, available, BAB_NODE_LIMIT).schedule
            }
        };
        self.table = schedule
            .assignments
            .iter()
            .map(|a| (a.job, self.t + a.start_s))
            .collect();
        self.table.sort_by(|a, b| a.1.total_cmp(&b.1));
    }

    /// MSA (Peng Ch. 3 §2): M sampled scenarios, each solved by SRLPT with rejection, combined
    /// by consensus; the first requests of the consensus go to the free robots at their
    /// expected release instants.
    fn schedule_msa(&mut self, open: &[usize], available: &[f64], m: MsaSettings) {
        let requests: Vec<OpenRequest> = open
            .iter()
            .map(|&id| {
                let req = self.requests[id];
                let picker = self.pickers[req.picker];
                OpenRequest {
                    id,
                    mean_fill_s: (req.fill_at_s - self.t).max(0.0),
                    picker_at: picker.spot,
                    pick_speed_m_per_s: self.draws[req.picker][picker.tray].pick_speed_m_per_s,
                }
            })
            .collect();
        let ctx = MsaContext {
            block: self.block,
            stations: [self.station(Section::Lower), self.station(Section::Upper)],
            headland_speed_m_per_s: self.headland_speed,
            furrow_speed_m_per_s: self.furrow_speed,
            self_speed_m_per_s: self.mean_walk_speed,
            load_s: self.setup.load_s,
            unload_s: self.setup.unload_s,
        };
        let order = msa_decision(&ctx, &requests, available, &m, &mut self.rng);
        let free = self
            .robots
            .iter()
            .filter(|r| matches!(r.mode, RobotMode::Available))
            .count();
        self.table = order
            .into_iter()
            .take(free)
            .map(|id| {
                let req = self.requests[id];
                let u = self.carrier_time_s(self.station(req.place.section), self.wait_place(req));
                (id, self.t + (req.fill_at_s - self.t - u).max(0.0))
            })
            .collect();
        self.table.sort_by(|a, b| a.1.total_cmp(&b.1));
    }

    /// Where a robot waits for `req`: its predicted place, or 5 m short of it under MSA.
    fn wait_place(&self, req: Request) -> Place {
        let mut place = req.place;
        if let Policy::Msa(m) = self.setup.policy {
            place.depth_m = (place.depth_m - m.safety_m).max(0.0);
        }
        place
    }

    fn dispatch(&mut self) {
        while let Some(&(id, at)) = self.table.first() {
            if at > self.t + 1e-9 {
                return;
            }
            let Some(r) = self
                .robots
                .iter()
                .position(|r| matches!(r.mode, RobotMode::Available))
            else {
                return;
            };
            self.table.remove(0);
            if self.requests[id].state != RequestState::Open {
                continue;
            }
            let req = self.requests[id];
            let to = self.wait_place(req);
            let station = self.station(to.section);
            self.requests[id].state = RequestState::Dispatched;
            self.robots[r] = Robot {
                mode: RobotMode::ToDispatch {
                    leg: self.carrier_leg(station, to),
                    request: id,
                },
                at: to,
            };
        }
    }
}

impl Picker {
    /// The wait of a tray whose exchange ends now: from full to the start of the exchange.
    fn request_wait_s(&self, now: f64, load_s: f64) -> f64 {
        (now - load_s - self.full_s).max(0.0)
    }
}

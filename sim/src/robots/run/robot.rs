//! The robots' automaton (Peng Table 9): a robot's step, its meeting with the picker whose tray
//! it fetches, and the time until it is available again (Δt_A).

use super::{PickerMode, RequestState, RobotMode, World};

impl World<'_> {
    pub(super) fn step_robot(&mut self, r: usize) {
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
                    robot.mode = RobotMode::FullTrayBack {
                        leg: self.carrier_leg(spot, station),
                        station,
                    };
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
            RobotMode::FullTrayBack { leg, station } => {
                if leg.advance(dt) {
                    let service_s = self.setup.unload_s;
                    let wait_s = self
                        .stations
                        .arrive(self.block, *station, self.t, service_s);
                    robot.mode = RobotMode::IdleInQueue {
                        left_s: wait_s + service_s,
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
    pub(super) fn meet(&mut self, r: usize) {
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
    pub(super) fn available_in_s(&self, r: usize) -> f64 {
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
            RobotMode::FullTrayBack { leg, .. } => leg.remaining_s() + ul,
            RobotMode::EmptyTrayBack(leg) => leg.remaining_s(),
            RobotMode::IdleInQueue { left_s } => left_s,
        }
    }
}

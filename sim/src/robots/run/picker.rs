//! The pickers' automaton (Peng Table 8): a picker's step, the request it enters at the fill
//! ratio, what it does with a full tray, and the record of each tray.

use super::{CarriedBy, Picker, PickerMode, Request, RequestState, TrayRecord, World};
use crate::error::SimError;
use crate::robots::crew::TrayDraw;
use crate::robots::policy::Policy;

impl World<'_> {
    pub(super) fn step_picker(&mut self, p: usize) -> Result<(), SimError> {
        // The states a picker spends most steps in are handled in place: copying the picker
        // each step was a third of a long block's run time.
        match self.pickers[p].mode {
            PickerMode::WaitingForRobot | PickerMode::Exchanging | PickerMode::Stopped => {
                return Ok(());
            }
            PickerMode::Picking => return self.step_picking(p),
            _ => {}
        }
        let dt = self.setup.step_s;
        let t = self.t;
        let mut picker = self.pickers[p];
        match &mut picker.mode {
            PickerMode::Picking => unreachable!("handled above"),
            PickerMode::Relocating(leg) => {
                if leg.advance(dt) {
                    picker.mode = PickerMode::Picking;
                }
            }
            PickerMode::CarryingFull { leg, station } => {
                if leg.advance(dt) {
                    let service_s = self.draw(p)?.queue_s;
                    let wait_s = self.stations.arrive(self.block, *station, t, service_s);
                    picker.station_wait_s = wait_s;
                    picker.mode = PickerMode::IdleInQueue {
                        left_s: wait_s + service_s,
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

    /// One step of picking.
    fn step_picking(&mut self, p: usize) -> Result<(), SimError> {
        let dt = self.setup.step_s;
        let draw = self.draw(p)?;
        let picker = &mut self.pickers[p];
        picker.picked_s += dt;
        picker.spot.depth_m -= draw.pick_speed_m_per_s * dt;
        let full = picker.picked_s >= draw.pick_s - 1e-9;
        let end = picker.spot.depth_m <= 1e-9;
        if end {
            picker.spot.depth_m = 0.0;
        }
        let (picked_s, spot) = (picker.picked_s, picker.spot);
        if full {
            self.consider_request(p, draw);
            // The tray's fill time is now known to the scheduler (load cells, or the
            // check-in).
            self.fill[p].observe(picked_s);
            self.on_full(p)?;
        } else if end {
            self.finish_furrow(spot);
            self.close_request(p);
            self.relocate(p)?;
        } else {
            self.consider_request(p, draw);
        }
        Ok(())
    }

    fn stop(&mut self, p: usize) {
        self.pickers[p].mode = PickerMode::Stopped;
        self.last_event_s = self.last_event_s.max(self.t);
    }

    /// After a furrow: walk to the next one, or stop when the block is done.
    pub(super) fn relocate(&mut self, p: usize) -> Result<(), SimError> {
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
        let picker = &self.pickers[p];
        let (spot, request, asked_in, picked_s) = (
            picker.spot,
            picker.request,
            picker.asked_in,
            picker.picked_s,
        );
        let here = spot.furrow.map(|f| (spot.section, f));
        if request.is_some() || asked_in == here || picked_s < fr * draw.pick_s - 1e-9 {
            return;
        }
        self.pickers[p].asked_in = here;
        let remaining_s = (draw.pick_s - picked_s).max(0.0);
        let (predicted_s, fill_sd_s) = match self.setup.policy {
            Policy::Msa(m) => {
                // The load cells' prediction: the truth with its bias (Peng Ch. 3 §4), combined
                // with what the picker's earlier trays say.
                let cells_s =
                    (remaining_s + draw.bias_unit * m.bias_fraction * self.mean_pick_s).max(0.0);
                let (mean_s, sd_s) = self.fill[p].remaining_belief(picked_s, cells_s, m.sigma_s);
                (mean_s.max(0.0), sd_s)
            }
            _ => (remaining_s, 0.0),
        };
        // A tray predicted to fill less than one step's walk past the furrow's end fills at the
        // end in this stepped model (the step that reaches the end also fills it, `step_picker`
        // clamps the depth to 0): its request is entered there. Without this slack such a tray
        // had no request and was carried as "rejected", 0.04 % of trays under the exact
        // predictive policies. A request whose tray does not fill in the furrow after all is
        // closed at the end, and the next furrow asks again.
        let slack_m = draw.pick_speed_m_per_s * self.setup.step_s;
        let depth = spot.depth_m - draw.pick_speed_m_per_s * predicted_s;
        if depth < -slack_m - 1e-6 {
            return;
        }
        let mut place = spot;
        place.depth_m = depth.max(0.0);
        self.requests.push(Request {
            picker: p,
            fill_at_s: self.t + predicted_s,
            fill_sd_s,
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
            self.pickers[p].mode = PickerMode::CarryingFull {
                leg: self.walk_leg(spot, station, speed),
                station,
            };
        } else {
            self.pickers[p].mode = PickerMode::WaitingForRobot;
        }
        Ok(())
    }

    /// Records the tray that just ended and starts the next one.
    pub(super) fn end_tray(&mut self, p: usize, wait_s: f64, by_carrier: bool) {
        let picker = &mut self.pickers[p];
        self.trays.push(TrayRecord {
            picker: p,
            started_s: picker.tray_started_s,
            full_s: picker.full_s,
            resumed_s: self.t,
            wait_s,
            station_wait_s: picker.station_wait_s,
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
        picker.station_wait_s = 0.0;
    }
}

impl Picker {
    /// The wait of a tray whose exchange ends now: from full to the start of the exchange.
    pub(super) fn request_wait_s(&self, now: f64, load_s: f64) -> f64 {
        (now - load_s - self.full_s).max(0.0)
    }
}

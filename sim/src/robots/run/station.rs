//! The collection stations as shared resources: each station has one worker (Peng Ch. 2 §6:
//! "one additional worker at the collection station") who serves the trays that arrive, one at
//! a time, first come first served (Ch. 2 §3, Eq. 7: a robot at the station waits "until all
//! previously arrived robots in the queue are served"; Table 8's Idle-In-Queue: "a picker waits
//! in a line at the collection station"). Pickers carrying their own trays and robots share the
//! line.
//!
//! A tray's time at the station is its wait in the line plus its service:
//! - a robot's service is Δt_UL ([`crate::robots::RunSetup::unload_s`]);
//! - a picker's service is the tray's drawn [`crate::robots::TrayDraw::queue_s`]. Before the
//!   line was modelled that draw was the whole Δt_iq (wait and service, Seyyedhasani §4.2.1);
//!   now the wait emerges from the other arrivals, and the service distribution of
//!   [`crate::robots::peng_2021_crew`] is refitted so that 25 pickers by hand still give the
//!   thesis's 84.5 s non-productive time (Ch. 2 §7.3; RESULTS.md, "Calibration").
//!
//! Arrivals within one time step are served in the order the world steps them: robots before
//! pickers, each by index. The order is fixed, so a seeded run stays deterministic.

use crate::robots::block::{Block, Place};

/// When each station's worker is free again, per section and station index.
#[derive(Clone, Debug)]
pub(super) struct Stations {
    free_at_s: [Vec<f64>; 2],
}

impl Stations {
    /// Every station of `block` free from t = 0.
    pub(super) fn new(block: &Block) -> Self {
        Self {
            free_at_s: [
                vec![0.0; block.lower_stations_y_m.len()],
                vec![0.0; block.upper_stations_y_m.len()],
            ],
        }
    }

    /// A tray arriving at `station` at `now_s` that needs `service_s` of the worker: it joins
    /// the end of the line. Returns its wait before its service begins, s.
    pub(super) fn arrive(
        &mut self,
        block: &Block,
        station: Place,
        now_s: f64,
        service_s: f64,
    ) -> f64 {
        let free = &mut self.free_at_s[station.section.index()][block.station_index(station)];
        let start_s = free.max(now_s);
        *free = start_s + service_s;
        start_s - now_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robots::block::Section;

    #[test]
    fn the_second_of_two_trays_arriving_together_waits_exactly_the_first_ones_service() {
        let block = Block::peng_2021();
        let station = block.active_station(Section::Lower, 0.0);
        let mut stations = Stations::new(&block);
        assert_eq!(stations.arrive(&block, station, 100.0, 8.0), 0.0);
        assert_eq!(stations.arrive(&block, station, 100.0, 6.0), 8.0);
        // A third, 4 s later, waits for what is left of both services.
        assert_eq!(stations.arrive(&block, station, 104.0, 5.0), 10.0);
        // After the line has cleared nobody waits.
        assert_eq!(stations.arrive(&block, station, 200.0, 5.0), 0.0);
    }

    #[test]
    fn each_station_has_its_own_line() {
        let block = Block::peng_2021();
        let near = block.active_station(Section::Lower, 0.0);
        let far = block.active_station(Section::Lower, 1000.0);
        let upper = block.active_station(Section::Upper, 0.0);
        assert_ne!(block.station_index(near), block.station_index(far));
        let mut stations = Stations::new(&block);
        assert_eq!(stations.arrive(&block, near, 10.0, 8.0), 0.0);
        assert_eq!(stations.arrive(&block, far, 10.0, 8.0), 0.0);
        assert_eq!(stations.arrive(&block, upper, 10.0, 8.0), 0.0);
        assert_eq!(stations.arrive(&block, near, 10.0, 8.0), 8.0);
    }
}

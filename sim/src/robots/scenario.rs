//! The built-in `peng-2021` block and crew (Peng 2021 Ch. 2 §6; Ch. 4 §4.3.1).

use super::block::Block;
use super::crew::{CrewDistributions, Distribution};

/// Peng's crew: 25 pickers (and one worker at the station, who is the station's Δt_UL).
pub const PENG_2021_PICKERS: usize = 25;

/// How far Peng's stations stand out on the headland, m: the thesis does not say; 2.5 m (the
/// middle of a 5 m headland) is what brings the all-manual mean station-to-full-tray distance
/// to Fig. 15's 39.7 m (with the stations at the furrow ends it is 37 m).
pub const PENG_2021_STATION_SETBACK_M: f64 = 2.5;

impl Block {
    /// Peng's block (Ch. 2 §6): 100 furrows 1.65 m apart, 100 m long, split at the middle;
    /// four stations per section at the centres of the quarter-widths (y = 20.6, 61.9, 103.1,
    /// 144.4 m), which gives the 71 m longest one-way trip of Ch. 2 §7.4 (50 m + 20.6 m).
    pub fn peng_2021() -> Self {
        let width = 100.0 * 1.65;
        let stations: Vec<f64> = (0..4).map(|q| (q as f64 + 0.5) * width / 4.0).collect();
        Block {
            furrows: 100,
            furrow_spacing_m: 1.65,
            furrow_length_m: 100.0,
            lower_stations_y_m: stations.clone(),
            upper_stations_y_m: stations,
            station_setback_m: PENG_2021_STATION_SETBACK_M,
        }
    }
}

/// Peng's crew distributions, calibrated (RESULTS.md, "Crop-transport robots") so that the
/// all-manual run gives the field measurements the thesis quotes: mean tray fill 275.5 s (Fig.
/// 12), mean non-productive time 84.5 s (§7.3; the station service `queue_s` is what is
/// fitted to it), mean station-to-full-tray distance ≈ 39.7 m (Fig. 15). The histograms themselves are not printed in the thesis, so the shapes are
/// chosen: normals cut to plausible ranges. The walking speed is such a fit, and it lies above
/// every picker's mean speed that Ch. 4 Table 17 measured (0.49–1.02 m/s): RESULTS.md ("The
/// walking speed against Ch. 4 Table 17") gives the figures at Table 17's speeds.
pub fn peng_2021_crew() -> CrewDistributions {
    CrewDistributions {
        pick_s: Distribution::Normal {
            mean: 275.5,
            sd: 70.0,
            min: 100.0,
            max: 460.0,
        },
        pick_speed_m_per_s: Distribution::Normal {
            mean: 0.095,
            sd: 0.02,
            min: 0.04,
            max: 0.16,
        },
        walk_speed_m_per_s: Distribution::Normal {
            mean: 1.06,
            sd: 0.12,
            min: 0.66,
            max: 1.46,
        },
        // The station's service of a picker's tray (the wait in its line comes on top, in the
        // run): fitted so that 25 pickers by hand give Peng's ΔT_fe of 84.5 s (Ch. 2 §7.3)
        // with the stations as shared lines (run/station.rs). Mean 6 s, the shape of the
        // former whole-Δt_iq N(8, 3) in [2, 20] scaled to it; the mean wait that emerges is
        // 2.1 s, so a picker spends 8.1 s at the station, Ch. 4 §4.3.1's "around 8 seconds".
        queue_s: Distribution::Normal {
            mean: 6.0,
            sd: 2.25,
            min: 1.5,
            max: 15.0,
        },
        fill_prior: None,
    }
}

//! The block (Seyyedhasani 2020 §4.1; Peng 2021 Ch. 2 §2): furrows across the block, a split
//! line at mid-length, two sections harvested one after the other, collection stations on each
//! section's headland.
//!
//! Coordinates: furrows run along x from 0 to `furrow_length_m`; furrow `f` lies at
//! y = (f + ½) · `furrow_spacing_m`. Section 0 ("lower", harvested first) is x ∈ [0, L/2] with
//! its headland at x = 0; section 1 ("upper") is x ∈ [L/2, L] with its headland at x = L. A place
//! in a furrow is given by its *depth*, the distance from its section's headland, so pickers
//! start at depth L/2 (the split line) and pick toward depth 0. Travel is Manhattan: along the
//! furrow to the headland, along the headland, into the other furrow (Peng Ch. 2 Fig. 5).

use crate::error::SimError;
use crate::field::FieldGeometry;

/// One of the two sections of a block.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Section {
    /// x ∈ [0, L/2], headland at x = 0; harvested first.
    Lower,
    /// x ∈ [L/2, L], headland at x = L; harvested second.
    Upper,
}

impl Section {
    /// 0 for [`Section::Lower`], 1 for [`Section::Upper`].
    pub fn index(self) -> usize {
        match self {
            Section::Lower => 0,
            Section::Upper => 1,
        }
    }
}

/// A place in the block: a furrow (or a station on the headland), a section and the depth from
/// that section's headland (depth 0 is on the headland, at the furrow's end point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    /// The section whose headland the depth is measured from.
    pub section: Section,
    /// The furrow's index, or `None` for a collection station.
    pub furrow: Option<usize>,
    /// Metres across the block (the furrow's or the station's y).
    pub y_m: f64,
    /// Metres from the section's headland along the furrow (for a station: how far it stands
    /// out on the headland, [`Block::station_setback_m`]).
    pub depth_m: f64,
}

/// A path between two places as its three straight parts (Peng Ch. 2 Fig. 5).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Route {
    /// Metres inside the furrow of departure, to its end point (or, within one furrow, the
    /// whole way).
    pub furrow_out_m: f64,
    /// Metres along the headland.
    pub headland_m: f64,
    /// Metres inside the furrow of arrival, from its end point.
    pub furrow_in_m: f64,
}

impl Route {
    /// Total length, metres.
    pub fn length_m(&self) -> f64 {
        self.furrow_out_m + self.headland_m + self.furrow_in_m
    }

    /// Travel time at `furrow_speed` inside furrows and `headland_speed` on the headland, s.
    pub fn duration_s(&self, headland_speed_m_per_s: f64, furrow_speed_m_per_s: f64) -> f64 {
        (self.furrow_out_m + self.furrow_in_m) / furrow_speed_m_per_s
            + self.headland_m / headland_speed_m_per_s
    }
}

/// A block of furrows with its collection stations.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// Number of furrows (each picked by one picker at a time, both beds beside it).
    pub furrows: usize,
    /// Distance between neighbouring furrows, metres.
    pub furrow_spacing_m: f64,
    /// Length of every furrow, headland to headland, metres; the split line is at half of it.
    pub furrow_length_m: f64,
    /// The y of each collection station on the lower headland (section 0), metres.
    pub lower_stations_y_m: Vec<f64>,
    /// The y of each collection station on the upper headland (section 1), metres.
    pub upper_stations_y_m: Vec<f64>,
    /// How far the stations stand out on the headland beyond the furrows' end points, metres
    /// (travelled at headland speed on every trip to or from a station).
    pub station_setback_m: f64,
}

impl Block {
    /// Checks that the block can be harvested: furrows, positive sizes, a station per section.
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |m: &str| Err(SimError::InvalidField(m.to_string()));
        if self.furrows == 0 {
            return bad("a block needs at least one furrow");
        }
        for (name, v) in [
            ("furrow spacing", self.furrow_spacing_m),
            ("furrow length", self.furrow_length_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(SimError::InvalidField(format!(
                    "{name} must be positive, not {v}"
                )));
            }
        }
        if !(self.station_setback_m >= 0.0 && self.station_setback_m.is_finite()) {
            return bad("the station setback must be zero or more");
        }
        if self.lower_stations_y_m.is_empty() || self.upper_stations_y_m.is_empty() {
            return bad("each section needs at least one collection station");
        }
        Ok(())
    }

    /// A block from a farm's field map: one furrow per aisle of `geometry` (rows + 1), the
    /// stations beyond x = 0 on the lower headland and those beyond the row length on the upper
    /// one; a section without its own stations uses the other's at the same y (the stations
    /// are moved to the other edge, Peng Ch. 2 §2).
    pub fn from_field(geometry: &FieldGeometry) -> Result<Self, SimError> {
        let spacing = geometry.row_spacing_m;
        // FieldGeometry's aisle a lies at y = a · spacing; a furrow here lies at (f + ½) · spacing.
        let y = |p: &crate::field::Point| p.y_m - 0.5 * spacing;
        let mut lower: Vec<f64> = geometry
            .stations
            .iter()
            .filter(|p| p.x_m <= 0.0)
            .map(y)
            .collect();
        let mut upper: Vec<f64> = geometry
            .stations
            .iter()
            .filter(|p| p.x_m >= geometry.row_length_m)
            .map(y)
            .collect();
        if lower.is_empty() {
            lower = upper.clone();
        }
        if upper.is_empty() {
            upper = lower.clone();
        }
        let block = Block {
            furrows: geometry.rows + 1,
            furrow_spacing_m: spacing,
            furrow_length_m: geometry.row_length_m,
            lower_stations_y_m: lower,
            upper_stations_y_m: upper,
            // A station stands in the middle of the headland.
            station_setback_m: 0.5 * geometry.headland_m,
        };
        block.validate()?;
        Ok(block)
    }

    /// The y of furrow `f`, metres.
    pub fn furrow_y_m(&self, furrow: usize) -> f64 {
        (furrow as f64 + 0.5) * self.furrow_spacing_m
    }

    /// Depth of the split line from either headland, metres.
    pub fn split_depth_m(&self) -> f64 {
        0.5 * self.furrow_length_m
    }

    /// The stations of `section`, as y on its headland.
    pub fn stations_y_m(&self, section: Section) -> &[f64] {
        match section {
            Section::Lower => &self.lower_stations_y_m,
            Section::Upper => &self.upper_stations_y_m,
        }
    }

    /// The active station of `section` (Peng Ch. 2 §5: "the one closest to the crew"): the
    /// station of that section's headland whose y is nearest `crew_y_m`, the mean y of the
    /// furrows the crew works in; ties go to the first station.
    pub fn active_station(&self, section: Section, crew_y_m: f64) -> Place {
        let stations = self.stations_y_m(section);
        let mut best = 0;
        for (i, y) in stations.iter().enumerate() {
            if (y - crew_y_m).abs() < (stations[best] - crew_y_m).abs() {
                best = i;
            }
        }
        Place {
            section,
            furrow: None,
            y_m: stations[best],
            depth_m: self.station_setback_m,
        }
    }

    /// The index in [`Block::stations_y_m`] of the station `place` stands at (a place from
    /// [`Block::active_station`]); the first station for any other place.
    pub fn station_index(&self, place: Place) -> usize {
        self.stations_y_m(place.section)
            .iter()
            .position(|y| *y == place.y_m)
            .unwrap_or(0)
    }

    /// The Manhattan route from `a` to `b` (Peng Ch. 2 Fig. 5). Within one furrow and section
    /// it is the stretch between them; from the lower section to the upper one a walker goes
    /// along the lower headland and up the (harvested) lower half of the arrival furrow.
    pub fn route(&self, a: Place, b: Place) -> Route {
        if a.section == b.section && a.furrow.is_some() && a.furrow == b.furrow {
            return Route {
                furrow_out_m: (a.depth_m - b.depth_m).abs(),
                ..Route::default()
            };
        }
        let depth_in = if a.section == b.section {
            b.depth_m
        } else {
            self.furrow_length_m - b.depth_m
        };
        // A station's "depth" is its setback on the headland.
        let (out, setback_a) = match a.furrow {
            Some(_) => (a.depth_m, 0.0),
            None => (0.0, a.depth_m),
        };
        let (inn, setback_b) = match b.furrow {
            Some(_) => (depth_in, 0.0),
            None => (0.0, b.depth_m),
        };
        Route {
            furrow_out_m: out,
            headland_m: (a.y_m - b.y_m).abs() + setback_a + setback_b,
            furrow_in_m: inn,
        }
    }

    /// The place at `depth_m` in `furrow` of `section`.
    pub fn place(&self, section: Section, furrow: usize, depth_m: f64) -> Place {
        Place {
            section,
            furrow: Some(furrow),
            y_m: self.furrow_y_m(furrow),
            depth_m,
        }
    }
}

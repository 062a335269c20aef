//! Field geometry (rows of beds, aisles, headland, packing stations) and the path-finding grid
//! built from it, with the aisle-aware Euclidean distance the bids use (§3.3.3).
//!
//! Layout, in metres: rows run along x from 0 to `row_length_m`; aisle `a` (0 ≤ a ≤ rows) runs
//! along y = a · `row_spacing_m`, and bed `i` lies between aisles `i` and `i + 1`. A headland
//! of `headland_m` lies beyond both row ends. The grid uses square cells of half a row spacing,
//! so every other grid line is a bed (blocked inside the row span) and the others are aisles.

use std::sync::OnceLock;

use serde::Serialize;

use crate::error::SimError;
use crate::grid::{Cell, Grid};
use crate::jps::{Path, PathFinder};

/// A position in the field, in metres (x along the rows, y across them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Point {
    /// Metres along the rows; 0 at the start of the rows, negative in the near headland.
    pub x_m: f64,
    /// Metres across the rows; 0 on the first (outer) aisle.
    pub y_m: f64,
}

impl Point {
    /// The point (`x_m`, `y_m`).
    pub const fn new(x_m: f64, y_m: f64) -> Self {
        Self { x_m, y_m }
    }
}

/// The geometry of one field as a farm describes it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldGeometry {
    /// Number of rows (beds, e.g. polytunnel legs).
    pub rows: usize,
    /// Length of every row, in metres.
    pub row_length_m: f64,
    /// Distance between the centre lines of neighbouring aisles, in metres.
    pub row_spacing_m: f64,
    /// Depth of the headland beyond each row end, in metres.
    pub headland_m: f64,
    /// Packing stations; each must lie in a headland (x < 0 or x > row length) and across the
    /// field (0 ≤ y ≤ rows · spacing).
    pub stations: Vec<Point>,
}

/// Which end of the rows a point of the headland is nearer to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowEnd {
    /// The end at x = 0.
    Near,
    /// The end at x = row length.
    Far,
}

/// A field ready for simulation: its grid, station cells and distance proxy.
#[derive(Clone, Debug)]
pub struct Field {
    geometry: FieldGeometry,
    grid: Grid,
    cell_m: f64,
    head_cells: i32,
    row_cells: i32,
    stations: Vec<Cell>,
    /// Proxy distance from each station to every cell, metres (stations × cells).
    from_station_m: Vec<Vec<f64>>,
    /// Index of the nearest station of every cell.
    nearest: Vec<u16>,
    /// Jump point search paths from each station to cells, found once and shared by every run
    /// on this field (runners walk between stations and pickups all day, every day).
    station_paths: Vec<Vec<OnceLock<Option<Path>>>>,
}

impl Field {
    /// Builds the grid for `geometry`, or says which value is unusable.
    pub fn new(geometry: FieldGeometry) -> Result<Self, SimError> {
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(SimError::InvalidField(format!(
                    "{name} must be positive, got {v}"
                )))
            }
        };
        if geometry.rows == 0 || geometry.rows > 2_000 {
            return Err(SimError::InvalidField(format!(
                "rows must be between 1 and 2000, got {}",
                geometry.rows
            )));
        }
        positive("row length", geometry.row_length_m)?;
        positive("row spacing", geometry.row_spacing_m)?;
        positive("headland", geometry.headland_m)?;
        if geometry.stations.is_empty() {
            return Err(SimError::InvalidField(
                "a field needs at least one packing station".into(),
            ));
        }
        let cell_m = geometry.row_spacing_m / 2.0;
        let row_cells = (geometry.row_length_m / cell_m).round().max(1.0) as i32;
        let head_cells = (geometry.headland_m / cell_m).ceil().max(1.0) as i32;
        if f64::from(row_cells) * f64::from(2 * geometry.rows as i32 + 1) > 4.0e7 {
            return Err(SimError::InvalidField(
                "field too large for the grid (over 40 million cells)".into(),
            ));
        }
        let mut grid = Grid::open(row_cells + 2 * head_cells, 2 * geometry.rows as i32 + 1);
        for bed in 0..geometry.rows as i32 {
            for x in head_cells..head_cells + row_cells {
                grid.set_walkable(Cell::new(x, 2 * bed + 1), false);
            }
        }
        if geometry.stations.len() > usize::from(u16::MAX) {
            return Err(SimError::InvalidField("too many packing stations".into()));
        }
        let mut field = Self {
            geometry,
            grid,
            cell_m,
            head_cells,
            row_cells,
            stations: Vec::new(),
            from_station_m: Vec::new(),
            nearest: Vec::new(),
            station_paths: Vec::new(),
        };
        let stations = field.geometry.stations.clone();
        for (i, s) in stations.iter().enumerate() {
            let cell = field.cell_at(*s);
            let in_headland = cell.x < head_cells || cell.x >= head_cells + row_cells;
            let inside = s.y_m >= -1e-9 && s.y_m <= geometry_width(&field.geometry) + 1e-9;
            if !s.x_m.is_finite()
                || !s.y_m.is_finite()
                || !in_headland
                || !inside
                || !field.grid.contains(cell)
            {
                return Err(SimError::InvalidField(format!(
                    "packing station {i} at ({}, {}) m is not in a headland",
                    s.x_m, s.y_m
                )));
            }
            field.stations.push(cell);
        }
        // Every transport bid needs station distances; tabulating them once per field keeps
        // the W-mode auctions (a transport auction inside every picking bid) cheap.
        let cells: Vec<Cell> = (0..field.grid.height())
            .flat_map(|y| (0..field.grid.width()).map(move |x| Cell::new(x, y)))
            .collect();
        field.from_station_m = field
            .stations
            .iter()
            .map(|&s| {
                cells
                    .iter()
                    .map(|&c| field.proxy_distance_m(s, c))
                    .collect()
            })
            .collect();
        field.nearest = (0..cells.len())
            .map(|i| {
                let mut best = 0;
                for s in 1..field.stations.len() {
                    if field.from_station_m[s][i] < field.from_station_m[best][i] {
                        best = s;
                    }
                }
                best as u16
            })
            .collect();
        field.station_paths = field
            .stations
            .iter()
            .map(|_| (0..cells.len()).map(|_| OnceLock::new()).collect())
            .collect();
        Ok(field)
    }

    /// The geometry this field was built from.
    pub fn geometry(&self) -> &FieldGeometry {
        &self.geometry
    }

    /// The path-finding grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Side of one grid cell, in metres.
    pub fn cell_m(&self) -> f64 {
        self.cell_m
    }

    /// Number of grid cells along one row.
    pub fn row_cells(&self) -> i32 {
        self.row_cells
    }

    /// The packing stations' cells, in the order given.
    pub fn stations(&self) -> &[Cell] {
        &self.stations
    }

    /// The grid cell containing `point` (clamped to the grid).
    pub fn cell_at(&self, point: Point) -> Cell {
        let x = (point.x_m / self.cell_m).floor() as i64 + i64::from(self.head_cells);
        let y = (point.y_m / self.cell_m).round() as i64;
        Cell::new(
            x.clamp(0, i64::from(self.grid.width() - 1)) as i32,
            y.clamp(0, i64::from(self.grid.height() - 1)) as i32,
        )
    }

    /// The centre of `cell`, in metres.
    pub fn point_of(&self, cell: Cell) -> Point {
        Point::new(
            (f64::from(cell.x - self.head_cells) + 0.5) * self.cell_m,
            f64::from(cell.y) * self.cell_m,
        )
    }

    /// The aisle `cell` lies in, when it is between the row ends.
    pub fn aisle_of(&self, cell: Cell) -> Option<usize> {
        let in_rows = cell.x >= self.head_cells && cell.x < self.head_cells + self.row_cells;
        (in_rows && cell.y % 2 == 0).then_some((cell.y / 2) as usize)
    }

    /// The headland cell just outside `end` of `aisle`.
    pub fn aisle_end(&self, aisle: usize, end: RowEnd) -> Cell {
        let x = match end {
            RowEnd::Near => self.head_cells - 1,
            RowEnd::Far => self.head_cells + self.row_cells,
        };
        Cell::new(x, 2 * aisle as i32)
    }

    /// The pick cell in `aisle` at `x_m` metres along the rows.
    pub fn aisle_cell(&self, aisle: usize, x_m: f64) -> Cell {
        let x = ((x_m / self.cell_m).floor() as i32).clamp(0, self.row_cells - 1) + self.head_cells;
        Cell::new(x, 2 * aisle as i32)
    }

    /// The row end a headland cell is on (near for x left of the rows' middle).
    pub fn end_of(&self, cell: Cell) -> RowEnd {
        if 2 * cell.x < 2 * self.head_cells + self.row_cells {
            RowEnd::Near
        } else {
            RowEnd::Far
        }
    }

    /// The aisle-aware Euclidean proxy for the walking distance from `a` to `b`, in metres
    /// (§3.3.3): within one aisle a single straight line; between aisles, out to a row end,
    /// across the headland and back in; from the headland, to the row end and in. Both row ends
    /// are tried and the shorter kept (the paper does not say which end; walking the shorter
    /// way is what a worker does).
    pub fn proxy_distance_m(&self, a: Cell, b: Cell) -> f64 {
        let cells = match (self.aisle_of(a), self.aisle_of(b)) {
            // Both in aisles: every leg is along a grid line, so no square roots (this is the
            // inner loop of every picking auction).
            (Some(x), Some(y)) if x == y => f64::from((a.x - b.x).abs()),
            (Some(_), Some(_)) => {
                let near = a.x + b.x - 2 * (self.head_cells - 1);
                let far = 2 * (self.head_cells + self.row_cells) - a.x - b.x;
                f64::from(near.min(far) + (a.y - b.y).abs())
            }
            (None, Some(y)) => self.via_ends(|end| {
                let e = self.aisle_end(y, end);
                a.euclidean(e) + e.euclidean(b)
            }),
            (Some(x), None) => self.via_ends(|end| {
                let e = self.aisle_end(x, end);
                a.euclidean(e) + e.euclidean(b)
            }),
            (None, None) => a.euclidean(b),
        };
        cells * self.cell_m
    }

    /// A lower bound of [`Field::proxy_distance_m`] from `a` to every cell of `aisle` whose x
    /// lies within `x0..=x1`, in metres (before rounding: callers allow a little slack). The
    /// SSI auction uses it to leave far tasks out of a picker's queue until they could matter.
    pub(crate) fn proxy_lower_bound_m(&self, a: Cell, aisle: usize, x0: i32, x1: i32) -> f64 {
        let y = 2 * aisle as i32;
        let dx = (x0 - a.x).max(a.x - x1).max(0);
        let cells = match self.aisle_of(a) {
            Some(x) if x == aisle => dx,
            Some(_) => {
                let near = a.x + x0 - 2 * (self.head_cells - 1);
                let far = 2 * (self.head_cells + self.row_cells) - a.x - x1;
                near.min(far) + (a.y - y).abs()
            }
            // Out of the aisles: by way of a row end, at least the straight line.
            None => dx.max((a.y - y).abs()),
        };
        f64::from(cells.max(0)) * self.cell_m
    }

    fn via_ends(&self, f: impl Fn(RowEnd) -> f64) -> f64 {
        f(RowEnd::Near).min(f(RowEnd::Far))
    }

    /// Index of the station nearest to `cell` (inside the grid) by the distance proxy (first on
    /// ties).
    pub fn nearest_station(&self, cell: Cell) -> usize {
        usize::from(self.nearest[self.grid.index(cell)])
    }

    /// The shortest path from station `station` to `cell` (inside the grid), by jump point
    /// search with `finder` the first time it is asked for, from the cache afterwards.
    pub fn station_path(
        &self,
        station: usize,
        cell: Cell,
        finder: &mut PathFinder,
    ) -> Option<&Path> {
        self.station_paths[station][self.grid.index(cell)]
            .get_or_init(|| finder.find(&self.grid, self.stations[station], cell))
            .as_ref()
    }

    /// The proxy distance between station `station` and `cell` (inside the grid), metres.
    pub fn station_distance_m(&self, station: usize, cell: Cell) -> f64 {
        self.from_station_m[station][self.grid.index(cell)]
    }

    /// Walkable headland cells on the row end of the first station, left to right then bottom
    /// to top: where a team starts its day.
    pub fn start_cells(&self) -> Vec<Cell> {
        let xs = match self.end_of(self.stations[0]) {
            RowEnd::Near => 0..self.head_cells,
            RowEnd::Far => self.head_cells + self.row_cells..self.grid.width(),
        };
        let mut cells = Vec::new();
        for y in 0..self.grid.height() {
            for x in xs.clone() {
                cells.push(Cell::new(x, y));
            }
        }
        cells
    }

    /// The points "in front of the polytunnels" where idle runners wait in E mode (§3.3.4): the
    /// station-side end of every aisle, in a spread order (stride ≈ 0.618 · aisles) so that
    /// consecutive runners wait far apart.
    pub fn wait_points(&self) -> Vec<Cell> {
        let aisles = self.geometry.rows + 1;
        let stride = spread_stride(aisles);
        (0..aisles)
            .map(|k| {
                let aisle = (k * stride) % aisles;
                let to_station = |end| {
                    let cell = self.aisle_end(aisle, end);
                    self.proxy_distance_m(cell, self.stations[self.nearest_station(cell)])
                };
                let end = if to_station(RowEnd::Far) < to_station(RowEnd::Near) {
                    RowEnd::Far
                } else {
                    RowEnd::Near
                };
                self.aisle_end(aisle, end)
            })
            .collect()
    }
}

fn geometry_width(g: &FieldGeometry) -> f64 {
    g.rows as f64 * g.row_spacing_m
}

/// A stride coprime with `n` near n / φ, so that k · stride mod n visits 0..n spread out.
fn spread_stride(n: usize) -> usize {
    if n <= 2 {
        return 1;
    }
    let target = ((n as f64) * 0.618).round() as usize;
    (0..n)
        .flat_map(|d| [target.saturating_sub(d), target + d])
        .find(|&s| s > 0 && s < n && gcd(s, n) == 1)
        .unwrap_or(1)
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}

//! Walking on the field: the path an agent follows at its own speed, and the world whose
//! shortest paths it follows.

use crate::error::SimError;
use crate::field::Field;
use crate::grid::Cell;
use crate::jps::{Path, PathFinder};
use crate::patches::Patch;

/// Movement along a path of jump points at a constant speed.
#[derive(Clone, Debug, Default)]
pub(super) struct Walk {
    pub(super) points: Vec<Cell>,
    pub(super) seg: usize,
    pub(super) into_cells: f64,
}

impl Walk {
    fn new(path: Path) -> Self {
        Self {
            points: path.points,
            seg: 0,
            into_cells: 0.0,
        }
    }

    pub(super) fn done(&self) -> bool {
        self.seg + 1 >= self.points.len()
    }

    /// Moves up to `budget` cells along the path; returns how many were used.
    pub(super) fn advance(&mut self, budget: f64) -> f64 {
        let mut used = 0.0;
        while !self.done() {
            let len = self.points[self.seg].octile(self.points[self.seg + 1]);
            let left = len - self.into_cells;
            if used + left <= budget {
                used += left;
                self.seg += 1;
                self.into_cells = 0.0;
            } else {
                self.into_cells += budget - used;
                return budget;
            }
        }
        used
    }

    /// Where along the path the walker is, in (fractional) cell coordinates.
    pub(super) fn position(&self) -> (f64, f64) {
        let a = self.points[self.seg];
        if self.done() {
            return (f64::from(a.x), f64::from(a.y));
        }
        let b = self.points[self.seg + 1];
        let t = self.into_cells / a.octile(b);
        (
            f64::from(a.x) + t * f64::from(b.x - a.x),
            f64::from(a.y) + t * f64::from(b.y - a.y),
        )
    }

    /// The grid cell on the path nearest to the walker (segments are straight or diagonal, so
    /// every step along one lands on a cell of it).
    pub(super) fn cell(&self) -> Cell {
        let a = self.points[self.seg];
        if self.done() {
            return a;
        }
        let b = self.points[self.seg + 1];
        let steps = (b.x - a.x).abs().max((b.y - a.y).abs());
        let k = ((self.into_cells / a.octile(b)) * f64::from(steps)).round() as i32;
        Cell::new(
            a.x + k * (b.x - a.x).signum(),
            a.y + k * (b.y - a.y).signum(),
        )
    }
}

/// The mutable world the agents act on.
pub(super) struct World<'a> {
    pub(super) field: &'a Field,
    pub(super) patches: &'a mut [Patch],
    pub(super) finder: &'a mut PathFinder,
}

impl World<'_> {
    /// A walk along the shortest path (cached for walks from or to a packing station).
    pub(super) fn walk(&mut self, from: Cell, to: Cell) -> Result<Walk, SimError> {
        let stations = self.field.stations();
        let path = if let Some(s) = stations.iter().position(|&c| c == from) {
            self.field.station_path(s, to, self.finder).cloned()
        } else if let Some(s) = stations.iter().position(|&c| c == to) {
            self.field.station_path(s, from, self.finder).map(|p| {
                let mut back = p.clone();
                back.points.reverse();
                back
            })
        } else if self.field.aisle_of(from).is_some()
            && self.field.aisle_of(from) == self.field.aisle_of(to)
        {
            // Within one aisle the only shortest path is the straight line along it.
            Some(Path {
                points: vec![from, to],
                length_cells: from.octile(to),
            })
        } else {
            self.finder.find(self.field.grid(), from, to)
        };
        path.map(Walk::new)
            .ok_or(SimError::Unreachable(from.x, from.y, to.x, to.y))
    }
}

//! Jump point search (Harabor & Grastien 2011), the path planner the paper uses when a mission is
//! executed (§3.3.3), on an 8-connected grid where diagonal moves may not cut a blocked corner.
//!
//! The search is A* over *jump points*: from each expanded node it scans straight and diagonal
//! lines and only stops where a shortest path could turn (a forced neighbour) or at the goal.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::grid::{Cell, Grid};
use crate::heap::{HeapKey, MinFirst, TotalF64};

/// A path found by [`PathFinder::find`]: the jump points from start to goal, consecutive points
/// joined by a straight or diagonal line of walkable cells.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// Start, jump points in order, goal (a single cell when start = goal).
    pub points: Vec<Cell>,
    /// Octile length of the path, in cells.
    pub length_cells: f64,
}

const NONE: u32 = u32::MAX;

/// Reusable jump point search: keeps its per-cell buffers between searches so a query costs only
/// the cells it touches (the generation stamp marks which entries belong to the current search).
#[derive(Clone, Debug, Default)]
pub struct PathFinder {
    g: Vec<f64>,
    parent: Vec<u32>,
    seen: Vec<u32>,
    closed: Vec<u32>,
    generation: u32,
    open: BinaryHeap<MinFirst<Open>>,
}

/// A jump point waiting in the open list: popped least `f` first, preferring the deeper node
/// (larger `g`) on ties, then a fixed cell order so that the search is deterministic.
#[derive(Clone, Copy, Debug)]
struct Open {
    f: f64,
    g: f64,
    cell: Cell,
}

impl HeapKey for Open {
    type Key = (TotalF64, Reverse<TotalF64>, Cell);

    fn key(&self) -> Self::Key {
        (TotalF64(self.f), Reverse(TotalF64(self.g)), self.cell)
    }
}

impl PathFinder {
    /// An empty path finder; buffers grow to the grid on first use.
    pub fn new() -> Self {
        Self::default()
    }

    /// The shortest path from `start` to `goal` on `grid`, or `None` when either end is blocked
    /// or the goal cannot be reached.
    pub fn find(&mut self, grid: &Grid, start: Cell, goal: Cell) -> Option<Path> {
        if !grid.is_walkable(start.x, start.y) || !grid.is_walkable(goal.x, goal.y) {
            return None;
        }
        if start == goal {
            return Some(Path {
                points: vec![start],
                length_cells: 0.0,
            });
        }
        self.reset(grid);
        let s = grid.index(start);
        self.g[s] = 0.0;
        self.parent[s] = NONE;
        self.seen[s] = self.generation;
        self.open.push(MinFirst(Open {
            f: start.octile(goal),
            g: 0.0,
            cell: start,
        }));
        while let Some(MinFirst(Open { g, cell, .. })) = self.open.pop() {
            let i = grid.index(cell);
            if self.closed[i] == self.generation || g > self.g[i] {
                continue;
            }
            self.closed[i] = self.generation;
            if cell == goal {
                return Some(self.trace(grid, goal));
            }
            let parent = (self.parent[i] != NONE).then(|| cell_of(grid, self.parent[i]));
            for (dx, dy) in directions(grid, cell, parent) {
                if let Some(jp) = jump(grid, cell, dx, dy, goal) {
                    let j = grid.index(jp);
                    if self.closed[j] == self.generation {
                        continue;
                    }
                    let ng = g + cell.octile(jp);
                    if self.seen[j] != self.generation || ng < self.g[j] {
                        self.seen[j] = self.generation;
                        self.g[j] = ng;
                        self.parent[j] = i as u32;
                        self.open.push(MinFirst(Open {
                            f: ng + jp.octile(goal),
                            g: ng,
                            cell: jp,
                        }));
                    }
                }
            }
        }
        None
    }

    fn reset(&mut self, grid: &Grid) {
        if self.g.len() != grid.len() {
            self.g = vec![0.0; grid.len()];
            self.parent = vec![NONE; grid.len()];
            self.seen = vec![0; grid.len()];
            self.closed = vec![0; grid.len()];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.seen.iter_mut().for_each(|s| *s = 0);
            self.closed.iter_mut().for_each(|s| *s = 0);
            self.generation = 1;
        }
        self.open.clear();
    }

    fn trace(&self, grid: &Grid, goal: Cell) -> Path {
        let gi = grid.index(goal);
        let length_cells = self.g[gi];
        let mut points = vec![goal];
        let mut i = self.parent[gi];
        while i != NONE {
            points.push(cell_of(grid, i));
            i = self.parent[i as usize];
        }
        points.reverse();
        Path {
            points,
            length_cells,
        }
    }
}

fn cell_of(grid: &Grid, index: u32) -> Cell {
    let w = grid.width() as u32;
    Cell::new((index % w) as i32, (index / w) as i32)
}

/// The directions worth scanning from `cell`, given the jump point it was reached from.
fn directions(grid: &Grid, cell: Cell, parent: Option<Cell>) -> Vec<(i32, i32)> {
    let mut dirs = Vec::with_capacity(8);
    let mut push = |dx: i32, dy: i32| {
        if grid.can_step(cell, dx, dy) {
            dirs.push((dx, dy));
        }
    };
    match parent {
        None => {
            for dx in -1..=1 {
                for dy in -1..=1 {
                    if dx != 0 || dy != 0 {
                        push(dx, dy);
                    }
                }
            }
        }
        Some(p) => {
            let dx = (cell.x - p.x).signum();
            let dy = (cell.y - p.y).signum();
            if dx != 0 && dy != 0 {
                push(dx, 0);
                push(0, dy);
                push(dx, dy);
            } else if dx != 0 {
                // A straight jump stops only where a side cell opens up behind it, so the turns
                // onto that side (and the diagonal past it) are the forced neighbours.
                push(dx, 0);
                for side in [-1, 1] {
                    push(0, side);
                    push(dx, side);
                }
            } else {
                push(0, dy);
                for side in [-1, 1] {
                    push(side, 0);
                    push(side, dy);
                }
            }
        }
    }
    dirs
}

/// Scans from `from` in direction (`dx`, `dy`) and returns the first jump point, if any.
fn jump(grid: &Grid, from: Cell, dx: i32, dy: i32, goal: Cell) -> Option<Cell> {
    let scans = grid.scans();
    if dx == 0 || dy == 0 {
        return scans.straight(from, dx, dy, goal);
    }
    let (mut x, mut y) = (from.x + dx, from.y + dy);
    loop {
        if !grid.is_walkable(x, y) {
            return None;
        }
        let here = Cell::new(x, y);
        if here == goal {
            return Some(here);
        }
        if scans.straight(here, dx, 0, goal).is_some()
            || scans.straight(here, 0, dy, goal).is_some()
        {
            return Some(here);
        }
        if !grid.can_step(here, dx, dy) {
            return None;
        }
        x += dx;
        y += dy;
    }
}

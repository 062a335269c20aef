//! The occupancy grid that agents walk on: square cells, each walkable or blocked. A grid also
//! keeps the table in which jump point search looks up its straight jumps ([`Scans`]), built on
//! first use; it lives here so that the path finder ([`crate::jps`]) uses the grid and not the
//! reverse.

use std::sync::OnceLock;

use serde::Serialize;

/// One square cell of a [`Grid`]: column `x` (along the rows) and line `y` (across them).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Cell {
    /// Column, 0 at the left edge of the grid.
    pub x: i32,
    /// Line, 0 at the bottom edge of the grid.
    pub y: i32,
}

impl Cell {
    /// The cell at column `x`, line `y`.
    pub const fn new(x: i32, y: i32) -> Self {
        Self { x, y }
    }

    /// Straight-line distance to `other`, in cells.
    pub fn euclidean(self, other: Cell) -> f64 {
        let dx = f64::from(self.x - other.x);
        let dy = f64::from(self.y - other.y);
        // Not `hypot`: its overflow care is not needed for grid sizes and it is several times
        // slower, and this sits inside every bid.
        (dx * dx + dy * dy).sqrt()
    }

    /// Length of the shortest 8-connected move sequence on an empty grid (diagonal = √2), in cells.
    pub fn octile(self, other: Cell) -> f64 {
        let dx = (self.x - other.x).abs();
        let dy = (self.y - other.y).abs();
        let (long, short) = if dx > dy { (dx, dy) } else { (dy, dx) };
        f64::from(long - short) + f64::from(short) * std::f64::consts::SQRT_2
    }
}

/// A rectangular grid of walkable and blocked cells; outside the rectangle counts as blocked.
#[derive(Clone, Debug)]
pub struct Grid {
    width: i32,
    height: i32,
    walkable: Vec<bool>,
    /// Straight-scan lengths for jump point search, built on first use and dropped when a
    /// cell changes.
    scans: OnceLock<Scans>,
}

impl PartialEq for Grid {
    fn eq(&self, other: &Self) -> bool {
        (self.width, self.height) == (other.width, other.height) && self.walkable == other.walkable
    }
}
impl Eq for Grid {}

impl Grid {
    /// A `width` × `height` grid with every cell walkable.
    pub fn open(width: i32, height: i32) -> Self {
        let width = width.max(0);
        let height = height.max(0);
        Self {
            width,
            height,
            walkable: vec![true; (width * height) as usize],
            scans: OnceLock::new(),
        }
    }

    /// A grid drawn as text, one line per grid line from the top down: `#` is blocked, anything
    /// else walkable. Lines shorter than the longest are padded with walkable cells.
    pub fn from_text(text: &str) -> Self {
        let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
        let width = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0) as i32;
        let mut grid = Self::open(width, lines.len() as i32);
        let top = grid.height - 1;
        for (row, line) in lines.iter().enumerate() {
            for (col, ch) in line.chars().enumerate() {
                if ch == '#' {
                    grid.set_walkable(Cell::new(col as i32, top - row as i32), false);
                }
            }
        }
        grid
    }

    /// Number of columns.
    pub fn width(&self) -> i32 {
        self.width
    }

    /// Number of lines.
    pub fn height(&self) -> i32 {
        self.height
    }

    /// Whether `cell` lies inside the grid.
    pub fn contains(&self, cell: Cell) -> bool {
        cell.x >= 0 && cell.y >= 0 && cell.x < self.width && cell.y < self.height
    }

    /// Whether an agent may stand on the cell at (`x`, `y`); false outside the grid.
    #[inline]
    pub fn is_walkable(&self, x: i32, y: i32) -> bool {
        x >= 0 && y >= 0 && x < self.width && y < self.height && self.walkable[self.index_xy(x, y)]
    }

    /// Marks `cell` walkable or blocked; cells outside the grid are ignored.
    pub fn set_walkable(&mut self, cell: Cell, walkable: bool) {
        if self.contains(cell) {
            let i = self.index_xy(cell.x, cell.y);
            self.walkable[i] = walkable;
            self.scans = OnceLock::new();
        }
    }

    /// Whether a single move from `from` by (`dx`, `dy`) ∈ {−1, 0, 1}² is allowed: the target is
    /// walkable and a diagonal move does not cut the corner of a blocked cell.
    #[inline]
    pub fn can_step(&self, from: Cell, dx: i32, dy: i32) -> bool {
        let (x, y) = (from.x + dx, from.y + dy);
        if !self.is_walkable(x, y) {
            return false;
        }
        dx == 0
            || dy == 0
            || (self.is_walkable(from.x + dx, from.y) && self.is_walkable(from.x, from.y + dy))
    }

    /// Dense index of a cell inside the grid.
    #[inline]
    pub(crate) fn index(&self, cell: Cell) -> usize {
        self.index_xy(cell.x, cell.y)
    }

    #[inline]
    fn index_xy(&self, x: i32, y: i32) -> usize {
        (y * self.width + x) as usize
    }

    /// Number of cells.
    pub(crate) fn len(&self) -> usize {
        self.walkable.len()
    }

    /// The straight-scan table of jump point search for this grid.
    pub(crate) fn scans(&self) -> &Scans {
        self.scans.get_or_init(|| Scans::new(self))
    }
}

/// For every cell and straight direction, where a straight scan from it stops (JPS+, Harabor &
/// Grastien 2012): `k > 0` when the k-th cell along has a forced neighbour (a jump point whatever
/// the goal), `−k` when the k-th cell is blocked or outside the grid. A straight jump is then
/// one look-up and a check whether the goal lies before the stop, and finds the same jump point
/// as scanning cell by cell.
#[derive(Clone, Debug)]
pub(crate) struct Scans {
    width: i32,
    /// Indexed by direction (+x, −x, +y, −y), then by cell.
    runs: [Vec<i32>; 4],
}

impl Scans {
    fn new(grid: &Grid) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let walk = |x: i32, y: i32| grid.is_walkable(x, y);
        let forced_x = |x: i32, y: i32, dx: i32| {
            (walk(x, y + 1) && !walk(x - dx, y + 1)) || (walk(x, y - 1) && !walk(x - dx, y - 1))
        };
        let forced_y = |x: i32, y: i32, dy: i32| {
            (walk(x + 1, y) && !walk(x + 1, y - dy)) || (walk(x - 1, y) && !walk(x - 1, y - dy))
        };
        let mut runs: [Vec<i32>; 4] = std::array::from_fn(|_| vec![0; grid.len()]);
        let at = |x: i32, y: i32| (y * w + x) as usize;
        // The run from a cell continues the run from its neighbour in the scan direction.
        let step = |next_run: i32| {
            if next_run > 0 {
                next_run + 1
            } else {
                next_run - 1
            }
        };
        for y in 0..h {
            for (dir, dx, xs) in [
                (0, 1, (0..w).rev().collect::<Vec<_>>()),
                (1, -1, (0..w).collect::<Vec<_>>()),
            ] {
                for x in xs {
                    let nx = x + dx;
                    runs[dir][at(x, y)] = if !walk(nx, y) {
                        -1
                    } else if forced_x(nx, y, dx) {
                        1
                    } else {
                        step(runs[dir][at(nx, y)])
                    };
                }
            }
        }
        for x in 0..w {
            for (dir, dy, ys) in [
                (2, 1, (0..h).rev().collect::<Vec<_>>()),
                (3, -1, (0..h).collect::<Vec<_>>()),
            ] {
                for y in ys {
                    let ny = y + dy;
                    runs[dir][at(x, y)] = if !walk(x, ny) {
                        -1
                    } else if forced_y(x, ny, dy) {
                        1
                    } else {
                        step(runs[dir][at(x, ny)])
                    };
                }
            }
        }
        Self { width: w, runs }
    }

    /// The straight jump from walkable `from` along (`dx`, 0) or (0, `dy`): the goal if the scan
    /// reaches it first, else the jump point it stops at, else `None` at a blocked cell.
    pub(crate) fn straight(&self, from: Cell, dx: i32, dy: i32, goal: Cell) -> Option<Cell> {
        let dir = match (dx, dy) {
            (1, _) => 0,
            (-1, _) => 1,
            (_, 1) => 2,
            _ => 3,
        };
        let run = self.runs[dir][(from.y * self.width + from.x) as usize];
        let k = run.abs();
        let to_goal = if dy == 0 && goal.y == from.y {
            (goal.x - from.x) * dx
        } else if dx == 0 && goal.x == from.x {
            (goal.y - from.y) * dy
        } else {
            0
        };
        // The scan checks a cell's walkability, then the goal, then its forced neighbours.
        if to_goal > 0 && (to_goal < k || (to_goal == k && run > 0)) {
            return Some(goal);
        }
        (run > 0).then(|| Cell::new(from.x + k * dx, from.y + k * dy))
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    /// The straight jump of plain JPS: cell by cell until blocked, the goal or a forced
    /// neighbour.
    fn scan(grid: &Grid, from: Cell, dx: i32, dy: i32, goal: Cell) -> Option<Cell> {
        let (mut x, mut y) = (from.x + dx, from.y + dy);
        loop {
            if !grid.is_walkable(x, y) {
                return None;
            }
            let here = Cell::new(x, y);
            if here == goal {
                return Some(here);
            }
            let opens = |sx: i32, sy: i32, bx: i32, by: i32| {
                grid.is_walkable(x + sx, y + sy) && !grid.is_walkable(x + bx, y + by)
            };
            let forced = if dx != 0 {
                opens(0, 1, -dx, 1) || opens(0, -1, -dx, -1)
            } else {
                opens(1, 0, 1, -dy) || opens(-1, 0, -1, -dy)
            };
            if forced {
                return Some(here);
            }
            x += dx;
            y += dy;
        }
    }

    #[test]
    fn tabled_straight_jumps_stop_where_a_cell_by_cell_scan_stops() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..50 {
            let (w, h) = (rng.gen_range(1..20), rng.gen_range(1..20));
            let mut grid = Grid::open(w, h);
            for _ in 0..(w * h) / 3 {
                grid.set_walkable(Cell::new(rng.gen_range(0..w), rng.gen_range(0..h)), false);
            }
            let cells: Vec<Cell> = (0..h)
                .flat_map(|y| (0..w).map(move |x| Cell::new(x, y)))
                .filter(|c| grid.is_walkable(c.x, c.y))
                .collect();
            for &from in &cells {
                let goal = cells[rng.gen_range(0..cells.len())];
                for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                    assert_eq!(
                        grid.scans().straight(from, dx, dy, goal),
                        scan(&grid, from, dx, dy, goal),
                        "from {from:?} by ({dx}, {dy}) to {goal:?}"
                    );
                }
            }
        }
    }
}

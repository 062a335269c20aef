//! Smallest-first keys for [`std::collections::BinaryHeap`], which pops its greatest item: a
//! `BinaryHeap<MinFirst<T>>` pops the item of least [`HeapKey::key`] first. The path finder's
//! open list and the auctions' queues use it; so may a caller with a heap of its own.

use std::cmp::{Ordering, Reverse};

/// An item that a heap orders by a key.
pub trait HeapKey {
    /// The key. A tuple compares its fields in turn; wrap a field in [`Reverse`] to prefer its
    /// greater values, and an `f64` in [`TotalF64`].
    type Key: Ord;

    /// This item's key.
    fn key(&self) -> Self::Key;
}

/// An item ordered in reverse of its key, so that a heap of them pops the least key first.
/// Items with equal keys compare equal, whatever else they hold.
///
/// ```
/// use std::collections::BinaryHeap;
///
/// use sim::heap::{HeapKey, MinFirst, TotalF64};
///
/// struct Job {
///     due_s: f64,
///     id: usize,
/// }
///
/// impl HeapKey for Job {
///     type Key = (TotalF64, usize);
///
///     fn key(&self) -> Self::Key {
///         (TotalF64(self.due_s), self.id)
///     }
/// }
///
/// let mut heap = BinaryHeap::new();
/// heap.push(MinFirst(Job { due_s: 9.0, id: 1 }));
/// heap.push(MinFirst(Job { due_s: 3.0, id: 2 }));
/// heap.push(MinFirst(Job { due_s: 3.0, id: 0 }));
/// let order: Vec<usize> = std::iter::from_fn(|| heap.pop().map(|job| job.0.id)).collect();
/// assert_eq!(order, [0, 2, 1]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct MinFirst<T>(pub T);

impl<T: HeapKey> Ord for MinFirst<T> {
    fn cmp(&self, other: &Self) -> Ordering {
        Reverse(self.0.key()).cmp(&Reverse(other.0.key()))
    }
}

impl<T: HeapKey> PartialOrd for MinFirst<T> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl<T: HeapKey> PartialEq for MinFirst<T> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl<T: HeapKey> Eq for MinFirst<T> {}

/// An `f64` in the total order of [`f64::total_cmp`] (−0 before +0, NaN after infinity), to be
/// part of a key.
#[derive(Clone, Copy, Debug)]
pub struct TotalF64(pub f64);

impl Ord for TotalF64 {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

impl PartialOrd for TotalF64 {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for TotalF64 {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for TotalF64 {}

//! A primitive's covered rows, handed to the fragment stage a batch at a
//! time. A fragment kernel is a function of its own (so the rasterizer's
//! set-up keeps its registers), and what it prepares before its first pixel
//! — the draw's state and planes broadcast into vectors, nearly 200
//! instructions — is paid once a batch: per row, it had been more than the
//! row's own pixels cost on a lit sphere, whose rows are two groups long.

use std::mem::MaybeUninit;

/// The covered pixels `xl..=xr` of row `py`, whose buffer row starts at index `row`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Run {
    /// Buffer index of the row's first pixel.
    pub row: usize,
    /// The row (y down).
    pub py: i64,
    /// First covered pixel.
    pub xl: i64,
    /// Last covered pixel.
    pub xr: i64,
}

/// Runs a batch holds: a primitive with up to this many covered rows is one call.
pub const BATCH: usize = 64;

/// Up to [`BATCH`] values (runs, or a line's pixels). The slots are left
/// uninitialised until filled: a batch is made per primitive, and zeroing
/// its 2 KB was a `memset` for every triangle of a dense mesh (8% of
/// `heavy`'s frame, most triangles one run).
pub struct Batch<T> {
    slots: [MaybeUninit<T>; BATCH],
    len: usize,
}

/// A batch of a primitive's rows.
pub type Runs = Batch<Run>;

/// A batch of a line's pixels, for a kernel that shades them eight at a
/// time along the line (a line one pixel wide has one pixel a row or a
/// column, so a row's group of eight had shaded one or two).
pub type Pixels = Batch<Pixel>;

impl<T: Copy> Batch<T> {
    /// An empty batch.
    #[inline(always)]
    pub fn new() -> Batch<T> {
        // Not `[MaybeUninit::uninit(); BATCH]`: that repeat was compiled to
        // the same 2 KB `memset` as the zeroed array.
        // SAFETY: an array of `MaybeUninit` needs no initialisation.
        let slots = unsafe { MaybeUninit::<[MaybeUninit<T>; BATCH]>::uninit().assume_init() };
        Batch { slots, len: 0 }
    }

    /// Add `v`; true when the batch is then full.
    #[inline(always)]
    pub fn push(&mut self, v: T) -> bool {
        self.slots[self.len] = MaybeUninit::new(v);
        self.len += 1;
        self.len == BATCH
    }

    /// The values added since the last `take`, and the batch emptied.
    #[inline(always)]
    pub fn take(&mut self) -> &[T] {
        let len = std::mem::take(&mut self.len);
        // SAFETY: the first `len` slots were written by `push`, and
        // `MaybeUninit<T>` has `T`'s layout.
        unsafe { std::slice::from_raw_parts(self.slots.as_ptr().cast::<T>(), len) }
    }
}

impl Runs {
    /// Refill the batch from the rows `*next..=last`, advancing `*next`:
    /// each row's run from `covered` (`None` where the row has no pixel),
    /// until the batch is full or the rows run out.
    #[inline(always)]
    pub fn fill(&mut self, next: &mut i64, last: i64, mut covered: impl FnMut(i64) -> Option<Run>) -> &[Run] {
        self.len = 0;
        while *next <= last && self.len < BATCH {
            if let Some(run) = covered(*next) {
                self.push(run);
            }
            *next += 1;
        }
        self.take()
    }
}

/// One covered pixel: its buffer index and position.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pixel {
    /// Buffer index.
    pub index: usize,
    /// Column.
    pub x: i32,
    /// Row (y down).
    pub y: i32,
}

impl<T: Copy> Default for Batch<T> {
    fn default() -> Batch<T> {
        Batch::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_hold_every_covered_row_once_in_order() {
        // Rows 0..=200, every third without pixels.
        let covered = |py: i64| (py % 3 != 2).then_some(Run { row: py as usize * 10, py, xl: py, xr: py + 1 });
        let (mut next, mut seen, mut batches) = (0, Vec::new(), 0);
        let mut runs = Runs::new();
        while next <= 200 {
            let batch = runs.fill(&mut next, 200, covered);
            assert!(batch.len() <= BATCH);
            seen.extend_from_slice(batch);
            batches += 1;
        }
        let expected: Vec<Run> = (0..=200).filter_map(covered).collect();
        assert_eq!(seen, expected);
        // 134 covered rows: batches of 64, 64 and 6.
        assert_eq!(batches, 3);
    }
}

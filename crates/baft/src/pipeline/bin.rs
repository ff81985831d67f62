//! Binning: triangles sorted into bands of rows, in submission order.
//!
//! The screen is cut into bands of [`BAND`] whole rows; each triangle is
//! appended to the bin of every band its bounds overlap. Clears go to every
//! band. The rasterizer then works one band per task, each band's entries in
//! the order they were issued, so every pixel sees its fragments in GL order
//! and the image is the same whatever the number of threads.

use super::setup::Triangle;

/// Band height in rows. Even, so that 2x2 quads never straddle two bands;
/// small enough that a band's colour, depth and stencil (16 rows of 1920
/// pixels: 276 KiB) stay in a core's cache while its triangles are drawn,
/// and that a frame has many bands to share among threads.
pub(crate) const BAND: i32 = 16;

/// A bin entry: a triangle (set-up task and index within it) or a clear
/// (index of the command in the frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Entry(u64);

/// What an [`Entry`] stands for.
pub(crate) enum Item {
    Triangle(usize, usize),
    Clear(usize),
}

const CLEAR: u64 = 1 << 63;

impl Entry {
    pub fn triangle(job: usize, index: usize) -> Self {
        debug_assert!(job < 1 << 31 && index < 1 << 32);
        Entry(((job as u64) << 32) | index as u64)
    }

    pub fn clear(command: usize) -> Self {
        Entry(CLEAR | command as u64)
    }

    #[inline]
    pub fn get(self) -> Item {
        if self.0 & CLEAR != 0 {
            Item::Clear((self.0 & !CLEAR) as usize)
        } else {
            Item::Triangle((self.0 >> 32) as usize, (self.0 & 0xffff_ffff) as usize)
        }
    }
}

/// Per-band lists of entries; the lists keep their memory between frames.
#[derive(Default)]
pub(crate) struct Bins {
    bands: usize,
    bins: Vec<Vec<Entry>>,
}

impl Bins {
    /// Empties the bins for a target `height` rows high.
    pub fn reset(&mut self, height: u32) {
        self.bands = (height as usize).div_ceil(BAND as usize);
        if self.bins.len() < self.bands {
            self.bins.resize_with(self.bands, Vec::new);
        }
        for bin in &mut self.bins[..self.bands] {
            bin.clear();
        }
    }

    /// Adds `entry` for the triangle `tri` to the bands its bounds overlap.
    pub fn add(&mut self, entry: Entry, tri: &Triangle) {
        let [_, y0, _, y1] = tri.bounds;
        for b in (y0 / BAND) as usize..=((y1 - 1) / BAND) as usize {
            self.bins[b].push(entry);
        }
    }

    /// Adds `entry` to every band.
    pub fn add_everywhere(&mut self, entry: Entry) {
        for bin in &mut self.bins[..self.bands] {
            bin.push(entry);
        }
    }

    /// The entries of band `b`, in order.
    pub fn band(&self, b: usize) -> &[Entry] {
        &self.bins[b]
    }
}

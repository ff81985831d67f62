//! Binning: triangles sorted into screen tiles, in submission order.
//!
//! The screen is cut into [`TILE`]x[`TILE`] pixel tiles; each triangle is
//! appended to the bin of every tile its bounds overlap, unless one edge
//! function shows the tile lies wholly outside it. The rasterizer then
//! works one band of tiles (one tile row) per task, each tile's triangles in
//! the order they were drawn, so every pixel sees its fragments in GL order
//! and the image is the same whatever the number of threads.

use super::setup::Triangle;

/// Tile side in pixels. Smaller tiles balance threads better (a tile row is
/// the unit of work); larger ones bin each triangle fewer times. At 32, a
/// 1080-row image has 34 bands.
pub(crate) const TILE: i32 = 32;

/// Per-tile lists of triangle indices.
pub(crate) struct Bins {
    pub tiles_x: usize,
    pub bins: Vec<Vec<u32>>,
}

impl Bins {
    pub fn new(width: u32, height: u32) -> Self {
        let tiles_x = (width as usize).div_ceil(TILE as usize);
        let tiles_y = (height as usize).div_ceil(TILE as usize);
        Bins {
            tiles_x,
            bins: vec![Vec::new(); tiles_x * tiles_y],
        }
    }

    /// Adds triangle number `index` to the tiles it may cover.
    pub fn add(&mut self, index: u32, tri: &Triangle) {
        let [x0, y0, x1, y1] = tri.bounds;
        for ty in (y0 / TILE) as usize..=((y1 - 1) / TILE) as usize {
            for tx in (x0 / TILE) as usize..=((x1 - 1) / TILE) as usize {
                let rect = tile_rect(tx, ty);
                if !outside_an_edge(tri, rect) {
                    self.bins[ty * self.tiles_x + tx].push(index);
                }
            }
        }
    }

    /// The bin of tile (`tx`, `ty`).
    pub fn bin(&self, tx: usize, ty: usize) -> &[u32] {
        &self.bins[ty * self.tiles_x + tx]
    }
}

/// The pixel rectangle `x0, y0, x1, y1` of tile (`tx`, `ty`) (it may reach
/// past the image's edge; triangle bounds never do).
pub(crate) fn tile_rect(tx: usize, ty: usize) -> [i32; 4] {
    let (x, y) = (tx as i32 * TILE, ty as i32 * TILE);
    [x, y, x + TILE, y + TILE]
}

/// Whether every pixel centre of `rect` is outside one of `tri`'s edges:
/// the edge function is linear, so its largest value over the rectangle is
/// at the corner its gradient points to.
fn outside_an_edge(tri: &Triangle, [x0, y0, x1, y1]: [i32; 4]) -> bool {
    tri.edges.iter().any(|e| {
        let x = if e.step_x > 0 { x1 - 1 } else { x0 };
        let y = if e.step_y > 0 { y1 - 1 } else { y0 };
        e.at(x, y) < 0
    })
}

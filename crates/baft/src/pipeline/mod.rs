//! The pipeline of the lecture's figure 10, stage by stage:
//!
//! ```text
//! Vertex ─► vertex ─► clip ─► setup ─► bin ─► raster ─► fragment ─► target
//!           (modelview,  (six    (÷w, viewport,  (tiles)  (2x2 quads,   (tex env,
//!            lighting,    planes, facing, edge            perspective-  alpha, depth,
//!            projection)  attrs)  and plane eqs)          correct)      blend, write)
//! ```
//!
//! A [`Frame`] collects draws: [`Frame::draw`] runs the geometry stages at
//! once (vertex → clip → setup → bin) and keeps only the set-up triangles in
//! per-tile bins. [`Renderer::render`] then rasterizes the bins into a
//! [`Target`], one tile row per task on a rayon pool; each pixel receives its
//! fragments in drawing order, so the image does not depend on the number
//! of threads.

pub mod state;

mod bin;
mod clip;
mod fragment;
mod raster;
mod setup;
mod target;
mod vertex;

pub use state::{
    AlphaTest, Blend, BlendFactor, CompareFunc, CullFace, DepthState, DrawState, FrontFace,
    MAX_TEXTURE_UNITS, PolygonOffset, Primitive, ShadeModel, ShadowTest, StencilOp, StencilState,
    TexEnv, TexEnvMode, TexGen, TexGenMode, TextureUnit, Viewport,
};
pub use target::{MAX_TARGET_PIXELS, MAX_TARGET_SIZE, Target, check_size};
pub use vertex::Vertex;

use rayon::prelude::*;

use crate::error::{Error, Result};
use bin::{Bins, TILE, tile_rect};
use fragment::Shader;
use raster::Band;
use setup::{Plane, Setup, Triangle};
use vertex::{ClipVertex, VertexStage};

/// Draws collected for one target, set up and binned, ready to rasterize.
pub struct Frame {
    width: u32,
    height: u32,
    draws: Vec<DrawState>,
    triangles: Vec<Triangle>,
    planes: Vec<Plane>,
    bins: Bins,
}

/// Counts of what a frame holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    pub draws: usize,
    /// Triangles after clipping and culling.
    pub triangles: usize,
}

impl Frame {
    /// An empty frame for a `width`x`height` target.
    pub fn new(width: u32, height: u32) -> Result<Self> {
        check_size(width, height)?;
        Ok(Frame {
            width,
            height,
            draws: Vec::new(),
            triangles: Vec::new(),
            planes: Vec::new(),
            bins: Bins::new(width, height),
        })
    }

    /// A frame for `target`'s size.
    pub fn for_target(target: &Target) -> Self {
        Frame::new(target.width(), target.height()).expect("a target has a valid size")
    }

    pub fn stats(&self) -> FrameStats {
        FrameStats {
            draws: self.draws.len(),
            triangles: self.triangles.len(),
        }
    }

    /// Draws `vertices` as `primitive` with `state`, like a
    /// `glBegin(primitive)` … `glEnd()` block. Vertices with non-finite
    /// coordinates drop the triangles that use them.
    pub fn draw(&mut self, state: &DrawState, primitive: Primitive, vertices: &[Vertex]) {
        if vertices.len() < 3 {
            return;
        }
        let stage = VertexStage::new(state);
        let layout = stage.layout;
        let processed: Vec<ClipVertex> = vertices.iter().map(|v| stage.run(v)).collect();
        let setup = Setup::new(state, layout, self.width, self.height);
        let draw = self.draws.len() as u32;
        let flat = state.shade_model == ShadeModel::Flat;
        let (triangles, planes, bins) = (&mut self.triangles, &mut self.planes, &mut self.bins);
        vertex::assemble(primitive, processed.len(), |[a, b, c], provoking| {
            let mut tri = [processed[a], processed[b], processed[c]];
            if tri.iter().any(|v| !v.clip.is_finite()) {
                return;
            }
            if flat {
                // Flat shading: the provoking vertex's colours everywhere
                // (clipping then interpolates equal values, keeping them).
                let colors = processed[provoking].var;
                for v in &mut tri {
                    layout.copy_colors(&colors, &mut v.var);
                }
            }
            let clipped = clip::clip_triangle([&tri[0], &tri[1], &tri[2]], layout.total);
            setup.clipped(draw, tri, clipped, planes, |t| {
                let index = triangles.len() as u32;
                bins.add(index, &t);
                triangles.push(t);
            });
        });
        self.draws.push(state.clone());
    }
}

/// The most worker threads a [`Renderer`] starts.
pub const MAX_THREADS: usize = 1024;

/// Rasterizes frames on a pool of threads.
pub struct Renderer {
    pool: rayon::ThreadPool,
}

impl Renderer {
    /// A renderer with `threads` worker threads (0: one per core), at most
    /// [`MAX_THREADS`].
    pub fn new(threads: usize) -> Result<Self> {
        if threads > MAX_THREADS {
            return Err(Error::Limits(format!(
                "{threads} threads are more than baft starts (at most {MAX_THREADS})"
            )));
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| Error::Parameter(format!("cannot start {threads} threads: {e}")))?;
        Ok(Renderer { pool })
    }

    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    /// Rasterizes everything drawn into `frame` onto `target`.
    pub fn render(&self, frame: &Frame, target: &mut Target) -> Result<()> {
        if (frame.width, frame.height) != (target.width(), target.height()) {
            return Err(Error::Parameter(format!(
                "a frame for {}x{} cannot be rendered into a {}x{} target",
                frame.width,
                frame.height,
                target.width(),
                target.height()
            )));
        }
        let shaders: Vec<Shader<'_>> = frame
            .draws
            .iter()
            .map(|d| Shader::new(d, &vertex::Layout::new(d)))
            .collect();
        let width = frame.width as usize;
        let band_len = width * TILE as usize;
        let bins = &frame.bins;
        let (color, depth, stencil) = (&mut target.color, &mut target.depth, &mut target.stencil);
        self.pool.install(|| {
            color
                .par_chunks_mut(band_len)
                .zip(depth.par_chunks_mut(band_len))
                .zip(stencil.par_chunks_mut(band_len))
                .enumerate()
                .for_each(|(ty, ((color, depth), stencil))| {
                    let mut band = Band {
                        color,
                        depth,
                        stencil,
                        width,
                        y0: ty as i32 * TILE,
                    };
                    for tx in 0..bins.tiles_x {
                        let rect = tile_rect(tx, ty);
                        for &t in bins.bin(tx, ty) {
                            let tri = &frame.triangles[t as usize];
                            let shader = &shaders[tri.draw as usize];
                            raster::triangle(tri, shader, &frame.planes, &mut band, rect);
                        }
                    }
                });
        });
        Ok(())
    }
}

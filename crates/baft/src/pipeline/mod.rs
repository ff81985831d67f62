//! The pipeline of the lecture's figure 10, stage by stage:
//!
//! ```text
//! Vertex ─► vertex ─► clip ─► setup ─► bin ─► raster ─► fragment ─► target
//!           (modelview,  (six    (÷w, viewport,  (bands)  (2x2 quads,   (tex env,
//!            lighting,    planes, facing, edge            perspective-  alpha, depth,
//!            projection)  attrs)  and plane eqs)          correct)      blend, write)
//! ```
//!
//! A [`Frame`] records commands as a GL program issues them: clears
//! ([`Frame::clear`]) and draws ([`Frame::draw`], a `glBegin`…`glEnd`
//! block with its state). [`Renderer::render`] then runs every stage on a
//! rayon pool: the vertex stage over chunks of vertices, assembly, clipping
//! and setup over chunks of triangles, binning of the set-up triangles into
//! bands of rows in drawing order, and rasterization one band per task.
//! Each pixel receives its fragments in drawing order, so the image does
//! not depend on the number of threads.
//!
//! A renderer keeps its working memory (processed vertices, triangles,
//! bins) from one frame to the next, and a frame its recorded draws, so
//! that rendering frame after frame allocates nothing once they have grown
//! to the scene's size.

pub mod state;

mod bin;
mod clip;
mod fast;
mod fragment;
mod raster;
mod setup;
mod target;
mod vertex;
mod wire;

pub use state::{
    AlphaTest, Blend, BlendFactor, ColorMaterial, ColorMaterialMode, CompareFunc, CullFace,
    DepthCompare, DepthState, DrawState, FragmentView, FrontFace, MAX_TEXTURE_UNITS, MIP_COLORS,
    OVERDRAW_COLORS, PolygonOffset, Primitive, ShadeModel, ShadowTest, StencilOp, StencilState,
    TexEnv, TexEnvMode, TexGen, TexGenMode, TextureUnit, Viewport,
};
pub use target::{MAX_TARGET_PIXELS, MAX_TARGET_SIZE, Target, check_size};
pub use vertex::Vertex;
pub use wire::WIREFRAME_COLORS;

use std::ops::Range;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use glam::Vec4;
use rayon::prelude::*;

use crate::error::{Error, Result};
use bin::{BAND, Bins, Entry};
use fragment::Shader;
use raster::Band;
use setup::{Plane, Setup, Triangle};
use vertex::{ClipVertex, Layout, VertexStage};

/// What a `glClear` clears, and to what: the buffers named, through the
/// write masks, inside the scissor box (GL 1.5 §4.2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clear {
    /// RGBA in [0, 1] (`glClearColor`).
    pub color: Option<Vec4>,
    /// Clamped to [0, 1] (`glClearDepth`).
    pub depth: Option<f32>,
    /// `glClearStencil`.
    pub stencil: Option<u8>,
    /// Which of R, G, B, A the colour clear writes (`glColorMask`).
    pub color_mask: [bool; 4],
    /// Which stencil bits it writes (`glStencilMask`).
    pub stencil_mask: u8,
    /// Only pixels in this box, in target rows (x0, y0, x1, y1, top row
    /// first, exclusive ends): the scissor box when the scissor test is on.
    pub rect: Option<[i32; 4]>,
}

impl Default for Clear {
    /// Nothing cleared; every mask open; the whole target.
    fn default() -> Self {
        Clear {
            color: None,
            depth: None,
            stencil: None,
            color_mask: [true; 4],
            stencil_mask: 0xff,
            rect: None,
        }
    }
}

impl Clear {
    /// Colour and depth, as `glClear(COLOR | DEPTH)` with these values.
    pub fn color_and_depth(color: Vec4, depth: f32) -> Self {
        Clear {
            color: Some(color),
            depth: Some(depth),
            ..Clear::default()
        }
    }
}

/// One recorded draw: its state and its vertices in the frame's list.
#[derive(Clone)]
struct Draw {
    state: DrawState,
    primitive: Primitive,
    /// The draw's vertices' indices among the frame's processed vertices.
    vertices: Range<usize>,
    /// Where they are read from.
    source: Source,
}

/// Where a draw's vertices are kept.
#[derive(Clone, Debug)]
enum Source {
    /// In the frame's own vertices, from this index.
    Copied(usize),
    /// In memory the frame shares with its recorder (a scene's meshes):
    /// recording them copies nothing.
    Shared(Arc<[Vertex]>),
}

/// A recorded command, in the order it was issued.
#[derive(Clone, Copy, Debug)]
enum Command {
    /// Draw number `n`.
    Draw(usize),
    Clear(Clear),
}

/// Commands recorded for one target, to be rendered by a [`Renderer`].
pub struct Frame {
    width: u32,
    height: u32,
    commands: Vec<Command>,
    /// The draws; only the first `used` are live, the rest are kept so that
    /// recording the next frame reuses their memory.
    draws: Vec<Draw>,
    used: usize,
    /// The copied draws' vertices.
    vertices: Vec<Vertex>,
    /// Every draw's vertices, copied or shared.
    total: usize,
    /// The `tiles` learning view: each band tinted by the thread that
    /// rendered it.
    tiles: bool,
}

/// Counts of what a frame holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    pub draws: usize,
    pub vertices: usize,
}

impl Frame {
    /// An empty frame for a `width`x`height` target.
    pub fn new(width: u32, height: u32) -> Result<Self> {
        check_size(width, height)?;
        Ok(Frame {
            width,
            height,
            commands: Vec::new(),
            draws: Vec::new(),
            used: 0,
            vertices: Vec::new(),
            total: 0,
            tiles: false,
        })
    }

    /// A frame for `target`'s size.
    pub fn for_target(target: &Target) -> Self {
        Frame::new(target.width(), target.height()).expect("a target has a valid size")
    }

    /// Forgets every command (and the `tiles` view), keeping the memory
    /// for the next frame; the frame is then for a `width`x`height` target.
    pub fn reset(&mut self, width: u32, height: u32) -> Result<()> {
        check_size(width, height)?;
        (self.width, self.height) = (width, height);
        self.commands.clear();
        self.vertices.clear();
        self.total = 0;
        self.tiles = false;
        for draw in &mut self.draws[..self.used] {
            // Shared vertices are let go of (their owner keeps them).
            draw.source = Source::Copied(0);
        }
        self.used = 0;
        Ok(())
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    /// The `tiles` learning view: once rendered, each band of [`BAND_ROWS`]
    /// rows (baft's unit of parallel work) is tinted with the colour of the
    /// thread that rendered it ([`THREAD_COLORS`]) and its top row drawn
    /// dark. Which thread takes which band changes from run to run; the
    /// picture under the tint does not.
    pub fn show_tiles(&mut self, on: bool) {
        self.tiles = on;
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn stats(&self) -> FrameStats {
        FrameStats {
            draws: self.used,
            vertices: self.total,
        }
    }

    /// Clears the target's buffers, like `glClear`, at this point of the
    /// command stream, through the clear's masks and box.
    pub fn clear(&mut self, clear: Clear) {
        self.commands.push(Command::Clear(clear));
    }

    /// Draws `vertices` as `primitive` with `state`, like a
    /// `glBegin(primitive)` … `glEnd()` block. Vertices with non-finite
    /// coordinates drop the triangles that use them.
    pub fn draw(&mut self, state: &DrawState, primitive: Primitive, vertices: &[Vertex]) {
        if vertex::triangle_count(primitive, vertices.len()) == 0 {
            return;
        }
        let start = self.vertices.len();
        self.vertices.extend_from_slice(vertices);
        self.push_draw(state, primitive, vertices.len(), Source::Copied(start));
    }

    /// [`Frame::draw`] of vertices the frame shares rather than copies
    /// (a mesh drawn frame after frame: recording it costs the same for
    /// 3 vertices or 300,000).
    pub fn draw_shared(
        &mut self,
        state: &DrawState,
        primitive: Primitive,
        vertices: &Arc<[Vertex]>,
    ) {
        if vertex::triangle_count(primitive, vertices.len()) == 0 {
            return;
        }
        self.push_draw(
            state,
            primitive,
            vertices.len(),
            Source::Shared(Arc::clone(vertices)),
        );
    }

    fn push_draw(&mut self, state: &DrawState, primitive: Primitive, n: usize, source: Source) {
        let range = self.total..self.total + n;
        self.total += n;
        if let Some(slot) = self.draws.get_mut(self.used) {
            // `clone_from` reuses the slot's allocations (texture units,
            // lights) where it can.
            slot.state.clone_from(state);
            slot.primitive = primitive;
            slot.vertices = range;
            slot.source = source;
        } else {
            self.draws.push(Draw {
                state: state.clone(),
                primitive,
                vertices: range,
                source,
            });
        }
        self.commands.push(Command::Draw(self.used));
        self.used += 1;
    }

    /// Vertices `range` (indices among the processed vertices) of `draw`.
    fn vertices_of<'a>(&'a self, draw: &'a Draw, range: Range<usize>) -> &'a [Vertex] {
        let (lo, hi) = (
            range.start - draw.vertices.start,
            range.end - draw.vertices.start,
        );
        match &draw.source {
            Source::Copied(start) => &self.vertices[start + lo..start + hi],
            Source::Shared(vertices) => &vertices[lo..hi],
        }
    }

    fn live_draws(&self) -> &[Draw] {
        &self.draws[..self.used]
    }
}

/// Wall-clock time spent in each stage, summed over the frames rendered
/// since the last [`Renderer::take_times`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Modelview, lighting, texgen and projection of every vertex.
    pub vertex: Duration,
    /// Assembly into triangles, clipping, perspective division, viewport
    /// and triangle setup.
    pub setup: Duration,
    /// Sorting the triangles into bands.
    pub binning: Duration,
    /// Clears, rasterization and every per-fragment operation.
    pub raster: Duration,
    /// Frames rendered.
    pub frames: u64,
    /// Triangles set up (after clipping and culling).
    pub triangles: u64,
}

impl StageTimes {
    /// The sum of the stages.
    pub fn total(&self) -> Duration {
        self.vertex + self.setup + self.binning + self.raster
    }
}

impl std::ops::AddAssign for StageTimes {
    fn add_assign(&mut self, o: Self) {
        self.vertex += o.vertex;
        self.setup += o.setup;
        self.binning += o.binning;
        self.raster += o.raster;
        self.frames += o.frames;
        self.triangles += o.triangles;
    }
}

/// The most worker threads a [`Renderer`] starts.
pub const MAX_THREADS: usize = 1024;

/// Vertices per vertex-stage task.
const VERTEX_CHUNK: usize = 512;
/// Triangles per setup task.
const SETUP_CHUNK: usize = 256;

/// A setup task: triangles `triangles` of draw `draw`.
#[derive(Clone, Debug)]
struct SetupJob {
    draw: usize,
    triangles: Range<usize>,
}

/// What a setup task produced.
#[derive(Default)]
struct SetupOut {
    triangles: Vec<Triangle>,
    planes: Vec<Plane>,
    /// The `wireframe` view's edges.
    edges: Vec<wire::WireEdge>,
}

/// Memory a renderer keeps between frames.
#[derive(Default)]
struct Scratch {
    processed: Vec<ClipVertex>,
    jobs: Vec<SetupJob>,
    outs: Vec<SetupOut>,
    bins: Bins,
    /// The memory of the frame's shaders, always empty between frames (a
    /// shader borrows its frame, see [`recycle`]).
    shaders: Vec<Shader<'static>>,
}

/// An empty vector of `T<'b>` in the memory of `v`'s `T<'a>`: the elements
/// are dropped and the allocation is kept (`collect` reuses a vector's
/// buffer in place when the element layouts match, as here). Lets a
/// renderer keep memory for values that borrow one frame.
fn recycle<'a, 'b>(mut v: Vec<Shader<'a>>) -> Vec<Shader<'b>> {
    v.clear();
    v.into_iter()
        .map(|_| unreachable!("the vector is empty"))
        .collect()
}

/// Renders frames on a pool of threads.
pub struct Renderer {
    pool: rayon::ThreadPool,
    /// Whether draws may take the specialised 8-lane fragment path.
    fast_paths: bool,
    scratch: Mutex<Scratch>,
    times: Mutex<StageTimes>,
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
        Ok(Renderer {
            pool,
            fast_paths: true,
            scratch: Mutex::new(Scratch::default()),
            times: Mutex::new(StageTimes::default()),
        })
    }

    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    /// This renderer with the specialised fragment paths on (the default)
    /// or off. Off, every fragment goes through the per-pixel reference
    /// code; the images are the same either way, bit for bit (tests check
    /// it), only slower.
    pub fn with_fast_paths(mut self, on: bool) -> Self {
        self.fast_paths = on;
        self
    }

    /// The time spent per stage since the last call (or since the renderer
    /// was made), and starts counting afresh.
    pub fn take_times(&self) -> StageTimes {
        std::mem::take(&mut *self.times.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// Renders everything recorded in `frame` onto `target`.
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
        // The scratch memory is this renderer's; a render on another thread
        // waits (a poisoned lock only means an earlier render panicked).
        let mut scratch = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        let scratch = &mut *scratch;
        let mut times = StageTimes {
            frames: 1,
            ..StageTimes::default()
        };
        self.pool.install(|| {
            let start = Instant::now();
            process_vertices(frame, &mut scratch.processed);
            let vertex_done = Instant::now();
            times.vertex = vertex_done - start;

            set_up(
                frame,
                &scratch.processed,
                &mut scratch.jobs,
                &mut scratch.outs,
            );
            let setup_done = Instant::now();
            times.setup = setup_done - vertex_done;

            let outs = &scratch.outs[..scratch.jobs.len()];
            scratch.bins.reset(frame.height);
            let mut job = 0;
            for (i, command) in frame.commands.iter().enumerate() {
                match *command {
                    Command::Clear(_) => scratch.bins.add_everywhere(Entry::clear(i)),
                    Command::Draw(d) => {
                        while job < scratch.jobs.len() && scratch.jobs[job].draw == d {
                            for (t, tri) in outs[job].triangles.iter().enumerate() {
                                scratch.bins.add(Entry::triangle(job, t), tri);
                            }
                            job += 1;
                        }
                    }
                }
            }
            times.triangles = outs.iter().map(|o| o.triangles.len() as u64).sum();
            let binning_done = Instant::now();
            times.binning = binning_done - setup_done;

            let mut shaders = recycle(std::mem::take(&mut scratch.shaders));
            shaders.extend(frame.live_draws().iter().map(|d| {
                let mut shader = Shader::new(&d.state, &Layout::new(&d.state));
                if !self.fast_paths {
                    shader.fast = None;
                }
                shader
            }));
            rasterize(frame, outs, &scratch.bins, &shaders, target);
            if outs.iter().any(|o| !o.edges.is_empty()) {
                wire::draw(outs.iter().flat_map(|o| o.edges.iter().copied()), target);
            }
            scratch.shaders = recycle(shaders);
            times.raster = binning_done.elapsed();
        });
        *self.times.lock().unwrap_or_else(|e| e.into_inner()) += times;
        Ok(())
    }
}

impl Renderer {
    /// [`Target::write_rgb8`] on this renderer's threads, a band of rows
    /// each (the same bytes).
    pub fn write_rgb8(&self, target: &Target, out: &mut Vec<u8>) {
        let pixels = target.pixels();
        out.resize(pixels.len() * 3, 0);
        let band = target.width() as usize * BAND as usize;
        self.pool.install(|| {
            out.par_chunks_mut(band * 3)
                .zip(pixels.par_chunks(band))
                .for_each(|(out, pixels)| target::rgb8(pixels, out));
        });
    }
}

/// The vertex stage over every draw's vertices, in parallel chunks.
fn process_vertices(frame: &Frame, processed: &mut Vec<ClipVertex>) {
    let draws = frame.live_draws();
    processed.resize(frame.total, ClipVertex::ZERO);
    processed
        .par_chunks_mut(VERTEX_CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            let first = c * VERTEX_CHUNK;
            let chunk = first..first + out.len();
            // The draws this chunk of vertices belongs to, in order.
            let d0 = draws.partition_point(|d| d.vertices.end <= chunk.start);
            for draw in draws[d0..]
                .iter()
                .take_while(|d| d.vertices.start < chunk.end)
            {
                let stage = VertexStage::new(&draw.state);
                let lo = draw.vertices.start.max(chunk.start);
                let hi = draw.vertices.end.min(chunk.end);
                for (o, v) in out[lo - first..hi - first]
                    .iter_mut()
                    .zip(frame.vertices_of(draw, lo..hi))
                {
                    stage.run_into(v, o);
                }
            }
        });
}

/// The convex polygon the clipper makes of the triangle with clip
/// coordinates `tri` (digest §5), each vertex with whether the edge from it
/// to the next was made by clipping; empty where nothing is left. For the
/// lecture's `pipeline` figure, which shows the real clipper's output.
pub(crate) fn clipped_polygon(tri: [Vec4; 3]) -> Vec<(Vec4, bool)> {
    let [a, b, c] = tri.map(|clip| ClipVertex {
        clip,
        ..ClipVertex::ZERO
    });
    match clip::clip_triangle([&a, &b, &c], 0) {
        clip::Clipped::Outside => Vec::new(),
        clip::Clipped::Inside => tri.iter().map(|&v| (v, false)).collect(),
        clip::Clipped::Polygon(poly) => poly
            .vertices()
            .iter()
            .enumerate()
            .map(|(i, v)| (v.clip, poly.edge_made_by_clipping(i)))
            .collect(),
    }
}

/// Assembly, clipping and setup of every draw's triangles, in parallel
/// chunks; `jobs[k]`'s triangles go to `outs[k]`, jobs in drawing order.
fn set_up(
    frame: &Frame,
    processed: &[ClipVertex],
    jobs: &mut Vec<SetupJob>,
    outs: &mut Vec<SetupOut>,
) {
    jobs.clear();
    for (d, draw) in frame.live_draws().iter().enumerate() {
        let n = vertex::triangle_count(draw.primitive, draw.vertices.len());
        for start in (0..n).step_by(SETUP_CHUNK) {
            jobs.push(SetupJob {
                draw: d,
                triangles: start..(start + SETUP_CHUNK).min(n),
            });
        }
    }
    if outs.len() < jobs.len() {
        outs.resize_with(jobs.len(), SetupOut::default);
    }
    let draws = frame.live_draws();
    outs[..jobs.len()]
        .par_iter_mut()
        .zip(jobs.par_iter())
        .for_each(|(out, job)| {
            out.triangles.clear();
            out.planes.clear();
            out.edges.clear();
            let draw = &draws[job.draw];
            let state = &draw.state;
            let wireframe = state.view == Some(FragmentView::Wireframe);
            let layout = Layout::new(state);
            let points_or_lines = draw.primitive.is_point_or_line();
            let mut setup = Setup::new(state, layout, frame.width, frame.height);
            if points_or_lines {
                setup = setup.for_points_and_lines();
            }
            let n = draw.vertices.len();
            let flat = state.shade_model == ShadeModel::Flat;
            let vertices = &processed[draw.vertices.clone()];
            for k in job.triangles.clone() {
                let ([a, b, c], provoking) = vertex::triangle_at(draw.primitive, k, n);
                let corners = [&vertices[a], &vertices[b], &vertices[c]];
                if corners.iter().any(|v| !v.clip.is_finite()) {
                    continue;
                }
                // The vertices are read where they are (a copy is 200 bytes
                // each), except under flat shading, which gives the three
                // copies the provoking vertex's colours (clipping then
                // interpolates equal values, keeping them).
                let flat_copies;
                let tri = if flat {
                    let colors = &vertices[provoking].var;
                    let mut copies = corners.map(|v| *v);
                    for v in &mut copies {
                        layout.copy_colors(colors, &mut v.var);
                    }
                    flat_copies = copies;
                    [&flat_copies[0], &flat_copies[1], &flat_copies[2]]
                } else {
                    corners
                };
                if points_or_lines {
                    let SetupOut {
                        triangles, planes, ..
                    } = &mut *out;
                    // A point is its vertex three times; a segment [a, b, b].
                    let end = (a != b).then_some(tri[1]);
                    setup.point_or_line(job.draw as u32, tri[0], end, layout.total, planes, |t| {
                        triangles.push(t)
                    });
                    continue;
                }
                let clipped = clip::clip_triangle(tri, layout.total);
                let SetupOut {
                    triangles,
                    planes,
                    edges,
                } = &mut *out;
                let before = triangles.len();
                setup.clipped(job.draw as u32, tri, &clipped, planes, |t| {
                    triangles.push(t)
                });
                // The outline of what is drawn: not of culled triangles.
                if wireframe && triangles.len() > before {
                    setup.outline(tri, &clipped, edges);
                }
            }
        });
}

/// Rows per band, the unit of parallel work (the `tiles` view shows them).
pub const BAND_ROWS: u32 = BAND as u32;

/// The colours of threads 0, 1, 2, … in the `tiles` view (then again).
pub const THREAD_COLORS: [[u8; 3]; 6] = [
    [230, 30, 30],
    [30, 160, 230],
    [40, 200, 60],
    [240, 200, 0],
    [170, 60, 230],
    [250, 120, 20],
];

/// The `tiles` view's mark on a band rendered by `thread`: 40% of the
/// thread's colour over the picture, and a dark top row.
fn tint_band(band: &mut Band<'_>, thread: usize) {
    let c = THREAD_COLORS[thread % THREAD_COLORS.len()].map(u16::from);
    for (i, p) in band.color.iter_mut().enumerate() {
        if i < band.width {
            *p = [0, 0, 0, 255];
            continue;
        }
        for k in 0..3 {
            p[k] = ((u16::from(p[k]) * 3 + c[k] * 2 + 2) / 5) as u8;
        }
    }
}

/// Rasterizes the bins, one band of rows per task.
fn rasterize(
    frame: &Frame,
    outs: &[SetupOut],
    bins: &Bins,
    shaders: &[Shader<'_>],
    target: &mut Target,
) {
    let width = frame.width as usize;
    let band_len = width * BAND as usize;
    let (color, depth, stencil) = (&mut target.color, &mut target.depth, &mut target.stencil);
    color
        .par_chunks_mut(band_len)
        .zip(depth.par_chunks_mut(band_len))
        .zip(stencil.par_chunks_mut(band_len))
        .enumerate()
        // One band per task: bands differ widely in work (a picture's
        // middle holds more than its edges), and rayon's halving would
        // otherwise hand each thread long runs of them.
        .with_max_len(1)
        .for_each(|(b, ((color, depth), stencil))| {
            let mut band = Band {
                color,
                depth,
                stencil,
                width,
                y0: b as i32 * BAND,
            };
            let rows = band.depth.len() / width;
            let rect = [0, band.y0, width as i32, band.y0 + rows as i32];
            let tiles = frame.tiles;
            for entry in bins.band(b) {
                match entry.get() {
                    bin::Item::Clear(i) => {
                        if let Command::Clear(c) = frame.commands[i] {
                            band.clear(&c);
                        }
                    }
                    bin::Item::Triangle(job, t) => {
                        let out = &outs[job];
                        let tri = &out.triangles[t];
                        let shader = &shaders[tri.draw as usize];
                        raster::triangle(tri, shader, &out.planes, &mut band, rect);
                    }
                }
            }
            if tiles {
                tint_band(&mut band, rayon::current_thread_index().unwrap_or(0));
            }
        });
}

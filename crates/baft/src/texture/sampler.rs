//! Texture sampling: wrap modes, filters and the level of detail
//! (digest §2 and §11; GL 1.5 §3.8.7–3.8.10).
//!
//! The fixed-function state is data ([`Wrap`], [`MagFilter`], [`MinFilter`],
//! [`SamplerParams`]); a [`Sampler`] is that state prepared once per draw
//! against one texture: the usable levels, their sizes as floats, the
//! magnification switch-over point `c`, and whether the texture is complete.
//! Per fragment it then does only the arithmetic of the spec:
//!
//! * [`Sampler::lod`] turns the derivatives of (s, t) into λ
//!   (§3.8.8 eq. 3.16–3.18), with the LOD bias and the `MIN_LOD`/`MAX_LOD`
//!   clamp;
//! * [`Sampler::sample`] picks magnification (`λ ≤ c`) or minification,
//!   the mip level(s) (eq. 3.20, 3.21), and filters within each level
//!   (`NEAREST`: eq. 3.19; `LINEAR`: eq. 3.22–3.23) after wrapping (§3.8.7).
//!
//! Wrapping follows GL 1.5's formulation: the mode is applied to the
//! coordinate s (REPEAT keeps its fractional part, the clamps clamp it to a
//! range that depends on the level's size), then texel indices are taken,
//! and indices outside the level read the border colour. For LINEAR under
//! REPEAT the two indices wrap modulo the size, so the filter blends across
//! the seam.

use arrayvec::ArrayVec;
use glam::Vec4;

use super::Texture;
use super::image::{Format, TexImage};
use crate::lanes::{
    F, FULL, I, LANES, Mask, QUADS, clamp, float_mask, per_quad, quad, quad_origin,
};

named_enum! {
    /// A wrap mode (GL 1.5 §3.8.7), set separately for s and t.
    Wrap {
        /// The integer part of the coordinate is ignored: the texture tiles.
        Repeat = "repeat",
        /// The coordinate is clamped to [0, 1]; LINEAR then blends the edge
        /// texels with the border colour.
        Clamp = "clamp",
        /// Clamped to [1/2N, 1 − 1/2N]: filtering never reaches the border.
        ClampToEdge = "clamp_to_edge",
        /// Clamped to [−1/2N, 1 + 1/2N]: outside is the border colour.
        ClampToBorder = "clamp_to_border",
        /// Tiles, every other copy mirrored; then clamped as `ClampToEdge`.
        MirroredRepeat = "mirrored_repeat",
    }
}

named_enum! {
    /// The magnification filter (GL 1.5 §3.8.9).
    MagFilter { Nearest = "nearest", Linear = "linear" }
}

named_enum! {
    /// The minification filter (GL 1.5 §3.8.8).
    MinFilter {
        Nearest = "nearest",
        Linear = "linear",
        NearestMipmapNearest = "nearest_mipmap_nearest",
        LinearMipmapNearest = "linear_mipmap_nearest",
        NearestMipmapLinear = "nearest_mipmap_linear",
        LinearMipmapLinear = "linear_mipmap_linear",
    }
}

impl MinFilter {
    /// Whether this filter reads mip levels other than the base level.
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, MinFilter::Nearest | MinFilter::Linear)
    }
}

/// The largest `|LOD bias|` (GL's `MAX_TEXTURE_LOD_BIAS`; llvmpipe's value).
pub const MAX_LOD_BIAS: f32 = 16.0;

/// A texture object's sampling parameters (GL 1.5 table 6.18), with GL's
/// defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplerParams {
    pub wrap_s: Wrap,
    pub wrap_t: Wrap,
    pub mag_filter: MagFilter,
    pub min_filter: MinFilter,
    /// RGBA, each in [0, 1].
    pub border_color: [f32; 4],
    /// `TEXTURE_LOD_BIAS` of the texture object (GL 1.4), added to λ.
    pub lod_bias: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: u32,
    pub max_level: u32,
}

impl Default for SamplerParams {
    fn default() -> Self {
        SamplerParams {
            wrap_s: Wrap::Repeat,
            wrap_t: Wrap::Repeat,
            mag_filter: MagFilter::Linear,
            min_filter: MinFilter::NearestMipmapLinear,
            border_color: [0.0; 4],
            lod_bias: 0.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
        }
    }
}

impl SamplerParams {
    /// The lecture's `setTexture`: NEAREST magnification and minification,
    /// REPEAT in s and t.
    pub fn default_nearest() -> Self {
        SamplerParams {
            mag_filter: MagFilter::Nearest,
            min_filter: MinFilter::Nearest,
            ..SamplerParams::default()
        }
    }
}

/// One level prepared for sampling: its texels and its size as floats.
#[derive(Clone, Copy)]
struct Level<'t> {
    texels: &'t [[u8; 4]],
    width: i32,
    height: i32,
    fwidth: f32,
    fheight: f32,
    /// The index of the last texel, for the vector sampler's clamp.
    last: i32,
}

impl<'t> Level<'t> {
    fn new(image: &'t TexImage) -> Self {
        Level {
            texels: image.texels(),
            width: image.width() as i32,
            height: image.height() as i32,
            fwidth: image.width() as f32,
            fheight: image.height() as f32,
            last: i32::try_from(image.texels().len() - 1).unwrap_or(i32::MAX),
        }
    }
}

/// A texture and its parameters, prepared once per draw for sampling.
pub struct Sampler<'t> {
    /// Held in place, so that preparing a sampler (every draw, every
    /// frame) allocates nothing.
    levels: ArrayVec<Level<'t>, MAX_LEVELS>,
    wrap_s: Wrap,
    wrap_t: Wrap,
    mag: MagFilter,
    min: MinFilter,
    border: Vec4,
    bias: f32,
    min_lod: f32,
    max_lod: f32,
    /// λ above which the minification filter applies (§3.8.9).
    c: f32,
    /// What the vector sampler may skip for this texture.
    channels: Channels,
    /// Whether every level's width, and every level's height, is a power
    /// of two (REPEAT then wraps indices with a mask).
    pow2: [bool; 2],
    /// What the vector sampler runs for this state (`choose_kernel`).
    kernel: LevelsKernel<'t>,
}

/// [`Sampler::sample_levels`]'s code for one state.
type LevelsKernel<'t> = for<'a> fn(&'a Sampler<'t>, F, F, Choice) -> [F; 4];

/// Channels the vector sampler need not compute. With REPEAT on both axes
/// no lane reads the border colour, and then a format that stores alpha
/// 255 (RGB, L: see `Format::convert`) has alpha exactly `1` everywhere
/// (the filters' weighted means of equal values are that value), and one
/// that stores R = G = B (L, LA, I) needs its red channel only.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Channels {
    grey: bool,
    opaque: bool,
}

const INV_255: f32 = 1.0 / 255.0;

/// The most levels a chain has: ⌊log2 MAX_TEXTURE_SIZE⌋ + 1.
const MAX_LEVELS: usize = super::image::MAX_TEXTURE_SIZE.ilog2() as usize + 1;

#[inline]
fn texel_to_vec4(t: [u8; 4]) -> Vec4 {
    Vec4::new(
        f32::from(t[0]),
        f32::from(t[1]),
        f32::from(t[2]),
        f32::from(t[3]),
    ) * INV_255
}

impl<'t> Sampler<'t> {
    /// Prepares `texture` with `params` for sampling; `unit_bias` is the
    /// texture unit's `TEXTURE_LOD_BIAS` (GL 1.4), added to the object's.
    /// Returns `None` if the texture is not complete for these parameters
    /// (§3.8.10): GL then behaves as if texturing were disabled.
    pub fn new(texture: &'t Texture, params: &SamplerParams, unit_bias: f32) -> Option<Self> {
        let mut sampler = Sampler::for_levels(texture.levels(), params, unit_bias)?;
        if (params.wrap_s, params.wrap_t) == (Wrap::Repeat, Wrap::Repeat) {
            let format = texture.format();
            sampler.channels = Channels {
                grey: matches!(
                    format,
                    Format::Luminance | Format::LuminanceAlpha | Format::Intensity
                ),
                opaque: matches!(format, Format::Rgb | Format::Luminance),
            };
        }
        sampler.choose_kernel();
        Some(sampler)
    }

    /// As [`Sampler::new`], for one chain of levels (a cube map's face).
    pub fn for_levels(
        stored: &'t [TexImage],
        params: &SamplerParams,
        unit_bias: f32,
    ) -> Option<Self> {
        let base = params.base_level as usize;
        let base_image = stored.get(base)?;
        let mut levels = ArrayVec::new();
        levels.push(Level::new(base_image));
        if params.min_filter.uses_mipmaps() {
            // Levels base..=q with q = min(p, max_level), p = ⌊log2 max side⌋ + base.
            let p =
                base + super::mipmap::full_chain_len(base_image.width(), base_image.height()) - 1;
            let q = p.min(params.max_level as usize);
            if q < base {
                return None;
            }
            let (mut w, mut h) = (base_image.width(), base_image.height());
            for k in base + 1..=q {
                (w, h) = super::mipmap::next_size(w, h);
                let image = stored.get(k)?;
                if (image.width(), image.height()) != (w, h) {
                    return None;
                }
                levels.push(Level::new(image));
            }
        }
        // §3.8.9: "If the magnification filter is given by LINEAR and the
        // minification filter is given by NEAREST_MIPMAP_NEAREST or
        // NEAREST_MIPMAP_LINEAR, then c = 0.5", so that a minified texture
        // does not look sharper than a magnified one.
        let c = if params.mag_filter == MagFilter::Linear
            && matches!(
                params.min_filter,
                MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear
            ) {
            0.5
        } else {
            0.0
        };
        let pow2 = [
            levels.iter().all(|l| l.width.count_ones() == 1),
            levels.iter().all(|l| l.height.count_ones() == 1),
        ];
        let mut sampler = Sampler {
            levels,
            wrap_s: params.wrap_s,
            wrap_t: params.wrap_t,
            mag: params.mag_filter,
            min: params.min_filter,
            border: Vec4::from_array(params.border_color).clamp(Vec4::ZERO, Vec4::ONE),
            bias: (params.lod_bias + unit_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS),
            // GL leaves MIN_LOD > MAX_LOD undefined; a NaN or crossed pair
            // must not reach `f32::clamp`, which would panic.
            min_lod: if params.min_lod.is_nan() {
                -1000.0
            } else {
                params.min_lod
            },
            max_lod: if params.max_lod.is_nan() {
                1000.0
            } else {
                params.max_lod.max(params.min_lod)
            },
            c,
            channels: Channels::default(),
            pow2,
            kernel: Sampler::sample_levels_any,
        };
        sampler.choose_kernel();
        Some(sampler)
    }

    /// The base level's width and height, the scale from (s, t) to texel
    /// units (u, v) in which ρ is measured.
    pub fn base_size(&self) -> (f32, f32) {
        (self.levels[0].fwidth, self.levels[0].fheight)
    }

    /// λ from the screen-space derivatives of s and t (GL 1.5 §3.8.8):
    /// `ρ = max(√((∂u/∂x)² + (∂v/∂x)²), √((∂u/∂y)² + (∂v/∂y)²))` with
    /// `u = s·w`, `v = t·h` at the base level (eq. 3.17), `λ' = log2 ρ +
    /// bias` (eq. 3.16), clamped to `[MIN_LOD, MAX_LOD]`.
    #[inline]
    pub fn lod(&self, dsdx: f32, dtdx: f32, dsdy: f32, dtdy: f32) -> f32 {
        let (w, h) = self.base_size();
        let (dudx, dvdx, dudy, dvdy) = (dsdx * w, dtdx * h, dsdy * w, dtdy * h);
        let rho2 = (dudx * dudx + dvdx * dvdx).max(dudy * dudy + dvdy * dvdy);
        // log2 √x = ½ log2 x: one logarithm, no square root.
        let lambda = 0.5 * log2(rho2) + self.bias;
        lambda.clamp(self.min_lod, self.max_lod)
    }

    /// The filtered texture value at (s, t) for level of detail `lambda`.
    #[inline]
    pub fn sample(&self, s: f32, t: f32, lambda: f32) -> Vec4 {
        // NaN λ (from NaN coordinates) fails this test: magnification.
        if lambda > self.c {
            self.minify(s, t, lambda)
        } else {
            match self.mag {
                MagFilter::Nearest => self.nearest(&self.levels[0], s, t),
                MagFilter::Linear => self.linear(&self.levels[0], s, t),
            }
        }
    }

    /// Whether λ magnifies (λ ≤ c, §3.8.9; NaN λ too, as in `sample`).
    pub(crate) fn magnifies(&self, lambda: f32) -> bool {
        lambda.is_nan() || lambda <= self.c
    }

    /// Which levels λ reads and how they blend (eq. 3.20, 3.21): the
    /// magnification/minification choice included. Levels are relative to
    /// the base level.
    pub(crate) fn levels_for(&self, lambda: f32) -> LevelChoice {
        let q = self.levels.len() - 1;
        let linear = |minifying: bool| {
            if minifying {
                matches!(
                    self.min,
                    MinFilter::Linear
                        | MinFilter::LinearMipmapNearest
                        | MinFilter::LinearMipmapLinear
                )
            } else {
                self.mag == MagFilter::Linear
            }
        };
        // As in `sample`: NaN λ magnifies.
        if lambda.is_nan() || lambda <= self.c {
            return LevelChoice::One(0, linear(false));
        }
        let lin = linear(true);
        match self.min {
            MinFilter::Nearest | MinFilter::Linear => LevelChoice::One(0, lin),
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
                let d = if lambda <= 0.5 {
                    0
                } else {
                    ((lambda + 0.5).ceil() as usize - 1).min(q)
                };
                LevelChoice::One(d, lin)
            }
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => {
                if lambda >= q as f32 {
                    LevelChoice::One(q, lin)
                } else {
                    let d1 = floor(lambda) as usize;
                    LevelChoice::Two(d1, lambda - floor(lambda), lin)
                }
            }
        }
    }

    /// The size of level `d` (relative to the base level).
    pub(crate) fn level_size(&self, d: usize) -> i32 {
        self.levels[d].width
    }

    /// Texel (i, j) of level `d`, which must be inside it.
    pub(crate) fn texel(&self, d: usize, i: i32, j: i32) -> Vec4 {
        self.fetch(&self.levels[d], i, j)
    }

    fn minify(&self, s: f32, t: f32, lambda: f32) -> Vec4 {
        let q = self.levels.len() - 1; // relative to the base level
        match self.min {
            MinFilter::Nearest => self.nearest(&self.levels[0], s, t),
            MinFilter::Linear => self.linear(&self.levels[0], s, t),
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
                // eq. 3.20: d = ⌈λ + ½⌉ − 1 for λ > ½, else the base level.
                let d = if lambda <= 0.5 {
                    0
                } else {
                    ((lambda + 0.5).ceil() as usize - 1).min(q)
                };
                self.filter_level(d, s, t)
            }
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => {
                // eq. 3.21: blend levels ⌊λ⌋ and ⌊λ⌋ + 1 by frac(λ).
                if lambda >= q as f32 {
                    return self.filter_level(q, s, t);
                }
                let d1 = floor(lambda) as usize;
                let f = lambda - floor(lambda);
                let t1 = self.filter_level(d1, s, t);
                let t2 = self.filter_level(d1 + 1, s, t);
                t1 + (t2 - t1) * f
            }
        }
    }

    #[inline]
    fn filter_level(&self, d: usize, s: f32, t: f32) -> Vec4 {
        let level = &self.levels[d];
        match self.min {
            MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear => {
                self.nearest(level, s, t)
            }
            _ => self.linear(level, s, t),
        }
    }

    #[inline]
    fn fetch(&self, level: &Level<'_>, i: i32, j: i32) -> Vec4 {
        if i < 0 || j < 0 || i >= level.width || j >= level.height {
            return self.border;
        }
        texel_to_vec4(level.texels[(j * level.width + i) as usize])
    }

    /// GL 1.5 eq. 3.19: the texel containing (u, v).
    fn nearest(&self, level: &Level<'_>, s: f32, t: f32) -> Vec4 {
        let i = nearest_index(wrap_coord(s, level.fwidth, self.wrap_s));
        let j = nearest_index(wrap_coord(t, level.fheight, self.wrap_t));
        self.fetch(level, i, j)
    }

    /// GL 1.5 eq. 3.22–3.23: the 2x2 texels around (u − ½, v − ½), weighted.
    fn linear(&self, level: &Level<'_>, s: f32, t: f32) -> Vec4 {
        let u = wrap_coord(s, level.fwidth, self.wrap_s).u - 0.5;
        let v = wrap_coord(t, level.fheight, self.wrap_t).u - 0.5;
        let (fu, fv) = (floor(u), floor(v));
        let (alpha, beta) = (u - fu, v - fv);
        let (mut i0, mut j0) = (fu as i32, fv as i32);
        let (mut i1, mut j1) = (i0 + 1, j0 + 1);
        if self.wrap_s == Wrap::Repeat {
            i0 = i0.rem_euclid(level.width);
            i1 = i1.rem_euclid(level.width);
        }
        if self.wrap_t == Wrap::Repeat {
            j0 = j0.rem_euclid(level.height);
            j1 = j1.rem_euclid(level.height);
        }
        let t00 = self.fetch(level, i0, j0);
        let t10 = self.fetch(level, i1, j0);
        let t01 = self.fetch(level, i0, j1);
        let t11 = self.fetch(level, i1, j1);
        let bottom = t00 + (t10 - t00) * alpha;
        let top = t01 + (t11 - t01) * alpha;
        bottom + (top - bottom) * beta
    }
}

/// The largest |s| or |t| the vector sampler takes: within it every floor,
/// integer conversion and parity is exact in f32; lanes beyond it (or not
/// finite) are sampled by the scalar code.
const LANES_LIMIT: f32 = 4_194_304.0;

impl Sampler<'_> {
    /// [`Sampler::lod`] lane by lane: the same operations in the same order.
    #[inline]
    pub(crate) fn lod_lanes(&self, dsdx: F, dtdx: F, dsdy: F, dtdy: F) -> F {
        let (w, h) = self.base_size();
        let (w, h) = (F::splat(w), F::splat(h));
        let (dudx, dvdx, dudy, dvdy) = (dsdx * w, dtdx * h, dsdy * w, dtdy * h);
        let rho2 = max_lanes(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy);
        let lambda = F::splat(0.5) * log2_lanes(rho2) + F::splat(self.bias);
        clamp(lambda, F::splat(self.min_lod), F::splat(self.max_lod))
    }

    /// [`Sampler::sample`] for the pixels of a block (see [`crate::lanes`]),
    /// lane `l` at level of detail `lambda[l]`, which is the same for the
    /// four lanes of a quad; only the lanes in `active` matter. Returns
    /// red, green, blue, alpha. Bit-identical to the scalar code: the same
    /// arithmetic, lane by lane.
    pub(crate) fn sample_lanes(&self, s: F, t: F, lambda: F, active: Mask) -> [F; 4] {
        let limit = F::splat(LANES_LIMIT);
        let wild = !(s.abs().simd_lt(limit) & t.abs().simd_lt(limit)).to_bitmask() as Mask;
        if wild & active != 0 {
            return self.sample_lanes_scalar(s, t, lambda, active);
        }
        if let Some(choice) = self.choice_lanes(lambda) {
            return self.sample_levels(s, t, choice);
        }
        // The quads filter differently (some magnified, some minified, or
        // some past the last level): each kind on its own, with the other
        // quads reading as a quad of that kind does, then the lanes put
        // together.
        let lambda = lambda.to_array();
        let choice: [LevelChoice; QUADS] =
            std::array::from_fn(|k| self.levels_for(lambda[quad_origin(k)]));
        let kind = |c: LevelChoice| match c {
            LevelChoice::One(_, linear) => (false, linear),
            LevelChoice::Two(_, _, linear) => (true, linear),
        };
        let mut out = [F::splat(0.0); 4];
        let mut done = [false; QUADS];
        for k in 0..QUADS {
            if done[k] {
                continue;
            }
            let this = kind(choice[k]);
            let mine: [bool; QUADS] = std::array::from_fn(|j| kind(choice[j]) == this);
            let these: [LevelChoice; QUADS] =
                std::array::from_fn(|j| if mine[j] { choice[j] } else { choice[k] });
            let v = self.sample_levels(s, t, Choice::of(these));
            let lanes = float_mask(I::new(per_quad(mine.map(|m| -i32::from(m)))));
            for c in 0..4 {
                out[c] = lanes.select(v[c], out[c]);
            }
            for j in 0..QUADS {
                done[j] |= mine[j];
            }
        }
        out
    }

    /// The scalar sampler lane by lane, for lanes the vector code cannot take.
    fn sample_lanes_scalar(&self, s: F, t: F, lambda: F, active: Mask) -> [F; 4] {
        let (s, t, lambda) = (s.to_array(), t.to_array(), lambda.to_array());
        let mut out = [[0.0f32; LANES]; 4];
        for l in 0..LANES {
            if active & (1 << l) != 0 {
                let v = self.sample(s[l], t[l], lambda[l]);
                for c in 0..4 {
                    out[c][l] = v[c];
                }
            }
        }
        out.map(F::new)
    }

    /// [`Sampler::levels_for`] for every lane at once, when all quads read
    /// their levels the same way: all magnified, or all minified and, for
    /// the `*_MIPMAP_LINEAR` filters, all blending two levels or all past
    /// the last one. `None` otherwise.
    #[inline]
    fn choice_lanes(&self, lambda: F) -> Option<Choice> {
        let q = self.levels.len() - 1;
        let mipmap_linear_filter = matches!(
            self.min,
            MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear
        );
        // NaN λ magnifies, as in `sample`.
        let minified = lambda.simd_gt(F::splat(self.c)).to_bitmask() as Mask;
        if minified == 0 {
            return Some(Choice::One([0; QUADS], self.mag == MagFilter::Linear));
        }
        if minified != FULL {
            return None;
        }
        let lin = mipmap_linear_filter;
        let per_quad_level = |d: I| {
            let d = d.to_array();
            std::array::from_fn(|k| d[quad_origin(k)] as usize)
        };
        match self.min {
            MinFilter::Nearest | MinFilter::Linear => Some(Choice::One([0; QUADS], lin)),
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
                // eq. 3.20, as `levels_for`; λ is first kept below q + 1,
                // where d is q either way, so that the conversion is exact.
                let kept = lambda.fast_min(F::splat(q as f32 + 1.0));
                let d = (kept + F::splat(0.5)).ceil().trunc_int() - I::splat(1);
                let low: I = wide::bytemuck::cast(lambda.simd_le(F::splat(0.5)));
                let d = low.select(I::splat(0), d).min(I::splat(q as i32));
                Some(Choice::One(per_quad_level(d), lin))
            }
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => {
                let past = lambda.simd_ge(F::splat(q as f32)).to_bitmask() as Mask;
                if past == FULL {
                    Some(Choice::One([q; QUADS], lin))
                } else if past == 0 {
                    let d1 = lambda.floor();
                    Some(Choice::Two(
                        per_quad_level(d1.trunc_int()),
                        lambda - d1,
                        lin,
                    ))
                } else {
                    None
                }
            }
        }
    }

    /// Filters each quad's level(s) as `choice` says.
    #[inline]
    fn sample_levels(&self, s: F, t: F, choice: Choice) -> [F; 4] {
        (self.kernel)(self, s, t, choice)
    }

    /// The code [`Sampler::sample_levels`] runs for this sampler's state,
    /// chosen once: the REPEAT/power-of-two kernel made for its channels,
    /// or the general code.
    fn choose_kernel(&mut self) {
        let repeat = (self.wrap_s, self.wrap_t) == (Wrap::Repeat, Wrap::Repeat);
        self.kernel = if !(repeat && self.pow2 == [true; 2]) {
            Sampler::sample_levels_any
        } else {
            match (self.channels.grey, self.channels.opaque) {
                (false, false) => Sampler::repeat_pow2::<false, false>,
                (false, true) => Sampler::repeat_pow2::<false, true>,
                (true, false) => Sampler::repeat_pow2::<true, false>,
                (true, true) => Sampler::repeat_pow2::<true, true>,
            }
        };
    }

    /// [`Sampler::sample_levels`] for every state.
    fn sample_levels_any(&self, s: F, t: F, choice: Choice) -> [F; 4] {
        match choice {
            Choice::One(d, linear) => self.filter_lanes(d, linear, s, t),
            Choice::Two(d, f, linear) => {
                // eq. 3.21: t1 + (t2 − t1)·frac(λ), per quad.
                let t1 = self.filter_lanes(d, linear, s, t);
                let t2 = self.filter_lanes(d.map(|d| d + 1), linear, s, t);
                [0, 1, 2, 3].map(|c| t1[c] + (t2[c] - t1[c]) * f)
            }
        }
    }

    /// [`Sampler::sample_levels`] for the most common state, made for it:
    /// REPEAT on both axes of power-of-two levels, every quad of the block
    /// reading the same level(s). The channels the format makes known
    /// (`GREY`: R = G = B, `OPAQUE`: alpha 1, see `Channels`) are not
    /// computed. Anything else goes to the general code. The same
    /// arithmetic as `filter_lanes` and `sample_levels_any`, so the same
    /// results. Not inlined: on its own the compiler keeps its vectors in
    /// registers.
    #[inline(never)]
    fn repeat_pow2<const GREY: bool, const OPAQUE: bool>(
        &self,
        s: F,
        t: F,
        choice: Choice,
    ) -> [F; 4] {
        let same = |d: [usize; QUADS]| d.iter().all(|&k| k == d[0]);
        // REPEAT's wrap, the same at every level.
        let wrapped = || (s - s.floor(), t - t.floor());
        match choice {
            Choice::One(d, linear) if same(d) => {
                let (s, t) = wrapped();
                self.level_repeat_pow2::<GREY, OPAQUE>(d[0], linear, s, t)
            }
            Choice::Two(d, f, linear) if same(d) => {
                let (s, t) = wrapped();
                let t1 = self.level_repeat_pow2::<GREY, OPAQUE>(d[0], linear, s, t);
                let t2 = self.level_repeat_pow2::<GREY, OPAQUE>(d[0] + 1, linear, s, t);
                let r = t1[0] + (t2[0] - t1[0]) * f;
                let [g, b] = if GREY {
                    [r; 2]
                } else {
                    [t1[1] + (t2[1] - t1[1]) * f, t1[2] + (t2[2] - t1[2]) * f]
                };
                let a = if OPAQUE {
                    F::splat(OPAQUE_ALPHA)
                } else {
                    t1[3] + (t2[3] - t1[3]) * f
                };
                [r, g, b, a]
            }
            _ => self.sample_levels_any(s, t, choice),
        }
    }

    /// LINEAR or NEAREST within level `d`, for [`Sampler::repeat_pow2`].
    #[inline(always)]
    fn level_repeat_pow2<const GREY: bool, const OPAQUE: bool>(
        &self,
        d: usize,
        linear: bool,
        s: F,
        t: F,
    ) -> [F; 4] {
        let level = &self.levels[d];
        if linear {
            self.bilinear_repeat_pow2::<GREY, OPAQUE>(level, s, t)
        } else {
            self.nearest_repeat_pow2::<GREY, OPAQUE>(level, s, t)
        }
    }

    /// eq. 3.19 within `level` for coordinates `s`, `t` wrapped by REPEAT
    /// (in [0, 1]), the level's sides powers of two.
    #[inline(always)]
    fn nearest_repeat_pow2<const GREY: bool, const OPAQUE: bool>(
        &self,
        level: &Level<'_>,
        s: F,
        t: F,
    ) -> [F; 4] {
        let i = nearest_index_lanes((s, s * F::splat(level.fwidth)));
        let j = nearest_index_lanes((t, t * F::splat(level.fheight)));
        let words = gather_level(level, (j << level.width.trailing_zeros()) + i);
        rgba::<GREY, OPAQUE>(|shift| unpack_lanes(words, shift))
    }

    /// eq. 3.22–3.23 within `level` for coordinates `s`, `t` wrapped by
    /// REPEAT (in [0, 1)), the level's sides powers of two: indices wrap
    /// with a mask, and rows are found with a shift.
    #[inline(always)]
    fn bilinear_repeat_pow2<const GREY: bool, const OPAQUE: bool>(
        &self,
        level: &Level<'_>,
        s: F,
        t: F,
    ) -> [F; 4] {
        let half = F::splat(0.5);
        let u = s * F::splat(level.fwidth) - half;
        let v = t * F::splat(level.fheight) - half;
        let (fu, fv) = (u.floor(), v.floor());
        let (alpha, beta) = (u - fu, v - fv);
        let (wm, hm) = (I::splat(level.width - 1), I::splat(level.height - 1));
        let (i0, j0) = (fu.trunc_int(), fv.trunc_int());
        let one = I::splat(1);
        let (i1, j1) = ((i0 + one) & wm, (j0 + one) & hm);
        let (i0, j0) = (i0 & wm, j0 & hm);
        let shift = level.width.trailing_zeros();
        let (row0, row1) = (j0 << shift, j1 << shift);
        let w00 = gather_level(level, row0 + i0);
        let w10 = gather_level(level, row0 + i1);
        let w01 = gather_level(level, row1 + i0);
        let w11 = gather_level(level, row1 + i1);
        let channel = |shift: u32| {
            let (t00, t10) = (unpack_lanes(w00, shift), unpack_lanes(w10, shift));
            let (t01, t11) = (unpack_lanes(w01, shift), unpack_lanes(w11, shift));
            let bottom = t00 + (t10 - t00) * alpha;
            let top = t01 + (t11 - t01) * alpha;
            bottom + (top - bottom) * beta
        };
        rgba::<GREY, OPAQUE>(channel)
    }

    /// NEAREST or LINEAR within level `d[k]` for quad `k`.
    fn filter_lanes(&self, d: [usize; QUADS], linear: bool, s: F, t: F) -> [F; 4] {
        let lv = Levels::new(d.map(|d| &self.levels[d]));
        if !linear {
            // eq. 3.19.
            let i = nearest_index_lanes(wrap_lanes(s, lv.fwidth, self.wrap_s));
            let j = nearest_index_lanes(wrap_lanes(t, lv.fheight, self.wrap_t));
            return self.fetch_lanes(&lv, i, j);
        }
        // eq. 3.22–3.23.
        let u = wrap_lanes(s, lv.fwidth, self.wrap_s).1 - F::splat(0.5);
        let v = wrap_lanes(t, lv.fheight, self.wrap_t).1 - F::splat(0.5);
        let (fu, fv) = (u.floor(), v.floor());
        let (alpha, beta) = (u - fu, v - fv);
        let (mut i0, mut j0) = (fu.trunc_int(), fv.trunc_int());
        let (mut i1, mut j1) = (i0 + I::splat(1), j0 + I::splat(1));
        if self.wrap_s == Wrap::Repeat {
            let pow2 = self.pow2[0];
            (i0, i1) = (repeat(i0, lv.width, pow2), repeat(i1, lv.width, pow2));
        }
        if self.wrap_t == Wrap::Repeat {
            let pow2 = self.pow2[1];
            (j0, j1) = (repeat(j0, lv.height, pow2), repeat(j1, lv.height, pow2));
        }
        let t00 = self.fetch_lanes(&lv, i0, j0);
        let t10 = self.fetch_lanes(&lv, i1, j0);
        let t01 = self.fetch_lanes(&lv, i0, j1);
        let t11 = self.fetch_lanes(&lv, i1, j1);
        let lerp = |c: usize| {
            let bottom = t00[c] + (t10[c] - t00[c]) * alpha;
            let top = t01[c] + (t11[c] - t01[c]) * alpha;
            bottom + (top - bottom) * beta
        };
        self.channels.rgba(|shift| lerp((shift / 8) as usize))
    }

    /// Texels (i, j) of levels `lv` (quad k's lanes from its level) as red,
    /// green, blue, alpha; the border colour outside. With REPEAT on both
    /// axes the wrapped indices are always inside, and the channels that
    /// `self.channels` makes known are not unpacked.
    #[inline]
    fn fetch_lanes(&self, lv: &Levels<'_, '_>, i: I, j: I) -> [F; 4] {
        if self.wrap_s == Wrap::Repeat && self.wrap_t == Wrap::Repeat {
            let words = lv.gather(j * lv.width + i);
            return self.channels.rgba(|shift| unpack_lanes(words, shift));
        }
        let zero = I::splat(0);
        let inside =
            !i.simd_lt(zero) & !j.simd_lt(zero) & i.simd_lt(lv.width) & j.simd_lt(lv.height);
        let words = lv.gather(inside.select(j * lv.width + i, zero));
        let texels = [0, 8, 16, 24].map(|shift| unpack_lanes(words, shift));
        let inside = float_mask(inside);
        let border = self.border.to_array();
        [0, 1, 2, 3].map(|c| inside.select(texels[c], F::splat(border[c])))
    }
}

/// REPEAT's `i.rem_euclid(n)` for the indices of a wrapped coordinate,
/// which is in [0, 1], so that `i` is in [−1, N]: one addition or
/// subtraction wraps it, and for power-of-two sizes (`pow2`) a mask does.
#[inline]
fn repeat(i: I, n: I, pow2: bool) -> I {
    if pow2 {
        return i & (n - I::splat(1));
    }
    let i = i.simd_lt(I::splat(0)).select(i + n, i);
    i.simd_ge(n).select(i - n, i)
}

/// The levels a block's quads read, one per quad, with their sizes in
/// lanes.
struct Levels<'a, 't> {
    quads: [&'a Level<'t>; QUADS],
    width: I,
    height: I,
    fwidth: F,
    fheight: F,
    /// The last texel index of each lane's level.
    last: I,
    /// Whether every quad reads the same level.
    one: bool,
}

impl<'a, 't> Levels<'a, 't> {
    #[inline]
    fn new(quads: [&'a Level<'t>; QUADS]) -> Self {
        let one = quads.iter().all(|l| std::ptr::eq(*l, quads[0]));
        if one {
            let l = quads[0];
            return Levels {
                quads,
                width: I::splat(l.width),
                height: I::splat(l.height),
                fwidth: F::splat(l.fwidth),
                fheight: F::splat(l.fheight),
                last: I::splat(l.last),
                one,
            };
        }
        Levels {
            quads,
            width: I::new(per_quad(quads.map(|l| l.width))),
            height: I::new(per_quad(quads.map(|l| l.height))),
            fwidth: F::new(per_quad(quads.map(|l| l.fwidth))),
            fheight: F::new(per_quad(quads.map(|l| l.fheight))),
            last: I::new(per_quad(quads.map(|l| l.last))),
            one,
        }
    }

    /// Texel `index[l]` of lane `l`'s level, as little-endian RGBA words.
    /// The callers' indices are inside (REPEAT's wrap, or the inside
    /// test); they are clamped all the same, which costs two instructions
    /// and makes the reads safe whatever the lanes hold (those of pixels
    /// outside the triangle are not even finite, sometimes).
    #[inline]
    fn gather(&self, index: I) -> I {
        gather(&self.quads, self.one, index.max(I::splat(0)).min(self.last))
    }
}

/// [`Levels::gather`] for one level all lanes read.
#[inline(always)]
fn gather_level(level: &Level<'_>, index: I) -> I {
    let index = index.max(I::splat(0)).min(I::splat(level.last));
    gather(&[level; QUADS], true, index)
}

/// Texel `index[l]` of level `quads[quad(l)]` for every lane `l` (all of
/// `quads[0]` if `one`); the indices must be inside their levels.
#[inline(always)]
fn gather(quads: &[&Level<'_>; QUADS], one: bool, index: I) -> I {
    let index: [i32; LANES] = index.to_array();
    let mut words = [0i32; LANES];
    for (half, out) in index.chunks_exact(8).zip(words.chunks_exact_mut(8)) {
        let half: &[i32; 8] = half.try_into().expect("eight lanes");
        let out: &mut [i32; 8] = out.try_into().expect("eight lanes");
        *out = gather8(quads, one, half);
    }
    I::new(words)
}

/// [`gather`] for eight lanes of a block's row (`lanes[k]` is lane `k` or
/// `k + 8`, of the same quad either way).
#[allow(unsafe_code)]
#[inline(always)]
fn gather8(quads: &[&Level<'_>; QUADS], one: bool, lanes: &[i32; 8]) -> [i32; 8] {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        use std::arch::x86_64::{
            __m256i, _mm256_i32gather_epi32, _mm256_mask_i32gather_epi32, _mm256_setzero_si256,
        };
        // SAFETY: AVX2 is enabled at compile time (the cfg above). Every
        // lane's index was clamped into the texels of its quad's level
        // (by `Levels::gather` or `gather_level`, the only callers), which
        // are `[u8; 4]`, so each 4-byte read at `base + 4·index` is in
        // bounds (gathers need no alignment); a masked gather reads only
        // the lanes whose mask is set, each from the level of its quad.
        // `[i32; 8]` and `__m256i` are the same 32 bytes.
        unsafe {
            let index = std::mem::transmute::<[i32; 8], __m256i>(*lanes);
            let v = if one {
                _mm256_i32gather_epi32::<4>(quads[0].texels.as_ptr().cast(), index)
            } else {
                let mut v = _mm256_setzero_si256();
                for (k, level) in quads.iter().enumerate() {
                    let mask: [i32; 8] = std::array::from_fn(|l| -i32::from(quad(l) == k));
                    let mask = std::mem::transmute::<[i32; 8], __m256i>(mask);
                    v = _mm256_mask_i32gather_epi32::<4>(
                        v,
                        level.texels.as_ptr().cast(),
                        index,
                        mask,
                    );
                }
                v
            };
            std::mem::transmute::<__m256i, [i32; 8]>(v)
        }
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
    {
        let _ = one;
        std::array::from_fn(|l| i32::from_le_bytes(quads[quad(l)].texels[lanes[l] as usize]))
    }
}

impl Channels {
    /// [`rgba`] for these channels, known when the sampler is made.
    #[inline(always)]
    fn rgba(self, channel: impl Fn(u32) -> F) -> [F; 4] {
        match (self.grey, self.opaque) {
            (false, false) => rgba::<false, false>(channel),
            (false, true) => rgba::<false, true>(channel),
            (true, false) => rgba::<true, false>(channel),
            (true, true) => rgba::<true, true>(channel),
        }
    }
}

/// Red, green, blue and alpha from `channel(shift)`, the channel at bit
/// `shift` of the texels' words, skipping those the format makes known
/// (see `Channels`): `GREY`, green and blue are red; `OPAQUE`, alpha is 1.
#[inline(always)]
fn rgba<const GREY: bool, const OPAQUE: bool>(channel: impl Fn(u32) -> F) -> [F; 4] {
    let r = channel(0);
    let [g, b] = if GREY {
        [r; 2]
    } else {
        [channel(8), channel(16)]
    };
    let a = if OPAQUE {
        F::splat(OPAQUE_ALPHA)
    } else {
        channel(24)
    };
    [r, g, b, a]
}

/// The channel at bit `shift` of RGBA words, in [0, 1]: `texel_to_vec4`
/// lane by lane.
#[inline]
fn unpack_lanes(words: I, shift: u32) -> F {
    ((words >> shift) & I::splat(0xff)).round_float() * F::splat(INV_255)
}

/// A stored alpha of 255 as the sampler reads it.
const OPAQUE_ALPHA: f32 = 255.0 * INV_255;

/// [`wrap_coord`] lane by lane, for finite lanes: `(s', u)`.
#[inline]
fn wrap_lanes(s: F, n: F, mode: Wrap) -> (F, F) {
    use crate::lanes::clamp;
    let (zero, one, half) = (F::splat(0.0), F::splat(1.0), F::splat(0.5));
    let to_edge = |s: F| {
        let lo = half / n;
        clamp(s, lo, one - lo)
    };
    let s = match mode {
        Wrap::Repeat => s - s.floor(),
        Wrap::Clamp => clamp(s, zero, one),
        Wrap::ClampToEdge => to_edge(s),
        Wrap::ClampToBorder => clamp(s, F::splat(-0.5) / n, one + half / n),
        Wrap::MirroredRepeat => {
            let f = s.floor();
            let frac = s - f;
            let odd = crate::lanes::float_mask((f.trunc_int() & I::splat(1)).simd_eq(I::splat(1)));
            to_edge(odd.select(one - frac, frac))
        }
    };
    (s, s * n)
}

/// [`nearest_index`] lane by lane.
#[inline]
fn nearest_index_lanes((s, u): (F, F)) -> I {
    let last = crate::lanes::float_mask(I::splat(-1));
    let at_one = s.simd_eq(F::splat(1.0)) & last;
    let at_one: I = wide::bytemuck::cast(at_one);
    at_one.select(u.trunc_int() - I::splat(1), u.floor().trunc_int())
}

/// The levels a λ reads: one (with LINEAR or NEAREST within it), or two
/// blended by the fraction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum LevelChoice {
    One(usize, bool),
    Two(usize, f32, bool),
}

/// The levels each quad of a block reads, all in the same way: one level
/// per quad (filtered LINEAR if `true`), or two blended by each lane's
/// fraction.
#[derive(Clone, Copy)]
enum Choice {
    One([usize; QUADS], bool),
    Two([usize; QUADS], F, bool),
}

impl Choice {
    /// The quads' choices, which must be of one kind.
    fn of(choice: [LevelChoice; QUADS]) -> Self {
        match choice[0] {
            LevelChoice::One(_, linear) => Choice::One(
                choice.map(|c| match c {
                    LevelChoice::One(d, _) => d,
                    LevelChoice::Two(..) => unreachable!("choices of one kind"),
                }),
                linear,
            ),
            LevelChoice::Two(_, _, linear) => {
                let d = choice.map(|c| match c {
                    LevelChoice::Two(d, _, _) => d,
                    LevelChoice::One(..) => unreachable!("choices of one kind"),
                });
                let f = choice.map(|c| match c {
                    LevelChoice::Two(_, f, _) => f,
                    LevelChoice::One(..) => 0.0,
                });
                Choice::Two(d, F::new(per_quad(f)), linear)
            }
        }
    }
}

/// A coordinate after its wrap mode, `s'`, and scaled to texels, `u = s'·N`.
#[derive(Clone, Copy)]
struct Wrapped {
    s: f32,
    u: f32,
}

/// GL 1.5 §3.8.7 applied to one coordinate for a level `n` texels wide.
#[inline]
fn wrap_coord(s: f32, n: f32, mode: Wrap) -> Wrapped {
    let s = match mode {
        Wrap::Repeat => s - floor(s),
        Wrap::Clamp => s.clamp(0.0, 1.0),
        Wrap::ClampToEdge => clamp_to_edge(s, n),
        Wrap::ClampToBorder => s.clamp(-0.5 / n, 1.0 + 0.5 / n),
        Wrap::MirroredRepeat => {
            let f = floor(s);
            let frac = s - f;
            let mirrored = if (f as i64) & 1 == 1 {
                1.0 - frac
            } else {
                frac
            };
            clamp_to_edge(mirrored, n)
        }
    };
    Wrapped { s, u: s * n }
}

#[inline]
fn clamp_to_edge(s: f32, n: f32) -> f32 {
    let lo = 0.5 / n;
    s.clamp(lo, 1.0 - lo)
}

/// GL 1.5 eq. 3.19: `i = ⌊u⌋`, except `N − 1` where s' is exactly 1. Only
/// CLAMP_TO_BORDER can then leave the level (by half a texel each side), to
/// read the border colour.
#[inline]
fn nearest_index(w: Wrapped) -> i32 {
    if w.s == 1.0 {
        // u = N: the last texel, not the one past it.
        (w.u as i32) - 1
    } else {
        floor(w.u) as i32
    }
}

/// log2 `x` for λ, inline and the same on every machine: basic IEEE
/// operations only (libm's `log2f` is a call, 6% of a trilinear frame,
/// and differs between C libraries). Within 2·10⁻⁷ of the exact value,
/// plus the rounding of the result (tested against f64 over every binade); exact at powers of two; −∞ at
/// 0 (and ±0), ∞ at ∞, NaN for NaN and negative numbers.
#[inline]
pub(crate) fn log2(x: f32) -> f32 {
    if !(x > 0.0 && x < f32::INFINITY) {
        return if x == 0.0 {
            f32::NEG_INFINITY
        } else if x == f32::INFINITY {
            x
        } else {
            f32::NAN
        };
    }
    // Subnormals scaled into the normal range, exactly.
    let (x, shift) = if x < f32::MIN_POSITIVE {
        (x * 8_388_608.0, 23)
    } else {
        (x, 0)
    };
    let bits = x.to_bits();
    let mut e = (bits >> 23) as i32 - 127 - shift;
    // x = m·2^e with m in [√½, √2), so that |f| below is at most 0.172.
    let mut m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    if m > std::f32::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    // log2 m = (2 / ln 2)·atanh f, f = (m − 1)/(m + 1): the odd series to
    // f⁹ (the next term is below 10⁻¹⁰).
    // Evaluated in two halves (Estrin's scheme) rather than one chain:
    // the same terms, a shorter wait for the result.
    let f = (m - 1.0) / (m + 1.0);
    let f2 = f * f;
    let f4 = f2 * f2;
    const K: f32 = 2.0 * std::f32::consts::LOG2_E;
    let low = K + f2 * (K / 3.0);
    let high = (K / 5.0 + f2 * (K / 7.0)) + f4 * (K / 9.0);
    let series = f * (low + f4 * high);
    e as f32 + series
}

/// `a.max(b)` lane by lane for a and b not −0: NaN gives the other one.
#[inline]
fn max_lanes(a: F, b: F) -> F {
    let m = a.simd_lt(b).select(b, a);
    a.simd_ne(a).select(b, m)
}

/// [`log2`] lane by lane: the same operations, with the special cases
/// selected rather than branched to.
#[inline]
pub(crate) fn log2_lanes(x: F) -> F {
    let (zero, inf) = (F::splat(0.0), F::splat(f32::INFINITY));
    let special = !(x.simd_gt(zero) & x.simd_lt(inf));
    let special_value = x.simd_eq(zero).select(
        F::splat(f32::NEG_INFINITY),
        x.simd_eq(inf).select(x, F::splat(f32::NAN)),
    );
    let subnormal = x.simd_lt(F::splat(f32::MIN_POSITIVE));
    let x = subnormal.select(x * F::splat(8_388_608.0), x);
    let shift: I = wide::bytemuck::cast(subnormal);
    let bits: I = wide::bytemuck::cast(x);
    let e = ((bits >> 23_u32) - I::splat(127)) - (shift & I::splat(23));
    let m: F = wide::bytemuck::cast((bits & I::splat(0x007f_ffff)) | I::splat(0x3f80_0000));
    let big = m.simd_gt(F::splat(std::f32::consts::SQRT_2));
    let m = big.select(m * F::splat(0.5), m);
    let e = e - wide::bytemuck::cast::<F, I>(big);
    let one = F::splat(1.0);
    let f = (m - one) / (m + one);
    let f2 = f * f;
    let f4 = f2 * f2;
    const K: f32 = 2.0 * std::f32::consts::LOG2_E;
    let k = |c: f32| F::splat(c);
    let low = k(K) + f2 * k(K / 3.0);
    let high = (k(K / 5.0) + f2 * k(K / 7.0)) + f4 * k(K / 9.0);
    let series = f * (low + f4 * high);
    special.select(special_value, e.round_float() + series)
}

/// `x.floor()` without a call: on x86-64 before SSE4.1, `f32::floor` is a
/// call into libm (5% of a textured frame, measured with perf). Values of
/// 2^23 and beyond are integers already; NaN gives 0.
#[inline]
pub(crate) fn floor(x: f32) -> f32 {
    if x.abs() >= 8_388_608.0 {
        return x;
    }
    let t = x as i32 as f32;
    if t > x { t - 1.0 } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{Texture, image::Format};
    use proptest::prelude::*;

    #[test]
    fn log2_is_close_to_the_exact_value() {
        assert_eq!(log2(0.0), f32::NEG_INFINITY);
        assert_eq!(log2(-0.0), f32::NEG_INFINITY);
        assert_eq!(log2(f32::INFINITY), f32::INFINITY);
        assert!(log2(f32::NAN).is_nan() && log2(-1.0).is_nan());
        for e in -149i32..128 {
            let x = if e >= -126 {
                f32::from_bits(((e + 127) as u32) << 23)
            } else {
                f32::from_bits(1 << (e + 149))
            };
            assert_eq!(log2(x), e as f32, "2^{e}");
        }
        // Every binade (subnormals too), 4096 values in each.
        let mut worst = 0.0f64;
        for e in -149..128 {
            for k in 0..4096u32 {
                let x = 2f64.powi(e) * (1.0 + f64::from(k) / 4096.0);
                let x = x as f32;
                if x == 0.0 || !x.is_finite() {
                    continue;
                }
                // Beyond 2·10⁻⁷, what rounding e + series to f32 costs.
                let exact = f64::from(x).log2();
                let allowed = 2e-7 + f64::from(f32::EPSILON) * exact.abs();
                let err = (f64::from(log2(x)) - exact).abs();
                worst = worst.max(err / allowed);
            }
        }
        assert!(worst <= 1.0, "worst error {worst} of what is allowed");
    }

    /// A texture whose texel (i, j) has red = j and green = i.
    fn coords_texture(w: u32, h: u32) -> Texture {
        let texels = (0..h)
            .flat_map(|i| (0..w).map(move |j| [j as u8, i as u8, 0, 255]))
            .collect();
        Texture::new(Format::Rgb, TexImage::new(w, h, texels).unwrap())
    }

    fn params(wrap: Wrap, mag: MagFilter, min: MinFilter) -> SamplerParams {
        SamplerParams {
            wrap_s: wrap,
            wrap_t: wrap,
            mag_filter: mag,
            min_filter: min,
            border_color: [1.0, 0.0, 0.0, 1.0],
            ..SamplerParams::default()
        }
    }

    fn texel_of(v: Vec4) -> (u8, u8) {
        ((v.x * 255.0).round() as u8, (v.y * 255.0).round() as u8)
    }

    /// Every lane of `log2_lanes` is `log2` of it, bit for bit: the special
    /// values, subnormals, and a spread of every binade.
    #[test]
    fn lanes_log2_exactly_as_one() {
        let mut xs = vec![
            0.0f32,
            -0.0,
            -1.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            f32::MIN_POSITIVE,
            f32::MAX,
            std::f32::consts::SQRT_2,
            f32::from_bits(std::f32::consts::SQRT_2.to_bits() + 1),
        ];
        for bits in (0..u32::MAX).step_by(65_521) {
            xs.push(f32::from_bits(bits));
        }
        for chunk in xs.chunks(LANES) {
            let mut lanes = [1.0f32; LANES];
            lanes[..chunk.len()].copy_from_slice(chunk);
            let got = log2_lanes(F::new(lanes)).to_array();
            for (x, y) in lanes.iter().zip(got) {
                let want = log2(*x);
                assert!(
                    want.to_bits() == y.to_bits() || (want.is_nan() && y.is_nan()),
                    "log2({x:e}): {y:e}, not {want:e}"
                );
            }
        }
    }

    proptest! {
        /// `lod_lanes` is `lod` lane by lane, bit for bit, whatever the
        /// derivatives, bias and limits.
        #[test]
        fn lanes_lod_exactly_as_one(
            d in prop::collection::vec(prop_oneof![
                8 => -2.0f32..2.0,
                1 => prop::sample::select(vec![0.0f32, -0.0, 1e-30, 1e30, f32::NAN, f32::INFINITY]),
            ], 4 * LANES),
            bias in -4.0f32..4.0,
            limits in prop::sample::select(vec![(-1000.0f32, 1000.0f32), (0.5, 2.5), (3.0, 1.0),
                (f32::NEG_INFINITY, f32::INFINITY)]),
        ) {
            let tex = coords_texture(64, 32).with_box_mipmaps();
            let p = SamplerParams {
                lod_bias: bias, min_lod: limits.0, max_lod: limits.1,
                ..params(Wrap::Repeat, MagFilter::Linear, MinFilter::LinearMipmapLinear)
            };
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            let lane = |k: usize| F::new(std::array::from_fn(|l| d[k * LANES + l]));
            let got = smp.lod_lanes(lane(0), lane(1), lane(2), lane(3)).to_array();
            for l in 0..LANES {
                let want = smp.lod(d[l], d[LANES + l], d[2 * LANES + l], d[3 * LANES + l]);
                prop_assert!(want.to_bits() == got[l].to_bits() || (want.is_nan() && got[l].is_nan()),
                    "lane {}: {} not {}", l, got[l], want);
            }
        }
    }

    #[test]
    fn floor_agrees_with_the_standard_library() {
        for x in [
            0.0f32, -0.0, 0.5, -0.5, 1.0, -1.0, 2.75, -2.75, 1e7, -1e7, 3e9, -3e9, 8388607.5,
        ] {
            assert_eq!(floor(x), x.floor(), "{x}");
        }
    }

    #[test]
    fn repeat_reads_the_lectures_example_texel() {
        // Digest §2: (2.5, 3.88) reads the texel of (0.5, 0.88) under REPEAT.
        let tex = coords_texture(64, 64);
        let p = params(Wrap::Repeat, MagFilter::Nearest, MinFilter::Nearest);
        let s = Sampler::new(&tex, &p, 0.0).unwrap();
        let a = s.sample(2.5, 3.88, 0.0);
        let b = s.sample(0.5, 0.88, 0.0);
        assert_eq!(texel_of(a), texel_of(b));
        assert_eq!(texel_of(b), (32, (0.88f32 * 64.0) as u8));
    }

    proptest! {
        #[test]
        fn repeat_ignores_the_integer_part(
            s in 0.0f32..1.0, t in 0.0f32..1.0, ks in -50i32..50, kt in -50i32..50,
        ) {
            // Stay away from texel boundaries, where f32 rounding of s + k may
            // legitimately land in the neighbouring texel.
            let near_edge = |x: f32| ((x * 64.0) - (x * 64.0).round()).abs() < 1e-2;
            prop_assume!(!near_edge(s) && !near_edge(t));
            let tex = coords_texture(64, 64);
            let p = params(Wrap::Repeat, MagFilter::Nearest, MinFilter::Nearest);
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            let a = smp.sample(s + ks as f32, t + kt as f32, 0.0);
            let b = smp.sample(s, t, 0.0);
            prop_assert_eq!(texel_of(a), texel_of(b));
        }
    }

    /// A texture of `w`x`h` texels of pseudo-random colours, with a box
    /// mip chain.
    fn noise_texture_as(format: Format, w: u32, h: u32, seed: u32) -> Texture {
        let texels = crate::test_util::noise_texels((w * h) as usize, seed);
        Texture::new(format, TexImage::new(w, h, texels).unwrap()).with_box_mipmaps()
    }

    /// A coordinate: ordinary, near texel edges, large, or not finite.
    fn coordinate() -> impl Strategy<Value = f32> {
        prop_oneof![
            6 => -3.0f32..4.0,
            2 => (-64i32..64).prop_map(|k| k as f32 / 16.0),
            1 => prop::sample::select(vec![0.0f32, -0.0, 1.0, 1.0 - f32::EPSILON / 2.0, -1e-9,
                4_194_303.5, 4_194_304.0, 1e9, -3e10, f32::INFINITY, f32::NAN]),
        ]
    }

    proptest! {
        /// The vector sampler returns, bit for bit, what the scalar sampler
        /// does for every lane it is asked for, under every wrap mode,
        /// filter and format, at magnification and minification, with the
        /// quads filtering alike or differently.
        #[test]
        fn lanes_sample_exactly_as_one(
            (w, h) in prop_oneof![
                (1u32..11, 1u32..11),
                (prop::sample::select(vec![1u32, 2, 4, 8, 16]), prop::sample::select(vec![1u32, 2, 4, 8, 16])),
            ],
            seed in any::<u32>(),
            format in prop::sample::select(vec![Format::Rgba, Format::Rgb, Format::Luminance,
                Format::LuminanceAlpha, Format::Intensity, Format::Alpha]),
            (wrap_s, wrap_t) in prop_oneof![
                (prop::sample::select(Wrap::ALL.to_vec()), prop::sample::select(Wrap::ALL.to_vec())),
                Just((Wrap::Repeat, Wrap::Repeat)),
            ],
            mag in prop::sample::select(MagFilter::ALL.to_vec()),
            min in prop::sample::select(MinFilter::ALL.to_vec()),
            s in prop::collection::vec(coordinate(), LANES),
            t in prop::collection::vec(coordinate(), LANES),
            lambda in prop::collection::vec(prop_oneof![-2.0f32..6.0, Just(0.5), Just(0.0), Just(f32::NAN),
                Just(1e30), Just(f32::INFINITY)], QUADS),
            active in 1..=Mask::MAX,
            one_lambda in any::<bool>(),
        ) {
            let tex = noise_texture_as(format, w, h, seed);
            let p = SamplerParams {
                wrap_s, wrap_t, mag_filter: mag, min_filter: min,
                border_color: [0.25, 0.5, 0.75, 1.0],
                ..SamplerParams::default()
            };
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            let (s, t): ([f32; LANES], [f32; LANES]) =
                (s.try_into().unwrap(), t.try_into().unwrap());
            let mut lambda: [f32; QUADS] = lambda.try_into().unwrap();
            if one_lambda {
                // Every quad at the same λ, as most blocks are.
                lambda = [lambda[0]; QUADS];
            }
            let got = smp.sample_lanes(F::new(s), F::new(t), F::new(per_quad(lambda)), active)
                .map(|c| c.to_array());
            for l in 0..LANES {
                if active & (1 << l) == 0 {
                    continue;
                }
                let want = smp.sample(s[l], t[l], lambda[quad(l)]).to_array();
                for c in 0..4 {
                    prop_assert_eq!(got[c][l].to_bits(), want[c].to_bits(),
                        "lane {} channel {}: s {} t {} λ {}", l, c, s[l], t[l], lambda[quad(l)]);
                }
            }
        }
    }

    #[test]
    fn clamp_modes_differ_at_and_beyond_the_edges() {
        let tex = coords_texture(4, 4);
        let lin = |wrap| {
            let p = params(wrap, MagFilter::Linear, MinFilter::Linear);
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            smp.sample(1.5, 0.5, 0.0)
        };
        // CLAMP_TO_EDGE: the edge texel itself, never the border.
        assert_eq!(texel_of(lin(Wrap::ClampToEdge)).0, 3);
        // CLAMP: s = 1, u = 4: half edge texel, half border (red = 1).
        let c = lin(Wrap::Clamp);
        assert!((c.x - (0.5 * 3.0 / 255.0 + 0.5)).abs() < 1e-6, "{c}");
        // CLAMP_TO_BORDER: beyond the edge only the border colour remains.
        assert_eq!(lin(Wrap::ClampToBorder), Vec4::new(1.0, 0.0, 0.0, 1.0));
        // MIRRORED_REPEAT: s = 1.5 mirrors to 0.5.
        let m = lin(Wrap::MirroredRepeat);
        assert!((m.x - 1.5 / 255.0).abs() < 1e-6, "{m}");
    }

    #[test]
    fn nearest_at_s_equal_one_reads_the_last_texel() {
        let tex = coords_texture(4, 4);
        let p = params(Wrap::Clamp, MagFilter::Nearest, MinFilter::Nearest);
        let smp = Sampler::new(&tex, &p, 0.0).unwrap();
        assert_eq!(texel_of(smp.sample(1.0, 1.0, 0.0)), (3, 3));
        assert_eq!(texel_of(smp.sample(7.0, -3.0, 0.0)), (3, 0));
    }

    #[test]
    fn linear_repeat_blends_across_the_seam() {
        let tex = coords_texture(4, 1);
        let p = params(Wrap::Repeat, MagFilter::Linear, MinFilter::Linear);
        let smp = Sampler::new(&tex, &p, 0.0).unwrap();
        // s = 0: u − ½ = −½, halfway between texel 3 and texel 0.
        let v = smp.sample(0.0, 0.5, 0.0);
        assert!((v.x - 1.5 / 255.0).abs() < 1e-6, "{v}");
    }

    #[test]
    fn lod_is_log2_of_the_texel_footprint() {
        let tex = coords_texture(64, 64).with_box_mipmaps();
        let p = params(
            Wrap::Repeat,
            MagFilter::Linear,
            MinFilter::LinearMipmapLinear,
        );
        let smp = Sampler::new(&tex, &p, 0.0).unwrap();
        // 8 texels per pixel along x: λ = 3.
        assert!((smp.lod(8.0 / 64.0, 0.0, 0.0, 1.0 / 64.0) - 3.0).abs() < 1e-6);
        // The larger of the two directions wins; the length is Euclidean.
        let l = smp.lod(3.0 / 64.0, 4.0 / 64.0, 0.0, 1.0 / 64.0);
        assert!((l - 5.0f32.log2()).abs() < 1e-6);
        // Bias adds; MIN/MAX_LOD clamp.
        let biased = Sampler::new(
            &tex,
            &SamplerParams {
                lod_bias: 1.5,
                max_lod: 4.0,
                ..p
            },
            0.5,
        )
        .unwrap();
        assert!((biased.lod(1.0 / 64.0, 0.0, 0.0, 0.0) - 2.0).abs() < 1e-6);
        assert_eq!(biased.lod(1.0, 0.0, 0.0, 0.0), 4.0);
    }

    #[test]
    fn mipmap_nearest_uses_the_switch_over_point_and_picks_levels() {
        // Each level a distinct constant colour, to see which is read.
        let levels = (0..4)
            .map(|k| TexImage::filled(8 >> k, 8 >> k, [k as u8 * 10, 0, 0, 255]).unwrap())
            .collect();
        let tex = Texture::from_levels(Format::Rgb, levels).unwrap();
        let level_read = |min, lambda| {
            let p = params(Wrap::Repeat, MagFilter::Linear, min);
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            (smp.sample(0.3, 0.3, lambda).x * 25.5).round() as i32
        };
        // c = ½ for LINEAR mag with NEAREST_MIPMAP_*: λ = 0.4 still magnifies
        // (reading level 0 with LINEAR); with LINEAR_MIPMAP_NEAREST c = 0 and
        // λ = 0.4 minifies, which also reads level 0 (d = 0 for λ ≤ ½).
        assert_eq!(level_read(MinFilter::NearestMipmapNearest, 0.4), 0);
        assert_eq!(level_read(MinFilter::NearestMipmapNearest, 0.6), 1);
        assert_eq!(level_read(MinFilter::LinearMipmapNearest, 0.6), 1);
        assert_eq!(level_read(MinFilter::LinearMipmapNearest, 1.49), 1);
        assert_eq!(level_read(MinFilter::LinearMipmapNearest, 1.51), 2);
        assert_eq!(level_read(MinFilter::NearestMipmapNearest, 9.0), 3);
        // *_MIPMAP_LINEAR blends ⌊λ⌋ and ⌊λ⌋+1.
        let p = params(
            Wrap::Repeat,
            MagFilter::Linear,
            MinFilter::LinearMipmapLinear,
        );
        let smp = Sampler::new(&tex, &p, 0.0).unwrap();
        assert!((smp.sample(0.3, 0.3, 1.25).x * 255.0 - 12.5).abs() < 1e-3);
    }

    #[test]
    fn the_switch_over_point_follows_section_3_8_9() {
        // A 2-texel ramp: magnified LINEAR blends, minified NEAREST does not.
        let texels = vec![[0, 0, 0, 255], [200, 0, 0, 255]];
        let tex =
            Texture::new(Format::Rgb, TexImage::new(2, 1, texels).unwrap()).with_box_mipmaps();
        let at = |min, lambda| {
            let p = params(Wrap::ClampToEdge, MagFilter::Linear, min);
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            (smp.sample(0.5, 0.5, lambda).x * 255.0).round()
        };
        // λ = 0.3 ≤ c = ½: magnification, LINEAR at s = ½ gives the mean.
        assert_eq!(at(MinFilter::NearestMipmapLinear, 0.3), 100.0);
        assert_eq!(at(MinFilter::NearestMipmapNearest, 0.3), 100.0);
        // With c = 0 the same λ minifies: NEAREST on level 0 (texel 1).
        assert_eq!(at(MinFilter::Nearest, 0.3), 200.0);
    }

    #[test]
    fn crossed_or_nan_lod_limits_do_not_panic() {
        let tex = coords_texture(8, 8).with_box_mipmaps();
        for (min_lod, max_lod) in [(2.0, 1.0), (f32::NAN, 1.0), (0.0, f32::NAN)] {
            let p = SamplerParams {
                min_lod,
                max_lod,
                ..params(
                    Wrap::Repeat,
                    MagFilter::Linear,
                    MinFilter::LinearMipmapLinear,
                )
            };
            let smp = Sampler::new(&tex, &p, 0.0).unwrap();
            assert!(smp.lod(0.5, 0.0, 0.0, 0.5).is_finite());
        }
    }

    #[test]
    fn incomplete_textures_are_refused_for_mipmap_filters() {
        let tex = coords_texture(8, 8);
        let p = params(
            Wrap::Repeat,
            MagFilter::Linear,
            MinFilter::LinearMipmapLinear,
        );
        assert!(Sampler::new(&tex, &p, 0.0).is_none());
        let limited = SamplerParams { max_level: 0, ..p };
        assert!(Sampler::new(&tex, &limited, 0.0).is_some());
    }
}

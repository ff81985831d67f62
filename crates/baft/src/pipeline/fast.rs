//! The fast fragment path: blocks of 4x2 pixels (two 2x2 quads) shaded in
//! the eight lanes of a vector (see `crate::lanes`), for the draws most
//! scenes make.
//!
//! A draw takes this path when its fragment state is among what it
//! handles: at most one 2-D texture unit (any filter, wrap mode, format and
//! environment), colours interpolated or flat, the secondary colour, any
//! depth function with or without writes — and no per-pixel lighting,
//! fragment texgen, cube map, shadow test, alpha test, stencil, blending or
//! colour mask. Everything else goes through the per-pixel code in
//! `raster`, which is the reference: this path does the same arithmetic
//! in the same order, lane by lane, and its images are bit-identical (a
//! property test renders random triangles both ways).
//!
//! What the state decides is decided once per draw ([`FastPath::new`]):
//! which colour varyings the environment reads, whether λ is needed, the
//! depth function. Per block only the arithmetic remains.

use super::fragment::{Lookup, Shader, Unit};
use super::raster::Band;
use super::setup::{Plane, Triangle};
use super::state::{CompareFunc, TexEnvMode};
use super::vertex::COLOR;
use crate::lanes::{
    F, FULL, I, LANE_DX, LANE_DY, LANES, Mask, QUADS, ROW, clamp, float_mask, glam_clamp,
    lane_mask, quad,
};
use crate::texture::Format;

/// A draw's fragment state as the fast path runs it.
pub(crate) struct FastPath {
    /// The depth function and whether depths are written; `None`: no test.
    depth: Option<(CompareFunc, bool)>,
    /// Whether the texture environment reads the fragment's RGB and alpha.
    rgb: bool,
    alpha: bool,
    /// Where the secondary colour sits, if it is added.
    secondary: Option<usize>,
}

impl FastPath {
    /// The fast path for `shader`'s state, if it handles that state.
    pub fn new(shader: &Shader<'_>) -> Option<Self> {
        let plain = shader.lighting.is_none()
            && shader.alpha_test.is_none()
            && shader.stencil.is_none()
            && shader.shadows.is_empty()
            && shader.blend.is_none()
            && shader.color_mask == [true; 4]
            // The `affine` view is in the planes setup makes: the fast
            // path draws it as it is.
            && shader.color_view.is_none()
            && !shader.overdraw
            && shader.units.len() <= 1;
        if !plain {
            return None;
        }
        let (rgb, alpha) = match shader.units.first() {
            None => (true, true),
            Some(unit) => {
                if unit.fragment_texgen.is_some() || !matches!(unit.lookup, Lookup::TwoD(_)) {
                    return None;
                }
                color_needs(unit.env.mode, unit.format)
            }
        };
        Some(FastPath {
            depth: shader
                .depth
                .test
                .then_some((shader.depth.func, shader.depth.write)),
            rgb,
            alpha,
            secondary: shader.secondary,
        })
    }
}

/// Which of the fragment colour's RGB and alpha the environment `mode`
/// reads for a texture of `format` (GL 1.5 table 3.22; see `tex_env`).
fn color_needs(mode: TexEnvMode, format: Format) -> (bool, bool) {
    let has_alpha = matches!(
        format,
        Format::Alpha | Format::LuminanceAlpha | Format::Rgba
    );
    match (mode, format) {
        (TexEnvMode::Replace, Format::Alpha) => (true, false),
        (TexEnvMode::Replace, Format::Intensity) => (false, false),
        (TexEnvMode::Replace, _) if has_alpha => (false, false),
        (TexEnvMode::Replace, _) => (false, true),
        (TexEnvMode::Decal, Format::Rgb) => (false, true),
        _ => (true, true),
    }
}

/// Shades the pixels of the block at column `bx`, row `by` (both even)
/// that `active` holds (bit `l` for lane `l`, see [`crate::lanes`]).
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn block(
    tri: &Triangle,
    shader: &Shader<'_>,
    fast: &FastPath,
    planes: &[Plane],
    band: &mut Band<'_>,
    bx: i32,
    by: i32,
    mut active: Mask,
    lambda: F,
) {
    let xs = I::splat(bx) + I::new(LANE_DX);
    let ys = I::splat(by) + I::new(LANE_DY);
    let (fx, fy) = offsets(tri, xs, ys);
    let eval = |p: &Plane| eval(p, fx, fy);
    let half = F::splat(0.5);

    // The block's rows in the band, `ROW` neighbouring pixels each: lane l
    // is pixel `rows[l / ROW] + l % ROW`. Where both rows lie inside the
    // band (always when every lane is active: spans end at the band's
    // right edge), they are read and written whole, inactive lanes
    // written back as they were; otherwise only the active lanes are
    // touched.
    let row0 = (by - band.y0) as usize * band.width + bx as usize;
    let rows = [row0, row0 + band.width];
    let whole =
        active == FULL || (bx as usize + ROW <= band.width && rows[1] + ROW <= band.depth.len());
    let pixel = |l: usize| rows[l / ROW] + l % ROW;
    // Window z, only where the depth test reads it (without the test GL
    // writes no depth either).
    let z = fast
        .depth
        .map(|_| clamp(eval(&tri.z), F::splat(0.0), F::splat(1.0)));
    if let (Some((func, _)), Some(z)) = (fast.depth, z) {
        let stored = if whole {
            F::new(load_rows(band.depth, rows))
        } else {
            F::new(std::array::from_fn(|l| {
                if active & (1 << l) != 0 {
                    band.depth[pixel(l)]
                } else {
                    0.0
                }
            }))
        };
        active &= depth_passes(func, z, stored);
        if active == 0 {
            return;
        }
    }

    // Perspective-correct varyings: plane(v/w) · w, flat ones as they are.
    let w = F::splat(1.0) / eval(&tri.inv_w);
    let var = |i: usize| varying(tri, planes, i, fx, fy, w);
    let zero = F::splat(0.0);
    let rgb = |at: usize| [var(at), var(at + 1), var(at + 2)];
    let [r, g, b] = if fast.rgb { rgb(COLOR) } else { [zero; 3] };
    let a = if fast.alpha { var(COLOR + 3) } else { zero };
    let mut color = [r, g, b, a];

    if let Some(unit) = shader.units.first() {
        let Lookup::TwoD(sampler) = &unit.lookup else {
            unreachable!("the fast path samples 2-D textures")
        };
        let (s, t) = coords(unit, &var);
        let texel = sampler.sample_lanes(s, t, lambda, active);
        color = tex_env_lanes(unit, color, texel);
    }
    if let Some(at) = fast.secondary {
        let one = F::splat(1.0);
        let sec = rgb(at);
        color = [
            (color[0] + sec[0]).fast_min(one),
            (color[1] + sec[1]).fast_min(one),
            (color[2] + sec[2]).fast_min(one),
            (color[3] + zero).fast_min(one),
        ];
    }

    let lanes = lane_mask(active);
    if let (Some((_, true)), Some(z)) = (fast.depth, z) {
        let z = if whole && active != FULL {
            float_mask(lanes).select(z, F::new(load_rows(band.depth, rows)))
        } else {
            z
        };
        store(band.depth, rows, active, whole, z.to_array());
    }
    // `target::to_unorm8`: clamped, scaled, rounded to nearest; packed as
    // the bytes R, G, B, A of a little-endian word.
    let unorm = |c: F| (glam_clamp(c, zero, F::splat(1.0)) * F::splat(255.0) + half).trunc_int();
    let [r, g, b, a] = color.map(unorm);
    let mut words = r | (g << 8_u32) | (b << 16_u32) | (a << 24_u32);
    if whole && active != FULL {
        let old = load_rows(band.color, rows).map(i32::from_le_bytes);
        words = lanes.select(words, I::new(old));
    }
    store(
        band.color,
        rows,
        active,
        whole,
        words.to_array().map(i32::to_le_bytes),
    );
}

/// The pixels of the block's two rows of `buffer`, in lane order.
#[inline]
fn load_rows<T: Copy>(buffer: &[T], rows: [usize; 2]) -> [T; LANES] {
    let (top, bottom) = (&buffer[rows[0]..][..ROW], &buffer[rows[1]..][..ROW]);
    std::array::from_fn(|l| if l < ROW { top[l] } else { bottom[l - ROW] })
}

/// Writes `values` to the block's pixels of `buffer` (lane l at
/// `rows[l / ROW] + l % ROW`): both rows whole if `whole` (the inactive
/// lanes must then hold what the buffer holds), else the lanes that
/// `active` holds.
#[inline]
fn store<T: Copy>(
    buffer: &mut [T],
    rows: [usize; 2],
    active: Mask,
    whole: bool,
    values: [T; LANES],
) {
    if whole {
        buffer[rows[0]..][..ROW].copy_from_slice(&values[..ROW]);
        buffer[rows[1]..][..ROW].copy_from_slice(&values[ROW..]);
    } else {
        for (l, &v) in values.iter().enumerate() {
            if active & (1 << l) != 0 {
                buffer[rows[l / ROW] + l % ROW] = v;
            }
        }
    }
}

/// The lanes of `active` whose depth `z` passes `func` against `stored`.
#[inline]
fn depth_passes(func: CompareFunc, z: F, stored: F) -> Mask {
    let pass = match func {
        CompareFunc::Never => return 0,
        CompareFunc::Always => return FULL,
        CompareFunc::Less => z.simd_lt(stored),
        CompareFunc::Equal => z.simd_eq(stored),
        CompareFunc::Lequal => z.simd_le(stored),
        CompareFunc::Greater => z.simd_gt(stored),
        CompareFunc::Notequal => !z.simd_eq(stored),
        CompareFunc::Gequal => z.simd_ge(stored),
    };
    pass.to_bitmask() as Mask
}

/// The offsets of pixels (`xs`, `ys`) from `tri`'s origin, at their
/// centres, as `setup::eval` takes them.
#[inline(always)]
fn offsets(tri: &Triangle, xs: I, ys: I) -> (F, F) {
    let half = F::splat(0.5);
    let fx = (xs.round_float() + half) - F::splat(tri.origin.0);
    let fy = (ys.round_float() + half) - F::splat(tri.origin.1);
    (fx, fy)
}

/// `setup::eval`, lane by lane: a + (x + ½ − x0)·dx + (y + ½ − y0)·dy.
#[inline(always)]
fn eval(p: &Plane, fx: F, fy: F) -> F {
    F::splat(p.a) + fx * F::splat(p.dx) + fy * F::splat(p.dy)
}

/// Varying `i` at the pixels (`fx`, `fy`), whose `w` is given:
/// perspective-correct, plane(v/w) · w, or as it is if flat.
#[inline(always)]
fn varying(tri: &Triangle, planes: &[Plane], i: usize, fx: F, fy: F, w: F) -> F {
    let e = eval(&planes[i], fx, fy);
    if i < usize::from(tri.flat) { e } else { e * w }
}

/// A 2-D unit's (s/q, t/q) from the varyings `var`, divided as
/// `Unit::sample` divides them.
#[inline(always)]
fn coords(unit: &Unit<'_>, var: &impl Fn(usize) -> F) -> (F, F) {
    let at = unit.coords;
    let inv_q = F::splat(1.0) / var(at + 3);
    (var(at) * inv_q, var(at + 1) * inv_q)
}

/// The quads of a chunk's row of blocks: [`lods`] computes their λ at once.
pub(crate) const CHUNK_QUADS: usize = LANES;

/// λ of the `CHUNK_QUADS` quads side by side from column `x` (even), rows
/// `y` and `y + 1`, as `Unit::lod` computes it from each quad's first
/// three pixels: lane k for the quad at `x + 2k`. One logarithm for a
/// whole row of a chunk's blocks, rather than one per block, and known
/// before the blocks are shaded.
#[inline]
pub(crate) fn lods(tri: &Triangle, unit: &Unit<'_>, planes: &[Plane], x: i32, y: i32) -> F {
    let Lookup::TwoD(sampler) = &unit.lookup else {
        unreachable!("the fast path samples 2-D textures")
    };
    let origins = I::splat(x) + I::new(std::array::from_fn(|k| 2 * k as i32));
    // The quads' top-left, top-right and bottom-left pixels.
    let at = |dx: i32, dy: i32| {
        let (fx, fy) = offsets(tri, origins + I::splat(dx), I::splat(y + dy));
        let w = F::splat(1.0) / eval(&tri.inv_w, fx, fy);
        coords(unit, &|i| varying(tri, planes, i, fx, fy, w))
    };
    let ((s0, t0), (sx, tx), (sy, ty)) = (at(0, 0), at(1, 0), at(0, 1));
    sampler.lod_lanes(sx - s0, tx - t0, sy - s0, ty - t0)
}

/// The lanes of block `j` of a chunk's row (quads `QUADS·j ..`) from the
/// row's λ per quad, `lods`.
#[inline]
pub(crate) fn block_lods(lods: &[f32; CHUNK_QUADS], j: usize) -> F {
    F::new(std::array::from_fn(|l| lods[QUADS * j + quad(l)]))
}

/// `fragment::tex_env` lane by lane.
#[inline]
fn tex_env_lanes(unit: &Unit<'_>, cf: [F; 4], ct: [F; 4]) -> [F; 4] {
    let format = unit.format;
    let cc = unit.env.color;
    let [c0, c1, c2, a] = cf;
    let c = [c0, c1, c2];
    let t = [ct[0], ct[1], ct[2]];
    let ta = ct[3];
    let one = F::splat(1.0);
    let has_color = format != Format::Alpha;
    let has_alpha = matches!(
        format,
        Format::Alpha | Format::LuminanceAlpha | Format::Rgba
    );
    let each = |f: &dyn Fn(usize) -> F| [f(0), f(1), f(2)];
    let (rgb, alpha) = match unit.env.mode {
        TexEnvMode::Replace => match format {
            Format::Alpha => (c, ta),
            Format::Intensity => (t, ta),
            _ if has_alpha => (t, ta),
            _ => (t, a),
        },
        TexEnvMode::Modulate => {
            let rgb = if has_color { each(&|i| c[i] * t[i]) } else { c };
            (rgb, a * ta)
        }
        TexEnvMode::Decal => match format {
            Format::Rgb => (t, a),
            Format::Rgba => (each(&|i| c[i] * (one - ta) + t[i] * ta), a),
            _ => (c, a),
        },
        TexEnvMode::Blend => {
            let k = cc.to_array();
            let rgb = if has_color {
                each(&|i| c[i] * (one - t[i]) + F::splat(k[i]) * t[i])
            } else {
                c
            };
            let alpha = if format == Format::Intensity {
                a * (one - ta) + F::splat(k[3]) * ta
            } else {
                a * ta
            };
            (rgb, alpha)
        }
        TexEnvMode::Add => {
            let rgb = if has_color { each(&|i| c[i] + t[i]) } else { c };
            let alpha = if format == Format::Intensity {
                a + ta
            } else {
                a * ta
            };
            (rgb, alpha)
        }
    };
    let zero = F::splat(0.0);
    [rgb[0], rgb[1], rgb[2], alpha].map(|v| glam_clamp(v, zero, one))
}

/// The active lanes of a block from the spans of its two rows.
#[inline]
pub(crate) fn block_mask(bx: i32, spans: [(i32, i32); 2]) -> Mask {
    let xs = I::splat(bx) + I::new(LANE_DX);
    let row = |k: usize| LANE_DY.map(|dy| if dy == 0 { spans[0].0 } else { spans[1].0 })[k];
    let lo = I::new(std::array::from_fn(row));
    let hi = I::new(LANE_DY.map(|dy| if dy == 0 { spans[0].1 } else { spans[1].1 }));
    let inside = !xs.simd_lt(lo) & xs.simd_lt(hi);
    float_mask(inside).to_bitmask() as Mask
}

//! Rasterization and the fragment loop (digest §4; GL 1.5 §3.5.1, §3.8).
//!
//! A triangle is walked over its bounding box within one tile in aligned
//! 2x2 pixel *quads*. Coverage comes from the fixed-point edge functions;
//! a quad with any pixel covered is interpolated at all four pixel centres,
//! so that the differences across the quad give ∂s/∂x, ∂t/∂x, ∂s/∂y and
//! ∂t/∂y for λ (GL 1.5 §3.8.8) — one λ per quad per texture unit, as
//! llvmpipe computes it. Every varying is perspective-correct: its plane
//! holds `varying/w`, and is multiplied by `w = 1/(1/w)` per pixel, one
//! division per pixel (the lecture's hyperbolic interpolation, eq. 3.6).
//!
//! Then per covered pixel, in GL's order: texturing (each unit's sample and
//! environment), colour sum, alpha test, depth test, blending, the write.
//! Without an alpha test no fragment is discarded after the depth test, so
//! the depth test runs first there and hidden fragments are not textured.

use glam::{Vec3, Vec4};

use super::fragment::{Shader, blend, tex_env, view_color};
use super::setup::{Plane, Triangle, eval};
use super::target::to_unorm8;
use super::vertex::{COLOR, MAX_VARYINGS};

/// Pixel offsets of a quad's four pixels: top-left, top-right, bottom-left,
/// bottom-right (rows count down).
const QUAD: [(i32, i32); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

/// The rows of the framebuffer one task owns: a band of whole rows.
pub(crate) struct Band<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [f32],
    pub stencil: &'a mut [u8],
    pub width: usize,
    /// The band's first row.
    pub y0: i32,
}

impl Band<'_> {
    /// `glClear` of this band's rows.
    pub fn clear(&mut self, clear: &super::Clear) {
        let rows = self.depth.len() / self.width;
        let whole =
            clear.rect.is_none() && clear.color_mask == [true; 4] && clear.stencil_mask == 0xff;
        if whole {
            if let Some(c) = clear.color {
                self.color.fill(to_unorm8(c));
            }
            if let Some(d) = clear.depth {
                self.depth.fill(d.clamp(0.0, 1.0));
            }
            if let Some(s) = clear.stencil {
                self.stencil.fill(s);
            }
            return;
        }
        let [x0, y0, x1, y1] = clear.rect.unwrap_or([0, 0, self.width as i32, i32::MAX]);
        let (x0, x1) = (
            x0.clamp(0, self.width as i32) as usize,
            x1.clamp(0, self.width as i32) as usize,
        );
        let first = (y0 - self.y0).clamp(0, rows as i32) as usize;
        let last = (y1.saturating_sub(self.y0)).clamp(0, rows as i32) as usize;
        let color = clear.color.map(to_unorm8);
        let depth = clear.depth.map(|d| d.clamp(0.0, 1.0));
        let m = clear.stencil_mask;
        for row in first..last {
            let span = row * self.width + x0..row * self.width + x1;
            if let Some(c) = color {
                for p in &mut self.color[span.clone()] {
                    for k in 0..4 {
                        if clear.color_mask[k] {
                            p[k] = c[k];
                        }
                    }
                }
            }
            if let Some(d) = depth {
                self.depth[span.clone()].fill(d);
            }
            if let Some(s) = clear.stencil {
                for v in &mut self.stencil[span] {
                    *v = (*v & !m) | (s & m);
                }
            }
        }
    }
}

/// Rasterizes `tri` inside `rect` (`x0, y0, x1, y1`, within `band`): two
/// rows at a time (a row of 2x2 quads), each row's covered pixels found
/// exactly as a span from the edge functions (see [`span`]).
pub(crate) fn triangle(
    tri: &Triangle,
    shader: &Shader<'_>,
    planes: &[Plane],
    band: &mut Band<'_>,
    rect: [i32; 4],
) {
    let x0 = tri.bounds[0].max(rect[0]);
    let y0 = tri.bounds[1].max(rect[1]);
    let x1 = tri.bounds[2].min(rect[2]);
    let y1 = tri.bounds[3].min(rect[3]);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let start = tri.planes as usize;
    let planes = &planes[start..start + shader.varyings];
    if let Some(fast) = &shader.fast {
        fast_blocks(tri, shader, fast, planes, band, [x0, y0, x1, y1]);
        return;
    }
    let mut qy = y0 & !1;
    while qy < y1 {
        let row = |y: i32| {
            if y >= y0 && y < y1 {
                span(tri, y, x0, x1)
            } else {
                (x1, x1)
            }
        };
        let spans = [row(qy), row(qy + 1)];
        let lo = spans[0].0.min(spans[1].0);
        let hi = spans[0].1.max(spans[1].1);
        let mut qx = lo & !1;
        while qx < hi {
            let mut mask = 0u8;
            for (k, &(dx, dy)) in QUAD.iter().enumerate() {
                let (a, b) = spans[dy as usize];
                let x = qx + dx;
                if x >= a && x < b {
                    mask |= 1 << k;
                }
            }
            if mask != 0 {
                quad(tri, shader, planes, band, qx, qy, mask);
            }
            qx += 2;
        }
        qy += 2;
    }
}

/// The columns the fast path shades before it moves down to the next pair
/// of rows: the texels a 4x2 block reads are mostly those its neighbours
/// read, so walking the band in squares of about this width keeps them in
/// the first-level cache, where walking whole rows (1920 pixels and more)
/// would evict them before the next row comes back to them.
const CHUNK: i32 = 16;

/// The width of a fast-path block.
const ROW: i32 = crate::lanes::ROW as i32;
const _: () = assert!(CHUNK % ROW == 0, "blocks tile chunks");
const _: () = assert!(
    CHUNK as usize / 2 == super::fast::CHUNK_QUADS,
    "one λ vector covers a row of a chunk's quads"
);

/// [`triangle`] for draws on the fast path: blocks of pixels (see `fast`), the band walked in chunks of [`CHUNK`] columns. Pixels of one
/// triangle are independent of each other, so the order changes nothing.
fn fast_blocks(
    tri: &Triangle,
    shader: &Shader<'_>,
    fast: &super::fast::FastPath,
    planes: &[Plane],
    band: &mut Band<'_>,
    [x0, y0, x1, y1]: [i32; 4],
) {
    const PAIRS: usize = (super::bin::BAND / 2) as usize;
    let top = y0 & !1;
    let pairs = ((y1 - top + 1) / 2) as usize;
    debug_assert!(pairs <= PAIRS, "a band holds {PAIRS} pairs of rows");
    let mut spans = [[(x1, x1); 2]; PAIRS];
    let (mut lo, mut hi) = (x1, x0);
    for (p, pair) in spans.iter_mut().enumerate().take(pairs) {
        for (k, span_k) in pair.iter_mut().enumerate() {
            let y = top + 2 * p as i32 + k as i32;
            if y >= y0 && y < y1 {
                *span_k = span(tri, y, x0, x1);
            }
        }
        let (a, b) = (pair[0].0.min(pair[1].0), pair[0].1.max(pair[1].1));
        if a < b {
            (lo, hi) = (lo.min(a), hi.max(b));
        }
    }
    let mut cx = lo & !(ROW - 1);
    while cx < hi {
        for (p, pair) in spans.iter().enumerate().take(pairs) {
            let a = pair[0].0.min(pair[1].0).max(cx);
            let b = pair[0].1.max(pair[1].1).min(cx + CHUNK);
            if a >= b {
                continue;
            }
            let by = top + 2 * p as i32;
            // λ for every quad of this row of the chunk at once.
            let lods = match shader.units.first() {
                Some(unit) if unit.needs_lod => {
                    super::fast::lods(tri, unit, planes, cx, by).to_array()
                }
                _ => [0.0; super::fast::CHUNK_QUADS],
            };
            // Blocks at multiples of their width (chunks are too), so that
            // no block straddles two chunks.
            let mut bx = a & !(ROW - 1);
            while bx < b {
                let mask = super::fast::block_mask(bx, *pair);
                if mask != 0 {
                    let lambda = super::fast::block_lods(&lods, ((bx - cx) / ROW) as usize);
                    super::fast::block(tri, shader, fast, planes, band, bx, by, mask, lambda);
                }
                bx += ROW;
            }
        }
        cx += CHUNK;
    }
}

/// The pixels of row `y` inside `tri`, as `[a, b)` within `[x0, x1)`
/// (empty when `a >= b`): on the row an edge function is `c + step_x·x`,
/// which is ≥ 0 from (or up to) one column, found by an exact integer
/// division, so every pixel the per-pixel test would cover is covered and
/// no other.
#[inline]
pub(crate) fn span(tri: &Triangle, y: i32, x0: i32, x1: i32) -> (i32, i32) {
    let (mut a, mut b) = (i64::from(x0), i64::from(x1));
    for e in &tri.edges {
        let c = e.at_origin + e.step_y * i64::from(y);
        if e.step_x > 0 {
            // c + s·x ≥ 0  ⇔  x ≥ ⌈−c / s⌉ = −⌊c / s⌋.
            a = a.max(-(c.div_euclid(e.step_x)));
        } else if e.step_x < 0 {
            // c + s·x ≥ 0  ⇔  x ≤ ⌊c / −s⌋.
            b = b.min(c.div_euclid(-e.step_x) + 1);
        } else if c < 0 {
            return (x1, x1);
        }
    }
    if a >= b {
        (x1, x1)
    } else {
        (a as i32, b as i32)
    }
}

/// Shades the covered pixels (`mask`, bit k for `QUAD[k]`) of the quad at
/// (`qx`, `qy`).
fn quad(
    tri: &Triangle,
    shader: &Shader<'_>,
    planes: &[Plane],
    band: &mut Band<'_>,
    qx: i32,
    qy: i32,
    mask: u8,
) {
    let n = shader.varyings;
    let flat = usize::from(tri.flat).min(n);
    let mut var = [[0.0f32; MAX_VARYINGS]; 4];
    for (k, &(dx, dy)) in QUAD.iter().enumerate() {
        let (x, y) = ((qx + dx) as f32, (qy + dy) as f32);
        let w = 1.0 / eval(&tri.inv_w, tri.origin, x, y);
        let v = &mut var[k];
        for i in 0..flat {
            v[i] = eval(&planes[i], tri.origin, x, y);
        }
        for i in flat..n {
            v[i] = eval(&planes[i], tri.origin, x, y) * w;
        }
    }

    // Texture coordinates per unit and pixel, and λ per unit.
    let mut coords = [[Vec4::ZERO; 4]; super::state::MAX_TEXTURE_UNITS];
    let mut lod = [0.0f32; super::state::MAX_TEXTURE_UNITS];
    for (u, unit) in shader.units.iter().enumerate() {
        for k in 0..4 {
            coords[u][k] = unit.coords(&var[k]);
        }
        if unit.needs_lod {
            lod[u] = unit.lod(&coords[u]);
        }
    }

    // Without an alpha test or a stencil test (whose depth-fail operation
    // must still run), a fragment failing the depth test is discarded before
    // it is textured.
    let early_depth = shader.alpha_test.is_none() && shader.stencil.is_none();
    for (k, &(dx, dy)) in QUAD.iter().enumerate() {
        if mask & (1 << k) == 0 {
            continue;
        }
        let (x, y) = (qx + dx, qy + dy);
        let index = (y - band.y0) as usize * band.width + x as usize;
        if shader.overdraw {
            // Every fragment counts, hidden or not; nothing else is written.
            band.color[index] = overdrawn(band.color[index]);
            continue;
        }
        let z = eval(&tri.z, tri.origin, x as f32, y as f32).clamp(0.0, 1.0);
        let depth = shader.depth;
        if depth.test && early_depth && !depth.func.test(z, band.depth[index]) {
            continue;
        }
        let v = &var[k];
        let (mut color, secondary) = match shader.light(v, tri.front_facing) {
            Some(shade) => (shade.primary, Some(shade.secondary)),
            None => (
                Vec4::from_slice(&v[COLOR..COLOR + 4]),
                shader.secondary.map(|at| Vec4::from_slice(&v[at..at + 4])),
            ),
        };
        for (u, unit) in shader.units.iter().enumerate() {
            let texel = unit.sample(coords[u][k], lod[u]);
            color = tex_env(unit.env.mode, unit.format, color, texel, unit.env.color);
        }
        if let Some(sec) = secondary {
            color = (color + sec.truncate().extend(0.0)).min(Vec4::ONE);
        }
        if !shader.shadows.is_empty() {
            let lit = shader.light_visibility(v);
            color = (color.truncate() * lit).extend(color.w);
        }
        if let Some(test) = &shader.alpha_test
            && !test.passes(color.w)
        {
            continue;
        }
        // GL 1.5 §4.1.5: the stencil test, then the depth test, each with
        // its stencil operation.
        if let Some(st) = &shader.stencil {
            let stored = band.stencil[index];
            if !st.passes(stored) {
                band.stencil[index] = st.update(stored, st.fail);
                continue;
            }
        }
        if depth.test {
            if !early_depth && !depth.func.test(z, band.depth[index]) {
                if let Some(st) = &shader.stencil {
                    band.stencil[index] = st.update(band.stencil[index], st.depth_fail);
                }
                continue;
            }
            if depth.write {
                band.depth[index] = z;
            }
        }
        if let Some(st) = &shader.stencil {
            band.stencil[index] = st.update(band.stencil[index], st.pass);
        }
        if let Some(view) = shader.color_view {
            let normal = shader
                .normal
                .map_or(Vec3::ZERO, |at| Vec3::from_slice(&v[at..at + 3]));
            let c = view_color(view, shader.units.first(), coords[0][k], lod[0], normal);
            band.color[index] = to_unorm8(c);
            continue;
        }
        let out = match &shader.blend {
            Some(b) => {
                let dst = band.color[index].map(f32::from);
                blend(b, color, Vec4::from_array(dst) / 255.0)
            }
            None => color,
        };
        let out = to_unorm8(out);
        let px = &mut band.color[index];
        for c in 0..4 {
            if shader.color_mask[c] {
                px[c] = out[c];
            }
        }
    }
}

/// A pixel of the `overdraw` view with one fragment more: the count in
/// alpha (cleared to 0), its colour in RGB.
fn overdrawn(pixel: [u8; 4]) -> [u8; 4] {
    let n = pixel[3].saturating_add(1);
    let [r, g, b] =
        super::state::OVERDRAW_COLORS[usize::from(n).min(super::state::OVERDRAW_COLORS.len() - 1)];
    [r, g, b, n]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::setup::{SUBPIXEL_BITS, edge};
    use proptest::prelude::*;

    /// A triangle with only its edges and bounds, from fixed-point vertices.
    fn triangle(p: [(i64, i64); 3]) -> Option<Triangle> {
        let det = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0);
        if det == 0 {
            return None;
        }
        let p = if det < 0 { [p[0], p[2], p[1]] } else { p };
        Some(Triangle {
            draw: 0,
            edges: [(0, 1), (1, 2), (2, 0)].map(|(i, j)| edge(p[i], p[j])),
            bounds: [0, 0, 0, 0],
            origin: (0.0, 0.0),
            z: Plane::default(),
            inv_w: Plane::default(),
            planes: 0,
            flat: 0,
            front_facing: true,
        })
    }

    proptest! {
        /// A row's span holds exactly the pixels whose centres pass all three
        /// edge tests, for small and for huge triangles.
        #[test]
        fn spans_are_the_pixels_the_edge_tests_cover(
            coords in prop::array::uniform6(-(40i64 << SUBPIXEL_BITS)..(40i64 << SUBPIXEL_BITS)),
            scale in prop::sample::select(vec![1i64, 1, 37, 1000]),
            y in -45i32..45,
        ) {
            let p = [(coords[0], coords[1]), (coords[2], coords[3]), (coords[4], coords[5])]
                .map(|(x, y)| (x * scale, y * scale));
            let Some(tri) = triangle(p) else { return Ok(()) };
            let (a, b) = span(&tri, y, -45, 45);
            for x in -45..45 {
                let inside = tri.edges.iter().all(|e| e.at(x, y) >= 0);
                prop_assert_eq!(inside, x >= a && x < b, "x {} y {} span {:?}", x, y, (a, b));
            }
        }
    }
}

//! The framebuffer: an RGBA8 colour buffer, a depth buffer and an 8-bit
//! stencil buffer.
//!
//! Rows are stored top first (row 0 is the top of the image, as PNG stores
//! it); GL's window coordinates have y up, and setup converts between the
//! two once per vertex. Colour is 8 bits per channel as in the reference
//! implementation, so blending reads back what an 8-bit GL framebuffer
//! holds. Depth is an f32 in [0, 1] per pixel; polygon offset's unit is the
//! resolution of a 24-bit buffer (see `setup::DEPTH_RESOLUTION`).

use glam::Vec4;

use crate::error::{Error, Result};

/// The largest image side baft renders (GL's `MAX_VIEWPORT_DIMS` in Mesa).
pub const MAX_TARGET_SIZE: u32 = 16384;

/// The most pixels one image may have: 2^28 (16384 x 16384), 2 GiB of
/// colour and depth.
pub const MAX_TARGET_PIXELS: u64 = 1 << 28;

/// A colour and depth buffer.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    width: u32,
    height: u32,
    pub(crate) color: Vec<[u8; 4]>,
    pub(crate) depth: Vec<f32>,
    pub(crate) stencil: Vec<u8>,
}

/// Converts a colour in [0, 1] to 8 bits, rounding to nearest (as
/// llvmpipe does, measured: SCENES.md §1.6).
#[inline]
pub(crate) fn to_unorm8(c: Vec4) -> [u8; 4] {
    let v = c.clamp(Vec4::ZERO, Vec4::ONE) * 255.0 + Vec4::splat(0.5);
    [v.x as u8, v.y as u8, v.z as u8, v.w as u8]
}

impl Target {
    /// A `width`x`height` buffer cleared to transparent black and depth 1.
    pub fn new(width: u32, height: u32) -> Result<Self> {
        check_size(width, height)?;
        let n = width as usize * height as usize;
        Ok(Target {
            width,
            height,
            color: vec![[0, 0, 0, 0]; n],
            depth: vec![1.0; n],
            stencil: vec![0; n],
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// `glClear` of the colour buffer to `color` (RGBA in [0, 1]).
    pub fn clear_color(&mut self, color: Vec4) {
        self.color.fill(to_unorm8(color));
    }

    /// `glClear` of the depth buffer to `depth` (clamped to [0, 1]).
    pub fn clear_depth(&mut self, depth: f32) {
        self.depth.fill(depth.clamp(0.0, 1.0));
    }

    /// `glClear` of the stencil buffer (8 bits) to `value`.
    pub fn clear_stencil(&mut self, value: u8) {
        self.stencil.fill(value);
    }

    /// The stencil value of the pixel in column `x`, row `y` from the top.
    pub fn stencil_at(&self, x: u32, y: u32) -> u8 {
        self.stencil[self.index(x, y)]
    }

    /// All depth values, top row first.
    pub fn depths(&self) -> &[f32] {
        &self.depth
    }

    /// The colour of the pixel in column `x`, row `y` from the top.
    ///
    /// # Panics
    /// If (x, y) is outside the target.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.color[self.index(x, y)]
    }

    /// The depth of the pixel in column `x`, row `y` from the top.
    ///
    /// # Panics
    /// If (x, y) is outside the target.
    pub fn depth_at(&self, x: u32, y: u32) -> f32 {
        self.depth[self.index(x, y)]
    }

    fn index(&self, x: u32, y: u32) -> usize {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) is outside the {}x{} target",
            self.width,
            self.height
        );
        y as usize * self.width as usize + x as usize
    }

    /// All pixels, top row first.
    pub fn pixels(&self) -> &[[u8; 4]] {
        &self.color
    }

    /// The colour buffer as RGB bytes, top row first (what a PNG holds; GL's
    /// `glReadPixels` would give the rows bottom first).
    pub fn to_rgb8(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.write_rgb8(&mut out);
        out
    }

    /// The colour buffer as 8-bit RGB into `out` (replacing its contents,
    /// reusing its memory), top row first.
    pub fn write_rgb8(&self, out: &mut Vec<u8>) {
        out.resize(self.color.len() * 3, 0);
        rgb8(&self.color, out);
    }
}

/// RGBA `pixels` as RGB bytes into `out` (three bytes per pixel): four
/// pixels at a time as three 32-bit words, which is several times faster
/// than copying three bytes a pixel.
pub(crate) fn rgb8(pixels: &[[u8; 4]], out: &mut [u8]) {
    debug_assert_eq!(out.len(), pixels.len() * 3);
    let mut quads = pixels.chunks_exact(4);
    let mut outs = out.chunks_exact_mut(12);
    for (p, o) in (&mut quads).zip(&mut outs) {
        let [a, b, c, d] = [0, 1, 2, 3].map(|k| u32::from_le_bytes(p[k]));
        let words = [
            (a & 0x00ff_ffff) | (b << 24),
            ((b >> 8) & 0xffff) | (c << 16),
            ((c >> 16) & 0xff) | (d << 8),
        ];
        for (k, w) in words.iter().enumerate() {
            o[4 * k..4 * k + 4].copy_from_slice(&w.to_le_bytes());
        }
    }
    for (p, o) in quads
        .remainder()
        .iter()
        .zip(outs.into_remainder().chunks_exact_mut(3))
    {
        o.copy_from_slice(&p[..3]);
    }
}

/// Checks an image size against baft's limits.
pub fn check_size(width: u32, height: u32) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::Limits(format!(
            "an image of {width}x{height} pixels has nothing to draw: both sides must be at least 1"
        )));
    }
    if width > MAX_TARGET_SIZE
        || height > MAX_TARGET_SIZE
        || u64::from(width) * u64::from(height) > MAX_TARGET_PIXELS
    {
        return Err(Error::Limits(format!(
            "an image of {width}x{height} pixels is larger than baft renders \
             (at most {MAX_TARGET_SIZE} on a side)"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgb_bytes_are_the_pixels_without_alpha() {
        for n in 0..14 {
            let pixels = crate::test_util::noise_texels(n, n as u32);
            let mut out = vec![0u8; n * 3];
            rgb8(&pixels, &mut out);
            let want: Vec<u8> = pixels.iter().flat_map(|p| [p[0], p[1], p[2]]).collect();
            assert_eq!(out, want, "{n} pixels");
        }
    }

    #[test]
    fn conversion_rounds_to_nearest() {
        assert_eq!(to_unorm8(Vec4::new(0.0, 1.0, 0.5, 2.0)), [0, 255, 128, 255]);
        assert_eq!(to_unorm8(Vec4::splat(100.4 / 255.0)), [100; 4]);
        assert_eq!(to_unorm8(Vec4::splat(100.6 / 255.0)), [101; 4]);
    }

    #[test]
    fn absurd_sizes_are_refused() {
        assert!(Target::new(0, 10).is_err());
        assert!(Target::new(100_000, 100_000).is_err());
        assert!(check_size(16384, 16384).is_ok());
        assert!(check_size(16385, 1).is_err());
    }
}

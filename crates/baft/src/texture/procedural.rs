//! Procedural textures (digest §1): a texture is a function `texture(s, t)`.
//!
//! [`from_fn`] samples any such function at the texel centres of an image of
//! a chosen size; [`checkerboard`] and [`fake_sphere`] are the lecture's two
//! examples, texel for texel as the textbook (and the reference harness)
//! computes them.

use super::image::TexImage;
use crate::error::Result;

/// Samples `f(s, t)` at every texel centre, `s = (j + ½)/w`, `t = (i + ½)/h`
/// for column `j` and row `i` (row 0 at t = 0). `f` returns RGBA in [0, 1];
/// each channel is stored as `floor(255·v + ½)` (values are clamped first).
pub fn from_fn(
    width: u32,
    height: u32,
    mut f: impl FnMut(f64, f64) -> [f64; 4],
) -> Result<TexImage> {
    let mut texels = Vec::with_capacity(width as usize * height as usize);
    for i in 0..height {
        let t = (f64::from(i) + 0.5) / f64::from(height);
        for j in 0..width {
            let s = (f64::from(j) + 0.5) / f64::from(width);
            texels.push(f(s, t).map(unorm8));
        }
    }
    TexImage::new(width, height, texels)
}

/// Rounds a value in [0, 1] to the nearest 8-bit step; NaN becomes 0.
fn unorm8(v: f64) -> u8 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (255.0 * v + 0.5).floor() as u8
}

/// The lecture's `makeCheckerboard`: 64x64 texels in 8x8 squares, texel
/// `(i, j)` is `c = (((i/8) + (j/8)) % 2) * 255`, coloured `(c, c, 0)`; texel
/// (0, 0) is black.
pub fn checkerboard() -> TexImage {
    checkerboard_sized(64, 64).expect("64x64 is a valid size")
}

/// The checkerboard's rule at any size: 8x8-texel squares, texel (0, 0)
/// black, `(c, c, 0)` with `c = (((i/8) + (j/8)) % 2) * 255`.
pub fn checkerboard_sized(width: u32, height: u32) -> Result<TexImage> {
    let texels = (0..height)
        .flat_map(|i| {
            (0..width).map(move |j| {
                let c = (((i / 8) + (j / 8)) % 2) as u8 * 255;
                [c, c, 0, 255]
            })
        })
        .collect();
    TexImage::new(width, height, texels)
}

/// The lecture's `fakeSphere(s, t)`: a bright disc fading to its rim on a
/// dark ground, `r = √((s−½)² + (t−½)²)`, `1 − r/0.3` inside `r < 0.3`, `0.2`
/// outside.
pub fn fake_sphere_fn(s: f64, t: f64) -> f64 {
    let r = ((s - 0.5).powi(2) + (t - 0.5).powi(2)).sqrt();
    if r < 0.3 { 1.0 - r / 0.3 } else { 0.2 }
}

/// [`fake_sphere_fn`] sampled into a grey RGB texture of the given size (the
/// lecture and the reference scenes use 64x64; outside the disc the texel is
/// 51).
pub fn fake_sphere(width: u32, height: u32) -> Result<TexImage> {
    from_fn(width, height, |s, t| {
        let v = fake_sphere_fn(s, t);
        [v, v, v, 1.0]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checkerboard_is_the_textbook_pattern() {
        let c = checkerboard();
        assert_eq!(c.texel(0, 0), [0, 0, 0, 255]);
        assert_eq!(c.texel(0, 8), [255, 255, 0, 255]);
        assert_eq!(c.texel(8, 8), [0, 0, 0, 255]);
        assert_eq!(c.texel(63, 7), [255, 255, 0, 255]);
        let yellow = c.texels().iter().filter(|t| t[0] == 255).count();
        assert_eq!(yellow, 64 * 64 / 2);
    }

    #[test]
    fn fake_sphere_matches_the_formula_at_texel_centres() {
        let img = fake_sphere(64, 64).unwrap();
        assert_eq!(img.texel(0, 0), [51, 51, 51, 255]);
        // Texel (32, 32) has centre (32.5/64, 32.5/64): r = √2·0.5/64.
        let r = (2.0f64).sqrt() * 0.5 / 64.0;
        let g = (255.0 * (1.0 - r / 0.3) + 0.5).floor() as u8;
        assert_eq!(img.texel(32, 32)[0], g);
    }

    #[test]
    fn from_fn_samples_at_texel_centres_with_row_zero_at_t_zero() {
        let img = from_fn(4, 2, |s, t| [s, t, 0.0, 1.0]).unwrap();
        assert_eq!(img.texel(0, 0)[..2], [unorm8(0.125), unorm8(0.25)]);
        assert_eq!(img.texel(1, 3)[..2], [unorm8(0.875), unorm8(0.75)]);
    }
}

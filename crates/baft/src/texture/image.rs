//! Texel storage and image loading (digest §1; GL 1.5 §3.8.1).
//!
//! A [`TexImage`] is one rectangular array of texels, `txtr[row][col]`, with
//! **row 0 at t = 0**: the bottom row of the picture as a viewer shows it.
//! That is what the lecture's `readBMPFile` followed by `glTexImage2D` gives
//! (BMP files are stored bottom-up and are used in file order), so images
//! decoded top-down (PNG, JPEG, top-down BMP) are flipped on load.
//!
//! Every texel is stored as four bytes, whatever its [`Format`]: luminance
//! `L` is kept as `(L, L, L, 1)`, RGB as `(R, G, B, 1)`. The base format is
//! kept beside the texels because the texture environment (GL 1.5 table
//! 3.22) depends on it. The cost is memory (4 bytes for a 1-byte luminance
//! texel); the gain is one fetch path, one aligned 32-bit load per texel, for
//! every format. Storing each format natively would put a format branch in
//! the innermost sampling loop.

use std::path::Path;

use crate::error::{Error, Result};

/// The largest texture side baft accepts (llvmpipe's `GL_MAX_TEXTURE_SIZE`).
pub const MAX_TEXTURE_SIZE: u32 = 16384;

named_enum! {
    /// A GL base internal format (GL 1.5 table 3.15): which of the texel's
    /// components are meaningful, which decides the texture environment's
    /// result (table 3.22).
    Format {
        /// `A`: colour comes from the fragment, alpha from the texture.
        Alpha = "alpha",
        /// `L`: one grey value, used as R = G = B.
        Luminance = "luminance",
        /// `L, A`.
        LuminanceAlpha = "luminance_alpha",
        /// `I`: one value used for R, G, B and A.
        Intensity = "intensity",
        /// `R, G, B`.
        Rgb = "rgb",
        /// `R, G, B, A`.
        Rgba = "rgba",
    }
}

impl Format {
    /// Converts an RGBA texel to this format's stored form: the components
    /// the format does not have take GL's defaults (table 3.21: missing
    /// colour is 0, missing alpha is 1); luminance is taken from red, as
    /// GL does when it converts RGB to L (§3.6.4, "Conversion to L").
    pub fn convert(self, [r, g, b, a]: [u8; 4]) -> [u8; 4] {
        match self {
            Format::Alpha => [0, 0, 0, a],
            Format::Luminance => [r, r, r, 255],
            Format::LuminanceAlpha => [r, r, r, a],
            Format::Intensity => [r, r, r, r],
            Format::Rgb => [r, g, b, 255],
            Format::Rgba => [r, g, b, a],
        }
    }
}

/// One rectangular array of texels; row 0 is t = 0 (the picture's bottom).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TexImage {
    width: u32,
    height: u32,
    texels: Vec<[u8; 4]>,
}

impl TexImage {
    /// Makes an image from texels given row by row, row 0 first (t = 0).
    pub fn new(width: u32, height: u32, texels: Vec<[u8; 4]>) -> Result<Self> {
        check_size(width, height)?;
        if texels.len() != width as usize * height as usize {
            return Err(Error::Parameter(format!(
                "a {width}x{height} texture needs {} texels, got {}",
                width as usize * height as usize,
                texels.len()
            )));
        }
        Ok(TexImage {
            width,
            height,
            texels,
        })
    }

    /// Makes an image of one colour.
    pub fn filled(width: u32, height: u32, texel: [u8; 4]) -> Result<Self> {
        check_size(width, height)?;
        Ok(TexImage {
            width,
            height,
            texels: vec![texel; width as usize * height as usize],
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// All texels, row 0 (t = 0) first.
    pub fn texels(&self) -> &[[u8; 4]] {
        &self.texels
    }

    /// The texel in row `i` (t index) and column `j` (s index).
    pub fn texel(&self, i: u32, j: u32) -> [u8; 4] {
        self.texels[i as usize * self.width as usize + j as usize]
    }

    /// Converts every texel to `format`'s stored form (see [`Format::convert`]).
    pub fn converted(mut self, format: Format) -> Self {
        for t in &mut self.texels {
            *t = format.convert(*t);
        }
        self
    }

    /// Reverses the row order (bottom-up ↔ top-down).
    pub fn flipped(mut self) -> Self {
        let w = self.width as usize;
        let h = self.height as usize;
        for y in 0..h / 2 {
            let (top, bottom) = self.texels.split_at_mut((h - 1 - y) * w);
            top[y * w..(y + 1) * w].swap_with_slice(&mut bottom[..w]);
        }
        self
    }
}

fn check_size(width: u32, height: u32) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::Parameter(format!(
            "a texture cannot be {width}x{height}: both sides must be at least 1"
        )));
    }
    if width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE {
        return Err(Error::Limits(format!(
            "a {width}x{height} texture is larger than the largest baft accepts, \
             {MAX_TEXTURE_SIZE}x{MAX_TEXTURE_SIZE}"
        )));
    }
    Ok(())
}

/// Which way the rows of a loaded image are put into texture rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowOrder {
    /// Row 0 is the picture's bottom row (t = 0): 2-D textures, as
    /// `readBMPFile` + `glTexImage2D`.
    BottomUp,
    /// Row 0 is the picture's top row, as stored in a PNG file: what GL's
    /// cube-map face orientation expects (GL 1.5 table 3.19).
    TopDown,
}

/// Loads a BMP (24-bit, 32-bit or 8-bit palettized, bottom-up or top-down),
/// PNG, JPEG or GIF file, returning its texels and the base format that
/// matches its channels (grey → luminance, grey+alpha → luminance-alpha,
/// colour → RGB, colour+alpha → RGBA). 16-bit channels are reduced to 8.
pub fn load_image(path: &Path, order: RowOrder) -> Result<(TexImage, Format)> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let reader = image::ImageReader::new(std::io::Cursor::new(&bytes))
        .with_guessed_format()
        .map_err(|e| Error::io(path, e))?;
    if reader.format().is_none() {
        return Err(Error::image(
            path,
            "is not an image baft can read (BMP, PNG, JPEG or GIF)",
        ));
    }
    let decoded = reader
        .decode()
        .map_err(|e| Error::image(path, format!("cannot be decoded: {e}")))?;
    let (width, height) = (decoded.width(), decoded.height());
    check_size(width, height).map_err(|e| Error::image(path, e.to_string()))?;
    let color = decoded.color();
    let format = match (color.has_color(), color.has_alpha()) {
        (false, false) => Format::Luminance,
        (false, true) => Format::LuminanceAlpha,
        (true, false) => Format::Rgb,
        (true, true) => Format::Rgba,
    };
    let rgba = decoded.into_rgba8();
    let texels = rgba.pixels().map(|p| p.0).collect();
    let image = TexImage {
        width,
        height,
        texels,
    }
    .converted(format);
    let image = match order {
        RowOrder::TopDown => image,
        RowOrder::BottomUp => image.flipped(),
    };
    Ok((image, format))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flipping_twice_restores_and_once_reverses_rows() {
        let texels: Vec<[u8; 4]> = (0..12).map(|i| [i, 0, 0, 255]).collect();
        let image = TexImage::new(4, 3, texels).unwrap();
        let flipped = image.clone().flipped();
        assert_eq!(flipped.texel(0, 1), image.texel(2, 1));
        assert_eq!(flipped.texel(1, 3), image.texel(1, 3));
        assert_eq!(flipped.flipped(), image);
    }

    #[test]
    fn zero_and_oversized_images_are_refused() {
        assert!(TexImage::filled(0, 4, [0; 4]).is_err());
        assert!(matches!(
            TexImage::filled(MAX_TEXTURE_SIZE + 1, 1, [0; 4]),
            Err(Error::Limits(_))
        ));
    }

    #[test]
    fn luminance_conversion_keeps_red_and_opaque_alpha() {
        assert_eq!(Format::Luminance.convert([7, 8, 9, 10]), [7, 7, 7, 255]);
        assert_eq!(Format::Intensity.convert([7, 8, 9, 10]), [7, 7, 7, 7]);
        assert_eq!(Format::Alpha.convert([7, 8, 9, 10]), [0, 0, 0, 10]);
    }
}

//! Textures: texel arrays, their sources, mipmaps and sampling.
//!
//! * [`image`]: texel storage ([`TexImage`], [`Format`]) and loading BMP,
//!   PNG, JPEG and GIF files with t = 0 at the picture's bottom row;
//! * [`procedural`]: textures as functions `texture(s, t)`, the lecture's
//!   checkerboard and `fakeSphere`;
//! * [`mipmap`]: box-filtered mip chains;
//! * [`sampler`]: wrap modes, filters and λ, GL 1.5 §3.8.7–3.8.10.

pub mod image;
pub mod mipmap;
pub mod procedural;
pub mod sampler;

pub use self::image::{Format, RowOrder, TexImage, load_image};
pub use self::sampler::{MagFilter, MinFilter, Sampler, SamplerParams, Wrap};

use crate::error::{Error, Result};

/// A texture object's images: level 0 and, if it has them, its mip levels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Texture {
    format: Format,
    levels: Vec<TexImage>,
}

impl Texture {
    /// A texture with one level. The texels are converted to `format`'s
    /// stored form (a luminance texture keeps only red, say).
    pub fn new(format: Format, level0: TexImage) -> Self {
        Texture {
            format,
            levels: vec![level0.converted(format)],
        }
    }

    /// A texture with the given levels (`levels[k]` is level k). Each level
    /// must be half the size of the one before, as [`mipmap::next_size`]
    /// says; the chain may stop before 1x1 (sampling with a mipmap filter
    /// then needs `max_level` to say where it ends).
    pub fn from_levels(format: Format, levels: Vec<TexImage>) -> Result<Self> {
        let Some(first) = levels.first() else {
            return Err(Error::Parameter(
                "a texture needs at least one level".into(),
            ));
        };
        let (mut w, mut h) = (first.width(), first.height());
        for (k, level) in levels.iter().enumerate().skip(1) {
            (w, h) = mipmap::next_size(w, h);
            if (level.width(), level.height()) != (w, h) {
                return Err(Error::Parameter(format!(
                    "mip level {k} is {}x{} but must be {w}x{h} (half of level {})",
                    level.width(),
                    level.height(),
                    k - 1
                )));
            }
        }
        Ok(Texture {
            format,
            levels: levels.into_iter().map(|l| l.converted(format)).collect(),
        })
    }

    /// This texture with level 0 kept and every level below it replaced by
    /// the box-filtered chain down to 1x1.
    pub fn with_box_mipmaps(mut self) -> Self {
        self.levels.truncate(1);
        let level0 = self.levels.pop().expect("a texture has level 0");
        self.levels = mipmap::box_chain(level0);
        self
    }

    pub fn format(&self) -> Format {
        self.format
    }

    /// Level 0, then each mip level.
    pub fn levels(&self) -> &[TexImage] {
        &self.levels
    }

    pub fn width(&self) -> u32 {
        self.levels[0].width()
    }

    pub fn height(&self) -> u32 {
        self.levels[0].height()
    }
}

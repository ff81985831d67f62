//! Textures: texel arrays, their sources, mipmaps and sampling.
//!
//! * [`image`]: texel storage ([`TexImage`], [`Format`]) and loading BMP,
//!   PNG, JPEG and GIF files with t = 0 at the picture's bottom row;
//! * [`procedural`]: textures as functions `texture(s, t)`, the lecture's
//!   checkerboard and `fakeSphere`;
//! * [`mipmap`]: box-filtered mip chains;
//! * [`sampler`]: wrap modes, filters and λ, GL 1.5 §3.8.7–3.8.10;
//! * [`cubemap`]: cube-map faces, face selection (§3.8.6) and their
//!   loading from six files, a cross or a strip.

pub mod cubemap;
pub mod image;
pub mod mipmap;
pub mod procedural;
pub mod sampler;

pub use self::cubemap::{CubeFace, CubeSampler};
pub use self::image::{Format, MAX_TEXTURE_SIZE, RowOrder, TexImage, load_image};
pub use self::sampler::{MagFilter, MinFilter, Sampler, SamplerParams, Wrap};

use crate::error::{Error, Result};

named_enum! {
    /// A texture target: a 2-D image, or a cube map of six square faces
    /// (GL 1.3, §3.8.6).
    TextureKind { TwoD = "2d", Cube = "cube" }
}

/// A texture object's images: for a 2-D texture level 0 and its mip levels,
/// for a cube map the same for each of its six faces, in the order of
/// [`CubeFace::ALL`] (POSITIVE_X, NEGATIVE_X, POSITIVE_Y, …).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Texture {
    format: Format,
    kind: TextureKind,
    faces: Vec<Vec<TexImage>>,
}

impl Texture {
    /// A 2-D texture with one level. The texels are converted to `format`'s
    /// stored form (a luminance texture keeps only red, say).
    pub fn new(format: Format, level0: TexImage) -> Self {
        Texture {
            format,
            kind: TextureKind::TwoD,
            faces: vec![vec![level0.converted(format)]],
        }
    }

    /// A 2-D texture with the given levels (`levels[k]` is level k). Each
    /// level must be half the size of the one before, as
    /// [`mipmap::next_size`] says; the chain may stop before 1x1 (sampling
    /// with a mipmap filter then needs `max_level` to say where it ends).
    pub fn from_levels(format: Format, levels: Vec<TexImage>) -> Result<Self> {
        check_chain(&levels)?;
        Ok(Texture {
            format,
            kind: TextureKind::TwoD,
            faces: vec![levels.into_iter().map(|l| l.converted(format)).collect()],
        })
    }

    /// A cube map from its six faces in [`CubeFace::ALL`] order, each
    /// square and all of one size (GL 1.5 §3.8.1), rows as GL's face
    /// orientation expects (table 3.20: see [`cubemap`]).
    pub fn cube(format: Format, faces: [TexImage; 6]) -> Result<Self> {
        let size = faces[0].width();
        for (face, image) in CubeFace::ALL.iter().zip(&faces) {
            if image.width() != image.height() {
                return Err(Error::Parameter(format!(
                    "cube face {} is {}x{}: cube-map faces must be square",
                    face.name(),
                    image.width(),
                    image.height()
                )));
            }
            if image.width() != size {
                return Err(Error::Parameter(format!(
                    "cube face {} is {}x{} but {} is {size}x{size}: all six faces must be one size",
                    face.name(),
                    image.width(),
                    image.height(),
                    CubeFace::ALL[0].name()
                )));
            }
        }
        Ok(Texture {
            format,
            kind: TextureKind::Cube,
            faces: faces
                .into_iter()
                .map(|f| vec![f.converted(format)])
                .collect(),
        })
    }

    /// A cube map whose faces (in [`CubeFace::ALL`] order) each have their
    /// mip levels, as [`Texture::from_levels`] checks them; level 0 as
    /// [`Texture::cube`] checks it.
    pub fn cube_from_levels(format: Format, faces: [Vec<TexImage>; 6]) -> Result<Self> {
        for chain in &faces {
            check_chain(chain)?;
        }
        let level0 = faces.each_ref().map(|chain| chain[0].clone());
        let mut cube = Texture::cube(format, level0)?;
        cube.faces = faces
            .into_iter()
            .map(|chain| chain.into_iter().map(|l| l.converted(format)).collect())
            .collect();
        Ok(cube)
    }

    /// This texture with level 0 kept and every level below it replaced by
    /// the box-filtered chain down to 1x1 (for each face of a cube map).
    pub fn with_box_mipmaps(mut self) -> Self {
        for chain in &mut self.faces {
            chain.truncate(1);
            let level0 = chain.pop().expect("a texture has level 0");
            *chain = mipmap::box_chain(level0);
        }
        self
    }

    pub fn format(&self) -> Format {
        self.format
    }

    pub fn kind(&self) -> TextureKind {
        self.kind
    }

    /// Level 0, then each mip level (of the first face, for a cube map).
    pub fn levels(&self) -> &[TexImage] {
        &self.faces[0]
    }

    /// The levels of face `k` (0 for a 2-D texture).
    pub fn face(&self, k: usize) -> &[TexImage] {
        &self.faces[k]
    }

    pub fn width(&self) -> u32 {
        self.faces[0][0].width()
    }

    pub fn height(&self) -> u32 {
        self.faces[0][0].height()
    }
}

/// Checks that each level is half the size of the one before.
fn check_chain(levels: &[TexImage]) -> Result<()> {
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
    Ok(())
}

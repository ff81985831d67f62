//! baft: the texture-mapping pipeline of classic fixed-function OpenGL,
//! on the CPU.
//!
//! The crate follows the lecture's figure 10 (see `ARCHITECTURE.md`):
//!
//! * [`texture`]: texel arrays from images and procedures, mipmaps, and
//!   sampling with GL 1.5's wrap modes, filters and level of detail;
//! * [`transform`] and [`light`]: the matrix stack, GL's and GLU's matrices,
//!   and the fixed-function lighting equation;
//! * [`pipeline`]: vertex processing, clipping, setup, binning into tiles,
//!   rasterization and per-fragment operations into a [`Target`];
//! * [`scene`]: scene files (TOML) parsed, resolved into draws and rendered.
//!
//! ```
//! use std::sync::Arc;
//! use baft::pipeline::{DrawState, Frame, Primitive, Renderer, Target, TextureUnit, Vertex};
//! use baft::texture::{procedural, Format, SamplerParams, Texture};
//!
//! let mut target = Target::new(64, 64)?;
//! let checker = Arc::new(Texture::new(Format::Rgb, procedural::checkerboard()));
//! let mut state = DrawState::new(64, 64);
//! state.textures.push(TextureUnit::new(checker, SamplerParams::default_nearest()));
//! let quad = [
//!     Vertex::new(-1.0, -1.0, 0.0).tex(0.0, 0.0),
//!     Vertex::new(1.0, -1.0, 0.0).tex(1.0, 0.0),
//!     Vertex::new(1.0, 1.0, 0.0).tex(1.0, 1.0),
//!     Vertex::new(-1.0, 1.0, 0.0).tex(0.0, 1.0),
//! ];
//! let mut frame = Frame::for_target(&target);
//! frame.draw(&state, Primitive::Quads, &quad);
//! Renderer::new(1)?.render(&frame, &mut target)?;
//! // Texel (0, 0) of the checkerboard is black and lands bottom-left.
//! assert_eq!(target.pixel(0, 63), [0, 0, 0, 255]);
//! # Ok::<(), baft::Error>(())
//! ```

#![deny(unsafe_code)]

/// A fixed-function enum whose values have scene-file names: the enum, its
/// `NAMES` (in declaration order), `parse` and `name`.
macro_rules! named_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vm])* $variant),+ }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The names scene files use, in declaration order.
            pub const NAMES: &'static [&'static str] = &[$($text),+];

            /// Parses one of [`Self::NAMES`].
            pub fn parse(name: &str) -> Option<Self> {
                match name {
                    $($text => Some($name::$variant),)+
                    _ => None,
                }
            }

            /// The name [`Self::parse`] accepts for this value.
            pub fn name(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }
        }
    };
}

pub mod error;
pub mod explain;
pub mod gl;
mod lanes;
pub mod light;
pub mod mesh;
pub mod output;
pub mod pipeline;
pub mod scene;
pub mod shadow;
#[cfg(test)]
mod test_util;
pub mod texture;
pub mod transform;

pub use error::{Error, Result};
pub use pipeline::{Frame, Renderer, Target};

//! A figure's canvas: renders pasted where they go, and the labels, lines
//! and marks between them drawn by `plotters` (text in DejaVu Sans, built
//! into the library so a figure looks the same on every machine).

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::{Error, Result};
use crate::texture::TexImage;

/// DejaVu Sans 2.37 (assets/fonts, Bitstream Vera licence).
static FONT: &[u8] = include_bytes!("../../../../assets/fonts/DejaVuSans.ttf");

/// The font family every label is drawn in.
pub(super) const FAMILY: &str = "sans-serif";

/// Registers [`FONT`] with plotters, once per process.
fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
            .unwrap_or_else(|_| panic!("the built-in DejaVu Sans is a valid font"));
    });
}

/// A plotters failure as baft's error (drawing into memory fails only on
/// a bug, but it is reported, not unwrapped).
pub(super) fn drawing<T, E: std::fmt::Display>(r: std::result::Result<T, E>) -> Result<T> {
    r.map_err(|e| Error::Parameter(format!("drawing a figure: {e}")))
}

/// Where a label's anchor point is on it.
#[derive(Clone, Copy, Debug)]
pub(super) enum Anchor {
    /// The label's centre.
    Centre,
    /// The left end of the label, halfway up.
    Left,
}

/// An RGB picture being composed.
pub(super) struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    /// A `width`x`height` canvas of one colour.
    pub fn new(width: u32, height: u32, background: [u8; 3]) -> Canvas {
        register_font();
        let rgb = background
            .iter()
            .copied()
            .cycle()
            .take(3 * width as usize * height as usize)
            .collect();
        Canvas { width, height, rgb }
    }

    /// Copies `image` (alpha ignored) with its top-left corner at (x, y);
    /// what falls outside the canvas is cut off.
    pub fn paste(&mut self, image: &TexImage, x: u32, y: u32) {
        for j in 0..image.height().min(self.height.saturating_sub(y)) {
            for i in 0..image.width().min(self.width.saturating_sub(x)) {
                let t = image.texel(j, i);
                let at = 3 * ((y + j) as usize * self.width as usize + (x + i) as usize);
                self.rgb[at..at + 3].copy_from_slice(&t[..3]);
            }
        }
    }

    /// Fills the `w`x`h` rectangle with top-left corner (x, y) (cut off
    /// at the canvas's edges).
    pub fn fill(&mut self, x: u32, y: u32, w: u32, h: u32, color: [u8; 3]) {
        for row in y..(y + h).min(self.height) {
            for col in x..(x + w).min(self.width) {
                let at = 3 * (row as usize * self.width as usize + col as usize);
                self.rgb[at..at + 3].copy_from_slice(&color);
            }
        }
    }

    /// Runs `f` on the whole canvas as a plotters drawing area (pixel
    /// coordinates, y down).
    pub fn draw<T>(
        &mut self,
        f: impl FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<T>,
    ) -> Result<T> {
        let area = BitMapBackend::with_buffer(&mut self.rgb, (self.width, self.height))
            .into_drawing_area();
        let out = f(&area)?;
        drawing(area.present())?;
        Ok(out)
    }

    /// Writes `text` `size` pixels high in `color` at (x, y), which is the
    /// label's `anchor`.
    pub fn label(
        &mut self,
        text: &str,
        (x, y): (i32, i32),
        size: f64,
        color: [u8; 3],
        anchor: Anchor,
    ) -> Result<()> {
        self.draw(|area| {
            drawing(area.draw(&Text::new(
                text.to_string(),
                (x, y),
                text_style(size, color, anchor),
            )))
        })
    }

    /// A line `width` pixels wide from `a` to `b`.
    pub fn line(&mut self, a: (i32, i32), b: (i32, i32), color: [u8; 3], width: u32) -> Result<()> {
        self.draw(|area| {
            let style = rgb(color).stroke_width(width);
            drawing(area.draw(&PathElement::new(vec![a, b], style)))
        })
    }

    /// The outline of the rectangle with corners `a` and `b`.
    pub fn frame(
        &mut self,
        a: (i32, i32),
        b: (i32, i32),
        color: [u8; 3],
        width: u32,
    ) -> Result<()> {
        self.draw(|area| {
            let style = rgb(color).stroke_width(width);
            drawing(area.draw(&Rectangle::new([a, b], style)))
        })
    }

    /// The polygon with corners `points`, filled with `color`.
    pub fn polygon(&mut self, points: &[(i32, i32)], color: [u8; 3]) -> Result<()> {
        self.draw(|area| drawing(area.draw(&Polygon::new(points.to_vec(), rgb(color).filled()))))
    }

    /// A filled disc of radius `r` around `c`, outlined in black.
    pub fn dot(&mut self, c: (i32, i32), r: i32, color: [u8; 3]) -> Result<()> {
        self.draw(|area| {
            drawing(area.draw(&Circle::new(c, r, rgb(color).filled())))?;
            drawing(area.draw(&Circle::new(c, r, BLACK.stroke_width(1))))
        })
    }

    /// The picture.
    pub fn into_image(self) -> Result<TexImage> {
        let texels = self
            .rgb
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2], 255])
            .collect();
        TexImage::new(self.width, self.height, texels)
    }
}

/// `color` as plotters' colour.
pub(super) fn rgb([r, g, b]: [u8; 3]) -> RGBColor {
    RGBColor(r, g, b)
}

/// The labels' style: DejaVu Sans, `size` pixels, `color`, placed by
/// `anchor`.
pub(super) fn text_style(size: f64, color: [u8; 3], anchor: Anchor) -> TextStyle<'static> {
    let pos = match anchor {
        Anchor::Centre => Pos::new(HPos::Center, VPos::Center),
        Anchor::Left => Pos::new(HPos::Left, VPos::Center),
    };
    TextStyle {
        font: (FAMILY, size).into_font(),
        color: rgb(color).to_backend_color(),
        pos,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_drawn_in_the_built_in_font() {
        let mut canvas = Canvas::new(120, 40, [255; 3]);
        canvas
            .label("+X", (60, 20), 24.0, [0, 0, 0], Anchor::Centre)
            .unwrap();
        let image = canvas.into_image().unwrap();
        let dark: Vec<(u32, u32)> = (0..40)
            .flat_map(|y| (0..120).map(move |x| (x, y)))
            .filter(|&(x, y)| image.texel(y, x)[0] < 100)
            .collect();
        assert!(dark.len() > 40, "the label has {} dark pixels", dark.len());
        // Centred: the ink lies around (60, 20), within the label's size.
        let (lo, hi) = (
            dark.iter().map(|p| p.0).min().unwrap(),
            dark.iter().map(|p| p.0).max().unwrap(),
        );
        assert!(
            lo > 35 && hi < 85 && lo < 60 && hi > 60,
            "ink in columns {lo}..{hi}"
        );
    }
}

//! The lecture's figures, drawn by baft's own pipeline: `baft explain
//! FIGURE`. Each figure is a picture made of renders (and, where the
//! lecture plots a formula, of the formula), so that what it shows is what
//! the renderer does.

mod canvas;
mod cube_layout;
mod filtering;
mod g_of_f;
mod perspective;
mod pipeline;
mod shadow_buffer;
mod subrect;

use crate::error::Result;
use crate::pipeline::{Renderer, Target};
use crate::texture::TexImage;

named_enum! {
    /// A figure `baft explain` draws.
    Figure {
        /// Figures 4–5: one checkered square tilted back in perspective,
        /// drawn with perspective-correct interpolation | with texture
        /// coordinates stepped linearly across the screen (affine) | the
        /// difference between the two.
        Perspective = "perspective",
        /// Figures 20–21: the lecture's checkerboard magnified (top) and
        /// minified (bottom) under NEAREST, LINEAR and trilinear
        /// mipmapping (LINEAR_MIPMAP_LINEAR), each render enlarged three
        /// times pixel by pixel.
        Filtering = "filtering",
        /// Figures 7–8: `g = f / lerp(b4/a4, 1, f)`, how far along an
        /// edge in 3D a point is that lies a fraction f along its
        /// projection, for several depth ratios, with dots measured from
        /// baft's rasterizer on a real edge.
        GOfF = "g-of-f",
        /// Figure 11: sub-rectangles of texture space, one reaching
        /// outside [0, 1], and the polygons baft maps them onto.
        Subrect = "subrect",
        /// Figure 17: the six faces of a cube map baft renders from the
        /// centre of a small scene, unfolded in the lecture's order and
        /// labelled +X … −Z.
        CubeLayout = "cube-layout",
        /// Figure 24: the camera's view and the light's depth buffer side
        /// by side, two points' D and d[i][j] marked and compared.
        ShadowBuffer = "shadow-buffer",
        /// Figure 10: one triangle followed through the pipeline: eye
        /// space, clipped in device coordinates, on the screen's pixels,
        /// rasterized and textured.
        Pipeline = "pipeline",
    }
}

/// Draws `figure` with `renderer`.
pub fn draw(figure: Figure, renderer: &Renderer) -> Result<TexImage> {
    match figure {
        Figure::Perspective => perspective::draw(renderer),
        Figure::Filtering => filtering::draw(renderer),
        Figure::GOfF => g_of_f::draw(renderer),
        Figure::Subrect => subrect::draw(renderer),
        Figure::CubeLayout => cube_layout::draw(renderer),
        Figure::ShadowBuffer => shadow_buffer::draw(renderer),
        Figure::Pipeline => pipeline::draw(renderer),
    }
}

/// White between the panels of a figure, in pixels.
pub(crate) const GAP: u32 = 6;

/// `image` with every pixel a `k`x`k` square.
fn enlarge(image: &TexImage, k: u32) -> Result<TexImage> {
    let (w, h) = (image.width() * k, image.height() * k);
    let texels = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x / k, y / k)))
        .map(|(x, y)| image.texels()[(y * image.width() + x) as usize])
        .collect();
    TexImage::new(w, h, texels)
}

/// Panels of one width one above another, `GAP` white rows between them.
fn one_above_another(panels: &[&TexImage]) -> Result<TexImage> {
    let w = panels[0].width();
    debug_assert!(panels.iter().all(|p| p.width() == w));
    let h = panels.iter().map(|p| p.height()).sum::<u32>() + GAP * (panels.len() as u32 - 1);
    let mut texels = Vec::with_capacity((w * h) as usize);
    for (k, panel) in panels.iter().enumerate() {
        if k > 0 {
            texels.extend(std::iter::repeat_n([255u8; 4], (GAP * w) as usize));
        }
        texels.extend_from_slice(panel.texels());
    }
    TexImage::new(w, h, texels)
}

/// A target's colour buffer as an image.
fn image_of(target: &Target) -> Result<TexImage> {
    TexImage::new(target.width(), target.height(), target.pixels().to_vec())
}

/// Panels of one height side by side, `GAP` white pixels between them.
fn side_by_side(panels: &[&TexImage]) -> Result<TexImage> {
    let h = panels[0].height();
    debug_assert!(panels.iter().all(|p| p.height() == h));
    let w = panels.iter().map(|p| p.width()).sum::<u32>() + GAP * (panels.len() as u32 - 1);
    let mut texels = vec![[255u8; 4]; (w * h) as usize];
    let mut x0 = 0;
    for panel in panels {
        for y in 0..panel.height() {
            let row = &panel.texels()[(y * panel.width()) as usize..][..panel.width() as usize];
            texels[(y * w + x0) as usize..][..row.len()].copy_from_slice(row);
        }
        x0 += panel.width() + GAP;
    }
    TexImage::new(w, h, texels)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every figure draws: a picture of a figure's size, not blank, and
    /// the same for one thread as for two.
    #[test]
    fn every_figure_draws_the_same_on_any_number_of_threads() {
        let (one, two) = (Renderer::new(1).unwrap(), Renderer::new(2).unwrap());
        for &figure in Figure::ALL {
            let a = draw(figure, &one).unwrap();
            assert!(
                a.width() >= 300 && a.height() >= 300,
                "{}: {}x{}",
                figure.name(),
                a.width(),
                a.height()
            );
            let mut colours = std::collections::BTreeSet::<[u8; 4]>::new();
            colours.extend(a.texels());
            assert!(
                colours.len() >= 3,
                "{}: {} colours",
                figure.name(),
                colours.len()
            );
            let b = draw(figure, &two).unwrap();
            assert!(a == b, "{} differs with two threads", figure.name());
        }
    }
}

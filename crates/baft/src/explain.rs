//! The lecture's figures, drawn by baft's own pipeline: `baft explain
//! FIGURE`. Each figure is a picture made of renders (and, where the
//! lecture plots a formula, of the formula), so that what it shows is what
//! the renderer does.

use std::path::Path;

use crate::error::Result;
use crate::pipeline::{FragmentView, Renderer, Target};
use crate::scene::{FilterChoice, RenderOptions, Scene, TextureOverride};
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
    }
}

/// Draws `figure` with `renderer`.
pub fn draw(figure: Figure, renderer: &Renderer) -> Result<TexImage> {
    match figure {
        Figure::Perspective => perspective(renderer),
        Figure::Filtering => filtering(renderer),
    }
}

/// The scene of the `perspective` figure: a square with the lecture's
/// checkerboard (`makeCheckerboard`), 60° tilted back, seen by a
/// perspective camera.
pub const PERSPECTIVE_SCENE: &str = r#"
[output]
size = [320, 320]
background = [0.35, 0.45, 0.6]

[camera]
perspective = { fovy = 50.0, near = 0.5, far = 20.0 }
look_at = { eye = [0.0, 0.0, 3.2], center = [0.0, -0.3, 0.0] }

[textures.checks]
procedural = "checkerboard"
filter = "nearest"

[[objects]]
name = "square"
texture = "checks"
texture_env = "replace"
transform = [{ rotate = -60.0, axis = [1.0, 0.0, 0.0] }]
blocks = [{ primitive = "quads", vertices = [
    { position = [-1.3, -1.3, 0.0], texcoord = [0.0, 0.0] },
    { position = [1.3, -1.3, 0.0], texcoord = [1.0, 0.0] },
    { position = [1.3, 1.3, 0.0], texcoord = [1.0, 1.0] },
    { position = [-1.3, 1.3, 0.0], texcoord = [0.0, 1.0] },
] }]
"#;

/// White between the panels of a figure, in pixels.
const GAP: u32 = 6;

fn perspective(renderer: &Renderer) -> Result<TexImage> {
    let scene = Scene::from_str(PERSPECTIVE_SCENE, Path::new("<the perspective figure>"))?;
    let correct = scene.render(&RenderOptions::default(), renderer)?;
    let affine = scene.render(
        &RenderOptions {
            view: Some(FragmentView::Affine),
            ..RenderOptions::default()
        },
        renderer,
    )?;
    let difference: Vec<[u8; 4]> = correct
        .pixels()
        .iter()
        .zip(affine.pixels())
        .map(|(a, b)| {
            let d = |k: usize| a[k].abs_diff(b[k]);
            [d(0), d(1), d(2), 255]
        })
        .collect();
    let (w, h) = (correct.width(), correct.height());
    let difference = TexImage::new(w, h, difference)?;
    side_by_side(&[&image_of(&correct)?, &image_of(&affine)?, &difference])
}

/// The scene of the `filtering` figure: the checkerboard (64x64 texels
/// of 8x8 squares) on a square filling an 80x80 picture, `REPEATS` times
/// across it (a quarter: magnified 5 times; 32 times: minified 25.6
/// times, λ ≈ 4.7, where the mip levels are grey).
fn filtering_scene(repeats: f64) -> String {
    format!(
        r#"
[output]
size = [80, 80]
background = [0.0, 0.0, 0.0]
[camera]
ortho = {{ left = -1.0, right = 1.0, bottom = -1.0, top = 1.0, near = -1.0, far = 1.0 }}
[textures.checks]
procedural = "checkerboard"
[[objects]]
name = "square"
texture = "checks"
texture_env = "replace"
blocks = [{{ primitive = "quads", vertices = [
    {{ position = [-1.0, -1.0], texcoord = [0.0, 0.0] }},
    {{ position = [1.0, -1.0], texcoord = [{repeats}, 0.0] }},
    {{ position = [1.0, 1.0], texcoord = [{repeats}, {repeats}] }},
    {{ position = [-1.0, 1.0], texcoord = [0.0, {repeats}] }},
] }}]
"#
    )
}

/// How many times the `filtering` figure enlarges each render.
const ENLARGE: u32 = 3;

fn filtering(renderer: &Renderer) -> Result<TexImage> {
    let filters = [
        FilterChoice::Nearest,
        FilterChoice::Linear,
        FilterChoice::Trilinear,
    ];
    let mut rows = Vec::new();
    for repeats in [0.25, 32.0] {
        let scene = Scene::from_str(
            &filtering_scene(repeats),
            Path::new("<the filtering figure>"),
        )?;
        let mut row = Vec::new();
        for filter in filters {
            let options = RenderOptions {
                textures: TextureOverride {
                    filter: Some(filter),
                    ..TextureOverride::default()
                },
                ..RenderOptions::default()
            };
            row.push(enlarge(
                &image_of(&scene.render(&options, renderer)?)?,
                ENLARGE,
            )?);
        }
        rows.push(side_by_side(&row.iter().collect::<Vec<_>>())?);
    }
    one_above_another(&rows.iter().collect::<Vec<_>>())
}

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

    /// The filtering figure: magnified, NEAREST keeps the checks' hard
    /// edges (two colours) where LINEAR blends them (many); minified,
    /// NEAREST and LINEAR alias (still near-black and near-yellow texels
    /// side by side) where the mipmap averages them to one even colour.
    #[test]
    fn the_filtering_figure_shows_what_each_filter_does() {
        let renderer = Renderer::new(1).unwrap();
        let figure = draw(Figure::Filtering, &renderer).unwrap();
        let side = 80 * ENLARGE;
        assert_eq!(
            (figure.width(), figure.height()),
            (3 * side + 2 * GAP, 2 * side + GAP)
        );
        let panel = |row: u32, col: u32| {
            let (x0, y0) = (col * (side + GAP), row * (side + GAP));
            let mut colours = std::collections::BTreeSet::new();
            let mut spread = 0u8;
            for y in (y0..y0 + side).step_by(ENLARGE as usize) {
                for x in (x0..x0 + side).step_by(ENLARGE as usize) {
                    let t = figure.texels()[(y * figure.width() + x) as usize];
                    colours.insert(t);
                    spread = spread.max(t[1]);
                }
            }
            (colours.len(), spread)
        };
        let (nearest, linear) = (panel(0, 0).0, panel(0, 1).0);
        assert_eq!(
            nearest, 2,
            "magnified NEAREST: the two colours of the checks"
        );
        assert!(linear > 10, "magnified LINEAR blends: {linear} colours");
        // Minified: green (0 in the black checks, 255 in the yellow ones)
        // still reaches both ends without mipmaps, not with them.
        let min_range = |col: u32| {
            let (x0, y0) = (col * (side + GAP), side + GAP);
            let greens: Vec<u8> = (y0..y0 + side)
                .flat_map(|y| (x0..x0 + side).map(move |x| (x, y)))
                .map(|(x, y)| figure.texels()[(y * figure.width() + x) as usize][1])
                .collect();
            (*greens.iter().min().unwrap(), *greens.iter().max().unwrap())
        };
        let (lo, hi) = min_range(0);
        assert!(
            lo < 30 && hi > 225,
            "minified NEAREST aliases: greens {lo}..{hi}"
        );
        let (lo, hi) = min_range(2);
        assert!(
            hi - lo < 40,
            "minified trilinear is even: greens {lo}..{hi}"
        );
    }

    #[test]
    fn the_perspective_figure_is_correct_affine_and_their_difference() {
        let renderer = Renderer::new(1).unwrap();
        let figure = draw(Figure::Perspective, &renderer).unwrap();
        assert_eq!((figure.width(), figure.height()), (3 * 320 + 2 * GAP, 320));
        let scene = Scene::from_str(PERSPECTIVE_SCENE, Path::new("x")).unwrap();
        let correct = scene.render(&RenderOptions::default(), &renderer).unwrap();
        let at = |x: u32, y: u32| figure.texels()[(y * figure.width() + x) as usize];
        // The left panel is the picture, the gaps white.
        for (x, y) in [(0, 0), (160, 200), (319, 319), (100, 250)] {
            assert_eq!(at(x, y), correct.pixel(x, y));
        }
        assert_eq!(at(320 + GAP / 2, 100), [255; 4]);
        // The difference panel: black where they agree (the background,
        // the square's near and far edges), bright where the checks moved.
        let diff = |x: u32, y: u32| at(2 * (320 + GAP) + x, y);
        assert_eq!(diff(5, 5), [0, 0, 0, 255], "the background agrees");
        let moved = (0..320)
            .flat_map(|y| (0..320).map(move |x| (x, y)))
            .filter(|&(x, y)| diff(x, y)[0] > 128)
            .count();
        assert!(moved > 320 * 320 / 50, "only {moved} pixels differ");
    }
}

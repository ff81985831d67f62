//! Figures 20–21: magnification and minification under each filter.

use std::path::Path;

use super::{enlarge, image_of, one_above_another, side_by_side};
use crate::error::Result;
use crate::pipeline::Renderer;
use crate::scene::{FilterChoice, RenderOptions, Scene, TextureOverride};
use crate::texture::TexImage;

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

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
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

#[cfg(test)]
mod tests {
    use super::super::GAP;
    use super::*;

    /// The filtering figure: magnified, NEAREST keeps the checks' hard
    /// edges (two colours) where LINEAR blends them (many); minified,
    /// NEAREST and LINEAR alias (still near-black and near-yellow texels
    /// side by side) where the mipmap averages them to one even colour.
    #[test]
    fn the_filtering_figure_shows_what_each_filter_does() {
        let renderer = Renderer::new(1).unwrap();
        let figure = draw(&renderer).unwrap();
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
}

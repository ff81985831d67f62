//! Figures 4–5: perspective-correct against affine interpolation.

use std::path::Path;

use super::{image_of, side_by_side};
use crate::error::Result;
use crate::pipeline::{FragmentView, Renderer};
use crate::scene::{RenderOptions, Scene};
use crate::texture::TexImage;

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

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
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

#[cfg(test)]
mod tests {
    use super::super::GAP;
    use super::*;

    #[test]
    fn the_perspective_figure_is_correct_affine_and_their_difference() {
        let renderer = Renderer::new(1).unwrap();
        let figure = draw(&renderer).unwrap();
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

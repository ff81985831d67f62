//! Figure 24: the shadow buffer (digest §12). Left, the camera's view of
//! a cube over a floor lit by a point light; right, the light's depth
//! buffer. Two floor points are followed: each one's pseudo-depth D seen
//! from the light, the buffer texel [i][j] it falls in, and the depth
//! d[i][j] stored there; d[i][j] < D puts the point in shadow.

use std::path::Path;

use glam::Vec3;

use super::canvas::{Anchor, Canvas};
use crate::error::Result;
use crate::pipeline::Renderer;
use crate::scene::{RenderOptions, Scene, ShadowProbe};
use crate::texture::TexImage;

/// The scene: `examples/reference/shadow_map.toml`'s light and camera,
/// with a quad for the floor and the cube shape.
pub const SCENE: &str = r#"
[output]
size = [480, 360]
background = [0.1, 0.1, 0.2]

[camera]
perspective = { fovy = 45.0, near = 1.0, far = 30.0 }
look_at = { eye = [0.0, 4.0, 7.0], center = [0.0, 0.5, 0.0] }

[lighting]
ambient = [0.0, 0.0, 0.0]

[[lights]]
type = "point"
position = [3.0, 6.0, 2.0]
ambient = [0.25, 0.25, 0.25]
diffuse = [0.8, 0.8, 0.8]
specular = [0.0, 0.0, 0.0]
shadow = { size = 360, kind = "perspective", fovy = 60.0, near = 2.0, far = 20.0, center = [0.0, 0.0, 0.0], up = [0.0, 1.0, 0.0], bias = [2.0, 2.0] }

[materials.floor]
ambient = [0.8, 0.8, 0.8]
diffuse = [0.8, 0.8, 0.8]

[materials.cube]
ambient = [0.9, 0.4, 0.2]
diffuse = [0.9, 0.4, 0.2]

[[objects]]
name = "floor"
material = "floor"
blocks = [{ primitive = "quads", normal = [0.0, 1.0, 0.0], vertices = [
    { position = [-5.0, 0.0, 5.0] }, { position = [5.0, 0.0, 5.0] },
    { position = [5.0, 0.0, -5.0] }, { position = [-5.0, 0.0, -5.0] },
] }]

[[objects]]
name = "cube"
material = "cube"
transform = [{ translate = [0.0, 1.5, 0.0] }, { rotate = 30.0, axis = [0.0, 1.0, 0.0] }, { scale = 0.5 }]
cube = {}
"#;

/// The points followed: on the floor in the cube's shadow (on the line
/// from the light through the cube's centre), and on the floor in the
/// light.
pub const POINTS: [[f32; 3]; 2] = [[-1.0, 0.0, -2.0 / 3.0], [1.5, 0.0, 1.6]];

/// The points' colours.
const COLORS: [[u8; 3]; 2] = [[255, 60, 60], [60, 220, 90]];

/// Each point's shadow probe, and the light's buffer as a picture.
pub fn probes(renderer: &Renderer) -> Result<(TexImage, Vec<ShadowProbe>)> {
    let scene = Scene::from_str(SCENE, Path::new("<the shadow-buffer figure>"))?;
    let options = RenderOptions::default();
    let mut out = Vec::new();
    let mut picture = None;
    for p in POINTS {
        let (buffer, probe) = scene.shadow_probe(0, Vec3::from_array(p), &options, renderer)?;
        picture = Some(buffer);
        out.push(probe);
    }
    Ok((picture.expect("two points"), out))
}

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
    let scene = Scene::from_str(SCENE, Path::new("<the shadow-buffer figure>"))?;
    let view = scene.render(&RenderOptions::default(), renderer)?;
    let view = TexImage::new(view.width(), view.height(), view.pixels().to_vec())?;
    let (buffer, probes) = probes(renderer)?;

    let (top, gap, text) = (30u32, 20u32, 70u32);
    let (w, h) = (
        view.width() + gap + buffer.width(),
        top + view.height() + text,
    );
    let mut canvas = Canvas::new(w, h, [255; 3]);
    canvas.paste(&view, 0, top);
    let bx = view.width() + gap;
    canvas.paste(&buffer, bx, top);
    let title = |canvas: &mut Canvas, text: &str, x: u32| {
        canvas.label(text, (x as i32, 14), 15.0, [0; 3], Anchor::Centre)
    };
    title(&mut canvas, "the camera's view", view.width() / 2)?;
    title(
        &mut canvas,
        "the light's depth buffer d (near dark, far light)",
        bx + buffer.width() / 2,
    )?;
    for (k, probe) in probes.iter().enumerate() {
        let color = COLORS[k];
        let name = format!("P{}", ["\u{2081}", "\u{2082}"][k]);
        let (x, y) = (probe.pixel.0 as i32, probe.pixel.1 as i32 + top as i32);
        canvas.dot((x, y), 5, color)?;
        canvas.label(&name, (x + 9, y - 10), 16.0, color, Anchor::Left)?;
        // The texel [i][j], boxed (a few texels wide, to be seen).
        let (i, j) = ((bx + probe.texel.0) as i32, (top + probe.texel.1) as i32);
        canvas.frame((i - 4, j - 4), (i + 4, j + 4), color, 2)?;
        canvas.label(
            &format!("[i][j] of {name}"),
            (i + 9, j - 10),
            14.0,
            color,
            Anchor::Left,
        )?;
        let verdict = if probe.in_shadow() {
            format!(
                "{name}: D = {:.4} > d[i][j] = {:.4}: in shadow, lit by ambient light only",
                probe.depth, probe.stored
            )
        } else {
            format!(
                "{name}: D = {:.4} ≤ d[i][j] = {:.4}: nothing nearer the light, lit",
                probe.depth, probe.stored
            )
        };
        let line_y = (top + view.height() + 20 + 26 * k as u32) as i32;
        canvas.dot((14, line_y), 5, color)?;
        canvas.label(&verdict, (26, line_y), 15.0, [0; 3], Anchor::Left)?;
    }
    canvas.into_image()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first point is in the cube's shadow, the second lit; the
    /// buffer texel of the shadowed one holds the cube's nearer depth,
    /// and the camera's picture is darker there (ambient only).
    #[test]
    fn the_shadowed_point_is_behind_the_cube_in_the_buffer() {
        let renderer = Renderer::new(1).unwrap();
        let (buffer, probes) = probes(&renderer).unwrap();
        let (shadowed, lit) = (probes[0], probes[1]);
        assert!(shadowed.in_shadow(), "{shadowed:?}");
        assert!(!lit.in_shadow(), "{lit:?}");
        // The cube is clearly nearer the light than the floor behind it.
        assert!(shadowed.depth - shadowed.stored > 0.01, "{shadowed:?}");
        // On the lit floor, the buffer holds the floor itself: D ≈ d.
        assert!((lit.stored - lit.depth).abs() < 0.01, "{lit:?}");
        // The buffer's picture is darker (nearer) at the cube's texel.
        let grey = |p: &ShadowProbe| buffer.texel(p.texel.1, p.texel.0)[0];
        assert!(grey(&shadowed) < grey(&lit));
        // In the camera's picture, the shadowed point is darker.
        let scene = Scene::from_str(SCENE, Path::new("x")).unwrap();
        let view = scene.render(&RenderOptions::default(), &renderer).unwrap();
        let at = |p: &ShadowProbe| view.pixel(p.pixel.0 as u32, p.pixel.1 as u32)[0];
        assert!(
            at(&shadowed) + 40 < at(&lit),
            "{} vs {}",
            at(&shadowed),
            at(&lit)
        );
    }
}

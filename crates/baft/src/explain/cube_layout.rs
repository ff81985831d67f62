//! Figure 17: the six faces of a cube map unfolded (digest §10). The
//! faces are rendered by baft from the centre of a small scene (as a
//! program makes a cube map: a camera rendering each of six views), and
//! laid out as the lecture reads them: facing −Z and turning
//! counter-clockwise, −Z, −X, +Z, +X; +Y above and −Y below, on the face
//! whose edges they share (+Z, in GL's cube-map convention).
//!
//! The face names are GL's (`TEXTURE_CUBE_MAP_POSITIVE_X` …). Cube-map
//! space is left-handed (GL 1.5 §3.8.6 follows RenderMan): baft's scenes
//! mirror z into it, so the face +Z holds what lies towards the world's
//! −Z (the magenta ball) and −Z what lies towards +Z (the blue one).

use std::path::Path;

use glam::Vec3;

use super::canvas::{Anchor, Canvas};
use crate::error::Result;
use crate::pipeline::Renderer;
use crate::scene::Scene;
use crate::texture::{CubeFace, TexImage};

/// The scene around the camera: a checkered floor below (−Y), and a
/// coloured ball in each of the other five directions of the world, so
/// that each face shows one: red +x, cyan −x, yellow +y, blue +z,
/// magenta −z.
pub const SCENE: &str = r#"
[output]
size = [64, 64]
background = [0.55, 0.7, 0.9]

[lighting]
ambient = [0.4, 0.4, 0.4]

[[lights]]
type = "directional"
direction = [0.3, 1.0, 0.5]
diffuse = [0.7, 0.7, 0.7]

[materials.px]
diffuse = [0.9, 0.15, 0.15]
ambient = [0.9, 0.15, 0.15]

[materials.nx]
diffuse = [0.1, 0.8, 0.8]
ambient = [0.1, 0.8, 0.8]

[materials.py]
diffuse = [0.95, 0.95, 0.2]
ambient = [0.95, 0.95, 0.2]

[materials.pz]
diffuse = [0.2, 0.35, 0.95]
ambient = [0.2, 0.35, 0.95]

[materials.nz]
diffuse = [0.85, 0.2, 0.85]
ambient = [0.85, 0.2, 0.85]

[textures.checks]
procedural = "checkerboard"
min_filter = "linear_mipmap_linear"

[[objects]]
name = "floor"
texture = "checks"
transform = [{ translate = [0.0, -1.5, 0.0] }]
blocks = [{ primitive = "quads", normal = [0.0, 1.0, 0.0], vertices = [
    { texcoord = [0.0, 0.0], position = [-20.0, 0.0, 20.0] },
    { texcoord = [16.0, 0.0], position = [20.0, 0.0, 20.0] },
    { texcoord = [16.0, 16.0], position = [20.0, 0.0, -20.0] },
    { texcoord = [0.0, 16.0], position = [-20.0, 0.0, -20.0] },
] }]

[[objects]]
name = "red ball"
material = "px"
transform = [{ translate = [4.0, 0.0, 0.0] }]
sphere = {}

[[objects]]
name = "cyan ball"
material = "nx"
transform = [{ translate = [-4.0, 0.0, 0.0] }]
sphere = {}

[[objects]]
name = "yellow ball"
material = "py"
transform = [{ translate = [0.0, 4.0, 0.0] }]
sphere = {}

[[objects]]
name = "blue ball"
material = "pz"
transform = [{ translate = [0.0, 0.0, 4.0] }]
sphere = {}

[[objects]]
name = "magenta ball"
material = "nz"
transform = [{ translate = [0.0, 0.0, -4.0] }]
sphere = {}
"#;

/// A face's side, in pixels.
const SIDE: u32 = 160;

/// Where each face goes, (column, row), in [`CubeFace::ALL`] order
/// (+X, −X, +Y, −Y, +Z, −Z).
pub const CELLS: [(u32, u32); 6] = [(3, 1), (1, 1), (2, 0), (2, 2), (2, 1), (0, 1)];

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
    let scene = Scene::from_str(SCENE, Path::new("<the cube-layout figure>"))?;
    let faces = scene.render_cube(Vec3::ZERO, SIDE, (0.1, 50.0), &[], 0.0, renderer)?;
    let border = 1;
    let mut canvas = Canvas::new(4 * SIDE + 2 * border, 3 * SIDE + 2 * border, [255; 3]);
    for ((face, image), (col, row)) in CubeFace::ALL.iter().zip(&faces).zip(CELLS) {
        // A face's image as it is stored: row 0 (t = 0) at the top.
        let (x, y) = (border + col * SIDE, border + row * SIDE);
        canvas.paste(image, x, y);
        let (x, y) = (x as i32, y as i32);
        let side = SIDE as i32;
        canvas.frame((x, y), (x + side - 1, y + side - 1), [30; 3], 1)?;
        let label = face
            .name()
            .replace("pos", "+")
            .replace("neg", "−")
            .to_uppercase();
        canvas.label(
            &label,
            (x + side / 2 + 1, y + 17),
            22.0,
            [0; 3],
            Anchor::Centre,
        )?;
        canvas.label(
            &label,
            (x + side / 2, y + 16),
            22.0,
            [255; 3],
            Anchor::Centre,
        )?;
    }
    canvas.into_image()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each face looks at its ball (the world's z mirrored) and −Y at the
    /// floor; and where two faces meet in the layout, the pixels on the two
    /// sides of the seam show the same place (the faces are laid out as
    /// they fold).
    #[test]
    fn each_face_sees_its_ball_and_neighbours_meet() {
        let renderer = Renderer::new(1).unwrap();
        let scene = Scene::from_str(SCENE, Path::new("x")).unwrap();
        let faces = scene
            .render_cube(Vec3::ZERO, 64, (0.1, 50.0), &[], 0.0, &renderer)
            .unwrap();
        // The balls' colours, in the order of the faces that see them.
        let balls: [[f32; 3]; 5] = [
            [0.9, 0.15, 0.15], // +X: red, at world +x
            [0.1, 0.8, 0.8],   // −X: cyan
            [0.95, 0.95, 0.2], // +Y: yellow
            [0.85, 0.2, 0.85], // +Z: magenta, at world −z
            [0.2, 0.35, 0.95], // −Z: blue, at world +z
        ];
        let hue = |c: [f32; 3]| {
            let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            c.map(|v| v / n)
        };
        let nearest = |c: [u8; 4]| {
            let h = hue([c[0], c[1], c[2]].map(f32::from));
            (0..5)
                .max_by(|&a, &b| {
                    let dot = |k: usize| (0..3).map(|i| h[i] * hue(balls[k])[i]).sum::<f32>();
                    dot(a).total_cmp(&dot(b))
                })
                .unwrap()
        };
        for (k, face) in faces.iter().enumerate() {
            let c = face.texel(32, 32);
            if k == 3 {
                // The floor: the checks' black or yellow, lit.
                assert!(c[2] < 40, "−Y's centre {c:?} is not the floor");
                continue;
            }
            let ball = if k < 3 { k } else { k - 1 };
            assert_eq!(nearest(c), ball, "face {k}'s centre {c:?}");
        }
        // Seams across the middle row: the right column of one face and the
        // left column of the next agree (to filtering and rounding).
        let order = [5usize, 1, 4, 0];
        for pair in order.windows(2) {
            let (a, b) = (&faces[pair[0]], &faces[pair[1]]);
            let mut off = 0;
            for row in 0..64 {
                let (p, q) = (a.texel(row, 63), b.texel(row, 0));
                if (0..3).any(|i| p[i].abs_diff(q[i]) > 40) {
                    off += 1;
                }
            }
            assert!(off <= 4, "faces {pair:?} do not meet: {off} rows differ");
        }
        // +Y's bottom edge meets +Z's top edge, −Y's top meets +Z's bottom.
        let (top, z, bottom) = (&faces[2], &faces[4], &faces[3]);
        let differ = |f: &dyn Fn(u32) -> ([u8; 4], [u8; 4])| {
            (0..64)
                .filter(|&i| {
                    let (p, q) = f(i);
                    (0..3).any(|c| p[c].abs_diff(q[c]) > 40)
                })
                .count()
        };
        assert!(differ(&|i| (top.texel(63, i), z.texel(0, i))) <= 4);
        assert!(differ(&|i| (bottom.texel(0, i), z.texel(63, i))) <= 4);
    }
}

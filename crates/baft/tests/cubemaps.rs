//! Cube maps in baft's right-handed world: each face shows in its direction,
//! un-mirrored; the faces baft renders from a point reproduce what a 90°
//! camera sees there; bad faces are refused.

mod common;

use std::path::Path;

use baft::Renderer;
use baft::scene::{RenderOptions, Scene};

fn write_face(dir: &Path, name: &str, f: impl Fn(u32, u32) -> [u8; 3]) {
    image::RgbImage::from_fn(16, 16, |x, y| image::Rgb(f(x, y)))
        .save(dir.join(format!("{name}.png")))
        .unwrap();
}

const COLOURS: [(&str, [u8; 3]); 6] = [
    ("posx", [255, 0, 0]),
    ("negx", [0, 255, 255]),
    ("posy", [0, 255, 0]),
    ("negy", [255, 0, 255]),
    ("posz", [0, 0, 255]),
    ("negz", [255, 255, 0]),
];

/// A skybox scene looking from the origin along `dir` with `up`.
fn sky(dir: &Path, look: [f64; 3], up: [f64; 3], filter: &str) -> String {
    format!(
        r#"
[output]
size = [32, 32]
[camera]
perspective = {{ fovy = 60.0, near = 0.1, far = 10.0 }}
look_at = {{ eye = [0.0, 0.0, 0.0], center = {look:?}, up = {up:?} }}
[textures.sky]
cube = {{ posx = "posx.png", negx = "negx.png", posy = "posy.png", negy = "negy.png", posz = "posz.png", negz = "negz.png" }}
filter = "{filter}"
[skybox]
texture = "sky"
[[objects]]
blocks = [{{ primitive = "triangles", vertices = [{{ position = [0.0, 0.0, 50.0] }}, {{ position = [0.1, 0.0, 50.0] }}, {{ position = [0.0, 0.1, 50.0] }}] }}]
"#
    )
    .replace("{}", "")
    .replace(&format!("{:?}", dir), "")
}

fn render(dir: &Path, text: &str) -> baft::Target {
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    scene
        .render(&RenderOptions::default(), &Renderer::new(1).unwrap())
        .unwrap()
}

#[test]
fn each_face_shows_in_its_direction_of_a_right_handed_world() {
    let dir = tempfile::tempdir().unwrap();
    for (name, c) in COLOURS {
        write_face(dir.path(), name, |_, _| c);
    }
    // World directions and the face each must show: ±x and ±y as named;
    // the default view direction −z shows posz (left-handed cube space:
    // "looking towards +Z with +Y up, +X is on the right").
    let looks: [([f64; 3], [f64; 3], &str); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], "posx"),
        ([-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], "negx"),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], "posy"),
        ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0], "negy"),
        ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], "posz"),
        ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0], "negz"),
    ];
    for (look, up, face) in looks {
        let t = render(dir.path(), &sky(dir.path(), look, up, "nearest"));
        let expect = COLOURS.iter().find(|(n, _)| *n == face).unwrap().1;
        let p = t.pixel(16, 16);
        assert_eq!(
            [p[0], p[1], p[2]],
            expect,
            "looking along {look:?} shows {face}"
        );
    }
}

#[test]
fn faces_are_not_mirrored() {
    let dir = tempfile::tempdir().unwrap();
    for (name, c) in COLOURS {
        write_face(dir.path(), name, |_, _| c);
    }
    // posz: its left half (as the file is seen) white, right half black, top
    // row grey — looking down −z with +y up and +x to the right must show it
    // as the file is seen.
    write_face(dir.path(), "posz", |x, y| match (x < 8, y < 2) {
        (_, true) => [128, 128, 128],
        (true, false) => [255, 255, 255],
        (false, false) => [0, 0, 0],
    });
    let t = render(
        dir.path(),
        &sky(dir.path(), [0.0, 0.0, -1.0], [0.0, 1.0, 0.0], "nearest"),
    );
    let at = |x, y| {
        let p = t.pixel(x, y);
        [p[0], p[1], p[2]]
    };
    assert_eq!(at(8, 16), [255, 255, 255], "left is the file's left");
    assert_eq!(at(24, 16), [0, 0, 0], "right is the file's right");
    // Looking up a little, the file's top rows (grey) come into view at the
    // top of the picture, not the bottom.
    let t = render(
        dir.path(),
        &sky(dir.path(), [0.0, 0.8, -1.0], [0.0, 1.0, 0.0], "nearest"),
    );
    let p = t.pixel(16, 1);
    assert_eq!([p[0], p[1], p[2]], [0, 255, 0], "far up: posy");
    let grey = (0..32).any(|y| t.pixel(16, y)[0] == 128);
    assert!(
        grey,
        "the file's top rows lie between posz's middle and posy"
    );
}

#[test]
fn rendered_faces_reproduce_the_scene_in_any_direction() {
    let dir = tempfile::tempdir().unwrap();
    // A room of textured, lit objects around the point (0.3, 0.2, -0.1).
    let room = r#"
[output]
size = [96, 96]
background = [0.3, 0.4, 0.5]
[lighting]
ambient = [0.3, 0.3, 0.3]
[[lights]]
type = "directional"
direction = [0.3, 1.0, 0.5]
[textures.checker]
procedural = "checkerboard"
filter = "linear"
[[objects]]
texture = "checker"
texture_env = "modulate"
transform = [{ translate = [0.0, 0.0, 0.0] }, { scale = [4.0, 3.0, 4.0] }]
cube = {}
normals = "flat"
[[objects]]
color = [0.9, 0.2, 0.2]
transform = [{ translate = [1.5, -0.5, -2.0] }, { scale = 0.6 }]
sphere = {}
[[objects]]
color = [0.2, 0.9, 0.3]
transform = [{ translate = [-2.0, 0.5, 1.0] }, { rotate = 30.0, axis = [0.0, 1.0, 0.0] }, { scale = 0.5 }]
cube = {}
"#;
    let path = dir.path().join("room.toml");
    std::fs::write(&path, room).unwrap();
    let scene = Scene::load(&path).unwrap();
    let renderer = Renderer::new(2).unwrap();
    let at = glam::Vec3::new(0.3, 0.2, -0.1);
    let faces = scene
        .render_cube(at, 256, (0.05, 50.0), &[], 0.0, &renderer)
        .unwrap();
    for (face, image) in baft::texture::CubeFace::ALL.iter().zip(&faces) {
        baft::output::save_png_image(image, &dir.path().join(format!("{}.png", face.name())))
            .unwrap();
    }
    for (look, up) in [
        ([1.0, 0.2, -0.3], [0.0, 1.0, 0.0]),
        ([-0.4, -0.6, 0.7], [0.0, 1.0, 0.0]),
        ([0.1, 0.9, 0.2], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, -1.0], [0.3, 1.0, 0.0]),
    ] {
        let eye = [0.3, 0.2, -0.1];
        let center = [eye[0] + look[0], eye[1] + look[1], eye[2] + look[2]];
        let direct = room.replace(
            "[output]",
            &format!(
                "[camera]\nperspective = {{ fovy = 90.0, near = 0.05, far = 50.0 }}\n\
                 look_at = {{ eye = {eye:?}, center = {center:?}, up = {up:?} }}\n[output]"
            ),
        );
        let direct = render(dir.path(), &direct);
        let via_cube = format!(
            r#"
[output]
size = [96, 96]
[camera]
perspective = {{ fovy = 90.0, near = 0.05, far = 50.0 }}
look_at = {{ eye = {eye:?}, center = {center:?}, up = {up:?} }}
[textures.env]
cube = {{ posx = "posx.png", negx = "negx.png", posy = "posy.png", negy = "negy.png", posz = "posz.png", negz = "negz.png" }}
min_filter = "linear_mipmap_linear"
seamless = true
[skybox]
texture = "env"
[[objects]]
blocks = [{{ primitive = "triangles", vertices = [{{ position = [0.0, 0.0, 90.0] }}, {{ position = [0.1, 0.0, 90.0] }}, {{ position = [0.0, 0.1, 90.0] }}] }}]
"#
        );
        let via_cube = render(dir.path(), &via_cube);
        // Resampled through the cube map, edges soften: PSNR ≥ 30 dB still
        // means the same picture, where a mirrored or misoriented face
        // gives below 15 dB.
        let c = common::compare(&direct.to_rgb8(), &via_cube.to_rgb8());
        eprintln!("looking along {look:?}: PSNR {:.1} dB", c.psnr);
        assert!(c.psnr >= 30.0, "looking along {look:?}: {c:?}");
    }
}

/// Reflection texgen per fragment is what per vertex converges to on a fine
/// mesh, and differs from it on a coarse one (where per-vertex vectors are
/// interpolated linearly across large faces).
#[test]
fn per_fragment_reflection_matches_per_vertex_on_fine_meshes_only() {
    let dir = tempfile::tempdir().unwrap();
    for (name, c) in COLOURS {
        write_face(dir.path(), name, |x, y| {
            let v = ((x / 4 + y / 4) % 2) as u8 * 60;
            [
                c[0].saturating_sub(v),
                c[1].saturating_sub(v),
                c[2].saturating_sub(v),
            ]
        });
    }
    let scene = |slices: u32, per_fragment: bool| {
        format!(
            r#"
[output]
size = [96, 96]
[camera]
perspective = {{ fovy = 40.0, near = 0.5, far = 10.0 }}
look_at = {{ eye = [0.0, 0.5, 3.5], center = [0.0, 0.0, 0.0] }}
[textures.env]
cube = {{ posx = "posx.png", negx = "negx.png", posy = "posy.png", negy = "negy.png", posz = "posz.png", negz = "negz.png" }}
filter = "linear"
[[objects]]
lighting = false
texture = "env"
texture_env = "replace"
texgen = {{ mode = "reflection_map", per_fragment = {per_fragment} }}
sphere = {{ slices = {slices}, stacks = {} }}
"#,
            slices / 2
        )
    };
    let psnr = |slices| {
        let a = render(dir.path(), &scene(slices, false));
        let b = render(dir.path(), &scene(slices, true));
        common::compare(&a.to_rgb8(), &b.to_rgb8()).psnr
    };
    let (fine, coarse) = (psnr(192), psnr(8));
    assert!(fine >= 30.0, "fine: {fine}");
    assert!(coarse < fine - 8.0, "coarse {coarse} vs fine {fine}");
}

//! Scene-file semantics: mip levels from files, GL's current-attribute rule
//! in blocks, the automatic aspect ratio, animation rates.

use std::path::Path;

use baft::Renderer;
use baft::scene::{RenderOptions, Scene};

fn render_text(dir: &Path, text: &str, options: RenderOptions) -> baft::Target {
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    scene.render(&options, &Renderer::new(1).unwrap()).unwrap()
}

/// A 64x64 square of the given texture filling an ortho view of `size`².
fn square(size: u32, texture: &str, extra: &str) -> String {
    format!(
        r#"
[output]
size = [{size}, {size}]
[camera]
ortho = {{ left = 0.0, right = 1.0, bottom = 0.0, top = 1.0, near = -1.0, far = 1.0 }}
{texture}
[[objects]]
texture = "t"
texture_env = "replace"
{extra}
[[objects.blocks]]
primitive = "quads"
vertices = [
    {{ texcoord = [0.0, 0.0], position = [0.0, 0.0] }},
    {{ texcoord = [1.0, 0.0], position = [1.0, 0.0] }},
    {{ texcoord = [1.0, 1.0], position = [1.0, 1.0] }},
    {{ texcoord = [0.0, 1.0], position = [0.0, 1.0] }},
]
"#
    )
}

#[test]
fn mip_levels_given_as_files_are_the_ones_sampled() {
    let dir = tempfile::tempdir().unwrap();
    let colours = [[200, 0, 0], [0, 200, 0], [0, 0, 200], [200, 200, 0]];
    for (k, c) in colours.iter().enumerate().skip(1) {
        let side = 8 >> k;
        image::RgbImage::from_pixel(side, side, image::Rgb(*c))
            .save(dir.path().join(format!("level{k}.png")))
            .unwrap();
    }
    image::RgbImage::from_pixel(8, 8, image::Rgb(colours[0]))
        .save(dir.path().join("level0.png"))
        .unwrap();
    let texture = r#"
[textures.t]
file = "level0.png"
mag_filter = "nearest"
min_filter = "nearest_mipmap_nearest"
mipmaps = ["level1.png", "level2.png", "level3.png"]
"#;
    // 8 texels on 8, 4, 2 and 1 pixels: λ = 0, 1, 2, 3 reads levels 0–3.
    for (k, size) in [8, 4, 2, 1].into_iter().enumerate() {
        let t = render_text(
            dir.path(),
            &square(size, texture, ""),
            RenderOptions::default(),
        );
        let p = t.pixel(0, 0);
        assert_eq!(
            [p[0], p[1], p[2]],
            colours[k],
            "{size} pixels read level {k}"
        );
    }
    // A level of the wrong size is refused with its key.
    image::RgbImage::from_pixel(3, 3, image::Rgb([0, 0, 0]))
        .save(dir.path().join("level2.png"))
        .unwrap();
    std::fs::write(dir.path().join("scene.toml"), square(8, texture, "")).unwrap();
    let err = Scene::load(&dir.path().join("scene.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("textures.t.mipmaps") && err.contains("must be 2x2"),
        "{err}"
    );
}

#[test]
fn blocks_keep_the_current_texture_coordinate_as_gl_does() {
    let dir = tempfile::tempdir().unwrap();
    // Only the first vertex gives a texcoord; the others inherit it, so the
    // whole quad reads one texel (GL's current-attribute rule).
    let text = square(
        16,
        "[textures.t]\nprocedural = \"checkerboard\"\nfilter = \"nearest\"\n",
        "",
    )
    .replace("{ texcoord = [1.0, 0.0], ", "{ ")
    .replace("{ texcoord = [1.0, 1.0], ", "{ ")
    .replace("{ texcoord = [0.0, 1.0], ", "{ ");
    let t = render_text(dir.path(), &text, RenderOptions::default());
    assert!(
        t.pixels().iter().all(|p| *p == [0, 0, 0, 255]),
        "all texel (0, 0): black"
    );
}

#[test]
fn the_aspect_ratio_follows_the_output_size() {
    let dir = tempfile::tempdir().unwrap();
    let text = r#"
[output]
size = [64, 64]
[camera]
perspective = { fovy = 90.0, near = 1.0, far = 10.0 }
[[objects]]
color = [1.0, 1.0, 1.0]
transform = [{ translate = [0.0, 0.0, -2.0] }]
cube = { half = 1.0 }
"#;
    // The cube's front face (z = 1, moved to z = −1) spans ±1 at distance 1
    // from the eye: at fovy 90 it is exactly as tall as the image, and with
    // the aspect taken from a 128x64 output it stays square, 64 pixels wide.
    let wide = render_text(
        dir.path(),
        text,
        RenderOptions {
            size: Some((128, 64)),
            frame: 0.0,
            ..RenderOptions::default()
        },
    );
    let lit: usize = (0..128).filter(|&x| wide.pixel(x, 32)[0] == 255).count();
    assert!(
        (62..=66).contains(&lit),
        "{lit} pixels wide, as tall as the image"
    );
}

#[test]
fn rates_advance_per_frame() {
    let dir = tempfile::tempdir().unwrap();
    let text = |speed: &str, angle: f64| {
        format!(
            r#"
[output]
size = [48, 48]
[camera]
perspective = {{ fovy = 60.0, near = 1.0, far = 10.0 }}
[[objects]]
transform = [{{ translate = [0.0, 0.0, -4.0] }}, {{ rotate = {angle}, axis = [0.0, 1.0, 0.0] {speed} }}]
texture = "t"
texture_env = "decal"
cube = {{}}
[textures.t]
procedural = "checkerboard"
filter = "nearest"
"#
        )
    };
    let animated = render_text(
        dir.path(),
        &text(", speed = 2.5", 10.0),
        RenderOptions {
            size: None,
            frame: 8.0,
            ..RenderOptions::default()
        },
    );
    let posed = render_text(dir.path(), &text("", 30.0), RenderOptions::default());
    assert!(animated == posed, "10° + 8 frames × 2.5° = 30°");
}

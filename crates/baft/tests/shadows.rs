//! Shadow buffers: no self-shadowing speckle (acne) on a plane nothing
//! occludes, even under a grazing light; a small occluder just above the
//! plane still casts its shadow, detached by no more than a texel (no
//! peter-panning); bad shadow setups are refused.

mod common;

use baft::Renderer;
use baft::scene::RenderOptions;
use common::{load_err, load_text};

fn render(text: &str) -> baft::Target {
    load_text(text)
        .render(&RenderOptions::default(), &Renderer::new(2).unwrap())
        .unwrap()
}

/// A lit floor of `half` under a light `elevation` degrees above the
/// horizon, seen from above; `shadow` is the light's shadow key (or none).
fn floor(elevation: f64, shadow: &str, extra: &str) -> String {
    let (s, c) = elevation.to_radians().sin_cos();
    format!(
        r#"
[output]
size = [128, 128]
[camera]
ortho = {{ left = -4.0, right = 4.0, bottom = -4.0, top = 4.0, near = 0.1, far = 20.0 }}
look_at = {{ eye = [0.0, 10.0, 0.0], center = [0.0, 0.0, 0.0], up = [0.0, 0.0, -1.0] }}
[lighting]
ambient = [0.0, 0.0, 0.0]
[[lights]]
type = "directional"
direction = [{c}, {s}, 0.3]
ambient = [0.1, 0.1, 0.1]
diffuse = [0.9, 0.9, 0.9]
specular = [0.0, 0.0, 0.0]
{shadow}
[materials.white]
ambient = [1.0, 1.0, 1.0]
diffuse = [1.0, 1.0, 1.0]
[[objects]]
name = "floor"
material = "white"
[[objects.blocks]]
primitive = "quads"
normal = [0.0, 1.0, 0.0]
vertices = [
    {{ position = [-4.0, 0.0, 4.0] }}, {{ position = [4.0, 0.0, 4.0] }},
    {{ position = [4.0, 0.0, -4.0] }}, {{ position = [-4.0, 0.0, -4.0] }},
]
{extra}
"#
    )
}

#[test]
fn a_plane_nothing_occludes_has_no_acne_even_under_a_grazing_light() {
    for elevation in [60.0, 20.0, 6.0] {
        let lit = render(&floor(elevation, "", ""));
        let shadowed = render(&floor(elevation, "shadow = { size = 256 }", ""));
        // With nothing in the way, the shadow pass adds back all the light:
        // the images agree up to the rounding of two passes instead of one.
        let dark = lit
            .pixels()
            .iter()
            .zip(shadowed.pixels())
            .filter(|(a, b)| a[0].abs_diff(b[0]) > 2)
            .count();
        assert_eq!(dark, 0, "{dark} shadowed pixels at {elevation}° elevation");
    }
    // Without bias the same plane is speckled: the test can fail.
    let lit = render(&floor(20.0, "", ""));
    let acne = render(&floor(
        20.0,
        "shadow = { size = 256, bias = [0.0, 0.0] }",
        "",
    ));
    let dark = lit
        .pixels()
        .iter()
        .zip(acne.pixels())
        .filter(|(a, b)| a[0].abs_diff(b[0]) > 2)
        .count();
    assert!(dark > 100, "acne without bias: {dark} pixels");
}

#[test]
fn a_small_occluder_just_above_the_plane_casts_its_shadow() {
    // A 2x2 plate, 0.02 thick, its underside 0.1 above the floor; the light
    // 30° above the horizon from +x. Seen from straight above the plate
    // hides its own footprint, and its shadow shows as a strip from x = −1
    // to x = −1 − (0.1 + 0.02)·cot 30° ≈ −1.21 (the underside's edge alone
    // reaches −1 − 0.1·cot 30° ≈ −1.17).
    let plate = r#"
[[objects]]
name = "plate"
material = "white"
receive_shadows = false
transform = [{ translate = [0.0, 0.11, 0.0] }, { scale = [1.0, 0.01, 1.0] }]
cube = {}
"#;
    let text = floor(30.0, "shadow = { size = 1024 }", plate)
        .replace("0.3]", "0.0]")
        .replace("size = [128, 128]", "size = [256, 256]");
    let t = render(&text);
    let cot = 1.0 / 30f64.to_radians().tan();
    let (near_edge, far_edge) = (-1.0 - 0.1 * cot, -1.0 - 0.12 * cot);
    // A texel of the buffer (its box spans the scene's bounding sphere, 8√2
    // wide, over 1024 texels) stretched along x by the grazing light, and a
    // pixel of the picture (8 / 256).
    let texel = 8.0 * 2f64.sqrt() / 1024.0 / 30f64.to_radians().sin();
    let pixel = 8.0 / 256.0;
    // Lit: 0.1 ambient + 0.9·sin 30° diffuse ≈ 140; shadowed: 0.1 ≈ 26.
    let row = 128; // z ≈ 0
    let world = |px: u32| -4.0 + 8.0 * (px as f64 + 0.5) / 256.0;
    let (mut dark, mut lit) = (0, 0);
    for x in 0..256 {
        let wx = world(x);
        let p = t.pixel(x, row)[0];
        if wx > near_edge + texel + pixel && wx < -1.0 - pixel {
            assert!(p < 60, "x = {wx:.3} lies in the plate's shadow: {p}");
            dark += 1;
        }
        if wx < far_edge - texel - pixel && wx > -3.9 {
            assert!(p > 120, "x = {wx:.3} lies beyond the shadow: {p}");
            lit += 1;
        }
    }
    assert!(
        dark >= 3 && lit > 50,
        "{dark} shadowed, {lit} lit pixels checked"
    );
}

#[test]
fn bad_shadow_setups_are_refused() {
    let base = floor(30.0, "", "");
    let planar = |light: &str| {
        base.replace("type = \"directional\"", light)
            + "\n[[objects]]\nname = \"box\"\ncube = {}\n\n[[planar_shadows]]\nlight = 0\nreceiver = \"floor\"\nplane = { point = [0.0, 0.0, 0.0], normal = [0.0, 1.0, 0.0] }\n"
    };
    // A point light in the plane itself.
    let msg = load_err(
        &planar("type = \"point\"\nposition = [1.0, 0.0, 2.0]").replace(
            &format!(
                "direction = [{}, {}, 0.3]\n",
                30f64.to_radians().cos(),
                30f64.to_radians().sin()
            ),
            "",
        ),
    );
    assert!(
        msg.contains("planar_shadows[0].plane") && msg.contains("lies in the shadow plane"),
        "{msg}"
    );
    // A directional light parallel to the plane: its shadow never meets it.
    let msg = load_err(&planar("type = \"directional\"").replace(
        &format!(
            "direction = [{}, {}, 0.3]",
            30f64.to_radians().cos(),
            30f64.to_radians().sin()
        ),
        "direction = [1.0, 0.0, 0.0]",
    ));
    assert!(msg.contains("parallel"), "{msg}");
    // A zero-size buffer.
    let msg = load_err(&floor(30.0, "shadow = { size = 0 }", ""));
    assert!(msg.contains("lights[0].shadow.size"), "{msg}");
}

/// A point light that must see all around keeps six buffers (a cube): an
/// occluder on each side of it shadows the walls behind it, and the walls
/// elsewhere stay lit.
#[test]
fn a_point_light_casts_shadows_all_around() {
    let text = r#"
[output]
size = [192, 192]
[camera]
perspective = { fovy = 100.0, near = 0.05, far = 20.0 }
look_at = { eye = EYE, center = DIR, up = UP }
[lighting]
ambient = [0.0, 0.0, 0.0]
[[lights]]
type = "point"
position = [0.0, 0.0, 0.0]
ambient = [0.1, 0.1, 0.1]
diffuse = [0.9, 0.9, 0.9]
specular = [0.0, 0.0, 0.0]
shadow = { size = 256 }
[materials.white]
ambient = [1.0, 1.0, 1.0]
diffuse = [1.0, 1.0, 1.0]
[[objects]]
name = "room"
material = "white"
cast_shadows = false
transform = [{ scale = 4.0 }]
cube = {}
[[objects]]
name = "blocker +x"
material = "white"
receive_shadows = false
transform = [{ translate = [1.5, 0.0, 0.0] }, { scale = 0.3 }]
cube = {}
[[objects]]
name = "blocker -z"
material = "white"
receive_shadows = false
transform = [{ translate = [0.0, 0.0, -1.5] }, { scale = 0.3 }]
cube = {}
"#;
    // The room's faces point outwards: seen from inside they are back faces,
    // which two-sided lighting lights with the normal turned inwards.
    let text = text.replace("[lighting]\n", "[lighting]\ntwo_side = true\n");
    // The camera stands 2 behind the light, looking through it at a wall 4
    // beyond: a blocker ±0.3 wide at 1.5 from the light hides ±0.51 of the
    // wall from the camera, but shadows ±0.8 of it — a ring of shadow
    // around the blocker's image, 6.8 to 10.7 pixels from the centre.
    let look = |eye: &str, dir: &str, up: &str| {
        let t = render(
            &text
                .replace("EYE", eye)
                .replace("DIR", dir)
                .replace("UP", up),
        );
        (t.pixel(96 + 9, 96)[0], t.pixel(96, 30)[0])
    };
    for (eye, dir) in [
        ("[-2.0, 0.0, 0.0]", "[4.0, 0.0, 0.0]"),
        ("[0.0, 0.0, 2.0]", "[0.0, 0.0, -4.0]"),
    ] {
        let (ring, far) = look(eye, dir, "[0.0, 1.0, 0.0]");
        assert!(
            ring < 60,
            "looking at {dir}: the wall in the blocker's shadow: {ring}"
        );
        assert!(
            far > 100,
            "looking at {dir}: the wall far from it is lit: {far}"
        );
    }
    // Where no blocker stands (down, through the light): lit.
    let (ring, _) = look("[0.0, 2.0, 0.0]", "[0.0, -4.0, 0.0]", "[0.0, 0.0, 1.0]");
    assert!(ring > 100, "{ring}");
}

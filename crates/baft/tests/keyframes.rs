//! Keyframed transforms in scene files: a keyed object, camera or light at
//! frame f draws exactly what the same scene posed by hand at the
//! interpolated value draws (shadows included); bad keys are refused with
//! their line and key.

mod common;

use baft::Renderer;
use baft::scene::RenderOptions;
use common::{load_err, load_text as load};

fn render(text: &str, frame: f64) -> baft::Target {
    let options = RenderOptions {
        frame,
        ..RenderOptions::default()
    };
    load(text)
        .render(&options, &Renderer::new(2).unwrap())
        .unwrap()
}

/// A lit, textured cube over a floor; `camera`, `light` and `cube` are the
/// look_at table, the light's position/transform lines and the cube's
/// transform; `extra` is appended.
fn scene(camera: &str, light: &str, cube: &str, extra: &str) -> String {
    format!(
        r#"
[output]
size = [96, 72]
[camera]
perspective = {{ fovy = 50.0, near = 1.0, far = 30.0 }}
look_at = {camera}
[lighting]
ambient = [0.1, 0.1, 0.1]
[[lights]]
type = "point"
{light}
ambient = [0.2, 0.2, 0.2]
[materials.white]
ambient = [1.0, 1.0, 1.0]
diffuse = [1.0, 1.0, 1.0]
[textures.t]
procedural = "checkerboard"
filter = "nearest"
[[objects]]
name = "floor"
material = "white"
[[objects.blocks]]
primitive = "quads"
normal = [0.0, 1.0, 0.0]
vertices = [
    {{ position = [-5.0, 0.0, 5.0] }}, {{ position = [5.0, 0.0, 5.0] }},
    {{ position = [5.0, 0.0, -5.0] }}, {{ position = [-5.0, 0.0, -5.0] }},
]
[[objects]]
name = "cube"
material = "white"
texture = "t"
texture_env = "modulate"
transform = {cube}
cube = {{}}
{extra}
"#
    )
}

const CAMERA: &str = "{ eye = [0.0, 5.0, 8.0], center = [0.0, 0.5, 0.0] }";
const LIGHT: &str = "position = [1.0, 5.0, 2.0]";
const CUBE: &str = "[{ translate = [0.0, 1.2, 0.0] }]";
const PLANAR: &str = r#"
[[planar_shadows]]
light = 0
receiver = "floor"
casters = ["cube"]
plane = { point = [0.0, 0.0, 0.0], normal = [0.0, 1.0, 0.0] }
"#;

#[test]
fn a_keyed_object_is_posed_at_the_interpolated_value() {
    // Frame 4 of 10: linear translation 40% of the way, smooth rotation at
    // smoothstep(0.4) of 90° (the keys' ends are at rest).
    let keyed = scene(
        CAMERA,
        LIGHT,
        "[{ translate_keys = [[0, -2.0, 1.2, 0.0], [10, 3.0, 1.2, 0.0]] }, \
         { rotate_keys = [[0, 0.0], [10, 90.0]], axis = [0.0, 1.0, 0.0], interpolation = \"smooth\" }]",
        "",
    );
    let s: f64 = 0.4;
    let (s2, s3) = (s * s, s * s * s);
    let degrees = 90.0 * (3.0 * s2 - 2.0 * s3);
    let x = -2.0 + 5.0 * s;
    let posed = scene(
        CAMERA,
        LIGHT,
        &format!(
            "[{{ translate = [{x:?}, 1.2, 0.0] }}, {{ rotate = {degrees:?}, axis = [0.0, 1.0, 0.0] }}]"
        ),
        "",
    );
    assert!(render(&keyed, 4.0) == render(&posed, 0.0));
    assert!(
        render(&keyed, 4.0) != render(&keyed, 0.0),
        "the keys move it"
    );
}

#[test]
fn a_cycling_rotation_spins_on_past_its_last_key() {
    let keyed = scene(
        CAMERA,
        LIGHT,
        "[{ translate = [0.0, 1.2, 0.0] }, \
         { rotate_keys = [[0, 0.0], [20, 360.0]], axis = [0.3, 1.0, 0.2], cycle = true }]",
        "",
    );
    let posed = scene(
        CAMERA,
        LIGHT,
        "[{ translate = [0.0, 1.2, 0.0] }, { rotate = 540.0, axis = [0.3, 1.0, 0.2] }]",
        "",
    );
    assert!(
        render(&keyed, 30.0) == render(&posed, 0.0),
        "frame 30 is 1.5 laps"
    );
}

#[test]
fn a_keyed_camera_looks_from_the_interpolated_eye() {
    let keyed = scene(
        "{ eye_keys = [[0, 0.0, 5.0, 8.0], [10, 4.0, 5.0, 8.0]], center = [0.0, 0.5, 0.0] }",
        LIGHT,
        CUBE,
        "",
    );
    let posed = scene(
        "{ eye = [2.0, 5.0, 8.0], center = [0.0, 0.5, 0.0] }",
        LIGHT,
        CUBE,
        "",
    );
    assert!(render(&keyed, 5.0) == render(&posed, 0.0));
    assert!(render(&keyed, 5.0) != render(&keyed, 0.0));
}

#[test]
fn a_moving_light_moves_its_projected_shadow() {
    let keyed = scene(
        CAMERA,
        "position = [0.0, 5.0, 0.0]\ntransform = [{ translate_keys = [[0, 0.0, 0.0, 0.0], [10, 2.0, 0.0, 4.0]] }]",
        CUBE,
        PLANAR,
    );
    let posed = scene(CAMERA, "position = [1.0, 5.0, 2.0]", CUBE, PLANAR);
    assert!(render(&keyed, 5.0) == render(&posed, 0.0));
    assert!(render(&keyed, 5.0) != render(&keyed, 0.0));
}

#[test]
fn a_moving_light_moves_its_shadow_buffer() {
    let keyed = scene(
        CAMERA,
        "position = [0.0, 5.0, 0.0]\nshadow = true\n\
         transform = [{ translate_keys = [[0, 0.0, 0.0, 0.0], [10, 2.0, 0.0, 4.0]] }]",
        CUBE,
        "",
    );
    let posed = scene(
        CAMERA,
        "position = [1.0, 5.0, 2.0]\nshadow = true",
        CUBE,
        "",
    );
    assert!(render(&keyed, 5.0) == render(&posed, 0.0));
    assert!(render(&keyed, 5.0) != render(&keyed, 0.0));
}

#[test]
fn a_light_transform_turns_a_spot_lights_direction() {
    let scene = load(
        &scene(
            CAMERA,
            "position = [0.0, 4.0, 0.0]\nspot_direction = [0.0, -1.0, 0.0]\n\
         transform = [{ rotate = 0.0, axis = [0.0, 0.0, 1.0], speed = 3.0 }]",
            CUBE,
            "",
        )
        .replace("type = \"point\"", "type = \"spot\""),
    );
    let light = scene.lights[0].at(10.0).unwrap();
    // 30° about z: the position swings towards −x, the beam with it.
    let (s, c) = 30f32.to_radians().sin_cos();
    let want_p = [-4.0 * s, 4.0 * c, 0.0, 1.0];
    let want_d = [s, -c, 0.0];
    for (got, want) in light.position.to_array().iter().zip(want_p) {
        assert!((got - want).abs() < 1e-5, "{:?}", light.position);
    }
    for (got, want) in light.spot_direction.to_array().iter().zip(want_d) {
        assert!((got - want).abs() < 1e-5, "{:?}", light.spot_direction);
    }
}

#[test]
fn bad_keys_are_refused_with_their_line_and_key() {
    let cube = |t: &str| scene(CAMERA, LIGHT, t, "");
    let cases = [
        (
            cube("[{ translate_keys = [[0, 1.0, 2.0]] }]"),
            "objects[1].transform[0].translate_keys[0]",
            "[frame, x, y, z], not 3 numbers",
        ),
        (
            cube("[{ rotate_keys = [[0, 0.0], [0, 10.0]], axis = [0.0, 1.0, 0.0] }]"),
            "objects[1].transform[0].rotate_keys",
            "must increase",
        ),
        (
            cube("[{ rotate_keys = [[0, 0.0]] }]"),
            "objects[1].transform[0].rotate_keys",
            "needs an `axis",
        ),
        (
            cube("[{ scale_keys = [[0, 1.0], [4, 2.0]], interpolation = \"cubic\" }]"),
            "objects[1].transform[0].interpolation",
            "expected linear or smooth",
        ),
        (
            cube("[{ translate = [0.0, 0.0, 0.0], cycle = true }]"),
            "objects[1].transform[0].cycle",
            "does not apply here",
        ),
        (
            cube("[{ scale_keys = [[0, 1.0]], cycle = true }]"),
            "objects[1].transform[0].scale_keys",
            "at least two keys",
        ),
        (
            cube("[{ translate_keys = [] }]"),
            "objects[1].transform[0].translate_keys",
            "at least one key",
        ),
        (
            scene(
                "{ eye = [0.0, 5.0, 8.0], eye_keys = [[0, 1.0, 1.0, 1.0]], center = [0.0, 0.0, 0.0] }",
                LIGHT,
                CUBE,
                "",
            ),
            "camera.look_at.eye_keys",
            "not both",
        ),
        (
            scene(
                "{ eye_keys = [[0, 0.0, 5.0, 8.0], [5, 0.0, 0.5, 0.0]], center = [0.0, 0.5, 0.0] }",
                LIGHT,
                CUBE,
                "",
            ),
            "camera.look_at",
            "",
        ),
        (
            scene(
                CAMERA,
                "position = [0.0, 5.0, 0.0]\ntransform = [{ translate_keys = [[0, 1e39, 0.0, 0.0]] }]",
                CUBE,
                "",
            ),
            "lights[0].transform[0].translate_keys[0][1]",
            "too large",
        ),
    ];
    for (text, key, words) in cases {
        let msg = load_err(&text);
        assert!(msg.contains(key) && msg.contains(words), "{key}: {msg}");
        assert!(
            msg.contains("scene.toml, line "),
            "names the file and line: {msg}"
        );
    }
}

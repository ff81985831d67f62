//! The reference programs ported to baft's GL front end (examples/gl/):
//! each one's picture against the independent OpenGL's, to the tolerance
//! of the scene files (PSNR ≥ 35 dB, ≤ 1% of pixels off by more than 8).

// Each port is a program of its own with its own `mod common;` (as each C
// program includes common.h), so the harness is compiled once per port here.
#![allow(clippy::duplicate_mod)]

#[path = "../../baft/tests/common/mod.rs"]
mod common;

#[path = "../../../examples/gl/quad_fakesphere.rs"]
#[allow(dead_code)]
mod quad_fakesphere;

#[path = "../../../examples/gl/floor.rs"]
#[allow(dead_code)]
mod floor;

#[path = "../../../examples/gl/cube.rs"]
#[allow(dead_code)]
mod cube;

#[path = "../../../examples/gl/wrap_modes.rs"]
#[allow(dead_code)]
mod wrap_modes;

#[path = "../../../examples/gl/cylinder_wrap.rs"]
#[allow(dead_code)]
mod cylinder_wrap;

#[path = "../../../examples/gl/sphere_modulate.rs"]
#[allow(dead_code)]
mod sphere_modulate;

#[path = "../../../examples/gl/spheremap_env.rs"]
#[allow(dead_code)]
mod spheremap_env;

#[path = "../../../examples/gl/cubemap_reflect.rs"]
#[allow(dead_code)]
mod cubemap_reflect;

#[path = "../../../examples/gl/shadow_planar.rs"]
#[allow(dead_code)]
mod shadow_planar;

#[path = "../../../examples/gl/textbook_cube.rs"]
#[allow(dead_code)]
mod textbook_cube;

#[path = "../../../examples/gl/shadow_map.rs"]
#[allow(dead_code)]
mod shadow_map;

use baft::gl::Context;

fn matches(name: &str, gl: &mut Context) {
    let reference = common::repo().join(format!("tests/reference/llvmpipe/{name}.png"));
    common::assert_matches(
        &format!("gl-{name}"),
        &reference,
        gl.framebuffer(),
        35.0,
        1.0,
    );
    assert_eq!(gl.get_error(), baft::gl::NO_ERROR);
}

#[test]
fn quad_fakesphere_matches_the_reference() {
    matches("quad_fakesphere", &mut quad_fakesphere::draw());
}

#[test]
fn the_floors_match_the_references() {
    for (scene, mode, texture) in [
        ("floor_nearest", "nearest", "checker"),
        ("floor_linear", "linear", "checker"),
        ("floor_mipmap", "mipmap", "checker"),
        ("floor_mandrill_mipmap", "mipmap", "mandrill"),
    ] {
        matches(scene, &mut floor::draw(mode, texture));
    }
}

#[test]
fn the_textbook_cube_matches_the_reference() {
    // cube_t0: the reference's angles (SCENES.md), xAngle 30°, yAngle −30°.
    matches("cube_t0", &mut cube::draw(30.0, -30.0));
}

#[test]
fn wrap_modes_match_the_reference() {
    matches("wrap_modes", &mut wrap_modes::draw());
}

#[test]
fn the_wrapped_cylinder_matches_the_reference() {
    matches("cylinder_wrap", &mut cylinder_wrap::draw());
}

#[test]
fn the_lit_earth_matches_the_reference() {
    matches("sphere_modulate", &mut sphere_modulate::draw());
}

#[test]
fn the_sphere_map_matches_the_reference() {
    matches("spheremap_env", &mut spheremap_env::draw());
}

#[test]
fn the_mirror_sphere_matches_the_reference() {
    matches("cubemap_reflect", &mut cubemap_reflect::draw(false, "cube"));
}

#[test]
fn the_planar_shadow_matches_the_reference() {
    matches("shadow_planar", &mut shadow_planar::draw());
}

/// The lecture's program, run headless by the GLUT-style loop, shows the
/// frames `examples/textbook-cube.toml` renders: the same GL calls, the
/// same pipeline.
#[test]
fn the_lecture_program_shows_the_scene_files_frames() {
    let scene =
        baft::scene::Scene::load(&common::repo().join("examples/textbook-cube.toml")).unwrap();
    let renderer = baft::Renderer::new(2).unwrap();
    let mut glut = textbook_cube::program(2);
    let mut compared = 0;
    glut.main_loop_headless(40, |k, frame| {
        if k % 13 == 0 {
            let options = baft::scene::RenderOptions {
                frame: k as f64,
                ..Default::default()
            };
            let expected = scene.render(&options, &renderer).unwrap();
            // Bit for bit: the angles are whole degrees, exact in both.
            assert!(expected.pixels() == frame.pixels(), "frame {k} differs");
            compared += 1;
        }
        Ok(())
    })
    .unwrap();
    assert_eq!(compared, 4);
}

#[test]
fn the_shadow_buffer_matches_the_reference() {
    matches("shadow_map", &mut shadow_map::draw());
}

/// The example program built beside this test (cargo builds the examples
/// for `cargo test`): target/PROFILE/examples/NAME.
fn example(name: &str) -> std::path::PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile = exe.parent().unwrap().parent().unwrap();
    profile.join("examples").join(name)
}

/// The lecture's program in a window (GLUT's loop on winit): with a
/// display (CI runs under Xvfb) it shows frames and, closing after five,
/// saves the last one shown, which is the fifth frame of the headless run;
/// without one it says so in one sentence.
#[test]
fn the_lecture_program_runs_in_a_window_and_headless_alike() {
    let dir = tempfile::tempdir().unwrap();
    let last = dir.path().join("last.png");
    let run = std::process::Command::new(example("textbook_cube"))
        .args(["--window", "--frames", "5", "-o", last.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    if std::env::var_os("DISPLAY").is_none() {
        assert!(!run.status.success());
        assert!(stderr.contains("cannot open a window"), "{stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
        eprintln!("no DISPLAY: the window was not opened (run under xvfb-run to open it)");
        return;
    }
    assert!(run.status.success(), "{stderr}");
    let (w, h, shown) = common::read_png(&last);
    assert_eq!((w, h), (640, 480));
    let mut glut = textbook_cube::program(2);
    let mut fifth = None;
    glut.main_loop_headless(5, |k, frame| {
        if k == 4 {
            fifth = Some(frame.to_rgb8());
        }
        Ok(())
    })
    .unwrap();
    assert!(
        fifth.unwrap() == shown,
        "the window's fifth frame is not the headless one"
    );
}

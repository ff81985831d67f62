//! The reference scenes of `tests/reference/llvmpipe` (rendered by Mesa's
//! llvmpipe from the scenes in its SCENES.md), each re-described as a scene
//! file in `examples/reference/`, must match: PSNR ≥ 35 dB and at most 1%
//! of pixels with a channel off by more than 8/255.

mod common;

use common::{OFF_MAX, PSNR_MIN, assert_matches, render, repo};

fn reference(scene: &str) {
    let target = render(&format!("examples/reference/{scene}.toml"), 2);
    let png = repo().join(format!("tests/reference/llvmpipe/{scene}.png"));
    assert_matches(scene, &png, &target, PSNR_MIN, OFF_MAX);
}

#[test]
fn quad_fakesphere() {
    reference("quad_fakesphere");
}

#[test]
fn cube_t0() {
    reference("cube_t0");
}

#[test]
fn floor_nearest() {
    reference("floor_nearest");
}

#[test]
fn floor_linear() {
    reference("floor_linear");
}

#[test]
fn floor_mipmap() {
    reference("floor_mipmap");
}

#[test]
fn floor_mandrill_mipmap() {
    reference("floor_mandrill_mipmap");
}

#[test]
fn sphere_modulate() {
    reference("sphere_modulate");
}

#[test]
fn cylinder_wrap() {
    reference("cylinder_wrap");
}

#[test]
fn spheremap_env() {
    reference("spheremap_env");
}

#[test]
fn cubemap_reflect() {
    reference("cubemap_reflect");
}

#[test]
fn shadow_planar() {
    reference("shadow_planar");
}

#[test]
fn shadow_map() {
    reference("shadow_map");
}

/// Exact by design (SCENES.md): every pixel centre lands on a level-3
/// texel centre, so the image must be identical, not merely close.
#[test]
fn wrap_modes_exactly() {
    let target = render("examples/reference/wrap_modes.toml", 2);
    let (_, _, expected) =
        common::read_png(&repo().join("tests/reference/llvmpipe/wrap_modes.png"));
    let c = common::compare(&expected, &target.to_rgb8());
    assert_eq!(c.max_difference, 0, "{c:?}");
}

#[test]
fn the_image_does_not_depend_on_the_number_of_threads() {
    for scene in ["cube_t0", "floor_mandrill_mipmap"] {
        let path = format!("examples/reference/{scene}.toml");
        let one = render(&path, 1);
        for threads in [2, 3, 8] {
            assert!(
                one == render(&path, threads),
                "{scene} differs with {threads} threads"
            );
        }
    }
}

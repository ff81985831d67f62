//! The reference programs ported to baft's GL front end (examples/gl/):
//! each one's picture against the independent OpenGL's, to the tolerance
//! of the scene files (PSNR ≥ 35 dB, ≤ 1% of pixels off by more than 8).

// Each port is a program of its own with its own `mod common;` (as each C
// program includes common.h), so the harness is compiled once per port here.
#![allow(clippy::duplicate_mod)]

mod common;

#[path = "../../../examples/gl/quad_fakesphere.rs"]
#[allow(dead_code)]
mod quad_fakesphere;

#[path = "../../../examples/gl/floor.rs"]
#[allow(dead_code)]
mod floor;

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

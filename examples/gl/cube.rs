//! Scenes cube_t0 / cube_t30: the textbook rotating textured cube (Hill
//! ch. 8), ported line for line from `../shared/reference/gl/cube.c`.
//!
//!     cargo run --release -p baft-cli --example cube -- -o cube.png 20 -30

// The C's index loops are kept as they are, so the port reads line for line.
#![allow(clippy::needless_range_loop)]

mod common;

use baft::gl::{self, Context};
use common::*;

const T_CHECKER: usize = 0;
const T_MANDRILL: usize = 1;
const T_FAKESPHERE: usize = 2;
const T_EARTH: usize = 3;
const NT: usize = 4;

/// One face: `glBindTexture`, then a quad of (s, t, x, y, z) corners.
fn face(gl: &mut Context, tex: u32, corners: [[f32; 5]; 4]) {
    gl.bind_texture(gl::TEXTURE_2D, tex);
    gl.begin(gl::QUADS);
    for [s, t, x, y, z] in corners {
        gl.tex_coord2f(s, t);
        gl.vertex3f(x, y, z);
    }
    gl.end();
}

pub fn draw(x_angle: f64, y_angle: f64) -> Context {
    let mut gl = ref_init(640, 480);

    let mut img = Vec::with_capacity(NT);
    img.push(tex_checkerboard());
    img.push(img_load_bottom_up(
        &repo().join("assets/textures/mandrill.bmp"),
    ));
    img.push(tex_fakesphere());
    img.push(img_load_bottom_up(
        &repo().join("assets/reference/earth.png"),
    ));
    let tex = gl.gen_textures(NT);
    for k in 0..NT {
        // The textbook's setTexture().
        gl.bind_texture(gl::TEXTURE_2D, tex[k]);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        tex_upload(&mut gl, gl::TEXTURE_2D, 0, &img[k]); // wrap: GL_REPEAT (default)
    }

    gl.enable(gl::TEXTURE_2D);
    gl.viewport(0, 0, 640, 480);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(60.0, 640.0 / 480.0, 1.0, 30.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.enable(gl::DEPTH_TEST);
    gl.clear_color(1.0, 1.0, 1.0, 1.0);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as f32);

    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.translated(0.0, 0.0, -4.0);
    gl.rotated(x_angle, 1.0, 0.0, 0.0);
    gl.rotated(y_angle, 0.0, 1.0, 0.0);

    // Top face (+y): checkerboard, texcoords −1..2 (textbook).
    face(
        &mut gl,
        tex[T_CHECKER],
        [
            [-1.0, -1.0, -1.0, 1.0, -1.0],
            [-1.0, 2.0, -1.0, 1.0, 1.0],
            [2.0, 2.0, 1.0, 1.0, 1.0],
            [2.0, -1.0, 1.0, 1.0, -1.0],
        ],
    );
    // Right face (+x): mandrill, texcoords 0..2 (textbook).
    face(
        &mut gl,
        tex[T_MANDRILL],
        [
            [0.0, 0.0, 1.0, -1.0, 1.0],
            [0.0, 2.0, 1.0, -1.0, -1.0],
            [2.0, 2.0, 1.0, 1.0, -1.0],
            [2.0, 0.0, 1.0, 1.0, 1.0],
        ],
    );
    // Front face (+z): fakeSphere, upright seen from +z.
    face(
        &mut gl,
        tex[T_FAKESPHERE],
        [
            [0.0, 0.0, -1.0, -1.0, 1.0],
            [1.0, 0.0, 1.0, -1.0, 1.0],
            [1.0, 1.0, 1.0, 1.0, 1.0],
            [0.0, 1.0, -1.0, 1.0, 1.0],
        ],
    );
    // Back face (−z): earth, upright seen from −z.
    face(
        &mut gl,
        tex[T_EARTH],
        [
            [0.0, 0.0, 1.0, -1.0, -1.0],
            [1.0, 0.0, -1.0, -1.0, -1.0],
            [1.0, 1.0, -1.0, 1.0, -1.0],
            [0.0, 1.0, 1.0, 1.0, -1.0],
        ],
    );
    // Left face (−x): checkerboard, upright seen from −x.
    face(
        &mut gl,
        tex[T_CHECKER],
        [
            [0.0, 0.0, -1.0, -1.0, -1.0],
            [1.0, 0.0, -1.0, -1.0, 1.0],
            [1.0, 1.0, -1.0, 1.0, 1.0],
            [0.0, 1.0, -1.0, 1.0, -1.0],
        ],
    );
    // Bottom face (−y): mandrill.
    face(
        &mut gl,
        tex[T_MANDRILL],
        [
            [0.0, 0.0, -1.0, -1.0, 1.0],
            [0.0, 1.0, -1.0, -1.0, -1.0],
            [1.0, 1.0, 1.0, -1.0, -1.0],
            [1.0, 0.0, 1.0, -1.0, 1.0],
        ],
    );
    gl
}

fn main() {
    let out = output("cube.png");
    let options = options();
    let angle = |k: usize, default: f64| {
        options
            .get(k)
            .and_then(|a| a.parse().ok())
            .unwrap_or(default)
    };
    let mut gl = draw(angle(0, 20.0), angle(1, -30.0));
    ref_save_png(&mut gl, &out);
}

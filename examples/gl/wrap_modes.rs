//! Scene wrap_modes: four orthographic quads, texcoords −1..2, the mandrill
//! in GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER
//! (red), ported line for line from `../shared/reference/gl/wrap_modes.c`.
//!
//!     cargo run --release -p baft-cli --example wrap_modes -- -o wrap.png

// The C's index loops are kept as they are, so the port reads line for line.
#![allow(clippy::needless_range_loop)]

mod common;

use baft::gl::{self, Context};
use common::*;

const W: u32 = 848;
const H: u32 = 224;

pub fn draw() -> Context {
    let mut gl = ref_init(W, H);
    gl.clear_color(0.5, 0.5, 0.5, 1.0);
    let img = img_load_bottom_up(&repo().join("assets/textures/mandrill.bmp"));
    let wrap = [
        gl::REPEAT,
        gl::CLAMP_TO_EDGE,
        gl::MIRRORED_REPEAT,
        gl::CLAMP_TO_BORDER,
    ];
    let red = [1.0, 0.0, 0.0, 1.0];
    let tex = gl.gen_textures(4);
    for k in 0..4 {
        gl.bind_texture(gl::TEXTURE_2D, tex[k]);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, wrap[k] as i32);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, wrap[k] as i32);
        gl.tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &red);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        gl.tex_parameteri(
            gl::TEXTURE_2D,
            gl::TEXTURE_MIN_FILTER,
            gl::LINEAR_MIPMAP_NEAREST as i32,
        );
        tex_upload_mipmaps_box(&mut gl, gl::TEXTURE_2D, &img);
    }
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_2D);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    for k in 0..4 {
        let (x0, y0, y1) = (16.0 + 208.0 * k as f32, 16.0, 208.0);
        let x1 = x0 + 192.0;
        gl.bind_texture(gl::TEXTURE_2D, tex[k]);
        gl.begin(gl::QUADS);
        gl.tex_coord2f(-1.0, -1.0);
        gl.vertex3f(x0, y0, 0.0);
        gl.tex_coord2f(2.0, -1.0);
        gl.vertex3f(x1, y0, 0.0);
        gl.tex_coord2f(2.0, 2.0);
        gl.vertex3f(x1, y1, 0.0);
        gl.tex_coord2f(-1.0, 2.0);
        gl.vertex3f(x0, y1, 0.0);
        gl.end();
    }
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("wrap_modes.png"));
}

//! Scene quad_fakesphere: the textbook textured quad with the fakeSphere
//! texture, ported line for line from `../shared/reference/gl/quad_fakesphere.c`.
//!
//!     cargo run --release -p baft-cli --example quad_fakesphere -- -o quad.png

mod common;

use baft::gl::{self, Context};
use common::*;

/// The program's drawing, from `ref_init` to before `ref_save_png`.
pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);

    let tex = tex_fakesphere();
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, id);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    tex_upload(&mut gl, gl::TEXTURE_2D, 0, &tex);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_2D);

    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(45.0, 640.0 / 480.0, 1.0, 10.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(1.5, 3.1, 4.5, 1.5, 3.1, 1.5, 0.0, 1.0, 0.0);

    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.begin(gl::QUADS);
    gl.tex_coord2f(0.0, 0.0);
    gl.vertex3f(1.0, 2.5, 1.5);
    gl.tex_coord2f(0.0, 0.6);
    gl.vertex3f(1.0, 3.7, 1.5);
    gl.tex_coord2f(0.8, 0.6);
    gl.vertex3f(2.0, 3.7, 1.5);
    gl.tex_coord2f(0.8, 0.0);
    gl.vertex3f(2.0, 2.5, 1.5);
    gl.end();
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("quad_fakesphere.png"));
}

//! Scene cylinder_wrap: an open cylinder (r = 1, z in [−1, 1], 36 slices)
//! wrapped with the mandrill, s = θ/2π, t = (z − zA)/(zB − zA), ported line
//! for line from `../shared/reference/gl/cylinder_wrap.c`.
//!
//!     cargo run --release -p baft-cli --example cylinder_wrap -- -o cylinder.png

mod common;

use baft::gl::{self, Context};
use common::*;

pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.2, 0.2, 0.2, 1.0);
    gl.enable(gl::DEPTH_TEST);
    let img = img_load_bottom_up(&repo().join("assets/textures/mandrill.bmp"));
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, id);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    tex_upload(&mut gl, gl::TEXTURE_2D, 0, &img);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_2D);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(45.0, 640.0 / 480.0, 1.0, 20.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 2.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.rotated(-90.0, 1.0, 0.0, 0.0); // cylinder axis +z → world +y
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let cyl = mesh_cylinder(36, 1.0, -1.0, 1.0);
    mesh_draw(&mut gl, &cyl, false, true);
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("cylinder_wrap.png"));
}

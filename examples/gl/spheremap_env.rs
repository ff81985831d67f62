//! Scene spheremap_env: a UV sphere with GL_SPHERE_MAP texgen on S and T,
//! GL_REPLACE, ported line for line from `../shared/reference/gl/spheremap_env.c`.
//!
//!     cargo run --release -p baft-cli --example spheremap_env -- -o spheremap.png

mod common;

use baft::gl::{self, Context};
use common::*;

pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(gl::DEPTH_TEST);
    let img = img_load_bottom_up(&repo().join("assets/reference/spheremap.png"));
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, id);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    gl.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        gl::LINEAR_MIPMAP_LINEAR as i32,
    );
    tex_upload_mipmaps_box(&mut gl, gl::TEXTURE_2D, &img);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_2D);
    gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
    gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
    gl.enable(gl::TEXTURE_GEN_S);
    gl.enable(gl::TEXTURE_GEN_T);
    gl.enable(gl::NORMALIZE);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, 640.0 / 480.0, 1.0, 10.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let sphere = mesh_uv_sphere(48, 24, 1.0);
    mesh_draw(&mut gl, &sphere, true, false); // normals only: texcoords come from texgen
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("spheremap_env.png"));
}

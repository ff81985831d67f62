//! Scene sphere_modulate: a lit, Gouraud-shaded UV sphere with the earth
//! texture, GL_MODULATE and GL_SEPARATE_SPECULAR_COLOR, ported line for line
//! from `../shared/reference/gl/sphere_modulate.c`.
//!
//!     cargo run --release -p baft-cli --example sphere_modulate -- -o sphere.png

mod common;

use baft::gl::{self, Context};
use common::*;

pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(gl::DEPTH_TEST);
    let img = img_load_bottom_up(&repo().join("assets/reference/earth.png"));
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, id);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    gl.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        gl::LINEAR_MIPMAP_LINEAR as i32,
    );
    tex_upload_mipmaps_box(&mut gl, gl::TEXTURE_2D, &img);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as f32);
    gl.enable(gl::TEXTURE_2D);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, 640.0 / 480.0, 1.0, 10.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let black = [0.0, 0.0, 0.0, 1.0];
    let lpos = [-1.0, 1.0, 1.0, 0.0];
    let (lamb, ldif, lspe) = (
        [0.2, 0.2, 0.2, 1.0],
        [0.8, 0.8, 0.8, 1.0],
        [1.0, 1.0, 1.0, 1.0],
    );
    let (mamb, mdif, mspe) = (
        [1.0, 1.0, 1.0, 1.0],
        [1.0, 1.0, 1.0, 1.0],
        [0.5, 0.5, 0.5, 1.0],
    );
    gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &black);
    gl.light_modeli(gl::LIGHT_MODEL_LOCAL_VIEWER, gl::FALSE);
    gl.light_modeli(gl::LIGHT_MODEL_TWO_SIDE, gl::FALSE);
    gl.light_modeli(
        gl::LIGHT_MODEL_COLOR_CONTROL,
        gl::SEPARATE_SPECULAR_COLOR as i32,
    );
    gl.lightfv(gl::LIGHT0, gl::POSITION, &lpos); // directional, world = eye rotation
    gl.lightfv(gl::LIGHT0, gl::AMBIENT, &lamb);
    gl.lightfv(gl::LIGHT0, gl::DIFFUSE, &ldif);
    gl.lightfv(gl::LIGHT0, gl::SPECULAR, &lspe);
    gl.materialfv(gl::FRONT_AND_BACK, gl::AMBIENT, &mamb);
    gl.materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, &mdif);
    gl.materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &mspe);
    gl.materialfv(gl::FRONT_AND_BACK, gl::EMISSION, &black);
    gl.materialf(gl::FRONT_AND_BACK, gl::SHININESS, 32.0);
    gl.enable(gl::LIGHT0);
    gl.enable(gl::LIGHTING);
    gl.enable(gl::NORMALIZE);
    gl.shade_model(gl::SMOOTH);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.rotated(15.0, 1.0, 0.0, 0.0);
    gl.rotated(-20.0, 0.0, 1.0, 0.0);
    let sphere = mesh_uv_sphere(48, 24, 1.0);
    mesh_draw(&mut gl, &sphere, true, true);
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("sphere_modulate.png"));
}

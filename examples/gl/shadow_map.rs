//! Scene shadow_map: the shadow_planar scene shadowed with a shadow
//! buffer (ARB_shadow depth compare, EYE_LINEAR texgen), ported line for
//! line from `../shared/reference/gl/shadow_map.c`.
//!
//!     cargo run --release -p baft-cli --example shadow_map -- -o shadow.png

mod common;
mod shadow_scene;

use baft::gl::{self, Context};
use common::*;
use shadow_scene::*;

/// The shadow map's size.
const SM: u32 = 512;

fn light_projection(gl: &mut Context) {
    gl.glu_perspective(60.0, 1.0, 2.0, 20.0);
}

fn light_view(gl: &mut Context) {
    gl.glu_look_at(3.0, 6.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    let floor = mesh_floor_grid(16, 4.0, 0.0, 1.0);
    let cube = mesh_box(0.0, 0.0, 0.0, 0.5);
    gl.enable(gl::DEPTH_TEST);
    // ---- pass 1: depth from the light into a 512x512 buffer ----
    ref_rebind(&mut gl, SM, SM);
    gl.clear(gl::DEPTH_BUFFER_BIT);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    light_projection(&mut gl);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    light_view(&mut gl);
    gl.color_mask(false, false, false, false);
    gl.enable(gl::POLYGON_OFFSET_FILL);
    gl.polygon_offset(2.0, 2.0);
    shadow_draw_scene(&mut gl, &floor, &cube, false);
    gl.disable(gl::POLYGON_OFFSET_FILL);
    gl.color_mask(true, true, true, true);
    let smtex = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, smtex);
    gl.copy_tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::DEPTH_COMPONENT,
        0,
        0,
        SM as i32,
        SM as i32,
        0,
    );
    ref_check_gl(&mut gl, "glCopyTexImage2D depth");
    let white = [1.0, 1.0, 1.0, 1.0];
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    gl.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_WRAP_S,
        gl::CLAMP_TO_BORDER as i32,
    );
    gl.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_WRAP_T,
        gl::CLAMP_TO_BORDER as i32,
    );
    gl.tex_parameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &white);
    gl.tex_parameteri(
        gl::TEXTURE_2D,
        gl::TEXTURE_COMPARE_MODE,
        gl::COMPARE_R_TO_TEXTURE as i32,
    );
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, gl::LEQUAL as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, gl::ALPHA as i32);
    ref_check_gl(&mut gl, "shadow texture params");
    // ---- camera passes in the 640x480 buffer ----
    ref_rebind(&mut gl, 640, 480);
    gl.clear_color(0.1, 0.1, 0.2, 1.0);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    shadow_camera_projection(&mut gl);
    shadow_camera_view(&mut gl);
    // Pass 2: ambient only (the light's diffuse = 0).
    shadow_lighting(&mut gl, false);
    shadow_draw_scene(&mut gl, &floor, &cube, true);
    // Pass 3: full lighting where the shadow test passes.
    shadow_lighting(&mut gl, true);
    // Texgen planes given while the modelview is the camera's view V:
    // (s, t, r, q) = world (x, y, z, w).
    let (sx, ty, rz, qw) = (
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    );
    gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
    gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
    gl.tex_geni(gl::R, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
    gl.tex_geni(gl::Q, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
    gl.tex_genfv(gl::S, gl::EYE_PLANE, &sx);
    gl.tex_genfv(gl::T, gl::EYE_PLANE, &ty);
    gl.tex_genfv(gl::R, gl::EYE_PLANE, &rz);
    gl.tex_genfv(gl::Q, gl::EYE_PLANE, &qw);
    gl.enable(gl::TEXTURE_GEN_S);
    gl.enable(gl::TEXTURE_GEN_T);
    gl.enable(gl::TEXTURE_GEN_R);
    gl.enable(gl::TEXTURE_GEN_Q);
    // The texture matrix = Bias · P_light · V_light.
    gl.matrix_mode(gl::TEXTURE);
    gl.load_identity();
    gl.translated(0.5, 0.5, 0.5);
    gl.scaled(0.5, 0.5, 0.5);
    light_projection(&mut gl);
    light_view(&mut gl);
    gl.matrix_mode(gl::MODELVIEW);
    gl.bind_texture(gl::TEXTURE_2D, smtex);
    gl.enable(gl::TEXTURE_2D);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as f32); // alpha = 1 · compare
    gl.enable(gl::ALPHA_TEST);
    gl.alpha_func(gl::GREATER, 0.5);
    gl.depth_func(gl::LEQUAL);
    shadow_draw_scene(&mut gl, &floor, &cube, true);
    ref_check_gl(&mut gl, "pass 3");
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("shadow_map.png"));
}

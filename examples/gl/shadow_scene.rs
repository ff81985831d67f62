//! `shadow_scene.h`, ported: the scene shared by shadow_planar and
//! shadow_map, a lit orange cube floating above a lit grey floor, one
//! point light (all values in SCENES.md, "shadow scenes").

#![allow(dead_code)] // each program uses some of it

use baft::gl::{self, Context};

use super::common::{Mesh, mesh_draw};

pub const LIGHT_POS: [f32; 4] = [3.0, 6.0, 2.0, 1.0]; // world coordinates
pub const LIGHT_AMB: [f32; 4] = [0.2, 0.2, 0.2, 1.0];
pub const LIGHT_DIF: [f32; 4] = [0.8, 0.8, 0.8, 1.0];
pub const BLACK: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
pub const FLOOR_MAT: [f32; 4] = [0.8, 0.8, 0.8, 1.0];
pub const CUBE_MAT: [f32; 4] = [0.9, 0.4, 0.2, 1.0];

pub fn shadow_camera_projection(gl: &mut Context) {
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(45.0, 640.0 / 480.0, 1.0, 30.0);
    gl.matrix_mode(gl::MODELVIEW);
}

pub fn shadow_camera_view(gl: &mut Context) {
    gl.load_identity();
    gl.glu_look_at(0.0, 4.0, 7.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
}

/// The cube's model transform: T(0, 1.5, 0)·Ry(30°); the mesh is a box of
/// half-size 0.5.
pub fn shadow_cube_model(gl: &mut Context) {
    gl.translated(0.0, 1.5, 0.0);
    gl.rotated(30.0, 0.0, 1.0, 0.0);
}

/// The lighting state; called with the camera view on the modelview stack
/// so that LIGHT_POS is in world coordinates.
pub fn shadow_lighting(gl: &mut Context, diffuse_on: bool) {
    gl.light_modelfv(gl::LIGHT_MODEL_AMBIENT, &BLACK);
    gl.light_modeli(gl::LIGHT_MODEL_LOCAL_VIEWER, gl::FALSE);
    gl.light_modeli(gl::LIGHT_MODEL_TWO_SIDE, gl::FALSE);
    gl.lightfv(gl::LIGHT0, gl::POSITION, &LIGHT_POS);
    gl.lightfv(gl::LIGHT0, gl::AMBIENT, &LIGHT_AMB);
    gl.lightfv(
        gl::LIGHT0,
        gl::DIFFUSE,
        if diffuse_on { &LIGHT_DIF } else { &BLACK },
    );
    gl.lightfv(gl::LIGHT0, gl::SPECULAR, &BLACK);
    gl.enable(gl::LIGHT0);
    gl.enable(gl::LIGHTING);
    gl.enable(gl::NORMALIZE);
    gl.shade_model(gl::SMOOTH);
}

pub fn set_material(gl: &mut Context, c: &[f32; 4]) {
    gl.materialfv(gl::FRONT_AND_BACK, gl::AMBIENT, c);
    gl.materialfv(gl::FRONT_AND_BACK, gl::DIFFUSE, c);
    gl.materialfv(gl::FRONT_AND_BACK, gl::SPECULAR, &BLACK);
    gl.materialfv(gl::FRONT_AND_BACK, gl::EMISSION, &BLACK);
    gl.materialf(gl::FRONT_AND_BACK, gl::SHININESS, 0.0);
}

/// Draws the floor, then the cube; expects the camera's (or the light's)
/// view on the modelview stack.
pub fn shadow_draw_scene(gl: &mut Context, floor: &Mesh, cube: &Mesh, lit: bool) {
    if lit {
        set_material(gl, &FLOOR_MAT);
    }
    mesh_draw(gl, floor, true, false);
    gl.push_matrix();
    shadow_cube_model(gl);
    if lit {
        set_material(gl, &CUBE_MAT);
    }
    mesh_draw(gl, cube, true, false);
    gl.pop_matrix();
}

//! Scene shadow_planar: the cube's shadow projected onto the floor plane
//! y = 0 from the point light S, ported line for line from
//! `../shared/reference/gl/shadow_planar.c`.
//!
//!     cargo run --release -p baft-cli --example shadow_planar -- -o planar.png

mod common;
mod shadow_scene;

use baft::gl::{self, Context};
use common::*;
use shadow_scene::*;

pub fn draw() -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.1, 0.1, 0.2, 1.0);
    gl.enable(gl::DEPTH_TEST);
    let floor = mesh_floor_grid(16, 4.0, 0.0, 1.0);
    let cube = mesh_box(0.0, 0.0, 0.0, 0.5);
    // The shadow projection for the light S onto the plane P with
    // P·(x, y, z, 1) = 0: M = (P·S) I − S Pᵀ (exercise 2). Here n = (0, 1, 0),
    // A = (0, 0, 0): P = (0, 1, 0, 0), P·S = 6.
    let p = [0.0f32, 1.0, 0.0, 0.0];
    let dot: f32 = (0..4).map(|k| p[k] * LIGHT_POS[k]).sum();
    let mut m = [0.0f32; 16]; // column-major for glMultMatrixf
    for col in 0..4 {
        for row in 0..4 {
            m[col * 4 + row] = if row == col { dot } else { 0.0 } - LIGHT_POS[row] * p[col];
        }
    }
    shadow_camera_projection(&mut gl);
    shadow_camera_view(&mut gl);
    shadow_lighting(&mut gl, true);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    // 1. The lit floor and cube.
    shadow_draw_scene(&mut gl, &floor, &cube, true);
    // 2. The cube squashed onto the floor, flat dark grey, pulled towards
    //    the viewer by the polygon offset; hidden where the cube is in front.
    gl.disable(gl::LIGHTING);
    gl.color3f(0.16, 0.16, 0.16);
    gl.enable(gl::POLYGON_OFFSET_FILL);
    gl.polygon_offset(-1.0, -1.0);
    gl.push_matrix();
    gl.mult_matrixf(&m);
    shadow_cube_model(&mut gl);
    mesh_draw(&mut gl, &cube, false, false);
    gl.pop_matrix();
    gl.disable(gl::POLYGON_OFFSET_FILL);
    gl
}

fn main() {
    let mut gl = draw();
    ref_save_png(&mut gl, &output("shadow_planar.png"));
}

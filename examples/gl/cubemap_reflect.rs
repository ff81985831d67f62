//! Scenes cubemap_reflect / cubemap_skybox: a mirror sphere with
//! GL_REFLECTION_MAP texgen on S, T and R and a six-face cube map; the
//! skybox variant first draws the cube map as the background. Ported line
//! for line from `../shared/reference/gl/cubemap_reflect.c`.
//!
//!     cargo run --release -p baft-cli --example cubemap_reflect -- -o reflect.png [skybox|noskybox]

mod common;

use baft::gl::{self, Context};
use common::*;

const FACE_FILE: [&str; 6] = ["posx", "negx", "posy", "negy", "posz", "negz"];

pub fn draw(skybox: bool, prefix: &str) -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(gl::DEPTH_TEST);
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_CUBE_MAP, id);
    for (f, name) in FACE_FILE.iter().enumerate() {
        let rel = format!("assets/reference/{prefix}_{name}.png");
        let im = img_load_file_order(&repo().join(rel)); // top row uploaded first
        tex_upload(&mut gl, gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32, 0, &im);
    }
    gl.tex_parameteri(
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_MAG_FILTER,
        gl::LINEAR as i32,
    );
    gl.tex_parameteri(
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_MIN_FILTER,
        gl::LINEAR as i32,
    );
    gl.tex_parameteri(
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_WRAP_S,
        gl::CLAMP_TO_EDGE as i32,
    );
    gl.tex_parameteri(
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_WRAP_T,
        gl::CLAMP_TO_EDGE as i32,
    );
    gl.tex_parameteri(
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_WRAP_R,
        gl::CLAMP_TO_EDGE as i32,
    );
    gl.disable(gl::TEXTURE_CUBE_MAP_SEAMLESS); // GL default, stated explicitly
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_CUBE_MAP);
    gl.enable(gl::NORMALIZE);
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, 640.0 / 480.0, 1.0, 100.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    if skybox {
        // Camera rotation only (identity here): the eye sits at the box centre.
        gl.load_identity();
        // 4 corners per face in cyclic order; texcoord = position.
        const F: [[f32; 12]; 6] = [
            [
                10.0, -10.0, 10.0, 10.0, -10.0, -10.0, 10.0, 10.0, -10.0, 10.0, 10.0, 10.0,
            ],
            [
                -10.0, -10.0, -10.0, -10.0, -10.0, 10.0, -10.0, 10.0, 10.0, -10.0, 10.0, -10.0,
            ],
            [
                -10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, -10.0, -10.0, 10.0, -10.0,
            ],
            [
                -10.0, -10.0, -10.0, 10.0, -10.0, -10.0, 10.0, -10.0, 10.0, -10.0, -10.0, 10.0,
            ],
            [
                10.0, -10.0, 10.0, 10.0, 10.0, 10.0, -10.0, 10.0, 10.0, -10.0, -10.0, 10.0,
            ],
            [
                -10.0, -10.0, -10.0, -10.0, 10.0, -10.0, 10.0, 10.0, -10.0, 10.0, -10.0, -10.0,
            ],
        ];
        gl.begin(gl::QUADS);
        for face in &F {
            for v in face.chunks_exact(3) {
                gl.tex_coord3f(v[0], v[1], v[2]);
                gl.vertex3f(v[0], v[1], v[2]);
            }
        }
        gl.end();
        gl.clear(gl::DEPTH_BUFFER_BIT);
    }
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.tex_geni(gl::S, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    gl.tex_geni(gl::T, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    gl.tex_geni(gl::R, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    gl.enable(gl::TEXTURE_GEN_S);
    gl.enable(gl::TEXTURE_GEN_T);
    gl.enable(gl::TEXTURE_GEN_R);
    let sphere = mesh_uv_sphere(48, 24, 1.0);
    mesh_draw(&mut gl, &sphere, true, false);
    gl
}

fn main() {
    let out = output("cubemap_reflect.png");
    let options = options();
    let skybox = options.first().is_some_and(|o| o == "skybox");
    let prefix = options.get(1).map_or("cube", String::as_str);
    let mut gl = draw(skybox, prefix);
    ref_save_png(&mut gl, &out);
}

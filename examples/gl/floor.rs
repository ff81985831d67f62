//! Scenes floor_nearest / floor_linear / floor_mipmap / floor_mandrill_mipmap:
//! a large repeating textured floor seen at a grazing angle, ported line for
//! line from `../shared/reference/gl/floor.c`.
//!
//!     cargo run --release -p baft-cli --example floor -- -o floor.png mipmap mandrill

mod common;

use baft::gl::{self, Context};
use common::*;

/// The program's drawing for `mode` (nearest, linear or mipmap) and
/// `texname` (checker or mandrill).
pub fn draw(mode: &str, texname: &str) -> Context {
    let mut gl = ref_init(640, 480);
    gl.clear_color(0.4, 0.6, 0.9, 1.0);

    let tex = if texname == "mandrill" {
        img_load_bottom_up(&repo().join("assets/textures/mandrill.bmp"))
    } else {
        tex_checkerboard()
    };
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(gl::TEXTURE_2D, id);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
    gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::REPEAT as i32);
    match mode {
        "nearest" => {
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            tex_upload(&mut gl, gl::TEXTURE_2D, 0, &tex);
        }
        "linear" => {
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
            tex_upload(&mut gl, gl::TEXTURE_2D, 0, &tex);
        }
        "mipmap" => {
            gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            gl.tex_parameteri(
                gl::TEXTURE_2D,
                gl::TEXTURE_MIN_FILTER,
                gl::LINEAR_MIPMAP_LINEAR as i32,
            );
            tex_upload_mipmaps_box(&mut gl, gl::TEXTURE_2D, &tex);
        }
        _ => {
            eprintln!("unknown mode {mode}");
            std::process::exit(1);
        }
    }
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as f32);
    gl.enable(gl::TEXTURE_2D);
    gl.enable(gl::DEPTH_TEST);

    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(60.0, 640.0 / 480.0, 0.5, 100.0);
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 0.5, 3.0, 0.0, -1.0, -10.0, 0.0, 1.0, 0.0);

    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.begin(gl::QUADS);
    gl.tex_coord2f(0.0, 0.0);
    gl.vertex3f(-20.0, -1.0, 2.0);
    gl.tex_coord2f(20.0, 0.0);
    gl.vertex3f(20.0, -1.0, 2.0);
    gl.tex_coord2f(20.0, 20.0);
    gl.vertex3f(20.0, -1.0, -40.0);
    gl.tex_coord2f(0.0, 20.0);
    gl.vertex3f(-20.0, -1.0, -40.0);
    gl.end();
    gl
}

fn main() {
    let out = output("floor.png");
    let options = options();
    let mode = options.first().map_or("nearest", String::as_str);
    let texname = options.get(1).map_or("checker", String::as_str);
    let mut gl = draw(mode, texname);
    ref_save_png(&mut gl, &out);
}

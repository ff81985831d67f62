//! The lecture's program (digest §7–8; Hill, *Computer Graphics Using
//! OpenGL*, ch. 8): a cube with a texture on each face, turning. Ported
//! line for line; `docs/porting.md` has the C beside it.
//!
//!     cargo run --release -p baft-cli --example textbook_cube -- --frames 60 -o frames/%03d.png
//!     cargo run --release -p baft-cli --example textbook_cube -- --window
//!
//! Headless, it writes the first `--frames N` frames it shows (frame k is
//! `baft render examples/textbook-cube.toml --frame k`); `-o` takes a file
//! name with `%03d` (or `%d`) for the frame number, or one file for one
//! frame. With `--window` it runs in a window (Escape closes it; with
//! `--frames N` it closes after N frames, `-o` saving the last); the keys
//! x, X, y, Y and s change the speeds.

use std::path::{Path, PathBuf};

use baft::gl::glut::{self, Glut, Window};
use baft::gl::{self, Context};

/// `class RGB`: a colour triple.
#[derive(Clone, Copy, Default)]
struct Rgb {
    r: u8,
    g: u8,
    b: u8,
}

/// `class RGBpixmap`: a pixmap of `n_rows` x `n_cols` pixels, row 0 the
/// bottom row (the first one `glTexImage2D` reads).
#[derive(Default)]
pub struct RgbPixmap {
    n_rows: usize,
    n_cols: usize,
    pixel: Vec<Rgb>,
}

impl RgbPixmap {
    /// `readBMPFile(fname)`: reads an image file into this pixmap, bottom
    /// row first (baft reads BMP, PNG, JPEG and GIF: the textbook's
    /// reader took BMP only).
    fn read_bmp_file(&mut self, fname: &Path) -> bool {
        let Ok((image, _)) = baft::texture::load_image(fname, baft::texture::RowOrder::BottomUp)
        else {
            return false;
        };
        self.n_rows = image.height() as usize;
        self.n_cols = image.width() as usize;
        self.pixel = image
            .texels()
            .iter()
            .map(|t| Rgb {
                r: t[0],
                g: t[1],
                b: t[2],
            })
            .collect();
        true
    }

    /// `makeCheckerboard()`: 64x64, 8x8 squares of (c, c, 0),
    /// c = (((i/8) + (j/8)) % 2) · 255.
    fn make_checkerboard(&mut self) {
        self.n_rows = 64;
        self.n_cols = 64;
        self.pixel = vec![Rgb::default(); 64 * 64];
        let mut count = 0;
        for i in 0..self.n_rows {
            for j in 0..self.n_cols {
                let c = ((((i / 8) + (j / 8)) % 2) * 255) as u8;
                self.pixel[count] = Rgb { r: c, g: c, b: 0 };
                count += 1;
            }
        }
    }

    /// The lecture's procedural texture `fakeSphere(s, t)` (digest §1) on
    /// a 64x64 pixmap: 1 − r/0.3 inside r < 0.3, 0.2 outside.
    fn make_fake_sphere(&mut self) {
        self.n_rows = 64;
        self.n_cols = 64;
        self.pixel = Vec::with_capacity(64 * 64);
        for i in 0..self.n_rows {
            for j in 0..self.n_cols {
                let (s, t) = ((j as f64 + 0.5) / 64.0, (i as f64 + 0.5) / 64.0);
                let r = ((s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5)).sqrt();
                let v = if r < 0.3 { 1.0 - r / 0.3 } else { 0.2 };
                let c = (255.0 * v + 0.5).floor() as u8;
                self.pixel.push(Rgb { r: c, g: c, b: c });
            }
        }
    }

    /// `setTexture(textureName)`: binds the name, NEAREST filters, and
    /// uploads the pixmap as an RGB texture.
    fn set_texture(&self, gl: &mut Context, texture_name: u32) {
        gl.bind_texture(gl::TEXTURE_2D, texture_name);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        gl.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        let bytes: Vec<u8> = self.pixel.iter().flat_map(|p| [p.r, p.g, p.b]).collect();
        gl.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            self.n_cols as i32,
            self.n_rows as i32,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            &bytes,
        );
    }
}

//##### GLOBALS #####
/// The six pixmaps and the angles and speeds. The lecture starts at rest
/// (all four 0, the keys set the speeds); this port starts as
/// `examples/textbook-cube.toml` does, turned and turning.
pub struct Globals {
    pix: [RgbPixmap; 6],
    x_speed: f32,
    y_speed: f32,
    x_angle: f32,
    y_angle: f32,
}

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets")
        .join(name)
}

//<===== myInit >=====
fn my_init(w: &mut Window<Globals>) {
    let (gl, pix) = (&mut w.gl, &mut w.state.pix);
    gl.clear_color(1.0, 1.0, 1.0, 1.0); // background is white
    gl.enable(gl::DEPTH_TEST);
    gl.enable(gl::TEXTURE_2D);

    pix[0].make_checkerboard(); // make pixmap procedurally
    pix[0].set_texture(gl, 2001); // create texture
    pix[1].read_bmp_file(&asset("textures/mandrill.bmp")); // make pixmap from image
    pix[1].set_texture(gl, 2002); // create texture
    // … similarly for the other four textures.
    pix[2].make_fake_sphere();
    pix[2].set_texture(gl, 2003);
    pix[3].read_bmp_file(&asset("textures/earth.jpg"));
    pix[3].set_texture(gl, 2004);
    pix[4].read_bmp_file(&asset("cubemaps/swedish_royal_castle/posz.jpg"));
    pix[4].set_texture(gl, 2005);
    pix[5].read_bmp_file(&asset("textures/spheremap.jpg"));
    pix[5].set_texture(gl, 2006);

    gl.viewport(0, 0, 640, 480); // set up the viewing system
    gl.matrix_mode(gl::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(60.0, 640.0 / 480.0, 1.0, 30.0); // set camera shape
    gl.matrix_mode(gl::MODELVIEW);
    gl.load_identity();
    gl.translated(0.0, 0.0, -4.0); // move camera back
}

/// One face: bind `texture`, then a quad of (s, t) → (x, y, z) corners.
fn face(gl: &mut Context, texture: u32, corners: [([f32; 2], [f32; 3]); 4]) {
    gl.bind_texture(gl::TEXTURE_2D, texture);
    gl.begin(gl::QUADS);
    for ([s, t], [x, y, z]) in corners {
        gl.tex_coord2f(s, t);
        gl.vertex3f(x, y, z);
    }
    gl.end();
}

//<===== display >=====
fn display(w: &mut Window<Globals>) {
    let (x_angle, y_angle) = (w.state.x_angle, w.state.y_angle);
    let gl = &mut w.gl;
    gl.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    gl.tex_envf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as f32);
    gl.push_matrix();
    gl.rotated(f64::from(x_angle), 1.0, 0.0, 0.0);
    gl.rotated(f64::from(y_angle), 0.0, 1.0, 0.0); // rotate

    // Top face: the 'fake' checkerboard.
    face(
        gl,
        2001,
        [
            ([-1.0, -1.0], [-1.0, 1.0, -1.0]),
            ([-1.0, 2.0], [-1.0, 1.0, 1.0]),
            ([2.0, 2.0], [1.0, 1.0, 1.0]),
            ([2.0, -1.0], [1.0, 1.0, -1.0]),
        ],
    );
    // Right face: the mandrill.
    face(
        gl,
        2002,
        [
            ([0.0, 0.0], [1.0, -1.0, 1.0]),
            ([0.0, 2.0], [1.0, -1.0, -1.0]),
            ([2.0, 2.0], [1.0, 1.0, -1.0]),
            ([2.0, 0.0], [1.0, 1.0, 1.0]),
        ],
    );
    // … and the other four faces, each with its texture upright.
    face(
        gl,
        2003,
        [
            ([0.0, 0.0], [-1.0, -1.0, 1.0]),
            ([1.0, 0.0], [1.0, -1.0, 1.0]),
            ([1.0, 1.0], [1.0, 1.0, 1.0]),
            ([0.0, 1.0], [-1.0, 1.0, 1.0]),
        ],
    );
    face(
        gl,
        2004,
        [
            ([0.0, 0.0], [1.0, -1.0, -1.0]),
            ([1.0, 0.0], [-1.0, -1.0, -1.0]),
            ([1.0, 1.0], [-1.0, 1.0, -1.0]),
            ([0.0, 1.0], [1.0, 1.0, -1.0]),
        ],
    );
    face(
        gl,
        2005,
        [
            ([0.0, 0.0], [-1.0, -1.0, -1.0]),
            ([1.0, 0.0], [-1.0, -1.0, 1.0]),
            ([1.0, 1.0], [-1.0, 1.0, 1.0]),
            ([0.0, 1.0], [-1.0, 1.0, -1.0]),
        ],
    );
    face(
        gl,
        2006,
        [
            ([0.0, 0.0], [-1.0, -1.0, 1.0]),
            ([0.0, 1.0], [-1.0, -1.0, -1.0]),
            ([1.0, 1.0], [1.0, -1.0, -1.0]),
            ([1.0, 0.0], [1.0, -1.0, 1.0]),
        ],
    );
    gl.pop_matrix();
    w.swap_buffers();
}

//<===== spinner >=====
fn spinner(w: &mut Window<Globals>) {
    w.state.x_angle += w.state.x_speed;
    w.state.y_angle += w.state.y_speed;
    w.post_redisplay();
}

//<===== keys >=====
fn my_keyboard(w: &mut Window<Globals>, key: u8, _x: i32, _y: i32) {
    let g = &mut w.state;
    match key {
        b'x' => g.x_speed += 1.0,
        b'X' => g.x_speed -= 1.0,
        b'y' => g.y_speed += 1.0,
        b'Y' => g.y_speed -= 1.0,
        b's' => (g.x_speed, g.y_speed) = (0.0, 0.0),
        _ => {}
    }
}

/// `main`: the window, the callbacks, `myInit`.
pub fn program(threads: usize) -> Glut<Globals> {
    let globals = Globals {
        pix: Default::default(),
        x_speed: 1.0,
        y_speed: 2.0,
        x_angle: 30.0,
        y_angle: -30.0,
    };
    let mut glut = Glut::new(640, 480, threads, globals).expect("a 640x480 window");
    glut.init_display_mode(glut::DOUBLE | glut::RGB | glut::DEPTH);
    glut.display_func(display);
    glut.idle_func(spinner);
    glut.keyboard_func(my_keyboard);
    my_init(&mut glut.window);
    glut
}

/// Frame `k`'s file name from `pattern` (`%03d`, `%d` or none).
fn frame_path(pattern: &str, k: u64) -> PathBuf {
    if let Some(at) = pattern.find('%') {
        let end = pattern[at..]
            .find('d')
            .map(|d| at + d + 1)
            .unwrap_or(pattern.len());
        let width: usize = pattern[at + 1..end - 1]
            .trim_start_matches('0')
            .parse()
            .unwrap_or(0);
        PathBuf::from(format!("{}{k:0width$}{}", &pattern[..at], &pattern[end..]))
    } else {
        PathBuf::from(pattern)
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
    };
    let frames: Option<u64> = value("--frames").and_then(|v| v.parse().ok());
    let pattern = value("-o");
    let mut glut = program(0);
    let result = if args.iter().any(|a| a == "--window") {
        // glutMainLoop in a window; -o then saves the last frame shown.
        baft_cli::window::run_glut(&mut glut, "rotating textured cube", frames).and_then(|last| {
            match (pattern, last) {
                (Some(path), Some(frame)) => baft::output::save_png(&frame, Path::new(path)),
                _ => Ok(()),
            }
        })
    } else {
        let Some(pattern) = pattern else {
            eprintln!(
                "usage: textbook_cube [--frames N] -o OUT%03d.png, or --window [--frames N] [-o LAST.png]"
            );
            std::process::exit(2);
        };
        glut.main_loop_headless(frames.unwrap_or(1), |k, frame| {
            baft::output::save_png(frame, &frame_path(pattern, k))
        })
    };
    if let Err(e) = result {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

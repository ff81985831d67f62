//! The reference harness's helpers (`../shared/reference/gl/common.c`),
//! ported: the context's set-up, the lecture's procedural textures, the
//! uploads, and writing the framebuffer as a PNG. Every port of a
//! reference program uses them as the C programs use `common.h`.

#![allow(dead_code)] // each program uses some of them

use std::path::{Path, PathBuf};

use baft::gl::{self, Context};

/// `Image`: tightly packed RGB8, row 0 the row uploaded first (t = 0).
pub struct Image {
    pub w: usize,
    pub h: usize,
    pub px: Vec<u8>,
}

impl Image {
    /// The RGB of baft's texels, row for row.
    fn of(image: &baft::texture::TexImage) -> Image {
        Image {
            w: image.width() as usize,
            h: image.height() as usize,
            px: image
                .texels()
                .iter()
                .flat_map(|t| [t[0], t[1], t[2]])
                .collect(),
        }
    }
}

/// `ref_init(w, h)`: a context with the viewport over the framebuffer,
/// dithering and multisampling off, pixel rows packed, the nicest
/// perspective correction.
pub fn ref_init(w: u32, h: u32) -> Context {
    let renderer = baft::Renderer::new(0).expect("a renderer");
    let mut gl = Context::new(w, h, renderer).expect("a valid size");
    gl.viewport(0, 0, w as i32, h as i32);
    gl.disable(gl::DITHER);
    gl.disable(gl::MULTISAMPLE);
    gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
    gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
    gl.hint(gl::PERSPECTIVE_CORRECTION_HINT, gl::NICEST);
    gl
}

/// `ref_check_gl(where)`: stops at the first GL error.
pub fn ref_check_gl(gl: &mut Context, at: &str) {
    let e = gl.get_error();
    if e != gl::NO_ERROR {
        eprintln!("ref: GL error 0x{e:04x} at {at}");
        std::process::exit(1);
    }
}

/// `ref_save_png(path)`: `glFinish`, `glReadPixels(RGB)`, rows flipped to
/// top first, written as an 8-bit RGB PNG (atomically).
pub fn ref_save_png(gl: &mut Context, path: &Path) {
    gl.finish();
    ref_check_gl(gl, "before glReadPixels");
    let (w, h) = (gl.width(), gl.height());
    let bottom_up = gl.read_pixels(0, 0, w as i32, h as i32, gl::RGB, gl::UNSIGNED_BYTE);
    ref_check_gl(gl, "glReadPixels");
    let row = 3 * w as usize;
    let top_down: Vec<u8> = bottom_up
        .chunks_exact(row)
        .rev()
        .flatten()
        .copied()
        .collect();
    let texels = top_down
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2], 255])
        .collect();
    let image = baft::texture::TexImage::new(w, h, texels).expect("the framebuffer's size");
    if let Err(e) = baft::output::save_png_image(&image, path) {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

/// The output path: `-o OUT.png` (or the first argument, as the C takes
/// it), else `default`.
pub fn output(default: &str) -> PathBuf {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().position(|a| a == "-o") {
        Some(i) => args.get(i + 1).map(PathBuf::from).unwrap_or_else(|| {
            eprintln!("-o needs a file name");
            std::process::exit(2);
        }),
        None => args
            .first()
            .map_or_else(|| PathBuf::from(default), PathBuf::from),
    }
}

/// The arguments after the output (the C's `argv[2]`, `argv[3]`, …).
pub fn options() -> Vec<String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().position(|a| a == "-o") {
        Some(i) => args[..i].iter().chain(&args[i + 2..]).cloned().collect(),
        None => args.into_iter().skip(1).collect(),
    }
}

/// The repository's root (the reference programs' `REF_ROOT` holds its
/// converted assets; baft's own copies are under `assets/`).
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `img_load(path, IMG_BOTTOM_UP)`: row 0 the picture's bottom row.
pub fn img_load_bottom_up(path: &Path) -> Image {
    img_load(path, baft::texture::RowOrder::BottomUp)
}

/// `img_load(path, IMG_FILE_ORDER)`: row 0 the file's first (top) row, as
/// cube-map faces are uploaded.
pub fn img_load_file_order(path: &Path) -> Image {
    img_load(path, baft::texture::RowOrder::TopDown)
}

fn img_load(path: &Path, order: baft::texture::RowOrder) -> Image {
    let (image, _) = baft::texture::load_image(path, order).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1);
    });
    Image::of(&image)
}

/// `tex_checkerboard()`: the lecture's `makeCheckerboard`, 64x64, 8x8
/// squares of (c, c, 0) (baft's own, `procedural::checkerboard`).
pub fn tex_checkerboard() -> Image {
    Image::of(&baft::texture::procedural::checkerboard())
}

/// `tex_fakesphere()`: the lecture's `fakeSphere(s, t)` at texel centres,
/// 64x64 grey (baft's own, `procedural::fake_sphere`).
pub fn tex_fakesphere() -> Image {
    Image::of(&baft::texture::procedural::fake_sphere(64, 64).expect("a valid size"))
}

/// `tex_upload(target, level, im)`: `glTexImage2D(…, GL_RGB, …)`.
pub fn tex_upload(gl: &mut Context, target: gl::GLenum, level: i32, im: &Image) {
    gl.tex_image_2d(
        target,
        level,
        gl::RGB as i32,
        im.w as i32,
        im.h as i32,
        0,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        &im.px,
    );
    ref_check_gl(gl, "glTexImage2D");
}

/// `tex_upload_mipmaps_box(target, im)`: level 0 and box-filtered levels
/// down to 1x1 (the harness's `img_box_half` rule, which baft's
/// `mipmap::box_chain` implements); returns the number of levels.
pub fn tex_upload_mipmaps_box(gl: &mut Context, target: gl::GLenum, im: &Image) -> i32 {
    let texels = im
        .px
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2], 255])
        .collect();
    let level0 =
        baft::texture::TexImage::new(im.w as u32, im.h as u32, texels).expect("a valid size");
    let chain = baft::texture::mipmap::box_chain(level0);
    for (level, image) in chain.iter().enumerate() {
        tex_upload(gl, target, level as i32, &Image::of(image));
    }
    chain.len() as i32
}

/// `Mesh`: positions, normals and texture coordinates per vertex (as the
/// float32 values sent to GL), and triangles as vertex indices.
#[derive(Default)]
pub struct Mesh {
    pub p: Vec<f32>,
    pub n: Vec<f32>,
    pub t: Vec<f32>,
    pub idx: Vec<usize>,
}

impl Mesh {
    #[allow(clippy::too_many_arguments)] // mesh_vert's own signature
    fn vert(&mut self, px: f64, py: f64, pz: f64, nx: f64, ny: f64, nz: f64, s: f64, t: f64) {
        self.p.extend([px as f32, py as f32, pz as f32]);
        self.n.extend([nx as f32, ny as f32, nz as f32]);
        self.t.extend([s as f32, t as f32]);
    }

    fn tri(&mut self, a: usize, b: usize, c: usize) {
        self.idx.extend([a, b, c]);
    }
}

/// `mesh_uv_sphere(slices, stacks, r)` (SCENES.md "Generator: uv_sphere").
pub fn mesh_uv_sphere(slices: usize, stacks: usize, r: f64) -> Mesh {
    use std::f64::consts::PI;
    let mut m = Mesh::default();
    for i in 0..=stacks {
        let phi = -PI / 2.0 + PI * i as f64 / stacks as f64;
        for j in 0..=slices {
            let th = 2.0 * PI * j as f64 / slices as f64;
            let (nx, ny, nz) = (-th.sin() * phi.cos(), phi.sin(), -th.cos() * phi.cos());
            m.vert(
                r * nx,
                r * ny,
                r * nz,
                nx,
                ny,
                nz,
                j as f64 / slices as f64,
                i as f64 / stacks as f64,
            );
        }
    }
    for i in 0..stacks {
        for j in 0..slices {
            let a = i * (slices + 1) + j;
            let (b, d) = (a + 1, a + slices + 1);
            let c = d + 1;
            if i != 0 {
                m.tri(a, b, c);
            }
            if i != stacks - 1 {
                m.tri(a, c, d);
            }
        }
    }
    m
}

/// `mesh_cylinder(slices, r, zA, zB)`: open, around the z axis.
pub fn mesh_cylinder(slices: usize, r: f64, za: f64, zb: f64) -> Mesh {
    use std::f64::consts::PI;
    let mut m = Mesh::default();
    for i in 0..=1 {
        let z = if i == 1 { zb } else { za };
        for j in 0..=slices {
            let th = 2.0 * PI * j as f64 / slices as f64;
            m.vert(
                r * th.cos(),
                r * th.sin(),
                z,
                th.cos(),
                th.sin(),
                0.0,
                j as f64 / slices as f64,
                (z - za) / (zb - za),
            );
        }
    }
    for j in 0..slices {
        let (a, b, d) = (j, j + 1, slices + 1 + j);
        m.tri(a, b, d + 1);
        m.tri(a, d + 1, d);
    }
    m
}

/// `mesh_floor_grid(n, half, y, trep)`: the plane y, x and z in
/// [−half, half], n x n cells.
pub fn mesh_floor_grid(n: usize, half: f64, y: f64, trep: f64) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=n {
        for j in 0..=n {
            let (fj, fi) = (j as f64 / n as f64, i as f64 / n as f64);
            m.vert(
                -half + 2.0 * half * fj,
                y,
                half - 2.0 * half * fi,
                0.0,
                1.0,
                0.0,
                trep * fj,
                trep * fi,
            );
        }
    }
    for i in 0..n {
        for j in 0..n {
            let a = i * (n + 1) + j;
            let (b, d) = (a + 1, a + n + 1);
            m.tri(a, b, d + 1);
            m.tri(a, d + 1, d);
        }
    }
    m
}

/// `mesh_box(cx, cy, cz, h)`: 6 faces of 2 triangles.
pub fn mesh_box(cx: f64, cy: f64, cz: f64, h: f64) -> Mesh {
    const F: [[f64; 9]; 6] = [
        // normal n, u (s direction), v (t direction)
        [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0],
        [0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0],
        [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    ];
    const UV: [[f64; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let mut m = Mesh::default();
    for (f, face) in F.iter().enumerate() {
        let (n, u, v) = (&face[0..3], &face[3..6], &face[6..9]);
        for [a, b] in UV {
            let at = |k: usize| h * (n[k] + a * u[k] + b * v[k]);
            m.vert(
                cx + at(0),
                cy + at(1),
                cz + at(2),
                n[0],
                n[1],
                n[2],
                (a + 1.0) / 2.0,
                (b + 1.0) / 2.0,
            );
        }
        m.tri(4 * f, 4 * f + 1, 4 * f + 2);
        m.tri(4 * f, 4 * f + 2, 4 * f + 3);
    }
    m
}

/// `mesh_draw(m, normals, texcoords)`: one `GL_TRIANGLES` block.
pub fn mesh_draw(gl: &mut Context, m: &Mesh, normals: bool, texcoords: bool) {
    gl.begin(gl::TRIANGLES);
    for &v in &m.idx {
        if normals {
            gl.normal3f(m.n[3 * v], m.n[3 * v + 1], m.n[3 * v + 2]);
        }
        if texcoords {
            gl.tex_coord2f(m.t[2 * v], m.t[2 * v + 1]);
        }
        gl.vertex3f(m.p[3 * v], m.p[3 * v + 1], m.p[3 * v + 2]);
    }
    gl.end();
}

/// `ref_rebind(w, h)`: the same context on a new colour and depth buffer
/// of `w`x`h`, the viewport over it.
pub fn ref_rebind(gl: &mut Context, w: u32, h: u32) {
    if let Err(e) = gl.rebind(w, h) {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

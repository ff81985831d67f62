//! GL programs not written for baft: every script of the OpenGL oracle
//! (`tests/oracle/scripts/*.gl`, fixed-function GL 1.5 calls as text, see
//! tests/oracle/README.md), run through `baft::gl` call for call and
//! compared with the picture llvmpipe made of it. The same call sequence
//! must give the same picture, to the reference tolerance.

mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use baft::gl::{self, Context, GLenum};
use baft::texture::{RowOrder, TexImage, load_image, mipmap};

/// Why a script did not run: a command or enumerant baft's front end does
/// not have, or a failure.
#[derive(Debug)]
enum Stop {
    Unsupported(String),
    Failed(String),
}

type Run<T> = Result<T, Stop>;

fn failed(line: usize, what: impl std::fmt::Display) -> Stop {
    Stop::Failed(format!("line {line}: {what}"))
}

/// The interpreter's state: the context, and each texture's last level-0
/// image and format, for `mipmaps_box`.
struct Interp {
    dir: PathBuf,
    gl: Option<Context>,
    bound: HashMap<(u32, GLenum), u32>,
    active: u32,
    last: HashMap<(u32, GLenum), (TexImage, &'static str)>,
}

/// A number as the oracle reads one: `a/b` computed in double.
fn number(token: &str) -> Option<f64> {
    match token.split_once('/') {
        Some((a, b)) => Some(a.parse::<f64>().ok()? / b.parse::<f64>().ok()?),
        None => token.parse().ok(),
    }
}

impl Interp {
    fn gl(&mut self) -> &mut Context {
        self.gl.as_mut().expect("`size` comes first")
    }

    fn enumerant(&self, token: &str, line: usize) -> Run<GLenum> {
        let name = token
            .strip_prefix("GL_")
            .ok_or_else(|| failed(line, format!("`{token}` is not an enumerant")))?;
        match name {
            "TRUE" => Ok(1),
            "FALSE" => Ok(0),
            _ => gl::enum_by_name(name).ok_or_else(|| Stop::Unsupported(format!("GL_{name}"))),
        }
    }

    /// An enumerant or a number (GL's `v`/`F` arguments).
    fn value(&self, token: &str, line: usize) -> Run<f64> {
        if token.starts_with("GL_") {
            Ok(f64::from(self.enumerant(token, line)?))
        } else {
            number(token).ok_or_else(|| failed(line, format!("`{token}` is not a number")))
        }
    }

    fn run(&mut self, command: &str, a: &[&str], line: usize) -> Run<()> {
        let e = |k: usize| self.enumerant(a[k], line);
        let f = |k: usize| -> Run<f32> { Ok(self.value(a[k], line)? as f32) };
        let d = |k: usize| self.value(a[k], line);
        let i = |k: usize| -> Run<i32> { Ok(self.value(a[k], line)? as i32) };
        let fs = |from: usize| -> Run<Vec<f32>> { (from..a.len()).map(f).collect() };
        match command {
            "size" => {
                let (w, h) = (i(0)? as u32, i(1)? as u32);
                match &mut self.gl {
                    None => {
                        let renderer = baft::Renderer::new(1).unwrap();
                        let mut gl = Context::new(w, h, renderer).map_err(|e| failed(line, e))?;
                        gl.pixel_storei(gl::UNPACK_ALIGNMENT, 1);
                        gl.pixel_storei(gl::PACK_ALIGNMENT, 1);
                        self.gl = Some(gl);
                    }
                    Some(gl) => gl.rebind(w, h).map_err(|e| failed(line, e))?,
                }
            }
            "glClearColor" => {
                let [r, g, b, al] = [f(0)?, f(1)?, f(2)?, f(3)?];
                self.gl().clear_color(r, g, b, al);
            }
            "glClear" => {
                let mut mask = 0;
                for part in a[0].split('|') {
                    mask |= self.enumerant(part, line)?;
                }
                self.gl().clear(mask);
            }
            "glClearStencil" => {
                let s = i(0)?;
                self.gl().clear_stencil(s);
            }
            "glEnable" => {
                let cap = e(0)?;
                self.gl().enable(cap);
            }
            "glDisable" => {
                let cap = e(0)?;
                self.gl().disable(cap);
            }
            "glMatrixMode" => {
                let m = e(0)?;
                self.gl().matrix_mode(m);
            }
            "glLoadIdentity" => self.gl().load_identity(),
            "glPushMatrix" => self.gl().push_matrix(),
            "glPopMatrix" => self.gl().pop_matrix(),
            "glTranslated" => {
                let v = [d(0)?, d(1)?, d(2)?];
                self.gl().translated(v[0], v[1], v[2]);
            }
            "glScaled" => {
                let v = [d(0)?, d(1)?, d(2)?];
                self.gl().scaled(v[0], v[1], v[2]);
            }
            "glRotated" => {
                let v = [d(0)?, d(1)?, d(2)?, d(3)?];
                self.gl().rotated(v[0], v[1], v[2], v[3]);
            }
            "glMultMatrixf" => {
                let m: [f32; 16] = fs(0)?.try_into().map_err(|_| failed(line, "16 values"))?;
                self.gl().mult_matrixf(&m);
            }
            "gluPerspective" => {
                let v = [d(0)?, d(1)?, d(2)?, d(3)?];
                self.gl().glu_perspective(v[0], v[1], v[2], v[3]);
            }
            "gluLookAt" => {
                let v: Vec<f64> = (0..9).map(d).collect::<Run<_>>()?;
                self.gl()
                    .glu_look_at(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            }
            "glOrtho" | "glFrustum" => {
                let v: Vec<f64> = (0..6).map(d).collect::<Run<_>>()?;
                if command == "glOrtho" {
                    self.gl().ortho(v[0], v[1], v[2], v[3], v[4], v[5]);
                } else {
                    self.gl().frustum(v[0], v[1], v[2], v[3], v[4], v[5]);
                }
            }
            "glBegin" => {
                let m = e(0)?;
                self.gl().begin(m);
            }
            "glEnd" => self.gl().end(),
            "glVertex3f" => {
                let v = [f(0)?, f(1)?, f(2)?];
                self.gl().vertex3f(v[0], v[1], v[2]);
            }
            "glNormal3f" => {
                let v = [f(0)?, f(1)?, f(2)?];
                self.gl().normal3f(v[0], v[1], v[2]);
            }
            "glTexCoord2f" => {
                let v = [f(0)?, f(1)?];
                self.gl().tex_coord2f(v[0], v[1]);
            }
            "glTexCoord4f" => {
                let v = [f(0)?, f(1)?, f(2)?, f(3)?];
                self.gl().tex_coord4f(v[0], v[1], v[2], v[3]);
            }
            "glMultiTexCoord2f" => {
                let (u, s, t) = (e(0)?, f(1)?, f(2)?);
                self.gl().multi_tex_coord2f(u, s, t);
            }
            "glMultiTexCoord4f" => {
                let (u, v) = (e(0)?, [f(1)?, f(2)?, f(3)?, f(4)?]);
                self.gl().multi_tex_coord4f(u, v[0], v[1], v[2], v[3]);
            }
            "glColor3f" => {
                let v = [f(0)?, f(1)?, f(2)?];
                self.gl().color3f(v[0], v[1], v[2]);
            }
            "glColor4f" => {
                let v = [f(0)?, f(1)?, f(2)?, f(3)?];
                self.gl().color4f(v[0], v[1], v[2], v[3]);
            }
            "glShadeModel" | "glDepthFunc" | "glCullFace" | "glFrontFace" => {
                let m = e(0)?;
                let gl = self.gl();
                match command {
                    "glShadeModel" => gl.shade_model(m),
                    "glDepthFunc" => gl.depth_func(m),
                    "glCullFace" => gl.cull_face(m),
                    _ => gl.front_face(m),
                }
            }
            "glDepthMask" => {
                let z = i(0)? != 0;
                self.gl().depth_mask(z);
            }
            "glColorMask" => {
                let z: Vec<bool> = (0..4).map(|k| i(k).map(|v| v != 0)).collect::<Run<_>>()?;
                self.gl().color_mask(z[0], z[1], z[2], z[3]);
            }
            "glPolygonOffset" => {
                let (x, y) = (f(0)?, f(1)?);
                self.gl().polygon_offset(x, y);
            }
            "glBlendFunc" => {
                let (s, t) = (e(0)?, e(1)?);
                self.gl().blend_func(s, t);
            }
            "glBlendColor" => {
                let v = [f(0)?, f(1)?, f(2)?, f(3)?];
                self.gl().blend_color(v[0], v[1], v[2], v[3]);
            }
            "glAlphaFunc" => {
                let (func, r) = (e(0)?, f(1)?);
                self.gl().alpha_func(func, r);
            }
            "glStencilFunc" => {
                let (func, r, m) = (e(0)?, i(1)?, d(2)? as u32);
                self.gl().stencil_func(func, r, m);
            }
            "glStencilOp" => {
                let ops = [e(0)?, e(1)?, e(2)?];
                self.gl().stencil_op(ops[0], ops[1], ops[2]);
            }
            "glStencilMask" => {
                let m = d(0)? as u32;
                self.gl().stencil_mask(m);
            }
            "glLightfv" | "glLightf" => {
                let (light, name, v) = (e(0)?, e(1)?, fs(2)?);
                self.gl().lightfv(light, name, &v);
            }
            "glLightModelfv" => {
                let (name, v) = (e(0)?, fs(1)?);
                self.gl().light_modelfv(name, &v);
            }
            "glLightModeli" => {
                let (name, v) = (e(0)?, i(1)?);
                self.gl().light_modeli(name, v);
            }
            "glMaterialfv" | "glMaterialf" => {
                let (face, name, v) = (e(0)?, e(1)?, fs(2)?);
                self.gl().materialfv(face, name, &v);
            }
            "glColorMaterial" => {
                let (face, mode) = (e(0)?, e(1)?);
                self.gl().color_material_func(face, mode);
            }
            "glActiveTexture" => {
                let u = e(0)?;
                self.active = u - gl::TEXTURE0;
                self.gl().active_texture(u);
            }
            "glBindTexture" => {
                let (target, name) = (e(0)?, i(1)? as u32);
                let active = self.active;
                self.bound.insert((active, target), name);
                self.gl().bind_texture(target, name);
            }
            "glTexParameteri" | "glTexParameterf" | "glTexParameterfv" => {
                let (target, name, v) =
                    (e(0)?, e(1)?, (2..a.len()).map(d).collect::<Run<Vec<_>>>()?);
                let gl = self.gl();
                match command {
                    "glTexParameteri" => gl.tex_parameteri(target, name, v[0] as i32),
                    "glTexParameterf" => gl.tex_parameterf(target, name, v[0] as f32),
                    _ => gl.tex_parameterfv(
                        target,
                        name,
                        &v.iter().map(|&x| x as f32).collect::<Vec<_>>(),
                    ),
                }
            }
            "glTexEnvi" | "glTexEnvf" => {
                let (target, name, v) = (e(0)?, e(1)?, d(2)?);
                self.gl().tex_envf(target, name, v as f32);
            }
            "glTexEnvfv" => {
                let (target, name) = (e(0)?, e(1)?);
                let v: [f32; 4] = fs(2)?.try_into().map_err(|_| failed(line, "4 values"))?;
                self.gl().tex_envfv(target, name, &v);
            }
            "glTexGeni" => {
                let (coord, name, mode) = (e(0)?, e(1)?, i(2)?);
                self.gl().tex_geni(coord, name, mode);
            }
            "glTexGenfv" => {
                let (coord, name) = (e(0)?, e(1)?);
                let v: [f32; 4] = fs(2)?.try_into().map_err(|_| failed(line, "4 values"))?;
                self.gl().tex_genfv(coord, name, &v);
            }
            "glCopyTexImage2D" => {
                let (target, level, internal) = (e(0)?, i(1)?, e(2)?);
                let v = [i(3)?, i(4)?, i(5)?, i(6)?, i(7)?];
                self.gl()
                    .copy_tex_image_2d(target, level, internal, v[0], v[1], v[2], v[3], v[4]);
            }
            "teximage" => {
                let (target, level) = (e(0)?, i(1)?);
                let order = match a.get(3) {
                    Some(&"fileorder") => RowOrder::TopDown,
                    _ => RowOrder::BottomUp,
                };
                let format = a.get(4).copied().unwrap_or("rgb");
                let path = self.dir.join(a[2]);
                let (image, _) = load_image(&path, order).map_err(|e| failed(line, e))?;
                self.upload(target, level, image, format, line)?;
            }
            "teximage_checkerboard" | "teximage_fakesphere" => {
                let target = e(0)?;
                let format = a.get(1).copied().unwrap_or("rgb");
                let image = if command == "teximage_checkerboard" {
                    baft::texture::procedural::checkerboard()
                } else {
                    baft::texture::procedural::fake_sphere(64, 64).unwrap()
                };
                self.upload(target, 0, image, format, line)?;
            }
            "mipmaps_box" => {
                let target = e(0)?;
                let name = self
                    .bound
                    .get(&(self.active, texture_kind(target)))
                    .copied()
                    .unwrap_or(0);
                let (level0, format) = self
                    .last
                    .get(&(name, target))
                    .cloned()
                    .ok_or_else(|| failed(line, "no level 0 uploaded"))?;
                for (k, level) in mipmap::box_chain(level0).into_iter().enumerate().skip(1) {
                    self.upload(target, k as i32, level, format, line)?;
                }
            }
            "mesh" => {
                let normals = a.contains(&"normals");
                let texcoords = a.contains(&"texcoords");
                let path = self.dir.join(a[0]);
                draw_obj(self.gl(), &path, normals, texcoords).map_err(|e| failed(line, e))?;
            }
            other => return Err(Stop::Unsupported(other.to_string())),
        }
        Ok(())
    }

    /// `glTexImage2D` of `image` in the oracle's FORMAT (its data taken
    /// from the RGBA source as the README says).
    fn upload(
        &mut self,
        target: GLenum,
        level: i32,
        image: TexImage,
        format: &str,
        line: usize,
    ) -> Run<()> {
        let (internal, data_format, channels): (GLenum, GLenum, &[usize]) = match format {
            "rgb" => (gl::RGB, gl::RGB, &[0, 1, 2]),
            "rgba" => (gl::RGBA, gl::RGBA, &[0, 1, 2, 3]),
            "luminance" => (gl::LUMINANCE, gl::LUMINANCE, &[0]),
            "alpha" => (gl::ALPHA, gl::ALPHA, &[3]),
            "luminance_alpha" => (gl::LUMINANCE_ALPHA, gl::LUMINANCE_ALPHA, &[0, 3]),
            "intensity" => (gl::INTENSITY, gl::LUMINANCE, &[0]),
            other => return Err(failed(line, format!("format {other}"))),
        };
        let data: Vec<u8> = image
            .texels()
            .iter()
            .flat_map(|t| channels.iter().map(move |&c| t[c]))
            .collect();
        let (w, h) = (image.width() as i32, image.height() as i32);
        self.gl().tex_image_2d(
            target,
            level,
            internal as i32,
            w,
            h,
            0,
            data_format,
            gl::UNSIGNED_BYTE,
            &data,
        );
        if level == 0 {
            let name = self
                .bound
                .get(&(self.active, texture_kind(target)))
                .copied()
                .unwrap_or(0);
            let format = [
                "rgb",
                "rgba",
                "luminance",
                "alpha",
                "luminance_alpha",
                "intensity",
            ]
            .into_iter()
            .find(|f| *f == format)
            .expect("checked above");
            self.last.insert((name, target), (image, format));
        }
        Ok(())
    }
}

/// The binding point an image target belongs to.
fn texture_kind(target: GLenum) -> GLenum {
    if target == gl::TEXTURE_2D {
        gl::TEXTURE_2D
    } else {
        gl::TEXTURE_CUBE_MAP
    }
}

/// The oracle's `mesh`: every face of an OBJ file as a fan, in one
/// `GL_TRIANGLES` block, per corner normal, texcoord, vertex.
fn draw_obj(gl: &mut Context, path: &Path, normals: bool, texcoords: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (mut v, mut vt, mut vn) = (Vec::new(), Vec::new(), Vec::new());
    let mut corners: Vec<[Option<usize>; 3]> = Vec::new();
    let mut faces: Vec<std::ops::Range<usize>> = Vec::new();
    let index = |token: &str, len: usize| -> Option<usize> {
        let k: i64 = token.parse().ok()?;
        Some(if k < 0 {
            (len as i64 + k) as usize
        } else {
            k as usize - 1
        })
    };
    for line in text.lines() {
        let mut words = line.split_whitespace();
        let floats = |w: std::str::SplitWhitespace<'_>| {
            w.map(|x| x.parse::<f32>().unwrap()).collect::<Vec<_>>()
        };
        match words.next() {
            Some("v") => v.push(floats(words)),
            Some("vt") => vt.push(floats(words)),
            Some("vn") => vn.push(floats(words)),
            Some("f") => {
                let start = corners.len();
                for corner in words {
                    let mut parts = corner.split('/');
                    let p = parts.next().and_then(|t| index(t, v.len()));
                    let t = parts
                        .next()
                        .filter(|t| !t.is_empty())
                        .and_then(|t| index(t, vt.len()));
                    let n = parts.next().and_then(|t| index(t, vn.len()));
                    corners.push([p, t, n]);
                }
                faces.push(start..corners.len());
            }
            _ => {}
        }
    }
    gl.begin(gl::TRIANGLES);
    for face in faces {
        let c = &corners[face];
        for k in 1..c.len() - 1 {
            for corner in [c[0], c[k], c[k + 1]] {
                if normals {
                    let n = &vn[corner[2].ok_or("a corner without a normal")?];
                    gl.normal3f(n[0], n[1], n[2]);
                }
                if texcoords {
                    let t = &vt[corner[1].ok_or("a corner without texcoords")?];
                    gl.tex_coord2f(t[0], t[1]);
                }
                let p = &v[corner[0].ok_or("a corner without a position")?];
                gl.vertex3f(p[0], p[1], p[2]);
            }
        }
    }
    gl.end();
    Ok(())
}

/// Runs `script`, returning the framebuffer at its end.
fn run_script(script: &Path) -> Run<Context> {
    let text = std::fs::read_to_string(script).unwrap();
    let mut interp = Interp {
        dir: script.parent().unwrap().to_path_buf(),
        gl: None,
        bound: HashMap::new(),
        active: 0,
        last: HashMap::new(),
    };
    // The oracle reads GL's error after every command outside begin/end
    // (inside, glGetError is itself an error).
    let mut inside = false;
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap();
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some((command, args)) = words.split_first() else {
            continue;
        };
        interp.run(command, args, n + 1)?;
        match *command {
            "glBegin" => inside = true,
            "glEnd" => inside = false,
            _ => {}
        }
        // llvmpipe ran the script without an error: so must baft.
        if let Some(gl) = interp.gl.as_mut().filter(|_| !inside) {
            let e = gl.get_error();
            if e != gl::NO_ERROR {
                return Err(failed(n + 1, format!("{command}: GL error {e:#x}")));
            }
        }
    }
    interp.gl.ok_or_else(|| failed(0, "no `size`"))
}

#[test]
fn every_oracle_script_draws_what_llvmpipe_drew() {
    let root = common::repo();
    let mut scripts: Vec<PathBuf> = std::fs::read_dir(root.join("tests/oracle/scripts"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "gl"))
        .collect();
    scripts.sort();
    assert!(scripts.len() >= 60, "{} scripts", scripts.len());
    let mut report = Vec::new();
    let mut matched = 0;
    for script in &scripts {
        let name = script.file_stem().unwrap().to_str().unwrap();
        let reference = ["tests/reference/oracle", "tests/reference/llvmpipe"]
            .iter()
            .map(|d| root.join(d).join(format!("{name}.png")))
            .find(|p| p.is_file());
        let Some(reference) = reference else {
            report.push(format!("{name}: no reference image"));
            continue;
        };
        match run_script(script) {
            Ok(mut gl) => {
                let (w, h, expected) = common::read_png(&reference);
                let target = gl.framebuffer();
                assert_eq!((w, h), (target.width(), target.height()), "{name}");
                let c = common::compare(&expected, &target.to_rgb8());
                if c.psnr >= common::PSNR_MIN && c.off_by_more_than_8 <= common::OFF_MAX {
                    matched += 1;
                } else {
                    common::write_side_by_side(
                        &format!("glscript-{name}"),
                        w,
                        h,
                        &expected,
                        &target.to_rgb8(),
                    );
                    report.push(format!("{name}: {c:?}"));
                }
            }
            Err(Stop::Unsupported(what)) => report.push(format!("{name}: unsupported {what}")),
            Err(Stop::Failed(why)) => report.push(format!("{name}: {why}")),
        }
    }
    assert!(
        report.is_empty(),
        "{matched} matched; {}",
        report.join("\n")
    );
    assert_eq!(matched, scripts.len());
}

/// Points and lines cover few pixels, so the whole picture's tolerance
/// says little about them: among the pixels either picture draws (not the
/// background), none may be off by more than 8/255.
#[test]
fn points_and_lines_cover_the_pixels_llvmpipe_covers() {
    let root = common::repo();
    for (name, background) in [
        ("prims_lines_points", [26u8, 26, 38]),
        ("prims_lines_perspective", [26, 26, 38]),
    ] {
        let script = root.join(format!("tests/oracle/scripts/{name}.gl"));
        let Ok(mut gl) = run_script(&script) else {
            panic!("{name} runs");
        };
        let reference = root.join(format!("tests/reference/oracle/{name}.png"));
        let (w, h, expected) = common::read_png(&reference);
        let actual = gl.framebuffer().to_rgb8();
        let (mut drawn, mut off) = (0, 0);
        for k in 0..(w * h) as usize {
            let (e, a) = (&expected[3 * k..3 * k + 3], &actual[3 * k..3 * k + 3]);
            if e != background || a != background {
                drawn += 1;
                if e.iter().zip(a).any(|(x, y)| x.abs_diff(*y) > 8) {
                    off += 1;
                }
            }
        }
        if off > 0 {
            common::write_side_by_side(&format!("glscript-{name}"), w, h, &expected, &actual);
        }
        assert!(drawn > 300, "{name}: {drawn} pixels drawn");
        assert_eq!(off, 0, "{name}: {off} of {drawn} drawn pixels differ");
    }
}

//! A GL-1.x-style immediate-mode front end (issue 9): the calls of the
//! lecture's programs, named so that a port is mechanical
//! (`glTexCoord2f(0, 0); glVertex3f(1, 2.5, 1.5);` is
//! `gl.tex_coord2f(0.0, 0.0); gl.vertex3f(1.0, 2.5, 1.5);`), with GL 1.5's
//! semantics, defaults and errors.
//!
//! A [`Context`] keeps GL's state and turns each `begin` … `end` block into
//! one [`Frame::draw`] with the [`DrawState`] GL's state describes at that
//! moment, and each `clear` into a [`Frame::clear`]: the same draw calls
//! scene files end in, rendered by the same [`Renderer`]. Commands are
//! recorded until something needs their result (`finish`, `read_pixels`,
//! a copy from the framebuffer), which renders them, like a GL driver's
//! command buffer.
//!
//! Errors are GL's: a call with an enumerant it does not accept records
//! `INVALID_ENUM`, a bad value `INVALID_VALUE`, a call not allowed between
//! `begin` and `end` `INVALID_OPERATION`, and the call does nothing. The
//! first error is kept until [`Context::get_error`] reads it.

mod consts;
pub mod glut;
mod lighting;
mod texture;

pub use consts::*;

use glam::{Mat4, Vec3, Vec4};

use crate::error::Result;
use crate::light::Light;
use crate::light::{LightModel, Lighting, MAX_LIGHTS, Material};
use crate::pipeline::{
    AlphaTest, Blend, BlendFactor, Clear, ColorMaterial, ColorMaterialMode, CompareFunc, CullFace,
    DrawState, Frame, FrontFace, MAX_TEXTURE_UNITS as UNITS, PolygonOffset, Primitive, Renderer,
    ShadeModel, StencilOp, StencilState, Target, Vertex, Viewport,
};
use crate::transform::{self, MatrixStack, StackError};

use texture::UnitState;

/// Mesa's stack depths (`MAX_MODELVIEW_STACK_DEPTH` and the others), which
/// llvmpipe reports.
pub const MODELVIEW_DEPTH: usize = 32;
pub const PROJECTION_DEPTH: usize = 32;
pub const TEXTURE_DEPTH: usize = 10;

/// The matrix stacks, one per mode (one texture stack per unit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Modelview,
    Projection,
    Texture,
}

/// The capabilities of `glEnable` that are one flag each.
#[derive(Clone, Copy, Debug, Default)]
struct Caps {
    depth_test: bool,
    cull_face: bool,
    lighting: bool,
    normalize: bool,
    polygon_offset_fill: bool,
    blend: bool,
    alpha_test: bool,
    scissor_test: bool,
    stencil_test: bool,
    color_material: bool,
    cube_map_seamless: bool,
    lights: [bool; MAX_LIGHTS],
}

/// A GL 1.x rendering context with its framebuffer (colour, 24-bit depth
/// and stencil), `width`x`height`.
pub struct Context {
    width: u32,
    height: u32,
    renderer: Renderer,
    frame: Frame,
    target: Target,
    /// Whether `frame` holds commands not yet rendered into `target`.
    pending: bool,
    error: GLenum,

    mode: Mode,
    modelview: MatrixStack,
    projection: MatrixStack,
    texture_matrices: Vec<MatrixStack>,

    /// Inside `begin`: the primitive and the vertices so far.
    begun: Option<GLenum>,
    vertices: Vec<Vertex>,
    /// The current colour, normal and texture coordinates.
    current: Vertex,

    caps: Caps,
    viewport: Viewport,
    clear_color: Vec4,
    clear_depth: f32,
    shade_model: ShadeModel,
    cull_mode: CullFace,
    front_face: FrontFace,
    depth_func: CompareFunc,
    depth_mask: bool,
    color_mask: [bool; 4],
    polygon_offset: PolygonOffset,
    blend_func: (BlendFactor, BlendFactor),
    blend_color: Vec4,
    stencil: StencilState,
    clear_stencil: u8,
    alpha_func: (CompareFunc, f32),
    scissor: [i32; 4],

    lights: [Light; MAX_LIGHTS],
    /// `glColorMaterial`'s faces and mode.
    color_material: ColorMaterial,
    model: LightModel,
    front: Material,
    back: Material,

    textures: texture::Objects,
    units: Vec<UnitState>,
    active: usize,
    unpack_alignment: usize,
    pack_alignment: usize,
}

impl Context {
    /// A context in GL's initial state (GL 1.5 chapter 6's state tables)
    /// drawing into a `width`x`height` framebuffer with `renderer`'s threads;
    /// the viewport covers the framebuffer.
    pub fn new(width: u32, height: u32, renderer: Renderer) -> Result<Context> {
        let target = Target::new(width, height)?;
        let frame = Frame::for_target(&target);
        let mut lights = [Light::DEFAULT; MAX_LIGHTS];
        lights[0] = Light::light0();
        Ok(Context {
            width,
            height,
            renderer,
            frame,
            target,
            pending: false,
            error: NO_ERROR,
            mode: Mode::Modelview,
            modelview: MatrixStack::new(MODELVIEW_DEPTH),
            projection: MatrixStack::new(PROJECTION_DEPTH),
            texture_matrices: vec![MatrixStack::new(TEXTURE_DEPTH); UNITS],
            begun: None,
            vertices: Vec::new(),
            current: Vertex::new(0.0, 0.0, 0.0),
            caps: Caps::default(),
            viewport: Viewport::full(width, height),
            clear_color: Vec4::ZERO,
            clear_depth: 1.0,
            shade_model: ShadeModel::Smooth,
            cull_mode: CullFace::Back,
            front_face: FrontFace::Ccw,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            polygon_offset: PolygonOffset {
                factor: 0.0,
                units: 0.0,
            },
            blend_func: (BlendFactor::One, BlendFactor::Zero),
            blend_color: Vec4::ZERO,
            stencil: StencilState::test(CompareFunc::Always, 0),
            clear_stencil: 0,
            alpha_func: (CompareFunc::Always, 0.0),
            scissor: [0, 0, width as i32, height as i32],
            lights,
            color_material: ColorMaterial {
                front: true,
                back: true,
                mode: ColorMaterialMode::AmbientAndDiffuse,
            },
            model: LightModel::default(),
            front: Material::default(),
            back: Material::default(),
            textures: texture::Objects::default(),
            units: vec![UnitState::default(); UNITS],
            active: 0,
            unpack_alignment: 4,
            pack_alignment: 4,
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    // ---- errors ----------------------------------------------------------

    /// Records `code` unless an error is already waiting (GL keeps the
    /// first until it is read).
    fn fail(&mut self, code: GLenum) {
        if self.error == NO_ERROR {
            self.error = code;
        }
    }

    /// `glGetError`: the error recorded since the last call, or
    /// `NO_ERROR`; clears it. Between `begin` and `end` it is itself an
    /// `INVALID_OPERATION`, and returns 0 (`NO_ERROR`), as GL's does.
    pub fn get_error(&mut self) -> GLenum {
        if self.begun.is_some() {
            self.fail(INVALID_OPERATION);
            return NO_ERROR;
        }
        std::mem::replace(&mut self.error, NO_ERROR)
    }

    /// True (after recording `INVALID_OPERATION`) inside `begin` … `end`,
    /// where only vertex attributes may be given.
    fn inside_begin(&mut self) -> bool {
        if self.begun.is_some() {
            self.fail(INVALID_OPERATION);
            true
        } else {
            false
        }
    }

    // ---- matrices --------------------------------------------------------

    /// `glMatrixMode`.
    pub fn matrix_mode(&mut self, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        self.mode = match mode {
            MODELVIEW => Mode::Modelview,
            PROJECTION => Mode::Projection,
            TEXTURE => Mode::Texture,
            _ => return self.fail(INVALID_ENUM),
        };
    }

    fn stack(&mut self) -> &mut MatrixStack {
        match self.mode {
            Mode::Modelview => &mut self.modelview,
            Mode::Projection => &mut self.projection,
            Mode::Texture => &mut self.texture_matrices[self.active],
        }
    }

    /// Applies `f` to the current stack, unless inside `begin`.
    fn with_stack(&mut self, f: impl FnOnce(&mut MatrixStack)) {
        if !self.inside_begin() {
            f(self.stack());
        }
    }

    pub fn load_identity(&mut self) {
        self.with_stack(|s| s.load_identity());
    }

    /// `glPushMatrix`: `STACK_OVERFLOW` when the stack is full.
    pub fn push_matrix(&mut self) {
        if self.inside_begin() {
            return;
        }
        if let Err(StackError::Overflow) = self.stack().push() {
            self.fail(STACK_OVERFLOW);
        }
    }

    /// `glPopMatrix`: `STACK_UNDERFLOW` with one matrix left.
    pub fn pop_matrix(&mut self) {
        if self.inside_begin() {
            return;
        }
        if let Err(StackError::Underflow) = self.stack().pop() {
            self.fail(STACK_UNDERFLOW);
        }
    }

    pub fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.translated(f64::from(x), f64::from(y), f64::from(z));
    }

    pub fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.with_stack(|s| s.translate([x, y, z]));
    }

    /// `glRotate`: `angle` degrees about (x, y, z) (normalised; a zero axis
    /// leaves the matrix as it is).
    pub fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.rotated(f64::from(angle), f64::from(x), f64::from(y), f64::from(z));
    }

    pub fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        if x == 0.0 && y == 0.0 && z == 0.0 {
            return;
        }
        self.with_stack(|s| s.rotate(angle, [x, y, z]));
    }

    pub fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.scaled(f64::from(x), f64::from(y), f64::from(z));
    }

    pub fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.with_stack(|s| s.scale([x, y, z]));
    }

    /// `glMultMatrixf`: `m` in GL's column-major order.
    pub fn mult_matrixf(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m);
        self.with_stack(|s| s.mult(m));
    }

    pub fn mult_matrixd(&mut self, m: &[f64; 16]) {
        self.mult_matrixf(&m.map(|v| v as f32));
    }

    /// `glLoadMatrixf`: `m` in GL's column-major order.
    pub fn load_matrixf(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m);
        self.with_stack(|s| s.load(m));
    }

    pub fn load_matrixd(&mut self, m: &[f64; 16]) {
        self.load_matrixf(&m.map(|v| v as f32));
    }

    /// Multiplies the current matrix by `m`, or records `INVALID_VALUE`
    /// where the parameters make no matrix (as `glOrtho` and `glFrustum`).
    fn mult_checked(&mut self, m: Result<Mat4>) {
        if self.inside_begin() {
            return;
        }
        match m {
            Ok(m) => self.stack().mult(m),
            Err(_) => self.fail(INVALID_VALUE),
        }
    }

    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        self.mult_checked(transform::ortho(l, r, b, t, n, f));
    }

    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        self.mult_checked(transform::frustum(l, r, b, t, n, f));
    }

    /// `gluPerspective` (GLU sets no GL error; a degenerate call leaves the
    /// matrix as it is, as GLU does).
    pub fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        if let Ok(m) = transform::perspective(fovy, aspect, near, far) {
            self.with_stack(|s| s.mult(m));
        }
    }

    /// `gluLookAt`.
    #[allow(clippy::too_many_arguments)] // GLU's own signature
    pub fn glu_look_at(
        &mut self,
        eye_x: f64,
        eye_y: f64,
        eye_z: f64,
        center_x: f64,
        center_y: f64,
        center_z: f64,
        up_x: f64,
        up_y: f64,
        up_z: f64,
    ) {
        let m = transform::look_at(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
        if let Ok(m) = m {
            self.with_stack(|s| s.mult(m));
        }
    }

    /// `glGetFloatv(MODELVIEW_MATRIX / PROJECTION_MATRIX / TEXTURE_MATRIX)`,
    /// column-major.
    pub fn get_matrix(&mut self, which: GLenum) -> [f32; 16] {
        let m = match which {
            MODELVIEW_MATRIX => self.modelview.top(),
            PROJECTION_MATRIX => self.projection.top(),
            TEXTURE_MATRIX => self.texture_matrices[self.active].top(),
            _ => {
                self.fail(INVALID_ENUM);
                return [0.0; 16];
            }
        };
        m.to_cols_array()
    }

    /// `glGetIntegerv` for the integer state baft keeps (stack depths and
    /// limits, the matrix mode, the viewport's first value, …); `None`
    /// (and `INVALID_ENUM`) for others.
    pub fn get_integer(&mut self, which: GLenum) -> Option<i32> {
        Some(match which {
            MATRIX_MODE => {
                (match self.mode {
                    Mode::Modelview => MODELVIEW,
                    Mode::Projection => PROJECTION,
                    Mode::Texture => TEXTURE,
                }) as i32
            }
            MODELVIEW_STACK_DEPTH => self.modelview.depth() as i32,
            PROJECTION_STACK_DEPTH => self.projection.depth() as i32,
            TEXTURE_STACK_DEPTH => self.texture_matrices[self.active].depth() as i32,
            MAX_MODELVIEW_STACK_DEPTH => MODELVIEW_DEPTH as i32,
            MAX_PROJECTION_STACK_DEPTH => PROJECTION_DEPTH as i32,
            MAX_TEXTURE_STACK_DEPTH => TEXTURE_DEPTH as i32,
            MAX_TEXTURE_UNITS => UNITS as i32,
            MAX_TEXTURE_SIZE => crate::texture::MAX_TEXTURE_SIZE as i32,
            TEXTURE_BINDING_2D => self.units[self.active].bound_2d as i32,
            _ => {
                self.fail(INVALID_ENUM);
                return None;
            }
        })
    }

    /// `glViewport`: `INVALID_VALUE` for a negative size.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if self.inside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.fail(INVALID_VALUE);
        }
        self.viewport.x = x;
        self.viewport.y = y;
        self.viewport.width = width as u32;
        self.viewport.height = height as u32;
    }

    /// `glDepthRange`, clamped to [0, 1].
    pub fn depth_range(&mut self, near: f64, far: f64) {
        if self.inside_begin() {
            return;
        }
        self.viewport.near = near.clamp(0.0, 1.0) as f32;
        self.viewport.far = far.clamp(0.0, 1.0) as f32;
    }

    // ---- primitives ------------------------------------------------------

    /// `glBegin`: `INVALID_ENUM` for an unknown mode, `INVALID_OPERATION`
    /// inside another `begin`.
    pub fn begin(&mut self, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        if mode > POLYGON {
            return self.fail(INVALID_ENUM);
        }
        self.begun = Some(mode);
        self.vertices.clear();
    }

    /// `glEnd`: draws the block.
    pub fn end(&mut self) {
        let Some(mode) = self.begun.take() else {
            return self.fail(INVALID_OPERATION);
        };
        let primitive = match mode {
            POINTS => Primitive::Points,
            LINES => Primitive::Lines,
            LINE_STRIP => Primitive::LineStrip,
            LINE_LOOP => Primitive::LineLoop,
            TRIANGLES => Primitive::Triangles,
            TRIANGLE_STRIP => Primitive::TriangleStrip,
            TRIANGLE_FAN => Primitive::TriangleFan,
            QUADS => Primitive::Quads,
            QUAD_STRIP => Primitive::QuadStrip,
            POLYGON => Primitive::Polygon,
            _ => unreachable!("begin takes only the ten primitives"),
        };
        let (state, sets) = self.draw_state();
        // Enabled units after one that is off: each pipeline unit k reads
        // the coordinates of the GL unit it is.
        if sets.iter().enumerate().any(|(k, &u)| k != u) {
            for v in &mut self.vertices {
                let given = v.texcoords;
                for (k, &u) in sets.iter().enumerate() {
                    v.texcoords[k] = given[u];
                }
            }
        }
        self.frame.draw(&state, primitive, &self.vertices);
        self.pending = true;
    }

    /// The vertex with the current attributes at `position`.
    fn emit(&mut self, position: Vec4) {
        if self.begun.is_some() {
            let mut v = self.current;
            v.position = position;
            self.vertices.push(v);
        }
    }

    pub fn vertex2f(&mut self, x: f32, y: f32) {
        self.emit(Vec4::new(x, y, 0.0, 1.0));
    }

    pub fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.emit(Vec4::new(x, y, z, 1.0));
    }

    pub fn vertex3fv(&mut self, v: &[f32; 3]) {
        self.vertex3f(v[0], v[1], v[2]);
    }

    pub fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.emit(Vec4::new(x, y, z, w));
    }

    pub fn vertex3d(&mut self, x: f64, y: f64, z: f64) {
        self.vertex3f(x as f32, y as f32, z as f32);
    }

    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.current.normal = Vec3::new(x, y, z);
    }

    pub fn normal3fv(&mut self, n: &[f32; 3]) {
        self.normal3f(n[0], n[1], n[2]);
    }

    pub fn color3f(&mut self, r: f32, g: f32, b: f32) {
        self.color4f(r, g, b, 1.0);
    }

    /// `glColor4f`; with `COLOR_MATERIAL` on, the tracked material
    /// properties take the colour too.
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.current.color = Vec4::new(r, g, b, a);
        self.track_color_material();
    }

    /// `glColor3ub`: each byte over 255.
    pub fn color3ub(&mut self, r: u8, g: u8, b: u8) {
        let f = |v: u8| f32::from(v) / 255.0;
        self.color3f(f(r), f(g), f(b));
    }

    pub fn tex_coord1f(&mut self, s: f32) {
        self.current.texcoords[0] = Vec4::new(s, 0.0, 0.0, 1.0);
    }

    pub fn tex_coord2f(&mut self, s: f32, t: f32) {
        self.current.texcoords[0] = Vec4::new(s, t, 0.0, 1.0);
    }

    pub fn tex_coord2fv(&mut self, st: &[f32; 2]) {
        self.tex_coord2f(st[0], st[1]);
    }

    pub fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        self.current.texcoords[0] = Vec4::new(s, t, r, 1.0);
    }

    pub fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        self.current.texcoords[0] = Vec4::new(s, t, r, q);
    }

    /// `glMultiTexCoord2f(TEXTURE0 + i, s, t)`.
    pub fn multi_tex_coord2f(&mut self, unit: GLenum, s: f32, t: f32) {
        self.multi_tex_coord4f(unit, s, t, 0.0, 1.0);
    }

    /// `glMultiTexCoord4f(TEXTURE0 + i, …)`.
    pub fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
        match unit.checked_sub(TEXTURE0).map(|u| u as usize) {
            Some(u) if u < UNITS => self.current.texcoords[u] = Vec4::new(s, t, r, q),
            _ => self.fail(INVALID_ENUM),
        }
    }

    // ---- capabilities ----------------------------------------------------

    /// `glEnable`.
    pub fn enable(&mut self, cap: GLenum) {
        self.set_cap(cap, true);
    }

    /// `glDisable`.
    pub fn disable(&mut self, cap: GLenum) {
        self.set_cap(cap, false);
    }

    /// `glIsEnabled`.
    pub fn is_enabled(&mut self, cap: GLenum) -> bool {
        let c = &self.caps;
        let unit = &self.units[self.active];
        match cap {
            DEPTH_TEST => c.depth_test,
            CULL_FACE => c.cull_face,
            LIGHTING => c.lighting,
            NORMALIZE => c.normalize,
            POLYGON_OFFSET_FILL => c.polygon_offset_fill,
            BLEND => c.blend,
            ALPHA_TEST => c.alpha_test,
            SCISSOR_TEST => c.scissor_test,
            STENCIL_TEST => c.stencil_test,
            COLOR_MATERIAL => c.color_material,
            TEXTURE_CUBE_MAP_SEAMLESS => c.cube_map_seamless,
            TEXTURE_2D => unit.enabled_2d,
            TEXTURE_CUBE_MAP => unit.enabled_cube,
            TEXTURE_GEN_S..=TEXTURE_GEN_Q => unit.gen_enabled[(cap - TEXTURE_GEN_S) as usize],
            LIGHT0..=LIGHT7 => c.lights[(cap - LIGHT0) as usize],
            DITHER | MULTISAMPLE | RESCALE_NORMAL => false,
            _ => {
                self.fail(INVALID_ENUM);
                false
            }
        }
    }

    fn set_cap(&mut self, cap: GLenum, on: bool) {
        if self.inside_begin() {
            return;
        }
        let unit = &mut self.units[self.active];
        let c = &mut self.caps;
        match cap {
            DEPTH_TEST => c.depth_test = on,
            CULL_FACE => c.cull_face = on,
            LIGHTING => c.lighting = on,
            NORMALIZE => c.normalize = on,
            POLYGON_OFFSET_FILL => c.polygon_offset_fill = on,
            BLEND => c.blend = on,
            ALPHA_TEST => c.alpha_test = on,
            SCISSOR_TEST => c.scissor_test = on,
            STENCIL_TEST => c.stencil_test = on,
            COLOR_MATERIAL => {
                c.color_material = on;
                self.track_color_material();
            }
            TEXTURE_CUBE_MAP_SEAMLESS => c.cube_map_seamless = on,
            TEXTURE_2D => unit.enabled_2d = on,
            TEXTURE_CUBE_MAP => unit.enabled_cube = on,
            TEXTURE_GEN_S..=TEXTURE_GEN_Q => unit.gen_enabled[(cap - TEXTURE_GEN_S) as usize] = on,
            LIGHT0..=LIGHT7 => c.lights[(cap - LIGHT0) as usize] = on,
            // Dithering and multisampling change nothing baft draws (it
            // neither dithers nor multisamples): accepted, as GL does.
            DITHER | MULTISAMPLE => {}
            _ => self.fail(INVALID_ENUM),
        }
    }

    // ---- per-fragment state ----------------------------------------------

    /// Maps a comparison function's enumerant.
    fn compare_func(func: GLenum) -> Option<CompareFunc> {
        Some(match func {
            NEVER => CompareFunc::Never,
            LESS => CompareFunc::Less,
            EQUAL => CompareFunc::Equal,
            LEQUAL => CompareFunc::Lequal,
            GREATER => CompareFunc::Greater,
            NOTEQUAL => CompareFunc::Notequal,
            GEQUAL => CompareFunc::Gequal,
            ALWAYS => CompareFunc::Always,
            _ => return None,
        })
    }

    pub fn depth_func(&mut self, func: GLenum) {
        if self.inside_begin() {
            return;
        }
        match Self::compare_func(func) {
            Some(f) => self.depth_func = f,
            None => self.fail(INVALID_ENUM),
        }
    }

    pub fn depth_mask(&mut self, write: bool) {
        if !self.inside_begin() {
            self.depth_mask = write;
        }
    }

    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        if !self.inside_begin() {
            self.color_mask = [r, g, b, a];
        }
    }

    pub fn shade_model(&mut self, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        self.shade_model = match mode {
            FLAT => ShadeModel::Flat,
            SMOOTH => ShadeModel::Smooth,
            _ => return self.fail(INVALID_ENUM),
        };
    }

    pub fn cull_face(&mut self, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        self.cull_mode = match mode {
            FRONT => CullFace::Front,
            BACK => CullFace::Back,
            FRONT_AND_BACK => CullFace::FrontAndBack,
            _ => return self.fail(INVALID_ENUM),
        };
    }

    pub fn front_face(&mut self, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        self.front_face = match mode {
            CW => FrontFace::Cw,
            CCW => FrontFace::Ccw,
            _ => return self.fail(INVALID_ENUM),
        };
    }

    pub fn polygon_offset(&mut self, factor: f32, units: f32) {
        if !self.inside_begin() {
            self.polygon_offset = PolygonOffset { factor, units };
        }
    }

    pub fn blend_func(&mut self, src: GLenum, dst: GLenum) {
        if self.inside_begin() {
            return;
        }
        let factor = |f: GLenum, is_src: bool| {
            Some(match f {
                ZERO => BlendFactor::Zero,
                ONE => BlendFactor::One,
                SRC_COLOR if !is_src => BlendFactor::SrcColor,
                ONE_MINUS_SRC_COLOR if !is_src => BlendFactor::OneMinusSrcColor,
                DST_COLOR if is_src => BlendFactor::DstColor,
                ONE_MINUS_DST_COLOR if is_src => BlendFactor::OneMinusDstColor,
                SRC_ALPHA => BlendFactor::SrcAlpha,
                ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
                DST_ALPHA => BlendFactor::DstAlpha,
                ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
                SRC_ALPHA_SATURATE if is_src => BlendFactor::SrcAlphaSaturate,
                CONSTANT_COLOR => BlendFactor::ConstantColor,
                ONE_MINUS_CONSTANT_COLOR => BlendFactor::OneMinusConstantColor,
                CONSTANT_ALPHA => BlendFactor::ConstantAlpha,
                ONE_MINUS_CONSTANT_ALPHA => BlendFactor::OneMinusConstantAlpha,
                _ => return None,
            })
        };
        match (factor(src, true), factor(dst, false)) {
            (Some(s), Some(d)) => self.blend_func = (s, d),
            _ => self.fail(INVALID_ENUM),
        }
    }

    /// `glBlendColor`, clamped to [0, 1].
    pub fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if !self.inside_begin() {
            self.blend_color = Vec4::new(r, g, b, a).clamp(Vec4::ZERO, Vec4::ONE);
        }
    }

    /// `glStencilFunc(func, ref, mask)`: the reference is clamped to the
    /// 8-bit buffer's range.
    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        if self.inside_begin() {
            return;
        }
        match Self::compare_func(func) {
            Some(f) => {
                self.stencil.func = f;
                self.stencil.reference = reference.clamp(0, 255) as u8;
                self.stencil.mask = mask as u8;
            }
            None => self.fail(INVALID_ENUM),
        }
    }

    /// `glStencilOp(fail, zfail, zpass)`.
    pub fn stencil_op(&mut self, fail: GLenum, depth_fail: GLenum, pass: GLenum) {
        if self.inside_begin() {
            return;
        }
        let op = |e: GLenum| {
            Some(match e {
                KEEP => StencilOp::Keep,
                ZERO => StencilOp::Zero,
                REPLACE => StencilOp::Replace,
                INCR => StencilOp::Incr,
                DECR => StencilOp::Decr,
                INVERT => StencilOp::Invert,
                _ => return None,
            })
        };
        match (op(fail), op(depth_fail), op(pass)) {
            (Some(f), Some(d), Some(p)) => {
                (
                    self.stencil.fail,
                    self.stencil.depth_fail,
                    self.stencil.pass,
                ) = (f, d, p);
            }
            _ => self.fail(INVALID_ENUM),
        }
    }

    /// `glStencilMask`: which bits of the stencil buffer are written.
    pub fn stencil_mask(&mut self, mask: u32) {
        if !self.inside_begin() {
            self.stencil.write_mask = mask as u8;
        }
    }

    /// `glClearStencil`.
    pub fn clear_stencil(&mut self, s: i32) {
        if !self.inside_begin() {
            self.clear_stencil = s as u8;
        }
    }

    pub fn alpha_func(&mut self, func: GLenum, reference: f32) {
        if self.inside_begin() {
            return;
        }
        match Self::compare_func(func) {
            Some(f) => self.alpha_func = (f, reference.clamp(0.0, 1.0)),
            None => self.fail(INVALID_ENUM),
        }
    }

    /// `glScissor`: `INVALID_VALUE` for a negative size.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if self.inside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.fail(INVALID_VALUE);
        }
        self.scissor = [x, y, width, height];
    }

    /// `glHint`: accepted, and changes nothing (baft always interpolates
    /// perspective-correctly, GL's NICEST).
    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        if target != PERSPECTIVE_CORRECTION_HINT || !(DONT_CARE..=NICEST).contains(&mode) {
            self.fail(INVALID_ENUM);
        }
    }

    // ---- the framebuffer -------------------------------------------------

    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if !self.inside_begin() {
            self.clear_color = Vec4::new(r, g, b, a).clamp(Vec4::ZERO, Vec4::ONE);
        }
    }

    pub fn clear_depth(&mut self, depth: f64) {
        if !self.inside_begin() {
            self.clear_depth = depth.clamp(0.0, 1.0) as f32;
        }
    }

    /// `glClear`: `INVALID_VALUE` for bits other than the three buffers'.
    pub fn clear(&mut self, mask: GLbitfield) {
        if self.inside_begin() {
            return;
        }
        if mask & !(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT) != 0 {
            return self.fail(INVALID_VALUE);
        }
        // GL clears through the write masks, inside the scissor box
        // (§4.2.3); the box is in window coordinates, y up.
        let rect = self.caps.scissor_test.then(|| {
            let [x, y, w, h] = self.scissor;
            let top = self.height as i32 - (y + h);
            [x, top, x.saturating_add(w), top.saturating_add(h)]
        });
        let clear = Clear {
            color: (mask & COLOR_BUFFER_BIT != 0).then_some(self.clear_color),
            depth: (mask & DEPTH_BUFFER_BIT != 0 && self.depth_mask).then_some(self.clear_depth),
            stencil: (mask & STENCIL_BUFFER_BIT != 0).then_some(self.clear_stencil),
            color_mask: self.color_mask,
            stencil_mask: self.stencil.write_mask,
            rect,
        };
        self.frame.clear(clear);
        self.pending = true;
    }

    /// Renders the commands recorded so far into the framebuffer.
    fn flush(&mut self) {
        if !self.pending {
            return;
        }
        // A frame and a target made for one size always fit each other.
        if self.renderer.render(&self.frame, &mut self.target).is_err() {
            self.fail(OUT_OF_MEMORY);
        }
        self.frame
            .reset(self.width, self.height)
            .expect("the context's size is valid");
        self.pending = false;
    }

    /// Binds the context to a new framebuffer of `width`x`height` (what
    /// `OSMesaMakeCurrent` with another buffer does; the reference harness's
    /// `ref_rebind`): what was drawn so far is rendered into the old one,
    /// which is then let go; the viewport covers the new one. All other
    /// state stays.
    pub fn rebind(&mut self, width: u32, height: u32) -> Result<()> {
        self.flush();
        let target = Target::new(width, height)?;
        self.frame.reset(width, height)?;
        (self.width, self.height, self.target) = (width, height, target);
        self.viewport = Viewport::full(width, height);
        self.scissor = [0, 0, width as i32, height as i32];
        Ok(())
    }

    /// `glFinish` (and `glFlush`): everything drawn so far is in the
    /// framebuffer.
    pub fn finish(&mut self) {
        if !self.inside_begin() {
            self.flush();
        }
    }

    /// The framebuffer, after every command so far (rows top first).
    pub fn framebuffer(&mut self) -> &Target {
        self.flush();
        &self.target
    }

    /// `glReadPixels(x, y, width, height, format, UNSIGNED_BYTE, …)` for
    /// `RGB` and `RGBA`: rows bottom first, as GL returns them, each padded
    /// to `PACK_ALIGNMENT`. Pixels outside the framebuffer read as 0.
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        kind: GLenum,
    ) -> Vec<u8> {
        if self.inside_begin() {
            return Vec::new();
        }
        let channels = match format {
            RGB => 3,
            RGBA => 4,
            _ => {
                self.fail(INVALID_ENUM);
                return Vec::new();
            }
        };
        if kind != UNSIGNED_BYTE {
            self.fail(INVALID_ENUM);
            return Vec::new();
        }
        if width < 0 || height < 0 {
            self.fail(INVALID_VALUE);
            return Vec::new();
        }
        self.flush();
        let row = (width as usize * channels).next_multiple_of(self.pack_alignment);
        let mut out = vec![0u8; row * height as usize];
        for j in 0..height {
            let wy = y + j;
            if wy < 0 || wy >= self.height as i32 {
                continue;
            }
            for i in 0..width {
                let wx = x + i;
                if wx < 0 || wx >= self.width as i32 {
                    continue;
                }
                let p = self.target.pixel(wx as u32, self.height - 1 - wy as u32);
                let at = j as usize * row + i as usize * channels;
                out[at..at + channels].copy_from_slice(&p[..channels]);
            }
        }
        out
    }

    /// `glPixelStorei(UNPACK_ALIGNMENT / PACK_ALIGNMENT, 1, 2, 4 or 8)`.
    pub fn pixel_storei(&mut self, name: GLenum, value: i32) {
        if self.inside_begin() {
            return;
        }
        if !matches!(value, 1 | 2 | 4 | 8) {
            return self.fail(INVALID_VALUE);
        }
        match name {
            UNPACK_ALIGNMENT => self.unpack_alignment = value as usize,
            PACK_ALIGNMENT => self.pack_alignment = value as usize,
            _ => self.fail(INVALID_ENUM),
        }
    }

    // ---- the draw state --------------------------------------------------

    /// `glColorMaterial(face, mode)`.
    pub fn color_material_func(&mut self, face: GLenum, mode: GLenum) {
        if self.inside_begin() {
            return;
        }
        let (front, back) = match face {
            FRONT => (true, false),
            BACK => (false, true),
            FRONT_AND_BACK => (true, true),
            _ => return self.fail(INVALID_ENUM),
        };
        let mode = match mode {
            AMBIENT => ColorMaterialMode::Ambient,
            DIFFUSE => ColorMaterialMode::Diffuse,
            SPECULAR => ColorMaterialMode::Specular,
            EMISSION => ColorMaterialMode::Emission,
            AMBIENT_AND_DIFFUSE => ColorMaterialMode::AmbientAndDiffuse,
            _ => return self.fail(INVALID_ENUM),
        };
        self.color_material = ColorMaterial { front, back, mode };
    }

    /// While `COLOR_MATERIAL` is on, the current colour is the tracked
    /// material properties' value (§2.14.3): the material keeps it after.
    fn track_color_material(&mut self) {
        if self.caps.color_material {
            let (cm, color) = (self.color_material, self.current.color);
            if cm.front {
                self.front = cm.apply(&self.front, color);
            }
            if cm.back {
                self.back = cm.apply(&self.back, color);
            }
        }
    }

    /// The pipeline state GL's state describes now, and the GL unit of each
    /// of its texture units.
    fn draw_state(&mut self) -> (DrawState, Vec<usize>) {
        let mut state = DrawState::new(self.width, self.height);
        state.modelview = self.modelview.top();
        state.projection = self.projection.top();
        state.viewport = self.viewport;
        state.normalize = self.caps.normalize;
        state.shade_model = self.shade_model;
        state.cull = self.caps.cull_face.then_some(self.cull_mode);
        state.front_face = self.front_face;
        state.depth.test = self.caps.depth_test;
        state.depth.func = self.depth_func;
        state.depth.write = self.depth_mask;
        state.color_mask = self.color_mask;
        state.polygon_offset = self.caps.polygon_offset_fill.then_some(self.polygon_offset);
        state.blend = self.caps.blend.then_some(Blend {
            src: self.blend_func.0,
            dst: self.blend_func.1,
            color: self.blend_color,
        });
        state.alpha_test = self.caps.alpha_test.then_some(AlphaTest {
            func: self.alpha_func.0,
            reference: self.alpha_func.1,
        });
        state.scissor = self.caps.scissor_test.then_some(self.scissor);
        state.stencil = self.caps.stencil_test.then_some(self.stencil);
        if self.caps.lighting {
            state.lighting = Some(Lighting {
                lights: self
                    .lights
                    .iter()
                    .zip(self.caps.lights)
                    .filter(|(_, on)| *on)
                    .map(|(l, _)| *l)
                    .collect(),
                model: self.model,
                front: self.front,
                back: self.back,
            });
        }
        let (sets, units) = self.texture_units().into_iter().unzip();
        state.textures = units;
        state.color_material = self.caps.color_material.then_some(self.color_material);
        (state, sets)
    }
}

#[cfg(test)]
mod tests;

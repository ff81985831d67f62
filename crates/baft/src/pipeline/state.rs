//! Fixed-function state as data: small `Copy` enums and structs, one per GL
//! state group, each with GL's default and a `parse` for scene files.

use std::sync::Arc;

use glam::{Mat4, Vec4};

use crate::light::Lighting;
use crate::texture::{SamplerParams, Texture};

named_enum! {
    /// A comparison for the depth and alpha tests (`glDepthFunc`, `glAlphaFunc`).
    CompareFunc {
        Never = "never", Less = "less", Equal = "equal", Lequal = "lequal",
        Greater = "greater", Notequal = "notequal", Gequal = "gequal", Always = "always",
    }
}

impl CompareFunc {
    /// Whether `incoming` passes against `stored`.
    #[inline]
    pub fn test(self, incoming: f32, stored: f32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::Lequal => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::Notequal => incoming != stored,
            CompareFunc::Gequal => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

named_enum! {
    /// Which faces `glCullFace` discards when culling is enabled.
    CullFace { Front = "front", Back = "back", FrontAndBack = "front_and_back" }
}

named_enum! {
    /// Which winding is front-facing (`glFrontFace`).
    FrontFace { Ccw = "ccw", Cw = "cw" }
}

named_enum! {
    /// `glShadeModel`, plus per-pixel lighting (an option beyond GL 1.5: the
    /// lighting equation evaluated per fragment with the interpolated normal).
    ShadeModel { Flat = "flat", Smooth = "smooth", PerPixel = "per_pixel" }
}

named_enum! {
    /// The texture environment mode (GL 1.5 §3.8.13, table 3.22).
    TexEnvMode {
        Replace = "replace", Modulate = "modulate", Decal = "decal", Blend = "blend", Add = "add",
    }
}

named_enum! {
    /// A blend factor (GL 1.5 §4.1.8, table 4.2).
    BlendFactor {
        Zero = "zero", One = "one",
        SrcColor = "src_color", OneMinusSrcColor = "one_minus_src_color",
        DstColor = "dst_color", OneMinusDstColor = "one_minus_dst_color",
        SrcAlpha = "src_alpha", OneMinusSrcAlpha = "one_minus_src_alpha",
        DstAlpha = "dst_alpha", OneMinusDstAlpha = "one_minus_dst_alpha",
        ConstantColor = "constant_color", OneMinusConstantColor = "one_minus_constant_color",
        ConstantAlpha = "constant_alpha", OneMinusConstantAlpha = "one_minus_constant_alpha",
        SrcAlphaSaturate = "src_alpha_saturate",
    }
}

named_enum! {
    /// The primitives of `glBegin`.
    Primitive {
        /// One point per vertex, a pixel wide (GL's point size 1).
        Points = "points",
        /// A line segment per two vertices, a pixel wide (line width 1).
        Lines = "lines",
        /// Segments joining each vertex to the next.
        LineStrip = "line_strip",
        /// A strip closed from the last vertex back to the first.
        LineLoop = "line_loop",
        Triangles = "triangles",
        TriangleStrip = "triangle_strip",
        TriangleFan = "triangle_fan",
        Quads = "quads",
        QuadStrip = "quad_strip",
        /// One convex polygon, drawn as a fan from its first vertex.
        Polygon = "polygon",
    }
}

impl Primitive {
    /// Points or lines: rasterized as the pixel-wide squares and
    /// parallelograms GL's rules cover (GL 1.5 §3.3–3.4), never culled.
    pub fn is_point_or_line(self) -> bool {
        matches!(
            self,
            Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop
        )
    }
}

/// The viewport and depth range (`glViewport`, `glDepthRange`), in window
/// coordinates with y up (GL's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: u32,
    pub height: u32,
    pub near: f32,
    pub far: f32,
}

impl Viewport {
    /// The whole of a `width`x`height` target, depth range [0, 1].
    pub fn full(width: u32, height: u32) -> Self {
        Viewport {
            x: 0,
            y: 0,
            width,
            height,
            near: 0.0,
            far: 1.0,
        }
    }
}

/// The depth buffer test (`GL_DEPTH_TEST`, `glDepthFunc`, `glDepthMask`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthState {
    pub test: bool,
    pub func: CompareFunc,
    pub write: bool,
}

impl Default for DepthState {
    fn default() -> Self {
        DepthState {
            test: false,
            func: CompareFunc::Less,
            write: true,
        }
    }
}

/// `glPolygonOffset(factor, units)` (GL 1.5 §3.5.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonOffset {
    pub factor: f32,
    pub units: f32,
}

/// `glBlendFunc` (with `glBlendColor` for the constant factors); the
/// equation is `FUNC_ADD`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    pub src: BlendFactor,
    pub dst: BlendFactor,
    pub color: Vec4,
}

/// `glAlphaFunc(func, reference)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaTest {
    pub func: CompareFunc,
    pub reference: f32,
}

/// The texture environment of one unit (`glTexEnv`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: TexEnvMode,
    /// `TEXTURE_ENV_COLOR`, used by BLEND.
    pub color: Vec4,
    /// The unit's `TEXTURE_LOD_BIAS` (GL 1.4), added to the texture's.
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: TexEnvMode::Modulate,
            color: Vec4::ZERO,
            lod_bias: 0.0,
        }
    }
}

named_enum! {
    /// A texture-coordinate generation mode (GL 1.5 §2.11.4, `glTexGen`).
    TexGenMode {
        /// The plane's dot product with the object coordinates.
        ObjectLinear = "object_linear",
        /// The (eye-space) plane's dot product with the eye coordinates.
        EyeLinear = "eye_linear",
        /// The lecture's sphere map: `(½(rx/p + 1), ½(ry/p + 1))`,
        /// `p = √(rx² + ry² + (rz + 1)²)`; s and t only.
        SphereMap = "sphere_map",
        /// The reflected direction `r = u − 2(u·n)n`; s, t and r only.
        ReflectionMap = "reflection_map",
        /// The eye-space normal; s, t and r only.
        NormalMap = "normal_map",
    }
}

impl TexGenMode {
    /// Whether the mode is linear in the vertex position (so generating it
    /// per fragment would change nothing).
    pub fn is_linear(self) -> bool {
        matches!(self, TexGenMode::ObjectLinear | TexGenMode::EyeLinear)
    }
}

/// Texture-coordinate generation for one unit (GL 1.5 §2.11.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    /// For s, t, r and q: a mode, or `None` to keep the vertex's own.
    pub modes: [Option<TexGenMode>; 4],
    /// OBJECT_LINEAR planes (GL's defaults: s = x, t = y, r = q = 0).
    pub object_planes: [Vec4; 4],
    /// EYE_LINEAR planes, in eye coordinates: GL multiplies the plane given
    /// by the inverse of the modelview matrix current at `glTexGen`.
    pub eye_planes: [Vec4; 4],
    /// Beyond GL: evaluate the non-linear modes (sphere, reflection and
    /// normal maps) per fragment from the interpolated eye position and
    /// normal, instead of per vertex.
    pub per_fragment: bool,
}

impl Default for TexGen {
    fn default() -> Self {
        let planes = [Vec4::X, Vec4::Y, Vec4::ZERO, Vec4::ZERO];
        TexGen {
            modes: [None; 4],
            object_planes: planes,
            eye_planes: planes,
            per_fragment: false,
        }
    }
}

impl TexGen {
    /// The same mode on s, t and (for modes with three coordinates) r.
    pub fn all(mode: TexGenMode) -> Self {
        let r = (mode != TexGenMode::SphereMap).then_some(mode);
        TexGen {
            modes: [Some(mode), Some(mode), r, None],
            ..TexGen::default()
        }
    }

    pub fn is_enabled(&self) -> bool {
        self.modes.iter().any(Option::is_some)
    }

    /// Whether any coordinate is generated per fragment.
    pub fn fragment_modes(&self) -> bool {
        self.per_fragment && self.modes.iter().flatten().any(|m| !m.is_linear())
    }
}

/// One texture unit: a texture, how it is sampled, how its value combines
/// with the fragment's colour, how its coordinates are made, and its texture
/// matrix.
#[derive(Clone, Debug)]
pub struct TextureUnit {
    pub texture: Arc<Texture>,
    pub sampler: SamplerParams,
    pub env: TexEnv,
    pub texgen: TexGen,
    /// Applied to (s, t, r, q) after texgen (GL 1.5 §2.11.2).
    pub matrix: Mat4,
    /// Cube maps: filter across face edges (GL 3.2's seamless cube maps).
    pub seamless: bool,
    /// A depth texture compared with each fragment's r/q (GL 1.4's
    /// `TEXTURE_COMPARE_MODE = COMPARE_R_TO_TEXTURE`): the unit then reads
    /// this instead of `texture`.
    pub compare: Option<DepthCompare>,
}

/// A depth texture with its comparison (GL 1.5 §3.8.14): each fragment's
/// r/q against the depth stored at (s/q, t/q), giving 1 where `func`
/// holds and 0 where not (averaged over the 2x2 texels around the point
/// under LINEAR filtering), then a colour by `result`, GL's
/// `DEPTH_TEXTURE_MODE`: luminance (v, v, v, 1), intensity (v, v, v, v)
/// or alpha (0, 0, 0, v).
#[derive(Clone, Debug, PartialEq)]
pub struct DepthCompare {
    /// The depths, a planar map (rows top first).
    pub map: Arc<crate::shadow::ShadowMap>,
    pub func: CompareFunc,
    /// Luminance, intensity or alpha (other formats read as luminance).
    pub result: crate::texture::Format,
}

impl TextureUnit {
    /// `texture` with its sampler parameters, GL's default environment
    /// (MODULATE), no texgen and an identity texture matrix.
    pub fn new(texture: Arc<Texture>, sampler: SamplerParams) -> Self {
        TextureUnit {
            texture,
            sampler,
            env: TexEnv::default(),
            texgen: TexGen::default(),
            matrix: Mat4::IDENTITY,
            seamless: false,
            compare: None,
        }
    }
}

/// The most texture units a draw may use (GL 1.3 multitexture).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// Everything one draw call needs: the GL state at the time of `glEnd`.
#[derive(Debug)]
pub struct DrawState {
    pub modelview: Mat4,
    pub projection: Mat4,
    pub viewport: Viewport,
    /// `GL_NORMALIZE`: normals are normalised after the modelview.
    pub normalize: bool,
    /// `None` is lighting disabled: vertices keep their own colour.
    pub lighting: Option<Lighting>,
    pub shade_model: ShadeModel,
    /// Enabled texture units, applied in order (at most [`MAX_TEXTURE_UNITS`]).
    pub textures: Vec<TextureUnit>,
    pub cull: Option<CullFace>,
    pub front_face: FrontFace,
    pub depth: DepthState,
    pub polygon_offset: Option<PolygonOffset>,
    pub alpha_test: Option<AlphaTest>,
    pub blend: Option<Blend>,
    /// Which of R, G, B, A are written (`glColorMask`).
    pub color_mask: [bool; 4],
    /// The scissor box in window coordinates (x, y, width, height), y up.
    pub scissor: Option<[i32; 4]>,
    /// `GL_STENCIL_TEST` with its function and operations.
    pub stencil: Option<StencilState>,
    /// Shadow-buffer tests (digest §12), beyond GL 1.5's fixed function:
    /// each multiplies the fragment's colour, after the colour sum, by the
    /// fraction of its shadow-map samples that see the light.
    pub shadows: Vec<ShadowTest>,
    /// A learning view (beyond GL): what the fragments write instead of
    /// their colour, or how they are interpolated. `None` is the picture.
    pub view: Option<FragmentView>,
    /// `GL_COLOR_MATERIAL`: each vertex's colour stands for material
    /// properties in the lighting equation (per-vertex lighting only).
    pub color_material: Option<ColorMaterial>,
}

/// `glColorMaterial(face, mode)` (GL 1.5 §2.14.3): which faces' material
/// takes the vertex colour, and for which properties.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    pub front: bool,
    pub back: bool,
    pub mode: ColorMaterialMode,
}

/// The material properties `GL_COLOR_MATERIAL` replaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorMaterialMode {
    Ambient,
    Diffuse,
    Specular,
    Emission,
    AmbientAndDiffuse,
}

impl ColorMaterial {
    /// `material` with the tracked properties set to `color`.
    pub fn apply(&self, material: &crate::light::Material, color: Vec4) -> crate::light::Material {
        let mut m = *material;
        match self.mode {
            ColorMaterialMode::Ambient => m.ambient = color,
            ColorMaterialMode::Diffuse => m.diffuse = color,
            ColorMaterialMode::Specular => m.specular = color,
            ColorMaterialMode::Emission => m.emission = color,
            ColorMaterialMode::AmbientAndDiffuse => {
                m.ambient = color;
                m.diffuse = color;
            }
        }
        m
    }
}

named_enum! {
    /// A learning view: what a fragment writes in place of its colour,
    /// after every test has passed (so that it shows the surfaces the
    /// picture shows; blending and the colour mask do not apply), or how
    /// its varyings are interpolated.
    FragmentView {
        /// Texture unit 0's (s/q, t/q), their fractional parts as red and
        /// green: wrapping and seams show as jumps. Untextured fragments
        /// are dark grey.
        TexCoords = "uv",
        /// The mip level unit 0 reads, as colour bands ([`MIP_COLORS`],
        /// relative to the base level):
        /// a blend of two bands by λ's fraction where two levels are
        /// read, half as bright where the texture is magnified.
        MipLevel = "mip",
        /// The picture with every varying (texture coordinates, colours)
        /// interpolated linearly in screen space instead of
        /// perspective-correctly: the wrong result of the lecture's
        /// figure 4, which bends straight texture lines on a tilted plane.
        Affine = "affine",
        /// How many fragments each pixel received, hidden ones included
        /// (every pass of a multipass draw too), as [`OVERDRAW_COLORS`].
        Overdraw = "overdraw",
        /// The interpolated eye-space normal, normalised, as
        /// (n + 1) / 2 in red, green and blue: facing the camera is
        /// (½, ½, 1), pale blue.
        Normals = "normals",
        /// The picture with the edges of the triangles drawn over it, and
        /// the edges clipping made along the view volume's planes in a
        /// colour of their own ([`WIREFRAME_COLORS`](super::WIREFRAME_COLORS)).
        /// Edges of culled triangles are not drawn; hidden ones are.
        Wireframe = "wireframe",
    }
}

/// The colours of 0, 1, 2, … fragments in the `overdraw` view: black,
/// then blue, green, yellow, orange, red, and white for 6 and more.
pub const OVERDRAW_COLORS: [[u8; 3]; 7] = [
    [0, 0, 0],
    [0, 70, 255],
    [0, 200, 0],
    [255, 230, 0],
    [255, 130, 0],
    [230, 0, 0],
    [255, 255, 255],
];

impl FragmentView {
    /// Whether the view writes colours of its own (else it changes how
    /// the picture is made).
    pub fn replaces_color(self) -> bool {
        matches!(
            self,
            FragmentView::TexCoords | FragmentView::MipLevel | FragmentView::Normals
        )
    }

    /// The colour the target is cleared to under this view, if it has one
    /// (the `overdraw` view counts in alpha from 0).
    pub fn clear_color(self) -> Option<glam::Vec4> {
        (self == FragmentView::Overdraw).then_some(glam::Vec4::ZERO)
    }
}

/// The colours of mip levels 0, 1, 2, … in the `mip` view: one for each
/// level a texture can have (⌊log2 MAX_TEXTURE_SIZE⌋ + 1), a hue wheel
/// from red to magenta, then pink, white, grey and brown.
pub const MIP_COLORS: [[f32; 3]; 15] = [
    [1.0, 0.0, 0.0],
    [1.0, 0.5, 0.0],
    [1.0, 1.0, 0.0],
    [0.5, 1.0, 0.0],
    [0.0, 0.8, 0.0],
    [0.0, 0.8, 0.5],
    [0.0, 1.0, 1.0],
    [0.0, 0.5, 1.0],
    [0.0, 0.0, 1.0],
    [0.5, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.5, 0.75],
    [1.0, 1.0, 1.0],
    [0.6, 0.6, 0.6],
    [0.5, 0.25, 0.0],
];

named_enum! {
    /// What the stencil test does to the stored value (GL 1.5 §4.1.5).
    StencilOp {
        Keep = "keep", Zero = "zero", Replace = "replace", Incr = "incr", Decr = "decr",
        Invert = "invert",
    }
}

impl StencilOp {
    /// The new stored value (before the write mask).
    #[inline]
    pub fn apply(self, stored: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => stored.saturating_add(1),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored,
        }
    }
}

/// `glStencilFunc`, `glStencilOp` and `glStencilMask` (GL 1.5 §4.1.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: CompareFunc,
    pub reference: u8,
    /// Both the reference and the stored value are ANDed with it.
    pub mask: u8,
    /// When the stencil test fails.
    pub fail: StencilOp,
    /// When it passes and the depth test fails.
    pub depth_fail: StencilOp,
    /// When both pass (or there is no depth test).
    pub pass: StencilOp,
    pub write_mask: u8,
}

impl StencilState {
    /// Passes where `func(reference, stored)`, keeping the buffer.
    pub fn test(func: CompareFunc, reference: u8) -> Self {
        StencilState {
            func,
            reference,
            mask: 0xff,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            pass: StencilOp::Keep,
            write_mask: 0xff,
        }
    }

    /// This state with `mask` for the comparison.
    pub fn with_mask(mut self, mask: u8) -> Self {
        self.mask = mask;
        self
    }

    /// Whether `(reference & mask) func (stored & mask)`.
    #[inline]
    pub fn passes(&self, stored: u8) -> bool {
        self.func.test(
            f32::from(self.reference & self.mask),
            f32::from(stored & self.mask),
        )
    }

    /// `stored` after `op`, through the write mask.
    #[inline]
    pub fn update(&self, stored: u8, op: StencilOp) -> u8 {
        let new = op.apply(stored, self.reference);
        (stored & !self.write_mask) | (new & self.write_mask)
    }
}

/// One shadow-buffer test of a draw: where the fragment falls in a light's
/// depth buffer, and whether the light sees it there.
#[derive(Clone, Debug)]
pub struct ShadowTest {
    pub map: Arc<crate::shadow::ShadowMap>,
    /// Eye coordinates to the map's coordinates: for a planar map
    /// homogeneous (s, t, r, q) with s/q, t/q across the map in [0, 1] and
    /// r/q its window depth; for a cube map the position relative to the
    /// light, in world orientation.
    pub matrix: Mat4,
    /// Samples k x k texels around the fragment's (percentage-closer
    /// filtering); 1 is a single sample.
    pub pcf: u32,
}

impl Clone for DrawState {
    fn clone(&self) -> Self {
        let mut state = DrawState::new(0, 0);
        state.clone_from(self);
        state
    }

    /// Field by field, the lists into the memory they already have: a
    /// [`super::Frame`] recording the same draws frame after frame
    /// allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        let DrawState {
            modelview,
            projection,
            viewport,
            normalize,
            lighting,
            shade_model,
            textures,
            cull,
            front_face,
            depth,
            polygon_offset,
            alpha_test,
            blend,
            color_mask,
            scissor,
            stencil,
            shadows,
            view,
            color_material,
        } = source;
        self.modelview = *modelview;
        self.projection = *projection;
        self.viewport = *viewport;
        self.normalize = *normalize;
        match (&mut self.lighting, lighting) {
            (Some(to), Some(from)) => {
                let Lighting {
                    lights,
                    model,
                    front,
                    back,
                } = from;
                to.lights.clone_from(lights);
                (to.model, to.front, to.back) = (*model, *front, *back);
            }
            (to, from) => *to = from.clone(),
        }
        self.shade_model = *shade_model;
        self.textures.clone_from(textures);
        self.cull = *cull;
        self.front_face = *front_face;
        self.depth = *depth;
        self.polygon_offset = *polygon_offset;
        self.alpha_test = *alpha_test;
        self.blend = *blend;
        self.color_mask = *color_mask;
        self.scissor = *scissor;
        self.stencil = *stencil;
        self.shadows.clone_from(shadows);
        self.view = *view;
        self.color_material = *color_material;
    }
}

impl DrawState {
    /// GL's initial state for a `width`x`height` target, with the given
    /// matrices. (GL's defaults: no depth test, no lighting, no texture,
    /// smooth shading, no culling.)
    pub fn new(width: u32, height: u32) -> Self {
        DrawState {
            modelview: Mat4::IDENTITY,
            projection: Mat4::IDENTITY,
            viewport: Viewport::full(width, height),
            normalize: false,
            lighting: None,
            shade_model: ShadeModel::Smooth,
            textures: Vec::new(),
            cull: None,
            front_face: FrontFace::Ccw,
            depth: DepthState::default(),
            polygon_offset: None,
            alpha_test: None,
            blend: None,
            color_mask: [true; 4],
            scissor: None,
            stencil: None,
            shadows: Vec::new(),
            view: None,
            color_material: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for name in CompareFunc::NAMES {
            assert_eq!(CompareFunc::parse(name).unwrap().name(), *name);
        }
        for name in BlendFactor::NAMES {
            assert_eq!(BlendFactor::parse(name).unwrap().name(), *name);
        }
        assert_eq!(TexEnvMode::parse("decal"), Some(TexEnvMode::Decal));
        assert_eq!(TexEnvMode::parse("DECAL"), None);
    }

    #[test]
    fn compare_functions_follow_their_names() {
        let cases = [(1.0, 2.0), (2.0, 2.0), (3.0, 2.0)];
        let results = |f: CompareFunc| cases.map(|(a, b)| f.test(a, b));
        assert_eq!(results(CompareFunc::Less), [true, false, false]);
        assert_eq!(results(CompareFunc::Lequal), [true, true, false]);
        assert_eq!(results(CompareFunc::Equal), [false, true, false]);
        assert_eq!(results(CompareFunc::Notequal), [true, false, true]);
        assert_eq!(results(CompareFunc::Gequal), [false, true, true]);
        assert_eq!(results(CompareFunc::Greater), [false, false, true]);
        assert_eq!(results(CompareFunc::Never), [false; 3]);
        assert_eq!(results(CompareFunc::Always), [true; 3]);
    }
}

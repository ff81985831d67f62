//! Scene files: parse, then resolve, then render.
//!
//! * [`format`]: serde structs that mirror the TOML file 1:1;
//! * `resolve`: validates every value, loads textures, resolves names and
//!   paths (relative to the scene file) and builds a [`Scene`], every error
//!   naming the file, line and key;
//! * [`Scene::render`]: draws the scene's objects at a chosen time through
//!   the pipeline. The renderer never sees TOML.
//!
//! The format is documented key by key in `docs/scene-format.md`.

pub mod animation;
pub mod format;
mod resolve;
pub mod source;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec3, Mat3, Mat4, Vec3, Vec4};

pub use animation::{Interpolation, Track};

use crate::error::{Error, Result};
use crate::light::{Light, LightModel, Lighting, Material};
use crate::pipeline::{
    Blend, BlendFactor, Clear, CompareFunc, DrawState, FragmentView, Frame, PolygonOffset,
    Primitive, Renderer, ShadowTest, StencilOp, StencilState, Target, TexEnv, TexEnvMode, TexGen,
    TexGenMode, TextureUnit, Vertex, Viewport,
};
use crate::shadow::ShadowMap;
use crate::texture::{SamplerParams, TexImage, Texture, TextureKind};
use crate::transform;

/// A scene ready to render.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The file it came from.
    pub file: PathBuf,
    /// Output width and height in pixels.
    pub size: (u32, u32),
    pub background: Vec4,
    pub camera: Camera,
    pub light_model: LightModel,
    pub lights: Vec<SceneLight>,
    pub objects: Vec<Object>,
    /// Frames per second, to turn a time into a frame number.
    pub fps: f64,
    /// A cube map drawn behind everything.
    pub skybox: Option<SceneTexture>,
    /// The cube maps rendered from the scene, in the order they are made.
    pub dynamic: Vec<SceneTexture>,
    pub planar_shadows: Vec<PlanarShadow>,
}

/// The camera: a projection and a view transform.
#[derive(Clone, Debug)]
pub struct Camera {
    pub projection: Projection,
    /// Applied in order after the projection (`gluLookAt`, then the ops).
    pub view: Vec<Op>,
}

/// A projection as one of GL's or GLU's calls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// GL's initial projection matrix.
    Identity,
    /// `gluPerspective`; `aspect: None` is the output's width/height.
    Perspective {
        fovy: f64,
        aspect: Option<f64>,
        near: f64,
        far: f64,
    },
    /// `glFrustum(left, right, bottom, top, near, far)`.
    Frustum([f64; 6]),
    /// `glOrtho(left, right, bottom, top, near, far)`.
    Ortho([f64; 6]),
}

/// One modelview operation, possibly animated: by a rate (its value at
/// frame `f` is its initial value plus `f` times the rate) or by keyframes.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    Translate {
        by: DVec3,
        velocity: DVec3,
    },
    Rotate {
        degrees: f64,
        axis: DVec3,
        speed: f64,
    },
    Scale(DVec3),
    Matrix(Mat4),
    LookAt {
        eye: Track<DVec3>,
        center: Track<DVec3>,
        up: DVec3,
    },
    /// A translation by a keyframed vector.
    TranslateKeys(Track<DVec3>),
    /// A rotation by keyframed degrees about a fixed axis.
    RotateKeys {
        degrees: Track<f64>,
        axis: DVec3,
    },
    /// A scaling by keyframed factors.
    ScaleKeys(Track<DVec3>),
}

impl Op {
    /// The operation's matrix at frame `frame`.
    pub fn matrix(&self, frame: f64) -> Result<Mat4> {
        Ok(match *self {
            Op::Translate { by, velocity } => {
                transform::translation((by + velocity * frame).into())
            }
            Op::Rotate {
                degrees,
                axis,
                speed,
            } => transform::rotation(degrees + speed * frame, axis.into()),
            Op::Scale(s) => transform::scaling(s.into()),
            Op::Matrix(m) => m,
            Op::LookAt {
                ref eye,
                ref center,
                up,
            } => transform::look_at(eye.at(frame).into(), center.at(frame).into(), up.into())?,
            Op::TranslateKeys(ref t) => transform::translation(t.at(frame).into()),
            Op::RotateKeys { ref degrees, axis } => {
                transform::rotation(degrees.at(frame), axis.into())
            }
            Op::ScaleKeys(ref t) => transform::scaling(t.at(frame).into()),
        })
    }
}

/// The product of `ops` in order, GL style (`M ← M · Op` for each).
pub fn compose(ops: &[Op], frame: f64) -> Result<Mat4> {
    ops.iter()
        .try_fold(Mat4::IDENTITY, |m, op| Ok(m * op.matrix(frame)?))
}

/// `m`, unless an animation rate or a huge value made it non-finite; `what`
/// names it in the error (made only then: draws call this every frame).
fn finite<S: std::fmt::Display>(m: Mat4, what: impl FnOnce() -> S) -> Result<Mat4> {
    if m.is_finite() {
        Ok(m)
    } else {
        Err(Error::Parameter(format!(
            "{} is not finite at this frame: a value or rate is too large",
            what()
        )))
    }
}

/// Which coordinates a light's position is given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightSpace {
    /// World coordinates: transformed by the camera's view, as a
    /// `glLightfv(GL_POSITION)` after `gluLookAt`.
    World,
    /// Eye coordinates: the light moves with the camera.
    Eye,
}

/// A light with the coordinates its position is in.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneLight {
    pub light: Light,
    pub space: LightSpace,
    /// Its shadow buffer, if it casts shadows that way.
    pub shadow: Option<ShadowSpec>,
    /// Moves its position and spot direction within its space, possibly
    /// animated: the modelview current when GL's `glLightfv` is called.
    pub transform: Vec<Op>,
}

impl SceneLight {
    /// The light at frame `frame`, moved by its transform, still in its
    /// own space.
    pub fn at(&self, frame: f64) -> Result<Light> {
        let mut light = self.light;
        if !self.transform.is_empty() {
            let m = finite(compose(&self.transform, frame)?, || "a light's transform")?;
            light.position = m * light.position;
            light.spot_direction = m.transform_vector3(light.spot_direction);
        }
        Ok(light)
    }
}

/// How a light's shadow buffer is made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowSpec {
    /// The buffer's side in texels.
    pub size: u32,
    pub kind: ShadowKind,
    /// Depth bias while rendering the buffer: `glPolygonOffset(factor,
    /// units)`, slope-scaled and constant (GL 1.5 §3.5.5).
    pub bias: PolygonOffset,
    /// k x k percentage-closer filtering; 1 is one sample.
    pub pcf: u32,
    /// Overrides of the fitted view: field of view, near and far planes,
    /// the point it looks at and its up direction.
    pub fovy: Option<f64>,
    pub near: Option<f64>,
    pub far: Option<f64>,
    pub center: Option<Vec3>,
    pub up: Option<Vec3>,
}

/// The view of a shadow buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadowKind {
    /// Orthographic for directional lights, perspective for spots, six
    /// faces for other point lights.
    Auto,
    Perspective,
    Ortho,
    Cube,
}

/// A shadow projected onto a plane (digest §12).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarShadow {
    /// Index into the scene's lights.
    pub light: usize,
    /// Index of the object the shadow falls on.
    pub receiver: usize,
    /// Indices of the objects that cast it.
    pub casters: Vec<usize>,
    /// The plane, world coordinates.
    pub point: DVec3,
    pub normal: DVec3,
    /// Drawn in this colour instead of redrawing the receiver with ambient
    /// light only.
    pub color: Option<Vec4>,
    /// The projected faces' polygon offset (against z-fighting).
    pub offset: PolygonOffset,
}

/// An object: a transform, its fixed-function state, and its draws.
#[derive(Clone, Debug)]
pub struct Object {
    pub name: Option<String>,
    pub transform: Vec<Op>,
    /// The state of its draws, without matrices, viewport and texture.
    pub state: DrawState,
    pub lit: bool,
    pub cast_shadows: bool,
    pub receive_shadows: bool,
    /// The texture environment of its textured draws (unit 0).
    pub env: TexEnv,
    /// Unit 0's texgen and texture matrix.
    pub unit0: UnitSetup,
    /// Units 1, 2, 3.
    pub units: Vec<ExtraUnit>,
    pub front: Material,
    pub back: Material,
    pub draws: Vec<ObjectDraw>,
}

/// A texture with the parameters it is sampled with.
#[derive(Clone, Debug)]
pub struct SceneTexture {
    pub name: String,
    pub texture: Arc<Texture>,
    pub sampler: SamplerParams,
    /// Cube maps: filter across face edges.
    pub seamless: bool,
    /// A cube map rendered from the scene at each frame (`texture` is then
    /// a black stand-in).
    pub dynamic: Option<DynamicCube>,
}

/// A cube map rendered from a point of the scene (digest §10).
#[derive(Clone, Debug, PartialEq)]
pub struct DynamicCube {
    pub at: Vec3,
    pub size: u32,
    /// Objects not drawn into it (by name): the mirror itself.
    pub hide: Vec<String>,
    pub near: f64,
    pub far: f64,
    pub mipmaps: bool,
    /// A chrome blur (degrees, face size) applied after rendering.
    pub blur: Option<(f32, u32)>,
}

/// Which coordinates a texgen's reflection, normal and eye-linear planes
/// are in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexSpace {
    /// The scene's world: reflection and normal vectors turned back from eye
    /// space by the camera's rotation (so an environment stays put when the
    /// camera turns), and for cube maps looked up in the maps' left-handed
    /// cube space, z mirrored, so that a photographed map shows un-mirrored;
    /// eye-linear planes given in world coordinates.
    World,
    /// GL's own: eye coordinates, no change (the reference scenes').
    Eye,
}

/// A texture unit's coordinate generation and matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitSetup {
    pub texgen: TexGen,
    pub space: TexSpace,
    /// The texture matrix, applied after texgen and the space's turn.
    pub matrix: Vec<Op>,
}

impl Default for UnitSetup {
    fn default() -> Self {
        UnitSetup {
            texgen: TexGen::default(),
            space: TexSpace::World,
            matrix: Vec::new(),
        }
    }
}

/// A texture unit beyond an object's first.
#[derive(Clone, Debug)]
pub struct ExtraUnit {
    pub texture: SceneTexture,
    pub env: TexEnv,
    pub setup: UnitSetup,
}

/// One `glBegin`/`glEnd` block of an object.
#[derive(Clone, Debug)]
pub struct ObjectDraw {
    pub primitive: Primitive,
    pub texture: Option<SceneTexture>,
    /// A material of its own (from a model file), instead of the object's.
    pub material: Option<Material>,
    /// Shared with the frames that draw it, which copy none of it.
    pub vertices: Arc<[Vertex]>,
}

/// The shadow test at one point ([`Scene::shadow_probe`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowProbe {
    /// Where the point is in the camera's picture: window pixels, x right,
    /// y down.
    pub pixel: (f32, f32),
    /// [i][j]: the column and row (counted from the top, as the buffer's
    /// picture shows it) of the buffer texel the point reads.
    pub texel: (u32, u32),
    /// D: the point's pseudo-depth seen from the light (window depth in
    /// the light's view).
    pub depth: f32,
    /// d[i][j]: the depth the buffer holds there.
    pub stored: f32,
}

impl ShadowProbe {
    /// The lecture's test: in shadow where d[i][j] < D (baft's buffers
    /// hold depths pushed back by the polygon offset, so a lit surface
    /// passes).
    pub fn in_shadow(&self) -> bool {
        self.stored < self.depth
    }
}

/// How to render a scene: the size (or the scene's own), when, and what an
/// interactive viewer changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    pub size: Option<(u32, u32)>,
    /// The frame (fractional frames interpolate the rates).
    pub frame: f64,
    /// Extra rotations in degrees about the world's x and y axes, applied to
    /// every object (the lecture's xAngle and yAngle turned by its keys).
    pub spin: [f64; 2],
    /// 1 is the camera's own view; 2 halves its field of view (or extent).
    pub zoom: f64,
    /// Filters, wrap mode and environment forced on the objects' textures.
    pub textures: TextureOverride,
    /// A learning view of the camera's picture (not of shadow buffers or
    /// rendered cube maps, which stay as they are).
    pub view: Option<FragmentView>,
    /// The `tiles` view over the picture (`Frame::show_tiles`).
    pub tiles: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            size: None,
            frame: 0.0,
            spin: [0.0; 2],
            zoom: 1.0,
            textures: TextureOverride::default(),
            view: None,
            tiles: false,
        }
    }
}

/// A texture filter as a viewer cycles through them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilterChoice {
    Nearest,
    Linear,
    /// LINEAR magnification, LINEAR_MIPMAP_LINEAR minification (the texture
    /// must have mip levels: see [`Scene::ensure_mipmaps`]).
    Trilinear,
}

/// State forced on every object's textures (unit 0's environment only).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TextureOverride {
    pub filter: Option<FilterChoice>,
    pub wrap: Option<crate::texture::Wrap>,
    pub env: Option<TexEnvMode>,
}

impl Scene {
    /// Reads and resolves the scene file at `path`.
    pub fn load(path: &Path) -> Result<Scene> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Scene::from_str(&text, path)
    }

    /// Resolves scene text `text` as if read from `path` (relative paths in
    /// it are resolved against `path`'s directory).
    pub fn from_str(text: &str, path: &Path) -> Result<Scene> {
        resolve::resolve(text, path)
    }

    /// Turns a time in seconds into a frame number at the scene's rate.
    pub fn frame_at(&self, seconds: f64) -> f64 {
        seconds * self.fps
    }

    /// The camera's projection for a `width`x`height` image, zoomed.
    fn projection(&self, width: u32, height: u32, zoom: f64) -> Result<Mat4> {
        let zoom = if zoom > 0.0 && zoom.is_finite() {
            zoom
        } else {
            1.0
        };
        let shrink = |b: [f64; 6]| {
            let [l, r, bo, t, n, f] = b;
            let (cx, cy) = ((l + r) / 2.0, (bo + t) / 2.0);
            [
                cx + (l - cx) / zoom,
                cx + (r - cx) / zoom,
                cy + (bo - cy) / zoom,
                cy + (t - cy) / zoom,
                n,
                f,
            ]
        };
        Ok(match self.camera.projection {
            Projection::Identity => Mat4::IDENTITY,
            Projection::Perspective {
                fovy,
                aspect,
                near,
                far,
            } => transform::perspective(
                (2.0 * ((fovy / 2.0).to_radians().tan() / zoom).atan()).to_degrees(),
                aspect.unwrap_or(f64::from(width) / f64::from(height)),
                near,
                far,
            )?,
            Projection::Frustum(b) => {
                let [l, r, bo, t, n, fa] = shrink(b);
                transform::frustum(l, r, bo, t, n, fa)?
            }
            Projection::Ortho(b) => {
                let [l, r, bo, t, n, fa] = shrink(b);
                transform::ortho(l, r, bo, t, n, fa)?
            }
        })
    }

    /// The camera's near and far distances, for a perspective camera.
    fn near_far(&self) -> Option<(f64, f64)> {
        match self.camera.projection {
            Projection::Perspective { near, far, .. } => Some((near, far)),
            Projection::Frustum([.., n, f]) => Some((n, f)),
            _ => None,
        }
    }

    /// Draws the scene at `options` into a new frame, first rendering the
    /// cube maps and shadow buffers it renders from itself; returns the
    /// frame and a target of its size to render it into.
    pub fn frame(&self, options: &RenderOptions, renderer: &Renderer) -> Result<(Frame, Target)> {
        let (width, height) = options.size.unwrap_or(self.size);
        let mut frame = Frame::new(width, height)?;
        self.record(options, renderer, &mut frame)?;
        Ok((frame, Target::new(width, height)?))
    }

    /// Records the scene at `options` into `frame` (emptied first): the
    /// clear to the background, then every draw. The cube maps and shadow
    /// buffers it needs are rendered with `renderer` on the way.
    pub fn record(
        &self,
        options: &RenderOptions,
        renderer: &Renderer,
        frame: &mut Frame,
    ) -> Result<()> {
        let (width, height) = options.size.unwrap_or(self.size);
        frame.reset(width, height)?;
        frame.show_tiles(options.tiles);
        let dynamic = self.dynamic_maps(options.frame, renderer)?;
        let background = options.view.and_then(FragmentView::clear_color);
        frame.clear(Clear::color_and_depth(
            background.unwrap_or(self.background),
            1.0,
        ));
        let buffers = self.shadow_buffers(options.frame, renderer)?;
        let view = View {
            projection: self.projection(width, height, options.zoom)?,
            view: finite(
                compose(&self.camera.view, options.frame)?,
                || "the camera's view",
            )?,
            near_far: self.near_far(),
            width,
            height,
            frame: options.frame,
            hidden: &[],
            buffers: &buffers,
            with_shadows: true,
            spin: options.spin,
            textures: options.textures,
            fragment_view: options.view,
        };
        self.draw_view(frame, &view, &dynamic)
    }

    /// Renders the scene at `options` into `target`, recording into
    /// `frame`: frame after frame, the two keep their memory (a target of
    /// another size is replaced).
    pub fn render_into(
        &self,
        options: &RenderOptions,
        renderer: &Renderer,
        frame: &mut Frame,
        target: &mut Target,
    ) -> Result<()> {
        self.record(options, renderer, frame)?;
        if (target.width(), target.height()) != (frame.width(), frame.height()) {
            *target = Target::new(frame.width(), frame.height())?;
        }
        renderer.render(frame, target)
    }

    /// Gives every 2-D texture of the scene's objects that has one level a
    /// box-filtered mip chain, so a viewer can switch them to a mipmap
    /// filter. (Textures shared between objects stay shared.)
    pub fn ensure_mipmaps(&mut self) {
        let mut done: HashMap<*const Texture, Arc<Texture>> = HashMap::new();
        let mut fix = |t: &mut SceneTexture| {
            if t.texture.kind() == TextureKind::TwoD && t.texture.levels().len() == 1 {
                let key = Arc::as_ptr(&t.texture);
                let full = done
                    .entry(key)
                    .or_insert_with(|| Arc::new((*t.texture).clone().with_box_mipmaps()))
                    .clone();
                t.texture = full;
            }
        };
        for object in &mut self.objects {
            for draw in &mut object.draws {
                if let Some(t) = &mut draw.texture {
                    fix(t);
                }
            }
            for unit in &mut object.units {
                fix(&mut unit.texture);
            }
        }
    }

    /// Renders the scene at `options` with `renderer`.
    pub fn render(&self, options: &RenderOptions, renderer: &Renderer) -> Result<Target> {
        let (frame, mut target) = self.frame(options, renderer)?;
        renderer.render(&frame, &mut target)?;
        Ok(target)
    }

    /// The six faces of the scene seen from `at`, in [`CubeFace::ALL`]
    /// order, as a cube map's faces (digest §10): each a 90° view, rows top
    /// first as the face files are stored, in the cube maps' left-handed
    /// space (see [`TexSpace::World`]). Objects named in `hide` are left
    /// out.
    #[allow(clippy::too_many_arguments)]
    pub fn render_cube(
        &self,
        at: Vec3,
        size: u32,
        (near, far): (f64, f64),
        hide: &[String],
        frame: f64,
        renderer: &Renderer,
    ) -> Result<[TexImage; 6]> {
        self.render_cube_with(
            at,
            size,
            (near, far),
            hide,
            frame,
            renderer,
            &HashMap::new(),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn render_cube_with(
        &self,
        at: Vec3,
        size: u32,
        (near, far): (f64, f64),
        hide: &[String],
        frame: f64,
        renderer: &Renderer,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<[TexImage; 6]> {
        let hidden: Vec<usize> = self
            .objects
            .iter()
            .enumerate()
            .filter(|(_, o)| o.name.as_ref().is_some_and(|n| hide.contains(n)))
            .map(|(i, _)| i)
            .collect();
        let projection = transform::perspective(90.0, 1.0, near, far)?;
        let face = |k: usize| -> Result<TexImage> {
            let (forward, up) = CUBE_CAMERAS[k];
            // Into the world: z mirrored (cube space is left-handed), and the
            // camera's up reversed so the image is stored top row first.
            let (forward, up) = (CUBE_SPACE * forward, -(CUBE_SPACE * up));
            let eye = at.as_dvec3();
            let view = transform::look_at(
                eye.into(),
                (eye + forward.as_dvec3()).into(),
                up.as_dvec3().into(),
            )?;
            let mut target = Target::new(size, size)?;
            let mut f = Frame::new(size, size)?;
            f.clear(Clear::color_and_depth(self.background, 1.0));
            let v = View {
                projection,
                view,
                near_far: Some((near, far)),
                width: size,
                height: size,
                frame,
                hidden: &hidden,
                buffers: &[],
                with_shadows: false,
                spin: [0.0; 2],
                textures: TextureOverride::default(),
                fragment_view: None,
            };
            self.draw_view(&mut f, &v, dynamic)?;
            renderer.render(&f, &mut target)?;
            TexImage::new(size, size, target.pixels().to_vec())
        };
        Ok([face(0)?, face(1)?, face(2)?, face(3)?, face(4)?, face(5)?])
    }

    /// Renders every cube map the scene renders from itself, in order (a
    /// later map may show an earlier one; an earlier shows none).
    fn dynamic_maps(
        &self,
        frame: f64,
        renderer: &Renderer,
    ) -> Result<HashMap<String, Arc<Texture>>> {
        let mut maps = HashMap::new();
        for t in &self.dynamic {
            let Some(d) = &t.dynamic else { continue };
            let faces = self.render_cube_with(
                d.at,
                d.size,
                (d.near, d.far),
                &d.hide,
                frame,
                renderer,
                &maps,
            )?;
            let mut texture = Texture::cube(t.texture.format(), faces)?;
            if let Some((angle, size)) = d.blur {
                texture = crate::texture::cubemap::blurred(&texture, angle, size)?;
            }
            if d.mipmaps {
                texture = texture.with_box_mipmaps();
            }
            maps.insert(t.name.clone(), Arc::new(texture));
        }
        Ok(maps)
    }

    /// The lights at frame `frame` in eye coordinates of `view` (world-space
    /// lights turned and moved by it, as `glLightfv` after `gluLookAt`).
    fn eye_lights(&self, view: Mat4, frame: f64) -> Result<Vec<Light>> {
        self.lights
            .iter()
            .map(|l| {
                let mut light = l.at(frame)?;
                if l.space == LightSpace::World {
                    light.position = view * light.position;
                    light.spot_direction = view.transform_vector3(light.spot_direction);
                }
                Ok(light)
            })
            .collect()
    }

    /// Draws the skybox and every object not hidden, as `v` sees them; with
    /// shadows, in the lecture's passes (digest §12): everything lit by the
    /// unshadowed lights and the shadowed lights' ambient part; for each
    /// projected shadow, the receiver again with ambient light only where
    /// the casters' projections fall; for each shadow buffer, its light's
    /// diffuse and specular light added where the buffer says the light
    /// sees the fragment.
    fn draw_view(
        &self,
        frame: &mut Frame,
        v: &View<'_>,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<()> {
        if let Some(sky) = &self.skybox
            && let Some(unit) = self.unit(
                sky,
                TexEnv {
                    mode: TexEnvMode::Replace,
                    ..TexEnv::default()
                },
                &UnitSetup::default(),
                v,
                dynamic,
            )?
        {
            draw_skybox(frame, unit, v);
        }
        let lights = self.eye_lights(v.view, v.frame)?;
        let shadowed: Vec<usize> = v.buffers.iter().map(|b| b.light).collect();
        let dark = |keep: &[usize]| -> Vec<Light> {
            // Lights in `keep` lose their diffuse and specular light.
            lights
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let mut l = *l;
                    if keep.contains(&i) {
                        l.diffuse = Vec4::new(0.0, 0.0, 0.0, 1.0);
                        l.specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
                    }
                    l
                })
                .collect()
        };
        let base_lights = dark(&shadowed);
        for (i, object) in self.objects.iter().enumerate() {
            if v.hidden.contains(&i) {
                continue;
            }
            let mut pass = Pass::normal(if object.receive_shadows {
                &base_lights
            } else {
                &lights
            });
            // Receivers of projected shadows mark their pixels in the stencil.
            let marks: u8 = self
                .planar_shadows
                .iter()
                .enumerate()
                .filter(|(_, p)| p.receiver == i)
                .map(|(k, _)| plane_bit(k))
                .fold(0, |a, b| a | b);
            if marks != 0 && v.with_shadows {
                pass.stencil = Some(StencilState {
                    func: CompareFunc::Always,
                    reference: marks,
                    mask: 0xff,
                    fail: StencilOp::Keep,
                    depth_fail: StencilOp::Keep,
                    pass: StencilOp::Replace,
                    write_mask: marks,
                });
            }
            self.draw_object(frame, v, object, &pass, dynamic)?;
        }
        if !v.with_shadows {
            return Ok(());
        }
        for (k, ps) in self.planar_shadows.iter().enumerate() {
            self.draw_planar_shadow(frame, v, k, ps, &lights, &dark, dynamic)?;
        }
        for buffer in v.buffers {
            // Only this light's diffuse and specular light, nothing else.
            let only: Vec<Light> = lights
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let mut l = *l;
                    l.ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
                    if i != buffer.light {
                        l.diffuse = l.ambient;
                        l.specular = l.ambient;
                    }
                    l
                })
                .collect();
            let test = ShadowTest {
                map: buffer.map.clone(),
                matrix: buffer.world_to_map * v.view.inverse(),
                pcf: buffer.pcf,
            };
            for (i, object) in self.objects.iter().enumerate() {
                if v.hidden.contains(&i) || !object.receive_shadows || !object.lit {
                    continue;
                }
                let mut pass = Pass::normal(&only);
                pass.additive = true;
                pass.shadows = vec![test.clone()];
                self.draw_object(frame, v, object, &pass, dynamic)?;
            }
        }
        Ok(())
    }

    /// A projected shadow (digest §12): the casters' faces projected onto the
    /// plane from the light mark the receiver's pixels (each once, through
    /// the stencil, so overlaps do not darken twice), then the receiver is
    /// drawn again there with that light's ambient part only — or the
    /// projections are drawn in a constant colour.
    #[allow(clippy::too_many_arguments)]
    fn draw_planar_shadow(
        &self,
        frame: &mut Frame,
        v: &View<'_>,
        k: usize,
        ps: &PlanarShadow,
        lights: &[Light],
        dark: &dyn Fn(&[usize]) -> Vec<Light>,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<()> {
        let (plane, shadow) = (plane_bit(k), shadow_bit(k));
        let light = self.lights[ps.light].at(v.frame)?;
        let matrix = crate::shadow::planar_shadow(light.position.as_dvec4(), ps.point, ps.normal)?;
        for &c in &ps.casters {
            if v.hidden.contains(&c) {
                continue;
            }
            let mut pass = Pass::normal(lights);
            pass.premultiply = Some(matrix);
            pass.depth_func = Some(CompareFunc::Less);
            pass.offset = Some(ps.offset);
            pass.stencil = Some(StencilState {
                // Where the plane is, and not yet shadowed: set the shadow bit.
                func: CompareFunc::Equal,
                reference: plane,
                mask: plane | shadow,
                fail: StencilOp::Keep,
                depth_fail: StencilOp::Keep,
                pass: StencilOp::Invert,
                write_mask: shadow,
            });
            match ps.color {
                Some(color) => pass.flat_color = Some(color),
                None => pass.mask_only = true,
            }
            self.draw_object(frame, v, &self.objects[c], &pass, dynamic)?;
        }
        if ps.color.is_none() {
            let ambient = dark(&[ps.light]);
            let mut pass = Pass::normal(&ambient);
            pass.depth_func = Some(CompareFunc::Lequal);
            pass.stencil = Some(
                StencilState::test(CompareFunc::Equal, shadow | plane).with_mask(shadow | plane),
            );
            self.draw_object(frame, v, &self.objects[ps.receiver], &pass, dynamic)?;
        }
        Ok(())
    }

    /// Draws one object's blocks with the overrides of `pass`.
    fn draw_object(
        &self,
        frame: &mut Frame,
        v: &View<'_>,
        object: &Object,
        pass: &Pass<'_>,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<()> {
        let mut state = object.state.clone();
        state.projection = v.projection;
        let what = || match &object.name {
            Some(name) => format!("object `{name}`'s transform"),
            None => "an object's transform".to_string(),
        };
        let mut model = compose(&object.transform, v.frame)?;
        if v.spin != [0.0; 2] {
            model = transform::rotation(v.spin[0], [1.0, 0.0, 0.0])
                * transform::rotation(v.spin[1], [0.0, 1.0, 0.0])
                * model;
        }
        let world = pass.premultiply.map_or(model, |m| m * model);
        state.modelview = finite(v.view * world, what)?;
        state.viewport = Viewport::full(v.width, v.height);
        state.stencil = pass.stencil;
        state.shadows.clone_from(&pass.shadows);
        if let Some(func) = pass.depth_func {
            state.depth.func = func;
        }
        if let Some(offset) = pass.offset {
            state.polygon_offset = Some(offset);
        }
        if pass.additive {
            // Added onto what the base pass drew, at the same depths.
            state.depth.func = CompareFunc::Lequal;
            state.depth.write = false;
            state.blend = Some(Blend {
                src: BlendFactor::One,
                dst: BlendFactor::One,
                color: Vec4::ZERO,
            });
        }
        let plain = pass.mask_only || pass.flat_color.is_some() || pass.depth_only;
        if plain {
            state.lighting = None;
            state.textures.clear();
            state.depth.write = pass.depth_only;
            if pass.mask_only || pass.depth_only {
                state.color_mask = [false; 4];
            }
        }
        let mut extra = Vec::with_capacity(object.units.len());
        if !plain {
            for u in &object.units {
                if let Some(unit) = self.unit(&u.texture, u.env, &u.setup, v, dynamic)? {
                    extra.push(unit);
                }
            }
        }
        let mut model_lighting = self.light_model;
        if pass.additive {
            model_lighting.ambient = Vec4::new(0.0, 0.0, 0.0, 1.0);
        }
        for draw in &object.draws {
            if !plain {
                let mut front = draw.material.unwrap_or(object.front);
                let mut back = draw.material.unwrap_or(object.back);
                if pass.additive {
                    front.emission = Vec4::new(0.0, 0.0, 0.0, 1.0);
                    back.emission = front.emission;
                }
                state.lighting = object.lit.then(|| Lighting {
                    lights: pass.lights.to_vec(),
                    model: model_lighting,
                    front,
                    back,
                });
                state.textures.clear();
                let mut env = object.env;
                if let Some(mode) = v.textures.env {
                    env.mode = mode;
                }
                if let Some(t) = &draw.texture
                    && let Some(unit) = self.unit(t, env, &object.unit0, v, dynamic)?
                {
                    state.textures.push(unit);
                }
                state.textures.extend(extra.iter().cloned());
            }
            state.view = v.fragment_view;
            match pass.flat_color {
                Some(color) => {
                    let vertices: Vec<Vertex> =
                        draw.vertices.iter().map(|x| x.color(color)).collect();
                    frame.draw(&state, draw.primitive, &vertices);
                }
                None => frame.draw_shared(&state, draw.primitive, &draw.vertices),
            }
        }
        Ok(())
    }

    /// The depth buffers of the shadowed lights at frame `frame`, seen by
    /// nothing yet (their maps and world-to-map matrices).
    fn shadow_buffers(&self, frame: f64, renderer: &Renderer) -> Result<Vec<ShadowBuffer>> {
        let mut out = Vec::new();
        for (i, light) in self.lights.iter().enumerate() {
            let Some(spec) = &light.shadow else { continue };
            out.push(self.shadow_buffer(i, light, spec, frame, renderer)?);
        }
        Ok(out)
    }

    /// Renders one light's shadow buffer.
    fn shadow_buffer(
        &self,
        index: usize,
        light: &SceneLight,
        spec: &ShadowSpec,
        frame: f64,
        renderer: &Renderer,
    ) -> Result<ShadowBuffer> {
        // Shadow buffers are made in world coordinates: an eye-space light
        // is taken back through this frame's camera.
        let camera = compose(&self.camera.view, frame)?;
        let world_light = match light.space {
            LightSpace::World => light.at(frame)?,
            LightSpace::Eye => {
                let mut l = light.at(frame)?;
                let inv = camera.inverse();
                l.position = inv * l.position;
                l.spot_direction = inv.transform_vector3(l.spot_direction);
                l
            }
        };
        let (centre, radius) = self.caster_bounds(frame)?;
        let hidden: Vec<usize> = self
            .objects
            .iter()
            .enumerate()
            .filter(|(_, o)| !o.cast_shadows)
            .map(|(i, _)| i)
            .collect();
        let depth_pass = |projection: Mat4, view: Mat4, size: u32| -> Result<Vec<f32>> {
            let mut target = Target::new(size, size)?;
            target.clear_depth(1.0);
            let mut f = Frame::new(size, size)?;
            let v = View {
                projection,
                view,
                near_far: None,
                width: size,
                height: size,
                frame,
                hidden: &hidden,
                buffers: &[],
                with_shadows: false,
                spin: [0.0; 2],
                textures: TextureOverride::default(),
                fragment_view: None,
            };
            let pass = Pass {
                depth_only: true,
                offset: Some(spec.bias),
                ..Pass::normal(&[])
            };
            for (i, object) in self.objects.iter().enumerate() {
                if !hidden.contains(&i) {
                    self.draw_object(&mut f, &v, object, &pass, &HashMap::new())?;
                }
            }
            renderer.render(&f, &mut target)?;
            Ok(target.depths().to_vec())
        };
        let p = world_light.position;
        let kind = match spec.kind {
            ShadowKind::Auto if p.w == 0.0 => ShadowKind::Ortho,
            ShadowKind::Auto if world_light.spot_cutoff < 90.0 => ShadowKind::Perspective,
            ShadowKind::Auto => ShadowKind::Cube,
            k => k,
        };
        let (map, world_to_map) = match kind {
            ShadowKind::Cube => {
                let at = p.truncate() / p.w;
                let far = spec
                    .far
                    .unwrap_or((at - centre).length() as f64 + radius as f64 * 1.01 + 0.01);
                let near = spec.near.unwrap_or((far / 1000.0).max(0.01));
                let projection = transform::perspective(90.0, 1.0, near, far)?;
                let mut faces = Vec::with_capacity(6);
                for (forward, up) in CUBE_CAMERAS {
                    let (forward, up) = (CUBE_SPACE * forward, -(CUBE_SPACE * up));
                    let eye = at.as_dvec3();
                    let view = transform::look_at(
                        eye.into(),
                        (eye + forward.as_dvec3()).into(),
                        up.as_dvec3().into(),
                    )?;
                    faces.push(depth_pass(projection, view, spec.size)?);
                }
                let map = ShadowMap::Cube {
                    size: spec.size,
                    faces,
                    near: near as f32,
                    far: far as f32,
                };
                (
                    map,
                    Mat4::from_mat3(CUBE_SPACE) * Mat4::from_translation(-at),
                )
            }
            ShadowKind::Perspective | ShadowKind::Ortho | ShadowKind::Auto => {
                let directional = p.w == 0.0;
                let at = if directional {
                    Vec3::ZERO
                } else {
                    p.truncate() / p.w
                };
                let towards =
                    spec.center
                        .unwrap_or(if !directional && world_light.spot_cutoff < 90.0 {
                            at + world_light.spot_direction
                        } else {
                            centre
                        });
                let dir = if directional {
                    -p.truncate().normalize_or_zero()
                } else {
                    (towards - at).normalize_or_zero()
                };
                let eye = if directional {
                    centre - dir * (radius * 2.0 + 1.0)
                } else {
                    at
                };
                let up = spec.up.unwrap_or(if dir.cross(Vec3::Y).length() < 1e-3 {
                    Vec3::Z
                } else {
                    Vec3::Y
                });
                let view = transform::look_at(
                    eye.as_dvec3().into(),
                    (eye + dir).as_dvec3().into(),
                    up.as_dvec3().into(),
                )?;
                let dist = (centre - eye).length() as f64;
                let projection = if kind == ShadowKind::Ortho {
                    let r = f64::from(radius) * 1.01 + 1e-3;
                    let near = spec.near.unwrap_or((dist - r).max(1e-3));
                    let far = spec.far.unwrap_or(dist + r);
                    transform::ortho(-r, r, -r, r, near, far)?
                } else {
                    let fovy = spec.fovy.unwrap_or(if world_light.spot_cutoff < 90.0 {
                        (2.0 * f64::from(world_light.spot_cutoff) + 2.0).min(170.0)
                    } else {
                        (2.0 * (f64::from(radius) / dist.max(1e-6))
                            .clamp(0.0, 0.99)
                            .asin()
                            .to_degrees()
                            + 2.0)
                            .min(170.0)
                    });
                    let far = spec.far.unwrap_or(dist + f64::from(radius) * 1.01 + 0.01);
                    let near = spec
                        .near
                        .unwrap_or(((dist - f64::from(radius)) * 0.9).max(far / 1000.0));
                    transform::perspective(fovy, 1.0, near, far)?
                };
                let depth = depth_pass(projection, view, spec.size)?;
                let map = ShadowMap::Planar {
                    width: spec.size,
                    height: spec.size,
                    depth,
                };
                (map, crate::shadow::bias_matrix() * projection * view)
            }
        };
        Ok(ShadowBuffer {
            light: index,
            map: Arc::new(map),
            world_to_map,
            pcf: spec.pcf,
        })
    }

    /// A sphere around every object that casts or receives shadows, in world
    /// coordinates at frame `frame`.
    fn caster_bounds(&self, frame: f64) -> Result<(Vec3, f32)> {
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for object in &self.objects {
            let m = compose(&object.transform, frame)?;
            for d in &object.draws {
                for vx in d.vertices.iter() {
                    let p = m * vx.position;
                    if p.w != 0.0 {
                        let p = p.truncate() / p.w;
                        lo = lo.min(p);
                        hi = hi.max(p);
                    }
                }
            }
        }
        if !lo.is_finite() || !hi.is_finite() {
            return Ok((Vec3::ZERO, 1.0));
        }
        let centre = 0.5 * (lo + hi);
        Ok((centre, (0.5 * (hi - lo).length()).max(1e-3)))
    }

    /// The camera's depth buffer as a grey picture of eye distance: window
    /// depth d turned back into the distance z = n·f / (f − d·(f − n)) of
    /// a perspective camera (near n, far f; an orthographic camera's
    /// depth is linear already), then the nearest surface black, the
    /// farthest light grey and the background white.
    pub fn depth_view(&self, options: &RenderOptions, renderer: &Renderer) -> Result<TexImage> {
        let target = self.render(options, renderer)?;
        let linear: Vec<f32> = target
            .depths()
            .iter()
            .map(|&d| match self.near_far() {
                _ if d >= 1.0 => 1.0,
                Some((n, f)) => {
                    let z = n * f / (f - f64::from(d) * (f - n));
                    ((z - n) / (f - n)) as f32
                }
                None => d,
            })
            .collect();
        let grey = crate::shadow::grey(&linear);
        TexImage::new(
            target.width(),
            target.height(),
            linear.iter().map(|&v| grey(v)).collect(),
        )
    }

    /// The depth buffer of light `light` as a grey picture (linear depth:
    /// near black, far white; a cube map as a horizontal cross).
    pub fn shadow_map_view(
        &self,
        light: usize,
        options: &RenderOptions,
        renderer: &Renderer,
    ) -> Result<TexImage> {
        Ok(self.light_buffer(light, options, renderer)?.map.picture())
    }

    /// What the shadow test of the lecture (digest §12) decides for the
    /// world point `point` under shadowed light `light` (the `light`-th
    /// light with a planar shadow buffer): the buffer's picture (as
    /// [`Scene::shadow_map_view`]) and the [`ShadowProbe`].
    pub fn shadow_probe(
        &self,
        light: usize,
        point: Vec3,
        options: &RenderOptions,
        renderer: &Renderer,
    ) -> Result<(TexImage, ShadowProbe)> {
        let buffer = self.light_buffer(light, options, renderer)?;
        let ShadowMap::Planar {
            width,
            height,
            depth,
        } = &*buffer.map
        else {
            return Err(Error::Parameter(format!(
                "shadow map {light} is a cube map; a probe needs one planar view"
            )));
        };
        let c = buffer.world_to_map * point.extend(1.0);
        let p = c.truncate() / c.w;
        // The texel holding (s, t) = (p.x, p.y), as `ShadowMap::visibility`
        // reads it with one sample; rows counted from the top.
        let (w, h) = (*width as i64, *height as i64);
        let (i, j) = (
            (p.x * w as f32).floor() as i64,
            (p.y * h as f32).floor() as i64,
        );
        if !(c.w > 0.0 && (0..w).contains(&i) && (0..h).contains(&j)) {
            return Err(Error::Parameter(format!(
                "the point {point} is outside the view of shadow map {light}"
            )));
        }
        let row = (h - 1 - j) as u32;
        let stored = depth[(i64::from(row) * w + i) as usize];

        let (width, height) = options.size.unwrap_or(self.size);
        let camera = self.projection(width, height, options.zoom)?
            * compose(&self.camera.view, options.frame)?;
        let e = camera * point.extend(1.0);
        let ndc = e.truncate() / e.w;
        let probe = ShadowProbe {
            pixel: (
                (ndc.x + 1.0) * 0.5 * width as f32,
                (1.0 - ndc.y) * 0.5 * height as f32,
            ),
            texel: (i as u32, row),
            depth: p.z,
            stored,
        };
        Ok((buffer.map.picture(), probe))
    }

    /// The buffer of the `light`-th light with a shadow buffer.
    fn light_buffer(
        &self,
        light: usize,
        options: &RenderOptions,
        renderer: &Renderer,
    ) -> Result<ShadowBuffer> {
        let index = self
            .lights
            .iter()
            .enumerate()
            .filter(|(_, l)| l.shadow.is_some())
            .map(|(i, _)| i)
            .nth(light)
            .ok_or_else(|| {
                Error::Parameter(format!(
                    "the scene has {} lights with shadow buffers, so there is no shadow map {light}",
                    self.lights.iter().filter(|l| l.shadow.is_some()).count()
                ))
            })?;
        let l = &self.lights[index];
        self.shadow_buffer(
            index,
            l,
            l.shadow.as_ref().expect("a shadowed light"),
            options.frame,
            renderer,
        )
    }
    /// A texture unit as the view `v` needs it; `None` for a rendered cube
    /// map not rendered yet (a map seen while making an earlier one).
    fn unit(
        &self,
        t: &SceneTexture,
        env: TexEnv,
        setup: &UnitSetup,
        v: &View<'_>,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<Option<TextureUnit>> {
        let texture = match &t.dynamic {
            None => t.texture.clone(),
            Some(_) => match dynamic.get(&t.name) {
                Some(rendered) => rendered.clone(),
                None => return Ok(None),
            },
        };
        let cube = texture.kind() == TextureKind::Cube;
        let mut sampler = t.sampler;
        let o = v.textures;
        if let Some(filter) = o.filter {
            use crate::texture::{MagFilter, MinFilter};
            (sampler.mag_filter, sampler.min_filter) = match filter {
                FilterChoice::Nearest => (MagFilter::Nearest, MinFilter::Nearest),
                FilterChoice::Linear => (MagFilter::Linear, MinFilter::Linear),
                FilterChoice::Trilinear => (MagFilter::Linear, MinFilter::LinearMipmapLinear),
            };
        }
        if let Some(wrap) = o.wrap
            && !cube
        {
            sampler.wrap_s = wrap;
            sampler.wrap_t = wrap;
        }
        let mut unit = TextureUnit::new(texture, sampler);
        unit.env = env;
        unit.seamless = t.seamless;
        unit.texgen = setup.texgen;
        let mut turn = Mat4::IDENTITY;
        if setup.space == TexSpace::World {
            // Eye-linear planes given in world coordinates: p_eye = p · V⁻¹.
            let inverse_t = v.view.inverse().transpose();
            for plane in &mut unit.texgen.eye_planes {
                *plane = inverse_t * *plane;
            }
            let directional = setup
                .texgen
                .modes
                .iter()
                .flatten()
                .any(|m| matches!(m, TexGenMode::ReflectionMap | TexGenMode::NormalMap));
            if directional {
                // Back from eye space to the world by the camera's rotation.
                turn = Mat4::from_mat3(Mat3::from_mat4(v.view).transpose());
                if cube {
                    turn = Mat4::from_mat3(CUBE_SPACE) * turn;
                }
            }
        }
        unit.matrix = compose(&setup.matrix, v.frame)? * turn;
        Ok(Some(unit))
    }
}

/// World directions to the cube maps' left-handed space: z mirrored.
const CUBE_SPACE: Mat3 = Mat3::from_diagonal(Vec3::new(1.0, 1.0, -1.0));

/// GL's camera for each cube face (forward, up), in cube space: the views
/// whose pictures table 3.20 lays out, with t growing upwards.
const CUBE_CAMERAS: [(Vec3, Vec3); 6] = [
    (Vec3::X, Vec3::NEG_Y),
    (Vec3::NEG_X, Vec3::NEG_Y),
    (Vec3::Y, Vec3::Z),
    (Vec3::NEG_Y, Vec3::NEG_Z),
    (Vec3::Z, Vec3::NEG_Y),
    (Vec3::NEG_Z, Vec3::NEG_Y),
];

/// What one view of the scene draws with.
struct View<'a> {
    projection: Mat4,
    view: Mat4,
    near_far: Option<(f64, f64)>,
    width: u32,
    height: u32,
    frame: f64,
    /// Indices of objects not drawn.
    hidden: &'a [usize],
    /// The shadow buffers this view tests against.
    buffers: &'a [ShadowBuffer],
    /// Whether projected shadows and shadow buffers are drawn.
    with_shadows: bool,
    /// Extra rotations about x and y for every object (degrees).
    spin: [f64; 2],
    textures: TextureOverride,
    /// What the fragments write (`None`: the picture).
    fragment_view: Option<FragmentView>,
}

/// How one pass draws an object: the lights, and what it overrides.
#[derive(Clone)]
struct Pass<'a> {
    lights: &'a [Light],
    stencil: Option<StencilState>,
    shadows: Vec<ShadowTest>,
    depth_func: Option<CompareFunc>,
    offset: Option<PolygonOffset>,
    /// World-space matrix applied before the object's own (a projection
    /// onto a shadow plane).
    premultiply: Option<Mat4>,
    /// Added onto the base pass (ONE, ONE, LEQUAL, no depth writes).
    additive: bool,
    /// No colour, lighting or texture: only the stencil (and depth test).
    mask_only: bool,
    /// No colour, lighting or texture: depth only, written.
    depth_only: bool,
    /// Unlit and untextured, in this colour.
    flat_color: Option<Vec4>,
}

impl<'a> Pass<'a> {
    fn normal(lights: &'a [Light]) -> Self {
        Pass {
            lights,
            stencil: None,
            shadows: Vec::new(),
            depth_func: None,
            offset: None,
            premultiply: None,
            additive: false,
            mask_only: false,
            depth_only: false,
            flat_color: None,
        }
    }
}

/// Projected shadow k's stencil bits: the receiver's pixels, and the
/// shadowed ones (four projected shadows fit in 8 bits).
fn plane_bit(k: usize) -> u8 {
    1 << (2 * k)
}

fn shadow_bit(k: usize) -> u8 {
    2 << (2 * k)
}

/// A light's shadow buffer at one frame.
#[derive(Clone, Debug)]
struct ShadowBuffer {
    light: usize,
    map: Arc<ShadowMap>,
    /// World coordinates to the map's (see `ShadowTest::matrix`).
    world_to_map: Mat4,
    pcf: u32,
}

/// The skybox: a cube around the eye, turned with the camera but never
/// moved, drawn without depth so everything else covers it; its corners'
/// directions, z mirrored into cube space, are its texture coordinates.
fn draw_skybox(frame: &mut Frame, mut unit: TextureUnit, v: &View<'_>) {
    // Between the near and far planes: h > near and h·√3 < far.
    let h = v
        .near_far
        .map_or(0.5, |(n, f)| (n * f / 3f64.sqrt()).sqrt()) as f32;
    let mesh = crate::mesh::shapes::box_mesh(Vec3::splat(h));
    let mut state = DrawState::new(v.width, v.height);
    state.projection = v.projection;
    state.modelview = Mat4::from_mat3(Mat3::from_mat4(v.view));
    state.depth.test = false;
    unit.texgen = TexGen::default();
    unit.matrix = Mat4::IDENTITY;
    state.textures.push(unit);
    for g in 0..mesh.groups.len() {
        let vertices: Vec<Vertex> = mesh
            .vertices(g as u32)
            .into_iter()
            .map(|mut vx| {
                let d = CUBE_SPACE * vx.position.truncate();
                vx.texcoords[0] = d.extend(1.0);
                vx
            })
            .collect();
        frame.draw(&state, Primitive::Triangles, &vertices);
    }
}

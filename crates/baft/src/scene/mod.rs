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

pub mod format;
mod resolve;
pub mod source;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec3, Mat3, Mat4, Vec3, Vec4};

use crate::error::{Error, Result};
use crate::light::{Light, LightModel, Lighting, Material};
use crate::pipeline::{
    DrawState, Frame, Primitive, Renderer, Target, TexEnv, TexEnvMode, TexGen, TexGenMode,
    TextureUnit, Vertex, Viewport,
};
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

/// One modelview operation, possibly animated: its value at frame `f` is
/// its initial value plus `f` times its rate.
#[derive(Clone, Copy, Debug, PartialEq)]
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
        eye: DVec3,
        center: DVec3,
        up: DVec3,
    },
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
            Op::LookAt { eye, center, up } => {
                transform::look_at(eye.into(), center.into(), up.into())?
            }
        })
    }
}

/// The product of `ops` in order, GL style (`M ← M · Op` for each).
pub fn compose(ops: &[Op], frame: f64) -> Result<Mat4> {
    ops.iter()
        .try_fold(Mat4::IDENTITY, |m, op| Ok(m * op.matrix(frame)?))
}

/// `m`, unless an animation rate or a huge value made it non-finite.
fn finite(m: Mat4, what: &str) -> Result<Mat4> {
    if m.is_finite() {
        Ok(m)
    } else {
        Err(Error::Parameter(format!(
            "{what} is not finite at this frame: a value or rate is too large"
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneLight {
    pub light: Light,
    pub space: LightSpace,
}

/// An object: a transform, its fixed-function state, and its draws.
#[derive(Clone, Debug)]
pub struct Object {
    pub name: Option<String>,
    pub transform: Vec<Op>,
    /// The state of its draws, without matrices, viewport and texture.
    pub state: DrawState,
    pub lit: bool,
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
    pub vertices: Vec<Vertex>,
}

/// How to render a scene: the size (or the scene's own), and when.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderOptions {
    pub size: Option<(u32, u32)>,
    /// The frame (fractional frames interpolate the rates).
    pub frame: f64,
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

    /// The camera's projection for a `width`x`height` image.
    fn projection(&self, width: u32, height: u32) -> Result<Mat4> {
        Ok(match self.camera.projection {
            Projection::Identity => Mat4::IDENTITY,
            Projection::Perspective {
                fovy,
                aspect,
                near,
                far,
            } => transform::perspective(
                fovy,
                aspect.unwrap_or(f64::from(width) / f64::from(height)),
                near,
                far,
            )?,
            Projection::Frustum([l, r, b, t, n, fa]) => transform::frustum(l, r, b, t, n, fa)?,
            Projection::Ortho([l, r, b, t, n, fa]) => transform::ortho(l, r, b, t, n, fa)?,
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
    /// cube maps it renders from itself; returns the frame and the target to
    /// render it into, cleared to the background.
    pub fn frame(&self, options: &RenderOptions, renderer: &Renderer) -> Result<(Frame, Target)> {
        let (width, height) = options.size.unwrap_or(self.size);
        let dynamic = self.dynamic_maps(options.frame, renderer)?;
        let mut target = Target::new(width, height)?;
        target.clear_color(self.background);
        target.clear_depth(1.0);
        let mut frame = Frame::new(width, height)?;
        let view = View {
            projection: self.projection(width, height)?,
            view: finite(
                compose(&self.camera.view, options.frame)?,
                "the camera's view",
            )?,
            near_far: self.near_far(),
            width,
            height,
            frame: options.frame,
            hidden: &[],
        };
        self.draw_view(&mut frame, &view, &dynamic)?;
        Ok((frame, target))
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
            target.clear_color(self.background);
            target.clear_depth(1.0);
            let mut f = Frame::new(size, size)?;
            let v = View {
                projection,
                view,
                near_far: Some((near, far)),
                width: size,
                height: size,
                frame,
                hidden: &hidden,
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

    /// Draws the skybox and every object not hidden, as `v` sees them.
    fn draw_view(
        &self,
        frame: &mut Frame,
        v: &View<'_>,
        dynamic: &HashMap<String, Arc<Texture>>,
    ) -> Result<()> {
        let (width, height, f, view) = (v.width, v.height, v.frame, v.view);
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
        let lights: Vec<Light> = self
            .lights
            .iter()
            .map(|l| {
                let mut light = l.light;
                if l.space == LightSpace::World {
                    light.position = view * light.position;
                    light.spot_direction = view.transform_vector3(light.spot_direction);
                }
                light
            })
            .collect();
        for (i, object) in self.objects.iter().enumerate() {
            if v.hidden.contains(&i) {
                continue;
            }
            let mut state = object.state.clone();
            state.projection = v.projection;
            let what = || match &object.name {
                Some(name) => format!("object `{name}`'s transform"),
                None => "an object's transform".to_string(),
            };
            state.modelview = finite(view * compose(&object.transform, f)?, &what())?;
            state.viewport = Viewport::full(width, height);
            let mut extra = Vec::with_capacity(object.units.len());
            for u in &object.units {
                if let Some(unit) = self.unit(&u.texture, u.env, &u.setup, v, dynamic)? {
                    extra.push(unit);
                }
            }
            for draw in &object.draws {
                state.lighting = object.lit.then(|| Lighting {
                    lights: lights.clone(),
                    model: self.light_model,
                    front: draw.material.unwrap_or(object.front),
                    back: draw.material.unwrap_or(object.back),
                });
                state.textures.clear();
                if let Some(t) = &draw.texture
                    && let Some(unit) = self.unit(t, object.env, &object.unit0, v, dynamic)?
                {
                    state.textures.push(unit);
                }
                state.textures.extend(extra.iter().cloned());
                frame.draw(&state, draw.primitive, &draw.vertices);
            }
        }
        Ok(())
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
        let mut unit = TextureUnit::new(texture, t.sampler);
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

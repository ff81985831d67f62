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

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec3, Mat4, Vec4};

use crate::error::{Error, Result};
use crate::light::{Light, LightModel, Lighting, Material};
use crate::pipeline::{
    DrawState, Frame, Primitive, Renderer, Target, TexEnv, TextureUnit, Vertex, Viewport,
};
use crate::texture::{SamplerParams, Texture};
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
    /// The texture environment of its textured draws.
    pub env: TexEnv,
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

    /// Draws the scene at `options` into a new frame; returns the frame and
    /// the target to render it into, cleared to the background.
    pub fn frame(&self, options: &RenderOptions) -> Result<(Frame, Target)> {
        let (width, height) = options.size.unwrap_or(self.size);
        let mut target = Target::new(width, height)?;
        target.clear_color(self.background);
        target.clear_depth(1.0);
        let mut frame = Frame::new(width, height)?;
        let f = options.frame;
        let projection = match self.camera.projection {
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
        };
        let view = finite(compose(&self.camera.view, f)?, "the camera's view")?;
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
        for object in &self.objects {
            let mut state = object.state.clone();
            state.projection = projection;
            let what = || match &object.name {
                Some(name) => format!("object `{name}`'s transform"),
                None => "an object's transform".to_string(),
            };
            state.modelview = finite(view * compose(&object.transform, f)?, &what())?;
            state.viewport = Viewport::full(width, height);
            for draw in &object.draws {
                state.lighting = object.lit.then(|| Lighting {
                    lights: lights.clone(),
                    model: self.light_model,
                    front: draw.material.unwrap_or(object.front),
                    back: draw.material.unwrap_or(object.back),
                });
                state.textures.clear();
                if let Some(t) = &draw.texture {
                    let mut unit = TextureUnit::new(t.texture.clone(), t.sampler);
                    unit.env = object.env;
                    state.textures.push(unit);
                }
                frame.draw(&state, draw.primitive, &draw.vertices);
            }
        }
        Ok((frame, target))
    }

    /// Renders the scene at `options` with `renderer`.
    pub fn render(&self, options: &RenderOptions, renderer: &Renderer) -> Result<Target> {
        let (frame, mut target) = self.frame(options)?;
        renderer.render(&frame, &mut target)?;
        Ok(target)
    }
}

//! The scene file format: serde structs that mirror the TOML 1:1.
//!
//! Nothing here is validated beyond what the types say; `resolve` checks
//! values, resolves names and paths, and builds the render-ready scene.
//! Every table denies unknown keys, so a misspelt key is an error naming
//! its line. `docs/scene-format.md` documents every key.

use std::collections::BTreeMap;

use serde::Deserialize;

/// A whole scene file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    pub output: Option<Output>,
    pub camera: Option<Camera>,
    pub animation: Option<Animation>,
    pub lighting: Option<LightModel>,
    #[serde(default)]
    pub lights: Vec<Light>,
    #[serde(default)]
    pub materials: BTreeMap<String, Material>,
    #[serde(default)]
    pub textures: BTreeMap<String, Texture>,
    #[serde(default)]
    pub objects: Vec<Object>,
    pub skybox: Option<Skybox>,
    #[serde(default)]
    pub planar_shadows: Vec<PlanarShadow>,
}

/// A shadow projected onto a plane from one light.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarShadow {
    /// Index into `[[lights]]`.
    pub light: usize,
    /// The object the shadow falls on.
    pub receiver: String,
    pub plane: Plane,
    /// The objects that cast it (default: all but the receiver).
    pub casters: Option<Vec<String>>,
    pub color: Option<Vec<f64>>,
    pub offset: Option<[f64; 2]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plane {
    pub point: [f64; 3],
    pub normal: [f64; 3],
}

/// A background drawn from a cube map, behind everything.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Skybox {
    pub texture: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub size: Option<[u32; 2]>,
    pub background: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    pub perspective: Option<Perspective>,
    pub frustum: Option<Bounds>,
    pub ortho: Option<Bounds>,
    pub look_at: Option<LookAt>,
    pub transform: Option<Vec<TransformOp>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Perspective {
    pub fovy: f64,
    pub aspect: Option<f64>,
    pub near: f64,
    pub far: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    pub left: f64,
    pub right: f64,
    pub bottom: f64,
    pub top: f64,
    pub near: f64,
    pub far: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LookAt {
    pub eye: Option<[f64; 3]>,
    pub center: Option<[f64; 3]>,
    pub up: Option<[f64; 3]>,
    /// `[[frame, x, y, z], ...]` instead of `eye`.
    pub eye_keys: Option<Vec<Vec<f64>>>,
    /// `[[frame, x, y, z], ...]` instead of `center`.
    pub center_keys: Option<Vec<Vec<f64>>>,
    /// `"linear"` or `"smooth"` for the keys.
    pub interpolation: Option<String>,
    pub cycle: Option<bool>,
}

/// One modelview operation, like a `glTranslated`/`glRotated`/`glScaled`/
/// `glMultMatrixd` call, with an optional rate for animation.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformOp {
    pub translate: Option<[f64; 3]>,
    pub rotate: Option<f64>,
    pub axis: Option<[f64; 3]>,
    pub scale: Option<Scale>,
    /// 16 numbers, column-major as `glMultMatrixd` takes them.
    pub matrix: Option<Vec<f64>>,
    /// Degrees per frame added to `rotate` (the lecture's xSpeed/ySpeed).
    pub speed: Option<f64>,
    /// Units per frame added to `translate`.
    pub velocity: Option<[f64; 3]>,
    /// Keyframes `[[frame, x, y, z], ...]`.
    pub translate_keys: Option<Vec<Vec<f64>>>,
    /// Keyframes `[[frame, degrees], ...]` about `axis`.
    pub rotate_keys: Option<Vec<Vec<f64>>>,
    /// Keyframes `[[frame, k], ...]` or `[[frame, x, y, z], ...]`.
    pub scale_keys: Option<Vec<Vec<f64>>>,
    /// `"linear"` (default) or `"smooth"` between keys.
    pub interpolation: Option<String>,
    /// Repeat the keyed motion before and after its keys.
    pub cycle: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum Scale {
    Uniform(f64),
    PerAxis([f64; 3]),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Animation {
    pub fps: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightModel {
    pub ambient: Option<Vec<f64>>,
    pub local_viewer: Option<bool>,
    pub two_side: Option<bool>,
    pub separate_specular: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Light {
    #[serde(rename = "type")]
    pub kind: String,
    pub position: Option<[f64; 3]>,
    pub direction: Option<[f64; 3]>,
    pub space: Option<String>,
    pub ambient: Option<Vec<f64>>,
    pub diffuse: Option<Vec<f64>>,
    pub specular: Option<Vec<f64>>,
    pub attenuation: Option<[f64; 3]>,
    pub spot_direction: Option<[f64; 3]>,
    pub spot_exponent: Option<f64>,
    pub spot_cutoff: Option<f64>,
    pub shadow: Option<LightShadow>,
    /// Moves the light's position and spot direction, as the modelview
    /// current at its `glLightfv` call would.
    pub transform: Option<Vec<TransformOp>>,
}

/// `shadow = true`, or a table.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum LightShadow {
    On(bool),
    Table(Box<ShadowTable>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadowTable {
    pub size: Option<u32>,
    /// `"auto"`, `"perspective"`, `"ortho"` or `"cube"`.
    pub kind: Option<String>,
    /// `[factor, units]` of the polygon offset.
    pub bias: Option<[f64; 2]>,
    pub pcf: Option<u32>,
    pub fovy: Option<f64>,
    pub near: Option<f64>,
    pub far: Option<f64>,
    pub center: Option<[f64; 3]>,
    pub up: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    pub ambient: Option<Vec<f64>>,
    pub diffuse: Option<Vec<f64>>,
    pub specular: Option<Vec<f64>>,
    pub emission: Option<Vec<f64>>,
    pub shininess: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Texture {
    pub file: Option<String>,
    pub procedural: Option<String>,
    pub cube: Option<CubeSource>,
    /// Degrees: a pre-filtered, blurred cube map (chrome).
    pub blur: Option<f64>,
    /// The face size of the blurred map (default 32).
    pub blur_size: Option<u32>,
    pub seamless: Option<bool>,
    pub size: Option<[u32; 2]>,
    pub format: Option<String>,
    pub wrap: Option<String>,
    pub wrap_s: Option<String>,
    pub wrap_t: Option<String>,
    pub filter: Option<String>,
    pub mag_filter: Option<String>,
    pub min_filter: Option<String>,
    pub mipmaps: Option<Mipmaps>,
    pub border_color: Option<Vec<f64>>,
    pub lod_bias: Option<f64>,
    pub min_lod: Option<f64>,
    pub max_lod: Option<f64>,
    pub base_level: Option<u32>,
    pub max_level: Option<u32>,
}

/// Where a cube map's six faces come from.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CubeSource {
    pub posx: Option<String>,
    pub negx: Option<String>,
    pub posy: Option<String>,
    pub negy: Option<String>,
    pub posz: Option<String>,
    pub negz: Option<String>,
    /// One image, a horizontal (4:3) or vertical (3:4) cross.
    pub cross: Option<String>,
    /// One image, six faces in a row or column: +X −X +Y −Y +Z −Z.
    pub strip: Option<String>,
    /// Rendered from the scene at each frame.
    pub render: Option<RenderCube>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderCube {
    pub at: [f64; 3],
    pub size: Option<u32>,
    /// Names of objects not drawn into the map (the mirror itself).
    #[serde(default)]
    pub hide: Vec<String>,
    pub near: Option<f64>,
    pub far: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum Mipmaps {
    /// `"box"` or `"none"`.
    Generated(String),
    /// Files for levels 1, 2, … in order.
    Files(Vec<String>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    pub name: Option<String>,
    pub transform: Option<Vec<TransformOp>>,
    pub texture: Option<String>,
    pub texture_env: Option<String>,
    pub env_color: Option<Vec<f64>>,
    pub material: Option<String>,
    pub back_material: Option<String>,
    pub lighting: Option<bool>,
    pub cast_shadows: Option<bool>,
    pub receive_shadows: Option<bool>,
    pub color: Option<Vec<f64>>,
    pub shading: Option<String>,
    pub normalize: Option<bool>,
    pub depth_test: Option<bool>,
    pub depth_func: Option<String>,
    pub depth_write: Option<bool>,
    pub cull: Option<String>,
    pub front_face: Option<String>,
    pub polygon_offset: Option<[f64; 2]>,
    pub blend: Option<Blend>,
    pub alpha_test: Option<AlphaTest>,
    pub color_mask: Option<[bool; 4]>,
    pub cube: Option<Cube>,
    pub blocks: Option<Vec<Block>>,
    pub mesh: Option<MeshFile>,
    pub cylinder: Option<Cylinder>,
    pub revolution: Option<Revolution>,
    pub sphere: Option<Sphere>,
    pub octant_sphere: Option<OctantSphere>,
    pub torus: Option<Torus>,
    pub cone: Option<Cone>,
    /// Textures (and, on a cube, texture coordinates) per face group.
    #[serde(default)]
    pub faces: BTreeMap<String, CubeFace>,
    pub mapping: Option<Mapping>,
    /// Unit 0's texture-coordinate generation and texture matrix.
    pub texgen: Option<TexGen>,
    pub texture_matrix: Option<Vec<TransformOp>>,
    /// Further texture units (1, 2, 3), applied after unit 0.
    pub units: Option<Vec<Unit>>,
    /// `"flat"`, `"smooth"` or `"file"`.
    pub normals: Option<String>,
    /// Degrees: smooth normals do not average across sharper edges.
    pub crease: Option<f64>,
}

/// A texture unit beyond the object's first.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unit {
    pub texture: String,
    pub env: Option<String>,
    pub env_color: Option<Vec<f64>>,
    pub texgen: Option<TexGen>,
    pub texture_matrix: Option<Vec<TransformOp>>,
}

/// `texgen = "reflection_map"`, or a table.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum TexGen {
    Mode(String),
    Table(Box<TexGenTable>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TexGenTable {
    /// The mode of s, t and (but for sphere_map) r.
    pub mode: Option<String>,
    /// Or a mode per coordinate.
    pub s: Option<String>,
    pub t: Option<String>,
    pub r: Option<String>,
    pub q: Option<String>,
    /// `"world"` (default) or `"eye"`.
    pub space: Option<String>,
    pub per_fragment: Option<bool>,
    /// OBJECT_LINEAR and EYE_LINEAR planes per coordinate.
    pub planes: Option<Planes>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Planes {
    pub s: Option<[f64; 4]>,
    pub t: Option<[f64; 4]>,
    pub r: Option<[f64; 4]>,
    pub q: Option<[f64; 4]>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum MeshFile {
    Path(String),
    Table(MeshTable),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshTable {
    pub file: String,
    /// Use the file's materials and textures (default true).
    pub materials: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cylinder {
    pub radius: Option<f64>,
    pub theta: Option<[f64; 2]>,
    pub z: Option<[f64; 2]>,
    pub slices: Option<u32>,
    pub capped: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Revolution {
    pub profile: Vec<[f64; 2]>,
    pub theta: Option<[f64; 2]>,
    pub slices: Option<u32>,
    /// `"height"` or `"arc_length"`.
    pub t: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    pub radius: Option<f64>,
    pub theta: Option<[f64; 2]>,
    pub phi: Option<[f64; 2]>,
    pub slices: Option<u32>,
    pub stacks: Option<u32>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OctantSphere {
    pub radius: Option<f64>,
    pub subdivisions: Option<u32>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Torus {
    pub major: Option<f64>,
    pub minor: Option<f64>,
    pub slices: Option<u32>,
    pub stacks: Option<u32>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cone {
    pub radius: Option<f64>,
    pub height: Option<f64>,
    pub slices: Option<u32>,
    pub capped: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mapping {
    #[serde(rename = "type")]
    pub kind: String,
    pub method: Option<String>,
    pub axis: Option<String>,
    pub center: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Blend {
    pub src: String,
    pub dst: String,
    pub color: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AlphaTest {
    pub func: String,
    pub reference: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cube {
    /// A number, or `[x, y, z]` for a box.
    pub half: Option<Scale>,
    #[serde(default)]
    pub faces: BTreeMap<String, CubeFace>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CubeFace {
    pub texture: Option<String>,
    pub texcoords: Option<[[f64; 2]; 4]>,
}

/// A `glBegin` … `glEnd` block.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Block {
    pub primitive: String,
    pub texture: Option<String>,
    pub color: Option<Vec<f64>>,
    pub normal: Option<[f64; 3]>,
    pub texcoord: Option<Vec<f64>>,
    pub vertices: Vec<BlockVertex>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockVertex {
    pub position: Vec<f64>,
    pub texcoord: Option<Vec<f64>>,
    pub normal: Option<[f64; 3]>,
    pub color: Option<Vec<f64>>,
}

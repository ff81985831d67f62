//! Resolve: a parsed scene file checked value by value and turned into a
//! render-ready [`Scene`].
//!
//! Every error names the file, the line and the key path of the value at
//! fault, in one sentence. Numbers must be finite (TOML allows `nan` and
//! `inf`; a scene may not), names must be defined, files must load, sizes
//! must be within the limits, and state that GL leaves undefined (DECAL on
//! a luminance texture) or that would silently disable texturing (a mipmap
//! filter on a texture without mipmaps) is refused.

use std::cell::RefCell;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec3, Mat4, Vec3, Vec4};

use super::animation::{Animatable, Interpolation, Track};
use super::format as f;
use super::source::{KeyPath, Source};
use super::{
    Camera, DynamicCube, LightSpace, Object, ObjectDraw, Op, PlanarShadow, Projection, Scene,
    SceneLight, SceneTexture, ShadowKind, ShadowSpec, TexSpace, UnitSetup,
};
use crate::error::{Error, Result};
use crate::light::{Light, LightModel, Material};
use crate::mesh::shapes::{self, ShapeError};
use crate::mesh::{self, ImageSource, Mesh, MeshMaterial, Normals};
use crate::pipeline::{
    AlphaTest, Blend, BlendFactor, CompareFunc, CullFace, DepthState, DrawState, FrontFace,
    PolygonOffset, Primitive, ShadeModel, TexEnv, TexEnvMode, TexGen, TexGenMode, Vertex,
    check_size,
};
use crate::texture::{
    Format, MagFilter, MinFilter, RowOrder, Sampler, SamplerParams, TexImage, Texture, Wrap,
    load_image, procedural,
};

pub(super) fn resolve(text: &str, path: &Path) -> Result<Scene> {
    let src = Source { file: path, text };
    let file = parse(&src)?;
    let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    Resolver {
        src,
        dir,
        images: RefCell::new(HashMap::new()),
        model_textures: RefCell::new(HashMap::new()),
        textures: BTreeMap::new(),
        materials: BTreeMap::new(),
    }
    .scene(file)
}

/// Deserializes the file, mapping serde's errors to file, line and key.
fn parse(src: &Source<'_>) -> Result<f::SceneFile> {
    let located = |message: String, span: Option<std::ops::Range<usize>>, key: KeyPath| {
        let mut e = src.error(&key, message);
        if let (Error::Scene { location, .. }, Some(span)) = (&mut e, span) {
            location.line = Some(src.line_of(span.start));
        }
        e
    };
    let de = toml::Deserializer::parse(src.text)
        .map_err(|e| located(clean(e.message()), e.span(), KeyPath::root()))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let key = KeyPath::from_serde(e.path());
        let inner = e.into_inner();
        located(clean(inner.message()), inner.span(), key)
    })
}

/// serde's messages, with the vocabulary of a scene file.
fn clean(message: &str) -> String {
    message
        .trim()
        .replace("unknown field", "unknown key")
        .replace("missing field", "missing key")
        .replace("expected f64", "expected a number")
        .replace("expected u32", "expected a whole number")
        .replace("expected a boolean", "expected true or false")
        .replace(
            "data did not match any variant of untagged enum Scale",
            "expected a number or [x, y, z]",
        )
        .replace(
            "data did not match any variant of untagged enum Mipmaps",
            "expected \"box\", \"none\" or a list of image files for levels 1, 2, …",
        )
}

struct Resolver<'a> {
    src: Source<'a>,
    dir: PathBuf,
    /// Decoded images by path, so a file used twice is read once.
    images: RefCell<HashMap<PathBuf, (TexImage, Format)>>,
    /// Textures that came with model files, by image path or name.
    model_textures: RefCell<HashMap<String, SceneTexture>>,
    textures: BTreeMap<String, SceneTexture>,
    materials: BTreeMap<String, Material>,
}

impl Resolver<'_> {
    fn err(&self, at: &KeyPath, message: impl Into<String>) -> Error {
        self.src.error(at, message)
    }

    fn scene(mut self, file: f::SceneFile) -> Result<Scene> {
        let root = KeyPath::root();
        let (size, background) = self.output(file.output.as_ref(), &root.key("output"))?;
        let camera = match &file.camera {
            Some(c) => self.camera(c, &root.key("camera"))?,
            None => Camera {
                projection: Projection::Identity,
                view: Vec::new(),
            },
        };
        let fps = match file.animation.as_ref().and_then(|a| a.fps) {
            None => 30.0,
            Some(fps) => {
                let at = root.key("animation").key("fps");
                let fps = self.finite(&at, fps)?;
                if fps <= 0.0 {
                    return Err(self.err(&at, "fps must be positive"));
                }
                fps
            }
        };
        let light_model = self.light_model(file.lighting.as_ref(), &root.key("lighting"))?;
        let lights = file
            .lights
            .iter()
            .enumerate()
            .map(|(i, l)| self.light(l, &root.key("lights").index(i)))
            .collect::<Result<Vec<_>>>()?;
        if lights.len() > crate::light::MAX_LIGHTS {
            return Err(self.err(
                &root.key("lights").index(crate::light::MAX_LIGHTS),
                format!("a scene has at most {} lights", crate::light::MAX_LIGHTS),
            ));
        }
        for (name, m) in &file.materials {
            let material = self.material(m, &root.key("materials").key(name))?;
            self.materials.insert(name.clone(), material);
        }
        for (name, t) in &file.textures {
            let texture = self.texture(name, t, &root.key("textures").key(name))?;
            self.textures.insert(name.clone(), texture);
        }
        if file.objects.is_empty() {
            return Err(self.err(
                &root,
                "the scene has no objects to draw: add an [[objects]] table with a cube or blocks",
            ));
        }
        let objects = file
            .objects
            .iter()
            .enumerate()
            .map(|(i, o)| self.object(o, !lights.is_empty(), &root.key("objects").index(i)))
            .collect::<Result<Vec<_>>>()?;
        let skybox = match &file.skybox {
            None => None,
            Some(sky) => {
                let at = root.key("skybox").key("texture");
                let t = self.texture_ref(&at, &sky.texture)?;
                if t.texture.kind() != crate::texture::TextureKind::Cube {
                    return Err(self.err(
                        &at,
                        format!("the skybox needs a cube map, and `{}` is 2-D", t.name),
                    ));
                }
                Some(t)
            }
        };
        let names: Vec<&str> = objects.iter().filter_map(|o| o.name.as_deref()).collect();
        let mut dynamic = Vec::new();
        for (name, t) in &self.textures {
            if let Some(d) = &t.dynamic {
                for (i, hidden) in d.hide.iter().enumerate() {
                    if !names.contains(&hidden.as_str()) {
                        return Err(self.err(
                            &root
                                .key("textures")
                                .key(name)
                                .key("cube")
                                .key("render")
                                .key("hide")
                                .index(i),
                            format!(
                                "no object named `{hidden}` to hide (named: {})",
                                names.join(", ")
                            ),
                        ));
                    }
                }
                dynamic.push(t.clone());
            }
        }
        if file.planar_shadows.len() > 4 {
            return Err(self.err(
                &root.key("planar_shadows").index(4),
                "a scene has at most 4 projected shadows",
            ));
        }
        let planar_shadows = file
            .planar_shadows
            .iter()
            .enumerate()
            .map(|(i, p)| {
                self.planar_shadow(p, &lights, &objects, &root.key("planar_shadows").index(i))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Scene {
            planar_shadows,
            file: self.src.file.to_path_buf(),
            size,
            background,
            camera,
            light_model,
            lights,
            objects,
            fps,
            skybox,
            dynamic,
        })
    }

    /// A texgen as the scene gives it, and the space of its vectors.
    fn texgen(&self, spec: &f::TexGen, at: &KeyPath) -> Result<UnitSetup> {
        let mode = |key: &KeyPath, name: &str| {
            self.named(
                key,
                name,
                TexGenMode::parse,
                TexGenMode::NAMES,
                "texgen mode",
            )
        };
        let table = match spec {
            f::TexGen::Mode(name) => {
                return Ok(UnitSetup {
                    texgen: TexGen::all(mode(at, name)?),
                    ..UnitSetup::default()
                });
            }
            f::TexGen::Table(t) => t,
        };
        let mut texgen = TexGen::default();
        let each = [&table.s, &table.t, &table.r, &table.q];
        match (&table.mode, each.iter().any(|m| m.is_some())) {
            (Some(_), true) => {
                return Err(self.err(
                    at,
                    "give `mode` for all coordinates, or `s`, `t`, `r`, `q`, not both",
                ));
            }
            (None, false) => return Err(self.err(at, "a texgen needs a `mode`")),
            (Some(name), false) => texgen = TexGen::all(mode(&at.key("mode"), name)?),
            (None, true) => {
                for (k, (key, m)) in ["s", "t", "r", "q"].iter().zip(each).enumerate() {
                    let Some(name) = m else { continue };
                    let m = mode(&at.key(key), name)?;
                    let allowed = match m {
                        TexGenMode::SphereMap => k < 2,
                        TexGenMode::ReflectionMap | TexGenMode::NormalMap => k < 3,
                        _ => true,
                    };
                    if !allowed {
                        return Err(self.err(
                            &at.key(key),
                            format!(
                                "{} does not apply to the {key} coordinate (GL 1.5 §2.11.4)",
                                m.name()
                            ),
                        ));
                    }
                    texgen.modes[k] = Some(m);
                }
            }
        }
        if let Some(p) = &table.planes {
            for (k, (key, plane)) in ["s", "t", "r", "q"]
                .iter()
                .zip([p.s, p.t, p.r, p.q])
                .enumerate()
            {
                if let Some(v) = plane {
                    let pat = at.key("planes").key(key);
                    let mut c = [0.0f32; 4];
                    for (i, x) in v.iter().enumerate() {
                        c[i] = self.f32(&pat.index(i), *x)?;
                    }
                    texgen.object_planes[k] = Vec4::from_array(c);
                    texgen.eye_planes[k] = Vec4::from_array(c);
                }
            }
        }
        texgen.per_fragment = table.per_fragment.unwrap_or(false);
        let space = match table.space.as_deref() {
            None | Some("world") => TexSpace::World,
            Some("eye") => TexSpace::Eye,
            Some(other) => {
                return Err(self.err(
                    &at.key("space"),
                    format!("unknown texgen space `{other}`; expected world or eye"),
                ));
            }
        };
        Ok(UnitSetup {
            texgen,
            space,
            matrix: Vec::new(),
        })
    }

    /// A unit's texgen and texture matrix.
    fn unit_setup(
        &self,
        texgen: Option<&f::TexGen>,
        matrix: Option<&Vec<f::TransformOp>>,
        at: &KeyPath,
    ) -> Result<UnitSetup> {
        let mut setup = match texgen {
            Some(t) => self.texgen(t, &at.key("texgen"))?,
            None => UnitSetup::default(),
        };
        if let Some(ops) = matrix {
            setup.matrix = self.ops(ops, &at.key("texture_matrix"))?;
        }
        Ok(setup)
    }

    // ---- values ----------------------------------------------------------

    fn finite(&self, at: &KeyPath, v: f64) -> Result<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(at, format!("must be a finite number, not {v}")))
        }
    }

    /// Three numbers, each finite and within f32's range (the pipeline's).
    fn vec3(&self, at: &KeyPath, v: [f64; 3]) -> Result<DVec3> {
        for (i, x) in v.iter().enumerate() {
            self.f32(&at.index(i), *x)?;
        }
        Ok(DVec3::from_array(v))
    }

    fn f32(&self, at: &KeyPath, v: f64) -> Result<f32> {
        let v = self.finite(at, v)?;
        if v.abs() > f64::from(f32::MAX) {
            return Err(self.err(at, format!("{v} is too large")));
        }
        Ok(v as f32)
    }

    /// Between `min` and `max` numbers, padded from `default` (x, y, z, w).
    fn vector(
        &self,
        at: &KeyPath,
        v: &[f64],
        min: usize,
        default: Vec4,
        what: &str,
    ) -> Result<Vec4> {
        if v.len() < min || v.len() > 4 {
            return Err(self.err(
                at,
                format!("{what} needs {min} to 4 numbers, not {}", v.len()),
            ));
        }
        let mut out = default.to_array();
        for (i, x) in v.iter().enumerate() {
            out[i] = self.f32(&at.index(i), *x)?;
        }
        Ok(Vec4::from_array(out))
    }

    /// An RGB or RGBA colour with every component in [0, 1], as GL clamps
    /// the current colour, clear colour, border and environment colours.
    fn unit_color(&self, at: &KeyPath, v: &[f64]) -> Result<Vec4> {
        let c = self.color(at, v)?;
        if let Some(i) = c.to_array().iter().position(|x| !(0.0..=1.0).contains(x)) {
            return Err(self.err(
                &at.index(i),
                format!("a colour component must be in [0, 1], not {}", v[i]),
            ));
        }
        Ok(c)
    }

    fn opt_unit_color(&self, at: &KeyPath, v: Option<&Vec<f64>>, default: Vec4) -> Result<Vec4> {
        v.map_or(Ok(default), |v| self.unit_color(at, v))
    }

    /// An RGB or RGBA colour (alpha 1 if not given), any finite values (light
    /// and material colours may exceed 1).
    fn color(&self, at: &KeyPath, v: &[f64]) -> Result<Vec4> {
        if v.len() != 3 && v.len() != 4 {
            return Err(self.err(
                at,
                format!(
                    "a colour is [r, g, b] or [r, g, b, a], not {} numbers",
                    v.len()
                ),
            ));
        }
        self.vector(at, v, 3, Vec4::ONE, "a colour")
    }

    fn opt_color(&self, at: &KeyPath, v: Option<&Vec<f64>>, default: Vec4) -> Result<Vec4> {
        v.map_or(Ok(default), |v| self.color(at, v))
    }

    fn named<T>(
        &self,
        at: &KeyPath,
        name: &str,
        parse: impl Fn(&str) -> Option<T>,
        names: &[&str],
        what: &str,
    ) -> Result<T> {
        parse(name).ok_or_else(|| {
            self.err(
                at,
                format!(
                    "unknown {what} `{name}`; expected one of {}",
                    names.join(", ")
                ),
            )
        })
    }

    // ---- output, camera, animation ---------------------------------------

    fn output(&self, o: Option<&f::Output>, at: &KeyPath) -> Result<((u32, u32), Vec4)> {
        let size = match o.and_then(|o| o.size) {
            None => (640, 480),
            Some([w, h]) => {
                check_size(w, h).map_err(|e| self.err(&at.key("size"), e.to_string()))?;
                (w, h)
            }
        };
        let background = self.opt_unit_color(
            &at.key("background"),
            o.and_then(|o| o.background.as_ref()),
            Vec4::new(0.0, 0.0, 0.0, 1.0),
        )?;
        Ok((size, background))
    }

    fn camera(&self, c: &f::Camera, at: &KeyPath) -> Result<Camera> {
        let given = [
            c.perspective.is_some(),
            c.frustum.is_some(),
            c.ortho.is_some(),
        ];
        if given.iter().filter(|g| **g).count() > 1 {
            return Err(self.err(at, "give one projection: perspective, frustum or ortho"));
        }
        let projection = if let Some(p) = &c.perspective {
            let at = at.key("perspective");
            let fovy = self.finite(&at.key("fovy"), p.fovy)?;
            if !(fovy > 0.0 && fovy < 180.0) {
                return Err(self.err(&at.key("fovy"), "fovy must be between 0 and 180 degrees"));
            }
            let aspect = match p.aspect {
                Some(a) if self.finite(&at.key("aspect"), a)? <= 0.0 => {
                    return Err(self.err(&at.key("aspect"), "aspect must be positive"));
                }
                a => a,
            };
            let (near, far) = self.near_far(&at, p.near, p.far, true)?;
            Projection::Perspective {
                fovy,
                aspect,
                near,
                far,
            }
        } else if let Some(b) = &c.frustum {
            Projection::Frustum(self.bounds(b, &at.key("frustum"), true)?)
        } else if let Some(b) = &c.ortho {
            Projection::Ortho(self.bounds(b, &at.key("ortho"), false)?)
        } else {
            Projection::Identity
        };
        let mut view = Vec::new();
        if let Some(l) = &c.look_at {
            let at = at.key("look_at");
            let interpolation =
                self.interpolation(l.interpolation.as_deref(), &at.key("interpolation"))?;
            let cycle = l.cycle.unwrap_or(false);
            let point = |name: &str, fixed: Option<[f64; 3]>, keys: &Option<Vec<Vec<f64>>>| {
                let keys_name = format!("{name}_keys");
                match (fixed, keys) {
                    (Some(p), None) => Ok(Track::constant(self.vec3(&at.key(name), p)?)),
                    (None, Some(rows)) => {
                        self.vec3_track(rows, &at.key(&keys_name), interpolation, cycle)
                    }
                    (Some(_), Some(_)) => Err(self.err(
                        &at.key(&keys_name),
                        format!("give `{name}` or `{keys_name}`, not both"),
                    )),
                    (None, None) => Err(self.err(
                        &at,
                        format!("look_at needs `{name} = [x, y, z]` (or `{keys_name}`)"),
                    )),
                }
            };
            let eye = point("eye", l.eye, &l.eye_keys)?;
            let center = point("center", l.center, &l.center_keys)?;
            if l.eye_keys.is_none() && l.center_keys.is_none() {
                for (key, given) in [
                    ("interpolation", l.interpolation.is_some()),
                    ("cycle", l.cycle.is_some()),
                ] {
                    if given {
                        return Err(self.err(
                            &at.key(key),
                            format!("`{key}` applies to eye_keys and center_keys only"),
                        ));
                    }
                }
            }
            let up = self.vec3(&at.key("up"), l.up.unwrap_or([0.0, 1.0, 0.0]))?;
            // The view must be possible at every key (between keys it is
            // checked as each frame is drawn).
            let frames: Vec<f64> = eye
                .keys()
                .iter()
                .chain(center.keys())
                .map(|k| k.0)
                .collect();
            let op = Op::LookAt { eye, center, up };
            for f in frames {
                op.matrix(f).map_err(|e| self.err(&at, e.to_string()))?;
            }
            view.push(op);
        }
        if let Some(ops) = &c.transform {
            view.extend(self.ops(ops, &at.key("transform"))?);
        }
        Ok(Camera { projection, view })
    }

    fn near_far(&self, at: &KeyPath, near: f64, far: f64, positive: bool) -> Result<(f64, f64)> {
        let near = self.finite(&at.key("near"), near)?;
        let far = self.finite(&at.key("far"), far)?;
        if positive && near <= 0.0 {
            return Err(self.err(&at.key("near"), "near must be positive for a perspective"));
        }
        if near == far {
            return Err(self.err(&at.key("far"), "far must differ from near"));
        }
        Ok((near, far))
    }

    fn bounds(&self, b: &f::Bounds, at: &KeyPath, perspective: bool) -> Result<[f64; 6]> {
        let l = self.finite(&at.key("left"), b.left)?;
        let r = self.finite(&at.key("right"), b.right)?;
        let bo = self.finite(&at.key("bottom"), b.bottom)?;
        let t = self.finite(&at.key("top"), b.top)?;
        if l == r {
            return Err(self.err(&at.key("right"), "right must differ from left"));
        }
        if bo == t {
            return Err(self.err(&at.key("top"), "top must differ from bottom"));
        }
        let (n, fa) = self.near_far(at, b.near, b.far, perspective)?;
        if perspective && fa <= 0.0 {
            return Err(self.err(&at.key("far"), "far must be positive for a frustum"));
        }
        Ok([l, r, bo, t, n, fa])
    }

    fn interpolation(&self, name: Option<&str>, at: &KeyPath) -> Result<Interpolation> {
        match name {
            None | Some("linear") => Ok(Interpolation::Linear),
            Some("smooth") => Ok(Interpolation::Smooth),
            Some(other) => Err(self.err(
                at,
                format!("unknown interpolation `{other}`; expected linear or smooth"),
            )),
        }
    }

    /// Keyframes `[[frame, values...], ...]`; `value` makes a key's value
    /// from its numbers after the frame, or refuses their count (`shape`
    /// says what a row should be).
    fn track<T: Animatable>(
        &self,
        rows: &[Vec<f64>],
        at: &KeyPath,
        shape: &str,
        interpolation: Interpolation,
        cycle: bool,
        value: impl Fn(&[f64]) -> Option<T>,
    ) -> Result<Track<T>> {
        let mut keys = Vec::with_capacity(rows.len());
        for (i, row) in rows.iter().enumerate() {
            let at = at.index(i);
            let Some((&frame, rest)) = row.split_first() else {
                return Err(self.err(&at, format!("a key is {shape}, not an empty list")));
            };
            let frame = self.finite(&at.index(0), frame)?;
            for (j, x) in rest.iter().enumerate() {
                self.f32(&at.index(j + 1), *x)?;
            }
            let Some(v) = value(rest) else {
                return Err(self.err(&at, format!("a key is {shape}, not {} numbers", row.len())));
            };
            keys.push((frame, v));
        }
        Track::new(keys, interpolation, cycle).map_err(|e| self.err(at, e))
    }

    fn vec3_track(
        &self,
        rows: &[Vec<f64>],
        at: &KeyPath,
        interpolation: Interpolation,
        cycle: bool,
    ) -> Result<Track<DVec3>> {
        self.track(
            rows,
            at,
            "[frame, x, y, z]",
            interpolation,
            cycle,
            |v| match *v {
                [x, y, z] => Some(DVec3::new(x, y, z)),
                _ => None,
            },
        )
    }

    fn ops(&self, ops: &[f::TransformOp], at: &KeyPath) -> Result<Vec<Op>> {
        ops.iter()
            .enumerate()
            .map(|(i, op)| self.op(op, &at.index(i)))
            .collect()
    }

    fn op(&self, op: &f::TransformOp, at: &KeyPath) -> Result<Op> {
        let kinds = [
            op.translate.is_some(),
            op.rotate.is_some(),
            op.scale.is_some(),
            op.matrix.is_some(),
            op.translate_keys.is_some(),
            op.rotate_keys.is_some(),
            op.scale_keys.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(self.err(
                at,
                "each transform step is exactly one of translate, rotate, scale, matrix, \
                 translate_keys, rotate_keys or scale_keys",
            ));
        }
        let misplaced = |key: &str| self.err(&at.key(key), format!("`{key}` does not apply here"));
        let rotates = op.rotate.is_some() || op.rotate_keys.is_some();
        if op.axis.is_some() && !rotates {
            return Err(misplaced("axis"));
        }
        if op.speed.is_some() && op.rotate.is_none() {
            return Err(misplaced("speed"));
        }
        if op.velocity.is_some() && op.translate.is_none() {
            return Err(misplaced("velocity"));
        }
        let keyed =
            op.translate_keys.is_some() || op.rotate_keys.is_some() || op.scale_keys.is_some();
        if !keyed {
            if op.interpolation.is_some() {
                return Err(misplaced("interpolation"));
            }
            if op.cycle.is_some() {
                return Err(misplaced("cycle"));
            }
        }
        let axis = |key: &str| -> Result<DVec3> {
            let Some(axis) = op.axis else {
                return Err(self.err(&at.key(key), "a rotation needs an `axis = [x, y, z]`"));
            };
            let axis = self.vec3(&at.key("axis"), axis)?;
            if axis == DVec3::ZERO {
                return Err(self.err(&at.key("axis"), "the rotation axis cannot be [0, 0, 0]"));
            }
            Ok(axis)
        };
        if keyed {
            let interpolation =
                self.interpolation(op.interpolation.as_deref(), &at.key("interpolation"))?;
            let cycle = op.cycle.unwrap_or(false);
            if let Some(rows) = &op.translate_keys {
                let at = at.key("translate_keys");
                return Ok(Op::TranslateKeys(self.vec3_track(
                    rows,
                    &at,
                    interpolation,
                    cycle,
                )?));
            }
            if let Some(rows) = &op.rotate_keys {
                let axis = axis("rotate_keys")?;
                let at = at.key("rotate_keys");
                let degrees =
                    self.track(rows, &at, "[frame, degrees]", interpolation, cycle, |v| {
                        (v.len() == 1).then(|| v[0])
                    })?;
                return Ok(Op::RotateKeys { degrees, axis });
            }
            let rows = op.scale_keys.as_ref().expect("one kind is present");
            let at = at.key("scale_keys");
            let scale = self.track(
                rows,
                &at,
                "[frame, k] or [frame, x, y, z]",
                interpolation,
                cycle,
                |v| match *v {
                    [k] => Some(DVec3::splat(k)),
                    [x, y, z] => Some(DVec3::new(x, y, z)),
                    _ => None,
                },
            )?;
            return Ok(Op::ScaleKeys(scale));
        }
        if let Some(t) = op.translate {
            let by = self.vec3(&at.key("translate"), t)?;
            let velocity = match op.velocity {
                Some(v) => self.vec3(&at.key("velocity"), v)?,
                None => DVec3::ZERO,
            };
            return Ok(Op::Translate { by, velocity });
        }
        if let Some(r) = op.rotate {
            let degrees = self.finite(&at.key("rotate"), r)?;
            let axis = axis("rotate")?;
            let speed = match op.speed {
                Some(s) => self.finite(&at.key("speed"), s)?,
                None => 0.0,
            };
            return Ok(Op::Rotate {
                degrees,
                axis,
                speed,
            });
        }
        if let Some(s) = &op.scale {
            let at = at.key("scale");
            let v = match *s {
                f::Scale::Uniform(k) => DVec3::splat(self.finite(&at, k)?),
                f::Scale::PerAxis(v) => self.vec3(&at, v)?,
            };
            return Ok(Op::Scale(v));
        }
        let m = op.matrix.as_ref().expect("one kind is present");
        let at = at.key("matrix");
        if m.len() != 16 {
            return Err(self.err(
                &at,
                format!("a matrix is 16 numbers (column-major), not {}", m.len()),
            ));
        }
        let mut cols = [0.0f32; 16];
        for (i, v) in m.iter().enumerate() {
            cols[i] = self.f32(&at.index(i), *v)?;
        }
        Ok(Op::Matrix(Mat4::from_cols_array(&cols)))
    }

    // ---- lighting ----------------------------------------------------------

    fn light_model(&self, m: Option<&f::LightModel>, at: &KeyPath) -> Result<LightModel> {
        let d = LightModel::default();
        let Some(m) = m else { return Ok(d) };
        Ok(LightModel {
            ambient: self.opt_color(&at.key("ambient"), m.ambient.as_ref(), d.ambient)?,
            local_viewer: m.local_viewer.unwrap_or(d.local_viewer),
            two_side: m.two_side.unwrap_or(d.two_side),
            separate_specular: m.separate_specular.unwrap_or(d.separate_specular),
        })
    }

    fn light(&self, l: &f::Light, at: &KeyPath) -> Result<SceneLight> {
        let kind_at = at.key("type");
        let point_like = match l.kind.as_str() {
            "directional" => false,
            "point" | "spot" => true,
            other => {
                return Err(self.err(
                    &kind_at,
                    format!(
                        "unknown light type `{other}`; expected one of directional, point, spot"
                    ),
                ));
            }
        };
        let position = if point_like {
            if l.direction.is_some() {
                return Err(self.err(
                    &at.key("direction"),
                    "a point or spot light has a position, not a direction (spot lights aim with spot_direction)",
                ));
            }
            let Some(p) = l.position else {
                return Err(self.err(at, format!("a {} light needs a `position`", l.kind)));
            };
            self.vec3(&at.key("position"), p)?.as_vec3().extend(1.0)
        } else {
            if l.position.is_some() {
                return Err(self.err(
                    &at.key("position"),
                    "a directional light has a `direction` (towards the light), not a position",
                ));
            }
            let Some(d) = l.direction else {
                return Err(self.err(
                    at,
                    "a directional light needs a `direction` towards the light",
                ));
            };
            let d = self.vec3(&at.key("direction"), d)?;
            if d == DVec3::ZERO {
                return Err(self.err(&at.key("direction"), "the direction cannot be [0, 0, 0]"));
            }
            d.as_vec3().extend(0.0)
        };
        let spot = l.kind == "spot";
        for (key, given) in [
            ("spot_direction", l.spot_direction.is_some()),
            ("spot_exponent", l.spot_exponent.is_some()),
            ("spot_cutoff", l.spot_cutoff.is_some()),
        ] {
            if given && !spot {
                return Err(self.err(&at.key(key), format!("`{key}` applies to spot lights only")));
            }
        }
        let white = Vec4::ONE;
        let mut light = Light {
            ambient: self.opt_color(
                &at.key("ambient"),
                l.ambient.as_ref(),
                Vec4::new(0.0, 0.0, 0.0, 1.0),
            )?,
            diffuse: self.opt_color(&at.key("diffuse"), l.diffuse.as_ref(), white)?,
            specular: self.opt_color(&at.key("specular"), l.specular.as_ref(), white)?,
            position,
            ..Light::DEFAULT
        };
        if let Some(a) = l.attenuation {
            let v = self.vec3(&at.key("attenuation"), a)?;
            if v.min_element() < 0.0 || v == DVec3::ZERO {
                return Err(self.err(
                    &at.key("attenuation"),
                    "attenuation factors must be non-negative and not all zero",
                ));
            }
            light.attenuation = v.as_vec3().to_array();
        }
        if spot {
            let d = self.vec3(
                &at.key("spot_direction"),
                l.spot_direction.unwrap_or([0.0, 0.0, -1.0]),
            )?;
            if d == DVec3::ZERO {
                return Err(self.err(
                    &at.key("spot_direction"),
                    "the spot direction cannot be [0, 0, 0]",
                ));
            }
            light.spot_direction = d.as_vec3();
            if let Some(e) = l.spot_exponent {
                let e = self.f32(&at.key("spot_exponent"), e)?;
                if !(0.0..=128.0).contains(&e) {
                    return Err(self.err(
                        &at.key("spot_exponent"),
                        "spot_exponent must be in [0, 128]",
                    ));
                }
                light.spot_exponent = e;
            }
            let cutoff = self.f32(&at.key("spot_cutoff"), l.spot_cutoff.unwrap_or(45.0))?;
            if !(0.0..=90.0).contains(&cutoff) {
                return Err(self.err(
                    &at.key("spot_cutoff"),
                    "spot_cutoff must be in [0, 90] degrees",
                ));
            }
            light.spot_cutoff = cutoff;
        }
        let space = match l.space.as_deref() {
            None | Some("world") => LightSpace::World,
            Some("eye") => LightSpace::Eye,
            Some(other) => {
                return Err(self.err(
                    &at.key("space"),
                    format!("unknown light space `{other}`; expected world or eye"),
                ));
            }
        };
        let shadow = match &l.shadow {
            None | Some(f::LightShadow::On(false)) => None,
            Some(f::LightShadow::On(true)) => Some(self.shadow_spec(None, &at.key("shadow"))?),
            Some(f::LightShadow::Table(t)) => Some(self.shadow_spec(Some(t), &at.key("shadow"))?),
        };
        let transform = match &l.transform {
            Some(ops) => self.ops(ops, &at.key("transform"))?,
            None => Vec::new(),
        };
        Ok(SceneLight {
            light,
            space,
            shadow,
            transform,
        })
    }

    fn shadow_spec(&self, t: Option<&f::ShadowTable>, at: &KeyPath) -> Result<ShadowSpec> {
        let empty = f::ShadowTable {
            size: None,
            kind: None,
            bias: None,
            pcf: None,
            fovy: None,
            near: None,
            far: None,
            center: None,
            up: None,
        };
        let t = t.unwrap_or(&empty);
        let size = t.size.unwrap_or(1024);
        if !(1..=8192).contains(&size) {
            return Err(self.err(
                &at.key("size"),
                format!("a shadow buffer of {size}x{size} is not 1 to 8192 on a side"),
            ));
        }
        let kind = match t.kind.as_deref() {
            None | Some("auto") => ShadowKind::Auto,
            Some("perspective") => ShadowKind::Perspective,
            Some("ortho") => ShadowKind::Ortho,
            Some("cube") => ShadowKind::Cube,
            Some(other) => {
                return Err(self.err(
                    &at.key("kind"),
                    format!("unknown shadow buffer kind `{other}`; expected auto, perspective, ortho or cube"),
                ));
            }
        };
        let [factor, units] = t.bias.unwrap_or([1.5, 2.0]);
        let pcf = t.pcf.unwrap_or(1);
        if !(1..=8).contains(&pcf) {
            return Err(self.err(&at.key("pcf"), "pcf must be 1 to 8 (samples on a side)"));
        }
        let opt = |key: &str, v: Option<f64>| v.map(|x| self.finite(&at.key(key), x)).transpose();
        let fovy = opt("fovy", t.fovy)?;
        if let Some(f) = fovy
            && !(f > 0.0 && f < 180.0)
        {
            return Err(self.err(&at.key("fovy"), "fovy must be between 0 and 180 degrees"));
        }
        let (near, far) = (opt("near", t.near)?, opt("far", t.far)?);
        if let (Some(n), Some(f)) = (near, far)
            && !(n > 0.0 && f > n)
        {
            return Err(self.err(&at.key("near"), "near and far must satisfy 0 < near < far"));
        }
        Ok(ShadowSpec {
            size,
            kind,
            bias: PolygonOffset {
                factor: self.f32(&at.key("bias").index(0), factor)?,
                units: self.f32(&at.key("bias").index(1), units)?,
            },
            pcf,
            fovy,
            near,
            far,
            center: t
                .center
                .map(|c| self.vec3(&at.key("center"), c))
                .transpose()?
                .map(|c| c.as_vec3()),
            up: t
                .up
                .map(|c| self.vec3(&at.key("up"), c))
                .transpose()?
                .map(|c| c.as_vec3()),
        })
    }

    fn planar_shadow(
        &self,
        p: &f::PlanarShadow,
        lights: &[SceneLight],
        objects: &[Object],
        at: &KeyPath,
    ) -> Result<PlanarShadow> {
        let light = lights.get(p.light).ok_or_else(|| {
            self.err(
                &at.key("light"),
                format!(
                    "there is no light {} (the scene has {})",
                    p.light,
                    lights.len()
                ),
            )
        })?;
        if light.space != LightSpace::World {
            return Err(self.err(
                &at.key("light"),
                "a projected shadow needs a light in world space",
            ));
        }
        let index_of = |key: KeyPath, name: &str| {
            objects
                .iter()
                .position(|o| o.name.as_deref() == Some(name))
                .ok_or_else(|| {
                    let names: Vec<&str> =
                        objects.iter().filter_map(|o| o.name.as_deref()).collect();
                    self.err(
                        &key,
                        format!("no object named `{name}` (named: {})", names.join(", ")),
                    )
                })
        };
        let receiver = index_of(at.key("receiver"), &p.receiver)?;
        let casters = match &p.casters {
            Some(names) => names
                .iter()
                .enumerate()
                .map(|(i, n)| index_of(at.key("casters").index(i), n))
                .collect::<Result<Vec<_>>>()?,
            None => (0..objects.len()).filter(|&i| i != receiver).collect(),
        };
        let point = self.vec3(&at.key("plane").key("point"), p.plane.point)?;
        let normal = self.vec3(&at.key("plane").key("normal"), p.plane.normal)?;
        // Checked at frame 0 here; a moving light is checked as it moves.
        let position = light
            .at(0.0)
            .map_err(|e| self.err(&at.key("light"), e.to_string()))?;
        crate::shadow::planar_shadow(position.position.as_dvec4(), point, normal)
            .map_err(|e| self.err(&at.key("plane"), e.to_string()))?;
        let color = p
            .color
            .as_ref()
            .map(|c| self.unit_color(&at.key("color"), c))
            .transpose()?;
        let [factor, units] = p.offset.unwrap_or([-1.0, -1.0]);
        Ok(PlanarShadow {
            light: p.light,
            receiver,
            casters,
            point,
            normal,
            color,
            offset: PolygonOffset {
                factor: self.f32(&at.key("offset").index(0), factor)?,
                units: self.f32(&at.key("offset").index(1), units)?,
            },
        })
    }

    fn material(&self, m: &f::Material, at: &KeyPath) -> Result<Material> {
        let d = Material::default();
        let shininess = match m.shininess {
            None => d.shininess,
            Some(s) => {
                let s = self.f32(&at.key("shininess"), s)?;
                if !(0.0..=128.0).contains(&s) {
                    return Err(self.err(&at.key("shininess"), "shininess must be in [0, 128]"));
                }
                s
            }
        };
        Ok(Material {
            ambient: self.opt_color(&at.key("ambient"), m.ambient.as_ref(), d.ambient)?,
            diffuse: self.opt_color(&at.key("diffuse"), m.diffuse.as_ref(), d.diffuse)?,
            specular: self.opt_color(&at.key("specular"), m.specular.as_ref(), d.specular)?,
            emission: self.opt_color(&at.key("emission"), m.emission.as_ref(), d.emission)?,
            shininess,
        })
    }

    // ---- textures ----------------------------------------------------------

    fn load(&self, at: &KeyPath, file: &str) -> Result<(TexImage, Format)> {
        let path = self.dir.join(file);
        if let Some(hit) = self.images.borrow().get(&path) {
            return Ok(hit.clone());
        }
        let loaded = load_image(&path, RowOrder::BottomUp).map_err(|e| {
            let reason = match &e {
                Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
                    "no such file".to_string()
                }
                Error::Io { source, .. } => source.to_string(),
                Error::Image { message, .. } => message.clone(),
                other => other.to_string(),
            };
            self.err(
                at,
                format!("cannot load image {}: {reason}", path.display()),
            )
        })?;
        self.images.borrow_mut().insert(path, loaded.clone());
        Ok(loaded)
    }

    fn texture(&self, name: &str, t: &f::Texture, at: &KeyPath) -> Result<SceneTexture> {
        let sources = [t.file.is_some(), t.procedural.is_some(), t.cube.is_some()];
        match sources.iter().filter(|s| **s).count() {
            0 => {
                return Err(self.err(
                    at,
                    "a texture needs a `file`, a `procedural` or a `cube` source",
                ));
            }
            1 => {}
            _ => {
                return Err(self.err(
                    at,
                    "a texture has one source: `file`, `procedural` or `cube`",
                ));
            }
        }
        if let Some(cube) = &t.cube {
            return self.cube_texture(name, t, cube, at);
        }
        for (key, given) in [
            ("blur", t.blur.is_some()),
            ("blur_size", t.blur_size.is_some()),
            ("seamless", t.seamless.is_some()),
        ] {
            if given {
                return Err(self.err(&at.key(key), format!("`{key}` applies to cube maps only")));
            }
        }
        let (level0, natural) = match (&t.file, &t.procedural) {
            (Some(_), Some(_)) | (None, None) => unreachable!("one source, checked above"),
            (Some(file), None) => {
                if t.size.is_some() {
                    return Err(self.err(
                        &at.key("size"),
                        "`size` applies to procedural textures only",
                    ));
                }
                self.load(&at.key("file"), file)?
            }
            (None, Some(kind)) => {
                let size_at = at.key("size");
                let (w, h) = match t.size {
                    Some([w, h]) => {
                        crate::texture::TexImage::filled(w, h, [0; 4])
                            .map_err(|e| self.err(&size_at, e.to_string()))?;
                        (w, h)
                    }
                    None => (64, 64),
                };
                let image = match kind.as_str() {
                    "checkerboard" => procedural::checkerboard_sized(w, h),
                    "fake_sphere" => procedural::fake_sphere(w, h),
                    other => {
                        return Err(self.err(
                            &at.key("procedural"),
                            format!(
                                "unknown procedural texture `{other}`; expected checkerboard or fake_sphere"
                            ),
                        ));
                    }
                }
                .map_err(|e| self.err(&size_at, e.to_string()))?;
                (image, Format::Rgb)
            }
        };
        let format = self.format(t, at, natural)?;
        let sampler = self.sampler(t, at)?;
        let mut texture = Texture::new(format, level0);
        let needs = sampler.min_filter.uses_mipmaps();
        match &t.mipmaps {
            None if needs => texture = texture.with_box_mipmaps(),
            None => {}
            Some(f::Mipmaps::Generated(kind)) => match kind.as_str() {
                "box" => texture = texture.with_box_mipmaps(),
                "none" => {}
                other => {
                    return Err(self.err(
                        &at.key("mipmaps"),
                        format!("unknown mipmaps `{other}`; expected \"box\", \"none\" or a list of files"),
                    ));
                }
            },
            Some(f::Mipmaps::Files(files)) => {
                let mut levels = vec![texture.levels()[0].clone()];
                for (i, file) in files.iter().enumerate() {
                    levels.push(self.load(&at.key("mipmaps").index(i), file)?.0);
                }
                texture = Texture::from_levels(format, levels)
                    .map_err(|e| self.err(&at.key("mipmaps"), e.to_string()))?;
            }
        }
        if Sampler::new(&texture, &sampler, 0.0).is_none() {
            let (w, h) = (texture.width(), texture.height());
            let message = if sampler.base_level as usize >= texture.levels().len() {
                format!(
                    "base_level {} is beyond the texture's {} levels",
                    sampler.base_level,
                    texture.levels().len()
                )
            } else if needs {
                format!(
                    "min_filter needs mip levels down to 1x1 from {w}x{h}, but the texture has {}: \
                     give mipmaps = \"box\", more level files, or a max_level",
                    texture.levels().len()
                )
            } else {
                "the texture is incomplete".to_string()
            };
            return Err(self.err(at, message));
        }
        Ok(SceneTexture {
            name: name.to_string(),
            texture: Arc::new(texture),
            sampler,
            seamless: false,
            dynamic: None,
        })
    }

    /// A cube map: six files, a cross, a strip, or rendered from the scene.
    fn cube_texture(
        &self,
        name: &str,
        t: &f::Texture,
        c: &f::CubeSource,
        at: &KeyPath,
    ) -> Result<SceneTexture> {
        use crate::texture::cubemap::{self, Layout};
        let cat = at.key("cube");
        let files = [&c.posx, &c.negx, &c.posy, &c.negy, &c.posz, &c.negz];
        let kinds = [
            files.iter().any(|f| f.is_some()),
            c.cross.is_some(),
            c.strip.is_some(),
            c.render.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(self.err(
                &cat,
                "a cube map has six faces (posx … negz), a `cross`, a `strip` or a `render`, one of them",
            ));
        }
        if t.size.is_some() {
            return Err(self.err(
                &at.key("size"),
                "`size` applies to procedural textures only",
            ));
        }
        if let Some(f::Mipmaps::Files(_)) = &t.mipmaps {
            return Err(self.err(&at.key("mipmaps"), "mip level files apply to 2-D textures"));
        }
        // Faces are read top row first: GL's cube-face orientation (table 3.20).
        let load_top_down = |key: KeyPath, file: &str| -> Result<(TexImage, Format)> {
            let path = self.dir.join(file);
            load_image(&path, RowOrder::TopDown).map_err(|e| {
                self.err(
                    &key,
                    format!("cannot load image {}: {}", path.display(), image_reason(&e)),
                )
            })
        };
        let mut dynamic = None;
        let (faces, natural): ([TexImage; 6], Format) = if kinds[0] {
            let mut faces = Vec::with_capacity(6);
            let mut format = Format::Rgb;
            for (face, file) in crate::texture::CubeFace::ALL.iter().zip(files) {
                let key = cat.key(face.name());
                let Some(file) = file else {
                    return Err(self.err(
                        &cat,
                        format!("the cube map's `{}` face is missing", face.name()),
                    ));
                };
                let (image, f) = load_top_down(key, file)?;
                format = f;
                faces.push(image);
            }
            (faces.try_into().expect("six faces"), format)
        } else if let Some(render) = &c.render {
            let rat = cat.key("render");
            let size = render.size.unwrap_or(256);
            if !(1..=4096).contains(&size) {
                return Err(self.err(&rat.key("size"), "size must be 1 to 4096"));
            }
            let (near, far) = (render.near.unwrap_or(0.05), render.far.unwrap_or(100.0));
            let (near, far) = self.near_far(&rat, near, far, true)?;
            dynamic = Some(DynamicCube {
                at: self.vec3(&rat.key("at"), render.at)?.as_vec3(),
                size,
                hide: render.hide.clone(),
                near,
                far,
                mipmaps: false,
                blur: None,
            });
            let black = || TexImage::filled(size, size, [0, 0, 0, 255]).expect("a valid size");
            (
                [black(), black(), black(), black(), black(), black()],
                Format::Rgb,
            )
        } else {
            let (key, file, layout) = match (&c.cross, &c.strip) {
                (Some(f), _) => (cat.key("cross"), f, None),
                (_, Some(f)) => (cat.key("strip"), f, Some(Layout::Strip)),
                _ => unreachable!("one kind, checked above"),
            };
            let (image, format) = load_top_down(key.clone(), file)?;
            let layout = layout.unwrap_or(if image.width() >= image.height() {
                Layout::HorizontalCross
            } else {
                Layout::VerticalCross
            });
            let faces =
                cubemap::split(&image, layout).map_err(|e| self.err(&key, e.to_string()))?;
            (faces, format)
        };
        let format = self.format(t, at, natural)?;
        let mut texture =
            Texture::cube(format, faces).map_err(|e| self.err(&cat, e.to_string()))?;
        let mut sampler = self.sampler(t, at)?;
        // REPEAT makes no sense on a cube face: unless told, clamp to the edge.
        if t.wrap.is_none() && t.wrap_s.is_none() {
            sampler.wrap_s = Wrap::ClampToEdge;
        }
        if t.wrap.is_none() && t.wrap_t.is_none() {
            sampler.wrap_t = Wrap::ClampToEdge;
        }
        if let Some(angle) = t.blur {
            let angle = self.f32(&at.key("blur"), angle)?;
            let size = t.blur_size.unwrap_or(32);
            texture = cubemap::blurred(&texture, angle, size)
                .map_err(|e| self.err(&at.key("blur"), e.to_string()))?;
        }
        let wants_mipmaps = match &t.mipmaps {
            None => sampler.min_filter.uses_mipmaps(),
            Some(f::Mipmaps::Generated(kind)) if kind == "box" => true,
            Some(f::Mipmaps::Generated(kind)) if kind == "none" => false,
            Some(f::Mipmaps::Generated(other)) => {
                return Err(self.err(
                    &at.key("mipmaps"),
                    format!("unknown mipmaps `{other}`; expected \"box\" or \"none\""),
                ));
            }
            Some(f::Mipmaps::Files(_)) => unreachable!("refused above"),
        };
        if wants_mipmaps {
            texture = texture.with_box_mipmaps();
        }
        if crate::texture::CubeSampler::new(&texture, &sampler, 0.0, false).is_none() {
            return Err(self.err(
                at,
                "min_filter needs mip levels the cube map does not have: give mipmaps = \"box\"",
            ));
        }
        if let Some(d) = &mut dynamic {
            d.mipmaps = wants_mipmaps;
            d.blur = t.blur.map(|b| (b as f32, t.blur_size.unwrap_or(32)));
        }
        Ok(SceneTexture {
            name: name.to_string(),
            texture: Arc::new(texture),
            sampler,
            seamless: t.seamless.unwrap_or(false),
            dynamic,
        })
    }

    /// The texture's `format`, or `natural` (what its image holds) when
    /// the file gives none.
    fn format(&self, t: &f::Texture, at: &KeyPath, natural: Format) -> Result<Format> {
        match &t.format {
            None => Ok(natural),
            Some(name) => self.named(
                &at.key("format"),
                name,
                Format::parse,
                Format::NAMES,
                "texture format",
            ),
        }
    }

    fn sampler(&self, t: &f::Texture, at: &KeyPath) -> Result<SamplerParams> {
        let d = SamplerParams::default();
        let wrap = |key: &str, v: &Option<String>, fallback: Wrap| -> Result<Wrap> {
            v.as_ref().map_or(Ok(fallback), |name| {
                self.named(&at.key(key), name, Wrap::parse, Wrap::NAMES, "wrap mode")
            })
        };
        let both = wrap("wrap", &t.wrap, d.wrap_s)?;
        if t.wrap.is_some() && (t.wrap_s.is_some() || t.wrap_t.is_some()) {
            return Err(self.err(
                &at.key("wrap"),
                "give `wrap` for both, or `wrap_s` and `wrap_t`, not both",
            ));
        }
        if t.filter.is_some() && (t.mag_filter.is_some() || t.min_filter.is_some()) {
            return Err(self.err(
                &at.key("filter"),
                "give `filter` for both, or `mag_filter` and `min_filter`, not both",
            ));
        }
        let (mut mag, mut min) = (d.mag_filter, d.min_filter);
        if let Some(name) = &t.filter {
            mag = self.named(
                &at.key("filter"),
                name,
                MagFilter::parse,
                MagFilter::NAMES,
                "filter",
            )?;
            min = match mag {
                MagFilter::Nearest => MinFilter::Nearest,
                MagFilter::Linear => MinFilter::Linear,
            };
        }
        if let Some(name) = &t.mag_filter {
            mag = self.named(
                &at.key("mag_filter"),
                name,
                MagFilter::parse,
                MagFilter::NAMES,
                "magnification filter",
            )?;
        }
        if let Some(name) = &t.min_filter {
            min = self.named(
                &at.key("min_filter"),
                name,
                MinFilter::parse,
                MinFilter::NAMES,
                "minification filter",
            )?;
        }
        let lod = |key: &str, v: Option<f64>, fallback: f32| -> Result<f32> {
            v.map_or(Ok(fallback), |v| self.f32(&at.key(key), v))
        };
        let border =
            self.opt_color(&at.key("border_color"), t.border_color.as_ref(), Vec4::ZERO)?;
        let params = SamplerParams {
            wrap_s: wrap("wrap_s", &t.wrap_s, both)?,
            wrap_t: wrap("wrap_t", &t.wrap_t, both)?,
            mag_filter: mag,
            min_filter: min,
            border_color: border.to_array(),
            lod_bias: lod("lod_bias", t.lod_bias, d.lod_bias)?,
            min_lod: lod("min_lod", t.min_lod, d.min_lod)?,
            max_lod: lod("max_lod", t.max_lod, d.max_lod)?,
            base_level: t.base_level.unwrap_or(d.base_level),
            max_level: t.max_level.unwrap_or(d.max_level),
        };
        if params.base_level > params.max_level {
            return Err(self.err(
                &at.key("base_level"),
                "base_level must not exceed max_level",
            ));
        }
        if params.min_lod > params.max_lod {
            return Err(self.err(&at.key("min_lod"), "min_lod must not exceed max_lod"));
        }
        Ok(params)
    }

    fn texture_ref(&self, at: &KeyPath, name: &str) -> Result<SceneTexture> {
        self.textures.get(name).cloned().ok_or_else(|| {
            let defined: Vec<&str> = self.textures.keys().map(String::as_str).collect();
            let list = if defined.is_empty() {
                "the scene defines no [textures]".to_string()
            } else {
                format!("defined: {}", defined.join(", "))
            };
            self.err(at, format!("no texture named `{name}` ({list})"))
        })
    }

    // ---- objects -----------------------------------------------------------

    fn object(&self, o: &f::Object, scene_lit: bool, at: &KeyPath) -> Result<Object> {
        let mut state = DrawState::new(1, 1);
        fn name_of<'o>(
            at: &KeyPath,
            key: &str,
            v: &'o Option<String>,
        ) -> Option<(KeyPath, &'o str)> {
            v.as_ref().map(|n| (at.key(key), n.as_str()))
        }
        if let Some((k, n)) = name_of(at, "shading", &o.shading) {
            state.shade_model =
                self.named(&k, n, ShadeModel::parse, ShadeModel::NAMES, "shading")?;
        }
        state.normalize = o.normalize.unwrap_or(true);
        state.depth = DepthState {
            test: o.depth_test.unwrap_or(true),
            func: match name_of(at, "depth_func", &o.depth_func) {
                Some((k, n)) => self.named(
                    &k,
                    n,
                    CompareFunc::parse,
                    CompareFunc::NAMES,
                    "depth function",
                )?,
                None => CompareFunc::Less,
            },
            write: o.depth_write.unwrap_or(true),
        };
        state.cull = match name_of(at, "cull", &o.cull) {
            None => None,
            Some((_, "none")) => None,
            Some((k, n)) => Some(self.named(
                &k,
                n,
                CullFace::parse,
                CullFace::NAMES,
                "cull mode (or none)",
            )?),
        };
        if let Some((k, n)) = name_of(at, "front_face", &o.front_face) {
            state.front_face =
                self.named(&k, n, FrontFace::parse, FrontFace::NAMES, "front face")?;
        }
        if let Some([factor, units]) = o.polygon_offset {
            let k = at.key("polygon_offset");
            state.polygon_offset = Some(PolygonOffset {
                factor: self.f32(&k.index(0), factor)?,
                units: self.f32(&k.index(1), units)?,
            });
        }
        if let Some(b) = &o.blend {
            let k = at.key("blend");
            state.blend = Some(Blend {
                src: self.named(
                    &k.key("src"),
                    &b.src,
                    BlendFactor::parse,
                    BlendFactor::NAMES,
                    "blend factor",
                )?,
                dst: self.named(
                    &k.key("dst"),
                    &b.dst,
                    BlendFactor::parse,
                    BlendFactor::NAMES,
                    "blend factor",
                )?,
                color: self.opt_unit_color(&k.key("color"), b.color.as_ref(), Vec4::ZERO)?,
            });
            if b.dst == "src_alpha_saturate" {
                return Err(self.err(
                    &k.key("dst"),
                    "src_alpha_saturate is a source factor only (GL 1.5 table 4.2)",
                ));
            }
        }
        if let Some(a) = &o.alpha_test {
            let k = at.key("alpha_test");
            state.alpha_test = Some(AlphaTest {
                func: self.named(
                    &k.key("func"),
                    &a.func,
                    CompareFunc::parse,
                    CompareFunc::NAMES,
                    "alpha function",
                )?,
                reference: self.f32(&k.key("reference"), a.reference)?,
            });
        }
        if let Some(mask) = o.color_mask {
            state.color_mask = mask;
        }
        let mut env = TexEnv::default();
        if let Some((k, n)) = name_of(at, "texture_env", &o.texture_env) {
            env.mode = self.named(
                &k,
                n,
                TexEnvMode::parse,
                TexEnvMode::NAMES,
                "texture environment",
            )?;
        }
        env.color = self.opt_unit_color(&at.key("env_color"), o.env_color.as_ref(), Vec4::ZERO)?;
        let material = |key: &str, v: &Option<String>| -> Result<Material> {
            match v {
                None => Ok(Material::default()),
                Some(n) => self.materials.get(n).copied().ok_or_else(|| {
                    let defined: Vec<&str> = self.materials.keys().map(String::as_str).collect();
                    self.err(
                        &at.key(key),
                        format!("no material named `{n}` (defined: {})", defined.join(", ")),
                    )
                }),
            }
        };
        let front = material("material", &o.material)?;
        let back = if o.back_material.is_some() {
            material("back_material", &o.back_material)?
        } else {
            front
        };
        let transform = match &o.transform {
            Some(ops) => self.ops(ops, &at.key("transform"))?,
            None => Vec::new(),
        };
        let color = self.opt_unit_color(&at.key("color"), o.color.as_ref(), Vec4::ONE)?;
        let texture = match &o.texture {
            Some(n) => Some(self.texture_ref(&at.key("texture"), n)?),
            None => None,
        };
        let draws = self.draws(o, texture.as_ref(), color, at)?;
        for d in &draws {
            if let (Some(t), TexEnvMode::Decal) = (&d.texture, env.mode)
                && !matches!(t.texture.format(), Format::Rgb | Format::Rgba)
            {
                return Err(self.err(
                    &at.key("texture_env"),
                    format!(
                        "DECAL is undefined for the {:?} texture `{}` (GL 1.5 table 3.22): \
                             it needs an RGB or RGBA texture",
                        t.texture.format(),
                        t.name
                    ),
                ));
            }
        }
        let unit0 = self.unit_setup(o.texgen.as_ref(), o.texture_matrix.as_ref(), at)?;
        let mut units = Vec::new();
        for (i, u) in o.units.iter().flatten().enumerate() {
            let uat = at.key("units").index(i);
            if i + 2 > crate::pipeline::MAX_TEXTURE_UNITS {
                return Err(self.err(
                    &uat,
                    format!(
                        "an object has at most {} texture units",
                        crate::pipeline::MAX_TEXTURE_UNITS
                    ),
                ));
            }
            let mut env = TexEnv::default();
            if let Some(name) = &u.env {
                env.mode = self.named(
                    &uat.key("env"),
                    name,
                    TexEnvMode::parse,
                    TexEnvMode::NAMES,
                    "texture environment",
                )?;
            }
            env.color =
                self.opt_unit_color(&uat.key("env_color"), u.env_color.as_ref(), Vec4::ZERO)?;
            units.push(super::ExtraUnit {
                texture: self.texture_ref(&uat.key("texture"), &u.texture)?,
                env,
                setup: self.unit_setup(u.texgen.as_ref(), u.texture_matrix.as_ref(), &uat)?,
            });
        }
        let mut draws = draws;
        if !units.is_empty() {
            // Units without texgen read the object's one set of coordinates.
            for d in &mut draws {
                let mut vertices = d.vertices.to_vec();
                for v in &mut vertices {
                    let tc = v.texcoords[0];
                    v.texcoords.iter_mut().skip(1).for_each(|t| *t = tc);
                }
                d.vertices = vertices.into();
            }
        }
        Ok(Object {
            name: o.name.clone(),
            transform,
            state,
            lit: o.lighting.unwrap_or(scene_lit),
            cast_shadows: o.cast_shadows.unwrap_or(true),
            receive_shadows: o.receive_shadows.unwrap_or(true),
            env,
            unit0,
            units,
            front,
            back,
            draws,
        })
    }

    /// The draws of an object: its blocks, or the groups of its mesh.
    fn draws(
        &self,
        o: &f::Object,
        texture: Option<&SceneTexture>,
        color: Vec4,
        at: &KeyPath,
    ) -> Result<Vec<ObjectDraw>> {
        let kinds = [
            ("cube", o.cube.is_some()),
            ("blocks", o.blocks.is_some()),
            ("mesh", o.mesh.is_some()),
            ("cylinder", o.cylinder.is_some()),
            ("revolution", o.revolution.is_some()),
            ("sphere", o.sphere.is_some()),
            ("octant_sphere", o.octant_sphere.is_some()),
            ("torus", o.torus.is_some()),
            ("cone", o.cone.is_some()),
        ];
        let given: Vec<&str> = kinds.iter().filter(|k| k.1).map(|k| k.0).collect();
        let names: Vec<&str> = kinds.iter().map(|k| k.0).collect();
        match given.len() {
            0 => {
                return Err(self.err(
                    at,
                    format!("an object needs one of {} to draw", names.join(", ")),
                ));
            }
            1 => {}
            _ => {
                return Err(self.err(
                    at,
                    format!(
                        "an object draws one thing, but this one has {}",
                        given.join(" and ")
                    ),
                ));
            }
        }
        if let Some(blocks) = &o.blocks {
            for (key, set) in [
                ("mapping", o.mapping.is_some()),
                ("normals", o.normals.is_some()),
                ("crease", o.crease.is_some()),
                ("faces", !o.faces.is_empty()),
            ] {
                if set {
                    return Err(self.err(
                        &at.key(key),
                        format!("`{key}` applies to meshes and shapes, not to blocks"),
                    ));
                }
            }
            return blocks
                .iter()
                .enumerate()
                .map(|(i, b)| self.block(b, texture, color, &at.key("blocks").index(i)))
                .collect();
        }
        let (mut mesh, file_materials) = self.geometry(o, at)?;
        self.normals(o, &mut mesh, at)?;
        if let Some(m) = &o.mapping {
            let mapping = self.mapping(m, &at.key("mapping"))?;
            mesh::mapping::apply(&mut mesh, &mapping);
        }
        // Face textures: the cube's own `faces` table, or the object's.
        let mut faces: BTreeMap<&str, (&f::CubeFace, KeyPath)> = BTreeMap::new();
        if let Some(c) = &o.cube {
            for (name, face) in &c.faces {
                faces.insert(name, (face, at.key("cube").key("faces").key(name)));
            }
        }
        for (name, face) in &o.faces {
            if faces
                .insert(name, (face, at.key("faces").key(name)))
                .is_some()
            {
                return Err(self.err(
                    &at.key("faces").key(name),
                    format!("face `{name}` is given twice, in `cube.faces` and `faces`"),
                ));
            }
        }
        let groups: Vec<&str> = mesh.groups.iter().map(|g| g.name.as_str()).collect();
        for (name, (_, key)) in &faces {
            if !groups.contains(name) {
                let what = if o.cube.is_some() {
                    "cube face"
                } else {
                    "face group"
                };
                return Err(self.err(
                    key,
                    format!(
                        "unknown {what} `{name}`; this object's are {}",
                        groups.join(", ")
                    ),
                ));
            }
        }
        let own_material = o.material.is_some();
        let mut draws = Vec::with_capacity(mesh.groups.len());
        for (g, group) in mesh.groups.iter().enumerate() {
            let face = faces.get(group.name.as_str());
            let file_material = group.material.as_ref().filter(|_| file_materials);
            let texture = match face.and_then(|(f, key)| f.texture.as_ref().map(|t| (t, key))) {
                Some((name, key)) => Some(self.texture_ref(&key.key("texture"), name)?),
                None => match (texture, file_material.and_then(|m| m.texture.as_ref())) {
                    (Some(t), _) => Some(t.clone()),
                    (None, Some(source)) => {
                        let sampler = file_material.and_then(|m| m.sampler);
                        Some(self.model_texture(source, sampler, at)?)
                    }
                    (None, None) => None,
                },
            };
            let mut vertices = mesh.vertices(g as u32);
            if let Some((f, key)) = face
                && let Some(tc) = f.texcoords
            {
                if vertices.len() != 6 {
                    return Err(self.err(
                        &key.key("texcoords"),
                        "texcoords can be given for the faces of a cube only",
                    ));
                }
                // The quad's corners 0, 1, 2, 3 are fanned as (0, 1, 2), (0, 2, 3).
                for (slot, corner) in [0, 1, 2, 0, 2, 3].into_iter().enumerate() {
                    let tat = key.key("texcoords").index(corner);
                    let st = tc[corner];
                    vertices[slot].texcoords[0] = Vec4::new(
                        self.f32(&tat.index(0), st[0])?,
                        self.f32(&tat.index(1), st[1])?,
                        0.0,
                        1.0,
                    );
                }
            }
            for v in &mut vertices {
                v.color = color;
            }
            if vertices.is_empty() {
                continue;
            }
            draws.push(ObjectDraw {
                primitive: Primitive::Triangles,
                texture,
                material: file_material.filter(|_| !own_material).map(material_of),
                vertices: vertices.into(),
            });
        }
        Ok(draws)
    }

    /// The object's mesh, and whether its file's materials are to be used.
    fn geometry(&self, o: &f::Object, at: &KeyPath) -> Result<(Mesh, bool)> {
        let shape = |key: &str, r: std::result::Result<Mesh, ShapeError>| {
            r.map_err(|e| self.err(&at.key(key), e.to_string()))
        };
        let degrees = |key: &str, v: Option<[f64; 2]>, default: [f64; 2]| -> Result<[f64; 2]> {
            let v = v.unwrap_or(default);
            for (i, x) in v.iter().enumerate() {
                self.finite(&at.key(key).index(i), *x)?;
            }
            Ok(v.map(f64::to_radians))
        };
        if let Some(c) = &o.cube {
            let half = match &c.half {
                None => Vec3::ONE,
                Some(f::Scale::Uniform(h)) => {
                    Vec3::splat(self.f32(&at.key("cube").key("half"), *h)?)
                }
                Some(f::Scale::PerAxis(v)) => self.vec3(&at.key("cube").key("half"), *v)?.as_vec3(),
            };
            if half.min_element() <= 0.0 {
                return Err(self.err(&at.key("cube").key("half"), "half must be positive"));
            }
            return Ok((shapes::box_mesh(half), false));
        }
        if let Some(m) = &o.mesh {
            let (file, materials) = match m {
                f::MeshFile::Path(p) => (p, true),
                f::MeshFile::Table(t) => (&t.file, t.materials.unwrap_or(true)),
            };
            let key = match m {
                f::MeshFile::Path(_) => at.key("mesh"),
                f::MeshFile::Table(_) => at.key("mesh").key("file"),
            };
            let path = self.dir.join(file);
            let ext = path
                .extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase);
            let loaded = match ext.as_deref() {
                Some("obj") => mesh::obj::load(&path),
                Some("gltf" | "glb") => mesh::gltf::load(&path),
                _ => {
                    return Err(self.err(
                        &key,
                        format!(
                            "cannot read {}: meshes are .obj, .gltf or .glb files",
                            path.display()
                        ),
                    ));
                }
            };
            let mesh = loaded.map_err(|e| {
                let reason = match &e {
                    Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
                        format!("cannot load mesh {}: no such file", path.display())
                    }
                    other => format!("cannot load mesh: {other}"),
                };
                self.err(&key, reason)
            })?;
            return Ok((mesh, materials));
        }
        if let Some(c) = &o.cylinder {
            let d = shapes::Cylinder::default();
            let params = shapes::Cylinder {
                radius: c.radius.unwrap_or(d.radius),
                theta: degrees("theta", c.theta, [0.0, 360.0])?,
                z: c.z.unwrap_or(d.z),
                slices: c.slices.unwrap_or(d.slices),
                capped: c.capped.unwrap_or(false),
            };
            return Ok((shape("cylinder", shapes::cylinder(&params))?, false));
        }
        if let Some(r) = &o.revolution {
            let t = match r.t.as_deref() {
                None | Some("height") => shapes::ProfileT::Height,
                Some("arc_length") => shapes::ProfileT::ArcLength,
                Some(other) => {
                    return Err(self.err(
                        &at.key("revolution").key("t"),
                        format!("unknown t `{other}`; expected height or arc_length"),
                    ));
                }
            };
            for (i, p) in r.profile.iter().enumerate() {
                for (k, v) in p.iter().enumerate() {
                    self.finite(&at.key("revolution").key("profile").index(i).index(k), *v)?;
                }
            }
            let params = shapes::Revolution {
                profile: r.profile.clone(),
                theta: degrees("theta", r.theta, [0.0, 360.0])?,
                slices: r.slices.unwrap_or(36),
                t,
            };
            return Ok((shape("revolution", shapes::revolution(&params))?, false));
        }
        if let Some(sp) = &o.sphere {
            let d = shapes::Sphere::default();
            let params = shapes::Sphere {
                radius: sp.radius.unwrap_or(d.radius),
                theta: degrees("theta", sp.theta, [0.0, 360.0])?,
                phi: degrees("phi", sp.phi, [-90.0, 90.0])?,
                slices: sp.slices.unwrap_or(d.slices),
                stacks: sp.stacks.unwrap_or(d.stacks),
            };
            return Ok((shape("sphere", shapes::sphere(&params))?, false));
        }
        if let Some(oc) = &o.octant_sphere {
            let mesh =
                shapes::octant_sphere(oc.radius.unwrap_or(1.0), oc.subdivisions.unwrap_or(12));
            return Ok((shape("octant_sphere", mesh)?, false));
        }
        if let Some(t) = &o.torus {
            let mesh = shapes::torus(
                t.major.unwrap_or(1.0),
                t.minor.unwrap_or(0.35),
                t.slices.unwrap_or(48),
                t.stacks.unwrap_or(24),
            );
            return Ok((shape("torus", mesh)?, false));
        }
        let c = o.cone.as_ref().expect("one geometry is given");
        let mesh = shapes::cone(
            c.radius.unwrap_or(1.0),
            c.height.unwrap_or(2.0),
            c.slices.unwrap_or(36),
            c.capped.unwrap_or(false),
        );
        Ok((shape("cone", mesh)?, false))
    }

    /// Computes the normals the object asks for, or that its mesh lacks.
    fn normals(&self, o: &f::Object, mesh: &mut Mesh, at: &KeyPath) -> Result<()> {
        let crease = match o.crease {
            None => 60.0,
            Some(c) => {
                let c = self.f32(&at.key("crease"), c)?;
                if !(0.0..=180.0).contains(&c) {
                    return Err(self.err(&at.key("crease"), "crease must be in [0, 180] degrees"));
                }
                c
            }
        };
        match o.normals.as_deref() {
            None if mesh.has_normals() => {}
            None | Some("smooth") => mesh.compute_normals(Normals::Smooth { crease }),
            Some("flat") => mesh.compute_normals(Normals::Flat),
            Some("file") => {
                if !mesh.has_normals() {
                    return Err(self.err(
                        &at.key("normals"),
                        "normals = \"file\", but the mesh has no normals for every corner",
                    ));
                }
            }
            Some(other) => {
                return Err(self.err(
                    &at.key("normals"),
                    format!("unknown normals `{other}`; expected file, flat or smooth"),
                ));
            }
        }
        Ok(())
    }

    fn mapping(&self, m: &f::Mapping, at: &KeyPath) -> Result<mesh::mapping::Mapping> {
        use mesh::mapping::{Axis, Method, Surface};
        let surface = self.named(
            &at.key("type"),
            &m.kind,
            Surface::parse,
            Surface::NAMES,
            "mapping",
        )?;
        let mut mapping = mesh::mapping::Mapping::new(surface);
        if let Some(name) = &m.method {
            if !matches!(surface, Surface::Cylindrical | Surface::Spherical) {
                return Err(self.err(
                    &at.key("method"),
                    "`method` applies to cylindrical and spherical mappings",
                ));
            }
            mapping.method = self.named(
                &at.key("method"),
                name,
                Method::parse,
                Method::NAMES,
                "mapping method",
            )?;
        }
        if let Some(name) = &m.axis {
            mapping.axis = self.named(&at.key("axis"), name, Axis::parse, Axis::NAMES, "axis")?;
        }
        if let Some(c) = m.center {
            mapping.center = Some(self.vec3(&at.key("center"), c)?.as_vec3());
        }
        Ok(mapping)
    }

    /// A texture that came with a model file, loaded once.
    fn model_texture(
        &self,
        source: &ImageSource,
        sampler: Option<SamplerParams>,
        at: &KeyPath,
    ) -> Result<SceneTexture> {
        let (name, image, format) = match source {
            ImageSource::File(path) => {
                let key = path.display().to_string();
                if let Some(t) = self.model_textures.borrow().get(&key) {
                    return Ok(t.clone());
                }
                let (image, format) = load_image(path, RowOrder::BottomUp).map_err(|e| {
                    self.err(
                        &at.key("mesh"),
                        format!("cannot load the model's texture: {e}"),
                    )
                })?;
                (key, image, format)
            }
            ImageSource::Decoded {
                name,
                width,
                height,
                rgba,
                format,
            } => {
                if let Some(t) = self.model_textures.borrow().get(name) {
                    return Ok(t.clone());
                }
                let texels = rgba
                    .chunks_exact(4)
                    .map(|p| [p[0], p[1], p[2], p[3]])
                    .collect();
                let image = TexImage::new(*width, *height, texels)
                    .map_err(|e| {
                        self.err(&at.key("mesh"), format!("the model's texture {name}: {e}"))
                    })?
                    .flipped();
                (name.clone(), image, *format)
            }
        };
        let sampler = sampler.unwrap_or(SamplerParams {
            min_filter: MinFilter::LinearMipmapLinear,
            ..SamplerParams::default()
        });
        let mut texture = Texture::new(format, image);
        if sampler.min_filter.uses_mipmaps() {
            texture = texture.with_box_mipmaps();
        }
        let t = SceneTexture {
            name: name.clone(),
            texture: Arc::new(texture),
            sampler,
            seamless: false,
            dynamic: None,
        };
        self.model_textures.borrow_mut().insert(name, t.clone());
        Ok(t)
    }

    /// Sets the current colour, normal and texture coordinate that are given
    /// (`glColor`, `glNormal`, `glTexCoord`).
    fn attributes(
        &self,
        at: &KeyPath,
        current: &mut Vertex,
        color: Option<&[f64]>,
        normal: Option<[f64; 3]>,
        texcoord: Option<&[f64]>,
    ) -> Result<()> {
        if let Some(c) = color {
            current.color = self.unit_color(&at.key("color"), c)?;
        }
        if let Some(n) = normal {
            current.normal = self.vec3(&at.key("normal"), n)?.as_vec3();
        }
        if let Some(t) = texcoord {
            current.texcoords[0] =
                self.vector(&at.key("texcoord"), t, 1, Vec4::W, "a texture coordinate")?;
        }
        Ok(())
    }

    fn block(
        &self,
        b: &f::Block,
        texture: Option<&SceneTexture>,
        color: Vec4,
        at: &KeyPath,
    ) -> Result<ObjectDraw> {
        let primitive = self.named(
            &at.key("primitive"),
            &b.primitive,
            Primitive::parse,
            Primitive::NAMES,
            "primitive",
        )?;
        let texture = match &b.texture {
            Some(n) => Some(self.texture_ref(&at.key("texture"), n)?),
            None => texture.cloned(),
        };
        // GL's current state: each attribute persists until a vertex changes it.
        let mut current = Vertex::new(0.0, 0.0, 0.0).color(color);
        self.attributes(
            at,
            &mut current,
            b.color.as_deref(),
            b.normal,
            b.texcoord.as_deref(),
        )?;
        let mut vertices = Vec::with_capacity(b.vertices.len());
        for (i, v) in b.vertices.iter().enumerate() {
            let vat = at.key("vertices").index(i);
            self.attributes(
                &vat,
                &mut current,
                v.color.as_deref(),
                v.normal,
                v.texcoord.as_deref(),
            )?;
            // glVertex2f/3f/4f: z = 0 and w = 1 unless given.
            let p = self.vector(&vat.key("position"), &v.position, 2, Vec4::W, "a position")?;
            vertices.push(Vertex {
                position: p,
                ..current
            });
        }
        let needed = match primitive {
            Primitive::Quads | Primitive::QuadStrip => 4,
            Primitive::Points => 1,
            Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => 2,
            _ => 3,
        };
        if vertices.len() < needed {
            return Err(self.err(
                &at.key("vertices"),
                format!(
                    "{} need at least {needed} vertices, not {}",
                    b.primitive,
                    vertices.len()
                ),
            ));
        }
        Ok(ObjectDraw {
            primitive,
            texture,
            material: None,
            vertices: vertices.into(),
        })
    }
}

/// A model file's material in fixed-function terms; what it does not give
/// is GL's default (an ambient colour defaults to the diffuse one).
fn material_of(m: &MeshMaterial) -> Material {
    let d = Material::default();
    Material {
        ambient: m.ambient.or(m.diffuse).unwrap_or(d.ambient),
        diffuse: m.diffuse.unwrap_or(d.diffuse),
        specular: m.specular.unwrap_or(d.specular),
        emission: m.emission.unwrap_or(d.emission),
        shininess: m.shininess.unwrap_or(d.shininess),
    }
}

/// Why an image did not load, without repeating its path.
fn image_reason(e: &Error) -> String {
    match e {
        Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            "no such file".to_string()
        }
        Error::Io { source, .. } => source.to_string(),
        Error::Image { message, .. } => message.clone(),
        other => other.to_string(),
    }
}

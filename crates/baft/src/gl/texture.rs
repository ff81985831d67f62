//! Texture objects, units, the texture environment and texgen
//! (GL 1.5 §3.8, §2.11.4).

use std::collections::HashMap;
use std::sync::Arc;

use glam::Vec4;

use super::*;
use crate::pipeline::{DepthCompare, TexEnv, TexEnvMode, TexGen, TexGenMode, TextureUnit};
use crate::shadow::ShadowMap;
use crate::texture::{Format, MagFilter, MinFilter, SamplerParams, TexImage, Texture, Wrap};

/// What a texture name is bound as (fixed by its first binding).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    TwoD,
    Cube,
}

/// One texture object: its images per face and level, its parameters,
/// and the pipeline's texture made from them when first drawn with.
#[derive(Clone, Debug)]
pub(super) struct TexObject {
    kind: Option<Kind>,
    /// `faces[f][level]`: one face for a 2-D texture, six for a cube map.
    faces: Vec<Vec<Option<(TexImage, Format)>>>,
    params: SamplerParams,
    built: Option<Option<Arc<Texture>>>,
    /// A depth texture's level 0 (`CopyTexImage2D` with
    /// `DEPTH_COMPONENT`): width, height and depths, rows top first.
    depth: Option<Arc<ShadowMap>>,
    /// `TEXTURE_COMPARE_MODE` is `COMPARE_R_TO_TEXTURE`.
    compare: bool,
    compare_func: CompareFunc,
    /// `DEPTH_TEXTURE_MODE`: how a depth (or its comparison) reads.
    depth_mode: Format,
}

impl Default for TexObject {
    fn default() -> Self {
        TexObject {
            kind: None,
            faces: vec![Vec::new(); 6],
            params: SamplerParams::default(),
            built: None,
            depth: None,
            compare: false,
            compare_func: CompareFunc::Lequal,
            depth_mode: Format::Luminance,
        }
    }
}

impl TexObject {
    /// Sets level `level` of face `face` (a colour image: no longer a depth
    /// texture), to be built into the pipeline's texture again.
    fn set_level(&mut self, face: usize, level: usize, image: TexImage, format: Format) {
        let levels = &mut self.faces[face];
        if levels.len() <= level {
            levels.resize(level + 1, None);
        }
        levels[level] = Some((image, format));
        self.depth = None;
        self.built = None;
    }

    /// The pipeline's texture, or `None` where GL would disable the unit:
    /// no image, or a mipmap filter on an incomplete chain (§3.8.10).
    fn texture(&mut self) -> Option<Arc<Texture>> {
        if let Some(built) = &self.built {
            return built.clone();
        }
        let built = self.build().map(Arc::new);
        self.built = Some(built.clone());
        built
    }

    fn build(&self) -> Option<Texture> {
        let kind = self.kind?;
        if let Some(map) = &self.depth {
            // Without the comparison a depth texture reads its depths as
            // DEPTH_TEXTURE_MODE says (to 8 bits: baft's colour texels).
            let ShadowMap::Planar {
                width,
                height,
                depth,
            } = &**map
            else {
                return None;
            };
            let texels = (0..*height as usize)
                .rev()
                .flat_map(|row| &depth[row * *width as usize..][..*width as usize])
                .map(|&d| {
                    let v = (d.clamp(0.0, 1.0) * 255.0).round() as u8;
                    [v, v, v, v]
                })
                .collect();
            let image = TexImage::new(*width, *height, texels).ok()?;
            return Some(Texture::new(self.depth_mode, image));
        }
        let faces = if kind == Kind::Cube { 6 } else { 1 };
        let mipmapped = self.params.min_filter.uses_mipmaps();
        let mut chains = Vec::with_capacity(faces);
        let mut format = None;
        for face in &self.faces[..faces] {
            let mut chain = Vec::new();
            for level in face {
                let Some((image, f)) = level else { break };
                if *format.get_or_insert(*f) != *f {
                    return None;
                }
                chain.push(image.clone());
                if !mipmapped {
                    break;
                }
            }
            if chain.is_empty() {
                return None;
            }
            if mipmapped {
                // Complete: down to 1x1, or to the max level.
                let last = chain.last().expect("not empty");
                let ends = (last.width(), last.height()) == (1, 1)
                    || chain.len() as u32 > self.params.max_level;
                if !ends {
                    return None;
                }
            }
            chains.push(chain);
        }
        let format = format?;
        match kind {
            Kind::TwoD => Texture::from_levels(format, chains.pop()?).ok(),
            Kind::Cube => {
                let faces: [Vec<TexImage>; 6] = chains.try_into().ok()?;
                Texture::cube_from_levels(format, faces).ok()
            }
        }
    }
}

/// The texture objects by name (0 is the default texture of each target).
#[derive(Default)]
pub(super) struct Objects {
    by_name: HashMap<u32, TexObject>,
    next: u32,
}

/// One texture unit's state: its bindings and enables, environment and
/// texgen.
#[derive(Clone, Debug)]
pub(super) struct UnitState {
    pub enabled_2d: bool,
    pub enabled_cube: bool,
    pub bound_2d: u32,
    pub bound_cube: u32,
    pub env: TexEnv,
    pub texgen: TexGen,
    pub gen_enabled: [bool; 4],
    /// The modes set with `glTexGen`, used where enabled.
    pub gen_modes: [TexGenMode; 4],
}

impl Default for UnitState {
    fn default() -> Self {
        UnitState {
            enabled_2d: false,
            enabled_cube: false,
            bound_2d: 0,
            bound_cube: 0,
            env: TexEnv::default(),
            texgen: TexGen::default(),
            gen_enabled: [false; 4],
            gen_modes: [TexGenMode::EyeLinear; 4],
        }
    }
}

/// The kind of texture a binding target (`TEXTURE_2D`, `TEXTURE_CUBE_MAP`)
/// holds.
fn binding(target: GLenum) -> Option<Kind> {
    match target {
        TEXTURE_2D => Some(Kind::TwoD),
        TEXTURE_CUBE_MAP => Some(Kind::Cube),
        _ => None,
    }
}

/// The face index of a `TexImage2D` target, and the kind it belongs to.
fn image_target(target: GLenum) -> Option<(Kind, usize)> {
    match target {
        TEXTURE_2D => Some((Kind::TwoD, 0)),
        TEXTURE_CUBE_MAP_POSITIVE_X..=TEXTURE_CUBE_MAP_NEGATIVE_Z => {
            Some((Kind::Cube, (target - TEXTURE_CUBE_MAP_POSITIVE_X) as usize))
        }
        _ => None,
    }
}

/// The stored format of an internal format (GL 1.5 table 3.16, and the
/// legacy component counts 1–4).
fn internal_format(f: i32) -> Option<Format> {
    Some(match f as GLenum {
        1 | LUMINANCE => Format::Luminance,
        2 | LUMINANCE_ALPHA => Format::LuminanceAlpha,
        3 | RGB | RGB8 => Format::Rgb,
        4 | RGBA | RGBA8 => Format::Rgba,
        ALPHA => Format::Alpha,
        INTENSITY => Format::Intensity,
        _ => return None,
    })
}

impl Context {
    /// `glGenTextures`: `n` names never used before.
    pub fn gen_textures(&mut self, n: usize) -> Vec<u32> {
        if self.inside_begin() {
            return Vec::new();
        }
        (0..n)
            .map(|_| {
                self.textures.next += 1;
                let name = self.textures.next;
                self.textures.by_name.insert(name, TexObject::default());
                name
            })
            .collect()
    }

    /// `glDeleteTextures`: bindings of the deleted names revert to 0.
    pub fn delete_textures(&mut self, names: &[u32]) {
        if self.inside_begin() {
            return;
        }
        for &name in names.iter().filter(|&&n| n != 0) {
            self.textures.by_name.remove(&name);
            for unit in &mut self.units {
                if unit.bound_2d == name {
                    unit.bound_2d = 0;
                }
                if unit.bound_cube == name {
                    unit.bound_cube = 0;
                }
            }
        }
    }

    /// `glActiveTexture(TEXTURE0 + i)`.
    pub fn active_texture(&mut self, unit: GLenum) {
        if self.inside_begin() {
            return;
        }
        match unit.checked_sub(TEXTURE0).map(|u| u as usize) {
            Some(u) if u < UNITS => self.active = u,
            _ => self.fail(INVALID_ENUM),
        }
    }

    /// `glBindTexture`: a name is bound to one target for life
    /// (`INVALID_OPERATION` for the other); binding an unknown name makes it.
    pub fn bind_texture(&mut self, target: GLenum, name: u32) {
        if self.inside_begin() {
            return;
        }
        let Some(kind) = binding(target) else {
            return self.fail(INVALID_ENUM);
        };
        if name != 0 {
            let object = self.textures.by_name.entry(name).or_default();
            match object.kind {
                Some(k) if k != kind => return self.fail(INVALID_OPERATION),
                _ => object.kind = Some(kind),
            }
            self.textures.next = self.textures.next.max(name);
        }
        let unit = &mut self.units[self.active];
        match kind {
            Kind::TwoD => unit.bound_2d = name,
            Kind::Cube => unit.bound_cube = name,
        }
    }

    /// The object bound to `kind` on the active unit (name 0 is the
    /// target's default texture, kept under a key of its own).
    fn bound(&mut self, kind: Kind) -> &mut TexObject {
        let unit = &self.units[self.active];
        let name = match kind {
            Kind::TwoD => unit.bound_2d,
            Kind::Cube => unit.bound_cube,
        };
        // The default textures live at names above every generated one.
        let key = if name == 0 {
            u32::MAX - kind as u32
        } else {
            name
        };
        let object = self.textures.by_name.entry(key).or_default();
        object.kind.get_or_insert(kind);
        object
    }

    /// `glTexImage2D(target, level, internal, width, height, border,
    /// format, UNSIGNED_BYTE, pixels)`: `pixels` rows first-to-last as
    /// uploaded (row 0 is t = 0), each padded to `UNPACK_ALIGNMENT`.
    #[allow(clippy::too_many_arguments)] // GL's own signature
    pub fn tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: i32,
        width: i32,
        height: i32,
        border: i32,
        format: GLenum,
        kind: GLenum,
        pixels: &[u8],
    ) {
        if self.inside_begin() {
            return;
        }
        let Some((object_kind, face)) = image_target(target) else {
            return self.fail(INVALID_ENUM);
        };
        let Some(stored) = internal_format(internal) else {
            return self.fail(INVALID_VALUE);
        };
        let channels = match format {
            LUMINANCE | ALPHA => 1,
            LUMINANCE_ALPHA => 2,
            RGB | BGR => 3,
            RGBA | BGRA => 4,
            _ => return self.fail(INVALID_ENUM),
        };
        if kind != UNSIGNED_BYTE {
            return self.fail(INVALID_ENUM);
        }
        let max = crate::texture::MAX_TEXTURE_SIZE as i32;
        if !(0..=14).contains(&level)
            || border != 0
            || !(1..=max).contains(&width)
            || !(1..=max).contains(&height)
        {
            return self.fail(INVALID_VALUE);
        }
        if object_kind == Kind::Cube && width != height {
            return self.fail(INVALID_VALUE);
        }
        let (w, h) = (width as usize, height as usize);
        let row = (w * channels).next_multiple_of(self.unpack_alignment);
        if pixels.len() < row * (h - 1) + w * channels {
            return self.fail(INVALID_OPERATION);
        }
        let texels = (0..h)
            .flat_map(|j| (0..w).map(move |i| j * row + i * channels))
            .map(|at| {
                let p = &pixels[at..at + channels];
                match format {
                    LUMINANCE => [p[0], p[0], p[0], 255],
                    ALPHA => [0, 0, 0, p[0]],
                    LUMINANCE_ALPHA => [p[0], p[0], p[0], p[1]],
                    RGB => [p[0], p[1], p[2], 255],
                    BGR => [p[2], p[1], p[0], 255],
                    RGBA => [p[0], p[1], p[2], p[3]],
                    _ => [p[2], p[1], p[0], p[3]],
                }
            })
            .collect();
        let image =
            TexImage::new(width as u32, height as u32, texels).expect("the size was checked");
        let object = self.bound(object_kind);
        object.set_level(face, level as usize, image, stored);
    }

    /// `glCopyTexImage2D(target, level, internal, x, y, width, height,
    /// border)`: the framebuffer's rectangle (window coordinates, y up)
    /// becomes the texture's image: its colour, or with `DEPTH_COMPONENT`
    /// its depths, which makes a depth texture (level 0 of a 2-D texture).
    #[allow(clippy::too_many_arguments)] // GL's own signature
    pub fn copy_tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) {
        if self.inside_begin() {
            return;
        }
        let Some((kind, face)) = image_target(target) else {
            return self.fail(INVALID_ENUM);
        };
        let (fw, fh) = (self.width as i32, self.height as i32);
        if border != 0 || level < 0 || width < 1 || height < 1 {
            return self.fail(INVALID_VALUE);
        }
        self.flush();
        // Rows of the rectangle, top first, as the target stores them;
        // pixels outside the framebuffer read as 0 (GL leaves them undefined).
        let rows_top_first = (0..height).rev().map(|j| y + j);
        if internal == DEPTH_COMPONENT {
            if kind != Kind::TwoD || level != 0 {
                return self.fail(INVALID_OPERATION);
            }
            let depths = self.target.depths();
            let mut depth = Vec::with_capacity((width * height) as usize);
            for wy in rows_top_first {
                for wx in x..x + width {
                    let inside = (0..fw).contains(&wx) && (0..fh).contains(&wy);
                    depth.push(if inside {
                        depths[((fh - 1 - wy) * fw + wx) as usize]
                    } else {
                        0.0
                    });
                }
            }
            let object = self.bound(kind);
            object.depth = Some(Arc::new(ShadowMap::Planar {
                width: width as u32,
                height: height as u32,
                depth,
            }));
            object.built = None;
            return;
        }
        let Some(stored) = internal_format(internal as i32) else {
            return self.fail(INVALID_VALUE);
        };
        // Texture rows go bottom first (row 0 is t = 0).
        let mut texels = Vec::with_capacity((width * height) as usize);
        for wy in y..y + height {
            for wx in x..x + width {
                let inside = (0..fw).contains(&wx) && (0..fh).contains(&wy);
                texels.push(if inside {
                    self.target.pixel(wx as u32, (fh - 1 - wy) as u32)
                } else {
                    [0; 4]
                });
            }
        }
        let image = TexImage::new(width as u32, height as u32, texels).expect("a valid size");
        let object = self.bound(kind);
        object.set_level(face, level as usize, image, stored);
    }

    /// `glTexParameteri` on the texture bound to `target`.
    pub fn tex_parameteri(&mut self, target: GLenum, name: GLenum, value: i32) {
        self.tex_parameter(target, name, &[value as f32], Some(value as GLenum));
    }

    /// `glTexParameterf`.
    pub fn tex_parameterf(&mut self, target: GLenum, name: GLenum, value: f32) {
        self.tex_parameter(target, name, &[value], Some(value as GLenum));
    }

    /// `glTexParameterfv` (the border colour, or one value).
    pub fn tex_parameterfv(&mut self, target: GLenum, name: GLenum, values: &[f32]) {
        let e = values.first().map(|&v| v as GLenum);
        self.tex_parameter(target, name, values, e);
    }

    fn tex_parameter(&mut self, target: GLenum, name: GLenum, values: &[f32], e: Option<GLenum>) {
        if self.inside_begin() {
            return;
        }
        let Some(kind) = binding(target) else {
            return self.fail(INVALID_ENUM);
        };
        let wrap = |e| {
            Some(match e? {
                REPEAT => Wrap::Repeat,
                CLAMP => Wrap::Clamp,
                CLAMP_TO_EDGE => Wrap::ClampToEdge,
                CLAMP_TO_BORDER => Wrap::ClampToBorder,
                MIRRORED_REPEAT => Wrap::MirroredRepeat,
                _ => return None,
            })
        };
        let value = values.first().copied().unwrap_or(0.0);
        if matches!(
            name,
            TEXTURE_COMPARE_MODE | TEXTURE_COMPARE_FUNC | DEPTH_TEXTURE_MODE
        ) {
            let depth_mode = |e| {
                Some(match e? {
                    LUMINANCE => Format::Luminance,
                    INTENSITY => Format::Intensity,
                    ALPHA => Format::Alpha,
                    _ => return None,
                })
            };
            let compare = |e| match e? {
                NONE => Some(false),
                COMPARE_R_TO_TEXTURE => Some(true),
                _ => None,
            };
            let object = self.bound(kind);
            let ok = match name {
                TEXTURE_COMPARE_MODE => compare(e).map(|c| object.compare = c),
                TEXTURE_COMPARE_FUNC => e
                    .and_then(Context::compare_func)
                    .map(|f| object.compare_func = f),
                _ => depth_mode(e).map(|m| object.depth_mode = m),
            };
            object.built = None;
            if ok.is_none() {
                self.fail(INVALID_ENUM);
            }
            return;
        }
        let mut params = self.bound(kind).params;
        let min_filter = |e| {
            Some(match e? {
                NEAREST => MinFilter::Nearest,
                LINEAR => MinFilter::Linear,
                NEAREST_MIPMAP_NEAREST => MinFilter::NearestMipmapNearest,
                LINEAR_MIPMAP_NEAREST => MinFilter::LinearMipmapNearest,
                NEAREST_MIPMAP_LINEAR => MinFilter::NearestMipmapLinear,
                LINEAR_MIPMAP_LINEAR => MinFilter::LinearMipmapLinear,
                _ => return None,
            })
        };
        let mag_filter = |e| {
            Some(match e? {
                NEAREST => MagFilter::Nearest,
                LINEAR => MagFilter::Linear,
                _ => return None,
            })
        };
        // Each arm sets the parameter and says whether the value was one
        // it takes.
        let ok = match name {
            TEXTURE_WRAP_S => wrap(e).map(|w| params.wrap_s = w).is_some(),
            TEXTURE_WRAP_T => wrap(e).map(|w| params.wrap_t = w).is_some(),
            // baft's cube maps pick faces by direction; r's wrap is kept
            // by GL for 3-D textures, which baft does not have.
            TEXTURE_WRAP_R => wrap(e).is_some(),
            TEXTURE_MAG_FILTER => mag_filter(e).map(|f| params.mag_filter = f).is_some(),
            TEXTURE_MIN_FILTER => min_filter(e).map(|f| params.min_filter = f).is_some(),
            TEXTURE_BORDER_COLOR if values.len() >= 4 => {
                params.border_color = [0, 1, 2, 3].map(|k| values[k].clamp(0.0, 1.0));
                true
            }
            TEXTURE_BASE_LEVEL | TEXTURE_MAX_LEVEL if value < 0.0 => {
                return self.fail(INVALID_VALUE);
            }
            TEXTURE_MIN_LOD | TEXTURE_MAX_LOD | TEXTURE_BASE_LEVEL | TEXTURE_MAX_LEVEL
            | TEXTURE_LOD_BIAS => {
                match name {
                    TEXTURE_MIN_LOD => params.min_lod = value,
                    TEXTURE_MAX_LOD => params.max_lod = value,
                    TEXTURE_BASE_LEVEL => params.base_level = value as u32,
                    TEXTURE_MAX_LEVEL => params.max_level = value as u32,
                    _ => params.lod_bias = value,
                }
                true
            }
            _ => false,
        };
        if !ok {
            return self.fail(INVALID_ENUM);
        }
        let object = self.bound(kind);
        if object.params.min_filter != params.min_filter {
            // Which levels make the texture depends on the filter.
            object.built = None;
        }
        object.params = params;
    }

    /// `glTexEnvi` / `glTexEnvf(TEXTURE_ENV, TEXTURE_ENV_MODE, mode)`, and
    /// `(TEXTURE_FILTER_CONTROL, TEXTURE_LOD_BIAS, bias)`.
    pub fn tex_envf(&mut self, target: GLenum, name: GLenum, value: f32) {
        if self.inside_begin() {
            return;
        }
        let env = &mut self.units[self.active].env;
        match (target, name) {
            (TEXTURE_ENV, TEXTURE_ENV_MODE) => {
                env.mode = match value as GLenum {
                    REPLACE => TexEnvMode::Replace,
                    MODULATE => TexEnvMode::Modulate,
                    DECAL => TexEnvMode::Decal,
                    BLEND => TexEnvMode::Blend,
                    ADD => TexEnvMode::Add,
                    _ => return self.fail(INVALID_ENUM),
                }
            }
            (TEXTURE_FILTER_CONTROL, TEXTURE_LOD_BIAS) => env.lod_bias = value,
            _ => self.fail(INVALID_ENUM),
        }
    }

    pub fn tex_envi(&mut self, target: GLenum, name: GLenum, value: i32) {
        self.tex_envf(target, name, value as f32);
    }

    /// `glTexEnvfv(TEXTURE_ENV, TEXTURE_ENV_COLOR, rgba)`.
    pub fn tex_envfv(&mut self, target: GLenum, name: GLenum, values: &[f32; 4]) {
        if self.inside_begin() {
            return;
        }
        match (target, name) {
            (TEXTURE_ENV, TEXTURE_ENV_COLOR) => {
                self.units[self.active].env.color =
                    Vec4::from_array(*values).clamp(Vec4::ZERO, Vec4::ONE);
            }
            _ => self.tex_envf(target, name, values[0]),
        }
    }

    /// `glTexGeni(coord, TEXTURE_GEN_MODE, mode)`: `INVALID_ENUM` for a
    /// mode the coordinate cannot take (sphere maps for s and t only,
    /// reflection and normal maps for s, t and r).
    pub fn tex_geni(&mut self, coord: GLenum, name: GLenum, mode: i32) {
        if self.inside_begin() {
            return;
        }
        let Some(k) = coord.checked_sub(S).map(|k| k as usize).filter(|&k| k < 4) else {
            return self.fail(INVALID_ENUM);
        };
        if name != TEXTURE_GEN_MODE {
            return self.fail(INVALID_ENUM);
        }
        let mode = match mode as GLenum {
            OBJECT_LINEAR => TexGenMode::ObjectLinear,
            EYE_LINEAR => TexGenMode::EyeLinear,
            SPHERE_MAP if k < 2 => TexGenMode::SphereMap,
            REFLECTION_MAP if k < 3 => TexGenMode::ReflectionMap,
            NORMAL_MAP if k < 3 => TexGenMode::NormalMap,
            _ => return self.fail(INVALID_ENUM),
        };
        self.units[self.active].gen_modes[k] = mode;
    }

    /// `glTexGenfv(coord, OBJECT_PLANE / EYE_PLANE, plane)`: an eye plane
    /// is multiplied by the inverse of the modelview matrix current now.
    pub fn tex_genfv(&mut self, coord: GLenum, name: GLenum, plane: &[f32; 4]) {
        if self.inside_begin() {
            return;
        }
        let Some(k) = coord.checked_sub(S).map(|k| k as usize).filter(|&k| k < 4) else {
            return self.fail(INVALID_ENUM);
        };
        let p = Vec4::from_array(*plane);
        match name {
            OBJECT_PLANE => self.units[self.active].texgen.object_planes[k] = p,
            EYE_PLANE => {
                // (p1 p2 p3 p4) M⁻¹, a row vector times the inverse.
                let inverse = self.modelview.top().inverse();
                self.units[self.active].texgen.eye_planes[k] = inverse.transpose() * p;
            }
            TEXTURE_GEN_MODE => self.tex_geni(coord, name, plane[0] as i32),
            _ => self.fail(INVALID_ENUM),
        }
    }

    /// The enabled units as the pipeline draws them: each unit's cube map
    /// where cube mapping is enabled, else its 2-D texture where enabled
    /// (GL 1.5 §3.8.15's precedence); units without a usable texture are
    /// off, as GL turns off a unit with an incomplete texture.
    /// Each with its GL unit: the pipeline reads its k-th unit's
    /// coordinates from a vertex's set k, so `end` moves the sets where a
    /// unit that is off precedes an enabled one.
    pub(super) fn texture_units(&mut self) -> Vec<(usize, TextureUnit)> {
        let mut out = Vec::new();
        for u in 0..UNITS {
            let unit = self.units[u].clone();
            let kind = if unit.enabled_cube {
                Kind::Cube
            } else if unit.enabled_2d {
                Kind::TwoD
            } else {
                continue;
            };
            let saved = self.active;
            self.active = u;
            let object = self.bound(kind);
            let params = object.params;
            let compare = match (&object.depth, object.compare) {
                (Some(map), true) => Some(DepthCompare {
                    map: Arc::clone(map),
                    func: object.compare_func,
                    result: object.depth_mode,
                }),
                _ => None,
            };
            let texture = object.texture();
            self.active = saved;
            let Some(texture) = texture else { continue };
            let mut t = TextureUnit::new(texture, params);
            t.compare = compare;
            t.env = unit.env;
            t.seamless = self.caps.cube_map_seamless;
            for k in 0..4 {
                t.texgen.modes[k] = unit.gen_enabled[k].then_some(unit.gen_modes[k]);
            }
            t.texgen.object_planes = unit.texgen.object_planes;
            t.texgen.eye_planes = unit.texgen.eye_planes;
            t.matrix = self.texture_matrices[u].top();
            out.push((u, t));
        }
        out
    }
}

//! Per-fragment operations (GL 1.5 §3.8.13–§4.1): texture environment,
//! colour sum, alpha test, depth test, blending, and the write.
//!
//! A [`Shader`] is one draw's fragment state prepared once: a [`Sampler`]
//! (2-D) or [`CubeSampler`] per complete texture unit (an incomplete one is
//! dropped, as GL treats it as disabled, §3.8.10), where each unit's
//! coordinates sit among the varyings, whether the unit needs λ at all (it
//! does not when the magnification and minification filters are the same
//! non-mipmap filter), and the texgen left for the fragment stage.

use arrayvec::ArrayVec;
use glam::{Vec3, Vec4};

use super::state::MAX_TEXTURE_UNITS;
use super::state::{
    AlphaTest, Blend, BlendFactor, CompareFunc, DepthState, DrawState, TexEnv, TexEnvMode,
};
use super::state::{DepthCompare, FragmentView, MIP_COLORS, ShadowTest, StencilState, TexGen};
use super::vertex::{Layout, MAX_SHADOWS, generate};
use crate::light::{Lighting, Shade};
use crate::texture::sampler::LevelChoice;
use crate::texture::{CubeSampler, Format, MagFilter, MinFilter, Sampler, TextureKind};
use glam::Mat4;

/// How a unit looks its texture up.
// A 2-D sampler holds its levels in place (a cube map's six are boxed):
// boxing it would allocate per draw and frame, and shaders are few.
#[allow(clippy::large_enum_variant)]
pub(crate) enum Lookup<'f> {
    /// A 2-D texture at (s/q, t/q).
    TwoD(Sampler<'f>),
    /// A cube map in direction (s, t, r).
    Cube(CubeSampler<'f>),
    /// A depth texture compared with r/q at (s/q, t/q): the comparison, and
    /// the k x k texels it averages (1 NEAREST, 2 LINEAR).
    Depth(&'f DepthCompare, u32),
}

/// One texture unit prepared for a draw.
pub(crate) struct Unit<'f> {
    pub lookup: Lookup<'f>,
    pub env: TexEnv,
    pub format: Format,
    /// Offset of (s, t, r, q) among the varyings.
    pub coords: usize,
    /// Whether λ decides anything for this unit's filters.
    pub needs_lod: bool,
    /// Texgen finished per fragment: the unit's texgen, its texture matrix
    /// and where the eye-space normal and position sit.
    pub fragment_texgen: Option<(TexGen, Mat4, usize)>,
}

impl Unit<'_> {
    /// The unit's (s, t, r, q) at a pixel.
    #[inline]
    pub fn coords(&self, var: &[f32]) -> Vec4 {
        let c = Vec4::from_slice(&var[self.coords..self.coords + 4]);
        match &self.fragment_texgen {
            None => c,
            Some((texgen, matrix, at)) => {
                let n = Vec3::from_slice(&var[*at..*at + 3]).normalize_or_zero();
                let eye = Vec3::from_slice(&var[*at + 3..*at + 6]).extend(1.0);
                *matrix * generate(texgen, c, Vec4::W, eye, n, true)
            }
        }
    }

    /// λ of a quad whose four pixels have coordinates `c`.
    #[inline]
    pub fn lod(&self, c: &[Vec4; 4]) -> f32 {
        match &self.lookup {
            Lookup::TwoD(sampler) => {
                // (s/q, t/q) as `sample` divides them: one division each.
                let st = c.map(|v| {
                    let inv_q = 1.0 / v.w;
                    (v.x * inv_q, v.y * inv_q)
                });
                sampler.lod(
                    st[1].0 - st[0].0,
                    st[1].1 - st[0].1,
                    st[2].0 - st[0].0,
                    st[2].1 - st[0].1,
                )
            }
            Lookup::Cube(sampler) => sampler.lod(&c.map(Vec4::truncate)),
            Lookup::Depth(..) => 0.0,
        }
    }

    /// The filtered texel at coordinates `c`.
    #[inline]
    pub fn sample(&self, c: Vec4, lambda: f32) -> Vec4 {
        match &self.lookup {
            Lookup::TwoD(sampler) => {
                let inv_q = 1.0 / c.w;
                sampler.sample(c.x * inv_q, c.y * inv_q, lambda)
            }
            Lookup::Cube(sampler) => sampler.sample(c.truncate(), lambda),
            Lookup::Depth(compare, k) => {
                let v = compare.map.compare(c, *k, compare.func);
                match compare.result {
                    Format::Intensity => Vec4::splat(v),
                    Format::Alpha => Vec4::new(0.0, 0.0, 0.0, v),
                    _ => Vec4::new(v, v, v, 1.0),
                }
            }
        }
    }
}

/// The colour the learning view `view` writes for a fragment whose unit 0
/// (if any) has coordinates `c` and level of detail `lambda`, and whose
/// interpolated eye-space normal is `normal`.
pub(crate) fn view_color(
    view: FragmentView,
    unit: Option<&Unit<'_>>,
    c: Vec4,
    lambda: f32,
    normal: Vec3,
) -> Vec4 {
    if view == FragmentView::Normals {
        return (normal.normalize_or_zero() * 0.5 + Vec3::splat(0.5)).extend(1.0);
    }
    let Some(unit) = unit else {
        return Vec4::new(0.1, 0.1, 0.1, 1.0);
    };
    match view {
        FragmentView::TexCoords => {
            let (s, t) = match unit.lookup {
                Lookup::TwoD(_) | Lookup::Depth(..) => (c.x / c.w, c.y / c.w),
                Lookup::Cube(_) => (c.x, c.y),
            };
            Vec4::new(s - s.floor(), t - t.floor(), 0.0, 1.0)
        }
        FragmentView::MipLevel => {
            let band = |d: usize| Vec3::from_array(MIP_COLORS[d.min(MIP_COLORS.len() - 1)]);
            // A cube map's faces share their parameters and sizes.
            let sampler = match &unit.lookup {
                Lookup::TwoD(sampler) => sampler,
                Lookup::Cube(cube) => cube.face(0),
                // One level, never magnified or minified: level 0's band.
                Lookup::Depth(..) => {
                    return (Vec3::from_array(MIP_COLORS[0]) * 0.5).extend(1.0);
                }
            };
            let rgb = match sampler.levels_for(lambda) {
                LevelChoice::One(d, _) => band(d),
                LevelChoice::Two(d, f, _) => band(d).lerp(band(d + 1), f),
            };
            let rgb = if sampler.magnifies(lambda) {
                rgb * 0.5
            } else {
                rgb
            };
            rgb.extend(1.0)
        }
        FragmentView::Affine
        | FragmentView::Overdraw
        | FragmentView::Normals
        | FragmentView::Wireframe => {
            unreachable!("the {} view writes no colour of its own here", view.name())
        }
    }
}

/// One draw's fragment state, prepared for the rasterizer.
pub(crate) struct Shader<'f> {
    /// In place (like the samplers' levels): a shader allocates nothing.
    pub units: ArrayVec<Unit<'f>, MAX_TEXTURE_UNITS>,
    pub secondary: Option<usize>,
    /// Per-pixel lighting: the lighting and where normal and eye position sit.
    pub lighting: Option<(&'f Lighting, usize)>,
    pub alpha_test: Option<PreparedAlphaTest>,
    pub stencil: Option<StencilState>,
    /// Shadow tests and where their coordinates sit among the varyings.
    pub shadows: ArrayVec<(&'f ShadowTest, usize), MAX_SHADOWS>,
    pub depth: DepthState,
    pub blend: Option<Blend>,
    pub color_mask: [bool; 4],
    /// Number of interpolated varyings.
    pub varyings: usize,
    /// A learning view that writes its own colour in place of the
    /// fragment's (`FragmentView::replaces_color`).
    pub color_view: Option<FragmentView>,
    /// The `overdraw` view: fragments are counted, not shaded.
    pub overdraw: bool,
    /// Where the eye-space normal sits among the varyings, if it is
    /// interpolated.
    pub normal: Option<usize>,
    /// The 8-lane path, when it handles this state.
    pub fast: Option<super::fast::FastPath>,
}

impl<'f> Shader<'f> {
    pub fn new(state: &'f DrawState, layout: &Layout) -> Self {
        let units = state
            .textures
            .iter()
            .take(layout.units)
            .enumerate()
            .filter_map(|(k, unit)| {
                let lookup = match (&unit.compare, unit.texture.kind()) {
                    (Some(compare), _) => {
                        let linear = unit.sampler.mag_filter == MagFilter::Linear;
                        Lookup::Depth(compare, if linear { 2 } else { 1 })
                    }
                    (None, TextureKind::TwoD) => Lookup::TwoD(Sampler::new(
                        &unit.texture,
                        &unit.sampler,
                        unit.env.lod_bias,
                    )?),
                    (None, TextureKind::Cube) => Lookup::Cube(CubeSampler::new(
                        &unit.texture,
                        &unit.sampler,
                        unit.env.lod_bias,
                        unit.seamless,
                    )?),
                };
                let p = &unit.sampler;
                // The `mip` view shows λ even where the filters ignore it.
                let needs_lod = state.view == Some(FragmentView::MipLevel)
                    || !matches!(
                        (p.mag_filter, p.min_filter),
                        (MagFilter::Nearest, MinFilter::Nearest)
                            | (MagFilter::Linear, MinFilter::Linear)
                    );
                // GL clamps TEXTURE_ENV_COLOR to [0, 1] when it is set (§3.8.13).
                let env = TexEnv {
                    color: unit.env.color.clamp(Vec4::ZERO, Vec4::ONE),
                    ..unit.env
                };
                let fragment_texgen = unit
                    .texgen
                    .fragment_modes()
                    .then(|| layout.normal_eye.map(|at| (unit.texgen, unit.matrix, at)))
                    .flatten();
                Some(Unit {
                    lookup,
                    env,
                    format: match &unit.compare {
                        // The comparison's result is a texel of this format.
                        Some(c) => match c.result {
                            Format::Intensity | Format::Alpha => c.result,
                            _ => Format::Luminance,
                        },
                        None => unit.texture.format(),
                    },
                    coords: layout.tex[k],
                    needs_lod,
                    fragment_texgen,
                })
            })
            .collect();
        let mut shader = Shader {
            units,
            secondary: layout.secondary,
            lighting: state
                .lighting
                .as_ref()
                .filter(|_| state.shade_model == super::state::ShadeModel::PerPixel)
                .zip(layout.normal_eye),
            alpha_test: state.alpha_test.as_ref().map(PreparedAlphaTest::new),
            stencil: state.stencil,
            shadows: state
                .shadows
                .iter()
                .take(layout.shadow_count)
                .enumerate()
                .map(|(k, t)| (t, layout.shadows + 4 * k))
                .collect(),
            depth: state.depth,
            // GL clamps the blend colour to [0, 1] when it is set (§4.1.8).
            blend: state.blend.map(|b| Blend {
                color: b.color.clamp(Vec4::ZERO, Vec4::ONE),
                ..b
            }),
            color_mask: state.color_mask,
            varyings: layout.interpolated,
            color_view: state.view.filter(|v| v.replaces_color()),
            overdraw: state.view == Some(FragmentView::Overdraw),
            normal: layout.normal_eye,
            fast: None,
        };
        shader.fast = super::fast::FastPath::new(&shader);
        shader
    }

    /// How much light the shadow tests let through at a fragment: the product
    /// of each test's visibility.
    #[inline]
    pub fn light_visibility(&self, var: &[f32]) -> f32 {
        self.shadows
            .iter()
            .map(|(test, at)| {
                test.map
                    .visibility(Vec4::from_slice(&var[*at..*at + 4]), test.pcf)
            })
            .product()
    }

    /// The lighting equation per fragment (per-pixel shading).
    pub fn light(&self, var: &[f32], front_facing: bool) -> Option<Shade> {
        let (lighting, at) = self.lighting?;
        let n = Vec3::from_slice(&var[at..at + 3]).normalize_or_zero();
        let eye = Vec3::from_slice(&var[at + 3..at + 6]).extend(1.0);
        Some(if front_facing || !lighting.model.two_side {
            lighting.shade(eye, n, &lighting.front)
        } else {
            lighting.shade(eye, -n, &lighting.back)
        })
    }
}

/// The texture environment, GL 1.5 table 3.22: how texel `ct` of a texture
/// of `format` combines with the fragment colour `cf` (`cc` is the
/// environment colour). Texels are stored expanded (luminance as
/// `(L, L, L, 1)`, see `texture::image`), so `ct.xyz` is the texture's
/// colour for every format but ALPHA. DECAL is undefined for formats other
/// than RGB and RGBA; baft passes the fragment colour through there.
#[inline]
pub(crate) fn tex_env(mode: TexEnvMode, format: Format, cf: Vec4, ct: Vec4, cc: Vec4) -> Vec4 {
    let (c, a) = (cf.truncate(), cf.w);
    let (t, ta) = (ct.truncate(), ct.w);
    let has_color = format != Format::Alpha;
    let has_alpha = matches!(
        format,
        Format::Alpha | Format::LuminanceAlpha | Format::Rgba
    );
    let out = match mode {
        TexEnvMode::Replace => match format {
            Format::Alpha => c.extend(ta),
            Format::Intensity => ct,
            _ if has_alpha => t.extend(ta),
            _ => t.extend(a),
        },
        TexEnvMode::Modulate => {
            let rgb = if has_color { c * t } else { c };
            rgb.extend(a * ta)
        }
        TexEnvMode::Decal => match format {
            Format::Rgb => t.extend(a),
            Format::Rgba => (c * (1.0 - ta) + t * ta).extend(a),
            _ => cf,
        },
        TexEnvMode::Blend => {
            let rgb = if has_color {
                c * (Vec3::ONE - t) + cc.truncate() * t
            } else {
                c
            };
            let alpha = if format == Format::Intensity {
                a * (1.0 - ta) + cc.w * ta
            } else {
                a * ta
            };
            rgb.extend(alpha)
        }
        TexEnvMode::Add => {
            let rgb = if has_color { c + t } else { c };
            let alpha = if format == Format::Intensity {
                a + ta
            } else {
                a * ta
            };
            rgb.extend(alpha)
        }
    };
    out.clamp(Vec4::ZERO, Vec4::ONE)
}

/// A blend factor's value (GL 1.5 table 4.2) for source `s`, destination `d`
/// and constant colour `k`.
#[inline]
fn factor(f: BlendFactor, s: Vec4, d: Vec4, k: Vec4) -> Vec4 {
    match f {
        BlendFactor::Zero => Vec4::ZERO,
        BlendFactor::One => Vec4::ONE,
        BlendFactor::SrcColor => s,
        BlendFactor::OneMinusSrcColor => Vec4::ONE - s,
        BlendFactor::DstColor => d,
        BlendFactor::OneMinusDstColor => Vec4::ONE - d,
        BlendFactor::SrcAlpha => Vec4::splat(s.w),
        BlendFactor::OneMinusSrcAlpha => Vec4::splat(1.0 - s.w),
        BlendFactor::DstAlpha => Vec4::splat(d.w),
        BlendFactor::OneMinusDstAlpha => Vec4::splat(1.0 - d.w),
        BlendFactor::ConstantColor => k,
        BlendFactor::OneMinusConstantColor => Vec4::ONE - k,
        BlendFactor::ConstantAlpha => Vec4::splat(k.w),
        BlendFactor::OneMinusConstantAlpha => Vec4::splat(1.0 - k.w),
        BlendFactor::SrcAlphaSaturate => {
            let f = s.w.min(1.0 - d.w);
            Vec4::new(f, f, f, 1.0)
        }
    }
}

/// `FUNC_ADD` blending (GL 1.5 §4.1.8): `s·S + d·D`, clamped.
#[inline]
pub(crate) fn blend(b: &Blend, src: Vec4, dst: Vec4) -> Vec4 {
    let sf = factor(b.src, src, dst, b.color);
    let df = factor(b.dst, src, dst, b.color);
    (src * sf + dst * df).clamp(Vec4::ZERO, Vec4::ONE)
}

/// The alpha test (GL 1.5 §4.1.4), prepared: the reference clamped to
/// [0, 1] and converted to the framebuffer's 8-bit fixed point, as the spec
/// says; the fragment's alpha is rounded to the same fixed point before the
/// comparison. (Compared in floating point, an alpha of 128/255 would pass
/// GREATER 0.5, which GL's 128 > 128 does not.)
#[derive(Clone, Copy, Debug)]
pub(crate) struct PreparedAlphaTest {
    func: CompareFunc,
    reference: f32,
}

impl PreparedAlphaTest {
    fn new(test: &AlphaTest) -> Self {
        PreparedAlphaTest {
            func: test.func,
            reference: unorm8_level(test.reference),
        }
    }

    #[inline]
    pub fn passes(&self, alpha: f32) -> bool {
        self.func.test(unorm8_level(alpha), self.reference)
    }
}

/// `v` in [0, 1] as the nearest of the 256 levels of an 8-bit channel.
#[inline]
fn unorm8_level(v: f32) -> f32 {
    (v.clamp(0.0, 1.0) * 255.0 + 0.5).floor()
}

#[cfg(test)]
mod tests {
    use super::*;

    const CF: Vec4 = Vec4::new(0.5, 0.25, 1.0, 0.5);
    const CC: Vec4 = Vec4::new(1.0, 0.0, 0.0, 0.25);

    fn env(mode: TexEnvMode, format: Format, texel: [f32; 4]) -> Vec4 {
        let stored = format.convert(texel.map(|v| (v * 255.0) as u8));
        let ct = Vec4::from_array(stored.map(|v| f32::from(v) / 255.0));
        tex_env(mode, format, CF, ct, CC)
    }

    fn close(a: Vec4, b: [f32; 4]) -> bool {
        a.abs_diff_eq(Vec4::from_array(b), 1e-6)
    }

    #[test]
    fn replace_and_decal_follow_table_3_22() {
        let t = [0.2, 0.4, 0.6, 0.8];
        assert!(close(
            env(TexEnvMode::Replace, Format::Rgb, t),
            [0.2, 0.4, 0.6, 0.5]
        ));
        assert!(close(
            env(TexEnvMode::Replace, Format::Rgba, t),
            [0.2, 0.4, 0.6, 0.8]
        ));
        assert!(close(
            env(TexEnvMode::Replace, Format::Luminance, t),
            [0.2, 0.2, 0.2, 0.5]
        ));
        assert!(close(
            env(TexEnvMode::Replace, Format::Alpha, t),
            [0.5, 0.25, 1.0, 0.8]
        ));
        assert!(close(
            env(TexEnvMode::Replace, Format::Intensity, t),
            [0.2; 4]
        ));
        assert!(close(
            env(TexEnvMode::Decal, Format::Rgb, t),
            [0.2, 0.4, 0.6, 0.5]
        ));
        // RGBA decal: Cf (1 − At) + Ct At, alpha from the fragment.
        let d = env(TexEnvMode::Decal, Format::Rgba, t);
        assert!(close(
            d,
            [
                0.5 * 0.2 + 0.2 * 0.8,
                0.25 * 0.2 + 0.4 * 0.8,
                0.2 + 0.6 * 0.8,
                0.5
            ]
        ));
    }

    #[test]
    fn modulate_blend_and_add_follow_table_3_22() {
        let t = [0.2, 0.4, 0.6, 0.8];
        let m = env(TexEnvMode::Modulate, Format::Rgba, t);
        assert!(close(m, [0.1, 0.1, 0.6, 0.4]));
        let m = env(TexEnvMode::Modulate, Format::Luminance, t);
        assert!(close(m, [0.1, 0.05, 0.2, 0.5]));
        let b = env(TexEnvMode::Blend, Format::Rgb, t);
        assert!(close(b, [0.5 * 0.8 + 0.2, 0.25 * 0.6, 0.4, 0.5]));
        let b = env(TexEnvMode::Blend, Format::Intensity, t);
        assert!(close(
            b,
            [0.5 * 0.8 + 0.2, 0.25 * 0.8, 0.8, 0.5 * 0.8 + 0.25 * 0.2]
        ));
        let a = env(TexEnvMode::Add, Format::Rgba, t);
        assert!(close(a, [0.7, 0.65, 1.0, 0.4]));
        let a = env(TexEnvMode::Add, Format::Intensity, t);
        assert!(close(a, [0.7, 0.45, 1.0, 0.7]));
    }

    #[test]
    fn the_alpha_test_compares_in_8_bit_fixed_point() {
        let test = |func, reference| PreparedAlphaTest::new(&AlphaTest { func, reference });
        let a128 = 128.0 / 255.0;
        assert!(
            !test(CompareFunc::Greater, 0.5).passes(a128),
            "128 > 128 fails"
        );
        assert!(test(CompareFunc::Equal, 0.5).passes(a128));
        assert!(test(CompareFunc::Greater, 0.5).passes(129.0 / 255.0));
        assert!(
            test(CompareFunc::Less, 2.0).passes(0.99),
            "the reference is clamped"
        );
    }

    #[test]
    fn blending_with_source_alpha() {
        let b = Blend {
            src: BlendFactor::SrcAlpha,
            dst: BlendFactor::OneMinusSrcAlpha,
            color: Vec4::ZERO,
        };
        let out = blend(
            &b,
            Vec4::new(1.0, 0.0, 0.0, 0.25),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
        );
        assert!(close(out, [0.25, 0.0, 0.75, 0.25 * 0.25 + 0.75]));
    }
}

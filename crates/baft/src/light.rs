//! Lighting: the fixed-function lighting equation of GL 1.5 §2.14.1
//! (digest §6).
//!
//! For a vertex V (eye space) with unit normal n, each light i contributes
//!
//! ```text
//! att_i · spot_i · [ a_cm·a_cli + (n ⊙ VP_i) d_cm·d_cli + f_i (n ⊙ ĥ_i)^s_rm s_cm·s_cli ]
//! ```
//!
//! on top of `e_cm + a_cm·a_cs` (emission and the global ambient), where
//! `⊙` is the dot product clamped at 0, `VP_i` the unit vector from V to the
//! light, `ĥ_i = normalize(VP_i + VP_e)` the half vector (`VP_e = (0, 0, 1)`
//! unless the viewer is local) and `f_i = 1` when `n · VP_i > 0`. With a
//! separate specular colour the specular terms form the secondary colour,
//! added after texturing, so that MODULATE gives the lecture's
//! `I = texture · [ambient + diffuse · lambert] + specular · phong^f`.

use glam::{Vec3, Vec4};

/// A light source; positions and directions are in eye coordinates (GL
/// transforms them by the modelview matrix current when they are given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// Homogeneous: `w = 0` is a directional light towards `xyz`.
    pub position: Vec4,
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    /// Degrees in [0, 90], or 180 for no spotlight.
    pub spot_cutoff: f32,
    /// Constant, linear and quadratic attenuation `k0, k1, k2`.
    pub attenuation: [f32; 3],
}

impl Light {
    /// GL's default for lights 1–7 (black); light 0 differs only in its
    /// white diffuse and specular (GL 1.5 table 6.10), see [`Light::light0`].
    pub const DEFAULT: Light = Light {
        ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
        diffuse: Vec4::new(0.0, 0.0, 0.0, 1.0),
        specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
        position: Vec4::new(0.0, 0.0, 1.0, 0.0),
        spot_direction: Vec3::new(0.0, 0.0, -1.0),
        spot_exponent: 0.0,
        spot_cutoff: 180.0,
        attenuation: [1.0, 0.0, 0.0],
    };

    /// GL's default for light 0.
    pub fn light0() -> Light {
        Light {
            diffuse: Vec4::ONE,
            specular: Vec4::ONE,
            ..Light::DEFAULT
        }
    }
}

impl Default for Light {
    fn default() -> Self {
        Light::DEFAULT
    }
}

/// A material (GL 1.5 table 6.11 defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    /// The specular exponent `s_rm`, in [0, 128].
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

/// The light model (GL 1.5 table 6.9 defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// The global ambient light `a_cs`.
    pub ambient: Vec4,
    /// `LIGHT_MODEL_LOCAL_VIEWER`: the half vector uses the direction to the
    /// eye instead of (0, 0, 1).
    pub local_viewer: bool,
    /// `LIGHT_MODEL_TWO_SIDE`: back faces are lit with the back material and
    /// the negated normal.
    pub two_side: bool,
    /// `LIGHT_MODEL_COLOR_CONTROL = SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

/// The most lights baft evaluates at once (GL's `MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 8;

/// Everything the lighting equation needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// The enabled lights, at most [`MAX_LIGHTS`], in eye coordinates.
    pub lights: Vec<Light>,
    pub model: LightModel,
    pub front: Material,
    pub back: Material,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            lights: vec![Light::light0()],
            model: LightModel::default(),
            front: Material::default(),
            back: Material::default(),
        }
    }
}

/// The primary and secondary colours the equation gives at a point, each
/// clamped to [0, 1]. Without a separate specular colour the secondary is
/// zero and the specular light is in the primary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shade {
    pub primary: Vec4,
    pub secondary: Vec4,
}

impl Lighting {
    /// Evaluates the lighting equation at eye-space point `eye` (`w` ≠ 0)
    /// with unit normal `normal`, for `material`.
    ///
    /// This prepares each light's constants on the way (see [`Prepared`]
    /// for the vertex stage, which prepares them once per draw); both run
    /// the same arithmetic, so they give the same bits.
    pub fn shade(&self, eye: Vec4, normal: Vec3, material: &Material) -> Shade {
        let terms = MaterialTerms::new(&self.model, material);
        let mut sum = terms.start(eye, needs_v(self));
        for light in &self.lights {
            LightTerms::new(light, &self.model, material).add(&terms, normal, &mut sum);
        }
        terms.finish(sum)
    }
}

/// The lighting equation prepared for one material: everything in it that
/// does not depend on the point lit, computed once per draw instead of once
/// per vertex. For a directional light and a viewer at infinity (GL's
/// default) that is most of it: `VP_i`, the half vector `ĥ_i`, the spot
/// factor and every product of material and light colours that the
/// equation forms before it meets the normal.
///
/// Each constant is computed by the same operations, in the same order, as
/// the per-point evaluation would compute it, so [`Prepared::shade`] and
/// [`Lighting::shade`] give identical bits.
#[derive(Clone, Debug)]
pub(crate) struct Prepared<'l> {
    lighting: &'l Lighting,
    material: &'l Material,
    terms: MaterialTerms,
    /// The first [`MAX_LIGHTS`] lights, prepared (any further ones, which
    /// a scene cannot have, are prepared as they are met).
    lights: [LightTerms; MAX_LIGHTS],
    count: usize,
    /// Whether the eye-space point `V` enters the equation: for positional
    /// lights and for a local viewer.
    needs_v: bool,
}

impl<'l> Prepared<'l> {
    /// `lighting` for `material` (its front or back material).
    pub fn new(lighting: &'l Lighting, material: &'l Material) -> Self {
        let mut lights = [LightTerms::NONE; MAX_LIGHTS];
        for (slot, light) in lights.iter_mut().zip(&lighting.lights) {
            *slot = LightTerms::new(light, &lighting.model, material);
        }
        Prepared {
            lighting,
            material,
            terms: MaterialTerms::new(&lighting.model, material),
            lights,
            count: lighting.lights.len().min(MAX_LIGHTS),
            needs_v: needs_v(lighting),
        }
    }

    /// The lighting equation at eye-space point `eye` (`w` ≠ 0) with unit
    /// normal `normal`, as [`Lighting::shade`] evaluates it.
    #[inline(always)]
    pub fn shade(&self, eye: Vec4, normal: Vec3) -> Shade {
        let mut sum = self.terms.start(eye, self.needs_v);
        for light in &self.lights[..self.count] {
            light.add(&self.terms, normal, &mut sum);
        }
        let model = &self.lighting.model;
        for light in self.lighting.lights.iter().skip(MAX_LIGHTS) {
            LightTerms::new(light, model, self.material).add(&self.terms, normal, &mut sum);
        }
        self.terms.finish(sum)
    }
}

/// Whether the lighting equation uses the point `V` itself: with a local
/// viewer or a positional light (otherwise only the normal varies).
fn needs_v(lighting: &Lighting) -> bool {
    lighting.model.local_viewer || lighting.lights.iter().any(|l| l.position.w != 0.0)
}

/// The material's share of the equation, and the light model's.
#[derive(Clone, Copy, Debug)]
struct MaterialTerms {
    /// `e_cm + a_cm·a_cs`, where every point's colour starts.
    base: Vec3,
    diffuse: Vec3,
    specular: Vec3,
    shininess: f32,
    /// The diffuse alpha, clamped: the primary colour's alpha.
    alpha: f32,
    local_viewer: bool,
    separate_specular: bool,
}

/// The sums of the equation at one point, light by light.
struct Sum {
    /// The point `V`, where it is needed (otherwise zero).
    v: Vec3,
    /// `VP_e`, the unit vector to the eye.
    to_eye: Vec3,
    color: Vec3,
    specular: Vec3,
}

impl MaterialTerms {
    fn new(model: &LightModel, material: &Material) -> Self {
        MaterialTerms {
            base: material.emission.truncate()
                + material.ambient.truncate() * model.ambient.truncate(),
            diffuse: material.diffuse.truncate(),
            specular: material.specular.truncate(),
            shininess: material.shininess,
            alpha: material.diffuse.w.clamp(0.0, 1.0),
            local_viewer: model.local_viewer,
            separate_specular: model.separate_specular,
        }
    }

    /// The sums before any light, at `eye`; `needs_v` says whether `V` is
    /// used (the division by w is skipped where it is not).
    #[inline(always)]
    fn start(&self, eye: Vec4, needs_v: bool) -> Sum {
        let v = if needs_v {
            eye.truncate() / eye.w
        } else {
            Vec3::ZERO
        };
        Sum {
            v,
            to_eye: if self.local_viewer {
                (-v).normalize_or_zero()
            } else {
                Vec3::Z
            },
            color: self.base,
            specular: Vec3::ZERO,
        }
    }

    /// The primary and secondary colours from the sums, clamped.
    #[inline(always)]
    fn finish(&self, sum: Sum) -> Shade {
        let Sum {
            color, specular, ..
        } = sum;
        if self.separate_specular {
            Shade {
                primary: color.clamp(Vec3::ZERO, Vec3::ONE).extend(self.alpha),
                secondary: specular.clamp(Vec3::ZERO, Vec3::ONE).extend(0.0),
            }
        } else {
            Shade {
                primary: (color + specular)
                    .clamp(Vec3::ZERO, Vec3::ONE)
                    .extend(self.alpha),
                secondary: Vec4::ZERO,
            }
        }
    }
}

/// Where a light is, as the equation uses it.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// `w = 0`: `VP_i` is the same at every point, and so are the spot
    /// factor (the attenuation is 1) and, for a viewer at infinity, the
    /// half vector.
    Directional {
        vp: Vec3,
        half: Option<Vec3>,
        factor: f32,
    },
    /// A point `P_i` (already divided by its w), attenuated with distance.
    Positional {
        at: Vec3,
        attenuation: [f32; 3],
        spot: Option<Spot>,
    },
}

/// A spotlight's cone (`spot_cutoff` ≠ 180).
#[derive(Clone, Copy, Debug)]
struct Spot {
    /// The unit spot direction `ŝ_dli`.
    direction: Vec3,
    /// The cosine of the cutoff angle `c_rli`.
    cos_cutoff: f32,
    exponent: f32,
}

impl Spot {
    fn new(light: &Light) -> Option<Spot> {
        (light.spot_cutoff != 180.0).then(|| Spot {
            direction: light.spot_direction.normalize_or_zero(),
            cos_cutoff: light.spot_cutoff.to_radians().cos(),
            exponent: light.spot_exponent,
        })
    }

    /// `spot_i` for the unit vector `vp` from the point to the light.
    #[inline]
    fn factor(spot: Option<Spot>, vp: Vec3) -> f32 {
        let Some(spot) = spot else { return 1.0 };
        let cos = (-vp).dot(spot.direction);
        if cos >= spot.cos_cutoff {
            cos.max(0.0).powf(spot.exponent)
        } else {
            0.0
        }
    }
}

/// One light's share of the equation for one material.
#[derive(Clone, Copy, Debug)]
struct LightTerms {
    source: Source,
    /// `a_cm·a_cli`.
    ambient: Vec3,
    diffuse: Vec3,
    specular: Vec3,
}

impl LightTerms {
    /// A placeholder for unused slots.
    const NONE: LightTerms = LightTerms {
        source: Source::Directional {
            vp: Vec3::Z,
            half: None,
            factor: 0.0,
        },
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
    };

    fn new(light: &Light, model: &LightModel, material: &Material) -> Self {
        let spot = Spot::new(light);
        let source = if light.position.w == 0.0 {
            let vp = light.position.truncate().normalize_or_zero();
            let att = 1.0;
            Source::Directional {
                vp,
                half: (!model.local_viewer).then(|| (vp + Vec3::Z).normalize_or_zero()),
                factor: att * Spot::factor(spot, vp),
            }
        } else {
            Source::Positional {
                at: light.position.truncate() / light.position.w,
                attenuation: light.attenuation,
                spot,
            }
        };
        LightTerms {
            source,
            ambient: material.ambient.truncate() * light.ambient.truncate(),
            diffuse: light.diffuse.truncate(),
            specular: light.specular.truncate(),
        }
    }

    /// Adds this light's contribution at the point of `sum`, whose unit
    /// normal is `normal`.
    #[inline(always)]
    fn add(&self, m: &MaterialTerms, normal: Vec3, sum: &mut Sum) {
        let (vp, half, factor) = match self.source {
            Source::Directional { vp, half, factor } => (vp, half, factor),
            Source::Positional {
                at,
                attenuation: [k0, k1, k2],
                spot,
            } => {
                let d = at - sum.v;
                let dist = d.length();
                let vp = d / dist;
                let att = 1.0 / (k0 + k1 * dist + k2 * dist * dist);
                (vp, None, att * Spot::factor(spot, vp))
            }
        };
        if factor == 0.0 {
            return;
        }
        let n_dot_l = normal.dot(vp);
        let mut term = self.ambient;
        if n_dot_l > 0.0 {
            term += n_dot_l * m.diffuse * self.diffuse;
            let h = half.unwrap_or_else(|| (vp + sum.to_eye).normalize_or_zero());
            let n_dot_h = normal.dot(h).max(0.0);
            // powf(0, 0) = 1, so shininess 0 gives the full specular. pow(x,
            // ±0) is 1 for every x, NaN included (C99 F.9.4.4), so the call
            // is skipped there: the default material's shininess.
            let phong = if m.shininess == 0.0 {
                1.0
            } else {
                n_dot_h.powf(m.shininess)
            };
            sum.specular += factor * phong * m.specular * self.specular;
        }
        sum.color += factor * term;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference_setup() -> Lighting {
        // sphere_modulate in SCENES.md: directional light (−1, 1, 1), ambient
        // 0.2, diffuse 0.8, specular 1; material 1, 1, 0.5, shininess 32.
        Lighting {
            lights: vec![Light {
                ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
                diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
                specular: Vec4::ONE,
                position: Vec4::new(-1.0, 1.0, 1.0, 0.0),
                ..Light::DEFAULT
            }],
            model: LightModel {
                ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
                separate_specular: true,
                ..LightModel::default()
            },
            front: Material {
                ambient: Vec4::ONE,
                diffuse: Vec4::ONE,
                specular: Vec4::new(0.5, 0.5, 0.5, 1.0),
                emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
                shininess: 32.0,
            },
            back: Material::default(),
        }
    }

    #[test]
    fn directional_light_follows_the_reference_formula() {
        let l = reference_setup();
        let n = Vec3::new(0.3, 0.5, 0.8).normalize();
        let shade = l.shade(Vec4::new(0.1, 0.2, -3.0, 1.0), n, &l.front);
        let light = Vec3::new(-1.0, 1.0, 1.0).normalize();
        let lambert = n.dot(light).max(0.0);
        let h = (light + Vec3::Z).normalize();
        let expect_primary = 0.2 + 0.8 * lambert;
        let expect_secondary = 0.5 * n.dot(h).max(0.0).powf(32.0);
        assert!((shade.primary.x - expect_primary).abs() < 1e-6);
        assert!((shade.secondary.y - expect_secondary).abs() < 1e-6);
        assert_eq!(shade.primary.w, 1.0);
    }

    #[test]
    fn faces_turned_from_the_light_get_ambient_only_and_no_specular() {
        let l = reference_setup();
        let n = -Vec3::new(-1.0, 1.0, 1.0).normalize();
        let shade = l.shade(Vec4::new(0.0, 0.0, -3.0, 1.0), n, &l.front);
        assert!((shade.primary.x - 0.2).abs() < 1e-6);
        assert_eq!(shade.secondary, Vec4::ZERO);
    }

    #[test]
    fn point_light_attenuates_and_spot_cuts_off() {
        let mut l = reference_setup();
        l.model.separate_specular = false;
        l.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
        l.lights[0].ambient = Vec4::ZERO;
        l.lights[0].specular = Vec4::ZERO;
        l.lights[0].attenuation = [0.0, 0.0, 1.0];
        let at = |p: Vec4, light: &Lighting| light.shade(p, Vec3::Z, &light.front).primary.x;
        // Light at the eye, vertex 2 units in front facing it: 0.8 / 2².
        assert!((at(Vec4::new(0.0, 0.0, -2.0, 1.0), &l) - 0.2).abs() < 1e-6);
        // Homogeneous points: (0, 0, −4, 2) is the same point.
        assert!((at(Vec4::new(0.0, 0.0, -4.0, 2.0), &l) - 0.2).abs() < 1e-6);
        l.lights[0].spot_cutoff = 10.0;
        l.lights[0].spot_direction = Vec3::new(0.0, 0.0, -1.0);
        assert!(at(Vec4::new(0.0, 0.0, -2.0, 1.0), &l) > 0.0);
        assert_eq!(at(Vec4::new(2.0, 0.0, -2.0, 1.0), &l), 0.0);
    }

    /// The lighting equation evaluated directly, every term at the point:
    /// what `shade` computed before its constants were prepared per draw.
    fn direct(l: &Lighting, eye: Vec4, normal: Vec3, material: &Material) -> Shade {
        let v = eye.truncate() / eye.w;
        let mut color =
            material.emission.truncate() + material.ambient.truncate() * l.model.ambient.truncate();
        let mut specular = Vec3::ZERO;
        let to_eye = if l.model.local_viewer {
            (-v).normalize_or_zero()
        } else {
            Vec3::Z
        };
        for light in &l.lights {
            let (vp, att) = if light.position.w == 0.0 {
                (light.position.truncate().normalize_or_zero(), 1.0)
            } else {
                let d = light.position.truncate() / light.position.w - v;
                let dist = d.length();
                let [k0, k1, k2] = light.attenuation;
                (d / dist, 1.0 / (k0 + k1 * dist + k2 * dist * dist))
            };
            let spot = if light.spot_cutoff == 180.0 {
                1.0
            } else {
                let cos = (-vp).dot(light.spot_direction.normalize_or_zero());
                if cos >= light.spot_cutoff.to_radians().cos() {
                    cos.max(0.0).powf(light.spot_exponent)
                } else {
                    0.0
                }
            };
            let factor = att * spot;
            if factor == 0.0 {
                continue;
            }
            let n_dot_l = normal.dot(vp);
            let mut term = material.ambient.truncate() * light.ambient.truncate();
            if n_dot_l > 0.0 {
                term += n_dot_l * material.diffuse.truncate() * light.diffuse.truncate();
                let h = (vp + to_eye).normalize_or_zero();
                let phong = normal.dot(h).max(0.0).powf(material.shininess);
                specular +=
                    factor * phong * material.specular.truncate() * light.specular.truncate();
            }
            color += factor * term;
        }
        let alpha = material.diffuse.w.clamp(0.0, 1.0);
        if l.model.separate_specular {
            Shade {
                primary: color.clamp(Vec3::ZERO, Vec3::ONE).extend(alpha),
                secondary: specular.clamp(Vec3::ZERO, Vec3::ONE).extend(0.0),
            }
        } else {
            Shade {
                primary: (color + specular)
                    .clamp(Vec3::ZERO, Vec3::ONE)
                    .extend(alpha),
                secondary: Vec4::ZERO,
            }
        }
    }

    #[test]
    fn prepared_constants_give_the_same_bits_as_the_direct_equation() {
        let mut l = reference_setup();
        l.lights.push(Light {
            position: Vec4::new(1.0, 2.0, 0.5, 1.0),
            spot_direction: Vec3::new(-0.3, -1.0, -0.6),
            spot_cutoff: 60.0,
            spot_exponent: 3.0,
            attenuation: [1.0, 0.2, 0.05],
            ..Light::light0()
        });
        l.lights.push(Light {
            position: Vec4::new(0.2, -0.4, 1.0, 0.0),
            spot_cutoff: 80.0,
            spot_direction: Vec3::new(-0.2, 0.4, -1.0),
            ..Light::light0()
        });
        let mut points = Vec::new();
        for i in 0..200 {
            let t = i as f32 * 0.37;
            let n = Vec3::new(t.sin(), (1.3 * t).cos(), 0.6 + 0.3 * (0.7 * t).sin());
            let eye = Vec4::new(0.5 * t.cos(), 0.3 * t.sin(), -2.0 - 0.01 * t, 1.0);
            points.push((eye, n.normalize()));
        }
        for (local_viewer, separate_specular, shininess) in
            [(false, true, 32.0), (true, false, 5.0), (false, false, 0.0)]
        {
            l.model.local_viewer = local_viewer;
            l.model.separate_specular = separate_specular;
            l.front.shininess = shininess;
            let prepared = Prepared::new(&l, &l.front);
            for &(eye, n) in &points {
                let want = direct(&l, eye, n, &l.front);
                let bits =
                    |s: Shade| [s.primary, s.secondary].map(|c| c.to_array().map(f32::to_bits));
                assert_eq!(bits(prepared.shade(eye, n)), bits(want));
                assert_eq!(bits(l.shade(eye, n, &l.front)), bits(want));
            }
        }
    }
}

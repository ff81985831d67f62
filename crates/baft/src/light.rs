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
    pub fn shade(&self, eye: Vec4, normal: Vec3, material: &Material) -> Shade {
        let v = eye.truncate() / eye.w;
        let mut color = material.emission.truncate()
            + material.ambient.truncate() * self.model.ambient.truncate();
        let mut specular = Vec3::ZERO;
        let to_eye = if self.model.local_viewer {
            (-v).normalize_or_zero()
        } else {
            Vec3::Z
        };
        for light in &self.lights {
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
                let n_dot_h = normal.dot(h).max(0.0);
                // powf(0, 0) = 1, so shininess 0 gives the full specular.
                let phong = n_dot_h.powf(material.shininess);
                specular +=
                    factor * phong * material.specular.truncate() * light.specular.truncate();
            }
            color += factor * term;
        }
        let alpha = material.diffuse.w.clamp(0.0, 1.0);
        if self.model.separate_specular {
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
}

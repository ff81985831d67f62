//! Lights, materials and the light model (GL 1.5 §2.14).

use glam::{Mat3, Vec3, Vec4};

use super::*;

impl Context {
    /// `glLightfv(LIGHTi, name, values)`: positions and spot directions are
    /// taken to eye coordinates by the modelview matrix current now.
    pub fn lightfv(&mut self, light: GLenum, name: GLenum, values: &[f32]) {
        if self.inside_begin() {
            return;
        }
        let Some(i) = light
            .checked_sub(LIGHT0)
            .map(|i| i as usize)
            .filter(|&i| i < MAX_LIGHTS)
        else {
            return self.fail(INVALID_ENUM);
        };
        let v4 = || {
            Vec4::new(
                values[0],
                values[1],
                values[2],
                *values.get(3).unwrap_or(&1.0),
            )
        };
        let need = match name {
            AMBIENT | DIFFUSE | SPECULAR | POSITION => 4,
            SPOT_DIRECTION => 3,
            _ => 1,
        };
        if values.len() < need {
            return self.fail(INVALID_VALUE);
        }
        let modelview = self.modelview.top();
        let l = &mut self.lights[i];
        let v = values[0];
        match name {
            AMBIENT => l.ambient = v4(),
            DIFFUSE => l.diffuse = v4(),
            SPECULAR => l.specular = v4(),
            POSITION => l.position = modelview * v4(),
            SPOT_DIRECTION => {
                l.spot_direction =
                    Mat3::from_mat4(modelview) * Vec3::new(values[0], values[1], values[2]);
            }
            SPOT_EXPONENT if (0.0..=128.0).contains(&v) => l.spot_exponent = v,
            SPOT_CUTOFF if (0.0..=90.0).contains(&v) || v == 180.0 => l.spot_cutoff = v,
            CONSTANT_ATTENUATION if v >= 0.0 => l.attenuation[0] = v,
            LINEAR_ATTENUATION if v >= 0.0 => l.attenuation[1] = v,
            QUADRATIC_ATTENUATION if v >= 0.0 => l.attenuation[2] = v,
            SPOT_EXPONENT
            | SPOT_CUTOFF
            | CONSTANT_ATTENUATION
            | LINEAR_ATTENUATION
            | QUADRATIC_ATTENUATION => self.fail(INVALID_VALUE),
            _ => self.fail(INVALID_ENUM),
        }
    }

    /// `glLightf`: one value.
    pub fn lightf(&mut self, light: GLenum, name: GLenum, value: f32) {
        if matches!(
            name,
            AMBIENT | DIFFUSE | SPECULAR | POSITION | SPOT_DIRECTION
        ) {
            return self.fail(INVALID_ENUM);
        }
        self.lightfv(light, name, &[value]);
    }

    /// `glMaterialfv(face, name, values)`: allowed between `begin` and
    /// `end`, where it changes the material from the next vertex's draw on
    /// (baft applies the block's last material to the whole block).
    pub fn materialfv(&mut self, face: GLenum, name: GLenum, values: &[f32]) {
        let faces: &[bool; 2] = match face {
            FRONT => &[true, false],
            BACK => &[false, true],
            FRONT_AND_BACK => &[true, true],
            _ => return self.fail(INVALID_ENUM),
        };
        let need = if matches!(name, SHININESS) { 1 } else { 4 };
        if values.len() < need {
            return self.fail(INVALID_VALUE);
        }
        let v4 = Vec4::new(
            values[0],
            *values.get(1).unwrap_or(&0.0),
            *values.get(2).unwrap_or(&0.0),
            *values.get(3).unwrap_or(&1.0),
        );
        if name == SHININESS && !(0.0..=128.0).contains(&values[0]) {
            return self.fail(INVALID_VALUE);
        }
        if !matches!(
            name,
            AMBIENT | DIFFUSE | SPECULAR | EMISSION | SHININESS | AMBIENT_AND_DIFFUSE
        ) {
            return self.fail(INVALID_ENUM);
        }
        for (m, on) in [&mut self.front, &mut self.back].into_iter().zip(faces) {
            if !on {
                continue;
            }
            match name {
                AMBIENT => m.ambient = v4,
                DIFFUSE => m.diffuse = v4,
                SPECULAR => m.specular = v4,
                EMISSION => m.emission = v4,
                SHININESS => m.shininess = values[0],
                _ => {
                    m.ambient = v4;
                    m.diffuse = v4;
                }
            }
        }
    }

    /// `glMaterialf(face, SHININESS, value)`.
    pub fn materialf(&mut self, face: GLenum, name: GLenum, value: f32) {
        if name != SHININESS {
            return self.fail(INVALID_ENUM);
        }
        self.materialfv(face, name, &[value]);
    }

    /// `glLightModelfv` (`LIGHT_MODEL_AMBIENT`, or one value).
    pub fn light_modelfv(&mut self, name: GLenum, values: &[f32]) {
        if self.inside_begin() {
            return;
        }
        match name {
            LIGHT_MODEL_AMBIENT if values.len() >= 4 => {
                self.model.ambient = Vec4::from_slice(&values[..4]);
            }
            LIGHT_MODEL_AMBIENT => self.fail(INVALID_VALUE),
            _ => self.light_modeli(name, values.first().copied().unwrap_or(0.0) as i32),
        }
    }

    /// `glLightModeli`: local viewer, two-sided lighting, and the colour
    /// control (`SINGLE_COLOR` or `SEPARATE_SPECULAR_COLOR`).
    pub fn light_modeli(&mut self, name: GLenum, value: i32) {
        if self.inside_begin() {
            return;
        }
        match name {
            LIGHT_MODEL_LOCAL_VIEWER => self.model.local_viewer = value != 0,
            LIGHT_MODEL_TWO_SIDE => self.model.two_side = value != 0,
            LIGHT_MODEL_COLOR_CONTROL => match value as GLenum {
                SINGLE_COLOR => self.model.separate_specular = false,
                SEPARATE_SPECULAR_COLOR => self.model.separate_specular = true,
                _ => self.fail(INVALID_ENUM),
            },
            _ => self.fail(INVALID_ENUM),
        }
    }
}

//! Transforms: the matrix stack and the matrices of GL and GLU
//! (digest §5, §7; GL 1.5 §2.11).
//!
//! Matrices are column-major `glam::Mat4` in f32, as GL stores them. Each
//! operation's matrix is built in f64 (as `glRotated`, `gluPerspective` and
//! `gluLookAt` are specified, in double) and rounded to f32 once; products
//! are formed in f32, post-multiplying like GL: `M ← M · Op`, so the last
//! operation listed is the first applied to a vertex.

use glam::{DMat4, DVec3, Mat3, Mat4, Vec3};

use crate::error::{Error, Result};

/// `glRotated(angle, x, y, z)`: a right-handed rotation by `degrees` about
/// the axis, normalised first. A zero axis gives the identity.
pub fn rotation(degrees: f64, axis: [f64; 3]) -> Mat4 {
    let axis = DVec3::from_array(axis);
    let len = axis.length();
    if len == 0.0 || !len.is_finite() {
        return Mat4::IDENTITY;
    }
    DMat4::from_axis_angle(axis / len, degrees.to_radians()).as_mat4()
}

/// `glTranslated(x, y, z)`.
pub fn translation(v: [f64; 3]) -> Mat4 {
    DMat4::from_translation(DVec3::from_array(v)).as_mat4()
}

/// `glScaled(x, y, z)`.
pub fn scaling(v: [f64; 3]) -> Mat4 {
    DMat4::from_scale(DVec3::from_array(v)).as_mat4()
}

/// `gluPerspective(fovy, aspect, near, far)` (GLU 9.0.2): `fovy` in degrees,
/// `c = cot(fovy/2)`, rows `(c/aspect, 0, 0, 0)`, `(0, c, 0, 0)`,
/// `(0, 0, −(f+n)/(f−n), −2fn/(f−n))`, `(0, 0, −1, 0)`.
pub fn perspective(fovy: f64, aspect: f64, near: f64, far: f64) -> Result<Mat4> {
    let half = (fovy / 2.0).to_radians();
    let depth = far - near;
    if !(fovy > 0.0 && fovy < 180.0) || aspect == 0.0 || depth == 0.0 || half.sin() == 0.0 {
        return Err(Error::Parameter(format!(
            "perspective({fovy}, {aspect}, {near}, {far}) is degenerate: fovy must be in (0, 180), \
             aspect non-zero and near ≠ far"
        )));
    }
    let c = half.cos() / half.sin();
    Ok(DMat4::from_cols_array(&[
        c / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        c,
        0.0,
        0.0,
        0.0,
        0.0,
        -(far + near) / depth,
        -1.0,
        0.0,
        0.0,
        -2.0 * far * near / depth,
        0.0,
    ])
    .as_mat4())
}

/// `glFrustum(l, r, b, t, n, f)` (GL 1.5 §2.11.1, eq. 2.8).
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<Mat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return Err(Error::Parameter(format!(
            "frustum({l}, {r}, {b}, {t}, {n}, {f}) is invalid: near and far must be positive, \
             and left ≠ right, bottom ≠ top, near ≠ far"
        )));
    }
    Ok(DMat4::from_cols_array(&[
        2.0 * n / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 * n / (t - b),
        0.0,
        0.0,
        (r + l) / (r - l),
        (t + b) / (t - b),
        -(f + n) / (f - n),
        -1.0,
        0.0,
        0.0,
        -2.0 * f * n / (f - n),
        0.0,
    ])
    .as_mat4())
}

/// `glOrtho(l, r, b, t, n, f)` (GL 1.5 §2.11.1, eq. 2.9).
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<Mat4> {
    if l == r || b == t || n == f {
        return Err(Error::Parameter(format!(
            "ortho({l}, {r}, {b}, {t}, {n}, {f}) is invalid: left ≠ right, bottom ≠ top and \
             near ≠ far are needed"
        )));
    }
    Ok(DMat4::from_cols_array(&[
        2.0 / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 / (t - b),
        0.0,
        0.0,
        0.0,
        0.0,
        -2.0 / (f - n),
        0.0,
        -(r + l) / (r - l),
        -(t + b) / (t - b),
        -(f + n) / (f - n),
        1.0,
    ])
    .as_mat4())
}

/// `gluLookAt(eye, center, up)` as GLU 9.0.2 computes it (in float):
/// `F = normalize(center − eye)`, `S = normalize(F × up)`, `U = S × F`,
/// `M = [S; U; −F] · T(−eye)`.
pub fn look_at(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> Result<Mat4> {
    let e = Vec3::from_array(eye.map(|v| v as f32));
    let c = Vec3::from_array(center.map(|v| v as f32));
    let u = Vec3::from_array(up.map(|v| v as f32));
    let f = (c - e).normalize_or_zero();
    let s = f.cross(u).normalize_or_zero();
    if f == Vec3::ZERO || s == Vec3::ZERO {
        return Err(Error::Parameter(format!(
            "look_at: eye {eye:?} and center {center:?} must differ, and up {up:?} must not be \
             parallel to the view direction"
        )));
    }
    let up = s.cross(f);
    let rotation = Mat4::from_cols(
        glam::Vec4::new(s.x, up.x, -f.x, 0.0),
        glam::Vec4::new(s.y, up.y, -f.y, 0.0),
        glam::Vec4::new(s.z, up.z, -f.z, 0.0),
        glam::Vec4::W,
    );
    Ok(rotation * Mat4::from_translation(-e))
}

/// The matrix that transforms normals: the inverse transpose of the
/// modelview's upper-left 3x3 (GL 1.5 §2.11.3).
pub fn normal_matrix(modelview: &Mat4) -> Mat3 {
    Mat3::from_mat4(*modelview).inverse().transpose()
}

/// Why a matrix stack operation failed (GL's `STACK_OVERFLOW` and
/// `STACK_UNDERFLOW`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StackError {
    #[error("the matrix stack is full")]
    Overflow,
    #[error("the matrix stack has only one matrix to pop")]
    Underflow,
}

/// A matrix stack as GL keeps one per matrix mode: the top is the current
/// matrix; `push` duplicates it and `pop` restores the one below.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl Default for MatrixStack {
    fn default() -> Self {
        MatrixStack::new(32)
    }
}

impl MatrixStack {
    /// A stack holding the identity that can grow to `max_depth` matrices
    /// (GL's `MAX_MODELVIEW_STACK_DEPTH`, 32 in Mesa).
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            stack: vec![Mat4::IDENTITY],
            max_depth: max_depth.max(1),
        }
    }

    pub fn top(&self) -> Mat4 {
        *self.stack.last().expect("a matrix stack is never empty")
    }

    fn top_mut(&mut self) -> &mut Mat4 {
        self.stack
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn push(&mut self) -> Result<(), StackError> {
        if self.stack.len() >= self.max_depth {
            return Err(StackError::Overflow);
        }
        self.stack.push(self.top());
        Ok(())
    }

    pub fn pop(&mut self) -> Result<(), StackError> {
        if self.stack.len() <= 1 {
            return Err(StackError::Underflow);
        }
        self.stack.pop();
        Ok(())
    }

    pub fn load_identity(&mut self) {
        *self.top_mut() = Mat4::IDENTITY;
    }

    pub fn load(&mut self, m: Mat4) {
        *self.top_mut() = m;
    }

    /// `M ← M · m` (`glMultMatrix`).
    pub fn mult(&mut self, m: Mat4) {
        let top = self.top_mut();
        *top *= m;
    }

    pub fn translate(&mut self, v: [f64; 3]) {
        self.mult(translation(v));
    }

    pub fn rotate(&mut self, degrees: f64, axis: [f64; 3]) {
        self.mult(rotation(degrees, axis));
    }

    pub fn scale(&mut self, v: [f64; 3]) {
        self.mult(scaling(v));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    fn close(a: Mat4, b: Mat4) -> bool {
        a.abs_diff_eq(b, 1e-6)
    }

    #[test]
    fn rotation_is_right_handed_in_degrees() {
        let r = rotation(90.0, [0.0, 0.0, 2.0]);
        let v = r * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!(v.abs_diff_eq(Vec4::new(0.0, 1.0, 0.0, 1.0), 1e-6));
        assert_eq!(rotation(30.0, [0.0; 3]), Mat4::IDENTITY);
    }

    #[test]
    fn stack_post_multiplies_and_restores() {
        let mut s = MatrixStack::new(3);
        s.translate([0.0, 0.0, -4.0]);
        s.push().unwrap();
        s.rotate(90.0, [0.0, 1.0, 0.0]);
        // The last operation applies first: rotate (1,0,0) to (0,0,-1), then translate.
        let v = s.top() * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!(v.abs_diff_eq(Vec4::new(0.0, 0.0, -5.0, 1.0), 1e-6));
        s.pop().unwrap();
        assert!(close(s.top(), translation([0.0, 0.0, -4.0])));
        assert_eq!(s.pop(), Err(StackError::Underflow));
        s.push().unwrap();
        s.push().unwrap();
        assert_eq!(s.push(), Err(StackError::Overflow));
    }

    #[test]
    fn perspective_maps_near_and_far_to_the_ndc_depth_range() {
        let p = perspective(60.0, 4.0 / 3.0, 1.0, 30.0).unwrap();
        let near = p * Vec4::new(0.0, 0.0, -1.0, 1.0);
        let far = p * Vec4::new(0.0, 0.0, -30.0, 1.0);
        assert!((near.z / near.w + 1.0).abs() < 1e-6);
        assert!((far.z / far.w - 1.0).abs() < 1e-5);
        // The lecture's a4 = −A3: w is the eye-space depth.
        assert_eq!(far.w, 30.0);
        let f = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 30.0).unwrap();
        assert!(close(f, perspective(90.0, 1.0, 1.0, 30.0).unwrap()));
        assert!(perspective(0.0, 1.0, 1.0, 2.0).is_err());
    }

    #[test]
    fn look_at_puts_the_eye_at_the_origin_looking_down_minus_z() {
        let m = look_at([1.5, 3.1, 4.5], [1.5, 3.1, 1.5], [0.0, 1.0, 0.0]).unwrap();
        let eye = m * Vec4::new(1.5, 3.1, 4.5, 1.0);
        let center = m * Vec4::new(1.5, 3.1, 1.5, 1.0);
        assert!(eye.abs_diff_eq(Vec4::W, 1e-6));
        assert!(center.abs_diff_eq(Vec4::new(0.0, 0.0, -3.0, 1.0), 1e-5));
        assert!(look_at([0.0; 3], [0.0; 3], [0.0, 1.0, 0.0]).is_err());
    }

    #[test]
    fn ortho_maps_its_box_to_the_unit_cube() {
        let o = ortho(0.0, 848.0, 0.0, 224.0, -1.0, 1.0).unwrap();
        let v = o * Vec4::new(848.0, 0.0, 0.5, 1.0);
        assert!(v.abs_diff_eq(Vec4::new(1.0, -1.0, -0.5, 1.0), 1e-6));
    }

    #[test]
    fn normals_use_the_inverse_transpose() {
        let m = scaling([2.0, 1.0, 1.0]);
        let n = normal_matrix(&m) * Vec3::new(1.0, 1.0, 0.0);
        // A plane x + y = c scaled by 2 in x has normal (1/2, 1, 0).
        assert!(n.abs_diff_eq(Vec3::new(0.5, 1.0, 0.0), 1e-6));
    }
}

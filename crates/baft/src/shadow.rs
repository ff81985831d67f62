//! Shadows (digest §12–13): projected planar shadows and shadow buffers.
//!
//! **Projected shadows.** A point V seen from a point light S falls on the
//! plane n·(P − A) = 0 where the ray from S through V meets it, at
//! `t* = n·(A − S) / n·(V − S)` (exercise 1), that is
//! `V' = S + (V − S)·t*`. In homogeneous coordinates this is one matrix
//! (exercise 2): with the plane as `p = (n, −n·A)` and the light as
//! `s = (S, 1)` — or `(d, 0)` for a directional light towards d, the limit
//! of S far away — `M = (p·s) I − s pᵀ` gives `V' = M V` after the division
//! by w. [`planar_shadow`] builds it.
//!
//! **Shadow buffers.** A [`ShadowMap`] is the depth buffer of the scene
//! rendered with the eye at the light: a perspective (spot or aimed point
//! light) or orthographic (directional light) view, or six 90° views for a
//! point light that must see all around. A fragment's point P is looked up
//! by its place in that buffer, and P is in shadow where the nearest
//! surface the light sees there is nearer than P: `d[i][j] < D`.

use glam::{DVec3, DVec4, Mat4, Vec3, Vec4};

use crate::error::{Error, Result};
use crate::pipeline::CompareFunc;
use crate::texture::cubemap;

/// Exercise 1: where the ray from the light `s` through `v` meets the plane
/// through `a` with normal `n`, as the parameter `t*` of `s + (v − s)·t`.
/// `None` if the ray runs parallel to the plane.
pub fn ray_plane(s: DVec3, v: DVec3, a: DVec3, n: DVec3) -> Option<f64> {
    let denominator = n.dot(v - s);
    (denominator != 0.0).then(|| n.dot(a - s) / denominator)
}

/// Exercise 2: the matrix that projects points from `light` (homogeneous:
/// w = 1 for a point light, w = 0 for a directional light shining from
/// direction xyz) onto the plane through `point` with normal `normal`.
///
/// Errors: a point light on the plane (every point would project onto the
/// light), a directional light parallel to the plane (its shadows never
/// meet it), a zero normal.
pub fn planar_shadow(light: DVec4, point: DVec3, normal: DVec3) -> Result<Mat4> {
    if normal.length_squared() == 0.0 || !normal.is_finite() {
        return Err(Error::Parameter(
            "the shadow plane's normal cannot be zero".into(),
        ));
    }
    let plane = normal.extend(-normal.dot(point));
    let dot = plane.dot(light);
    if dot.abs() < 1e-12 * normal.length() * light.truncate().length().max(1.0) {
        return Err(Error::Parameter(if light.w == 0.0 {
            "the directional light runs parallel to the shadow plane: its shadows never meet it"
                .into()
        } else {
            "the light lies in the shadow plane: shadows cannot be projected from it".into()
        }));
    }
    // M = (p·s) I − s pᵀ, column by column (M[col][row] = dot·δ − s[row]·p[col]).
    let cols = [0, 1, 2, 3].map(|c| {
        let mut col = DVec4::ZERO;
        for r in 0..4 {
            col[r] = if r == c { dot } else { 0.0 } - light[r] * plane[c];
        }
        col
    });
    Ok(glam::DMat4::from_cols(cols[0], cols[1], cols[2], cols[3]).as_mat4())
}

/// A light's depth buffer.
#[derive(Clone, Debug, PartialEq)]
pub enum ShadowMap {
    /// One view: window depths, `width` x `height`, row 0 at the top (the
    /// view's t = 1).
    Planar {
        width: u32,
        height: u32,
        depth: Vec<f32>,
    },
    /// Six 90° views from the light, faces in cube-map order and
    /// orientation (rows top first, row 0 at t = 0), with the views' near
    /// and far planes.
    Cube {
        size: u32,
        faces: Vec<Vec<f32>>,
        near: f32,
        far: f32,
    },
}

impl ShadowMap {
    /// How much of the light reaches the point at `coord` (see
    /// `ShadowTest::matrix`): the fraction of the k x k buffer texels around
    /// it whose stored depth is not nearer than the point's. Points outside
    /// a planar map's view are lit (GL's CLAMP_TO_BORDER with a border depth
    /// of 1, compared with LEQUAL).
    pub fn visibility(&self, coord: Vec4, k: u32) -> f32 {
        self.compare(coord, k, CompareFunc::Lequal)
    }

    /// [`ShadowMap::visibility`] with any comparison: the fraction of the
    /// k x k texels around the point whose stored depth d passes
    /// `func(point's depth, d)` (GL's `TEXTURE_COMPARE_FUNC`, LEQUAL for
    /// shadows). Outside a planar map the stored depth is 1 (the border).
    pub fn compare(&self, coord: Vec4, k: u32, func: CompareFunc) -> f32 {
        let k = k.max(1) as i32;
        // The k x k texels nearest to continuous texel coordinate u start at
        // ⌊u − k/2 + ½⌋ (for k = 1, the texel containing u).
        let first = |u: f32| (u - k as f32 * 0.5 + 0.5).floor() as i32;
        match self {
            ShadowMap::Planar {
                width,
                height,
                depth,
            } => {
                if coord.w.is_nan() || coord.w <= 0.0 {
                    return 1.0;
                }
                let p = coord.truncate() / coord.w;
                let (w, h) = (*width as i32, *height as i32);
                let (i, j) = (first(p.x * w as f32), first(p.y * h as f32));
                let mut lit = 0;
                for dj in 0..k {
                    for di in 0..k {
                        let (x, y) = (i + di, j + dj);
                        let stored = if x < 0 || y < 0 || x >= w || y >= h {
                            1.0
                        } else {
                            // t grows upwards; rows are stored top first.
                            depth[((h - 1 - y) * w + x) as usize]
                        };
                        if func.test(p.z, stored) {
                            lit += 1;
                        }
                    }
                }
                lit as f32 / (k * k) as f32
            }
            ShadowMap::Cube {
                size,
                faces,
                near,
                far,
            } => {
                let d = coord.truncate() / coord.w;
                let Some((face, s, t)) = cubemap::select(d) else {
                    return 1.0;
                };
                let ma = d.abs().max_element();
                // The point's window depth in that face's 90° perspective view.
                let (n, f) = (*near, *far);
                let z_ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * ma);
                let z = 0.5 * z_ndc + 0.5;
                let n_px = *size as i32;
                let (i, j) = (first(s * n_px as f32), first(t * n_px as f32));
                let mut lit = 0;
                for dj in 0..k {
                    for di in 0..k {
                        let (x, y) = ((i + di).clamp(0, n_px - 1), (j + dj).clamp(0, n_px - 1));
                        if func.test(z, faces[face][(y * n_px + x) as usize]) {
                            lit += 1;
                        }
                    }
                }
                lit as f32 / (k * k) as f32
            }
        }
    }
}

impl ShadowMap {
    /// The buffer as a grey picture, rows top first: depth stretched so the
    /// nearest stored depth is black and the farthest white (the
    /// background, depth 1, stays white); a cube map as a horizontal cross.
    pub fn picture(&self) -> crate::texture::TexImage {
        match self {
            ShadowMap::Planar {
                width,
                height,
                depth,
            } => {
                let g = grey(depth);
                let texels = depth.iter().map(|d| g(*d)).collect();
                crate::texture::TexImage::new(*width, *height, texels).expect("a valid size")
            }
            ShadowMap::Cube { size, faces, .. } => {
                let all: Vec<f32> = faces.iter().flatten().copied().collect();
                let g = grey(&all);
                let n = *size;
                let mut texels = vec![[0, 0, 0, 255]; (4 * n * 3 * n) as usize];
                // posx negx posy negy posz negz in the cross's cells.
                let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
                for (face, (cx, cy)) in faces.iter().zip(cells) {
                    for y in 0..n {
                        for x in 0..n {
                            let d = face[(y * n + x) as usize];
                            texels[((cy * n + y) * 4 * n + cx * n + x) as usize] = g(d);
                        }
                    }
                }
                crate::texture::TexImage::new(4 * n, 3 * n, texels).expect("a valid size")
            }
        }
    }
}

/// The matrix from [0, 1]-free clip coordinates to a planar map's
/// coordinates: `T(½, ½, ½)·S(½, ½, ½)`, as the shadow-map texture matrix.
pub fn bias_matrix() -> Mat4 {
    Mat4::from_translation(Vec3::splat(0.5)) * Mat4::from_scale(Vec3::splat(0.5))
}

/// The grey level of each depth in a picture of `depths`: the nearest
/// drawn depth black, the farthest 0.9 (light grey), and 1 (nothing drawn)
/// white.
pub(crate) fn grey(depths: &[f32]) -> impl Fn(f32) -> [u8; 4] {
    let (lo, hi) = depths
        .iter()
        .filter(|d| **d < 1.0)
        .fold((1.0f32, 0.0f32), |(a, b), &d| (a.min(d), b.max(d)));
    let span = (hi - lo).max(1e-6);
    move |d: f32| {
        let v = if d >= 1.0 { 1.0 } else { (d - lo) / span * 0.9 };
        let g = (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        [g, g, g, 255]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn v3() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        /// Exercise 1: V' = S + (V − S)·t* lies on the plane and on the ray.
        #[test]
        fn exercise_1_the_ray_meets_the_plane_at_t_star(s in v3(), v in v3(), a in v3(), n in v3()) {
            prop_assume!(n.length() > 0.1 && (v - s).length() > 0.1);
            prop_assume!(n.normalize().dot((v - s).normalize()).abs() > 0.05);
            let t = ray_plane(s, v, a, n).unwrap();
            let hit = s + (v - s) * t;
            prop_assert!(n.dot(hit - a).abs() < 1e-6 * (1.0 + hit.length() * n.length()));
            prop_assert!((hit - s).cross(v - s).length() < 1e-6 * (1.0 + (hit - s).length() * (v - s).length()));
        }

        /// Exercise 2: the matrix gives the formula's V', and points on the
        /// plane stay where they are.
        #[test]
        fn exercise_2_the_matrix_is_the_formula(s in v3(), v in v3(), a in v3(), n in v3(), q in v3()) {
            prop_assume!(n.length() > 0.1 && (v - s).length() > 0.1);
            prop_assume!(n.normalize().dot((v - s).normalize()).abs() > 0.05);
            prop_assume!(n.normalize().dot(s - a).abs() > 0.1);
            let m = planar_shadow(s.extend(1.0), a, n).unwrap().as_dmat4();
            let t = ray_plane(s, v, a, n).unwrap();
            let expect = s + (v - s) * t;
            let got = m * v.extend(1.0);
            prop_assume!(got.w.abs() > 1e-3);
            let got = got.truncate() / got.w;
            prop_assert!((got - expect).length() < 1e-3 * (1.0 + expect.length()), "{got} vs {expect}");
            // A point on the plane: project q onto the plane first.
            let on = q - n * (n.dot(q - a) / n.length_squared());
            let p = m * on.extend(1.0);
            let p = p.truncate() / p.w;
            prop_assert!((p - on).length() < 1e-3 * (1.0 + on.length()));
        }
    }

    #[test]
    fn the_reference_matrix_and_the_degenerate_lights() {
        // SCENES.md's shadow_planar: S = (3, 6, 2), plane y = 0.
        let m = planar_shadow(DVec4::new(3.0, 6.0, 2.0, 1.0), DVec3::ZERO, DVec3::Y).unwrap();
        let expect = Mat4::from_cols_array(&[
            6., 0., 0., 0., -3., 0., -2., -1., 0., 0., 6., 0., 0., 0., 0., 6.,
        ]);
        assert_eq!(m, expect);
        // A directional light from straight above drops points straight down.
        let d = planar_shadow(DVec4::new(0.0, 1.0, 0.0, 0.0), DVec3::ZERO, DVec3::Y).unwrap();
        let p = d * Vec4::new(2.0, 5.0, -1.0, 1.0);
        assert!((p.truncate() / p.w).abs_diff_eq(Vec3::new(2.0, 0.0, -1.0), 1e-6));
        assert!(
            planar_shadow(DVec4::new(1.0, 0.0, 1.0, 1.0), DVec3::ZERO, DVec3::Y).is_err(),
            "light in the plane"
        );
        assert!(
            planar_shadow(DVec4::new(1.0, 0.0, 0.0, 0.0), DVec3::ZERO, DVec3::Y).is_err(),
            "parallel light"
        );
        assert!(planar_shadow(DVec4::new(1.0, 2.0, 0.0, 1.0), DVec3::ZERO, DVec3::ZERO).is_err());
    }

    #[test]
    fn planar_maps_compare_depths_with_lequal_and_filter() {
        // A 4x4 map: nearer (0.3) on its left half, far (1.0) on the right.
        let depth = (0..16).map(|k| if k % 4 < 2 { 0.3 } else { 1.0 }).collect();
        let map = ShadowMap::Planar {
            width: 4,
            height: 4,
            depth,
        };
        let at = |s: f32, r: f32| map.visibility(Vec4::new(s, 0.5, r, 1.0), 1);
        assert_eq!(at(0.1, 0.5), 0.0, "behind the occluder");
        assert_eq!(at(0.1, 0.3), 1.0, "on it (LEQUAL)");
        assert_eq!(at(0.9, 0.5), 1.0);
        assert_eq!(at(1.5, 0.5), 1.0, "outside the map: lit");
        // 2x2 samples straddling the edge: half lit.
        assert_eq!(map.visibility(Vec4::new(0.5, 0.5, 0.5, 1.0), 2), 0.5);
    }
}

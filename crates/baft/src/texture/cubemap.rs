//! Cube maps (GL 1.3; GL 1.5 §3.8.6, table 3.20; digest §10).
//!
//! A cube map is six square images, the faces of a cube around the
//! origin. A direction (s, t, r) selects the face of its major axis, and the
//! face's own coordinates come from the other two components divided by the
//! major one:
//!
//! | major axis | face | sc | tc |
//! | --- | --- | --- | --- |
//! | +rx | POSITIVE_X | −rz | −ry |
//! | −rx | NEGATIVE_X | +rz | −ry |
//! | +ry | POSITIVE_Y | +rx | +rz |
//! | −ry | NEGATIVE_Y | +rx | −rz |
//! | +rz | POSITIVE_Z | +rx | −ry |
//! | −rz | NEGATIVE_Z | −rx | −ry |
//!
//! `s = ½(sc/|ma| + 1)`, `t = ½(tc/|ma| + 1)`. Ties between axes go to x,
//! then y. Face images are stored as GL receives them: row 0 is t = 0, which
//! for the side faces is the +y side, so a face file is read top row first
//! (SCENES.md §1.5). That table puts the faces in a *left-handed* cube
//! space (looking towards +Z with +Y up, +X is on the right), the
//! convention of the shared cube maps and of most photographed ones.
//!
//! Each face is filtered as a 2-D texture with its own wrap modes (GL 1.5);
//! λ for a 2x2 quad comes from the face coordinates of all four pixels on
//! the face of the quad's first pixel, so a quad straddling an edge still
//! gets finite derivatives. The *seamless* option (beyond GL 1.5, GL 3.2's
//! `TEXTURE_CUBE_MAP_SEAMLESS`) makes LINEAR taps that fall off a face read
//! the neighbouring face's texel instead of clamping.

use glam::{Vec3, Vec4};

use super::sampler::{LevelChoice, Sampler, SamplerParams, floor};
use super::{TexImage, Texture};
use crate::error::{Error, Result};

named_enum! {
    /// A face of a cube map, in GL's target order.
    CubeFace {
        PositiveX = "posx",
        NegativeX = "negx",
        PositiveY = "posy",
        NegativeY = "negy",
        PositiveZ = "posz",
        NegativeZ = "negz",
    }
}

/// The face `r` points to and its (s, t) on it, by table 3.20; `None` for
/// the zero vector or NaN.
#[inline]
pub fn select(r: Vec3) -> Option<(usize, f32, f32)> {
    let a = r.abs();
    let (face, sc, tc, ma) = if a.x >= a.y && a.x >= a.z {
        if r.x >= 0.0 {
            (0, -r.z, -r.y, a.x)
        } else {
            (1, r.z, -r.y, a.x)
        }
    } else if a.y >= a.z {
        if r.y >= 0.0 {
            (2, r.x, r.z, a.y)
        } else {
            (3, r.x, -r.z, a.y)
        }
    } else if r.z >= 0.0 {
        (4, r.x, -r.y, a.z)
    } else {
        (5, -r.x, -r.y, a.z)
    };
    // Zero, or NaN, has no face.
    if ma.is_nan() || ma <= 0.0 {
        return None;
    }
    Some((face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)))
}

/// (s, t) of direction `r` on face `face`, whether or not it is `r`'s own
/// face (for derivatives across a quad).
#[inline]
fn on_face(face: usize, r: Vec3) -> (f32, f32) {
    let (sc, tc, ma) = match face {
        0 => (-r.z, -r.y, r.x),
        1 => (r.z, -r.y, -r.x),
        2 => (r.x, r.z, r.y),
        3 => (r.x, -r.z, -r.y),
        4 => (r.x, -r.y, r.z),
        _ => (-r.x, -r.y, -r.z),
    };
    let ma = if ma.abs() < 1e-30 { 1e-30 } else { ma.abs() };
    (0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0))
}

/// The direction of face coordinates (sc, tc) in [−1, 1]² on `face`: the
/// inverse of table 3.20.
#[inline]
pub fn direction(face: usize, sc: f32, tc: f32) -> Vec3 {
    match face {
        0 => Vec3::new(1.0, -tc, -sc),
        1 => Vec3::new(-1.0, -tc, sc),
        2 => Vec3::new(sc, 1.0, tc),
        3 => Vec3::new(sc, -1.0, -tc),
        4 => Vec3::new(sc, -tc, 1.0),
        _ => Vec3::new(-sc, -tc, -1.0),
    }
}

/// A cube-map texture and its parameters prepared for sampling.
pub struct CubeSampler<'t> {
    faces: Vec<Sampler<'t>>,
    seamless: bool,
}

impl<'t> CubeSampler<'t> {
    /// `None` if any face is incomplete for these parameters.
    pub fn new(
        texture: &'t Texture,
        params: &SamplerParams,
        unit_bias: f32,
        seamless: bool,
    ) -> Option<Self> {
        let faces = (0..6)
            .map(|k| Sampler::for_levels(texture.face(k), params, unit_bias))
            .collect::<Option<Vec<_>>>()?;
        Some(CubeSampler { faces, seamless })
    }

    /// λ for a quad whose pixels look up `dirs` (top-left, top-right,
    /// bottom-left, bottom-right), measured on the first pixel's face.
    pub fn lod(&self, dirs: &[Vec3; 4]) -> f32 {
        let Some((face, ..)) = select(dirs[0]) else {
            return 0.0;
        };
        let st = dirs.map(|d| on_face(face, d));
        self.faces[face].lod(
            st[1].0 - st[0].0,
            st[1].1 - st[0].1,
            st[2].0 - st[0].0,
            st[2].1 - st[0].1,
        )
    }

    /// The sampler of face `k` (in [`CubeFace::ALL`] order).
    pub(crate) fn face(&self, k: usize) -> &Sampler<'t> {
        &self.faces[k]
    }

    /// The filtered value in direction `r` at level of detail `lambda`.
    pub fn sample(&self, r: Vec3, lambda: f32) -> Vec4 {
        let Some((face, s, t)) = select(r) else {
            return Vec4::ZERO;
        };
        let sampler = &self.faces[face];
        if !self.seamless {
            return sampler.sample(s, t, lambda);
        }
        match sampler.levels_for(lambda) {
            LevelChoice::One(d, linear) => self.seamless_level(face, d, s, t, linear),
            LevelChoice::Two(d, f, linear) => {
                let a = self.seamless_level(face, d, s, t, linear);
                let b = self.seamless_level(face, d + 1, s, t, linear);
                a + (b - a) * f
            }
        }
    }

    /// Filtering within level `d` where off-face taps read the face across
    /// the edge (the texel whose centre's direction they point to).
    fn seamless_level(&self, face: usize, d: usize, s: f32, t: f32, linear: bool) -> Vec4 {
        let n = self.faces[face].level_size(d);
        let nf = n as f32;
        if !linear {
            let i = (floor(s * nf) as i32).clamp(0, n - 1);
            let j = (floor(t * nf) as i32).clamp(0, n - 1);
            return self.faces[face].texel(d, i, j);
        }
        let (u, v) = (s * nf - 0.5, t * nf - 0.5);
        let (fu, fv) = (floor(u), floor(v));
        let (a, b) = (u - fu, v - fv);
        let (i0, j0) = (fu as i32, fv as i32);
        let tap = |i: i32, j: i32| {
            if (0..n).contains(&i) && (0..n).contains(&j) {
                return self.faces[face].texel(d, i, j);
            }
            // Off the face: the direction of this texel's centre, extended.
            let sc = 2.0 * (i as f32 + 0.5) / nf - 1.0;
            let tc = 2.0 * (j as f32 + 0.5) / nf - 1.0;
            let Some((other, s2, t2)) = select(direction(face, sc, tc)) else {
                return Vec4::ZERO;
            };
            let m = self.faces[other].level_size(d);
            let i2 = (floor(s2 * m as f32) as i32).clamp(0, m - 1);
            let j2 = (floor(t2 * m as f32) as i32).clamp(0, m - 1);
            self.faces[other].texel(d, i2, j2)
        };
        let (t00, t10, t01, t11) = (
            tap(i0, j0),
            tap(i0 + 1, j0),
            tap(i0, j0 + 1),
            tap(i0 + 1, j0 + 1),
        );
        let bottom = t00 + (t10 - t00) * a;
        let top = t01 + (t11 - t01) * a;
        bottom + (top - bottom) * b
    }
}

/// How six faces are laid out in one image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// 4 wide by 3 tall: −X +Z +X −Z across the middle, +Y above +Z, −Y
    /// below it.
    HorizontalCross,
    /// 3 wide by 4 tall: −X +Z +X across, +Y above and −Y below +Z, −Z at
    /// the bottom turned by 180°.
    VerticalCross,
    /// 6 wide by 1 tall, or 1 wide by 6 tall: +X −X +Y −Y +Z −Z.
    Strip,
}

/// Cuts `image` (rows top first, as the file stores them) into six faces
/// in [`CubeFace::ALL`] order.
pub fn split(image: &TexImage, layout: Layout) -> Result<[TexImage; 6]> {
    let (w, h) = (image.width(), image.height());
    let (cols, rows) = match layout {
        Layout::HorizontalCross => (4, 3),
        Layout::VerticalCross => (3, 4),
        Layout::Strip if w >= h => (6, 1),
        Layout::Strip => (1, 6),
    };
    if w % cols != 0 || h % rows != 0 || w / cols != h / rows {
        return Err(Error::Parameter(format!(
            "a {w}x{h} image cannot be cut into a {cols}x{rows} {} of square faces: its sides must be \
             in the ratio {cols}:{rows}",
            match layout {
                Layout::Strip => "strip",
                _ => "cross",
            }
        )));
    }
    let n = w / cols;
    let cell = |col: u32, row: u32, turned: bool| -> TexImage {
        let mut texels = Vec::with_capacity((n * n) as usize);
        for y in 0..n {
            for x in 0..n {
                let (sx, sy) = if turned {
                    (n - 1 - x, n - 1 - y)
                } else {
                    (x, y)
                };
                texels.push(image.texel(row * n + sy, col * n + sx));
            }
        }
        TexImage::new(n, n, texels).expect("a face is a valid size")
    };
    // Cells (column, row, turned by 180°) of +X, −X, +Y, −Y, +Z, −Z.
    let cells: [(u32, u32, bool); 6] = match layout {
        Layout::HorizontalCross => [
            (2, 1, false),
            (0, 1, false),
            (1, 0, false),
            (1, 2, false),
            (1, 1, false),
            (3, 1, false),
        ],
        Layout::VerticalCross => [
            (2, 1, false),
            (0, 1, false),
            (1, 0, false),
            (1, 2, false),
            (1, 1, false),
            (1, 3, true),
        ],
        Layout::Strip if cols == 6 => [
            (0, 0, false),
            (1, 0, false),
            (2, 0, false),
            (3, 0, false),
            (4, 0, false),
            (5, 0, false),
        ],
        Layout::Strip => [
            (0, 0, false),
            (0, 1, false),
            (0, 2, false),
            (0, 3, false),
            (0, 4, false),
            (0, 5, false),
        ],
    };
    Ok(cells.map(|(c, r, turned)| cell(c, r, turned)))
}

/// A blurred copy of a cube map (chrome mapping, digest §10): each texel of
/// a `size`² face is the average of the environment within `angle` degrees
/// of its direction, weighted towards the centre (`cos θ − cos angle`) and
/// by each source texel's solid angle. The environment is read at its level
/// nearest 32x32, so the cost stays small whatever the map's size.
pub fn blurred(texture: &Texture, angle_degrees: f32, size: u32) -> Result<Texture> {
    if !(angle_degrees > 0.0 && angle_degrees <= 90.0) {
        return Err(Error::Parameter(format!(
            "a blur of {angle_degrees}° is not in (0, 90]"
        )));
    }
    if !(1..=256).contains(&size) {
        return Err(Error::Parameter(format!(
            "a blurred cube map of {size}x{size} faces is not in 1..=256"
        )));
    }
    let source = texture.clone().with_box_mipmaps();
    let chain = source.face(0);
    let level = chain
        .iter()
        .position(|l| l.width() <= 32)
        .unwrap_or(chain.len() - 1);
    // (unit direction, colour, solid angle) of every source texel.
    let mut samples: Vec<(Vec3, Vec4, f32)> = Vec::new();
    for face in 0..6 {
        let img = &source.face(face)[level];
        let n = img.width() as f32;
        for j in 0..img.height() {
            for i in 0..img.width() {
                let sc = 2.0 * (i as f32 + 0.5) / n - 1.0;
                let tc = 2.0 * (j as f32 + 0.5) / n - 1.0;
                let d = direction(face, sc, tc);
                // A texel's solid angle falls as 1/|d|³ towards the corners.
                let solid = d.length_squared().powf(-1.5);
                let t = img.texel(j, i);
                let c = Vec4::from_array(t.map(f32::from)) / 255.0;
                samples.push((d.normalize(), c, solid));
            }
        }
    }
    let cos_max = angle_degrees.to_radians().cos();
    let face = |f: usize| {
        let texels = (0..size)
            .flat_map(|j| (0..size).map(move |i| (i, j)))
            .map(|(i, j)| {
                let sc = 2.0 * (i as f32 + 0.5) / size as f32 - 1.0;
                let tc = 2.0 * (j as f32 + 0.5) / size as f32 - 1.0;
                let d = direction(f, sc, tc).normalize();
                let (mut sum, mut weight) = (Vec4::ZERO, 0.0f32);
                for (dir, c, solid) in &samples {
                    let w = (d.dot(*dir) - cos_max) * solid;
                    if w > 0.0 {
                        sum += *c * w;
                        weight += w;
                    }
                }
                let v = if weight > 0.0 {
                    sum / weight
                } else {
                    Vec4::ZERO
                };
                let v = (v * 255.0 + Vec4::splat(0.5)).clamp(Vec4::ZERO, Vec4::splat(255.0));
                [v.x as u8, v.y as u8, v.z as u8, v.w as u8]
            })
            .collect();
        TexImage::new(size, size, texels).expect("a valid face size")
    };
    Texture::cube(
        texture.format(),
        [face(0), face(1), face(2), face(3), face(4), face(5)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{Format, MagFilter, MinFilter, Wrap};

    /// Every row of table 3.20 at its face centre and near its edges.
    #[test]
    fn face_selection_follows_table_3_20() {
        // (direction, face, s, t) at the centre and a point towards each edge.
        let rows: [(Vec3, usize, f32, f32); 6] = [
            (
                Vec3::new(1.0, 0.5, 0.25),
                0,
                0.5 * (-0.25 + 1.0),
                0.5 * (-0.5 + 1.0),
            ),
            (
                Vec3::new(-1.0, 0.5, 0.25),
                1,
                0.5 * (0.25 + 1.0),
                0.5 * (-0.5 + 1.0),
            ),
            (
                Vec3::new(0.25, 1.0, 0.5),
                2,
                0.5 * (0.25 + 1.0),
                0.5 * (0.5 + 1.0),
            ),
            (
                Vec3::new(0.25, -1.0, 0.5),
                3,
                0.5 * (0.25 + 1.0),
                0.5 * (-0.5 + 1.0),
            ),
            (
                Vec3::new(0.25, 0.5, 1.0),
                4,
                0.5 * (0.25 + 1.0),
                0.5 * (-0.5 + 1.0),
            ),
            (
                Vec3::new(0.25, 0.5, -1.0),
                5,
                0.5 * (-0.25 + 1.0),
                0.5 * (-0.5 + 1.0),
            ),
        ];
        for (r, face, s, t) in rows {
            let (f, ss, tt) = select(r * 3.0).unwrap();
            assert_eq!(f, face, "{r}");
            assert!(
                (ss - s).abs() < 1e-6 && (tt - t).abs() < 1e-6,
                "{r}: {ss}, {tt}"
            );
            // The face centre is (½, ½); the inverse gives the direction back.
            let axis = direction(face, 0.0, 0.0);
            assert_eq!(select(axis), Some((face, 0.5, 0.5)));
            for (sc, tc) in [
                (0.99, 0.0),
                (-0.99, 0.0),
                (0.0, 0.99),
                (0.0, -0.99),
                (0.9, -0.9),
            ] {
                let (f2, s2, t2) = select(direction(face, sc, tc)).unwrap();
                assert_eq!(f2, face, "near the edge ({sc}, {tc}) stays on the face");
                assert!(
                    (s2 - 0.5 * (sc + 1.0)).abs() < 1e-6 && (t2 - 0.5 * (tc + 1.0)).abs() < 1e-6
                );
            }
        }
        assert_eq!(select(Vec3::ZERO), None);
        assert_eq!(select(Vec3::NAN), None);
    }

    fn solid_faces() -> Texture {
        let colours = [
            [255, 0, 0],
            [0, 255, 255],
            [0, 255, 0],
            [255, 0, 255],
            [0, 0, 255],
            [255, 255, 0],
        ];
        let faces = colours.map(|[r, g, b]| TexImage::filled(4, 4, [r, g, b, 255]).unwrap());
        Texture::cube(Format::Rgb, faces).unwrap()
    }

    #[test]
    fn solid_faces_show_in_their_directions() {
        let tex = solid_faces();
        let p = SamplerParams {
            wrap_s: Wrap::ClampToEdge,
            wrap_t: Wrap::ClampToEdge,
            mag_filter: MagFilter::Linear,
            min_filter: MinFilter::Linear,
            ..SamplerParams::default()
        };
        for seamless in [false, true] {
            let smp = CubeSampler::new(&tex, &p, 0.0, seamless).unwrap();
            for (face, expect) in [
                (0, Vec4::new(1.0, 0.0, 0.0, 1.0)),
                (4, Vec4::new(0.0, 0.0, 1.0, 1.0)),
            ] {
                let got = smp.sample(direction(face, 0.1, -0.2) * 7.0, 0.0);
                assert!(got.abs_diff_eq(expect, 1e-6), "{face}: {got}");
            }
        }
    }

    #[test]
    fn seamless_filtering_blends_across_edges_and_plain_filtering_does_not() {
        let tex = solid_faces();
        let p = SamplerParams {
            wrap_s: Wrap::ClampToEdge,
            wrap_t: Wrap::ClampToEdge,
            mag_filter: MagFilter::Linear,
            min_filter: MinFilter::Linear,
            ..SamplerParams::default()
        };
        // Right at the +X/+Z edge: +X is red, +Z blue.
        let r = Vec3::new(1.0, 0.0, 0.999);
        let plain = CubeSampler::new(&tex, &p, 0.0, false)
            .unwrap()
            .sample(r, 0.0);
        assert_eq!(plain, Vec4::new(1.0, 0.0, 0.0, 1.0));
        let seamless = CubeSampler::new(&tex, &p, 0.0, true)
            .unwrap()
            .sample(r, 0.0);
        assert!(seamless.x > 0.4 && seamless.z > 0.4, "{seamless}");
    }

    /// A `w`x`h` image of 2x2 cells whose texels code (cell column, cell
    /// row, texel within the cell).
    fn cells(w: u32, h: u32) -> TexImage {
        let texels = (0..h)
            .flat_map(|y| {
                (0..w).map(move |x| {
                    [
                        (x / 2) as u8,
                        (y / 2) as u8,
                        (x % 2 + 2 * (y % 2)) as u8,
                        255,
                    ]
                })
            })
            .collect();
        TexImage::new(w, h, texels).unwrap()
    }

    #[test]
    fn crosses_and_strips_cut_into_faces() {
        // A 4x3 cross of 2x2 cells, each cell's texels coding (column, row).
        let cross = cells(8, 6);
        let faces = split(&cross, Layout::HorizontalCross).unwrap();
        let cell = |f: &TexImage| (f.texel(0, 0)[0], f.texel(0, 0)[1]);
        assert_eq!(
            faces.each_ref().map(cell),
            [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)]
        );
        assert!(split(&cross, Layout::VerticalCross).is_err());
        let bad = TexImage::filled(9, 6, [0; 4]).unwrap();
        let err = split(&bad, Layout::HorizontalCross)
            .unwrap_err()
            .to_string();
        assert!(err.contains("4:3"), "{err}");
        // Vertical: −Z at the bottom is turned by 180°.
        let vertical = cells(6, 8);
        let faces = split(&vertical, Layout::VerticalCross).unwrap();
        assert_eq!(cell(&faces[5]), (1, 3));
        assert_eq!(
            faces[5].texel(0, 0)[2],
            3,
            "turned: its first texel is the cell's last"
        );
    }

    #[test]
    fn faces_must_be_square_and_equal() {
        let sq = |n| TexImage::filled(n, n, [0; 4]).unwrap();
        let err =
            Texture::cube(Format::Rgb, [sq(4), sq(4), sq(4), sq(2), sq(4), sq(4)]).unwrap_err();
        assert!(err.to_string().contains("one size"), "{err}");
        let rect = TexImage::filled(4, 2, [0; 4]).unwrap();
        let err =
            Texture::cube(Format::Rgb, [rect, sq(4), sq(4), sq(4), sq(4), sq(4)]).unwrap_err();
        assert!(err.to_string().contains("square"), "{err}");
    }

    #[test]
    fn blurring_averages_neighbouring_faces() {
        let blurred = blurred(&solid_faces(), 60.0, 4).unwrap();
        let centre = blurred.face(0)[0].texel(1, 1);
        assert!(
            centre[0] > 128 && centre[2] > 10,
            "mostly red, some blue: {centre:?}"
        );
    }
}

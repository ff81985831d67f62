//! Property tests of the pipeline's geometry against references computed
//! independently here, in f64, from the scene's description alone:
//!
//! * rasterization of triangles that share edges covers each pixel once
//!   (fixed-point edges, bottom-left fill rule);
//! * texture coordinates are interpolated perspective-correctly: the texel
//!   at a pixel is the one at the 3D point its centre sees;
//! * clipping (near plane with vertices behind the eye, side planes, far
//!   plane) keeps exactly the visible part of a triangle;
//! * a camera inside a cube sees walls at every pixel.
//!
//! Conventions (baft's, GL's): window coordinates have y up with pixel
//! centres at +0.5, a [`Target`]'s row 0 is the *top* row, NDC z is in
//! [−1, 1], and t = 0 is a texture's row 0.

use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

use baft::pipeline::{
    Blend, BlendFactor, DrawState, Frame, Primitive, Renderer, Target, TexEnvMode, TextureUnit,
    Vertex,
};
use baft::texture::{Format, SamplerParams, TexImage, Texture, Wrap};
use baft::transform::{look_at, ortho, perspective};
use glam::{DMat4, DVec2, DVec3, Mat4, Vec4};
use proptest::prelude::*;

/// The size of the targets the tests render into.
const W: u32 = 64;
const H: u32 = 48;
const ASPECT: f64 = W as f64 / H as f64;

// ---------------------------------------------------------------------------
// Rendering and window-coordinate helpers
// ---------------------------------------------------------------------------

/// One renderer for the whole file (a rayon pool is not free to start).
fn renderer() -> &'static Renderer {
    static RENDERER: OnceLock<Renderer> = OnceLock::new();
    RENDERER.get_or_init(|| Renderer::new(2).expect("a pool of two threads"))
}

/// Renders what `draw` puts in a frame into a fresh `W`x`H` target
/// (cleared to transparent black, so drawn pixels are those with alpha 255).
fn render(draw: impl FnOnce(&mut Frame)) -> Target {
    let mut target = Target::new(W, H).expect("a valid size");
    let mut frame = Frame::for_target(&target);
    draw(&mut frame);
    renderer()
        .render(&frame, &mut target)
        .expect("the frame is for this target");
    target
}

/// Every pixel of a `W`x`H` target as (column, row from the top).
fn pixels() -> impl Iterator<Item = (u32, u32)> {
    (0..H).flat_map(|row| (0..W).map(move |col| (col, row)))
}

/// The centre of pixel (`col`, `row`) in GL window coordinates: x right, y
/// *up*, so row 0 (the top of the image) is at y = H − 0.5.
fn pixel_centre(col: u32, row: u32) -> DVec2 {
    DVec2::new(f64::from(col) + 0.5, f64::from(H) - (f64::from(row) + 0.5))
}

/// NDC (x, y) of a window point, for a viewport covering the whole target.
fn window_to_ndc(p: DVec2) -> DVec2 {
    DVec2::new(
        2.0 * p.x / f64::from(W) - 1.0,
        2.0 * p.y / f64::from(H) - 1.0,
    )
}

/// The window point of an object-space point `p` through `mvp` (its clip
/// w must be positive).
fn project(mvp: &DMat4, p: DVec3) -> DVec2 {
    let c = *mvp * p.extend(1.0);
    let ndc = DVec2::new(c.x / c.w, c.y / c.w);
    DVec2::new(
        (ndc.x + 1.0) * 0.5 * f64::from(W),
        (ndc.y + 1.0) * 0.5 * f64::from(H),
    )
}

/// The part of the ray through window point `p` inside the view volume,
/// as object-space points on the near and far planes: NDC (x, y, −1) and
/// (x, y, 1) through the inverse of projection · modelview. A point
/// `near + t (far − near)` is between the two planes exactly for t in [0, 1].
fn view_segment(inv_mvp: &DMat4, p: DVec2) -> (DVec3, DVec3) {
    let ndc = window_to_ndc(p);
    (
        inv_mvp.project_point3(ndc.extend(-1.0)),
        inv_mvp.project_point3(ndc.extend(1.0)),
    )
}

/// A point rounded to what the renderer receives (vertices are f32).
fn as_f32(p: DVec3) -> DVec3 {
    p.as_vec3().as_dvec3()
}

fn vertex(p: DVec3) -> Vertex {
    Vertex::new(p.x as f32, p.y as f32, p.z as f32)
}

/// Whether the pixel was drawn (the clear colour has alpha 0, every
/// fragment here alpha 1).
fn drawn(target: &Target, col: u32, row: u32) -> bool {
    target.pixel(col, row)[3] == 255
}

// ---------------------------------------------------------------------------
// 2D geometry: convex polygons in window coordinates
// ---------------------------------------------------------------------------

/// The signed distance of `p` from the line through `a → b`, positive on
/// its left (the inside, for a counter-clockwise polygon).
fn edge_distance(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    (b - a).perp_dot(p - a) / (b - a).length()
}

/// The least signed distance of `p` from the edges of the convex,
/// counter-clockwise polygon `poly`: positive inside, and then the distance
/// to the boundary; below −m means at least m outside one edge's line, so
/// at least m outside the polygon.
fn min_edge_distance(poly: &[DVec2], p: DVec2) -> f64 {
    (0..poly.len())
        .map(|i| edge_distance(poly[i], poly[(i + 1) % poly.len()], p))
        .fold(f64::INFINITY, f64::min)
}

/// The convex hull of `points`, counter-clockwise (y up), without collinear
/// points (Andrew's monotone chain).
fn convex_hull(points: &[DVec2]) -> Vec<DVec2> {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let turn = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<DVec2> = Vec::new();
    // Lower chain left to right, then upper chain right to left.
    for &p in &pts {
        while hull.len() >= 2 && turn(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    let lower = hull.len() + 1;
    for &p in pts.iter().rev().skip(1) {
        while hull.len() >= lower && turn(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    hull.pop(); // the first point again
    hull
}

/// Whether every vertex of the counter-clockwise polygon `poly` sticks out
/// of the chord joining its neighbours by more than `margin` pixels.
fn strictly_convex(poly: &[DVec2], margin: f64) -> bool {
    let n = poly.len();
    n >= 3
        && (0..n).all(|i| edge_distance(poly[(i + 1) % n], poly[(i + n - 1) % n], poly[i]) > margin)
}

// ---------------------------------------------------------------------------
// 1. Shared edges
// ---------------------------------------------------------------------------

/// How test vertices are placed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Snap {
    /// On pixel centres two pixels apart: every edge between two of them
    /// passes through pixel centres (at least its midpoint), and vertices
    /// shared by several triangles are themselves pixel centres.
    PixelCentres,
    /// On multiples of ½ pixel: on pixel centres and pixel edges, so that
    /// edges run through pixel centres and the tie rule decides.
    HalfPixel,
    /// On the renderer's 1/256 sub-pixel grid, where snapping is exact.
    SubPixel,
    /// Anywhere (an f32): the renderer snaps each coordinate by up to 1/512.
    Free,
}

impl Snap {
    /// Coordinate `x` in [0, `extent`] placed as this says (staying in
    /// [0, `extent`]).
    fn place(self, x: f64, extent: u32) -> f64 {
        match self {
            Snap::PixelCentres => {
                let c = ((x - 0.5) / 2.0).round() * 2.0 + 0.5;
                if c > f64::from(extent) { c - 2.0 } else { c }
            }
            Snap::HalfPixel => (x * 2.0).round() / 2.0,
            Snap::SubPixel => (x * 256.0).round() / 256.0,
            Snap::Free => x as f32 as f64,
        }
    }

    fn place_point(self, p: DVec2) -> DVec2 {
        DVec2::new(self.place(p.x, W), self.place(p.y, H))
    }

    /// How far from the union's boundary a pixel centre must be for the
    /// test to say whether it is covered. On the grids the renderer's
    /// vertices are exactly the test's (the f32 transform errs by ~1e-5 px,
    /// far below the snapping step), so only rounding in this file's f64
    /// matters. Free vertices move by up to 1/512 px per axis when snapped
    /// (edges by up to √2/512 ≈ 0.003 px, or one step more should a
    /// coordinate round the other way after the f32 transform): 0.01 px is
    /// beyond both.
    fn margin(self) -> f64 {
        match self {
            Snap::PixelCentres | Snap::HalfPixel | Snap::SubPixel => 1e-3,
            Snap::Free => 1e-2,
        }
    }
}

/// Triangles that tile a convex polygon, sharing their interior edges.
#[derive(Clone, Debug)]
struct Tiling {
    snap: Snap,
    /// The union of the triangles: convex, counter-clockwise, in window
    /// coordinates (x right, y up; the ortho projection maps object
    /// coordinates to window coordinates one to one).
    outline: Vec<DVec2>,
    triangles: Vec<[DVec2; 3]>,
}

/// How far (px) polygon vertices must stick out, and a fan's centre be
/// inside, so that snapping cannot fold a triangle over (snapping moves
/// points by at most √2/512 px).
const CONVEX_MARGIN: f64 = 0.01;

fn snaps() -> impl Strategy<Value = Snap> {
    prop_oneof![
        Just(Snap::PixelCentres),
        Just(Snap::HalfPixel),
        Just(Snap::SubPixel),
        Just(Snap::Free),
    ]
}

/// `n` points in the target (its borders included), from unit-square samples.
fn points(n: impl Into<prop::collection::SizeRange>) -> impl Strategy<Value = Vec<DVec2>> {
    prop::collection::vec((0.0..=1.0f64, 0.0..=1.0f64), n).prop_map(|uv| {
        uv.into_iter()
            .map(|(u, v)| DVec2::new(u * f64::from(W), v * f64::from(H)))
            .collect()
    })
}

/// A convex quadrilateral split along one of its diagonals; `flip`
/// reverses the second triangle's winding (coverage must not depend on it).
fn split_quads() -> impl Strategy<Value = Tiling> {
    (snaps(), points(4), 0..2usize, any::<bool>()).prop_filter_map(
        "four points in strictly convex position",
        |(snap, pts, diagonal, flip)| {
            let placed: Vec<_> = pts.into_iter().map(|p| snap.place_point(p)).collect();
            let hull = convex_hull(&placed);
            if hull.len() != 4 || !strictly_convex(&hull, CONVEX_MARGIN) {
                return None;
            }
            let h = |k: usize| hull[(k + diagonal) % 4];
            let first = [h(0), h(1), h(2)];
            let mut second = [h(0), h(2), h(3)];
            if flip {
                second.reverse();
            }
            Some(Tiling {
                snap,
                outline: hull,
                triangles: vec![first, second],
            })
        },
    )
}

/// A convex polygon cut into a fan of triangles around a point inside it;
/// `reverse` winds the whole fan clockwise.
fn fans() -> impl Strategy<Value = Tiling> {
    (
        snaps(),
        points(3..=8),
        prop::collection::vec(0.05..1.0f64, 8),
        any::<bool>(),
    )
        .prop_filter_map(
            "a strictly convex polygon and a centre well inside it",
            |(snap, pts, weights, reverse)| {
                let placed: Vec<_> = pts.into_iter().map(|p| snap.place_point(p)).collect();
                let hull = convex_hull(&placed);
                if !strictly_convex(&hull, CONVEX_MARGIN) {
                    return None;
                }
                // A convex combination with positive weights is inside;
                // placing it on the grid may move it, so check again.
                let (sum, total) = hull
                    .iter()
                    .zip(&weights)
                    .fold((DVec2::ZERO, 0.0), |(s, t), (p, w)| (s + *p * *w, t + w));
                let centre = snap.place_point(sum / total);
                if min_edge_distance(&hull, centre) <= CONVEX_MARGIN {
                    return None;
                }
                let mut ring = hull.clone();
                if reverse {
                    ring.reverse();
                }
                let n = ring.len();
                let triangles = (0..n)
                    .map(|i| [centre, ring[i], ring[(i + 1) % n]])
                    .collect();
                Some(Tiling {
                    snap,
                    outline: hull,
                    triangles,
                })
            },
        )
}

/// Draws `tiling` additively, each fragment adding 1 to red, with
/// projection glOrtho(0, W, 0, H, −1, 1): red counts how often each pixel
/// was covered.
fn render_coverage(tiling: &Tiling) -> Target {
    let mut state = DrawState::new(W, H);
    state.projection = ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).expect("a valid box");
    state.blend = Some(Blend {
        src: BlendFactor::One,
        dst: BlendFactor::One,
        color: Vec4::ZERO,
    });
    let one = Vec4::new(1.0 / 255.0, 0.0, 0.0, 1.0);
    let vertices: Vec<Vertex> = tiling
        .triangles
        .iter()
        .flatten()
        .map(|p| Vertex::new(p.x as f32, p.y as f32, 0.0).color(one))
        .collect();
    render(|frame| frame.draw(&state, Primitive::Triangles, &vertices))
}

/// Every pixel is covered at most once; pixel centres clearly inside the
/// union are covered (exactly once, so a centre on a shared edge belongs to
/// one of its triangles) and those clearly outside are not.
fn check_covered_once(tiling: &Tiling) -> Result<(), TestCaseError> {
    let target = render_coverage(tiling);
    let margin = tiling.snap.margin();
    for (col, row) in pixels() {
        let count = target.pixel(col, row)[0];
        prop_assert!(count <= 1, "pixel ({col}, {row}) covered {count} times");
        let d = min_edge_distance(&tiling.outline, pixel_centre(col, row));
        if d > margin {
            prop_assert_eq!(count, 1, "pixel ({}, {}) is {} px inside", col, row, d);
        } else if d < -margin {
            prop_assert_eq!(count, 0, "pixel ({}, {}) is {} px outside", col, row, -d);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn shared_edges_cover_each_pixel_exactly_once(
        tiling in prop_oneof![split_quads(), fans()]
    ) {
        check_covered_once(&tiling)?;
    }
}

/// A deterministic case for the tie rule: shared diagonals and spokes,
/// axis-aligned and at 45°, run through pixel centres; and on the outline
/// of an axis-aligned square the rule is left and bottom (llvmpipe's).
#[test]
fn edges_through_pixel_centres_are_owned_once() {
    let p = |x: f64, y: f64| DVec2::new(x, y);
    // A square split along a 45° diagonal through centres (k + ½, k + ½).
    let square = [p(4.5, 4.5), p(30.5, 4.5), p(30.5, 30.5), p(4.5, 30.5)];
    // A fan around a pixel centre with spokes along rows and columns.
    let diamond = [p(48.5, 10.5), p(60.5, 22.5), p(48.5, 34.5), p(36.5, 22.5)];
    let centre = p(48.5, 22.5);
    for tiling in [
        Tiling {
            snap: Snap::HalfPixel,
            outline: square.to_vec(),
            triangles: vec![
                [square[0], square[1], square[2]],
                [square[0], square[2], square[3]],
            ],
        },
        Tiling {
            snap: Snap::HalfPixel,
            outline: diamond.to_vec(),
            triangles: (0..4)
                .map(|i| [centre, diamond[i], diamond[(i + 1) % 4]])
                .collect(),
        },
    ] {
        check_covered_once(&tiling).unwrap();
    }

    // The square's outline runs through pixel centres too: columns 4 to 30
    // (x = 4.5 … 30.5) and rows 17 to 43 (window y = 30.5 … 4.5; row r has
    // its centre at y = 48 − r − ½). Its left and bottom edges own their
    // centres, its right and top edges do not.
    let target = render_coverage(&Tiling {
        snap: Snap::HalfPixel,
        outline: square.to_vec(),
        triangles: vec![
            [square[0], square[1], square[2]],
            [square[0], square[2], square[3]],
        ],
    });
    for (col, row) in pixels() {
        let inside = (4..30).contains(&col) && (18..44).contains(&row);
        assert_eq!(
            target.pixel(col, row)[0],
            u8::from(inside),
            "pixel ({col}, {row})"
        );
    }
}

// ---------------------------------------------------------------------------
// 2. Perspective-correct texture coordinates
// ---------------------------------------------------------------------------

/// The texture side; texel (row i, column j) holds (j, i, 0), so a pixel's
/// red and green are the column and row of the texel it shows.
const TEX: u32 = 256;

fn coordinate_texture() -> Arc<Texture> {
    static TEXTURE: OnceLock<Arc<Texture>> = OnceLock::new();
    TEXTURE
        .get_or_init(|| {
            let texels = (0..TEX)
                .flat_map(|i| (0..TEX).map(move |j| [j as u8, i as u8, 0, 255]))
                .collect();
            let image = TexImage::new(TEX, TEX, texels).expect("256x256 texels");
            Arc::new(Texture::new(Format::Rgb, image))
        })
        .clone()
}

/// A textured planar quad seen by a perspective camera. The quad is
/// `centre + α·u + β·v` for α, β in [−1, 1], and its texture coordinates
/// are an affine function of (α, β), so of the 3D point:
/// `(s, t) = st0 + α·st_u + β·st_v`.
#[derive(Clone, Debug)]
struct TexturedQuad {
    fovy: f64,
    eye: DVec3,
    look: DVec3,
    centre: DVec3,
    u: DVec3,
    v: DVec3,
    st0: DVec2,
    st_u: DVec2,
    st_v: DVec2,
}

/// The quad's corners in drawing order, (α, β) = (−1, −1), (1, −1), (1, 1), (−1, 1).
const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

impl TexturedQuad {
    fn modelview(&self) -> Mat4 {
        look_at(self.eye.to_array(), self.look.to_array(), [0.0, 1.0, 0.0]).expect("a valid view")
    }

    fn projection(&self) -> Mat4 {
        perspective(self.fovy, ASPECT, 0.1, 100.0).expect("a valid frustum")
    }

    fn mvp(&self) -> DMat4 {
        self.projection().as_dmat4() * self.modelview().as_dmat4()
    }

    fn point(&self, alpha: f64, beta: f64) -> DVec3 {
        self.centre + alpha * self.u + beta * self.v
    }

    fn st(&self, alpha: f64, beta: f64) -> DVec2 {
        self.st0 + alpha * self.st_u + beta * self.st_v
    }

    fn render(&self) -> Target {
        let mut state = DrawState::new(W, H);
        state.modelview = self.modelview();
        state.projection = self.projection();
        let sampler = SamplerParams {
            wrap_s: Wrap::ClampToEdge,
            wrap_t: Wrap::ClampToEdge,
            ..SamplerParams::default_nearest()
        };
        let mut unit = TextureUnit::new(coordinate_texture(), sampler);
        unit.env.mode = TexEnvMode::Replace;
        state.textures.push(unit);
        let quad = CORNERS.map(|(a, b)| {
            let st = self.st(a, b);
            vertex(self.point(a, b)).tex(st.x as f32, st.y as f32)
        });
        render(|frame| frame.draw(&state, Primitive::Quads, &quad))
    }

    /// (α, β) where the ray through window point `p` meets the quad's
    /// plane, if it does between the near and far planes.
    fn hit(&self, inv_mvp: &DMat4, p: DVec2) -> Option<(f64, f64)> {
        let (near, far) = view_segment(inv_mvp, p);
        let dir = far - near;
        let normal = self.u.cross(self.v);
        let along = normal.dot(dir);
        if along.abs() < 1e-12 {
            return None;
        }
        let t = normal.dot(self.centre - near) / along;
        if !(0.0..=1.0).contains(&t) {
            return None;
        }
        // Solve r = α u + β v in the plane (normal equations of the 2x2 system).
        let r = near + t * dir - self.centre;
        let (uu, uv, vv) = (self.u.dot(self.u), self.u.dot(self.v), self.v.dot(self.v));
        let (ru, rv) = (r.dot(self.u), r.dot(self.v));
        let det = uu * vv - uv * uv;
        Some(((ru * vv - rv * uv) / det, (rv * uu - ru * uv) / det))
    }
}

/// The texel index NEAREST with CLAMP_TO_EDGE reads for coordinate `s`.
fn texel_index(s: f64) -> i32 {
    ((s * f64::from(TEX)).floor() as i32).clamp(0, TEX as i32 - 1)
}

/// What checking a textured quad found.
struct TextureCheck {
    /// Pixels compared with the 3D reference.
    checked: usize,
    /// The largest difference, in texels, between the rendered texel and
    /// the one screen-linear (affine) interpolation would give (`None` if
    /// a corner is behind the eye, where no affine prediction exists).
    affine_error: Option<i32>,
}

/// Compares each drawn pixel well inside the quad with the texel at the 3D
/// point its centre sees: (s, t) there, exactly, as the texel indices
/// ⌊256 s⌋, ⌊256 t⌋ (±1 for the renderer's f32).
fn check_texcoords(quad: &TexturedQuad) -> Result<TextureCheck, TestCaseError> {
    let target = quad.render();
    let mvp = quad.mvp();
    let inv_mvp = mvp.inverse();
    // The affine prediction interpolates (s, t) linearly in the window over
    // the two triangles the renderer makes of the quad, (0, 1, 2) and (0, 2, 3).
    let in_front = CORNERS
        .iter()
        .all(|&(a, b)| (mvp * quad.point(a, b).extend(1.0)).w > 0.0);
    let window = CORNERS.map(|(a, b)| project(&mvp, quad.point(a, b)));
    let corner_st = CORNERS.map(|(a, b)| quad.st(a, b));
    let mut check = TextureCheck {
        checked: 0,
        affine_error: in_front.then_some(0),
    };
    for (col, row) in pixels() {
        if !drawn(&target, col, row) {
            continue;
        }
        let centre = pixel_centre(col, row);
        let Some((alpha, beta)) = quad.hit(&inv_mvp, centre) else {
            continue;
        };
        if alpha.abs().max(beta.abs()) > 1.0 - 1e-3 {
            continue; // at the quad's edge: a coverage question, not this test's
        }
        let st = quad.st(alpha, beta);
        let expected = (texel_index(st.x), texel_index(st.y));
        let px = target.pixel(col, row);
        let rendered = (i32::from(px[0]), i32::from(px[1]));
        prop_assert!(
            (rendered.0 - expected.0).abs() <= 1 && (rendered.1 - expected.1).abs() <= 1,
            "pixel ({}, {}) shows texel {:?}, the 3D point at (α, β) = ({}, {}) has {:?}",
            col,
            row,
            rendered,
            alpha,
            beta,
            expected
        );
        check.checked += 1;
        if let Some(err) = &mut check.affine_error {
            let tri = [[0, 1, 2], [0, 2, 3]]
                .into_iter()
                .filter_map(|[i, j, k]| {
                    let b = barycentric(window[i], window[j], window[k], centre)?;
                    b.iter()
                        .all(|&x| x >= -1e-9)
                        .then(|| corner_st[i] * b[0] + corner_st[j] * b[1] + corner_st[k] * b[2])
                })
                .next();
            if let Some(affine) = tri {
                let d = (texel_index(affine.x) - rendered.0)
                    .abs()
                    .max((texel_index(affine.y) - rendered.1).abs());
                *err = (*err).max(d);
            }
        }
    }
    Ok(check)
}

/// Barycentric coordinates of `p` in the window triangle `a b c`.
fn barycentric(a: DVec2, b: DVec2, c: DVec2, p: DVec2) -> Option<[f64; 3]> {
    let area = (b - a).perp_dot(c - a);
    if area.abs() < 1e-12 {
        return None;
    }
    let wb = (p - a).perp_dot(c - a) / area;
    let wc = (b - a).perp_dot(p - a) / area;
    Some([1.0 - wb - wc, wb, wc])
}

fn textured_quads() -> impl Strategy<Value = TexturedQuad> {
    let coord = || -1.0..1.0f64;
    let vector = || (-1.5..1.5f64, -1.5..1.5f64, -1.5..1.5f64).prop_map(DVec3::from);
    let st_coefficient = || (-0.25..0.25f64, -0.25..0.25f64).prop_map(DVec2::from);
    (
        (30.0..90.0f64, 0.0..2.0 * PI, -1.2..1.2f64, 2.0..6.0f64),
        (coord(), coord(), coord()).prop_map(DVec3::from),
        (-0.3..0.3f64, -0.3..0.3f64, -0.3..0.3f64).prop_map(DVec3::from),
        (vector(), vector()),
        (st_coefficient(), st_coefficient()),
    )
        .prop_filter_map(
            "quad sides long enough and not nearly parallel",
            |((fovy, azimuth, elevation, distance), centre, offset, (u, v), (st_u, st_v))| {
                if u.length() < 0.3
                    || v.length() < 0.3
                    || u.cross(v).length() < 0.3 * u.length() * v.length()
                {
                    return None;
                }
                let dir = DVec3::new(
                    elevation.cos() * azimuth.cos(),
                    elevation.sin(),
                    elevation.cos() * azimuth.sin(),
                );
                Some(TexturedQuad {
                    fovy,
                    eye: as_f32(centre + distance * dir),
                    look: as_f32(centre + offset),
                    centre,
                    u,
                    v,
                    st0: DVec2::splat(0.5),
                    st_u,
                    st_v,
                })
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn perspective_correct_texcoords_match_the_3d_point(quad in textured_quads()) {
        check_texcoords(&quad)?;
    }
}

/// A floor seen at a grazing angle: the rendered texels are those of the 3D
/// points (as the property says), and they are far from what screen-linear
/// interpolation would give, so the property does tell perspective-correct
/// interpolation from affine.
#[test]
fn a_steeply_tilted_quad_is_not_textured_affinely() {
    // The floor y = 0, x in [−2, 2], z in [−10, −0.5], eye 0.5 above it.
    let quad = TexturedQuad {
        fovy: 60.0,
        eye: DVec3::new(0.0, 0.5, 0.0),
        look: DVec3::new(0.0, 0.0, -4.0),
        centre: DVec3::new(0.0, 0.0, -5.25),
        u: DVec3::new(2.0, 0.0, 0.0),
        v: DVec3::new(0.0, 0.0, -4.75),
        st0: DVec2::splat(0.5),
        st_u: DVec2::new(0.5, 0.0),
        st_v: DVec2::new(0.0, 0.5),
    };
    let check = check_texcoords(&quad).unwrap();
    assert!(check.checked > 500, "only {} pixels checked", check.checked);
    let affine = check
        .affine_error
        .expect("every corner is in front of the eye");
    assert!(
        affine > 2,
        "affine interpolation would be off by only {affine} texels"
    );

    // The control: a quad squarely facing the eye has the same w at every
    // point, so there affine interpolation is right, and the affine
    // prediction above must agree with the renderer.
    let facing = TexturedQuad {
        eye: DVec3::new(0.0, 0.0, 3.0),
        look: DVec3::ZERO,
        centre: DVec3::ZERO,
        u: DVec3::X,
        v: DVec3::Y,
        ..quad
    };
    let check = check_texcoords(&facing).unwrap();
    assert!(check.checked > 300, "only {} pixels checked", check.checked);
    let affine = check
        .affine_error
        .expect("every corner is in front of the eye");
    assert!(affine <= 1, "affine prediction off by {affine} texels");
}

// ---------------------------------------------------------------------------
// 3. Clipping
// ---------------------------------------------------------------------------

/// A triangle in eye space (modelview = identity: the eye at the origin
/// looking down −z) and a perspective projection.
#[derive(Clone, Debug)]
struct EyeTriangle {
    fovy: f64,
    near: f64,
    far: f64,
    /// f32-exact, as the renderer receives them.
    vertices: [DVec3; 3],
}

/// Vertices of three kinds: mostly in front of the near plane (possibly
/// past the far plane and up to 1.6 times off the sides of the view), and
/// some between the eye and the near plane or behind the eye (clip w ≤ 0).
fn eye_triangles() -> impl Strategy<Value = EyeTriangle> {
    (40.0..110.0f64, 0.2..1.0f64, 4.0..20.0f64).prop_flat_map(|(fovy, near, far)| {
        let tan_y = (fovy.to_radians() / 2.0).tan();
        let tan_x = tan_y * ASPECT;
        let vertex = prop_oneof![
            2 => (near..far * 1.3, -1.6..1.6f64, -1.6..1.6f64)
                .prop_map(move |(d, a, b)| DVec3::new(a * d * tan_x, b * d * tan_y, -d)),
            2 => (-near..0.0, -2.0..2.0f64, -2.0..2.0f64)
                .prop_map(|(z, x, y)| DVec3::new(x, y, z)),
            3 => (0.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64)
                .prop_map(|(z, x, y)| DVec3::new(x, y, z)),
        ];
        prop::array::uniform3(vertex).prop_map(move |v| EyeTriangle {
            fovy,
            near,
            far,
            vertices: v.map(as_f32),
        })
    })
}

/// Whether a ray sees a triangle between the near and far planes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Seen {
    Yes,
    No,
    /// Within rounding of the near or far plane.
    Unsure,
}

/// Where the ray `t·dir` (t > 0) from the origin meets triangle `[a, b, c]`
/// (Möller–Trumbore), if it does.
fn ray_hits_triangle(dir: DVec3, [a, b, c]: [DVec3; 3]) -> Option<DVec3> {
    let (e1, e2) = (b - a, c - a);
    let pv = dir.cross(e2);
    let det = e1.dot(pv);
    if det.abs() < 1e-14 {
        return None; // the ray runs in the triangle's plane
    }
    let tv = -a;
    let u = tv.dot(pv) / det;
    let qv = tv.cross(e1);
    let v = dir.dot(qv) / det;
    let t = e2.dot(qv) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0).then_some(t * dir)
}

impl EyeTriangle {
    fn projection(&self) -> Mat4 {
        perspective(self.fovy, ASPECT, self.near, self.far).expect("a valid frustum")
    }

    /// Whether the ray from the eye through window point `p` meets the
    /// triangle at an eye-space depth −z in [near, far]. Depths within a
    /// relative 1e-5 of either plane are unsure: the renderer's matrix is
    /// rounded to f32.
    fn sees(&self, inv_projection: &DMat4, p: DVec2) -> Seen {
        let (on_near, _) = view_segment(inv_projection, p);
        let Some(hit) = ray_hits_triangle(on_near, self.vertices) else {
            return Seen::No;
        };
        let depth = -hit.z;
        let close = |plane: f64| (depth - plane).abs() <= 1e-5 * plane;
        if close(self.near) || close(self.far) {
            Seen::Unsure
        } else if (self.near..=self.far).contains(&depth) {
            Seen::Yes
        } else {
            Seen::No
        }
    }
}

/// How far (px) the rays around a pixel centre are moved to find out
/// whether the centre is near the boundary of the visible part.
const PERTURBATION: f64 = 0.01;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn clipping_keeps_exactly_the_visible_part(tri in eye_triangles()) {
        let mut state = DrawState::new(W, H);
        state.projection = tri.projection();
        let vertices = tri.vertices.map(vertex);
        let target = render(|frame| frame.draw(&state, Primitive::Triangles, &vertices));
        let inv_projection = state.projection.as_dmat4().inverse();
        for (col, row) in pixels() {
            let centre = pixel_centre(col, row);
            let seen = tri.sees(&inv_projection, centre);
            // Skip centres within the perturbation of the visible part's
            // boundary: eight rays around the centre must all agree.
            let settled = seen != Seen::Unsure
                && (0..8).all(|k| {
                    let angle = f64::from(k) * PI / 4.0;
                    let offset = PERTURBATION * DVec2::new(angle.cos(), angle.sin());
                    tri.sees(&inv_projection, centre + offset) == seen
                });
            if settled {
                prop_assert_eq!(
                    drawn(&target, col, row),
                    seen == Seen::Yes,
                    "pixel ({}, {})",
                    col,
                    row
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// 4. Inside a cube
// ---------------------------------------------------------------------------

/// The faces of the cube [−1, 1]³, each as (axis, sign of the axis, colour).
const FACES: [(usize, f64, [f32; 3]); 6] = [
    (0, 1.0, [1.0, 0.0, 0.0]),
    (0, -1.0, [0.0, 1.0, 0.0]),
    (1, 1.0, [0.0, 0.0, 1.0]),
    (1, -1.0, [1.0, 1.0, 0.0]),
    (2, 1.0, [1.0, 0.0, 1.0]),
    (2, -1.0, [0.0, 1.0, 1.0]),
];

/// The four corners of the face of `axis` at `sign`, in order around it.
fn face_corners(axis: usize, sign: f64) -> [DVec3; 4] {
    let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(p, q)| {
        let mut c = DVec3::ZERO;
        c[axis] = sign;
        c[a] = p;
        c[b] = q;
        c
    })
}

/// The face a ray from the centre of the cube in direction `d` meets (the
/// index in [`FACES`]), unless it passes within a relative 1e-3 of an edge.
fn face_hit(d: DVec3) -> Option<usize> {
    let mut axes = [0, 1, 2];
    axes.sort_by(|&i, &j| d[j].abs().total_cmp(&d[i].abs()));
    let (first, second) = (d[axes[0]].abs(), d[axes[1]].abs());
    if second > first * (1.0 - 1e-3) {
        return None;
    }
    let sign = d[axes[0]].signum();
    FACES
        .iter()
        .position(|&(axis, s, _)| axis == axes[0] && s == sign)
}

/// Draws the cube's six faces with `color(face)`, the eye at the origin
/// looking along `dir`.
fn render_cube(
    fovy: f64,
    dir: [f64; 3],
    up: [f64; 3],
    blend: Option<Blend>,
    color: impl Fn(usize) -> Vec4,
) -> (Target, DMat4) {
    let mut state = DrawState::new(W, H);
    state.modelview = look_at([0.0; 3], dir, up).expect("a valid view");
    state.projection = perspective(fovy, ASPECT, 0.1, 10.0).expect("a valid frustum");
    state.blend = blend;
    let mut quads = Vec::new();
    for (k, &(axis, sign, _)) in FACES.iter().enumerate() {
        for corner in face_corners(axis, sign) {
            quads.push(vertex(corner).color(color(k)));
        }
    }
    let target = render(|frame| frame.draw(&state, Primitive::Quads, &quads));
    let mvp = state.projection.as_dmat4() * state.modelview.as_dmat4();
    (target, mvp)
}

#[test]
fn camera_inside_a_cube_sees_its_walls() {
    let views: [(f64, [f64; 3], [f64; 3]); 7] = [
        (90.0, [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
        (90.0, [1.0, 1.0, 1.0], [0.0, 1.0, 0.0]),
        (60.0, [-0.7, 0.2, 0.4], [0.0, 1.0, 0.0]),
        (120.0, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        (100.0, [0.3, -0.9, -0.2], [1.0, 0.0, 0.0]),
        (150.0, [1.0, 0.0, 0.0], [0.0, 0.3, 1.0]),
        (75.0, [-0.2, -0.5, 0.8], [0.4, 1.0, 0.1]),
    ];
    for (fovy, dir, up) in views {
        // Each face its own colour: every pixel is drawn, with the colour
        // of the wall its ray meets.
        let (target, mvp) = render_cube(fovy, dir, up, None, |k| {
            Vec4::from((glam::Vec3::from(FACES[k].2), 1.0))
        });
        let inv_mvp = mvp.inverse();
        for (col, row) in pixels() {
            let px = target.pixel(col, row);
            assert!(
                drawn(&target, col, row),
                "view {dir:?}: background at pixel ({col}, {row})"
            );
            let (near, far) = view_segment(&inv_mvp, pixel_centre(col, row));
            if let Some(k) = face_hit(far - near) {
                let expected = FACES[k].2.map(|c| (c * 255.0) as u8);
                assert_eq!(
                    px[..3],
                    expected,
                    "view {dir:?}: pixel ({col}, {row}) should show face {k}"
                );
            }
        }
        // Additively, 1 per fragment: the walls' seams leave no pixel
        // uncovered nor covered twice.
        let additive = Some(Blend {
            src: BlendFactor::One,
            dst: BlendFactor::One,
            color: Vec4::ZERO,
        });
        let (target, _) = render_cube(fovy, dir, up, additive, |_| {
            Vec4::new(1.0 / 255.0, 0.0, 0.0, 1.0)
        });
        for (col, row) in pixels() {
            let count = target.pixel(col, row)[0];
            assert_eq!(
                count, 1,
                "view {dir:?}: pixel ({col}, {row}) covered {count} times"
            );
        }
    }
}

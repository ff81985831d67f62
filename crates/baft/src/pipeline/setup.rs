//! Triangle setup (digest §4–5; GL 1.5 §2.11, §3.5): perspective division,
//! the viewport, facing and culling, and the equations the rasterizer
//! evaluates — fixed-point edge functions for coverage, plane equations for
//! depth and for every varying.
//!
//! **Coverage.** Vertex positions are snapped to 1/2^[`SUBPIXEL_BITS`] of a
//! pixel and the edge functions are evaluated exactly in integers, so two
//! triangles sharing an edge agree on every pixel centre. A centre exactly
//! on an edge belongs to the triangle for which that edge is a *left* or
//! *bottom* edge (as the picture is seen; llvmpipe's rule), so exactly one
//! of the two owns it.
//!
//! **Interpolation.** The lecture's hyperbolic interpolation (eq. 3.6):
//! `1/w` and every `varying/w` are linear in screen space, so each gets a
//! plane `a + (x − x0)·∂/∂x + (y − y0)·∂/∂y`; per pixel the rasterizer
//! divides by the interpolated `1/w` once and multiplies. Window z is
//! linear in screen space as it is (GL 1.5 §3.5.1) and gets its own plane,
//! with the polygon offset folded into its constant.

use glam::Vec4;

use super::clip::Clipped;
use super::state::{CullFace, DrawState, FrontFace};
use super::target::MAX_TARGET_SIZE;
use super::vertex::{COLOR, ClipVertex, Layout};
use super::wire::WireEdge;

/// Sub-pixel precision of vertex positions (llvmpipe's `FIXED_ORDER` is
/// also 8). Positions after clipping lie in the viewport, whose corners are
/// limited to ±2^16 pixels (see [`MAX_COORD`]), so snapped coordinates fit
/// in 2^24 and an edge function, a sum of two products of such values, in
/// 2^50: far inside i64.
pub(crate) const SUBPIXEL_BITS: u32 = 8;
const SUBPIXEL: f32 = (1 << SUBPIXEL_BITS) as f32;
const HALF_PIXEL: i64 = 1 << (SUBPIXEL_BITS - 1);

/// The largest |window coordinate| the fixed-point setup admits.
pub(crate) const MAX_COORD: f32 = 65536.0;

/// `a + (x − x0)·dx + (y − y0)·dy` over the triangle's pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Plane {
    pub a: f32,
    pub dx: f32,
    pub dy: f32,
}

/// An edge function `E(x, y) = a·x + b·y + c` in sub-pixel units, ≥ 0 inside.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Edge {
    /// Change of E per pixel step in x and in y.
    pub step_x: i64,
    pub step_y: i64,
    /// E at the centre of pixel (0, 0), with the fill-rule bias folded in.
    pub at_origin: i64,
}

impl Edge {
    /// E at the centre of pixel (x, y).
    #[cfg(test)]
    pub fn at(&self, x: i32, y: i32) -> i64 {
        self.at_origin + self.step_x * i64::from(x) + self.step_y * i64::from(y)
    }
}

/// A triangle ready to rasterize.
#[derive(Clone, Debug)]
pub(crate) struct Triangle {
    /// Index of its draw in the frame.
    pub draw: u32,
    pub edges: [Edge; 3],
    /// Pixel bounds, `x0..x1` × `y0..y1` (rows counted from the top).
    pub bounds: [i32; 4],
    /// The point planes are measured from (pixel units, y down).
    pub origin: (f32, f32),
    pub z: Plane,
    pub inv_w: Plane,
    /// Offset of its varying planes in the frame's plane list.
    pub planes: u32,
    /// The first `flat` varyings are constant (flat shading): not divided by w.
    pub flat: u8,
    pub front_facing: bool,
}

/// The screen position of a vertex and its values for interpolation.
struct Screen {
    x: f32,
    y: f32,
    z: f32,
    inv_w: f32,
}

/// Per-draw constants of setup.
pub(crate) struct Setup<'s> {
    state: &'s DrawState,
    layout: Layout,
    target_height: f32,
    /// Pixel rectangle writes may touch: the target ∩ the scissor box.
    clip_rect: [i32; 4],
    flat: bool,
    /// Points and lines: never culled, front-facing, no polygon offset.
    solid_free: bool,
    /// The viewport transformation (GL 1.5 §2.11.1): NDC x, y to window
    /// coordinates by `centre + ndc · half`, z by `zo + ndc · zs`.
    half: (f32, f32),
    centre: (f32, f32),
    zs: f32,
    zo: f32,
}

impl<'s> Setup<'s> {
    pub fn new(state: &'s DrawState, layout: Layout, width: u32, height: u32) -> Self {
        let mut rect = [0, 0, width as i32, height as i32];
        if let Some([sx, sy, sw, sh]) = state.scissor {
            // Scissor is in GL window coordinates (y up); rows count from the
            // top. In i64 so no box overflows; a negative size is empty.
            let (sx, sy) = (i64::from(sx), i64::from(sy));
            let (sw, sh) = (i64::from(sw.max(0)), i64::from(sh.max(0)));
            let top = i64::from(height) - (sy + sh);
            let clamp = |v: i64, hi: u32| v.clamp(0, i64::from(hi)) as i32;
            rect = [
                rect[0].max(clamp(sx, width)),
                rect[1].max(clamp(top, height)),
                rect[2].min(clamp(sx + sw, width)),
                rect[3].min(clamp(top + sh, height)),
            ];
        }
        let vp = &state.viewport;
        // GL clamps the viewport's size to MAX_VIEWPORT_DIMS (§2.11.1) and the
        // depth range to [0, 1] (§2.11.1).
        let (w, h) = (
            vp.width.min(MAX_TARGET_SIZE),
            vp.height.min(MAX_TARGET_SIZE),
        );
        let (half_w, half_h) = (w as f32 * 0.5, h as f32 * 0.5);
        let (cx, cy) = (vp.x as f32 + half_w, vp.y as f32 + half_h);
        let (near, far) = (vp.near.clamp(0.0, 1.0), vp.far.clamp(0.0, 1.0));
        let (zs, zo) = ((far - near) * 0.5, (far + near) * 0.5);
        Setup {
            state,
            layout,
            target_height: height as f32,
            clip_rect: rect,
            flat: state.shade_model == super::state::ShadeModel::Flat,
            solid_free: false,
            half: (half_w, half_h),
            centre: (cx, cy),
            zs,
            zo,
        }
    }

    /// Setup for a draw of points or lines (see [`Setup::point_or_line`]).
    pub fn for_points_and_lines(mut self) -> Self {
        self.solid_free = true;
        self
    }

    /// Sets up the point `a` (`b` is `None`) or the segment a → b (GL 1.5 §3.3–3.4,
    /// size and width 1) as the polygons that cover GL's fragments: the
    /// pixel-wide square around the point, or the parallelogram one pixel
    /// across the segment's minor axis, its ends square to the major axis
    /// (one fragment per column of an x-major line, per row of a y-major
    /// one, from its start up to its end). The segment is first clipped to
    /// the view volume with its varyings; the corners are the clipped ends
    /// moved in clip space by their w, so that every varying keeps its
    /// perspective-correct interpolation along the segment and is constant
    /// across it.
    pub fn point_or_line(
        &self,
        draw: u32,
        a: &ClipVertex,
        b: Option<&ClipVertex>,
        nvar: usize,
        planes: &mut Vec<Plane>,
        mut emit: impl FnMut(Triangle),
    ) {
        let point = b.is_none();
        let b = b.unwrap_or(a);
        let Some((mut a, mut b)) = super::clip::clip_segment(a, b, nvar) else {
            return;
        };
        let (mut sa, mut sb) = (self.window(&a), self.window(&b));
        if !(sa.x.is_finite() && sa.y.is_finite() && sb.x.is_finite() && sb.y.is_finite()) {
            return;
        }
        if !point {
            // The diamond-exit rule (§3.4.1) at the ends: a pixel is drawn
            // where the segment leaves its diamond |x − cx| + |y − cy| < ½.
            // An end inside its pixel's diamond moves along the segment to
            // that pixel's centre along the major axis: a start there then
            // includes its pixel, an end there excludes it.
            let x_major = (sb.x - sa.x).abs() >= (sb.y - sa.y).abs();
            let major = |s: &Screen| if x_major { s.x } else { s.y };
            let length = major(&sb) - major(&sa);
            if length == 0.0 {
                return;
            }
            let centre_major = |s: &Screen| {
                let (cx, cy) = (s.x.floor() + 0.5, s.y.floor() + 0.5);
                ((s.x - cx).abs() + (s.y - cy).abs() < 0.5).then_some(if x_major { cx } else { cy })
            };
            // Window-space fractions f along a → b for the new ends, taken
            // to clip space (g of f, digest §4) to interpolate the varyings.
            let f0 = centre_major(&sa).map_or(0.0, |c| (c - major(&sa)) / length);
            let f1 = centre_major(&sb).map_or(1.0, |c| 1.0 + (c - major(&sb)) / length);
            if f1 <= f0 {
                return;
            }
            let (wa, wb) = (a.clip.w, b.clip.w);
            let clip_fraction = |f: f32| f * wa / (wb + f * (wa - wb));
            let (na, nb) = (
                super::clip::lerp_vertex(&a, &b, clip_fraction(f0), nvar),
                super::clip::lerp_vertex(&a, &b, clip_fraction(f1), nvar),
            );
            (a, b) = (na, nb);
            (sa, sb) = (self.window(&a), self.window(&b));
        }
        // Half a pixel across (and along, for a point), in window pixels
        // with y down; and how far each end moves.
        let (across, along, shift) = if point {
            // The pixel holding the point (§3.3: the fragment at
            // (⌊x⌋ + ½, ⌊y⌋ + ½) in GL's window coordinates, y up), whose
            // centre the square then has at its own.
            let up = self.target_height - sa.y;
            let centre = (sa.x.floor() + 0.5, self.target_height - (up.floor() + 0.5));
            ((0.0, 0.5), (0.5, 0.0), (centre.0 - sa.x, centre.1 - sa.y))
        } else {
            // Start included, end excluded, whichever way the segment
            // runs (the diamond-exit rule of §3.4.1 at pixel centres): both
            // ends move back by one subpixel against the direction of travel,
            // so a start on a pixel centre is inside and an end on one is out.
            let back = |d: f32| -d.signum() / SUBPIXEL;
            let (dx, dy) = (sb.x - sa.x, sb.y - sa.y);
            if dx.abs() >= dy.abs() {
                ((0.0, 0.5), (0.0, 0.0), (back(dx), 0.0))
            } else {
                ((0.5, 0.0), (0.0, 0.0), (0.0, back(dy)))
            }
        };
        let (half_w, half_h) = self.half;
        // A window offset (dx, dy) of a vertex with clip w, in clip space.
        let moved = |v: &ClipVertex, dx: f32, dy: f32| {
            let mut c = *v;
            c.clip.x += dx / half_w * v.clip.w;
            c.clip.y -= dy / half_h * v.clip.w;
            c
        };
        let (ux, uy) = along;
        let (vx, vy) = across;
        let (sx, sy) = shift;
        let corners = [
            moved(&a, sx - ux - vx, sy - uy - vy),
            moved(&b, sx + ux - vx, sy + uy - vy),
            moved(&b, sx + ux + vx, sy + uy + vy),
            moved(&a, sx - ux + vx, sy - uy + vy),
        ];
        for tri in [[0, 1, 2], [0, 2, 3]] {
            let t = tri.map(|k| &corners[k]);
            if let Some(t) = self.triangle(draw, t, planes) {
                emit(t);
            }
        }
    }

    /// Perspective division and the viewport transformation of `cv`.
    #[inline(always)]
    fn window(&self, cv: &ClipVertex) -> Screen {
        let (half_w, half_h) = self.half;
        let (cx, cy) = self.centre;
        let inv_w = 1.0 / cv.clip.w;
        let ndc = cv.clip.truncate() * inv_w;
        Screen {
            x: cx + ndc.x * half_w,
            // Window y is up (GL); rows are counted from the top.
            y: self.target_height - (cy + ndc.y * half_h),
            z: self.zo + ndc.z * self.zs,
            inv_w,
        }
    }

    /// Sets up triangle `v` (already inside the view volume), appending its
    /// varying planes to `planes`. `None` if it is culled, degenerate or
    /// covers no pixel of the target.
    ///
    /// The vertices are borrowed, not copied: a vertex carries room for
    /// every varying a draw may have, most of which this draw leaves unused.
    fn triangle(
        &self,
        draw: u32,
        v: [&ClipVertex; 3],
        planes: &mut Vec<Plane>,
    ) -> Option<Triangle> {
        let screen = map3(v, |cv| self.window(cv));
        if screen
            .iter()
            .any(|s| !(s.x.abs() <= MAX_COORD && s.y.abs() <= MAX_COORD && s.inv_w > 0.0))
        {
            return None;
        }
        // Signed area in window coordinates (y up): positive is
        // counter-clockwise (GL 1.5 §3.5.1 eq. 3.6). Rows run down, so negate.
        let area = -((screen[1].x - screen[0].x) * (screen[2].y - screen[0].y)
            - (screen[2].x - screen[0].x) * (screen[1].y - screen[0].y));
        let front_facing =
            self.solid_free || (area > 0.0) == (self.state.front_face == FrontFace::Ccw);
        match self.state.cull {
            _ if self.solid_free => {}
            Some(CullFace::FrontAndBack) => return None,
            Some(CullFace::Front) if front_facing => return None,
            Some(CullFace::Back) if !front_facing => return None,
            _ => {}
        }
        // Only the colours change sides (GL 1.5 §2.14.1): a back-facing
        // triangle takes its first `swapped` varyings, the primary colour
        // and the secondary where the layout has a secondary slot, from the
        // back colours.
        let (back, swapped) = match (self.layout.back, front_facing) {
            (Some(back), false) => (back, self.layout.colors()),
            _ => (COLOR, 0),
        };

        // Fixed-point positions and edge functions.
        let fixed = map3(screen.each_ref(), |s| {
            (
                (s.x * SUBPIXEL).round() as i64,
                (s.y * SUBPIXEL).round() as i64,
            )
        });
        let mut order = [0usize, 1, 2];
        let det = (fixed[1].0 - fixed[0].0) * (fixed[2].1 - fixed[0].1)
            - (fixed[1].1 - fixed[0].1) * (fixed[2].0 - fixed[0].0);
        if det == 0 {
            return None;
        }
        if det < 0 {
            order.swap(1, 2);
        }
        let p = map3(order, |k| fixed[k]);
        let edges = map3([(0, 1), (1, 2), (2, 0)], |(i, j)| edge(p[i], p[j]));

        let lo_x = p.iter().map(|q| q.0).min().expect("three vertices");
        let hi_x = p.iter().map(|q| q.0).max().expect("three vertices");
        let lo_y = p.iter().map(|q| q.1).min().expect("three vertices");
        let hi_y = p.iter().map(|q| q.1).max().expect("three vertices");
        // Pixel x is covered only if its centre x·S + S/2 lies in [lo, hi].
        let first = |lo: i64| (lo - HALF_PIXEL).div_euclid(1 << SUBPIXEL_BITS) as i32;
        let last = |hi: i64| ((hi - HALF_PIXEL).div_euclid(1 << SUBPIXEL_BITS) + 1) as i32;
        let r = self.clip_rect;
        let bounds = [
            first(lo_x).max(r[0]),
            first(lo_y).max(r[1]),
            last(hi_x).min(r[2]),
            last(hi_y).min(r[3]),
        ];
        if bounds[0] >= bounds[2] || bounds[1] >= bounds[3] {
            return None;
        }

        // Planes, from the unsnapped positions.
        let origin = (screen[0].x, screen[0].y);
        let d1 = (screen[1].x - screen[0].x, screen[1].y - screen[0].y);
        let d2 = (screen[2].x - screen[0].x, screen[2].y - screen[0].y);
        let denom = d1.0 * d2.1 - d2.0 * d1.1;
        if denom == 0.0 || !denom.is_finite() {
            return None;
        }
        let inv = 1.0 / denom;
        let plane = |v0: f32, v1: f32, v2: f32| {
            let (e1, e2) = (v1 - v0, v2 - v0);
            Plane {
                a: v0,
                dx: (e1 * d2.1 - e2 * d1.1) * inv,
                dy: (e2 * d1.0 - e1 * d2.0) * inv,
            }
        };
        let mut z = plane(screen[0].z, screen[1].z, screen[2].z);
        // POLYGON_OFFSET_FILL offsets polygons only (§3.5.5).
        if let Some(offset) = self.state.polygon_offset.filter(|_| !self.solid_free) {
            // GL 1.5 §3.5.5 eq. 3.10: o = m·factor + r·units, m the maximum
            // depth slope, r the resolution of a 24-bit depth buffer.
            let m = z.dx.abs().max(z.dy.abs());
            z.a += m * offset.factor + DEPTH_RESOLUTION * offset.units;
        }
        // The `affine` view interpolates every varying linearly on the
        // screen, as if every vertex had w = 1 (the lecture's figure 4).
        let affine = self.state.view == Some(super::FragmentView::Affine);
        let w = if affine {
            [1.0; 3]
        } else {
            map3(screen.each_ref(), |s| s.inv_w)
        };
        let inv_w = plane(w[0], w[1], w[2]);

        let flat = if self.flat { self.layout.colors() } else { 0 };
        let at = planes.len() as u32;
        // Varying k of each vertex, from the back colours where swapped.
        let var = |k: usize| {
            let k = if k < swapped { back + k } else { k };
            map3(v, |cv| cv.var[k])
        };
        let n = self.layout.interpolated;
        planes.reserve(n);
        // Flat varyings (colours, which come first) are constant.
        planes.extend((0..flat.min(n)).map(|k| Plane {
            a: var(k)[0],
            dx: 0.0,
            dy: 0.0,
        }));
        let mut k = flat.min(n);
        // The others four at a time, varyings k..k + 4 in the lanes: the
        // same operations as `plane`, lane by lane, so the same values as
        // one at a time. Groups start at multiples of 4, as the swapped
        // colours end at one, so each group is swapped whole or not at all.
        while k + 4 <= n {
            debug_assert!(k + 4 <= swapped || k >= swapped);
            let from = if k < swapped { back + k } else { k };
            let group = |i: usize| Vec4::from_slice(&v[i].var[from..from + 4]) * w[i];
            let v0 = group(0);
            let (e1, e2) = (group(1) - v0, group(2) - v0);
            let dx = (e1 * d2.1 - e2 * d1.1) * inv;
            let dy = (e2 * d1.0 - e1 * d2.0) * inv;
            planes.extend((0..4).map(|j| Plane {
                a: v0[j],
                dx: dx[j],
                dy: dy[j],
            }));
            k += 4;
        }
        planes.extend((k..n).map(|k| {
            let val = var(k);
            plane(val[0] * w[0], val[1] * w[1], val[2] * w[2])
        }));
        Some(Triangle {
            draw,
            edges,
            bounds,
            origin,
            z,
            inv_w,
            planes: at,
            flat: flat as u8,
            front_facing,
        })
    }

    /// Sets up every triangle of a clipped result, fanning polygons from
    /// their first vertex.
    ///
    /// Inlined into the caller so that neither the triangle nor the clipped
    /// result (room for nine vertices) is copied on the way in.
    #[inline(always)]
    pub fn clipped(
        &self,
        draw: u32,
        tri: [&ClipVertex; 3],
        clipped: &Clipped,
        planes: &mut Vec<Plane>,
        mut emit: impl FnMut(Triangle),
    ) {
        match clipped {
            Clipped::Outside => {}
            Clipped::Inside => {
                if let Some(t) = self.triangle(draw, tri, planes) {
                    emit(t);
                }
            }
            Clipped::Polygon(poly) => {
                let vs = poly.vertices();
                for i in 1..vs.len() - 1 {
                    if let Some(t) = self.triangle(draw, [&vs[0], &vs[i], &vs[i + 1]], planes) {
                        emit(t);
                    }
                }
            }
        }
    }

    /// The edges of a clipped result for the `wireframe` view: the
    /// triangle's three, or the clipped polygon's outline, each marked with
    /// whether clipping made it.
    pub fn outline(&self, tri: [&ClipVertex; 3], clipped: &Clipped, edges: &mut Vec<WireEdge>) {
        let mut add = |a: &ClipVertex, b: &ClipVertex, made_by_clipping: bool| {
            let (a, b) = (self.window(a), self.window(b));
            edges.push(WireEdge {
                from: (a.x, a.y),
                to: (b.x, b.y),
                made_by_clipping,
            });
        };
        match clipped {
            Clipped::Outside => {}
            Clipped::Inside => {
                for i in 0..3 {
                    add(tri[i], tri[(i + 1) % 3], false);
                }
            }
            Clipped::Polygon(poly) => {
                let vs = poly.vertices();
                for i in 0..vs.len() {
                    add(
                        &vs[i],
                        &vs[(i + 1) % vs.len()],
                        poly.edge_made_by_clipping(i),
                    );
                }
            }
        }
    }
}

/// `[f(a), f(b), f(c)]`: `array::map` for the three vertices of a triangle,
/// written out so that it always inlines.
#[inline(always)]
fn map3<T, U>([a, b, c]: [T; 3], mut f: impl FnMut(T) -> U) -> [U; 3] {
    [f(a), f(b), f(c)]
}

/// The smallest difference a 24-bit depth buffer resolves, `r` of §3.5.5.
pub(crate) const DEPTH_RESOLUTION: f32 = 1.0 / 16_777_216.0;

/// The edge function of the directed edge `a → b`, positive on its left in
/// the image (the interior of a triangle whose fixed-point area is
/// positive), biased by the fill rule.
pub(crate) fn edge(a: (i64, i64), b: (i64, i64)) -> Edge {
    // E(p) = (bx − ax)(py − ay) − (by − ay)(px − ax) = A·px + B·py + C.
    let step_a = a.1 - b.1;
    let step_b = b.0 - a.0;
    let c = -(step_a * a.0 + step_b * a.1);
    // The gradient (A, B) points inside. A left edge has the interior to its
    // right (A > 0); a bottom edge, in the picture, is horizontal with the
    // interior above it (A = 0, B < 0, rows counting down). Centres on
    // those edges are inside; on other edges they need E > 0, E − 1 ≥ 0.
    // GL only asks that exactly one of two triangles sharing an edge owns
    // it (§3.5.1); bottom-left is the rule llvmpipe applies to GL's
    // window-system buffers (measured with tests/oracle, a quad whose edges
    // run through pixel centres), so edge pixels match the reference.
    let owns = step_a > 0 || (step_a == 0 && step_b < 0);
    let bias = if owns { 0 } else { -1 };
    let s = 1i64 << SUBPIXEL_BITS;
    Edge {
        step_x: step_a * s,
        step_y: step_b * s,
        at_origin: step_a * HALF_PIXEL + step_b * HALF_PIXEL + c + bias,
    }
}

/// Evaluates a plane at the centre of pixel (x, y) relative to `origin`.
#[inline]
pub(crate) fn eval(p: &Plane, origin: (f32, f32), x: f32, y: f32) -> f32 {
    p.a + (x + 0.5 - origin.0) * p.dx + (y + 0.5 - origin.1) * p.dy
}

//! The vertex stage (digest §5, figure 10): object coordinates → modelview
//! → lighting → projection, texture coordinates through the texture matrix;
//! then primitive assembly into triangles.
//!
//! Each output vertex carries its clip coordinates and a flat array of
//! *varyings*, the attributes the later stages interpolate. Their layout is
//! chosen once per draw ([`Layout`]) so clipping, setup and rasterization
//! treat them all alike, whatever the draw enables.

use glam::{Mat3, Mat4, Vec3, Vec4};

use super::state::{DrawState, MAX_TEXTURE_UNITS, Primitive, ShadeModel, TexGen, TexGenMode};
use crate::light::Prepared;
use crate::transform::normal_matrix;

/// One vertex as `glVertex` gives it, with the current normal, colour and
/// texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Object coordinates, homogeneous (`glVertex3f` gives w = 1).
    pub position: Vec4,
    pub normal: Vec3,
    /// RGBA in [0, 1]; used when lighting is off.
    pub color: Vec4,
    /// (s, t, r, q) for each texture unit.
    pub texcoords: [Vec4; MAX_TEXTURE_UNITS],
}

impl Vertex {
    /// A vertex at `(x, y, z)` with GL's current-state defaults: normal
    /// (0, 0, 1), white, texture coordinates (0, 0, 0, 1).
    pub fn new(x: f32, y: f32, z: f32) -> Self {
        Vertex {
            position: Vec4::new(x, y, z, 1.0),
            normal: Vec3::Z,
            color: Vec4::ONE,
            texcoords: [Vec4::W; MAX_TEXTURE_UNITS],
        }
    }

    /// This vertex with texture coordinates (s, t) on unit 0.
    pub fn tex(mut self, s: f32, t: f32) -> Self {
        self.texcoords[0] = Vec4::new(s, t, 0.0, 1.0);
        self
    }

    pub fn normal(mut self, n: Vec3) -> Self {
        self.normal = n;
        self
    }

    pub fn color(mut self, c: Vec4) -> Self {
        self.color = c;
        self
    }
}

/// The most shadow tests a draw makes.
pub const MAX_SHADOWS: usize = 2;

/// The most varyings a vertex carries: colours 8, texture units 16,
/// normal and eye position 6, shadows 8, back colours 8.
pub(crate) const MAX_VARYINGS: usize = 46;

/// Where each attribute sits in a vertex's varyings, chosen per draw.
///
/// The first `interpolated` varyings are interpolated across triangles:
/// the primary colour (always, at 0), the secondary colour, each texture
/// unit's (s, t, r, q), and for per-pixel lighting the eye-space normal and
/// position. After them, for two-sided lighting, the back-face colours,
/// which clipping carries and setup swaps in for back-facing triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Layout {
    pub interpolated: usize,
    pub total: usize,
    pub secondary: Option<usize>,
    pub units: usize,
    pub tex: [usize; MAX_TEXTURE_UNITS],
    /// Eye-space normal (3) then eye-space position (3).
    pub normal_eye: Option<usize>,
    /// Each shadow test's map coordinates (4), from the first offset.
    pub shadows: usize,
    pub shadow_count: usize,
    /// Back primary (4) then back secondary (4).
    pub back: Option<usize>,
}

pub(crate) const COLOR: usize = 0;

impl Layout {
    pub fn new(state: &DrawState) -> Layout {
        let lighting = state.lighting.as_ref();
        let per_pixel = lighting.is_some() && state.shade_model == ShadeModel::PerPixel;
        // The fragment stage needs the eye-space normal and position for
        // per-pixel lighting, for texgen evaluated per fragment, and for
        // the `normals` view.
        let needs_eye = per_pixel
            || state.textures.iter().any(|u| u.texgen.fragment_modes())
            || state.view == Some(super::FragmentView::Normals);
        let mut next = 4;
        let mut take = |n: usize| {
            let at = next;
            next += n;
            at
        };
        let secondary = lighting
            .filter(|l| l.model.separate_specular)
            .map(|_| take(4));
        let units = state.textures.len().min(MAX_TEXTURE_UNITS);
        let mut tex = [0; MAX_TEXTURE_UNITS];
        for slot in tex.iter_mut().take(units) {
            *slot = take(4);
        }
        let normal_eye = needs_eye.then(|| take(6));
        let shadow_count = state.shadows.len().min(MAX_SHADOWS);
        let shadows = take(4 * shadow_count);
        let interpolated = take(0);
        let back = lighting
            .filter(|l| l.model.two_side && !per_pixel)
            .map(|_| take(8));
        let total = take(0);
        Layout {
            interpolated,
            total,
            secondary,
            units,
            tex,
            normal_eye,
            shadows,
            shadow_count,
            back,
        }
    }
}

impl Layout {
    /// How many leading varyings are colours: the primary colour and, right
    /// after it, the secondary colour if there is one (what flat shading
    /// holds constant).
    pub fn colors(&self) -> usize {
        debug_assert!(self.secondary.is_none_or(|at| at == COLOR + 4));
        if self.secondary.is_some() { 8 } else { 4 }
    }

    /// Copies the colour varyings (primary, secondary, back) of `from` to `to`.
    pub fn copy_colors(&self, from: &[f32; MAX_VARYINGS], to: &mut [f32; MAX_VARYINGS]) {
        to[COLOR..COLOR + 4].copy_from_slice(&from[COLOR..COLOR + 4]);
        if let Some(at) = self.secondary {
            to[at..at + 4].copy_from_slice(&from[at..at + 4]);
        }
        if let Some(at) = self.back {
            to[at..at + 8].copy_from_slice(&from[at..at + 8]);
        }
    }
}

/// A vertex after the vertex stage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClipVertex {
    pub clip: Vec4,
    pub var: [f32; MAX_VARYINGS],
}

impl ClipVertex {
    pub const ZERO: ClipVertex = ClipVertex {
        clip: Vec4::ZERO,
        var: [0.0; MAX_VARYINGS],
    };
}

/// The vertex stage prepared for one draw: matrices multiplied once, and
/// the lighting equation's per-draw constants (light directions, half
/// vectors, material × light colours) computed once.
pub(crate) struct VertexStage<'s> {
    state: &'s DrawState,
    pub layout: Layout,
    mvp: Mat4,
    normals: Mat3,
    /// Lighting per vertex (Gouraud or flat): the front material's
    /// equation, and the back material's for two-sided lighting.
    front: Option<Prepared<'s>>,
    back: Option<Prepared<'s>>,
    /// For a layout of colours and texture coordinates only, whether it
    /// has a secondary colour and how many units (see [`Self::run`]).
    packed: Option<(bool, usize)>,
}

impl<'s> VertexStage<'s> {
    pub fn new(state: &'s DrawState) -> Self {
        let layout = Layout::new(state);
        let per_vertex = state
            .lighting
            .as_ref()
            .filter(|_| state.shade_model != ShadeModel::PerPixel);
        let packed =
            (layout.normal_eye.is_none() && layout.shadow_count == 0 && layout.back.is_none())
                .then_some((layout.secondary.is_some(), layout.units));
        VertexStage {
            state,
            layout,
            mvp: state.projection * state.modelview,
            normals: normal_matrix(&state.modelview),
            front: per_vertex.map(|l| Prepared::new(l, &l.front)),
            back: per_vertex
                .filter(|_| layout.back.is_some())
                .map(|l| Prepared::new(l, &l.back)),
            packed,
        }
    }

    /// The vertex stage for one vertex, into `out`: its clip coordinates
    /// and the layout's `total` varyings (the rest of `out.var` is left as
    /// it was: no later stage reads beyond `total`).
    ///
    /// Most draws' varyings are colours and texture coordinates only,
    /// packed in that order; the common such layouts (no texture or one,
    /// with or without a secondary colour) take [`Self::run_packed`],
    /// specialised so that every varying's offset is a constant. The
    /// result then lives in registers and is stored straight into the
    /// caller's slot, where placing varyings at offsets known only at run
    /// time assembles it on the stack first and copies it, a round trip
    /// the store-forwarding hardware cannot shortcut. Both paths compute
    /// every value with the same operations, and the packed path writes
    /// only what the layout uses, not all of a 200-byte vertex.
    #[inline(always)]
    pub fn run_into(&self, v: &Vertex, out: &mut ClipVertex) {
        match self.packed {
            Some((false, 0)) => self.run_packed::<false, 0>(v, out),
            Some((false, 1)) => self.run_packed::<false, 1>(v, out),
            Some((true, 1)) => self.run_packed::<true, 1>(v, out),
            _ => *out = self.run_general(v),
        }
    }

    /// A vertex of a layout with only the primary colour, the secondary
    /// colour if `SECONDARY`, and `UNITS` texture units, in that order.
    #[inline(always)]
    fn run_packed<const SECONDARY: bool, const UNITS: usize>(
        &self,
        v: &Vertex,
        out: &mut ClipVertex,
    ) {
        debug_assert_eq!(self.layout.secondary.is_some(), SECONDARY);
        debug_assert_eq!(self.layout.units, UNITS);
        debug_assert_eq!(
            self.layout.total,
            COLOR + 4 * (1 + usize::from(SECONDARY) + UNITS)
        );
        let (eye, n) = self.eye_and_normal(v);
        out.clip = self.mvp * v.position;
        let var = &mut out.var;
        // Element by element, at constant indices.
        let mut put = |at: usize, value: Vec4| {
            var[at] = value.x;
            var[at + 1] = value.y;
            var[at + 2] = value.z;
            var[at + 3] = value.w;
        };
        let (primary, secondary) = self.front_colors(v, eye, n);
        put(COLOR, primary);
        if SECONDARY {
            put(COLOR + 4, secondary);
        }
        for k in 0..UNITS {
            let at = COLOR + 4 * (1 + usize::from(SECONDARY) + k);
            debug_assert_eq!(self.layout.tex[k], at);
            put(at, self.texcoords(k, v, eye, n));
        }
    }

    /// A vertex of any layout, each varying put where the layout says.
    #[inline]
    fn run_general(&self, v: &Vertex) -> ClipVertex {
        let s = self.state;
        let layout = &self.layout;
        let mut var = [0.0; MAX_VARYINGS];
        let mut put = |at: usize, value: Vec4, n: usize| {
            var[at..at + n].copy_from_slice(&value.to_array()[..n]);
        };
        let (eye, n) = self.eye_and_normal(v);
        if let Some(at) = layout.normal_eye {
            put(at, n.extend(0.0), 3);
            put(at + 3, (eye.truncate() / eye.w).extend(0.0), 3);
        }
        let (primary, secondary) = self.front_colors(v, eye, n);
        put(COLOR, primary, 4);
        if let Some(at) = layout.secondary {
            put(at, secondary, 4);
        }
        if let (Some(at), Some(back)) = (layout.back, &self.back) {
            let back = match (&s.lighting, s.color_material.filter(|c| c.back)) {
                (Some(lighting), Some(cm)) => {
                    lighting.shade(eye, -n, &cm.apply(&lighting.back, v.color))
                }
                _ => back.shade(eye, -n),
            };
            put(at, back.primary, 4);
            if layout.secondary.is_some() {
                put(at + 4, back.secondary, 4);
            }
        }
        for (k, test) in s.shadows.iter().enumerate().take(layout.shadow_count) {
            put(layout.shadows + 4 * k, test.matrix * eye, 4);
        }
        for k in 0..layout.units {
            put(layout.tex[k], self.texcoords(k, v, eye, n), 4);
        }
        ClipVertex {
            clip: self.mvp * v.position,
            var,
        }
    }

    /// Eye coordinates and the eye-space normal, for lighting and texgen.
    #[inline(always)]
    fn eye_and_normal(&self, v: &Vertex) -> (Vec4, Vec3) {
        let n = self.normals * v.normal;
        let n = if self.state.normalize {
            n.normalize_or_zero()
        } else {
            n
        };
        (self.state.modelview * v.position, n)
    }

    /// The primary and secondary colours of the front face: the vertex's
    /// own colour without lighting, the lighting equation with it (the
    /// secondary colour is zero unless the light model separates it).
    /// Lighting per pixel leaves the diffuse colour as the fragment's
    /// base colour and lights each fragment.
    #[inline(always)]
    fn front_colors(&self, v: &Vertex, eye: Vec4, n: Vec3) -> (Vec4, Vec4) {
        match (&self.state.lighting, &self.front) {
            (None, _) => (v.color.clamp(Vec4::ZERO, Vec4::ONE), Vec4::ZERO),
            (Some(lighting), Some(_)) if self.state.color_material.is_some_and(|c| c.front) => {
                let cm = self.state.color_material.expect("checked");
                let shade = lighting.shade(eye, n, &cm.apply(&lighting.front, v.color));
                (shade.primary, shade.secondary)
            }
            (Some(_), Some(front)) => {
                let shade = front.shade(eye, n);
                (shade.primary, shade.secondary)
            }
            (Some(lighting), None) => (lighting.front.diffuse, Vec4::ZERO),
        }
    }

    /// Texture unit `k`'s coordinates: generated (GL 1.5 §2.11.4) or the
    /// vertex's own, through the texture matrix.
    #[inline(always)]
    fn texcoords(&self, k: usize, v: &Vertex, eye: Vec4, n: Vec3) -> Vec4 {
        let unit = &self.state.textures[k];
        let tc = generate(&unit.texgen, v.texcoords[k], v.position, eye, n, false);
        // With texgen finished per fragment, the matrix is applied there.
        if unit.texgen.fragment_modes() {
            tc
        } else {
            unit.matrix * tc
        }
    }
}

/// Texture-coordinate generation (GL 1.5 §2.11.4) for one vertex or
/// fragment: `given` are its own coordinates, `object` and `eye` its
/// positions, `n` the eye-space normal. With `fragment` false, modes left
/// for the fragment stage keep `given`; with it true, only those are made.
///
/// The test for no texgen at all is inlined into every caller (the common
/// case costs no call, whatever the compiler makes of the rest).
#[inline(always)]
pub(crate) fn generate(
    texgen: &TexGen,
    given: Vec4,
    object: Vec4,
    eye: Vec4,
    n: Vec3,
    fragment: bool,
) -> Vec4 {
    if !texgen.is_enabled() {
        return given;
    }
    generate_modes(texgen, given, object, eye, n, fragment)
}

/// [`generate`] with at least one coordinate generated.
fn generate_modes(
    texgen: &TexGen,
    given: Vec4,
    object: Vec4,
    eye: Vec4,
    n: Vec3,
    fragment: bool,
) -> Vec4 {
    let deferred = |m: TexGenMode| texgen.per_fragment && !m.is_linear();
    let mut out = given.to_array();
    // u: the unit vector from the eye to the vertex; r = u − 2(n·u)n.
    let u = (eye.truncate() / eye.w).normalize_or_zero();
    let r = u - 2.0 * n.dot(u) * n;
    for (k, mode) in texgen.modes.iter().enumerate() {
        let Some(mode) = *mode else { continue };
        if deferred(mode) != fragment {
            continue;
        }
        out[k] = match mode {
            TexGenMode::ObjectLinear => texgen.object_planes[k].dot(object),
            TexGenMode::EyeLinear => texgen.eye_planes[k].dot(eye),
            TexGenMode::SphereMap => {
                let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
                let c = if k == 0 { r.x } else { r.y };
                if m > 0.0 { c / m + 0.5 } else { 0.5 }
            }
            TexGenMode::ReflectionMap => r[k.min(2)],
            TexGenMode::NormalMap => n[k.min(2)],
        };
    }
    Vec4::from_array(out)
}

/// Splits a `glBegin`/`glEnd` block of `n` vertices into triangles, calling
/// `emit([a, b, c], provoking)` with vertex indices in drawing order and the
/// index of the vertex whose colour flat shading uses (GL 1.5 table 2.11).
/// Quads and polygons are drawn as the lecture draws them: a quad
/// `v0 v1 v2 v3` as `(v0, v1, v2)` and `(v0, v2, v3)`, a polygon as a fan
/// from its first vertex. Incomplete trailing primitives are ignored.
#[cfg(test)]
pub(crate) fn assemble(primitive: Primitive, n: usize, mut emit: impl FnMut([usize; 3], usize)) {
    for k in 0..triangle_count(primitive, n) {
        let (tri, provoking) = triangle_at(primitive, k, n);
        emit(tri, provoking);
    }
}

/// How many triangles a block of `n` vertices of `primitive` makes (for
/// points and lines: how many points or segments).
pub(crate) fn triangle_count(primitive: Primitive, n: usize) -> usize {
    match primitive {
        Primitive::Points => n,
        Primitive::Lines => n / 2,
        Primitive::LineStrip => n.saturating_sub(1),
        Primitive::LineLoop if n >= 2 => n,
        Primitive::LineLoop => 0,
        Primitive::Triangles => n / 3,
        Primitive::TriangleStrip | Primitive::TriangleFan | Primitive::Polygon => {
            n.saturating_sub(2)
        }
        Primitive::Quads => n / 4 * 2,
        Primitive::QuadStrip => n.saturating_sub(2) / 2 * 2,
    }
}

/// Triangle `k` of a block of `n` vertices of `primitive` (see
/// [`assemble`]): its vertex indices in drawing order and its provoking
/// vertex.
#[inline]
pub(crate) fn triangle_at(primitive: Primitive, k: usize, n: usize) -> ([usize; 3], usize) {
    match primitive {
        // A point repeats its vertex; a segment is [a, b, b] (GL 1.5 table
        // 2.11: a segment's colour under flat shading is its second
        // vertex's, the closing segment of a loop takes the first).
        Primitive::Points => ([k, k, k], k),
        Primitive::Lines => ([2 * k, 2 * k + 1, 2 * k + 1], 2 * k + 1),
        Primitive::LineStrip => ([k, k + 1, k + 1], k + 1),
        Primitive::LineLoop if k + 1 < n => ([k, k + 1, k + 1], k + 1),
        Primitive::LineLoop => ([k, 0, 0], 0),
        Primitive::Triangles => {
            let i = 3 * k;
            ([i, i + 1, i + 2], i + 2)
        }
        // Every other triangle of a strip is reversed to keep the winding.
        Primitive::TriangleStrip if k.is_multiple_of(2) => ([k, k + 1, k + 2], k + 2),
        Primitive::TriangleStrip => ([k + 1, k, k + 2], k + 2),
        Primitive::TriangleFan => ([0, k + 1, k + 2], k + 2),
        Primitive::Quads => {
            let i = k / 2 * 4;
            if k.is_multiple_of(2) {
                ([i, i + 1, i + 2], i + 3)
            } else {
                ([i, i + 2, i + 3], i + 3)
            }
        }
        Primitive::QuadStrip => {
            // Quad 2i, 2i+1, 2i+3, 2i+2 in polygon order.
            let i = k / 2 * 2;
            if k.is_multiple_of(2) {
                ([i, i + 1, i + 3], i + 3)
            } else {
                ([i, i + 3, i + 2], i + 3)
            }
        }
        Primitive::Polygon => ([0, k + 1, k + 2], 0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sphere_map_formula_at_known_directions() {
        let tg = TexGen::all(TexGenMode::SphereMap);
        let at = |eye: Vec3, n: Vec3| {
            let st = generate(&tg, Vec4::W, Vec4::W, eye.extend(1.0), n.normalize(), false);
            (st.x, st.y)
        };
        // Looking straight at a face turned to the eye: r = (0, 0, 1), the
        // centre of the map.
        let (s, t) = at(Vec3::new(0.0, 0.0, -3.0), Vec3::Z);
        assert!((s - 0.5).abs() < 1e-6 && (t - 0.5).abs() < 1e-6);
        // A normal at 45° upwards reflects the view ray straight up:
        // r = (0, 1, 0), p = √2, t = ½(1/√2 + 1).
        let (s, t) = at(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 1.0, 1.0));
        assert!((s - 0.5).abs() < 1e-6);
        assert!((t - 0.5 * (1.0 / 2f32.sqrt() + 1.0)).abs() < 1e-5, "{t}");
    }

    #[test]
    fn reflection_and_normal_maps_and_planes() {
        let n = Vec3::new(0.0, 1.0, 1.0).normalize();
        let eye = Vec4::new(0.0, 0.0, -2.0, 1.0);
        let r = generate(
            &TexGen::all(TexGenMode::ReflectionMap),
            Vec4::W,
            Vec4::W,
            eye,
            n,
            false,
        );
        assert!(r.truncate().abs_diff_eq(Vec3::Y, 1e-6), "{r}");
        assert_eq!(r.w, 1.0, "q is left alone");
        let m = generate(
            &TexGen::all(TexGenMode::NormalMap),
            Vec4::W,
            Vec4::W,
            eye,
            n,
            false,
        );
        assert!(m.truncate().abs_diff_eq(n, 1e-6));
        let lin = TexGen::all(TexGenMode::ObjectLinear);
        let o = generate(
            &lin,
            Vec4::ZERO,
            Vec4::new(3.0, 4.0, 5.0, 1.0),
            eye,
            n,
            false,
        );
        assert_eq!(
            o,
            Vec4::new(3.0, 4.0, 0.0, 0.0),
            "GL's default planes: s = x, t = y, r = 0"
        );
        // Per-fragment modes are skipped per vertex and done per fragment.
        let pf = TexGen {
            per_fragment: true,
            ..TexGen::all(TexGenMode::ReflectionMap)
        };
        assert_eq!(generate(&pf, Vec4::W, Vec4::W, eye, n, false), Vec4::W);
        assert!(
            generate(&pf, Vec4::W, Vec4::W, eye, n, true)
                .truncate()
                .abs_diff_eq(Vec3::Y, 1e-6)
        );
    }

    fn triangles(p: Primitive, n: usize) -> Vec<([usize; 3], usize)> {
        let mut out = Vec::new();
        assemble(p, n, |t, pv| out.push((t, pv)));
        out
    }

    #[test]
    fn primitives_split_into_consistently_wound_triangles() {
        assert_eq!(
            triangles(Primitive::Quads, 9),
            vec![
                ([0, 1, 2], 3),
                ([0, 2, 3], 3),
                ([4, 5, 6], 7),
                ([4, 6, 7], 7)
            ]
        );
        assert_eq!(
            triangles(Primitive::TriangleStrip, 5),
            vec![([0, 1, 2], 2), ([2, 1, 3], 3), ([2, 3, 4], 4)]
        );
        assert_eq!(
            triangles(Primitive::Polygon, 5),
            vec![([0, 1, 2], 0), ([0, 2, 3], 0), ([0, 3, 4], 0)]
        );
        assert_eq!(
            triangles(Primitive::QuadStrip, 6),
            vec![
                ([0, 1, 3], 3),
                ([0, 3, 2], 3),
                ([2, 3, 5], 5),
                ([2, 5, 4], 5)
            ]
        );
        assert_eq!(triangles(Primitive::TriangleFan, 2), vec![]);
        assert_eq!(triangles(Primitive::Triangles, 7).len(), 2);
    }
}

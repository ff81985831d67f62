//! Clipping in homogeneous clip space (digest §5; GL 1.5 §2.12).
//!
//! A triangle is clipped against the six planes of the view volume
//! `−w ≤ x, y, z ≤ w` by Sutherland–Hodgman: each plane keeps the part of
//! the polygon on its inside, deleting vertices and creating new ones where
//! edges cross it. A new vertex's clip coordinates *and every varying*
//! (colours, texture coordinates, …) are interpolated with the same
//! parameter, as the lecture asks; interpolating in clip space, before the
//! division by w, is what keeps the later perspective-correct interpolation
//! exact.
//!
//! Shared edges stay watertight: the crossing point of an edge is always
//! computed from its inside vertex towards its outside vertex, so the two
//! triangles that share the edge compute bit-identical points whatever
//! their vertex order. Clipping happens only when a triangle straddles a
//! plane; most triangles pass the outcode test untouched.

use glam::Vec4;

use super::vertex::{ClipVertex, MAX_VARYINGS};

/// A triangle clipped by six planes has at most 3 + 6 vertices.
pub(crate) const MAX_CLIPPED: usize = 9;

/// The signed distances of `c` to the six planes; inside where ≥ 0.
#[inline]
fn distances(c: Vec4) -> [f32; 6] {
    [
        c.w + c.x,
        c.w - c.x,
        c.w + c.y,
        c.w - c.y,
        c.w + c.z,
        c.w - c.z,
    ]
}

/// Bit k set where the point is outside plane k.
#[inline]
pub(crate) fn outcode(c: Vec4) -> u8 {
    let d = distances(c);
    let mut code = 0;
    for (k, dk) in d.iter().enumerate() {
        // NaN counts as outside.
        if dk.is_nan() || *dk < 0.0 {
            code |= 1 << k;
        }
    }
    code
}

/// A polygon of at most [`MAX_CLIPPED`] vertices, on the stack.
pub(crate) struct Polygon {
    pub verts: [ClipVertex; MAX_CLIPPED],
    pub len: usize,
    /// Bit i set where the edge from vertex i to vertex i + 1 was made by
    /// clipping (it runs along a clip plane) rather than being part of an
    /// edge of the triangle: the `wireframe` view draws it apart.
    made: u16,
}

impl Polygon {
    fn empty(fill: &ClipVertex) -> Self {
        Polygon {
            verts: [*fill; MAX_CLIPPED],
            len: 0,
            made: 0,
        }
    }

    /// Appends `v`, the edge from it to the next vertex made by clipping
    /// where `made`.
    fn push(&mut self, v: ClipVertex, made: bool) {
        self.made |= u16::from(made) << self.len;
        self.verts[self.len] = v;
        self.len += 1;
    }

    pub fn vertices(&self) -> &[ClipVertex] {
        &self.verts[..self.len]
    }

    /// Whether the edge from vertex `i` to the next was made by clipping.
    pub fn edge_made_by_clipping(&self, i: usize) -> bool {
        self.made & (1 << i) != 0
    }
}

/// What clipping made of a triangle.
#[allow(clippy::large_enum_variant)] // on the stack on purpose: boxing would allocate per clip
pub(crate) enum Clipped {
    /// Entirely inside: draw it as it is.
    Inside,
    /// Entirely outside one plane, or clipped to nothing.
    Outside,
    /// The visible part, a convex polygon of 3 to 9 vertices.
    Polygon(Polygon),
}

/// Clips triangle `tri`, whose vertices carry `nvar` varyings.
///
/// The outcode test, which settles almost every triangle, is inlined into
/// the caller; only triangles that straddle a plane call out to the
/// clipper proper.
#[inline(always)]
pub(crate) fn clip_triangle(tri: [&ClipVertex; 3], nvar: usize) -> Clipped {
    let codes = [
        outcode(tri[0].clip),
        outcode(tri[1].clip),
        outcode(tri[2].clip),
    ];
    if codes[0] | codes[1] | codes[2] == 0 {
        return Clipped::Inside;
    }
    if codes[0] & codes[1] & codes[2] != 0 {
        return Clipped::Outside;
    }
    clip_straddling(tri, codes[0] | codes[1] | codes[2], nvar)
}

/// Clips a triangle that straddles the planes in the bit set `crossed`.
#[inline(never)]
fn clip_straddling(tri: [&ClipVertex; 3], crossed: u8, nvar: usize) -> Clipped {
    let mut poly = Polygon::empty(tri[0]);
    for v in tri {
        poly.push(*v, false);
    }
    for plane in 0..6 {
        if crossed & (1 << plane) == 0 {
            continue;
        }
        poly = clip_polygon(&poly, plane, nvar);
        if poly.len < 3 {
            return Clipped::Outside;
        }
    }
    Clipped::Polygon(poly)
}

/// One Sutherland–Hodgman step: the part of `poly` inside `plane`.
fn clip_polygon(poly: &Polygon, plane: usize, nvar: usize) -> Polygon {
    let mut out = Polygon::empty(&poly.verts[0]);
    let n = poly.len;
    for i in 0..n {
        let a = &poly.verts[i];
        let b = &poly.verts[(i + 1) % n];
        let da = distances(a.clip)[plane];
        let db = distances(b.clip)[plane];
        let a_in = da >= 0.0;
        let b_in = db >= 0.0;
        let made = poly.edge_made_by_clipping(i);
        if a_in {
            // What is kept of the edge a → b is still (part of) that edge.
            out.push(*a, made);
        }
        if a_in != b_in {
            // Each plane adds at most one vertex to a convex polygon, so a
            // triangle never grows past 3 + 6.
            debug_assert!(out.len < MAX_CLIPPED);
            // Always from the inside vertex to the outside one (watertight).
            let (inside, outside, d_in, d_out) = if a_in { (a, b, da, db) } else { (b, a, db, da) };
            let new = lerp_vertex(inside, outside, d_in / (d_in - d_out), nvar);
            // Leaving the inside, the polygon runs along the plane to where
            // it comes back in: an edge clipping made. Coming back in, it
            // follows the rest of a → b.
            out.push(new, if a_in { true } else { made });
        }
    }
    out
}

/// The part of the segment a → b inside the view volume, its ends' clip
/// coordinates and first `nvar` varyings interpolated (Liang–Barsky in
/// homogeneous coordinates); `None` where nothing is inside. A point
/// (a and b the same) is kept or dropped whole.
pub(crate) fn clip_segment(
    a: &ClipVertex,
    b: &ClipVertex,
    nvar: usize,
) -> Option<(ClipVertex, ClipVertex)> {
    let (da, db) = (distances(a.clip), distances(b.clip));
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    // Inside where the distance is ≥ 0; NaN is outside, as for triangles.
    let inside = |d: f32| d >= 0.0;
    for k in 0..6 {
        let (p, q) = (da[k], db[k]);
        match (inside(p), inside(q)) {
            (false, false) => return None,
            (false, true) => t0 = t0.max(p / (p - q)),
            (true, false) => t1 = t1.min(p / (p - q)),
            (true, true) => {}
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f32| {
        if t == 0.0 {
            *a
        } else if t == 1.0 {
            *b
        } else {
            lerp_vertex(a, b, t, nvar)
        }
    };
    Some((at(t0), at(t1)))
}

/// `a + t (b − a)` for the clip coordinates and the first `nvar` varyings.
pub(crate) fn lerp_vertex(a: &ClipVertex, b: &ClipVertex, t: f32, nvar: usize) -> ClipVertex {
    let mut var = [0.0; MAX_VARYINGS];
    for ((v, a), b) in var.iter_mut().zip(&a.var).zip(&b.var).take(nvar) {
        *v = a + t * (b - a);
    }
    ClipVertex {
        clip: a.clip + t * (b.clip - a.clip),
        var,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(x: f32, y: f32, z: f32, w: f32, s: f32) -> ClipVertex {
        let mut var = [0.0; MAX_VARYINGS];
        var[0] = s;
        ClipVertex {
            clip: Vec4::new(x, y, z, w),
            var,
        }
    }

    #[test]
    fn inside_and_outside_triangles_are_not_split() {
        let a = vertex(0.0, 0.0, 0.0, 1.0, 0.0);
        let b = vertex(0.5, 0.0, 0.0, 1.0, 0.0);
        let c = vertex(0.0, 0.5, 0.0, 1.0, 0.0);
        assert!(matches!(clip_triangle([&a, &b, &c], 1), Clipped::Inside));
        let far = [2.0, 3.0, 4.0].map(|x| vertex(x, 0.0, 0.0, 1.0, 0.0));
        assert!(matches!(
            clip_triangle([&far[0], &far[1], &far[2]], 1),
            Clipped::Outside
        ));
    }

    #[test]
    fn new_vertices_lie_on_the_plane_with_interpolated_attributes() {
        // An edge from x = 0 to x = 3 (w = 1) crosses x = w at a third.
        let a = vertex(0.0, 0.0, 0.0, 1.0, 0.0);
        let b = vertex(3.0, 0.0, 0.0, 1.0, 3.0);
        let c = vertex(0.0, 0.5, 0.0, 1.0, 0.0);
        let Clipped::Polygon(p) = clip_triangle([&a, &b, &c], 1) else {
            panic!("the triangle straddles x = w");
        };
        assert_eq!(p.len, 4);
        for v in p.vertices() {
            assert!(v.clip.x <= v.clip.w + 1e-6);
            // s was x along every edge, so it still is.
            assert!((v.var[0] - v.clip.x).abs() < 1e-6);
        }
    }

    #[test]
    fn a_triangle_behind_the_eye_keeps_only_its_visible_part() {
        // One vertex behind the eye (w < 0): the near plane cuts it off.
        let a = vertex(0.0, 0.0, 0.5, 1.0, 0.0);
        let b = vertex(0.2, 0.0, 0.5, 1.0, 0.0);
        let c = vertex(0.0, 0.0, -3.0, -2.0, 1.0);
        let Clipped::Polygon(p) = clip_triangle([&a, &b, &c], 1) else {
            panic!("the triangle crosses the near plane");
        };
        assert!(
            p.vertices()
                .iter()
                .all(|v| v.clip.w > 0.0 && v.clip.z >= -v.clip.w - 1e-6)
        );
    }

    #[test]
    fn shared_edges_clip_to_identical_points() {
        let p = vertex(0.2, -0.3, 0.1, 1.0, 0.25);
        let q = vertex(2.7, 0.9, 0.3, 1.3, 0.75);
        let r1 = vertex(0.0, 0.8, 0.0, 1.0, 0.0);
        let r2 = vertex(0.5, -0.9, 0.0, 1.0, 0.0);
        let points = |tri: [&ClipVertex; 3]| match clip_triangle(tri, 1) {
            Clipped::Polygon(poly) => poly.vertices().iter().map(|v| v.clip).collect::<Vec<_>>(),
            _ => panic!("both triangles straddle x = w"),
        };
        let first = points([&p, &q, &r1]);
        let second = points([&q, &p, &r2]);
        // Besides P itself, exactly one point is in both: where PQ meets x = w.
        let shared: Vec<_> = first
            .iter()
            .filter(|c| **c != p.clip && second.contains(c))
            .collect();
        assert_eq!(shared.len(), 1, "{first:?} {second:?}");
    }

    /// Whether `p` lies on the line through `a` and `b` (in 4D).
    fn on_line(p: Vec4, a: Vec4, b: Vec4) -> bool {
        let d = b - a;
        let t = (p - a).dot(d) / d.dot(d);
        (a + t * d - p).length() < 1e-4
    }

    #[test]
    fn edges_made_by_clipping_lie_on_a_plane_and_the_others_on_the_triangle() {
        let triangles = [
            // Across x = w only.
            [(0.0, 0.0), (3.0, 0.0), (0.0, 0.5)],
            // Across a corner (x = w and y = w) and x = −w.
            [(-2.0, -0.5), (2.5, 2.5), (0.3, -0.6)],
            // Around the whole view volume: four planes cut it.
            [(-4.0, -4.0), (6.0, -4.0), (-4.0, 6.0)],
        ];
        for corners in triangles {
            let [a, b, c] = corners.map(|(x, y)| vertex(x, y, 0.0, 1.0, 0.0));
            let Clipped::Polygon(poly) = clip_triangle([&a, &b, &c], 0) else {
                panic!("{corners:?} straddles the view volume");
            };
            let vs = poly.vertices();
            let mut made = 0;
            for i in 0..vs.len() {
                let (p, q) = (vs[i].clip, vs[(i + 1) % vs.len()].clip);
                if poly.edge_made_by_clipping(i) {
                    made += 1;
                    let on_plane = (0..6)
                        .any(|k| distances(p)[k].abs() < 1e-5 && distances(q)[k].abs() < 1e-5);
                    assert!(on_plane, "{corners:?}: edge {i} {p} → {q} is on no plane");
                } else {
                    let edges = [(a.clip, b.clip), (b.clip, c.clip), (c.clip, a.clip)];
                    let on_edge = edges
                        .iter()
                        .any(|&(e0, e1)| on_line(p, e0, e1) && on_line(q, e0, e1));
                    assert!(on_edge, "{corners:?}: edge {i} {p} → {q} is on no edge");
                }
            }
            assert!(made >= 1, "{corners:?}: clipping made no edge");
        }
    }

    #[test]
    fn segments_are_cut_at_the_planes_with_their_varyings() {
        // From inside (s = 0) to beyond x = w (s = 3 at x = 3): cut at x = 1,
        // a third of the way, s = 1 there.
        let a = vertex(0.0, 0.2, 0.0, 1.0, 0.0);
        let b = vertex(3.0, 0.2, 0.0, 1.0, 3.0);
        let (p, q) = clip_segment(&a, &b, 1).expect("half inside");
        assert_eq!(p.clip, a.clip);
        assert!((q.clip.x - 1.0).abs() < 1e-6 && (q.var[0] - 1.0).abs() < 1e-6);
        // Both ends beyond one plane: nothing; a point inside is kept whole.
        let c = vertex(2.0, 0.0, 0.0, 1.0, 0.0);
        assert!(clip_segment(&b, &c, 1).is_none());
        let (p, q) = clip_segment(&a, &a, 1).unwrap();
        assert_eq!((p.clip, q.clip), (a.clip, a.clip));
        // Through the view volume from corner to corner: both ends cut.
        let (d, e) = (
            vertex(-4.0, -4.0, 0.0, 1.0, 0.0),
            vertex(4.0, 4.0, 0.0, 1.0, 8.0),
        );
        let (p, q) = clip_segment(&d, &e, 1).unwrap();
        assert!((p.clip.x + 1.0).abs() < 1e-6 && (q.clip.x - 1.0).abs() < 1e-6);
        assert!((p.var[0] - 3.0).abs() < 1e-5 && (q.var[0] - 5.0).abs() < 1e-5);
    }
}

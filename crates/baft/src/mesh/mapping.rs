//! Texture coordinates for any mesh (digest §9, "sphere-like objects").
//!
//! Each mapping puts a simple *intermediate surface* around the object — a
//! cylinder, a sphere, a box or a plane — whose own parametrization gives
//! (s, t), and a *method* decides which point of that surface belongs to
//! mesh vertex V:
//!
//! * **centroid**: the point where the line from the object's centroid C
//!   through V meets the surface;
//! * **normal**: where the ray from V along its normal meets it;
//! * **surface normal**: the point P of the surface whose own normal, followed
//!   inwards, reaches V — for the cylinder the point straight out from the
//!   axis at V's height, for the sphere the same point as the centroid method.
//!
//! The virtual cylinder has its axis through C along the chosen axis, the
//! radius of the farthest vertex and the height of the object; the sphere is
//! centred on C with the radius of the farthest vertex. Longitude runs as on
//! the built-in shapes: about z from +x towards +y (the lecture's
//! cylinder), about y from −z through −x, +z, +x (the y-up sphere), about x
//! from +y towards +z.
//!
//! The mapping gives every face corner its own coordinates, then mends the
//! **seam**: a face whose corners' s spans more than ½ straddles the
//! wrap-around, and its small s values are moved up by 1 so the face reads
//! the texture across s = 1 (with REPEAT) instead of back across all of it.
//! A corner on the axis, where longitude is undefined, takes the mean s of
//! its face's other corners.

use glam::{Vec2, Vec3};

use super::shapes::CubeFace;
use super::{Group, Mesh};

named_enum! {
    /// The intermediate surface.
    Surface {
        Cylindrical = "cylindrical",
        Spherical = "spherical",
        /// Six planar projections, one per face of a box around the object,
        /// each face its own group (and texture).
        Box = "box",
        Planar = "planar",
    }
}

named_enum! {
    /// How a vertex finds its point on the intermediate surface.
    Method { Centroid = "centroid", Normal = "normal", SurfaceNormal = "surface_normal" }
}

named_enum! {
    /// An axis of object space.
    Axis { X = "x", Y = "y", Z = "z" }
}

impl Axis {
    /// The axis and the two directions longitude is measured in: θ =
    /// atan2(d·e2, d·e1).
    fn frame(self) -> (Vec3, Vec3, Vec3) {
        match self {
            Axis::Z => (Vec3::Z, Vec3::X, Vec3::Y),
            Axis::Y => (Vec3::Y, Vec3::NEG_Z, Vec3::NEG_X),
            Axis::X => (Vec3::X, Vec3::Y, Vec3::Z),
        }
    }
}

/// A mapping: the surface, the method, the axis, and the centre (the
/// centroid unless given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    pub surface: Surface,
    pub method: Method,
    pub axis: Axis,
    pub center: Option<Vec3>,
}

impl Mapping {
    pub fn new(surface: Surface) -> Self {
        Mapping {
            surface,
            method: Method::Centroid,
            axis: Axis::Y,
            center: None,
        }
    }
}

/// Longitude in [0, 1) and height along the axis of `d` (relative to C).
fn around(d: Vec3, frame: (Vec3, Vec3, Vec3)) -> (Option<f32>, f32) {
    let (axis, e1, e2) = frame;
    let (x, y) = (d.dot(e1), d.dot(e2));
    let s = if x * x + y * y > 1e-12 * d.length_squared().max(1e-30) {
        Some(y.atan2(x).rem_euclid(std::f32::consts::TAU) / std::f32::consts::TAU)
    } else {
        None
    };
    (s, d.dot(axis))
}

/// The far intersection of the ray `d + λ·n` (λ ≥ 0) with the quadric
/// `|P(d + λn)|² = r²` where `P` keeps the components `keep` selects.
fn exit(d: Vec3, n: Vec3, r: f32, keep: impl Fn(Vec3) -> Vec3) -> Option<Vec3> {
    let (p, q) = (keep(d), keep(n));
    let a = q.dot(q);
    if a < 1e-12 {
        return None;
    }
    let b = 2.0 * p.dot(q);
    let c = p.dot(p) - r * r;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let lambda = (-b + disc.sqrt()) / (2.0 * a);
    (lambda >= 0.0).then_some(d + lambda * n)
}

/// Replaces `mesh`'s texture coordinates with `mapping`'s (per corner).
pub fn apply(mesh: &mut Mesh, mapping: &Mapping) {
    if mapping.surface == Surface::Box {
        return apply_box(mesh);
    }
    let c = mapping.center.unwrap_or_else(|| mesh.centroid());
    let frame = mapping.axis.frame();
    let (axis, _, _) = frame;
    let radial = |d: Vec3| d - axis * d.dot(axis);
    let (lo, hi) = mesh.bounds();
    let heights = {
        let corners = [lo, hi].map(|p| (p - c).dot(axis));
        (corners[0].min(corners[1]), corners[0].max(corners[1]))
    };
    let span = (heights.1 - heights.0).max(1e-12);
    let radius = mesh
        .positions
        .iter()
        .map(|p| match mapping.surface {
            Surface::Cylindrical => radial(*p - c).length(),
            _ => (*p - c).length(),
        })
        .fold(0.0f32, f32::max)
        .max(1e-12);
    let mut texcoords = Vec::new();
    let faces = std::mem::take(&mut mesh.faces);
    let mut mapped = Vec::with_capacity(faces.len());
    for mut face in faces {
        let face_normal = face.normal.map(|n| mesh.normals[n as usize]);
        let mut st: Vec<(Option<f32>, f32)> = face
            .corners
            .iter()
            .map(|corner| {
                let d = mesh.positions[corner.position as usize] - c;
                let n = corner
                    .normal
                    .map(|n| mesh.normals[n as usize])
                    .or(face_normal)
                    .unwrap_or(Vec3::ZERO);
                match mapping.surface {
                    Surface::Cylindrical => {
                        let hit = match mapping.method {
                            Method::Centroid => {
                                let rho = radial(d).length();
                                (rho > 1e-12).then(|| d * (radius / rho))
                            }
                            Method::Normal => exit(d, n, radius, radial),
                            Method::SurfaceNormal => None,
                        }
                        .unwrap_or(d);
                        let (s, h) = around(hit, frame);
                        (s, ((h - heights.0) / span).clamp(0.0, 1.0))
                    }
                    Surface::Spherical => {
                        let hit = match mapping.method {
                            Method::Normal => exit(d, n, radius, |v| v).unwrap_or(d),
                            _ => d,
                        };
                        let (s, h) = around(hit, frame);
                        let len = hit.length().max(1e-30);
                        let lat = (h / len).clamp(-1.0, 1.0).asin();
                        (s, lat / std::f32::consts::PI + 0.5)
                    }
                    Surface::Planar => {
                        let (u, v) = planar_axes(mapping.axis);
                        let p = d + c;
                        (Some(ratio(p.dot(u), lo, hi, u)), ratio(p.dot(v), lo, hi, v))
                    }
                    Surface::Box => unreachable!("handled above"),
                }
            })
            .collect();
        if mapping.surface != Surface::Planar {
            mend_seam(&mut st);
        }
        for (corner, (s, t)) in face.corners.iter_mut().zip(st) {
            corner.texcoord = Some(texcoords.len() as u32);
            texcoords.push(Vec2::new(s.unwrap_or(0.0), t));
        }
        mapped.push(face);
    }
    mesh.faces = mapped;
    mesh.texcoords = texcoords;
}

/// Moves the small s of a face straddling the seam up by 1, and gives
/// corners without a longitude the mean of the others'.
fn mend_seam(st: &mut [(Option<f32>, f32)]) {
    let known: Vec<f32> = st.iter().filter_map(|(s, _)| *s).collect();
    if known.is_empty() {
        return;
    }
    let (min, max) = known
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), &s| (a.min(s), b.max(s)));
    if max - min > 0.5 {
        for (s, _) in st.iter_mut() {
            if let Some(v) = s
                && *v < 0.5
            {
                *v += 1.0;
            }
        }
    }
    let known: Vec<f32> = st.iter().filter_map(|(s, _)| *s).collect();
    let mean = known.iter().sum::<f32>() / known.len() as f32;
    for (s, _) in st.iter_mut() {
        s.get_or_insert(mean);
    }
}

/// The in-plane directions (u, v) of a planar projection along `axis`, as
/// the box faces seen from outside: along z, (x, y); along y, (x, −z);
/// along x, (−z, y).
fn planar_axes(axis: Axis) -> (Vec3, Vec3) {
    match axis {
        Axis::Z => (Vec3::X, Vec3::Y),
        Axis::Y => (Vec3::X, Vec3::NEG_Z),
        Axis::X => (Vec3::NEG_Z, Vec3::Y),
    }
}

/// Where `value` (a coordinate along direction `dir`) lies between the
/// bounding box's extremes along `dir`: 0 at one side, 1 at the other.
fn ratio(value: f32, lo: Vec3, hi: Vec3, dir: Vec3) -> f32 {
    let (a, b) = (lo.dot(dir), hi.dot(dir));
    let (min, max) = (a.min(b), a.max(b));
    if max - min < 1e-12 {
        0.5
    } else {
        (value - min) / (max - min)
    }
}

/// The face of a box around the object each mesh face looks through.
fn box_face(n: Vec3) -> CubeFace {
    let a = n.abs();
    if a.x >= a.y && a.x >= a.z {
        if n.x >= 0.0 {
            CubeFace::Right
        } else {
            CubeFace::Left
        }
    } else if a.y >= a.z {
        if n.y >= 0.0 {
            CubeFace::Top
        } else {
            CubeFace::Bottom
        }
    } else if n.z >= 0.0 {
        CubeFace::Front
    } else {
        CubeFace::Back
    }
}

/// The (u, v) of a box face, upright seen from outside (SCENES.md's box).
fn box_axes(face: CubeFace) -> (Vec3, Vec3) {
    match face {
        CubeFace::Right => (Vec3::NEG_Z, Vec3::Y),
        CubeFace::Left => (Vec3::Z, Vec3::Y),
        CubeFace::Top => (Vec3::X, Vec3::NEG_Z),
        CubeFace::Bottom => (Vec3::X, Vec3::Z),
        CubeFace::Front => (Vec3::X, Vec3::Y),
        CubeFace::Back => (Vec3::NEG_X, Vec3::Y),
    }
}

/// The virtual box with six textures: every face is projected onto the box
/// face its normal points to and moved to that face's group.
fn apply_box(mesh: &mut Mesh) {
    let (lo, hi) = mesh.bounds();
    let mut texcoords = Vec::new();
    let normals: Vec<Vec3> = mesh.faces.iter().map(|f| mesh.face_normal(f)).collect();
    for (face, n) in mesh.faces.iter_mut().zip(normals) {
        let which = box_face(n);
        let (u, v) = box_axes(which);
        face.group = CubeFace::ALL
            .iter()
            .position(|f| *f == which)
            .expect("a face") as u32;
        for corner in &mut face.corners {
            let p = mesh.positions[corner.position as usize];
            corner.texcoord = Some(texcoords.len() as u32);
            texcoords.push(Vec2::new(
                ratio(p.dot(u), lo, hi, u),
                ratio(p.dot(v), lo, hi, v),
            ));
        }
    }
    mesh.texcoords = texcoords;
    mesh.groups = CubeFace::ALL
        .iter()
        .map(|f| Group::named(f.name()))
        .collect();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{self, Cylinder, Sphere};
    use std::f64::consts::TAU;

    fn corner_st(m: &Mesh) -> Vec<(Vec3, Vec2)> {
        m.faces
            .iter()
            .flat_map(|f| f.corners.iter())
            .map(|c| {
                (
                    m.positions[c.position as usize],
                    m.texcoords[c.texcoord.unwrap() as usize],
                )
            })
            .collect()
    }

    #[test]
    fn cylindrical_mapping_of_a_cylinder_is_its_own_mapping() {
        // The lecture's cylinder about z, from θ = 0: every method agrees with
        // the shape's own (s, t) = (θ/2π, (z − za)/(zb − za)), up to the seam.
        let original = shapes::cylinder(&Cylinder {
            slices: 16,
            ..Cylinder::default()
        })
        .unwrap();
        for method in Method::ALL {
            let mut m = original.clone();
            apply(
                &mut m,
                &Mapping {
                    method: *method,
                    axis: Axis::Z,
                    ..Mapping::new(Surface::Cylindrical)
                },
            );
            for (f, g) in original.faces.iter().zip(&m.faces) {
                for (a, b) in f.corners.iter().zip(&g.corners) {
                    let want = original.texcoords[a.texcoord.unwrap() as usize];
                    let got = m.texcoords[b.texcoord.unwrap() as usize];
                    let ds = (want.x - got.x).rem_euclid(1.0);
                    assert!(
                        !(1e-5..=1.0 - 1e-5).contains(&ds),
                        "{method:?}: {want} vs {got}"
                    );
                    assert!((want.y - got.y).abs() < 1e-5, "{method:?}: {want} vs {got}");
                }
            }
        }
    }

    #[test]
    fn spherical_mapping_of_a_sphere_matches_its_longitude_and_latitude() {
        let original = shapes::sphere(&Sphere {
            slices: 24,
            stacks: 12,
            ..Sphere::default()
        })
        .unwrap();
        let mut m = original.clone();
        apply(&mut m, &Mapping::new(Surface::Spherical));
        for ((_, want), (p, got)) in corner_st(&original).iter().zip(corner_st(&m)) {
            if p.x.abs() + p.z.abs() < 1e-4 {
                continue; // a pole: longitude is the face's mean
            }
            let ds = (want.x - got.x).rem_euclid(1.0);
            assert!(!(1e-4..=1.0 - 1e-4).contains(&ds), "{want} vs {got} at {p}");
            assert!((want.y - got.y).abs() < 1e-4, "{want} vs {got} at {p}");
        }
    }

    #[test]
    fn methods_differ_on_a_shape_that_is_not_the_surface() {
        // An ellipsoid: its normals are not radial, so the centroid ray, the
        // normal ray and the cylinder's own normal meet the cylinder at
        // different places.
        let mut cube = shapes::sphere(&Sphere {
            slices: 16,
            stacks: 8,
            ..Sphere::default()
        })
        .unwrap();
        for p in &mut cube.positions {
            *p *= Vec3::new(1.0, 0.5, 1.0);
        }
        cube.compute_normals(crate::mesh::Normals::Smooth { crease: 90.0 });
        let run = |method| {
            let mut m = cube.clone();
            apply(
                &mut m,
                &Mapping {
                    method,
                    ..Mapping::new(Surface::Cylindrical)
                },
            );
            m.texcoords
        };
        assert_ne!(run(Method::Centroid), run(Method::Normal));
        assert_ne!(run(Method::Centroid), run(Method::SurfaceNormal));
        // Surface normal: t is the vertex's own height, 0 at the bottom.
        let t = run(Method::SurfaceNormal);
        let m = {
            let mut m = cube.clone();
            apply(
                &mut m,
                &Mapping {
                    method: Method::SurfaceNormal,
                    ..Mapping::new(Surface::Cylindrical)
                },
            );
            m
        };
        for (p, st) in corner_st(&m) {
            assert!((st.y - (p.y + 0.5)).abs() < 1e-5, "{p} {st}");
        }
        assert!(!t.is_empty());
    }

    #[test]
    fn mapped_faces_never_span_the_seam() {
        for surface in [Surface::Cylindrical, Surface::Spherical] {
            let mut m = shapes::torus(2.0, 0.7, 20, 10).unwrap();
            apply(
                &mut m,
                &Mapping {
                    axis: Axis::Z,
                    ..Mapping::new(surface)
                },
            );
            for f in &m.faces {
                let s: Vec<f32> = f
                    .corners
                    .iter()
                    .map(|c| m.texcoords[c.texcoord.unwrap() as usize].x)
                    .collect();
                let span = s.iter().cloned().fold(f32::MIN, f32::max)
                    - s.iter().cloned().fold(f32::MAX, f32::min);
                assert!(span <= 0.5, "{surface:?}: {s:?}");
            }
        }
        let _ = TAU;
    }

    #[test]
    fn box_and_planar_mappings_project_onto_the_bounding_box() {
        let mut m = shapes::sphere(&Sphere::default()).unwrap();
        apply(&mut m, &Mapping::new(Surface::Box));
        assert_eq!(m.groups.len(), 6);
        assert!(
            m.texcoords
                .iter()
                .all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y))
        );
        // The +z face sees x to the right and y up.
        let front = CubeFace::ALL
            .iter()
            .position(|f| *f == CubeFace::Front)
            .unwrap() as u32;
        for f in m.faces.iter().filter(|f| f.group == front) {
            for c in &f.corners {
                let p = m.positions[c.position as usize];
                let t = m.texcoords[c.texcoord.unwrap() as usize];
                assert!(
                    (t.x - (p.x + 1.0) / 2.0).abs() < 1e-5
                        && (t.y - (p.y + 1.0) / 2.0).abs() < 1e-5
                );
            }
        }
        let mut m = shapes::box_mesh(Vec3::new(2.0, 1.0, 1.0));
        apply(
            &mut m,
            &Mapping {
                axis: Axis::Z,
                ..Mapping::new(Surface::Planar)
            },
        );
        for (p, t) in corner_st(&m) {
            assert!(
                (t.x - (p.x + 2.0) / 4.0).abs() < 1e-6 && (t.y - (p.y + 1.0) / 2.0).abs() < 1e-6
            );
        }
    }
}

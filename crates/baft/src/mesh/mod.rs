//! Meshes as the lecture defines them (digest §3): a list of vertex
//! positions, a list of normals, a list of texture coordinates, and faces
//! whose corners index into the lists.
//!
//! The lecture's two ways of texturing a mesh both fit this one structure:
//!
//! * **method 1**, flat faces each with its own texture: a [`Face`] has a
//!   normal index of its own (`Face::normal`) and belongs to a [`Group`]
//!   whose material names the face's texture;
//! * **method 2**, a smooth object with one texture over all or part of it:
//!   every corner has its own normal and texture-coordinate indices, and the
//!   faces share one group.
//!
//! Meshes come from the built-in [`shapes`], from OBJ files ([`obj`]) and
//! glTF files ([`gltf`]); [`mapping`] computes texture coordinates for any
//! of them. [`Mesh::vertices`] turns a group into the triangles the pipeline
//! draws.

pub mod gltf;
pub mod mapping;
pub mod obj;
pub mod shapes;

use std::path::PathBuf;

use glam::{Vec2, Vec3, Vec4};

use crate::pipeline::Vertex;
use crate::texture::SamplerParams;

/// One corner of a face: indices into the mesh's lists.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Corner {
    pub position: u32,
    /// Method 2: a normal per corner (smooth shading).
    pub normal: Option<u32>,
    pub texcoord: Option<u32>,
}

/// A convex polygon of three or more corners.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    pub corners: Vec<Corner>,
    /// Method 1: one normal for the whole face, used by corners without one.
    pub normal: Option<u32>,
    /// Index into [`Mesh::groups`].
    pub group: u32,
}

/// Where a texture's image comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ImageSource {
    File(PathBuf),
    /// Already decoded (a glTF image inside a buffer or a data URI), rows
    /// top first as stored.
    Decoded {
        name: String,
        width: u32,
        height: u32,
        rgba: Vec<u8>,
        format: crate::texture::Format,
    },
}

/// A material that came with a mesh (an MTL material, a glTF material).
#[derive(Clone, Debug, PartialEq)]
pub struct MeshMaterial {
    pub name: String,
    pub ambient: Option<Vec4>,
    pub diffuse: Option<Vec4>,
    pub specular: Option<Vec4>,
    pub emission: Option<Vec4>,
    pub shininess: Option<f32>,
    /// The diffuse texture (`map_Kd`, `baseColorTexture`), to MODULATE.
    pub texture: Option<ImageSource>,
    /// How the file says to sample it (glTF samplers); `None` is baft's
    /// default for meshes, trilinear with REPEAT.
    pub sampler: Option<SamplerParams>,
}

impl MeshMaterial {
    pub fn named(name: impl Into<String>) -> Self {
        MeshMaterial {
            name: name.into(),
            ambient: None,
            diffuse: None,
            specular: None,
            emission: None,
            shininess: None,
            texture: None,
            sampler: None,
        }
    }
}

/// A set of faces drawn with one material and texture.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    pub name: String,
    pub material: Option<MeshMaterial>,
}

impl Group {
    pub fn named(name: impl Into<String>) -> Self {
        Group {
            name: name.into(),
            material: None,
        }
    }
}

/// A polygon mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub texcoords: Vec<Vec2>,
    pub faces: Vec<Face>,
    pub groups: Vec<Group>,
}

/// How to compute normals for a mesh that has none (or to replace its own).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Normals {
    /// One normal per face (method 1).
    Flat,
    /// Per corner, the average of the normals of the faces around its
    /// position whose direction is within `crease` degrees of this face's,
    /// so edges sharper than `crease` stay sharp (method 2).
    Smooth { crease: f32 },
}

/// What is wrong with a mesh.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum MeshError {
    #[error("face {face} has {corners} corners; a face needs at least 3")]
    TooFewCorners { face: usize, corners: usize },
    #[error("face {face} refers to {what} {index}, but the mesh has {len}")]
    OutOfRange {
        face: usize,
        what: &'static str,
        index: u32,
        len: usize,
    },
    #[error("face {face} is in group {group}, but the mesh has {len} groups")]
    NoGroup { face: usize, group: u32, len: usize },
    #[error("{what} {index} is not a finite number")]
    NotFinite { what: &'static str, index: usize },
}

impl Mesh {
    /// Checks every index and value, so drawing cannot go out of bounds.
    pub fn validate(&self) -> Result<(), MeshError> {
        for (what, values) in [("position", &self.positions), ("normal", &self.normals)] {
            if let Some(index) = values.iter().position(|v| !v.is_finite()) {
                return Err(MeshError::NotFinite { what, index });
            }
        }
        if let Some(index) = self.texcoords.iter().position(|v| !v.is_finite()) {
            return Err(MeshError::NotFinite {
                what: "texture coordinate",
                index,
            });
        }
        for (face, f) in self.faces.iter().enumerate() {
            if f.corners.len() < 3 {
                return Err(MeshError::TooFewCorners {
                    face,
                    corners: f.corners.len(),
                });
            }
            if f.group as usize >= self.groups.len() {
                return Err(MeshError::NoGroup {
                    face,
                    group: f.group,
                    len: self.groups.len(),
                });
            }
            let check = |what, index: u32, len: usize| {
                if index as usize >= len {
                    Err(MeshError::OutOfRange {
                        face,
                        what,
                        index,
                        len,
                    })
                } else {
                    Ok(())
                }
            };
            if let Some(n) = f.normal {
                check("normal", n, self.normals.len())?;
            }
            for c in &f.corners {
                check("position", c.position, self.positions.len())?;
                if let Some(n) = c.normal {
                    check("normal", n, self.normals.len())?;
                }
                if let Some(t) = c.texcoord {
                    check("texture coordinate", t, self.texcoords.len())?;
                }
            }
        }
        Ok(())
    }

    /// Whether every corner has a normal (its own or its face's).
    pub fn has_normals(&self) -> bool {
        self.faces
            .iter()
            .all(|f| f.normal.is_some() || f.corners.iter().all(|c| c.normal.is_some()))
    }

    /// Whether every corner has texture coordinates.
    pub fn has_texcoords(&self) -> bool {
        self.faces
            .iter()
            .all(|f| f.corners.iter().all(|c| c.texcoord.is_some()))
    }

    /// A face's normal by Newell's method (Hill §6.2): robust for any planar
    /// polygon, and exact for triangles. Zero for a degenerate face.
    pub fn face_normal(&self, face: &Face) -> Vec3 {
        let n = face.corners.len();
        let mut sum = Vec3::ZERO;
        for i in 0..n {
            let a = self.positions[face.corners[i].position as usize];
            let b = self.positions[face.corners[(i + 1) % n].position as usize];
            sum += Vec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        sum.normalize_or_zero()
    }

    /// Replaces the mesh's normals with computed ones.
    pub fn compute_normals(&mut self, mode: Normals) {
        let face_normals: Vec<Vec3> = self.faces.iter().map(|f| self.face_normal(f)).collect();
        self.normals.clear();
        match mode {
            Normals::Flat => {
                for (f, n) in self.faces.iter_mut().zip(&face_normals) {
                    f.normal = Some(self.normals.len() as u32);
                    self.normals.push(*n);
                    for c in &mut f.corners {
                        c.normal = None;
                    }
                }
            }
            Normals::Smooth { crease } => {
                // The faces around each position.
                let mut around: Vec<Vec<u32>> = vec![Vec::new(); self.positions.len()];
                for (i, f) in self.faces.iter().enumerate() {
                    for c in &f.corners {
                        around[c.position as usize].push(i as u32);
                    }
                }
                let cos_crease = crease.to_radians().cos();
                for (i, f) in self.faces.iter_mut().enumerate() {
                    f.normal = None;
                    let own = face_normals[i];
                    for c in &mut f.corners {
                        let mut sum = Vec3::ZERO;
                        for &j in &around[c.position as usize] {
                            let other = face_normals[j as usize];
                            if j as usize == i || own.dot(other) >= cos_crease {
                                sum += other;
                            }
                        }
                        let n = if sum == Vec3::ZERO {
                            own
                        } else {
                            sum.normalize_or_zero()
                        };
                        c.normal = Some(self.normals.len() as u32);
                        self.normals.push(n);
                    }
                }
            }
        }
    }

    /// The faces of group `group` as independent triangles for the pipeline
    /// (each polygon fanned from its first corner), with their normals and
    /// texture coordinates; corners without texture coordinates get (0, 0).
    pub fn vertices(&self, group: u32) -> Vec<Vertex> {
        let mut out = Vec::new();
        for f in self.faces.iter().filter(|f| f.group == group) {
            let face_normal = f.normal.map(|n| self.normals[n as usize]);
            let vertex = |c: &Corner| {
                let p = self.positions[c.position as usize];
                let n = c
                    .normal
                    .map(|n| self.normals[n as usize])
                    .or(face_normal)
                    .unwrap_or(Vec3::Z);
                let t = c
                    .texcoord
                    .map_or(Vec2::ZERO, |t| self.texcoords[t as usize]);
                Vertex::new(p.x, p.y, p.z).normal(n).tex(t.x, t.y)
            };
            for i in 1..f.corners.len() - 1 {
                out.push(vertex(&f.corners[0]));
                out.push(vertex(&f.corners[i]));
                out.push(vertex(&f.corners[i + 1]));
            }
        }
        out
    }

    /// The centroid of the surface (the lecture's C for centroid mappings):
    /// the area-weighted mean of the faces' triangles' centroids. The mean
    /// of the vertex positions would be pulled towards wherever the
    /// tessellation is dense — a sphere's poles, a doubled seam. Falls back
    /// to the vertex mean for a mesh of zero area.
    pub fn centroid(&self) -> Vec3 {
        let mut sum = glam::DVec3::ZERO;
        let mut area = 0.0f64;
        for f in &self.faces {
            let p = |k: usize| self.positions[f.corners[k].position as usize].as_dvec3();
            for i in 1..f.corners.len() - 1 {
                let (a, b, c) = (p(0), p(i), p(i + 1));
                let w = (b - a).cross(c - a).length();
                sum += w * (a + b + c) / 3.0;
                area += w;
            }
        }
        if area > 0.0 {
            return (sum / area).as_vec3();
        }
        if self.positions.is_empty() {
            return Vec3::ZERO;
        }
        self.positions.iter().sum::<Vec3>() / self.positions.len() as f32
    }

    /// The bounding box (min, max) of the positions.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        self.positions.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        )
    }

    /// Appends `other`'s lists, faces and groups to this mesh.
    pub fn append(&mut self, other: Mesh) {
        let (p, n, t, g) = (
            self.positions.len() as u32,
            self.normals.len() as u32,
            self.texcoords.len() as u32,
            self.groups.len() as u32,
        );
        self.positions.extend(other.positions);
        self.normals.extend(other.normals);
        self.texcoords.extend(other.texcoords);
        self.groups.extend(other.groups);
        self.faces.extend(other.faces.into_iter().map(|mut f| {
            f.group += g;
            f.normal = f.normal.map(|x| x + n);
            for c in &mut f.corners {
                c.position += p;
                c.normal = c.normal.map(|x| x + n);
                c.texcoord = c.texcoord.map(|x| x + t);
            }
            f
        }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two triangles of a unit square folded by 90° along the diagonal x = y.
    fn folded() -> Mesh {
        Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 0.0, 1.0),
            ],
            faces: vec![
                face(&[0, 1, 2]),
                Face {
                    corners: [0, 2, 3].map(corner).to_vec(),
                    normal: None,
                    group: 0,
                },
            ],
            groups: vec![Group::named("all")],
            ..Mesh::default()
        }
    }

    fn corner(p: u32) -> Corner {
        Corner {
            position: p,
            normal: None,
            texcoord: None,
        }
    }

    fn face(p: &[u32]) -> Face {
        Face {
            corners: p.iter().map(|&i| corner(i)).collect(),
            normal: None,
            group: 0,
        }
    }

    #[test]
    fn newell_normals_follow_the_winding() {
        let m = folded();
        assert!(m.face_normal(&m.faces[0]).abs_diff_eq(Vec3::Z, 1e-6));
        let n = m.face_normal(&m.faces[1]);
        assert!(
            n.abs_diff_eq(Vec3::new(1.0, -1.0, 0.0).normalize(), 1e-6),
            "{n}"
        );
    }

    #[test]
    fn smooth_normals_respect_the_crease_angle() {
        let mut sharp = folded();
        sharp.compute_normals(Normals::Smooth { crease: 60.0 });
        let v = sharp.vertices(0);
        assert!(
            v[0].normal.abs_diff_eq(Vec3::Z, 1e-6),
            "90° > 60°: stays sharp"
        );
        let mut soft = folded();
        soft.compute_normals(Normals::Smooth { crease: 100.0 });
        let v = soft.vertices(0);
        let mean = (Vec3::Z + Vec3::new(1.0, -1.0, 0.0).normalize()).normalize();
        assert!(
            v[0].normal.abs_diff_eq(mean, 1e-6),
            "shared corner averaged"
        );
        assert!(
            v[1].normal.abs_diff_eq(Vec3::Z, 1e-6),
            "corner of one face only"
        );
        let mut flat = folded();
        flat.compute_normals(Normals::Flat);
        assert_eq!(flat.normals.len(), 2);
        assert!(flat.has_normals());
    }

    #[test]
    fn polygons_fan_into_triangles_and_bad_indices_are_caught() {
        let mut m = folded();
        m.positions.push(Vec3::new(0.0, 1.0, 0.0));
        m.faces = vec![face(&[0, 1, 2, 4])];
        assert_eq!(m.vertices(0).len(), 6);
        assert!(m.validate().is_ok());
        m.faces[0].corners[1].position = 9;
        assert!(matches!(
            m.validate(),
            Err(MeshError::OutOfRange { index: 9, .. })
        ));
        m.faces = vec![face(&[0, 1])];
        assert!(matches!(m.validate(), Err(MeshError::TooFewCorners { .. })));
    }
}

//! Wavefront OBJ meshes with their MTL materials, read by `tobj`.
//!
//! The file's own lists and per-corner indices are kept as they are (the
//! lecture's mesh: positions, normals and texture coordinates indexed
//! separately); polygons stay polygons until drawing. OBJ's texture
//! coordinate v = 0 is the bottom of the image, which is baft's t = 0, so
//! coordinates are used unchanged. Every material becomes a group; its
//! `map_Kd` is the group's texture (path relative to the MTL file).
//!
//! `tobj` reports what is wrong but not where, so on an error the file is
//! scanned again for the first line with that fault, to name its line.

use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3, Vec4};

use super::{Corner, Face, Group, ImageSource, Mesh, MeshMaterial};
use crate::error::{Error, Result};

fn error(path: &Path, line: Option<usize>, message: impl Into<String>) -> Error {
    Error::Mesh {
        path: path.to_path_buf(),
        at: line.map(|l| format!("line {l}")),
        message: message.into(),
    }
}

/// Loads an OBJ file and the materials of its `mtllib` files.
pub fn load(path: &Path) -> Result<Mesh> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let options = tobj::LoadOptions {
        triangulate: false,
        single_index: false,
        ..tobj::LoadOptions::default()
    };
    let (models, materials) = tobj::load_obj(path, &options).map_err(|e| {
        let line = locate(&text, &e);
        error(path, line, format!("{e}"))
    })?;
    let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let materials = match materials {
        Ok(m) => m,
        Err(e) => {
            let (line, name) = mtllib_line(&text).unwrap_or((None, String::new()));
            return Err(error(
                path,
                line,
                format!("cannot read its material library {name}: {e}"),
            ));
        }
    };
    let mtl = mtllib_line(&text).map(|(_, name)| dir.join(name));
    let mut groups: Vec<Group> = materials
        .iter()
        .map(|m| material(m, mtl.as_deref(), &dir))
        .collect::<Result<_>>()?;
    let default_group = groups.len() as u32;
    groups.push(Group::named("default"));

    let mut mesh = Mesh {
        groups,
        ..Mesh::default()
    };
    for model in &models {
        let m = &model.mesh;
        let (p0, n0, t0) = (
            mesh.positions.len() as u32,
            mesh.normals.len() as u32,
            mesh.texcoords.len() as u32,
        );
        mesh.positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|v| Vec3::new(v[0], v[1], v[2])),
        );
        mesh.normals.extend(
            m.normals
                .chunks_exact(3)
                .map(|v| Vec3::new(v[0], v[1], v[2])),
        );
        mesh.texcoords
            .extend(m.texcoords.chunks_exact(2).map(|v| Vec2::new(v[0], v[1])));
        let group = m
            .material_id
            .filter(|&id| id < materials.len())
            .map_or(default_group, |id| id as u32);
        let arities: Vec<usize> = if m.face_arities.is_empty() {
            vec![3; m.indices.len() / 3]
        } else {
            m.face_arities.iter().map(|&a| a as usize).collect()
        };
        let mut at = 0;
        for arity in arities {
            let corners = (at..at + arity)
                .map(|k| Corner {
                    position: p0 + m.indices[k],
                    normal: m.normal_indices.get(k).map(|&i| n0 + i),
                    texcoord: m.texcoord_indices.get(k).map(|&i| t0 + i),
                })
                .collect();
            mesh.faces.push(Face {
                corners,
                normal: None,
                group,
            });
            at += arity;
        }
    }
    // Keep only groups that have faces, so a scene sees the file's materials.
    if !mesh.faces.iter().any(|f| f.group == default_group) {
        mesh.groups.pop();
    }
    mesh.validate()
        .map_err(|e| error(path, None, e.to_string()))?;
    Ok(mesh)
}

/// The first `mtllib` line: its number and the file it names.
fn mtllib_line(text: &str) -> Option<(Option<usize>, String)> {
    text.lines().enumerate().find_map(|(i, l)| {
        let rest = l.trim_start().strip_prefix("mtllib")?;
        Some((Some(i + 1), rest.trim().to_string()))
    })
}

/// An MTL material as a group, its texture checked to exist.
fn material(m: &tobj::Material, mtl: Option<&Path>, dir: &Path) -> Result<Group> {
    let color =
        |c: Option<[f32; 3]>| c.map(|[r, g, b]| Vec4::new(r, g, b, m.dissolve.unwrap_or(1.0)));
    let mtl_dir = mtl.and_then(Path::parent).unwrap_or(dir);
    let texture = match &m.diffuse_texture {
        None => None,
        Some(name) => {
            let file = texture_file(mtl_dir, name);
            if !file.is_file() {
                let (path, line) = match mtl {
                    Some(mtl) => (mtl.to_path_buf(), find_line(mtl, name)),
                    None => (dir.to_path_buf(), None),
                };
                return Err(error(
                    &path,
                    line,
                    format!(
                        "material `{}` names the texture {} (map_Kd), which does not exist",
                        m.name,
                        file.display()
                    ),
                ));
            }
            Some(ImageSource::File(file))
        }
    };
    Ok(Group {
        name: m.name.clone(),
        material: Some(MeshMaterial {
            name: m.name.clone(),
            ambient: color(m.ambient),
            diffuse: color(m.diffuse),
            specular: color(m.specular),
            emission: color(m.emissive),
            // OBJ's Ns runs to 1000; GL's shininess to 128.
            shininess: m.shininess.map(|s| s.clamp(0.0, 128.0)),
            texture,
            sampler: None,
        }),
    })
}

/// A `map_Kd` value is the file name, possibly after options such as
/// `-s 1 1 1`: the whole value if it names a file, else its last word.
fn texture_file(dir: &Path, value: &str) -> PathBuf {
    let whole = dir.join(value.trim());
    if whole.is_file() {
        return whole;
    }
    dir.join(value.split_whitespace().last().unwrap_or(value))
}

fn find_line(path: &Path, needle: &str) -> Option<usize> {
    let text = std::fs::read_to_string(path).ok()?;
    text.lines()
        .position(|l| l.contains("map_Kd") && l.contains(needle))
        .map(|i| i + 1)
}

/// The first line of `text` with the fault `e` describes.
fn locate(text: &str, e: &tobj::LoadError) -> Option<usize> {
    use tobj::LoadError as E;
    let count = |tag: &str| {
        text.lines()
            .filter(|l| l.split_whitespace().next() == Some(tag))
            .count() as i64
    };
    let totals = [count("v"), count("vt"), count("vn")];
    let (mut seen_v, mut seen_vt, mut seen_vn) = (0i64, 0i64, 0i64);
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("");
        let mut words = line.split_whitespace();
        let Some(tag) = words.next() else { continue };
        let args: Vec<&str> = words.collect();
        let floats = |min: usize, max: usize| {
            (min..=max).contains(&args.len()) && args.iter().all(|a| a.parse::<f32>().is_ok())
        };
        let bad = match (tag, e) {
            ("v", E::PositionParseError) => !floats(3, 7),
            ("vt", E::TexcoordParseError) => !floats(1, 3),
            ("vn", E::NormalParseError) => !floats(3, 3),
            ("f", E::FaceParseError | E::InvalidPolygon) => {
                args.len() < 3 || args.iter().any(|a| face_indices(a).is_none())
            }
            (
                "f",
                E::FaceVertexOutOfBounds | E::FaceTexCoordOutOfBounds | E::FaceNormalOutOfBounds,
            ) => {
                let which = match e {
                    E::FaceVertexOutOfBounds => 0,
                    E::FaceTexCoordOutOfBounds => 1,
                    _ => 2,
                };
                let seen = [seen_v, seen_vt, seen_vn][which];
                args.iter()
                    .filter_map(|a| face_indices(a))
                    .any(|idx| match idx[which] {
                        Some(k) if k > 0 => k > totals[which],
                        Some(k) => k == 0 || -k > seen,
                        None => false,
                    })
            }
            _ => false,
        };
        if bad {
            return Some(i + 1);
        }
        match tag {
            "v" => seen_v += 1,
            "vt" => seen_vt += 1,
            "vn" => seen_vn += 1,
            _ => {}
        }
    }
    None
}

/// `v`, `v/t`, `v//n` or `v/t/n` as optional signed indices.
fn face_indices(word: &str) -> Option<[Option<i64>; 3]> {
    let mut out = [None; 3];
    for (k, part) in word.split('/').enumerate() {
        if k > 2 {
            return None;
        }
        if part.is_empty() {
            if k == 0 {
                return None;
            }
            continue;
        }
        out[k] = Some(part.parse().ok()?);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn faces_keep_their_polygons_and_separate_indices() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "q.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/1/1 3/2/1 4/2/1\n",
        );
        let m = load(&p).unwrap();
        assert_eq!(
            (m.positions.len(), m.texcoords.len(), m.normals.len()),
            (4, 2, 1)
        );
        assert_eq!(m.faces.len(), 1);
        assert_eq!(m.faces[0].corners.len(), 4);
        assert_eq!(m.faces[0].corners[2].texcoord, Some(1));
        assert_eq!(m.vertices(0).len(), 6);
    }

    #[test]
    fn each_material_is_a_group_with_its_colours_and_texture() {
        let dir = tempfile::tempdir().unwrap();
        image::RgbImage::new(2, 2)
            .save(dir.path().join("wood.png"))
            .unwrap();
        write(
            dir.path(),
            "two.mtl",
            "newmtl red\nKd 1 0 0\nNs 500\nnewmtl wood\nKd 0.5 0.5 0.5\nmap_Kd wood.png\n",
        );
        let p = write(
            dir.path(),
            "two.obj",
            "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n\
             usemtl red\nf 1 2 3\nusemtl wood\nf 1 3 4\n",
        );
        let m = load(&p).unwrap();
        let names: Vec<&str> = m.groups.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["red", "wood"]);
        assert_eq!((m.faces[0].group, m.faces[1].group), (0, 1));
        let red = m.groups[0].material.as_ref().unwrap();
        assert_eq!(red.diffuse, Some(Vec4::new(1.0, 0.0, 0.0, 1.0)));
        assert_eq!(
            red.shininess,
            Some(128.0),
            "OBJ's Ns 500 clamps to GL's 128"
        );
        let wood = m.groups[1].material.as_ref().unwrap();
        assert_eq!(
            wood.texture,
            Some(ImageSource::File(dir.path().join("wood.png")))
        );
    }

    #[test]
    fn malformed_lines_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "bad.obj",
            "v 0 0 0\nv 1 0 0\nv 1 x 0\nf 1 2 3\n",
        );
        let e = load(&p).unwrap_err().to_string();
        assert!(e.contains("bad.obj, line 3"), "{e}");
        let p = write(
            dir.path(),
            "far.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 3\nf 1 2 9\n",
        );
        let e = load(&p).unwrap_err().to_string();
        assert!(
            e.contains("far.obj, line 6") && e.contains("out of bounds"),
            "{e}"
        );
    }

    #[test]
    fn a_missing_texture_names_the_mtl_line() {
        let dir = tempfile::tempdir().unwrap();
        write(
            dir.path(),
            "m.mtl",
            "newmtl skin\nKd 1 1 1\nmap_Kd nowhere.png\n",
        );
        let p = write(
            dir.path(),
            "t.obj",
            "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl skin\nf 1 2 3\n",
        );
        let e = load(&p).unwrap_err().to_string();
        assert!(
            e.contains("m.mtl, line 3") && e.contains("nowhere.png"),
            "{e}"
        );
        let p = write(
            dir.path(),
            "n.obj",
            "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
        );
        let e = load(&p).unwrap_err().to_string();
        assert!(e.contains("n.obj, line 1") && e.contains("gone.mtl"), "{e}");
    }
}

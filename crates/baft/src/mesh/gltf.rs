//! glTF 2.0 models (`.gltf` with its buffers and images, or `.glb`), read
//! by the `gltf` crate.
//!
//! The default scene's node hierarchy is walked and each node's transform
//! applied, so the mesh comes out in the model's own world coordinates (the
//! duck's root scale of 0.01, BoxTextured's Z-up-to-Y-up rotation). Every
//! material becomes a group: its `baseColorFactor` the diffuse and ambient
//! colour, its `baseColorTexture` the texture to MODULATE, its sampler's
//! wrap and filter modes baft's. The metallic-roughness model has no
//! fixed-function counterpart; specular stays GL's default, zero.
//!
//! glTF puts texture coordinate (0, 0) at the image's top-left corner, baft
//! (like OBJ and GL) at the bottom-left: t = 1 − v. Only triangle
//! primitives (lists, strips, fans) are read; points and lines are skipped.

use std::path::Path;

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};

use super::{Corner, Face, Group, ImageSource, Mesh, MeshMaterial};
use crate::error::{Error, Result};
use crate::texture::{Format, MagFilter, MinFilter, SamplerParams, Wrap};

fn error(path: &Path, at: Option<String>, message: impl Into<String>) -> Error {
    Error::Mesh {
        path: path.to_path_buf(),
        at,
        message: message.into(),
    }
}

fn import_error(path: &Path, e: gltf::Error) -> Error {
    match e {
        gltf::Error::Validation(errors) => {
            let (at, what) = errors
                .first()
                .map(|(p, e)| (Some(p.to_string()), e.to_string()))
                .unwrap_or((None, "is not valid glTF".into()));
            error(path, at, what)
        }
        gltf::Error::BufferLength {
            buffer,
            expected,
            actual,
        } => error(
            path,
            Some(format!("buffers[{buffer}]")),
            format!("the buffer has {actual} bytes but byteLength says {expected}"),
        ),
        gltf::Error::Deserialize(e) => error(path, None, format!("is not valid glTF JSON: {e}")),
        gltf::Error::Io(e) => error(
            path,
            None,
            format!("a file it refers to cannot be read: {e}"),
        ),
        other => error(path, None, other.to_string()),
    }
}

/// Loads a `.gltf` or `.glb` file.
pub fn load(path: &Path) -> Result<Mesh> {
    if !path.is_file() {
        return Err(Error::io(
            path,
            std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        ));
    }
    let (document, buffers, images) = gltf::import(path).map_err(|e| import_error(path, e))?;
    let mut mesh = Mesh::default();
    let mut groups_of_material = Vec::new();
    for material in document.materials() {
        groups_of_material.push(mesh.groups.len() as u32);
        mesh.groups.push(group(&material, &images, path)?);
    }
    let default_group = mesh.groups.len() as u32;
    mesh.groups.push(Group::named("default"));

    let scene = document
        .default_scene()
        .or_else(|| document.scenes().next())
        .ok_or_else(|| error(path, Some("scenes".into()), "the file has no scene"))?;
    let mut stack: Vec<(gltf::Node, Mat4)> = scene.nodes().map(|n| (n, Mat4::IDENTITY)).collect();
    while let Some((node, parent)) = stack.pop() {
        let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        for child in node.children() {
            stack.push((child, world));
        }
        let Some(gmesh) = node.mesh() else { continue };
        let normals = Mat3::from_mat4(world).inverse().transpose();
        for (k, primitive) in gmesh.primitives().enumerate() {
            let at = format!("meshes[{}].primitives[{k}]", gmesh.index());
            let group = primitive
                .material()
                .index()
                .map_or(default_group, |i| groups_of_material[i]);
            add_primitive(&mut mesh, &primitive, &buffers, world, normals, group)
                .map_err(|message| error(path, Some(at), message))?;
        }
    }
    if !mesh.faces.iter().any(|f| f.group == default_group) {
        mesh.groups.pop();
    }
    if mesh.faces.is_empty() {
        return Err(error(path, None, "the scene has no triangles to draw"));
    }
    mesh.validate()
        .map_err(|e| error(path, None, e.to_string()))?;
    Ok(mesh)
}

/// Appends one primitive's triangles, transformed to world coordinates.
fn add_primitive(
    mesh: &mut Mesh,
    primitive: &gltf::Primitive<'_>,
    buffers: &[gltf::buffer::Data],
    world: Mat4,
    normals: Mat3,
    group: u32,
) -> std::result::Result<(), String> {
    use gltf::mesh::Mode;
    let reader = primitive.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
    let positions: Vec<Vec3> = reader
        .read_positions()
        .ok_or("the primitive has no POSITION")?
        .map(|p| world.transform_point3(Vec3::from_array(p)))
        .collect();
    let count = positions.len() as u32;
    let base = mesh.positions.len() as u32;
    let normal_base = mesh.normals.len() as u32;
    let tex_base = mesh.texcoords.len() as u32;
    let has_normals = match reader.read_normals() {
        Some(ns) => {
            let ns: Vec<Vec3> = ns
                .map(|n| (normals * Vec3::from_array(n)).normalize_or_zero())
                .collect();
            if ns.len() != positions.len() {
                return Err("NORMAL and POSITION have different counts".into());
            }
            mesh.normals.extend(ns);
            true
        }
        None => false,
    };
    let has_texcoords = match reader.read_tex_coords(0) {
        Some(ts) => {
            let ts: Vec<Vec2> = ts.into_f32().map(|[u, v]| Vec2::new(u, 1.0 - v)).collect();
            if ts.len() != positions.len() {
                return Err("TEXCOORD_0 and POSITION have different counts".into());
            }
            mesh.texcoords.extend(ts);
            true
        }
        None => false,
    };
    mesh.positions.extend(positions);
    let indices: Vec<u32> = match reader.read_indices() {
        Some(i) => i.into_u32().collect(),
        None => (0..count).collect(),
    };
    if let Some(bad) = indices.iter().find(|&&i| i >= count) {
        return Err(format!(
            "index {bad} is out of range: the primitive has {count} vertices"
        ));
    }
    let triangles: Vec<[u32; 3]> = match primitive.mode() {
        Mode::Triangles => indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect(),
        Mode::TriangleStrip => (0..indices.len().saturating_sub(2))
            .map(|i| {
                let (a, b, c) = (indices[i], indices[i + 1], indices[i + 2]);
                if i % 2 == 0 { [a, b, c] } else { [b, a, c] }
            })
            .collect(),
        Mode::TriangleFan => (1..indices.len().saturating_sub(1))
            .map(|i| [indices[0], indices[i], indices[i + 1]])
            .collect(),
        _ => Vec::new(),
    };
    for tri in triangles {
        mesh.faces.push(Face {
            corners: tri
                .iter()
                .map(|&i| Corner {
                    position: base + i,
                    normal: has_normals.then_some(normal_base + i),
                    texcoord: has_texcoords.then_some(tex_base + i),
                })
                .collect(),
            normal: None,
            group,
        });
    }
    Ok(())
}

/// A glTF material as a group.
fn group(
    material: &gltf::Material<'_>,
    images: &[gltf::image::Data],
    path: &Path,
) -> Result<Group> {
    let pbr = material.pbr_metallic_roughness();
    let base = Vec4::from_array(pbr.base_color_factor());
    let name = material
        .name()
        .map(str::to_string)
        .unwrap_or_else(|| format!("material {}", material.index().unwrap_or(0)));
    let mut m = MeshMaterial::named(name.clone());
    m.ambient = Some(base);
    m.diffuse = Some(base);
    let emissive = material.emissive_factor();
    m.emission = Some(Vec3::from_array(emissive).extend(1.0));
    if let Some(info) = pbr.base_color_texture() {
        let texture = info.texture();
        let index = texture.source().index();
        let at = format!("textures[{}].source", texture.index());
        let data = images
            .get(index)
            .ok_or_else(|| error(path, Some(at.clone()), format!("no image {index}")))?;
        m.texture = Some(
            decoded(data, &format!("{}#image{index}", path.display()))
                .map_err(|message| error(path, Some(at), message))?,
        );
        m.sampler = Some(sampler(&texture.sampler()));
    }
    Ok(Group {
        name,
        material: Some(m),
    })
}

/// glTF's decoded image as RGBA8, top row first, with its base format.
fn decoded(data: &gltf::image::Data, name: &str) -> std::result::Result<ImageSource, String> {
    use gltf::image::Format as F;
    let (channels, bytes_per) = match data.format {
        F::R8 => (1, 1),
        F::R8G8 => (2, 1),
        F::R8G8B8 => (3, 1),
        F::R8G8B8A8 => (4, 1),
        F::R16 => (1, 2),
        F::R16G16 => (2, 2),
        F::R16G16B16 => (3, 2),
        F::R16G16B16A16 => (4, 2),
        F::R32G32B32FLOAT => (3, 4),
        F::R32G32B32A32FLOAT => (4, 4),
    };
    let n = data.width as usize * data.height as usize;
    if data.pixels.len() != n * channels * bytes_per {
        return Err("the image's data does not match its size".into());
    }
    let channel = |k: usize| -> u8 {
        let at = k * bytes_per;
        match bytes_per {
            1 => data.pixels[at],
            // Big end of a little-endian u16.
            2 => data.pixels[at + 1],
            _ => {
                let v = f32::from_le_bytes(data.pixels[at..at + 4].try_into().expect("4 bytes"));
                (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
            }
        }
    };
    let mut rgba = Vec::with_capacity(n * 4);
    for i in 0..n {
        let c = |k: usize| channel(i * channels + k);
        let px = match channels {
            1 => [c(0), c(0), c(0), 255],
            2 => [c(0), c(0), c(0), c(1)],
            3 => [c(0), c(1), c(2), 255],
            _ => [c(0), c(1), c(2), c(3)],
        };
        rgba.extend_from_slice(&px);
    }
    let format = match channels {
        1 => Format::Luminance,
        2 => Format::LuminanceAlpha,
        3 => Format::Rgb,
        _ => Format::Rgba,
    };
    Ok(ImageSource::Decoded {
        name: name.to_string(),
        width: data.width,
        height: data.height,
        rgba,
        format,
    })
}

/// A glTF sampler in baft's terms; unset filters are trilinear.
fn sampler(s: &gltf::texture::Sampler<'_>) -> SamplerParams {
    use gltf::texture::{MagFilter as GMag, MinFilter as GMin, WrappingMode as W};
    let wrap = |w: W| match w {
        W::ClampToEdge => Wrap::ClampToEdge,
        W::MirroredRepeat => Wrap::MirroredRepeat,
        W::Repeat => Wrap::Repeat,
    };
    SamplerParams {
        wrap_s: wrap(s.wrap_s()),
        wrap_t: wrap(s.wrap_t()),
        mag_filter: match s.mag_filter() {
            Some(GMag::Nearest) => MagFilter::Nearest,
            _ => MagFilter::Linear,
        },
        min_filter: match s.min_filter() {
            Some(GMin::Nearest) => MinFilter::Nearest,
            Some(GMin::Linear) => MinFilter::Linear,
            Some(GMin::NearestMipmapNearest) => MinFilter::NearestMipmapNearest,
            Some(GMin::LinearMipmapNearest) => MinFilter::LinearMipmapNearest,
            Some(GMin::NearestMipmapLinear) => MinFilter::NearestMipmapLinear,
            Some(GMin::LinearMipmapLinear) | None => MinFilter::LinearMipmapLinear,
        },
        ..SamplerParams::default()
    }
}

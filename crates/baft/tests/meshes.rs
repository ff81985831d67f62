//! Meshes: the built-in shapes against the reference harness's own
//! generators (their exact vertices are in assets/reference/meshes), the
//! reference scenes drawn with baft's shapes, imported models the right way
//! up, and bad model files.

mod common;

use baft::mesh::shapes::{self, Cylinder, Sphere};
use baft::mesh::{Mesh, obj};
use common::{OFF_MAX, PSNR_MIN, assert_matches, render, repo};

fn reference_mesh(name: &str) -> Mesh {
    obj::load(&repo().join("assets/reference/meshes").join(name)).unwrap_or_else(|e| panic!("{e}"))
}

/// Same corners in the same order, positions, normals and texture
/// coordinates equal to within float rounding (the harness computes in
/// double and rounds once, as baft does; sin/cos may differ in the last bit).
fn assert_same_mesh(ours: &Mesh, theirs: &Mesh) {
    assert_eq!(ours.faces.len(), theirs.faces.len(), "triangle count");
    for (k, (a, b)) in ours.faces.iter().zip(&theirs.faces).enumerate() {
        for (ca, cb) in a.corners.iter().zip(&b.corners) {
            let pa = ours.positions[ca.position as usize];
            let pb = theirs.positions[cb.position as usize];
            assert!(pa.abs_diff_eq(pb, 1e-6), "face {k}: {pa} vs {pb}");
            let ta = ours.texcoords[ca.texcoord.unwrap() as usize];
            let tb = theirs.texcoords[cb.texcoord.unwrap() as usize];
            assert!(ta.abs_diff_eq(tb, 1e-6), "face {k}: {ta} vs {tb}");
            let na = ours.normals[ca.normal.unwrap() as usize];
            let nb = theirs.normals[cb.normal.unwrap() as usize];
            assert!(na.abs_diff_eq(nb, 1e-6), "face {k}: {na} vs {nb}");
        }
    }
}

#[test]
fn the_sphere_is_the_reference_harness_sphere() {
    let ours = shapes::sphere(&Sphere::default()).unwrap();
    assert_same_mesh(&ours, &reference_mesh("uv_sphere_48x24.obj"));
}

#[test]
fn the_cylinder_is_the_reference_harness_cylinder() {
    let ours = shapes::cylinder(&Cylinder::default()).unwrap();
    assert_same_mesh(&ours, &reference_mesh("cylinder_36.obj"));
}

/// The reference scenes again, with baft's own shapes instead of the
/// harness's vertices: a scene not in the reference set, same picture.
#[test]
fn reference_scenes_with_builtin_shapes() {
    for (scene, reference) in [
        ("sphere_modulate_builtin", "sphere_modulate"),
        ("cylinder_wrap_builtin", "cylinder_wrap"),
    ] {
        let target = render(&format!("tests/scenes/variants/{scene}.toml"), 2);
        let png = repo().join(format!("tests/reference/llvmpipe/{reference}.png"));
        assert_matches(scene, &png, &target, PSNR_MIN, OFF_MAX);
    }
}

/// Copies BoxTextured into a scratch directory, letting `edit` change its
/// JSON text and its buffer first.
fn box_textured(edit: impl FnOnce(&mut String, &mut Vec<u8>)) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let src = repo().join("assets/models/BoxTextured");
    let mut json = std::fs::read_to_string(src.join("BoxTextured.gltf")).unwrap();
    let mut bin = std::fs::read(src.join("BoxTextured0.bin")).unwrap();
    edit(&mut json, &mut bin);
    std::fs::write(dir.path().join("BoxTextured.gltf"), json).unwrap();
    std::fs::write(dir.path().join("BoxTextured0.bin"), bin).unwrap();
    std::fs::copy(
        src.join("CesiumLogoFlat.png"),
        dir.path().join("CesiumLogoFlat.png"),
    )
    .unwrap();
    dir
}

#[test]
fn a_gltf_index_out_of_range_names_its_primitive() {
    // The index buffer (bufferView 0) starts at byte 768: make index 0 = 999.
    let dir = box_textured(|_, bin| bin[768..770].copy_from_slice(&999u16.to_le_bytes()));
    let err = baft::mesh::gltf::load(&dir.path().join("BoxTextured.gltf")).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("meshes[0].primitives[0]") && msg.contains("999"),
        "{msg}"
    );
}

/// The same model as a binary `.glb` (JSON chunk + BIN chunk, assembled
/// here by the GLB 2.0 layout) loads to the same mesh as the `.gltf`.
#[test]
fn glb_and_gltf_load_the_same_mesh() {
    let dir = box_textured(|_, _| {});
    let gltf_path = dir.path().join("BoxTextured.gltf");
    let from_gltf = baft::mesh::gltf::load(&gltf_path).unwrap();

    let json = std::fs::read_to_string(&gltf_path).unwrap();
    let bin = std::fs::read(dir.path().join("BoxTextured0.bin")).unwrap();
    // The buffer lives in the BIN chunk: drop its uri.
    let json = json.replace(",\n            \"uri\": \"BoxTextured0.bin\"", "");
    assert!(!json.contains("BoxTextured0.bin"), "the uri was removed");
    let mut json = json.into_bytes();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    let mut bin = bin;
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut glb = Vec::new();
    glb.extend_from_slice(b"glTF");
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&(total as u32).to_le_bytes());
    glb.extend_from_slice(&(json.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(&json);
    glb.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"BIN\0");
    glb.extend_from_slice(&bin);
    let glb_path = dir.path().join("box.glb");
    std::fs::write(&glb_path, glb).unwrap();
    let from_glb = baft::mesh::gltf::load(&glb_path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(from_glb.positions, from_gltf.positions);
    assert_eq!(from_glb.texcoords, from_gltf.texcoords);
    assert_eq!(from_glb.faces, from_gltf.faces);
    assert_eq!(from_glb.faces.len(), 12);
}

/// BoxTextured's root node turns it −90° about x (z-up to y-up) and its
/// texture coordinates run over [0, 6] × [0, 1]; both must arrive.
#[test]
fn gltf_node_transforms_and_flipped_v_are_applied() {
    let dir = box_textured(|_, _| {});
    let m = baft::mesh::gltf::load(&dir.path().join("BoxTextured.gltf")).unwrap();
    let (lo, hi) = m.bounds();
    assert!(
        lo.abs_diff_eq(glam::Vec3::splat(-0.5), 1e-6)
            && hi.abs_diff_eq(glam::Vec3::splat(0.5), 1e-6)
    );
    let max_s = m.texcoords.iter().map(|t| t.x).fold(f32::MIN, f32::max);
    assert!((max_s - 6.0).abs() < 1e-6, "{max_s}");
    assert!(m.texcoords.iter().all(|t| (0.0..=1.0).contains(&t.y)));
    let material = m.groups[0].material.as_ref().expect("the file's material");
    assert!(matches!(
        material.texture,
        Some(baft::mesh::ImageSource::Decoded { width: 211, .. })
    ));
}

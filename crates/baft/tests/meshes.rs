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
        let target = render(&format!("tests/scenes/{scene}.toml"), 2);
        let png = repo().join(format!("tests/reference/llvmpipe/{reference}.png"));
        assert_matches(scene, &png, &target, PSNR_MIN, OFF_MAX);
    }
}

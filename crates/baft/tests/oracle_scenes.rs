//! Scenes beyond the reference set, each checked against real OpenGL: every
//! `tests/scenes/NAME.toml` is the same scene as
//! `tests/oracle/scripts/NAME.gl`, which `tests/oracle/build/glscript`
//! rendered with Mesa's llvmpipe into `tests/reference/oracle/NAME.png`
//! (see tests/oracle/README.md). Same tolerance as the reference scenes. A
//! scene whose header says `# oracle-frame = N` is rendered at frame N.

mod common;

use baft::scene::RenderOptions;
use common::{OFF_MAX, PSNR_MIN, assert_matches, render_with, repo};

/// Pairs whose image must be identical, not merely close: every pixel is
/// decided by a rule without rounding (the fill rule at ties).
const EXACT: &[&str] = &["fill_rule"];

fn oracle(name: &str) {
    let scene = format!("tests/scenes/{name}.toml");
    let text = std::fs::read_to_string(repo().join(&scene)).expect("the scene exists");
    let frame = text
        .lines()
        .find_map(|l| l.strip_prefix("# oracle-frame = "))
        .map_or(0.0, |n| n.trim().parse().expect("a frame number"));
    let target = render_with(
        &scene,
        2,
        RenderOptions {
            size: None,
            frame,
            ..RenderOptions::default()
        },
    );
    let png = repo().join(format!("tests/reference/oracle/{name}.png"));
    if EXACT.contains(&name) {
        let (_, _, expected) = common::read_png(&png);
        let c = common::compare(&expected, &target.to_rgb8());
        assert_eq!(c.max_difference, 0, "{name} must match exactly: {c:?}");
    } else {
        assert_matches(name, &png, &target, PSNR_MIN, OFF_MAX);
    }
}

macro_rules! oracle_tests {
    ($($name:ident),+ $(,)?) => {
        $(#[test] fn $name() { oracle(stringify!($name)); })+

        /// Every scene pair in the folder has a test above.
        #[test]
        fn every_scene_pair_is_tested() {
            let listed = [$(stringify!($name)),+];
            for entry in std::fs::read_dir(repo().join("tests/scenes")).unwrap() {
                let path = entry.unwrap().path();
                if path.extension().is_some_and(|e| e == "toml") {
                    let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
                    assert!(listed.contains(&stem.as_str()), "no test for {stem}");
                    assert!(repo().join(format!("tests/reference/oracle/{stem}.png")).exists());
                }
            }
        }
    };
}

oracle_tests!(
    alpha_test,
    alpha_test_reference_rounding,
    blend_funcs,
    cube_pose_a,
    cube_pose_b_frame20,
    cubemap_reflect_mipmap_sphere,
    cubemap_reflect_mipmap_torus,
    cull_faces,
    depth_funcs,
    fill_rule,
    inside_cube,
    light_directional_grid,
    light_flat_smooth,
    light_local_viewer,
    light_point_attenuation,
    light_separate_specular,
    light_spot,
    light_two_sided,
    light_two_sided_textured,
    mip_linear_mipmap_nearest,
    mip_lod_bias_clamp,
    mip_nearest_mipmap_linear,
    mip_nearest_mipmap_nearest,
    model_boxtextured_replace,
    model_duck_replace,
    model_spot_replace,
    multitex_decal_object_linear,
    multitex_earth_reflect_add,
    planar_directional_two_planes,
    planar_stencil_overlap,
    polygon_offset,
    prims_flat_colors,
    prims_frustum,
    prims_ortho,
    shadow_directional_ortho,
    shadow_spot_two_casters,
    shadow_two_lights,
    texenv_add,
    texenv_blend,
    texenv_decal_rgba,
    texenv_modulate_colors,
    texenv_rgba_blend,
    texgen_eye_linear,
    texgen_normal_map_torus,
    texgen_object_linear_cube,
    texgen_sphere_map_torus,
    texmatrix_2d,
    texmatrix_reflection,
    triangle_behind_eye,
    wrap_clamp_linear,
    wrap_clamp_to_border,
    wrap_mirrored_linear,
    wrap_mixed_st,
);

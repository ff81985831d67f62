//! Every scene file in `examples/` loads and renders: a picture, not a
//! blank image.

mod common;

use baft::scene::{RenderOptions, Scene};

fn scene_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            scene_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "toml") {
            out.push(path);
        }
    }
}

#[test]
fn every_example_renders_a_picture() {
    let mut files = Vec::new();
    scene_files(&common::repo().join("examples"), &mut files);
    assert!(files.len() >= 11, "the examples are there: {files:?}");
    let renderer = baft::Renderer::new(2).unwrap();
    for file in files {
        let scene = Scene::load(&file).unwrap_or_else(|e| panic!("{e}"));
        let options = RenderOptions {
            size: Some((96, 64)),
            frame: 3.0,
            ..RenderOptions::default()
        };
        let target = scene
            .render(&options, &renderer)
            .unwrap_or_else(|e| panic!("{e}"));
        let first = target.pixels()[0];
        let varied = target.pixels().iter().filter(|p| **p != first).count();
        assert!(
            varied > 96 * 64 / 20,
            "{} renders an almost uniform image",
            file.display()
        );
    }
}

/// Distinct colours among `pixels`, counting up to `enough`.
fn colours(pixels: &[[u8; 4]], enough: usize) -> usize {
    let mut seen = std::collections::BTreeSet::new();
    for p in pixels {
        seen.insert(*p);
        if seen.len() >= enough {
            break;
        }
    }
    seen.len()
}

/// A view's name, pixels and size.
type View = (String, Vec<[u8; 4]>, (u32, u32));

/// The examples that draw every object with `depth_test = false`.
const NO_DEPTH_TEST: &[&str] = &[
    "texture-environments.toml",
    "quad_fakesphere.toml",
    "wrap_modes.toml",
];

/// Every learning view (issue 8) of every example: a picture of the
/// expected size that is not blank, and, for the views that draw over the
/// picture or replace it, not the picture itself.
#[test]
fn every_view_of_every_example_is_a_picture() {
    use baft::pipeline::FragmentView;
    let mut files = Vec::new();
    scene_files(&common::repo().join("examples"), &mut files);
    let renderer = baft::Renderer::new(2).unwrap();
    let (w, h) = (96, 64);
    let mut shadow_maps = 0;
    for file in files {
        let name = file.display();
        let scene = Scene::load(&file).unwrap_or_else(|e| panic!("{e}"));
        let plain = RenderOptions {
            size: Some((w, h)),
            frame: 3.0,
            ..RenderOptions::default()
        };
        let picture = scene.render(&plain, &renderer).unwrap();
        // (name, pixels, size) of each view.
        let mut views: Vec<View> = Vec::new();
        for &view in FragmentView::ALL {
            let options = RenderOptions {
                view: Some(view),
                ..plain
            };
            let t = scene
                .render(&options, &renderer)
                .unwrap_or_else(|e| panic!("{name} --view {}: {e}", view.name()));
            views.push((
                view.name().into(),
                t.pixels().to_vec(),
                (t.width(), t.height()),
            ));
        }
        let tiles = RenderOptions {
            tiles: true,
            ..plain
        };
        let t = scene.render(&tiles, &renderer).unwrap();
        views.push(("tiles".into(), t.pixels().to_vec(), (t.width(), t.height())));
        let depth = scene.depth_view(&plain, &renderer).unwrap();
        views.push((
            "depth".into(),
            depth.texels().to_vec(),
            (depth.width(), depth.height()),
        ));
        for (view, pixels, size) in &views {
            assert_eq!(*size, (w, h), "{name} --view {view}");
            // Overdraw may be uniform (inside a cube, every pixel gets one
            // fragment); blank there is no fragment anywhere.
            let blank = if view == "overdraw" {
                let [r, g, b] = baft::pipeline::OVERDRAW_COLORS[0];
                pixels.iter().all(|p| p[..3] == [r, g, b])
            } else {
                colours(pixels, 2) < 2
            };
            // The depth buffer of a scene drawn without the depth test is
            // never written (GL 1.5 §4.1.6): its view is all background.
            if view == "depth" && NO_DEPTH_TEST.iter().any(|n| file.ends_with(n)) {
                assert!(blank, "{name} writes no depth, yet its depth view varies");
                continue;
            }
            assert!(!blank, "{name} --view {view} is blank");
            // Affine equals the picture where nothing is in perspective, and
            // wireframe where every edge is culled or off screen.
            if !matches!(view.as_str(), "affine" | "wireframe") {
                assert_ne!(
                    pixels,
                    picture.pixels(),
                    "{name} --view {view} is the picture"
                );
            }
        }
        for light in 0.. {
            let Ok(map) = scene.shadow_map_view(light, &plain, &renderer) else {
                break;
            };
            shadow_maps += 1;
            let (mw, mh) = (map.width(), map.height());
            // A square buffer, or a cube map's six as a 4x3 cross.
            assert!(
                mw == mh || mw * 3 == mh * 4,
                "{name} shadow-map={light}: {mw}x{mh}"
            );
            assert!(
                colours(map.texels(), 2) >= 2,
                "{name} shadow-map={light} is blank"
            );
        }
    }
    assert!(
        shadow_maps >= 3,
        "only {shadow_maps} shadow maps among the examples"
    );
}

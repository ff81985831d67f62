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

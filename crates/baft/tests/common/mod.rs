//! Shared helpers of the integration tests: the repository's paths, and the
//! golden-image comparison that writes expected | difference | actual when a
//! render falls outside its tolerance.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use baft::Renderer;
use baft::pipeline::Target;
use baft::scene::{RenderOptions, Scene};

/// The scene file `text`, loaded as if from a file in a fresh directory.
pub fn load_text(text: &str) -> Scene {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, text).unwrap();
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The error loading the scene file `text` gives (it must give one).
pub fn load_err(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, text).unwrap();
    match Scene::load(&path) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

/// The repository's root directory.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Loads and renders a scene file of the repository at its own size.
pub fn render(scene: &str, threads: usize) -> Target {
    render_with(scene, threads, RenderOptions::default())
}

pub fn render_with(scene: &str, threads: usize, options: RenderOptions) -> Target {
    let scene = Scene::load(&repo().join(scene)).unwrap_or_else(|e| panic!("{e}"));
    let renderer = Renderer::new(threads).expect("a thread pool");
    scene
        .render(&options, &renderer)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// How far an image is from its reference.
#[derive(Debug, Clone, Copy)]
pub struct Comparison {
    /// Peak signal-to-noise ratio over all channels, in dB (∞ if identical).
    pub psnr: f64,
    /// Fraction of pixels with any channel off by more than 8/255.
    pub off_by_more_than_8: f64,
    /// The largest channel difference.
    pub max_difference: u8,
}

/// The tolerance of issue 2: PSNR ≥ 35 dB and at most 1% of pixels with a
/// channel off by more than 8/255.
pub const PSNR_MIN: f64 = 35.0;
pub const OFF_MAX: f64 = 0.01;

pub fn compare(expected: &[u8], actual: &[u8]) -> Comparison {
    assert_eq!(expected.len(), actual.len(), "images of different sizes");
    let mut squared = 0u64;
    let mut off = 0usize;
    let mut max = 0u8;
    for (e, a) in expected.chunks_exact(3).zip(actual.chunks_exact(3)) {
        let mut worst = 0u8;
        for c in 0..3 {
            let d = e[c].abs_diff(a[c]);
            squared += u64::from(d) * u64::from(d);
            worst = worst.max(d);
        }
        if worst > 8 {
            off += 1;
        }
        max = max.max(worst);
    }
    let mse = squared as f64 / expected.len() as f64;
    Comparison {
        psnr: if mse == 0.0 {
            f64::INFINITY
        } else {
            10.0 * (255.0f64 * 255.0 / mse).log10()
        },
        off_by_more_than_8: off as f64 / (expected.len() / 3) as f64,
        max_difference: max,
    }
}

/// Reads an 8-bit RGB PNG: (width, height, bytes top row first).
pub fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    (img.width(), img.height(), img.into_raw())
}

/// Where failing tests leave their pictures.
pub fn output_dir() -> PathBuf {
    let dir = repo().join("target/test-output");
    std::fs::create_dir_all(&dir).expect("target/ is writable");
    dir
}

/// Writes expected | difference (×4) | actual side by side.
pub fn write_side_by_side(name: &str, w: u32, h: u32, expected: &[u8], actual: &[u8]) -> PathBuf {
    let mut out = image::RgbImage::new(3 * w, h);
    for y in 0..h {
        for x in 0..w {
            let i = ((y * w + x) * 3) as usize;
            let e = [expected[i], expected[i + 1], expected[i + 2]];
            let a = [actual[i], actual[i + 1], actual[i + 2]];
            let d = [0, 1, 2].map(|c| e[c].abs_diff(a[c]).saturating_mul(4));
            out.put_pixel(x, y, image::Rgb(e));
            out.put_pixel(w + x, y, image::Rgb(d));
            out.put_pixel(2 * w + x, y, image::Rgb(a));
        }
    }
    let path = output_dir().join(format!("{name}.png"));
    out.save(&path).expect("the test output can be written");
    path
}

/// Asserts `actual` matches the PNG at `reference` within the tolerance;
/// otherwise writes the side-by-side picture and fails with the figures.
pub fn assert_matches(name: &str, reference: &Path, actual: &Target, psnr_min: f64, off_max: f64) {
    let (w, h, expected) = read_png(reference);
    assert_eq!(
        (w, h),
        (actual.width(), actual.height()),
        "{name}: size differs from {}",
        reference.display()
    );
    let actual = actual.to_rgb8();
    let c = compare(&expected, &actual);
    if !(c.psnr >= psnr_min && c.off_by_more_than_8 <= off_max) {
        let picture = write_side_by_side(name, w, h, &expected, &actual);
        panic!(
            "{name}: PSNR {:.2} dB (need ≥ {psnr_min}), {:.3}% of pixels off by more than 8 \
             (need ≤ {:.3}%), largest difference {}; expected | difference ×4 | actual in {}",
            c.psnr,
            100.0 * c.off_by_more_than_8,
            100.0 * off_max,
            c.max_difference,
            picture.display()
        );
    }
    eprintln!(
        "{name}: PSNR {:.2} dB, {:.4}% of pixels off by more than 8, largest difference {}",
        c.psnr,
        100.0 * c.off_by_more_than_8,
        c.max_difference
    );
}

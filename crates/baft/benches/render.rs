//! Whole-frame benchmarks: frames per second and pixels per second of
//! scenes at 1920x1080, with 1 and 2 threads, and the fragment stage's two
//! paths against each other.
//!
//!   cargo bench -p baft --bench render
//!
//! Two groups measure the same renders: `mpixels` reports screen pixels per
//! second ("Melem/s" = Mpixels/s), `fps` frames per second ("elem/s" =
//! frames/s); both also give the time per frame. Each iteration renders
//! the next animation frame into the same frame and target (the steady
//! state `baft bench` measures), so poses differ and nothing is cached
//! between frames but the textures and working memory. `fragment-paths`
//! renders the same frames with the specialised 8-lane path on and off
//! (`Renderer::with_fast_paths`), one thread: what the fast path is worth.

use std::path::Path;

use baft::Renderer;
use baft::pipeline::{Frame, Target};
use baft::scene::{RenderOptions, Scene};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

const SIZE: (u32, u32) = (1920, 1080);

fn scene(name: &str) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn frames(c: &mut Criterion) {
    let scenes = [
        ("textbook-cube", "examples/textbook-cube.toml"),
        (
            "floor-trilinear",
            "examples/reference/floor_mandrill_mipmap.toml",
        ),
        ("spot", "examples/spot.toml"),
        ("environment-teapot", "examples/environment-map.toml"),
        ("shadows", "examples/shadows.toml"),
    ];
    let pixels = u64::from(SIZE.0 * SIZE.1);
    for (group_name, per_frame, samples) in [("mpixels", pixels, 30), ("fps", 1, 10)] {
        let mut group = c.benchmark_group(format!("{group_name}-1920x1080"));
        group.throughput(Throughput::Elements(per_frame));
        group.sample_size(samples);
        for (name, file) in scenes {
            let scene = scene(file);
            for threads in [1, 2] {
                let renderer = Renderer::new(threads).expect("a thread pool");
                let id = BenchmarkId::new(name, format!("{threads}-threads"));
                group.bench_function(id, |b| animate(b, &scene, &renderer));
            }
        }
        group.finish();
    }

    let mut group = c.benchmark_group("fragment-paths-1920x1080");
    group.throughput(Throughput::Elements(pixels));
    group.sample_size(20);
    for (name, file) in &scenes[..3] {
        let scene = scene(file);
        for fast in [true, false] {
            let renderer = Renderer::new(1)
                .expect("a thread pool")
                .with_fast_paths(fast);
            let path = if fast { "fast" } else { "reference" };
            let id = BenchmarkId::new(*name, path);
            group.bench_function(id, |b| animate(b, &scene, &renderer));
        }
    }
    group.finish();
}

/// Each iteration renders the next animation frame into one frame and
/// target, kept between iterations.
fn animate(b: &mut criterion::Bencher<'_>, scene: &Scene, renderer: &Renderer) {
    let mut frame = Frame::new(SIZE.0, SIZE.1).expect("a valid size");
    let mut target = Target::new(SIZE.0, SIZE.1).expect("a valid size");
    let mut k = 0.0;
    b.iter(|| {
        k += 1.0;
        let options = RenderOptions {
            size: Some(SIZE),
            frame: k,
            ..RenderOptions::default()
        };
        scene
            .render_into(&options, renderer, &mut frame, &mut target)
            .expect("renders");
    })
}

criterion_group!(benches, frames);
criterion_main!(benches);

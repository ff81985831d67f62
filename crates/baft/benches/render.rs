//! Whole-frame benchmarks: frames per second and pixels per second of
//! scenes at 1920x1080, with 1 and 2 threads.
//!
//!   cargo bench -p baft --bench render
//!
//! Two groups measure the same renders: `mpixels` reports screen pixels per
//! second ("Melem/s" = Mpixels/s), `fps` frames per second ("elem/s" =
//! frames/s); both also give the time per frame. Each
//! iteration renders the next animation frame, so poses differ and nothing
//! is cached between frames but the textures.

use std::path::Path;

use baft::Renderer;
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
                let mut frame = 0.0;
                let id = BenchmarkId::new(name, format!("{threads}-threads"));
                group.bench_function(id, |b| {
                    b.iter(|| {
                        frame += 1.0;
                        let options = RenderOptions {
                            size: Some(SIZE),
                            frame,
                            ..RenderOptions::default()
                        };
                        scene.render(&options, &renderer).expect("renders")
                    })
                });
            }
        }
        group.finish();
    }
}

criterion_group!(benches, frames);
criterion_main!(benches);

//! `baft bench`: how fast a scene renders, frame after frame, and where the
//! time goes.
//!
//! Renders N consecutive animation frames (each a new pose; only textures
//! and working memory are kept between frames) into one reused target,
//! after one warm-up frame that is not counted. Prints the time per frame
//! of each stage and, as its last line, `<scene>: <F> frames/s, <M>
//! Mpixels/s` for scripts (bench/compare.sh reads it).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use baft::Renderer;
use baft::pipeline::{Frame, StageTimes, Target};
use baft::scene::{RenderOptions, Scene};

use crate::{finite, parse_size};

#[derive(clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Image size, overriding the scene's, e.g. 1920x1080.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Frames to time (after one warm-up frame).
    #[arg(long, value_name = "N", default_value_t = 60)]
    frames: u64,
    /// The first timed frame's number; the warm-up frame is the one before.
    #[arg(long, value_name = "K", default_value_t = 1.0)]
    start: f64,
    /// Worker threads (0: one per core).
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
}

pub fn run(args: Args) -> baft::Result<()> {
    if args.frames == 0 {
        return Err(baft::Error::Parameter("--frames must be at least 1".into()));
    }
    let start = finite("--start", args.start)?;
    let scene = Scene::load(&args.scene)?;
    let name = args
        .scene
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    let renderer = Renderer::new(args.threads)?;
    let (width, height) = args.size.unwrap_or(scene.size);
    let mut frame = Frame::new(width, height)?;
    let mut target = Target::new(width, height)?;
    let options = |k: f64| RenderOptions {
        size: Some((width, height)),
        frame: k,
        ..RenderOptions::default()
    };

    // Warm-up: textures' first touches, working memory grown to size.
    scene.render_into(&options(start - 1.0), &renderer, &mut frame, &mut target)?;
    let mut image = target.to_rgb8();
    renderer.take_times();

    let mut resolve = Duration::ZERO;
    let began = Instant::now();
    for k in 0..args.frames {
        scene.render_into(
            &options(start + k as f64),
            &renderer,
            &mut frame,
            &mut target,
        )?;
        let t = Instant::now();
        renderer.write_rgb8(&target, &mut image);
        resolve += t.elapsed();
    }
    let wall = began.elapsed() - resolve;
    let stages = renderer.take_times();
    std::hint::black_box(&image);
    print_report(
        &name,
        &args,
        width,
        height,
        wall,
        resolve,
        &stages,
        renderer.threads(),
    );
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn print_report(
    name: &str,
    args: &Args,
    width: u32,
    height: u32,
    wall: Duration,
    resolve: Duration,
    stages: &StageTimes,
    threads: usize,
) {
    let n = args.frames as f64;
    let ms = |d: Duration| d.as_secs_f64() * 1e3 / n;
    let scene_time = wall.saturating_sub(stages.total());
    println!(
        "{name}: {width}x{height}, {} frames from frame {}, {threads} thread{}, {} renders per frame \
         (shadow buffers and cube-map faces are renders too), {:.0} triangles per frame",
        args.frames,
        args.start,
        if threads == 1 { "" } else { "s" },
        stages.frames as f64 / n,
        stages.triangles as f64 / n,
    );
    println!("  stage                time per frame");
    for (stage, d) in [
        ("scene (recording)", scene_time),
        ("vertex", stages.vertex),
        ("clip and setup", stages.setup),
        ("binning", stages.binning),
        ("raster and fragment", stages.raster),
    ] {
        println!("  {stage:<20} {:>9.3} ms", ms(d));
    }
    println!("  {:<20} {:>9.3} ms", "total", ms(wall));
    println!(
        "  {:<20} {:>9.3} ms  (colour buffer to an RGB image; not in the frame rate)",
        "resolve",
        ms(resolve)
    );
    let fps = n / wall.as_secs_f64();
    println!(
        "{name}: {fps:.2} frames/s, {:.1} Mpixels/s",
        fps * f64::from(width) * f64::from(height) / 1e6
    );
}

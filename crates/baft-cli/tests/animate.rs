//! `baft animate` end to end: GIF, APNG and PNG sequences read back with
//! independent decoders (the `image` crate's GIF and APNG readers, the
//! `png` crate's frame reader), frame for frame against `baft render`;
//! shards that add up to one run; bad input; Ctrl-C.

use std::fs::File;
use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use image::AnimationDecoder;

const CUBE: &str = "examples/textbook-cube.toml";

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn baft(args: &[&str]) -> Output {
    baft_with(args, &[])
}

fn baft_with(args: &[&str], env: &[(&str, &str)]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_baft"))
        .args(args)
        .envs(env.iter().copied())
        .current_dir(repo())
        .output()
        .expect("baft runs")
}

fn succeeds(args: &[&str]) {
    let output = baft(args);
    assert!(
        output.status.success(),
        "baft {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn path(dir: &Path, name: &str) -> String {
    dir.join(name).to_string_lossy().into_owned()
}

/// `baft render --frame N` of the cube at `size`: the PNG file's bytes.
fn render_png(dir: &Path, size: &str, frame: u64) -> Vec<u8> {
    let out = path(dir, &format!("render-{size}-{frame}.png"));
    succeeds(&[
        "render",
        CUBE,
        "-o",
        &out,
        "--size",
        size,
        "--frame",
        &frame.to_string(),
    ]);
    std::fs::read(&out).expect("the render is there")
}

/// A PNG's pixels as 8-bit RGB.
fn rgb_of(png: &[u8]) -> image::RgbImage {
    image::load_from_memory(png).expect("a PNG").to_rgb8()
}

/// The RGB part of a decoded RGBA frame.
fn rgb_of_frame(frame: &image::Frame) -> image::RgbImage {
    image::DynamicImage::ImageRgba8(frame.buffer().clone()).to_rgb8()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("listable")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    names.sort();
    names
}

fn numbered(frames: impl IntoIterator<Item = u64>) -> Vec<String> {
    frames.into_iter().map(|k| format!("{k:04}.png")).collect()
}

fn psnr(a: &image::RgbImage, b: &image::RgbImage) -> f64 {
    let mse = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| (f64::from(x) - f64::from(y)).powi(2))
        .sum::<f64>()
        / a.as_raw().len() as f64;
    10.0 * (255.0f64.powi(2) / mse).log10()
}

#[test]
fn apng_frames_are_the_renders_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "cube.png");
    // The cube's fps is 30: the delay is exactly 1/30 s.
    succeeds(&[
        "animate", CUBE, "-o", &out, "--size", "64x48", "--frames", "5",
    ]);

    // The image crate's APNG reader: count, size, timing, pixels.
    let decoder =
        image::codecs::png::PngDecoder::new(BufReader::new(File::open(&out).unwrap())).unwrap();
    assert!(decoder.is_apng().unwrap(), "an animated PNG");
    let frames = decoder
        .apng()
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 5);
    for (k, frame) in frames.iter().enumerate() {
        assert_eq!(frame.buffer().dimensions(), (64, 48));
        assert_eq!(frame.delay().numer_denom_ms(), (100, 3), "1/30 s");
        let expected = rgb_of(&render_png(dir.path(), "64x48", k as u64));
        assert!(
            rgb_of_frame(frame) == expected,
            "APNG frame {k} differs from baft render --frame {k}"
        );
    }

    // The png crate's reader: the chunks as written, 8-bit RGB, loops forever.
    let mut reader = png::Decoder::new(BufReader::new(File::open(&out).unwrap()))
        .read_info()
        .unwrap();
    let actl = reader.info().animation_control.expect("an acTL chunk");
    assert_eq!((actl.num_frames, actl.num_plays), (5, 0));
    assert_eq!(
        (reader.info().color_type, reader.info().bit_depth),
        (png::ColorType::Rgb, png::BitDepth::Eight)
    );
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for k in 0..5u64 {
        reader.next_frame(&mut buf).unwrap();
        let fctl = *reader.info().frame_control().expect("an fcTL chunk");
        assert_eq!((fctl.delay_num, fctl.delay_den), (1, 30));
        assert_eq!(
            (fctl.width, fctl.height, fctl.x_offset, fctl.y_offset),
            (64, 48, 0, 0)
        );
        let expected = rgb_of(&render_png(dir.path(), "64x48", k));
        assert!(buf == *expected.as_raw(), "png crate: frame {k} differs");
    }
}

#[test]
fn apng_timing_follows_fps_and_start_shifts_the_frames() {
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "cube.PNG");
    succeeds(&[
        "animate", CUBE, "-o", &out, "--size", "48x32", "--frames", "3", "--start", "40", "--fps",
        "29.97",
    ]);
    let mut reader = png::Decoder::new(BufReader::new(File::open(&out).unwrap()))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for k in 0..3 {
        reader.next_frame(&mut buf).unwrap();
        let fctl = *reader.info().frame_control().unwrap();
        assert_eq!(
            (fctl.delay_num, fctl.delay_den),
            (100, 2997),
            "1/29.97 s exactly"
        );
        let expected = rgb_of(&render_png(dir.path(), "48x32", 40 + k));
        assert!(buf == *expected.as_raw(), "frame {k} is frame {}", 40 + k);
    }
}

#[test]
fn gif_has_the_frames_timing_and_loops() {
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "cube.gif");
    succeeds(&[
        "animate", CUBE, "-o", &out, "--size", "64x48", "--frames", "6", "--fps", "25",
    ]);
    let decoder =
        image::codecs::gif::GifDecoder::new(BufReader::new(File::open(&out).unwrap())).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 6);
    for (k, frame) in frames.iter().enumerate() {
        assert_eq!(frame.buffer().dimensions(), (64, 48));
        // 100/25 = 4 hundredths of a second.
        assert_eq!(frame.delay().numer_denom_ms(), (40, 1));
        // GIF frames are palette-quantized; but a frame of at most 256
        // colours gets an exact palette, and the cube (DECAL, NEAREST, no
        // lighting) has fewer at this size, so the frames are exact.
        let expected = rgb_of(&render_png(dir.path(), "64x48", k as u64));
        let colours: std::collections::HashSet<_> = expected.pixels().collect();
        assert!(colours.len() <= 256, "the test assumes few colours");
        assert!(rgb_of_frame(frame) == expected, "GIF frame {k} differs");
    }
    // Loops forever (NETSCAPE2.0 extension, count 0).
    let mut gif = gif::DecodeOptions::new()
        .read_info(File::open(&out).unwrap())
        .unwrap();
    gif.read_next_frame().unwrap();
    assert_eq!(gif.repeat(), gif::Repeat::Infinite);

    // Default timing: the scene's 30 fps is 3 hundredths (33.3 fps).
    let out = path(dir.path(), "default.gif");
    succeeds(&[
        "animate", CUBE, "-o", &out, "--size", "32x24", "--frames", "2",
    ]);
    let decoder =
        image::codecs::gif::GifDecoder::new(BufReader::new(File::open(&out).unwrap())).unwrap();
    for frame in decoder.into_frames().collect_frames().unwrap() {
        assert_eq!(frame.delay().numer_denom_ms(), (30, 1));
    }
}

#[test]
fn gif_of_many_colours_is_close_to_the_render() {
    // A lit, smoothly shaded scene of thousands of colours: NeuQuant's 256
    // colours measured 33 dB PSNR against the render here (34-38 dB on
    // other scenes); 28 dB leaves room for noise in the quantizer while a
    // wrong or broken frame falls far below.
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "lit.gif");
    let scene = "examples/lighting.toml";
    succeeds(&[
        "animate", scene, "-o", &out, "--size", "96x64", "--frames", "2",
    ]);
    let decoder =
        image::codecs::gif::GifDecoder::new(BufReader::new(File::open(&out).unwrap())).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 2);
    for (k, frame) in frames.iter().enumerate() {
        let render = path(dir.path(), &format!("lit-{k}.png"));
        succeeds(&[
            "render",
            scene,
            "-o",
            &render,
            "--size",
            "96x64",
            "--frame",
            &k.to_string(),
        ]);
        let expected = rgb_of(&std::fs::read(&render).unwrap());
        let db = psnr(&rgb_of_frame(frame), &expected);
        assert!(db >= 28.0, "frame {k}: {db:.1} dB");
    }
}

#[test]
fn a_sequence_is_the_renders_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let pattern = path(dir.path(), "frames/%04d.png");
    succeeds(&[
        "animate", CUBE, "-o", &pattern, "--size", "64x48", "--frames", "4", "--start", "3",
    ]);
    let frames = dir.path().join("frames");
    // Named by the frames' own numbers.
    assert_eq!(files_in(&frames), numbered(3..7));
    for k in 3..7 {
        let written = std::fs::read(frames.join(format!("{k:04}.png"))).unwrap();
        assert!(
            written == render_png(dir.path(), "64x48", k),
            "frame {k} is not the file baft render writes"
        );
    }
}

#[test]
fn a_directory_gets_one_second_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let out = format!("{}/", path(dir.path(), "made/here"));
    succeeds(&["animate", CUBE, "-o", &out, "--size", "32x24"]);
    // The cube's fps is 30: thirty frames, 0000.png … 0029.png.
    assert_eq!(files_in(&dir.path().join("made/here")), numbered(0..30));
}

#[test]
fn shards_add_up_to_one_full_run() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--size", "48x32", "--frames", "8", "--start", "2"];
    let full = path(dir.path(), "full/%04d.png");
    let mut run = vec!["animate", CUBE, "-o", &full];
    run.extend(args);
    succeeds(&run);
    let sharded = path(dir.path(), "sharded/%04d.png");
    for shard in ["0/3", "1/3", "2/3"] {
        let mut run = vec!["animate", CUBE, "-o", &sharded, "--shard", shard];
        run.extend(args);
        succeeds(&run);
        if shard == "1/3" {
            // Frames 1, 4, 7 of the range 2…9, numbered as in the scene.
            let one = path(dir.path(), "one/%04d.png");
            let mut run = vec!["animate", CUBE, "-o", &one, "--shard", shard];
            run.extend(args);
            succeeds(&run);
            assert_eq!(files_in(&dir.path().join("one")), numbered([3, 6, 9]));
        }
    }
    let (full, sharded) = (dir.path().join("full"), dir.path().join("sharded"));
    assert_eq!(files_in(&full), numbered(2..10));
    assert_eq!(files_in(&sharded), files_in(&full));
    for name in files_in(&full) {
        assert!(
            std::fs::read(full.join(&name)).unwrap() == std::fs::read(sharded.join(&name)).unwrap(),
            "{name} differs between the shards and the full run"
        );
    }
    // More shards than frames: the spare shards render nothing, and succeed.
    let spare = path(dir.path(), "spare/");
    succeeds(&[
        "animate", CUBE, "-o", &spare, "--size", "16x16", "--frames", "2", "--shard", "5/8",
    ]);
}

#[test]
fn any_thread_count_and_plan_write_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["a.png", "a.gif", "seq/%04d.png"] {
        let mut outputs = Vec::new();
        for (threads, plan) in [("1", "tiles"), ("2", "tiles"), ("2", "frames"), ("2", "")] {
            let sub = dir.path().join(format!("{threads}-{plan}"));
            let out = path(&sub, name);
            std::fs::create_dir_all(&sub).unwrap();
            let env: &[(&str, &str)] = if plan.is_empty() {
                &[]
            } else {
                &[("BAFT_ANIMATE_PLAN", plan)]
            };
            let args = [
                "animate",
                CUBE,
                "-o",
                &out,
                "--size",
                "64x48",
                "--frames",
                "6",
                "--threads",
                threads,
            ];
            let output = baft_with(&args, env);
            assert!(
                output.status.success(),
                "{}",
                String::from_utf8_lossy(&output.stderr)
            );
            let bytes = if name.starts_with("seq") {
                files_in(&sub.join("seq"))
                    .iter()
                    .flat_map(|f| std::fs::read(sub.join("seq").join(f)).unwrap())
                    .collect()
            } else {
                std::fs::read(&out).unwrap()
            };
            outputs.push(bytes);
        }
        assert!(
            outputs.windows(2).all(|w| w[0] == w[1]),
            "{name}: the output depends on the threads"
        );
    }
}

/// Runs `baft animate` expecting failure: one line on stderr, no panic,
/// the existing files untouched, no temporary file or frame left.
fn fails(extra: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    for old in ["out.gif", "out.png", "out.mp4"] {
        std::fs::write(dir.path().join(old), b"old").unwrap();
    }
    let out = |name: &str| path(dir.path(), name);
    let mut args = vec!["animate".to_string(), CUBE.to_string()];
    args.extend(extra.iter().map(|a| {
        a.strip_prefix("OUT:")
            .map(&out)
            .unwrap_or_else(|| a.to_string())
    }));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let output = baft(&args);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!output.status.success(), "{args:?} succeeded");
    assert!(matches!(output.status.code(), Some(1 | 2)), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "one sentence: {stderr}");
    assert!(stderr.starts_with("baft: "), "{stderr}");
    assert_eq!(
        files_in(dir.path()),
        ["out.gif", "out.mp4", "out.png"],
        "nothing else is written"
    );
    for old in ["out.gif", "out.png", "out.mp4"] {
        assert_eq!(std::fs::read(dir.path().join(old)).unwrap(), b"old");
    }
    stderr
}

#[test]
fn bad_input_is_one_sentence_and_writes_nothing() {
    let e = fails(&["-o", "OUT:out.mp4", "--size", "32x24"]);
    assert!(
        e.contains("GIF") && e.contains("PNG") && e.contains("%04d"),
        "{e}"
    );
    let e = fails(&["-o", "OUT:out.png", "--frames", "0"]);
    assert!(
        e.contains("--frames") && e.contains("at least one frame"),
        "{e}"
    );
    for shard in ["3/3", "1/0", "-1/2", "x/y", "2", "1/2/3"] {
        let e = fails(&[
            "-o",
            "OUT:seq/%04d.png",
            "--shard",
            shard,
            "--size",
            "32x24",
        ]);
        assert!(e.contains("shard"), "{e}");
    }
    for fps in ["0", "-2", "inf", "NaN", "fast"] {
        let e = fails(&["-o", "OUT:out.png", "--fps", fps]);
        assert!(e.contains("frame rate"), "{e}");
    }
    let e = fails(&["-o", "OUT:out.gif", "--shard", "0/2"]);
    assert!(e.contains("sequence"), "{e}");
    let e = fails(&["-o", "OUT:out.png", "--shard", "1/2"]);
    assert!(e.contains("sequence"), "{e}");
    let e = fails(&["-o", "OUT:seq/%04d.jpg"]);
    assert!(e.contains(".png"), "{e}");
    let e = fails(&["-o", "OUT:seq/%04d-%04d.png"]);
    assert!(e.contains("%0Nd"), "{e}");
    fails(&["-o", "OUT:out.png", "--start", "-1"]);
    fails(&["-o", "OUT:out.gif", "--size", "0x0"]);
    fails(&["-o", "OUT:out.gif", "--threads", "100000"]);
    // A missing scene.
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "out.gif");
    let output = baft(&["animate", "no/such/scene.toml", "-o", &out]);
    assert!(!output.status.success());
    assert_eq!(
        String::from_utf8_lossy(&output.stderr)
            .trim()
            .lines()
            .count(),
        1
    );
    assert!(files_in(dir.path()).is_empty());
}

/// Sends `signal` (INT is Ctrl-C) once `ready` holds for the output
/// directory; returns the exit code and stderr.
#[cfg(unix)]
fn interrupt(
    signal: &str,
    args: &[&str],
    dir: &Path,
    ready: impl Fn(&[String]) -> bool,
) -> (i32, String) {
    use std::process::Stdio;
    use std::time::{Duration, Instant};
    let child = Command::new(env!("CARGO_BIN_EXE_baft"))
        .args(args)
        .current_dir(repo())
        .stderr(Stdio::piped())
        .spawn()
        .expect("baft starts");
    let start = Instant::now();
    while !ready(&files_in(dir)) {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "baft never got going"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(kill.success());
    let output = child.wait_with_output().unwrap();
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[cfg(unix)]
#[test]
fn ctrl_c_leaves_the_old_animation_and_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = path(dir.path(), "spin.gif");
    std::fs::write(&out, b"the old animation").unwrap();
    let (code, stderr) = interrupt(
        "INT",
        &[
            "animate", CUBE, "-o", &out, "--size", "64x48", "--frames", "200000",
        ],
        dir.path(),
        // The temporary file is there: rendering has begun.
        |files| files.iter().any(|f| f.ends_with(".tmp")),
    );
    assert_eq!(code, 130, "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("baft: interrupted after "), "{stderr}");
    assert!(stderr.contains("of 200000 frames"), "{stderr}");
    assert_eq!(std::fs::read(&out).unwrap(), b"the old animation");
    assert_eq!(
        files_in(dir.path()),
        ["spin.gif"],
        "the temporary file is gone"
    );
}

#[cfg(unix)]
#[test]
fn ctrl_c_or_sigterm_leaves_only_whole_frames() {
    for signal in ["INT", "TERM"] {
        whole_frames_after(signal);
    }
}

#[cfg(unix)]
fn whole_frames_after(signal: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = format!("{}/", dir.path().display());
    let (code, stderr) = interrupt(
        signal,
        &[
            "animate", CUBE, "-o", &out, "--size", "64x48", "--frames", "200000",
        ],
        dir.path(),
        |files| files.iter().filter(|f| f.ends_with(".png")).count() >= 3,
    );
    assert_eq!(code, 130, "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("baft: interrupted after "), "{stderr}");
    let files = files_in(dir.path());
    assert!(files.len() >= 3 && files.len() < 200000);
    for name in &files {
        assert!(name.ends_with(".png"), "a leftover: {name}");
        let bytes = std::fs::read(dir.path().join(name)).unwrap();
        let image = image::load_from_memory(&bytes).expect("a whole PNG");
        assert_eq!((image.width(), image.height()), (64, 48));
    }
    let written: usize = stderr["baft: interrupted after ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(written, files.len(), "{stderr}");
}

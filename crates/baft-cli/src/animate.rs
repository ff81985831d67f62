//! `baft animate`: frames of a scene to a GIF, an APNG or a PNG sequence.
//!
//! Frame k of the output is `Scene::render` at frame `start + k`, the same
//! pixels as `baft render --frame (start + k)`. Workers render and
//! encode the frames (see [`Plan`] for how many, and how the threads are
//! shared) and the calling thread writes them in order. A GIF or APNG goes
//! to a temporary file beside the output, renamed over it only when
//! complete; a sequence's frames are written each atomically. Ctrl-C (or
//! SIGTERM, SIGHUP) sets a flag that is checked between frames. See
//! `docs/animation.md`.

use std::collections::BTreeMap;
use std::io::{BufWriter, IsTerminal};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use baft::Renderer;
use baft::scene::{RenderOptions, Scene};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::parse_size;

/// Write an animation.
#[derive(clap::Args)]
#[command(
    long_about = "Renders consecutive frames of a scene and writes them as an animated GIF \
                  (OUT.gif, looping), an animated PNG (OUT.png, lossless) or a numbered PNG \
                  sequence (a name with %04d such as frames/%04d.png, or a directory ending \
                  in /). Frame k is exactly `baft render --frame (start + k)`. See \
                  docs/animation.md."
)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// OUT.gif, OUT.png (APNG), or a sequence: frames/%04d.png or DIR/.
    #[arg(short, long, value_name = "OUT")]
    output: PathBuf,
    /// Number of frames [default: one second's worth, the scene's fps rounded up].
    #[arg(long, value_name = "N", value_parser = parse_frames, allow_hyphen_values = true)]
    frames: Option<u64>,
    /// Playback rate written into a GIF or APNG [default: the scene's fps].
    #[arg(long, value_name = "F", value_parser = parse_fps, allow_hyphen_values = true)]
    fps: Option<f64>,
    /// Image size, overriding the scene's, e.g. 320x240.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// The first frame's number (a sequence's files keep the frames' numbers).
    #[arg(long, value_name = "K", default_value_t = 0, value_parser = parse_start, allow_hyphen_values = true)]
    start: u64,
    /// Worker threads (0: one per core). The frames are the same for any number.
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
    /// Render only frames I, I+N, I+2N … of the range, into a PNG sequence:
    /// shards 0/N … (N-1)/N together make one full run.
    #[arg(long, value_name = "I/N", value_parser = parse_shard, allow_hyphen_values = true)]
    shard: Option<Shard>,
}

/// The largest frame number: frame numbers are exact as `f64` below 2^53.
const MAX_FRAME: u64 = 1 << 53;

fn parse_frames(text: &str) -> Result<u64, String> {
    match text.trim().parse::<u64>() {
        Ok(0) => Err("an animation has at least one frame".into()),
        Ok(n) if n <= MAX_FRAME => Ok(n),
        _ => Err(format!("`{text}` is not a number of frames (1, 2, 3 …)")),
    }
}

fn parse_start(text: &str) -> Result<u64, String> {
    match text.trim().parse::<u64>() {
        Ok(n) if n <= MAX_FRAME => Ok(n),
        _ => Err(format!("`{text}` is not a frame number (0, 1, 2 …)")),
    }
}

fn parse_fps(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(f) if f.is_finite() && f > 0.0 => Ok(f),
        _ => Err(format!(
            "`{text}` is not a frame rate: it must be a positive, finite number of frames per second"
        )),
    }
}

/// `--shard I/N`: the frames whose index in the range is I modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    index: u64,
    count: u64,
}

fn parse_shard(text: &str) -> Result<Shard, String> {
    let bad =
        || format!("`{text}` is not a shard like 0/8: I/N with whole numbers I and N, 0 ≤ I < N");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (index, count) = (
        i.trim().parse::<u64>().map_err(|_| bad())?,
        n.trim().parse::<u64>().map_err(|_| bad())?,
    );
    if count == 0 {
        return Err(format!(
            "there is no shard {text}: N, the number of shards, must be at least 1"
        ));
    }
    if index >= count {
        return Err(format!(
            "there is no shard {text}: the shards of {count} are 0/{count} to {}/{count}",
            count - 1
        ));
    }
    Ok(Shard { index, count })
}

/// What to write, chosen by the output's name.
#[derive(Debug, PartialEq)]
enum Output {
    Gif(PathBuf),
    Apng(PathBuf),
    Sequence(Pattern),
}

/// A numbered file name: `prefix`, the frame number zero-padded to `width`
/// digits (printf's `%0Nd`; `%d` is width 1), `suffix`.
#[derive(Debug, PartialEq)]
struct Pattern {
    prefix: String,
    width: usize,
    suffix: String,
}

impl Pattern {
    fn path(&self, frame: u64) -> PathBuf {
        let width = self.width;
        PathBuf::from(format!("{}{frame:0width$}{}", self.prefix, self.suffix))
    }
}

/// The kinds `baft animate` writes, for error messages.
const KINDS: &str = "an animated GIF (*.gif), an animated PNG (*.png) or a numbered PNG \
                     sequence (a name with %04d such as frames/%04d.png, or a directory ending in /)";

fn output_kind(path: &Path) -> baft::Result<Output> {
    let text = path.to_str();
    let cannot =
        |why: &str| baft::Error::Parameter(format!("cannot write {}: {why}", path.display()));
    let is_dir = text.is_some_and(|t| t.ends_with('/') || t.ends_with(std::path::MAIN_SEPARATOR))
        || path.is_dir();
    let pattern = match text {
        Some(t) if is_dir => Some(Pattern {
            prefix: format!("{}/", t.trim_end_matches(['/', std::path::MAIN_SEPARATOR])),
            width: 4,
            suffix: ".png".into(),
        }),
        Some(t) if t.contains('%') => Some(parse_pattern(t).map_err(|why| cannot(&why))?),
        _ => None,
    };
    if let Some(pattern) = pattern {
        if !pattern.suffix.to_ascii_lowercase().ends_with(".png") {
            return Err(cannot(
                "a numbered sequence is written as PNG files (end the name in .png)",
            ));
        }
        return Ok(Output::Sequence(pattern));
    }
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("gif") => Ok(Output::Gif(path.to_path_buf())),
        Some("png") => Ok(Output::Apng(path.to_path_buf())),
        _ => Err(cannot(&format!("baft animate writes {KINDS}"))),
    }
}

/// Splits `text` at its one `%d` or `%0Nd`; `%%` is a literal `%`.
fn parse_pattern(text: &str) -> Result<Pattern, String> {
    let bad = || {
        "a numbered sequence names its frames with one %d or %0Nd such as %04d (and %% for a %)"
            .to_string()
    };
    let mut parts = [String::new(), String::new()];
    let mut width = None;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '%' {
            parts[usize::from(width.is_some())].push(c);
            continue;
        }
        if chars.peek() == Some(&'%') {
            chars.next();
            parts[usize::from(width.is_some())].push('%');
            continue;
        }
        let mut digits = String::new();
        while let Some(d) = chars.peek().filter(|d| d.is_ascii_digit()) {
            digits.push(*d);
            chars.next();
        }
        if chars.next() != Some('d') || width.is_some() {
            return Err(bad());
        }
        width = Some(match digits.as_str() {
            "" => 1,
            d if d.starts_with('0') && d.len() > 1 => d[1..]
                .parse::<usize>()
                .ok()
                .filter(|w| *w <= 20)
                .ok_or_else(bad)?,
            _ => return Err(bad()),
        });
    }
    let [prefix, suffix] = parts;
    Ok(Pattern {
        prefix,
        width: width.ok_or_else(bad)?,
        suffix,
    })
}

/// A GIF frame's delay in hundredths of a second: `round(100 / fps)`, at
/// least 2 (browsers play 0 and 1 as 10) and at most 65535.
fn gif_delay(fps: f64) -> u16 {
    (100.0 / fps).round().clamp(2.0, 65535.0) as u16
}

/// An APNG frame's delay `num / den` seconds: `1 / fps` exactly when a
/// fraction with both terms at most 65535 equals it (30 → 1/30, 29.97 →
/// 100/2997, 0.5 → 2/1), else the nearest such fraction.
fn apng_delay(fps: f64) -> (u16, u16) {
    let seconds = 1.0 / fps;
    let mut best = (u16::MAX, 1u16, f64::INFINITY);
    for den in 1..=u16::MAX {
        let num = (seconds * f64::from(den)).round().clamp(1.0, 65535.0);
        let error = (num / f64::from(den) - seconds).abs();
        if error < best.2 {
            best = (num as u16, den, error);
            if error <= seconds * 1e-12 {
                break;
            }
        }
    }
    (best.0, best.1)
}

/// How the frames are rendered on the machine's threads.
///
/// Rendering one frame uses a renderer's whole pool on bands of 32 rows,
/// but each frame's setup (shadow buffers, vertex processing, clipping,
/// binning) runs on one thread, a small image has few bands to share, and
/// in [`Plan::Tiles`] the encoding (PNG compression, GIF quantization) is
/// one more thread. Rendering whole frames side by side, each by a
/// single-threaded renderer that also encodes it, keeps every thread busy.
///
/// Measured on the 2-core development machine (best of 3 runs of `baft
/// animate examples/textbook-cube.toml`, loading included, frames/s,
/// tiles → frames; the whole table is in docs/animation.md): 320x240, 300
/// frames: GIF 169 → 257, APNG 353 → 467, sequence 579 → 587; 1920x1080,
/// 30 frames: GIF 10.1 → 15.5, APNG 33.8 → 39.4, sequence 57 → 48 (but
/// 45 → 53 and 37 → 45 in two runs of 60 frames: the noise of this
/// shared machine);
/// `examples/shadows.toml` APNG 320x240 14.8 → 22.8, 1920x1080 2.8 → 3.0.
/// Frames were never slower beyond the noise, so the rule is: frames side
/// by side when there are at least two threads and at least two frames per
/// thread (else the last round leaves threads idle), unless the frames in
/// flight (at most three per thread, at most 12 bytes a pixel each) could
/// pass [`FRAMES_MEMORY`]; otherwise tiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Plan {
    /// One renderer with all threads, one frame at a time; the calling
    /// thread encodes a frame while the next renders.
    Tiles,
    /// One single-threaded renderer per thread, as many frames at once,
    /// each encoded by the thread that rendered it.
    Frames,
}

/// The most memory [`Plan::Frames`] may hold in frames in flight.
const FRAMES_MEMORY: u64 = 1 << 30;

impl Plan {
    fn choose(threads: usize, (width, height): (u32, u32), frames: usize) -> baft::Result<Plan> {
        // For measuring: BAFT_ANIMATE_PLAN=tiles or frames overrides the rule.
        match std::env::var("BAFT_ANIMATE_PLAN").as_deref() {
            Ok("tiles") => return Ok(Plan::Tiles),
            Ok("frames") => return Ok(Plan::Frames),
            Ok(other) => {
                return Err(baft::Error::Parameter(format!(
                    "BAFT_ANIMATE_PLAN is `{other}`, not tiles or frames"
                )));
            }
            Err(_) => {}
        }
        let in_flight = 3 * threads as u64 * 12 * u64::from(width) * u64::from(height);
        Ok(
            if threads > 1 && frames >= 2 * threads && in_flight <= FRAMES_MEMORY {
                Plan::Frames
            } else {
                Plan::Tiles
            },
        )
    }

    fn renderers(self, threads: usize) -> baft::Result<Vec<Renderer>> {
        match self {
            Plan::Tiles => Ok(vec![Renderer::new(threads)?]),
            Plan::Frames => (0..threads).map(|_| Renderer::new(1)).collect(),
        }
    }
}

pub fn run(args: Args) -> baft::Result<()> {
    match animate(args) {
        Err(Stop::Error(e)) => Err(e),
        Err(Stop::Interrupted(message)) => {
            // Everything is cleaned up by now (temporary files removed);
            // 130 is the shell's code for a command ended by Ctrl-C.
            eprintln!("baft: {message}");
            std::process::exit(130)
        }
        Ok(()) => Ok(()),
    }
}

/// Why a run stopped early.
enum Stop {
    Error(baft::Error),
    Interrupted(String),
}

impl From<baft::Error> for Stop {
    fn from(e: baft::Error) -> Self {
        Stop::Error(e)
    }
}

fn animate(args: Args) -> Result<(), Stop> {
    let output = output_kind(&args.output)?;
    if let (Some(_), Output::Gif(p) | Output::Apng(p)) = (args.shard, &output) {
        return Err(baft::Error::Parameter(format!(
            "cannot write {}: --shard renders part of the frames, so it writes a numbered PNG \
             sequence (such as frames/%04d.png), not one animation file",
            p.display()
        ))
        .into());
    }
    let scene = Scene::load(&args.scene)?;
    let fps = args.fps.unwrap_or(scene.fps);
    let frames = match args.frames {
        Some(n) => n,
        None => (scene.fps.ceil() as u64).clamp(1, MAX_FRAME),
    };
    if args.start + frames > MAX_FRAME {
        return Err(baft::Error::Parameter(format!(
            "frames {} to {} are beyond the last frame baft numbers exactly (2^53)",
            args.start,
            args.start + frames - 1
        ))
        .into());
    }
    let size = args.size.unwrap_or(scene.size);
    let shard = args.shard.unwrap_or(Shard { index: 0, count: 1 });
    let numbers = Numbers {
        first: args.start + shard.index,
        step: shard.count,
        count: if shard.index < frames {
            usize::try_from((frames - shard.index - 1) / shard.count + 1).unwrap_or(usize::MAX)
        } else {
            0
        },
    };
    match &output {
        Output::Gif(_) if size.0 > 65535 || size.1 > 65535 => {
            return Err(baft::Error::Limits(format!(
                "a GIF is at most 65535x65535 pixels, not {}x{}",
                size.0, size.1
            ))
            .into());
        }
        Output::Apng(_) if u32::try_from(frames).is_err() => {
            return Err(baft::Error::Limits(format!(
                "an APNG holds at most {} frames, not {frames}",
                u32::MAX
            ))
            .into());
        }
        _ => {}
    }
    let threads = Renderer::new(args.threads)?.threads();
    let plan = Plan::choose(threads, size, numbers.count)?;
    let renderers = plan.renderers(threads)?;
    let interrupted = Arc::new(AtomicBool::new(false));
    {
        let flag = interrupted.clone();
        // If a handler cannot be installed, Ctrl-C ends the process as
        // usual: sequence frames are still whole, written atomically.
        let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    }
    let job = Job {
        scene: &scene,
        size,
        numbers,
        plan,
        renderers: &renderers,
        interrupted: &interrupted,
        progress: progress_bar(numbers.count as u64),
    };
    let result = match &output {
        Output::Gif(path) => write_gif(&job, path, fps),
        Output::Apng(path) => write_apng(&job, path, fps),
        Output::Sequence(pattern) => write_sequence(&job, pattern),
    };
    job.progress.finish_and_clear();
    result
}

/// The frame numbers to render, in output order: `first`, `first + step` …
#[derive(Clone, Copy, Debug)]
struct Numbers {
    first: u64,
    step: u64,
    count: usize,
}

impl Numbers {
    fn get(&self, i: usize) -> u64 {
        self.first + i as u64 * self.step
    }
}

/// What every writer needs: the frames to render and how.
struct Job<'a> {
    scene: &'a Scene,
    size: (u32, u32),
    numbers: Numbers,
    plan: Plan,
    renderers: &'a [Renderer],
    interrupted: &'a AtomicBool,
    progress: ProgressBar,
}

impl Job<'_> {
    fn total(&self) -> usize {
        self.numbers.count
    }

    /// Renders every frame as 8-bit RGB (top row first), encodes it with
    /// `encode` and hands the results to `write` in order on the calling
    /// thread. With [`Plan::Frames`] the workers encode, else the calling
    /// thread does, while the next frame renders.
    fn run<E: Send>(
        &self,
        encode: impl Fn(u64, Vec<u8>) -> baft::Result<E> + Sync,
        mut write: impl FnMut(u64, E) -> baft::Result<()>,
    ) -> Result<(), Halt> {
        let render = |renderer: &Renderer, number: u64| -> baft::Result<Vec<u8>> {
            let options = RenderOptions {
                size: Some(self.size),
                frame: number as f64,
                ..RenderOptions::default()
            };
            Ok(self.scene.render(&options, renderer)?.to_rgb8())
        };
        match self.plan {
            Plan::Frames => self.produce(
                |renderer, number| encode(number, render(renderer, number)?),
                write,
            ),
            Plan::Tiles => self.produce(render, |number, rgb| write(number, encode(number, rgb)?)),
        }
    }

    /// Runs `work` for every frame on the workers, one renderer each, and
    /// hands the results to `sink` in order on the calling thread. Stops at
    /// the first error, or at Ctrl-C between frames.
    fn produce<T: Send>(
        &self,
        work: impl Fn(&Renderer, u64) -> baft::Result<T> + Sync,
        mut sink: impl FnMut(u64, T) -> baft::Result<()>,
    ) -> Result<(), Halt> {
        let total = self.total();
        // Workers run at most `window` frames ahead of the one the sink
        // waits for, so finished frames never pile up in memory.
        let window = 2 * self.renderers.len();
        let next = AtomicUsize::new(0);
        let stop = AtomicBool::new(false);
        let stopped = || stop.load(Ordering::SeqCst) || self.interrupted.load(Ordering::SeqCst);
        let gate = (Mutex::new(0usize), Condvar::new());
        let (tx, rx) = mpsc::channel::<(usize, baft::Result<T>)>();
        std::thread::scope(|s| {
            for renderer in self.renderers {
                let (tx, work, next, gate, stopped) = (tx.clone(), &work, &next, &gate, &stopped);
                s.spawn(move || {
                    while !stopped() {
                        let i = next.fetch_add(1, Ordering::SeqCst);
                        if i >= total {
                            return;
                        }
                        {
                            let (consumed, wake) = gate;
                            let mut consumed = consumed.lock().unwrap_or_else(|e| e.into_inner());
                            while i >= *consumed + window && !stopped() {
                                consumed = wake
                                    .wait_timeout(consumed, Duration::from_millis(100))
                                    .unwrap_or_else(|e| e.into_inner())
                                    .0;
                            }
                        }
                        if stopped() {
                            return;
                        }
                        if tx.send((i, work(renderer, self.numbers.get(i)))).is_err() {
                            return;
                        }
                    }
                });
            }
            drop(tx);
            let halt = |why: Halt| {
                stop.store(true, Ordering::SeqCst);
                gate.1.notify_all();
                Err(why)
            };
            let mut pending = BTreeMap::new();
            let mut done = 0;
            while done < total {
                if self.interrupted.load(Ordering::SeqCst) {
                    return halt(Halt::Interrupted(done));
                }
                // Wake up now and then to see a Ctrl-C.
                match rx.recv_timeout(Duration::from_millis(100)) {
                    Ok((i, result)) => {
                        pending.insert(i, result);
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => continue,
                    Err(mpsc::RecvTimeoutError::Disconnected) => break,
                }
                while let Some(result) = pending.remove(&done) {
                    if let Err(e) = result.and_then(|t| sink(self.numbers.get(done), t)) {
                        return halt(Halt::Error(e));
                    }
                    done += 1;
                    *gate.0.lock().unwrap_or_else(|e| e.into_inner()) = done;
                    gate.1.notify_all();
                    self.progress.inc(1);
                }
            }
            if done < total {
                // The workers saw Ctrl-C first and quit.
                return halt(Halt::Interrupted(done));
            }
            Ok(())
        })
    }
}

/// Why [`Job::produce`] stopped early.
enum Halt {
    /// Ctrl-C after this many frames were handed on.
    Interrupted(usize),
    Error(baft::Error),
}

/// A progress bar with the time left on standard error when it is a
/// terminal; hidden otherwise.
fn progress_bar(frames: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(frames), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(
        "{bar:40.cyan/blue} {pos}/{len} frames, {elapsed} so far, {eta} left",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

fn io_error(path: &Path, e: std::io::Error) -> baft::Error {
    baft::Error::Io {
        path: path.to_path_buf(),
        source: e,
    }
}

fn encode_error(path: &Path, e: impl std::fmt::Display) -> baft::Error {
    baft::Error::Image {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The outcome of writing one GIF or APNG file.
fn file_outcome(outcome: Result<(), Halt>, path: &Path, total: usize) -> Result<(), Stop> {
    match outcome {
        Ok(()) => Ok(()),
        Err(Halt::Error(e)) => Err(e.into()),
        Err(Halt::Interrupted(done)) => Err(Stop::Interrupted(format!(
            "interrupted after {done} of {total} frames; {} was not written (an old file \
             there is untouched)",
            path.display()
        ))),
    }
}

/// An animated GIF that loops forever, each frame quantized to its own
/// palette of at most 256 colours (NeuQuant) and LZW-compressed by the
/// workers; the calling thread only appends the frames.
fn write_gif(job: &Job<'_>, path: &Path, fps: f64) -> Result<(), Stop> {
    let tmp = baft::output::temporary_beside(path)?;
    let gif_error = |e: gif::EncodingError| encode_error(path, e);
    // Checked to fit when the output was chosen.
    let (width, height) = (job.size.0 as u16, job.size.1 as u16);
    let delay = gif_delay(fps);
    let mut encoder =
        gif::Encoder::new(BufWriter::new(tmp.as_file()), width, height, &[]).map_err(gif_error)?;
    encoder
        .set_repeat(gif::Repeat::Infinite)
        .map_err(gif_error)?;
    let outcome = job.run(
        |_, rgb| {
            // NeuQuant's speed 10 of 1 (best) … 30, the gif crate's
            // suggested compromise: learning from every 10th pixel. On
            // examples/reflection-vs-texture.toml at 320x240 speed 1 took
            // twice as long (1.9 s against 0.9 s for 20 frames) for 40.2
            // dB PSNR against 37.9.
            let mut frame = gif::Frame::from_rgb_speed(width, height, &rgb, 10);
            frame.delay = delay;
            frame.make_lzw_pre_encoded();
            Ok(frame)
        },
        |_, frame| {
            encoder
                .write_lzw_pre_encoded_frame(&frame)
                .map_err(gif_error)
        },
    );
    file_outcome(outcome, path, job.total())?;
    let file = encoder.into_inner().map_err(gif_error)?;
    file.into_inner()
        .map_err(|e| io_error(path, e.into_error()))?;
    Ok(baft::output::persist(tmp, path)?)
}

/// An animated PNG (APNG), lossless 8-bit RGB, looping forever.
///
/// The workers compress each frame as a PNG of its own with the `png`
/// crate; the calling thread takes its zlib stream out of the `IDAT`
/// chunks and writes it as the animation's next frame: after `IHDR` and
/// `acTL`, per frame an `fcTL` (its delay) and the data, in `IDAT` for the
/// first frame (which is also the still image) and `fdAT` for the others
/// (APNG 1.0 specification).
fn write_apng(job: &Job<'_>, path: &Path, fps: f64) -> Result<(), Stop> {
    let tmp = baft::output::temporary_beside(path)?;
    let png_error = |e: png::EncodingError| encode_error(path, e);
    let (width, height) = job.size;
    let (num, den) = apng_delay(fps);
    let frames = u32::try_from(job.total()).map_err(|_| encode_error(path, "too many frames"))?;
    let mut encoder = png::Encoder::new(BufWriter::new(tmp.as_file()), width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(png_error)?;
    let mut actl = Vec::with_capacity(8);
    actl.extend_from_slice(&frames.to_be_bytes());
    actl.extend_from_slice(&0u32.to_be_bytes()); // plays: 0 is forever
    writer
        .write_chunk(png::chunk::acTL, &actl)
        .map_err(png_error)?;
    let mut sequence = 0u32;
    let outcome = job.run(
        |_, rgb| {
            let mut bytes = Vec::new();
            let mut encoder = png::Encoder::new(&mut bytes, width, height);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            let mut frame = encoder.write_header().map_err(png_error)?;
            frame.write_image_data(&rgb).map_err(png_error)?;
            frame.finish().map_err(png_error)?;
            idat_stream(&bytes).ok_or_else(|| encode_error(path, "the PNG encoder wrote no IDAT"))
        },
        |_, zlib| {
            let mut fctl = Vec::with_capacity(26);
            fctl.extend_from_slice(&sequence.to_be_bytes());
            fctl.extend_from_slice(&width.to_be_bytes());
            fctl.extend_from_slice(&height.to_be_bytes());
            fctl.extend_from_slice(&0u32.to_be_bytes()); // x offset
            fctl.extend_from_slice(&0u32.to_be_bytes()); // y offset
            fctl.extend_from_slice(&num.to_be_bytes());
            fctl.extend_from_slice(&den.to_be_bytes());
            fctl.push(0); // dispose: none
            fctl.push(0); // blend: source
            let first = sequence == 0;
            sequence += 1;
            writer
                .write_chunk(png::chunk::fcTL, &fctl)
                .map_err(png_error)?;
            for piece in zlib.chunks(1 << 30) {
                if first {
                    writer
                        .write_chunk(png::chunk::IDAT, piece)
                        .map_err(png_error)?;
                } else {
                    let mut fdat = Vec::with_capacity(4 + piece.len());
                    fdat.extend_from_slice(&sequence.to_be_bytes());
                    fdat.extend_from_slice(piece);
                    sequence += 1;
                    writer
                        .write_chunk(png::chunk::fdAT, &fdat)
                        .map_err(png_error)?;
                }
            }
            Ok(())
        },
    );
    file_outcome(outcome, path, job.total())?;
    // Writes IEND and flushes.
    writer.finish().map_err(png_error)?;
    Ok(baft::output::persist(tmp, path)?)
}

/// The concatenated data of a PNG file's `IDAT` chunks: its zlib stream.
fn idat_stream(png: &[u8]) -> Option<Vec<u8>> {
    let mut rest = png.get(8..)?;
    let mut stream = Vec::new();
    while rest.len() >= 12 {
        let len = u32::from_be_bytes(rest[..4].try_into().ok()?) as usize;
        let kind = &rest[4..8];
        let data = rest.get(8..8 + len)?;
        if kind == b"IDAT" {
            stream.extend_from_slice(data);
        }
        rest = rest.get(12 + len..)?;
    }
    (!stream.is_empty()).then_some(stream)
}

/// One PNG per frame, named by the frame's number, each written atomically
/// (the bytes of `baft render --frame N`).
fn write_sequence(job: &Job<'_>, pattern: &Pattern) -> Result<(), Stop> {
    let written = AtomicUsize::new(0);
    let save = |number: u64, png: Vec<u8>| -> baft::Result<()> {
        let path = pattern.path(number);
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
        }
        baft::output::write_atomic(&path, &png)?;
        written.fetch_add(1, Ordering::SeqCst);
        Ok(())
    };
    let (width, height) = job.size;
    let encode = |number, rgb: Vec<u8>| -> baft::Result<Vec<u8>> {
        // baft::output::encode_png's encoding, from the RGB bytes.
        let mut bytes = Vec::new();
        let encoder = image::codecs::png::PngEncoder::new(&mut bytes);
        image::ImageEncoder::write_image(
            encoder,
            &rgb,
            width,
            height,
            image::ExtendedColorType::Rgb8,
        )
        .map_err(|e| encode_error(&pattern.path(number), e))?;
        Ok(bytes)
    };
    let outcome = match job.plan {
        // The workers write the files too: nothing to keep in order.
        Plan::Frames => job.run(|n, rgb| save(n, encode(n, rgb)?), |_, ()| Ok(())),
        Plan::Tiles => job.run(encode, save),
    };
    match outcome {
        Ok(()) => Ok(()),
        Err(Halt::Error(e)) => Err(e.into()),
        Err(Halt::Interrupted(_)) => Err(Stop::Interrupted(format!(
            "interrupted after {} of {} frames; every frame file written is complete",
            written.load(Ordering::SeqCst),
            job.total()
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_are_chosen_by_name() {
        let seq = |prefix: &str, width, suffix: &str| {
            Output::Sequence(Pattern {
                prefix: prefix.into(),
                width,
                suffix: suffix.into(),
            })
        };
        let kind = |p: &str| output_kind(Path::new(p)).ok();
        assert_eq!(kind("a.gif"), Some(Output::Gif("a.gif".into())));
        assert_eq!(kind("a.GIF"), Some(Output::Gif("a.GIF".into())));
        assert_eq!(kind("x/a.png"), Some(Output::Apng("x/a.png".into())));
        assert_eq!(kind("frames/%04d.png"), Some(seq("frames/", 4, ".png")));
        assert_eq!(kind("f%d.png"), Some(seq("f", 1, ".png")));
        assert_eq!(kind("100%%-%03d.png"), Some(seq("100%-", 3, ".png")));
        assert_eq!(kind("out/"), Some(seq("out/", 4, ".png")));
        assert_eq!(kind("out//"), Some(seq("out/", 4, ".png")));
        for bad in [
            "a.mp4",
            "a",
            "%04d.jpg",
            "%4d.png",
            "%04d%04d.png",
            "%x.png",
            "%0d.png",
            "%.png",
        ] {
            let e = output_kind(Path::new(bad)).expect_err(bad).to_string();
            assert!(e.starts_with("cannot write"), "{e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn patterns_number_frames_as_printf() {
        let p = parse_pattern("f/%04d.png").unwrap();
        assert_eq!(p.path(7), PathBuf::from("f/0007.png"));
        assert_eq!(p.path(12345), PathBuf::from("f/12345.png"));
        assert_eq!(
            parse_pattern("%d.png").unwrap().path(42),
            PathBuf::from("42.png")
        );
    }

    #[test]
    fn shards_are_checked() {
        assert_eq!(parse_shard("1/3"), Ok(Shard { index: 1, count: 3 }));
        assert_eq!(parse_shard("0/1"), Ok(Shard { index: 0, count: 1 }));
        for bad in ["3/3", "1/0", "-1/2", "x/y", "1", "1/2/3", ""] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn gif_delays_are_hundredths() {
        assert_eq!(gif_delay(25.0), 4);
        assert_eq!(gif_delay(30.0), 3);
        assert_eq!(gif_delay(10.0), 10);
        assert_eq!(gif_delay(60.0), 2);
        assert_eq!(gif_delay(1000.0), 2);
        assert_eq!(gif_delay(0.001), 65535);
    }

    #[test]
    fn apng_delays_are_exact_fractions() {
        assert_eq!(apng_delay(30.0), (1, 30));
        assert_eq!(apng_delay(25.0), (1, 25));
        assert_eq!(apng_delay(29.97), (100, 2997));
        assert_eq!(apng_delay(23.976), (125, 2997));
        assert_eq!(apng_delay(0.5), (2, 1));
        assert_eq!(apng_delay(65535.0), (1, 65535));
        assert_eq!(apng_delay(1e-9), (65535, 1));
        // The nearest with 16-bit terms, 1.6e-8 s off (355/113's is 2.7e-8).
        assert_eq!(apng_delay(std::f64::consts::PI), (20785, 65298));
        assert_eq!(apng_delay(1e6), (1, 65535));
    }

    #[test]
    fn small_frames_render_side_by_side() {
        if std::env::var_os("BAFT_ANIMATE_PLAN").is_some() {
            return;
        }
        let plan = |threads, size, frames| Plan::choose(threads, size, frames).unwrap();
        assert_eq!(plan(2, (320, 240), 100), Plan::Frames);
        assert_eq!(plan(2, (3840, 2160), 100), Plan::Frames);
        assert_eq!(plan(1, (320, 240), 100), Plan::Tiles, "one thread");
        assert_eq!(plan(2, (320, 240), 3), Plan::Tiles, "too few frames");
        assert_eq!(plan(64, (1920, 1080), 1000), Plan::Tiles, "too much memory");
        assert_eq!(plan(64, (640, 480), 1000), Plan::Frames);
    }

    #[test]
    fn frames_and_fps_are_checked() {
        assert!(parse_frames("0").is_err());
        assert!(parse_frames("-1").is_err());
        assert_eq!(parse_frames("12"), Ok(12));
        for bad in ["0", "-1", "inf", "NaN", "x"] {
            assert!(parse_fps(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_fps("29.97"), Ok(29.97));
    }
}

//! `baft view`: a scene in a window, animated by the lecture's idle loop.
//!
//! The lecture's program (digest §8) registers an idle function, `spinner`,
//! that adds `xSpeed` and `ySpeed` to the cube's angles and posts a redisplay;
//! the display function draws into the back buffer and `glutSwapBuffers`
//! shows it whole; a special-key callback changes the speeds. Here:
//!
//! * [`Viewer`] is everything but the window: the scene, the renderer, the
//!   animation state (frame, angles, speeds, pause, zoom, texture overrides)
//!   and the back buffer. [`Viewer::handle_key`] is the key callback,
//!   [`Viewer::step`] the idle function plus the display function (it renders
//!   the next frame into the back buffer), [`Viewer::present`] the swap: it
//!   hands the finished back buffer to a [`Presenter`].
//! * [`Presenter`] is the front buffer. The window's is a `softbuffer`
//!   surface: the whole back buffer is copied into the surface's buffer and
//!   presented in one call, so a half-drawn frame is never shown (baft renders
//!   into its own [`Target`], never into the visible buffer). The tests' is a
//!   recorder that keeps every presented frame.
//! * [`App`] is the `winit` application: it asks for a redraw whenever the
//!   event loop is about to wait (the idle loop: `glutIdleFunc`), renders and
//!   presents on `RedrawRequested`, maps keys, follows resizes and keeps the
//!   title up to date.
//!
//! Frame `k` shown is the scene at animation frame `k` (its own rates) with
//! the user's spin `Σ speeds` added by [`RenderOptions::spin`], exactly what
//! `baft render --frame k` renders when the speeds are zero; while paused the
//! frame counter and the angles stand still. Rendering is synchronous on the
//! event loop's thread (the renderer's pool does the parallel work): a frame
//! in flight delays the next event by one frame time, which is what the
//! lecture's single-threaded GLUT program does too, and is simpler than a
//! render thread handing frames over.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::rc::Rc;
use std::time::{Duration, Instant};

use baft::pipeline::{MAX_TARGET_PIXELS, MAX_TARGET_SIZE, TexEnvMode};
use baft::scene::{FilterChoice, RenderOptions, Scene, TextureOverride};
use baft::texture::Wrap;
use baft::{Error, Renderer, Target};
use winit::application::ApplicationHandler;
use winit::event::{ElementState, KeyEvent, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key as WinitKey, NamedKey};
use winit::window::{Window, WindowId};

use baft_cli::window::{Presenter, SurfacePresenter, to_0rgb, window_error};

use crate::parse_size;

/// Show a scene in a window.
///
/// Keys: arrows change the spin speeds (up/down: x, left/right: y, 1°/frame),
/// space pauses, + and - zoom, f cycles the filter, e the texture
/// environment, w the wrap mode, s saves the frame as PNG, Esc or q quits.
#[derive(clap::Args)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// The window's initial inner size (default: the scene's output size).
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Worker threads (0: one per core).
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
    /// Quit after presenting N frames (for tests and screenshots).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    frames: Option<u64>,
    /// Where `s` saves frames.
    #[arg(long, value_name = "DIR", default_value = ".")]
    save_dir: PathBuf,
}

pub fn run(args: Args) -> baft::Result<()> {
    if !args.save_dir.is_dir() {
        return Err(Error::Parameter(format!(
            "--save-dir {}: not a directory",
            args.save_dir.display()
        )));
    }
    let scene = Scene::load(&args.scene)?;
    let renderer = Renderer::new(args.threads)?;
    let size = args.size.unwrap_or(scene.size);
    let viewer = Viewer::new(scene, renderer, size, args.save_dir);
    let event_loop = EventLoop::new().map_err(|e| window_error(&e))?;
    let mut app = App {
        viewer,
        window: None,
        presenter: None,
        frames: args.frames,
        error: None,
    };
    event_loop.run_app(&mut app).map_err(|e| window_error(&e))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// What the viewer's keys do (the window maps its keys onto these).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// x spin speed − 1°/frame.
    Up,
    /// x spin speed + 1°/frame.
    Down,
    /// y spin speed − 1°/frame.
    Left,
    /// y spin speed + 1°/frame.
    Right,
    /// Pause or resume.
    Pause,
    /// Zoom × 1.25.
    ZoomIn,
    /// Zoom ÷ 1.25.
    ZoomOut,
    /// The scene's filter → nearest → linear → trilinear → the scene's.
    Filter,
    /// The scene's environment → replace → modulate → decal → blend → add.
    Env,
    /// The scene's wrap → repeat → clamp → clamp_to_edge → clamp_to_border →
    /// mirrored_repeat.
    Wrap,
    /// Save the frame shown as PNG.
    Save,
    Quit,
}

impl Key {
    /// The viewer's key for a window key, if it is one; `repeat` is true for
    /// a key held down, which only the speed and zoom keys follow.
    fn from_winit(key: &WinitKey, repeat: bool) -> Option<Key> {
        let key = match key {
            WinitKey::Named(NamedKey::ArrowUp) => Key::Up,
            WinitKey::Named(NamedKey::ArrowDown) => Key::Down,
            WinitKey::Named(NamedKey::ArrowLeft) => Key::Left,
            WinitKey::Named(NamedKey::ArrowRight) => Key::Right,
            WinitKey::Named(NamedKey::Space) => Key::Pause,
            WinitKey::Named(NamedKey::Escape) => Key::Quit,
            WinitKey::Character(c) => match c.to_lowercase().as_str() {
                "+" | "=" => Key::ZoomIn,
                "-" => Key::ZoomOut,
                " " => Key::Pause,
                "f" => Key::Filter,
                "e" => Key::Env,
                "w" => Key::Wrap,
                "s" => Key::Save,
                "q" => Key::Quit,
                _ => return None,
            },
            _ => return None,
        };
        let repeats = matches!(
            key,
            Key::Up | Key::Down | Key::Left | Key::Right | Key::ZoomIn | Key::ZoomOut
        );
        (!repeat || repeats).then_some(key)
    }
}

/// What a key did.
#[derive(Debug, PartialEq)]
pub enum Response {
    /// The state changed: draw again.
    Changed,
    /// The frame was saved to this file.
    Saved(PathBuf),
    Quit,
}

/// The filters in the order `f` cycles through them.
const FILTERS: [FilterChoice; 3] = [
    FilterChoice::Nearest,
    FilterChoice::Linear,
    FilterChoice::Trilinear,
];

/// The zoom's bounds: far enough for any look, short of a degenerate view.
const ZOOM_RANGE: (f64, f64) = (1e-3, 1e3);

/// The next of `all` after `current`, `None` (the scene's own) after the last.
fn cycle<T: Copy + PartialEq>(current: Option<T>, all: &[T]) -> Option<T> {
    match current {
        None => all.first().copied(),
        Some(c) => all
            .iter()
            .position(|&x| x == c)
            .and_then(|i| all.get(i + 1))
            .copied(),
    }
}

fn filter_name(f: FilterChoice) -> &'static str {
    match f {
        FilterChoice::Nearest => "nearest",
        FilterChoice::Linear => "linear",
        FilterChoice::Trilinear => "trilinear",
    }
}

/// The animation state the keys change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// The animation frame shown (the scene's rates advance by it).
    pub frame: u64,
    /// The lecture's xAngle and yAngle, degrees, added to the scene's own.
    pub angles: [f64; 2],
    /// The lecture's xSpeed and ySpeed, degrees per frame.
    pub speeds: [f64; 2],
    pub paused: bool,
    pub zoom: f64,
    pub textures: TextureOverride,
}

impl Default for State {
    fn default() -> Self {
        State {
            frame: 0,
            angles: [0.0; 2],
            speeds: [0.0; 2],
            paused: false,
            zoom: 1.0,
            textures: TextureOverride::default(),
        }
    }
}

/// Frames per second over the last second.
#[derive(Debug, Default)]
struct FpsMeter {
    times: VecDeque<Instant>,
}

impl FpsMeter {
    const WINDOW: Duration = Duration::from_secs(1);

    /// Records a frame presented at `now`; returns the rate.
    fn tick(&mut self, now: Instant) -> f64 {
        self.times.push_back(now);
        while self
            .times
            .front()
            .is_some_and(|&t| now.duration_since(t) > Self::WINDOW)
        {
            self.times.pop_front();
        }
        self.fps()
    }

    /// Frames between the oldest and the newest of the last second, per
    /// second between them.
    fn fps(&self) -> f64 {
        match (self.times.front(), self.times.back()) {
            (Some(&first), Some(&last)) if self.times.len() >= 2 && last > first => {
                (self.times.len() - 1) as f64 / last.duration_since(first).as_secs_f64()
            }
            _ => 0.0,
        }
    }
}

/// The scene viewer without its window: the state, the back buffer and the
/// frames presented.
pub struct Viewer {
    scene: Scene,
    renderer: Renderer,
    name: String,
    state: State,
    /// The render size: the window's inner size.
    size: (u32, u32),
    save_dir: PathBuf,
    /// The last frame rendered, kept for `s`.
    shown: Option<Target>,
    /// The back buffer: `shown` as 0RGB pixels, and its size.
    back: Vec<u32>,
    back_size: (u32, u32),
    /// The state changed since `shown` was rendered.
    dirty: bool,
    /// Frames presented so far.
    presented: u64,
    fps: FpsMeter,
}

impl Viewer {
    /// A viewer of `scene` at `size`; saves into `save_dir`. Gives the
    /// scene's textures mip levels so that the trilinear filter works.
    pub fn new(mut scene: Scene, renderer: Renderer, size: (u32, u32), save_dir: PathBuf) -> Self {
        scene.ensure_mipmaps();
        let name = scene
            .file
            .file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
        Viewer {
            scene,
            renderer,
            name,
            state: State::default(),
            size: clamp_size(size),
            save_dir,
            shown: None,
            back: Vec::new(),
            back_size: (0, 0),
            dirty: true,
            presented: 0,
            fps: FpsMeter::default(),
        }
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    /// Frames presented so far.
    pub fn presented(&self) -> u64 {
        self.presented
    }

    /// The render size.
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// Renders at `width`x`height` from now on (at least 1x1).
    pub fn resize(&mut self, width: u32, height: u32) {
        let size = clamp_size((width, height));
        if size != self.size {
            self.size = size;
            self.dirty = true;
        }
    }

    /// The options the current state renders with.
    pub fn options(&self) -> RenderOptions {
        RenderOptions {
            size: Some(self.size),
            frame: self.state.frame as f64,
            spin: self.state.angles,
            zoom: self.state.zoom,
            textures: self.state.textures,
            view: None,
            tiles: false,
        }
    }

    /// The key callback.
    pub fn handle_key(&mut self, key: Key) -> baft::Result<Response> {
        let s = &mut self.state;
        match key {
            Key::Up => s.speeds[0] -= 1.0,
            Key::Down => s.speeds[0] += 1.0,
            Key::Left => s.speeds[1] -= 1.0,
            Key::Right => s.speeds[1] += 1.0,
            Key::Pause => s.paused = !s.paused,
            Key::ZoomIn => s.zoom = (s.zoom * 1.25).min(ZOOM_RANGE.1),
            Key::ZoomOut => s.zoom = (s.zoom / 1.25).max(ZOOM_RANGE.0),
            Key::Filter => s.textures.filter = cycle(s.textures.filter, &FILTERS),
            Key::Env => s.textures.env = cycle(s.textures.env, TexEnvMode::ALL),
            Key::Wrap => s.textures.wrap = cycle(s.textures.wrap, Wrap::ALL),
            Key::Save => return self.save().map(Response::Saved),
            Key::Quit => return Ok(Response::Quit),
        }
        self.dirty = true;
        Ok(Response::Changed)
    }

    /// The idle function and the display function: advances the animation
    /// by one frame (unless paused, or this is the first frame) and renders
    /// it into the back buffer, which it returns. Renders nothing when
    /// nothing changed (paused, no key, no resize).
    pub fn step(&mut self) -> baft::Result<&[u32]> {
        if self.shown.is_some() && !self.state.paused {
            let s = &mut self.state;
            s.frame += 1;
            for (angle, speed) in s.angles.iter_mut().zip(s.speeds) {
                *angle = (*angle + speed).rem_euclid(360.0);
            }
            self.dirty = true;
        }
        if self.dirty || self.shown.is_none() {
            self.render()?;
        }
        Ok(&self.back)
    }

    /// The swap: shows the back buffer whole through `presenter`.
    pub fn present(&mut self, presenter: &mut dyn Presenter) -> baft::Result<()> {
        if self.shown.is_none() {
            self.render()?;
        }
        let (width, height) = self.back_size;
        presenter
            .present(width, height, &self.back)
            .map_err(|e| Error::Parameter(format!("cannot draw into the window: {e}")))?;
        self.presented += 1;
        self.fps.tick(Instant::now());
        Ok(())
    }

    /// The window's title: the scene, the rate, the frame and the overrides.
    pub fn title(&self) -> String {
        let s = &self.state;
        let t = &s.textures;
        let or_scene = |name: Option<&'static str>| name.unwrap_or("scene's");
        // While paused nothing is presented, and a rate would stand still.
        let rate = if s.paused {
            "paused".to_string()
        } else {
            format!("{:.1} fps", self.fps.fps())
        };
        format!(
            "{} — {rate} — frame {} — speed x {} y {} °/frame — zoom {} — filter {}, env {}, wrap {}",
            self.name,
            s.frame,
            s.speeds[0],
            s.speeds[1],
            (s.zoom * 1000.0).round() / 1000.0,
            or_scene(t.filter.map(filter_name)),
            or_scene(t.env.map(TexEnvMode::name)),
            or_scene(t.wrap.map(Wrap::name)),
        )
    }

    /// Renders the current state into `shown` and the back buffer.
    fn render(&mut self) -> baft::Result<()> {
        let target = self.scene.render(&self.options(), &self.renderer)?;
        self.back.clear();
        self.back
            .extend(target.pixels().iter().map(|&p| to_0rgb(p)));
        self.back_size = (target.width(), target.height());
        self.shown = Some(target);
        self.dirty = false;
        Ok(())
    }

    /// Writes the frame shown to `baft-frame-NNNN.png` in the save directory.
    fn save(&mut self) -> baft::Result<PathBuf> {
        if self.shown.is_none() {
            self.render()?;
        }
        let path = self
            .save_dir
            .join(format!("baft-frame-{:04}.png", self.state.frame));
        let target = self.shown.as_ref().expect("rendered above");
        baft::output::save_png(target, &path)?;
        Ok(path)
    }
}

/// At least 1x1, at most what a target can hold.
fn clamp_size((width, height): (u32, u32)) -> (u32, u32) {
    let width = width.clamp(1, MAX_TARGET_SIZE);
    let max_height = (MAX_TARGET_PIXELS / u64::from(width)).min(u64::from(MAX_TARGET_SIZE));
    (width, height.clamp(1, max_height as u32))
}

/// The `winit` application around a [`Viewer`].
struct App {
    viewer: Viewer,
    window: Option<Rc<Window>>,
    presenter: Option<SurfacePresenter>,
    /// Quit after this many frames.
    frames: Option<u64>,
    /// Why the loop stopped early.
    error: Option<Error>,
}

impl App {
    fn fail(&mut self, event_loop: &ActiveEventLoop, error: Error) {
        self.error.get_or_insert(error);
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> baft::Result<()> {
        let (window, presenter) =
            SurfacePresenter::open(event_loop, &self.viewer.title(), self.viewer.size())?;
        self.presenter = Some(presenter);
        window.request_redraw();
        self.window = Some(window);
        Ok(())
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> baft::Result<()> {
        let (Some(window), Some(presenter)) = (&self.window, &mut self.presenter) else {
            return Ok(());
        };
        let size = window.inner_size();
        self.viewer.resize(size.width, size.height);
        self.viewer.step()?;
        self.viewer.present(presenter)?;
        window.set_title(&self.viewer.title());
        if self
            .frames
            .is_some_and(|frames| self.viewer.presented() >= frames)
        {
            event_loop.exit();
        }
        Ok(())
    }

    fn key(&mut self, event_loop: &ActiveEventLoop, event: &KeyEvent) {
        if event.state != ElementState::Pressed {
            return;
        }
        let Some(key) = Key::from_winit(&event.logical_key, event.repeat) else {
            return;
        };
        match self.viewer.handle_key(key) {
            Ok(Response::Quit) => event_loop.exit(),
            Ok(Response::Saved(path)) => println!("{}", path.display()),
            Ok(Response::Changed) => {
                if let Some(window) = &self.window {
                    window.request_redraw();
                }
            }
            // A failed save leaves the viewer running.
            Err(e) => eprintln!("baft: {e}"),
        }
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_none()
            && let Err(e) = self.open(event_loop)
        {
            self.fail(event_loop, e);
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                self.viewer.resize(size.width, size.height);
                if let Some(window) = &self.window {
                    window.request_redraw();
                }
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw(event_loop) {
                    self.fail(event_loop, e);
                }
            }
            WindowEvent::KeyboardInput { event, .. } => self.key(event_loop, &event),
            _ => {}
        }
    }

    /// The idle function: while the animation runs, always one more frame.
    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if self.viewer.state().paused {
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::Poll);
            if let Some(window) = &self.window {
                window.request_redraw();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    /// Keeps a copy of every frame presented.
    #[derive(Default)]
    struct Recorder {
        frames: Vec<(u32, u32, Vec<u32>)>,
    }

    impl Presenter for Recorder {
        fn present(&mut self, width: u32, height: u32, pixels: &[u32]) -> Result<(), String> {
            assert_eq!(pixels.len(), (width * height) as usize);
            self.frames.push((width, height, pixels.to_vec()));
            Ok(())
        }
    }

    const SIZE: (u32, u32) = (64, 48);

    fn cube() -> Scene {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/textbook-cube.toml");
        Scene::load(&path).expect("the textbook cube loads")
    }

    fn viewer() -> Viewer {
        Viewer::new(
            cube(),
            Renderer::new(2).expect("a renderer"),
            SIZE,
            std::env::temp_dir(),
        )
    }

    /// `scene.render` as 0RGB pixels.
    fn expected(scene: &Scene, options: &RenderOptions) -> Vec<u32> {
        let target = scene
            .render(options, &Renderer::new(1).expect("a renderer"))
            .expect("renders");
        target.pixels().iter().map(|&p| to_0rgb(p)).collect()
    }

    fn frame_options(frame: f64, spin: [f64; 2]) -> RenderOptions {
        RenderOptions {
            size: Some(SIZE),
            frame,
            spin,
            ..RenderOptions::default()
        }
    }

    /// Steps `n` frames through the window's path, recording them.
    fn run(viewer: &mut Viewer, n: usize) -> Recorder {
        let mut recorder = Recorder::default();
        for _ in 0..n {
            viewer.step().expect("renders");
            viewer.present(&mut recorder).expect("presents");
        }
        recorder
    }

    #[test]
    fn presented_frames_equal_the_scene_rendered_at_their_frame() {
        // The scene without the viewer's mip levels: what `baft render
        // --frame N` draws.
        let scene = cube();
        let mut viewer = viewer();
        let recorder = run(&mut viewer, 4);
        assert_eq!(recorder.frames.len(), 4);
        assert_eq!(viewer.presented(), 4);
        let mut previous: Option<&Vec<u32>> = None;
        for (n, (w, h, pixels)) in recorder.frames.iter().enumerate() {
            assert_eq!((*w, *h), SIZE);
            let want = expected(&scene, &frame_options(n as f64, [0.0; 2]));
            assert!(*pixels == want, "frame {n} differs from scene.render");
            // The cube turns: no two frames alike.
            assert_ne!(Some(pixels), previous, "frame {n} equals frame {}", n - 1);
            previous = Some(pixels);
        }
        assert_eq!(viewer.state().frame, 3);
    }

    #[test]
    fn the_arrows_add_speeds_to_the_angles_each_frame() {
        let scene = cube();
        let mut viewer = viewer();
        for key in [Key::Right, Key::Right, Key::Up] {
            assert_eq!(viewer.handle_key(key).expect("a key"), Response::Changed);
        }
        assert_eq!(viewer.state().speeds, [-1.0, 2.0]);
        let recorder = run(&mut viewer, 4);
        for (k, (_, _, pixels)) in recorder.frames.iter().enumerate() {
            let k = k as f64;
            assert_eq!(viewer.options().size, Some(SIZE));
            let want = expected(&scene, &frame_options(k, [(-k).rem_euclid(360.0), 2.0 * k]));
            assert!(*pixels == want, "frame {k}: not spun by [-k, 2k]");
        }
        assert_eq!(viewer.state().angles, [357.0, 6.0]);
        // Left twice stops the y spin: the angle stays where it is.
        viewer.handle_key(Key::Left).expect("a key");
        viewer.handle_key(Key::Left).expect("a key");
        viewer.handle_key(Key::Down).expect("a key");
        viewer.step().expect("renders");
        assert_eq!(viewer.state().angles, [357.0, 6.0]);
        assert_eq!(viewer.state().frame, 4);
    }

    #[test]
    fn pausing_stops_the_frame_counter_and_the_spin() {
        let mut viewer = viewer();
        viewer.handle_key(Key::Right).expect("a key");
        run(&mut viewer, 3);
        assert_eq!(viewer.state().frame, 2);
        viewer.handle_key(Key::Pause).expect("a key");
        assert!(
            viewer.title().contains(" — paused — frame 2 — "),
            "{}",
            viewer.title()
        );
        let recorder = run(&mut viewer, 3);
        assert_eq!(viewer.state().frame, 2);
        assert_eq!(viewer.state().angles, [0.0, 2.0]);
        assert!(recorder.frames.windows(2).all(|w| w[0] == w[1]));
        // A key while paused still redraws the same frame, zoomed.
        viewer.handle_key(Key::ZoomIn).expect("a key");
        let zoomed = run(&mut viewer, 1);
        assert_eq!(viewer.state().frame, 2);
        assert_ne!(zoomed.frames[0], recorder.frames[0]);
        viewer.handle_key(Key::Pause).expect("a key");
        run(&mut viewer, 2);
        assert_eq!(viewer.state().frame, 4);
        assert_eq!(viewer.state().angles, [0.0, 4.0]);
    }

    #[test]
    fn zoom_scales_the_view_and_renders_what_scene_render_does() {
        let scene = cube();
        let mut viewer = viewer();
        viewer.handle_key(Key::Pause).expect("a key");
        let plain = viewer.step().expect("renders").to_vec();
        viewer.handle_key(Key::ZoomIn).expect("a key");
        viewer.handle_key(Key::ZoomIn).expect("a key");
        assert_eq!(viewer.state().zoom, 1.5625);
        let zoomed = viewer.step().expect("renders").to_vec();
        assert_ne!(plain, zoomed);
        let want = expected(
            &scene,
            &RenderOptions {
                zoom: 1.5625,
                ..frame_options(0.0, [0.0; 2])
            },
        );
        assert!(zoomed == want);
        // Zooming in covers more pixels with the cube than zooming out.
        let background = to_0rgb([255, 255, 255, 255]);
        let covered = |p: &[u32]| p.iter().filter(|&&x| x != background).count();
        viewer.handle_key(Key::ZoomOut).expect("a key");
        viewer.handle_key(Key::ZoomOut).expect("a key");
        assert_eq!(viewer.step().expect("renders"), plain.as_slice());
        viewer.handle_key(Key::ZoomOut).expect("a key");
        let out = viewer.step().expect("renders").to_vec();
        assert!(covered(&zoomed) > covered(&plain) && covered(&plain) > covered(&out));
    }

    /// Presses `key` through a whole cycle; checks the overrides it passes
    /// through, that some of them change the picture, and that the cycle
    /// comes back to the scene's own picture.
    fn check_cycle<T: Copy + PartialEq + std::fmt::Debug>(
        key: Key,
        get: impl Fn(&TextureOverride) -> Option<T>,
        order: &[T],
        name: impl Fn(T) -> &'static str,
    ) {
        let mut viewer = viewer();
        viewer.handle_key(Key::Pause).expect("a key");
        let own = viewer.step().expect("renders").to_vec();
        let mut changed = 0;
        for want in order {
            viewer.handle_key(key).expect("a key");
            assert_eq!(get(&viewer.state().textures).as_ref(), Some(want));
            let pixels = viewer.step().expect("renders");
            changed += usize::from(pixels != own.as_slice());
            let title = viewer.title();
            assert!(title.contains(name(*want)), "{title}");
        }
        assert!(changed > 0, "{key:?}: no override changed the picture");
        viewer.handle_key(key).expect("a key");
        assert_eq!(get(&viewer.state().textures), None);
        assert!(viewer.title().contains("scene's"));
        assert_eq!(viewer.step().expect("renders"), own.as_slice());
    }

    #[test]
    fn the_filter_key_cycles_and_changes_the_picture() {
        check_cycle(Key::Filter, |t| t.filter, &FILTERS, filter_name);
        // Trilinear works: it differs from linear on the minified faces.
        let mut viewer = viewer();
        viewer.handle_key(Key::Pause).expect("a key");
        viewer.handle_key(Key::Filter).expect("a key");
        viewer.handle_key(Key::Filter).expect("a key");
        let linear = viewer.step().expect("renders").to_vec();
        viewer.handle_key(Key::Filter).expect("a key");
        assert_eq!(
            viewer.state().textures.filter,
            Some(FilterChoice::Trilinear)
        );
        assert_ne!(viewer.step().expect("renders"), linear.as_slice());
    }

    #[test]
    fn the_env_key_cycles_and_changes_the_picture() {
        check_cycle(Key::Env, |t| t.env, TexEnvMode::ALL, TexEnvMode::name);
    }

    #[test]
    fn the_wrap_key_cycles_and_changes_the_picture() {
        check_cycle(Key::Wrap, |t| t.wrap, Wrap::ALL, Wrap::name);
    }

    #[test]
    fn resizing_renders_at_the_new_size_at_least_one_pixel() {
        let mut viewer = viewer();
        run(&mut viewer, 1);
        viewer.resize(32, 20);
        let recorder = run(&mut viewer, 1);
        assert_eq!(recorder.frames[0].0, 32);
        assert_eq!(recorder.frames[0].1, 20);
        assert_eq!(recorder.frames[0].2.len(), 32 * 20);
        viewer.resize(0, 0);
        let recorder = run(&mut viewer, 1);
        assert_eq!((recorder.frames[0].0, recorder.frames[0].1), (1, 1));
        assert_eq!(clamp_size((u32::MAX, u32::MAX)).0, MAX_TARGET_SIZE);
        let (w, h) = clamp_size((u32::MAX, u32::MAX));
        assert!(u64::from(w) * u64::from(h) <= MAX_TARGET_PIXELS);
    }

    #[test]
    fn save_writes_the_frame_shown_as_png() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let mut viewer = Viewer::new(
            cube(),
            Renderer::new(1).expect("a renderer"),
            SIZE,
            dir.path().to_path_buf(),
        );
        run(&mut viewer, 3);
        let shown = viewer.step().expect("renders").to_vec();
        let Response::Saved(path) = viewer.handle_key(Key::Save).expect("saves") else {
            panic!("not saved");
        };
        assert_eq!(path, dir.path().join("baft-frame-0003.png"));
        let png = image::open(&path).expect("decodes").to_rgba8();
        assert_eq!(png.dimensions(), SIZE);
        let saved: Vec<u32> = png.pixels().map(|p| to_0rgb(p.0)).collect();
        assert_eq!(saved, shown);
        // Into a directory that does not exist: an error, not a panic.
        let mut lost = Viewer::new(
            cube(),
            Renderer::new(1).expect("a renderer"),
            SIZE,
            dir.path().join("missing"),
        );
        assert!(lost.handle_key(Key::Save).is_err());
    }

    #[test]
    fn quit_and_window_keys() {
        let mut viewer = viewer();
        assert_eq!(viewer.handle_key(Key::Quit).expect("a key"), Response::Quit);
        let ch = |s: &str| WinitKey::Character(s.into());
        assert_eq!(Key::from_winit(&ch("+"), false), Some(Key::ZoomIn));
        assert_eq!(Key::from_winit(&ch("="), false), Some(Key::ZoomIn));
        assert_eq!(Key::from_winit(&ch("-"), true), Some(Key::ZoomOut));
        assert_eq!(Key::from_winit(&ch("Q"), false), Some(Key::Quit));
        assert_eq!(Key::from_winit(&ch("f"), true), None, "no repeats");
        assert_eq!(Key::from_winit(&ch("x"), false), None);
        assert_eq!(
            Key::from_winit(&WinitKey::Named(NamedKey::ArrowRight), true),
            Some(Key::Right)
        );
        assert_eq!(
            Key::from_winit(&WinitKey::Named(NamedKey::Escape), false),
            Some(Key::Quit)
        );
        assert_eq!(
            Key::from_winit(&WinitKey::Named(NamedKey::Space), false),
            Some(Key::Pause)
        );
    }

    #[test]
    fn fps_counts_the_frames_of_the_last_second() {
        let mut meter = FpsMeter::default();
        let t0 = Instant::now();
        assert_eq!(meter.tick(t0), 0.0);
        for i in 1..=30 {
            meter.tick(t0 + Duration::from_millis(i * 20));
        }
        assert!((meter.fps() - 50.0).abs() < 1e-9, "{}", meter.fps());
        // After a pause of two seconds only the new frames count.
        meter.tick(t0 + Duration::from_millis(2600));
        let fps = meter.tick(t0 + Duration::from_millis(2700));
        assert!((fps - 10.0).abs() < 1e-9, "{fps}");
    }

    #[test]
    fn window_errors_are_one_sentence() {
        let e = window_error(
            &"os error at src/platform_impl/linux/mod.rs:800: neither WAYLAND_DISPLAY nor DISPLAY is set.",
        );
        assert_eq!(
            e.to_string(),
            "cannot open a window: neither WAYLAND_DISPLAY nor DISPLAY is set (is DISPLAY set?)"
        );
    }
}

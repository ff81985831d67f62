//! The window: a `softbuffer` surface on a `winit` window, the front
//! buffer of `baft view` and of GLUT-style programs ([`run_glut`]).

use std::num::NonZeroU32;
use std::rc::Rc;

use baft::gl::glut::{self, Glut};
use baft::{Error, Target};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, KeyEvent, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::{Window, WindowId};

/// The one sentence for a window that cannot be opened or drawn into.
pub fn window_error(e: &dyn std::fmt::Display) -> Error {
    let text = e.to_string();
    // winit's OS errors start with the source location: "os error at
    // src/…/mod.rs:123: message"; the user needs only the message.
    let text = match text.strip_prefix("os error at ") {
        Some(rest) => rest.split_once(": ").map_or(rest, |(_, m)| m),
        None => &text,
    };
    Error::Parameter(format!(
        "cannot open a window: {} (is DISPLAY set?)",
        text.trim_end_matches('.')
    ))
}

/// The front buffer: something that shows a whole frame of 0RGB pixels
/// (`0x00RRGGBB`, rows top first).
pub trait Presenter {
    fn present(&mut self, width: u32, height: u32, pixels: &[u32]) -> Result<(), String>;
}

/// RGBA8 to softbuffer's `0x00RRGGBB`.
pub fn to_0rgb([r, g, b, _]: [u8; 4]) -> u32 {
    (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b)
}

/// The window's front buffer.
pub struct SurfacePresenter {
    surface: softbuffer::Surface<Rc<Window>, Rc<Window>>,
}

impl SurfacePresenter {
    pub fn new(surface: softbuffer::Surface<Rc<Window>, Rc<Window>>) -> Self {
        SurfacePresenter { surface }
    }

    /// Opens a window of `width`x`height` titled `title`, with its surface.
    pub fn open(
        event_loop: &ActiveEventLoop,
        title: &str,
        (width, height): (u32, u32),
    ) -> baft::Result<(Rc<Window>, SurfacePresenter)> {
        let attributes = Window::default_attributes()
            .with_title(title)
            .with_inner_size(PhysicalSize::new(width, height));
        let window = Rc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| window_error(&e))?,
        );
        let context = softbuffer::Context::new(window.clone()).map_err(|e| window_error(&e))?;
        let surface =
            softbuffer::Surface::new(&context, window.clone()).map_err(|e| window_error(&e))?;
        Ok((window, SurfacePresenter { surface }))
    }
}

impl Presenter for SurfacePresenter {
    fn present(&mut self, width: u32, height: u32, pixels: &[u32]) -> Result<(), String> {
        let (Some(w), Some(h)) = (NonZeroU32::new(width), NonZeroU32::new(height)) else {
            return Ok(());
        };
        self.surface.resize(w, h).map_err(|e| e.to_string())?;
        let mut buffer = self.surface.buffer_mut().map_err(|e| e.to_string())?;
        buffer.copy_from_slice(pixels);
        buffer.present().map_err(|e| e.to_string())
    }
}

/// `glutMainLoop` in a window titled `title`: GLUT's loop (the display
/// callback when a redisplay is posted, else the idle callback), each
/// frame shown presented, keys to the keyboard and special-key callbacks
/// (Escape closes the window), a resize rebinding the context to the
/// window's size and calling the reshape callback. Stops when the window
/// closes, or after `frames` frames if given; returns the last frame shown.
pub fn run_glut<S>(
    glut: &mut Glut<S>,
    title: &str,
    frames: Option<u64>,
) -> baft::Result<Option<Target>> {
    let event_loop = EventLoop::new().map_err(|e| window_error(&e))?;
    let mut app = GlutApp {
        glut,
        title: title.to_string(),
        window: None,
        presenter: None,
        frames,
        shown: 0,
        pixels: Vec::new(),
        error: None,
    };
    event_loop.run_app(&mut app).map_err(|e| window_error(&e))?;
    if let Some(e) = app.error {
        return Err(e);
    }
    Ok(app.glut.window.front().cloned())
}

struct GlutApp<'g, S> {
    glut: &'g mut Glut<S>,
    title: String,
    window: Option<Rc<Window>>,
    presenter: Option<SurfacePresenter>,
    frames: Option<u64>,
    shown: u64,
    pixels: Vec<u32>,
    error: Option<Error>,
}

impl<S> GlutApp<'_, S> {
    fn fail(&mut self, event_loop: &ActiveEventLoop, error: Error) {
        self.error.get_or_insert(error);
        event_loop.exit();
    }

    /// One turn of GLUT's loop, presenting the frame if one was shown.
    fn turn(&mut self, event_loop: &ActiveEventLoop) -> baft::Result<()> {
        if !self.glut.step()? {
            return Ok(());
        }
        let (Some(frame), Some(presenter)) = (self.glut.window.front(), &mut self.presenter) else {
            return Ok(());
        };
        self.pixels.clear();
        self.pixels
            .extend(frame.pixels().iter().map(|&p| to_0rgb(p)));
        presenter
            .present(frame.width(), frame.height(), &self.pixels)
            .map_err(|e| window_error(&e))?;
        self.shown += 1;
        if self.frames.is_some_and(|n| self.shown >= n) {
            event_loop.exit();
        }
        Ok(())
    }

    fn key(&mut self, event_loop: &ActiveEventLoop, event: &KeyEvent) {
        if event.state != ElementState::Pressed {
            return;
        }
        match &event.logical_key {
            Key::Named(NamedKey::Escape) => event_loop.exit(),
            Key::Named(NamedKey::ArrowLeft) => self.glut.special_key(glut::KEY_LEFT, 0, 0),
            Key::Named(NamedKey::ArrowRight) => self.glut.special_key(glut::KEY_RIGHT, 0, 0),
            Key::Named(NamedKey::ArrowUp) => self.glut.special_key(glut::KEY_UP, 0, 0),
            Key::Named(NamedKey::ArrowDown) => self.glut.special_key(glut::KEY_DOWN, 0, 0),
            Key::Character(c) => {
                if let Some(&b) = c.as_bytes().first().filter(|_| c.len() == 1) {
                    self.glut.key(b, 0, 0);
                }
            }
            _ => {}
        }
    }
}

impl<S> ApplicationHandler for GlutApp<'_, S> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let gl = &self.glut.window.gl;
        match SurfacePresenter::open(event_loop, &self.title, (gl.width(), gl.height())) {
            Ok((window, presenter)) => {
                self.window = Some(window);
                self.presenter = Some(presenter);
                let (w, h) = (gl.width() as i32, gl.height() as i32);
                self.glut.resize(w, h);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                let (w, h) = (size.width.max(1), size.height.max(1));
                let gl = &mut self.glut.window.gl;
                if (w, h) != (gl.width(), gl.height()) {
                    if let Err(e) = gl.rebind(w, h) {
                        return self.fail(event_loop, e);
                    }
                    self.glut.resize(w as i32, h as i32);
                    self.glut.window.post_redisplay();
                }
            }
            WindowEvent::KeyboardInput { event, .. } => self.key(event_loop, &event),
            _ => {}
        }
    }

    /// GLUT's loop runs whenever the window system has nothing else.
    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        event_loop.set_control_flow(ControlFlow::Poll);
        if let Err(e) = self.turn(event_loop) {
            self.fail(event_loop, e);
        }
    }
}

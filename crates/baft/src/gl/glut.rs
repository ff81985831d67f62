//! A GLUT-style runner (issue 9): the callbacks of a GLUT program
//! (display, idle, keyboard, special keys, reshape), `post_redisplay` and
//! `swap_buffers`, driving a [`Context`].
//!
//! A port keeps the C program's globals in one state value `S` and its
//! callbacks as functions of a [`Window`] (`glutPostRedisplay()` is
//! `w.post_redisplay()`, the GL calls go to `w.gl`, the globals to
//! `w.state`). [`Glut::main_loop_headless`] runs the loop for a number of
//! frames without a display, handing each swapped frame to the caller;
//! the same program can be shown in a window by a front end that owns one
//! (`baft-cli` has the window).

use super::Context;
use crate::error::{Error, Result};
use crate::pipeline::Target;

/// `GLUT_RGB`, `GLUT_DOUBLE`, `GLUT_DEPTH` for [`Glut::init_display_mode`].
pub const RGB: u32 = 0;
pub const SINGLE: u32 = 0;
pub const DOUBLE: u32 = 2;
pub const DEPTH: u32 = 16;

/// GLUT's special keys (`GLUT_KEY_LEFT` …) for the special-key callback.
pub const KEY_LEFT: i32 = 100;
pub const KEY_UP: i32 = 101;
pub const KEY_RIGHT: i32 = 102;
pub const KEY_DOWN: i32 = 103;

/// What the callbacks see: the GL context, the program's state, and
/// GLUT's calls for the window.
pub struct Window<S> {
    pub gl: Context,
    pub state: S,
    redisplay: bool,
    double: bool,
    /// The frame shown: the last one swapped (double buffering), or the
    /// framebuffer after each display (single).
    front: Option<Target>,
    frames_shown: u64,
}

impl<S> Window<S> {
    /// `glutPostRedisplay`: the display callback runs once more.
    pub fn post_redisplay(&mut self) {
        self.redisplay = true;
    }

    /// `glutSwapBuffers`: what was drawn becomes the frame shown.
    pub fn swap_buffers(&mut self) {
        self.front = Some(self.gl.framebuffer().clone());
        self.frames_shown += 1;
    }

    /// The frame shown now (`None` before the first).
    pub fn front(&self) -> Option<&Target> {
        self.front.as_ref()
    }
}

/// The callbacks, as GLUT's `glutDisplayFunc` and the others register
/// them.
pub type Display<S> = fn(&mut Window<S>);
pub type Idle<S> = fn(&mut Window<S>);
pub type Keyboard<S> = fn(&mut Window<S>, u8, i32, i32);
pub type Special<S> = fn(&mut Window<S>, i32, i32, i32);
pub type Reshape<S> = fn(&mut Window<S>, i32, i32);

/// A GLUT program: its window and callbacks.
pub struct Glut<S> {
    pub window: Window<S>,
    display: Option<Display<S>>,
    idle: Option<Idle<S>>,
    keyboard: Option<Keyboard<S>>,
    special: Option<Special<S>>,
    reshape: Option<Reshape<S>>,
}

impl<S> Glut<S> {
    /// `glutInit` … `glutCreateWindow`: a `width`x`height` window (the
    /// context's framebuffer) with the program's state.
    pub fn new(width: u32, height: u32, threads: usize, state: S) -> Result<Glut<S>> {
        let renderer = crate::Renderer::new(threads)?;
        Ok(Glut {
            window: Window {
                gl: Context::new(width, height, renderer)?,
                state,
                redisplay: true,
                double: false,
                front: None,
                frames_shown: 0,
            },
            display: None,
            idle: None,
            keyboard: None,
            special: None,
            reshape: None,
        })
    }

    /// `glutInitDisplayMode(DOUBLE | RGB | DEPTH)`: baft always has colour
    /// and depth; `DOUBLE` makes `swap_buffers` the moment a frame is shown.
    pub fn init_display_mode(&mut self, mode: u32) {
        self.window.double = mode & DOUBLE != 0;
    }

    pub fn display_func(&mut self, f: Display<S>) {
        self.display = Some(f);
    }

    pub fn idle_func(&mut self, f: Idle<S>) {
        self.idle = Some(f);
    }

    pub fn keyboard_func(&mut self, f: Keyboard<S>) {
        self.keyboard = Some(f);
    }

    pub fn special_func(&mut self, f: Special<S>) {
        self.special = Some(f);
    }

    pub fn reshape_func(&mut self, f: Reshape<S>) {
        self.reshape = Some(f);
    }

    /// A key press, as the window system delivers it to the keyboard
    /// callback (at window position `x`, `y`).
    pub fn key(&mut self, key: u8, x: i32, y: i32) {
        if let Some(f) = self.keyboard {
            f(&mut self.window, key, x, y);
        }
    }

    /// A special key (`KEY_LEFT` …) for the special-key callback.
    pub fn special_key(&mut self, key: i32, x: i32, y: i32) {
        if let Some(f) = self.special {
            f(&mut self.window, key, x, y);
        }
    }

    /// The window's size changed (GLUT also calls this when the window
    /// first appears).
    pub fn resize(&mut self, width: i32, height: i32) {
        match self.reshape {
            Some(f) => f(&mut self.window, width, height),
            // GLUT's default reshape sets the viewport.
            None => self.window.gl.viewport(0, 0, width, height),
        }
    }

    /// One turn of GLUT's loop: the display callback if a redisplay is
    /// posted, else the idle callback. Returns whether a frame was shown.
    pub fn step(&mut self) -> Result<bool> {
        let w = &mut self.window;
        if w.redisplay {
            w.redisplay = false;
            let display = self.display.ok_or_else(|| {
                Error::Parameter("a GLUT program needs a display callback (glutDisplayFunc)".into())
            })?;
            let before = w.frames_shown;
            display(w);
            if !w.double {
                // Single buffering: what display drew is what is shown.
                w.gl.finish();
                w.front = Some(w.gl.framebuffer().clone());
                w.frames_shown += 1;
            }
            return Ok(w.frames_shown > before);
        }
        match self.idle {
            Some(idle) => idle(w),
            None => {
                return Err(Error::Parameter(
                    "nothing to do: no redisplay was posted and there is no idle callback".into(),
                ));
            }
        }
        Ok(false)
    }

    /// `glutMainLoop` without a display: runs until `frames` frames have
    /// been shown, calling `shown(k, frame)` for each. The window first
    /// gets its reshape, as GLUT gives it when the window appears.
    pub fn main_loop_headless(
        &mut self,
        frames: u64,
        mut shown: impl FnMut(u64, &Target) -> Result<()>,
    ) -> Result<()> {
        let (w, h) = (
            self.window.gl.width() as i32,
            self.window.gl.height() as i32,
        );
        self.resize(w, h);
        let mut k = 0;
        // A program that never shows a frame would loop for ever.
        let mut idle_turns = 0u64;
        while k < frames {
            if self.step()? {
                let frame = self.window.front.as_ref().expect("a frame was shown");
                shown(k, frame)?;
                k += 1;
                idle_turns = 0;
            } else {
                idle_turns += 1;
                if idle_turns > 1_000_000 {
                    return Err(Error::Parameter(
                        "the program shows no new frame (does its idle callback post a redisplay?)"
                            .into(),
                    ));
                }
            }
        }
        Ok(())
    }
}

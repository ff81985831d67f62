//! What the `baft` command shares with programs of its own: the window
//! (`softbuffer` on `winit`), for `baft view` and for GLUT-style GL
//! programs (`baft::gl::glut`) shown on screen.

pub mod window;

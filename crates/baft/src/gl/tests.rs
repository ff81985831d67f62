//! GL's state rules: defaults as GL 1.5's state tables give them, and the
//! errors of chapter 2.5 with the offending call doing nothing.

use super::*;

fn context() -> Context {
    Context::new(32, 24, Renderer::new(1).unwrap()).unwrap()
}

/// A new texture name bound to `TEXTURE_2D` with an RGB level 0 of
/// `width`x`height` texels `rgb`.
fn rgb_texture(gl: &mut Context, width: i32, height: i32, rgb: &[u8]) -> u32 {
    let [name] = gl.gen_textures(1)[..] else {
        unreachable!("one name asked for")
    };
    gl.bind_texture(TEXTURE_2D, name);
    gl.tex_image_2d(
        TEXTURE_2D,
        0,
        RGB as i32,
        width,
        height,
        0,
        RGB,
        UNSIGNED_BYTE,
        rgb,
    );
    name
}

#[test]
fn the_initial_state_is_gls() {
    let mut gl = context();
    assert_eq!(gl.get_error(), NO_ERROR);
    assert_eq!(gl.get_integer(MATRIX_MODE), Some(MODELVIEW as i32));
    for which in [MODELVIEW_MATRIX, PROJECTION_MATRIX, TEXTURE_MATRIX] {
        assert_eq!(gl.get_matrix(which), Mat4::IDENTITY.to_cols_array());
    }
    for depth in [
        MODELVIEW_STACK_DEPTH,
        PROJECTION_STACK_DEPTH,
        TEXTURE_STACK_DEPTH,
    ] {
        assert_eq!(gl.get_integer(depth), Some(1));
    }
    // Table 6.6 onwards: every capability off, the viewport the window.
    for cap in [
        DEPTH_TEST,
        CULL_FACE,
        LIGHTING,
        NORMALIZE,
        BLEND,
        ALPHA_TEST,
        TEXTURE_2D,
        TEXTURE_CUBE_MAP,
        TEXTURE_GEN_S,
        TEXTURE_GEN_Q,
        POLYGON_OFFSET_FILL,
        LIGHT0,
        LIGHT7,
    ] {
        assert!(!gl.is_enabled(cap), "{cap:#x} is on");
    }
    assert_eq!(gl.viewport, Viewport::full(32, 24));
    assert_eq!(gl.current.color, Vec4::ONE);
    assert_eq!(gl.current.normal, Vec3::Z);
    assert_eq!(gl.current.texcoords[0], Vec4::W);
    assert_eq!(gl.depth_func, CompareFunc::Less);
    assert_eq!(gl.cull_mode, CullFace::Back);
    assert_eq!(gl.front_face, FrontFace::Ccw);
    assert_eq!(gl.shade_model, ShadeModel::Smooth);
    assert_eq!(gl.units[0].env.mode, crate::pipeline::TexEnvMode::Modulate);
    assert_eq!(gl.unpack_alignment, 4);
    // Light 0 is white, the others black (table 6.10's diffuse and
    // specular); the material is GL's (0.2 ambient, 0.8 diffuse).
    assert_eq!(gl.lights[0].diffuse, Vec4::ONE);
    assert_eq!(gl.lights[1].diffuse, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(gl.front.diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
    assert_eq!(gl.front.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    // The framebuffer starts black; a clear is black too.
    gl.clear(COLOR_BUFFER_BIT);
    assert!(
        gl.read_pixels(0, 0, 32, 24, RGB, UNSIGNED_BYTE)
            .iter()
            .all(|&b| b == 0)
    );
}

#[test]
fn matrix_stacks_overflow_and_underflow_without_changing() {
    let mut gl = context();
    gl.pop_matrix();
    assert_eq!(gl.get_error(), STACK_UNDERFLOW);
    gl.translatef(1.0, 2.0, 3.0);
    for _ in 1..MODELVIEW_DEPTH {
        gl.push_matrix();
    }
    assert_eq!(gl.get_error(), NO_ERROR);
    assert_eq!(
        gl.get_integer(MODELVIEW_STACK_DEPTH),
        Some(MODELVIEW_DEPTH as i32)
    );
    gl.push_matrix();
    assert_eq!(gl.get_error(), STACK_OVERFLOW);
    assert_eq!(
        gl.get_integer(MODELVIEW_STACK_DEPTH),
        Some(MODELVIEW_DEPTH as i32)
    );
    // The projection and texture stacks have their own depths.
    gl.matrix_mode(TEXTURE);
    for _ in 1..TEXTURE_DEPTH {
        gl.push_matrix();
    }
    gl.push_matrix();
    assert_eq!(gl.get_error(), STACK_OVERFLOW);
    gl.matrix_mode(PROJECTION);
    gl.push_matrix();
    assert_eq!(gl.get_error(), NO_ERROR);
    gl.pop_matrix();
    gl.pop_matrix();
    assert_eq!(gl.get_error(), STACK_UNDERFLOW);
    // Push copies the top; pop restores what was below.
    gl.matrix_mode(MODELVIEW);
    let before = gl.get_matrix(MODELVIEW_MATRIX);
    gl.push_matrix();
    gl.scalef(2.0, 2.0, 2.0);
    gl.pop_matrix();
    assert_eq!(gl.get_matrix(MODELVIEW_MATRIX), before);
    assert_eq!(before[12..15], [1.0, 2.0, 3.0]);
}

#[test]
fn a_bad_enumerant_is_invalid_enum_and_changes_nothing() {
    let mut gl = context();
    gl.matrix_mode(0x1234);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    assert_eq!(gl.get_integer(MATRIX_MODE), Some(MODELVIEW as i32));
    gl.enable(0x1234);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.depth_func(GL_FALSE_ISH);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    assert_eq!(gl.depth_func, CompareFunc::Less);
    gl.begin(POLYGON + 1);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    assert!(gl.begun.is_none());
    // A destination-only factor as a source (§4.1.8) is an enum error.
    gl.blend_func(SRC_COLOR, ZERO);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    assert_eq!(gl.blend_func, (BlendFactor::One, BlendFactor::Zero));
    // A texture name bound as 2-D cannot become a cube map.
    let [name] = gl.gen_textures(1)[..] else {
        unreachable!()
    };
    gl.bind_texture(TEXTURE_2D, name);
    gl.bind_texture(TEXTURE_CUBE_MAP, name);
    assert_eq!(gl.get_error(), INVALID_OPERATION);
    // Sphere maps are for s and t only.
    gl.tex_geni(R, TEXTURE_GEN_MODE, SPHERE_MAP as i32);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    // Values out of range.
    gl.viewport(0, 0, -1, 4);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.lightf(LIGHT0, SPOT_CUTOFF, 95.0);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.clear(0x8000_0000);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.ortho(0.0, 0.0, 0.0, 1.0, 0.0, 1.0);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    assert_eq!(
        gl.get_matrix(MODELVIEW_MATRIX),
        Mat4::IDENTITY.to_cols_array()
    );
}

/// A value GL never accepts as a comparison function.
const GL_FALSE_ISH: GLenum = 0;

#[test]
fn calls_between_begin_and_end_are_invalid_operations() {
    let mut gl = context();
    gl.begin(TRIANGLES);
    // Vertex attributes are allowed …
    gl.color3f(1.0, 0.0, 0.0);
    gl.tex_coord2f(0.5, 0.5);
    gl.normal3f(0.0, 1.0, 0.0);
    gl.vertex3f(0.0, 0.0, 0.0);
    gl.materialf(FRONT, SHININESS, 10.0);
    // … state changes are not, and do nothing.
    gl.enable(DEPTH_TEST);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.begin(QUADS);
    // GetError itself is one, returning 0; the first error is kept.
    assert_eq!(gl.get_error(), NO_ERROR);
    gl.end();
    assert_eq!(gl.get_error(), INVALID_OPERATION);
    assert_eq!(gl.get_error(), NO_ERROR);
    assert!(!gl.is_enabled(DEPTH_TEST));
    assert_eq!(gl.get_integer(MATRIX_MODE), Some(MODELVIEW as i32));
    // End without Begin.
    gl.end();
    assert_eq!(gl.get_error(), INVALID_OPERATION);
}

#[test]
fn only_the_first_error_is_kept_until_read() {
    let mut gl = context();
    gl.pop_matrix();
    gl.matrix_mode(0x1234);
    assert_eq!(gl.get_error(), STACK_UNDERFLOW);
    assert_eq!(gl.get_error(), NO_ERROR);
}

/// A quad drawn through the context reaches the framebuffer with its
/// texture, REPLACE, NEAREST: the pixel centres read the texels below them.
#[test]
fn a_textured_quad_is_drawn_through_the_pipeline() {
    let mut gl = context();
    gl.pixel_storei(UNPACK_ALIGNMENT, 1);
    // 2x2: red, green (row t = 0), blue, white (row t = 1).
    let texels = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255];
    rgb_texture(&mut gl, 2, 2, &texels);
    gl.tex_parameteri(TEXTURE_2D, TEXTURE_MIN_FILTER, NEAREST as i32);
    gl.tex_parameteri(TEXTURE_2D, TEXTURE_MAG_FILTER, NEAREST as i32);
    gl.tex_envi(TEXTURE_ENV, TEXTURE_ENV_MODE, REPLACE as i32);
    gl.enable(TEXTURE_2D);
    gl.matrix_mode(PROJECTION);
    gl.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.begin(QUADS);
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        gl.tex_coord2f(s, t);
        gl.vertex2f(s, t);
    }
    gl.end();
    assert_eq!(gl.get_error(), NO_ERROR);
    let pixels = gl.read_pixels(0, 0, 32, 24, RGB, UNSIGNED_BYTE);
    // Rows bottom first: (4, 4) is in the red texel, (28, 20) in white.
    let at = |x: usize, y: usize| &pixels[3 * (y * 32 + x)..][..3];
    assert_eq!(at(4, 4), [255, 0, 0]);
    assert_eq!(at(28, 4), [0, 255, 0]);
    assert_eq!(at(4, 20), [0, 0, 255]);
    assert_eq!(at(28, 20), [255, 255, 255]);
    // Without texturing the vertex colour (white by default) is drawn.
    gl.disable(TEXTURE_2D);
    gl.color3f(0.0, 0.5, 0.0);
    gl.begin(TRIANGLES);
    gl.vertex2f(0.0, 0.0);
    gl.vertex2f(1.0, 0.0);
    gl.vertex2f(0.0, 1.0);
    gl.end();
    let pixels = gl.read_pixels(0, 0, 32, 24, RGB, UNSIGNED_BYTE);
    assert_eq!(&pixels[3 * (2 * 32 + 2)..][..3], [0, 128, 0]);
}

/// An incomplete mipmap chain turns the unit off (GL 1.5 §3.8.10), and
/// completing it turns it on.
#[test]
fn an_incomplete_mipmap_chain_disables_texturing() {
    let mut gl = context();
    rgb_texture(&mut gl, 2, 2, &[9; 16]);
    gl.enable(TEXTURE_2D);
    // The default minification filter is NEAREST_MIPMAP_LINEAR.
    assert!(gl.texture_units().is_empty());
    gl.tex_image_2d(
        TEXTURE_2D,
        1,
        RGB as i32,
        1,
        1,
        0,
        RGB,
        UNSIGNED_BYTE,
        &[9; 4],
    );
    assert_eq!(gl.texture_units().len(), 1);
    assert_eq!(gl.texture_units()[0].1.texture.levels().len(), 2);
    gl.tex_parameteri(TEXTURE_2D, TEXTURE_MIN_FILTER, LINEAR as i32);
    assert_eq!(gl.texture_units()[0].1.texture.levels().len(), 1);
}

/// The GLUT-style loop: display when a redisplay is posted, idle
/// otherwise; keys reach the keyboard callback; without a reshape the
/// viewport follows the window; double buffering shows a frame at the swap.
#[test]
fn the_glut_loop_runs_display_and_idle_as_glut_does() {
    use super::glut::{self, Glut, Window};
    struct Count {
        displays: u32,
        idles: u32,
        speed: i32,
    }
    fn display(w: &mut Window<Count>) {
        w.state.displays += 1;
        w.gl.clear_color(0.0, w.state.displays as f32 / 10.0, 0.0, 1.0);
        w.gl.clear(COLOR_BUFFER_BIT);
        w.swap_buffers();
    }
    fn idle(w: &mut Window<Count>) {
        w.state.idles += 1;
        // Redisplay every other idle turn.
        if w.state.idles.is_multiple_of(2) {
            w.post_redisplay();
        }
    }
    fn keyboard(w: &mut Window<Count>, key: u8, _: i32, _: i32) {
        if key == b'x' {
            w.state.speed += 1;
        }
    }
    let state = Count {
        displays: 0,
        idles: 0,
        speed: 0,
    };
    let mut g = Glut::new(16, 8, 1, state).unwrap();
    g.init_display_mode(glut::DOUBLE | glut::RGB | glut::DEPTH);
    g.display_func(display);
    g.idle_func(idle);
    g.keyboard_func(keyboard);
    let mut greens = Vec::new();
    g.main_loop_headless(3, |_, frame| {
        greens.push(frame.pixel(0, 0)[1]);
        Ok(())
    })
    .unwrap();
    // The first display comes unasked (the window appears), then one per
    // two idle turns.
    assert_eq!((g.window.state.displays, g.window.state.idles), (3, 4));
    assert_eq!(greens, [26, 51, 77]);
    g.key(b'x', 0, 0);
    g.key(b'q', 0, 0);
    assert_eq!(g.window.state.speed, 1);
    assert_eq!(g.window.gl.viewport, Viewport::full(16, 8));
    g.resize(8, 4);
    assert_eq!(g.window.gl.viewport, Viewport::full(8, 4));

    // A program without a display callback is told so.
    let mut bare = Glut::new(4, 4, 1, ()).unwrap();
    let e = bare.main_loop_headless(1, |_, _| Ok(())).unwrap_err();
    assert!(e.to_string().contains("glutDisplayFunc"), "{e}");
}

/// glClear writes through the colour, depth and stencil masks and only
/// inside the scissor box when the scissor test is on (GL 1.5 §4.2.3).
#[test]
fn clears_obey_the_masks_and_the_scissor_box() {
    let mut gl = context(); // 32x24
    // One pixel, its row padded to PACK_ALIGNMENT (4): the first three bytes.
    let at = |gl: &mut Context, x: i32, y: i32| {
        gl.read_pixels(x, y, 1, 1, RGB, UNSIGNED_BYTE)[..3].to_vec()
    };
    gl.clear_color(1.0, 0.0, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    // The box x 4..12, y 2..6 (window coordinates, y up).
    gl.scissor(4, 2, 8, 4);
    gl.enable(SCISSOR_TEST);
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    assert_eq!(at(&mut gl, 5, 3), [0, 255, 0]);
    assert_eq!(at(&mut gl, 11, 5), [0, 255, 0]);
    for (x, y) in [(3, 3), (12, 3), (5, 1), (5, 6), (20, 20)] {
        assert_eq!(
            at(&mut gl, x, y),
            [255, 0, 0],
            "({x}, {y}) is outside the box"
        );
    }
    gl.disable(SCISSOR_TEST);
    // Red masked off: only green and blue change.
    gl.color_mask(false, true, true, true);
    gl.clear_color(0.0, 0.0, 1.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    assert_eq!(at(&mut gl, 20, 20), [255, 0, 255]);
    assert_eq!(at(&mut gl, 5, 3), [0, 0, 255]);
    gl.color_mask(true, true, true, true);
    // A depth clear with depth writes off leaves the depth buffer.
    gl.clear_depth(0.25);
    gl.depth_mask(false);
    gl.clear(DEPTH_BUFFER_BIT);
    assert!(gl.framebuffer().depths().iter().all(|&d| d == 1.0));
    gl.depth_mask(true);
    gl.clear(DEPTH_BUFFER_BIT);
    assert!(gl.framebuffer().depths().iter().all(|&d| d == 0.25));
}

/// A unit that is off before an enabled one: the enabled unit still reads
/// its own coordinates (here unit 1's, given with glMultiTexCoord).
#[test]
fn an_enabled_unit_reads_its_own_coordinates_after_one_that_is_off() {
    let mut gl = context();
    gl.pixel_storei(UNPACK_ALIGNMENT, 1);
    gl.active_texture(TEXTURE1);
    // 2x1: black, white.
    rgb_texture(&mut gl, 2, 1, &[0, 0, 0, 255, 255, 255]);
    gl.tex_parameteri(TEXTURE_2D, TEXTURE_MIN_FILTER, NEAREST as i32);
    gl.tex_parameteri(TEXTURE_2D, TEXTURE_MAG_FILTER, NEAREST as i32);
    gl.tex_envi(TEXTURE_ENV, TEXTURE_ENV_MODE, REPLACE as i32);
    gl.enable(TEXTURE_2D);
    gl.matrix_mode(PROJECTION);
    gl.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.begin(QUADS);
    for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        // Unit 0's coordinates would read black everywhere; unit 1's white.
        gl.tex_coord2f(0.25, 0.5);
        gl.multi_tex_coord2f(TEXTURE1, 0.75, 0.5);
        gl.vertex2f(x, y);
    }
    gl.end();
    assert_eq!(gl.get_error(), NO_ERROR);
    let p = gl.read_pixels(16, 12, 1, 1, RGB, UNSIGNED_BYTE);
    assert_eq!(p[..3], [255, 255, 255]);
}

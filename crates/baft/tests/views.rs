//! The learning views (`FragmentView`): what they write, checked against
//! what the lecture's formulas say it must be.

mod common;

use std::sync::Arc;

use glam::{Vec3, Vec4};

use baft::pipeline::{
    DrawState, FragmentView, Frame, MIP_COLORS, OVERDRAW_COLORS, Primitive, Renderer, Target,
    TextureUnit, Vertex,
};
use baft::scene::RenderOptions;
use baft::texture::{Format, SamplerParams, TexImage, Texture};
use baft::transform;

const W: u32 = 64;
const H: u32 = 48;

/// A screen-filling quad facing the camera, texture coordinates
/// (0, 0)–(`s1`, `t1`) from the bottom-left corner, drawn with `view`.
fn quad_target(view: Option<FragmentView>, s1: f32, t1: f32) -> Target {
    let texels = (0..16).map(|i| [i as u8 * 16, 128, 64, 255]).collect();
    let texture = Arc::new(Texture::new(
        Format::Rgb,
        TexImage::new(4, 4, texels).unwrap(),
    ));
    let mut state = DrawState::new(W, H);
    state.projection = transform::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    state
        .textures
        .push(TextureUnit::new(texture, SamplerParams::default_nearest()));
    state.view = view;
    let (w, h) = (W as f32, H as f32);
    let quad = [
        Vertex::new(0.0, 0.0, 0.0).tex(0.0, 0.0),
        Vertex::new(w, 0.0, 0.0).tex(s1, 0.0),
        Vertex::new(w, h, 0.0).tex(s1, t1),
        Vertex::new(0.0, h, 0.0).tex(0.0, t1),
    ];
    draw_on_blue(&state, Primitive::Quads, &quad)
}

/// `vertices` drawn with `state` over the W x H target cleared to blue.
fn draw_on_blue(state: &DrawState, primitive: Primitive, vertices: &[Vertex]) -> Target {
    let mut target = Target::new(W, H).unwrap();
    target.clear_color(Vec4::new(0.0, 0.0, 1.0, 1.0));
    let mut frame = Frame::for_target(&target);
    frame.draw(state, primitive, vertices);
    Renderer::new(1)
        .unwrap()
        .render(&frame, &mut target)
        .unwrap();
    target
}

/// The uv view of a screen-aligned quad: at window pixel (x, y), s and t
/// are the pixel centre's fraction of the quad, times the repeats; the
/// view writes their fractional parts as red and green, rounded to 8 bits.
#[test]
fn the_uv_view_writes_the_coordinates_fractions() {
    for (s1, t1) in [(1.0f32, 1.0f32), (3.0, 2.0)] {
        let target = quad_target(Some(FragmentView::TexCoords), s1, t1);
        for (x, y) in [(0u32, 0u32), (5, 40), (31, 17), (50, 3), (63, 47)] {
            let s = (x as f32 + 0.5) / W as f32 * s1;
            let t = (y as f32 + 0.5) / H as f32 * t1;
            let want = [s - s.floor(), t - t.floor()].map(|v| (v * 255.0).round() as i32);
            // Rows are stored top first; window y counts up.
            let got = target.pixel(x, H - 1 - y);
            for (c, w) in want.iter().enumerate() {
                assert!(
                    (i32::from(got[c]) - w).abs() <= 1,
                    "repeats ({s1}, {t1}), pixel ({x}, {y}), channel {c}: {} not {w}",
                    got[c]
                );
            }
            assert_eq!(got[2], 0, "blue is 0 in the uv view");
        }
    }
}

/// Without a view the same draw is the picture (the view is not on by
/// default, and switching it off leaves nothing behind).
#[test]
fn no_view_is_the_picture() {
    let picture = quad_target(None, 1.0, 1.0);
    let viewed = quad_target(Some(FragmentView::TexCoords), 1.0, 1.0);
    assert_ne!(picture.pixels(), viewed.pixels());
    // Texel (i, j) of the 4x4 texture has red 16·(4j + i), blue 64.
    let p = picture.pixel(0, H - 1);
    assert_eq!((p[0], p[1], p[2]), (0, 128, 64));
}

/// Distance from `rgb` to the nearest point of the mip bands' blends:
/// the level (with λ's fraction) the pixel shows.
fn level_shown(rgb: [u8; 4]) -> f32 {
    let p = Vec3::new(rgb[0] as f32, rgb[1] as f32, rgb[2] as f32) / 255.0;
    let band = |d: usize| Vec3::from_array(MIP_COLORS[d]);
    let mut best = (f32::INFINITY, 0.0);
    for d in 0..MIP_COLORS.len() - 1 {
        for k in 0..=20 {
            let f = k as f32 / 20.0;
            let e = (band(d).lerp(band(d + 1), f) - p).length();
            if e < best.0 {
                best = (e, d as f32 + f);
            }
        }
    }
    assert!(best.0 < 0.05, "{rgb:?} is no mip band's colour");
    best.1
}

/// The mip view of the lecture's floor: levels increase towards the
/// horizon, as λ does with distance (digest §11).
#[test]
fn the_mip_view_of_the_floor_rises_towards_the_horizon() {
    let options = RenderOptions {
        view: Some(FragmentView::MipLevel),
        ..RenderOptions::default()
    };
    let target = common::render_with("examples/reference/floor_mandrill_mipmap.toml", 1, options);
    let (w, h) = (target.width(), target.height());
    let background = target.pixel(w / 2, 0);
    // The centre column from the bottom row up to the horizon.
    let mut levels = Vec::new();
    for y in (0..h).rev() {
        let p = target.pixel(w / 2, y);
        if p == background {
            break;
        }
        levels.push(level_shown(p));
    }
    assert!(
        levels.len() > h as usize / 4,
        "the floor fills the bottom of the picture"
    );
    for pair in levels.windows(2) {
        assert!(pair[1] >= pair[0] - 0.1, "levels fall going up: {pair:?}");
    }
    let (first, last) = (levels[0], levels[levels.len() - 1]);
    assert!(
        last - first >= 3.0,
        "levels {first} at the bottom, {last} at the horizon"
    );
}

/// The depth view turns window depth back into eye distance: three
/// squares facing the camera at distances 2, 3.5 and 5 are black, the
/// grey halfway (3.5 is halfway from 2 to 5 in distance, not in window
/// depth, where it sits at 0.71 of the way) and light grey (0.9).
#[test]
fn the_depth_view_is_linear_in_eye_distance() {
    let (near, far, half) = (1.0f64, 10.0f64, (30.0f64).to_radians().tan());
    let mut objects = String::new();
    for (k, (u, d)) in [(-0.6f64, 2.0f64), (0.0, 3.5), (0.6, 5.0)]
        .iter()
        .enumerate()
    {
        let (cx, r) = (u * half * d, 0.15 * half * d);
        let corner =
            |sx: f64, sy: f64| format!("{{ position = [{}, {}, {}] }}", cx + sx * r, sy * r, -d);
        objects += &format!(
            "[[objects]]\nname = \"square{k}\"\nblocks = [{{ primitive = \"quads\", vertices = [{}, {}, {}, {}] }}]\n",
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0)
        );
    }
    let scene = common::load_text(&format!(
        "[output]\nsize = [96, 96]\nbackground = [0.0, 0.0, 0.0]\n\
         [camera]\nperspective = {{ fovy = 60.0, near = {near}, far = {far} }}\n\
         look_at = {{ eye = [0.0, 0.0, 0.0], center = [0.0, 0.0, -1.0] }}\n{objects}"
    ));
    let renderer = Renderer::new(1).unwrap();
    let picture = scene
        .depth_view(&RenderOptions::default(), &renderer)
        .unwrap();
    let grey = |x: u32| picture.texels()[(48 * 96 + x) as usize][0];
    let want = [0u8, 115, 230];
    for (x, w) in [19u32, 48, 76].iter().zip(want) {
        let g = grey(*x);
        assert!(g.abs_diff(w) <= 1, "pixel {x}: {g}, not {w}");
    }
    assert_eq!(grey(2), 255, "the background is white");
}

/// A checkered square 3 units in front of a perspective camera, turned
/// `tilt` degrees about x, rendered with `view`.
fn square(tilt: f64, view: Option<FragmentView>) -> Target {
    square_with(tilt, view, &Renderer::new(1).unwrap())
}

/// [`square`] rendered by `renderer`.
fn square_with(tilt: f64, view: Option<FragmentView>, renderer: &Renderer) -> Target {
    let scene = common::load_text(&format!(
        "[output]\nsize = [96, 96]\nbackground = [0.0, 0.0, 1.0]\n\
         [camera]\nperspective = {{ fovy = 60.0, near = 0.5, far = 10.0 }}\n\
         look_at = {{ eye = [0.0, 0.0, 3.0], center = [0.0, 0.0, 0.0] }}\n\
         [textures.checks]\nprocedural = \"checkerboard\"\nfilter = \"nearest\"\n\
         [[objects]]\nname = \"square\"\ntexture = \"checks\"\ntexture_env = \"replace\"\n\
         transform = [{{ rotate = {tilt}, axis = [1.0, 0.0, 0.0] }}]\n\
         blocks = [{{ primitive = \"quads\", vertices = [\n\
           {{ position = [-1.0, -1.0, 0.0], texcoord = [0.0, 0.0] }},\n\
           {{ position = [1.0, -1.0, 0.0], texcoord = [1.0, 0.0] }},\n\
           {{ position = [1.0, 1.0, 0.0], texcoord = [1.0, 1.0] }},\n\
           {{ position = [-1.0, 1.0, 0.0], texcoord = [0.0, 1.0] }} ] }}]\n"
    ));
    let options = RenderOptions {
        view,
        ..RenderOptions::default()
    };
    scene.render(&options, renderer).unwrap()
}

/// Pixels whose colours differ between two pictures.
fn differing(a: &Target, b: &Target) -> usize {
    a.pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| p != q)
        .count()
}

/// The affine view is the lecture's figure 4: facing the camera (all
/// vertices at one depth) affine and perspective-correct interpolation
/// agree; tilted, straight texture lines bend and the pictures differ.
#[test]
fn the_affine_view_differs_only_under_perspective() {
    let affine = Some(FragmentView::Affine);
    let facing = differing(&square(0.0, None), &square(0.0, affine));
    assert!(
        facing <= 96 * 96 / 1000,
        "{facing} pixels differ facing the camera"
    );
    let tilted = differing(&square(-60.0, None), &square(-60.0, affine));
    assert!(
        tilted >= 96 * 96 / 20,
        "only {tilted} pixels differ when tilted"
    );
    // The view changes interpolation, not what is drawn: the same pixels
    // are covered (the background is blue, the square black and white).
    let covered = |t: &Target| {
        t.pixels()
            .iter()
            .filter(|p| p[2] != 255 || p[0] == 255)
            .count()
    };
    assert_eq!(
        covered(&square(-60.0, None)),
        covered(&square(-60.0, affine))
    );
    // The fast path draws the affine planes as the reference path does.
    let reference = Renderer::new(1).unwrap().with_fast_paths(false);
    let slow = square_with(-60.0, affine, &reference);
    assert_eq!(square(-60.0, affine).pixels(), slow.pixels());
}

/// The overdraw view counts the fragments of each pixel, hidden ones too:
/// three overlapping squares (the depth test on, each nearer than the
/// last) give 0, 1, 2 and 3 where the lecture's painter would see one.
#[test]
fn the_overdraw_view_counts_every_fragment() {
    let mut objects = String::new();
    for (k, (x0, x1, z)) in [(-0.9, 0.3, -0.5), (-0.3, 0.9, 0.0), (-0.1, 0.1, 0.5)]
        .iter()
        .enumerate()
    {
        objects += &format!(
            "[[objects]]\nname = \"square{k}\"\nblocks = [{{ primitive = \"quads\", vertices = [\
             {{ position = [{x0}, -0.5, {z}] }}, {{ position = [{x1}, -0.5, {z}] }}, \
             {{ position = [{x1}, 0.5, {z}] }}, {{ position = [{x0}, 0.5, {z}] }}] }}]\n"
        );
    }
    let scene = common::load_text(&format!(
        "[output]\nsize = [100, 100]\nbackground = [0.3, 0.3, 0.3]\n\
         [camera]\northo = {{ left = -1.0, right = 1.0, bottom = -1.0, top = 1.0, near = -1.0, far = 1.0 }}\n\
         {objects}"
    ));
    let options = RenderOptions {
        view: Some(FragmentView::Overdraw),
        ..RenderOptions::default()
    };
    let target = scene.render(&options, &Renderer::new(2).unwrap()).unwrap();
    for (x, n) in [(3u32, 0usize), (20, 1), (50, 3), (60, 2), (80, 1), (97, 0)] {
        let p = target.pixel(x, 50);
        assert_eq!(
            [p[0], p[1], p[2]],
            OVERDRAW_COLORS[n],
            "pixel ({x}, 50): {n} fragments"
        );
        assert_eq!(usize::from(p[3]), n, "the count, in alpha");
    }
}

/// The normals view writes (n + 1) / 2 of the eye-space normal: squares
/// whose vertices point at the camera, to the right and downwards (the
/// modelview the identity, so eye space is object space).
#[test]
fn the_normals_view_writes_the_eye_space_normal() {
    let mut state = DrawState::new(W, H);
    state.projection = transform::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    state.view = Some(FragmentView::Normals);
    let mut target = Target::new(W, H).unwrap();
    let mut frame = Frame::for_target(&target);
    let cases = [
        (Vec3::Z, [128u8, 128, 255]),
        (Vec3::X, [255, 128, 128]),
        (Vec3::NEG_Y, [128, 0, 128]),
    ];
    for (k, (n, _)) in cases.iter().enumerate() {
        let x0 = 4.0 + 20.0 * k as f32;
        let square = [(x0, 4.0), (x0 + 16.0, 4.0), (x0 + 16.0, 20.0), (x0, 20.0)]
            .map(|(x, y)| Vertex::new(x, y, 0.0).normal(*n * 3.0));
        frame.draw(&state, Primitive::Quads, &square);
    }
    Renderer::new(1)
        .unwrap()
        .render(&frame, &mut target)
        .unwrap();
    for (k, (n, want)) in cases.iter().enumerate() {
        let p = target.pixel(12 + 20 * k as u32, H - 1 - 12);
        assert_eq!([p[0], p[1], p[2]], *want, "normal {n}");
    }
}

/// The tiles view: every band of `BAND_ROWS` rows has a dark top row and
/// the picture under 40% of one thread's colour, the same for the whole
/// band; with one thread, all of them thread 0's.
#[test]
fn the_tiles_view_tints_each_band_by_its_thread() {
    use baft::pipeline::{BAND_ROWS, THREAD_COLORS};
    let scene = common::load_text(
        "[output]\nsize = [40, 70]\nbackground = [0.2, 0.4, 0.6]\n\
         [camera]\northo = { left = -1.0, right = 1.0, bottom = -1.0, top = 1.0, near = -1.0, far = 1.0 }\n\
         [[objects]]\nname = \"tri\"\nblocks = [{ primitive = \"triangles\", vertices = [\
         { position = [-0.8, -0.9], color = [1.0, 0.8, 0.1] }, { position = [0.9, -0.2], color = [0.1, 0.9, 0.3] }, \
         { position = [-0.2, 0.9], color = [0.9, 0.1, 0.7] }] }]\n",
    );
    for threads in [1, 2] {
        let renderer = Renderer::new(threads).unwrap();
        let picture = scene.render(&RenderOptions::default(), &renderer).unwrap();
        let options = RenderOptions {
            tiles: true,
            ..RenderOptions::default()
        };
        let tiles = scene.render(&options, &renderer).unwrap();
        let (w, h) = (tiles.width(), tiles.height());
        let mut used = std::collections::BTreeSet::new();
        for band in 0..h.div_ceil(BAND_ROWS) {
            let rows = band * BAND_ROWS..((band + 1) * BAND_ROWS).min(h);
            let tinted = |c: [u8; 3]| {
                rows.clone().skip(1).all(|y| {
                    (0..w).all(|x| {
                        let (p, q) = (picture.pixel(x, y), tiles.pixel(x, y));
                        (0..3).all(|k| {
                            u16::from(q[k]) == (u16::from(p[k]) * 3 + u16::from(c[k]) * 2 + 2) / 5
                        })
                    })
                })
            };
            let thread = (0..THREAD_COLORS.len()).find(|&t| tinted(THREAD_COLORS[t]));
            let thread = thread.unwrap_or_else(|| panic!("band {band} is no thread's tint"));
            used.insert(thread);
            for x in 0..w {
                assert_eq!(
                    tiles.pixel(x, rows.start),
                    [0, 0, 0, 255],
                    "band {band}'s top row"
                );
            }
        }
        assert!(used.len() <= threads, "{used:?} with {threads} threads");
        if threads == 1 {
            assert_eq!(used, [0].into(), "one thread renders every band");
        }
    }
}

/// A flat grey triangle drawn with `view` (window coordinates, an
/// orthographic camera over the 64x48 target), culling back faces.
fn triangle_target(corners: [(f32, f32); 3], view: Option<FragmentView>) -> Target {
    let mut state = DrawState::new(W, H);
    state.projection = transform::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    state.cull = Some(baft::pipeline::CullFace::Back);
    state.view = view;
    let vertices = corners.map(|(x, y)| Vertex::new(x, y, 0.0).color(Vec4::splat(0.5)));
    draw_on_blue(&state, Primitive::Triangles, &vertices)
}

/// The wireframe view draws a triangle's edges over the picture and the
/// edge clipping made (here along the left plane, x = 0 in the window)
/// in its own colour; everywhere else it is the picture. A triangle wholly
/// inside has no clipped edge, and a culled one no edges at all.
#[test]
fn the_wireframe_view_marks_the_edges_clipping_made() {
    use baft::pipeline::WIREFRAME_COLORS;
    let rgb = |t: &Target, x: u32, y: u32| {
        let p = t.pixel(x, H - 1 - y);
        [p[0], p[1], p[2]]
    };
    let count = |t: &Target, c: [u8; 3]| {
        (0..W)
            .flat_map(|x| (0..H).map(move |y| (x, y)))
            .filter(|&(x, y)| rgb(t, x, y) == c)
            .count()
    };
    let [edge, made] = WIREFRAME_COLORS;

    // Counter-clockwise, its left part cut off by x = 0 between the bottom
    // edge (y = 8.5, through pixel centres) and the hypotenuse, which meets
    // x = 0 at y = 38.5 − 30·20/70 ≈ 29.9.
    let crossing = [(-20.0, 8.5), (50.0, 8.5), (-20.0, 38.5)];
    let picture = triangle_target(crossing, None);
    let wire = triangle_target(crossing, Some(FragmentView::Wireframe));
    for y in 9..29 {
        assert_eq!(rgb(&wire, 0, y), made, "column 0, row {y}");
    }
    assert_eq!(rgb(&wire, 30, 8), edge, "the bottom edge");
    assert_eq!(rgb(&wire, 20, 21), edge, "the hypotenuse at x = 20");
    // Off the edges, the picture.
    for (x, y) in [(5, 12), (20, 14), (40, 40), (60, 2)] {
        assert_eq!(rgb(&wire, x, y), rgb(&picture, x, y), "pixel ({x}, {y})");
    }
    let clipped = count(&wire, made);
    assert!(
        (20..=23).contains(&clipped),
        "{clipped} pixels of the clipped edge"
    );
    // Every marked pixel is on an edge: the bottom, the hypotenuse or x = 0.
    let hypotenuse = |x: f32, y: f32| (3.0 * x + 7.0 * y - 209.5).abs() / 58f32.sqrt();
    for x in 0..W {
        for y in 0..H {
            let c = rgb(&wire, x, y);
            if c == edge || c == made {
                let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                let near = (cy - 8.5).abs() <= 1.0 || hypotenuse(cx, cy) <= 1.0 || cx <= 1.0;
                assert!(near, "({x}, {y}) is marked off every edge");
            }
        }
    }

    let inside = [(10.0, 8.0), (50.0, 8.0), (10.0, 38.0)];
    let wire = triangle_target(inside, Some(FragmentView::Wireframe));
    assert_eq!(
        count(&wire, made),
        0,
        "a triangle inside has no clipped edge"
    );
    // 40 columns of the bottom and the hypotenuse, 30 rows of the left.
    let edges = count(&wire, edge);
    assert!((105..=110).contains(&edges), "{edges} edge pixels");

    let clockwise = [(10.0, 8.0), (10.0, 38.0), (50.0, 8.0)];
    let wire = triangle_target(clockwise, Some(FragmentView::Wireframe));
    assert_eq!(
        count(&wire, edge) + count(&wire, made),
        0,
        "culled: no edges"
    );
}

//! Figure 11: any sub-rectangle of texture space mapped onto a polygon,
//! coordinates outside [0, 1] included (digest §2). Left, texture space
//! with the texture repeated around the unit square and three
//! rectangles marked; right, the three polygons baft draws with them.

use std::sync::Arc;

use super::canvas::{Anchor, Canvas};
use crate::error::Result;
use crate::pipeline::{
    DrawState, Frame, Primitive, Renderer, Target, TexEnvMode, TextureUnit, Vertex,
};
use crate::texture::{Format, MagFilter, SamplerParams, TexImage, Texture};
use crate::transform;

/// A side of the panels, in pixels.
const SIDE: u32 = 320;
/// Texture space shown on the left: s and t from `LO` to `HI`.
const LO: f32 = -0.5;
const HI: f32 = 1.5;

/// The rectangles' colours.
const COLORS: [[u8; 3]; 3] = [[230, 30, 30], [0, 110, 230], [240, 160, 0]];

/// The sub-rectangles, `[s0, t0, s1, t1]`: the top-left part of the
/// texture, all of it, and one reaching past s = 1 and below t = 0 (the
/// texture repeats there).
pub const RECTANGLES: [[f32; 4]; 3] = [
    [0.05, 0.5, 0.5, 0.95],
    [0.0, 0.0, 1.0, 1.0],
    [0.7, -0.35, 1.35, 0.3],
];

/// The polygons they map onto, in the right panel's pixels (x right, y
/// up), corners in the order (s0, t0), (s1, t0), (s1, t1), (s0, t1).
pub const POLYGONS: [[[f32; 2]; 4]; 3] = [
    [[30.0, 190.0], [120.0, 160.0], [150.0, 250.0], [60.0, 280.0]],
    [
        [170.0, 170.0],
        [300.0, 180.0],
        [260.0, 290.0],
        [190.0, 280.0],
    ],
    [[40.0, 30.0], [290.0, 50.0], [250.0, 140.0], [80.0, 120.0]],
];

/// The texture: s as red, t as green, a grid every eighth, and a large
/// F, whose shape shows which way up and which side round a part is.
fn texture() -> Result<Texture> {
    const N: u32 = 128;
    let mut canvas = Canvas::new(N, N, [0; 3]);
    // The canvas's row 0 is the top, t = 1 (flipped below: a texture's
    // row 0 is t = 0).
    let mut texels = Vec::with_capacity((N * N) as usize);
    for y in 0..N {
        for x in 0..N {
            let (s, t) = (
                (x as f32 + 0.5) / N as f32,
                1.0 - (y as f32 + 0.5) / N as f32,
            );
            let grid = x.is_multiple_of(N / 8) || (N - 1 - y).is_multiple_of(N / 8);
            let c = if grid {
                [40, 40, 40]
            } else {
                [(60.0 + 190.0 * s) as u8, (60.0 + 190.0 * t) as u8, 150]
            };
            texels.push([c[0], c[1], c[2], 255]);
        }
    }
    canvas.paste(&TexImage::new(N, N, texels)?, 0, 0);
    canvas.label("F", (64, 66), 110.0, [255; 3], Anchor::Centre)?;
    let picture = canvas.into_image()?.flipped();
    Ok(Texture::new(Format::Rgb, picture))
}

/// `vertices` (window pixels, y up) drawn as quads with `texture` into a
/// `SIDE`x`SIDE` picture on white.
fn render(texture: &Arc<Texture>, vertices: &[Vertex], renderer: &Renderer) -> Result<TexImage> {
    let mut state = DrawState::new(SIDE, SIDE);
    state.projection = transform::ortho(0.0, f64::from(SIDE), 0.0, f64::from(SIDE), -1.0, 1.0)?;
    let mut params = SamplerParams::default_nearest();
    params.mag_filter = MagFilter::Linear;
    let mut unit = TextureUnit::new(Arc::clone(texture), params);
    unit.env.mode = TexEnvMode::Replace;
    state.textures.push(unit);
    let mut target = Target::new(SIDE, SIDE)?;
    target.clear_color(glam::Vec4::ONE);
    let mut frame = Frame::for_target(&target);
    frame.draw(&state, Primitive::Quads, vertices);
    renderer.render(&frame, &mut target)?;
    TexImage::new(SIDE, SIDE, target.pixels().to_vec())
}

/// Texture space (s, t) to the left panel's pixels, y down.
fn texture_space(s: f32, t: f32) -> (i32, i32) {
    let k = SIDE as f32 / (HI - LO);
    (((s - LO) * k).round() as i32, ((HI - t) * k).round() as i32)
}

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
    let texture = Arc::new(texture()?);
    let side = SIDE as f32;
    // Left: one quad over the panel, texture coordinates LO..HI (REPEAT).
    let space = [
        Vertex::new(0.0, 0.0, 0.0).tex(LO, LO),
        Vertex::new(side, 0.0, 0.0).tex(HI, LO),
        Vertex::new(side, side, 0.0).tex(HI, HI),
        Vertex::new(0.0, side, 0.0).tex(LO, HI),
    ];
    let left = render(&texture, &space, renderer)?;
    let mut quads = Vec::new();
    for (r, p) in RECTANGLES.iter().zip(&POLYGONS) {
        let st = [(r[0], r[1]), (r[2], r[1]), (r[2], r[3]), (r[0], r[3])];
        for (&(s, t), &[x, y]) in st.iter().zip(p) {
            quads.push(Vertex::new(x, y, 0.0).tex(s, t));
        }
    }
    let right = render(&texture, &quads, renderer)?;

    let (top, gap) = (36, 24);
    let mut canvas = Canvas::new(2 * SIDE + gap, SIDE + top + 10, [255; 3]);
    canvas.paste(&left, 0, top);
    canvas.paste(&right, SIDE + gap, top);
    let top = top as i32;
    let shift = |(x, y): (i32, i32), dx: i32| (x + dx, y + top);
    canvas.label(
        "texture space: s, t from -0.5 to 1.5",
        ((SIDE / 2) as i32, 16),
        16.0,
        [0; 3],
        Anchor::Centre,
    )?;
    canvas.label(
        "the polygons drawn with them",
        ((SIDE + gap + SIDE / 2) as i32, 16),
        16.0,
        [0; 3],
        Anchor::Centre,
    )?;
    // Each rectangle and its polygon in its colour (the second is the
    // unit square), the rectangle's number inside a corner of it.
    let (a, b) = (texture_space(0.0, 1.0), texture_space(1.0, 0.0));
    canvas.label(
        "(0, 0)",
        shift((a.0 - 40, b.1 + 10), 0),
        12.0,
        [255; 3],
        Anchor::Left,
    )?;
    canvas.label(
        "(1, 1)",
        shift((b.0 + 3, a.1 - 9), 0),
        12.0,
        [255; 3],
        Anchor::Left,
    )?;
    let number_at = [(0.0, 0.0), (0.0, 1.0), (0.0, 0.0)];
    for (k, (r, p)) in RECTANGLES.iter().zip(&POLYGONS).enumerate() {
        let color = COLORS[k];
        let (a, b) = (texture_space(r[0], r[3]), texture_space(r[2], r[1]));
        canvas.frame(shift(a, 0), shift(b, 0), color, 3)?;
        let name = format!("{}", k + 1);
        let (u, v) = number_at[k];
        let (x, y) = (
            a.0 + 10 + (u * f64::from(b.0 - a.0 - 20)) as i32,
            a.1 + 12 + (v * f64::from(b.1 - a.1 - 24)) as i32,
        );
        canvas.label(&name, shift((x, y), 0), 16.0, color, Anchor::Centre)?;
        let corner = |i: usize| {
            let [x, y] = p[i];
            shift(
                (x.round() as i32, (side - y).round() as i32),
                (SIDE + gap) as i32,
            )
        };
        for i in 0..4 {
            canvas.line(corner(i), corner((i + 1) % 4), color, 3)?;
        }
        let (cx, cy) = corner(0);
        canvas.label(&name, (cx - 10, cy + 4), 16.0, color, Anchor::Centre)?;
    }
    canvas.into_image()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each polygon shows its rectangle of the texture: at a polygon's
    /// corner, inside it, the picture has the texel colour of the
    /// rectangle's matching corner (red s, green t, wrapped into [0, 1)).
    #[test]
    fn each_polygon_shows_its_sub_rectangle() {
        let renderer = Renderer::new(1).unwrap();
        let texture = Arc::new(texture().unwrap());
        for (r, p) in RECTANGLES.iter().zip(&POLYGONS) {
            let st = [(r[0], r[1]), (r[2], r[1]), (r[2], r[3]), (r[0], r[3])];
            let quad: Vec<Vertex> = st
                .iter()
                .zip(p)
                .map(|(&(s, t), &[x, y])| Vertex::new(x, y, 0.0).tex(s, t))
                .collect();
            let picture = render(&texture, &quad, &renderer).unwrap();
            // A point a tenth of the way from each corner to the centre.
            let mut checked = 0;
            let centre = p
                .iter()
                .fold([0.0, 0.0], |c, v| [c[0] + v[0] / 4.0, c[1] + v[1] / 4.0]);
            let (cs, ct) = ((r[0] + r[2]) / 2.0, (r[1] + r[3]) / 2.0);
            for (i, &(s, t)) in st.iter().enumerate() {
                let x = p[i][0] + 0.1 * (centre[0] - p[i][0]);
                let y = p[i][1] + 0.1 * (centre[1] - p[i][1]);
                let (s, t) = (s + 0.1 * (cs - s), t + 0.1 * (ct - t));
                let got = picture.texel(SIDE - 1 - y as u32, x as u32);
                let want = |v: f32| 60.0 + 190.0 * (v - v.floor());
                // Away from the grid lines and the F, red and green are s, t.
                if got[2] == 150 {
                    checked += 1;
                    assert!(
                        (f32::from(got[0]) - want(s)).abs() < 12.0,
                        "{r:?} corner {i}: {got:?}"
                    );
                    assert!(
                        (f32::from(got[1]) - want(t)).abs() < 12.0,
                        "{r:?} corner {i}: {got:?}"
                    );
                }
            }
            assert!(
                checked >= 2,
                "{r:?}: only {checked} corners off the grid and the F"
            );
        }
    }
}

//! Figure 10: one triangle followed through the pipeline (digest §5), a
//! strip of four panels: the triangle in eye space (seen from above, with
//! the view volume), in normalised device coordinates after clipping and
//! the division by w (the clipped polygon, edges made by clipping marked),
//! on the screen's pixels, and rasterized with its texture.
//!
//! The polygon is the one baft's clipper makes of the triangle, and the
//! two renders are baft's.

use std::sync::Arc;

use glam::{Mat4, Vec2, Vec3, Vec4};

use super::canvas::{Anchor, Canvas};
use crate::error::Result;
use crate::pipeline::{
    DrawState, Frame, Primitive, Renderer, Target, TexEnvMode, TextureUnit, Vertex,
    WIREFRAME_COLORS, clipped_polygon,
};
use crate::texture::{Format, MagFilter, MinFilter, SamplerParams, TexImage, Texture, procedural};
use crate::transform;

/// The triangle in eye space (the modelview is the identity), in the
/// plane y = z + ½, tilted 45° to the view: A below the view volume, B
/// right of and below it, C nearer than the near plane.
pub const EYE: [[f32; 3]; 3] = [[-1.0, -1.5, -2.0], [1.6, -1.2, -1.7], [0.2, 0.3, -0.2]];
/// Its texture coordinates.
const TEXCOORDS: [[f32; 2]; 3] = [[0.0, 0.0], [2.0, 0.0], [1.0, 2.0]];
/// The camera: gluPerspective(60, 1, 0.5, 10).
const FOVY: f64 = 60.0;
const NEAR: f32 = 0.5;
const FAR: f32 = 10.0;

/// A panel's side, in pixels.
const P: u32 = 280;
/// The rasterized panel's pixels across (each drawn `P / LOW` wide).
const LOW: u32 = 28;
/// Between panels, above them (titles) and below (captions).
const GAP: u32 = 16;
const TOP: u32 = 30;
const BOTTOM: u32 = 58;

const NAMES: [&str; 3] = ["A", "B", "C"];
const INK: [u8; 3] = [20, 20, 20];
const FILL: [u8; 3] = [255, 200, 140];

fn projection() -> Result<Mat4> {
    transform::perspective(FOVY, 1.0, f64::from(NEAR), f64::from(FAR))
}

/// The triangle's clip coordinates.
pub fn clip_coordinates() -> Result<[Vec4; 3]> {
    let m = projection()?;
    Ok(EYE.map(|e| m * Vec3::from_array(e).extend(1.0)))
}

/// The triangle rendered `side`x`side` with the checkerboard (trilinear
/// mipmapping).
fn render(side: u32, renderer: &Renderer) -> Result<Target> {
    let mut state = DrawState::new(side, side);
    state.projection = projection()?;
    let checks = Texture::new(Format::Rgb, procedural::checkerboard()).with_box_mipmaps();
    let mut params = SamplerParams::default_nearest();
    params.mag_filter = MagFilter::Linear;
    params.min_filter = MinFilter::LinearMipmapLinear;
    let mut unit = TextureUnit::new(Arc::new(checks), params);
    unit.env.mode = TexEnvMode::Replace;
    state.textures.push(unit);
    let vertices: Vec<Vertex> = EYE
        .iter()
        .zip(TEXCOORDS)
        .map(|(e, [s, t])| Vertex::new(e[0], e[1], e[2]).tex(s, t))
        .collect();
    let mut target = Target::new(side, side)?;
    target.clear_color(Vec4::new(0.93, 0.93, 0.93, 1.0));
    let mut frame = Frame::for_target(&target);
    frame.draw(&state, Primitive::Triangles, &vertices);
    renderer.render(&frame, &mut target)?;
    Ok(target)
}

/// Maps a panel's own coordinates (a range of x and of y, y up) to the
/// canvas's pixels.
#[derive(Clone, Copy)]
struct Panel {
    x0: f32,
    y0: f32,
    lo: Vec2,
    hi: Vec2,
}

impl Panel {
    fn new(k: u32, lo: Vec2, hi: Vec2) -> Panel {
        Panel {
            x0: (k * (P + GAP)) as f32,
            y0: TOP as f32,
            lo,
            hi,
        }
    }

    fn at(&self, p: Vec2) -> (i32, i32) {
        let u = (p - self.lo) / (self.hi - self.lo);
        let side = P as f32;
        (
            (self.x0 + u.x * side).round() as i32,
            (self.y0 + (1.0 - u.y) * side).round() as i32,
        )
    }

    /// The part of the segment p → q inside the panel (Liang–Barsky), so
    /// that no line strays into the next panel.
    fn segment(&self, p: Vec2, q: Vec2) -> Option<((i32, i32), (i32, i32))> {
        let d = q - p;
        let (mut t0, mut t1) = (0.0f32, 1.0f32);
        for (delta, low, high) in [
            (d.x, p.x - self.lo.x, self.hi.x - p.x),
            (d.y, p.y - self.lo.y, self.hi.y - p.y),
        ] {
            for (step, room) in [(-delta, low), (delta, high)] {
                if step == 0.0 {
                    if room < 0.0 {
                        return None;
                    }
                } else {
                    let t = room / step;
                    if step < 0.0 {
                        t0 = t0.max(t);
                    } else {
                        t1 = t1.min(t);
                    }
                }
            }
        }
        (t0 <= t1).then(|| (self.at(p + d * t0), self.at(p + d * t1)))
    }

    fn line(
        &self,
        canvas: &mut Canvas,
        p: Vec2,
        q: Vec2,
        color: [u8; 3],
        width: u32,
    ) -> Result<()> {
        match self.segment(p, q) {
            Some((a, b)) => canvas.line(a, b, color, width),
            None => Ok(()),
        }
    }
}

/// Two lines of caption under panel `k`.
fn caption(canvas: &mut Canvas, k: u32, lines: [&str; 2]) -> Result<()> {
    let x = (k * (P + GAP)) as i32 + 4;
    for (i, text) in lines.iter().enumerate() {
        let y = (TOP + P + 16 + 18 * i as u32) as i32;
        canvas.label(text, (x, y), 13.0, INK, Anchor::Left)?;
    }
    Ok(())
}

fn title(canvas: &mut Canvas, k: u32, text: &str) -> Result<()> {
    let x = (k * (P + GAP) + P / 2) as i32;
    canvas.label(text, (x, 15), 15.0, INK, Anchor::Centre)
}

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
    let width = 4 * P + 3 * GAP;
    let mut canvas = Canvas::new(width, TOP + P + BOTTOM, [255; 3]);
    for k in 0..4 {
        let x = (k * (P + GAP)) as i32;
        canvas.polygon(
            &[
                (x, TOP as i32),
                (x + P as i32, TOP as i32),
                (x + P as i32, (TOP + P) as i32),
                (x, (TOP + P) as i32),
            ],
            [245; 3],
        )?;
    }

    // 1. Eye space from above: x across, the depth −z up.
    let eye = Panel::new(0, Vec2::new(-2.0, -0.3), Vec2::new(2.0, 3.7));
    let top_view = |e: [f32; 3]| Vec2::new(e[0], -e[2]);
    let half = (FOVY / 2.0).to_radians().tan() as f32;
    for side in [-1.0, 1.0] {
        eye.line(
            &mut canvas,
            Vec2::ZERO,
            Vec2::new(side * half * 5.0, 5.0),
            [120; 3],
            1,
        )?;
    }
    eye.line(
        &mut canvas,
        Vec2::new(-half * NEAR, NEAR),
        Vec2::new(half * NEAR, NEAR),
        [120; 3],
        2,
    )?;
    let corners: Vec<(i32, i32)> = EYE.iter().map(|&e| eye.at(top_view(e))).collect();
    canvas.polygon(&corners, FILL)?;
    for i in 0..3 {
        canvas.line(corners[i], corners[(i + 1) % 3], INK, 2)?;
        canvas.dot(corners[i], 4, INK)?;
        canvas.label(
            NAMES[i],
            (corners[i].0 + 8, corners[i].1 - 8),
            15.0,
            INK,
            Anchor::Left,
        )?;
    }
    canvas.dot(eye.at(Vec2::ZERO), 4, [0, 90, 200])?;
    let (ex, ey) = eye.at(Vec2::ZERO);
    canvas.label("eye", (ex + 8, ey - 6), 13.0, [0, 90, 200], Anchor::Left)?;
    let (nx, ny) = eye.at(Vec2::new(-half * NEAR, NEAR));
    canvas.label("near plane", (nx - 70, ny), 12.0, [90; 3], Anchor::Left)?;
    title(&mut canvas, 0, "1. eye space (from above)")?;
    caption(
        &mut canvas,
        0,
        [
            "After the modelview: C is nearer than",
            "the near plane; A and B lie below the view.",
        ],
    )?;

    // 2. Normalised device coordinates: the clipped polygon ÷ w.
    let ndc = Panel::new(1, Vec2::splat(-1.5), Vec2::splat(1.5));
    let clip = clip_coordinates()?;
    let projected = clip.map(|c| Vec2::new(c.x / c.w, c.y / c.w));
    let polygon = clipped_polygon(clip);
    let points: Vec<Vec2> = polygon
        .iter()
        .map(|(c, _)| Vec2::new(c.x / c.w, c.y / c.w))
        .collect();
    let square = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(x, y)| Vec2::new(x, y));
    let pixels: Vec<(i32, i32)> = points.iter().map(|&p| ndc.at(p)).collect();
    canvas.polygon(&pixels, FILL)?;
    for i in 0..4 {
        ndc.line(&mut canvas, square[i], square[(i + 1) % 4], [120; 3], 1)?;
    }
    // The whole triangle's projection, thin.
    for i in 0..3 {
        ndc.line(
            &mut canvas,
            projected[i],
            projected[(i + 1) % 3],
            [150; 3],
            1,
        )?;
    }
    for (i, (_, made)) in polygon.iter().enumerate() {
        let color = if *made { WIREFRAME_COLORS[1] } else { INK };
        canvas.line(pixels[i], pixels[(i + 1) % pixels.len()], color, 3)?;
    }
    for (name, p) in NAMES.iter().zip(projected) {
        if p.abs().max_element() < 1.4 {
            let (x, y) = ndc.at(p);
            canvas.label(
                &format!("{name}/w"),
                (x + 6, y + 10),
                13.0,
                INK,
                Anchor::Left,
            )?;
        }
    }
    title(&mut canvas, 1, "2. clipped, ÷ w: device coordinates")?;
    caption(
        &mut canvas,
        1,
        [
            "Clipping made the magenta edges, on the",
            "near, right and bottom planes.",
        ],
    )?;

    // 3. The screen's pixels: the viewport maps NDC to LOW x LOW pixels.
    let low = render(LOW, renderer)?;
    let cell = (P / LOW) as i32;
    let (x3, y3) = ((2 * (P + GAP)) as i32, TOP as i32);
    for j in 0..LOW {
        for i in 0..LOW {
            let p = low.pixel(i, j);
            let (x, y) = (x3 + i as i32 * cell, y3 + j as i32 * cell);
            canvas.fill(
                x as u32,
                y as u32,
                cell as u32,
                cell as u32,
                [p[0], p[1], p[2]],
            );
        }
    }
    // The pixel grid.
    for k in 0..=LOW as i32 {
        let (a, b) = (k * cell, LOW as i32 * cell);
        canvas.line((x3 + a, y3), (x3 + a, y3 + b), [200; 3], 1)?;
        canvas.line((x3, y3 + a), (x3 + b, y3 + a), [200; 3], 1)?;
    }
    let screen = Panel::new(2, Vec2::splat(-1.0), Vec2::splat(1.0));
    for (i, (_, made)) in polygon.iter().enumerate() {
        let color = if *made {
            WIREFRAME_COLORS[1]
        } else {
            [0, 90, 200]
        };
        let (a, b) = (points[i], points[(i + 1) % points.len()]);
        screen.line(&mut canvas, a, b, color, 2)?;
    }
    title(
        &mut canvas,
        2,
        &format!("3. screen space: {LOW}x{LOW} pixels"),
    )?;
    caption(
        &mut canvas,
        2,
        [
            "The viewport maps it to pixels; those",
            "whose centres it covers are drawn.",
        ],
    )?;

    // 4. Rasterized and textured at full size.
    let full = render(P, renderer)?;
    let full = TexImage::new(P, P, full.pixels().to_vec())?;
    canvas.paste(&full, 3 * (P + GAP), TOP);
    title(&mut canvas, 3, "4. rasterized and textured")?;
    caption(
        &mut canvas,
        3,
        [
            "s/w, t/w and 1/w interpolated on the",
            "screen, divided per pixel: correct.",
        ],
    )?;
    canvas.into_image()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clipper's polygon lies in the view volume and has new edges on
    /// the near plane (z = −w), where C was cut off, and the right plane
    /// (x = w), where B was; and the rasterized panel covers exactly the pixels whose
    /// centres lie inside that polygon's projection (away from its edges).
    #[test]
    fn the_clipped_polygon_is_what_is_rasterized() {
        let clip = clip_coordinates().unwrap();
        let polygon = clipped_polygon(clip);
        assert!(polygon.len() >= 4, "{polygon:?}");
        for (c, _) in &polygon {
            assert!(c.x.abs() <= c.w * 1.0001 && c.y.abs() <= c.w * 1.0001);
            assert!(c.z.abs() <= c.w * 1.0001);
        }
        let on = |plane: fn(Vec4) -> f32| {
            (0..polygon.len()).any(|i| {
                let (a, b) = (polygon[i].0, polygon[(i + 1) % polygon.len()].0);
                polygon[i].1 && plane(a).abs() < 1e-4 && plane(b).abs() < 1e-4
            })
        };
        assert!(on(|c| c.z + c.w), "an edge made on the near plane");
        assert!(on(|c| c.x - c.w), "an edge made on the right plane");

        let renderer = Renderer::new(1).unwrap();
        let low = render(LOW, &renderer).unwrap();
        let points: Vec<Vec2> = polygon
            .iter()
            .map(|(c, _)| (Vec2::new(c.x / c.w, c.y / c.w) + 1.0) * 0.5 * LOW as f32)
            .collect();
        // Signed distance (pixels) of p inside the convex polygon, whichever
        // way round it runs.
        let area: f32 = (0..points.len())
            .map(|i| points[i].perp_dot(points[(i + 1) % points.len()]))
            .sum();
        let inside = |p: Vec2| {
            (0..points.len())
                .map(|i| {
                    let (a, b) = (points[i], points[(i + 1) % points.len()]);
                    let e = b - a;
                    (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / e.length() * area.signum()
                })
                .fold(f32::INFINITY, f32::min)
        };
        let background = [237, 237, 237, 255]; // the clear colour, 0.93
        let mut checked = 0;
        for j in 0..LOW {
            for i in 0..LOW {
                // Window y up; rows top first.
                let centre = Vec2::new(i as f32 + 0.5, (LOW - 1 - j) as f32 + 0.5);
                let d = inside(centre);
                if d.abs() < 0.01 {
                    continue;
                }
                checked += 1;
                let drawn = low.pixel(i, j) != background;
                assert_eq!(drawn, d > 0.0, "pixel ({i}, {j}), {d} inside");
            }
        }
        assert!(checked > 700);
    }
}

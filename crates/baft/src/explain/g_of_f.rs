//! Figures 7–8: how far along an edge in 3D (g) a point is that lies a
//! fraction f of the way along its projection, `g = f / lerp(b4/a4, 1, f)`
//! (digest §4), plotted for several depth ratios b4/a4, with dots measured
//! from baft's rasterizer.
//!
//! The measurement draws a real edge: a strip whose texture coordinate s
//! runs from 0 at A to 1 at B, so that the s a pixel reads is g (s is
//! linear in 3D), and whose lines of constant s are parallel to the
//! screen, so that each row of pixels is one f. A 4096-texel texture
//! whose texel k holds k in red and green tells which s each row read,
//! to within half a texel (1.2·10⁻⁴).

use std::sync::Arc;

use plotters::prelude::*;

use super::canvas::{Canvas, FAMILY, drawing, rgb};
use crate::error::Result;
use crate::pipeline::{
    DrawState, Frame, Primitive, Renderer, Target, TexEnvMode, TextureUnit, Vertex,
};
use crate::texture::{Format, SamplerParams, TexImage, Texture};
use crate::transform;

/// The depth ratios b4/a4 plotted: B four and two times nearer than A,
/// equal depths, B two and four times farther.
pub const RATIOS: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];

/// The curve's colours, one per ratio.
const COLORS: [[u8; 3]; 5] = [
    [0, 114, 178],
    [86, 180, 233],
    [60, 60, 60],
    [230, 159, 0],
    [213, 94, 0],
];

/// The lecture's formula: `g = f / lerp(b4/a4, 1, f)`.
pub fn g(f: f64, ratio: f64) -> f64 {
    f / (ratio + (1.0 - ratio) * f)
}

/// Texels of the measuring texture: texel k holds k (red the low byte,
/// green the high).
const TEXELS: u32 = 4096;
/// The measuring render: rows give the f resolution.
const ROWS: u32 = 480;
const COLUMNS: u32 = 16;
/// A's and B's NDC y: the edge spans 90% of the picture's height.
const REACH: f64 = 0.9;

/// Points (f, g) of the edge from A (eye depth a4 = 2) to B (depth
/// b4 = 2·`ratio`) as baft rasterizes it: for every row of pixels strictly
/// between A and B, the fraction f of the way from A's window y to B's at
/// the row's centre, and the g the row's pixels read.
pub fn measure(ratio: f64, renderer: &Renderer) -> Result<Vec<(f64, f64)>> {
    let (a4, b4) = (2.0, 2.0 * ratio);
    let texels = (0..TEXELS)
        .map(|k| [(k & 255) as u8, (k >> 8) as u8, 0, 255])
        .collect();
    let texture = Arc::new(Texture::new(Format::Rgb, TexImage::new(TEXELS, 1, texels)?));
    let mut state = DrawState::new(COLUMNS, ROWS);
    // fovy 90°: NDC y is y / depth.
    state.projection = transform::perspective(90.0, 1.0, 0.25, 20.0)?;
    let mut unit = TextureUnit::new(texture, SamplerParams::default_nearest());
    unit.env.mode = TexEnvMode::Replace;
    state.textures.push(unit);
    // A trapezoid across the picture, its parallel sides through A and B
    // (along x, parallel to the screen), s 0 on A's side and 1 on B's.
    let corner = |depth: f64, side: f64, s: f32| {
        let y = if s == 0.0 { -REACH } else { REACH } * depth;
        Vertex::new((side * depth) as f32, y as f32, -depth as f32).tex(s, 0.5)
    };
    let strip = [
        corner(a4, -1.0, 0.0),
        corner(a4, 1.0, 0.0),
        corner(b4, 1.0, 1.0),
        corner(b4, -1.0, 1.0),
    ];
    let mut target = Target::new(COLUMNS, ROWS)?;
    let mut frame = Frame::for_target(&target);
    frame.draw(&state, Primitive::Quads, &strip);
    renderer.render(&frame, &mut target)?;

    // Window y (up) of A and B: the viewport maps NDC −1..1 to 0..ROWS.
    let window = |ndc: f64| (ndc + 1.0) * 0.5 * f64::from(ROWS);
    let (ya, yb) = (window(-REACH), window(REACH));
    let mut points = Vec::new();
    for row in 0..ROWS {
        let y = f64::from(ROWS - 1 - row) + 0.5;
        let f = (y - ya) / (yb - ya);
        if !(f > 0.0 && f < 1.0) {
            continue;
        }
        let p = target.pixel(COLUMNS / 2, row);
        let k = u32::from(p[0]) | u32::from(p[1]) << 8;
        points.push((f, (f64::from(k) + 0.5) / f64::from(TEXELS)));
    }
    Ok(points)
}

/// Dots per curve on the plot (of the hundreds measured).
const DOTS: usize = 14;

pub(super) fn draw(renderer: &Renderer) -> Result<TexImage> {
    let mut measured = Vec::new();
    for ratio in RATIOS {
        measured.push(measure(ratio, renderer)?);
    }
    let mut canvas = Canvas::new(760, 640, [255; 3]);
    canvas.draw(|area| {
        let mut chart = drawing(
            ChartBuilder::on(area)
                .caption(
                    "g = f / lerp(b\u{2084}/a\u{2084}, 1, f): curves from the formula, dots measured from baft",
                    (FAMILY, 17.0),
                )
                .margin(18)
                .x_label_area_size(50)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..1.0, 0.0..1.0),
        )?;
        drawing(
            chart
                .configure_mesh()
                .x_desc("f: fraction of the way from a to b on the screen")
                .y_desc("g: fraction of the way from A to B in 3D")
                .axis_desc_style((FAMILY, 15.0))
                .label_style((FAMILY, 13.0))
                .light_line_style(RGBColor(235, 235, 235))
                .draw(),
        )?;
        for ((ratio, points), color) in RATIOS.iter().zip(&measured).zip(COLORS) {
            let style = rgb(color).stroke_width(2);
            let curve = (0..=200).map(|i| {
                let f = f64::from(i) / 200.0;
                (f, g(f, *ratio))
            });
            drawing(chart.draw_series(LineSeries::new(curve, style)))?
                .label(format!("b\u{2084}/a\u{2084} = {ratio}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
            let step = (points.len() / DOTS).max(1);
            let dots = points.iter().skip(step / 2).step_by(step).map(|&(f, g)| {
                EmptyElement::at((f, g))
                    + Circle::new((0, 0), 4, rgb(color).filled())
                    + Circle::new((0, 0), 4, BLACK.stroke_width(1))
            });
            drawing(chart.draw_series(dots))?;
        }
        drawing(
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .label_font((FAMILY, 14.0))
                .background_style(WHITE.mix(0.9))
                .border_style(BLACK)
                .draw(),
        )
    })?;
    canvas.into_image()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check: every row the rasterizer draws between A and B
    /// lies on the formula's curve within 10⁻³ (the texture resolves
    /// 1.2·10⁻⁴), for every ratio; and the curves are what the lecture
    /// says: g = f at equal depths, g below f when B is farther.
    #[test]
    fn the_measured_dots_lie_on_the_formulas_curve() {
        let renderer = Renderer::new(1).unwrap();
        for ratio in RATIOS {
            let points = measure(ratio, &renderer).unwrap();
            assert!(points.len() > 400, "{} rows measured", points.len());
            let worst = points
                .iter()
                .map(|&(f, gm)| (gm - g(f, ratio)).abs())
                .fold(0.0, f64::max);
            assert!(worst < 1e-3, "ratio {ratio}: off the curve by {worst}");
            // In fact within the ramp's resolution: half a texel, 1.22·10⁻⁴.
            let half_texel = 0.5 / f64::from(TEXELS);
            assert!(
                worst <= half_texel + 1e-9,
                "ratio {ratio}: {worst} > half a texel"
            );
            let (f, gm) = points[points.len() / 2];
            match ratio {
                r if r > 1.0 => assert!(gm < f - 0.1, "farther B: g {gm} lags f {f}"),
                r if r < 1.0 => assert!(gm > f + 0.1, "nearer B: g {gm} leads f {f}"),
                _ => assert!((gm - f).abs() < 1e-3),
            }
        }
        // The formula at its ends, and its slope a4/b4 at f = 0.
        assert_eq!(g(0.0, 4.0), 0.0);
        assert_eq!(g(1.0, 4.0), 1.0);
        assert!((g(1e-6, 4.0) / 1e-6 - 0.25).abs() < 1e-5);
    }
}

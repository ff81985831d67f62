//! The `wireframe` learning view: the edges of the triangles a draw set
//! up, drawn over the finished picture, with the edges that clipping made
//! (digest §5) in a colour of their own.

use super::target::Target;

/// The colours of the `wireframe` view: a triangle's own edges (or what
/// clipping kept of them), and the edges clipping made along the planes of
/// the view volume.
pub const WIREFRAME_COLORS: [[u8; 3]; 2] = [[255, 220, 0], [255, 0, 255]];

/// One edge of a set-up triangle or clipped polygon, in window
/// coordinates (x right, y down, pixel (i, j) covering [i, i + 1) ×
/// [j, j + 1)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WireEdge {
    pub from: (f32, f32),
    pub to: (f32, f32),
    /// Made by clipping: it runs along a plane of the view volume.
    pub made_by_clipping: bool,
}

/// Draws `edges` over `target`: the triangles' own edges first, then the
/// ones clipping made, so that those stay on top.
pub(crate) fn draw(edges: impl Iterator<Item = WireEdge> + Clone, target: &mut Target) {
    for made in [false, true] {
        let color = WIREFRAME_COLORS[usize::from(made)];
        for e in edges.clone().filter(|e| e.made_by_clipping == made) {
            line(target, e.from, e.to, color);
        }
    }
}

/// A one-pixel line from `a` to `b`, a DDA along the longer axis: in each
/// column (or row) whose centre the segment spans, the pixel the segment
/// passes through at that centre. Points on the target's right or bottom
/// border (where clipping puts edges along x = w or y = −w) go to the last
/// column or row.
fn line(target: &mut Target, a: (f32, f32), b: (f32, f32), color: [u8; 3]) {
    let (w, h) = (target.width() as i64, target.height() as i64);
    let x_major = (b.0 - a.0).abs() >= (b.1 - a.1).abs();
    // Along the major axis u, across it v.
    let (a, b, u_size, v_size) = if x_major {
        (a, b, w, h)
    } else {
        ((a.1, a.0), (b.1, b.0), h, w)
    };
    let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let first = ((a.0 - 0.5).ceil() as i64).max(0);
    let last = ((b.0 - 0.5).floor() as i64).min(u_size - 1);
    let slope = if b.0 > a.0 {
        (b.1 - a.1) / (b.0 - a.0)
    } else {
        0.0
    };
    for u in first..=last {
        let v = a.1 + (u as f32 + 0.5 - a.0) * slope;
        let p = v.floor() as i64;
        let p = if p == v_size && v == v_size as f32 {
            p - 1
        } else {
            p
        };
        if (0..v_size).contains(&p) {
            let (x, y) = if x_major { (u, p) } else { (p, u) };
            let pixel = &mut target.color[(y * w + x) as usize];
            *pixel = [color[0], color[1], color[2], pixel[3]];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_covers_its_pixels_end_to_end_and_borders_count() {
        let mut target = Target::new(8, 4).unwrap();
        let edge = |from, to| WireEdge {
            from,
            to,
            made_by_clipping: false,
        };
        // A diagonal through pixel centres, and a clip edge along the right
        // border x = 8.
        let edges = [
            edge((0.5, 0.5), (3.5, 3.5)),
            WireEdge {
                made_by_clipping: true,
                ..edge((8.0, 0.0), (8.0, 4.0))
            },
        ];
        draw(edges.iter().copied(), &mut target);
        let at = |x: usize, y: usize| {
            let p = target.pixels()[y * 8 + x];
            [p[0], p[1], p[2]]
        };
        for k in 0..4 {
            assert_eq!(at(k, k), WIREFRAME_COLORS[0]);
            assert_eq!(at(7, k), WIREFRAME_COLORS[1]);
        }
        let lit = target
            .pixels()
            .iter()
            .filter(|p| p[..3] != [0, 0, 0])
            .count();
        assert_eq!(lit, 8);
    }
}

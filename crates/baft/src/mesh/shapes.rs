//! Built-in shapes.
//!
//! The cube is the lecture's (digest §7): six quads with corners at ±`half`,
//! drawn in the lecture's order, each face's vertices in the order the
//! textbook program gives them, counter-clockwise seen from outside. The
//! default texture coordinates of a face put (0, 0)…(1, 1) on it the way
//! the textbook's coordinates do (its top face repeats them ×3 and its
//! right face ×2, so the mandrill there appears turned by 90°).

use glam::{Vec2, Vec3};

named_enum! {
    /// A face of the cube, in the lecture's drawing order.
    CubeFace {
        Top = "top",
        Right = "right",
        Front = "front",
        Back = "back",
        Left = "left",
        Bottom = "bottom",
    }
}

impl CubeFace {
    /// The outward normal.
    pub fn normal(self) -> Vec3 {
        match self {
            CubeFace::Top => Vec3::Y,
            CubeFace::Right => Vec3::X,
            CubeFace::Front => Vec3::Z,
            CubeFace::Back => Vec3::NEG_Z,
            CubeFace::Left => Vec3::NEG_X,
            CubeFace::Bottom => Vec3::NEG_Y,
        }
    }

    /// The four corners for a cube of half-size `half`.
    pub fn corners(self, half: f32) -> [Vec3; 4] {
        let c: [[f32; 3]; 4] = match self {
            CubeFace::Top => [[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]],
            CubeFace::Right => [[1., -1., 1.], [1., -1., -1.], [1., 1., -1.], [1., 1., 1.]],
            CubeFace::Front => [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]],
            CubeFace::Back => [
                [1., -1., -1.],
                [-1., -1., -1.],
                [-1., 1., -1.],
                [1., 1., -1.],
            ],
            CubeFace::Left => [
                [-1., -1., -1.],
                [-1., -1., 1.],
                [-1., 1., 1.],
                [-1., 1., -1.],
            ],
            CubeFace::Bottom => [
                [-1., -1., 1.],
                [-1., -1., -1.],
                [1., -1., -1.],
                [1., -1., 1.],
            ],
        };
        c.map(|p| Vec3::from_array(p) * half)
    }

    /// The default texture coordinates of the four corners.
    pub fn texcoords(self) -> [Vec2; 4] {
        let t: [[f32; 2]; 4] = match self {
            CubeFace::Top | CubeFace::Right | CubeFace::Bottom => {
                [[0., 0.], [0., 1.], [1., 1.], [1., 0.]]
            }
            CubeFace::Front | CubeFace::Back | CubeFace::Left => {
                [[0., 0.], [1., 0.], [1., 1.], [0., 1.]]
            }
        };
        t.map(Vec2::from_array)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_wind_counter_clockwise_seen_from_outside() {
        for &face in CubeFace::ALL {
            let [a, b, c, d] = face.corners(1.0);
            for n in [(b - a).cross(c - a), (c - a).cross(d - a)] {
                assert!(n.normalize().abs_diff_eq(face.normal(), 1e-6), "{face:?}");
            }
            assert!([a, b, c, d].iter().all(|p| p.dot(face.normal()) == 1.0));
        }
    }

    #[test]
    fn names_parse() {
        assert_eq!(CubeFace::parse("right"), Some(CubeFace::Right));
        assert_eq!(CubeFace::parse("up"), None);
    }
}

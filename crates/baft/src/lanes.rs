//! Eight pixels at a time: the lane types of the fast fragment paths and
//! the few operations whose scalar counterparts must be mirrored exactly.
//!
//! The fast paths shade a 4x2 block of pixels, two 2x2 quads side by side,
//! in the lanes of [`F`] and [`I`] (`wide`'s 8-lane vectors, AVX where the
//! CPU has it). They do the same IEEE operations in the same order as the
//! scalar code, so their results are bit-identical to it: no fused
//! multiply-add, divisions as divisions, and comparisons and clamps that
//! treat NaN as the scalar code does (`f32::clamp` keeps a NaN, glam's
//! `Vec4::clamp` turns it into the lower bound).

pub(crate) use wide::{f32x8 as F, i32x8 as I};

/// Lane `l`'s pixel offset in its 4x2 block, row by row: lanes 0–3 are the
/// top row, 4–7 the bottom one (rows count down), so each row is four
/// neighbouring pixels in memory. The left 2x2 quad is lanes 0, 1, 4, 5,
/// the right one 2, 3, 6, 7 (see [`quad`]).
pub(crate) const LANE_DX: [i32; 8] = [0, 1, 2, 3, 0, 1, 2, 3];
pub(crate) const LANE_DY: [i32; 8] = [0, 0, 0, 0, 1, 1, 1, 1];

/// The quad (0: left, 1: right) lane `l` belongs to.
#[inline]
pub(crate) const fn quad(l: usize) -> usize {
    (l >> 1) & 1
}

/// The first lane of quad `k`, its top-left pixel: then `+ 1` is its
/// top-right pixel and `+ 4` its bottom-left one.
#[inline]
pub(crate) const fn quad_origin(k: usize) -> usize {
    2 * k
}

/// `f32::clamp` lane by lane: NaN stays NaN.
#[inline]
pub(crate) fn clamp(x: F, lo: F, hi: F) -> F {
    let x = x.simd_lt(lo).select(lo, x);
    x.simd_gt(hi).select(hi, x)
}

/// glam's `Vec4::clamp(lo, hi)` lane by lane: `max` then `min` with the
/// SSE semantics glam uses (an unordered comparison takes the bound).
#[inline]
pub(crate) fn glam_clamp(x: F, lo: F, hi: F) -> F {
    x.fast_max(lo).fast_min(hi)
}

/// An i32 lane mask as an f32 lane mask.
#[inline]
pub(crate) fn float_mask(m: I) -> F {
    wide::bytemuck::cast(m)
}

/// Eight lanes, those of quad 0 (see [`quad`]) `a`, those of quad 1 `b`.
#[inline]
pub(crate) fn per_quad<T: Copy>(a: T, b: T) -> [T; 8] {
    [a, a, b, b, a, a, b, b]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quads_are_two_by_two() {
        for k in 0..2 {
            let o = quad_origin(k);
            assert_eq!(
                (LANE_DX[o + 1], LANE_DY[o + 1]),
                (LANE_DX[o] + 1, LANE_DY[o])
            );
            assert_eq!(
                (LANE_DX[o + 4], LANE_DY[o + 4]),
                (LANE_DX[o], LANE_DY[o] + 1)
            );
            assert_eq!(LANE_DX[o] % 2, 0);
            for l in [o, o + 1, o + 4, o + 5] {
                assert_eq!(quad(l), k);
                assert_eq!(per_quad(0, 1)[l], k);
            }
        }
    }

    #[test]
    fn clamps_mirror_their_scalar_counterparts() {
        let xs = [-1.5f32, -0.0, 0.0, 0.25, 1.0, 2.0, f32::NAN, f32::INFINITY];
        let got = clamp(F::new(xs), F::splat(0.0), F::splat(1.0)).to_array();
        let glam = glam_clamp(F::new(xs), F::splat(0.0), F::splat(1.0)).to_array();
        for (k, x) in xs.iter().enumerate() {
            let want = x.clamp(0.0, 1.0);
            assert!(want.to_bits() == got[k].to_bits() || (want.is_nan() && got[k].is_nan()));
            let v = glam::Vec4::splat(*x)
                .clamp(glam::Vec4::ZERO, glam::Vec4::ONE)
                .x;
            assert_eq!(v.to_bits(), glam[k].to_bits(), "{x}");
        }
    }
}

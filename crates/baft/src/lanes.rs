//! Eight pixels at a time: the lane types of the fast fragment paths and
//! the few operations whose scalar counterparts must be mirrored exactly.
//!
//! The fast paths shade a block of [`ROW`]x2 pixels, [`QUADS`] 2x2 quads
//! side by side, in the lanes of [`F`] and [`I`] (`wide`'s 8-lane vectors,
//! AVX where the CPU has it). The code is written for any even number of
//! quads: 16 lanes (`f32x16`, AVX-512 here) measured no faster on the fill
//! benchmark and wastes more lanes on small triangles. They do the same
//! IEEE operations in the same order as the scalar code, so their results
//! are bit-identical to it: no fused multiply-add, divisions as divisions,
//! and comparisons and clamps that treat NaN as the scalar code does
//! (`f32::clamp` keeps a NaN, glam's `Vec4::clamp` turns it into the lower
//! bound).

pub(crate) use wide::{f32x8 as F, i32x8 as I};

/// Lanes per vector.
pub(crate) const LANES: usize = 8;
/// Pixels per row of a block: lanes `0..ROW` are its top row, `ROW..` its
/// bottom row (rows count down), each row neighbouring pixels in memory.
pub(crate) const ROW: usize = LANES / 2;
/// 2x2 quads per block.
pub(crate) const QUADS: usize = ROW / 2;
/// One bit per lane.
pub(crate) type Mask = u8;
/// Every lane.
pub(crate) const FULL: Mask = Mask::MAX;

/// Lane `l`'s pixel offset in its block: `(l % ROW, l / ROW)`.
pub(crate) const LANE_DX: [i32; LANES] = {
    let mut dx = [0; LANES];
    let mut l = 0;
    while l < LANES {
        dx[l] = (l % ROW) as i32;
        l += 1;
    }
    dx
};
pub(crate) const LANE_DY: [i32; LANES] = {
    let mut dy = [0; LANES];
    let mut l = 0;
    while l < LANES {
        dy[l] = (l / ROW) as i32;
        l += 1;
    }
    dy
};

/// The quad lane `l` belongs to, counted from the left.
#[inline]
pub(crate) const fn quad(l: usize) -> usize {
    (l % ROW) / 2
}

/// The first lane of quad `k`, its top-left pixel: then `+ 1` is its
/// top-right pixel and `+ ROW` its bottom-left one.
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

/// The lanes `active` holds (bit `l` for lane `l`) as a lane mask.
#[inline]
pub(crate) fn lane_mask(active: Mask) -> I {
    const BITS: [i32; LANES] = {
        let mut bits = [0; LANES];
        let mut l = 0;
        while l < LANES {
            bits[l] = 1 << l;
            l += 1;
        }
        bits
    };
    let bits = I::new(BITS);
    (I::splat(i32::from(active)) & bits).simd_eq(bits)
}

/// Lane values from one value per quad (see [`quad`]).
#[inline]
pub(crate) fn per_quad<T: Copy>(values: [T; QUADS]) -> [T; LANES] {
    std::array::from_fn(|l| values[quad(l)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_masks_hold_the_lanes_of_their_bits() {
        for active in [0, 1, 0b1010_0101, FULL >> 1, FULL] {
            let m = lane_mask(active).to_array();
            for (l, v) in m.iter().enumerate() {
                assert_eq!(
                    *v,
                    if active & (1 << l) != 0 { -1 } else { 0 },
                    "{active:b} {l}"
                );
            }
        }
    }

    #[test]
    fn quads_are_two_by_two() {
        let ids: [usize; QUADS] = std::array::from_fn(|k| k);
        let mut seen = [0; QUADS];
        #[allow(clippy::needless_range_loop)]
        for k in 0..QUADS {
            let o = quad_origin(k);
            let right = (LANE_DX[o + 1], LANE_DY[o + 1]);
            let below = (LANE_DX[o + ROW], LANE_DY[o + ROW]);
            assert_eq!(right, (LANE_DX[o] + 1, LANE_DY[o]));
            assert_eq!(below, (LANE_DX[o], LANE_DY[o] + 1));
            assert_eq!((LANE_DX[o] % 2, LANE_DY[o]), (0, 0));
            for l in [o, o + 1, o + ROW, o + ROW + 1] {
                assert_eq!(quad(l), k);
                assert_eq!(per_quad(ids)[l], k);
                seen[k] += 1;
            }
        }
        assert_eq!(seen, [4; QUADS]);
    }

    #[test]
    fn clamps_mirror_their_scalar_counterparts() {
        let values = [
            -1.5f32,
            -0.0,
            0.0,
            0.25,
            1.0,
            2.0,
            f32::NAN,
            f32::INFINITY,
            -1e30,
        ];
        let xs: [f32; LANES] = std::array::from_fn(|l| values[l % values.len()]);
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

//! Mipmap chains (GL 1.5 §3.8.8, "Mipmapping"): level k+1 is level k reduced
//! by a box filter, down to 1x1.
//!
//! Level k+1 has size `max(1, ⌊w/2⌋) × max(1, ⌊h/2⌋)` (the GL 2.0 rule for
//! non-power-of-two sizes; GL 1.5 itself only allows powers of two) and is
//! computed from level k, not from level 0. Each output texel is the **area
//! average** of the part of level k it covers: for power-of-two sizes that
//! is the 2x2 mean, rounded half up exactly as integer arithmetic
//! `(a + b + c + d + 2) >> 2` (and `(a + b + 1) >> 1` once a side is 1),
//! which is how the reference images' mipmaps are made. For an odd side of
//! n texels each output texel covers n/⌊n/2⌋ source texels, partial texels at
//! its ends weighted by the fraction covered, so no texel is dropped and
//! none counts twice (a 2x2 box that skipped the last odd row or column
//! would shift the image by half a texel and lose its edge).

use super::image::TexImage;

/// The size of the level below a `width`x`height` level.
pub fn next_size(width: u32, height: u32) -> (u32, u32) {
    ((width / 2).max(1), (height / 2).max(1))
}

/// The number of levels of a full chain from `width`x`height` down to 1x1.
pub fn full_chain_len(width: u32, height: u32) -> usize {
    32 - width.max(height).leading_zeros() as usize
}

/// One box-filter step: `image` reduced to [`next_size`].
pub fn box_half(image: &TexImage) -> TexImage {
    let (w, h) = (image.width(), image.height());
    let (nw, nh) = next_size(w, h);
    let cols = footprints(w, nw);
    let rows = footprints(h, nh);
    let mut texels = Vec::with_capacity(nw as usize * nh as usize);
    for row in &rows {
        for col in &cols {
            let mut sum = [0.0f64; 4];
            for &(i, wi) in row {
                for &(j, wj) in col {
                    let t = image.texel(i, j);
                    for c in 0..4 {
                        sum[c] += wi * wj * f64::from(t[c]);
                    }
                }
            }
            // Weights are exact binary fractions for power-of-two sizes, so
            // this is the integer rule (sum + 2) >> 2 there.
            texels.push(sum.map(|v| (v + 0.5).floor().min(255.0) as u8));
        }
    }
    TexImage::new(nw, nh, texels).expect("a reduced level has a valid size")
}

/// For each of `to` output texels along an axis of `from` source texels, the
/// source texels it covers and the weight of each (weights sum to 1).
fn footprints(from: u32, to: u32) -> Vec<Vec<(u32, f64)>> {
    if from == to {
        return (0..from).map(|i| vec![(i, 1.0)]).collect();
    }
    let scale = f64::from(from) / f64::from(to);
    (0..to)
        .map(|k| {
            let lo = f64::from(k) * scale;
            let hi = f64::from(k + 1) * scale;
            let mut taps = Vec::new();
            let mut i = lo.floor() as u32;
            while f64::from(i) < hi && i < from {
                let covered = hi.min(f64::from(i + 1)) - lo.max(f64::from(i));
                if covered > 0.0 {
                    taps.push((i, covered / scale));
                }
                i += 1;
            }
            taps
        })
        .collect()
}

/// The full box-filtered chain: `level0`, then each reduction down to 1x1.
pub fn box_chain(level0: TexImage) -> Vec<TexImage> {
    let n = full_chain_len(level0.width(), level0.height());
    let mut levels = Vec::with_capacity(n);
    levels.push(level0);
    while levels.len() < n {
        let next = box_half(levels.last().expect("chain is never empty"));
        levels.push(next);
    }
    levels
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn image(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> TexImage {
        let texels = (0..h)
            .flat_map(|i| (0..w).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect();
        TexImage::new(w, h, texels).unwrap()
    }

    proptest! {
        /// Power-of-two reduction is exactly the integer rule of the
        /// reference harness (SCENES.md §1.5).
        #[test]
        fn power_of_two_reduction_is_the_integer_box_rule(
            seed in any::<u64>(), lw in 1u32..6, lh in 0u32..6,
        ) {
            let (w, h) = (1 << lw, 1 << lh);
            let px = |i: u32, j: u32| {
                let x = seed.wrapping_mul(6364136223846793005)
                    .wrapping_add(u64::from(i * 977 + j * 31));
                let x = x ^ (x >> 29);
                [x as u8, (x >> 8) as u8, (x >> 16) as u8, (x >> 24) as u8]
            };
            let img = image(w, h, px);
            let half = box_half(&img);
            for i in 0..half.height() {
                for j in 0..half.width() {
                    let got = half.texel(i, j);
                    #[allow(clippy::needless_range_loop)]
                    for c in 0..4 {
                        let expect = if w > 1 && h > 1 {
                            let s: u32 = [(2*i, 2*j), (2*i, 2*j+1), (2*i+1, 2*j), (2*i+1, 2*j+1)]
                                .iter().map(|&(a, b)| u32::from(img.texel(a, b)[c])).sum();
                            (s + 2) >> 2
                        } else if w > 1 {
                            (u32::from(img.texel(0, 2*j)[c]) + u32::from(img.texel(0, 2*j+1)[c]) + 1) >> 1
                        } else {
                            (u32::from(img.texel(2*i, 0)[c]) + u32::from(img.texel(2*i+1, 0)[c]) + 1) >> 1
                        };
                        prop_assert_eq!(u32::from(got[c]), expect);
                    }
                }
            }
        }

        /// Any size reduces to 1x1 in ⌊log2(max side)⌋ steps and keeps the
        /// mean of a constant image.
        #[test]
        fn chains_reach_one_by_one(w in 1u32..200, h in 1u32..200, v in any::<u8>()) {
            let chain = box_chain(image(w, h, |_, _| [v, v, v, v]));
            prop_assert_eq!(chain.len(), full_chain_len(w, h));
            let last = chain.last().unwrap();
            prop_assert_eq!((last.width(), last.height()), (1, 1));
            prop_assert!(chain.iter().all(|l| l.texels().iter().all(|t| *t == [v; 4])));
        }
    }

    #[test]
    fn odd_sizes_weigh_partial_texels() {
        // 3 texels 0, 90, 180 → one texel covering all three equally.
        let img = image(3, 1, |_, j| [(j * 90) as u8, 0, 0, 0]);
        assert_eq!(box_half(&img).texel(0, 0)[0], 90);
        // 5 → 2: [0, 2.5) and [2.5, 5): texels 0,1 and half of 2, etc.
        let img = image(5, 1, |_, j| [(j * 50) as u8, 0, 0, 0]);
        let half = box_half(&img);
        assert_eq!(half.texel(0, 0)[0], 40); // (0 + 50 + ½·100) / 2.5
        assert_eq!(half.texel(0, 1)[0], 160); // (½·100 + 150 + 200) / 2.5
    }
}

//! Helpers shared by the library's unit tests.

/// `n` pseudo-random RGBA texels (xorshift), the same for the same `seed`.
pub(crate) fn noise_texels(n: usize, seed: u32) -> Vec<[u8; 4]> {
    let mut x = seed.wrapping_mul(2654435761).wrapping_add(1);
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            x.to_le_bytes()
        })
        .collect()
}

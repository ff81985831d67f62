//! Keyframed values: a value given at some frames and interpolated between
//! them, linearly or smoothly, held or repeated outside them.
//!
//! The lecture animates by rates (its `xSpeed`, `ySpeed`: so many degrees
//! per frame, digest §8); keyframes describe motions a rate cannot, such as
//! a camera that flies round a scene and stops, or a light that swings back
//! and forth.

use std::ops::{Add, Mul, Sub};

/// How a track moves between its keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Straight from key to key at constant speed (GL-style `lerp`).
    #[default]
    Linear,
    /// A Catmull–Rom spline through the keys (cubic Hermite segments whose
    /// tangents are the slopes between each key's neighbours, allowing for
    /// unevenly spaced keys): the speed changes without jumps at the keys.
    /// A track that does not cycle starts and stops at rest.
    Smooth,
}

/// What can be keyframed: anything that can be added, subtracted and scaled
/// (numbers and vectors).
pub trait Animatable:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self>
{
}

impl<T: Copy + Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>> Animatable for T {}

/// A value keyed at frames.
#[derive(Clone, Debug, PartialEq)]
pub struct Track<T> {
    /// `(frame, value)`, frames strictly increasing; at least one key.
    keys: Vec<(f64, T)>,
    interpolation: Interpolation,
    /// Before the first key and after the last, the motion repeats, each lap
    /// carrying on from where the last one ended (a rotation keyed from 0 to
    /// 360 degrees spins on; a path whose last key is its first loops). When
    /// false the value holds at the first and last keys.
    cycle: bool,
}

impl<T: Animatable> Track<T> {
    /// A track through `keys`.
    ///
    /// Errors, as one sentence for the scene's error message: no keys, frames
    /// that are not finite or do not increase, a cycle with a single key.
    pub fn new(
        keys: Vec<(f64, T)>,
        interpolation: Interpolation,
        cycle: bool,
    ) -> Result<Self, String> {
        if keys.is_empty() {
            return Err("a track needs at least one key".into());
        }
        if let Some(i) = keys.iter().position(|(f, _)| !f.is_finite()) {
            return Err(format!("key {i}'s frame is not a finite number"));
        }
        if let Some(i) = keys.windows(2).position(|w| w[1].0 <= w[0].0) {
            return Err(format!(
                "key frames must increase, but key {} is at frame {} after frame {}",
                i + 1,
                keys[i + 1].0,
                keys[i].0
            ));
        }
        if cycle && keys.len() < 2 {
            return Err("a cycling track needs at least two keys".into());
        }
        Ok(Self {
            keys,
            interpolation,
            cycle,
        })
    }

    /// A value that never changes.
    pub fn constant(value: T) -> Self {
        Self {
            keys: vec![(0.0, value)],
            interpolation: Interpolation::Linear,
            cycle: false,
        }
    }

    /// The keys, `(frame, value)`.
    pub fn keys(&self) -> &[(f64, T)] {
        &self.keys
    }

    /// The value at `frame`.
    pub fn at(&self, frame: f64) -> T {
        let (first, last) = (self.keys[0], self.keys[self.keys.len() - 1]);
        if self.keys.len() == 1 {
            return first.1;
        }
        if !self.cycle {
            return self.within(frame.clamp(first.0, last.0));
        }
        let period = last.0 - first.0;
        let laps = ((frame - first.0) / period).floor();
        let local = (frame - laps * period).clamp(first.0, last.0);
        self.within(local) + self.drift() * laps
    }

    /// How far one lap of a cycle carries the value.
    fn drift(&self) -> T {
        self.keys[self.keys.len() - 1].1 - self.keys[0].1
    }

    /// The value at a frame between the first and last keys.
    fn within(&self, frame: f64) -> T {
        let n = self.keys.len();
        // The segment [i, i + 1] holding `frame`.
        let i = self
            .keys
            .partition_point(|(f, _)| *f <= frame)
            .saturating_sub(1)
            .min(n - 2);
        let ((t0, p0), (t1, p1)) = (self.keys[i], self.keys[i + 1]);
        let h = t1 - t0;
        let s = (frame - t0) / h;
        match self.interpolation {
            Interpolation::Linear => p0 + (p1 - p0) * s,
            Interpolation::Smooth => {
                let (m0, m1) = (self.tangent(i), self.tangent(i + 1));
                let (s2, s3) = (s * s, s * s * s);
                p0 * (2.0 * s3 - 3.0 * s2 + 1.0)
                    + m0 * (h * (s3 - 2.0 * s2 + s))
                    + p1 * (3.0 * s2 - 2.0 * s3)
                    + m1 * (h * (s3 - s2))
            }
        }
    }

    /// The spline's slope (value per frame) at key `i`: the slope between
    /// its neighbours, which for the ends of a cycle are the keys of the
    /// laps before and after; zero at the ends of a track that holds.
    fn tangent(&self, i: usize) -> T {
        let n = self.keys.len();
        let zero = self.keys[0].1 * 0.0;
        let interior = |a: usize, b: usize| {
            let ((ta, pa), (tb, pb)) = (self.keys[a], self.keys[b]);
            (pb - pa) * (1.0 / (tb - ta))
        };
        if i > 0 && i < n - 1 {
            return interior(i - 1, i + 1);
        }
        if !self.cycle {
            return zero;
        }
        // The ends of a cycle are the same point of the motion: the key
        // before is the last lap's second-to-last, the key after the next
        // lap's second.
        let period = self.keys[n - 1].0 - self.keys[0].0;
        let (tb, pb) = self.keys[n - 2];
        let (ta, pa) = self.keys[1];
        let before = (tb - period, pb - self.drift());
        (pa - before.1) * (1.0 / (ta - before.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn track(keys: &[(f64, f64)], interpolation: Interpolation, cycle: bool) -> Track<f64> {
        Track::new(keys.to_vec(), interpolation, cycle).unwrap()
    }

    #[test]
    fn passes_through_its_keys() {
        let keys = [(0.0, 1.0), (10.0, 5.0), (14.0, -2.0), (30.0, 0.5)];
        for interpolation in [Interpolation::Linear, Interpolation::Smooth] {
            for cycle in [false, true] {
                let t = track(&keys, interpolation, cycle);
                for (f, v) in keys {
                    assert!(
                        (t.at(f) - v).abs() < 1e-12,
                        "{interpolation:?} {cycle} at {f}"
                    );
                }
            }
        }
    }

    #[test]
    fn linear_is_straight_between_keys() {
        let t = track(
            &[(0.0, 0.0), (10.0, 5.0), (20.0, 3.0)],
            Interpolation::Linear,
            false,
        );
        assert_eq!(t.at(2.0), 1.0);
        assert_eq!(t.at(15.0), 4.0);
    }

    #[test]
    fn holds_outside_its_keys_without_a_cycle() {
        for interpolation in [Interpolation::Linear, Interpolation::Smooth] {
            let t = track(&[(5.0, 2.0), (10.0, 7.0)], interpolation, false);
            assert_eq!(t.at(-100.0), 2.0);
            assert_eq!(t.at(4.0), 2.0);
            assert_eq!(t.at(11.0), 7.0);
            assert_eq!(t.at(1e9), 7.0);
        }
    }

    #[test]
    fn a_cycle_carries_on_from_each_lap() {
        // A rotation keyed 0..360 over 90 frames spins on at 4 degrees per frame.
        let spin = track(&[(0.0, 0.0), (90.0, 360.0)], Interpolation::Linear, true);
        for f in [-45.0, 0.0, 100.0, 180.0, 1000.5] {
            assert!(
                (spin.at(f) - 4.0 * f).abs() < 1e-9,
                "at {f}: {}",
                spin.at(f)
            );
        }
        // A closed path repeats exactly.
        let path = track(
            &[(10.0, 1.0), (20.0, 3.0), (30.0, 1.0)],
            Interpolation::Smooth,
            true,
        );
        for f in [11.0, 17.5, 23.0, 29.9] {
            assert!((path.at(f) - path.at(f + 20.0)).abs() < 1e-12);
            assert!((path.at(f) - path.at(f - 60.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn smooth_starts_and_stops_at_rest_and_eases() {
        let t = track(&[(0.0, 0.0), (10.0, 1.0)], Interpolation::Smooth, false);
        // Hermite with zero end tangents is smoothstep: 3s² − 2s³.
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            assert!((t.at(10.0 * s) - (3.0 * s * s - 2.0 * s * s * s)).abs() < 1e-12);
        }
        let speed = |f: f64| (t.at(f + 1e-4) - t.at(f - 1e-4)) / 2e-4;
        assert!(speed(1e-3).abs() < 1e-3 && speed(10.0 - 1e-3).abs() < 1e-3);
    }

    #[test]
    fn smooth_has_no_jump_in_speed_at_a_key() {
        // Unevenly spaced keys: the slope from the left and from the right of
        // each inner key agree (C¹), where linear interpolation's do not.
        let keys = [(0.0, 0.0), (3.0, 2.0), (20.0, -1.0), (24.0, 4.0)];
        let t = track(&keys, Interpolation::Smooth, true);
        let lin = track(&keys, Interpolation::Linear, true);
        let e = 1e-6;
        for &(f, _) in &keys {
            let left = (t.at(f) - t.at(f - e)) / e;
            let right = (t.at(f + e) - t.at(f)) / e;
            assert!((left - right).abs() < 1e-4, "at {f}: {left} vs {right}");
        }
        let (f, _) = keys[1];
        let left = (lin.at(f) - lin.at(f - e)) / e;
        let right = (lin.at(f + e) - lin.at(f)) / e;
        assert!((left - right).abs() > 0.5);
    }

    #[test]
    fn smooth_cycle_of_two_keys_is_constant_speed() {
        let t = track(&[(0.0, 0.0), (90.0, 360.0)], Interpolation::Smooth, true);
        for f in [3.0, 45.0, 89.0, 200.0] {
            assert!((t.at(f) - 4.0 * f).abs() < 1e-9);
        }
    }

    #[test]
    fn vectors_interpolate_per_component() {
        let t = Track::new(
            vec![
                (0.0, DVec3::new(0.0, 10.0, -2.0)),
                (4.0, DVec3::new(4.0, 6.0, 2.0)),
            ],
            Interpolation::Linear,
            false,
        )
        .unwrap();
        assert_eq!(t.at(1.0), DVec3::new(1.0, 9.0, -1.0));
    }

    #[test]
    fn bad_keys_are_refused() {
        let e = |keys: Vec<(f64, f64)>, cycle| {
            Track::new(keys, Interpolation::Linear, cycle).unwrap_err()
        };
        assert!(e(vec![], false).contains("at least one key"));
        assert!(e(vec![(0.0, 1.0), (0.0, 2.0)], false).contains("must increase"));
        assert!(e(vec![(5.0, 1.0), (2.0, 2.0)], false).contains("key 1"));
        assert!(e(vec![(f64::NAN, 1.0)], false).contains("finite"));
        assert!(e(vec![(0.0, 1.0)], true).contains("two keys"));
    }
}

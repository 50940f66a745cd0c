//! Typed spaces: what values an environment accepts and returns.
//!
//! Like Gymnasium's `spaces`, a space can `sample` a value, say whether it `contains` one and
//! report its `shape`. Sampling takes the caller's RNG so that every draw is reproducible.

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::obs::Observation;

/// A set of values of type `T`.
pub trait Space<T> {
    /// Draws a value uniformly from the space.
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> T;
    /// Whether `value` lies in the space.
    fn contains(&self, value: &T) -> bool;
    /// The shape of a value, outermost dimension first.
    fn shape(&self) -> Vec<usize>;
}

/// A box `[low, high]^n` of `f32` vectors (Gymnasium's `Box`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoxSpace {
    /// Lower bound of each component.
    pub low: Vec<f32>,
    /// Upper bound of each component.
    pub high: Vec<f32>,
}

impl BoxSpace {
    /// A box with the same bounds on each of `n` components.
    pub fn uniform(n: usize, low: f32, high: f32) -> Self {
        Self {
            low: vec![low; n],
            high: vec![high; n],
        }
    }
}

impl Space<Vec<f32>> for BoxSpace {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec<f32> {
        self.low
            .iter()
            .zip(&self.high)
            .map(|(&l, &h)| rng.random_range(l..=h))
            .collect()
    }

    fn contains(&self, value: &Vec<f32>) -> bool {
        value.len() == self.low.len()
            && value
                .iter()
                .zip(self.low.iter().zip(&self.high))
                .all(|(v, (l, h))| v.is_finite() && v >= l && v <= h)
    }

    fn shape(&self) -> Vec<usize> {
        vec![self.low.len()]
    }
}

/// The observation space of the manipulation environments: a dictionary of an `rgb` image
/// (H×W×3 `u8`), a `depth` image (H×W `f32`, metres along the optical axis, in
/// `[0, max_depth]`) and an object `mask` (H×W `u8`, values 0 or 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObservationSpace {
    /// Image height in pixels.
    pub height: usize,
    /// Image width in pixels.
    pub width: usize,
    /// Largest depth value an observation may hold, in metres.
    pub max_depth: f32,
}

impl Space<Observation> for ObservationSpace {
    /// Samples random noise images of the right shape (useful for testing models, not physics).
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Observation {
        let mut obs = Observation::blank(self.height, self.width);
        obs.rgb.iter_mut().for_each(|p| *p = rng.random());
        obs.depth
            .iter_mut()
            .for_each(|d| *d = rng.random_range(0.0..=self.max_depth));
        obs.mask
            .iter_mut()
            .for_each(|m| *m = rng.random_range(0..=1));
        obs
    }

    fn contains(&self, obs: &Observation) -> bool {
        obs.rgb.dim() == (self.height, self.width, 3)
            && obs.depth.dim() == (self.height, self.width)
            && obs.mask.dim() == (self.height, self.width)
            && obs
                .depth
                .iter()
                .all(|d| d.is_finite() && *d >= 0.0 && *d <= self.max_depth)
            && obs.mask.iter().all(|m| *m <= 1)
    }

    fn shape(&self) -> Vec<usize> {
        vec![self.height, self.width, 3]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn box_samples_lie_inside_and_outside_values_do_not() {
        let space = BoxSpace::uniform(6, -1.0, 1.0);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..1000 {
            assert!(space.contains(&space.sample(&mut rng)));
        }
        assert!(!space.contains(&vec![0.0; 5]));
        assert!(!space.contains(&vec![0.0, 0.0, 0.0, 0.0, 0.0, f32::NAN]));
        assert!(!space.contains(&vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.01]));
        assert_eq!(space.shape(), vec![6]);
    }
}

/// The action space of the manipulation environments: [`PickPull`](crate::PickPull) actions,
/// `[-1, 1]^6` (Gymnasium `Box(-1, 1, (6,), float32)`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PickPullSpace;

impl PickPullSpace {
    /// A uniform action whose pick pixel is drawn uniformly from the object pixels of `obs`
    /// (the random policy of the thesis's datasets); uniform everywhere if no object is visible.
    pub fn sample_on_mask<R: Rng + ?Sized>(
        &self,
        obs: &Observation,
        rng: &mut R,
    ) -> crate::PickPull {
        let mut a = self.sample(rng);
        let on: Vec<(usize, usize)> = obs
            .mask
            .indexed_iter()
            .filter(|(_, m)| **m != 0)
            .map(|(ix, _)| ix)
            .collect();
        if !on.is_empty() {
            let (r, c) = on[rng.random_range(0..on.len())];
            (a.0[0], a.0[1]) = crate::PickPull::normalised_pixel(c, r, obs.width(), obs.height());
        }
        a
    }
}

impl Space<crate::PickPull> for PickPullSpace {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> crate::PickPull {
        crate::PickPull(std::array::from_fn(|_| rng.random_range(-1.0..=1.0)))
    }

    fn contains(&self, value: &crate::PickPull) -> bool {
        value.validate().is_ok()
    }

    fn shape(&self) -> Vec<usize> {
        vec![6]
    }
}

//! Where an agent may pick: the object pixels of the current observation, as normalised
//! `(u, v)` coordinates of the action, and the off-object pick that makes an action a no-op.

use drape_envs::{Observation, PickPull};
use rand::Rng;

use crate::model::shrink_to_small_pull;

/// The object pixels of one observation, ready for sampling and snapping picks.
#[derive(Debug, Clone)]
pub struct MaskPicks {
    on: Vec<(f32, f32)>,
    off: Option<(f32, f32)>,
}

impl MaskPicks {
    /// The pick pixels of `obs` (its mask's object pixels, pixel centres).
    pub fn new(obs: &Observation) -> Self {
        let (w, h) = (obs.width(), obs.height());
        let mut on = Vec::new();
        let (mut corner, mut any) = (None, None);
        for ((row, col), m) in obs.mask.indexed_iter() {
            let uv = PickPull::normalised_pixel(col, row, w, h);
            if *m != 0 {
                on.push(uv);
            } else if is_frame_corner(row, col, w, h) {
                corner = corner.or(Some(uv));
            } else {
                any = any.or(Some(uv));
            }
        }
        Self {
            on,
            off: corner.or(any),
        }
    }

    /// Whether no object pixel is in view (sampling then falls back to the whole image).
    pub fn is_empty(&self) -> bool {
        self.on.is_empty()
    }

    /// Object pixels.
    pub fn len(&self) -> usize {
        self.on.len()
    }

    /// A pick drawn uniformly from the object pixels (uniform over the image if none).
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> (f32, f32) {
        if self.on.is_empty() {
            return (rng.random_range(-1.0..=1.0), rng.random_range(-1.0..=1.0));
        }
        self.on[rng.random_range(0..self.on.len())]
    }

    /// A uniform action whose pick is on the object — the random policy of the datasets.
    pub fn sample_action<R: Rng + ?Sized>(&self, rng: &mut R) -> PickPull {
        let (u, v) = self.sample(rng);
        let mut a: [f32; 6] = std::array::from_fn(|_| rng.random_range(-1.0..=1.0));
        (a[0], a[1]) = (u, v);
        PickPull(a)
    }

    /// A planner's candidate: [`sample_action`](Self::sample_action), shrunk to a small pull
    /// with probability `small_share`. The extra draw is made only when `small_share > 0`, so
    /// planners without small candidates keep their random streams.
    pub fn sample_candidate<R: Rng + ?Sized>(&self, rng: &mut R, small_share: f32) -> PickPull {
        let mut action = self.sample_action(rng);
        if small_share > 0.0 && rng.random::<f32>() < small_share {
            shrink_to_small_pull(&mut action.0);
        }
        action
    }

    /// The object pixel nearest to `(u, v)` (unchanged if no object is in view).
    pub fn snap(&self, (u, v): (f32, f32)) -> (f32, f32) {
        self.on
            .iter()
            .copied()
            .min_by(|a, b| {
                let da = (a.0 - u).powi(2) + (a.1 - v).powi(2);
                let db = (b.0 - u).powi(2) + (b.1 - v).powi(2);
                da.total_cmp(&db)
            })
            .unwrap_or((u, v))
    }

    /// An action that leaves the object alone: a pick on a pixel off the object, which the
    /// environment reports as a miss and carries out without stepping the simulation. `None`
    /// when the object covers the whole image.
    pub fn no_op(&self) -> Option<PickPull> {
        self.off
            .map(|(u, v)| PickPull::new(u, v, -1.0, 0.0, 0.0, 0.0))
    }
}

fn is_frame_corner(row: usize, col: usize, w: usize, h: usize) -> bool {
    (row == 0 || row + 1 == h) && (col == 0 || col + 1 == w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn square() -> Observation {
        let mut obs = Observation::blank(8, 8);
        for r in 2..5 {
            for c in 3..6 {
                obs.mask[[r, c]] = 1;
            }
        }
        obs
    }

    #[test]
    fn samples_and_snaps_stay_on_the_object() {
        let obs = square();
        let picks = MaskPicks::new(&obs);
        assert_eq!(picks.len(), 9);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        let on_mask = |(u, v): (f32, f32)| {
            let col = ((u + 1.0) * 0.5 * 8.0) as usize;
            let row = ((v + 1.0) * 0.5 * 8.0) as usize;
            obs.mask[[row, col]] == 1
        };
        for _ in 0..100 {
            assert!(on_mask(picks.sample(&mut rng)));
            let a = picks.sample_action(&mut rng);
            assert!(on_mask((a.u(), a.v())) && a.validate().is_ok());
        }
        assert!(on_mask(picks.snap((-1.0, -1.0))));
        assert!(on_mask(picks.snap((0.9, 0.9))));
    }

    #[test]
    fn the_no_op_picks_off_the_object() {
        let obs = square();
        let a = MaskPicks::new(&obs).no_op().unwrap();
        let col = ((a.u() + 1.0) * 0.5 * 8.0) as usize;
        let row = ((a.v() + 1.0) * 0.5 * 8.0) as usize;
        assert_eq!(obs.mask[[row, col]], 0);
        let mut full = Observation::blank(2, 2);
        full.mask.fill(1);
        assert!(MaskPicks::new(&full).no_op().is_none());
    }
}

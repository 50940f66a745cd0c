//! What the goal critic learns from: every recorded state of a dataset split with the pulls
//! tried from it — holding still, the recorded pull and the hard negatives — their predicted
//! next latents under a frozen model, and their outcome masks; and the frames that serve as
//! goals.

use burn::tensor::{Device, Tensor, TensorData};

use crate::dataset::Dataset;
use crate::model::{Cfm, Frame, ModelConfig, actions_to_tensor, frames_to_tensor};
use crate::model::{ZERO_ACTION, squared_distance};

/// Frames encoded per batch.
const ENCODE_BATCH: usize = 256;

/// Where a candidate's outcome mask is in the dataset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Frame `t` of trajectory `traj` (holding still: the state itself; the recorded pull:
    /// the next frame).
    Frame {
        /// Trajectory.
        traj: usize,
        /// Frame.
        t: usize,
    },
    /// Hard negative `j` of action `t` of trajectory `traj`.
    Negative {
        /// Trajectory.
        traj: usize,
        /// Action.
        t: usize,
        /// Negative.
        j: usize,
    },
}

/// The states of one split with their candidates (see the module docs).
#[derive(Debug, Clone)]
pub struct CandidateTable {
    /// Latent size.
    pub k: usize,
    /// Candidates per state: hold, the recorded pull, then the hard negatives.
    pub per_state: usize,
    /// Latent of every frame of the split, `frames × k` (frame `i` is `frames[i]`).
    pub z: Vec<f32>,
    /// `(trajectory, t)` of every frame of the split; states are the frames with `t <
    /// traj_len`, goals are all of them.
    pub frames: Vec<(usize, usize)>,
    /// Index into `frames` of every state.
    pub states: Vec<usize>,
    /// Predicted next latents, `states × per_state × k` (the hold's: the state's own latent).
    pub next: Vec<f32>,
    /// Candidate actions, `states × per_state` (the hold: [`ZERO_ACTION`]).
    pub actions: Vec<[f32; 6]>,
    /// Candidate outcomes, `states × per_state`.
    pub outcomes: Vec<Outcome>,
    /// Index into `frames` of the tenth of the frames with the largest object masks: the
    /// flattest cloth, the straightest rope (goals like SmoothCloth's and FlattenRope's).
    pub flattest: Vec<usize>,
    /// Frames per trajectory (`traj_len + 1`).
    pub traj_frames: usize,
}

impl CandidateTable {
    /// Encodes the trajectories `trajs` of `ds` with `cfm` and predicts every candidate.
    pub fn build(
        ds: &Dataset,
        trajs: &[usize],
        cfm: &Cfm,
        config: &ModelConfig,
        device: &Device,
    ) -> Self {
        let (k, len, m) = (config.k, ds.traj_len(), ds.hard_negatives());
        let frames: Vec<(usize, usize)> = trajs
            .iter()
            .flat_map(|&tr| (0..=len).map(move |t| (tr, t)))
            .collect();
        let mut z = Vec::with_capacity(frames.len() * k);
        for chunk in frames.chunks(ENCODE_BATCH) {
            let f: Vec<Frame> = chunk
                .iter()
                .map(|&(tr, t)| Frame {
                    rgb: ds.rgb(tr, t),
                    depth: ds.depth(tr, t),
                })
                .collect();
            z.extend(to_vec(
                cfm.encoder.forward(frames_to_tensor(&f, config, device)),
            ));
        }
        let per_state = 2 + m;
        let states: Vec<usize> = (0..frames.len()).filter(|&i| frames[i].1 < len).collect();
        let mut actions = Vec::with_capacity(states.len() * per_state);
        let mut outcomes = Vec::with_capacity(states.len() * per_state);
        for &i in &states {
            let (traj, t) = frames[i];
            actions.push(ZERO_ACTION);
            outcomes.push(Outcome::Frame { traj, t });
            actions.push(as_action(ds.action(traj, t)));
            outcomes.push(Outcome::Frame { traj, t: t + 1 });
            for j in 0..m {
                actions.push(as_action(ds.negative_action(traj, t, j)));
                outcomes.push(Outcome::Negative { traj, t, j });
            }
        }
        let from: Vec<f32> = states
            .iter()
            .flat_map(|&i| z[i * k..(i + 1) * k].repeat(per_state))
            .collect();
        let mut next = Vec::with_capacity(from.len());
        let rows = ENCODE_BATCH * per_state;
        for (zc, ac) in from.chunks(rows * k).zip(actions.chunks(rows)) {
            let b = ac.len();
            let zt = Tensor::from_data(TensorData::new(zc.to_vec(), [b, k]), device);
            let refs: Vec<&[f32]> = ac.iter().map(|a| a.as_slice()).collect();
            next.extend(to_vec(
                cfm.transition.forward(zt, actions_to_tensor(&refs, device)),
            ));
        }
        // holding still changes nothing: its "prediction" is the exact latent
        for (s, &i) in states.iter().enumerate() {
            let row = s * per_state * k;
            next[row..row + k].copy_from_slice(&z[i * k..(i + 1) * k]);
        }
        let area = |i: usize| {
            let (tr, t) = frames[i];
            ds.mask(tr, t).iter().filter(|&&m| m != 0).count()
        };
        let mut by_area: Vec<usize> = (0..frames.len()).collect();
        by_area.sort_by_key(|&i| std::cmp::Reverse(area(i)));
        by_area.truncate(frames.len().div_ceil(10));
        Self {
            k,
            per_state,
            z,
            frames,
            states,
            next,
            actions,
            outcomes,
            flattest: by_area,
            traj_frames: len + 1,
        }
    }

    /// The latent of frame `i`.
    pub fn latent(&self, i: usize) -> &[f32] {
        &self.z[i * self.k..(i + 1) * self.k]
    }

    /// The predicted next latent of candidate `c` of state `s`.
    pub fn predicted(&self, s: usize, c: usize) -> &[f32] {
        let row = (s * self.per_state + c) * self.k;
        &self.next[row..row + self.k]
    }

    /// The object mask of candidate `c` of state `s`'s outcome.
    pub fn outcome_mask<'a>(&self, ds: &'a Dataset, s: usize, c: usize) -> &'a [u8] {
        match self.outcomes[s * self.per_state + c] {
            Outcome::Frame { traj, t } => ds.mask(traj, t),
            Outcome::Negative { traj, t, j } => ds.negative_mask(traj, t, j),
        }
    }

    /// The true IoU of every candidate of state `s` with the mask of goal frame `g`.
    pub fn true_iou(&self, ds: &Dataset, s: usize, g: usize) -> Vec<f32> {
        let (gt, gf) = self.frames[g];
        let goal = ds.mask(gt, gf);
        (0..self.per_state)
            .map(|c| mask_iou(self.outcome_mask(ds, s, c), goal))
            .collect()
    }

    /// The planners' latent cost of every candidate of state `s` towards goal frame `g`.
    pub fn latent_cost(&self, s: usize, g: usize) -> Vec<f32> {
        let goal = self.latent(g);
        (0..self.per_state)
            .map(|c| squared_distance(self.predicted(s, c), goal))
            .collect()
    }
}

/// IoU of two masks of equal length (nonzero = object); 1 when both are empty, as the tasks'.
pub fn mask_iou(a: &[u8], b: &[u8]) -> f32 {
    drape_envs::metrics::iou_of(a, b) as f32
}

fn as_action(a: &[f32]) -> [f32; 6] {
    std::array::from_fn(|i| a[i])
}

fn to_vec<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data()
        .try_to_vec::<f32>()
        .expect("the models compute in f32")
}

#[cfg(test)]
mod tests {
    use super::mask_iou;

    #[test]
    fn mask_iou_matches_the_tasks_definition() {
        assert_eq!(mask_iou(&[1, 1, 0, 0], &[0, 1, 1, 0]), 1.0 / 3.0);
        assert_eq!(mask_iou(&[0, 0], &[0, 0]), 1.0);
        assert_eq!(mask_iou(&[255, 0], &[1, 0]), 1.0);
    }
}

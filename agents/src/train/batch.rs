//! Drawing batches of transitions (o_t, u_t, o_{t+1}) from a dataset and turning them into
//! tensors.
//!
//! A batch takes each transition from a different trajectory when there are enough
//! trajectories, so that the other rows are negatives from other trajectories; otherwise rows
//! of the same trajectory are masked out of each other's negatives by the loss.

use burn::tensor::{Bool, Device, Tensor};
use rand::Rng;
use rand::SeedableRng;
use rand::seq::index;
use rand_chacha::ChaCha8Rng;

use crate::dataset::{Dataset, Planes};
use crate::model::loss::negatives_mask;
use crate::model::{Channels, Frame, ModelConfig, actions_to_tensor, frames_to_tensor};

/// The image planes a model with these input channels reads: what training, evaluating or
/// training its critic loads of a dataset.
pub fn planes_read_by(channels: Channels) -> Planes {
    Planes {
        rgb: channels != Channels::Depth,
        depth: channels != Channels::Rgb,
    }
}

/// One transition: frame `t` of trajectory `traj`, the action after it, and frame `t + 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pick {
    /// Global trajectory index.
    pub traj: usize,
    /// Time step, `0..traj_len`.
    pub t: usize,
}

/// Draws `batch` transitions from `trajectories` (distinct trajectories when possible).
pub fn draw<R: Rng + ?Sized>(
    trajectories: &[usize],
    traj_len: usize,
    batch: usize,
    rng: &mut R,
) -> Vec<Pick> {
    let n = trajectories.len();
    let chosen: Vec<usize> = if n >= batch {
        index::sample(rng, n, batch).into_iter().collect()
    } else {
        (0..batch).map(|_| rng.random_range(0..n)).collect()
    };
    chosen
        .into_iter()
        .map(|i| Pick {
            traj: trajectories[i],
            t: rng.random_range(0..traj_len),
        })
        .collect()
}

/// The random stream of stream `stream` (a step number, or a fixed id) of a run with `seed`.
pub fn stream_rng(seed: u64, stream: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(crate::dataset::manifest::splitmix(
        seed ^ crate::dataset::manifest::splitmix(stream),
    ))
}

/// Fixed evaluation batches over `trajectories`: `count` batches of `min(batch,
/// trajectories.len())` transitions from distinct trajectories.
pub fn eval_batches(
    trajectories: &[usize],
    traj_len: usize,
    batch: usize,
    count: usize,
    seed: u64,
) -> Vec<Vec<Pick>> {
    let mut rng = stream_rng(seed, u64::MAX);
    let b = batch.min(trajectories.len()).max(1);
    (0..count)
        .map(|_| draw(trajectories, traj_len, b, &mut rng))
        .collect()
}

/// A batch as tensors.
#[derive(Debug, Clone)]
pub struct Batch {
    /// `[B, c, S, S]` observations o_t.
    pub obs: Tensor<4>,
    /// `[B, c, S, S]` observations o_{t+1}.
    pub next: Tensor<4>,
    /// `[B, 6]` actions u_t.
    pub actions: Tensor<2>,
    /// `[B, B]` negatives mask (true = not a negative).
    pub mask: Tensor<2, Bool>,
    /// `[B·m, c, S, S]` the hard negatives' outcomes, `m` per transition in order, when the
    /// dataset has them.
    pub hard: Option<Tensor<4>>,
    /// `[B·m, 6]` the hard negatives' actions, in the order of `hard`.
    pub hard_actions: Option<Tensor<2>>,
}

impl Batch {
    /// Builds the tensors of `picks` on `device`.
    pub fn new(ds: &Dataset, picks: &[Pick], config: &ModelConfig, device: &Device) -> Self {
        let frame = |traj, t| Frame {
            rgb: ds.rgb(traj, t),
            depth: ds.depth(traj, t),
        };
        let obs: Vec<Frame> = picks.iter().map(|p| frame(p.traj, p.t)).collect();
        let next: Vec<Frame> = picks.iter().map(|p| frame(p.traj, p.t + 1)).collect();
        let actions: Vec<&[f32]> = picks.iter().map(|p| ds.action(p.traj, p.t)).collect();
        let trajs: Vec<usize> = picks.iter().map(|p| p.traj).collect();
        let hard = (ds.hard_negatives() > 0).then(|| {
            let frames: Vec<Frame> = picks
                .iter()
                .flat_map(|p| {
                    (0..ds.hard_negatives()).map(move |j| Frame {
                        rgb: ds.negative_rgb(p.traj, p.t, j),
                        depth: ds.negative_depth(p.traj, p.t, j),
                    })
                })
                .collect();
            frames_to_tensor(&frames, config, device)
        });
        let hard_actions = (ds.hard_negatives() > 0).then(|| {
            let actions: Vec<&[f32]> = picks
                .iter()
                .flat_map(|p| {
                    (0..ds.hard_negatives()).map(move |j| ds.negative_action(p.traj, p.t, j))
                })
                .collect();
            actions_to_tensor(&actions, device)
        });
        Self {
            obs: frames_to_tensor(&obs, config, device),
            next: frames_to_tensor(&next, config, device),
            actions: actions_to_tensor(&actions, device),
            mask: negatives_mask(&trajs, device),
            hard,
            hard_actions,
        }
    }
}

//! `drape critic`: trains a goal critic ([`Critic`]) on a trained model's frozen encoder and
//! forward model, and measures on the held-out split whether it orders the pulls from a state
//! better than the planners' latent cost ‖ẑ′ − z_g‖².
//!
//! A training example is a state of the training split with its candidates (holding still,
//! the recorded pull, the hard negatives; [`CandidateTable`]) and a goal frame of the split,
//! drawn as the tasks' goals come: a third from the flattest tenth of the frames (the flat
//! goals of SmoothCloth and FlattenRope), a third from the state's own trajectory (a goal a
//! few pulls away, as a tracking task's next sub-goal) and a third from any frame (a random
//! configuration, as RandomCloth's). With [`CriticTrainConfig::near_goals`] a share of the
//! examples instead takes a goal within [`NEAR_FRAMES`] frames of the state in its own
//! trajectory, the state itself included — a goal that is reached or nearly so, where holding
//! still or a small correction wins (a tracking task whose start already overlaps its
//! sub-goal). The target of each candidate is the IoU of its outcome's mask with the goal's.
//! The loss is the squared error of the predicted IoU plus `rank_weight` times the squared
//! error of its deviation from the state's mean, or from the hold's
//! ([`RankAgainst`]) — the part that orders one state's pulls, which is all an argmin over
//! candidates uses.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::{Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::TrainedModel;
use super::batch::planes_read_by;
use super::checkpoint::{files, read_json, save_module, write_json};
use super::critic_data::CandidateTable;
use super::device::DeviceKind;
use super::error::TrainError;
use crate::dataset::Dataset;
use crate::model::{Critic, CriticConfig, actions_to_tensor};
use crate::progress::Progress;
use crate::rank::spearman;

/// The critic's weights in a model folder.
pub const CRITIC_FILE: &str = "critic.bpk";
/// Its settings and held-out report in a model folder.
pub const CRITIC_REPORT_FILE: &str = "critic.json";

/// How far (in frames of the state's own trajectory) a near goal may lie from the state.
pub const NEAR_FRAMES: usize = 2;

/// What the within-state term of the critic's loss measures each candidate's IoU against.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RankAgainst {
    /// The mean over the state's candidates: the critic learns their order.
    #[default]
    Mean,
    /// Holding still: the critic learns each pull's gain over holding, the comparison a
    /// planner makes before it pulls.
    Hold,
}

impl RankAgainst {
    /// Every value, as `--rank-against` spells it.
    pub const ALL: [(&'static str, RankAgainst); 2] =
        [("mean", RankAgainst::Mean), ("hold", RankAgainst::Hold)];
}

impl std::str::FromStr for RankAgainst {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .iter()
            .find(|(name, _)| *name == s)
            .map(|&(_, r)| r)
            .ok_or_else(|| format!("unknown --rank-against '{s}': use mean or hold"))
    }
}

/// Settings of a critic run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriticTrainConfig {
    /// Hidden width of the critic.
    pub hidden: usize,
    /// Adam steps.
    pub steps: usize,
    /// (state, goal) examples per step.
    pub batch_size: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// Weight of the within-state term of the loss.
    pub rank_weight: f32,
    /// Held-out (state, goal) examples of the report.
    pub eval_examples: usize,
    /// Seed of the weights, the draws and the held-out examples.
    pub seed: u64,
    /// Share (0 to 1) of the training examples whose goal is near the state (module docs).
    #[serde(default)]
    pub near_goals: f64,
    /// What the within-state term compares each candidate with.
    #[serde(default)]
    pub rank_against: RankAgainst,
}

impl Default for CriticTrainConfig {
    fn default() -> Self {
        Self {
            hidden: 256,
            steps: 4000,
            batch_size: 128,
            lr: 1e-3,
            rank_weight: 4.0,
            eval_examples: 4000,
            seed: 0,
            near_goals: 0.0,
            rank_against: RankAgainst::Mean,
        }
    }
}

impl CriticTrainConfig {
    /// Checks the values.
    pub fn validate(&self) -> Result<(), TrainError> {
        let bad = |m: &str| Err(TrainError::Config(m.into()));
        if self.steps == 0 || self.batch_size == 0 || self.eval_examples == 0 {
            return bad("--steps, --batch and --eval-examples must each be at least 1");
        }
        if !(self.lr.is_finite() && self.lr > 0.0) {
            return bad("--lr must be a positive number");
        }
        if !(self.rank_weight.is_finite() && self.rank_weight >= 0.0) {
            return bad("--rank-weight must be a number ≥ 0");
        }
        if self.hidden == 0 {
            return bad("--hidden must be at least 1");
        }
        if !(0.0..=1.0).contains(&self.near_goals) {
            return bad("--near-goals is a share: a number from 0 to 1");
        }
        Ok(())
    }
}

/// How one way of scoring candidates did on the held-out examples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ScorerReport {
    /// Share of examples where its best candidate is the truly best one (chance: 1 / the
    /// candidates per state).
    pub top1: f64,
    /// Mean Spearman correlation of its score with the true IoU over one state's candidates.
    pub spearman: f64,
    /// Mean true IoU of its best candidate.
    pub pick_iou: f64,
    /// Share of examples where its best candidate ends strictly above holding still.
    pub pick_beats_hold: f64,
}

/// The held-out report of a critic (`critic.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticReport {
    /// The architecture.
    pub critic: CriticConfig,
    /// The run's settings.
    pub train: CriticTrainConfig,
    /// The model folder whose encoder and forward model it was trained on.
    #[serde(default)]
    pub model: PathBuf,
    /// The dataset it was trained on.
    pub data: PathBuf,
    /// Candidates per state (hold, recorded pull, hard negatives).
    pub candidates: usize,
    /// Training states.
    pub train_states: usize,
    /// Held-out examples scored.
    pub eval_examples: usize,
    /// Mean squared error of the predicted IoU, held out.
    pub mse: f64,
    /// The critic's ordering.
    pub by_critic: ScorerReport,
    /// The planners' latent cost ‖ẑ′ − z_g‖² (the hold: ‖z − z_g‖²) on the same examples.
    pub by_latent: ScorerReport,
    /// Mean true IoU of holding still.
    pub hold_iou: f64,
    /// Mean true IoU of the best candidate (a perfect ordering).
    pub best_iou: f64,
    /// The same comparison on held-out examples whose goals are all near their states
    /// (absent in reports written before it was measured).
    #[serde(default)]
    pub near: Option<Comparison>,
    /// Wall-clock seconds of the Adam steps.
    pub train_seconds: f64,
}

/// The critic against the latent cost on a set of held-out examples; in a report, the set
/// whose goals are all near their states (module docs), where holding still often wins.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// Held-out examples scored.
    pub eval_examples: usize,
    /// The critic's ordering.
    pub by_critic: ScorerReport,
    /// The latent cost's.
    pub by_latent: ScorerReport,
    /// Mean true IoU of holding still.
    pub hold_iou: f64,
    /// Mean true IoU of the best candidate.
    pub best_iou: f64,
    /// Share of the examples where holding still is (one of) the best candidates.
    pub hold_is_best: f64,
    /// Share where the critic's pick is holding still.
    pub critic_holds: f64,
}

/// Trains a critic for the model in `model_dir` on `data` and writes `critic.bpk` and
/// `critic.json` into `out` — the model folder itself, or another folder that the model's
/// files (all but optimiser states) are first copied to, so it is a complete model folder.
pub fn train_critic(
    model_dir: &Path,
    data: &Path,
    out: &Path,
    config: &CriticTrainConfig,
    device: DeviceKind,
    progress: &dyn Progress,
) -> Result<CriticReport, TrainError> {
    config.validate()?;
    check_out(model_dir, out)?;
    let device = device.device()?;
    let model = TrainedModel::load(model_dir, &device)?;
    let mc = model.model_config().clone();
    let ds = Dataset::load_planes(data, planes_read_by(mc.channels))?;
    if ds.hard_negatives() == 0 {
        return Err(TrainError::Config(format!(
            "a critic learns to order the pulls from one state, and {} records one pull per state; collect a dataset with `drape collect --hard-negatives N` (1 to 3)",
            data.display()
        )));
    }
    if mc.image_size != ds.image_size() {
        return Err(TrainError::Config(format!(
            "the model sees {0}×{0} images and {1} holds {2}×{2}; train the critic on data of the model's image size",
            mc.image_size,
            data.display(),
            ds.image_size()
        )));
    }
    progress.start(config.steps as u64, "critic steps");
    let split = &ds.manifest.split;
    let train = CandidateTable::build(&ds, &split.train, &model.cfm, &mc, &device);
    let test = CandidateTable::build(&ds, &split.test, &model.cfm, &mc, &device);
    if train.states.is_empty() || test.states.is_empty() {
        return Err(TrainError::Config(format!(
            "{} needs trajectories in both splits to train and check a critic",
            data.display()
        )));
    }

    let critic_config = CriticConfig {
        k: mc.k,
        hidden: config.hidden,
    };
    let ad = device.clone().autodiff();
    ad.seed(config.seed);
    let mut critic = Critic::new(&critic_config, &ad);
    let mut optim = AdamConfig::new().init();
    let mut rng = ChaCha8Rng::seed_from_u64(config.seed ^ 0x00C8_171C);
    let started = Instant::now();
    for _ in 0..config.steps {
        let examples = draw(&train, config.batch_size, config.near_goals, &mut rng);
        let (inputs, target) = batch(&train, &ds, &examples, &ad);
        let c = train.per_state;
        let b = examples.len();
        let p = forward(&critic, inputs).reshape([b, c]);
        let y = Tensor::from_data(TensorData::new(target, [b, c]), &ad);
        let centred = |t: Tensor<2>| match config.rank_against {
            RankAgainst::Mean => t.clone() - t.mean_dim(1),
            RankAgainst::Hold => t.clone() - t.slice([0..b, 0..1]),
        };
        let err = (p.clone() - y.clone()).powi_scalar(2).mean();
        let rank = (centred(p) - centred(y)).powi_scalar(2).mean();
        let loss = err + rank.mul_scalar(config.rank_weight);
        let grads = GradientsParams::from_grads(loss.backward(), &critic);
        critic = optim.step(config.lr, critic, grads);
        progress.advance(1);
    }
    let train_seconds = started.elapsed().as_secs_f64();
    progress.finish();

    let critic = critic.valid();
    let mut eval_rng = ChaCha8Rng::seed_from_u64(config.seed ^ 0xE7A1);
    let examples = draw(&test, config.eval_examples, 0.0, &mut eval_rng);
    let (mse, held_out) = evaluate(&critic, &test, &ds, &examples, &device);
    let near_examples = draw(&test, config.eval_examples, 1.0, &mut eval_rng);
    let (_, near) = evaluate(&critic, &test, &ds, &near_examples, &device);
    let report = CriticReport {
        critic: critic_config,
        train: config.clone(),
        model: model_dir.to_path_buf(),
        data: data.to_path_buf(),
        candidates: train.per_state,
        train_states: train.states.len(),
        eval_examples: examples.len(),
        mse,
        by_critic: held_out.by_critic,
        by_latent: held_out.by_latent,
        hold_iou: held_out.hold_iou,
        best_iou: held_out.best_iou,
        near: Some(near),
        train_seconds,
    };
    write_folder(model_dir, out)?;
    save_module(&critic, &out.join(CRITIC_FILE))?;
    write_json(&out.join(CRITIC_REPORT_FILE), &report)?;
    Ok(report)
}

/// Loads the critic of the model folder `dir` onto `device`.
pub fn load_critic(dir: &Path, device: &Device) -> Result<Critic, TrainError> {
    let report_path = dir.join(CRITIC_REPORT_FILE);
    if !report_path.exists() {
        return Err(TrainError::Checkpoint {
            path: report_path,
            reason: format!(
                "missing: {} has no goal critic; train one with `drape critic --model {} --data DATA`",
                dir.display(),
                dir.display()
            ),
        });
    }
    let report: CriticReport = read_json(&report_path)?;
    report.critic.validate()?;
    super::checkpoint::load_module(Critic::new(&report.critic, device), &dir.join(CRITIC_FILE))
}

/// `(state, goal frame)` examples, the goals drawn as the module docs say, a share `near` of
/// them near the state (with `near` = 0 no draw is spent on it, so earlier runs reproduce).
fn draw(table: &CandidateTable, n: usize, near: f64, rng: &mut ChaCha8Rng) -> Vec<(usize, usize)> {
    (0..n)
        .map(|_| {
            let s = rng.random_range(0..table.states.len());
            let state = table.states[s];
            if near > 0.0 && rng.random_bool(near) {
                let t = table.frames[state].1;
                let first = state - t;
                let lo = t.saturating_sub(NEAR_FRAMES);
                let hi = (t + NEAR_FRAMES).min(table.traj_frames - 1);
                return (s, first + rng.random_range(lo..=hi));
            }
            let goal = match rng.random_range(0..3) {
                0 => table.flattest[rng.random_range(0..table.flattest.len())],
                1 => {
                    let first = state - table.frames[state].1;
                    first + rng.random_range(0..table.traj_frames)
                }
                _ => rng.random_range(0..table.frames.len()),
            };
            (s, goal)
        })
        .collect()
}

/// The critic's four inputs for every candidate of `examples`, and the true IoUs.
fn batch(
    table: &CandidateTable,
    ds: &Dataset,
    examples: &[(usize, usize)],
    device: &Device,
) -> ([Tensor<2>; 4], Vec<f32>) {
    let (k, c) = (table.k, table.per_state);
    let rows = examples.len() * c;
    let (mut z, mut next, mut goal) = (
        Vec::with_capacity(rows * k),
        Vec::with_capacity(rows * k),
        Vec::with_capacity(rows * k),
    );
    let mut actions: Vec<&[f32]> = Vec::with_capacity(rows);
    let mut target = Vec::with_capacity(rows);
    for &(s, g) in examples {
        let zs = table.latent(table.states[s]);
        for j in 0..c {
            z.extend_from_slice(zs);
            next.extend_from_slice(table.predicted(s, j));
            goal.extend_from_slice(table.latent(g));
            actions.push(&table.actions[s * c + j]);
        }
        target.extend(table.true_iou(ds, s, g));
    }
    let t = |v: Vec<f32>| Tensor::from_data(TensorData::new(v, [rows, k]), device);
    (
        [t(z), t(next), actions_to_tensor(&actions, device), t(goal)],
        target,
    )
}

fn forward(critic: &Critic, [z, next, u, goal]: [Tensor<2>; 4]) -> Tensor<1> {
    critic.forward(z, next, u, goal)
}

/// Scores the held-out examples with the critic and with the latent cost: the critic's mean
/// squared IoU error, and the comparison.
fn evaluate(
    critic: &Critic,
    table: &CandidateTable,
    ds: &Dataset,
    examples: &[(usize, usize)],
    device: &Device,
) -> (f64, Comparison) {
    let c = table.per_state;
    let (mut se, mut hold, mut best) = (0.0, 0.0, 0.0);
    let (mut hold_is_best, mut critic_holds) = (0.0, 0.0);
    let mut critic_scores = Tally::default();
    let mut latent_scores = Tally::default();
    for chunk in examples.chunks(512) {
        let (inputs, target) = batch(table, ds, chunk, device);
        let p: Vec<f32> = forward(critic, inputs)
            .into_data()
            .try_to_vec::<f32>()
            .expect("the critic computes in f32");
        for (e, &(s, g)) in chunk.iter().enumerate() {
            let y = &target[e * c..(e + 1) * c];
            let pe = &p[e * c..(e + 1) * c];
            se += pe
                .iter()
                .zip(y)
                .map(|(a, b)| f64::from(a - b).powi(2))
                .sum::<f64>();
            hold += f64::from(y[0]);
            let top = y.iter().copied().fold(f32::MIN, f32::max);
            best += f64::from(top);
            hold_is_best += f64::from(u8::from(y[0] == top));
            critic_holds += f64::from(u8::from(argmax(pe) == 0));
            critic_scores.add(pe, y);
            let negated: Vec<f32> = table.latent_cost(s, g).iter().map(|l| -l).collect();
            latent_scores.add(&negated, y);
        }
    }
    let n = examples.len() as f64;
    let comparison = Comparison {
        eval_examples: examples.len(),
        by_critic: critic_scores.report(n),
        by_latent: latent_scores.report(n),
        hold_iou: hold / n,
        best_iou: best / n,
        hold_is_best: hold_is_best / n,
        critic_holds: critic_holds / n,
    };
    (se / (n * c as f64), comparison)
}

/// The index of the largest score (the last of equals).
fn argmax(x: &[f32]) -> usize {
    (0..x.len())
        .max_by(|&a, &b| x[a].total_cmp(&x[b]))
        .expect("candidates")
}

/// Sums of one scorer's statistics over examples (a higher score is a better candidate).
#[derive(Default)]
struct Tally {
    top1: f64,
    spearman: f64,
    pick_iou: f64,
    beats_hold: f64,
}

impl Tally {
    fn add(&mut self, score: &[f32], iou: &[f32]) {
        let pick = argmax(score);
        self.top1 += f64::from(u8::from(iou[pick] == iou[argmax(iou)]));
        let wide = |x: &[f32]| x.iter().map(|v| f64::from(*v)).collect::<Vec<_>>();
        self.spearman += spearman(&wide(score), &wide(iou)).unwrap_or(0.0);
        self.pick_iou += f64::from(iou[pick]);
        self.beats_hold += f64::from(u8::from(iou[pick] > iou[0]));
    }

    fn report(&self, n: f64) -> ScorerReport {
        ScorerReport {
            top1: self.top1 / n,
            spearman: self.spearman / n,
            pick_iou: self.pick_iou / n,
            pick_beats_hold: self.beats_hold / n,
        }
    }
}

/// Whether `out` is the model folder itself.
fn is_model_folder(model_dir: &Path, out: &Path) -> bool {
    match (model_dir.canonicalize(), out.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Refuses an `out` that holds another model (checked before training, so no time is lost).
fn check_out(model_dir: &Path, out: &Path) -> Result<(), TrainError> {
    let theirs = out.join(files::CFM);
    if is_model_folder(model_dir, out) || !theirs.exists() {
        return Ok(());
    }
    let ours = model_dir.join(files::CFM);
    let read = |p: &Path| fs::read(p).map_err(|e| TrainError::io(p, e));
    if read(&theirs)? != read(&ours)? {
        return Err(TrainError::Config(format!(
            "{} holds another model (its cfm.bpk differs from {}'s); give a new --out folder, or leave --out out to add the critic to the model folder itself",
            out.display(),
            model_dir.display()
        )));
    }
    Ok(())
}

/// Makes `out` a model folder: the model's files copied over unless it is the model folder.
fn write_folder(model_dir: &Path, out: &Path) -> Result<(), TrainError> {
    if is_model_folder(model_dir, out) {
        return Ok(());
    }
    fs::create_dir_all(out).map_err(|e| TrainError::io(out, e))?;
    let entries = fs::read_dir(model_dir).map_err(|e| TrainError::io(model_dir, e))?;
    for entry in entries {
        let entry = entry.map_err(|e| TrainError::io(model_dir, e))?;
        let name = entry.file_name();
        let keep = entry.path().is_file() && !name.to_string_lossy().starts_with("optim-");
        if keep {
            fs::copy(entry.path(), out.join(&name))
                .map_err(|e| TrainError::io(&entry.path(), e))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A table of `trajs` trajectories of `len` pulls (only the frame bookkeeping).
    fn table(trajs: usize, len: usize) -> CandidateTable {
        let frames: Vec<(usize, usize)> = (0..trajs)
            .flat_map(|tr| (0..=len).map(move |t| (tr, t)))
            .collect();
        let states = (0..frames.len()).filter(|&i| frames[i].1 < len).collect();
        CandidateTable {
            k: 1,
            per_state: 1,
            z: vec![0.0; frames.len()],
            frames,
            states,
            next: Vec::new(),
            actions: Vec::new(),
            outcomes: Vec::new(),
            flattest: vec![0],
            traj_frames: len + 1,
        }
    }

    #[test]
    fn near_goals_lie_within_two_pulls_of_their_state_in_its_own_trajectory() {
        let t = table(4, 10);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let drawn = draw(&t, 2000, 1.0, &mut rng);
        let mut offsets = std::collections::BTreeSet::new();
        for (s, g) in drawn {
            let (ts, fs) = t.frames[t.states[s]];
            let (tg, fg) = t.frames[g];
            assert_eq!(ts, tg, "same trajectory");
            let d = fg as i64 - fs as i64;
            assert!(d.unsigned_abs() as usize <= NEAR_FRAMES, "offset {d}");
            offsets.insert(d);
        }
        assert_eq!(offsets.len(), 2 * NEAR_FRAMES + 1, "{offsets:?}");
        // share 0 spends no draw on it: the same examples as the draw the shipped critics
        // were trained with (before near goals), so they reproduce
        let far = draw(&t, 500, 0.0, &mut ChaCha8Rng::seed_from_u64(2));
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let before: Vec<(usize, usize)> = (0..500)
            .map(|_| {
                let s = rng.random_range(0..t.states.len());
                let goal = match rng.random_range(0..3) {
                    0 => t.flattest[rng.random_range(0..t.flattest.len())],
                    1 => t.states[s] - t.frames[t.states[s]].1 + rng.random_range(0..t.traj_frames),
                    _ => rng.random_range(0..t.frames.len()),
                };
                (s, goal)
            })
            .collect();
        assert_eq!(far, before);
        let mixed = draw(&t, 500, 0.5, &mut ChaCha8Rng::seed_from_u64(2));
        assert_ne!(far, mixed);
    }

    #[test]
    fn bad_settings_are_refused_with_what_is_allowed() {
        let share = CriticTrainConfig {
            near_goals: 1.5,
            ..CriticTrainConfig::default()
        };
        let err = share.validate().unwrap_err().to_string();
        assert!(
            err.contains("--near-goals") && err.contains("0 to 1"),
            "{err}"
        );
        assert_eq!("hold".parse::<RankAgainst>(), Ok(RankAgainst::Hold));
        let err = "median".parse::<RankAgainst>().unwrap_err();
        assert!(err.contains("mean or hold"), "{err}");
    }

    #[test]
    fn reports_written_before_the_near_goal_settings_still_load() {
        let old = r#"{"hidden":256,"steps":4000,"batch_size":128,"lr":0.001,
            "rank_weight":4.0,"eval_examples":4000,"seed":0}"#;
        let config: CriticTrainConfig = serde_json::from_str(old).unwrap();
        assert_eq!(config, CriticTrainConfig::default());
    }
}

//! The result record of one trial — one JSON object per line in `results.jsonl` — written by
//! the runner (`drape bench`) and by the Python harness (`drape.bench.run`), read by the
//! leaderboard. Field order and names are the format; `FORMAT_VERSION` changes when they do.
//!
//! Everything outside [`TrialRecord::timing`] and [`TrialRecord::provenance`] is a function of
//! the trial's key (suite, task, agent spec, trial index, base seed) and the code, so two
//! runs with the same seeds give equal [`TrialRecord::outcome_eq`] records.

use std::collections::BTreeMap;

use drape_envs::protocol::Split;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Version of the record format.
pub const FORMAT_VERSION: u32 = 1;

/// One trial: an agent's episode on a task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialRecord {
    /// [`FORMAT_VERSION`].
    pub format: u32,
    /// The suite the trial belongs to (`short`, `tracking`, `thesis`, or a custom name).
    pub suite: String,
    /// The environment id, e.g. `drape/SmoothCloth-v0`; on a robot cell, the simulator task
    /// whose goal, horizon and action scaling the trial used.
    pub task: String,
    /// Where the trial ran: `sim` (drape's simulator; left out of the JSON) or `real` (a robot
    /// cell through `RealEnv`, simulated or not).
    #[serde(default, skip_serializing_if = "Backend::is_sim")]
    pub backend: Backend,
    /// The cell of a `real` trial: its name and the episode's bag.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell: Option<CellRun>,
    /// The agent as given to the runner, e.g. `mpc:8` (what the leaderboard ranks).
    pub agent: String,
    /// The agent's own name, e.g. `mpc-k8`.
    pub agent_name: String,
    /// Every setting of the agent (models, planner, selector).
    pub agent_config: Value,
    /// Whether the agent saw the simulator's state (an upper bound, not a controller).
    pub privileged: bool,
    /// Trial index within (task, agent): 0, 1, ...
    pub trial: usize,
    /// The protocol split the start lies in (`dev`, `test`; absent when the env seed lies in
    /// neither, and in records made before the splits, whose seeds from 0 are dev's: see
    /// [`TrialRecord::split_of_start`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub split: Option<Split>,
    /// The protocol version the trial ran under ([`drape_envs::protocol::PROTOCOL_VERSION`];
    /// absent in records made before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub protocol: Option<u32>,
    /// The sha256 of every model and critic file the agent planned with, by path in the
    /// models folder (`cloth-k8-c4/cfm.bpk`); empty for agents without models and in records
    /// made before they were recorded.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub weights: BTreeMap<String, String>,
    /// Seed of the environment's reset (derived from the base seed and the trial index).
    pub env_seed: u64,
    /// Seed of the agent's own draws.
    pub agent_seed: u64,
    /// IoU with the task's final goal at the start.
    pub start_iou: f64,
    /// IoU with the task's final goal at the end: the leaderboard's score.
    pub final_iou: f64,
    /// Ground-truth shape distance to the final goal at the start (metres, symmetric).
    pub start_shape_distance: Option<f64>,
    /// Shape distance at the end.
    pub final_shape_distance: Option<f64>,
    /// Every step, in order.
    pub steps: Vec<StepRecord>,
    /// Wall-clock times (differ between runs).
    pub timing: Timing,
    /// Where and from what code the record came (differs between machines).
    pub provenance: Provenance,
}

/// Where a trial ran.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// drape's MuJoCo simulator.
    #[default]
    Sim,
    /// A robot cell over ROS 2 (`RealEnv`): a real one, or `drape sim-robot`.
    Real,
}

impl Backend {
    /// Whether this is the simulator (records leave the field out then).
    pub fn is_sim(&self) -> bool {
        *self == Self::Sim
    }
}

/// The robot cell a `real` trial ran in.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellRun {
    /// The cell's name (`drape robot run --cell-name`; by default its configuration file's
    /// stem).
    pub name: String,
    /// The episode's ROS 2 bag folder, as written.
    pub bag: Option<String>,
}

/// One step of a trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepRecord {
    /// The action `[u, v, d, Δv, Δu, Δd]`.
    pub action: [f32; 6],
    /// The environment's reward (IoU with the sub-goal active when the action was chosen).
    pub reward: f64,
    /// IoU with the final goal after the step.
    pub iou: f64,
    /// Shape distance to the final goal after the step.
    pub shape_distance: Option<f64>,
    /// The sub-goal being tracked (0 on short-horizon tasks).
    pub stage: usize,
    /// Whether the pick grasped the object.
    pub grasped: Option<bool>,
    /// On a robot cell, why the cell refused the action (the safety envelope or the arm's
    /// reach); nothing moved. Absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refused: Option<String>,
    /// Whether the agent chose to leave the object alone.
    pub stay: bool,
    /// Index of the active model in the agent's model set.
    pub model: Option<usize>,
    /// Its latent size k.
    pub latent_size: Option<usize>,
    /// ‖z − z_g‖² in the active model before acting.
    pub distance: Option<f32>,
    /// The value the hybrid's mode selector compared with ε.
    pub selector_value: Option<f32>,
    /// Planning cost of leaving the object alone, as the agent's zero-action scoring made it
    /// (`agent_config.zero`); absent for agents that do not plan or could not hold.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_cost: Option<f32>,
    /// Planning cost of the best candidate pull, chosen or not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub best_cost: Option<f32>,
    /// ‖ẑ' − z'‖²: prediction error of the active model on this step.
    pub prediction_error: Option<f32>,
    /// The predicted next latent ẑ' = f(z, u) of the active model.
    pub predicted: Option<Vec<f32>>,
    /// The next observation's latent in the same model.
    pub actual: Option<Vec<f32>>,
}

/// Wall-clock times of a trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    /// The whole trial, reset included.
    pub trial_s: f64,
    /// Environment steps, summed.
    pub env_s: f64,
    /// Agent decisions, summed.
    pub agent_s: f64,
    /// Median planning time per decision (ms, encoding excluded), for model-based agents.
    pub plan_ms_median: Option<f64>,
    /// Median encoding time per decision (ms).
    pub encode_ms_median: Option<f64>,
}

/// Where a record was made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// The drape version.
    pub drape_version: String,
    /// The git commit of the checkout the run started in (`unknown` outside a checkout).
    pub commit: String,
    /// The git commit the binary was built from (`unknown` if it was built outside a
    /// checkout; empty in records made before builds embedded it).
    #[serde(default)]
    pub build_commit: String,
    /// Whether the tree the binary was built from had uncommitted changes (`true`,
    /// `false` or `unknown`; empty in records made before builds embedded it).
    #[serde(default)]
    pub build_dirty: String,
    /// CPU model, core count and one core's data caches, e.g. `AMD EPYC (2 cores, L1d 48K,
    /// L2 1024K, L3 32768K)` (records made before the caches were named give the first two):
    /// the latents are bit for bit the same only where this is.
    pub machine: String,
    /// The runner: `rust` or `python`.
    pub runner: String,
    /// Unix time the trial finished.
    pub finished_unix: u64,
}

impl TrialRecord {
    /// The trial's identity: records with equal keys are the same trial (resuming and
    /// merging skip duplicates by it).
    pub fn key(&self) -> TrialKey {
        TrialKey {
            suite: self.suite.clone(),
            task: self.task.clone(),
            cell: self.cell.as_ref().map(|c| c.name.clone()),
            agent: self.agent.clone(),
            trial: self.trial,
            split: self.split_of_start(),
        }
    }

    /// The split the trial's start lies in, from its env seed (so records made before the
    /// splits are placed too).
    pub fn split_of_start(&self) -> Option<Split> {
        Split::of_seeds(self.env_seed, 1)
    }

    /// Whether two records agree on everything but timing and provenance (and the split
    /// label, which older records lack; the env seed they share fixes it).
    pub fn outcome_eq(&self, other: &Self) -> bool {
        let strip = |r: &Self| Self {
            timing: Timing::default(),
            provenance: Provenance::default(),
            split: None,
            protocol: None,
            // older records name no weights; where both do, different weights differ
            weights: if self.weights.is_empty() || other.weights.is_empty() {
                BTreeMap::new()
            } else {
                r.weights.clone()
            },
            ..r.clone()
        };
        strip(self) == strip(other)
    }
}

/// What identifies a trial.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct TrialKey {
    /// Suite.
    pub suite: String,
    /// Task id.
    pub task: String,
    /// The robot cell (`None`: the simulator).
    pub cell: Option<String>,
    /// Agent spec.
    pub agent: String,
    /// Trial index.
    pub trial: usize,
    /// The split of the trial's start (trial 0 of dev and of test are different trials).
    pub split: Option<Split>,
}

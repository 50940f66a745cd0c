//! Collection of random-policy trajectories into sharded `.npy` files, in parallel over worker
//! threads, resumable and deterministic for a seed.
//!
//! Shard `i` is collected from its own seed [`shard_seed`]`(seed, i)`, so its content does not
//! depend on which worker runs it or in which order. Each trajectory resets the environment
//! (a random start, with fresh domain randomisation if enabled) and applies `traj_len` random
//! pick-pulls; an episode that terminates early (the object left the view, or the simulation
//! diverged) is thrown away and replaced by the next episode seed, and the count is recorded.
//!
//! Coverage options, each a share drawn per trajectory or action from the episode's seed:
//! `flat_start_share` of the trajectories start from the flat object instead of a random start,
//! `demo_start_share` from where an oracle demonstration of one of the scene's tracking tasks
//! starts (made afresh from the episode's seed; one the oracle cannot make is replaced), and
//! `small_pull_share` of the actions pull a tenth as far. With both at 0 (the default) a
//! dataset is bit-identical to one collected before the options existed.

use std::collections::hash_map::Entry;
use std::collections::{BTreeMap, HashMap};
use std::fs;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

use drape_envs::tasks::{Direction, TrackingTask};
use drape_envs::{
    Env, EnvConfig, EnvState, ManipulationEnv, Observation, PickPull, PickPullSpace, Space,
    StatefulEnv, make,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::error::DatasetError;
use super::manifest::{
    CollectConfig, FileRecord, MANIFEST_FILE, Manifest, ShardRecord, sha256_file, shard_file,
    shard_path, shard_seed, splitmix,
};
use super::npy::{self, DType};
use super::part::Part;
use crate::model::shrink_to_small_pull;
use crate::progress::Progress;

/// Most episodes thrown away per trajectory before the collection gives up.
const MAX_ATTEMPTS_PER_TRAJECTORY: usize = 20;

/// The arrays of one shard before they are written.
struct ShardData {
    rgb: Vec<u8>,
    depth: Vec<f32>,
    mask: Vec<u8>,
    actions: Vec<f32>,
    /// The hard negatives' outcomes and actions, `hard_negatives` per recorded action.
    negatives: Frames,
    discarded: usize,
}

/// Observations and actions of hard negatives, flattened in order.
#[derive(Default)]
struct Frames {
    rgb: Vec<u8>,
    depth: Vec<f32>,
    mask: Vec<u8>,
    actions: Vec<f32>,
}

impl Frames {
    /// Moves `other`'s frames to the end of these.
    fn append(&mut self, mut other: Frames) {
        self.rgb.append(&mut other.rgb);
        self.depth.append(&mut other.depth);
        self.mask.append(&mut other.mask);
        self.actions.append(&mut other.actions);
    }

    fn push(&mut self, obs: &Observation, action: &PickPull) {
        self.rgb.extend(obs.rgb.iter());
        self.depth.extend(obs.depth.iter());
        self.mask.extend(obs.mask.iter());
        self.actions.extend(action.0);
    }
}

/// One recorded trajectory: its frames, its actions, and the hard negatives of each action.
struct Trajectory {
    frames: Vec<Observation>,
    actions: Vec<PickPull>,
    negatives: Frames,
}

/// Mixed into an episode's seed for the stream of its hard negatives' actions, so that asking
/// for hard negatives leaves the recorded trajectory as it is.
const HARD_NEGATIVE_STREAM: u64 = 0x4E67_A71F_E5E0_0002;

/// What [`collect`] did.
#[derive(Debug, Clone)]
pub struct CollectReport {
    /// The final manifest.
    pub manifest: Manifest,
    /// Shards that were already finished and verified, hence skipped.
    pub resumed_shards: usize,
    /// Shards collected by this call.
    pub collected_shards: usize,
}

/// Collects the dataset of `config` into `out` with `workers` threads.
///
/// A folder that already holds a manifest of the same settings is resumed: its finished shards
/// are verified (sha256) and skipped, the rest is collected. A manifest of other settings, or a
/// finished shard that fails verification, is an error that names the file.
pub fn collect(
    config: &CollectConfig,
    out: &Path,
    workers: usize,
    progress: &dyn Progress,
) -> Result<CollectReport, DatasetError> {
    collect_part(config, out, Part::WHOLE, workers, progress)
}

/// [`collect`] of part `part` of the dataset only: the shards whose index is `part.index`
/// modulo `part.count`, with the seeds a whole run gives them. [`merge`](super::merge())
/// joins the parts' folders into the dataset.
pub fn collect_part(
    config: &CollectConfig,
    out: &Path,
    part: Part,
    workers: usize,
    progress: &dyn Progress,
) -> Result<CollectReport, DatasetError> {
    config.validate()?;
    fs::create_dir_all(out).map_err(|e| DatasetError::io(out, e))?;
    let this_part = (!part.is_whole()).then_some(part);
    let manifest = if out.join(MANIFEST_FILE).exists() {
        let m = Manifest::read(out)?;
        if let Some(difference) = m.config.difference(config) {
            return Err(DatasetError::ConfigMismatch {
                path: out.join(MANIFEST_FILE),
                difference,
            });
        }
        if m.part != this_part {
            let name = |p: Option<Part>| {
                p.map_or("the whole dataset".to_string(), |p| format!("part {p}"))
            };
            return Err(DatasetError::ConfigMismatch {
                path: out.join(MANIFEST_FILE),
                difference: format!("{} in the folder vs {} now", name(m.part), name(this_part)),
            });
        }
        for shard in &m.shards {
            Manifest::verify_shard(out, shard)?;
        }
        m
    } else {
        let m = Manifest {
            part: this_part,
            ..Manifest::new(config)
        };
        m.write(out)?;
        m
    };
    let done: Vec<usize> = manifest.shards.iter().map(|s| s.index).collect();
    let pending: Vec<usize> = (0..config.shards())
        .filter(|i| part.contains(*i) && !done.contains(i))
        .collect();
    let resumed_shards = done.len();
    let in_part: usize = (0..config.shards())
        .filter(|i| part.contains(*i))
        .map(|i| config.shard_len(i))
        .sum();
    progress.start(in_part as u64, "trajectories");
    progress.advance(done.iter().map(|&i| config.shard_len(i) as u64).sum());
    if resumed_shards > 0 {
        progress.message(&format!("resumed: {resumed_shards} shards verified"));
    }

    let next = AtomicUsize::new(0);
    let manifest = Mutex::new(manifest);
    let workers = workers.clamp(1, pending.len().max(1));
    let (tx, rx) = mpsc::channel::<Result<ShardRecord, DatasetError>>();
    let first_error = std::thread::scope(|scope| {
        for _ in 0..workers {
            let tx = tx.clone();
            let (next, pending) = (&next, &pending);
            scope.spawn(move || {
                let mut envs = None;
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&shard) = pending.get(k) else { break };
                    let result = collect_shard(config, shard, &mut envs, progress)
                        .and_then(|data| write_shard(config, out, shard, data));
                    let failed = result.is_err();
                    if tx.send(result).is_err() || failed {
                        // Stop taking new shards: the collection is failing.
                        next.store(pending.len(), Ordering::Relaxed);
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut first_error = None;
        for result in rx {
            match result {
                Ok(record) => {
                    let mut m = manifest.lock().unwrap_or_else(|p| p.into_inner());
                    m.shards.push(record);
                    m.shards.sort_by_key(|s| s.index);
                    if let Err(e) = m.write(out) {
                        first_error.get_or_insert(e);
                        next.store(pending.len(), Ordering::Relaxed);
                    }
                }
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
        }
        first_error
    });
    progress.finish();
    if let Some(e) = first_error {
        return Err(e);
    }
    let manifest = manifest.into_inner().unwrap_or_else(|p| p.into_inner());
    Ok(CollectReport {
        collected_shards: manifest.shards.len() - resumed_shards,
        resumed_shards,
        manifest,
    })
}

fn env_config(config: &CollectConfig) -> EnvConfig {
    EnvConfig {
        domain_randomization: config.domain_randomization,
        image_size: config.image_size,
        max_episode_steps: Some(config.traj_len),
    }
}

fn push_obs(data: &mut ShardData, obs: &Observation) {
    data.rgb.extend(obs.rgb.iter());
    data.depth.extend(obs.depth.iter());
    data.mask.extend(obs.mask.iter());
}

/// A worker's environments: the dataset's task (random starts) and the same scene starting
/// flat (made only when flat starts are asked for).
struct WorkerEnvs {
    random: drape_envs::SimEnv,
    flat: Option<drape_envs::SimEnv>,
    /// The oracle's env of each task whose demonstrations give starts, made on first use.
    demos: HashMap<TrackingTask, ManipulationEnv>,
}

impl WorkerEnvs {
    fn new(config: &CollectConfig) -> Result<Self, drape_envs::EnvError> {
        let random = make(&config.env_id(), &env_config(config))?;
        let flat = if config.flat_start_share > 0.0 {
            let task = drape_envs::registry::spec(&config.env_id())?.task;
            let task = drape_envs::tasks::TaskSpec {
                start: drape_envs::tasks::Start::Flat,
                ..task
            };
            Some(drape_envs::registry::make_task(task, &env_config(config))?)
        } else {
            None
        };
        Ok(Self {
            random,
            flat,
            demos: HashMap::new(),
        })
    }

    /// The env of the trajectory with `episode_seed` and the state it starts from (`None`: a
    /// plain reset), decided by the seed alone: flat with probability `flat_start_share`,
    /// from a demonstration's start with probability `demo_start_share`, else a random start.
    /// `Ok(None)` when the oracle could not make the demonstration (the episode is replaced).
    fn for_episode(
        &mut self,
        config: &CollectConfig,
        episode_seed: u64,
    ) -> Result<Option<(&mut drape_envs::SimEnv, Option<EnvState>)>, drape_envs::EnvError> {
        let draw = splitmix(episode_seed ^ FLAT_START_STREAM) as f64 / u64::MAX as f64;
        if let Some(flat) = self
            .flat
            .as_mut()
            .filter(|_| draw < config.flat_start_share)
        {
            return Ok(Some((flat, None)));
        }
        if draw < config.flat_start_share + config.demo_start_share {
            let tasks = demo_tasks(config);
            let task = tasks[(splitmix(episode_seed) % tasks.len() as u64) as usize];
            let env_config = env_config(config);
            let demo_env = match self.demos.entry(task) {
                Entry::Occupied(e) => e.into_mut(),
                Entry::Vacant(v) => {
                    match drape_oracle::demo::demo_env(task, config.dynamics, &env_config) {
                        Ok(env) => v.insert(env),
                        Err(drape_oracle::OracleError::Env(e)) => return Err(e),
                        Err(_) => return Ok(None),
                    }
                }
            };
            return match drape_oracle::demo::generate_in(demo_env, task, episode_seed, &env_config)
            {
                Ok(demo) => {
                    let start = EnvState {
                        tracking: None,
                        ..demo.start
                    };
                    Ok(Some((&mut self.random, Some(start))))
                }
                Err(drape_oracle::OracleError::Env(e)) => Err(e),
                Err(_) => Ok(None),
            };
        }
        Ok(Some((&mut self.random, None)))
    }
}

/// The tracking tasks whose demonstrations give a scene's demonstration starts: those of the
/// scene without an obstacle whose episodes start away from the flat object (the reverse
/// tasks: a folded cloth, a looped rope).
fn demo_tasks(config: &CollectConfig) -> Vec<TrackingTask> {
    TrackingTask::ALL
        .into_iter()
        .filter(|t| {
            t.scene() == config.scene.kind()
                && t.obstacle().is_none()
                && t.direction() == Direction::Reverse
        })
        .collect()
}

/// Mixed into an episode's seed to draw whether it starts flat.
const FLAT_START_STREAM: u64 = 0xF1A7_57A2_7000_0001;

/// Runs the episodes of shard `shard`. `envs` are the worker's environments, made on first use.
fn collect_shard(
    config: &CollectConfig,
    shard: usize,
    envs: &mut Option<WorkerEnvs>,
    progress: &dyn Progress,
) -> Result<ShardData, DatasetError> {
    let env_err = |source| DatasetError::Env { shard, source };
    if envs.is_none() {
        *envs = Some(WorkerEnvs::new(config).map_err(env_err)?);
    }
    let envs = envs.as_mut().expect("made above");
    let seed = shard_seed(config.seed, shard);
    let n = config.shard_len(shard);
    let frame = config.image_size * config.image_size;
    let frames = n * (config.traj_len + 1);
    let mut data = ShardData {
        rgb: Vec::with_capacity(frames * frame * 3),
        depth: Vec::with_capacity(frames * frame),
        mask: Vec::with_capacity(frames * frame),
        actions: Vec::with_capacity(n * config.traj_len * 6),
        negatives: Frames::default(),
        discarded: 0,
    };
    let mut episode = 0u64;
    for _ in 0..n {
        let mut attempts = 0;
        loop {
            // every env seed of the episode (its reset, its demonstration start) is this one,
            // so collection never starts where a benchmark split or a plan set does
            let episode_seed =
                drape_envs::protocol::training_seed(splitmix(seed ^ splitmix(episode)));
            episode += 1;
            let picked = envs.for_episode(config, episode_seed).map_err(env_err)?;
            let trajectory = match picked {
                Some((env, start)) => {
                    run_episode(config, env, start.as_ref(), episode_seed, env_err)?
                }
                None => None,
            };
            if let Some(tr) = trajectory {
                for obs in &tr.frames {
                    push_obs(&mut data, obs);
                }
                data.actions.extend(tr.actions.iter().flat_map(|a| a.0));
                data.negatives.append(tr.negatives);
                break;
            }
            data.discarded += 1;
            attempts += 1;
            if attempts >= MAX_ATTEMPTS_PER_TRAJECTORY {
                return Err(DatasetError::InvalidConfig(format!(
                    "shard {shard}: {attempts} episodes in a row ended before {} actions (the object left the view or the simulation diverged); use a shorter --traj-len",
                    config.traj_len
                )));
            }
        }
        progress.advance(1);
    }
    Ok(data)
}

/// A random action on `obs` as the collection settings draw it.
fn random_action(config: &CollectConfig, obs: &Observation, rng: &mut ChaCha8Rng) -> PickPull {
    let mut action = if config.picks_on_mask {
        PickPullSpace.sample_on_mask(obs, rng)
    } else {
        PickPullSpace.sample(rng)
    };
    // drawn only when asked for, so datasets without small pulls keep their streams
    if config.small_pull_share > 0.0 && rng.random::<f64>() < config.small_pull_share {
        shrink_to_small_pull(&mut action.0);
    }
    action
}

/// One episode of `traj_len` random actions, or `None` if it terminated early.
fn run_episode(
    config: &CollectConfig,
    env: &mut drape_envs::SimEnv,
    start: Option<&EnvState>,
    seed: u64,
    env_err: impl Fn(drape_envs::EnvError) -> DatasetError,
) -> Result<Option<Trajectory>, DatasetError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut negative_rng = ChaCha8Rng::seed_from_u64(splitmix(seed ^ HARD_NEGATIVE_STREAM));
    let (mut obs, _) = match start {
        Some(state) => env.reset_from(Some(seed), state),
        None => env.reset(Some(seed)),
    }
    .map_err(&env_err)?;
    let mut frames = vec![obs.clone()];
    let mut actions = Vec::with_capacity(config.traj_len);
    let mut negatives = Frames::default();
    for _ in 0..config.traj_len {
        let action = random_action(config, &obs, &mut rng);
        if config.hard_negatives > 0 {
            // other pulls from the same state, then back to it exactly
            let state = env.get_state().map_err(&env_err)?;
            for _ in 0..config.hard_negatives {
                let other = random_action(config, &obs, &mut negative_rng);
                let outcome = env.step(&other).map_err(&env_err)?;
                negatives.push(&outcome.obs, &other);
                env.set_state(&state).map_err(&env_err)?;
            }
        }
        let step = env.step(&action).map_err(&env_err)?;
        if step.terminated {
            return Ok(None);
        }
        obs = step.obs;
        frames.push(obs.clone());
        actions.push(action);
    }
    Ok(Some(Trajectory {
        frames,
        actions,
        negatives,
    }))
}

/// Writes the four arrays of a shard (through temporary names, renamed when all are written)
/// and returns its record.
fn write_shard(
    config: &CollectConfig,
    out: &Path,
    shard: usize,
    data: ShardData,
) -> Result<ShardRecord, DatasetError> {
    let n = config.shard_len(shard);
    let (t, s) = (config.traj_len, config.image_size);
    let m = config.hard_negatives;
    let mut arrays: Vec<(&str, DType, Vec<usize>)> = vec![
        ("rgb", DType::Uint8, vec![n, t + 1, s, s, 3]),
        ("depth", DType::Float32, vec![n, t + 1, s, s]),
        ("mask", DType::Uint8, vec![n, t + 1, s, s]),
        ("actions", DType::Float32, vec![n, t, 6]),
    ];
    if m > 0 {
        arrays.extend([
            ("neg_rgb", DType::Uint8, vec![n, t, m, s, s, 3]),
            ("neg_depth", DType::Float32, vec![n, t, m, s, s]),
            ("neg_mask", DType::Uint8, vec![n, t, m, s, s]),
            ("neg_actions", DType::Float32, vec![n, t, m, 6]),
        ]);
    }
    let mut files = BTreeMap::new();
    for (name, dtype, shape) in arrays {
        let tmp = out.join(format!("{}.tmp", shard_file(shard, name)));
        let neg = &data.negatives;
        match name {
            "rgb" => npy::write_u8(&tmp, &shape, &data.rgb)?,
            "depth" => npy::write_f32(&tmp, &shape, &data.depth)?,
            "mask" => npy::write_u8(&tmp, &shape, &data.mask)?,
            "actions" => npy::write_f32(&tmp, &shape, &data.actions)?,
            "neg_rgb" => npy::write_u8(&tmp, &shape, &neg.rgb)?,
            "neg_depth" => npy::write_f32(&tmp, &shape, &neg.depth)?,
            "neg_mask" => npy::write_u8(&tmp, &shape, &neg.mask)?,
            _ => npy::write_f32(&tmp, &shape, &neg.actions)?,
        }
        let sha256 = sha256_file(&tmp)?;
        files.insert(
            name.to_string(),
            (
                tmp,
                FileRecord {
                    file: shard_file(shard, name),
                    dtype,
                    shape,
                    sha256,
                },
            ),
        );
    }
    let files = files
        .into_iter()
        .map(|(name, (tmp, rec))| {
            let path = shard_path(out, shard, &name);
            fs::rename(&tmp, &path).map_err(|e| DatasetError::io(&path, e))?;
            Ok((name, rec))
        })
        .collect::<Result<BTreeMap<_, _>, DatasetError>>()?;
    Ok(ShardRecord {
        index: shard,
        seed: shard_seed(config.seed, shard),
        first_trajectory: shard * config.trajectories_per_shard,
        trajectories: n,
        discarded_episodes: data.discarded,
        files,
    })
}

#[cfg(test)]
mod tests {
    use super::{shard_seed, splitmix};
    use drape_envs::protocol::{TRAINING_SEEDS, training_seed};

    #[test]
    fn the_shipped_datasets_episode_seeds_were_already_training_seeds() {
        // seeds 11 (rope) and 12 (cloth), 63 shards of up to 32 trajectories, with room for
        // retries: moving the hashes into the training range changes none of their starts
        for seed in [11, 12] {
            for shard in 0..63 {
                let base = shard_seed(seed, shard);
                for episode in 0..256u64 {
                    let hash = splitmix(base ^ splitmix(episode));
                    assert!(TRAINING_SEEDS.contains(hash), "seed {seed} shard {shard}");
                    assert_eq!(training_seed(hash), hash);
                }
            }
        }
    }
}

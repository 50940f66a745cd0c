//! `drape bench`: runs every (task, agent, trial) of a suite on worker threads, appending one
//! [`TrialRecord`] per finished trial to the output folder's results file. A run that is
//! interrupted continues where it stopped (trials already on file are skipped; a half-written
//! last line is dropped), and `--shard i/n` runs every n-th trial so a run can be split over
//! machines and merged by the leaderboard.

use std::collections::{HashMap, HashSet, VecDeque};
use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, mpsc};

use drape_agents::control::{
    Agent, EpisodeOptions, EpisodeOutcome, EpisodeSeeds, context_of, run_episode_with,
};
use drape_envs::{EnvSpec, Observation, SimEnv};

use crate::error::{BenchError, Result};
use crate::record::{
    Backend, FORMAT_VERSION, Provenance, StepRecord, Timing, TrialKey, TrialRecord,
};
use crate::spec::{AgentContext, AgentSpec};
use crate::suite::Suite;
use crate::weights::WeighedAgent;

/// One part of a run split over machines: trials `j` with `j % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 0-based index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Default for Shard {
    fn default() -> Self {
        Self { index: 0, count: 1 }
    }
}

impl std::str::FromStr for Shard {
    type Err = BenchError;
    /// `i/n`, 0-based: `0/4` … `3/4`.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || {
            BenchError::Usage(format!(
                "shard '{s}': write i/n with 0 ≤ i < n, e.g. 0/4 (a Slurm array's $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)"
            ))
        };
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

impl Shard {
    /// The results file of this shard in `out`.
    pub fn results_file(&self, out: &Path) -> PathBuf {
        if self.count == 1 {
            out.join("results.jsonl")
        } else {
            out.join(format!("results-{}of{}.jsonl", self.index, self.count))
        }
    }
}

/// Settings of a run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// What to run.
    pub suite: Suite,
    /// Trials per (task, agent).
    pub trials: usize,
    /// Base seed: trial `t` resets the env with `seed + t` (the same start for every agent).
    pub seed: u64,
    /// Worker threads.
    pub workers: usize,
    /// Which part of the run this is.
    pub shard: Shard,
    /// Output folder.
    pub out: PathBuf,
    /// Models and env settings for the agents.
    pub agents: AgentContext,
    /// Cut every episode after this many actions (quick runs and tests).
    pub max_actions: Option<usize>,
    /// Keep the observations of trials with index below this (for rollout GIFs).
    pub frames_for_trials: usize,
}

/// A finished trial as the runner reports it.
#[derive(Debug, Clone)]
pub struct TrialResult {
    /// The record written to the results file.
    pub record: TrialRecord,
    /// The observations (start first) if the trial's frames were kept.
    pub frames: Vec<Observation>,
    /// The sub-goals of the episode.
    pub subgoals: Vec<Observation>,
}

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Trials of this shard in the suite.
    pub planned: usize,
    /// Trials already on file and skipped.
    pub skipped: usize,
    /// Trials run now.
    pub ran: usize,
    /// The (task, agent) pairs of the suite that were not run because the agent does not
    /// apply to the task (the oracle runs on forward tracking tasks only).
    pub not_applicable: Vec<(String, AgentSpec)>,
}

/// One unit of work.
#[derive(Debug, Clone)]
pub(crate) struct Unit {
    pub(crate) task: String,
    pub(crate) agent: AgentSpec,
    pub(crate) trial: usize,
}

/// Runs the suite. `on_trial` sees each finished trial (after its record is on file) with
/// the number done so far and the number to do now.
pub fn run(
    options: &RunOptions,
    mut on_trial: impl FnMut(&TrialResult, usize, usize),
) -> Result<RunSummary> {
    if options.trials == 0 || options.workers == 0 {
        return Err(BenchError::Usage(
            "--trials and --workers must be at least 1".into(),
        ));
    }
    fs::create_dir_all(&options.out).map_err(|e| BenchError::io(&options.out, e))?;
    let path = options.shard.results_file(&options.out);
    let done = read_keys_repairing(&path)?;
    let (units, not_applicable) = plan(options)?;
    let planned = units.len();
    let todo: VecDeque<Unit> = units
        .into_iter()
        .filter(|u| !done.contains(&key(&options.suite.name, u, options.seed, None)))
        .collect();
    let (skipped, total) = (planned - todo.len(), todo.len());
    let mut file = open_for_append(&path)?;
    let queue = Arc::new(Mutex::new(todo));
    let provenance = provenance();
    let (tx, rx) = mpsc::channel::<Result<TrialResult>>();
    let mut ran = 0;
    let mut first_error = None;
    std::thread::scope(|scope| {
        for _ in 0..options.workers.min(total.max(1)) {
            let (queue, tx, provenance) = (Arc::clone(&queue), tx.clone(), provenance.clone());
            scope.spawn(move || worker(options, &queue, &provenance, &tx));
        }
        drop(tx);
        for result in rx {
            match result.and_then(|r| append(&mut file, &path, &r.record).map(|()| r)) {
                Ok(r) => {
                    ran += 1;
                    on_trial(&r, ran, total);
                }
                Err(e) => {
                    // stop handing out work; trials in flight finish and are kept
                    queue.lock().expect("queue lock").clear();
                    first_error.get_or_insert(e);
                }
            }
        }
    });
    match first_error {
        Some(e) => Err(e),
        None => Ok(RunSummary {
            planned,
            skipped,
            ran,
            not_applicable,
        }),
    }
}

/// The provenance of records this process writes (`finished_unix` set per trial).
pub(crate) fn provenance() -> Provenance {
    Provenance {
        drape_version: env!("CARGO_PKG_VERSION").into(),
        commit: commit(),
        build_commit: BUILD_COMMIT.into(),
        build_dirty: BUILD_DIRTY.into(),
        machine: machine(),
        runner: "rust".into(),
        finished_unix: 0,
    }
}

/// Every unit of this shard, in a stable order, and the (task, agent) pairs left out because
/// the agent does not apply to the task; a suite with no pair that applies is an error naming
/// them.
fn plan(options: &RunOptions) -> Result<(Vec<Unit>, Vec<(String, AgentSpec)>)> {
    let specs: HashMap<String, EnvSpec> = drape_envs::registry()
        .into_iter()
        .map(|s| (s.id.clone(), s))
        .collect();
    let (mut units, mut not_applicable) = (Vec::new(), Vec::new());
    for (task, agent) in &options.suite.entries {
        let spec = specs.get(task).ok_or_else(|| {
            BenchError::Usage(format!("unknown task {task}; `drape envs` lists them"))
        })?;
        if !agent.applies_to(spec) {
            not_applicable.push((task.clone(), agent.clone()));
            continue;
        }
        for trial in 0..options.trials {
            units.push(Unit {
                task: task.clone(),
                agent: agent.clone(),
                trial,
            });
        }
    }
    // Round by round (trial 0 of every task and agent first; stable within a round), so a run
    // stopped early leaves every row of the leaderboard with about the same number of trials.
    units.sort_by_key(|u| u.trial);
    if units.is_empty() && !not_applicable.is_empty() {
        return Err(BenchError::Usage(format!(
            "nothing to run: {}; pick other tasks or agents (`drape bench --help` says where each agent applies)",
            describe_not_applicable(&not_applicable)
        )));
    }
    let units = units
        .into_iter()
        .enumerate()
        .filter(|(j, _)| j % options.shard.count == options.shard.index)
        .map(|(_, u)| u)
        .collect();
    Ok((units, not_applicable))
}

/// `oracle does not apply to drape/A-v1, drape/B-v1: oracle is …`, one clause per agent.
pub fn describe_not_applicable(pairs: &[(String, AgentSpec)]) -> String {
    let mut agents: Vec<&AgentSpec> = Vec::new();
    for (_, agent) in pairs {
        if !agents.contains(&agent) {
            agents.push(agent);
        }
    }
    agents
        .iter()
        .map(|agent| {
            let tasks: Vec<&str> = pairs
                .iter()
                .filter(|(_, a)| a == *agent)
                .map(|(t, _)| t.as_str())
                .collect();
            format!(
                "{agent} does not apply to {}: {agent} is {}",
                tasks.join(", "),
                agent.kind().help
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// The key of unit `u` of `suite`, in a run with base seed `seed`, on the simulator (`cell`
/// `None`) or a robot cell.
pub(crate) fn key(suite: &str, u: &Unit, seed: u64, cell: Option<&str>) -> TrialKey {
    TrialKey {
        suite: suite.into(),
        task: u.task.clone(),
        cell: cell.map(str::to_string),
        agent: u.agent.to_string(),
        trial: u.trial,
        split: drape_envs::protocol::Split::of_seeds(seeds_of(seed, u.trial).env, 1),
    }
}

/// A worker: takes units until none are left, keeping one env per task and one agent per
/// (task, agent).
fn worker(
    options: &RunOptions,
    queue: &Mutex<VecDeque<Unit>>,
    provenance: &Provenance,
    tx: &mpsc::Sender<Result<TrialResult>>,
) {
    let mut envs: HashMap<String, SimEnv> = HashMap::new();
    let mut agents: HashMap<(String, String), WeighedAgent> = HashMap::new();
    loop {
        let Some(unit) = queue.lock().expect("queue lock").pop_front() else {
            return;
        };
        let result = run_unit(options, &unit, provenance, &mut envs, &mut agents);
        let failed = result.is_err();
        if tx.send(result).is_err() || failed {
            return;
        }
    }
}

fn run_unit(
    options: &RunOptions,
    unit: &Unit,
    provenance: &Provenance,
    envs: &mut HashMap<String, SimEnv>,
    agents: &mut HashMap<(String, String), WeighedAgent>,
) -> Result<TrialResult> {
    let started = std::time::Instant::now();
    if !envs.contains_key(&unit.task) {
        let starts = drape_envs::protocol::tracking_starts(&options.suite.name);
        let env = drape_oracle::make_with_starts(&unit.task, &options.agents.env_config, starts)?;
        envs.insert(unit.task.clone(), env);
    }
    let env = envs.get_mut(&unit.task).expect("inserted above");
    let spec = env.spec().expect("registered envs have a spec").clone();
    let agent_key = (unit.task.clone(), unit.agent.to_string());
    if !agents.contains_key(&agent_key) {
        let built = WeighedAgent::build(&unit.agent, &spec, &options.agents)?;
        agents.insert(agent_key.clone(), built);
    }
    let WeighedAgent { agent, weights } = agents.get_mut(&agent_key).expect("inserted above");
    let seeds = seeds_of(options.seed, unit.trial);
    let episode = EpisodeOptions {
        max_actions: options.max_actions,
        keep_frames: unit.trial < options.frames_for_trials,
    };
    let outcome = run_episode_with(env.as_mut(), agent.as_mut(), seeds, &episode)?;
    let subgoals = if episode.keep_frames {
        context_of(env.as_ref(), 0)?.subgoals
    } else {
        Vec::new()
    };
    let mut record = to_record(
        &options.suite.name,
        unit,
        agent.as_ref(),
        seeds,
        &outcome,
        started.elapsed().as_secs_f64(),
        provenance,
    );
    record.weights = weights.clone();
    Ok(TrialResult {
        record,
        frames: outcome.frames,
        subgoals,
    })
}

/// The seeds of trial `t` ([`drape_envs::protocol::trial_seeds`]): the env's start is shared
/// by every agent (paired comparison).
pub fn seeds_of(seed: u64, trial: usize) -> EpisodeSeeds {
    let (env, agent) = drape_envs::protocol::trial_seeds(seed, trial as u64);
    EpisodeSeeds { env, agent }
}

/// The record of a finished trial (on the simulator; [`crate::cell`] adds a cell's fields).
pub(crate) fn to_record(
    suite: &str,
    unit: &Unit,
    agent: &dyn Agent,
    seeds: EpisodeSeeds,
    outcome: &EpisodeOutcome,
    trial_s: f64,
    provenance: &Provenance,
) -> TrialRecord {
    let mut provenance = provenance.clone();
    provenance.finished_unix = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let median = |mut v: Vec<f64>| -> Option<f64> {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied()
    };
    let model_based = outcome.steps.iter().any(|s| s.trace.model.is_some());
    let timing = Timing {
        trial_s,
        env_s: outcome.steps.iter().map(|s| s.env_seconds).sum(),
        agent_s: outcome.steps.iter().map(|s| s.agent_seconds).sum(),
        plan_ms_median: median(outcome.steps.iter().map(|s| s.timing.plan_ms).collect())
            .filter(|_| model_based || agent.privileged()),
        encode_ms_median: median(outcome.steps.iter().map(|s| s.timing.encode_ms).collect())
            .filter(|_| model_based),
    };
    TrialRecord {
        format: FORMAT_VERSION,
        suite: suite.into(),
        task: unit.task.clone(),
        backend: Backend::Sim,
        cell: None,
        agent: unit.agent.to_string(),
        agent_name: agent.name(),
        agent_config: agent.config(),
        privileged: agent.privileged(),
        trial: unit.trial,
        split: drape_envs::protocol::Split::of_seeds(seeds.env, 1),
        protocol: Some(drape_envs::protocol::PROTOCOL_VERSION),
        weights: Default::default(),
        env_seed: seeds.env,
        agent_seed: seeds.agent,
        start_iou: outcome.start_iou,
        final_iou: outcome.final_iou,
        start_shape_distance: outcome.start_shape_distance,
        final_shape_distance: outcome.final_shape_distance,
        steps: outcome
            .steps
            .iter()
            .map(|s| StepRecord {
                action: s.trace.action,
                reward: s.reward,
                iou: s.iou,
                shape_distance: s.shape_distance,
                stage: s.trace.stage,
                grasped: s.grasped,
                refused: s.refused.clone(),
                stay: s.trace.stay,
                model: s.trace.model,
                latent_size: s.trace.latent_size,
                distance: s.trace.distance,
                selector_value: s.trace.selector_value,
                hold_cost: s.trace.hold_cost,
                best_cost: s.trace.best_cost,
                prediction_error: s.trace.prediction_error(),
                predicted: s.trace.predicted.clone(),
                actual: s.trace.actual.clone(),
            })
            .collect(),
        timing,
        provenance,
    }
}

/// The results file, opened to append records (created if missing).
pub(crate) fn open_for_append(path: &Path) -> Result<File> {
    OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| BenchError::io(path, e))
}

pub(crate) fn append(file: &mut File, path: &Path, record: &TrialRecord) -> Result<()> {
    let mut line = serde_json::to_string(record).expect("records serialise");
    line.push('\n');
    file.write_all(line.as_bytes())
        .and_then(|()| file.flush())
        .map_err(|e| BenchError::io(path, e))
}

/// Reads the records of a results file (none if it does not exist). A last line without its
/// newline — a write cut short — is ignored; any other bad line is an error.
///
/// A file whose name ends in `.gz` is read through gzip (kept record sets, docs/records/).
pub fn read_records(path: &Path) -> Result<Vec<TrialRecord>> {
    let Ok(file) = File::open(path) else {
        return Ok(Vec::new());
    };
    let text = if path.extension().is_some_and(|x| x == "gz") {
        std::io::read_to_string(flate2::read::GzDecoder::new(BufReader::new(file)))
    } else {
        std::io::read_to_string(BufReader::new(file))
    }
    .map_err(|e| BenchError::io(path, e))?;
    let complete = match text.rfind('\n') {
        Some(i) => &text[..=i],
        None => "",
    };
    let mut records = Vec::new();
    for (i, line) in complete.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let r: TrialRecord = serde_json::from_str(line).map_err(|e| BenchError::Record {
            path: path.into(),
            line: i + 1,
            reason: format!("{e}; delete the line (or the file) to run those trials again"),
        })?;
        if r.format != FORMAT_VERSION {
            return Err(BenchError::Record {
                path: path.into(),
                line: i + 1,
                reason: format!(
                    "record format {} but this drape writes {FORMAT_VERSION}; use a new --out folder",
                    r.format
                ),
            });
        }
        records.push(r);
    }
    Ok(records)
}

/// The keys on file, after cutting off a half-written last line so appends start clean.
pub(crate) fn read_keys_repairing(path: &Path) -> Result<HashSet<TrialKey>> {
    let records = read_records(path)?;
    if let Ok(text) = fs::read(path) {
        let keep = text.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        if keep < text.len() {
            let f = OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(|e| BenchError::io(path, e))?;
            f.set_len(keep as u64)
                .map_err(|e| BenchError::io(path, e))?;
        }
    }
    Ok(records.iter().map(TrialRecord::key).collect())
}

/// The git commit the running binary was built from (embedded by the build script).
pub const BUILD_COMMIT: &str = env!("DRAPE_BUILD_COMMIT");

/// Whether the built tree had uncommitted changes: `true`, `false` or `unknown`.
pub const BUILD_DIRTY: &str = env!("DRAPE_BUILD_DIRTY");

/// The git commit of the working directory, or `DRAPE_COMMIT`, or `unknown`.
fn commit() -> String {
    if let Ok(c) = std::env::var("DRAPE_COMMIT") {
        return c;
    }
    std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

/// CPU model, core count and one core's data caches. The caches belong in it because the
/// encoder's GEMMs size their depth blocks from them: two CPUs of one model name with other
/// caches sum the latents in other blocks (the same actions, latents apart in the last bits).
pub fn machine() -> String {
    let cpu = File::open("/proc/cpuinfo")
        .ok()
        .and_then(|f| {
            BufReader::new(f)
                .lines()
                .map_while(|l| l.ok())
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':').map(|(_, v)| v.trim().to_string()))
        })
        .unwrap_or_else(|| std::env::consts::ARCH.into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let caches = data_caches();
    if caches.is_empty() {
        format!("{cpu} ({cores} cores)")
    } else {
        format!("{cpu} ({cores} cores, {caches})")
    }
}

/// The first core's data and unified caches as Linux lists them, e.g. `L1d 48K, L2 1024K,
/// L3 32768K`; empty where the system does not say.
fn data_caches() -> String {
    let cache = |index: usize, what: &str| {
        std::fs::read_to_string(format!(
            "/sys/devices/system/cpu/cpu0/cache/index{index}/{what}"
        ))
        .ok()
        .map(|s| s.trim().to_string())
    };
    (0..8)
        .map_while(|i| Some((cache(i, "level")?, cache(i, "type")?, cache(i, "size")?)))
        .filter(|(_, kind, _)| kind != "Instruction")
        .map(|(level, kind, size)| {
            let suffix = if kind == "Data" { "d" } else { "" };
            format!("L{level}{suffix} {size}")
        })
        .collect::<Vec<_>>()
        .join(", ")
}

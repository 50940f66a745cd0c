//! Trials on a robot cell (`drape robot run`): the benchmark's agents, seeds and record format
//! on an environment the runner does not build — `RealEnv` on a real or simulated cell, or any
//! [`PickPullEnv`] that cannot save states. One env, one trial at a time (a cell has one arm),
//! round by round over the agents, appending one [`TrialRecord`](crate::TrialRecord) per finished trial with
//! `backend: real` and the cell's name and bag. A run that stops continues where it stopped.
//!
//! The caller lays out each trial's start and goal and closes its recording through
//! [`CellTrials`]; this crate knows nothing of ROS 2.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use drape_agents::control::{EpisodeOptions, EpisodeSeeds, context_of, run_stateless_episode_with};
use drape_envs::PickPullEnv;

use crate::error::{BenchError, Result};
use crate::record::{Backend, CellRun};
use crate::runner::{
    RunSummary, Shard, TrialResult, Unit, append, key, open_for_append, provenance,
    read_keys_repairing, seeds_of, to_record,
};
use crate::spec::{AgentContext, AgentSpec};
use crate::weights::WeighedAgent;

/// Settings of a run on a cell.
#[derive(Debug, Clone)]
pub struct CellRunOptions {
    /// The suite name the records carry (`robot` by default on the command line).
    pub suite: String,
    /// The simulator task the agents are built for (its horizon, scene and action scaling).
    pub task: String,
    /// The agents, each run `trials` times.
    pub agents: Vec<AgentSpec>,
    /// Trials per agent; trial `t` uses the benchmark's seeds of `seed` and `t`, so a simulated
    /// cell starts where `drape bench` does.
    pub trials: usize,
    /// Base seed.
    pub seed: u64,
    /// Actions per episode.
    pub actions: usize,
    /// Output folder (`results.jsonl`).
    pub out: PathBuf,
    /// Models for the agents.
    pub context: AgentContext,
    /// The cell's name, in every record.
    pub cell: String,
    /// Keep the observations of trials with index below this (rollout GIFs).
    pub frames_for_trials: usize,
}

/// One trial about to start.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlannedTrial {
    /// The agent spec.
    pub agent: String,
    /// Trial index.
    pub trial: usize,
    /// Its seeds (the env seed is what a simulated cell lays out).
    pub seeds: EpisodeSeeds,
}

/// What the caller does around each trial on its cell.
pub trait CellTrials<E: ?Sized> {
    /// Before the episode: the start is laid out (an operator's prompt on a real cell; the
    /// env's reset does it on a simulated one) and the goal set.
    fn before_trial(&mut self, env: &mut E, trial: &PlannedTrial) -> Result<()>;
    /// After the episode, finished or failed: closes its recording and returns its folder.
    fn after_trial(&mut self, env: &mut E) -> Result<Option<PathBuf>>;
}

/// Runs every (agent, trial) of `options` on `env`, skipping trials already on file, checking
/// `stop` before each trial (the env checks it between actions). `on_trial` sees each trial
/// after its record is on file, with the number done and the number to do.
pub fn run_cell<E: PickPullEnv + ?Sized>(
    env: &mut E,
    options: &CellRunOptions,
    hooks: &mut dyn CellTrials<E>,
    stop: &AtomicBool,
    mut on_trial: impl FnMut(&TrialResult, usize, usize),
) -> Result<RunSummary> {
    if options.trials == 0 || options.actions == 0 || options.agents.is_empty() {
        return Err(BenchError::Usage(
            "a run on a cell needs at least one agent, one trial and one action".into(),
        ));
    }
    let spec = drape_envs::registry::spec(&options.task)?;
    if let Some(bad) = options.agents.iter().find(|a| !a.applies_to(&spec)) {
        return Err(BenchError::Usage(format!(
            "agent {bad} does not apply to {} (`drape bench --help` lists which agents run where)",
            options.task
        )));
    }
    std::fs::create_dir_all(&options.out).map_err(|e| BenchError::io(&options.out, e))?;
    let path = Shard::default().results_file(&options.out);
    let done = read_keys_repairing(&path)?;
    let mut units: Vec<Unit> = (0..options.trials)
        .flat_map(|trial| {
            options.agents.iter().map(move |agent| Unit {
                task: options.task.clone(),
                agent: agent.clone(),
                trial,
            })
        })
        .collect();
    let planned = units.len();
    units.retain(|u| !done.contains(&key(&options.suite, u, options.seed, Some(&options.cell))));
    let todo: VecDeque<Unit> = units.into();
    let (skipped, total) = (planned - todo.len(), todo.len());
    let mut file = open_for_append(&path)?;
    let provenance = provenance();
    let mut agents = std::collections::HashMap::new();
    let mut ran = 0;
    for unit in todo {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        let started = std::time::Instant::now();
        let name = unit.agent.to_string();
        if !agents.contains_key(&name) {
            let built = WeighedAgent::build(&unit.agent, &spec, &options.context)?;
            if built.agent.privileged() {
                return Err(BenchError::Usage(format!(
                    "agent {name} is privileged (it reads the simulator's state) and a robot cell has none; run it with `drape bench`"
                )));
            }
            agents.insert(name.clone(), built);
        }
        let WeighedAgent { agent, weights } = agents.get_mut(&name).expect("inserted above");
        let seeds = seeds_of(options.seed, unit.trial);
        let planned_trial = PlannedTrial {
            agent: name.clone(),
            trial: unit.trial,
            seeds,
        };
        let episode = EpisodeOptions {
            max_actions: Some(options.actions),
            keep_frames: unit.trial < options.frames_for_trials,
        };
        let outcome = hooks.before_trial(env, &planned_trial).and_then(|()| {
            run_stateless_episode_with(env, agent.as_mut(), seeds, &episode).map_err(Into::into)
        });
        // the recording is closed whatever happened, so what was recorded stays readable
        let bag = hooks.after_trial(env);
        let outcome = outcome?;
        let bag = bag?;
        let subgoals = if episode.keep_frames {
            context_of(env, 0)?.subgoals
        } else {
            Vec::new()
        };
        let mut record = to_record(
            &options.suite,
            &unit,
            agent.as_ref(),
            seeds,
            &outcome,
            started.elapsed().as_secs_f64(),
            &provenance,
        );
        record.weights = weights.clone();
        record.backend = Backend::Real;
        record.cell = Some(CellRun {
            name: options.cell.clone(),
            bag: bag.map(|b| b.display().to_string()),
        });
        append(&mut file, &path, &record)?;
        ran += 1;
        let result = TrialResult {
            record,
            frames: outcome.frames,
            subgoals,
        };
        on_trial(&result, ran, total);
    }
    Ok(RunSummary {
        planned,
        skipped,
        ran,
        not_applicable: Vec::new(),
    })
}

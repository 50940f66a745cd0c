//! `drape robot`: the benchmark's agents on a robot cell through `RealEnv` — a real cell, or
//! `drape sim-robot` — with the benchmark's record format (`backend: real`, the cell's name, a
//! bag per episode), and the capture of a goal from the cell.

use std::io::{BufRead, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use drape_bench::cell::{CellRunOptions, CellTrials, PlannedTrial, run_cell};
use drape_bench::spec::AgentContext;
use drape_bench::{BenchError, leaderboard};
use drape_envs::scenes::Dynamics;
use drape_envs::{Env, EnvConfig, GoalEnv, Observation};
use drape_sim2real::config::RealConfig;
use drape_sim2real::goal::{GoalMeta, load_goal, save_goal};
use drape_sim2real::perception::Segmentation;
use drape_sim2real::real_env::{RealEnv, RealEnvOptions};
use drape_sim2real::ros::LinkOptions;

use drape_agents::Progress;

/// The `drape robot` subcommands.
#[derive(Debug, Subcommand)]
pub enum RobotCommand {
    /// Run agents on a robot cell: trials × agents, one record per trial in OUT/results.jsonl
    /// (the benchmark's format, with `backend: real` and the cell's name), each episode's ROS 2
    /// bag in OUT/bags/, rollout GIFs in OUT/rollouts/. Resumable; Ctrl-C stops between
    /// actions (a second Ctrl-C stops at once).
    Run(RunArgs),
    /// Observe the cell once and save the observation as a goal folder for `run --goal`.
    CaptureGoal(CaptureArgs),
}

/// How to reach the cell: its configuration and ROS domain.
#[derive(Debug, Args)]
pub struct CellArgs {
    /// The cell's configuration (TOML; sim2real/config/example.toml describes every key,
    /// sim2real/config/sim.toml is the simulated cell's).
    #[arg(long)]
    pub cell: PathBuf,
    /// The cell's name in records and tables (default: the configuration file's stem).
    #[arg(long)]
    pub cell_name: Option<String>,
    /// ROS_DOMAIN_ID of the cell.
    #[arg(long, default_value_t = 0, value_parser = super::sim_robot::domain_id())]
    pub domain_id: u16,
    /// Keep the DDS traffic on 127.0.0.1 (a simulated cell on this machine). A real cell is on
    /// the network: pass --loopback false.
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    pub loopback: bool,
}

impl CellArgs {
    fn config(&self) -> Result<RealConfig> {
        let text = std::fs::read_to_string(&self.cell)
            .with_context(|| format!("reading the cell configuration {}", self.cell.display()))?;
        RealConfig::from_toml(&text)
            .with_context(|| format!("in the cell configuration {}", self.cell.display()))
    }

    fn name(&self) -> String {
        self.cell_name.clone().unwrap_or_else(|| {
            self.cell
                .file_stem()
                .map_or("cell".into(), |s| s.to_string_lossy().into_owned())
        })
    }

    fn link(&self, node: &str) -> LinkOptions {
        LinkOptions {
            domain_id: self.domain_id,
            loopback_only: self.loopback,
            node_name: node.into(),
        }
    }
}

/// Options of `drape robot run`.
#[derive(Debug, Args)]
#[command(after_help = run_help())]
pub struct RunArgs {
    /// The cell.
    #[command(flatten)]
    pub cell: CellArgs,
    /// The simulator task whose scene (action scaling), horizon and goal the trials use, e.g.
    /// SmoothCloth or drape/FlattenRope-v0 (short-horizon tasks: one goal per episode).
    #[arg(long, default_value = "SmoothCloth")]
    pub task: String,
    /// Agents (comma-separated specs, as `drape bench --agents`; privileged ones cannot run on
    /// a cell).
    #[arg(long, default_value = "random,mpc:8")]
    pub agents: String,
    /// Trials per agent; trial t uses the seeds `drape bench` gives trial t, so a simulated
    /// cell lays out the same start as the simulator.
    #[arg(long, default_value_t = 3)]
    pub trials: usize,
    /// Actions per episode (default: the task's horizon).
    #[arg(long)]
    pub actions: Option<usize>,
    /// Base seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The goal: `task` (the simulator's goal observation of each trial's seed; right for a
    /// cell whose crop shows the simulator's view, as the simulated cell's does) or a goal
    /// folder made by `drape robot capture-goal`.
    #[arg(long, default_value = "task")]
    pub goal: String,
    /// On a cell that cannot lay out a start itself (a real one), do not ask the operator to
    /// reset the scene before each trial: every trial starts from what lies on the table.
    #[arg(long)]
    pub no_prompt: bool,
    /// Write rollout GIFs of the first N trials of each agent.
    #[arg(long, default_value_t = 1)]
    pub gifs: usize,
    /// Folder of the model checkpoints.
    #[arg(long, default_value = "models")]
    pub models: PathBuf,
    /// Output folder (results.jsonl, bags/, rollouts/).
    #[arg(long)]
    pub out: PathBuf,
}

fn run_help() -> String {
    "Examples:
  # a simulated cell in one terminal, the agents in another
  drape sim-robot --scene cloth --config sim2real/config/sim.toml --seconds 900 --domain-id 7
  drape robot run --cell sim2real/config/sim.toml --domain-id 7 --agents mpc:8 --trials 3 --actions 5 --out out/robot
  # the same trials in the simulator, and both ranked side by side (a sim-vs-real table)
  drape bench --suite short --tasks SmoothCloth --agents mpc:8 --trials 3 --max-actions 5 --out out/sim
  drape leaderboard out/sim out/robot --out out/robot/leaderboard
  # a real cell: capture the goal laid out by hand, then run (asks to reset the cloth before each trial)
  drape robot capture-goal --cell cell.toml --loopback false --out out/goal
  drape robot run --cell cell.toml --loopback false --goal out/goal --agents mpc:8 --trials 5 --actions 10 --out out/real

A stopped run continues where it stopped when started again with the same --out."
        .into()
}

/// Options of `drape robot capture-goal`.
#[derive(Debug, Args)]
pub struct CaptureArgs {
    /// The cell.
    #[command(flatten)]
    pub cell: CellArgs,
    /// The scene whose perception settings apply (cloth or rope).
    #[arg(long, default_value = "SmoothCloth")]
    pub task: String,
    /// The goal folder to write (goal.json and .npy arrays).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs a `drape robot` subcommand.
pub fn run(command: &RobotCommand) -> Result<()> {
    match command {
        RobotCommand::Run(a) => run_trials(a),
        RobotCommand::CaptureGoal(a) => capture_goal(a),
    }
}

/// The registered id of a task named on the command line (short names are the v0 task).
fn task_id(name: &str) -> Result<String> {
    let id = drape_envs::ids::env_id(name.trim(), Dynamics::V0);
    let spec = drape_envs::registry::spec(&id)?;
    if spec.task.tracking.is_some() {
        bail!(
            "{id} is a tracking task (a sequence of sub-goals); a robot cell runs short-horizon tasks with one goal: {}",
            drape_envs::registry()
                .iter()
                .filter(|s| s.task.tracking.is_none())
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(id)
}

/// Where goals come from.
enum GoalSource {
    /// The simulator's goal of each trial's seed.
    Task(drape_envs::SimEnv),
    /// One captured goal.
    Captured(Observation),
}

/// What `drape robot run` does around each trial.
struct Trials {
    goal: GoalSource,
    prompt: bool,
}

impl CellTrials<RealEnv> for Trials {
    fn before_trial(&mut self, env: &mut RealEnv, trial: &PlannedTrial) -> drape_bench::Result<()> {
        let goal = match &mut self.goal {
            GoalSource::Captured(g) => g.clone(),
            GoalSource::Task(sim) => {
                sim.reset(Some(trial.seeds.env))?;
                sim.goal()
                    .cloned()
                    .ok_or_else(|| BenchError::Usage("the task has no goal".into()))?
            }
        };
        env.set_goal(Some(goal));
        if self.prompt {
            eprint!(
                "trial {} of {}: lay out the start on the table, then press Enter ",
                trial.trial, trial.agent
            );
            let _ = std::io::stderr().flush();
            let mut line = String::new();
            std::io::stdin()
                .lock()
                .read_line(&mut line)
                .map_err(|e| BenchError::io("stdin", e))?;
        }
        Ok(())
    }

    fn after_trial(&mut self, env: &mut RealEnv) -> drape_bench::Result<Option<PathBuf>> {
        Ok(env
            .finish_episode()
            .map_err(|e| BenchError::Env(e.into()))?
            .or_else(|| env.last_bag().cloned()))
    }
}

fn run_trials(args: &RunArgs) -> Result<()> {
    let config = args.cell.config()?;
    let task = task_id(&args.task)?;
    let spec = drape_envs::registry::spec(&task)?;
    let agents = super::bench::parse_agents(&args.agents)?;
    let goal = if args.goal == "task" {
        GoalSource::Task(drape_oracle::make(&task, &EnvConfig::default())?)
    } else {
        let (goal, meta) = load_goal(Path::new(&args.goal))?;
        if meta.image_size != config.image_size as usize {
            bail!(
                "the goal in {} is {}×{} px but the cell observes {}×{}; capture it again with this configuration",
                args.goal,
                meta.image_size,
                meta.image_size,
                config.image_size,
                config.image_size
            );
        }
        GoalSource::Captured(goal)
    };
    let stop = Arc::new(AtomicBool::new(false));
    // the first Ctrl-C asks to stop between actions, a second one ends the process at once
    signal_hook::flag::register_conditional_shutdown(
        signal_hook::consts::SIGINT,
        130,
        Arc::clone(&stop),
    )?;
    signal_hook::flag::register(signal_hook::consts::SIGINT, Arc::clone(&stop))?;
    let mut env = RealEnv::new(
        config,
        RealEnvOptions {
            link: args.cell.link("drape_robot_run"),
            scene: spec.task.scene,
            bag_dir: args.out.join("bags"),
            goal: None,
            segmentation: Segmentation::default(),
            stop: Some(Arc::clone(&stop)),
            refuse_unsafe: true,
        },
    )?;
    let prompt = !env.resets_scene() && !args.no_prompt;
    if prompt && !std::io::stdin().is_terminal() {
        bail!(
            "this cell cannot lay out a start itself (its configuration has no topics.scene_reset) and stdin is not a terminal to ask the operator; reset the scene yourself and pass --no-prompt"
        );
    }
    let cell = args.cell.name();
    let options = CellRunOptions {
        suite: "robot".into(),
        task: task.clone(),
        agents,
        trials: args.trials,
        seed: args.seed,
        actions: args.actions.unwrap_or(spec.task.horizon),
        out: args.out.clone(),
        context: AgentContext {
            models: args.models.clone(),
            env_config: EnvConfig::default(),
        },
        cell: cell.clone(),
        frames_for_trials: args.gifs,
    };
    eprintln!(
        "robot run: {} on the cell {cell} (ROS domain {}), {} trials × {} agents × {} actions",
        task,
        args.cell.domain_id,
        options.trials,
        options.agents.len(),
        options.actions
    );
    let mut hooks = Trials { goal, prompt };
    let bar = super::progress_bar::Bar::new();
    let rollouts = leaderboard::slug(&task, Some(&cell));
    let result = run_cell(&mut env, &options, &mut hooks, &stop, |r, done, total| {
        if done == 1 {
            bar.start(total as u64, "trials");
        }
        bar.advance(1);
        let rec = &r.record;
        bar.println(format!(
            "{:<22} trial {:>3}: IoU {:.3} → {:.3} ({:.0} s), bag {}",
            rec.agent,
            rec.trial,
            rec.start_iou,
            rec.final_iou,
            rec.timing.trial_s,
            rec.cell
                .as_ref()
                .and_then(|c| c.bag.as_deref())
                .unwrap_or("–")
        ));
        if !r.frames.is_empty()
            && let Err(e) = super::bench::save_rollout(&args.out, &rollouts, r)
        {
            bar.println(format!("could not write the rollout GIF: {e:#}"));
        }
    });
    bar.finish();
    let results = args.out.join("results.jsonl");
    if stop.load(Ordering::Relaxed) {
        eprintln!(
            "stopped on request: the records of finished trials are in {}; the stopped trial's bag is {}; run the same command again to continue",
            results.display(),
            env.last_bag()
                .map_or("–".into(), |b| b.display().to_string())
        );
        std::process::exit(130);
    }
    let summary = result?;
    println!(
        "{} trials: {} ran now, {} were already in {}",
        summary.planned,
        summary.ran,
        summary.skipped,
        results.display()
    );
    println!(
        "rank them (with simulator runs of the same agents for a sim-vs-real table): drape leaderboard {} --out {}/leaderboard",
        args.out.display(),
        args.out.display()
    );
    Ok(())
}

fn capture_goal(args: &CaptureArgs) -> Result<()> {
    let config = args.cell.config()?;
    let task = drape_envs::ids::env_id(args.task.trim(), Dynamics::V0);
    let spec = drape_envs::registry::spec(&task)?;
    let image_size = config.image_size as usize;
    let mut env = RealEnv::new(
        config,
        RealEnvOptions {
            link: args.cell.link("drape_capture_goal"),
            scene: spec.task.scene,
            bag_dir: args.out.join("bag"),
            goal: None,
            segmentation: Segmentation::default(),
            stop: None,
            refuse_unsafe: false,
        },
    )?;
    let (obs, info) = env.try_reset(None)?;
    env.finish_episode()?;
    let meta = GoalMeta {
        cell: args.cell.name(),
        stamp: info.get("stamp").and_then(|v| v.as_f64()).unwrap_or(0.0),
        image_size,
        mask_area: obs.mask_area(),
    };
    save_goal(&obs, &meta, &args.out)?;
    println!(
        "goal of {} object pixels written to {} (use it with drape robot run --goal {})",
        meta.mask_area,
        args.out.display(),
        args.out.display()
    );
    Ok(())
}

//! `drape perf stability`: the long fidelity run of a scene's dynamics. Random episodes of a
//! short task (random picks on the mask, uniform pulls, the task's horizon, then a reset), and
//! after every pick-pull: did the simulation diverge, and does a layer of the cloth pass
//! through another ([`drape_envs::layer_crossings`])? One JSON line per finished episode goes to
//! `--out`, so an interrupted run resumes where it stopped. `--changes` plays a candidate
//! version: the env's dynamics with measured changes on top (as `drape perf dynamics` names
//! them), so a candidate's stability is known before it is registered.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use drape_envs::layer_crossings::{LAYER_HOPS, crossing_vertices, crossings_with, hop_distances};
use drape_envs::scenes::changes::parse_combination;
use drape_envs::{Env, EnvConfig, ManipulationEnv, PickPullSpace};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

/// Options of `drape perf stability`.
#[derive(Debug, Args)]
#[command(after_help = "Examples:
  drape perf stability --env drape/SmoothCloth-v1 --actions 10000 --out out/perf/stability-v1.jsonl
  drape perf stability --env drape/SmoothCloth-v0 --actions 500 --out out/perf/stability-v0.jsonl
  drape perf stability --env drape/SmoothCloth-v2 --changes iterations-20 --actions 4000 --out out/perf/stability-v2-it20.jsonl")]
pub struct PerfStabilityArgs {
    /// A short task with random starts (see `drape envs`); its episodes are played.
    #[arg(long, default_value = "drape/SmoothCloth-v1")]
    pub env: String,
    /// Pick-pulls in all (rounded up to whole episodes of the task's horizon).
    #[arg(long, default_value_t = 10_000)]
    pub actions: usize,
    /// Worker threads, each with its own environment.
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(1, |n| n.get()))]
    pub workers: usize,
    /// Base seed: episode i resets with seed + i and draws its actions from stream seed + i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Candidate dynamics changes on top of the env's version, joined with '+' (the names of
    /// `drape perf dynamics --help`), e.g. timestep-5ms+iterations-20; the episodes are
    /// recorded under the env id with the changes appended.
    #[arg(long)]
    pub changes: Option<String>,
    /// The episodes file (JSON lines); episodes already in it are not played again.
    #[arg(long)]
    pub out: PathBuf,
}

/// What one episode of the run found.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EpisodeReport {
    /// Episode index (its reset seed is the base seed plus this).
    pub episode: usize,
    /// The env id, with `+change` for each candidate change played on top of it.
    pub env: String,
    /// Pick-pulls played (the horizon, or fewer if the episode terminated).
    pub actions: usize,
    /// Whether the simulation diverged (the episode ends there).
    pub diverged: bool,
    /// MuJoCo's words for the divergence, if any.
    pub divergence: Option<String>,
    /// Pick-pulls after which one layer of the cloth passed through another (a crossing
    /// between parts at least `LAYER_HOPS` edges apart).
    pub actions_with_layer_crossings: usize,
    /// The most vertices on layer-crossing edges after one pick-pull.
    pub max_layer_crossing_vertices: usize,
    /// Pick-pulls after which a crease folded through its own neighbourhood (a crossing
    /// between parts fewer than `LAYER_HOPS` edges apart).
    pub actions_with_crease_crossings: usize,
    /// Physics steps of the episode's pick-pulls.
    pub physics_steps: u64,
    /// Wall time of the pick-pulls (s), checks excluded.
    pub pull_seconds: f64,
}

/// Plays the missing episodes and prints the summary of all of them.
pub fn run(args: &PerfStabilityArgs) -> Result<()> {
    let spec = drape_envs::registry::spec(&args.env)?;
    if spec.task.tracking.is_some() {
        bail!(
            "{} is a tracking task; the stability run plays short tasks with random starts, e.g. drape/SmoothCloth-v1",
            args.env
        );
    }
    if args.actions == 0 || args.workers == 0 {
        bail!("--actions and --workers must be at least 1");
    }
    let mut scene = spec.task.scene_spec();
    let mut label = args.env.clone();
    if let Some(text) = &args.changes {
        for c in parse_combination(text).map_err(anyhow::Error::msg)? {
            c.apply(&mut scene);
            label = format!("{label}+{}", c.name);
        }
    }
    let horizon = spec.task.horizon;
    let episodes = args.actions.div_ceil(horizon);
    let done = read_done(&args.out, &label)?;
    if let Some(dir) = args.out.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&args.out)
        .with_context(|| format!("opening {}", args.out.display()))?;
    let todo: Vec<usize> = (0..episodes).filter(|e| !done.contains(e)).collect();
    println!(
        "{label}: {episodes} episodes of {horizon} pick-pulls; {} already in {}, {} to play on {} workers",
        episodes - todo.len(),
        args.out.display(),
        todo.len(),
        args.workers
    );
    let bar = indicatif::ProgressBar::new((todo.len() * horizon) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:30}] {pos}/{len} pick-pulls ({per_sec}, {eta} left)",
        )
        .expect("a valid template"),
    );
    bar.set_message(label.clone());
    let triangles = scene.triangles();
    let mesh = Mesh {
        hops: hop_distances(scene.n_vertices(), &triangles),
        triangles,
    };
    let next = AtomicUsize::new(0);
    let writer = Mutex::new(file);
    std::thread::scope(|s| -> Result<()> {
        let handles: Vec<_> = (0..args.workers.min(todo.len().max(1)))
            .map(|_| {
                s.spawn(|| -> Result<()> {
                    let mut env = ManipulationEnv::with_scene(
                        spec.task.clone(),
                        EnvConfig {
                            max_episode_steps: None,
                            ..EnvConfig::default()
                        },
                        scene.clone(),
                    )?
                    .with_spec(spec.clone());
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(&episode) = todo.get(i) else {
                            return Ok(());
                        };
                        let report =
                            play(&mut env, &mesh, &label, episode, args.seed, horizon, &bar)?;
                        let mut line = serde_json::to_string(&report)?;
                        line.push('\n');
                        let mut f = writer.lock().expect("writer lock");
                        f.write_all(line.as_bytes())?;
                        f.flush()?;
                    }
                })
            })
            .collect();
        for h in handles {
            h.join().expect("a worker panicked")?;
        }
        Ok(())
    })?;
    bar.finish_and_clear();
    summarise(&args.out, &label)
}

/// The object's triangles and the hop distances between its vertices, computed once.
struct Mesh {
    triangles: Vec<[usize; 3]>,
    hops: Vec<Vec<usize>>,
}

fn play(
    env: &mut ManipulationEnv,
    mesh: &Mesh,
    id: &str,
    episode: usize,
    seed: u64,
    horizon: usize,
    bar: &indicatif::ProgressBar,
) -> Result<EpisodeReport> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed.wrapping_add(episode as u64));
    let (mut obs, _) = env.reset(Some(seed.wrapping_add(episode as u64)))?;
    let mut report = EpisodeReport {
        episode,
        env: id.into(),
        actions: 0,
        diverged: false,
        divergence: None,
        actions_with_layer_crossings: 0,
        max_layer_crossing_vertices: 0,
        actions_with_crease_crossings: 0,
        physics_steps: 0,
        pull_seconds: 0.0,
    };
    for _ in 0..horizon {
        let action = PickPullSpace.sample_on_mask(&obs, &mut rng);
        let steps = env.physics().total_steps();
        let t = Instant::now();
        let step = env.step(&action)?;
        report.pull_seconds += t.elapsed().as_secs_f64();
        report.physics_steps += env.physics().total_steps() - steps;
        report.actions += 1;
        bar.inc(1);
        if step.info.get("diverged").is_some_and(|d| d == true) {
            report.diverged = true;
            report.divergence = step.info["divergence"].as_str().map(str::to_string);
            break;
        }
        let (layers, creases): (Vec<_>, Vec<_>) =
            crossings_with(&env.vertices(), &mesh.triangles, &mesh.hops)
                .into_iter()
                .partition(|c| c.is_layer());
        if !layers.is_empty() {
            report.actions_with_layer_crossings += 1;
            report.max_layer_crossing_vertices = report
                .max_layer_crossing_vertices
                .max(crossing_vertices(&layers).len());
        }
        report.actions_with_crease_crossings += usize::from(!creases.is_empty());
        if step.terminated {
            break;
        }
        obs = step.obs;
    }
    bar.inc((horizon - report.actions) as u64);
    Ok(report)
}

fn read_reports(path: &PathBuf, id: &str) -> Result<Vec<EpisodeReport>> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(|| format!("reading {}", path.display())),
    };
    let mut reports = Vec::new();
    for (n, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let r: EpisodeReport = serde_json::from_str(line).with_context(|| {
            format!(
                "{} line {}: not an episode of `drape perf stability`; give another --out",
                path.display(),
                n + 1
            )
        })?;
        if r.env != id {
            bail!(
                "{} holds episodes of {}, not {id}; give another --out",
                path.display(),
                r.env
            );
        }
        reports.push(r);
    }
    Ok(reports)
}

fn read_done(path: &PathBuf, id: &str) -> Result<BTreeSet<usize>> {
    Ok(read_reports(path, id)?.iter().map(|r| r.episode).collect())
}

fn summarise(path: &PathBuf, id: &str) -> Result<()> {
    let reports = read_reports(path, id)?;
    let actions: usize = reports.iter().map(|r| r.actions).sum();
    let diverged: Vec<_> = reports.iter().filter(|r| r.diverged).collect();
    let layer_actions: usize = reports.iter().map(|r| r.actions_with_layer_crossings).sum();
    let crease_actions: usize = reports
        .iter()
        .map(|r| r.actions_with_crease_crossings)
        .sum();
    let max_vertices = reports
        .iter()
        .map(|r| r.max_layer_crossing_vertices)
        .max()
        .unwrap_or(0);
    let seconds: f64 = reports.iter().map(|r| r.pull_seconds).sum();
    let steps: u64 = reports.iter().map(|r| r.physics_steps).sum();
    println!(
        "{id}: {} episodes, {actions} pick-pulls; diverged in {} episodes\n  one layer through another (parts >= {LAYER_HOPS} edges apart) after {layer_actions} pick-pulls, at most {max_vertices} vertices on the wrong side at once\n  a crease through its own neighbourhood (< {LAYER_HOPS} edges apart) after {crease_actions} pick-pulls ({:.1} %)\n  {:.2} pick-pulls/s per worker, {:.0} physics steps per pull",
        reports.len(),
        diverged.len(),
        100.0 * crease_actions as f64 / actions.max(1) as f64,
        actions as f64 / seconds.max(1e-9),
        steps as f64 / actions.max(1) as f64
    );
    for r in diverged {
        println!(
            "  episode {} (reset seed base + {}): diverged after {} pick-pulls: {}",
            r.episode,
            r.episode,
            r.actions,
            r.divergence.as_deref().unwrap_or("")
        );
    }
    Ok(())
}

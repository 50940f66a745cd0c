//! `drape perf env`: environment throughput against raw MuJoCo stepping of the same model.

use std::time::{Duration, Instant};

use anyhow::Result;
use clap::Args;
use drape_envs::physics::Physics;
use drape_envs::scenes::{Dynamics, SceneKind};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv, Space};
use rand::SeedableRng;
use serde_json::json;

/// Options of `drape perf env`.
#[derive(Debug, Args)]
pub struct PerfEnvArgs {
    /// Pick-pull actions per scene (picks on the object mask, uniform pulls).
    #[arg(long, default_value_t = 100)]
    pub actions: usize,
    /// Renders timed per scene.
    #[arg(long, default_value_t = 200)]
    pub renders: usize,
    /// Rounds the pulls are played in: each round plays a share of every row's pulls in turn,
    /// so a machine whose speed drifts during the run slows every row alike and the `× v0`
    /// ratios hold (1: each row's pulls all at once, one row after another).
    #[arg(long, default_value_t = 10)]
    pub rounds: usize,
    /// Raw `mj_step` calls timed per scene on the resting object.
    #[arg(long, default_value_t = 5000)]
    pub raw_steps: usize,
    /// Also report where the physics time goes: per phase of a pull (lift, carry, descend,
    /// settle) and for resets, the steps, MuJoCo's own timers (collision, building the
    /// constraint rows, the solve), solver iterations, contacts and constraint rows per step.
    #[arg(long)]
    pub profile: bool,
    /// Resets timed per scene for the profile's reset row.
    #[arg(long, default_value_t = 10)]
    pub resets: usize,
    /// Write the results as JSON to this file too.
    #[arg(long)]
    pub json: Option<std::path::PathBuf>,
}

/// One scene at one version of its dynamics, being measured.
struct Measured {
    scene: SceneKind,
    dynamics: Dynamics,
    name: String,
    env: ManipulationEnv,
    obs: drape_envs::Observation,
    rng: rand_chacha::ChaCha8Rng,
    /// Physics steps and time inside `mj_step` when the timed pulls began.
    start: (u64, Duration),
    env_time: Duration,
    episode_resets: usize,
}

impl Measured {
    fn new(scene: SceneKind, dynamics: Dynamics, profile: bool) -> Result<Self> {
        let task = TaskSpec::short(scene, Start::Random, Goal::Flat).with_dynamics(dynamics);
        let mut env = ManipulationEnv::new(
            task,
            EnvConfig {
                max_episode_steps: None,
                ..EnvConfig::default()
            },
        )?;
        let (obs, _) = env.reset(Some(0))?;
        if profile {
            env.physics_mut().start_profile();
        }
        let start = (env.physics().total_steps(), env.physics().step_time());
        Ok(Self {
            scene,
            dynamics,
            name: format!("{}-{dynamics}", scene.name()),
            env,
            obs,
            rng: rand_chacha::ChaCha8Rng::seed_from_u64(1),
            start,
            env_time: Duration::ZERO,
            episode_resets: 0,
        })
    }

    /// Plays `n` more random pick-pulls (picks on the mask), timing only the env's steps.
    fn pulls(&mut self, n: usize, bar: &indicatif::ProgressBar) -> Result<()> {
        for _ in 0..n {
            let a = drape_envs::PickPullSpace.sample_on_mask(&self.obs, &mut self.rng);
            let t = Instant::now();
            let step = self.env.step(&a)?;
            self.env_time += t.elapsed();
            self.obs = step.obs;
            if step.terminated {
                self.env.reset(None)?;
                self.episode_resets += 1;
            }
            bar.inc(1);
        }
        Ok(())
    }
}

/// The pulls of round `round` of `rounds` when `actions` are split as evenly as they go.
fn round_share(actions: usize, rounds: usize, round: usize) -> usize {
    actions * (round + 1) / rounds - actions * round / rounds
}

/// Measures and prints one table row per scene and version.
pub fn run(args: &PerfEnvArgs) -> Result<()> {
    if args.actions == 0 || args.rounds == 0 || args.rounds > args.actions {
        anyhow::bail!(
            "--actions {} --rounds {}: both must be at least 1 and --rounds at most --actions (each round plays a share of every row's pulls)",
            args.actions,
            args.rounds
        );
    }
    if args.profile {
        drape_envs::physics_profile::enable_mujoco_timers();
    }
    let mut measured = SceneKind::ALL
        .into_iter()
        .flat_map(|scene| Dynamics::here(scene).into_iter().map(move |d| (scene, d)))
        .map(|(scene, d)| Measured::new(scene, d, args.profile))
        .collect::<Result<Vec<_>>>()?;
    // Every row's pulls are played in rounds, each round a share of every row in turn, so a
    // machine whose speed drifts during the run slows every row alike and the ratios hold;
    // each row keeps its own env and random stream, so its pulls do not depend on the rounds.
    let bar = indicatif::ProgressBar::new((args.actions * measured.len()) as u64)
        .with_message("pick-pulls, every row in turn");
    for round in 0..args.rounds {
        for m in &mut measured {
            m.pulls(round_share(args.actions, args.rounds, round), &bar)?;
        }
    }
    bar.finish_and_clear();
    println!(
        "one core, {} actions per scene in {} rounds of every row in turn; env overhead = env wall time / time inside mj_step for the same steps",
        args.actions, args.rounds
    );
    println!(
        "{:<8} {:>10} {:>7} {:>12} {:>13} {:>12} {:>12} {:>11} {:>10}",
        "scene",
        "pulls/s",
        "× v0",
        "steps/pull",
        "env steps/s",
        "mj_step/s",
        "raw rest/s",
        "overhead",
        "render%"
    );
    let mut rows = vec![];
    let mut v0_rate = std::collections::HashMap::new();
    for m in &mut measured {
        let row = finish(m, args, &mut v0_rate)?;
        rows.push(row);
    }
    if let Some(p) = &args.json {
        std::fs::write(p, serde_json::to_string_pretty(&rows)?)?;
    }
    Ok(())
}

/// The rest of one row once its pulls are played: the profile's resets, renders, the share of
/// actions that change nothing and raw stepping; prints the row and returns it as JSON.
/// `v0_rate` holds each scene's v0 pulls/s (v0 comes first) for the ratio column.
fn finish(
    m: &mut Measured,
    args: &PerfEnvArgs,
    v0_rate: &mut std::collections::HashMap<&'static str, f64>,
) -> Result<serde_json::Value> {
    let env = &mut m.env;
    let steps = env.physics().total_steps() - m.start.0;
    let mj = env.physics().step_time() - m.start.1;
    let profile = if args.profile {
        for seed in 0..args.resets as u64 {
            env.reset(Some(1000 + seed))?;
        }
        let p = env
            .physics()
            .profile()
            .cloned()
            .expect("profiling was started");
        // the resets of episodes that ended during the pulls count too
        Some((p, args.resets + m.episode_resets))
    } else {
        None
    };
    let t = Instant::now();
    for _ in 0..args.renders {
        std::hint::black_box(env.render(64)?);
    }
    let render = t.elapsed().as_secs_f64() / args.renders as f64;
    let unchanged = unchanged_fraction(env, args.actions.min(200), &mut m.rng)?;
    let mut raw = Physics::new(m.dynamics.scene(m.scene))?;
    let t = Instant::now();
    raw.step(args.raw_steps);
    let raw_rate = args.raw_steps as f64 / t.elapsed().as_secs_f64();
    let env_time = m.env_time.as_secs_f64();
    let pull_time = env_time / args.actions as f64;
    let rate = 1.0 / pull_time;
    let vs_v0 = rate / *v0_rate.entry(m.scene.name()).or_insert(rate);
    let mut row = json!({
        "scene": m.scene.name(),
        "dynamics": m.dynamics.to_string(),
        "pulls_per_s": rate,
        "pulls_per_s_vs_v0": vs_v0,
        "rounds": args.rounds,
        "physics_steps_per_pull": steps as f64 / args.actions as f64,
        "env_physics_steps_per_s": steps as f64 / env_time,
        "mj_step_per_s_same_steps": steps as f64 / mj.as_secs_f64(),
        "raw_mj_step_per_s_resting": raw_rate,
        "env_overhead": env_time / mj.as_secs_f64(),
        "render_ms_64": render * 1e3,
        "render_fraction_of_pull": render / pull_time,
        "unchanged_fraction_uniform_picks": unchanged.0,
        "unchanged_fraction_mask_picks": unchanged.1,
    });
    println!(
        "{:<8} {:>10.2} {:>6.2}× {:>12.0} {:>13.0} {:>12.0} {:>12.0} {:>10.3}x {:>9.2}%",
        m.name,
        rate,
        vs_v0,
        steps as f64 / args.actions as f64,
        steps as f64 / env_time,
        steps as f64 / mj.as_secs_f64(),
        raw_rate,
        env_time / mj.as_secs_f64(),
        100.0 * render / pull_time
    );
    println!("       render 64x64: {:.3} ms", render * 1e3);
    if let Some((p, resets)) = &profile {
        row["profile"] = super::env_profile::report(&m.name, p, args.actions, *resets);
    }
    println!(
        "       actions leaving the object unchanged (max vertex motion < 1 mm): uniform picks {:.1} %, picks on the mask {:.1} %",
        100.0 * unchanged.0,
        100.0 * unchanged.1
    );
    Ok(row)
}

/// Fractions of uniformly random actions that leave the object unchanged (every vertex moves
/// less than 1 mm): with picks uniform over the image, and with picks uniform over the mask.
fn unchanged_fraction(
    env: &mut ManipulationEnv,
    n: usize,
    rng: &mut rand_chacha::ChaCha8Rng,
) -> Result<(f64, f64)> {
    let mut counts = [0usize; 2];
    for (k, count) in counts.iter_mut().enumerate() {
        let (mut obs, _) = env.reset(Some(100 + k as u64))?;
        for _ in 0..n {
            let a = if k == 1 {
                drape_envs::PickPullSpace.sample_on_mask(&obs, rng)
            } else {
                drape_envs::PickPullSpace.sample(rng)
            };
            let before = env.vertices();
            let step = env.step(&a)?;
            let moved = env
                .vertices()
                .iter()
                .zip(&before)
                .map(|(p, q)| {
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
                })
                .fold(0.0, f64::max);
            *count += usize::from(moved < 1e-3);
            obs = step.obs;
            if step.terminated {
                obs = env.reset(None)?.0;
            }
        }
    }
    Ok((counts[0] as f64 / n as f64, counts[1] as f64 / n as f64))
}

#[cfg(test)]
mod tests {
    use super::round_share;

    #[test]
    fn the_rounds_split_every_rows_pulls_exactly() {
        for (actions, rounds) in [(60, 1), (60, 6), (61, 6), (7, 7), (100, 3)] {
            let shares: Vec<_> = (0..rounds)
                .map(|r| round_share(actions, rounds, r))
                .collect();
            assert_eq!(shares.iter().sum::<usize>(), actions, "{actions}/{rounds}");
            let (lo, hi) = (shares.iter().min().unwrap(), shares.iter().max().unwrap());
            assert!(hi - lo <= 1, "{shares:?}");
        }
    }
}

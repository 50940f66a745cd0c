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

/// Measures and prints one table row per scene.
pub fn run(args: &PerfEnvArgs) -> Result<()> {
    let mut rows = vec![];
    println!(
        "one core, {} actions per scene; env overhead = env wall time / time inside mj_step for the same steps",
        args.actions
    );
    println!(
        "{:<8} {:>10} {:>12} {:>13} {:>12} {:>12} {:>11} {:>10}",
        "scene",
        "pulls/s",
        "steps/pull",
        "env steps/s",
        "mj_step/s",
        "raw rest/s",
        "overhead",
        "render%"
    );
    let versions = SceneKind::ALL.into_iter().flat_map(|scene| {
        Dynamics::of_scene(scene)
            .into_iter()
            .map(move |d| (scene, d))
    });
    for (scene, dynamics) in versions {
        let name = format!("{}-{dynamics}", scene.name());
        let task = TaskSpec::short(scene, Start::Random, Goal::Flat).with_dynamics(dynamics);
        let mut env = ManipulationEnv::new(
            task,
            EnvConfig {
                max_episode_steps: None,
                ..EnvConfig::default()
            },
        )?;
        let (mut obs, _) = env.reset(Some(0))?;
        if args.profile {
            drape_envs::profile::enable_mujoco_timers();
            env.physics_mut().start_profile();
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let (steps0, mj0) = (env.physics().total_steps(), env.physics().step_time());
        let bar = indicatif::ProgressBar::new(args.actions as u64).with_message(name.clone());
        let mut env_time = Duration::ZERO;
        let mut episode_resets = 0;
        for _ in 0..args.actions {
            let a = drape_envs::PickPullSpace.sample_on_mask(&obs, &mut rng);
            let t = Instant::now();
            let step = env.step(&a)?;
            env_time += t.elapsed();
            obs = step.obs;
            if step.terminated {
                env.reset(None)?;
                episode_resets += 1;
            }
            bar.inc(1);
        }
        bar.finish_and_clear();
        let steps = env.physics().total_steps() - steps0;
        let mj = env.physics().step_time() - mj0;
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
            Some((p, args.resets + episode_resets))
        } else {
            None
        };
        let t = Instant::now();
        for _ in 0..args.renders {
            std::hint::black_box(env.render(64)?);
        }
        let render = t.elapsed().as_secs_f64() / args.renders as f64;
        let unchanged = unchanged_fraction(&mut env, args.actions.min(200), &mut rng)?;
        let mut raw = Physics::new(dynamics.scene(scene))?;
        let t = Instant::now();
        raw.step(args.raw_steps);
        let raw_rate = args.raw_steps as f64 / t.elapsed().as_secs_f64();
        let pull_time = env_time.as_secs_f64() / args.actions as f64;
        let row = json!({
            "scene": scene.name(),
            "dynamics": dynamics.to_string(),
            "pulls_per_s": 1.0 / pull_time,
            "physics_steps_per_pull": steps as f64 / args.actions as f64,
            "env_physics_steps_per_s": steps as f64 / env_time.as_secs_f64(),
            "mj_step_per_s_same_steps": steps as f64 / mj.as_secs_f64(),
            "raw_mj_step_per_s_resting": raw_rate,
            "env_overhead": env_time.as_secs_f64() / mj.as_secs_f64(),
            "render_ms_64": render * 1e3,
            "render_fraction_of_pull": render / pull_time,
            "unchanged_fraction_uniform_picks": unchanged.0,
            "unchanged_fraction_mask_picks": unchanged.1,
        });
        println!(
            "{:<8} {:>10.2} {:>12.0} {:>13.0} {:>12.0} {:>12.0} {:>10.3}x {:>9.2}%",
            name,
            1.0 / pull_time,
            steps as f64 / args.actions as f64,
            steps as f64 / env_time.as_secs_f64(),
            steps as f64 / mj.as_secs_f64(),
            raw_rate,
            env_time.as_secs_f64() / mj.as_secs_f64(),
            100.0 * render / pull_time
        );
        println!("       render 64x64: {:.3} ms", render * 1e3);
        let mut row = row;
        if let Some((p, resets)) = &profile {
            row["profile"] = super::perf_profile::report(&name, p, args.actions, *resets);
        }
        println!(
            "       actions leaving the object unchanged (max vertex motion < 1 mm): uniform picks {:.1} %, picks on the mask {:.1} %",
            100.0 * unchanged.0,
            100.0 * unchanged.1
        );
        rows.push(row);
    }
    if let Some(p) = &args.json {
        std::fs::write(p, serde_json::to_string_pretty(&rows)?)?;
    }
    Ok(())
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

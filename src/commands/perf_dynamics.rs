//! `drape perf dynamics`: candidate changes to a scene's dynamics (envs'
//! `scenes::changes::CHANGES`) measured side by side with the unchanged scene in one run, from
//! the same saved states with the same pulls: speed, and how far each outcome lands from the
//! unchanged scene's.

use std::time::{Duration, Instant};

use anyhow::{Result, bail};
use clap::Args;
use drape_envs::metrics::iou;
use drape_envs::physics::{Physics, PhysicsState};
use drape_envs::pickpull::pull_vertex;
use drape_envs::scenes::changes::{DynamicsChange, change_names, parse_combination};
use drape_envs::scenes::{SceneKind, SceneSpec};
use drape_envs::tasks::{Goal, Start, TaskSpec};
use drape_envs::{Env, EnvConfig, ManipulationEnv};
use rand::{Rng, SeedableRng};
use serde_json::json;

/// Options of `drape perf dynamics`.
#[derive(Debug, Args)]
pub struct PerfDynamicsArgs {
    /// The scene: rope or cloth.
    #[arg(long, default_value = "cloth")]
    pub scene: String,
    /// Saved states (random starts of the scene's short tasks, one pull each).
    #[arg(long, default_value_t = 100)]
    pub states: usize,
    /// The variants measured against the unchanged scene, comma-separated; each is a change
    /// or several joined with '+'. Default: every change alone, then all of them together.
    /// Example: --variants tolerance-1e-6,timestep-4ms,tolerance-1e-6+timestep-4ms
    #[arg(long)]
    pub variants: Option<String>,
    /// Physics steps after each pull that check the cloth came to rest (the largest vertex
    /// drift over them is reported; not timed).
    #[arg(long, default_value_t = 300)]
    pub rest_steps: usize,
    /// Write the results as JSON to this file too.
    #[arg(long)]
    pub json: Option<std::path::PathBuf>,
}

/// One variant's physics and what it measured.
struct Variant {
    name: String,
    physics: Physics,
    time: Duration,
    steps: u64,
    distance: Vec<f64>,
    mask_iou: Vec<f64>,
    drift: Vec<f64>,
    diverged: usize,
}

fn max_distance(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max)
}

fn mean_distance(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .sum::<f64>()
        / a.len().max(1) as f64
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len().max(1) as f64
}

/// Runs the comparison and prints one row per variant.
pub fn run(args: &PerfDynamicsArgs) -> Result<()> {
    let scene = match args.scene.as_str() {
        "rope" => SceneKind::Rope,
        "cloth" => SceneKind::Cloth,
        other => bail!("unknown scene '{other}'; use rope or cloth"),
    };
    if args.states == 0 {
        bail!("--states 0 measures nothing; give at least 1");
    }
    let combos: Vec<Vec<&'static DynamicsChange>> = match &args.variants {
        Some(list) => list
            .split(',')
            .map(|v| parse_combination(v).map_err(anyhow::Error::msg))
            .collect::<Result<_>>()?,
        None => {
            let all = change_names().join("+");
            change_names()
                .into_iter()
                .chain([all.as_str()])
                .map(|v| parse_combination(v).map_err(anyhow::Error::msg))
                .collect::<Result<_>>()?
        }
    };
    let base = scene.spec();
    let mut variants = vec![variant("v0 (unchanged)".into(), base.clone())?];
    for combo in &combos {
        let mut spec = base.clone();
        for c in combo {
            c.apply(&mut spec);
        }
        let name = combo.iter().map(|c| c.name).collect::<Vec<_>>().join("+");
        variants.push(variant(name, spec)?);
    }
    // the saved states: random starts; the renderer (masks) is this env
    let mut env = ManipulationEnv::new(
        TaskSpec::short(scene, Start::Random, Goal::Flat),
        EnvConfig::default(),
    )?;
    let p = base.pull.clone();
    println!(
        "{} {}: {} states, one pull each, every variant from the same state with the same pull; one core",
        scene.name(),
        "dynamics",
        args.states
    );
    let bar = indicatif::ProgressBar::new(args.states as u64);
    for i in 0..args.states {
        env.reset(Some(i as u64))?;
        let state: PhysicsState = env.physics().get_state();
        let n = env.physics().spec().n_vertices();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7_000 + i as u64);
        let vertex = rng.random_range(0..n);
        let at = env.physics().vertices()[vertex];
        let (du, dv): (f64, f64) = (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        let limit = p.workspace_half;
        let place = [
            (at[0] + p.gamma * du).clamp(-limit, limit),
            (at[1] + p.gamma * dv).clamp(-limit, limit),
            at[2],
        ];
        let lift = p.lift_min + (p.lift_max - p.lift_min) * rng.random_range(0.0..1.0);
        let mut reference: Option<(Vec<[f64; 3]>, drape_envs::Observation)> = None;
        for v in variants.iter_mut() {
            v.physics.set_state(&state)?;
            let steps = v.physics.total_steps();
            let t = Instant::now();
            pull_vertex(&mut v.physics, vertex, place, lift);
            v.time += t.elapsed();
            v.steps += v.physics.total_steps() - steps;
            if v.physics.diverged() {
                v.diverged += 1;
                continue;
            }
            let after = v.physics.vertices();
            env.physics_mut().set_state(&v.physics.get_state())?;
            let seen = env.render(64)?;
            v.physics.step(args.rest_steps);
            v.drift.push(max_distance(&v.physics.vertices(), &after));
            match &reference {
                None => reference = Some((after, seen)),
                Some((ref_v, ref_seen)) => {
                    v.distance.push(mean_distance(&after, ref_v));
                    v.mask_iou.push(iou(&seen.mask, &ref_seen.mask));
                }
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    let v0_rate = args.states as f64 / variants[0].time.as_secs_f64();
    println!(
        "{:<48} {:>8} {:>7} {:>10} {:>11} {:>9} {:>9} {:>10} {:>8}",
        "variant",
        "pulls/s",
        "× v0",
        "steps/pull",
        "dist mm",
        "mask IoU",
        "min IoU",
        "drift mm",
        "diverged"
    );
    let mut rows = Vec::new();
    for v in &variants {
        let rate = args.states as f64 / v.time.as_secs_f64();
        let min_iou = v.mask_iou.iter().copied().fold(f64::INFINITY, f64::min);
        let max_drift = v.drift.iter().copied().fold(0.0, f64::max);
        let (dist, iou_mean) = if v.mask_iou.is_empty() {
            (0.0, 1.0)
        } else {
            (1e3 * mean(&v.distance), mean(&v.mask_iou))
        };
        println!(
            "{:<48} {:>8.2} {:>6.2}× {:>10.0} {:>11.2} {:>9.3} {:>9.3} {:>10.2} {:>8}",
            v.name,
            rate,
            rate / v0_rate,
            v.steps as f64 / args.states as f64,
            dist,
            iou_mean,
            if min_iou.is_finite() { min_iou } else { 1.0 },
            1e3 * max_drift,
            v.diverged
        );
        rows.push(json!({
            "variant": v.name,
            "pulls_per_s": rate,
            "speedup_vs_v0": rate / v0_rate,
            "physics_steps_per_pull": v.steps as f64 / args.states as f64,
            "mean_vertex_distance_to_v0_m": dist / 1e3,
            "mean_mask_iou_to_v0": iou_mean,
            "min_mask_iou_to_v0": if min_iou.is_finite() { min_iou } else { 1.0 },
            "max_rest_drift_m": max_drift,
            "mean_rest_drift_m": mean(&v.drift),
            "diverged": v.diverged,
        }));
    }
    println!(
        "dist: mean vertex distance to the unchanged scene's outcome; mask IoU: of the 64x64 masks; drift: largest vertex motion over {} more steps after the pull (at rest: < 2 mm)",
        args.rest_steps
    );
    if let Some(path) = &args.json {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&json!({
                "scene": scene.name(),
                "states": args.states,
                "rest_steps": args.rest_steps,
                "variants": rows,
            }))?,
        )?;
    }
    Ok(())
}

fn variant(name: String, spec: SceneSpec) -> Result<Variant> {
    Ok(Variant {
        name,
        physics: Physics::new(spec)?,
        time: Duration::ZERO,
        steps: 0,
        distance: Vec::new(),
        mask_iou: Vec::new(),
        drift: Vec::new(),
        diverged: 0,
    })
}

//! The resets of `drape perf dynamics --resets N`: every variant makes the cloth's random start
//! from the same seeds, timed, and the starts are compared with the unchanged scene's: how far
//! they are from the flat goal (the start IoU of SmoothCloth), how much their masks overlap
//! the unchanged scene's start from the same seed, and whether a layer passed through another.

use std::time::{Duration, Instant};

use anyhow::Result;
use drape_bench::leaderboard::summarise;
use drape_envs::layer_crossings::{crossings_with, hop_distances};
use drape_envs::metrics::iou;
use drape_envs::physics::Physics;
use drape_envs::scenes::SceneSpec;
use drape_envs::tasks::initial::randomize;
use drape_envs::{Env, ManipulationEnv};
use rand::SeedableRng;
use serde_json::{Value, json};

/// What one variant's resets measured.
struct Row {
    name: String,
    time: Duration,
    steps: u64,
    /// Per seed: the start's mask IoU with the flat cloth's.
    start_iou: Vec<f64>,
    /// Per seed: the start's mask IoU with the unchanged scene's start from the same seed.
    iou_to_v0: Vec<f64>,
    /// Starts with one layer through another.
    crossed: usize,
}

/// Makes `n` random starts (seeds 0, 1, …) with every variant of `variants` (the unchanged
/// scene first), renders them through `env` (a task env of the unchanged scene), prints a
/// table and returns its rows as JSON.
pub fn measure(
    variants: &[(String, SceneSpec)],
    env: &mut ManipulationEnv,
    n: usize,
) -> Result<Vec<Value>> {
    env.physics_mut().reset_flat();
    let flat = env.render(64)?.mask;
    let scene = &variants[0].1;
    let triangles = scene.triangles();
    let hops = hop_distances(scene.n_vertices(), &triangles);
    let mut rows: Vec<Row> = Vec::new();
    let mut physics: Vec<Physics> = variants
        .iter()
        .map(|(_, s)| Physics::new(s.clone()))
        .collect::<Result<_, _>>()?;
    for (name, _) in variants {
        rows.push(Row {
            name: name.clone(),
            time: Duration::ZERO,
            steps: 0,
            start_iou: Vec::new(),
            iou_to_v0: Vec::new(),
            crossed: 0,
        });
    }
    let bar = indicatif::ProgressBar::new(n as u64);
    for seed in 0..n as u64 {
        let mut v0_mask = None;
        for (row, p) in rows.iter_mut().zip(physics.iter_mut()) {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let steps = p.total_steps();
            let t = Instant::now();
            randomize(p, &mut rng);
            row.time += t.elapsed();
            row.steps += p.total_steps() - steps;
            let vertices = p.vertices();
            row.crossed += usize::from(
                crossings_with(&vertices, &triangles, &hops)
                    .iter()
                    .any(|c| c.is_layer()),
            );
            env.physics_mut().take_motion(p)?;
            let mask = env.render(64)?.mask;
            row.start_iou.push(iou(&mask, &flat));
            match &v0_mask {
                None => v0_mask = Some(mask),
                Some(m) => row.iou_to_v0.push(iou(&mask, m)),
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    println!(
        "\n{n} random starts per variant (seeds 0-{}), the same draws for every variant:",
        n.saturating_sub(1)
    );
    println!(
        "{:<48} {:>9} {:>7} {:>11} {:>17} {:>18} {:>13} {:>9}",
        "variant",
        "resets/s",
        "× v0",
        "steps/reset",
        "start IoU (±95%)",
        "− v0, paired",
        "IoU to v0",
        "crossed"
    );
    let v0_rate = n as f64 / rows[0].time.as_secs_f64();
    let v0_iou = rows[0].start_iou.clone();
    let mut json_rows = Vec::new();
    for row in &rows {
        let rate = n as f64 / row.time.as_secs_f64();
        let start = summarise(&row.start_iou);
        let diff: Vec<f64> = row
            .start_iou
            .iter()
            .zip(&v0_iou)
            .map(|(a, b)| a - b)
            .collect();
        let paired = summarise(&diff);
        let to_v0 = if row.iou_to_v0.is_empty() {
            1.0
        } else {
            summarise(&row.iou_to_v0).mean
        };
        let ci = |x: f64| if x.is_finite() { x } else { 0.0 };
        println!(
            "{:<48} {:>9.2} {:>6.2}× {:>11.0} {:>9.3} ± {:.3} {:>+10.3} ± {:.3} {:>13.3} {:>5}/{n}",
            row.name,
            rate,
            rate / v0_rate,
            row.steps as f64 / n as f64,
            start.mean,
            ci(start.ci95),
            paired.mean,
            ci(paired.ci95),
            to_v0,
            row.crossed
        );
        json_rows.push(json!({
            "variant": row.name,
            "resets_per_s": rate,
            "speedup_vs_v0": rate / v0_rate,
            "physics_steps_per_reset": row.steps as f64 / n as f64,
            "start_iou": row.start_iou,
            "mean_start_iou": start.mean,
            "start_iou_ci95": ci(start.ci95),
            "start_iou_minus_v0_mean": paired.mean,
            "start_iou_minus_v0_ci95": ci(paired.ci95),
            "mean_mask_iou_to_v0_start": to_v0,
            "starts_with_layer_crossings": row.crossed,
        }));
    }
    println!(
        "start IoU: of the start's 64x64 mask with the flat cloth's (SmoothCloth's start IoU); − v0: the same seed's difference; IoU to v0: of the masks of the two starts from one seed; crossed: starts with one layer through another"
    );
    Ok(json_rows)
}

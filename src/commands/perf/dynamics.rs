//! `drape perf dynamics`: candidate changes to a scene's dynamics (envs'
//! `scenes::changes::CHANGES`) measured side by side with the unchanged scene in one run, from
//! the same saved states with the same pulls: speed, and how far each outcome lands from the
//! unchanged scene's. `--list` prints the candidates with their measured verdicts instead.
//! `--save-reference` and `--reference` carry the unchanged scene's starts and outcomes from
//! one run to another: to a build that links another MuJoCo line, say.

use std::time::{Duration, Instant};

use anyhow::{Result, bail};
use clap::Args;
use drape_envs::metrics::iou_of;
use drape_envs::physics::{Physics, PhysicsState};
use drape_envs::primitive::pull_vertex;
use drape_envs::scenes::changes::{CHANGES, DynamicsChange, change_names, parse_combination};
use drape_envs::scenes::{Dynamics, SceneKind, SceneSpec};
use drape_envs::tasks::{Goal, Start, TaskSpec, TrackingTask};
use drape_envs::{Env, EnvConfig, ManipulationEnv};
use drape_oracle::check::judge;
use drape_oracle::demo::generate_in;
use rand::{Rng, SeedableRng};
use serde_json::json;

use super::dynamics_reference::{MASK_SIDE, Reference, ReferenceState};

/// Options of `drape perf dynamics`.
#[derive(Debug, Args)]
pub struct PerfDynamicsArgs {
    /// The scene: rope or cloth.
    #[arg(long, default_value = "cloth")]
    pub scene: SceneKind,
    /// The version the variants start from (its unchanged scene is the first row, and each
    /// variant is its changes on top): v0, or any version this build runs (`drape envs --all`).
    #[arg(long, default_value = "v0")]
    pub base: Dynamics,
    /// Write the first row's starts, pulls and outcomes (and its folds) to this file, for a
    /// later `--reference` run: another build, say one linking another MuJoCo line.
    #[arg(long, conflicts_with = "reference")]
    pub save_reference: Option<std::path::PathBuf>,
    /// Compare every row, the unchanged one included, with the outcomes saved in this file
    /// by `--save-reference` instead of with this run's first row: the starts and pulls come
    /// from the file (its first --states of them), and so do the folds compared with.
    #[arg(long)]
    pub reference: Option<std::path::PathBuf>,
    /// Saved states (random starts of the scene's short tasks, one pull each).
    #[arg(long, default_value_t = 100)]
    pub states: usize,
    /// The variants measured against the unchanged scene, comma-separated; each is a change
    /// or several joined with '+'. Default: every change alone, then all of them together.
    /// Example: --variants tolerance-1e-6,timestep-4ms,tolerance-1e-6+timestep-4ms
    /// (--list names the changes).
    #[arg(long)]
    pub variants: Option<String>,
    /// Print every candidate change instead of measuring: its name, its verdict (kept in which
    /// versions, or rejected or undecided, with the measured reason) and what it changes.
    #[arg(long)]
    pub list: bool,
    /// Physics steps after each pull that check the cloth came to rest (the largest vertex
    /// drift over them is reported; not timed).
    #[arg(long, default_value_t = 300)]
    pub rest_steps: usize,
    /// Cloth only: the oracle's two-pull ClothFold from this many seeds (0, 1, …) on every
    /// variant; a variant folds "as v0" from a seed when the oracle needs as many pulls as on
    /// v0 and the fold covers the flat area's share v0's does, ± 0.02. 0 skips it.
    #[arg(long, default_value_t = 8)]
    pub fold_seeds: u64,
    /// Cloth only: also make this many random starts (seeds 0, 1, …) with every variant,
    /// timed, and compare them with the unchanged scene's: start IoU to the flat cloth,
    /// mask IoU to the unchanged start from the same seed, starts with a layer through
    /// another. 0 skips it; with --states 0 only the resets are measured.
    #[arg(long, default_value_t = 0)]
    pub resets: usize,
    /// Write the results as JSON to this file too.
    #[arg(long)]
    pub json: Option<std::path::PathBuf>,
}

/// How far a fold's share of the flat area may land from v0's and still count as the same.
const FOLD_AREA_TOLERANCE: f64 = 0.02;

/// The oracle's ClothFold from `seed` on `scene`: (oracle pulls, folded area / flat area).
fn oracle_fold(scene: &SceneSpec, seed: u64) -> Result<(usize, f64)> {
    let task = TaskSpec {
        start: Start::Flat,
        goal: Goal::Flat,
        ..TaskSpec::tracking(TrackingTask::ClothFold)
    };
    let config = EnvConfig::default();
    let mut env = ManipulationEnv::with_scene(task, config.clone(), scene.clone())?;
    let demo = generate_in(&mut env, TrackingTask::ClothFold, seed, &config)?;
    Ok((demo.actions.len(), judge(&demo).area_ratio))
}

/// The row of the unchanged scene from starts displaced by 0.1 mm: the chaos floor.
fn nudged_row(base: Dynamics) -> String {
    format!("{base}, start moved 0.1 mm (chaos floor)")
}

/// One variant's physics and what it measured.
struct Variant {
    name: String,
    spec: SceneSpec,
    physics: Physics,
    time: Duration,
    pulls: usize,
    steps: u64,
    distance: Vec<f64>,
    mask_iou: Vec<f64>,
    drift: Vec<f64>,
    /// Whether each start is displaced by 0.1 mm (the chaos floor).
    nudge: bool,
    /// 1 + the state at which it diverged (0: never); it is not run after that.
    diverged: usize,
}

/// The distance of every vertex in `a` from its place in `b` (metres).
fn gaps<'a>(a: &'a [[f64; 3]], b: &'a [[f64; 3]]) -> impl Iterator<Item = f64> + 'a {
    a.iter().zip(b).map(|(p, q)| {
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    })
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len().max(1) as f64
}

/// Runs the comparison and prints one row per variant.
pub fn run(args: &PerfDynamicsArgs) -> Result<()> {
    if args.list {
        print!("{}", candidate_list());
        return Ok(());
    }
    let scene = args.scene;
    if args.save_reference.is_some() && args.states == 0 {
        bail!("--save-reference saves the outcomes of pulls: give --states 1 or more");
    }
    if args.states == 0 && args.resets == 0 {
        bail!("--states 0 --resets 0 measures nothing; give at least 1 of either");
    }
    args.base.require_for(scene)?;
    args.base
        .mujoco()
        .require_linked(format!("the {} scene's {}", scene.name(), args.base))?;
    if args.reference.is_some() && args.resets > 0 {
        bail!(
            "--resets compares random starts made in this run, and --reference brings the starts from its file: give --resets 0 with --reference"
        );
    }
    let reference = match &args.reference {
        Some(path) => Some(Reference::read(path, scene, args.states, args.fold_seeds)?),
        None => None,
    };
    if args.resets > 0 && scene != SceneKind::Cloth {
        bail!(
            "--resets measures the cloth's random start (crumpling pulls); the {} scene's start is made by forces, so use --scene cloth or --resets 0",
            scene.name()
        );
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
    let base = args.base.scene(scene);
    let mut variants = vec![
        variant(format!("{} (unchanged)", args.base), base.clone())?,
        // how far outcomes differ by chaos alone: the same dynamics from a start that differs
        // by 0.1 mm in one vertex
        Variant {
            nudge: true,
            ..variant(nudged_row(args.base), base.clone())?
        },
    ];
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
        TaskSpec::short(scene, Start::Random, Goal::Flat).with_dynamics(args.base),
        EnvConfig::default(),
    )?;
    let p = base.pull.clone();
    match &reference {
        None => println!(
            "{} dynamics: {} states, one pull each, every variant from the same state with the same pull; one core",
            scene.name(),
            args.states
        ),
        Some(r) => println!(
            "{} dynamics: {} states of {} ({}), one pull each, every variant from its saved start with its pull and compared with its outcome; one core",
            scene.name(),
            args.states,
            args.reference.as_ref().unwrap().display(),
            r.label()
        ),
    }
    let mut saved = args
        .save_reference
        .as_ref()
        .map(|_| Reference::new(scene, args.base));
    let bar = indicatif::ProgressBar::new(args.states as u64);
    for i in 0..args.states {
        // the start and the pull: this run's random start and a pull drawn for it, or the
        // reference's
        let (vertex, place, lift) = match &reference {
            Some(r) => {
                let s = &r.states[i];
                env.physics_mut().set_motion(&s.start)?;
                (s.vertex, s.place, s.lift)
            }
            None => {
                env.reset(Some(i as u64))?;
                let n = env.physics().spec().n_vertices();
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7_000 + i as u64);
                let vertex = rng.random_range(0..n);
                let at = env.physics().vertices()[vertex];
                let (du, dv): (f64, f64) =
                    (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                let limit = p.workspace_half;
                let place = [
                    (at[0] + p.gamma * du).clamp(-limit, limit),
                    (at[1] + p.gamma * dv).clamp(-limit, limit),
                    at[2],
                ];
                let lift = p.lift_min + (p.lift_max - p.lift_min) * rng.random_range(0.0..1.0);
                (vertex, place, lift)
            }
        };
        let state: PhysicsState = env.physics().get_state();
        let start = env.physics().motion();
        // what each variant's outcome is compared with: the reference's, or the first row's
        let mut compared: Option<(Vec<[f64; 3]>, Vec<u8>)> = reference.as_ref().map(|r| {
            let s = &r.states[i];
            (s.vertices.clone(), s.mask.clone())
        });
        for (row, v) in variants.iter_mut().enumerate() {
            if v.diverged > 0 {
                // an unstable variant is not stepped again: MuJoCo may end the process on
                // the NaNs of a second divergence
                continue;
            }
            // the start: the saved state, through the unchanged scene (whose state layout a
            // variant may not share)
            env.physics_mut().set_state(&state)?;
            v.physics.take_motion(env.physics())?;
            if v.nudge {
                v.physics.displace_vertex(0, [1e-4, 0.0, 0.0]);
            }
            let steps = v.physics.total_steps();
            let t = Instant::now();
            pull_vertex(&mut v.physics, vertex, place, lift);
            let took = t.elapsed();
            if v.physics.diverged() {
                // a diverged pull stops stepping early: it counts in no rate
                v.diverged = i + 1;
                continue;
            }
            v.time += took;
            v.pulls += 1;
            v.steps += v.physics.total_steps() - steps;
            let after = v.physics.vertices();
            env.physics_mut().take_motion(&v.physics)?;
            let seen = env.render(MASK_SIDE)?;
            v.physics.step(args.rest_steps);
            v.drift
                .push(gaps(&v.physics.vertices(), &after).fold(0.0, f64::max));
            match &compared {
                None => {
                    if let Some(saved) = saved.as_mut().filter(|_| row == 0) {
                        saved.states.push(ReferenceState {
                            start: start.clone(),
                            vertex,
                            place,
                            lift,
                            vertices: after.clone(),
                            mask: seen.mask.iter().copied().collect(),
                        });
                    }
                    compared = Some((after, seen.mask.iter().copied().collect()));
                }
                Some((ref_v, ref_mask)) => {
                    v.distance
                        .push(gaps(&after, ref_v).sum::<f64>() / after.len() as f64);
                    v.mask_iou.push(iou_of(seen.mask.iter(), ref_mask.iter()));
                }
            }
        }
        if saved.as_ref().is_some_and(|s| s.states.len() < i + 1) {
            bail!(
                "the unchanged {} diverged on state {i}, so it has no outcome to save: save a reference of another version (--base)",
                args.base
            );
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    let resets = if args.resets > 0 {
        let specs: Vec<_> = variants
            .iter()
            .filter(|v| !v.nudge)
            .map(|v| (v.name.clone(), v.spec.clone()))
            .collect();
        Some(super::dynamics_resets::measure(
            &specs,
            &mut env,
            args.resets,
        )?)
    } else {
        None
    };
    if args.states == 0 {
        return write_json(args, Vec::new(), resets, None);
    }
    // the two-pull fold: v0's outcome per seed, then which variants fold the same way
    let folds: Vec<Option<usize>> = if scene == SceneKind::Cloth && args.fold_seeds > 0 {
        let v0: Vec<(usize, f64)> = match &reference {
            Some(r) => r.folds[..args.fold_seeds as usize].to_vec(),
            None => (0..args.fold_seeds)
                .map(|s| oracle_fold(&variants[0].spec, s))
                .collect::<Result<_>>()?,
        };
        if let Some(saved) = saved.as_mut() {
            saved.folds = v0.clone();
        }
        variants
            .iter()
            .map(|v| {
                if v.nudge || v.diverged > 0 {
                    return Ok(None);
                }
                let mut same = 0;
                for (seed, (pulls, area)) in v0.iter().enumerate() {
                    let (p, a) = oracle_fold(&v.spec, seed as u64)?;
                    same += usize::from(p == *pulls && (a - area).abs() <= FOLD_AREA_TOLERANCE);
                }
                Ok(Some(same))
            })
            .collect::<Result<_>>()?
    } else {
        vec![None; variants.len()]
    };
    if let (Some(path), Some(saved)) = (&args.save_reference, &saved) {
        saved.write(path)?;
        println!(
            "saved {} starts, pulls and outcomes of {} to {}",
            saved.states.len(),
            saved.label(),
            path.display()
        );
    }
    let v0_rate = variants[0].pulls as f64 / variants[0].time.as_secs_f64();
    println!(
        "{:<48} {:>8} {:>7} {:>10} {:>11} {:>9} {:>9} {:>10} {:>11} {:>9}",
        "variant",
        "pulls/s",
        format!("× {}", args.base),
        "steps/pull",
        "dist mm",
        "mask IoU",
        "min IoU",
        "drift mm",
        "diverged",
        "folds"
    );
    let mut rows = Vec::new();
    for (v, fold) in variants.iter().zip(&folds) {
        let rate = v.pulls as f64 / v.time.as_secs_f64();
        let max_drift = v.drift.iter().copied().fold(0.0, f64::max);
        // v0 is the reference; a variant that diverged on its first state compared nothing
        let compared = !v.mask_iou.is_empty();
        let (dist, iou_mean, min_iou) = if compared {
            let min = v.mask_iou.iter().copied().fold(f64::INFINITY, f64::min);
            (1e3 * mean(&v.distance), mean(&v.mask_iou), min)
        } else if v.diverged == 0 {
            (0.0, 1.0, 1.0)
        } else {
            (f64::NAN, f64::NAN, f64::NAN)
        };
        println!(
            "{:<48} {:>8.2} {:>6.2}× {:>10.0} {:>11.2} {:>9.3} {:>9.3} {:>10.2} {:>11} {:>9}",
            v.name,
            rate,
            rate / v0_rate,
            v.steps as f64 / v.pulls.max(1) as f64,
            dist,
            iou_mean,
            min_iou,
            1e3 * max_drift,
            match v.diverged {
                0 => "-".to_string(),
                d => format!("state {}", d - 1),
            },
            fold.map_or("-".to_string(), |n| format!("{n}/{}", args.fold_seeds))
        );
        rows.push(json!({
            "variant": v.name,
            "pulls_per_s": rate,
            "speedup_vs_v0": rate / v0_rate,
            "pulls": v.pulls,
            "physics_steps_per_pull": v.steps as f64 / v.pulls.max(1) as f64,
            "mean_vertex_distance_to_v0_m": dist / 1e3,
            "mean_mask_iou_to_v0": iou_mean,
            "min_mask_iou_to_v0": min_iou,
            "max_rest_drift_m": max_drift,
            "mean_rest_drift_m": mean(&v.drift),
            "diverged_at_state": v.diverged.checked_sub(1),
            "folds_as_v0": fold,
        }));
    }
    println!(
        "dist: mean vertex distance to the unchanged scene's outcome; mask IoU: of the 64x64 masks; drift: largest vertex motion over {} more steps after the pull (at rest: < 2 mm); the chaos floor is how far outcomes part when only the start differs by 0.1 mm; folds: seeds of the oracle's two-pull ClothFold that fold as on v0 (as many pulls, area share within {FOLD_AREA_TOLERANCE})",
        args.rest_steps
    );
    if let Some(r) = &reference {
        println!(
            "every row, the unchanged one included, is compared with the outcomes of {} saved in {}",
            r.label(),
            args.reference.as_ref().unwrap().display()
        );
    }
    write_json(args, rows, resets, reference.as_ref())
}

/// Writes the pulls' rows and the resets' (if measured) to `--json`, if given.
fn write_json(
    args: &PerfDynamicsArgs,
    rows: Vec<serde_json::Value>,
    resets: Option<Vec<serde_json::Value>>,
    reference: Option<&Reference>,
) -> Result<()> {
    if let Some(path) = &args.json {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&json!({
                "scene": args.scene.name(),
                "base": args.base,
                "mujoco": drape_envs::mujoco_line::MujocoLine::linked().release(),
                "compared_with": reference.map_or_else(
                    || "the first row".to_string(),
                    |r| format!("{} ({})", r.label(), args.reference.as_ref().unwrap().display())
                ),
                "states": args.states,
                "rest_steps": args.rest_steps,
                "fold_seeds": args.fold_seeds,
                "variants": rows,
                "resets": args.resets,
                "reset_variants": resets,
            }))?,
        )?;
    }
    Ok(())
}

/// Every candidate change, two lines each: its name and verdict, then what it changes.
fn candidate_list() -> String {
    let width = CHANGES.iter().map(|c| c.name.len()).max().unwrap_or(0);
    let mut text = format!(
        "{} candidate changes to the dynamics (measured in docs/experiments/2026-12-16-cloth-speed.md; combine them with --variants a+b):\n",
        CHANGES.len()
    );
    for c in &CHANGES {
        text += &format!(
            "{:<width$}  {}\n{:<width$}  {}\n",
            c.name,
            c.verdict_text(),
            "",
            c.description
        );
    }
    text
}

fn variant(name: String, spec: SceneSpec) -> Result<Variant> {
    Ok(Variant {
        name,
        physics: Physics::new(spec.clone())?,
        spec,
        nudge: false,
        time: Duration::ZERO,
        pulls: 0,
        steps: 0,
        distance: Vec::new(),
        mask_iou: Vec::new(),
        drift: Vec::new(),
        diverged: 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_list_names_every_candidate_with_its_verdict() {
        let list = candidate_list();
        assert_eq!(list.lines().count(), 1 + 2 * CHANGES.len(), "{list}");
        for c in &CHANGES {
            let line = list
                .lines()
                .find(|l| l.split_whitespace().next() == Some(c.name))
                .unwrap_or_else(|| panic!("{} not listed:\n{list}", c.name));
            assert!(line.ends_with(&c.verdict_text()), "{line}");
            assert!(list.contains(c.description), "{}", c.name);
        }
        assert!(list.contains("kept in cloth v1, v2, v3, v4"), "{list}");
        assert!(list.contains("rejected: "), "{list}");
    }
}

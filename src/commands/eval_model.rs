//! `drape eval-model`: held-out metrics of trained models, and whether they can plan.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use drape_agents::control::{CfmLatent, LatentModel};
use drape_agents::diagnostics::{
    Correlation, PlanSet, PlanSetConfig, PlanningReport, TaskReport, planning_report,
};
use drape_agents::train::checkpoint::training_data;
use drape_agents::train::critic::CRITIC_REPORT_FILE;
use drape_agents::train::{DeviceKind, EvalReport, Metrics, eval_model};
use drape_envs::EnvConfig;
use drape_envs::scenes::Dynamics;
use serde::Serialize;

use super::progress_bar::Bar;

/// Options of `drape eval-model`.
#[derive(Debug, Args)]
#[command(after_help = "Examples:
  drape eval-model --model models/cloth-k8-c4 --data data/cloth-2k
  drape eval-model --model models/cloth-k8-c4 models/cloth-k16-c4 --plan-states 16 --json out/cloth.json
  drape eval-model --model models/rope-k8-c3 --plan-tasks drape/FlattenRope-v0 --plan-candidates 64

With --data: the held-out metrics of the dataset's test split (contrastive loss, top-1 retrieval, reconstruction
and prediction MSE) and the latent scale. Planning diagnostics (on unless --plan-states 0): from N states of each
task (resets and a few random pulls later), M candidate pulls are drawn as the planners draw them and simulated
from the exact saved state; the report says how the model's cost ‖f(z,u) − z_g‖² ranks them against the true
outcome (Spearman, in the latent and as 1 − IoU), how often its best candidate is in the true top 10 %, whether
it beats predicting \"no change\", and its top-1 with the actions shuffled. One simulated set serves every model
given, so pass all models of a scene at once (cloth: about 2 pulls per second). A folder with a goal critic
(critic.bpk, made by `drape critic`) is reported twice: ordered by ‖f(z,u) − z_g‖², then by its critic.")]
pub struct EvalModelArgs {
    /// Checkpoint folders made by `drape train` (one or more).
    #[arg(long, required = true, num_args = 1..)]
    pub model: Vec<PathBuf>,
    /// Dataset folder made by `drape collect` (its test split is used for the held-out metrics).
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Transitions per retrieval batch (chance = 1 / batch).
    #[arg(long, default_value_t = 128)]
    pub batch: usize,
    /// Number of batches.
    #[arg(long, default_value_t = 8)]
    pub batches: usize,
    /// States per task of the planning diagnostics (0: skip them).
    #[arg(long, default_value_t = 16)]
    pub plan_states: usize,
    /// Candidate pulls simulated per state.
    #[arg(long, default_value_t = 32)]
    pub plan_candidates: usize,
    /// Tasks of the planning diagnostics (comma-separated ids); default: the model scene's two
    /// short tasks, one with the task's own goal (flat cloth, straight rope) and one with a
    /// random reachable goal.
    #[arg(long, value_delimiter = ',')]
    pub plan_tasks: Option<Vec<String>>,
    /// Seed of the planning states and candidates: the states start from env seeds SEED,
    /// SEED + 1, ... The default is the start of the protocol's plan-set range, apart from
    /// the benchmark's dev and test starts (the diagnostics kept before the splits used 0,
    /// which lies in dev).
    #[arg(long, default_value_t = drape_envs::protocol::PLAN_SET_SEEDS.start)]
    pub plan_seed: u64,
    #[arg(long, default_value = "cpu", help = super::DEVICE_HELP)]
    pub device: DeviceKind,
    /// Also write the report as JSON to this file (an object for one model, an array for
    /// several).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Also write the measured latent scale to MODEL/latent_scale.json, where the hybrid
    /// controller reads its default thresholds ε (needs --data; `drape train` writes it at
    /// the end of a run; use this for checkpoints made before that, or to re-measure).
    #[arg(long)]
    pub calibrate: bool,
}

/// What `eval-model` reports for one model.
#[derive(Debug, Serialize)]
struct ModelReport {
    model: PathBuf,
    #[serde(flatten)]
    held_out: Option<EvalReport>,
    planning: Option<PlanningReport>,
    /// The same diagnostics with the folder's goal critic ordering the candidates.
    #[serde(skip_serializing_if = "Option::is_none")]
    planning_with_critic: Option<PlanningReport>,
}

/// Prints metrics as aligned lines.
pub fn print_metrics(m: &Metrics, batch: usize) {
    let opt = |v: Option<f64>| {
        v.map_or("n/a (no trained decoder in the folder)".into(), |v| {
            format!("{v:.5}")
        })
    };
    println!("held-out contrastive loss   {:.4}", m.contrastive_loss);
    println!(
        "held-out top-1 retrieval    {:.3} (chance {:.3}, batch {batch})",
        m.top1, m.chance
    );
    println!("held-out reconstruction MSE {}", opt(m.recon_mse));
    println!("held-out prediction MSE     {}", opt(m.pred_mse));
}

/// The scene a checkpoint was trained on and its dynamics version (its `dataset.json`; v0
/// where it names none, as every dataset before versions existed).
fn scene_of(model: &Path) -> Result<(String, Dynamics)> {
    let data = training_data(model).with_context(|| {
        format!(
            "{} has no readable dataset.json, so its scene is unknown; give --plan-tasks",
            model.display()
        )
    })?;
    Ok((data.scene.kind().name().to_string(), data.dynamics))
}

/// The default plan tasks of a scene on the dynamics its model was trained on, from the
/// registry: its short tasks with random starts, the one with the flat goal (flat cloth,
/// straight rope) first, then the random goal.
fn default_tasks((scene, dynamics): &(String, Dynamics)) -> Result<Vec<String>> {
    use drape_envs::tasks::{Goal, Start};
    let mut tasks: Vec<_> = drape_envs::registry()
        .into_iter()
        .filter(|s| {
            s.task.scene.name() == scene
                && s.task.dynamics == *dynamics
                && s.task.tracking.is_none()
                && s.task.start == Start::Random
        })
        .collect();
    tasks.sort_by_key(|s| s.task.goal != Goal::Flat);
    if tasks.is_empty() {
        bail!(
            "no short tasks with random starts for scene '{scene}' on dynamics {dynamics}; give --plan-tasks"
        );
    }
    Ok(tasks.into_iter().map(|s| s.id).collect())
}

fn corr(c: &Option<Correlation>) -> String {
    c.map_or("n/a".into(), |c| format!("{:+.3} ± {:.3}", c.mean, c.ci95))
}

fn print_task(r: &TaskReport) {
    println!(
        "  {} ({} states × {} candidates)",
        r.task, r.states, r.candidates
    );
    println!(
        "    planning rank (Spearman, model cost vs true)  latent {}   1 − IoU {}",
        corr(&r.rank_latent),
        corr(&r.rank_iou)
    );
    println!(
        "    encoder alone (true latent cost vs 1 − IoU)   {}",
        corr(&r.encoder_rank_iou)
    );
    println!(
        "    model's best in the true top 10 %             latent {:.3}   IoU {:.3}   (chance 0.1)",
        r.top10_latent, r.top10_iou
    );
    println!(
        "    beats predicting no change                    {:.3}",
        r.beats_no_change
    );
    println!(
        "    top-1 across states {:.3}, actions shuffled {:.3} (chance {:.3}); within one state {:.3} (chance {:.3})",
        r.top1,
        r.shuffled_top1,
        1.0 / r.states as f64,
        r.same_state_top1,
        1.0 / r.candidates as f64
    );
    println!(
        "    IoU: start {:.3}, model's choice {:.3}, random candidate {:.3}, best candidate {:.3}",
        r.start_iou, r.chosen_iou, r.random_iou, r.best_iou
    );
    println!(
        "    model's choice beats holding still in {:.3} of the states (some candidate does in {:.3})",
        r.chosen_improves, r.any_improves
    );
}

/// The planning diagnostics of `model` on `tasks`, simulating each task's plan set once.
fn plan(
    model: &CfmLatent,
    tasks: &[String],
    args: &EvalModelArgs,
    sets: &mut BTreeMap<String, PlanSet>,
) -> Result<PlanningReport> {
    let env_config = EnvConfig {
        image_size: model.model_config().image_size,
        ..EnvConfig::default()
    };
    let mut task_reports = Vec::new();
    for task in tasks {
        if !sets.contains_key(task) {
            println!("  simulating the plan set of {task}");
            let config = PlanSetConfig {
                task: task.clone(),
                states: args.plan_states,
                candidates: args.plan_candidates,
                seed: args.plan_seed,
            };
            let bar = Bar::new();
            sets.insert(task.clone(), PlanSet::simulate(&config, &env_config, &bar)?);
        }
        let report = planning_report(model, &sets[task])?;
        print_task(&report);
        task_reports.push(report);
    }
    Ok(PlanningReport {
        model: model.label(),
        k: model.latent_size(),
        tasks: task_reports,
    })
}

/// Evaluates and prints.
pub fn run(args: &EvalModelArgs) -> Result<()> {
    if args.data.is_none() && args.plan_states == 0 {
        bail!(
            "nothing to evaluate: give --data DATASET for the held-out metrics, or --plan-states N (N ≥ 1) for the planning diagnostics"
        );
    }
    if args.calibrate && args.data.is_none() {
        bail!(
            "--calibrate measures the latent scale on a dataset's test split: give --data DATASET"
        );
    }
    // plan tasks of every model, each simulated once
    let mut tasks_of = Vec::new();
    for m in &args.model {
        let tasks = match &args.plan_tasks {
            Some(t) => t.clone(),
            None if args.plan_states > 0 => default_tasks(&scene_of(m)?)?,
            None => Vec::new(),
        };
        tasks_of.push(tasks);
    }
    let mut sets: BTreeMap<String, PlanSet> = BTreeMap::new();
    let mut reports = Vec::new();
    for (dir, tasks) in args.model.iter().zip(&tasks_of) {
        println!("{}", dir.display());
        let held_out = match &args.data {
            Some(data) => {
                let report = eval_model(dir, data, args.batch, args.batches, args.device)?;
                println!("  {} held-out transitions", report.transitions);
                print_metrics(&report.metrics, report.batch_size);
                let scale = &report.latent_scale;
                println!(
                    "  one action moves the latent ‖Δz‖² p10 {:.4}, median {:.4}, p90 {:.4}",
                    scale.step_sq_p10, scale.step_sq_p50, scale.step_sq_p90
                );
                if args.calibrate {
                    scale.save(dir)?;
                    println!(
                        "  wrote {}",
                        dir.join(drape_agents::train::SCALE_FILE).display()
                    );
                }
                Some(report)
            }
            None => None,
        };
        let (planning, planning_with_critic) = if tasks.is_empty() {
            (None, None)
        } else {
            let model = CfmLatent::load_on(dir, args.device.device()?)?;
            let planning = plan(&model, tasks, args, &mut sets)?;
            let with_critic = if dir.join(CRITIC_REPORT_FILE).exists() {
                println!("  with its goal critic ordering the candidates ({CRITIC_REPORT_FILE}):");
                let model = CfmLatent::load_with_critic_on(dir, args.device.device()?)?;
                Some(plan(&model, tasks, args, &mut sets)?)
            } else {
                None
            };
            (Some(planning), with_critic)
        };
        reports.push(ModelReport {
            model: dir.clone(),
            held_out,
            planning,
            planning_with_critic,
        });
    }
    if let Some(p) = &args.json {
        let text = if reports.len() == 1 {
            serde_json::to_string_pretty(&reports[0])?
        } else {
            serde_json::to_string_pretty(&reports)?
        };
        std::fs::write(p, text).with_context(|| format!("writing {}", p.display()))?;
    }
    Ok(())
}

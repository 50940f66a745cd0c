//! `drape critic`: train a goal critic — a learned planning cost — for a trained model.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use drape_agents::train::{
    CriticTrainConfig, DeviceKind, NEAR_FRAMES, RankAgainst, ScorerReport, train_critic,
};

use super::progress_bar::Bar;

/// Options of `drape critic`.
#[derive(Debug, Args)]
#[command(after_help = "Examples:
  drape critic --model models/cloth-k8-c4 --data data/cloth-v4-22k-hn3 --out out/critic/cloth-k8-c4
  drape bench --suite short --tasks SmoothCloth --models out/critic --agents mpc:8,mpc:8/cost=critic

The planners order candidate pulls by ‖f(z,u) − z_g‖². A goal critic instead predicts, from z, f(z,u), u and z_g,
the IoU of the pull's outcome with the goal — what the tasks score — and is trained on the frozen model's own
predictions, so it learns what they mean for the mask, errors included. Training examples: every state of the
dataset's training split with the pulls tried from it (holding still, the recorded pull, the hard negatives:
collect with --hard-negatives), and a goal drawn from the split's frames. The loss is the squared IoU error plus
--rank-weight times the error of each candidate's deviation from its state's mean (the order of one state's
pulls; --rank-against hold: from holding still). --near-goals S gives a share S of the examples a goal within two
pulls of the state, where holding still often wins. At the end it scores held-out examples both ways (and again
with near goals only) and prints how often each picks the truly best pull; critic.json keeps the report. OUT
becomes a complete model folder (the model's files are copied), so `drape bench --models` finds it by its name:
keep the <scene>-k<K>-c<C> folder name. Planners use it with /cost=critic; `drape eval-model` reports a folder
with a critic both ways.")]
pub struct CriticArgs {
    /// The model folder made by `drape train` (its encoder and forward model stay frozen).
    #[arg(long)]
    pub model: PathBuf,
    /// Dataset folder made by `drape collect --hard-negatives N`, of the model's scene and
    /// dynamics.
    #[arg(long)]
    pub data: PathBuf,
    /// Where critic.bpk and critic.json go (default: the model folder itself).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Adam steps.
    #[arg(long, default_value_t = CriticTrainConfig::default().steps)]
    pub steps: usize,
    /// (state, goal) examples per step.
    #[arg(long, default_value_t = CriticTrainConfig::default().batch_size)]
    pub batch: usize,
    /// Hidden width of the critic's two hidden layers.
    #[arg(long, default_value_t = CriticTrainConfig::default().hidden)]
    pub hidden: usize,
    /// Adam learning rate.
    #[arg(long, default_value_t = CriticTrainConfig::default().lr)]
    pub lr: f64,
    /// Weight of the within-state (ordering) term of the loss.
    #[arg(long, default_value_t = CriticTrainConfig::default().rank_weight)]
    pub rank_weight: f32,
    /// Held-out (state, goal) examples of the report.
    #[arg(long, default_value_t = CriticTrainConfig::default().eval_examples)]
    pub eval_examples: usize,
    /// Seed of the weights, the draws and the held-out examples.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Share (0 to 1) of the training examples whose goal is a frame within two pulls of the
    /// state in its own trajectory, the state itself included: goals reached or nearly so,
    /// where holding still or a small correction wins.
    #[arg(long, default_value_t = CriticTrainConfig::default().near_goals)]
    pub near_goals: f64,
    /// What the within-state term measures each candidate against: mean (the state's
    /// candidates' mean: learn their order) or hold (holding still: learn each pull's gain
    /// over holding).
    #[arg(long, default_value = "mean")]
    pub rank_against: RankAgainst,
    #[arg(long, default_value = "cpu", help = super::DEVICE_HELP)]
    pub device: DeviceKind,
}

fn print_scorer(name: &str, r: &ScorerReport) {
    println!(
        "  {name:<24} {:>6.3} {:>9.3} {:>9.3} {:>12.3}",
        r.top1, r.spearman, r.pick_iou, r.pick_beats_hold
    );
}

/// Trains and prints the held-out comparison.
pub fn run(args: &CriticArgs) -> Result<()> {
    let config = CriticTrainConfig {
        hidden: args.hidden,
        steps: args.steps,
        batch_size: args.batch,
        lr: args.lr,
        rank_weight: args.rank_weight,
        eval_examples: args.eval_examples,
        seed: args.seed,
        near_goals: args.near_goals,
        rank_against: args.rank_against,
    };
    let out = args.out.clone().unwrap_or_else(|| args.model.clone());
    let r = train_critic(
        &args.model,
        &args.data,
        &out,
        &config,
        args.device,
        &Bar::new(),
    )?;
    println!(
        "{} training states × {} candidates (hold, recorded pull, {} hard negatives), {} steps in {:.0} s",
        r.train_states,
        r.candidates,
        r.candidates - 2,
        r.train.steps,
        r.train_seconds
    );
    println!(
        "held out ({} state-goal examples): IoU MSE {:.5}; hold {:.3}, best candidate {:.3}",
        r.eval_examples, r.mse, r.hold_iou, r.best_iou
    );
    println!(
        "  {:<24} {:>6} {:>9} {:>9} {:>12}",
        "ordered by", "top-1", "Spearman", "pick IoU", "beats hold"
    );
    print_scorer("‖f(z,u) − z_g‖²", &r.by_latent);
    print_scorer("goal critic", &r.by_critic);
    if let Some(n) = &r.near {
        println!(
            "held out, goals within {NEAR_FRAMES} pulls ({} examples): hold {:.3} (best in {:.0} %), best candidate {:.3}",
            n.eval_examples,
            n.hold_iou,
            100.0 * n.hold_is_best,
            n.best_iou
        );
        print_scorer("‖f(z,u) − z_g‖²", &n.by_latent);
        print_scorer("goal critic", &n.by_critic);
        println!(
            "  the critic holds in {:.0} % of them",
            100.0 * n.critic_holds
        );
    }
    println!(
        "  (top-1 chance {:.3}); wrote {}",
        1.0 / r.candidates as f64,
        out.display()
    );
    Ok(())
}

//! One model's planning report on a plan set.

use serde::{Deserialize, Serialize};

use super::plan_set::PlanSet;
use crate::control::{LatentModel, Result, squared_distance};
use crate::rank::{Correlation, spearman};

/// How well one model plans on one task's plan set. Costs: the model's planning cost
/// ([`LatentModel::cost`]: ‖f(z, u) − z_g‖², or 1 − its goal critic's predicted IoU), the true
/// outcome's ‖g(o′) − z_g‖² ("latent") and 1 − IoU(o′, goal) ("IoU").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskReport {
    /// The task id.
    pub task: String,
    /// States of the plan set.
    pub states: usize,
    /// Candidates per state.
    pub candidates: usize,
    /// Spearman correlation of the model's cost with the true outcome's latent cost, per state
    /// (mean and 95 % CI over states).
    pub rank_latent: Option<Correlation>,
    /// Spearman correlation of the model's cost with the true outcome's 1 − IoU.
    pub rank_iou: Option<Correlation>,
    /// Spearman correlation of the true outcome's latent cost with its 1 − IoU: how well the
    /// encoder alone ranks (what a perfect forward model, the latent oracle, would reach).
    pub encoder_rank_iou: Option<Correlation>,
    /// Share of states where the model's best candidate is in the true top 10 % by latent cost.
    pub top10_latent: f64,
    /// Share of states where the model's best candidate is in the true top 10 % by IoU.
    pub top10_iou: f64,
    /// Share of the candidates where ‖f(z, u) − z′‖² < ‖z − z′‖²: the prediction beats
    /// predicting "no change".
    pub beats_no_change: f64,
    /// Retrieval top-1 among one state's outcomes: f(z, u_j) nearest g(o′_j) of all M outcomes
    /// (telling pulls from one state apart; chance 1 / M).
    pub same_state_top1: f64,
    /// Retrieval top-1 in batches of one outcome per state (as `drape train` measures it;
    /// chance 1 / states).
    pub top1: f64,
    /// The same with the actions shuffled within the batch: close to `top1` means the model
    /// barely uses the action.
    pub shuffled_top1: f64,
    /// Mean IoU to the goal at the states.
    pub start_iou: f64,
    /// Mean IoU after the model's best candidate.
    pub chosen_iou: f64,
    /// Mean IoU after a random candidate.
    pub random_iou: f64,
    /// Mean IoU after the best candidate (what a perfect ranking would choose).
    pub best_iou: f64,
    /// Share of states where the model's best candidate ends above the start's IoU (a good
    /// overall rank can still pick a pull that makes things worse).
    pub chosen_improves: f64,
    /// Share of states where some candidate ends above the start's IoU.
    pub any_improves: f64,
}

/// One model's reports, one per plan set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanningReport {
    /// The model's label.
    pub model: String,
    /// Its latent size.
    pub k: usize,
    /// One report per task.
    pub tasks: Vec<TaskReport>,
}

/// Whether candidate `chosen` is among the best `ceil(share · n)` of `costs` (ties count in
/// its favour only if strictly fewer are better).
fn in_top(costs: &[f64], chosen: usize, share: f64) -> bool {
    let top = ((share * costs.len() as f64).ceil() as usize).max(1);
    costs.iter().filter(|&&c| c < costs[chosen]).count() < top
}

fn argmin(x: &[f64]) -> usize {
    (0..x.len())
        .min_by(|&a, &b| x[a].total_cmp(&x[b]))
        .expect("non-empty")
}

/// Index of the row of `pool` (rows of `k`) nearest `query`.
fn nearest(query: &[f32], pool: &[f32], k: usize) -> usize {
    let d: Vec<f64> = pool
        .chunks(k)
        .map(|p| f64::from(squared_distance(query, p)))
        .collect();
    argmin(&d)
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

/// Scores `model` on `set` (see [`TaskReport`]).
pub fn planning_report(model: &dyn LatentModel, set: &PlanSet) -> Result<TaskReport> {
    let k = model.latent_size();
    let m = set.config.candidates;
    let (mut rank_latent, mut rank_iou, mut encoder_rank) = (Vec::new(), Vec::new(), Vec::new());
    let (mut top10_latent, mut top10_iou, mut beats, mut same_top1) = (0.0, 0.0, 0.0, 0.0);
    let (mut chosen_improves, mut any_improves) = (0.0, 0.0);
    let (mut start, mut chosen, mut random, mut best) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    // per state: predicted and true next latents, for the cross-state retrieval below
    let mut predicted_all = Vec::new();
    let mut next_all = Vec::new();
    let mut z_all = Vec::new();
    for s in &set.states {
        let z = model.encode(&[&s.obs])?;
        let zg = model.encode(&[&s.goal])?;
        let refs: Vec<_> = s.outcomes.iter().collect();
        let next = model.encode(&refs)?;
        let from = z.repeat(m);
        let pred = model.predict(&from, &s.actions);
        let model_cost: Vec<f64> = model
            .cost(&from, &pred, &s.actions, &zg)
            .into_iter()
            .map(f64::from)
            .collect();
        let latent_cost: Vec<f64> = next
            .chunks(k)
            .map(|n| f64::from(squared_distance(n, &zg)))
            .collect();
        let iou_cost: Vec<f64> = s.outcome_iou.iter().map(|i| 1.0 - i).collect();
        rank_latent.extend(spearman(&model_cost, &latent_cost));
        rank_iou.extend(spearman(&model_cost, &iou_cost));
        encoder_rank.extend(spearman(&latent_cost, &iou_cost));
        let pick = argmin(&model_cost);
        top10_latent += f64::from(u8::from(in_top(&latent_cost, pick, 0.1)));
        top10_iou += f64::from(u8::from(in_top(&iou_cost, pick, 0.1)));
        for (j, (p, n)) in pred.chunks(k).zip(next.chunks(k)).enumerate() {
            beats += f64::from(u8::from(squared_distance(p, n) < squared_distance(&z, n)));
            same_top1 += f64::from(u8::from(nearest(p, &next, k) == j));
        }
        chosen_improves += f64::from(u8::from(s.outcome_iou[pick] > s.start_iou));
        any_improves += f64::from(u8::from(s.outcome_iou.iter().any(|&i| i > s.start_iou)));
        start.push(s.start_iou);
        chosen.push(s.outcome_iou[pick]);
        random.push(mean(&s.outcome_iou));
        best.push(s.outcome_iou.iter().copied().fold(f64::MIN, f64::max));
        predicted_all.push(pred);
        next_all.push(next);
        z_all.push(z);
    }
    let n = set.states.len();
    let (top1, shuffled_top1) = cross_state_top1(model, set, &z_all, &predicted_all, &next_all);
    Ok(TaskReport {
        task: set.config.task.clone(),
        states: n,
        candidates: m,
        rank_latent: Correlation::of(&rank_latent),
        rank_iou: Correlation::of(&rank_iou),
        encoder_rank_iou: Correlation::of(&encoder_rank),
        top10_latent: top10_latent / n as f64,
        top10_iou: top10_iou / n as f64,
        beats_no_change: beats / (n * m) as f64,
        same_state_top1: same_top1 / (n * m) as f64,
        top1,
        shuffled_top1,
        start_iou: mean(&start),
        chosen_iou: mean(&chosen),
        random_iou: mean(&random),
        best_iou: mean(&best),
        chosen_improves: chosen_improves / n as f64,
        any_improves: any_improves / n as f64,
    })
}

/// Top-1 retrieval in batches made of candidate j of every state (j = 0..M), with the true
/// actions and with the actions rotated by one state within the batch.
fn cross_state_top1(
    model: &dyn LatentModel,
    set: &PlanSet,
    z: &[Vec<f32>],
    predicted: &[Vec<f32>],
    next: &[Vec<f32>],
) -> (f64, f64) {
    let k = model.latent_size();
    let n = set.states.len();
    if n < 2 {
        return (f64::NAN, f64::NAN);
    }
    let (mut hits, mut shuffled_hits, mut total) = (0.0, 0.0, 0.0);
    let zs: Vec<f32> = z.concat();
    for j in 0..set.config.candidates {
        let pool: Vec<f32> = next
            .iter()
            .flat_map(|nx| nx[j * k..(j + 1) * k].to_vec())
            .collect();
        let rotated: Vec<[f32; 6]> = (0..n).map(|s| set.states[(s + 1) % n].actions[j]).collect();
        let shuffled = model.predict(&zs, &rotated);
        for s in 0..n {
            hits += f64::from(u8::from(
                nearest(&predicted[s][j * k..(j + 1) * k], &pool, k) == s,
            ));
            shuffled_hits += f64::from(u8::from(
                nearest(&shuffled[s * k..(s + 1) * k], &pool, k) == s,
            ));
            total += 1.0;
        }
    }
    (hits / total, shuffled_hits / total)
}

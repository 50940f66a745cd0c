//! The InfoNCE (contrastive) loss of the CFM and the top-1 next-state retrieval accuracy.
//!
//! For a batch of transitions (o_i, u_i, o'_i) with z_i = g(o_i), z'_i = g(o'_i) and
//! ẑ_i = f(z_i, u_i), the logits of row i are log μ(ẑ_i, z_j) for the negatives z_j of the
//! other transitions (j ≠ i, and none from the same trajectory as i) and log μ(ẑ_i, z'_i) for
//! the positive; the loss is the mean cross-entropy of picking the positive (temperature 1).

use burn::tensor::activation::log_softmax;
use burn::tensor::{Bool, Tensor, TensorData, s};

use super::config::Similarity;

/// Logits to give masked negatives: far below any real score, yet finite (no NaN in softmax).
const MASKED: f32 = -1.0e9;

/// `[B, k] × [B, k] → [B, B]` matrix of log μ(a_i, b_j).
pub fn similarity_matrix(a: Tensor<2>, b: Tensor<2>, sim: Similarity) -> Tensor<2> {
    let ab = a.clone().matmul(b.clone().transpose());
    match sim {
        Similarity::Dot => ab,
        Similarity::NegSquaredL2 => {
            let a2 = a.powi_scalar(2).sum_dim(1); // [B, 1]
            let b2 = b.powi_scalar(2).sum_dim(1).transpose(); // [1, B]
            ab.mul_scalar(2.0) - a2 - b2
        }
    }
}

/// `[B, k] × [B, k] → [B, 1]` log μ(a_i, b_i).
pub fn similarity_rows(a: Tensor<2>, b: Tensor<2>, sim: Similarity) -> Tensor<2> {
    match sim {
        Similarity::Dot => (a * b).sum_dim(1),
        Similarity::NegSquaredL2 => (a - b).powi_scalar(2).sum_dim(1).neg(),
    }
}

/// The negatives mask: `true` where j is not a negative for row i (j = i, or the same
/// trajectory). `trajectories[i]` is the trajectory of transition i.
pub fn negatives_mask(trajectories: &[usize], device: &burn::tensor::Device) -> Tensor<2, Bool> {
    let b = trajectories.len();
    let mut m = Vec::with_capacity(b * b);
    for &ti in trajectories {
        for &tj in trajectories {
            m.push(ti == tj);
        }
    }
    Tensor::from_data(TensorData::new(m, [b, b]), device)
}

/// The InfoNCE loss (a scalar tensor `[1]`).
///
/// `pred` = f(z, u), `z` = g(o), `z_next` = g(o'), all `[B, k]`; `mask` from
/// [`negatives_mask`].
pub fn info_nce(
    pred: Tensor<2>,
    z: Tensor<2>,
    z_next: Tensor<2>,
    mask: Tensor<2, Bool>,
    sim: Similarity,
) -> Tensor<1> {
    contrastive(pred, z, z_next, None, mask, sim)
}

/// The InfoNCE loss with hard negatives: as [`info_nce`], and row i also scores its own
/// `m` hard negatives `hard[i·m .. (i+1)·m]` (`[B·m, k]`, the latents of where other actions
/// from the same state left the object), so picking the positive means telling the recorded
/// pull from the others made from o_i.
pub fn info_nce_with_hard(
    pred: Tensor<2>,
    z: Tensor<2>,
    z_next: Tensor<2>,
    hard: Tensor<2>,
    mask: Tensor<2, Bool>,
    sim: Similarity,
) -> Tensor<1> {
    contrastive(pred, z, z_next, Some(hard), mask, sim)
}

/// The InfoNCE loss over every pull made from each state: row i's recorded pull and its `m`
/// hard negatives are all transitions, each of whose predictions must pick its own outcome
/// among the batch's negatives and the other `m` outcomes from o_i. `preds[j]` = f(z, u_·j)
/// and `outcomes[j]` = g(o'_·j) (`[B, k]` each, j = 0 the recorded pull, 1..=m the hard
/// negatives in order); the mean over the `m + 1` pulls. With `m + 1` = 1 it is
/// [`info_nce`], and its j = 0 term is [`info_nce_with_hard`].
pub fn info_nce_every_pull(
    preds: Vec<Tensor<2>>,
    z: Tensor<2>,
    outcomes: Vec<Tensor<2>>,
    mask: Tensor<2, Bool>,
    sim: Similarity,
) -> Tensor<1> {
    assert_eq!(preds.len(), outcomes.len(), "one outcome per pull");
    let pulls = preds.len();
    let [b, k] = z.dims();
    let losses: Vec<Tensor<1>> = preds
        .into_iter()
        .enumerate()
        .map(|(j, pred)| {
            let others: Vec<Tensor<2>> = (0..pulls)
                .filter(|&o| o != j)
                .map(|o| outcomes[o].clone())
                .collect();
            let hard = (!others.is_empty())
                .then(|| Tensor::stack::<3>(others, 1).reshape([b * (pulls - 1), k]));
            contrastive(
                pred,
                z.clone(),
                outcomes[j].clone(),
                hard,
                mask.clone(),
                sim,
            )
        })
        .collect();
    Tensor::cat(losses, 0).mean()
}

/// The cross-entropy of picking the positive among the batch's negatives and, if given, each
/// row's hard negatives; the positive is the last column.
fn contrastive(
    pred: Tensor<2>,
    z: Tensor<2>,
    z_next: Tensor<2>,
    hard: Option<Tensor<2>>,
    mask: Tensor<2, Bool>,
    sim: Similarity,
) -> Tensor<1> {
    let [b, k] = pred.dims();
    let mut columns = vec![similarity_matrix(pred.clone(), z, sim).mask_fill(mask, MASKED)];
    if let Some(hard) = hard {
        let m = hard.dims()[0] / b.max(1);
        let repeated = pred
            .clone()
            .unsqueeze_dim::<3>(1)
            .repeat_dim(1, m)
            .reshape([b * m, k]);
        columns.push(similarity_rows(repeated, hard, sim).reshape([b, m]));
    }
    columns.push(similarity_rows(pred, z_next, sim));
    let logits = Tensor::cat(columns, 1);
    let last = logits.dims()[1] - 1;
    log_softmax(logits, 1)
        .slice(s![.., last..last + 1])
        .mean()
        .neg()
}

/// Fraction of rows i whose highest-scoring candidate among all `z_next_j` of the batch is
/// `z_next_i` (top-1 next-state retrieval; chance is 1/B).
pub fn top1_accuracy(pred: Tensor<2>, z_next: Tensor<2>, sim: Similarity) -> f64 {
    let b = pred.dims()[0];
    let scores: Vec<f32> = similarity_matrix(pred, z_next, sim)
        .into_data()
        .try_to_vec::<f32>()
        .unwrap_or_default();
    let hits = (0..b)
        .filter(|&i| {
            let row = &scores[i * b..(i + 1) * b];
            let best = row
                .iter()
                .enumerate()
                .fold(
                    (0, f32::NEG_INFINITY),
                    |acc, (j, &v)| {
                        if v > acc.1 { (j, v) } else { acc }
                    },
                )
                .0;
            best == i
        })
        .count();
    hits as f64 / b.max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Device;

    fn t(rows: &[[f32; 2]], device: &Device) -> Tensor<2> {
        let flat: Vec<f32> = rows.iter().flatten().copied().collect();
        Tensor::from_data(TensorData::new(flat, [rows.len(), 2]), device)
    }

    #[test]
    fn a_hard_negative_like_the_positive_costs_and_a_far_one_does_not() {
        let d = Device::flex();
        // two transitions whose predictions hit their next states exactly
        let pred = t(&[[0.0, 0.0], [3.0, 0.0]], &d);
        let z = t(&[[0.0, 3.0], [3.0, 3.0]], &d);
        let mask = negatives_mask(&[0, 1], &d);
        let sim = Similarity::NegSquaredL2;
        let loss = |hard: Option<[[f32; 2]; 2]>| -> f32 {
            let l = match hard {
                None => info_nce(pred.clone(), z.clone(), pred.clone(), mask.clone(), sim),
                Some(h) => info_nce_with_hard(
                    pred.clone(),
                    z.clone(),
                    pred.clone(),
                    t(&h, &d),
                    mask.clone(),
                    sim,
                ),
            };
            l.into_scalar::<f32>()
        };
        let plain = loss(None);
        let far = loss(Some([[50.0, 50.0], [-50.0, 50.0]]));
        let alike = loss(Some([[0.0, 0.0], [3.0, 0.0]]));
        assert!(
            (far - plain).abs() < 1e-5,
            "a far hard negative changes nothing: {far} vs {plain}"
        );
        // a hard negative equal to the positive halves the positive's probability
        assert!(
            (alike - plain - std::f32::consts::LN_2).abs() < 0.05,
            "{alike} vs {plain}"
        );
    }

    #[test]
    fn every_pull_must_pick_its_own_outcome_from_the_same_state() {
        let d = Device::flex();
        let sim = Similarity::NegSquaredL2;
        let z = t(&[[0.0, 30.0], [30.0, 30.0]], &d);
        let mask = negatives_mask(&[0, 1], &d);
        // two pulls from each state, with outcomes one unit apart
        let recorded = t(&[[0.0, 0.0], [10.0, 0.0]], &d);
        let other = t(&[[1.0, 0.0], [11.0, 0.0]], &d);
        let value = |preds: Vec<Tensor<2>>| {
            info_nce_every_pull(
                preds,
                z.clone(),
                vec![recorded.clone(), other.clone()],
                mask.clone(),
                sim,
            )
            .into_scalar::<f32>()
        };
        let right = value(vec![recorded.clone(), other.clone()]);
        let swapped = value(vec![other.clone(), recorded.clone()]);
        // a model that predicts each pull's own outcome costs less than one that swaps them
        assert!(right < 0.4 && swapped > 1.0, "{right} vs {swapped}");
        // its recorded term is the hard-negative loss
        let with_hard = info_nce_with_hard(
            recorded.clone(),
            z.clone(),
            recorded.clone(),
            other.clone(),
            mask.clone(),
            sim,
        )
        .into_scalar::<f32>();
        let only_recorded = info_nce_every_pull(
            vec![recorded.clone()],
            z.clone(),
            vec![recorded.clone()],
            mask.clone(),
            sim,
        )
        .into_scalar::<f32>();
        let plain =
            info_nce(recorded.clone(), z.clone(), recorded.clone(), mask, sim).into_scalar::<f32>();
        assert!((only_recorded - plain).abs() < 1e-6);
        assert!(
            (right - with_hard).abs() < 1e-5,
            "symmetric case: {right} vs {with_hard}"
        );
    }
}

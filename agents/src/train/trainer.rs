//! The training loop: contrastive steps on encoder + forward model, then decoder steps on the
//! frozen encoder; periodic held-out evaluation, curves, checkpoints, and resumption.

use std::fs;
use std::path::Path;

use burn::grad_clipping::GradientClippingConfig;
use burn::module::Module;
use burn::optim::decay::WeightDecayConfig;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor, TensorData, s};

use super::batch::{Batch, Pick, draw, eval_batches, planes_read_by, stream_rng};
use super::checkpoint::{
    RunState, files, load_module, load_optim, read_json, save_module, save_optim, write_json,
};
use super::config::TrainConfig;
use super::device::DeviceKind;
use super::error::TrainError;
use super::metrics::{CSV_HEADER, Metrics, MetricsRow, evaluate, evaluate_with_steps};
use super::plot::plot_curves;
use super::scale::LatentScale;
use crate::dataset::{CollectConfig, Dataset};
use crate::model::loss::{info_nce, info_nce_every_pull, info_nce_with_hard};
use crate::model::{Cfm, Decoder};
use crate::progress::Progress;

/// What [`train`] did.
#[derive(Debug, Clone)]
pub struct TrainReport {
    /// The settings, with image size and depth range taken from the data.
    pub config: TrainConfig,
    /// Step the run started from (0, or the checkpoint's step when resumed).
    pub started_at: usize,
    /// Steps done at the end.
    pub step: usize,
    /// Held-out metrics at the end.
    pub test: Metrics,
    /// Wall-clock seconds of this call's training steps (evaluation excluded).
    pub train_seconds: f64,
    /// Contrastive training samples (transitions) per second in this call.
    pub samples_per_second: f64,
}

/// Adam with the run's weight decay and gradient clipping.
pub fn adam(config: &TrainConfig) -> ModuleOptimizer {
    AdamConfig::new()
        .with_weight_decay(Some(WeightDecayConfig::new(config.weight_decay)))
        .with_grad_clipping(Some(GradientClippingConfig::Norm(config.grad_clip)))
        .init()
}

/// Fills in what the data decides: image size and the depth range of the training split.
pub fn fit_to_data(config: &mut TrainConfig, ds: &Dataset) {
    config.model.image_size = ds.image_size();
    let (lo, hi) = ds.depth_range(&ds.manifest.split.train);
    config.model.depth_range = [lo, if hi > lo { hi } else { lo + 1.0 }];
}

/// Trains on the dataset in `data` into the checkpoint folder `out`, resuming from a
/// checkpoint there if its settings equal `config` (after [`fit_to_data`]).
pub fn train(
    data: &Path,
    out: &Path,
    mut config: TrainConfig,
    device: DeviceKind,
    progress: &dyn Progress,
) -> Result<TrainReport, TrainError> {
    let ds = Dataset::load_planes(data, planes_read_by(config.model.channels))?;
    fit_to_data(&mut config, &ds);
    config.validate()?;
    if config.every_pull && (ds.hard_negatives() == 0 || !config.use_hard_negatives) {
        return Err(TrainError::Config(format!(
            "training on every pull needs the dataset's hard negatives, and {} has {}; collect one with `drape collect --hard-negatives N` (1 to 3), or train without --every-pull",
            data.display(),
            if ds.hard_negatives() == 0 {
                "none".to_string()
            } else {
                "them switched off".to_string()
            }
        )));
    }
    let device = device.device()?;
    let ad = device.clone().autodiff();
    fs::create_dir_all(out).map_err(|e| TrainError::io(out, e))?;

    let resumed = out.join(files::STATE).exists();
    let mut step = 0;
    device.seed(config.seed);
    ad.seed(config.seed);
    let mut cfm = Cfm::new(&config.model, &ad);
    let mut decoder = Decoder::new(&config.model, &ad);
    let mut optim_cfm = adam(&config);
    let mut optim_dec = adam(&config);
    let mut rows = Vec::new();
    if resumed {
        step = read_json::<RunState>(&out.join(files::STATE))?.step;
        check_same(out, &config, &ds.manifest.config, step)?;
        cfm = load_module(cfm, &out.join(files::CFM))?;
        decoder = load_module(decoder, &out.join(files::DECODER))?;
        if out.join(files::OPTIM_CFM).exists() {
            optim_cfm = load_optim(optim_cfm, &out.join(files::OPTIM_CFM))?;
        }
        if out.join(files::OPTIM_DECODER).exists() {
            optim_dec = load_optim(optim_dec, &out.join(files::OPTIM_DECODER))?;
        }
        rows = read_rows(&out.join(files::METRICS))?
            .into_iter()
            .filter(|r| r.step <= step)
            .collect();
    } else {
        write_json(&out.join(files::CONFIG), &config)?;
        write_json(&out.join(files::DATASET), &ds.manifest.config)?;
    }
    let started_at = step;
    let split = &ds.manifest.split;
    let traj_len = ds.traj_len();
    let test_batches = eval_batches(
        &split.test,
        traj_len,
        config.batch_size,
        config.eval_batches,
        config.seed,
    );
    let train_batches = eval_batches(
        &split.train,
        traj_len,
        config.batch_size,
        config.eval_batches,
        config.seed ^ 1,
    );

    progress.start(config.total_steps() as u64, "steps");
    progress.advance(step as u64);
    let mut frozen = None;
    let (mut loss_sum, mut loss_n) = (0.0, 0usize);
    let mut train_time = 0.0;
    let mut contrastive_samples = 0usize;
    while step < config.total_steps() {
        let picks = draw(
            &split.train,
            traj_len,
            config.batch_size,
            &mut stream_rng(config.seed, step as u64),
        );
        let t0 = std::time::Instant::now();
        let loss = if step < config.steps {
            let (l, next) = contrastive_step(cfm, &mut optim_cfm, &ds, &picks, &config, &ad);
            cfm = next;
            contrastive_samples += picks.len();
            l
        } else {
            let enc = frozen.get_or_insert_with(|| cfm.valid());
            let (l, next) = decoder_step(
                enc,
                decoder,
                &mut optim_dec,
                &ds,
                &picks,
                &config,
                &device,
                &ad,
            );
            decoder = next;
            l
        };
        train_time += t0.elapsed().as_secs_f64();
        step += 1;
        loss_sum += loss;
        loss_n += 1;
        progress.advance(1);
        progress.message(&format!("loss {loss:.4}"));

        let last = step == config.total_steps();
        if step % config.eval_every == 0 || last || step == config.steps {
            let dec = (step > config.steps).then_some(&decoder);
            let mean = loss_sum / loss_n.max(1) as f64;
            for (name, batches) in [("train", &train_batches), ("test", &test_batches)] {
                rows.push(MetricsRow {
                    step,
                    split: name.into(),
                    train_step_loss: mean,
                    metrics: evaluate(&cfm, dec, &ds, batches, &config.model, &device),
                });
            }
            (loss_sum, loss_n) = (0.0, 0);
            write_rows(&out.join(files::METRICS), &rows)?;
        }
        if step % config.checkpoint_every == 0 || last || step == config.steps {
            save_module(&cfm, &out.join(files::CFM))?;
            save_module(&decoder, &out.join(files::DECODER))?;
            save_optim(&optim_cfm, &out.join(files::OPTIM_CFM))?;
            save_optim(&optim_dec, &out.join(files::OPTIM_DECODER))?;
            write_json(&out.join(files::STATE), &RunState { step })?;
            plot_curves(&rows, &out.join(files::PLOT))?;
        }
    }
    progress.finish();
    let dec = (step > config.steps).then_some(&decoder);
    let (test, steps) = evaluate_with_steps(&cfm, dec, &ds, &test_batches, &config.model, &device);
    LatentScale::from_distances(steps)?.save(out)?;
    Ok(TrainReport {
        config,
        started_at,
        step,
        test,
        samples_per_second: if train_time > 0.0 {
            contrastive_samples as f64 / train_time
        } else {
            0.0
        },
        train_seconds: train_time,
    })
}

/// One Adam step of the InfoNCE loss on encoder and forward model for the transitions
/// `picks` of `ds`; returns the loss before the step and the updated model.
pub fn contrastive_step(
    cfm: Cfm,
    optim: &mut ModuleOptimizer,
    ds: &Dataset,
    picks: &[Pick],
    config: &TrainConfig,
    ad: &Device,
) -> (f64, Cfm) {
    let mut b = Batch::new(ds, picks, &config.model, ad);
    if !config.use_hard_negatives {
        b.hard = None;
        b.hard_actions = None;
    }
    contrastive_step_on(cfm, optim, b, config)
}

/// [`contrastive_step`] on a batch already in tensors (on the autodiff device).
pub fn contrastive_step_on(
    cfm: Cfm,
    optim: &mut ModuleOptimizer,
    b: Batch,
    config: &TrainConfig,
) -> (f64, Cfm) {
    let n = b.obs.dims()[0];
    // One encoder pass over o_t, o_{t+1} and the hard negatives together.
    let mut frames = vec![b.obs, b.next];
    let hard_rows = b.hard.as_ref().map_or(0, |h| h.dims()[0]);
    frames.extend(b.hard);
    let z_all = cfm.encoder.forward(Tensor::cat(frames, 0));
    let k = config.model.k;
    let z = z_all.clone().slice([0..n, 0..k]);
    let z_next = z_all.clone().slice([n..2 * n, 0..k]);
    let pred = cfm.transition.forward(z.clone(), b.actions);
    let sim = config.model.similarity;
    let loss = match (hard_rows, b.hard_actions) {
        (0, _) => info_nce(pred, z, z_next, b.mask, sim),
        (_, Some(actions)) if config.every_pull => {
            // every pull from o_i, the recorded one first: [B·m, k] regrouped per negative
            let m = hard_rows / n.max(1);
            let hard = z_all
                .slice([2 * n..2 * n + hard_rows, 0..k])
                .reshape([n, m, k]);
            let from = z
                .clone()
                .unsqueeze_dim::<3>(1)
                .repeat_dim(1, m)
                .reshape([n * m, k]);
            let hard_pred = cfm.transition.forward(from, actions).reshape([n, m, k]);
            let column =
                |t: &Tensor<3>, j: usize| t.clone().slice(s![.., j..j + 1, ..]).reshape([n, k]);
            let mut preds = vec![pred];
            let mut outcomes = vec![z_next];
            for j in 0..m {
                preds.push(column(&hard_pred, j));
                outcomes.push(column(&hard, j));
            }
            info_nce_every_pull(preds, z, outcomes, b.mask, sim)
        }
        _ => {
            let hard = z_all.slice([2 * n..2 * n + hard_rows, 0..k]);
            info_nce_with_hard(pred, z, z_next, hard, b.mask, sim)
        }
    };
    let value = loss.clone().into_scalar::<f32>() as f64;
    let grads = GradientsParams::from_grads(loss.backward(), &cfm);
    (value, optim.step(config.lr, cfm, grads))
}

/// One Adam step of the decoder's reconstruction MSE on the frozen encoder `enc`.
#[allow(clippy::too_many_arguments)]
pub fn decoder_step(
    enc: &Cfm,
    decoder: Decoder,
    optim: &mut ModuleOptimizer,
    ds: &Dataset,
    picks: &[Pick],
    config: &TrainConfig,
    device: &Device,
    ad: &Device,
) -> (f64, Decoder) {
    let b = Batch::new(ds, picks, &config.model, device);
    let z = enc.encoder.forward(b.obs.clone());
    let [n, k] = z.dims();
    let z: Vec<f32> = z.into_data().try_to_vec::<f32>().unwrap_or_default();
    let z = Tensor::<2>::from_data(TensorData::new(z, [n, k]), ad);
    let target_shape = b.obs.dims();
    let target: Vec<f32> = b.obs.into_data().try_to_vec::<f32>().unwrap_or_default();
    let target = Tensor::<4>::from_data(TensorData::new(target, target_shape), ad);
    let loss = (decoder.forward(z) - target).powi_scalar(2).mean();
    let value = loss.clone().into_scalar::<f32>() as f64;
    let grads = GradientsParams::from_grads(loss.backward(), &decoder);
    (value, optim.step(config.lr, decoder, grads))
}

/// Checks that the run in `out`, checkpointed at `step`, has `config`'s settings and `data`'s
/// training data. The one setting that may differ is a larger number of contrastive steps
/// while the run is still in its contrastive phase: the run is then extended (the batches of
/// step s depend only on the seed and s, and the optimiser's state is in the checkpoint, so an
/// extended run is the longer run) and the folder's config.json records the new count.
fn check_same(
    out: &Path,
    config: &TrainConfig,
    data: &CollectConfig,
    step: usize,
) -> Result<(), TrainError> {
    let path = out.join(files::DATASET);
    let saved: CollectConfig = read_json(&path)?;
    if let Some(d) = saved.difference(data) {
        return Err(TrainError::ConfigMismatch {
            path,
            difference: format!("training data: {d}"),
        });
    }
    let path = out.join(files::CONFIG);
    let saved: TrainConfig = read_json(&path)?;
    let extended = TrainConfig {
        steps: config.steps,
        ..saved.clone()
    };
    if config.steps != saved.steps && &extended == config {
        let why = if step > saved.steps {
            Some(format!(
                "its decoder phase began after step {} and it is at step {step}: the encoder is frozen, so it cannot take more contrastive steps",
                saved.steps
            ))
        } else if config.steps < step {
            Some(format!(
                "it has taken {step} steps already, so --steps can only grow (to extend it) or stay {} (to resume it)",
                saved.steps
            ))
        } else {
            None
        };
        if let Some(why) = why {
            return Err(TrainError::ConfigMismatch {
                path,
                difference: format!(
                    "steps: {} in the folder vs {} now; {why}",
                    saved.steps, config.steps
                ),
            });
        }
        write_json(&path, config)?;
    } else if &saved != config {
        let a = serde_json::to_value(&saved).unwrap_or_default();
        let b = serde_json::to_value(config).unwrap_or_default();
        return Err(TrainError::ConfigMismatch {
            path,
            difference: first_difference(&a, &b, ""),
        });
    }
    Ok(())
}

fn first_difference(a: &serde_json::Value, b: &serde_json::Value, at: &str) -> String {
    match (a.as_object(), b.as_object()) {
        (Some(x), Some(y)) => x
            .iter()
            .find(|(k, v)| y.get(*k) != Some(*v))
            .map(|(k, v)| first_difference(v, &y[k], &format!("{at}{k}.")))
            .unwrap_or_else(|| "unknown".into()),
        _ => format!("{}: {a} in the folder vs {b} now", at.trim_end_matches('.')),
    }
}

fn write_rows(path: &Path, rows: &[MetricsRow]) -> Result<(), TrainError> {
    let mut text = String::from(CSV_HEADER);
    text.push('\n');
    for r in rows {
        text.push_str(&r.to_csv());
        text.push('\n');
    }
    let tmp = path.with_extension("csv.tmp");
    fs::write(&tmp, text).map_err(|e| TrainError::io(&tmp, e))?;
    fs::rename(&tmp, path).map_err(|e| TrainError::io(path, e))
}

/// Reads `metrics.csv` (empty if absent).
pub fn read_rows(path: &Path) -> Result<Vec<MetricsRow>, TrainError> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = fs::read_to_string(path).map_err(|e| TrainError::io(path, e))?;
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            MetricsRow::from_csv(l).ok_or_else(|| TrainError::Checkpoint {
                path: path.to_path_buf(),
                reason: format!("bad row {l:?}"),
            })
        })
        .collect()
}

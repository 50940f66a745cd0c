//! Training on a tiny dataset collected with the real rope env: the contrastive loss goes
//! down, a checkpoint reloads to bit-identical outputs, a finished run resumes instead of
//! starting over (or extends to more steps), and a foreign checkpoint folder is refused.

mod common;

use burn::tensor::{Device, Tensor};
use common::{TempDir, collect_into, tiny_config, tiny_train_config};
use drape_agents::NoProgress;
use drape_agents::dataset::Dataset;
use drape_agents::model::{Cfm, Channels, ModelConfig, TransitionKind};
use drape_agents::train::batch::{Pick, draw, stream_rng};
use drape_agents::train::checkpoint::{files, load_module, save_module};
use drape_agents::train::trainer::{contrastive_step, fit_to_data};
use drape_agents::train::{
    DeviceKind, LatentScale, TrainConfig, TrainError, TrainedModel, eval_model, train,
};

#[test]
fn contrastive_loss_decreases_on_a_tiny_dataset() {
    let dir = TempDir::new("loss");
    collect_into(&tiny_config(10, 3, 1), dir.path(), 2);
    let ds = Dataset::load(dir.path()).unwrap();
    // the residual model starts at chance (an untrained encoder maps every image to nearly
    // the same latent, and z' = z then scores every candidate alike), so it starts slower
    for (transition, need) in [
        (TransitionKind::Mlp, 0.5),
        (TransitionKind::ReparamW, 0.5),
        (TransitionKind::Residual, 0.75),
    ] {
        let mut config = tiny_train_config(Channels::Rgbd, 40);
        config.model.transition = transition;
        fit_to_data(&mut config, &ds);
        let ad = Device::flex().autodiff();
        ad.seed(0);
        let mut cfm = Cfm::new(&config.model, &ad);
        let mut optim = burn::optim::AdamConfig::new().init();
        let picks: Vec<Pick> = draw(&ds.manifest.split.train, 3, 8, &mut stream_rng(0, 0));
        let mut losses = Vec::new();
        for _ in 0..40 {
            let (loss, next) = contrastive_step(cfm, &mut optim, &ds, &picks, &config, &ad);
            cfm = next;
            losses.push(loss);
        }
        let first = losses[..3].iter().sum::<f64>() / 3.0;
        let last = losses[37..].iter().sum::<f64>() / 3.0;
        assert!(
            losses.iter().all(|l| l.is_finite()),
            "{transition:?}: {losses:?}"
        );
        assert!(
            last < need * first,
            "{transition:?}: loss {first:.3} -> {last:.3} ({losses:?})"
        );
    }
}

#[test]
fn training_uses_hard_negatives_when_the_dataset_has_them() {
    let dir = TempDir::new("hard");
    let data = drape_agents::dataset::CollectConfig {
        hard_negatives: 2,
        ..tiny_config(10, 3, 1)
    };
    collect_into(&data, dir.path(), 2);
    let ds = Dataset::load(dir.path()).unwrap();
    let mut config = tiny_train_config(Channels::Rgbd, 40);
    fit_to_data(&mut config, &ds);
    let ad = Device::flex().autodiff();
    ad.seed(0);
    let picks: Vec<Pick> = draw(&ds.manifest.split.train, 3, 8, &mut stream_rng(0, 0));
    let batch = drape_agents::train::batch::Batch::new(&ds, &picks, &config.model, &ad);
    assert_eq!(
        batch.hard.as_ref().map(|h| h.dims()[0]),
        Some(16),
        "2 per transition"
    );
    assert_eq!(
        batch.hard_actions.as_ref().map(|a| a.dims()),
        Some([16, 6]),
        "the hard negatives' actions, in their order"
    );
    for every_pull in [false, true] {
        config.every_pull = every_pull;
        ad.seed(0);
        let mut cfm = Cfm::new(&config.model, &ad);
        let mut optim = burn::optim::AdamConfig::new().init();
        let mut losses = Vec::new();
        for _ in 0..40 {
            let (loss, next) = contrastive_step(cfm, &mut optim, &ds, &picks, &config, &ad);
            cfm = next;
            losses.push(loss);
        }
        // 7 other transitions, 2 other outcomes from the same state and the positive: chance
        // is ln(10), not ln(8), for the recorded pull and (every_pull) for each hard negative
        assert!(
            (losses[0] - 10f64.ln()).abs() < 0.1,
            "every_pull {every_pull}: {losses:?}"
        );
        assert!(
            losses[37..].iter().sum::<f64>() / 3.0 < 0.6 * losses[0],
            "every_pull {every_pull}: {losses:?}"
        );
    }
}

#[test]
fn training_on_every_pull_without_hard_negatives_is_refused_with_the_fix() {
    let dir = TempDir::new("every-pull");
    collect_into(&tiny_config(10, 3, 1), dir.path(), 2);
    let mut config = tiny_train_config(Channels::Rgbd, 2);
    config.every_pull = true;
    let out = TempDir::new("every-pull-out");
    let err = train(dir.path(), out.path(), config, DeviceKind::Cpu, &NoProgress).unwrap_err();
    assert!(matches!(err, TrainError::Config(_)), "{err:?}");
    let text = err.to_string();
    assert!(
        text.contains("none") && text.contains("--hard-negatives") && text.contains("--every-pull"),
        "{text}"
    );
}

#[test]
fn saved_weights_reload_to_bit_identical_outputs() {
    let dir = TempDir::new("roundtrip");
    let device = Device::flex();
    device.seed(5);
    let mut config = ModelConfig::new(16, Channels::Rgb);
    config.width = 0.25;
    config.transition = TransitionKind::ReparamW;
    let cfm = Cfm::new(&config, &device);
    let path = dir.path().join("cfm.bpk");
    save_module(&cfm, &path).unwrap();
    device.seed(6);
    let reloaded = load_module(Cfm::new(&config, &device), &path).unwrap();
    let probe = Probe::new(3, 64, &device);
    let out = |m: &Cfm| probe.outputs(m);
    assert_eq!(out(&cfm), out(&reloaded));
    device.seed(6);
    let fresh = Cfm::new(&config, &device);
    assert_ne!(
        out(&cfm),
        out(&fresh),
        "a different init gives different outputs"
    );
}

#[test]
fn train_writes_a_checkpoint_that_evaluates_and_resumes() {
    let data = TempDir::new("train-data");
    collect_into(&tiny_config(8, 2, 2), data.path(), 2);
    let out = TempDir::new("train-out");
    let config = tiny_train_config(Channels::Depth, 6);
    let report = train(
        data.path(),
        out.path(),
        config.clone(),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!((report.started_at, report.step), (0, 9));
    assert!(report.test.recon_mse.is_some_and(f64::is_finite));
    for f in [
        files::CONFIG,
        files::DATASET,
        files::STATE,
        files::CFM,
        files::DECODER,
        files::METRICS,
        files::PLOT,
    ] {
        assert!(out.path().join(f).exists(), "{f} written");
    }
    let scale = LatentScale::load(out.path())
        .unwrap()
        .expect("latent_scale.json written at the end of the run");
    assert!(scale.transitions > 0, "{scale:?}");
    assert!(
        0.0 < scale.step_sq_p10
            && scale.step_sq_p10 <= scale.step_sq_p50
            && scale.step_sq_p50 <= scale.step_sq_p90
            && scale.step_sq_p90.is_finite(),
        "one action moves the latent: {scale:?}"
    );
    let csv = std::fs::read_to_string(out.path().join(files::METRICS)).unwrap();
    assert!(csv.lines().count() >= 5, "{csv}");
    let png = image::open(out.path().join(files::PLOT)).unwrap();
    assert_eq!((png.width(), png.height()), (960, 720));

    let model = TrainedModel::load(out.path(), &Device::flex()).unwrap();
    assert_eq!(model.step, 9);
    let eval = eval_model(out.path(), data.path(), 8, 2, DeviceKind::Cpu).unwrap();
    // batches of at most 8 transitions from distinct held-out trajectories: chance 1/batch,
    // top-1 a whole number of hits out of the transitions
    assert!(
        eval.batch_size >= 2 && eval.batch_size <= 8,
        "{}",
        eval.batch_size
    );
    assert_eq!(eval.transitions % eval.batch_size, 0);
    assert_eq!(eval.metrics.chance, 1.0 / eval.batch_size as f64);
    let n = eval.transitions as f64;
    let hits = eval.metrics.top1 * n;
    assert!(
        (0.0..=n).contains(&hits) && (hits - hits.round()).abs() < 1e-9,
        "{:?}",
        eval.metrics
    );
    assert!(eval.metrics.contrastive_loss.is_finite() && eval.metrics.contrastive_loss > 0.0);
    assert!(
        eval.metrics
            .pred_mse
            .is_some_and(|m| m.is_finite() && m > 0.0)
    );
    // evaluation is deterministic: the same checkpoint and data give the same numbers
    let twice = eval_model(out.path(), data.path(), 8, 2, DeviceKind::Cpu).unwrap();
    assert_eq!(twice.metrics, eval.metrics);

    let again = train(
        data.path(),
        out.path(),
        config.clone(),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!((again.started_at, again.step), (9, 9));

    // past its contrastive phase a run cannot get more contrastive steps: its encoder is frozen
    let mut longer = config.clone();
    longer.steps += 2;
    let err = train(
        data.path(),
        out.path(),
        longer,
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap_err();
    assert!(
        matches!(err, TrainError::ConfigMismatch { .. })
            && err.to_string().contains("decoder phase began"),
        "{err}"
    );

    let mut other = config;
    other.model.k = 4;
    let err = train(data.path(), out.path(), other, DeviceKind::Cpu, &NoProgress).unwrap_err();
    assert!(matches!(err, TrainError::ConfigMismatch { .. }), "{err}");
    assert!(err.to_string().contains("model.k"), "{err}");

    // A folder without `decoder.bpk` (as some shipped models are) still loads and evaluates,
    // with the same retrieval numbers and no decoder metrics.
    assert!(model.decoder.is_some() && model.trained_decoder().is_some());
    std::fs::remove_file(out.path().join(files::DECODER)).unwrap();
    let model = TrainedModel::load(out.path(), &Device::flex()).unwrap();
    assert!(model.decoder.is_none() && model.trained_decoder().is_none());
    let no_dec = eval_model(out.path(), data.path(), 8, 2, DeviceKind::Cpu).unwrap();
    assert_eq!(no_dec.metrics.top1, eval.metrics.top1);
    assert_eq!(
        no_dec.metrics.contrastive_loss,
        eval.metrics.contrastive_loss
    );
    assert!(no_dec.metrics.recon_mse.is_none() && no_dec.metrics.pred_mse.is_none());
}

#[test]
fn a_run_extended_to_more_steps_is_the_longer_run() {
    let data = TempDir::new("extend-data");
    collect_into(&tiny_config(8, 2, 2), data.path(), 2);
    let mut short = tiny_train_config(Channels::Depth, 4);
    short.decoder_steps = 0;
    let long = TrainConfig {
        steps: 7,
        ..short.clone()
    };
    let extended = TempDir::new("extend-out");
    let first = train(
        data.path(),
        extended.path(),
        short,
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!((first.started_at, first.step), (0, 4));
    // the same outputs to the bit (the files differ: burn gives each parameter a random id)
    let device = Device::flex();
    device.seed(3);
    let probe = Probe::new(long.model.channels.count(), long.model.image_size, &device);
    let outputs =
        |dir: &TempDir| probe.outputs(&TrainedModel::load(dir.path(), &device).unwrap().cfm);
    let after_four = outputs(&extended);
    let more = train(
        data.path(),
        extended.path(),
        long.clone(),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!((more.started_at, more.step), (4, 7));
    let fresh = TempDir::new("extend-fresh");
    train(
        data.path(),
        fresh.path(),
        long.clone(),
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap();
    assert_eq!(
        outputs(&extended),
        outputs(&fresh),
        "4 + 3 steps give the model of 7"
    );
    assert_ne!(outputs(&extended), after_four, "the 3 extra steps trained");
    // the folder now records the longer run, so repeating its flags resumes it
    let saved: TrainConfig = serde_json::from_str(
        &std::fs::read_to_string(extended.path().join(files::CONFIG)).unwrap(),
    )
    .unwrap();
    assert_eq!(saved.steps, 7);
    // fewer steps than the checkpoint has already taken are refused, naming both counts
    let fewer = TrainConfig { steps: 5, ..long };
    let err = train(
        data.path(),
        extended.path(),
        fewer,
        DeviceKind::Cpu,
        &NoProgress,
    )
    .unwrap_err();
    assert!(
        err.to_string().contains("7 in the folder vs 5 now"),
        "{err}"
    );
}

/// Three random images and actions, and a model's latents and predictions on them as bits.
struct Probe {
    x: Tensor<4>,
    u: Tensor<2>,
}

impl Probe {
    fn new(channels: usize, size: usize, device: &Device) -> Self {
        let uniform = burn::tensor::Distribution::Uniform(-1.0, 1.0);
        Self {
            x: Tensor::<4>::random([3, channels, size, size], uniform, device),
            u: Tensor::<2>::random([3, 6], uniform, device),
        }
    }

    fn outputs(&self, m: &Cfm) -> Vec<u32> {
        let z = m.encoder.forward(self.x.clone());
        let p = m.transition.forward(z.clone(), self.u.clone());
        let v: Vec<f32> = Tensor::cat(vec![z, p], 1)
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        v.into_iter().map(f32::to_bits).collect()
    }
}

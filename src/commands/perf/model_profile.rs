//! `drape perf model --profile`: where a training step's time goes — the step's phases
//! (encoder forward over both frames, forward model and InfoNCE; backward; the Adam step) and,
//! per layer of the encoder, the forward and the forward + backward time at the step's shapes
//! with the floating-point work done, so a slow kernel shows as a low GFLOP/s.

use std::time::Instant;

use drape_agents::burn::module::Module;
use drape_agents::burn::optim::GradientsParams;
use drape_agents::burn::tensor::{Device, Distribution, Tensor};
use drape_agents::model::Cfm;
use drape_agents::model::loss::info_nce;
use drape_agents::train::TrainConfig;
use drape_agents::train::batch::Batch;
use drape_agents::train::trainer::adam;
use serde_json::{Value, json};

/// Median seconds of `f` over `runs` runs after one warm-up run.
fn median_s(runs: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut t: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// The phases of `runs` training steps, each timed on its own (a sync ends each: the loss's
/// value, the gradients' norms, the updated weights).
fn phases(config: &TrainConfig, batch: &dyn Fn() -> Batch, ad: &Device, runs: usize) -> Value {
    let mut cfm = Cfm::new(&config.model, ad);
    let mut optim = adam(config);
    let (mut fwd, mut bwd, mut opt) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..=runs {
        let b = batch();
        let n = b.obs.dims()[0];
        let k = config.model.k;
        let t0 = Instant::now();
        let z_all = cfm.encoder.forward(Tensor::cat(vec![b.obs, b.next], 0));
        let z = z_all.clone().slice([0..n, 0..k]);
        let z_next = z_all.slice([n..2 * n, 0..k]);
        let pred = cfm.transition.forward(z.clone(), b.actions);
        let loss = info_nce(pred, z, z_next, b.mask, config.model.similarity);
        let _ = loss.clone().into_scalar::<f32>();
        let t1 = Instant::now();
        let grads = GradientsParams::from_grads(loss.backward(), &cfm);
        let t2 = Instant::now();
        cfm = optim.step(config.lr, cfm, grads);
        // a weight read back, so the step has run
        let _ = cfm.encoder.head.weight.val().into_data();
        let t3 = Instant::now();
        if i > 0 {
            fwd.push((t1 - t0).as_secs_f64());
            bwd.push((t2 - t1).as_secs_f64());
            opt.push((t3 - t2).as_secs_f64());
        }
    }
    let med = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (f, b, o) = (med(&mut fwd), med(&mut bwd), med(&mut opt));
    json!({"forward_s": f, "backward_s": b, "optimizer_s": o, "step_s": f + b + o})
}

/// Forward and forward + backward of each encoder layer at the step's shapes (both frames of
/// every transition: 2 × batch images), with the layer's multiply-adds.
fn layers(config: &TrainConfig, rows: usize, device: &Device, ad: &Device, runs: usize) -> Value {
    let cfm = Cfm::new(&config.model, ad);
    let enc = cfm.encoder;
    let (c, s) = (config.model.channels.count(), config.model.image_size);
    let mut x_shape = [rows, c, s, s];
    let mut out = Vec::new();
    for (i, conv) in enc.convs.iter().enumerate() {
        let x_ad = Tensor::<4>::random(x_shape, Distribution::Uniform(-1.0, 1.0), ad);
        let y = conv.forward(x_ad.clone());
        let [_, c_out, h, w] = y.dims();
        let [k_out, k_in, kh, kw] = conv.weight.val().dims();
        debug_assert_eq!((k_out, k_in), (c_out, x_shape[1]));
        let macs = (rows * c_out * h * w * k_in * kh * kw) as f64;
        let valid = conv.valid();
        let x = Tensor::<4>::random(x_shape, Distribution::Uniform(-1.0, 1.0), device);
        let forward = median_s(runs, || {
            let _ = valid.forward(x.clone()).into_data();
        });
        // as in the step: the images need no gradient, every later layer's input does
        let forward_backward = median_s(runs, || {
            let x = if i == 0 {
                x_ad.clone()
            } else {
                x_ad.clone().require_grad()
            };
            let _ = conv.forward(x).sum().backward();
        });
        out.push(json!({
            "layer": format!("conv{}", i + 1),
            "input": x_shape,
            "output": [rows, c_out, h, w],
            "gflop": 2.0 * macs / 1e9,
            "forward_s": forward,
            "forward_backward_s": forward_backward,
            "forward_gflops": 2.0 * macs / 1e9 / forward,
            "forward_backward_gflops": 3.0 * 2.0 * macs / 1e9 / forward_backward,
        }));
        x_shape = [rows, c_out, h, w];
    }
    Value::Array(out)
}

/// The profile of one configuration: phases and layers, printed as tables and returned.
pub fn profile(
    config: &TrainConfig,
    batch: &dyn Fn() -> Batch,
    device: &Device,
    ad: &Device,
    runs: usize,
) -> Value {
    let p = phases(config, batch, ad, runs);
    let rows = 2 * config.batch_size;
    let l = layers(config, rows, device, ad, runs);
    let step = p["step_s"].as_f64().unwrap_or(f64::NAN);
    println!(
        "\ntraining step at batch {} ({} images through the encoder), median of {runs}:",
        config.batch_size, rows
    );
    println!("{:<34}{:>10}{:>9}", "phase", "ms", "share");
    for (name, key) in [
        ("forward (encoder, f, InfoNCE)", "forward_s"),
        ("backward", "backward_s"),
        ("optimizer (Adam, clipping)", "optimizer_s"),
    ] {
        let s = p[key].as_f64().unwrap_or(f64::NAN);
        println!("{name:<34}{:>10.1}{:>8.0} %", s * 1e3, 100.0 * s / step);
    }
    println!(
        "\n{:<8}{:>22}{:>9}{:>11}{:>10}{:>14}{:>10}",
        "layer", "input", "GFLOP", "fwd ms", "GFLOP/s", "fwd+bwd ms", "GFLOP/s"
    );
    for r in l.as_array().into_iter().flatten() {
        let shape: Vec<String> = r["input"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|v| v.to_string())
            .collect();
        println!(
            "{:<8}{:>22}{:>9.2}{:>11.1}{:>10.1}{:>14.1}{:>10.1}",
            r["layer"].as_str().unwrap_or(""),
            shape.join("×"),
            r["gflop"].as_f64().unwrap_or(0.0),
            r["forward_s"].as_f64().unwrap_or(0.0) * 1e3,
            r["forward_gflops"].as_f64().unwrap_or(0.0),
            r["forward_backward_s"].as_f64().unwrap_or(0.0) * 1e3,
            r["forward_backward_gflops"].as_f64().unwrap_or(0.0),
        );
    }
    println!(
        "(forward + backward counts 3× the forward's work: one product forward, two backward; conv1 needs no input gradient, so its work is 2×: its GFLOP/s there is understated by a third)"
    );
    json!({"phases": p, "layers": l})
}

//! Every CPU backend this build has — burn's flex always, libtorch and ndarray when the crate
//! features `libtorch` / `ndarray` are on (`cargo test -p drape-agents --features
//! libtorch,ndarray --test backends`, after `bash scripts/setup.sh --torch --openblas`) — loads
//! every shipped model unchanged and encodes as flex does, differentiates the encoder's layer (a
//! convolution and leaky ReLU, whose backward the patched burn crates replace: vendor/README.md)
//! as its definition says, and trains deterministically for a fixed seed; and flex computes each
//! convolution output in the rounding order of its GEMM, which its faster forward keeps.

mod common;

use burn::tensor::activation::leaky_relu;
use burn::tensor::module::conv2d;
use burn::tensor::ops::ConvOptions;
use burn::tensor::{Tensor, TensorData};
use common::{TempDir, collect_into, shipped_models, tiny_config, tiny_train_config};
use drape_agents::NoProgress;
use drape_agents::model::Channels;
use drape_agents::train::{DeviceKind, TrainedModel, train};
use rand::{Rng, SeedableRng};

/// The CPU devices of this build (CUDA needs a GPU, which CI does not have).
fn cpu_backends() -> Vec<DeviceKind> {
    DeviceKind::built()
        .into_iter()
        .filter(|k| *k != DeviceKind::Cuda)
        .collect()
}

/// The latents of `n` fixed pseudo-random images in [-1, 1] through `model`'s encoder.
fn encode(model: &TrainedModel, kind: DeviceKind, n: usize) -> Vec<f32> {
    let m = &model.config.model;
    let (c, s) = (m.channels.count(), m.image_size);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let pixels: Vec<f32> = (0..n * c * s * s)
        .map(|_| rng.random_range(-1.0f32..1.0))
        .collect();
    let device = kind.device().unwrap();
    let x = Tensor::<4>::from_data(TensorData::new(pixels, [n, c, s, s]), &device);
    model
        .cfm
        .encoder
        .forward(x)
        .into_data()
        .try_to_vec::<f32>()
        .unwrap()
}

#[test]
fn every_backend_loads_the_shipped_models_and_encodes_as_flex_does() {
    let models = shipped_models();
    assert!(models.len() >= 2, "{models:?}");
    for dir in &models {
        let on_flex = TrainedModel::load(dir, &DeviceKind::Cpu.device().unwrap()).unwrap();
        let reference = encode(&on_flex, DeviceKind::Cpu, 4);
        assert!(reference.iter().all(|v| v.is_finite()), "{}", dir.display());
        let scale = reference.iter().fold(1.0f32, |m, v| m.max(v.abs()));
        for kind in cpu_backends() {
            let model = TrainedModel::load(dir, &kind.device().unwrap()).unwrap();
            assert_eq!(model.step, on_flex.step);
            let z = encode(&model, kind, 4);
            assert_eq!(z.len(), reference.len());
            // float sums in another order (other kernels): equal to ~1e-6 of the latent scale
            let worst = z
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            eprintln!(
                "{} on {kind}: worst latent difference to flex {worst:.2e} (scale {scale:.2})",
                dir.display()
            );
            assert!(
                worst <= 1e-4 * scale,
                "{} on {kind}: latents differ from flex's by {worst} (scale {scale})",
                dir.display()
            );
            assert_eq!(z, encode(&model, kind, 4), "{kind} encodes twice alike");
        }
    }
}

#[test]
fn training_on_each_backend_is_deterministic_for_a_seed() {
    let data = TempDir::new("backends-data");
    collect_into(&tiny_config(8, 2, 2), data.path(), 2);
    for kind in cpu_backends() {
        let runs: Vec<Vec<f32>> = (0..2)
            .map(|run| {
                let out = TempDir::new(&format!("backends-{kind}-{run}"));
                let config = tiny_train_config(Channels::Depth, 6);
                train(data.path(), out.path(), config, kind, &NoProgress).unwrap();
                let model = TrainedModel::load(out.path(), &kind.device().unwrap()).unwrap();
                encode(&model, kind, 2)
            })
            .collect();
        assert_eq!(
            runs[0], runs[1],
            "{kind}: the same seed trains to the same weights"
        );
    }
}

/// The encoder's layer, `sum(leaky_relu(conv2d(x, w, b), 0.2) * g)`, on fixed pseudo-random `x`
/// (N×C×S×S), `w` (O×C×kh×kw), `b` (O) and `g`.
struct Layer {
    /// `x`'s shape.
    dims: [usize; 4],
    /// `w`'s shape.
    w_dims: [usize; 4],
    x: Vec<f32>,
    w: Vec<f32>,
    b: Vec<f32>,
    g: Vec<f32>,
    options: ConvOptions<2>,
    out: [usize; 2],
}

/// Eleven 9×9 images: more than flex's backward puts into one GEMM (four of these at stride 1)
/// and than the parts it splits the weight gradient's batch sum into (eight), so that both
/// splits are exercised (vendor/burn-flex/src/ops/conv2d_backward.rs).
const X: [usize; 4] = [11, 3, 9, 9];
/// Images large enough (16×16 outputs at stride 1) that flex's backward takes one per GEMM.
const X_LARGE: [usize; 4] = [11, 3, 17, 17];
const W: [usize; 4] = [4, 3, 4, 4];
/// Channels in multiples of eight, as the encoder's are from its second layer on: flex's
/// backward reads these from padded images (conv2d_backward/direct.rs), the input gradient one
/// phase of the stride at a time; 24 output channels are one block of three 8-lane vectors
/// (on AVX-512 a 16-lane register and an 8-lane one; on AVX2 a block of two and one of one).
const X_WIDE: [usize; 4] = [11, 16, 9, 9];
const W_WIDE: [usize; 4] = [24, 16, 4, 4];
const W_WIDE_3: [usize; 4] = [8, 16, 3, 3];
const W_WIDE_2: [usize; 4] = [8, 16, 2, 2];
/// Long enough sums (256 output positions, 256 input-gradient depths) to take the block more
/// than one pass.
const X_WIDE_LARGE: [usize; 4] = [2, 16, 17, 17];
const W_WIDE_16: [usize; 4] = [16, 16, 4, 4];
/// A block of five 8-lane vectors (on AVX-512 two 16-lane registers and an 8-lane one): 40
/// output channels for the weight gradient; four for the input gradient's 32 input channels.
const X_WIDE_32: [usize; 4] = [3, 32, 9, 9];
const W_WIDE_40: [usize; 4] = [40, 32, 3, 3];
/// A full block of 64 columns and one more of 8, in both gradients: 72 output channels for the
/// weight gradient, 72 input channels for the input gradient.
const X_WIDE_72: [usize; 4] = [2, 72, 9, 9];
const W_WIDE_72: [usize; 4] = [72, 72, 3, 3];
const SLOPE: f64 = 0.2;

impl Layer {
    fn new(dims: [usize; 4], w_dims: [usize; 4], options: ConvOptions<2>) -> Layer {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut values =
            |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-1.0f32..1.0)).collect() };
        let out = [0, 1].map(|d| {
            let (begin, end) = options.padding[d];
            (dims[2 + d] + begin + end - options.dilation[d] * (w_dims[2 + d] - 1) - 1)
                / options.stride[d]
                + 1
        });
        let (x, w) = (
            values(dims.iter().product()),
            values(w_dims.iter().product()),
        );
        let b = values(w_dims[0]);
        let g = values(dims[0] * w_dims[0] * out[0] * out[1]);
        Layer {
            dims,
            w_dims,
            x,
            w,
            b,
            g,
            options,
            out,
        }
    }

    /// The gradients with respect to `x`, `w` and `b` on `kind`.
    fn gradients(&self, kind: DeviceKind) -> [Vec<f32>; 3] {
        let device = kind.device().unwrap().autodiff();
        let tensor = |v: &[f32], dims: [usize; 4]| {
            Tensor::<4>::from_data(TensorData::new(v.to_vec(), dims), &device)
        };
        let x = tensor(&self.x, self.dims).require_grad();
        let w = tensor(&self.w, self.w_dims).require_grad();
        let b = Tensor::<1>::from_data(TensorData::new(self.b.clone(), [self.w_dims[0]]), &device)
            .require_grad();
        let y = leaky_relu(
            conv2d(x.clone(), w.clone(), Some(b.clone()), self.options.clone()),
            SLOPE,
        );
        let g = tensor(
            &self.g,
            [self.dims[0], self.w_dims[0], self.out[0], self.out[1]],
        );
        let grads = (y * g).sum().backward();
        let read = |t: burn::tensor::TensorData| t.try_to_vec::<f32>().unwrap();
        [
            read(x.grad(&grads).unwrap().into_data()),
            read(w.grad(&grads).unwrap().into_data()),
            read(b.grad(&grads).unwrap().into_data()),
        ]
    }

    /// The same gradients from the definitions, in f64 loops: the reference no backend shares.
    fn reference_gradients(&self) -> [Vec<f32>; 3] {
        let (o, s, d) = (&self.options, self.options.stride, self.options.dilation);
        let (dims, w_dims) = (self.dims, self.w_dims);
        let xi = |b: usize, c: usize, h: usize, v: usize| {
            ((b * dims[1] + c) * dims[2] + h) * dims[3] + v
        };
        let wi = |k: usize, c: usize, i: usize, j: usize| {
            ((k * w_dims[1] + c) * w_dims[2] + i) * w_dims[3] + j
        };
        // every (input index, weight index, output index) product of the convolution
        let mut taps = Vec::new();
        for (b, k, p, q) in index_grid(dims[0], w_dims[0], self.out[0], self.out[1]) {
            let out = ((b * w_dims[0] + k) * self.out[0] + p) * self.out[1] + q;
            for (_, c, i, j) in index_grid(1, w_dims[1], w_dims[2], w_dims[3]) {
                let h = (p * s[0] + i * d[0]) as isize - o.padding[0].0 as isize;
                let v = (q * s[1] + j * d[1]) as isize - o.padding[1].0 as isize;
                if h >= 0 && v >= 0 && (h as usize) < dims[2] && (v as usize) < dims[3] {
                    taps.push((xi(b, c, h as usize, v as usize), wi(k, c, i, j), out));
                }
            }
        }
        let per_channel = self.out[0] * self.out[1];
        let channel = |out: usize| (out / per_channel) % w_dims[0];
        let mut y: Vec<f64> = (0..self.g.len())
            .map(|out| f64::from(self.b[channel(out)]))
            .collect();
        for &(a, b, out) in &taps {
            y[out] += f64::from(self.x[a]) * f64::from(self.w[b]);
        }
        let dy: Vec<f64> = y
            .iter()
            .zip(&self.g)
            .map(|(y, g)| f64::from(*g) * if *y < 0.0 { SLOPE } else { 1.0 })
            .collect();
        let (mut dx, mut dw) = (vec![0.0f64; self.x.len()], vec![0.0f64; self.w.len()]);
        for &(a, b, out) in &taps {
            dx[a] += dy[out] * f64::from(self.w[b]);
            dw[b] += dy[out] * f64::from(self.x[a]);
        }
        let mut db = vec![0.0f64; w_dims[0]];
        for (out, dy) in dy.iter().enumerate() {
            db[channel(out)] += dy;
        }
        let f32s = |v: Vec<f64>| v.into_iter().map(|v| v as f32).collect();
        [f32s(dx), f32s(dw), f32s(db)]
    }
}

/// Every (a, b, c, d) below the bounds, in row-major order.
fn index_grid(
    a: usize,
    b: usize,
    c: usize,
    d: usize,
) -> impl Iterator<Item = (usize, usize, usize, usize)> {
    (0..a).flat_map(move |i| {
        (0..b).flat_map(move |j| (0..c).flat_map(move |k| (0..d).map(move |l| (i, j, k, l))))
    })
}

#[test]
fn every_backend_differentiates_the_encoder_layer_as_its_definition_says() {
    // the encoder's shapes (stride 1 and 2, padding 1; stride 1 on small and on large images),
    // no padding (6×6 outputs: not a multiple of eight positions), and asymmetric padding with
    // dilation; then channels in multiples of eight at the encoder's kernels and strides, a
    // stride of 2 with a 3×3 kernel (phases of two and of one tap), a 2×2 kernel at strides 3×2
    // without padding (rows no tap reaches), and asymmetric padding
    let cases = [
        (X, W, ConvOptions::new([1, 1], [1, 1], [1, 1], 1)),
        (X_LARGE, W, ConvOptions::new([1, 1], [1, 1], [1, 1], 1)),
        (X, W, ConvOptions::new([1, 1], [0, 0], [1, 1], 1)),
        (X, W, ConvOptions::new([2, 2], [1, 1], [1, 1], 1)),
        (
            X,
            W,
            ConvOptions::new_with_padding([2, 1], [(0, 2), (1, 0)], [1, 2], 1),
        ),
        (X_WIDE, W_WIDE, ConvOptions::new([2, 2], [1, 1], [1, 1], 1)),
        (
            X_WIDE_LARGE,
            W_WIDE_16,
            ConvOptions::new([1, 1], [1, 1], [1, 1], 1),
        ),
        (
            X_WIDE,
            W_WIDE_3,
            ConvOptions::new([1, 1], [1, 1], [1, 1], 1),
        ),
        (
            X_WIDE,
            W_WIDE_3,
            ConvOptions::new([2, 2], [1, 1], [1, 1], 1),
        ),
        (
            X_WIDE,
            W_WIDE_2,
            ConvOptions::new([3, 2], [0, 0], [1, 1], 1),
        ),
        (
            X_WIDE,
            W_WIDE,
            ConvOptions::new_with_padding([2, 1], [(0, 2), (1, 0)], [1, 1], 1),
        ),
        (
            X_WIDE_32,
            W_WIDE_40,
            ConvOptions::new([2, 2], [1, 1], [1, 1], 1),
        ),
        (
            X_WIDE_72,
            W_WIDE_72,
            ConvOptions::new([1, 1], [1, 1], [1, 1], 1),
        ),
    ];
    for (dims, w_dims, options) in cases {
        let layer = Layer::new(dims, w_dims, options.clone());
        let reference = layer.reference_gradients();
        for kind in cpu_backends() {
            let got = layer.gradients(kind);
            for (what, got, want) in [
                ("input", &got[0], &reference[0]),
                ("weight", &got[1], &reference[1]),
                ("bias", &got[2], &reference[2]),
            ] {
                assert_eq!(
                    got.len(),
                    want.len(),
                    "{kind} {dims:?} {options:?}: {what} gradient shape"
                );
                let worst = got
                    .iter()
                    .zip(want)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0f32, f32::max);
                // f32 sums of a few thousand terms: relative to the largest value
                let scale = want.iter().fold(1.0f32, |m, v| m.max(v.abs()));
                assert!(
                    worst <= 1e-5 * scale.max(10.0),
                    "{kind} {dims:?} {options:?}: the {what} gradient differs from its definition by {worst}"
                );
            }
        }
    }
}

/// One convolution `x ⊛ w + b` with the given stride, padding and dilation (the same on both
/// sides), as flex computes it (on the device without autodiff, as planning runs it).
fn flex_conv2d(
    x: &[f32],
    x_dims: [usize; 4],
    w: &[f32],
    w_dims: [usize; 4],
    b: &[f32],
    options: ConvOptions<2>,
) -> Vec<f32> {
    let device = DeviceKind::Cpu.device().unwrap();
    let tensor = |v: &[f32], dims: [usize; 4]| {
        Tensor::<4>::from_data(TensorData::new(v.to_vec(), dims), &device)
    };
    let bias = Tensor::<1>::from_data(TensorData::new(b.to_vec(), [b.len()]), &device);
    conv2d(tensor(x, x_dims), tensor(w, w_dims), Some(bias), options)
        .into_data()
        .try_to_vec::<f32>()
        .unwrap()
}

/// The same convolution as the arithmetic of flex's im2col + GEMM path: per image, one GEMM per
/// tile of 512 output positions, which gemm (with FMA) computes as one chain
/// `acc ← fma(w, x, acc)` from zero per output and depth block, over (kernel row, kernel column,
/// channel) in order, the padding's zeros included, the blocks' sums added in order; then flex
/// adds the bias.
fn fma_chain_conv2d(
    x: &[f32],
    [n, c, h, v]: [usize; 4],
    w: &[f32],
    [o, _, kh, kw]: [usize; 4],
    b: &[f32],
    options: &ConvOptions<2>,
) -> Vec<f32> {
    let (s, d, p) = (
        options.stride,
        options.dilation,
        [options.padding[0].0, options.padding[1].0],
    );
    let out = [0, 1].map(|a| ([h, v][a] + 2 * p[a] - d[a] * ([kh, kw][a] - 1) - 1) / s[a] + 1);
    let (positions, depth) = (out[0] * out[1], c * kh * kw);
    // gemm multiplies each tile's product transposed (positions × channels) and sizes its depth
    // blocks from its f32 FMA kernel (16 × 6) and the cache, or 512 for small products
    let block = |tile: usize| {
        if tile <= 64 && o <= 64 {
            depth.min(512)
        } else {
            gemm_common::cache::kernel_params(tile, o, depth, 16, 6, 4).kc
        }
    };
    let mut y = Vec::with_capacity(n * o * positions);
    for (image, k, r, q) in index_grid(n, o, out[0], out[1]) {
        let tile_start = (r * out[1] + q) / 512 * 512;
        let block = block((positions - tile_start).min(512));
        let (mut sum, mut acc) = (0.0f32, 0.0f32);
        for (at, (_, i, j, ch)) in index_grid(1, kh, kw, c).enumerate() {
            let row = (r * s[0] + i * d[0]) as isize - p[0] as isize;
            let col = (q * s[1] + j * d[1]) as isize - p[1] as isize;
            let inside = row >= 0 && col >= 0 && (row as usize) < h && (col as usize) < v;
            let xv = if inside {
                x[((image * c + ch) * h + row as usize) * v + col as usize]
            } else {
                0.0
            };
            acc = w[((k * c + ch) * kh + i) * kw + j].mul_add(xv, acc);
            if (at + 1) % block == 0 || at + 1 == depth {
                sum = if at < block { acc } else { sum + acc };
                acc = 0.0;
            }
        }
        y.push(sum + b[k]);
    }
    y
}

#[test]
fn flex_convolves_as_its_gemm_rounds_so_faster_convolutions_keep_every_plan() {
    // The benchmark's records are bit for bit reproducible; a convolution that summed in
    // another order would change every plan. gemm runs one FMA chain per output only on CPUs
    // with FMA.
    #[cfg(target_arch = "x86_64")]
    let fma = std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    let fma = false;
    if !fma {
        eprintln!("skipped: this CPU has no FMA, so flex's GEMM rounds each product on its own");
        return;
    }
    let same = |p: usize| ConvOptions::new([1, 1], [p, p], [1, 1], 1);
    let stride2 = ConvOptions::new([2, 2], [1, 1], [1, 1], 1);
    // the encoder's six convolutions at the `cpu` preset's width (3 channels, width 0.5; depths
    // 27 to 2,048), all six at full width (4 channels; depths 36 to 4,096), one in two
    // depth blocks, and an odd one: channels not a multiple of 16, rows and columns strided and
    // dilated differently, outputs not a multiple of 6
    let cases = [
        ([2, 3, 64, 64], [32, 3, 3, 3], same(1)),
        ([2, 32, 64, 64], [32, 32, 4, 4], stride2.clone()),
        ([2, 32, 32, 32], [32, 32, 3, 3], same(1)),
        ([2, 32, 32, 32], [64, 32, 4, 4], stride2.clone()),
        ([2, 64, 16, 16], [128, 64, 4, 4], stride2.clone()),
        ([2, 128, 8, 8], [128, 128, 4, 4], stride2.clone()),
        ([1, 4, 64, 64], [64, 4, 3, 3], same(1)),
        ([1, 64, 64, 64], [64, 64, 4, 4], stride2.clone()),
        ([1, 64, 32, 32], [64, 64, 3, 3], same(1)),
        ([1, 64, 32, 32], [128, 64, 4, 4], stride2.clone()),
        ([1, 128, 16, 16], [256, 128, 4, 4], stride2.clone()),
        ([1, 256, 8, 8], [256, 256, 4, 4], stride2.clone()),
        // 64 positions and 64 channels: gemm's small-product blocks of 512, so two of them
        ([2, 64, 16, 16], [64, 64, 4, 4], stride2),
        (
            [3, 5, 9, 11],
            [24, 5, 3, 2],
            ConvOptions::new([2, 1], [1, 1], [1, 2], 1),
        ),
    ];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for (non_finite, (x_dims, w_dims, options)) in [false, true]
        .into_iter()
        .flat_map(|f| cases.clone().map(|c| (f, c)))
    {
        let mut values =
            |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-1.0f32..1.0)).collect() };
        let (x, mut w, b) = (
            values(x_dims.iter().product()),
            values(w_dims.iter().product()),
            values(w_dims[0]),
        );
        if non_finite {
            // an infinite weight makes the outputs whose window covers the padding NaN (0 · ∞)
            w[0] = f32::INFINITY;
        }
        let got = flex_conv2d(&x, x_dims, &w, w_dims, &b, options.clone());
        let want = fma_chain_conv2d(&x, x_dims, &w, w_dims, &b, &options);
        assert_eq!(got.len(), want.len(), "{x_dims:?} {w_dims:?}: output size");
        let differs =
            |(a, b): &(&f32, &f32)| !(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()));
        let wrong = got.iter().zip(&want).filter(differs).count();
        let first = got.iter().zip(&want).position(|p| differs(&p));
        assert!(
            wrong == 0,
            "{x_dims:?} ⊛ {w_dims:?} {options:?} (infinite weight: {non_finite}): {wrong} of {} \
             outputs differ from the FMA chain, the first at {first:?}: {:?} against {:?}",
            got.len(),
            first.map(|i| got[i]),
            first.map(|i| want[i]),
        );
    }
}

/// flex's FMA block runs on AVX-512 registers where the CPU has them and on AVX2 ones elsewhere
/// (`BURN_FLEX_AVX512=0` keeps a CPU with AVX-512 on the AVX2 kernels): the two tests that check
/// the convolutions against their definitions run again, in a child process, on the kernels
/// this CPU would not otherwise take.
#[test]
fn the_convolutions_keep_their_definitions_on_the_avx2_kernels_too() {
    if std::env::var_os("BURN_FLEX_AVX512").is_some() {
        return; // the child: its two tests are the check
    }
    let tests = [
        "every_backend_differentiates_the_encoder_layer_as_its_definition_says",
        "flex_convolves_as_its_gemm_rounds_so_faster_convolutions_keep_every_plan",
    ];
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "--test-threads", "1"])
        .args(tests)
        .env("BURN_FLEX_AVX512", "0")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("2 passed"),
        "on the AVX2 kernels:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn leaky_relu_passes_the_gradient_above_zero_and_scales_it_below_on_every_backend() {
    let x = vec![-2.0f32, -0.5, 0.25, 3.0, -1e-3, 1e-3];
    let g = vec![1.0f32, -2.0, 0.5, -1.5, 4.0, 2.0];
    let want: Vec<f32> = x
        .iter()
        .zip(&g)
        .map(|(x, g)| if *x < 0.0 { g * 0.2 } else { *g })
        .collect();
    for kind in cpu_backends() {
        let device = kind.device().unwrap().autodiff();
        let xt = Tensor::<1>::from_data(TensorData::new(x.clone(), [6]), &device).require_grad();
        let gt = Tensor::<1>::from_data(TensorData::new(g.clone(), [6]), &device);
        let y = leaky_relu(xt.clone(), 0.2);
        let forward = y.clone().into_data().try_to_vec::<f32>().unwrap();
        let expected: Vec<f32> = x
            .iter()
            .map(|x| if *x < 0.0 { x * 0.2 } else { *x })
            .collect();
        assert_eq!(forward, expected, "{kind}: leaky ReLU's values");
        let grads = (y * gt).sum().backward();
        let got = xt
            .grad(&grads)
            .unwrap()
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        assert_eq!(got, want, "{kind}: leaky ReLU's gradient");
    }
}

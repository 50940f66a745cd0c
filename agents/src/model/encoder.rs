//! The encoder g: observation → latent z, the 7-layer CNN of the CFM code (six convolutions
//! with LeakyReLU(0.2), then one linear layer), with a width multiplier.

use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::tensor::activation::leaky_relu;
use burn::tensor::{Device, Tensor};

use super::config::ModelConfig;

/// (output channels at width 1, kernel, stride) of the six convolutions; padding is 1.
const LAYERS: [(usize, usize, usize); 6] = [
    (64, 3, 1),
    (64, 4, 2),
    (64, 3, 1),
    (128, 4, 2),
    (256, 4, 2),
    (256, 4, 2),
];

/// The encoder g.
#[derive(Module, Debug)]
pub struct Encoder {
    /// Six convolutions; input `[B, c, S, S]`, output `[B, 256·w, S/16, S/16]`.
    pub convs: Vec<Conv2d>,
    /// `[256·w · (S/16)² → k]`.
    pub head: Linear,
}

impl Encoder {
    /// A freshly initialised encoder (burn's default Kaiming-uniform init, from the device's
    /// seeded RNG).
    pub fn new(config: &ModelConfig, device: &Device) -> Self {
        let mut c_in = config.channels.count();
        let mut convs = Vec::with_capacity(LAYERS.len());
        for (c, kernel, stride) in LAYERS {
            let c_out = config.scaled(c);
            convs.push(
                Conv2dConfig::new([c_in, c_out], [kernel, kernel])
                    .with_stride([stride, stride])
                    .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                    .init(device),
            );
            c_in = c_out;
        }
        let side = config.image_size / 16;
        let head = LinearConfig::new(c_in * side * side, config.k).init(device);
        Self { convs, head }
    }

    /// `[B, c, S, S]` images in `[-1, 1]` → `[B, k]` latents.
    pub fn forward(&self, x: Tensor<4>) -> Tensor<2> {
        let mut x = x;
        for conv in &self.convs {
            x = leaky_relu(conv.forward(x), 0.2);
        }
        let [b, c, h, w] = x.dims();
        self.head.forward(x.reshape([b, c * h * w]))
    }
}

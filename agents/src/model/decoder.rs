//! The decoder: latent z → image, trained separately on the frozen encoder to measure
//! reconstruction and prediction error in pixel space.

use burn::module::Module;
use burn::nn::conv::{ConvTranspose2d, ConvTranspose2dConfig};
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::{leaky_relu, tanh};
use burn::tensor::{Device, Tensor};

use super::config::ModelConfig;

/// The decoder: a linear layer to `256·w × 4 × 4`, then transposed convolutions (kernel 4,
/// stride 2) doubling the side up to the image size, LeakyReLU(0.2) between, tanh at the end
/// (as the CFM code's decoder: 256, 256, 128, 64, c channels at 64 px).
#[derive(Module, Debug)]
pub struct Decoder {
    /// `[k → 256·w · 16]`.
    pub fc: Linear,
    /// Upsampling layers, the last one to c channels.
    pub deconvs: Vec<ConvTranspose2d>,
    /// Channels of the 4×4 map after `fc`.
    pub base_channels: usize,
}

impl Decoder {
    /// A freshly initialised decoder.
    pub fn new(config: &ModelConfig, device: &Device) -> Self {
        let base = config.scaled(256);
        let ups = (config.image_size / 4).trailing_zeros() as usize;
        let mut deconvs = Vec::with_capacity(ups);
        let mut c_in = base;
        for i in 0..ups {
            let c_out = if i + 1 == ups {
                config.channels.count()
            } else {
                config.scaled((256usize >> i).max(64))
            };
            deconvs.push(
                ConvTranspose2dConfig::new([c_in, c_out], [4, 4])
                    .with_stride([2, 2])
                    .with_padding([1, 1])
                    .init(device),
            );
            c_in = c_out;
        }
        Self {
            fc: LinearConfig::new(config.k, base * 16).init(device),
            deconvs,
            base_channels: base,
        }
    }

    /// `[B, k]` latents → `[B, c, S, S]` images in `[-1, 1]`.
    pub fn forward(&self, z: Tensor<2>) -> Tensor<4> {
        let b = z.dims()[0];
        let mut x = leaky_relu(self.fc.forward(z), 0.2).reshape([b, self.base_channels, 4, 4]);
        let last = self.deconvs.len() - 1;
        for (i, deconv) in self.deconvs.iter().enumerate() {
            x = deconv.forward(x);
            x = if i == last {
                tanh(x)
            } else {
                leaky_relu(x, 0.2)
            };
        }
        x
    }
}

//! The settings of a contrastive forward model: latent size, input channels, width, forward
//! model kind and similarity. Saved as `config.json` beside every checkpoint.

use serde::{Deserialize, Serialize};

use super::error::ModelError;

/// Which image channels the encoder sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Channels {
    /// Depth only (c = 1).
    Depth,
    /// Colour (c = 3).
    Rgb,
    /// Colour and depth (c = 4).
    Rgbd,
}

impl Channels {
    /// Number of input channels.
    pub fn count(self) -> usize {
        match self {
            Channels::Depth => 1,
            Channels::Rgb => 3,
            Channels::Rgbd => 4,
        }
    }

    /// The channels for a channel count (1, 3 or 4).
    pub fn from_count(c: usize) -> Result<Self, ModelError> {
        match c {
            1 => Ok(Channels::Depth),
            3 => Ok(Channels::Rgb),
            4 => Ok(Channels::Rgbd),
            _ => Err(ModelError::Config(format!(
                "--channels {c} is not supported; use 1 (depth), 3 (RGB) or 4 (RGB-D)"
            ))),
        }
    }
}

/// The forward model f(z, u).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TransitionKind {
    /// z' = MLP(z, u): `k+6 → hidden → hidden → k`, ReLU (the thesis's 3-layer MLP).
    Mlp,
    /// z' = W(z, u)·z with W = tanh(MLP(z, u)) / √k (the CFM code's `reparam_w_tanh`).
    ReparamW,
    /// z' = z + MLP(z, u), the MLP's last layer initialised at zero: an untrained model
    /// predicts "nothing moves" exactly, and training learns the change a pull makes.
    Residual,
}

/// The similarity μ of the InfoNCE loss (as a log-score: the logits are log μ).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Similarity {
    /// μ = exp(−‖z − z'‖²): logits are negative squared distances (the CFM default).
    NegSquaredL2,
    /// μ = exp(z·z'): logits are dot products.
    Dot,
}

/// Everything that fixes a model's architecture and input normalisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// Latent size k.
    pub k: usize,
    /// Input channels.
    pub channels: Channels,
    /// Width multiplier of the encoder and decoder convolutions (1.0 = the original 64…256).
    pub width: f64,
    /// Side of the square input images (a power of two, at least 16).
    pub image_size: usize,
    /// Forward model kind.
    pub transition: TransitionKind,
    /// Hidden width of the forward model.
    pub hidden: usize,
    /// InfoNCE similarity.
    pub similarity: Similarity,
    /// Depth (metres) mapped to −1 and +1 by the input normalisation (from the training set).
    pub depth_range: [f32; 2],
}

impl ModelConfig {
    /// The CFM reproduction settings at latent size `k` with `channels`: full width,
    /// 64 px, MLP forward model with 64 hidden units, μ = exp(−‖z − z'‖²).
    pub fn new(k: usize, channels: Channels) -> Self {
        Self {
            k,
            channels,
            width: 1.0,
            image_size: 64,
            transition: TransitionKind::Mlp,
            hidden: 64,
            similarity: Similarity::NegSquaredL2,
            depth_range: [0.0, 1.0],
        }
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |m: String| Err(ModelError::Config(m));
        if self.k == 0 {
            return bad("latent size k must be at least 1".into());
        }
        if !(self.width > 0.0 && self.width <= 8.0) {
            return bad(format!("width multiplier {} must be in (0, 8]", self.width));
        }
        if self.image_size < 16 || !self.image_size.is_power_of_two() {
            return bad(format!(
                "image size {} must be a power of two of at least 16",
                self.image_size
            ));
        }
        if self.hidden == 0 {
            return bad("forward-model hidden width must be at least 1".into());
        }
        if self.depth_range[1].partial_cmp(&self.depth_range[0])
            != Some(std::cmp::Ordering::Greater)
        {
            return bad(format!(
                "depth range {:?} must be increasing",
                self.depth_range
            ));
        }
        Ok(())
    }

    /// A channel count scaled by the width multiplier (at least 1).
    pub fn scaled(&self, channels: usize) -> usize {
        ((channels as f64 * self.width).round() as usize).max(1)
    }
}

//! The contrastive forward model (CFM): encoder g ([`Encoder`]), forward model f
//! ([`Transition`]), decoder ([`Decoder`]), the InfoNCE loss ([`loss`]) and the goal critic, a
//! learned planning cost ([`Critic`]).
//!
//! ```no_run
//! use burn::tensor::Device;
//! use drape_agents::model::{Channels, Cfm, ModelConfig};
//! let device = Device::flex();
//! let config = ModelConfig::new(8, Channels::Rgbd);
//! let cfm = Cfm::new(&config, &device);
//! let z = cfm.encoder.forward(burn::tensor::Tensor::zeros([1, 4, 64, 64], &device));
//! assert_eq!(z.dims(), [1, 8]);
//! ```

pub mod config;
pub mod critic;
pub mod decoder;
pub mod encoder;
pub mod encoding;
pub mod error;
pub mod input;
pub mod loss;
pub mod transition;

use burn::module::Module;
use burn::tensor::Device;

pub use config::{Channels, ModelConfig, Similarity, TransitionKind};
pub use critic::{Critic, CriticConfig};
pub use decoder::Decoder;
pub use encoder::Encoder;
pub use encoding::{SMALL_PULL_SCALE, ZERO_ACTION, shrink_to_small_pull, squared_distance};
pub use error::ModelError;
pub use input::{Frame, actions_to_tensor, frames_to_tensor};
pub use transition::Transition;

/// Encoder and forward model, trained together by the contrastive loss.
#[derive(Module, Debug)]
pub struct Cfm {
    /// The encoder g.
    pub encoder: Encoder,
    /// The forward model f.
    pub transition: Transition,
}

impl Cfm {
    /// A freshly initialised model.
    pub fn new(config: &ModelConfig, device: &Device) -> Self {
        Self {
            encoder: Encoder::new(config, device),
            transition: Transition::new(config, device),
        }
    }
}

//! Training and evaluation of the contrastive forward models: settings and presets
//! ([`TrainConfig`]), batches, the loop ([`train()`]), checkpoints ([`TrainedModel`]),
//! metrics and curves.

pub mod batch;
pub mod checkpoint;
pub mod config;
pub mod device;
pub mod error;
pub mod eval;
pub mod metrics;
pub mod plot;
pub mod scale;
pub mod trainer;

pub use checkpoint::TrainedModel;
pub use config::{Preset, TrainConfig};
pub use device::DeviceKind;
pub use error::TrainError;
pub use eval::{EvalReport, eval_model};
pub use metrics::Metrics;
pub use scale::{LatentScale, SCALE_FILE};
pub use trainer::{TrainReport, train};

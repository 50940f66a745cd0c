//! Training and evaluation of the contrastive forward models: settings and presets
//! ([`TrainConfig`]), batches, the loop ([`train()`]), checkpoints ([`TrainedModel`]),
//! metrics and curves; the goal critic, a learned planning cost on a trained model
//! ([`train_critic`]).

pub mod batch;
pub mod checkpoint;
pub mod config;
pub mod critic;
pub mod critic_data;
pub mod device;
pub mod error;
pub mod eval;
pub mod metrics;
pub mod plot;
pub mod scale;
pub mod trainer;

pub use checkpoint::TrainedModel;
pub use config::{Preset, TrainConfig};
pub use critic::{
    Comparison, CriticReport, CriticTrainConfig, NEAR_FRAMES, RankAgainst, ScorerReport,
    load_critic, train_critic,
};
pub use device::DeviceKind;
pub use error::TrainError;
pub use eval::{EvalReport, eval_model};
pub use metrics::Metrics;
pub use scale::{LatentScale, SCALE_FILE};
pub use trainer::{TrainReport, train};

//! The checkpoint folder of a training run, and loading a trained model from it.
//!
//! ```text
//! DIR/config.json        TrainConfig (model settings included)
//! DIR/dataset.json       the collection settings of the training data (resume check)
//! DIR/state.json         steps done
//! DIR/cfm.bpk            encoder + forward model weights (burnpack)
//! DIR/decoder.bpk        decoder weights (optional for loading: shipped models may omit it)
//! DIR/optim-cfm.bpk      Adam state of the contrastive phase
//! DIR/optim-decoder.bpk  Adam state of the decoder phase
//! DIR/metrics.csv        curves (train and test rows)
//! DIR/curves.png         the same, plotted
//! DIR/latent_scale.json  how far one action moves the latent (the hybrid controller's default ε)
//! ```
//! Files are written under temporary names and renamed, `state.json` last, so an interrupted
//! save leaves the previous checkpoint intact.

use std::fs;
use std::path::{Path, PathBuf};

use burn::module::Module;
use burn::optim::ModuleOptimizer;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use super::config::TrainConfig;
use super::error::TrainError;
use crate::dataset::CollectConfig;
use crate::model::{Cfm, Decoder, ModelConfig, ModelError};

/// File names inside a checkpoint folder.
pub mod files {
    /// Training settings.
    pub const CONFIG: &str = "config.json";
    /// Training data settings.
    pub const DATASET: &str = "dataset.json";
    /// Progress.
    pub const STATE: &str = "state.json";
    /// Encoder and forward model.
    pub const CFM: &str = "cfm.bpk";
    /// Decoder.
    pub const DECODER: &str = "decoder.bpk";
    /// Optimiser of the contrastive phase.
    pub const OPTIM_CFM: &str = "optim-cfm.bpk";
    /// Optimiser of the decoder phase.
    pub const OPTIM_DECODER: &str = "optim-decoder.bpk";
    /// Curves.
    pub const METRICS: &str = "metrics.csv";
    /// Plot of the curves.
    pub const PLOT: &str = "curves.png";
}

/// The collection settings of the data the model in `dir` was trained on (its `dataset.json`):
/// its scene and the version of that scene's dynamics among them, so a model can be matched
/// with the tasks it was trained for without loading its weights.
pub fn training_data(dir: &Path) -> Result<CollectConfig, TrainError> {
    read_json(&dir.join(files::DATASET))
}

/// Progress of a run (`state.json`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunState {
    /// Steps done (contrastive steps first, then decoder steps).
    pub step: usize,
}

pub(crate) fn write_json<T: Serialize>(path: &Path, value: &T) -> Result<(), TrainError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason: format!("cannot serialise: {e}"),
    })?;
    let tmp = tmp_path(path);
    fs::write(&tmp, text).map_err(|e| TrainError::io(&tmp, e))?;
    fs::rename(&tmp, path).map_err(|e| TrainError::io(path, e))
}

pub(crate) fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, TrainError> {
    let text = fs::read_to_string(path).map_err(|e| TrainError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| TrainError::Checkpoint {
        path: path.to_path_buf(),
        reason: format!("unreadable ({e}); delete the checkpoint folder and train again"),
    })
}

fn tmp_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    path.with_file_name(name)
}

fn record_err(path: &Path, e: impl std::fmt::Display) -> TrainError {
    TrainError::Model(ModelError::Record {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })
}

/// Saves a module's weights to `path` (through a temporary file).
pub fn save_module<M: Module + Clone>(module: &M, path: &Path) -> Result<(), TrainError> {
    let tmp = tmp_path(path);
    module
        .clone()
        .save_file(&tmp)
        .map_err(|e| record_err(path, e))?;
    fs::rename(&tmp, path).map_err(|e| TrainError::io(path, e))
}

/// Loads weights from `path` into `module` (which fixes the architecture).
pub fn load_module<M: Module>(module: M, path: &Path) -> Result<M, TrainError> {
    if !path.exists() {
        return Err(TrainError::Checkpoint {
            path: path.to_path_buf(),
            reason: "missing; is this a `drape train` output folder?".into(),
        });
    }
    module.try_load_file(path).map_err(|e| {
        record_err(
            path,
            format!("{e}; the weights do not fit the model in config.json"),
        )
    })
}

/// Saves an optimiser state.
pub fn save_optim(optim: &ModuleOptimizer, path: &Path) -> Result<(), TrainError> {
    let tmp = tmp_path(path);
    optim.save(&tmp).map_err(|e| record_err(path, e))?;
    fs::rename(&tmp, path).map_err(|e| TrainError::io(path, e))
}

/// Loads an optimiser state into `optim`.
pub fn load_optim(optim: ModuleOptimizer, path: &Path) -> Result<ModuleOptimizer, TrainError> {
    optim.load(path).map_err(|e| record_err(path, e))
}

/// A trained model read from a checkpoint folder: settings, encoder + forward model, decoder.
#[derive(Debug)]
pub struct TrainedModel {
    /// The training settings (the model settings are `config.model`).
    pub config: TrainConfig,
    /// The collection settings of the training data.
    pub dataset: CollectConfig,
    /// Encoder and forward model.
    pub cfm: Cfm,
    /// Decoder: `None` where the folder has no `decoder.bpk` (shipped models may leave it
    /// out to save space); untrained if the run stopped before its decoder phase.
    pub decoder: Option<Decoder>,
    /// Steps done.
    pub step: usize,
}

impl TrainedModel {
    /// Reads the model in `dir` onto `device` (in inference mode).
    pub fn load(dir: &Path, device: &Device) -> Result<Self, TrainError> {
        let config: TrainConfig = read_json(&dir.join(files::CONFIG))?;
        let dataset = training_data(dir)?;
        let state: RunState = read_json(&dir.join(files::STATE))?;
        config.validate()?;
        let cfm = load_module(Cfm::new(&config.model, device), &dir.join(files::CFM))?;
        let decoder_path = dir.join(files::DECODER);
        let decoder = if decoder_path.exists() {
            Some(load_module(
                Decoder::new(&config.model, device),
                &decoder_path,
            )?)
        } else {
            None
        };
        Ok(Self {
            config,
            dataset,
            cfm,
            decoder,
            step: state.step,
        })
    }

    /// The model settings.
    pub fn model_config(&self) -> &ModelConfig {
        &self.config.model
    }

    /// Whether the decoder phase has started (so the decoder metrics mean something).
    pub fn decoder_trained(&self) -> bool {
        self.step > self.config.steps
    }

    /// The decoder if the folder has one and its phase has started, else `None` (pass this to
    /// [`evaluate`](super::metrics::evaluate), which then skips the decoder metrics).
    pub fn trained_decoder(&self) -> Option<&Decoder> {
        self.decoder.as_ref().filter(|_| self.decoder_trained())
    }
}

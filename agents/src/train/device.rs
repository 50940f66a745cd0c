//! Where tensors live: burn's `flex` CPU backend, or CUDA with the `cuda` feature.

use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use super::error::TrainError;

/// A compute device chosen on the command line (`--device cpu|cuda`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum DeviceKind {
    /// burn's `flex` CPU backend (threads over all cores).
    #[default]
    Cpu,
    /// The first CUDA GPU (needs the crate feature `cuda`).
    Cuda,
}

impl std::str::FromStr for DeviceKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "cpu" => Ok(DeviceKind::Cpu),
            "cuda" => Ok(DeviceKind::Cuda),
            _ => Err(format!("unknown device '{s}'; use cpu or cuda")),
        }
    }
}

impl DeviceKind {
    /// The burn device (without autodiff).
    pub fn device(self) -> Result<Device, TrainError> {
        match self {
            DeviceKind::Cpu => Ok(Device::flex()),
            #[cfg(feature = "cuda")]
            DeviceKind::Cuda => Ok(Device::cuda(0)),
            #[cfg(not(feature = "cuda"))]
            DeviceKind::Cuda => Err(TrainError::Config(
                "--device cuda needs a build with the GPU backend: cargo build --release --features drape-agents/cuda".into(),
            )),
        }
    }
}

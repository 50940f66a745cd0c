//! Where tensors live: one of burn's CPU backends, or CUDA.
//!
//! burn 0.22 picks the backend at run time through its `Device`, so the models carry no
//! backend type and the same checkpoint loads on every backend (the record format does not
//! depend on it). `flex` is always built in; the others are crate features, because each brings
//! a native library (see docs/experiments/2026-12-17-training-backends.md, "Backends side by side"):
//!
//! | `--device` | backend | crate feature | what the set-up adds |
//! |---|---|---|---|
//! | `cpu` | burn's `flex` (threads over all cores) | — | nothing |
//! | `libtorch` | burn's `tch`: PyTorch's own CPU kernels | `libtorch` | `bash scripts/setup.sh --torch` (the `torch` wheel) |
//! | `ndarray` | burn's `ndarray` with OpenBLAS matmuls | `ndarray` | Debian `libopenblas-dev` |
//! | `cuda` | burn's CUDA backend, first GPU | `cuda` | the CUDA toolkit |

use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use super::error::TrainError;

/// A compute device chosen on the command line (`--device cpu|libtorch|ndarray|cuda`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum DeviceKind {
    /// burn's `flex` CPU backend (threads over all cores); always available.
    #[default]
    Cpu,
    /// burn's libtorch backend on the CPU (needs the crate feature `libtorch`).
    Libtorch,
    /// burn's ndarray backend with OpenBLAS (needs the crate feature `ndarray`).
    Ndarray,
    /// The first CUDA GPU (needs the crate feature `cuda`).
    Cuda,
}

impl DeviceKind {
    /// Every device kind with its command-line name, in the order `--help` lists them: the one
    /// list that parsing, messages and benchmarks use.
    pub const ALL: [(DeviceKind, &'static str); 4] = [
        (DeviceKind::Cpu, "cpu"),
        (DeviceKind::Libtorch, "libtorch"),
        (DeviceKind::Ndarray, "ndarray"),
        (DeviceKind::Cuda, "cuda"),
    ];

    /// The command-line name (`cpu`, `libtorch`, `ndarray`, `cuda`).
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(k, _)| *k == self)
            .map(|(_, n)| *n)
            .unwrap_or("cpu")
    }

    /// The crate feature a build needs for this device (`None` for `cpu`).
    pub fn feature(self) -> Option<&'static str> {
        match self {
            DeviceKind::Cpu => None,
            DeviceKind::Libtorch => Some("libtorch"),
            DeviceKind::Ndarray => Some("ndarray"),
            DeviceKind::Cuda => Some("cuda"),
        }
    }

    /// Whether this build can run on this device (its feature was compiled in).
    pub fn is_built(self) -> bool {
        match self {
            DeviceKind::Cpu => true,
            DeviceKind::Libtorch => cfg!(feature = "libtorch"),
            DeviceKind::Ndarray => cfg!(feature = "ndarray"),
            DeviceKind::Cuda => cfg!(feature = "cuda"),
        }
    }

    /// The devices this build can run on.
    pub fn built() -> Vec<DeviceKind> {
        Self::ALL
            .iter()
            .map(|(k, _)| *k)
            .filter(|k| k.is_built())
            .collect()
    }

    /// The burn device (without autodiff), or an error naming the build that has it.
    pub fn device(self) -> Result<Device, TrainError> {
        if !self.is_built() {
            return Err(TrainError::Config(self.missing_feature()));
        }
        // burn 0.22 marks its tch and ndarray backends deprecated (CubeCL's `cpu` backend and
        // flex are to replace them); they are opt-in features here, measured side by side in
        // docs/experiments/2026-12-17-training-backends.md, and flex stays the default
        #[allow(deprecated)]
        Ok(match self {
            #[cfg(feature = "libtorch")]
            DeviceKind::Libtorch => Device::libtorch(),
            #[cfg(feature = "ndarray")]
            DeviceKind::Ndarray => Device::ndarray(),
            #[cfg(feature = "cuda")]
            DeviceKind::Cuda => Device::cuda(0),
            _ => Device::flex(),
        })
    }

    fn missing_feature(self) -> String {
        let feature = self.feature().unwrap_or_default();
        let setup = match self {
            DeviceKind::Libtorch => {
                "run `bash scripts/setup.sh --torch` first (it installs the torch wheel into .venv), then "
            }
            DeviceKind::Ndarray => {
                "install Debian's libopenblas-dev (`bash scripts/setup.sh --openblas`), then "
            }
            _ => "",
        };
        let built: Vec<&str> = Self::built().into_iter().map(DeviceKind::name).collect();
        format!(
            "--device {} needs a build with burn's {} backend: {setup}cargo build --release --features {feature} (this build has: {})",
            self.name(),
            feature,
            built.join(", ")
        )
    }
}

impl std::fmt::Display for DeviceKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for DeviceKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .iter()
            .find(|(_, n)| *n == s)
            .map(|(k, _)| *k)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|(_, n)| *n).collect();
                format!("unknown device '{s}'; use one of {}", names.join(", "))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_list_the_allowed_ones() {
        for (kind, name) in DeviceKind::ALL {
            assert_eq!(name.parse::<DeviceKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), name);
            assert_eq!(serde_json::to_string(&kind).unwrap(), format!("\"{name}\""));
        }
        let err = "torch".parse::<DeviceKind>().unwrap_err();
        assert!(err.contains("cpu, libtorch, ndarray, cuda"), "{err}");
    }

    #[test]
    fn a_device_not_built_in_names_the_feature_and_the_set_up() {
        for (kind, _) in DeviceKind::ALL {
            match kind.device() {
                Ok(_) => assert!(kind.is_built()),
                Err(e) => {
                    let msg = e.to_string();
                    assert!(!kind.is_built());
                    assert!(
                        msg.contains(&format!("--features {}", kind.feature().unwrap())),
                        "{msg}"
                    );
                    assert!(msg.contains("this build has: cpu"), "{msg}");
                }
            }
        }
        assert!(DeviceKind::Cpu.device().is_ok());
    }
}

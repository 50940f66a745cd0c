//! Datasets of random-policy trajectories: collection ([`collect()`]), the on-disk format
//! ([`manifest`], [`npy`]) and loading ([`Dataset`]).
//!
//! A dataset folder holds `manifest.json` and, per shard, four `.npy` files that NumPy reads
//! with `numpy.load` alone: `rgb` (uint8 `N×(T+1)×H×W×3`), `depth` (float32 metres
//! `N×(T+1)×H×W`), `mask` (uint8 `N×(T+1)×H×W`) and `actions` (float32 `N×T×6`). The format
//! is specified in `docs/dataset-format.md`.

pub mod collect;
pub mod error;
pub mod manifest;
pub mod npy;
pub mod reader;

pub use collect::{CollectReport, collect};
pub use error::DatasetError;
pub use manifest::{CollectConfig, Manifest, Scene, Split};
pub use reader::Dataset;

//! Datasets of random-policy trajectories: collection ([`collect()`]), the on-disk format
//! ([`manifest`], [`npy`]) and loading ([`Dataset`]).
//!
//! A dataset folder holds `manifest.json` and, per shard, four `.npy` files that NumPy reads
//! with `numpy.load` alone: `rgb` (uint8 `N×(T+1)×H×W×3`), `depth` (float32 metres
//! `N×(T+1)×H×W`), `mask` (uint8 `N×(T+1)×H×W`) and `actions` (float32 `N×T×6`). The format
//! is specified in `docs/dataset-format.md`. With hard negatives a shard has four more
//! (`neg_rgb`, `neg_depth`, `neg_mask`, `neg_actions`). A dataset can be collected in parts on
//! several machines ([`collect_part`], [`Part`]) and joined with [`merge()`].

pub mod balance;
pub mod collect;
pub mod error;
pub mod manifest;
mod merge;
pub mod npy;
mod part;
pub mod reader;

pub use collect::{CollectReport, collect, collect_part};
pub use error::DatasetError;
pub use manifest::{CollectConfig, Manifest, Scene, Split};
pub use merge::{MergeReport, merge};
pub use part::Part;
pub use reader::{Dataset, Planes};

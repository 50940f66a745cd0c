//! Learned state representations for planning on the drape environments: datasets of
//! random-policy trajectories, contrastive forward models (encoder g, forward model f, decoder)
//! in burn, and their training and evaluation.
//!
//! - [`dataset`]: `drape collect` — sharded, checksummed, resumable `.npy` datasets.
//! - [`model`]: the CFM encoder (7-layer CNN), forward models (MLP or `W(z,u)·z`), decoder and
//!   the InfoNCE loss.
//! - [`control`]: agents — random, latent MPC and CEM, the coarse-to-fine hybrid controller,
//!   a privileged true-dynamics CEM and the oracle — and the episode loop.
//! - [`diagnostics`]: can a model plan? Its ranking of simulated candidate pulls against the
//!   simulator's (`drape eval-model --plan-states`).
//! - [`rank`]: Spearman's rank correlation, which the critic's training and the diagnostics
//!   share.
//! - [`train`]: `drape train` / `drape eval-model` — checkpointed, resumable training with
//!   CSV and PNG curves.
//!
//! Design decisions: burn 0.22 picks its backend at run time through a `Device`
//! ([`train::DeviceKind`]), so the models carry no backend type parameter; the default CPU
//! backend is `flex`, and burn's libtorch and ndarray CPU backends and its CUDA backend sit
//! behind this crate's `libtorch`, `ndarray` and `cuda` features. Nothing here depends on a
//! terminal: long jobs report through the [`Progress`] trait.
#![deny(missing_docs)]

pub mod control;
pub mod dataset;
pub mod diagnostics;
pub mod model;
pub mod progress;
pub mod rank;
pub mod train;

pub use progress::{NoProgress, Progress};

/// The burn version the models are built with, re-exported so users need no second copy.
pub use burn;

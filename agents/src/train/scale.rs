//! The latent scale of a trained encoder: how far one action moves its latent.
//!
//! Squared latent distances have no unit: they depend on the latent size, the training run
//! and the scene, so a fixed threshold (the thesis's ε = 8 for G-prox) means something only
//! for the models it was chosen on. [`LatentScale`] measures the squared distance
//! ‖g(o_t) − g(o_{t+1})‖² between consecutive observations of held-out trajectories (one
//! random pick-and-pull apart) and keeps its quantiles in the checkpoint folder
//! (`latent_scale.json`), where the hybrid controller reads its default thresholds.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::checkpoint::{read_json, write_json};
use super::error::TrainError;

/// Name of the file in a checkpoint folder.
pub const SCALE_FILE: &str = "latent_scale.json";

/// Quantiles of the squared latent distance that one action makes (held-out data).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatentScale {
    /// Held-out transitions measured.
    pub transitions: usize,
    /// 10th percentile of ‖g(o_t) − g(o_{t+1})‖²: a small action.
    pub step_sq_p10: f64,
    /// Median: a typical action.
    pub step_sq_p50: f64,
    /// 90th percentile: a large action.
    pub step_sq_p90: f64,
}

impl LatentScale {
    /// The quantiles of `distances` (squared distances of single actions, e.g. the steps
    /// [`evaluate_with_steps`](super::metrics::evaluate_with_steps) returns).
    ///
    /// # Errors
    /// [`TrainError::Config`] when `distances` is empty or holds a non-finite value.
    pub fn from_distances(mut distances: Vec<f64>) -> Result<Self, TrainError> {
        if distances.is_empty() || distances.iter().any(|d| !d.is_finite()) {
            return Err(TrainError::Config(format!(
                "cannot measure the latent scale from {} transitions{}; evaluate on a dataset with a non-empty test split",
                distances.len(),
                if distances.is_empty() {
                    ""
                } else {
                    " (a distance is not finite: the weights are broken)"
                }
            )));
        }
        distances.sort_by(f64::total_cmp);
        let q = |p: f64| distances[((distances.len() - 1) as f64 * p).round() as usize];
        Ok(Self {
            transitions: distances.len(),
            step_sq_p10: q(0.1),
            step_sq_p50: q(0.5),
            step_sq_p90: q(0.9),
        })
    }

    /// Writes `DIR/latent_scale.json`.
    pub fn save(&self, dir: &Path) -> Result<(), TrainError> {
        write_json(&dir.join(SCALE_FILE), self)
    }

    /// Reads `DIR/latent_scale.json`; `None` when the folder has none.
    pub fn load(dir: &Path) -> Result<Option<Self>, TrainError> {
        let path = dir.join(SCALE_FILE);
        if !path.is_file() {
            return Ok(None);
        }
        read_json(&path).map(Some)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_of_the_distances_and_a_round_trip() {
        let s = LatentScale::from_distances((0..=100).rev().map(f64::from).collect()).unwrap();
        assert_eq!(s.transitions, 101);
        assert_eq!(
            (s.step_sq_p10, s.step_sq_p50, s.step_sq_p90),
            (10.0, 50.0, 90.0)
        );
        let dir = std::env::temp_dir().join(format!("drape-scale-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(LatentScale::load(&dir).unwrap(), None);
        s.save(&dir).unwrap();
        assert_eq!(LatentScale::load(&dir).unwrap(), Some(s));
        std::fs::write(dir.join(SCALE_FILE), "{\"transitions\": 3}").unwrap();
        let e = LatentScale::load(&dir).unwrap_err().to_string();
        assert!(e.contains(SCALE_FILE) && e.contains("unreadable"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn no_or_broken_distances_are_refused() {
        assert!(LatentScale::from_distances(Vec::new()).is_err());
        let e = LatentScale::from_distances(vec![1.0, f64::NAN])
            .unwrap_err()
            .to_string();
        assert!(e.contains("not finite"), "{e}");
    }
}

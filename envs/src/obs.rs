//! The observation of the manipulation environments: RGB, depth and object mask.

use ndarray::{Array2, Array3};
use serde::{Deserialize, Serialize};

/// The images of an observation and their channel counts, in the `(H, W, channels)` layout
/// Gymnasium and the Python binding give them: `rgb` 3, `depth` 1, `mask` 1. Rust keeps
/// `depth` and `mask` as H×W arrays: a single channel needs no axis to index.
pub const IMAGE_CHANNELS: [(&str, usize); 3] = [("rgb", 3), ("depth", 1), ("mask", 1)];

/// One top-down RGB-D frame with the exact object mask.
///
/// Values are raw sensor units: `rgb` in `0..=255`, `depth` in metres along the optical axis,
/// `mask` 1 where the deformable object is the nearest surface, 0 elsewhere. Normalising to
/// `[-1, 1]` is left to the models.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// H×W×3 colour image.
    pub rgb: Array3<u8>,
    /// H×W depth image in metres.
    pub depth: Array2<f32>,
    /// H×W object mask (0 or 1).
    pub mask: Array2<u8>,
}

impl Observation {
    /// An all-zero observation of the given size.
    pub fn blank(height: usize, width: usize) -> Self {
        Self {
            rgb: Array3::zeros((height, width, 3)),
            depth: Array2::zeros((height, width)),
            mask: Array2::zeros((height, width)),
        }
    }

    /// Image height in pixels.
    pub fn height(&self) -> usize {
        self.depth.nrows()
    }

    /// Image width in pixels.
    pub fn width(&self) -> usize {
        self.depth.ncols()
    }

    /// Number of object pixels.
    pub fn mask_area(&self) -> usize {
        self.mask.iter().filter(|&&m| m != 0).count()
    }
}

//! What can go wrong when drawing or writing a figure.

use std::path::PathBuf;

/// A figure could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The chart description cannot be drawn (for example an empty axis range).
    #[error("cannot draw the chart '{chart}': {reason}")]
    Invalid {
        /// The chart's title.
        chart: String,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// The drawing backend failed.
    #[error("drawing the figure failed: {0}")]
    Draw(String),
    /// The file could not be written.
    #[error("cannot write {path}: {reason}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

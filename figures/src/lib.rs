//! Charts for drape's reports: the leaderboard's IoU-over-the-episode curves with their 95 %
//! confidence bands, the hybrids' model-switching bars and the training curves.
//!
//! A [`Figure`] is a grid of [`Chart`]s sharing one legend at its right. Every chart has a
//! title and axis titles with units. A figure is written two ways from the same drawing code:
//!
//! - [`Figure::to_svg`]: SVG whose text is `<text>` elements, so the browser renders (and lets
//!   users select and search) it; the leaderboard page inlines it;
//! - [`Figure::write_png`]: PNG for the docs and for viewers without a browser, with the text
//!   drawn from DejaVu Sans embedded in the binary (no font files or fontconfig needed).
//!
//! ```
//! use drape_figures::{Axis, Chart, Figure, Series, color};
//!
//! let mean = vec![(0.0, 0.50), (1.0, 0.55), (2.0, 0.61)];
//! let band = vec![(0.40, 0.60), (0.47, 0.63), (0.52, 0.70)];
//! let chart = Chart::new(
//!     "SmoothCloth",
//!     Axis::new("action", 0.0..2.0),
//!     Axis::new("IoU with the goal", 0.0..1.0),
//! )
//! .with(Series::line("mpc:8", color(0), mean).with_band(band));
//! let svg = Figure::single(chart, (640, 360)).to_svg().unwrap();
//! assert!(svg.contains("IoU with the goal") && svg.contains("mpc:8"));
//! ```

mod chart;
mod error;
mod font;
mod render;

pub use chart::{Axis, Chart, Color, PALETTE, Series, SeriesKind, color};
pub use error::FigureError;
pub use render::Figure;

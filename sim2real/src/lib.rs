//! The real-robot side of drape (thesis chapter 5): the configuration of a real cell, camera
//! calibration through an AprilTag, pick-and-place motion generation and the safety envelope.
//!
//! These are the parts of the real-robot environment that do not depend on the transport; the
//! ROS 2 node, perception and bag recording build on them.
//!
//! ```
//! use drape_sim2real::config::RealConfig;
//! let config = RealConfig::from_toml(include_str!("../config/example.toml"))?;
//! assert_eq!(config.image_size, 64);
//! # Ok::<(), drape_sim2real::RealError>(())
//! ```
#![deny(missing_docs)]

pub mod config;
pub mod error;
pub mod geometry;
pub mod motion;
pub mod safety;

pub use error::{RealError, Result};

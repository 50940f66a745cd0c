//! The real-robot side of drape (thesis chapter 5): the configuration of a real cell, camera
//! calibration through an AprilTag, pick-and-place motion generation and the safety envelope.
//!
//! Modules: [`config`] (the cell's TOML), [`geometry`] (poses, intrinsics, the calibration chain), [`calibration`] (AprilTag
//! detection and `solvePnP`), [`perception`] (OpenCV: the observation from a native frame), [`camera_msgs`] (camera
//! messages to frames and intrinsics),
//! [`motion`] (pick-and-place trajectories), [`panda`] (the Franka Panda's kinematics and
//! reach), [`safety`] (the envelope), [`msgs`] (ROS 2 message
//! types), [`ros`] (the ROS 2 link over DDS, with bounded waits), [`bag`] (ROS 2 bags in MCAP).
//!
//! The cell behind drape's `Env` trait: [`real_env`] (`RealEnv`), with [`actions`] (a pick-pull
//! on the real table), [`frames`] (camera frames from ROS 2) and [`recorder`] (each episode's
//! bag), [`bag_replay`] (a recorded episode replayed offline), [`goal`] (a captured goal on disk); [`sim_robot`] (a simulated cell on the same topics, with [`sim_camera`]).
//! The topic contract is [`contract`] (and its table in `docs/sim2real.md`).
//!
//! ```
//! use drape_sim2real::config::RealConfig;
//! let config = RealConfig::from_toml(include_str!("../config/example.toml"))?;
//! assert_eq!(config.image_size, 64);
//! # Ok::<(), drape_sim2real::RealError>(())
//! ```
#![deny(missing_docs)]

pub mod actions;
pub mod bag;
pub mod bag_replay;
pub mod calibration;
pub mod camera_msgs;
pub mod config;
pub mod contract;
pub mod error;
pub mod frames;
pub mod geometry;
pub mod goal;
pub mod motion;
pub mod msgs;
pub mod panda;
pub mod perception;
pub mod real_env;
pub mod recorder;
pub mod ros;
pub mod safety;
pub mod sim_camera;
pub mod sim_robot;

pub use error::{RealError, Result};

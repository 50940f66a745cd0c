//! Rope and cloth manipulation environments on MuJoCo (3.17; 4.2 in its own build), with
//! Gymnasium 1.x semantics.
//!
//! ```no_run
//! use drape_envs::{make, EnvConfig, Env, PickPull};
//! let mut env = make("drape/SmoothCloth-v0", &EnvConfig::default())?;
//! let (obs, info) = env.reset(Some(42))?;
//! println!("IoU to the flat goal: {}", info["iou"]);
//! let step = env.step(&PickPull::new(0.0, 0.0, -1.0, 0.3, 0.3, 0.0))?;
//! println!("grasped: {}, IoU now {}", step.info["grasped"], step.info["iou"]);
//! # Ok::<(), drape_envs::EnvError>(())
//! ```
//!
//! Layout (one concept per module): [`env`](mod@env) (the traits), [`pickpull_env`] (the pick-pull
//! bundles agents run on), [`env_spec`], [`space`], [`registry`](mod@registry) (`make`), [`wrappers`],
//! [`vector`], [`checker`], [`protocol`] (the benchmark's suites and trial seeds); the simulation: [`scenes`], [`physics`], [`primitive`],
//! [`physics_profile`], [`mujoco_line`] (which MuJoCo a build links), [`mujoco_log`], [`randomisation`] (domain randomisation), [`tasks`], [`manipulation`] (the
//! environment itself); the camera and pictures: [`camera`], [`render`], [`obs`]; scores:
//! [`metrics`].
#![deny(missing_docs)]

pub mod camera;
pub mod checker;
pub mod deprecation;
pub mod env;
pub mod env_spec;
pub mod error;
#[cfg(feature = "python")]
pub mod gymnasium;
pub mod ids;
pub mod layer_crossings;
pub mod manipulation;
pub mod metrics;
pub mod mujoco_line;
pub mod mujoco_log;
pub mod obs;
pub mod physics;
pub mod physics_profile;
pub mod pickpull_env;
pub mod primitive;
pub mod protocol;
pub mod randomisation;
pub mod registry;
pub mod render;
pub mod scenes;
pub mod space;
pub mod tasks;
pub mod vector;
pub mod wrappers;

pub use camera::Camera;
pub use checker::{CheckOptions, check_env, check_stateful_env};
pub use env::{Env, GoalEnv, Info, StatefulEnv, Step};
pub use env_spec::EnvSpec;
pub use error::{EnvError, Result};
pub use manipulation::{EnvConfig, EnvState, ManipulationEnv, ReferenceSource};
pub use obs::Observation;
pub use pickpull_env::{PickPullEnv, SimEnv, SimPickPullEnv};
pub use primitive::PickPull;
pub use registry::{make, make_with_reference_source, make_with_references, registry};
pub use space::{BoxSpace, ObservationSpace, PickPullSpace, Space};
pub use vector::{AutoReset, VectorEnv, VectorStep};

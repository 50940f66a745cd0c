//! The scripted keypoint oracle (thesis Algorithm 3): keypoints detected from images, a state
//! machine per tracking task that turns them into pick-and-pull actions, and demonstrations
//! whose recorded observations become the sub-goals of the tracking tasks.
//!
//! ```no_run
//! use drape_envs::{EnvConfig, scenes::Dynamics, tasks::TrackingTask};
//! let demo = drape_oracle::generate(TrackingTask::ClothUnfoldII, Dynamics::V0, 7, &EnvConfig::default())?;
//! println!("{} sub-goals, {} oracle actions", demo.subgoals().len(), demo.actions.len());
//! drape_oracle::store::save(&demo, std::path::Path::new("out/demo"))?;
//! # Ok::<(), drape_oracle::OracleError>(())
//! ```
//!
//! Modules: [`keypoints`] (detection), [`view`] (pixels ↔ table ↔ actions), [`plans`] (the
//! stages of each task), [`machine`] (the state machine), [`demo`] (generation), [`store`]
//! (files), [`check`] (did the oracle reach the intended configuration), [`make`](mod@make)
//! (envs with references).
#![deny(missing_docs)]

pub mod check;
pub mod demo;
pub mod error;
pub mod keypoints;
pub mod machine;
pub mod make;
pub mod plans;
pub mod store;
pub mod view;

pub use demo::{Demonstration, generate};
pub use error::{OracleError, Result};
pub use make::{make, make_from_demos, make_with_starts};

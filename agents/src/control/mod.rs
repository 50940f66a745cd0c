//! Agents: the [`Agent`] trait and the controllers of the thesis.
//!
//! - [`RandomAgent`] — picks on the object mask, uniform pulls (the datasets' policy).
//! - [`MpcAgent`] — Algorithm 2: random-shooting MPC in one model's latent space.
//! - [`CemAgent`] — the cross-entropy method in a latent space.
//! - [`HybridAgent`] — Algorithm 1: coarse-to-fine switching between latent sizes
//!   ([`ModeSelector`] with G-prox or G-conv).
//! - [`TrueDynamicsCem`] — privileged: CEM through simulated copies of the true state.
//! - [`OracleAgent`] — the scripted keypoint oracle on the tracking task it plays forwards
//!   (ClothFold).
//!
//! Planning is batched: a step's candidates go through the forward model as one batch
//! ([`LatentModel::predict`]). [`run_episode`] runs an agent on any manipulation env and
//! returns per-step metrics with each step's [`StepTrace`].
//!
//! ```no_run
//! use drape_agents::control::{run_episode, CfmLatent, EpisodeSeeds, MpcAgent, MpcConfig};
//! let model = CfmLatent::load("models/cloth-k8-c4".as_ref())?;
//! let mut agent = MpcAgent::new(Box::new(model), MpcConfig::default())?;
//! let mut env = drape_envs::make("drape/SmoothCloth-v0", &Default::default())?;
//! let outcome = run_episode(&mut env, &mut agent, EpisodeSeeds { env: 0, agent: 0 }, None)?;
//! println!("final IoU {:.3}", outcome.final_iou);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod agent;
mod aim;
mod cem;
mod choice;
mod episode;
mod error;
mod hybrid;
mod judge;
mod latent;
mod latent_agent;
mod mpc;
mod oracle;
mod picks;
mod random;
pub mod search;
mod selector;
mod sim_search;
mod trace;
mod true_dynamics;
mod zero;

pub use crate::model::{SMALL_PULL_SCALE, shrink_to_small_pull};
pub use crate::model::{ZERO_ACTION, squared_distance};
pub use agent::{Agent, Decision, EpisodeContext};
pub use aim::Aim;
pub use cem::{CemAgent, CemConfig};
pub use episode::{
    EpisodeOptions, EpisodeOutcome, EpisodeSeeds, StepOutcome, context_of, run_episode,
    run_episode_with, run_stateless_episode_with,
};
pub use error::{AgentError, Result};
pub use hybrid::{HybridAgent, HybridConfig};
pub use judge::{Judge, Verdict};
pub use latent::{CfmLatent, LatentModel};
pub use latent_agent::{LatentAgent, LatentPlanner};
pub use mpc::{MpcAgent, MpcConfig};
pub use oracle::OracleAgent;
pub use picks::MaskPicks;
pub use random::RandomAgent;
pub use search::SearchConfig;
pub use selector::{Criterion, ModeSelector};
pub use sim_search::{OutcomeScore, SHAPE_TIE_BREAK, SearchBudget};
pub use trace::{PlanTiming, StepTrace};
pub use true_dynamics::TrueDynamicsCem;
pub use zero::ZeroAction;

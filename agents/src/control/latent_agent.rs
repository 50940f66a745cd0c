//! The latent-space controller behind [`MpcAgent`](super::MpcAgent),
//! [`CemAgent`](super::CemAgent) and [`HybridAgent`](super::HybridAgent): encodes the
//! observation and the sub-goals, lets the mode selector pick the active model, searches
//! action sequences through that model's forward model and acts on the first action of the
//! best one — re-planning every step.

use std::time::Instant;

use drape_envs::Observation;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

use super::agent::{Decision, EpisodeContext};
use super::aim::Aim;
use super::error::{AgentError, Result};
use super::judge::Judge;
use super::latent::LatentModel;
use super::picks::MaskPicks;
use super::search::{SearchConfig, search};
use super::selector::ModeSelector;
use super::trace::{PlanTiming, StepTrace};
use super::zero::ZeroAction;
use crate::model::{ZERO_ACTION, squared_distance};

/// A planner over one or more latent models (coarse → fine).
pub struct LatentAgent {
    name: String,
    models: Vec<Box<dyn LatentModel>>,
    selector: Option<ModeSelector>,
    search: SearchConfig,
    zero: ZeroAction,
    /// Which sub-goal it plans for.
    aim: Aim,
    /// For [`Aim::Ahead`]: the squared latent distance (in the coarsest model) within which a
    /// sub-goal counts as reached.
    reach: f32,
    /// Per model: how much lower than the hold's a pull's predicted cost must be to be made.
    hold_margin: Vec<f32>,
    /// A second model that decides pull-or-hold in place of the planning model's comparison.
    judge: Option<Judge>,
    episode: Option<Episode>,
}

/// The state of one episode.
struct Episode {
    context: EpisodeContext,
    /// `goals[m][s]`: sub-goal `s` in model `m`'s latent space.
    goals: Vec<Vec<Vec<f32>>>,
    /// The sub-goals in the judge's latent space (empty without a judge).
    judge_goals: Vec<Vec<f32>>,
    rng: ChaCha8Rng,
    step: usize,
    /// The sub-goal the last step planned for.
    target: usize,
    /// Latents of the latest observation, per model, when already computed.
    seen: Vec<Option<Vec<f32>>>,
}

impl LatentAgent {
    /// A controller named `name` planning with `search` in `models` (coarsest first); a
    /// `selector` switches between them, without one the first model plans alone.
    pub fn new(
        name: impl Into<String>,
        models: Vec<Box<dyn LatentModel>>,
        selector: Option<ModeSelector>,
        search: SearchConfig,
    ) -> Result<Self> {
        search.validate()?;
        if models.is_empty() {
            return Err(AgentError::Config(
                "a latent agent needs at least one model".into(),
            ));
        }
        if selector.is_none() && models.len() > 1 {
            return Err(AgentError::Config(
                "several models need a mode selector to choose between them".into(),
            ));
        }
        Ok(Self {
            name: name.into(),
            selector,
            search,
            zero: ZeroAction::default(),
            aim: Aim::default(),
            reach: 0.0,
            hold_margin: vec![0.0; models.len()],
            judge: None,
            models,
            episode: None,
        })
    }

    /// The same agent scoring the zero action as `zero` says (default: [`ZeroAction::Exact`]).
    pub fn with_zero(mut self, zero: ZeroAction) -> Self {
        self.zero = zero;
        self
    }

    /// How the agent scores the zero action.
    pub fn zero(&self) -> ZeroAction {
        self.zero
    }

    /// The same agent aiming at the sub-goal `aim` says (default: [`Aim::Stage`]); `reach`
    /// is the squared distance in the coarsest model's latent within which [`Aim::Ahead`]
    /// counts a sub-goal as reached (unused by the other aims).
    pub fn with_aim(mut self, aim: Aim, reach: f32) -> Result<Self> {
        if !(reach.is_finite() && reach >= 0.0) {
            return Err(AgentError::Config(format!(
                "reach radius {reach} is not a finite number ≥ 0"
            )));
        }
        self.aim = aim;
        self.reach = reach;
        Ok(self)
    }

    /// The same agent holding still unless a pull's predicted cost beats the hold's by more
    /// than `margins[m]` when model `m` plans (squared latent distance; one per model, coarse
    /// first; default 0: the lower cost wins). A margin guards against the winner's curse of
    /// an argmin over many noisy predictions: small predicted gains are mostly model error.
    pub fn with_hold_margin(mut self, margins: Vec<f32>) -> Result<Self> {
        if margins.len() != self.models.len() {
            return Err(AgentError::Config(format!(
                "{} hold margins for {} models; give one per model",
                margins.len(),
                self.models.len()
            )));
        }
        if let Some(bad) = margins.iter().find(|m| !(m.is_finite() && **m >= 0.0)) {
            return Err(AgentError::Config(format!(
                "hold margin {bad} is not a finite number ≥ 0"
            )));
        }
        self.hold_margin = margins;
        Ok(self)
    }

    /// The same agent leaving pull-or-hold to `judge`: the planner still chooses the best
    /// pull with its own models, and the judge, an independent estimate, decides whether that
    /// pull beats holding (the double estimator against the winner's curse; see [`Judge`]).
    /// The planner's own hold margins are then unused.
    pub fn with_judge(mut self, judge: Judge) -> Self {
        self.judge = Some(judge);
        self
    }

    /// The same agent drawing a share `small_pulls` (0 to 1) of its first round's candidates
    /// as small pulls ([`SearchConfig::small_pulls`]; default 0).
    pub fn with_small_pulls(mut self, small_pulls: f32) -> Result<Self> {
        let search = self.search.with_small_pulls(small_pulls);
        search.validate()?;
        self.search = search;
        Ok(self)
    }

    /// The agent's name.
    pub fn name(&self) -> String {
        self.name.clone()
    }

    /// The models, coarsest first.
    pub fn models(&self) -> &[Box<dyn LatentModel>] {
        &self.models
    }

    /// Settings for result records.
    pub fn config(&self) -> Value {
        let mut config = json!({
            "models": self.models.iter().map(|m| json!({"label": m.label(), "k": m.latent_size()})).collect::<Vec<_>>(),
            "search": self.search,
            "selector": self.selector.as_ref().map(|s| json!({"criterion": s.criterion(), "epsilon": s.epsilon()})),
            "zero": self.zero,
        });
        // only when set, so the records of agents without one stay as they were
        if self.hold_margin.iter().any(|m| *m > 0.0) {
            config["hold_margin"] = json!(self.hold_margin);
        }
        if self.aim != Aim::Stage {
            config["aim"] = json!(self.aim);
        }
        if self.aim == Aim::Ahead {
            config["reach"] = json!(self.reach);
        }
        if let Some(j) = &self.judge {
            config["judge"] = json!({"label": j.model().label(), "k": j.model().latent_size(), "margin": j.margin()});
        }
        config
    }

    /// Starts an episode: encodes every sub-goal with every model.
    pub fn reset(&mut self, context: &EpisodeContext) -> Result<()> {
        if context.subgoals.is_empty() {
            return Err(self.episode_error("the episode has no goal; reset the env first"));
        }
        let refs: Vec<&Observation> = context.subgoals.iter().collect();
        let mut goals = Vec::with_capacity(self.models.len());
        for m in &self.models {
            let flat = m.encode(&refs)?;
            goals.push(flat.chunks(m.latent_size()).map(<[f32]>::to_vec).collect());
        }
        if let Some(s) = &mut self.selector {
            s.reset();
        }
        let judge_goals = match &self.judge {
            Some(j) => j.encode_goals(&context.subgoals)?,
            None => Vec::new(),
        };
        self.episode = Some(Episode {
            context: context.clone(),
            goals,
            judge_goals,
            rng: ChaCha8Rng::seed_from_u64(context.seed),
            step: 0,
            target: 0,
            seen: vec![None; self.models.len()],
        });
        Ok(())
    }

    /// Plans and returns the next action.
    pub fn act(&mut self, obs: &Observation) -> Result<Decision> {
        let Some(ep) = self.episode.as_mut() else {
            return Err(self
                .episode_error("act() before reset(); call reset with the episode's goals first"));
        };
        let stage = ep.context.stage(ep.step);
        let started = Instant::now();
        let z0 = latent_of(&self.models, &mut ep.seen, 0, obs)?;
        let target = self
            .aim
            .target(stage, ep.context.subgoals.len(), ep.target, |s| {
                squared_distance(&z0, &ep.goals[0][s]) <= self.reach
            });
        if target != ep.target {
            ep.target = target;
            if let Some(s) = &mut self.selector {
                s.reset();
            }
        }
        let (active, selector_value) = match &mut self.selector {
            Some(s) => s.select(&z0, &ep.goals[0][target]),
            None => (0, None),
        };
        let z = latent_of(&self.models, &mut ep.seen, active, obs)?;
        let encode_ms = ms(started);

        let started = Instant::now();
        let model = &self.models[active];
        let goal = &ep.goals[active][target];
        let picks = MaskPicks::new(obs);
        let k = model.latent_size();
        let h = self.search.horizon;
        let zero = self.zero;
        let best = search(&self.search, &picks, &mut ep.rng, |actions| {
            let n = actions.len() / h;
            let mut zs: Vec<f32> = z.iter().copied().cycle().take(n * k).collect();
            let mut from = zs.clone();
            let mut last = Vec::new();
            for d in 0..h {
                last = (0..n).map(|i| actions[i * h + d]).collect();
                let next = predict(model.as_ref(), zero, &zs, &last);
                from = std::mem::replace(&mut zs, next);
            }
            Ok(model.cost(&from, &zs, &last, goal))
        })?;
        let hold_prediction = match zero {
            ZeroAction::Exact | ZeroAction::Relative => z.clone(),
            ZeroAction::Model => model.predict(&z, &[ZERO_ACTION]),
        };
        let stay_cost = squared_distance(&z, goal);
        let hold_cost = model.cost(&z, &hold_prediction, &[ZERO_ACTION], goal)[0];
        let margin = self.hold_margin[active];
        let verdict = match (&self.judge, picks.no_op()) {
            (Some(j), Some(_)) => Some(j.weigh(obs, best.sequence[0], &ep.judge_goals[target])?),
            _ => None,
        };
        let no_op = picks.no_op().filter(|_| match verdict {
            Some(v) => !v.pulls,
            None => hold_cost <= best.cost + margin,
        });
        let (action, predicted, cost) = match no_op {
            Some(a) => (a, hold_prediction, hold_cost),
            None => {
                let first = best.sequence[0];
                (
                    drape_envs::PickPull(first),
                    predict(model.as_ref(), zero, &z, &[first]),
                    best.cost,
                )
            }
        };
        let trace = StepTrace {
            step: ep.step,
            stage,
            model: Some(active),
            latent_size: Some(k),
            distance: Some(stay_cost),
            selector_value,
            action: action.0,
            stay: no_op.is_some(),
            cost: Some(cost),
            hold_cost: picks.no_op().map(|_| hold_cost),
            best_cost: Some(best.cost),
            judge: verdict.map(|v| [v.hold, v.pull]),
            predicted: Some(predicted),
            actual: None,
        };
        let timing = PlanTiming {
            encode_ms,
            plan_ms: ms(started),
        };
        ep.step += 1;
        ep.seen.iter_mut().for_each(|s| *s = None);
        Ok(Decision {
            action,
            trace,
            timing,
        })
    }

    /// Encodes the next observation with the model that planned the last step.
    pub fn observe(&mut self, next: &Observation, trace: &mut StepTrace) -> Result<()> {
        let (Some(ep), Some(m)) = (self.episode.as_mut(), trace.model) else {
            return Ok(());
        };
        trace.actual = Some(latent_of(&self.models, &mut ep.seen, m, next)?);
        Ok(())
    }

    fn episode_error(&self, reason: &str) -> AgentError {
        AgentError::Episode {
            agent: self.name.clone(),
            reason: reason.into(),
        }
    }
}

/// One predicted step for a batch of latents `z` (`B × k`) and `B` actions, under the
/// zero-action scoring `zero`: f(z, u), or z + f(z, u) − f(z, 0) for [`ZeroAction::Relative`].
fn predict(model: &dyn LatentModel, zero: ZeroAction, z: &[f32], actions: &[[f32; 6]]) -> Vec<f32> {
    let next = model.predict(z, actions);
    if zero != ZeroAction::Relative {
        return next;
    }
    let k = model.latent_size();
    // at the first planning step every row is the same latent: predict its hold once
    let held = if z.chunks(k).all(|row| row == &z[..k]) {
        model.predict(&z[..k], &[ZERO_ACTION]).repeat(actions.len())
    } else {
        model.predict(z, &vec![ZERO_ACTION; actions.len()])
    };
    next.iter()
        .zip(&held)
        .zip(z)
        .map(|((n, h), z)| z + n - h)
        .collect()
}

/// Model `m`'s latent of `obs`, computed once per observation.
fn latent_of(
    models: &[Box<dyn LatentModel>],
    seen: &mut [Option<Vec<f32>>],
    m: usize,
    obs: &Observation,
) -> Result<Vec<f32>> {
    if let Some(z) = &seen[m] {
        return Ok(z.clone());
    }
    let z = models[m].encode(&[obs])?;
    seen[m] = Some(z.clone());
    Ok(z)
}

fn ms(since: Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}

/// A planner built on a [`LatentAgent`] (MPC, CEM, the hybrid), whose planning settings
/// (`with_zero`, `with_hold_margin`, `with_small_pulls`, `with_aim`, `with_judge`) are its latent agent's:
/// code that sets them for every such planner at once goes through [`map_latent`](Self::map_latent).
pub trait LatentPlanner: Sized {
    /// The same planner with its latent agent replaced by `f` of it.
    fn map_latent(self, f: impl FnOnce(LatentAgent) -> Result<LatentAgent>) -> Result<Self>;
}

/// Implements [`Agent`](super::Agent) and [`LatentPlanner`] for a newtype over [`LatentAgent`].
macro_rules! delegate_latent_agent {
    ($t:ty) => {
        impl $crate::control::LatentPlanner for $t {
            fn map_latent(
                self,
                f: impl FnOnce(
                    $crate::control::LatentAgent,
                ) -> $crate::control::Result<$crate::control::LatentAgent>,
            ) -> $crate::control::Result<Self> {
                Ok(Self(f(self.0)?))
            }
        }

        impl $t {
            /// The same agent scoring the zero action as `zero` says (default:
            /// [`ZeroAction::Exact`](crate::control::ZeroAction::Exact)).
            pub fn with_zero(self, zero: $crate::control::ZeroAction) -> Self {
                Self(self.0.with_zero(zero))
            }

            /// The same agent aiming at the sub-goal `aim` says (see
            /// [`LatentAgent::with_aim`](crate::control::LatentAgent::with_aim)).
            pub fn with_aim(
                self,
                aim: $crate::control::Aim,
                reach: f32,
            ) -> $crate::control::Result<Self> {
                Ok(Self(self.0.with_aim(aim, reach)?))
            }

            /// The same agent with hold margins (see
            /// [`LatentAgent::with_hold_margin`](crate::control::LatentAgent::with_hold_margin)).
            pub fn with_hold_margin(self, margins: Vec<f32>) -> $crate::control::Result<Self> {
                Ok(Self(self.0.with_hold_margin(margins)?))
            }

            /// The same agent leaving pull-or-hold to `judge` (see
            /// [`LatentAgent::with_judge`](crate::control::LatentAgent::with_judge)).
            pub fn with_judge(self, judge: $crate::control::Judge) -> Self {
                Self(self.0.with_judge(judge))
            }

            /// The same agent with a share of small candidate pulls (see
            /// [`LatentAgent::with_small_pulls`](crate::control::LatentAgent::with_small_pulls)).
            pub fn with_small_pulls(self, small_pulls: f32) -> $crate::control::Result<Self> {
                Ok(Self(self.0.with_small_pulls(small_pulls)?))
            }
        }

        impl $crate::control::Agent for $t {
            fn name(&self) -> String {
                self.0.name()
            }
            fn config(&self) -> serde_json::Value {
                self.0.config()
            }
            fn reset(
                &mut self,
                episode: &$crate::control::EpisodeContext,
            ) -> $crate::control::Result<()> {
                self.0.reset(episode)
            }
            fn act(
                &mut self,
                obs: &drape_envs::Observation,
            ) -> $crate::control::Result<$crate::control::Decision> {
                self.0.act(obs)
            }
            fn observe(
                &mut self,
                next: &drape_envs::Observation,
                trace: &mut $crate::control::StepTrace,
            ) -> $crate::control::Result<()> {
                self.0.observe(next, trace)
            }
        }
    };
}
pub(crate) use delegate_latent_agent;

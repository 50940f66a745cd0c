//! [`TrueDynamicsCem`]: the privileged reference planner — the cross-entropy method scoring
//! candidates by simulating them from the true simulator state (the strongest baseline of
//! SoftGym's benchmark). It gives an upper bound for learned models, and cannot run on a real
//! robot.
//!
//! Two kinds of score: the outcome against the sub-goal in the simulator's own terms
//! ([`OutcomeScore`]: −IoU of the masks by default, `true-cem`), or the outcome's squared
//! distance to the sub-goal in a model's latent space, ‖g(o′) − z_g‖² (`latent-cem:K`, the
//! *latent oracle*): the planner a perfect forward model would make with that encoder, so the
//! gap between it and `mpc:K` is what the forward model loses. How many candidates it simulates
//! is a [`SearchBudget`](super::SearchBudget).

use drape_envs::metrics::iou;
use drape_envs::{EnvState, Observation, PickPull, SimEnv, StatefulEnv};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

use super::agent::{Agent, Decision, EpisodeContext};
use super::cem::CemConfig;
use super::error::{AgentError, Result};
use super::latent::LatentModel;
use super::picks::MaskPicks;
use super::search::search;
use super::sim_search::{OutcomeScore, SearchBudget};
use super::trace::{PlanTiming, StepTrace};
use crate::model::squared_distance;

/// What the simulated outcome of a candidate is scored by.
enum Score {
    /// The outcome against the sub-goal in the simulator's terms.
    Outcome(OutcomeScore),
    /// ‖g(o′) − z_g‖² in `model`'s latent space.
    Latent {
        model: Box<dyn LatentModel>,
        /// The episode's sub-goals in the model's latent space.
        goals: Vec<Vec<f32>>,
    },
}

/// CEM over action sequences whose cost is −IoU to the active sub-goal (or the latent
/// distance, see [`TrueDynamicsCem::latent`]) after simulating the sequence in a private copy
/// of the environment, restored to the true state first.
pub struct TrueDynamicsCem {
    sim: SimEnv,
    config: CemConfig,
    score: Score,
    state: Option<EnvState>,
    context: Option<EpisodeContext>,
    rng: ChaCha8Rng,
    step: usize,
}

impl TrueDynamicsCem {
    /// A planner simulating in `sim`, an environment of the same task and settings as the one
    /// it will act in (e.g. a second `make` of the same id).
    pub fn new(sim: SimEnv, config: CemConfig) -> Result<Self> {
        config.search().validate()?;
        Ok(Self {
            sim,
            config,
            score: Score::Outcome(OutcomeScore::Iou),
            state: None,
            context: None,
            rng: ChaCha8Rng::seed_from_u64(0),
            step: 0,
        })
    }

    /// The latent oracle: the same search, scoring each simulated outcome o′ by
    /// ‖g(o′) − z_g‖² in `model`'s latent space (g: the model's encoder).
    pub fn latent(sim: SimEnv, config: CemConfig, model: Box<dyn LatentModel>) -> Result<Self> {
        let mut agent = Self::new(sim, config)?;
        agent.score = Score::Latent {
            model,
            goals: Vec::new(),
        };
        Ok(agent)
    }

    /// The same planner scoring outcomes by `score` (default [`OutcomeScore::Iou`]); the
    /// latent oracle scores in its model's latent and takes none.
    pub fn with_score(mut self, score: OutcomeScore) -> Result<Self> {
        if let Score::Latent { model, .. } = &self.score {
            return Err(AgentError::Config(format!(
                "the latent oracle scores outcomes in {}'s latent; an outcome score ({score}) is for the true-dynamics planner",
                model.label()
            )));
        }
        self.score = Score::Outcome(score);
        Ok(self)
    }

    /// The default budget's settings: 16 candidates × 2 rounds, 4 elites, one action
    /// ([`SearchBudget::default`]).
    pub fn small() -> CemConfig {
        SearchBudget::default().cem_config()
    }
}

impl Agent for TrueDynamicsCem {
    fn name(&self) -> String {
        match &self.score {
            Score::Outcome(_) => "true-dynamics-cem".into(),
            Score::Latent { model, .. } => format!("latent-cem-k{}", model.latent_size()),
        }
    }

    fn config(&self) -> Value {
        match &self.score {
            Score::Outcome(OutcomeScore::Iou) => json!({"cem": self.config, "privileged": true}),
            Score::Outcome(score) => {
                json!({"cem": self.config, "privileged": true, "score": score})
            }
            Score::Latent { model, .. } => json!({
                "cem": self.config,
                "privileged": true,
                "score": "latent",
                "model": {"label": model.label(), "k": model.latent_size()},
            }),
        }
    }

    fn privileged(&self) -> bool {
        true
    }

    fn sync_state(&mut self, state: &EnvState) -> Result<()> {
        self.state = Some(state.clone());
        Ok(())
    }

    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
        if let Score::Latent { model, goals } = &mut self.score {
            let refs: Vec<&Observation> = episode.subgoals.iter().collect();
            let flat = model.encode(&refs)?;
            *goals = flat
                .chunks(model.latent_size())
                .map(<[f32]>::to_vec)
                .collect();
        }
        self.context = Some(episode.clone());
        self.rng = ChaCha8Rng::seed_from_u64(episode.seed);
        self.state = None;
        self.step = 0;
        Ok(())
    }

    fn act(&mut self, obs: &Observation) -> Result<Decision> {
        let started = std::time::Instant::now();
        let (Some(context), Some(state)) = (&self.context, &self.state) else {
            return Err(AgentError::Episode {
                agent: self.name(),
                reason: "act() needs reset() and then sync_state() with the simulator's state before every action".into(),
            });
        };
        let stage = context.stage(self.step);
        let goal = &context.subgoals[stage];
        let total = context.subgoals.len() * context.stage_budget;
        let left = total.saturating_sub(state.elapsed_steps).max(1);
        let mut search_config = self.config.search();
        search_config.horizon = search_config.horizon.min(left);
        let h = search_config.horizon;
        let picks = MaskPicks::new(obs);
        let sim = &mut self.sim;
        let score = &self.score;
        let best = search(&search_config, &picks, &mut self.rng, |actions| {
            let mut costs = Vec::with_capacity(actions.len() / h);
            let mut outcomes = Vec::new();
            for seq in actions.chunks(h) {
                sim.set_state(state)?;
                let mut last = None;
                for a in seq {
                    let step = sim.step(&PickPull(*a))?;
                    let done = step.done();
                    last = Some(step);
                    if done {
                        break;
                    }
                }
                let last = last.expect("a sequence has at least one action");
                if let Score::Outcome(s) = score {
                    costs.push(outcome_cost(*s, &last)?);
                }
                outcomes.push(last.obs);
            }
            match score {
                Score::Outcome(_) => Ok(costs),
                Score::Latent { model, goals } => {
                    latent_costs(model.as_ref(), &outcomes, &goals[stage])
                }
            }
        })?;
        let stay_cost = match &self.score {
            Score::Outcome(OutcomeScore::Iou) => -iou(&obs.mask, &goal.mask) as f32,
            // the shape distance needs the vertices: simulate the hold
            Score::Outcome(s) => match picks.no_op() {
                Some(hold) => {
                    sim.set_state(state)?;
                    outcome_cost(*s, &sim.step(&hold)?)?
                }
                None => f32::INFINITY,
            },
            Score::Latent { model, goals } => {
                latent_costs(model.as_ref(), std::slice::from_ref(obs), &goals[stage])?[0]
            }
        };
        let no_op = picks.no_op().filter(|_| stay_cost <= best.cost);
        let action = no_op.unwrap_or(PickPull(best.sequence[0]));
        let trace = StepTrace {
            step: self.step,
            stage,
            action: action.0,
            stay: no_op.is_some(),
            cost: Some(if no_op.is_some() {
                stay_cost
            } else {
                best.cost
            }),
            hold_cost: picks.no_op().map(|_| stay_cost),
            best_cost: Some(best.cost),
            ..Default::default()
        };
        let timing = PlanTiming {
            encode_ms: 0.0,
            plan_ms: started.elapsed().as_secs_f64() * 1e3,
        };
        self.step += 1;
        self.state = None;
        Ok(Decision {
            action,
            trace,
            timing,
        })
    }
}

/// A simulated step's cost under `score`: its reward is the IoU with the active sub-goal, its
/// info the shape distance to it (read only by the scores that use it).
fn outcome_cost(score: OutcomeScore, step: &drape_envs::Step<Observation>) -> Result<f32> {
    if score == OutcomeScore::Iou {
        return Ok(score.cost(step.reward, 0.0));
    }
    let shape = step
        .info
        .get("shape_distance")
        .and_then(serde_json::Value::as_f64)
        .ok_or_else(|| {
            AgentError::Config(
                "the simulator's step info has no shape_distance; score by iou instead".into(),
            )
        })?;
    Ok(score.cost(step.reward, shape))
}

/// ‖g(o) − z_g‖² of each observation in `model`'s latent space, encoded as one batch.
fn latent_costs(
    model: &dyn LatentModel,
    outcomes: &[Observation],
    goal: &[f32],
) -> Result<Vec<f32>> {
    let refs: Vec<&Observation> = outcomes.iter().collect();
    let z = model.encode(&refs)?;
    Ok(z.chunks(model.latent_size())
        .map(|z| squared_distance(z, goal))
        .collect())
}

//! [`TrueDynamicsCem`]: the privileged reference planner — the cross-entropy method scoring
//! candidates by simulating them from the true simulator state (the strongest baseline of
//! SoftGym's benchmark). It gives an upper bound for learned models, and cannot run on a real
//! robot.

use drape_envs::metrics::iou;
use drape_envs::{EnvState, ManipEnv, Observation, PickPull};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

use super::agent::{Agent, Decision, EpisodeContext};
use super::cem::CemConfig;
use super::error::{AgentError, Result};
use super::picks::MaskPicks;
use super::search::search;
use super::trace::{PlanTiming, StepTrace};

/// CEM over action sequences whose cost is −IoU to the active sub-goal after simulating the
/// sequence in a private copy of the environment, restored to the true state first.
pub struct TrueDynamicsCem {
    sim: ManipEnv,
    config: CemConfig,
    state: Option<EnvState>,
    context: Option<EpisodeContext>,
    rng: ChaCha8Rng,
    step: usize,
}

impl TrueDynamicsCem {
    /// A planner simulating in `sim`, an environment of the same task and settings as the one
    /// it will act in (e.g. a second `make` of the same id).
    pub fn new(sim: ManipEnv, config: CemConfig) -> Result<Self> {
        config.search().validate()?;
        Ok(Self {
            sim,
            config,
            state: None,
            context: None,
            rng: ChaCha8Rng::seed_from_u64(0),
            step: 0,
        })
    }

    /// Settings used for small budgets: 16 candidates × 2 rounds, 4 elites, one action.
    pub fn small() -> CemConfig {
        CemConfig {
            population: 16,
            elites: 4,
            iterations: 2,
            horizon: 1,
        }
    }
}

impl Agent for TrueDynamicsCem {
    fn name(&self) -> String {
        "true-dynamics-cem".into()
    }

    fn config(&self) -> Value {
        json!({"cem": self.config, "privileged": true})
    }

    fn privileged(&self) -> bool {
        true
    }

    fn sync_state(&mut self, state: &EnvState) -> Result<()> {
        self.state = Some(state.clone());
        Ok(())
    }

    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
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
        let best = search(&search_config, &picks, &mut self.rng, |actions| {
            let mut costs = Vec::with_capacity(actions.len() / h);
            for seq in actions.chunks(h) {
                sim.set_state(state)?;
                let mut reward = 0.0;
                for a in seq {
                    let step = sim.step(&PickPull(*a))?;
                    reward = step.reward;
                    if step.done() {
                        break;
                    }
                }
                costs.push(-reward as f32);
            }
            Ok(costs)
        })?;
        let stay_cost = -iou(&obs.mask, &goal.mask) as f32;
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

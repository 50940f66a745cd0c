//! [`OracleAgent`]: the scripted keypoint oracle of `drape-oracle` as an agent, for the
//! tracking tasks whose sub-goals it makes by doing the task forwards (ClothFold). The other
//! tracking tasks are made in reverse (the oracle undoes the target, Algorithm 3), so its plan
//! is the opposite of what the episode asks and it does not apply to them.

use drape_envs::tasks::{Direction, TrackingTask};
use drape_envs::{EnvSpec, Observation, PickPull};
use drape_oracle::machine::{Decision as OracleDecision, StateMachine};
use serde_json::{Value, json};

use super::agent::{Agent, Decision, EpisodeContext};
use super::error::{AgentError, Result};
use super::picks::MaskPicks;

/// Runs the oracle's state machine on the observations: each stage's few pulls, then waits
/// (no-op actions) until the episode moves on to the next sub-goal.
#[derive(Debug, Clone)]
pub struct OracleAgent {
    task: TrackingTask,
    scene: drape_envs::scenes::SceneSpec,
    machine: Option<StateMachine>,
    context: Option<EpisodeContext>,
    step: usize,
    wait_until: usize,
}

impl OracleAgent {
    /// The oracle for the tracking task of `spec`.
    pub fn for_env(spec: &EnvSpec) -> Result<Self> {
        let task = spec.task.tracking.ok_or_else(|| {
            AgentError::Config(format!(
                "the oracle plans tracking tasks only; {} is a short-horizon task",
                spec.id
            ))
        })?;
        if task.direction() != Direction::Forward {
            return Err(AgentError::Config(format!(
                "the oracle does {} in reverse to make its sub-goals (it folds the target), so it cannot play it forwards; it plays the forward tasks: {}",
                task.name(),
                forward_tasks().join(", ")
            )));
        }
        Ok(Self {
            task,
            scene: spec.task.scene_spec(),
            machine: None,
            context: None,
            step: 0,
            wait_until: 0,
        })
    }

    fn wait(&self, obs: &Observation) -> PickPull {
        MaskPicks::new(obs)
            .no_op()
            .unwrap_or(PickPull::new(-1.0, -1.0, -1.0, 0.0, 0.0, 0.0))
    }
}

impl Agent for OracleAgent {
    fn name(&self) -> String {
        "oracle".into()
    }

    fn config(&self) -> Value {
        json!({"task": self.task.name()})
    }

    fn reset(&mut self, episode: &EpisodeContext) -> Result<()> {
        self.machine = None;
        self.context = Some(episode.clone());
        self.step = 0;
        self.wait_until = 0;
        Ok(())
    }

    fn act(&mut self, obs: &Observation) -> Result<Decision> {
        let Some(context) = &self.context else {
            return Err(AgentError::Episode {
                agent: self.name(),
                reason: "act() before reset()".into(),
            });
        };
        let budget = context.stage_budget;
        let stage = context.stage(self.step);
        let machine = self
            .machine
            .get_or_insert_with(|| StateMachine::new(self.task, &self.scene, obs.height()));
        let mut action = None;
        while action.is_none() && self.step >= self.wait_until {
            match machine.next(obs)? {
                OracleDecision::Act(a) => action = Some(a.action),
                OracleDecision::StageDone(s) => self.wait_until = (s + 1) * budget,
                OracleDecision::Finished => self.wait_until = usize::MAX,
            }
        }
        let stay = action.is_none();
        let action = action.unwrap_or_else(|| self.wait(obs));
        let mut decision = Decision::plain(action, self.step, stage);
        decision.trace.stay = stay;
        self.step += 1;
        Ok(decision)
    }
}

/// The tracking tasks the oracle plays forwards.
pub fn forward_tasks() -> Vec<&'static str> {
    TrackingTask::ALL
        .iter()
        .filter(|t| t.direction() == Direction::Forward)
        .map(|t| t.name())
        .collect()
}

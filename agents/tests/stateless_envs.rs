//! Agents on an env that cannot save a state (what the real cell and a bag replay are): the
//! same episode loop runs unprivileged agents with the same results as on the simulator, and
//! refuses a privileged agent with the reason.

use drape_agents::control::{
    CemConfig, EpisodeOptions, EpisodeSeeds, RandomAgent, TrueDynamicsCem, run_episode_with,
    run_stateless_episode_with,
};
use drape_envs::{
    Env, EnvConfig, EnvSpec, GoalEnv, Info, Observation, PickPull, SimEnv, Step, make,
};

const TASK: &str = "drape/FlattenRope-v0";

/// A simulated env seen only through `Env` and `GoalEnv`, as a real cell is.
struct NoStates(SimEnv);

impl Env for NoStates {
    type Obs = Observation;
    type Act = PickPull;
    type ObsSpace = drape_envs::ObservationSpace;
    type ActSpace = drape_envs::PickPullSpace;
    type Frame = Observation;

    fn reset(&mut self, seed: Option<u64>) -> drape_envs::Result<(Observation, Info)> {
        self.0.reset(seed)
    }
    fn step(&mut self, action: &PickPull) -> drape_envs::Result<Step<Observation>> {
        self.0.step(action)
    }
    fn observation_space(&self) -> Self::ObsSpace {
        self.0.observation_space()
    }
    fn action_space(&self) -> Self::ActSpace {
        self.0.action_space()
    }
    fn render(&mut self, size: usize) -> drape_envs::Result<Observation> {
        self.0.render(size)
    }
    fn spec(&self) -> Option<&EnvSpec> {
        self.0.spec()
    }
    fn elapsed_steps(&self) -> usize {
        self.0.elapsed_steps()
    }
}

impl GoalEnv for NoStates {
    fn goal(&self) -> Option<&Observation> {
        self.0.goal()
    }
}

#[test]
fn an_unprivileged_agent_runs_the_same_episode_without_states() {
    let options = EpisodeOptions {
        max_actions: Some(4),
        keep_frames: true,
    };
    let seeds = EpisodeSeeds { env: 5, agent: 6 };
    let mut sim = make(TASK, &EnvConfig::default()).unwrap();
    let with_states = run_episode_with(&mut sim, &mut RandomAgent::new(), seeds, &options).unwrap();
    let mut cell = NoStates(make(TASK, &EnvConfig::default()).unwrap());
    let without =
        run_stateless_episode_with(&mut cell, &mut RandomAgent::new(), seeds, &options).unwrap();
    assert_eq!(without.steps.len(), 4);
    assert_eq!(without.frames, with_states.frames);
    assert_eq!(without.final_iou, with_states.final_iou);
}

#[test]
fn a_privileged_agent_is_refused_with_the_reason() {
    let small = CemConfig {
        population: 2,
        elites: 1,
        iterations: 1,
        horizon: 1,
    };
    let mut agent =
        TrueDynamicsCem::new(make(TASK, &EnvConfig::default()).unwrap(), small).unwrap();
    let mut cell = NoStates(make(TASK, &EnvConfig::default()).unwrap());
    let err = run_stateless_episode_with(
        &mut cell,
        &mut agent,
        EpisodeSeeds { env: 0, agent: 0 },
        &EpisodeOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("privileged") && err.contains("simulated env"),
        "{err}"
    );
    assert_eq!(cell.elapsed_steps(), 0, "nothing was stepped");
}

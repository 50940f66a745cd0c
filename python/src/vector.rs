//! `RustVectorEnv`: `drape_envs::VectorEnv`, several envs stepped in parallel on Rust threads,
//! driven from Python (wrapped by `drape.DrapeVectorEnv`).
//!
//! Each sub-environment is wrapped in [`WithGoal`], so a step's reply carries the sub-env's
//! active goal (and on a reset its sub-goals) back from the worker thread: `VectorEnv` owns the
//! envs on their threads and has no other way to ask them.

use std::sync::{Arc, Mutex};

use drape_envs::{
    AutoReset, Env, GoalEnv, Info, Observation, ObservationSpace, PickPull, PickPullSpace, SimEnv,
    Space, Step, VectorEnv,
};
use numpy::{IntoPyArray, PyReadonlyArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rand::Rng;

use crate::convert::{ObsLayout, ObsType, actions_from_py, info_to_py};
use crate::env::{build, config};
use crate::error::env_err;

/// An observation with the goal active when it was taken and, after a reset, the episode's
/// sub-goals.
#[derive(Debug, Clone)]
pub struct GoalObs {
    /// The observation.
    pub obs: Observation,
    /// The active goal.
    pub goal: Option<Observation>,
    /// The sub-goal sequence (tracking tasks, reset replies only).
    pub subgoals: Option<Arc<Vec<Observation>>>,
}

/// The observation space of [`WithGoal`]: that of the wrapped env (the goal is not checked).
#[derive(Debug, Clone)]
pub struct GoalObsSpace(pub ObservationSpace);

impl Space<GoalObs> for GoalObsSpace {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> GoalObs {
        GoalObs {
            obs: self.0.sample(rng),
            goal: None,
            subgoals: None,
        }
    }

    fn contains(&self, value: &GoalObs) -> bool {
        self.0.contains(&value.obs)
    }

    fn shape(&self) -> Vec<usize> {
        self.0.shape()
    }
}

/// Wraps an env so that its observations carry the active goal (see [`GoalObs`]).
pub struct WithGoal(pub SimEnv);

impl WithGoal {
    fn wrap(&self, obs: Observation, with_subgoals: bool) -> GoalObs {
        let sub = self.0.subgoals();
        GoalObs {
            obs,
            goal: self.0.goal().cloned(),
            subgoals: (with_subgoals && !sub.is_empty()).then(|| Arc::new(sub.to_vec())),
        }
    }
}

impl Env for WithGoal {
    type Obs = GoalObs;
    type Act = PickPull;
    type ObsSpace = GoalObsSpace;
    type ActSpace = PickPullSpace;

    type Frame = Observation;

    fn reset(&mut self, seed: Option<u64>) -> drape_envs::Result<(GoalObs, Info)> {
        let (obs, info) = self.0.reset(seed)?;
        Ok((self.wrap(obs, true), info))
    }

    fn step(&mut self, action: &PickPull) -> drape_envs::Result<Step<GoalObs>> {
        let s = self.0.step(action)?;
        Ok(Step {
            obs: self.wrap(s.obs, false),
            reward: s.reward,
            terminated: s.terminated,
            truncated: s.truncated,
            info: s.info,
        })
    }

    fn observation_space(&self) -> GoalObsSpace {
        GoalObsSpace(self.0.observation_space())
    }

    fn action_space(&self) -> PickPullSpace {
        self.0.action_space()
    }

    fn render(&mut self, size: usize) -> drape_envs::Result<Observation> {
        self.0.render(size)
    }

    fn elapsed_steps(&self) -> usize {
        self.0.elapsed_steps()
    }
}

fn parse_mode(mode: &str) -> PyResult<AutoReset> {
    match mode {
        "next_step" | "NextStep" => Ok(AutoReset::NextStep),
        "same_step" | "SameStep" => Ok(AutoReset::SameStep),
        "disabled" | "Disabled" => Ok(AutoReset::Disabled),
        other => Err(PyValueError::new_err(format!(
            "autoreset mode '{other}' is not known; use 'next_step', 'same_step' or 'disabled'"
        ))),
    }
}

/// `num_envs` copies of one registered env on worker threads, stepped in parallel with the GIL
/// released. `reset(seed)` seeds sub-environment `i` with `seed + i`.
#[pyclass(module = "drape._drape")]
pub struct RustVectorEnv {
    env: Mutex<VectorEnv<WithGoal>>,
    num_envs: usize,
    layout: ObsLayout,
    mode: String,
}

/// Per sub-env extras a reply carries: goal and sub-goals, as Python dicts (or None).
type Extras<'py> = (
    Vec<Option<Bound<'py, PyDict>>>,
    Vec<Option<Bound<'py, PyDict>>>,
);

impl RustVectorEnv {
    fn env_mut(&mut self) -> PyResult<&mut VectorEnv<WithGoal>> {
        self.env.get_mut().map_err(|_| {
            PyRuntimeError::new_err("the vector environment panicked earlier; make a new one")
        })
    }

    fn batch<'py>(
        &self,
        py: Python<'py>,
        obs: &[GoalObs],
    ) -> PyResult<(Bound<'py, PyDict>, Extras<'py>)> {
        let frames: Vec<Observation> = obs.iter().map(|o| o.obs.clone()).collect();
        let batched = self.layout.stack_to_py(py, &frames)?;
        let mut goals = Vec::with_capacity(obs.len());
        let mut subgoals = Vec::with_capacity(obs.len());
        for o in obs {
            goals.push(
                o.goal
                    .clone()
                    .map(|g| self.layout.to_py(py, g))
                    .transpose()?,
            );
            subgoals.push(
                o.subgoals
                    .as_ref()
                    .map(|s| self.layout.stack_to_py(py, s))
                    .transpose()?,
            );
        }
        Ok((batched, (goals, subgoals)))
    }
}

#[pymethods]
impl RustVectorEnv {
    /// Builds `num_envs` copies of `id`; `autoreset` is `"next_step"` (Gymnasium's default),
    /// `"same_step"` or `"disabled"`. `max_episode_steps=None` uses the task's horizon;
    /// `obs_type` is `"sensor"` or `"image"` ([`ObsType`]). `num_threads` worker threads step
    /// them (`None`: one per sub-env up to the machine's cores; fewer threads than sub-envs
    /// share them, which evens out unequal pulls at the step's barrier).
    #[new]
    #[pyo3(signature = (id, num_envs, *, autoreset = "next_step", image_size = 64, domain_randomization = false, max_episode_steps = None, obs_type = "sensor", num_threads = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        id: &str,
        num_envs: usize,
        autoreset: &str,
        image_size: usize,
        domain_randomization: bool,
        max_episode_steps: Option<usize>,
        obs_type: &str,
        num_threads: Option<usize>,
    ) -> PyResult<Self> {
        let obs_type = ObsType::parse(obs_type)?;
        if num_envs == 0 {
            return Err(PyValueError::new_err(
                "num_envs = 0 is not allowed; use at least 1",
            ));
        }
        let mode = parse_mode(autoreset)?;
        let cfg = config(image_size, domain_randomization, max_episode_steps);
        let mut envs = Vec::with_capacity(num_envs);
        for _ in 0..num_envs {
            envs.push(Some(WithGoal(build(py, id, &cfg)?)));
        }
        let space = envs[0]
            .as_ref()
            .map(|e| e.0.observation_space())
            .ok_or_else(|| PyRuntimeError::new_err("no sub-environment was built"))?;
        let slots = Mutex::new(envs);
        if num_threads == Some(0) {
            return Err(PyValueError::new_err(
                "num_threads = 0 is not allowed; use at least 1 (or None: one per sub-env up to the cores)",
            ));
        }
        let take = |i: usize| {
            slots
                .lock()
                .ok()
                .and_then(|mut s| s.get_mut(i).and_then(Option::take))
                .ok_or(drape_envs::EnvError::WorkerLost(i))
        };
        let vector = match num_threads {
            Some(t) => VectorEnv::with_threads(num_envs, t, mode, take),
            None => VectorEnv::new(num_envs, mode, take),
        }
        .map_err(env_err)?;
        Ok(Self {
            env: Mutex::new(vector),
            num_envs,
            layout: ObsLayout::new(&space, obs_type),
            mode: autoreset.to_lowercase(),
        })
    }

    /// Number of sub-environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.num_envs
    }

    /// Image height in pixels.
    #[getter]
    fn height(&self) -> usize {
        self.layout.height
    }

    /// Image width in pixels.
    #[getter]
    fn width(&self) -> usize {
        self.layout.width
    }

    /// Largest depth value an observation may hold, in metres.
    #[getter]
    fn max_depth(&self) -> f32 {
        self.layout.max_depth
    }

    /// The autoreset mode.
    #[getter]
    fn autoreset(&self) -> &str {
        &self.mode
    }

    /// Resets every sub-environment (`seed + i` for sub-env `i`):
    /// `(obs, infos, goals, subgoals)`, the last three lists of one entry per sub-env.
    #[pyo3(signature = (seed = None))]
    #[allow(clippy::type_complexity)]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<(
        Bound<'py, PyDict>,
        Bound<'py, PyList>,
        Vec<Option<Bound<'py, PyDict>>>,
        Vec<Option<Bound<'py, PyDict>>>,
    )> {
        let env = self.env_mut()?;
        let (obs, infos) = py.detach(|| env.reset(seed)).map_err(env_err)?;
        let (batched, (goals, subgoals)) = self.batch(py, &obs)?;
        Ok((batched, infos_to_py(py, &infos)?, goals, subgoals))
    }

    /// Resets sub-environment `i` alone: `(obs, info, goal, subgoals)` of that sub-env.
    #[pyo3(signature = (i, seed = None))]
    #[allow(clippy::type_complexity)]
    fn reset_one<'py>(
        &mut self,
        py: Python<'py>,
        i: usize,
        seed: Option<u64>,
    ) -> PyResult<(
        Bound<'py, PyDict>,
        Bound<'py, PyDict>,
        Option<Bound<'py, PyDict>>,
        Option<Bound<'py, PyDict>>,
    )> {
        if i >= self.num_envs {
            return Err(PyValueError::new_err(format!(
                "sub-environment {i} does not exist; use 0 to {}",
                self.num_envs - 1
            )));
        }
        let env = self.env_mut()?;
        let (obs, info) = py.detach(|| env.reset_one(i, seed)).map_err(env_err)?;
        let layout = self.layout;
        let goal = obs.goal.map(|g| layout.to_py(py, g)).transpose()?;
        let sub = obs
            .subgoals
            .as_ref()
            .map(|s| layout.stack_to_py(py, s))
            .transpose()?;
        Ok((
            layout.to_py(py, obs.obs)?,
            info_to_py(py, &info)?,
            goal,
            sub,
        ))
    }

    /// Steps every sub-environment with its row of `actions` (float32, shape `(num_envs, 6)`):
    /// `(obs, rewards, terminated, truncated, infos, goals, subgoals, final_obs, final_infos)`
    /// (with `same_step` autoreset, an ended sub-env's info is its reset info and the ended
    /// step's info is in `final_infos`).
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'py, f32>,
    ) -> PyResult<(
        Bound<'py, PyDict>,
        Bound<'py, numpy::PyArray1<f64>>,
        Bound<'py, numpy::PyArray1<bool>>,
        Bound<'py, numpy::PyArray1<bool>>,
        Bound<'py, PyList>,
        Vec<Option<Bound<'py, PyDict>>>,
        Vec<Option<Bound<'py, PyDict>>>,
        Vec<Option<Bound<'py, PyDict>>>,
        Vec<Option<Bound<'py, PyDict>>>,
    )> {
        let actions = actions_from_py(&actions, self.num_envs)?;
        let env = self.env_mut()?;
        let vs = py.detach(|| env.step(&actions)).map_err(env_err)?;
        let (batched, (goals, subgoals)) = self.batch(py, &vs.obs)?;
        // the ended episodes' last observations, and their step infos with the ended
        // episode's goal under "goal" (as a single env's step info has it)
        let (mut finals, mut final_infos) = (Vec::new(), Vec::new());
        for (fin, info) in vs.final_obs.into_iter().zip(&vs.final_infos) {
            let (Some(fin), Some(info)) = (fin, info) else {
                finals.push(None);
                final_infos.push(None);
                continue;
            };
            let d = info_to_py(py, info)?;
            if let Some(g) = fin.goal {
                d.set_item("goal", self.layout.to_py(py, g)?)?;
            }
            finals.push(Some(self.layout.to_py(py, fin.obs)?));
            final_infos.push(Some(d));
        }
        Ok((
            batched,
            vs.rewards.into_pyarray(py),
            vs.terminated.into_pyarray(py),
            vs.truncated.into_pyarray(py),
            infos_to_py(py, &vs.infos)?,
            goals,
            subgoals,
            finals,
            final_infos,
        ))
    }
}

fn infos_to_py<'py>(py: Python<'py>, infos: &[Info]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for info in infos {
        list.append(info_to_py(py, info)?)?;
    }
    Ok(list)
}

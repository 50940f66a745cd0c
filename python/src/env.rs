//! `RustEnv`: one drape environment driven from Python (wrapped by `drape.DrapeEnv`).

use std::sync::{Mutex, MutexGuard};

use drape_envs::{Env, EnvConfig, EnvState, GoalEnv, SimEnv, StatefulEnv};
use numpy::{IntoPyArray, PyArray3, PyReadonlyArray1};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{ObsLayout, ObsType, action_from_py, info_to_py};
use crate::error::{env_err, oracle_err};

/// Builds the env registered as `id` (tracking ids with the oracle's default reference
/// demonstration) with the GIL released, since the oracle may run for seconds.
pub fn build(py: Python<'_>, id: &str, config: &EnvConfig) -> PyResult<SimEnv> {
    config.validate().map_err(env_err)?;
    py.detach(|| drape_oracle::make(id, config))
        .map_err(oracle_err)
}

/// The configuration from the keyword arguments the Python classes take.
pub fn config(
    image_size: usize,
    domain_randomization: bool,
    max_episode_steps: Option<usize>,
) -> EnvConfig {
    EnvConfig {
        domain_randomization,
        image_size,
        max_episode_steps,
    }
}

/// One environment of the registry. Every method that simulates or renders releases the GIL.
///
/// The env sits in a `Mutex` only so that the class is `Sync`, as pyo3 requires: methods that
/// change it take `&mut self` (pyo3's borrow checking already makes them exclusive) and reach
/// it through `Mutex::get_mut`, without locking.
#[pyclass(module = "drape._drape")]
pub struct RustEnv {
    env: Mutex<SimEnv>,
    id: String,
    layout: ObsLayout,
}

impl RustEnv {
    fn env_mut(&mut self) -> PyResult<&mut SimEnv> {
        self.env.get_mut().map_err(|_| {
            PyRuntimeError::new_err("the environment panicked earlier; make a new one")
        })
    }

    fn env_ref(&self) -> PyResult<MutexGuard<'_, SimEnv>> {
        self.env.lock().map_err(|_| {
            PyRuntimeError::new_err("the environment panicked earlier; make a new one")
        })
    }
}

#[pymethods]
impl RustEnv {
    /// Builds the environment `id` (`drape/SmoothCloth-v0`, …). `max_episode_steps=None` uses
    /// the task's horizon; `obs_type` is `"sensor"` or `"image"` ([`ObsType`]).
    #[new]
    #[pyo3(signature = (id, *, image_size = 64, domain_randomization = false, max_episode_steps = None, obs_type = "sensor"))]
    fn new(
        py: Python<'_>,
        id: String,
        image_size: usize,
        domain_randomization: bool,
        max_episode_steps: Option<usize>,
        obs_type: &str,
    ) -> PyResult<Self> {
        let obs_type = ObsType::parse(obs_type)?;
        let env = build(
            py,
            &id,
            &config(image_size, domain_randomization, max_episode_steps),
        )?;
        let space = env.observation_space();
        Ok(Self {
            env: Mutex::new(env),
            id,
            layout: ObsLayout::new(&space, obs_type),
        })
    }

    /// The registered id.
    #[getter]
    fn id(&self) -> &str {
        &self.id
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

    /// Starts an episode: `seed` reseeds the env's RNG, `None` continues its stream; `state`
    /// (a JSON string from `get_state`) starts from a saved state instead of a new draw.
    #[pyo3(signature = (seed = None, state = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
        state: Option<&str>,
    ) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
        let state = state.map(parse_state).transpose()?;
        let env = self.env_mut()?;
        let (obs, info) = py
            .detach(|| match &state {
                Some(state) => env.reset_from(seed, state),
                None => env.reset(seed),
            })
            .map_err(env_err)?;
        Ok((self.layout.to_py(py, obs)?, info_to_py(py, &info)?))
    }

    /// Applies one pick-and-pull action, a float32 array of shape (6,):
    /// `(obs, reward, terminated, truncated, info)`.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'py, f32>,
    ) -> PyResult<(Bound<'py, PyDict>, f64, bool, bool, Bound<'py, PyDict>)> {
        let action = action_from_py(&action)?;
        let layout = self.layout;
        let env = self.env_mut()?;
        let step = py.detach(|| env.step(&action)).map_err(env_err)?;
        Ok((
            layout.to_py(py, step.obs)?,
            step.reward,
            step.terminated,
            step.truncated,
            info_to_py(py, &step.info)?,
        ))
    }

    /// Renders the current scene as an RGB image of `size`×`size` pixels.
    fn render<'py>(&mut self, py: Python<'py>, size: usize) -> PyResult<Bound<'py, PyArray3<u8>>> {
        if !(16..=2048).contains(&size) {
            return Err(PyValueError::new_err(format!(
                "render size {size} is not allowed; use 16 to 2048 pixels"
            )));
        }
        let env = self.env_mut()?;
        let frame = py.detach(|| env.render(size)).map_err(env_err)?;
        Ok(frame.rgb.into_pyarray(py))
    }

    /// The active goal observation of the episode (`None` before the first reset).
    fn goal<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let env = self.env_ref()?;
        env.goal()
            .cloned()
            .map(|g| self.layout.to_py(py, g))
            .transpose()
    }

    /// The sub-goal sequence of a tracking episode stacked along a first axis of length M,
    /// or `None` for short-horizon tasks (and before the first reset).
    fn subgoals<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let env = self.env_ref()?;
        let sub = env.subgoals();
        if sub.is_empty() {
            return Ok(None);
        }
        self.layout.stack_to_py(py, sub).map(Some)
    }

    /// Actions per sub-goal of a tracking task, `None` for short-horizon tasks.
    fn stage_budget(&self) -> PyResult<Option<usize>> {
        Ok(self.env_ref()?.stage_budget())
    }

    /// Actions taken in the current episode.
    fn elapsed_steps(&self) -> PyResult<usize> {
        Ok(self.env_ref()?.elapsed_steps())
    }

    /// The complete state of the episode as a JSON string (restore it with `set_state` or
    /// `reset(options={"state": ...})`).
    fn get_state(&self) -> PyResult<String> {
        let state = self.env_ref()?.get_state().map_err(env_err)?;
        serde_json::to_string(&state)
            .map_err(|e| PyRuntimeError::new_err(format!("could not serialise the state: {e}")))
    }

    /// Restores a state saved by `get_state`.
    fn set_state(&mut self, py: Python<'_>, state: &str) -> PyResult<()> {
        let state = parse_state(state)?;
        let env = self.env_mut()?;
        py.detach(|| env.set_state(&state)).map_err(env_err)
    }
}

fn parse_state(text: &str) -> PyResult<EnvState> {
    serde_json::from_str(text).map_err(|e| {
        PyValueError::new_err(format!(
            "the state is not a JSON string written by get_state(): {e}"
        ))
    })
}

//! Python Gymnasium environments driven from Rust through pyo3 (cargo feature `python`), so that
//! Rust agents and tools can be pointed at any Gymnasium env, drape's own Python envs included.
//!
//! [`PythonEnv<C>`] implements [`Env`] around a Python env made by `gymnasium.make`; the
//! [`Codec`] `C` says how observations and actions cross the language border:
//! - [`GymCodec`]: any env. Observations and actions are [`GymValue`]s (arrays of `f64`,
//!   nested in dicts and tuples as the space is), spaces are [`GymSpace`]s (Box, Discrete,
//!   MultiBinary, MultiDiscrete, Dict, Tuple).
//! - [`ManipulationCodec`]: drape's envs (`drape:drape/SmoothCloth-v0`), with the native
//!   [`Observation`] and [`PickPull`] types, goals, sub-goals and exact state save/restore
//!   ([`StatefulEnv`]), so drape's own [`check_stateful_env`](crate::check_stateful_env) runs
//!   on them.
//!
//! Files: this module (the env, the [`Codec`] trait, [`activate_venv`]), [`gym`] (the generic
//! values and spaces), [`manipulation`] (drape's own types).
//!
//! Every call attaches to the interpreter (`Python::attach`); an embedding program starts it
//! once with `Python::initialize()` and, when Gymnasium lives in a virtual environment, calls
//! [`activate_venv`]. Python exceptions become [`EnvError::Python`] with the exception's text.
//!
//! ```no_run
//! use drape_envs::Env;
//! use drape_envs::gymnasium::{GymCodec, PythonEnv, activate_venv};
//! pyo3::Python::initialize();
//! activate_venv(std::path::Path::new(".venv"))?;
//! let mut env = PythonEnv::<GymCodec>::make("CartPole-v1")?;
//! let (obs, _) = env.reset(Some(0))?;
//! # Ok::<(), drape_envs::EnvError>(())
//! ```

use std::path::Path;

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::env::{Env, GoalEnv, Info, StatefulEnv, Step};
use crate::error::{EnvError, Result};
use crate::manipulation::EnvState;
use crate::obs::Observation;
use crate::space::Space;

pub mod gym;
pub mod manipulation;

pub use gym::{GymCodec, GymSpace, GymValue};
pub use manipulation::ManipulationCodec;

pub(crate) fn py_err(e: PyErr) -> EnvError {
    Python::attach(|py| {
        let text = e.to_string();
        let tb = e
            .traceback(py)
            .and_then(|t| t.format().ok())
            .unwrap_or_default();
        EnvError::Python(if tb.is_empty() {
            text
        } else {
            format!("{text}\n{tb}")
        })
    })
}

/// Adds the site-packages folder of the virtual environment `venv` (for the running Python
/// version) to the embedded interpreter's import path, as activating it would.
pub fn activate_venv(venv: &Path) -> Result<()> {
    Python::attach(|py| {
        let sys = py.import("sys").map_err(py_err)?;
        let version: (u8, u8) = sys
            .getattr("version_info")
            .and_then(|v| Ok((v.get_item(0)?.extract()?, v.get_item(1)?.extract()?)))
            .map_err(py_err)?;
        let site = venv
            .join("lib")
            .join(format!("python{}.{}", version.0, version.1))
            .join("site-packages");
        if !site.is_dir() {
            return Err(EnvError::Config(format!(
                "{} has no site-packages for Python {}.{} (looked for {}); make the venv with that Python",
                venv.display(),
                version.0,
                version.1,
                site.display()
            )));
        }
        py.import("site")
            .and_then(|s| s.call_method1("addsitedir", (site.to_string_lossy().as_ref(),)))
            .map_err(py_err)?;
        Ok(())
    })
}

/// How observations, actions and spaces of a Python env map to Rust types.
pub trait Codec: Send + 'static {
    /// The Rust observation type.
    type Obs: Clone + Send;
    /// The Rust action type.
    type Act: Clone + Send;
    /// The Rust observation space.
    type ObsSpace: Space<Self::Obs> + Clone + Send;
    /// The Rust action space.
    type ActSpace: Space<Self::Act> + Clone + Send;
    /// Reads the env's `observation_space`.
    fn observation_space(space: &Bound<'_, PyAny>) -> Result<Self::ObsSpace>;
    /// Reads the env's `action_space`.
    fn action_space(space: &Bound<'_, PyAny>) -> Result<Self::ActSpace>;
    /// Converts an observation.
    fn obs_from_py(obs: &Bound<'_, PyAny>, space: &Self::ObsSpace) -> Result<Self::Obs>;
    /// Converts an action into what the env's `step` takes.
    fn act_to_py<'py>(
        py: Python<'py>,
        act: &Self::Act,
        space: &Self::ActSpace,
    ) -> Result<Bound<'py, PyAny>>;
}

/// A Python Gymnasium env behind the [`Env`] trait.
///
/// `info` comes back as JSON (numbers, strings, lists, dicts; numpy values through `tolist`;
/// anything else as its `repr`). An `info["goal"]` / `info["subgoals"]` (drape's envs) become
/// [`GoalEnv::goal`] / [`GoalEnv::subgoals`] and are left out of the JSON.
pub struct PythonEnv<C: Codec> {
    env: Py<PyAny>,
    obs_space: C::ObsSpace,
    act_space: C::ActSpace,
    elapsed: usize,
    goal: Option<C::Obs>,
    subgoals: Vec<C::Obs>,
}

impl<C: Codec> std::fmt::Debug for PythonEnv<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PythonEnv")
            .field("env", &self.env)
            .field("elapsed", &self.elapsed)
            .finish()
    }
}

impl<C: Codec> PythonEnv<C> {
    /// `gymnasium.make(id)`; `"module:Id"` imports `module` first (e.g.
    /// `"drape:drape/SmoothCloth-v0"`, which registers drape's ids).
    pub fn make(id: &str) -> Result<Self> {
        Self::make_with(id, &serde_json::Map::new())
    }

    /// `gymnasium.make(id, **kwargs)`, the keyword arguments given as JSON.
    pub fn make_with(
        id: &str,
        kwargs: &serde_json::Map<String, serde_json::Value>,
    ) -> Result<Self> {
        Python::attach(|py| {
            let gym = py.import("gymnasium").map_err(py_err)?;
            let json = py.import("json").map_err(py_err)?;
            let text = serde_json::Value::Object(kwargs.clone()).to_string();
            let kw = json.call_method1("loads", (text,)).map_err(py_err)?;
            let kw = kw.cast::<PyDict>().map_err(|e| py_err(e.into()))?;
            let env = gym.call_method("make", (id,), Some(kw)).map_err(py_err)?;
            Self::from_py(env.unbind())
        })
    }

    /// Wraps an env object made in Python.
    pub fn from_py(env: Py<PyAny>) -> Result<Self> {
        Python::attach(|py| {
            let e = env.bind(py);
            let obs_space = C::observation_space(&e.getattr("observation_space").map_err(py_err)?)?;
            let act_space = C::action_space(&e.getattr("action_space").map_err(py_err)?)?;
            Ok(Self {
                env,
                obs_space,
                act_space,
                elapsed: 0,
                goal: None,
                subgoals: Vec::new(),
            })
        })
    }

    /// The Python env object.
    pub fn py_env(&self) -> &Py<PyAny> {
        &self.env
    }

    /// Takes the goal and sub-goals out of `info` and converts the rest to JSON.
    fn take_info(&mut self, info: &Bound<'_, PyAny>, reset: bool) -> Result<Info> {
        let py = info.py();
        let d = info
            .cast::<PyDict>()
            .map_err(|e| py_err(e.into()))?
            .copy()
            .map_err(py_err)?;
        if let Some(goal) = d.get_item("goal").map_err(py_err)? {
            self.goal = if goal.is_none() {
                None
            } else {
                Some(C::obs_from_py(&goal, &self.obs_space)?)
            };
            d.del_item("goal").map_err(py_err)?;
        }
        if reset {
            self.subgoals.clear();
        }
        if let Some(sub) = d.get_item("subgoals").map_err(py_err)? {
            let stacked = sub.cast::<PyDict>().map_err(|e| py_err(e.into()))?;
            let m = stacked
                .get_item("rgb")
                .map_err(py_err)?
                .map(|a| a.len())
                .transpose()
                .map_err(py_err)?
                .unwrap_or(0);
            self.subgoals.clear();
            for i in 0..m {
                let one = PyDict::new(py);
                for (k, v) in stacked.iter() {
                    one.set_item(k, v.get_item(i).map_err(py_err)?)
                        .map_err(py_err)?;
                }
                self.subgoals
                    .push(C::obs_from_py(one.as_any(), &self.obs_space)?);
            }
            d.del_item("subgoals").map_err(py_err)?;
        }
        match json_from_py(d.as_any())? {
            serde_json::Value::Object(m) => Ok(m),
            _ => Ok(Info::new()),
        }
    }
}

/// A Python value as JSON (see [`PythonEnv`]).
pub fn json_from_py(v: &Bound<'_, PyAny>) -> Result<serde_json::Value> {
    use serde_json::Value;
    if v.is_none() {
        return Ok(Value::Null);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(v.extract().map_err(py_err)?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(match v.extract::<i64>() {
            Ok(i) => Value::from(i),
            Err(_) => Value::String(v.str().map_err(py_err)?.to_string()),
        });
    }
    if v.is_instance_of::<PyFloat>() {
        let f: f64 = v.extract().map_err(py_err)?;
        return Ok(serde_json::Number::from_f64(f).map_or(Value::Null, Value::Number));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::String(v.extract().map_err(py_err)?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut m = serde_json::Map::new();
        for (k, item) in d.iter() {
            m.insert(k.str().map_err(py_err)?.to_string(), json_from_py(&item)?);
        }
        return Ok(Value::Object(m));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        return v
            .try_iter()
            .map_err(py_err)?
            .map(|item| json_from_py(&item.map_err(py_err)?))
            .collect::<Result<Vec<_>>>()
            .map(Value::Array);
    }
    // numpy arrays and scalars
    if v.hasattr("tolist").map_err(py_err)? {
        return json_from_py(&v.call_method0("tolist").map_err(py_err)?);
    }
    Ok(Value::String(v.repr().map_err(py_err)?.to_string()))
}

impl<C: Codec> PythonEnv<C> {
    /// Calls the env's `reset(seed=…, options=…)`; `state` becomes `options={"state": JSON}`.
    fn reset_with(&mut self, seed: Option<u64>, state: Option<&str>) -> Result<(C::Obs, Info)> {
        Python::attach(|py| {
            let kw = PyDict::new(py);
            kw.set_item("seed", seed).map_err(py_err)?;
            if let Some(text) = state {
                let opts = PyDict::new(py);
                opts.set_item("state", text).map_err(py_err)?;
                kw.set_item("options", opts).map_err(py_err)?;
            }
            let out = self
                .env
                .bind(py)
                .call_method("reset", (), Some(&kw))
                .map_err(py_err)?;
            let (obs, info): (Bound<'_, PyAny>, Bound<'_, PyAny>) =
                out.extract().map_err(py_err)?;
            let obs = C::obs_from_py(&obs, &self.obs_space)?;
            let info = self.take_info(&info, true)?;
            self.elapsed = 0;
            Ok((obs, info))
        })
    }
}

impl<C: Codec> Env for PythonEnv<C> {
    type Obs = C::Obs;
    type Act = C::Act;
    type ObsSpace = C::ObsSpace;
    type ActSpace = C::ActSpace;
    /// The RGB picture (height × width × 3) the env's `render()` returns.
    type Frame = ndarray::Array3<u8>;

    fn reset(&mut self, seed: Option<u64>) -> Result<(C::Obs, Info)> {
        self.reset_with(seed, None)
    }

    fn step(&mut self, action: &C::Act) -> Result<Step<C::Obs>> {
        Python::attach(|py| {
            let a = C::act_to_py(py, action, &self.act_space)?;
            let out = self
                .env
                .bind(py)
                .call_method1("step", (a,))
                .map_err(py_err)?;
            let (obs, reward, terminated, truncated, info): (
                Bound<'_, PyAny>,
                f64,
                bool,
                bool,
                Bound<'_, PyAny>,
            ) = out.extract().map_err(py_err)?;
            let obs = C::obs_from_py(&obs, &self.obs_space)?;
            let info = self.take_info(&info, false)?;
            self.elapsed += 1;
            Ok(Step {
                obs,
                reward,
                terminated,
                truncated,
                info,
            })
        })
    }

    fn observation_space(&self) -> C::ObsSpace {
        self.obs_space.clone()
    }

    fn action_space(&self) -> C::ActSpace {
        self.act_space.clone()
    }

    /// Calls the env's `render()`, which must return an RGB array: make the env with
    /// `render_mode="rgb_array"` (`PythonEnv::make_with`). `size` is ignored: the Python env
    /// decides its frame size.
    fn render(&mut self, _size: usize) -> Result<ndarray::Array3<u8>> {
        Python::attach(|py| {
            let frame = self.env.bind(py).call_method0("render").map_err(py_err)?;
            if frame.is_none() {
                return Err(EnvError::Python(
                    "render() returned None: make the env with render_mode=\"rgb_array\" (PythonEnv::make_with(id, {\"render_mode\": \"rgb_array\"}))".into(),
                ));
            }
            let array = frame
                .cast::<numpy::PyArray3<u8>>()
                .map_err(|_| {
                    EnvError::Python(
                        "render() did not return a height × width × 3 uint8 array; use render_mode=\"rgb_array\"".into(),
                    )
                })?;
            Ok(numpy::PyArrayMethods::to_owned_array(array))
        })
    }

    fn elapsed_steps(&self) -> usize {
        self.elapsed
    }
}

/// An `info["goal"]` / `info["subgoals"]` of the Python env (drape's envs) become the goal and
/// sub-goals; envs without them have none.
impl<C: Codec> GoalEnv for PythonEnv<C> {
    fn goal(&self) -> Option<&C::Obs> {
        self.goal.as_ref()
    }

    fn subgoals(&self) -> &[C::Obs] {
        &self.subgoals
    }

    fn stage_budget(&self) -> Option<usize> {
        Python::attach(|py| {
            self.env
                .bind(py)
                .getattr("unwrapped")
                .and_then(|u| u.getattr("stage_budget"))
                .and_then(|b| b.extract())
                .ok()
                .flatten()
        })
    }
}

/// drape's own Python envs save and restore [`EnvState`]s (as JSON through the env's
/// `unwrapped.get_state()` / `set_state()` and `reset(options={"state": …})`). Other Gymnasium
/// envs have no such interface, so only the [`ManipulationCodec`] adapter is a [`StatefulEnv`].
impl StatefulEnv for PythonEnv<ManipulationCodec> {
    type State = EnvState;

    fn get_state(&self) -> Result<EnvState> {
        Python::attach(|py| {
            let text: String = self
                .env
                .bind(py)
                .getattr("unwrapped")
                .and_then(|u| u.call_method0("get_state"))
                .and_then(|s| s.extract())
                .map_err(py_err)?;
            serde_json::from_str(&text).map_err(|e| EnvError::StateMismatch(e.to_string()))
        })
    }

    fn set_state(&mut self, state: &EnvState) -> Result<()> {
        let text = state_json(state)?;
        Python::attach(|py| {
            self.env
                .bind(py)
                .getattr("unwrapped")
                .and_then(|u| u.call_method1("set_state", (text,)))
                .map_err(py_err)?;
            Ok(())
        })?;
        self.elapsed = state.elapsed_steps;
        Ok(())
    }

    fn reset_from(&mut self, seed: Option<u64>, state: &EnvState) -> Result<(Observation, Info)> {
        let text = state_json(state)?;
        let start = self.reset_with(seed, Some(&text))?;
        self.elapsed = state.elapsed_steps;
        Ok(start)
    }
}

fn state_json(state: &EnvState) -> Result<String> {
    serde_json::to_string(state).map_err(|e| EnvError::StateMismatch(e.to_string()))
}

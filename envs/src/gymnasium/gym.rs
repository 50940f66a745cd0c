//! The generic side of the Python adapter: any Gymnasium value and space as [`GymValue`] and
//! [`GymSpace`], and [`GymCodec`], which carries them across.

use std::collections::BTreeMap;

use ndarray::{ArrayD, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, ToPyArray};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use super::{Codec, py_err};
use crate::error::{EnvError, Result};
use crate::space::Space;

/// A value of a Gymnasium space in a generic form: numbers as `f64` arrays (a scalar is a
/// 0-dimensional array), nested as the space is.
#[derive(Debug, Clone, PartialEq)]
pub enum GymValue {
    /// A `Box`, `Discrete`, `MultiBinary` or `MultiDiscrete` value.
    Array(ArrayD<f64>),
    /// A `Dict` value.
    Dict(BTreeMap<String, GymValue>),
    /// A `Tuple` value.
    Tuple(Vec<GymValue>),
}

impl GymValue {
    /// The array of an `Array` value.
    pub fn as_array(&self) -> Option<&ArrayD<f64>> {
        match self {
            GymValue::Array(a) => Some(a),
            _ => None,
        }
    }
}

/// A Gymnasium space in a generic form.
// `Box` is larger than the other variants; a space is built once per env, so that costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum GymSpace {
    /// `Box(low, high, shape, dtype)`.
    Box {
        /// Lower bounds.
        low: ArrayD<f64>,
        /// Upper bounds.
        high: ArrayD<f64>,
        /// The numpy dtype name, e.g. `float32`, `uint8`.
        dtype: String,
    },
    /// `Discrete(n, start)`: the integers `start..start + n`.
    Discrete {
        /// Number of values.
        n: i64,
        /// The smallest value.
        start: i64,
    },
    /// `MultiBinary(shape)`.
    MultiBinary {
        /// The shape.
        shape: Vec<usize>,
    },
    /// `MultiDiscrete(nvec)`: component `i` in `0..nvec[i]`.
    MultiDiscrete {
        /// Number of values of each component.
        nvec: Vec<i64>,
    },
    /// `Dict` of named sub-spaces.
    Dict(BTreeMap<String, GymSpace>),
    /// `Tuple` of sub-spaces.
    Tuple(Vec<GymSpace>),
}

impl GymSpace {
    /// Reads a Gymnasium space object.
    pub fn from_py(space: &Bound<'_, PyAny>) -> Result<Self> {
        let py = space.py();
        let spaces = py.import("gymnasium.spaces").map_err(py_err)?;
        let is = |name: &str| -> Result<bool> {
            let cls = spaces.getattr(name).map_err(py_err)?;
            space.is_instance(&cls).map_err(py_err)
        };
        let array = |attr: &str| -> Result<ArrayD<f64>> {
            to_f64_array(&space.getattr(attr).map_err(py_err)?)
        };
        if is("Box")? {
            let dtype: String = space
                .getattr("dtype")
                .and_then(|d| d.str())
                .map(|s| s.to_string())
                .map_err(py_err)?;
            Ok(GymSpace::Box {
                low: array("low")?,
                high: array("high")?,
                dtype,
            })
        } else if is("Discrete")? {
            let get = |a: &str| -> Result<i64> {
                space
                    .getattr(a)
                    .and_then(|v| v.call_method0("item"))
                    .or_else(|_| space.getattr(a))
                    .and_then(|v| v.extract())
                    .map_err(py_err)
            };
            Ok(GymSpace::Discrete {
                n: get("n")?,
                start: get("start")?,
            })
        } else if is("MultiBinary")? {
            let shape: Vec<usize> = space
                .getattr("shape")
                .and_then(|s| s.extract())
                .map_err(py_err)?;
            Ok(GymSpace::MultiBinary { shape })
        } else if is("MultiDiscrete")? {
            let nvec = array("nvec")?.iter().map(|&v| v as i64).collect();
            Ok(GymSpace::MultiDiscrete { nvec })
        } else if is("Dict")? {
            let items = space.getattr("spaces").map_err(py_err)?;
            let items = items.cast::<PyDict>().map_err(|e| py_err(e.into()))?;
            let mut out = BTreeMap::new();
            for (k, v) in items.iter() {
                out.insert(k.str().map_err(py_err)?.to_string(), GymSpace::from_py(&v)?);
            }
            Ok(GymSpace::Dict(out))
        } else if is("Tuple")? {
            let items = space.getattr("spaces").map_err(py_err)?;
            let mut out = Vec::new();
            for v in items.try_iter().map_err(py_err)? {
                out.push(GymSpace::from_py(&v.map_err(py_err)?)?);
            }
            Ok(GymSpace::Tuple(out))
        } else {
            Err(EnvError::Python(format!(
                "space {} is not supported; supported are Box, Discrete, MultiBinary, MultiDiscrete, Dict and Tuple",
                space.repr().map(|r| r.to_string()).unwrap_or_default()
            )))
        }
    }

    /// `value` as the Python object the space holds (numpy arrays of the space's dtype, ints
    /// for `Discrete`, dicts and tuples).
    pub fn to_py<'py>(&self, py: Python<'py>, value: &GymValue) -> Result<Bound<'py, PyAny>> {
        let mismatch = || {
            EnvError::Config(format!(
                "value {value:?} does not have the structure of the space {self:?}"
            ))
        };
        match (self, value) {
            (GymSpace::Discrete { .. }, GymValue::Array(a)) => {
                let v = a.iter().next().ok_or_else(mismatch)?;
                Ok(pyo3::types::PyInt::new(py, v.round() as i64).into_any())
            }
            (GymSpace::Box { dtype, .. }, GymValue::Array(a)) => array_as(py, a, dtype),
            (GymSpace::MultiBinary { .. }, GymValue::Array(a)) => array_as(py, a, "int8"),
            (GymSpace::MultiDiscrete { .. }, GymValue::Array(a)) => array_as(py, a, "int64"),
            (GymSpace::Dict(spaces), GymValue::Dict(values)) => {
                let d = PyDict::new(py);
                for (k, s) in spaces {
                    let v = values.get(k).ok_or_else(mismatch)?;
                    d.set_item(k, s.to_py(py, v)?).map_err(py_err)?;
                }
                Ok(d.into_any())
            }
            (GymSpace::Tuple(spaces), GymValue::Tuple(values)) if spaces.len() == values.len() => {
                let items = spaces
                    .iter()
                    .zip(values)
                    .map(|(s, v)| s.to_py(py, v))
                    .collect::<Result<Vec<_>>>()?;
                Ok(PyTuple::new(py, items).map_err(py_err)?.into_any())
            }
            _ => Err(mismatch()),
        }
    }
}

fn array_as<'py>(py: Python<'py>, a: &ArrayD<f64>, dtype: &str) -> Result<Bound<'py, PyAny>> {
    a.to_pyarray(py)
        .call_method1("astype", (dtype,))
        .map_err(py_err)
}

/// Any array-like Python value as an `f64` array.
pub(crate) fn to_f64_array(value: &Bound<'_, PyAny>) -> Result<ArrayD<f64>> {
    let py = value.py();
    let np = py.import("numpy").map_err(py_err)?;
    let arr = np
        .call_method1("asarray", (value, "float64"))
        .map_err(py_err)?;
    let arr = arr
        .cast::<PyArrayDyn<f64>>()
        .map_err(|e| py_err(e.into()))?;
    Ok(arr.readonly().as_array().to_owned())
}

impl Space<GymValue> for GymSpace {
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> GymValue {
        match self {
            GymSpace::Box { low, high, dtype } => {
                let integer = !dtype.starts_with("float");
                GymValue::Array(ndarray::Zip::from(low).and(high).map_collect(|&l, &h| {
                    let v = match (l.is_finite(), h.is_finite()) {
                        (true, true) => rng.random_range(l..=h),
                        (true, false) => l + rng.sample::<f64, _>(rand_distr::Exp1),
                        (false, true) => h - rng.sample::<f64, _>(rand_distr::Exp1),
                        (false, false) => StandardNormal.sample(rng),
                    };
                    if integer { v.floor().clamp(l, h) } else { v }
                }))
            }
            GymSpace::Discrete { n, start } => GymValue::Array(ArrayD::from_elem(
                IxDyn(&[]),
                (start + rng.random_range(0..(*n).max(1))) as f64,
            )),
            GymSpace::MultiBinary { shape } => {
                GymValue::Array(ArrayD::from_shape_fn(IxDyn(shape), |_| {
                    rng.random_range(0..=1) as f64
                }))
            }
            GymSpace::MultiDiscrete { nvec } => GymValue::Array(
                ArrayD::from_shape_vec(
                    IxDyn(&[nvec.len()]),
                    nvec.iter()
                        .map(|&n| rng.random_range(0..n.max(1)) as f64)
                        .collect(),
                )
                .expect("shape matches"),
            ),
            GymSpace::Dict(spaces) => GymValue::Dict(
                spaces
                    .iter()
                    .map(|(k, s)| (k.clone(), s.sample(rng)))
                    .collect(),
            ),
            GymSpace::Tuple(spaces) => {
                GymValue::Tuple(spaces.iter().map(|s| s.sample(rng)).collect())
            }
        }
    }

    fn contains(&self, value: &GymValue) -> bool {
        match (self, value) {
            (GymSpace::Box { low, high, .. }, GymValue::Array(a)) => {
                a.shape() == low.shape()
                    && ndarray::Zip::from(a)
                        .and(low)
                        .and(high)
                        .all(|&v, &l, &h| !v.is_nan() && v >= l && v <= h)
            }
            (GymSpace::Discrete { n, start }, GymValue::Array(a)) => {
                a.len() == 1
                    && a.iter()
                        .all(|&v| v.fract() == 0.0 && v >= *start as f64 && v < (start + n) as f64)
            }
            (GymSpace::MultiBinary { shape }, GymValue::Array(a)) => {
                a.shape() == shape.as_slice() && a.iter().all(|&v| v == 0.0 || v == 1.0)
            }
            (GymSpace::MultiDiscrete { nvec }, GymValue::Array(a)) => {
                a.len() == nvec.len()
                    && a.iter()
                        .zip(nvec)
                        .all(|(&v, &n)| v.fract() == 0.0 && v >= 0.0 && v < n as f64)
            }
            (GymSpace::Dict(spaces), GymValue::Dict(values)) => {
                spaces.len() == values.len()
                    && spaces
                        .iter()
                        .all(|(k, s)| values.get(k).is_some_and(|v| s.contains(v)))
            }
            (GymSpace::Tuple(spaces), GymValue::Tuple(values)) => {
                spaces.len() == values.len()
                    && spaces.iter().zip(values).all(|(s, v)| s.contains(v))
            }
            _ => false,
        }
    }

    fn shape(&self) -> Vec<usize> {
        match self {
            GymSpace::Box { low, .. } => low.shape().to_vec(),
            GymSpace::Discrete { .. } => vec![],
            GymSpace::MultiBinary { shape } => shape.clone(),
            GymSpace::MultiDiscrete { nvec } => vec![nvec.len()],
            GymSpace::Dict(s) => vec![s.len()],
            GymSpace::Tuple(s) => vec![s.len()],
        }
    }
}

/// Any Gymnasium env, through [`GymValue`] and [`GymSpace`].
#[derive(Debug, Clone, Copy)]
pub struct GymCodec;

impl Codec for GymCodec {
    type Obs = GymValue;
    type Act = GymValue;
    type ObsSpace = GymSpace;
    type ActSpace = GymSpace;

    fn observation_space(space: &Bound<'_, PyAny>) -> Result<GymSpace> {
        GymSpace::from_py(space)
    }

    fn action_space(space: &Bound<'_, PyAny>) -> Result<GymSpace> {
        GymSpace::from_py(space)
    }

    fn obs_from_py(obs: &Bound<'_, PyAny>, space: &GymSpace) -> Result<GymValue> {
        value_from_py(obs, space)
    }

    fn act_to_py<'py>(
        py: Python<'py>,
        act: &GymValue,
        space: &GymSpace,
    ) -> Result<Bound<'py, PyAny>> {
        space.to_py(py, act)
    }
}

fn value_from_py(obs: &Bound<'_, PyAny>, space: &GymSpace) -> Result<GymValue> {
    match space {
        GymSpace::Dict(spaces) => {
            let mut out = BTreeMap::new();
            for (k, s) in spaces {
                let item = obs.get_item(k).map_err(py_err)?;
                out.insert(k.clone(), value_from_py(&item, s)?);
            }
            Ok(GymValue::Dict(out))
        }
        GymSpace::Tuple(spaces) => spaces
            .iter()
            .enumerate()
            .map(|(i, s)| value_from_py(&obs.get_item(i).map_err(py_err)?, s))
            .collect::<Result<Vec<_>>>()
            .map(GymValue::Tuple),
        _ => to_f64_array(obs).map(GymValue::Array),
    }
}

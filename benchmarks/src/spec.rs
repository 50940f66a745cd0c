//! Agents as named on the command line and in result records:
//!
//! | spec | agent |
//! |---|---|
//! | `random` | [`RandomAgent`] |
//! | `mpc:8` | [`MpcAgent`] with the shipped model of latent size 8 for the task's scene |
//! | `cem:8` | [`CemAgent`] with that model |
//! | `hybrid-prox:8,32` | [`HybridAgent`], G-prox, models k = 8 → 32, ε calibrated from the k = 8 model's `latent_scale.json` ([`HybridConfig::calibrated`]) |
//! | `hybrid-conv=1:8,64` | [`HybridAgent`], G-conv with ε = 1 given (the thesis's value) |
//! | `true-cem` | [`TrueDynamicsCem`] (privileged: simulates the true state, scores by IoU) |
//! | `latent-cem:8` | [`TrueDynamicsCem::latent`] (privileged: simulates the true state, scores in model 8's latent) |
//! | `oracle` | [`OracleAgent`] (the forward tracking task ClothFold) |
//!
//! The latent planners (`mpc`, `cem`, `hybrid-…`) take a suffix `/zero=MODE` that says how the
//! zero action is scored ([`ZeroAction`]): `exact` (the default, written without the suffix),
//! `model` (the thesis's Algorithm 2) or `relative`, e.g. `mpc:8/zero=model`.
//!
//! Models are found in the models folder as `<scene>-k<k>-c<channels>` (RGB-D preferred, then
//! RGB, then depth).

use std::fmt;
use std::path::{Path, PathBuf};

use drape_agents::control::{
    Agent, CemAgent, CemConfig, CfmLatent, Criterion, HybridAgent, HybridConfig, LatentModel,
    MpcAgent, MpcConfig, OracleAgent, RandomAgent, TrueDynamicsCem, ZeroAction,
};
use drape_agents::train::{LatentScale, SCALE_FILE};
use drape_envs::scenes::SceneKind;
use drape_envs::{EnvConfig, EnvSpec};

use crate::error::{BenchError, Result};

/// An agent of the benchmark.
#[derive(Debug, Clone, PartialEq)]
pub enum AgentSpec {
    /// Random picks on the object, random pulls.
    Random,
    /// Random-shooting latent MPC with one model.
    Mpc {
        /// Latent size.
        k: usize,
        /// How the zero action is scored.
        zero: ZeroAction,
    },
    /// CEM in one model's latent space.
    Cem {
        /// Latent size.
        k: usize,
        /// How the zero action is scored.
        zero: ZeroAction,
    },
    /// The coarse-to-fine hybrid controller.
    Hybrid {
        /// G-prox or G-conv.
        criterion: Criterion,
        /// ε, or the thesis's default for the criterion.
        epsilon: Option<f32>,
        /// Latent sizes, coarse → fine.
        ks: Vec<usize>,
        /// How the zero action is scored.
        zero: ZeroAction,
    },
    /// Privileged CEM through the true simulator, scored by IoU to the goal.
    TrueCem,
    /// Privileged CEM through the true simulator, scored by the squared latent distance of
    /// the simulated outcome to the goal in one model's latent space: what a perfect forward
    /// model would give with that encoder.
    LatentCem {
        /// Latent size.
        k: usize,
    },
    /// The scripted oracle (tracking tasks).
    Oracle,
}

impl std::str::FromStr for AgentSpec {
    type Err = BenchError;

    fn from_str(text: &str) -> Result<Self> {
        let bad =
            |why: &str| BenchError::Usage(format!("agent '{text}': {why}; use {AGENT_SPELLINGS}"));
        let (text_without_zero, zero) = match text.split_once("/zero=") {
            Some((spec, mode)) => (
                spec,
                Some(
                    mode.parse::<ZeroAction>()
                        .map_err(|e| bad(&e.to_string()))?,
                ),
            ),
            None => (text, None),
        };
        let (head, ks) = match text_without_zero.split_once(':') {
            Some((h, ks)) => (h, Some(ks)),
            None => (text, None),
        };
        let ks = ks
            .map(|ks| {
                ks.split(',')
                    .map(|k| {
                        k.trim()
                            .parse::<usize>()
                            .map_err(|_| bad("latent sizes are whole numbers"))
                    })
                    .collect::<Result<Vec<_>>>()
            })
            .transpose()?;
        let (kind, epsilon) = match head.split_once('=') {
            Some((kind, e)) => (
                kind,
                Some(e.parse::<f32>().map_err(|_| bad("ε must be a number"))?),
            ),
            None => (head, None),
        };
        let one = |ks: Option<Vec<usize>>| match ks.as_deref() {
            Some([k]) => Ok(*k),
            _ => Err(bad("give exactly one latent size, e.g. mpc:8")),
        };
        let latent_planner = matches!(kind, "mpc" | "cem" | "hybrid-prox" | "hybrid-conv");
        if zero.is_some() && !latent_planner {
            return Err(bad(
                "only the latent planners (mpc, cem, hybrid-…) take /zero=MODE",
            ));
        }
        let zero = zero.unwrap_or_default();
        let spec = match kind {
            "random" | "true-cem" | "oracle" if ks.is_none() && epsilon.is_none() => match kind {
                "random" => Self::Random,
                "true-cem" => Self::TrueCem,
                _ => Self::Oracle,
            },
            "mpc" if epsilon.is_none() => Self::Mpc { k: one(ks)?, zero },
            "cem" if epsilon.is_none() => Self::Cem { k: one(ks)?, zero },
            "latent-cem" if epsilon.is_none() => Self::LatentCem { k: one(ks)? },
            "hybrid-prox" | "hybrid-conv" => {
                let ks = ks
                    .filter(|k| k.len() >= 2)
                    .ok_or_else(|| bad("a hybrid needs at least two latent sizes, coarse first"))?;
                if ks.windows(2).any(|w| w[0] >= w[1]) {
                    return Err(bad("latent sizes must grow from coarse to fine"));
                }
                let criterion = if kind == "hybrid-prox" {
                    Criterion::Prox
                } else {
                    Criterion::Conv
                };
                Self::Hybrid {
                    criterion,
                    epsilon,
                    ks,
                    zero,
                }
            }
            _ => return Err(bad("unknown agent")),
        };
        Ok(spec)
    }
}

impl fmt::Display for AgentSpec {
    /// The canonical spelling (what result records store).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Random => write!(f, "random"),
            Self::Mpc { k, .. } => write!(f, "mpc:{k}"),
            Self::Cem { k, .. } => write!(f, "cem:{k}"),
            Self::Hybrid {
                criterion,
                epsilon,
                ks,
                ..
            } => {
                let c = match criterion {
                    Criterion::Prox => "prox",
                    Criterion::Conv => "conv",
                };
                let ks: Vec<String> = ks.iter().map(usize::to_string).collect();
                match epsilon {
                    Some(e) => write!(f, "hybrid-{c}={e}:{}", ks.join(",")),
                    None => write!(f, "hybrid-{c}:{}", ks.join(",")),
                }
            }
            Self::TrueCem => write!(f, "true-cem"),
            Self::LatentCem { k } => write!(f, "latent-cem:{k}"),
            Self::Oracle => write!(f, "oracle"),
        }?;
        match self.zero() {
            Some(z) if z != ZeroAction::Exact => write!(f, "/zero={z}"),
            _ => Ok(()),
        }
    }
}

/// An agent spec as part of a file name (rollout GIFs, plots): the characters that mean
/// something in specs (`:` `,` `=` `/`) become `_`, e.g. `mpc:8/zero=model` → `mpc_8_zero_model`.
pub fn file_stem(spec: &str) -> String {
    spec.replace([':', ',', '=', '/'], "_")
}

/// Every agent spelling, for messages and `--help`.
pub const AGENT_SPELLINGS: &str = "random, mpc:K, cem:K, hybrid-prox:K1,K2, hybrid-conv=EPS:K1,K2 (latent planners take /zero=exact|model|relative), true-cem, latent-cem:K or oracle";

/// Where agents find their models, and the settings of the environments they plan in.
#[derive(Debug, Clone)]
pub struct AgentContext {
    /// The folder of model checkpoints (the repository's `models/`).
    pub models: PathBuf,
    /// Settings of the benchmark's environments (the privileged agent's simulator copy).
    pub env_config: EnvConfig,
}

impl AgentSpec {
    /// Whether the agent can run on `task` (the oracle plays only the tracking tasks it makes
    /// forwards: ClothFold).
    pub fn applies_to(&self, task: &EnvSpec) -> bool {
        !matches!(self, Self::Oracle)
            || task
                .task
                .tracking
                .is_some_and(|t| t.direction() == drape_envs::tasks::Direction::Forward)
    }

    /// How a latent planner scores the zero action (`None` for the other agents).
    pub fn zero(&self) -> Option<ZeroAction> {
        match self {
            Self::Mpc { zero, .. } | Self::Cem { zero, .. } | Self::Hybrid { zero, .. } => {
                Some(*zero)
            }
            _ => None,
        }
    }

    /// Latent sizes of the models the agent needs.
    pub fn latent_sizes(&self) -> Vec<usize> {
        match self {
            Self::Mpc { k, .. } | Self::Cem { k, .. } | Self::LatentCem { k } => vec![*k],
            Self::Hybrid { ks, .. } => ks.clone(),
            _ => Vec::new(),
        }
    }

    /// Builds the agent for `task`.
    pub fn build(&self, task: &EnvSpec, context: &AgentContext) -> Result<Box<dyn Agent>> {
        let scene = task.task.scene;
        let model = |k: usize| -> Result<Box<dyn LatentModel>> {
            Ok(Box::new(CfmLatent::load(&find_model(
                &context.models,
                scene,
                k,
            )?)?))
        };
        Ok(match self {
            Self::Random => Box::new(RandomAgent::new()),
            Self::Mpc { k, zero } => {
                Box::new(MpcAgent::new(model(*k)?, MpcConfig::default())?.with_zero(*zero))
            }
            Self::Cem { k, zero } => {
                Box::new(CemAgent::new(model(*k)?, CemConfig::default())?.with_zero(*zero))
            }
            Self::Hybrid {
                criterion,
                epsilon,
                ks,
                zero,
            } => {
                let config = match epsilon {
                    Some(e) => HybridConfig {
                        epsilon: *e,
                        ..HybridConfig::thesis(*criterion)
                    },
                    None => HybridConfig::calibrated(
                        *criterion,
                        &latent_scale(&find_model(&context.models, scene, ks[0])?, self)?,
                    ),
                };
                let models = ks.iter().map(|&k| model(k)).collect::<Result<Vec<_>>>()?;
                Box::new(HybridAgent::new(models, config)?.with_zero(*zero))
            }
            Self::TrueCem => {
                let sim = drape_oracle::make(&task.id, &context.env_config)?;
                Box::new(TrueDynamicsCem::new(sim, TrueDynamicsCem::small())?)
            }
            Self::LatentCem { k } => {
                let sim = drape_oracle::make(&task.id, &context.env_config)?;
                Box::new(TrueDynamicsCem::latent(
                    sim,
                    TrueDynamicsCem::small(),
                    model(*k)?,
                )?)
            }
            Self::Oracle => Box::new(OracleAgent::for_env(task)?),
        })
    }
}

/// The measured latent scale of the checkpoint in `dir`, which `spec` (a hybrid without an
/// explicit ε) takes its threshold from.
fn latent_scale(dir: &Path, spec: &AgentSpec) -> Result<LatentScale> {
    let scale = LatentScale::load(dir).map_err(|e| BenchError::Usage(e.to_string()))?;
    scale.ok_or_else(|| {
        BenchError::Usage(format!(
            "{spec} sets its ε from the coarse model's measured latent scale, and {} has no {SCALE_FILE}: write it with `drape eval-model --model {} --data DATA --calibrate` (DATA: the model's dataset), or give ε explicitly, e.g. {}",
            dir.display(),
            dir.display(),
            spec.to_string().replacen(':', "=8:", 1)
        ))
    })
}

/// The checkpoint folder for `scene` at latent size `k` in `dir`: `<scene>-k<k>-c4`, else
/// `-c3`, else `-c1`.
pub fn find_model(dir: &Path, scene: SceneKind, k: usize) -> Result<PathBuf> {
    let scene_name = match scene {
        SceneKind::Rope => "rope",
        SceneKind::Cloth => "cloth",
    };
    for c in [4, 3, 1] {
        let p = dir.join(format!("{scene_name}-k{k}-c{c}"));
        if p.join("cfm.bpk").is_file() {
            return Ok(p);
        }
    }
    let mut shipped: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.path().join("cfm.bpk").is_file())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    shipped.sort();
    Err(BenchError::Usage(format!(
        "no {scene_name} model with k = {k} in {} (there: {}); train one with `drape train` as models/README.md shows, or pick another k",
        dir.display(),
        if shipped.is_empty() {
            "none".into()
        } else {
            shipped.join(", ")
        }
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_and_print_canonically() {
        for text in [
            "random",
            "mpc:8",
            "cem:32",
            "hybrid-prox:8,32",
            "hybrid-conv=0.5:8,64",
            "true-cem",
            "latent-cem:8",
            "oracle",
            "mpc:8/zero=model",
            "cem:16/zero=relative",
            "hybrid-prox:8,32/zero=model",
        ] {
            let spec: AgentSpec = text.parse().unwrap();
            assert_eq!(spec.to_string(), text);
        }
        // the default scoring is written without the suffix, so old records keep their names
        let exact: AgentSpec = "mpc:8/zero=exact".parse().unwrap();
        assert_eq!(exact, "mpc:8".parse().unwrap());
        assert_eq!(exact.to_string(), "mpc:8");
        assert_eq!(
            "mpc:8/zero=relative".parse::<AgentSpec>().unwrap(),
            AgentSpec::Mpc {
                k: 8,
                zero: ZeroAction::Relative
            }
        );
        assert_eq!(
            "hybrid-prox=4:8,32".parse::<AgentSpec>().unwrap(),
            AgentSpec::Hybrid {
                criterion: Criterion::Prox,
                epsilon: Some(4.0),
                ks: vec![8, 32],
                zero: ZeroAction::Exact,
            }
        );
    }

    #[test]
    fn bad_specs_say_what_is_allowed() {
        for text in [
            "mpc",
            "mpc:8,16",
            "hybrid-prox:32,8",
            "hybrid-conv:8",
            "greedy",
            "random:8",
            "hybrid-prox=x:8,16",
            "mpc:8/zero=thesis",
            "random/zero=model",
            "latent-cem",
        ] {
            let err = text.parse::<AgentSpec>().unwrap_err().to_string();
            assert!(
                err.contains(text) && err.contains("use random, mpc:K"),
                "{err}"
            );
        }
    }

    #[test]
    fn a_missing_model_names_the_shipped_ones_and_the_fix() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
        let err = find_model(&dir, SceneKind::Rope, 1000)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("rope-k8-c3") && err.contains("drape train"),
            "{err}"
        );
        assert!(find_model(&dir, SceneKind::Rope, 8).is_ok());
    }

    #[test]
    fn a_hybrid_without_epsilon_takes_it_from_the_coarse_models_latent_scale() {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
        let task = drape_envs::registry()
            .into_iter()
            .find(|s| s.id == "drape/SmoothCloth-v0")
            .unwrap();
        let context = |models: &Path| AgentContext {
            models: models.to_path_buf(),
            env_config: EnvConfig::default(),
        };
        let epsilon = |spec: &str, models: &Path| -> Result<f64> {
            let agent = spec.parse::<AgentSpec>()?.build(&task, &context(models))?;
            Ok(agent.config()["selector"]["epsilon"]
                .as_f64()
                .expect("ε in the config"))
        };
        let scale = LatentScale::load(&shipped.join("cloth-k8-c4"))
            .unwrap()
            .unwrap();
        let close = |a: f64, b: f64| (a - b).abs() < 1e-6 * b.max(1.0);
        assert!(close(
            epsilon("hybrid-prox:8,32", &shipped).unwrap(),
            scale.step_sq_p50
        ));
        assert!(close(
            epsilon("hybrid-conv:8,32", &shipped).unwrap(),
            scale.step_sq_p10
        ));
        assert!(close(epsilon("hybrid-prox=8:8,32", &shipped).unwrap(), 8.0));

        // A checkpoint without the file: the error names the folder and both fixes.
        let dir = std::env::temp_dir().join(format!("drape-spec-scale-{}", std::process::id()));
        for m in ["cloth-k8-c4", "cloth-k32-c4"] {
            std::fs::create_dir_all(dir.join(m)).unwrap();
            for f in ["cfm.bpk", "config.json", "dataset.json", "state.json"] {
                std::fs::copy(shipped.join(m).join(f), dir.join(m).join(f)).unwrap();
            }
        }
        let err = epsilon("hybrid-prox:8,32", &dir).unwrap_err().to_string();
        assert!(
            err.contains("cloth-k8-c4")
                && err.contains("--calibrate")
                && err.contains("hybrid-prox=8:8,32"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

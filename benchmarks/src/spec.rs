//! Agents as named on the command line and in result records. Every agent `drape bench` can
//! run is one row of [`AGENTS`] (its name, what its spec takes, a line of help and the function
//! that builds it); parsing, printing, the error messages and `drape bench --help` all read that
//! table. A spec is `NAME[=EPS][:K,…][/OPTION=VALUE…]`:
//!
//! - `:K` picks the shipped model of latent size K for the task's scene (`mpc:8`), a hybrid
//!   takes several, coarse first (`hybrid-prox:8,32`);
//! - `=EPS` sets a hybrid's switching threshold (`hybrid-conv=1:8,64`, the thesis's value);
//!   without it ε comes from the coarse model's `latent_scale.json`
//!   ([`HybridConfig::calibrated`]);
//! - the planners take the options of
//!   [`PLANNER_OPTIONS`] that name their
//!   [`OptionSet`] (the latent planners `/zero=MODE`, `/hold=F`, `/small=S`, `/aim=AIM`,
//!   `/cost=COST`, `/judge=K`, e.g. `mpc:8/small=0.3/cost=critic`; the simulator searches
//!   `/budget=NxR` and, for `true-cem`, `/score=S`), each written only when it is not its
//!   default, so the records of older agents keep their names.
//!
//! Adding an agent: write it in `drape-agents` (one file implementing
//! [`Agent`]), then add its row to [`AGENTS`] with a build
//! function. Models are found in the models folder as `<scene>-k<k>-c<channels>` (RGB-D
//! preferred, then RGB, then depth).

use std::fmt;
use std::path::{Path, PathBuf};

use drape_agents::control::{
    Agent, Aim, CemAgent, CemConfig, CfmLatent, Criterion, HybridAgent, HybridConfig, Judge,
    LatentModel, LatentPlanner, MpcAgent, MpcConfig, OracleAgent, RandomAgent, TrueDynamicsCem,
    ZeroAction,
};
use drape_agents::train::{LatentScale, SCALE_FILE};
use drape_envs::scenes::SceneKind;
use drape_envs::{EnvConfig, EnvSpec};

use crate::error::{BenchError, Result};
use crate::planner_options::{self, Cost, OptionSet, PLANNER_OPTIONS, PlannerOptions};

/// How many models (latent sizes) an agent's spec names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Models {
    /// None (`random`).
    None,
    /// Exactly one (`mpc:8`).
    One,
    /// Two or more, strictly growing: coarse to fine (`hybrid-prox:8,32`).
    CoarseToFine,
}

/// One kind of agent `drape bench` can run: a row of [`AGENTS`].
#[derive(Debug)]
pub struct AgentKind {
    /// The name that starts its spec.
    pub name: &'static str,
    /// How its spec is written, for help and errors (`hybrid-prox[=EPS]:K1,K2`).
    pub usage: &'static str,
    /// One line on what it does, for `drape bench --help`.
    pub help: &'static str,
    /// The models its spec names.
    pub models: Models,
    /// Whether it takes `=EPS`.
    pub epsilon: bool,
    /// Which options of [`PLANNER_OPTIONS`] it takes (`None`: none).
    pub options: Option<OptionSet>,
    /// Whether it is a reference rather than an agent under test: it sees the simulator, or
    /// replays the script that made the sub-goals, so a board lists it beside its ranking.
    pub reference: bool,
    /// Whether it can run on a task (the oracle plays only the forward tracking task).
    pub applies_to: fn(&EnvSpec) -> bool,
    /// Builds it for a task.
    pub build: fn(&AgentSpec, &EnvSpec, &AgentContext) -> Result<Box<dyn Agent>>,
}

/// Every agent of the benchmark, in the order help lists them.
pub const AGENTS: &[AgentKind] = &[
    AgentKind {
        name: "random",
        usage: "random",
        help: "a random pick on the object, a uniform pull (the datasets' policy)",
        models: Models::None,
        epsilon: false,
        options: None,
        reference: false,
        applies_to: any_task,
        build: build_random,
    },
    AgentKind {
        name: "mpc",
        usage: "mpc:K",
        help: "random-shooting latent MPC with model K (thesis Algorithm 2)",
        models: Models::One,
        epsilon: false,
        options: Some(OptionSet::LatentPlanner),
        reference: false,
        applies_to: any_task,
        build: build_mpc,
    },
    AgentKind {
        name: "cem",
        usage: "cem:K",
        help: "the cross-entropy method in model K's latent space",
        models: Models::One,
        epsilon: false,
        options: Some(OptionSet::LatentPlanner),
        reference: false,
        applies_to: any_task,
        build: build_cem,
    },
    AgentKind {
        name: "hybrid-prox",
        usage: "hybrid-prox[=EPS]:K1,K2",
        help: "the coarse-to-fine hybrid (thesis Algorithm 1), G-prox switching; ε from the coarse model's latent_scale.json unless =EPS",
        models: Models::CoarseToFine,
        epsilon: true,
        options: Some(OptionSet::LatentPlanner),
        reference: false,
        applies_to: any_task,
        build: build_hybrid,
    },
    AgentKind {
        name: "hybrid-conv",
        usage: "hybrid-conv[=EPS]:K1,K2",
        help: "the same hybrid with G-conv switching",
        models: Models::CoarseToFine,
        epsilon: true,
        options: Some(OptionSet::LatentPlanner),
        reference: false,
        applies_to: any_task,
        build: build_hybrid,
    },
    AgentKind {
        name: "true-cem",
        usage: "true-cem",
        help: "privileged upper bound: CEM over simulated outcomes, scored by IoU (or /score=S), 16 candidates x 2 rounds (or /budget=NxR)",
        models: Models::None,
        epsilon: false,
        options: Some(OptionSet::TrueCem),
        reference: true,
        applies_to: any_task,
        build: build_true_cem,
    },
    AgentKind {
        name: "latent-cem",
        usage: "latent-cem:K",
        help: "privileged latent oracle: CEM over simulated outcomes scored in model K's latent (what a perfect forward model would give), 16 candidates x 2 rounds (or /budget=NxR)",
        models: Models::One,
        epsilon: false,
        options: Some(OptionSet::LatentCem),
        reference: true,
        applies_to: any_task,
        build: build_latent_cem,
    },
    AgentKind {
        name: "oracle",
        usage: "oracle",
        help: "the keypoint oracle's state machine (ClothFold, the forward tracking task)",
        models: Models::None,
        epsilon: false,
        options: None,
        reference: true,
        applies_to: forward_tracking_task,
        build: build_oracle,
    },
];

/// A row of [`AGENTS`], compared by name.
#[derive(Debug, Clone, Copy)]
struct KindRef(&'static AgentKind);

impl PartialEq for KindRef {
    fn eq(&self, other: &Self) -> bool {
        self.0.name == other.0.name
    }
}

/// A parsed agent spec (`mpc:8`, `hybrid-prox=4:8,32/zero=model`): a row of [`AGENTS`] with the
/// latent sizes and settings the spec names.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentSpec {
    kind: KindRef,
    /// Latent sizes of the models, coarse first (empty for agents without models).
    pub ks: Vec<usize>,
    /// A hybrid's ε, when given.
    pub epsilon: Option<f32>,
    /// A latent planner's options (all default for the other agents).
    pub options: PlannerOptions,
}

/// Every agent spelling, for messages: `random, mpc:K, … or oracle (options: …)`.
pub fn agent_spellings() -> String {
    let usages: Vec<&str> = AGENTS.iter().map(|a| a.usage).collect();
    let (last, rest) = usages.split_last().expect("AGENTS is not empty");
    let sets: Vec<String> = option_sets()
        .into_iter()
        .map(|(set, names)| {
            format!(
                "{} {} {}",
                names.join(", "),
                if names.len() > 1 { "take" } else { "takes" },
                planner_options::usages(set).join(", ")
            )
        })
        .collect();
    format!(
        "{} or {last} (options: {})",
        rest.join(", "),
        sets.join("; ")
    )
}

/// Each option set of the table's options with the names of the agents that take it, in the
/// order of [`AGENTS`].
fn option_sets() -> Vec<(OptionSet, Vec<&'static str>)> {
    let mut sets: Vec<(OptionSet, Vec<&'static str>)> = Vec::new();
    for a in AGENTS {
        let Some(set) = a.options else { continue };
        match sets.iter_mut().find(|(s, _)| *s == set) {
            Some((_, names)) => names.push(a.name),
            None => sets.push((set, vec![a.name])),
        }
    }
    sets
}

/// The agents' part of `drape bench --help`: one line per row of [`AGENTS`], then one per row
/// of [`PLANNER_OPTIONS`] with the agents that take it.
pub fn agents_help() -> String {
    let width = AGENTS.iter().map(|a| a.usage.len()).max().unwrap_or(0);
    let mut out = String::from("Agents (K picks models/<scene>-k<K>-c*):\n");
    for a in AGENTS {
        out.push_str(&format!("  {:width$}  {}\n", a.usage, a.help));
    }
    out.push_str(
        "Options follow an agent after a /, each once, and combine (mpc:8/hold=1/small=0.3, true-cem/budget=64x3/score=shape):\n",
    );
    let sets = option_sets();
    for o in PLANNER_OPTIONS {
        let takers: Vec<&str> = sets
            .iter()
            .filter(|(set, _)| o.sets.contains(set))
            .flat_map(|(_, names)| names.iter().copied())
            .collect();
        out.push_str(&format!(
            "  {}  [{}] {}, e.g. {}\n",
            o.usage(),
            takers.join(", "),
            o.help,
            o.example
        ));
    }
    out
}

impl std::str::FromStr for AgentSpec {
    type Err = BenchError;

    fn from_str(text: &str) -> Result<Self> {
        let bad = |why: &str| {
            BenchError::Usage(format!("agent '{text}': {why}; use {}", agent_spellings()))
        };
        let mut parts = text.split('/');
        let spec_text = parts.next().unwrap_or_default();
        let parts: Vec<&str> = parts.collect();
        let (head, ks) = match spec_text.split_once(':') {
            Some((h, ks)) => (h, Some(ks)),
            None => (spec_text, None),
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
        let (name, epsilon) = match head.split_once('=') {
            Some((name, e)) => (
                name,
                Some(e.parse::<f32>().map_err(|_| bad("ε must be a number"))?),
            ),
            None => (head, None),
        };
        let kind = AGENTS
            .iter()
            .find(|a| a.name == name)
            .ok_or_else(|| bad("unknown agent"))?;
        if epsilon.is_some() && !kind.epsilon {
            return Err(bad(&format!("{name} takes no =EPS")));
        }
        let options = match kind.options {
            Some(set) => PlannerOptions::parse(parts.iter().copied(), set).map_err(|e| bad(&e))?,
            None if parts.is_empty() => PlannerOptions::default(),
            None => return Err(bad(&format!("{name} takes no options"))),
        };
        let ks = match (kind.models, ks) {
            (Models::None, None) => Vec::new(),
            (Models::None, Some(_)) => return Err(bad(&format!("{name} takes no models"))),
            (Models::One, Some(ks)) if ks.len() == 1 => ks,
            (Models::One, _) => return Err(bad("give exactly one latent size, e.g. mpc:8")),
            (Models::CoarseToFine, Some(ks)) if ks.len() >= 2 => {
                if ks.windows(2).any(|w| w[0] >= w[1]) {
                    return Err(bad("latent sizes must grow from coarse to fine"));
                }
                ks
            }
            (Models::CoarseToFine, _) => {
                return Err(bad(
                    "a hybrid needs at least two latent sizes, coarse first",
                ));
            }
        };
        if let Some(j) = options.judge.filter(|j| ks.contains(j)) {
            return Err(bad(&format!(
                "/judge={j} is a model the agent plans with; a judge is another latent size, so its errors are not the ones the plan was chosen by"
            )));
        }
        Ok(Self {
            kind: KindRef(kind),
            ks,
            epsilon,
            options,
        })
    }
}

impl fmt::Display for AgentSpec {
    /// The canonical spelling (what result records store).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.kind.0.name)?;
        if let Some(e) = self.epsilon {
            write!(f, "={e}")?;
        }
        if !self.ks.is_empty() {
            let ks: Vec<String> = self.ks.iter().map(usize::to_string).collect();
            write!(f, ":{}", ks.join(","))?;
        }
        write!(f, "{}", self.options)
    }
}

/// An agent spec as part of a file name (rollout GIFs, plots): the characters that mean
/// something in specs (`:` `,` `=` `/`) become `_`, e.g. `mpc:8/zero=model` → `mpc_8_zero_model`.
pub fn file_stem(spec: &str) -> String {
    spec.replace([':', ',', '=', '/'], "_")
}

/// Where agents find their models, and the settings of the environments they plan in.
#[derive(Debug, Clone)]
pub struct AgentContext {
    /// The folder of model checkpoints (the repository's `models/`).
    pub models: PathBuf,
    /// Settings of the benchmark's environments (the privileged agent's simulator copy).
    pub env_config: EnvConfig,
}

impl AgentSpec {
    /// The row of [`AGENTS`] this spec names.
    pub fn kind(&self) -> &'static AgentKind {
        self.kind.0
    }

    /// Whether the agent can run on `task`.
    pub fn applies_to(&self, task: &EnvSpec) -> bool {
        (self.kind.0.applies_to)(task)
    }

    /// How a latent planner scores the zero action (`None` for the other agents).
    pub fn zero(&self) -> Option<ZeroAction> {
        (self.kind.0.options == Some(OptionSet::LatentPlanner)).then_some(self.options.zero)
    }

    /// Latent sizes of the models the agent needs.
    pub fn latent_sizes(&self) -> Vec<usize> {
        self.ks.clone()
    }

    /// Builds the agent for `task`.
    pub fn build(&self, task: &EnvSpec, context: &AgentContext) -> Result<Box<dyn Agent>> {
        (self.kind.0.build)(self, task, context)
    }

    /// The hold margin of each model, coarse first, in squared latent distance: `hold` times
    /// the model's median one-action step (all 0 without `/hold`).
    fn hold_margins(&self, task: &EnvSpec, context: &AgentContext) -> Result<Vec<f32>> {
        let hold = self.options.hold;
        if hold == 0.0 {
            return Ok(vec![0.0; self.ks.len()]);
        }
        if self.options.cost == Cost::Critic {
            // the critic's costs are 1 − IoU: the margin is an IoU
            return Ok(vec![hold; self.ks.len()]);
        }
        self.ks
            .iter()
            .map(|&k| {
                let dir = find_model(&context.models, task.task.scene, k)?;
                Ok(hold * latent_scale(&dir, self)?.step_sq_p50 as f32)
            })
            .collect()
    }

    /// The squared latent distance within which `/aim=ahead` counts a sub-goal as reached:
    /// the coarse model's median one-action step (0 for the other aims).
    fn reach(&self, task: &EnvSpec, context: &AgentContext) -> Result<f32> {
        if self.options.aim != Aim::Ahead {
            return Ok(0.0);
        }
        let dir = find_model(&context.models, task.task.scene, self.ks[0])?;
        Ok(latent_scale(&dir, self)?.step_sq_p50 as f32)
    }

    /// `planner` with the spec's options set, resolved against the models for `task`.
    fn with_options<P: LatentPlanner + Agent + 'static>(
        &self,
        planner: P,
        task: &EnvSpec,
        context: &AgentContext,
    ) -> Result<Box<dyn Agent>> {
        let reach = self.reach(task, context)?;
        let judge = self.judge(task, context)?;
        // with a judge the hold margin is the judge's, and the planner only chooses the pull
        let margins = match judge {
            Some(_) => vec![0.0; self.ks.len()],
            None => self.hold_margins(task, context)?,
        };
        Ok(Box::new(
            self.options.apply(planner, margins, reach, judge)?,
        ))
    }

    /// The judge `/judge=K` names: model K for `task`'s scene (with its critic under
    /// `/cost=critic`), its margin the spec's hold margin in that model's units.
    fn judge(&self, task: &EnvSpec, context: &AgentContext) -> Result<Option<Judge>> {
        let Some(k) = self.options.judge else {
            return Ok(None);
        };
        let model = self.model(k, task, context)?;
        let hold = self.options.hold;
        let margin = if hold == 0.0 || self.options.cost == Cost::Critic {
            hold
        } else {
            let dir = find_model(&context.models, task.task.scene, k)?;
            hold * latent_scale(&dir, self)?.step_sq_p50 as f32
        };
        Ok(Some(Judge::new(model, margin)?))
    }

    /// The shipped model of latent size `k` for `task`'s scene.
    fn model(
        &self,
        k: usize,
        task: &EnvSpec,
        context: &AgentContext,
    ) -> Result<Box<dyn LatentModel>> {
        let dir = find_model(&context.models, task.task.scene, k)?;
        Ok(Box::new(if self.options.cost == Cost::Critic {
            CfmLatent::load_with_critic(&dir)?
        } else {
            CfmLatent::load(&dir)?
        }))
    }
}

fn any_task(_: &EnvSpec) -> bool {
    true
}

fn forward_tracking_task(task: &EnvSpec) -> bool {
    task.task
        .tracking
        .is_some_and(|t| t.direction() == drape_envs::tasks::Direction::Forward)
}

fn build_random(_: &AgentSpec, _: &EnvSpec, _: &AgentContext) -> Result<Box<dyn Agent>> {
    Ok(Box::new(RandomAgent::new()))
}

fn build_mpc(spec: &AgentSpec, task: &EnvSpec, context: &AgentContext) -> Result<Box<dyn Agent>> {
    let model = spec.model(spec.ks[0], task, context)?;
    spec.with_options(MpcAgent::new(model, MpcConfig::default())?, task, context)
}

fn build_cem(spec: &AgentSpec, task: &EnvSpec, context: &AgentContext) -> Result<Box<dyn Agent>> {
    let model = spec.model(spec.ks[0], task, context)?;
    spec.with_options(CemAgent::new(model, CemConfig::default())?, task, context)
}

fn build_hybrid(
    spec: &AgentSpec,
    task: &EnvSpec,
    context: &AgentContext,
) -> Result<Box<dyn Agent>> {
    let criterion = if spec.kind.0.name == "hybrid-prox" {
        Criterion::Prox
    } else {
        Criterion::Conv
    };
    let config = match spec.epsilon {
        Some(e) => HybridConfig {
            epsilon: e,
            ..HybridConfig::thesis(criterion)
        },
        None => {
            let coarse = find_model(&context.models, task.task.scene, spec.ks[0])?;
            HybridConfig::calibrated(criterion, &latent_scale(&coarse, spec)?)
        }
    };
    let models = spec
        .ks
        .iter()
        .map(|&k| spec.model(k, task, context))
        .collect::<Result<Vec<_>>>()?;
    spec.with_options(HybridAgent::new(models, config)?, task, context)
}

fn build_true_cem(
    spec: &AgentSpec,
    task: &EnvSpec,
    context: &AgentContext,
) -> Result<Box<dyn Agent>> {
    let sim = drape_oracle::make(&task.id, &context.env_config)?;
    Ok(Box::new(
        TrueDynamicsCem::new(sim, spec.options.budget.cem_config())?
            .with_score(spec.options.score)?,
    ))
}

fn build_latent_cem(
    spec: &AgentSpec,
    task: &EnvSpec,
    context: &AgentContext,
) -> Result<Box<dyn Agent>> {
    let sim = drape_oracle::make(&task.id, &context.env_config)?;
    let model = spec.model(spec.ks[0], task, context)?;
    Ok(Box::new(TrueDynamicsCem::latent(
        sim,
        spec.options.budget.cem_config(),
        model,
    )?))
}

fn build_oracle(_: &AgentSpec, task: &EnvSpec, _: &AgentContext) -> Result<Box<dyn Agent>> {
    Ok(Box::new(OracleAgent::for_env(task)?))
}

/// The measured latent scale of the checkpoint in `dir`, which `spec` (a hybrid without an
/// explicit ε) takes its threshold from.
fn latent_scale(dir: &Path, spec: &AgentSpec) -> Result<LatentScale> {
    let scale = LatentScale::load(dir).map_err(|e| BenchError::Usage(e.to_string()))?;
    scale.ok_or_else(|| {
        let fix = format!(
            "write it with `drape eval-model --model {} --data DATA --calibrate` (DATA: the model's dataset)",
            dir.display()
        );
        let (hold, aim) = (spec.options.hold, spec.options.aim);
        BenchError::Usage(if hold > 0.0 || aim == Aim::Ahead {
            format!(
                "{spec} measures its {} in the models' median one-action step, and {} has no {SCALE_FILE}: {fix}",
                if hold > 0.0 { "hold margin" } else { "reach radius (/aim=ahead)" },
                dir.display()
            )
        } else {
            format!(
                "{spec} sets its ε from the coarse model's measured latent scale, and {} has no {SCALE_FILE}: {fix}, or give ε explicitly, e.g. {}",
                dir.display(),
                spec.to_string().replacen(':', "=8:", 1)
            )
        })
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
    use serde_json::json;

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
            "mpc:8/hold=1",
            "cem:8/zero=relative/hold=0.5",
            "hybrid-prox:8,32/hold=2",
            "mpc:8/small=0.3",
            "cem:8/hold=1/small=1",
            "mpc:8/aim=final",
            "hybrid-prox:8,16/small=0.3/aim=final",
            "cem:8/aim=ahead",
            "mpc:8/cost=critic",
            "hybrid-prox:8,16/small=0.3/cost=critic",
            "mpc:8/hold=0.02/cost=critic",
            "mpc:8/cost=critic/judge=16",
            "hybrid-prox:8,32/hold=0.5/judge=16",
            "true-cem/budget=64x3",
            "true-cem/score=iou+shape",
            "true-cem/budget=64x3/score=shape",
            "latent-cem:8/budget=32x3",
        ] {
            let spec: AgentSpec = text.parse().unwrap();
            assert_eq!(spec.to_string(), text);
        }
        // the default scoring is written without the suffix, so old records keep their names
        let exact: AgentSpec = "mpc:8/zero=exact".parse().unwrap();
        assert_eq!(exact, "mpc:8".parse().unwrap());
        assert_eq!(exact.to_string(), "mpc:8");
        let relative: AgentSpec = "mpc:8/zero=relative".parse().unwrap();
        assert_eq!(
            (
                relative.kind().name,
                relative.ks.as_slice(),
                relative.zero()
            ),
            ("mpc", &[8][..], Some(ZeroAction::Relative))
        );
        let hybrid: AgentSpec = "hybrid-prox=4:8,32".parse().unwrap();
        assert_eq!(
            (hybrid.kind().name, hybrid.epsilon, hybrid.latent_sizes()),
            ("hybrid-prox", Some(4.0), vec![8, 32])
        );
        assert_eq!(hybrid.zero(), Some(ZeroAction::Exact));
        assert_eq!("true-cem".parse::<AgentSpec>().unwrap().zero(), None);
        // options in either order; a zero margin is the default and is not written
        let held: AgentSpec = "mpc:8/hold=1.5/zero=model".parse().unwrap();
        assert_eq!(
            (held.options.hold, held.options.zero),
            (1.5, ZeroAction::Model)
        );
        assert_eq!(held.to_string(), "mpc:8/zero=model/hold=1.5");
        assert_eq!(
            "mpc:8/hold=0".parse::<AgentSpec>().unwrap().to_string(),
            "mpc:8"
        );
        let small: AgentSpec = "mpc:8/small=0.25/zero=model".parse().unwrap();
        assert_eq!(
            (small.options.small, small.options.zero),
            (0.25, ZeroAction::Model)
        );
        assert_eq!(small.to_string(), "mpc:8/zero=model/small=0.25");
        assert_eq!(
            "mpc:8/small=0".parse::<AgentSpec>().unwrap().to_string(),
            "mpc:8"
        );
        let aimed: AgentSpec = "mpc:8/aim=final/small=0.3".parse().unwrap();
        assert_eq!((aimed.options.aim, aimed.options.small), (Aim::Final, 0.3));
        assert_eq!(aimed.to_string(), "mpc:8/small=0.3/aim=final");
        assert_eq!(
            "mpc:8/aim=stage".parse::<AgentSpec>().unwrap().to_string(),
            "mpc:8"
        );
        let scored: AgentSpec = "mpc:8/cost=critic/small=0.3".parse().unwrap();
        assert_eq!(scored.options.cost, Cost::Critic);
        assert_eq!(scored.to_string(), "mpc:8/small=0.3/cost=critic");
        assert_eq!(
            "mpc:8/cost=latent"
                .parse::<AgentSpec>()
                .unwrap()
                .to_string(),
            "mpc:8"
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
            "random/hold=1",
            "mpc:8/hold=-1",
            "mpc:8/hold=x",
            "mpc:8/hold=1/hold=2",
            "mpc:8/small=1.5",
            "mpc:8/small=-0.1",
            "mpc:8/small=x",
            "random/small=0.3",
            "mpc:8/small=0.1/small=0.2",
            "mpc:8/aim=last",
            "random/aim=final",
            "mpc:8/aim=final/aim=stage",
            "mpc:8/greedy=1",
            "mpc:8/cost=iou",
            "random/cost=critic",
            "mpc:8/cost=critic/hold=1",
            "mpc:8/cost=critic/hold=2.5",
            "mpc:8/cost=critic/cost=latent",
            "latent-cem",
            "mpc=3:8",
            "true-cem:8",
            "true-cem/judge=16",
            "latent-cem:8/score=shape",
            "mpc:8/budget=64x3",
            "true-cem/budget=64",
            "true-cem/budget=64x3/budget=32x3",
            "oracle/budget=64x3",
            "mpc:8/judge=8",
            "hybrid-prox:8,32/judge=32",
            "mpc:8/judge=x",
        ] {
            let err = text.parse::<AgentSpec>().unwrap_err().to_string();
            assert!(
                err.contains(text) && err.contains("use random, mpc:K"),
                "{err}"
            );
        }
    }

    #[test]
    fn every_row_of_the_table_parses_from_its_usage_and_is_in_the_help() {
        let help = agents_help();
        for kind in AGENTS {
            let example = kind
                .usage
                .replace("[=EPS]", "")
                .replace("K1,K2", "8,32")
                .replace('K', "8");
            let spec: AgentSpec = example.parse().unwrap_or_else(|e| panic!("{example}: {e}"));
            assert_eq!(spec.kind().name, kind.name);
            assert_eq!(spec.to_string(), example);
            assert!(help.contains(kind.usage) && help.contains(kind.help));
            assert!(agent_spellings().contains(kind.usage));
        }
        // the default budget the help names is the one the simulator searches use
        let budget = drape_agents::control::SearchBudget::default();
        let (n, r) = (budget.candidates, budget.rounds);
        assert!(help.contains(&format!("(default {budget})")), "{help}");
        for kind in AGENTS.iter().filter(|a| a.name.ends_with("-cem")) {
            assert!(
                kind.help.contains(&format!("{n} candidates x {r} rounds")),
                "{}",
                kind.help
            );
        }
        // every option is in the help with its example, which parses for an agent that takes it
        for o in PLANNER_OPTIONS {
            assert!(
                help.contains(&o.usage()) && help.contains(o.example),
                "{}",
                o.name
            );
            let spec: AgentSpec = o.example.parse().unwrap_or_else(|e| panic!("{e}"));
            assert!(
                o.sets
                    .contains(&spec.kind().options.expect("it takes options"))
            );
            assert!(agent_spellings().contains(&o.usage()));
        }
        let names: std::collections::HashSet<_> = AGENTS.iter().map(|a| a.name).collect();
        assert_eq!(names.len(), AGENTS.len(), "agent names are unique");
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

    #[test]
    fn the_judge_budget_and_score_options_reach_the_agents_they_build() {
        let context = AgentContext {
            models: Path::new(env!("CARGO_MANIFEST_DIR")).join("../models"),
            env_config: EnvConfig::default(),
        };
        let task = drape_envs::registry::spec("drape/SmoothCloth-v4").unwrap();
        let config = |spec: &str| {
            spec.parse::<AgentSpec>()
                .unwrap()
                .build(&task, &context)
                .unwrap()
                .config()
        };
        let judged = config("mpc:8/hold=0.02/cost=critic/judge=16");
        assert_eq!(judged["judge"]["label"], "cloth-k16-c4+critic");
        assert!((judged["judge"]["margin"].as_f64().unwrap() - 0.02).abs() < 1e-6);
        // the judge holds the margin; the planner only chooses the pull
        assert!(judged.get("hold_margin").is_none(), "{judged}");
        let scale = LatentScale::load(&context.models.join("cloth-k16-c4"))
            .unwrap()
            .unwrap();
        let latent = config("mpc:8/hold=1/judge=16");
        let margin = latent["judge"]["margin"].as_f64().unwrap();
        assert!(
            (margin - scale.step_sq_p50).abs() < 1e-4 * scale.step_sq_p50,
            "{latent}"
        );
        let searched = config("true-cem/budget=64x3/score=iou+shape");
        assert_eq!(
            (
                &searched["cem"]["population"],
                &searched["cem"]["iterations"],
                &searched["score"]
            ),
            (&json!(64), &json!(3), &json!("iou+shape"))
        );
        // the default budget and score leave the config as the records have it
        assert_eq!(
            config("true-cem"),
            json!({"cem": TrueDynamicsCem::small(), "privileged": true})
        );
        assert_eq!(config("latent-cem:8/budget=32x2")["cem"]["population"], 32);
    }
}

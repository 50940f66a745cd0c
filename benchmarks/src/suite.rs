//! The benchmark suites: which tasks, and which agents run on them unless `--agents` says
//! otherwise.

use crate::error::{BenchError, Result};
use crate::spec::AgentSpec;

/// A named set of (task, agent) pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct Suite {
    /// Its name (`short`, `tracking`, `thesis`, `quick`).
    pub name: String,
    /// What it measures.
    pub description: String,
    /// Every pair the suite runs, in a stable order.
    pub entries: Vec<(String, AgentSpec)>,
}

/// The env ids of a built-in suite ([`drape_envs::protocol::suite_tasks`]).
fn tasks(name: &str) -> Vec<String> {
    drape_envs::protocol::suite_tasks(name).expect("a built-in suite")
}

fn specs(texts: &[&str]) -> Vec<AgentSpec> {
    texts
        .iter()
        .map(|t| t.parse().expect("suite specs parse"))
        .collect()
}

fn cross(tasks: &[String], agents: &[AgentSpec]) -> Vec<(String, AgentSpec)> {
    tasks
        .iter()
        .flat_map(|t| agents.iter().map(move |a| (t.clone(), a.clone())))
        .collect()
}

impl Suite {
    /// The names of the built-in suites.
    pub const NAMES: [&'static str; 4] = drape_envs::protocol::SUITE_NAMES;

    /// A built-in suite, with `agents` replacing its default agents if given.
    pub fn named(name: &str, agents: Option<&[AgentSpec]>) -> Result<Self> {
        let pick = |default: &[&str]| agents.map_or_else(|| specs(default), <[AgentSpec]>::to_vec);
        let (description, entries) = match name {
            "quick" => (
                "a few minutes on two cores: random vs latent MPC (with and without its goal critic) vs the hybrid on one rope and one cloth task",
                cross(
                    &tasks("quick"),
                    &pick(&[
                        "random",
                        "mpc:8",
                        "mpc:8/small=0.3",
                        "mpc:8/small=0.3/cost=critic",
                        "hybrid-prox:8,32",
                    ]),
                ),
            ),
            "short" => (
                "the short-horizon tasks (rope 20 actions, cloth 40)",
                cross(
                    &tasks("short"),
                    &pick(&[
                        "random",
                        "mpc:8",
                        "mpc:8/small=0.3",
                        "mpc:8/cost=critic",
                        "mpc:8/small=0.3/cost=critic",
                        "cem:8",
                        "hybrid-prox:8,32",
                        "hybrid-conv:8,32",
                    ]),
                ),
            ),
            "tracking" => (
                "the multi-stage tracking tasks along the oracle's sub-goals; on the rope, the true-dynamics search as the ceiling",
                match agents {
                    Some(a) => cross(&tasks("tracking"), a),
                    None => {
                        let mut e = cross(
                            &tasks("tracking"),
                            &specs(&[
                                "random",
                                "mpc:8",
                                "mpc:8/small=0.3",
                                "mpc:8/cost=critic",
                                "mpc:8/cost=critic/hold=0.08",
                                "mpc:32",
                                "hybrid-prox:8,32",
                                "oracle",
                            ]),
                        );
                        // The ceiling where it is cheap: a rope trial of it takes about a
                        // minute on a core, a cloth one about nine (the cloth simulates its
                        // pulls several times slower), which would triple the suite's time.
                        let rope: Vec<String> = tasks("tracking")
                            .into_iter()
                            .filter(|t| {
                                drape_envs::registry::spec(t).is_ok_and(|s| {
                                    s.task.scene == drape_envs::scenes::SceneKind::Rope
                                })
                            })
                            .collect();
                        e.extend(cross(&rope, &specs(&["true-cem/score=iou+shape"])));
                        e
                    }
                },
            ),
            "thesis" => (
                "the controller/model configurations of the thesis's Tables 4.1, 4.3 and 4.4, with its thresholds ε",
                match agents {
                    Some(a) => cross(&tasks("thesis"), a),
                    None => {
                        // the short tasks (Table 4.1) and the tracking tasks (4.3, 4.4) differ
                        let (short, tracking): (Vec<String>, Vec<String>) =
                            tasks("thesis").into_iter().partition(|t| {
                                drape_envs::registry::spec(t)
                                    .is_ok_and(|s| s.task.tracking.is_none())
                            });
                        let mut e = cross(
                            &short,
                            &specs(&[
                                "mpc:8",
                                "mpc:16",
                                "mpc:32",
                                "mpc:64",
                                "hybrid-prox=8:8,16",
                                "hybrid-prox=8:8,32",
                                "hybrid-prox=8:8,64",
                                "hybrid-conv=1:8,16",
                                "hybrid-conv=1:8,32",
                                "hybrid-conv=1:8,64",
                            ]),
                        );
                        e.extend(cross(
                            &tracking,
                            &specs(&[
                                "mpc:8",
                                "mpc:32",
                                "hybrid-prox=4:8,32",
                                "hybrid-prox=4:32,64",
                            ]),
                        ));
                        e
                    }
                },
            ),
            _ => {
                return Err(BenchError::Usage(format!(
                    "unknown suite '{name}'; use one of {}",
                    Self::NAMES.join(", ")
                )));
            }
        };
        Ok(Self {
            name: name.into(),
            description: description.into(),
            entries,
        })
    }
}

impl Suite {
    /// This suite with every task on its `dynamics` version where its scene has one (the cloth
    /// tasks have v1; the rope tasks stay on v0). A version of another MuJoCo line than this
    /// build's is an error at once, with the build that runs it.
    pub fn on_dynamics(mut self, dynamics: drape_envs::scenes::Dynamics) -> Result<Self> {
        dynamics
            .mujoco()
            .require_linked(format!("--dynamics {dynamics}"))?;
        for (task, _) in &mut self.entries {
            *task = drape_envs::registry::on_dynamics(task, dynamics)
                .map_err(|e| BenchError::Usage(e.to_string()))?;
        }
        Ok(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suites_name_registered_tasks() {
        let ids: Vec<String> = drape_envs::registry().into_iter().map(|s| s.id).collect();
        for name in Suite::NAMES {
            let s = Suite::named(name, None).unwrap();
            assert!(!s.entries.is_empty());
            for (task, _) in &s.entries {
                assert!(ids.contains(task), "{name}: {task}");
            }
        }
        assert_eq!(
            Suite::named("thesis", None).unwrap().entries.len(),
            2 * 10 + 3 * 4
        );
        // The drape suites calibrate the hybrids' ε per model; the thesis suite keeps its ε.
        let has = |suite: &str, agent: &str| {
            Suite::named(suite, None)
                .unwrap()
                .entries
                .iter()
                .any(|(_, a)| a.to_string() == agent)
        };
        assert!(has("short", "hybrid-prox:8,32") && has("short", "hybrid-conv:8,32"));
        assert!(has("tracking", "hybrid-prox:8,32"));
        // the planner with small candidate pulls runs beside the thesis's in the drape suites
        for suite in ["quick", "short", "tracking"] {
            assert!(
                has(suite, "mpc:8") && has(suite, "mpc:8/small=0.3"),
                "{suite}"
            );
        }
        // so does the planner with its goal critic
        assert!(has("quick", "mpc:8/small=0.3/cost=critic"));
        assert!(has("short", "mpc:8/cost=critic") && has("short", "mpc:8/small=0.3/cost=critic"));
        assert!(has("tracking", "mpc:8/cost=critic"));
        // the critic planner with the hold margin its dev records call for, and the rope's
        // ceiling on the rope's tracking task only
        assert!(has("tracking", "mpc:8/hold=0.08/cost=critic"));
        let tracking = Suite::named("tracking", None).unwrap();
        let ceiling: Vec<&str> = tracking
            .entries
            .iter()
            .filter(|(_, a)| a.to_string() == "true-cem/score=iou+shape")
            .map(|(t, _)| t.as_str())
            .collect();
        assert_eq!(ceiling, ["drape/RopeUnloop-v0"]);
        assert!(!has("thesis", "mpc:8/small=0.3") && !has("thesis", "mpc:8/cost=critic"));
        assert!(has("thesis", "hybrid-prox=8:8,32") && has("thesis", "hybrid-conv=1:8,64"));
        assert!(has("thesis", "hybrid-prox=4:32,64") && !has("thesis", "hybrid-prox:8,32"));
        let custom = Suite::named("short", Some(&specs(&["random"]))).unwrap();
        assert_eq!(custom.entries.len(), 4);
        assert!(
            Suite::named("long", None)
                .unwrap_err()
                .to_string()
                .contains("quick, short")
        );
    }
}

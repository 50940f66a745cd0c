//! Whether each model a suite plans with was trained on the dynamics its tasks run.
//!
//! A cloth model trained on -v1 data still loads and plans on a -v4 task (or the reverse): that
//! is a legitimate transfer experiment, but one a user should choose knowingly, so a run names
//! every such pairing before it starts instead of mixing versions silently.

use drape_agents::train::checkpoint::training_data;

use crate::spec::{AgentContext, find_model};
use crate::suite::Suite;

/// One line per (model folder, task dynamics) pair of `suite` where the model was trained on
/// another version of its scene's dynamics than the task runs, each naming both versions and
/// the fix; empty when every model matches its tasks. Models that are missing or unreadable
/// are left to the run itself, which fails on them with its own message.
pub fn dynamics_mismatches(suite: &Suite, context: &AgentContext) -> Vec<String> {
    let mut seen = Vec::new();
    let mut notes = Vec::new();
    for (task, agent) in &suite.entries {
        let Ok(spec) = drape_envs::registry::spec(task) else {
            continue;
        };
        if !agent.applies_to(&spec) {
            continue;
        }
        for k in agent.latent_sizes() {
            let Ok(dir) = find_model(&context.models, spec.task.scene, k) else {
                continue;
            };
            let Ok(data) = training_data(&dir) else {
                continue;
            };
            let runs = spec.task.dynamics;
            if data.dynamics == runs || seen.contains(&(dir.clone(), runs)) {
                continue;
            }
            seen.push((dir.clone(), runs));
            notes.push(format!(
                "{} was trained on {} data (its dataset.json) and plans here on {} tasks such as {task}: a transfer, which docs/models.md measures for the shipped models; \
                 --dynamics {} runs it on the dynamics it learned, or --models takes models trained on {runs}",
                dir.display(),
                data.dynamics,
                runs,
                data.dynamics,
            ));
        }
    }
    notes
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use drape_envs::EnvConfig;
    use drape_envs::scenes::Dynamics;

    use super::*;
    use crate::spec::AgentSpec;

    fn context() -> AgentContext {
        AgentContext {
            models: Path::new(env!("CARGO_MANIFEST_DIR")).join("../models"),
            env_config: EnvConfig::default(),
        }
    }

    fn quick(agents: &str, dynamics: Dynamics) -> Suite {
        let agents: Vec<AgentSpec> = agents.split(';').map(|a| a.parse().unwrap()).collect();
        Suite::named("quick", Some(&agents))
            .unwrap()
            .on_dynamics(dynamics)
            .unwrap()
    }

    /// The dynamics the shipped cloth models were trained on, from their own folder.
    fn shipped_cloth() -> Dynamics {
        training_data(&context().models.join("cloth-k8-c4"))
            .unwrap()
            .dynamics
    }

    #[test]
    fn shipped_models_on_their_own_dynamics_need_no_note() {
        let suite = quick("random;mpc:8;hybrid-prox:8,32", shipped_cloth());
        assert_eq!(
            dynamics_mismatches(&suite, &context()),
            Vec::<String>::new()
        );
    }

    #[test]
    fn a_model_on_other_dynamics_is_named_once_with_both_versions_and_the_fix() {
        let trained = shipped_cloth();
        let other = Dynamics::of_scene(drape_envs::scenes::SceneKind::Cloth)
            .iter()
            .copied()
            .find(|d| *d != trained)
            .unwrap();
        // mpc:8 and the hybrid's coarse model are the same folder: one note for it, one for k = 32
        let notes = dynamics_mismatches(&quick("mpc:8;hybrid-prox:8,32", other), &context());
        assert_eq!(notes.len(), 2, "{notes:?}");
        assert!(notes[0].contains("cloth-k8-c4"), "{}", notes[0]);
        assert!(notes[1].contains("cloth-k32-c4"), "{}", notes[1]);
        for n in &notes {
            assert!(
                n.contains(&format!("trained on {trained} data"))
                    && n.contains(&format!("on {other} tasks"))
                    && n.contains(&format!("--dynamics {trained}")),
                "{n}"
            );
        }
        // the rope's models run on the rope's only version
        assert!(notes.iter().all(|n| !n.contains("rope-")));
    }
}

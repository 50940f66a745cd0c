//! Env ids, `drape/<Name>-v<N>` as in Gymnasium's `namespace/Name-vN`: made from a task name
//! and a dynamics version, and read back. A leaf that the registry and the tasks both use.

use crate::scenes::Dynamics;

/// The env id of the task called `name` on `dynamics`: `drape/<name>-v<N>`.
pub fn env_id(name: &str, dynamics: Dynamics) -> String {
    format!("drape/{name}-{dynamics}")
}

/// The task name in `id`: `drape/SmoothCloth-v1` → `SmoothCloth` (an id without the namespace
/// or the version gives what it has).
pub fn task_name(id: &str) -> &str {
    let id = id.strip_prefix("drape/").unwrap_or(id);
    id.rsplit_once("-v").map_or(id, |(name, _)| name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_id_gives_back_its_name() {
        let id = env_id("SmoothCloth", Dynamics::V4);
        assert_eq!(id, "drape/SmoothCloth-v4");
        assert_eq!(task_name(&id), "SmoothCloth");
        assert_eq!(task_name("FlattenRope"), "FlattenRope");
    }
}

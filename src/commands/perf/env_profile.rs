//! `drape perf env --profile`: where the physics time of a pick-pull goes, per phase (lift,
//! carry, descend, settle) and for resets, with MuJoCo's own timers.

use drape_envs::physics_profile::{Phase, StepProfile};
use serde_json::{Value, json};

/// Prints the profile of `actions` pulls and `resets` resets of one scene and returns it as
/// JSON. Steps per pull are over all pulls; the reset row is per reset.
pub fn report(scene: &str, profile: &StepProfile, actions: usize, resets: usize) -> Value {
    let total: f64 = Phase::ALL
        .iter()
        .filter(|p| **p != Phase::Reset)
        .map(|p| profile.get(*p).step_seconds)
        .sum();
    println!(
        "       {:<8} {:>9} {:>10} {:>9} {:>10} {:>11} {:>8} {:>10} {:>9} {:>9}",
        "phase",
        "steps",
        "of pull",
        "µs/step",
        "collision",
        "make rows",
        "solve",
        "iter/step",
        "contacts",
        "rows"
    );
    let mut rows = serde_json::Map::new();
    for phase in Phase::ALL {
        let s = profile.get(phase);
        let per = if phase == Phase::Reset {
            resets.max(1)
        } else {
            actions.max(1)
        } as f64;
        let steps = s.steps.max(1) as f64;
        let mj = s.mj_step_seconds.max(f64::MIN_POSITIVE);
        let share = |x: f64| 100.0 * x / mj;
        let of_pull = if phase == Phase::Reset {
            "-".to_string()
        } else {
            format!(
                "{:.1}%",
                100.0 * s.step_seconds / total.max(f64::MIN_POSITIVE)
            )
        };
        println!(
            "       {:<8} {:>9.1} {:>10} {:>9.1} {:>9.1}% {:>10.1}% {:>7.1}% {:>10.1} {:>9.1} {:>9.1}",
            phase.name(),
            s.steps as f64 / per,
            of_pull,
            1e6 * s.step_seconds / steps,
            share(s.collision_seconds),
            share(s.make_constraint_seconds),
            share(s.solve_seconds),
            s.solver_iterations as f64 / steps,
            s.contacts as f64 / steps,
            s.constraint_rows as f64 / steps,
        );
        rows.insert(
            phase.name().into(),
            json!({
                "steps_per_pull_or_reset": s.steps as f64 / per,
                "wall_us_per_step": 1e6 * s.step_seconds / steps,
                "collision_share_of_mj_step": s.collision_seconds / mj,
                "make_constraint_share_of_mj_step": s.make_constraint_seconds / mj,
                "solve_share_of_mj_step": s.solve_seconds / mj,
                "solver_iterations_per_step": s.solver_iterations as f64 / steps,
                "contacts_per_step": s.contacts as f64 / steps,
                "constraint_rows_per_step": s.constraint_rows as f64 / steps,
                "totals": s,
            }),
        );
    }
    println!(
        "       ({scene}: steps per pull over {actions} pulls, per reset over {resets} resets; shares of MuJoCo's own mj_step timer)"
    );
    Value::Object(rows)
}

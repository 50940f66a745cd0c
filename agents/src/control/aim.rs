//! Which sub-goal a latent planner aims at in a tracking episode.
//!
//! A tracking task hands the agent M sub-goals and a budget of steps for each; the task's
//! score is the IoU with the last one when the episode ends. The thesis's planners aim at the
//! sub-goal of the current stage ([`Aim::Stage`]). Two other choices: plan for the final goal
//! from the first step ([`Aim::Final`], which measures how much the intermediate sub-goals
//! help), or follow the schedule but move on as soon as a sub-goal counts as reached
//! ([`Aim::Ahead`], so a stage whose sub-goal the cloth already matches is not spent on it).
//! Short-horizon tasks have one goal, where all three are the same.

use serde::{Deserialize, Serialize};

use super::choice::named_choice;

/// Which sub-goal the planner aims at (see the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Aim {
    /// The sub-goal of the current stage, as the task schedules them (the thesis; the
    /// default).
    #[default]
    Stage,
    /// The last sub-goal (the task's final goal) at every step.
    Final,
    /// The scheduled sub-goal or a later one: once the current latent is within the agent's
    /// reach radius of the sub-goal aimed at, the next one is aimed at, never going back.
    Ahead,
}

impl Aim {
    /// Every choice, in the order `--help` lists them.
    pub const ALL: [Aim; 3] = [Aim::Stage, Aim::Final, Aim::Ahead];

    /// The name used in agent specs and records.
    pub fn name(self) -> &'static str {
        match self {
            Aim::Stage => "stage",
            Aim::Final => "final",
            Aim::Ahead => "ahead",
        }
    }

    /// The sub-goal to plan for when the task's schedule is at `stage` of `subgoals`.
    /// `ahead` is the furthest sub-goal aimed at so far in the episode and `reached(s)` says
    /// whether sub-goal `s` counts as reached now (both used by [`Aim::Ahead`] only).
    pub fn target(
        self,
        stage: usize,
        subgoals: usize,
        ahead: usize,
        mut reached: impl FnMut(usize) -> bool,
    ) -> usize {
        let last = subgoals.saturating_sub(1);
        match self {
            Aim::Stage => stage,
            Aim::Final => last,
            Aim::Ahead => {
                let mut target = stage.max(ahead).min(last);
                while target < last && reached(target) {
                    target += 1;
                }
                target
            }
        }
    }
}

named_choice!(
    Aim,
    "aim",
    "stage (the sub-goal the task schedules, the thesis), final (the last sub-goal at every step) or ahead (the scheduled one, or a later one once it is reached)"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_final_aim_skips_the_schedule_and_the_stage_aim_follows_it() {
        assert_eq!(Aim::default(), Aim::Stage);
        let all = |_| true;
        assert_eq!(
            (0..4)
                .map(|s| Aim::Stage.target(s, 4, 3, all))
                .collect::<Vec<_>>(),
            [0, 1, 2, 3]
        );
        assert_eq!(
            (0..4)
                .map(|s| Aim::Final.target(s, 4, 0, |_| false))
                .collect::<Vec<_>>(),
            [3, 3, 3, 3]
        );
        // one goal: every aim is at it
        for aim in Aim::ALL {
            assert_eq!(aim.target(0, 1, 0, all), 0);
        }
    }

    #[test]
    fn the_ahead_aim_moves_past_reached_sub_goals_and_never_back() {
        // nothing reached: the schedule
        assert_eq!(Aim::Ahead.target(1, 4, 0, |_| false), 1);
        // sub-goals 1 and 2 reached at stage 1: aims at 3
        assert_eq!(Aim::Ahead.target(1, 4, 1, |s| s < 3), 3);
        // once at 3, stage 1 does not bring it back, even if nothing is reached now
        assert_eq!(Aim::Ahead.target(1, 4, 3, |_| false), 3);
        // the last sub-goal is never passed
        assert_eq!(Aim::Ahead.target(0, 4, 0, |_| true), 3);
    }

    #[test]
    fn names_round_trip_and_bad_ones_list_the_choices() {
        for a in Aim::ALL {
            assert_eq!(a.name().parse::<Aim>().unwrap(), a);
        }
        let err = "last".parse::<Aim>().unwrap_err().to_string();
        assert!(err.contains("'last'") && err.contains("stage") && err.contains("final"));
    }
}

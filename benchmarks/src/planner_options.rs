//! The options of the planners (`mpc:8/zero=model/hold=1`, `true-cem/budget=64x3`): one table,
//! [`PLANNER_OPTIONS`], of which each row is one option with its name, the form of its value,
//! which planners take it ([`OptionSet`]), its help, an example, how its value is parsed into
//! [`PlannerOptions`] and how it is written back. Parsing, the canonical spelling that records
//! store, `drape bench --help` and every error message read that table, and
//! [`PlannerOptions::apply`] sets the latent planners' on a planner, so an option is added in one
//! row and where it acts (docs/extending.md shows how).

use std::fmt;
use std::str::FromStr;

use drape_agents::control::{Aim, Judge, LatentPlanner, OutcomeScore, SearchBudget, ZeroAction};
use serde::{Deserialize, Serialize};

/// What orders a latent planner's candidates (`/cost=COST`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Cost {
    /// ‖ẑ′ − z_g‖², the squared latent distance of the prediction to the goal (the thesis).
    #[default]
    Latent,
    /// 1 − the IoU with the goal that the model folder's goal critic (`critic.bpk`, made by
    /// `drape critic`) predicts.
    Critic,
}

impl Cost {
    /// Every cost, the default first.
    pub const ALL: [Cost; 2] = [Cost::Latent, Cost::Critic];

    /// The name in a spec (`critic`).
    pub fn name(self) -> &'static str {
        match self {
            Cost::Latent => "latent",
            Cost::Critic => "critic",
        }
    }
}

impl fmt::Display for Cost {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Cost {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|c| c.name() == text)
            .ok_or_else(|| {
                format!(
                    "/cost={text} is not a cost; use /cost={}",
                    Self::ALL.map(Cost::name).join(" or /cost=")
                )
            })
    }
}

/// Which planners take an option: each agent kind has one set (or none), each option names the
/// sets it belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OptionSet {
    /// The latent planners (MPC, CEM, the hybrids): they search through a learned model.
    LatentPlanner,
    /// The privileged search through the true simulator, scored in the simulator's terms
    /// (`true-cem`).
    TrueCem,
    /// The latent oracle: the same search scored in a model's latent (`latent-cem`).
    LatentCem,
}

/// A planner's settings, as its spec's options give them; every field's default is the
/// planner without that option (and is not written in the spec).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PlannerOptions {
    /// How the zero action is scored (`/zero=MODE`).
    pub zero: ZeroAction,
    /// The hold margin (`/hold=F`), in units of each model's median one-action step
    /// (`latent_scale.json`), or in IoU with [`Cost::Critic`]: the planner pulls only when a
    /// pull's predicted cost beats the hold's by more than that (0: the lower cost wins).
    pub hold: f32,
    /// The share of candidate pulls shrunk to a tenth of their length, so fine corrections are
    /// proposed (`/small=S`; 0: every pull uniform, the thesis).
    pub small: f32,
    /// Which sub-goal of a tracking task the planner plans for (`/aim=AIM`).
    pub aim: Aim,
    /// What orders the candidates (`/cost=COST`).
    pub cost: Cost,
    /// The latent size of a second shipped model that decides pull-or-hold (`/judge=K`; `None`:
    /// the planning model decides).
    pub judge: Option<usize>,
    /// A simulator search's candidates and rounds (`/budget=NxR`).
    pub budget: SearchBudget,
    /// What a simulator search scores its outcomes by (`/score=S`).
    pub score: OutcomeScore,
}

/// One option of the latent planners: a row of [`PLANNER_OPTIONS`].
#[derive(Debug)]
pub struct PlannerOption {
    /// The name after the `/` (`hold`).
    pub name: &'static str,
    /// The form of its value, for help and errors (`F`).
    pub value: &'static str,
    /// The planners that take it.
    pub sets: &'static [OptionSet],
    /// What it does, with its default, for `drape bench --help`.
    pub help: &'static str,
    /// An agent spec that uses it (`mpc:8/hold=1`).
    pub example: &'static str,
    /// Sets the option in `options` from the text after `=`; the error says what is allowed.
    pub parse: fn(&str, &mut PlannerOptions) -> Result<(), String>,
    /// The option's value as the canonical spelling writes it; `None` for the default, which is
    /// not written (so the records of agents older than the option keep their names).
    pub print: fn(&PlannerOptions) -> Option<String>,
}

impl PlannerOption {
    /// How it is written (`/hold=F`).
    pub fn usage(&self) -> String {
        format!("/{}={}", self.name, self.value)
    }
}

/// `text` parsed as a `T`, the parse error as text.
fn parsed<T: FromStr>(text: &str) -> Result<T, String>
where
    T::Err: fmt::Display,
{
    text.parse().map_err(|e: T::Err| e.to_string())
}

/// A number from `text`, kept if `ok` holds for it; otherwise `why`.
fn number(text: &str, ok: impl Fn(f32) -> bool, why: &str) -> Result<f32, String> {
    text.parse::<f32>()
        .ok()
        .filter(|x| x.is_finite() && ok(*x))
        .ok_or_else(|| why.to_string())
}

/// Every option of the latent planners, in the order the canonical spelling writes them.
pub const PLANNER_OPTIONS: &[PlannerOption] = &[
    PlannerOption {
        name: "zero",
        value: "MODE",
        sets: &[OptionSet::LatentPlanner],
        help: "how the zero action (leave the object alone) is scored: exact (default: the hold \
               with the exact latent), model (the thesis: {0}^6 through the forward model) or \
               relative (every prediction as z + f(z,u) - f(z,0))",
        example: "mpc:8/zero=model",
        parse: |text, o| {
            o.zero = parsed(text)?;
            Ok(())
        },
        print: |o| (o.zero != ZeroAction::default()).then(|| o.zero.to_string()),
    },
    PlannerOption {
        name: "hold",
        value: "F",
        sets: &[OptionSet::LatentPlanner],
        help: "pull only when a pull's predicted cost beats the hold's by more than F median \
               one-action steps of the model (latent_scale.json; default 0); with /cost=critic \
               F is a margin in IoU (F < 1)",
        example: "mpc:8/hold=1",
        parse: |text, o| {
            o.hold = number(
                text,
                |f| f >= 0.0,
                "/hold=F takes a number ≥ 0 (the margin in median one-action steps)",
            )?;
            Ok(())
        },
        print: |o| (o.hold > 0.0).then(|| o.hold.to_string()),
    },
    PlannerOption {
        name: "small",
        value: "S",
        sets: &[OptionSet::LatentPlanner],
        help: "draw a share S (0 to 1) of the candidate pulls a tenth as long, so fine \
               corrections are proposed (default 0: every pull uniform, as the thesis)",
        example: "mpc:8/small=0.3",
        parse: |text, o| {
            o.small = number(
                text,
                |s| (0.0..=1.0).contains(&s),
                "/small=S takes a share between 0 and 1 (of the candidate pulls)",
            )?;
            Ok(())
        },
        print: |o| (o.small > 0.0).then(|| o.small.to_string()),
    },
    PlannerOption {
        name: "aim",
        value: "AIM",
        sets: &[OptionSet::LatentPlanner],
        help: "the sub-goal a tracking task's planner aims at: stage (default: the one the task \
               schedules, the thesis), final (the last sub-goal from the first step) or ahead \
               (the scheduled one, or a later one once the latent is within one median \
               one-action step of it)",
        example: "mpc:8/aim=ahead",
        parse: |text, o| {
            o.aim = parsed(text)?;
            Ok(())
        },
        print: |o| (o.aim != Aim::default()).then(|| o.aim.to_string()),
    },
    PlannerOption {
        name: "cost",
        value: "COST",
        sets: &[OptionSet::LatentPlanner],
        help: "what orders the candidates: latent (default: the squared latent distance of the \
               prediction to the goal) or critic (1 - the IoU with the goal predicted by the \
               model folder's goal critic, critic.bpk, made by drape critic)",
        example: "mpc:8/cost=critic",
        parse: |text, o| {
            o.cost = parsed(text)?;
            Ok(())
        },
        print: |o| (o.cost != Cost::default()).then(|| o.cost.to_string()),
    },
    PlannerOption {
        name: "judge",
        value: "K",
        sets: &[OptionSet::LatentPlanner],
        help: "leave pull-or-hold to the shipped model of latent size K (not one the planner plans \
               with): the planner chooses its best pull, and model K (with its critic under \
               /cost=critic) makes it only if it beats holding by the /hold margin, an \
               independent estimate against the winner's curse of the best of many noisy \
               predictions (default: the planning model decides)",
        example: "mpc:8/cost=critic/judge=16",
        parse: |text, o| {
            o.judge = Some(
                text.parse::<usize>()
                    .ok()
                    .filter(|k| *k > 0)
                    .ok_or("/judge=K takes a latent size, a whole number (e.g. /judge=16)")?,
            );
            Ok(())
        },
        print: |o| o.judge.map(|k| k.to_string()),
    },
    PlannerOption {
        name: "budget",
        value: "NxR",
        sets: &[OptionSet::TrueCem, OptionSet::LatentCem],
        help: "simulate N candidates per round for R rounds, each round after the first around \
               the best quarter of the one before (default 16x2)",
        example: "true-cem/budget=64x3",
        parse: |text, o| {
            o.budget = parsed(text)?;
            Ok(())
        },
        print: |o| (o.budget != SearchBudget::default()).then(|| o.budget.to_string()),
    },
    PlannerOption {
        name: "score",
        value: "S",
        sets: &[OptionSet::TrueCem],
        help: "what a simulated outcome is scored by: iou (default: the mask IoU with the \
               goal, the task's reward), shape (the mean vertex distance to the goal, which \
               never goes blind where masks do not overlap) or iou+shape (IoU, ties broken by \
               the shape distance)",
        example: "true-cem/score=iou+shape",
        parse: |text, o| {
            o.score = parsed(text)?;
            Ok(())
        },
        print: |o| (o.score != OutcomeScore::default()).then(|| o.score.to_string()),
    },
];

impl PlannerOptions {
    /// The options after a spec's name (`["hold=1", "zero=model"]`, the parts between `/`) for
    /// a planner that takes the options of `set`, each at most once, checked together. The
    /// error says what was wrong and what is allowed.
    pub fn parse<'a>(
        parts: impl IntoIterator<Item = &'a str>,
        set: OptionSet,
    ) -> Result<Self, String> {
        let mut options = Self::default();
        let mut given: Vec<&str> = Vec::new();
        for part in parts {
            let row = part.split_once('=').and_then(|(name, value)| {
                PLANNER_OPTIONS
                    .iter()
                    .find(|o| o.name == name && !given.contains(&o.name))
                    .map(|o| (o, value))
            });
            let Some((row, value)) = row.filter(|(o, _)| o.sets.contains(&set)) else {
                return Err(format!(
                    "'/{part}' is not an option of this agent (each once: {})",
                    usages(set).join(", ")
                ));
            };
            (row.parse)(value, &mut options)?;
            given.push(row.name);
        }
        if options.cost == Cost::Critic && options.hold >= 1.0 {
            return Err(
                "with /cost=critic, /hold=F is a margin in IoU: give F below 1 (e.g. /hold=0.01)"
                    .into(),
            );
        }
        Ok(options)
    }

    /// Whether every option is its default (the spec has none).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// Sets the latent planners' options on `planner`. `hold_margins` (one per model, coarse
    /// first), `reach` and `judge` are [`hold`](Self::hold), `/aim=ahead`'s radius and
    /// [`judge`](Self::judge) resolved against the shipped models, which only the caller can
    /// read.
    pub fn apply<P: LatentPlanner>(
        &self,
        planner: P,
        hold_margins: Vec<f32>,
        reach: f32,
        judge: Option<Judge>,
    ) -> drape_agents::control::Result<P> {
        planner.map_latent(|agent| {
            let agent = agent
                .with_zero(self.zero)
                .with_hold_margin(hold_margins)?
                .with_small_pulls(self.small)?
                .with_aim(self.aim, reach)?;
            Ok(match judge {
                Some(j) => agent.with_judge(j),
                None => agent,
            })
        })
    }
}

impl fmt::Display for PlannerOptions {
    /// The options as the canonical spelling writes them (`/zero=model/hold=1`): only those
    /// that are not their default, in the table's order.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for option in PLANNER_OPTIONS {
            if let Some(value) = (option.print)(self) {
                write!(f, "/{}={value}", option.name)?;
            }
        }
        Ok(())
    }
}

/// Every option of `set` as written, in the table's order (`/zero=MODE`, `/hold=F`, …).
pub fn usages(set: OptionSet) -> Vec<String> {
    PLANNER_OPTIONS
        .iter()
        .filter(|o| o.sets.contains(&set))
        .map(PlannerOption::usage)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_option_parses_its_example_and_prints_it_back() {
        for o in PLANNER_OPTIONS {
            let (_, parts) = o
                .example
                .split_once('/')
                .expect("an example has its option");
            for &set in o.sets {
                let options = PlannerOptions::parse(parts.split('/'), set).unwrap();
                assert!(!options.is_default(), "{}", o.name);
                assert_eq!(format!("/{parts}"), options.to_string());
            }
        }
        let names: std::collections::HashSet<_> = PLANNER_OPTIONS.iter().map(|o| o.name).collect();
        assert_eq!(
            names.len(),
            PLANNER_OPTIONS.len(),
            "option names are unique"
        );
    }

    #[test]
    fn defaults_are_not_written_and_bad_options_say_what_is_allowed() {
        let given = PlannerOptions::parse(
            [
                "zero=exact",
                "hold=0",
                "small=0",
                "aim=stage",
                "cost=latent",
            ],
            OptionSet::LatentPlanner,
        );
        assert!(given.unwrap().is_default());
        let given = PlannerOptions::parse(["budget=16x2", "score=iou"], OptionSet::TrueCem);
        assert!(given.unwrap().is_default());
        use OptionSet::*;
        for (bad, set, says) in [
            (
                vec!["greedy=1"],
                LatentPlanner,
                "/zero=MODE, /hold=F, /small=S, /aim=AIM, /cost=COST, /judge=K",
            ),
            (vec!["hold=1", "hold=2"], LatentPlanner, "each once"),
            (
                vec!["cost=iou"],
                LatentPlanner,
                "use /cost=latent or /cost=critic",
            ),
            (vec!["small=2"], LatentPlanner, "between 0 and 1"),
            (
                vec!["cost=critic", "hold=1"],
                LatentPlanner,
                "margin in IoU",
            ),
            (vec!["judge=0"], LatentPlanner, "a latent size"),
            (vec!["budget=64x3"], LatentPlanner, "/judge=K"),
            (vec!["zero=model"], TrueCem, "/budget=NxR, /score=S"),
            (vec!["score=shape"], LatentCem, "each once: /budget=NxR)"),
            (vec!["budget=64"], TrueCem, "64x3"),
            (vec!["score=chamfer"], TrueCem, "iou+shape"),
        ] {
            let err = PlannerOptions::parse(bad.iter().copied(), set).unwrap_err();
            assert!(err.contains(says), "{bad:?}: {err}");
        }
    }
}

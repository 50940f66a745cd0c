//! The options of the latent planners (`mpc:8/zero=model/hold=1`): one table,
//! [`PLANNER_OPTIONS`], of which each row is one option with its name, the form of its value,
//! its help, an example, how its value is parsed into [`PlannerOptions`] and how it is written
//! back. Parsing, the canonical spelling that records store, `drape bench --help` and every
//! error message read that table, and [`PlannerOptions::apply`] sets them on a planner, so an
//! option is added in one row and where it acts (docs/extending.md shows how).

use std::fmt;
use std::str::FromStr;

use drape_agents::control::{Aim, LatentPlanner, ZeroAction};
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

/// A latent planner's settings, as its spec's options give them; every field's default is the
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
}

/// One option of the latent planners: a row of [`PLANNER_OPTIONS`].
#[derive(Debug)]
pub struct PlannerOption {
    /// The name after the `/` (`hold`).
    pub name: &'static str,
    /// The form of its value, for help and errors (`F`).
    pub value: &'static str,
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
];

impl PlannerOptions {
    /// The options after a spec's name (`["hold=1", "zero=model"]`, the parts between `/`),
    /// each at most once, checked together. The error says what was wrong and what is allowed.
    pub fn parse<'a>(parts: impl IntoIterator<Item = &'a str>) -> Result<Self, String> {
        let mut options = Self::default();
        let mut given: Vec<&str> = Vec::new();
        for part in parts {
            let row = part.split_once('=').and_then(|(name, value)| {
                PLANNER_OPTIONS
                    .iter()
                    .find(|o| o.name == name && !given.contains(&o.name))
                    .map(|o| (o, value))
            });
            let Some((row, value)) = row else {
                return Err(format!(
                    "'/{part}' is not an option (each once: {})",
                    usages().join(", ")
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

    /// Sets the options on `planner`. `hold_margins` (one per model, coarse first) and `reach`
    /// are [`hold`](Self::hold) and `/aim=ahead`'s radius resolved against the models' latent
    /// scales, which only the caller can read.
    pub fn apply<P: LatentPlanner>(
        &self,
        planner: P,
        hold_margins: Vec<f32>,
        reach: f32,
    ) -> drape_agents::control::Result<P> {
        planner.map_latent(|agent| {
            agent
                .with_zero(self.zero)
                .with_hold_margin(hold_margins)?
                .with_small_pulls(self.small)?
                .with_aim(self.aim, reach)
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

/// Every option as written, in the table's order (`/zero=MODE`, `/hold=F`, …).
pub fn usages() -> Vec<String> {
    PLANNER_OPTIONS.iter().map(PlannerOption::usage).collect()
}

/// The options' part of `drape bench --help`: one paragraph per row of [`PLANNER_OPTIONS`].
pub fn options_help() -> String {
    let mut out = String::from(
        "The latent planners take these options (they combine, each once: mpc:8/hold=1/small=0.3):\n",
    );
    for o in PLANNER_OPTIONS {
        out.push_str(&format!(
            "  {}  {}, e.g. {}\n",
            o.usage(),
            o.help,
            o.example
        ));
    }
    out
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
            let options = PlannerOptions::parse(parts.split('/')).unwrap();
            assert!(!options.is_default(), "{}", o.name);
            assert_eq!(format!("/{parts}"), options.to_string());
            assert!(options_help().contains(&o.usage()) && options_help().contains(o.example));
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
        let given = PlannerOptions::parse([
            "zero=exact",
            "hold=0",
            "small=0",
            "aim=stage",
            "cost=latent",
        ]);
        assert!(given.unwrap().is_default());
        for (bad, says) in [
            (
                vec!["greedy=1"],
                "/zero=MODE, /hold=F, /small=S, /aim=AIM, /cost=COST",
            ),
            (vec!["hold=1", "hold=2"], "each once"),
            (vec!["cost=iou"], "use /cost=latent or /cost=critic"),
            (vec!["small=2"], "between 0 and 1"),
            (vec!["cost=critic", "hold=1"], "margin in IoU"),
        ] {
            let err = PlannerOptions::parse(bad.iter().copied()).unwrap_err();
            assert!(err.contains(says), "{bad:?}: {err}");
        }
    }
}

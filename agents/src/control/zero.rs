//! How a latent planner scores the zero action — leaving the object alone — against its
//! candidate pulls.
//!
//! The planners pick the candidate u minimising ‖ẑ'(u) − z_g‖². Whether holding still can win
//! depends on how its ẑ' is made. A forward model that predicts z' absolutely carries an
//! action-independent error; scoring the hold with the exact z but every pull through the
//! model gives the hold an advantage of that error (measured on the shipped cloth models: the
//! planners then hold in 80–99 % of steps).

use serde::{Deserialize, Serialize};

use super::choice::named_choice;

/// How the zero action is scored (see the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ZeroAction {
    /// The hold is scored with the exact current latent, ‖z − z_g‖²; candidates through the
    /// forward model, ‖f(z, u) − z_g‖² (drape's original planners; the default).
    #[default]
    Exact,
    /// The thesis's Algorithm 2 literally: `{0}⁶` is one more candidate through the forward
    /// model, ‖f(z, 0) − z_g‖², and the argmin runs over all of them.
    Model,
    /// Every prediction is taken relative to the model's own zero-action prediction,
    /// ẑ'(u) = z + f(z, u) − f(z, 0), which cancels an action-independent error; the hold is
    /// then exactly z.
    Relative,
}

impl ZeroAction {
    /// Every mode, in the order `--help` lists them.
    pub const ALL: [ZeroAction; 3] = [ZeroAction::Exact, ZeroAction::Model, ZeroAction::Relative];

    /// The name used in agent specs and records.
    pub fn name(self) -> &'static str {
        match self {
            ZeroAction::Exact => "exact",
            ZeroAction::Model => "model",
            ZeroAction::Relative => "relative",
        }
    }
}

named_choice!(
    ZeroAction,
    "zero-action scoring",
    "exact (the hold scored with the exact latent), model (the thesis: {0}⁶ through the forward model) or relative (z + f(z, u) − f(z, 0))"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_ones_list_the_choices() {
        for z in ZeroAction::ALL {
            assert_eq!(z.name().parse::<ZeroAction>().unwrap(), z);
        }
        let err = "thesis".parse::<ZeroAction>().unwrap_err().to_string();
        assert!(err.contains("'thesis'") && err.contains("exact") && err.contains("relative"));
        assert_eq!(ZeroAction::default(), ZeroAction::Exact);
    }
}

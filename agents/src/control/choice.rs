//! [`named_choice!`]: `Display` and `FromStr` for the planners' enums of named choices (the
//! zero-action scoring, the aim, the outcome score), each with an `ALL` list and a `name()`,
//! so a choice is written once and its spellings, parsing and error are the same everywhere.

/// Implements `Display` (the choice's `name()`) and `FromStr` (the one of `ALL` with that
/// name) for `$t`. A name that is none of them is an [`AgentError::Config`](super::AgentError)
/// reading "`$what` '…' is unknown; use `$choices`" (`$choices` says what each one does).
macro_rules! named_choice {
    ($t:ty, $what:literal, $choices:literal) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $t {
            type Err = $crate::control::AgentError;

            fn from_str(text: &str) -> Result<Self, Self::Err> {
                Self::ALL
                    .into_iter()
                    .find(|c| c.name() == text)
                    .ok_or_else(|| {
                        $crate::control::AgentError::Config(format!(
                            "{} '{text}' is unknown; use {}",
                            $what, $choices
                        ))
                    })
            }
        }
    };
}
pub(crate) use named_choice;

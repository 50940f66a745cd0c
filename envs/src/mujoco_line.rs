//! The MuJoCo release a build links, and the release each dynamics version is defined on.
//!
//! A version's dynamics are MuJoCo's as much as drape's: the same scene and pulls end somewhere
//! else on MuJoCo 4.2 than on 3.17 (its flex contacts are other code), so a version names the
//! line it was defined on, and a build runs only the versions of the line it links. One process
//! cannot hold both: the binding is compiled against one line's headers (vendor/mujoco-rs, chosen
//! by the library `MUJOCO_DYNAMIC_LINK_DIR` points at). The other line's ids stay listed, and
//! making one is refused with the command that builds a binary which runs it.

use std::fmt;

use serde::{Deserialize, Serialize};

/// A MuJoCo release line drape binds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MujocoLine {
    /// MuJoCo 3.17, the default build's: every version up to v4 is defined on it.
    #[default]
    #[serde(rename = "3.17")]
    Mujoco3_17,
    /// MuJoCo 4.2 (`bash scripts/build-mujoco4.sh`): about 1.85× the -v4 cloth's steps per
    /// second on one core (docs/experiments/2026-12-25-mujoco4.md); v5 is defined on it.
    #[serde(rename = "4.2")]
    Mujoco4_2,
}

impl MujocoLine {
    /// Every line, oldest first.
    pub const ALL: [MujocoLine; 2] = [MujocoLine::Mujoco3_17, MujocoLine::Mujoco4_2];

    /// The release this line builds against, as MuJoCo writes it (`3.17.0`).
    pub fn release(self) -> &'static str {
        match self {
            MujocoLine::Mujoco3_17 => "3.17.0",
            MujocoLine::Mujoco4_2 => "4.2.0",
        }
    }

    /// The line of MuJoCo's `mjVERSION_HEADER` number (`3017000`), if drape binds it.
    pub fn from_header(header: u32) -> Option<MujocoLine> {
        match header / 1000 {
            3017 => Some(MujocoLine::Mujoco3_17),
            4002 => Some(MujocoLine::Mujoco4_2),
            _ => None,
        }
    }

    /// The line this build links. The binding checks at run time that the library loaded is
    /// the one its headers describe, so this is also the library the process runs.
    pub fn linked() -> MujocoLine {
        let header = mujoco_rs::mujoco_c::mjVERSION_HEADER;
        Self::from_header(header).unwrap_or_else(|| {
            panic!("vendor/mujoco-rs was built against MuJoCo header {header}, a line drape does not bind")
        })
    }

    /// Whether this build runs this line.
    pub fn is_linked(self) -> bool {
        self == Self::linked()
    }

    /// How to get a binary that runs this line.
    pub fn build_hint(self) -> &'static str {
        match self {
            MujocoLine::Mujoco3_17 => {
                "use the default build (`bash scripts/setup.sh`, then `cargo build --release`)"
            }
            MujocoLine::Mujoco4_2 => {
                "build one that links MuJoCo 4.2 with `bash scripts/build-mujoco4.sh` (it prints the binary's path)"
            }
        }
    }

    /// Whether this is the default line (a `SceneSpec` leaves it out of its JSON).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

impl fmt::Display for MujocoLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "MuJoCo {}", self.release())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_numbers_name_their_line() {
        assert_eq!(
            MujocoLine::from_header(3017000),
            Some(MujocoLine::Mujoco3_17)
        );
        assert_eq!(
            MujocoLine::from_header(4002000),
            Some(MujocoLine::Mujoco4_2)
        );
        assert_eq!(MujocoLine::from_header(3016000), None);
        assert_eq!(MujocoLine::from_header(4000000), None);
    }

    #[test]
    fn the_linked_line_is_the_library_the_process_runs() {
        let running = mujoco_rs::mujoco_version();
        let linked = MujocoLine::linked();
        let minor = &linked.release()[..linked.release().rfind('.').unwrap() + 1];
        assert!(
            running.starts_with(minor),
            "linked {linked}, running {running}"
        );
    }
}

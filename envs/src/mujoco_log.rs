//! Where MuJoCo's own messages go: into a small in-memory log of this process, never into a
//! `MUJOCO_LOG.TXT` in the working directory (MuJoCo's default).
//!
//! Every [`Physics`](crate::physics::Physics) installs the handler when it is built. What the
//! simulation did wrong is reported per step by the env itself (`info["diverged"]` and
//! `info["divergence"]`, read from MuJoCo's warning counters, see
//! [`Physics::divergence`](crate::physics::Physics::divergence)); this log only keeps MuJoCo's
//! text for diagnostics. Set `DRAPE_MUJOCO_LOG=stderr` to also print each message to standard
//! error as it happens. Errors always go to standard error too: MuJoCo ends the process right
//! after one, and without the text the user would see only the exit status.

use std::collections::VecDeque;
use std::sync::{Mutex, Once};

use mujoco_rs::logging::set_log_handler;
use mujoco_rs::prelude::MjLogMessage;
use mujoco_rs::wrappers::mj_logging::MjtLogLevel;

/// How many of MuJoCo's most recent messages the log keeps.
pub const KEPT_MESSAGES: usize = 64;

static MESSAGES: Mutex<VecDeque<String>> = Mutex::new(VecDeque::new());
static INSTALLED: Once = Once::new();

/// Routes MuJoCo's messages to this module's log (idempotent; called by `Physics::new`).
pub fn install() {
    INSTALLED.call_once(|| {
        // SAFETY: the handler is installed once per process, before this process's first
        // MuJoCo model is compiled (Physics::new calls this first). The handler is thread-safe
        // (a mutex), never panics on MuJoCo's ASCII text and never logs an error itself.
        unsafe { set_log_handler(handle) };
    });
}

fn handle(message: &MjLogMessage) {
    let level = match message.level() {
        MjtLogLevel::mjLOG_DEBUG => "debug",
        MjtLogLevel::mjLOG_INFO => "info",
        MjtLogLevel::mjLOG_WARNING => "warning",
        MjtLogLevel::mjLOG_ERROR => "error",
    };
    let text = format!("MuJoCo {level}: {}", message.subject());
    // MuJoCo ends the process right after an error: say why before it does
    let fatal = matches!(message.level(), MjtLogLevel::mjLOG_ERROR);
    if fatal {
        eprintln!(
            "{text}\n(MuJoCo stops the process after an error; the simulation had most likely diverged just before: see info[\"divergence\"])"
        );
    } else if std::env::var_os("DRAPE_MUJOCO_LOG").is_some_and(|v| v == "stderr") {
        eprintln!("{text}");
    }
    if let Ok(mut kept) = MESSAGES.lock() {
        if kept.len() == KEPT_MESSAGES {
            kept.pop_front();
        }
        kept.push_back(text);
    }
}

/// MuJoCo's most recent messages in this process (at most [`KEPT_MESSAGES`]), oldest first.
pub fn recent() -> Vec<String> {
    MESSAGES
        .lock()
        .map(|kept| kept.iter().cloned().collect())
        .unwrap_or_default()
}

//! The warning `make` gives for a deprecated id, once per id and process.
//!
//! Gymnasium warns when an out-of-date version of an id is made; drape does the same on its
//! Rust side, on standard error, so a Rust user running an old record or a copied command
//! learns which id is current. The Python binding raises the warning through Python's own
//! `warnings` instead and turns this one off, so a Python user sees it once, where Python
//! users look.

use std::collections::HashSet;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::env_spec::EnvSpec;

static ENABLED: AtomicBool = AtomicBool::new(true);
static WARNED: Mutex<Option<HashSet<String>>> = Mutex::new(None);

/// Whether `make` prints the warning (on by default).
pub fn set_warnings(enabled: bool) {
    ENABLED.store(enabled, Ordering::Relaxed);
}

/// Prints `spec`'s deprecation to standard error, the first time this process makes it.
pub(crate) fn warn_once(spec: &EnvSpec) {
    if !ENABLED.load(Ordering::Relaxed) {
        return;
    }
    let Some(message) = spec.deprecation() else {
        return;
    };
    let first = WARNED
        .lock()
        .map(|mut warned| {
            warned
                .get_or_insert_with(HashSet::new)
                .insert(spec.id.clone())
        })
        .unwrap_or(true);
    if first {
        eprintln!("warning: {message}");
    }
}

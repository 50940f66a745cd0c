//! The `drape` binary's build script: the same libtorch check and rpath as drape-agents' (one
//! copy of it), active only with the `libtorch` feature.
include!("agents/build.rs");

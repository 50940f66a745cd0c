//! The `drape` command line as a library: [`cli`] (the parser and dispatch, so tests can parse
//! every documented command line without running it), [`pictures`] (PNG strips and GIFs of
//! observations, shared with the examples) and [`allocator`] (how `drape` sets up the C
//! allocator before it starts). The commands themselves are in `src/commands/`,
//! one file each.

pub mod allocator;
pub mod cli;
mod commands;
pub mod pictures;
